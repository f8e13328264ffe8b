"""The bundled example class: generate its sheets, write sample submissions, grade them.

The sample submissions cover what a real class hands in: right answers (some in other units),
partly right, wrong by a classic mistake (g = 10), malformed YAML, binary junk, an unknown
student, a hostile expression, and a student who handed in nothing.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

from dynagrade.batch import grade_folder
from dynagrade.generate import generate, safe_name
from dynagrade.manifest import Manifest
from dynagrade.models import AnswerKey

ROSTER = Path(__file__).with_name("demo_roster.csv")
TASKS = ["8.1"]
SEED = 2012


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


def write_submissions(manifest: Manifest, folder: Path) -> list[str]:
    """Write one sample submission per kind of case; return what each file shows."""
    folder.mkdir(parents=True, exist_ok=True)
    cases: list[str] = []
    for i, s in enumerate(manifest.students):
        key = manifest.key_for(s.task, s.variant)
        answers = right_answers(key)
        path = folder / f"{safe_name(s.id)}.yaml"
        kind = i % 10
        if kind == 9:
            cases.append(f"{s.id}: nothing handed in")
            continue
        if kind == 1:  # partly right: the last answer is off by 10 %
            last = next(reversed(key.answers.values()))
            if last.kind == "quantity":
                answers[last.name] = f"{1.1 * last.value:.4g} {last.unit}".strip()
            cases.append(f"{s.id}: partly right")
        elif kind == 2:  # the g = 10 mistake where it changes the answers
            for name, value in key.mistakes.get("g=10", {}).items():
                answers[name] = f"{value:.4g} {key.answers[name].unit}".strip()  # type: ignore[union-attr]
            cases.append(f"{s.id}: used g = 10 m/s²")
        elif kind == 3:
            path.write_text("id: [unclosed\nanswers: {\n", encoding="utf-8")
            cases.append(f"{s.id}: malformed YAML")
            continue
        elif kind == 4:
            path.with_suffix(".yaml").write_bytes(bytes(range(256)) * 8)
            cases.append(f"{s.id}: binary junk")
            continue
        elif kind == 5:
            name = next(iter(answers))
            answers[name] = "9**9**9**9"
            cases.append(f"{s.id}: a hostile expression")
        elif kind == 6:
            path.write_text(submission_text("x99", s.task, s.variant, answers), encoding="utf-8")
            cases.append(f"{s.id}: wrote an id that is on no roster")
            continue
        else:
            cases.append(f"{s.id}: right")
        path.write_text(submission_text(s.id, s.task, s.variant, answers), encoding="utf-8")
    return cases


def run_demo(out: Path, *, echo: Callable[[str], None] = print) -> str:
    """Run the whole job in ``out`` (emptied first); return where everything is."""
    marker = out / ".dynagrade-demo"
    if out.exists():
        if not marker.exists() and any(out.iterdir()):
            raise ValueError(
                f"{out}: exists and is not a dynagrade demo folder; choose another --out"
            )
        shutil.rmtree(out)
    out.mkdir(parents=True)
    marker.write_text("made by `dynagrade demo`; the whole folder is replaced on the next run\n")
    echo(f"1/3 generating sheets for {ROSTER.name} (tasks {', '.join(TASKS)}, seed {SEED})")
    assignment = out / "assignment"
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
        f"Graded {len(result.rows)} rows ({counts}).",
        f"  sheets:      {assignment / 'sheets'}",
        f"  answer key:  {assignment / 'key.html'}",
        f"  manifest:    {assignment / 'manifest.json'}",
        f"  gradebook:   {results / 'gradebook.csv'}",
        f"  feedback:    {results / 'feedback'}",
        f"  summary:     {results / 'summary.md'}",
    ])  # fmt: skip
