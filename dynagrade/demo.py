"""The bundled example course: all six tasks for one class, sample submissions, graded.

The sample submissions cover what a real class hands in, spread over the students and tasks:
right answers, partly right, wrong by a named mistake, malformed YAML (its id still legible),
binary junk, a hostile expression, an unknown student, nothing handed in, misspelt answer names
and a duplicate (an older draft beside the final file).  They come in the layouts a course
sees: ``<task>/<id>.yaml`` for most, one folder per student for one student, and one file with
every task for another.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable
from pathlib import Path

from dynagrade.batch import grade_folder
from dynagrade.generate import generate, safe_name
from dynagrade.grading.compare import SYMBOLIC_BASES
from dynagrade.manifest import Assignment, Manifest
from dynagrade.models import AnswerKey, EquationsAnswer, QuantityAnswer

ROSTER = Path(__file__).with_name("demo_roster.csv")
TASKS = ["8.1", "8.2", "8.3", "8.4", "8.5", "8.6"]
SEED = 2012
CASES = (
    "right",
    "partly right",
    "a named mistake",
    "malformed YAML",
    "binary junk",
    "a hostile expression",
    "an unknown student id",
    "nothing handed in",
    "misspelt answer names",
    "a duplicate (older draft beside it)",
)
FOLDER_STUDENT = 2  # s03 hands in one folder with a file per task
ONE_FILE_STUDENT = 7  # s08 hands in one file carrying every task
DRAFT_TIME = 1_767_225_600  # 2026-01-01: the draft is older than every other file
FINAL_TIME = DRAFT_TIME + 86_400


def right_answers(key: AnswerKey) -> dict[str, str]:
    """Return a key's answers as a student would write them (4 significant figures)."""
    out = {}
    for name, a in key.answers.items():
        if a.kind == "quantity":
            out[name] = f"{a.value:.4g} {a.unit}".strip()
        elif a.kind == "equations":
            out[name] = "; ".join(a.equations)
        else:
            out[name] = a.expr.replace("*x^2", "*x**2")
    return out


def submission_text(student: str, task: str, variant: str, answers: dict[str, str]) -> str:
    """Return the YAML text of an answer file."""
    lines = [f'id: "{student}"', f'task: "{task}"', f'variant: "{variant}"', "answers:"]
    lines += [f'  {name}: "{value}"' for name, value in answers.items()]
    return "\n".join(lines) + "\n"


def course_text(student: str, parts: list[tuple[str, str, dict[str, str]]]) -> str:
    """Return one file carrying several tasks: (task, variant, answers) each."""
    lines = [f'id: "{student}"', "tasks:"]
    for task, variant, answers in parts:
        lines += [f'  "{task}":', f'    variant: "{variant}"', "    answers:"]
        lines += [f'      {name}: "{value}"' for name, value in answers.items()]
    return "\n".join(lines) + "\n"


def mistaken_answers(key: AnswerKey) -> tuple[dict[str, str], str]:
    """Return answers wrong by one named mistake of the key, and the mistake's name."""
    answers = right_answers(key)
    for mistake, produced in sorted(key.mistakes.items()):
        for name, value in produced.items():
            a = key.answers[name]
            if isinstance(a, QuantityAnswer) and abs(value - a.value) > 0.03 * abs(a.value):
                answers[name] = f"{value:.4g} {a.unit}".strip()
                return answers, mistake
    for name, a in key.answers.items():
        if isinstance(a, EquationsAnswer) and a.mistakes:
            mistake, equations = sorted(a.mistakes.items())[0]
            answers[name] = "; ".join(equations)
            return answers, mistake
    slips = (*SYMBOLIC_BASES, "", "deg", "rad", "1/s")  # no cm/m slip in these units
    for name, a in key.answers.items():
        if isinstance(a, QuantityAnswer) and a.value and a.unit not in slips:
            answers[name] = f"{100 * a.value:.4g} {a.unit}"
            return answers, "cm-as-m"
    return _partly(key), "none (the task has no mistake model here)"


def _partly(key: AnswerKey) -> dict[str, str]:
    """The last quantity answer 10 % off (every answer kept where there is none)."""
    answers = right_answers(key)
    for a in reversed(key.answers.values()):
        if isinstance(a, QuantityAnswer):
            answers[a.name] = f"{1.1 * a.value:.4g} {a.unit}".strip()
            break
    return answers


def _misspelt(key: AnswerKey) -> dict[str, str]:
    """The first name in other case (matched), the second with a doubled letter ("did you mean")."""
    answers = right_answers(key)
    names = list(answers)
    out = {}
    for n, name in enumerate(names):
        if n == 0:
            out[name.swapcase()] = answers[name]
        elif n == 1:
            out[name + name[-1]] = answers[name]
        else:
            out[name] = answers[name]
    return out


def _path(folder: Path, i: int, a: Assignment) -> Path:
    if i == FOLDER_STUDENT:
        return folder / safe_name(a.id) / f"{a.task}.yaml"
    return folder / a.task / f"{safe_name(a.id)}.yaml"


def write_submissions(manifest: Manifest, folder: Path) -> list[str]:
    """Write the sample submissions into ``folder``; return what each (student, task) shows."""
    folder.mkdir(parents=True, exist_ok=True)
    order = list(dict.fromkeys(a.id for a in manifest.students))
    cases: list[str] = []
    one_file: list[tuple[str, str, dict[str, str]]] = []
    written: list[Path] = []
    for a in manifest.students:
        i, j = order.index(a.id), manifest.tasks.index(a.task)
        key = manifest.key_of(a)
        label = f"{a.id} task {a.task}"
        if i == ONE_FILE_STUDENT:
            one_file.append((a.task, a.variant, right_answers(key) if j else _partly(key)))
            cases.append(
                f"{label}: in one file with all tasks ({'right' if j else 'partly right'})"
            )
            continue
        case = CASES[(i + j) % len(CASES)]
        path = _path(folder, i, a)
        path.parent.mkdir(parents=True, exist_ok=True)
        answers = right_answers(key)
        sid, note = a.id, case
        if case == "nothing handed in":
            cases.append(f"{label}: {case}")
            continue
        if case == "malformed YAML":
            path.write_text(f'id: "{a.id}"\ntask: "{a.task}"\nvariant: [unclosed\n', "utf-8")
            written.append(path)
            cases.append(f"{label}: {case}")
            continue
        if case == "binary junk":
            path.write_bytes(bytes(range(256)) * 8)
            written.append(path)
            cases.append(f"{label}: {case}")
            continue
        if case == "partly right":
            answers = _partly(key)
        elif case == "a named mistake":
            answers, mistake = mistaken_answers(key)
            note = f"{case}: {mistake}"
        elif case == "a hostile expression":
            answers[next(iter(answers))] = "9**9**9**9"
        elif case == "an unknown student id":
            sid = "x99"
        elif case == "misspelt answer names":
            answers = _misspelt(key)
        elif case.startswith("a duplicate"):
            draft = folder / "drafts" / f"{safe_name(a.id)}-{a.task}.yaml"
            draft.parent.mkdir(parents=True, exist_ok=True)
            draft.write_text(submission_text(a.id, a.task, a.variant, _partly(key)), "utf-8")
            os.utime(draft, (DRAFT_TIME, DRAFT_TIME))
        path.write_text(submission_text(sid, a.task, a.variant, answers), encoding="utf-8")
        written.append(path)
        cases.append(f"{label}: {note}")
    if one_file:
        sid = order[ONE_FILE_STUDENT]
        path = folder / f"{safe_name(sid)}-all-tasks.yaml"
        path.write_text(course_text(sid, one_file), encoding="utf-8")
        written.append(path)
    for path in written:  # fixed times: the draft is older, whatever the clock says
        os.utime(path, (FINAL_TIME, FINAL_TIME))
    return cases


def run_demo(out: Path, *, echo: Callable[[str], None] = print) -> str:
    """Run the whole course in ``out`` (emptied first); return where everything is."""
    prepare(out)
    echo(f"1/3 generating sheets for {ROSTER.name} (tasks {', '.join(TASKS)}, seed {SEED})")
    assignment = out / "class"
    manifest = generate(TASKS, ROSTER, assignment, seed=SEED)
    echo("2/3 writing sample submissions")
    submissions = out / "submissions"
    cases = write_submissions(manifest, submissions)
    echo("3/3 grading the submissions folder")
    results = out / "results"
    result = grade_folder(submissions, manifest, results)
    counts = ", ".join(f"{k}: {v}" for k, v in sorted(result.counts.items()))
    return "\n".join([
        "", "Sample submissions:", *(f"  {c}" for c in cases), "",
        f"Graded {len(result.files)} file rows and {result.counts['missing']} missing ({counts}).",
        f"  report:      {results / 'report.html'}",
        f"  gradebooks:  {results / 'gradebook.csv'} (per task: gradebook-<task>.csv; "
        "Moodle: moodle.csv)",
        f"  feedback:    {results / 'feedback'}",
        f"  summary:     {results / 'summary.md'}",
        f"  sheets:      {assignment / 'sheets'}",
        f"  answer key:  {assignment / 'key.html'}",
        f"  manifest:    {assignment / 'manifest.json'}",
    ])  # fmt: skip


def prepare(out: Path) -> None:
    """Empty ``out`` for the demo; refuse a folder the demo did not make."""
    marker = out / ".dynagrade-demo"
    if out.exists():
        if not marker.exists() and any(out.iterdir()):
            raise ValueError(
                f"{out}: exists and is not a dynagrade demo folder; choose another --out"
            )
        shutil.rmtree(out)
    out.mkdir(parents=True)
    marker.write_text("made by `dynagrade demo`; the whole folder is replaced on the next run\n")
