"""A class folder is a course: six tasks in one folder, any submission layout, every gradebook row.

Key building is slow, so the class is built once per session (three students, all six tasks,
the last one added to the existing folder) and graded in every layout.
"""

from __future__ import annotations

import csv
import io
import json
import os
import shutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest

from dynagrade.batch import BatchResult, grade_folder
from dynagrade.demo import course_text, right_answers, submission_text
from dynagrade.generate import generate
from dynagrade.manifest import Assignment, Manifest, load_manifest
from dynagrade.models import AnswerKey, QuantityAnswer

FIRST = ["8.1", "8.2", "8.4", "8.5", "8.6"]
ADDED = "8.3"
TASKS = [*FIRST, ADDED]
ROSTER = (
    "id,name,email\n"
    "s01,Ann Adams,ann@example.org\n"
    "s02,Оля Коваль,olia@example.org\n"
    "s03,=Cid Clark,\n"  # a name a spreadsheet would run as a formula
)


@dataclass(frozen=True)
class Course:
    root: Path
    roster: Path
    folder: Path
    manifest: Manifest
    before: str  # manifest.json before ADDED was added
    before_files: dict[str, tuple[bytes, int]]  # sheets, templates, figures of FIRST


def _files(folder: Path) -> dict[str, tuple[bytes, int]]:
    out = {}
    for sub in ("sheets", "answers", "figures"):
        for path in sorted((folder / sub).rglob("*")):
            if path.is_file():
                out[path.relative_to(folder).as_posix()] = (
                    path.read_bytes(),
                    path.stat().st_mtime_ns,
                )
    return out


@pytest.fixture(scope="session")
def course(tmp_path_factory: pytest.TempPathFactory) -> Course:
    root = tmp_path_factory.mktemp("course")
    roster = root / "roster.csv"
    roster.write_text(ROSTER, encoding="utf-8")
    folder = root / "class"
    generate(FIRST, roster, folder, seed=5)
    before = (folder / "manifest.json").read_text(encoding="utf-8")
    before_files = _files(folder)
    manifest = generate([ADDED], roster, folder, seed=5)
    return Course(root, roster, folder, manifest, before, before_files)


# --------------------------------------------------------------------------- generate


def _blocks(entries: object, indent: str) -> list[str]:
    """The JSON text of each entry as dump_manifest writes it at that depth."""
    items = entries.items() if isinstance(entries, dict) else enumerate(entries)  # type: ignore[attr-defined]
    out = []
    for name, value in items:
        text = json.dumps(value, indent=2, sort_keys=True, ensure_ascii=False)
        text = text.replace("\n", "\n" + indent)
        out.append(f'"{name}": {text}' if isinstance(name, str) else text)
    return out


def test_adding_a_task_keeps_earlier_entries_byte_for_byte(course: Course) -> None:
    after = (course.folder / "manifest.json").read_text(encoding="utf-8")
    old = json.loads(course.before)
    assert old["tasks"] == FIRST and json.loads(after)["tasks"] == TASKS
    blocks = _blocks(old["keys"], "    ") + _blocks(old["students"], "    ")
    assert len(blocks) == len(old["keys"]) + 3 * len(FIRST)
    for block in blocks:
        assert block in course.before  # the block really is the file's text ...
        assert block in after  # ... and it is still there, unchanged
    assert len(course.manifest.students) == 3 * len(TASKS)
    assert {a.task for a in course.manifest.students} == set(TASKS)
    assert _files(course.folder).items() >= course.before_files.items()  # not even rewritten
    assert (course.folder / "answers" / ADDED / "s01.yaml").is_file()


def test_the_key_opens_with_an_overview(course: Course) -> None:
    html = (course.folder / "key.html").read_text(encoding="utf-8")
    table = html[html.index('<table class="overview">') : html.index("</table>")]
    assert html.index('id="overview"') < html.index('id="key-1"')
    rows = table.count("<tr>") - 1
    assert rows == len(course.manifest.keys)  # one row per task and variant in use
    for a in course.manifest.students:
        assert f"{a.id})" in table
    md = (course.folder / "key.md").read_text(encoding="utf-8")
    assert "## Overview" in md and md.index("## Overview") < md.index("## Task")


def test_changing_what_was_handed_out_is_refused(course: Course, tmp_path: Path) -> None:
    swapped = tmp_path / "swapped.csv"
    lines = ROSTER.splitlines()
    swapped.write_text("\n".join([lines[0], lines[2], lines[1], lines[3]]) + "\n", "utf-8")
    copy = tmp_path / "class"
    shutil.copytree(course.folder, copy)
    before = (copy / "manifest.json").read_bytes()
    variants = {(a.id, a.task): a.variant for a in course.manifest.students}
    with pytest.raises(ValueError, match="would change what was already handed out") as info:
        generate([ADDED], swapped, copy, seed=5)
    if variants[("s01", ADDED)] != variants[("s02", ADDED)]:
        assert f"s02 task {ADDED}: variant {variants[('s02', ADDED)]} ->" in str(info.value)
    with pytest.raises(ValueError, match=r"the seed: 5 -> 6.*--force"):
        generate([ADDED], course.roster, copy, seed=6)
    assert (copy / "manifest.json").read_bytes() == before  # nothing written


def test_force_changes_it(tmp_path: Path) -> None:
    roster = tmp_path / "r.csv"
    roster.write_text("id,name\na,A\nb,B\n", encoding="utf-8")
    first = generate([ADDED], roster, tmp_path / "c", seed=1)
    roster.write_text("id,name\nb,B\na,A\n", encoding="utf-8")
    moved = generate([ADDED], roster, tmp_path / "c", seed=1, force=True)
    old = {a.id: a.variant for a in first.students}
    new = {a.id: a.variant for a in moved.students}
    assert new == {"a": old["b"], "b": old["a"]}
    assert set(moved.keys) == {f"{ADDED}/{v}" for v in new.values()}


# --------------------------------------------------------------------------- what each student writes


def _partly(key: AnswerKey) -> tuple[dict[str, str], str | None]:
    """Right answers except the last quantity, 10 % off; return the answers and that name."""
    answers = right_answers(key)
    for a in reversed(key.answers.values()):
        if isinstance(a, QuantityAnswer):
            answers[a.name] = f"{1.1 * a.value:.4g} {a.unit}".strip()
            return answers, a.name
    return answers, None


def _plan(a: Assignment, key: AnswerKey) -> tuple[dict[str, str], set[str]]:
    """What a student writes for a task, and which answers are wrong: s01 is right, s02 partly."""
    if a.id == "s02":
        answers, wrong = _partly(key)
        return answers, {wrong} if wrong else set()
    return right_answers(key), set()


Layout = Callable[[Path, Manifest], None]


def _by_task(folder: Path, m: Manifest) -> None:
    for a in m.students:
        if a.id != "s03":  # s03 hands in nothing: every task missing
            path = folder / "answers" / a.task / f"{a.id}.yaml"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(submission_text(a.id, a.task, a.variant, _plan(a, _key(m, a))[0]))


def _flat(folder: Path, m: Manifest) -> None:
    folder.mkdir(parents=True)
    for n, a in enumerate(m.students):
        if a.id != "s03":  # names that say nothing: the content decides
            (folder / f"upload-{n:02d}.yml").write_text(
                submission_text(a.id, a.task, a.variant, _plan(a, _key(m, a))[0])
            )


def _per_student(folder: Path, m: Manifest) -> None:
    for a in m.students:
        if a.id != "s03":
            path = folder / a.id / f"{a.task}.yaml"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(submission_text(a.id, a.task, a.variant, _plan(a, _key(m, a))[0]))


def _one_file(folder: Path, m: Manifest) -> None:
    folder.mkdir(parents=True)
    for sid in ("s01", "s02"):
        own = [a for a in m.students if a.id == sid]
        parts = [(a.task, a.variant, _plan(a, _key(m, a))[0]) for a in own]
        (folder / f"{sid}.yaml").write_text(course_text(sid, parts))


def _key(m: Manifest, a: Assignment) -> AnswerKey:
    return m.key_of(a)


LAYOUTS = {"by-task": _by_task, "flat": _flat, "per-student": _per_student, "one-file": _one_file}


@pytest.fixture(scope="session", params=sorted(LAYOUTS))
def graded(request: pytest.FixtureRequest, course: Course) -> tuple[Path, BatchResult]:
    layout = request.param
    folder = course.root / f"in-{layout}"
    if not folder.exists():
        LAYOUTS[layout](folder, course.manifest)
    out = course.root / f"out-{layout}"
    return out, grade_folder(folder, course.manifest, out, excel=layout == "flat")


def _read(path: Path, *, excel: bool) -> list[dict[str, str]]:
    data = path.read_bytes()
    assert data.startswith(b"\xef\xbb\xbf") == excel
    text = data.decode("utf-8-sig")
    return list(csv.DictReader(io.StringIO(text), delimiter=";" if excel else ","))


def _num(text: str, excel: bool) -> float:
    if excel:
        assert "." not in text
        text = text.replace(",", ".")
    return float(text)


def test_every_row_of_every_task_gradebook(
    course: Course, graded: tuple[Path, BatchResult]
) -> None:
    out, result = graded
    excel = out.name == "out-flat"
    m = course.manifest
    assert result.counts["missing"] == len(TASKS) and result.counts["rejected"] == 0
    assert result.counts["graded"] == 2 * len(TASKS) and result.counts["duplicate"] == 0
    for task in TASKS:
        rows = _read(out / f"gradebook-{task}.csv", excel=excel)
        own = [a for a in m.students if a.task == task]
        assert [r["id"] for r in rows] == [a.id for a in own]  # one row per student, in order
        sheet_names = list(dict.fromkeys(n for a in own for n in a.answers))
        header = list(rows[0])
        assert header[8:-2] == [c for n in sheet_names for c in (n, f"{n} verdict", f"{n} points")]
        assert header[-2:] == ["reason", "copy check"]
        for a, row in zip(own, rows, strict=True):
            key = _key(m, a)
            assert (row["name"], row["variant"]) == (
                "'" + a.name if a.name.startswith("=") else a.name,
                a.variant,
            )
            if a.id == "s03":
                assert row["status"] == "missing" and row["file"] == "" and row["score"] == ""
                continue
            written, wrong = _plan(a, key)
            weights = {n: ans.weight for n, ans in key.answers.items()}
            assert row["status"] == "graded" and row["file"]
            for name in sheet_names:
                if name not in key.answers:
                    assert row[name] == row[f"{name} verdict"] == row[f"{name} points"] == ""
                    continue
                text = " ".join(written[name].split())
                text = "'" + text if text.startswith(("-", "=", "+", "@")) else text
                shown = row[name]  # a long answer is shown cut, as the grader records it
                assert text.startswith(shown.rstrip()) and len(shown) >= min(len(text), 60)
                assert row[f"{name} verdict"] == ("wrong" if name in wrong else "correct")
                points = 0.0 if name in wrong else weights[name]
                assert _num(row[f"{name} points"], excel) == pytest.approx(points)
            best = sum(weights.values())
            score = best - sum(weights[n] for n in wrong)
            assert _num(row["score"], excel) == pytest.approx(score)
            assert _num(row["max"], excel) == pytest.approx(best)
            assert _num(row["percent"], excel) == pytest.approx(100 * score / best, abs=0.05)


def test_every_row_of_the_course_gradebook(
    course: Course, graded: tuple[Path, BatchResult]
) -> None:
    out, _ = graded
    excel = out.name == "out-flat"
    m = course.manifest
    rows = _read(out / "gradebook.csv", excel=excel)
    assert [r["id"] for r in rows] == ["s01", "s02", "s03"]
    assert rows[1]["name"] == "Оля Коваль" and rows[1]["email"] == "olia@example.org"
    for row in rows:
        total = best_total = 0.0
        for a in (a for a in m.students if a.id == row["id"]):
            key = _key(m, a)
            weights = {n: ans.weight for n, ans in key.answers.items()}
            best = sum(weights.values())
            best_total += best
            assert _num(row[f"{a.task} max"], excel) == pytest.approx(best)
            if a.id == "s03":
                assert row[f"{a.task} score"] == row[f"{a.task} %"] == ""
                continue
            score = best - sum(weights[n] for n in _plan(a, key)[1])
            total += score
            assert _num(row[f"{a.task} score"], excel) == pytest.approx(score)
            assert _num(row[f"{a.task} %"], excel) == pytest.approx(100 * score / best, abs=0.05)
        assert _num(row["total"], excel) == pytest.approx(total)
        assert _num(row["total max"], excel) == pytest.approx(best_total)
        assert _num(row["total %"], excel) == pytest.approx(100 * total / best_total, abs=0.05)
    assert rows[2]["notes"] == "; ".join(f"{t}: missing" for t in TASKS)


def test_moodle_csv_reads_back(course: Course, graded: tuple[Path, BatchResult]) -> None:
    out, _ = graded
    text = (out / "moodle.csv").read_text(encoding="utf-8")
    assert not text.startswith("\ufeff")
    rows = list(csv.reader(io.StringIO(text)))
    assert rows[0] == ["ID number", "Email address", *(f"Task {t}" for t in TASKS)]
    course_rows = _read(out / "gradebook.csv", excel=out.name == "out-flat")
    assert [r[:2] for r in rows[1:]] == [
        ["s01", "ann@example.org"], ["s02", "olia@example.org"], ["s03", ""]
    ]  # fmt: skip
    for row, book in zip(rows[1:], course_rows, strict=True):
        for task, cell in zip(TASKS, row[2:], strict=True):
            assert cell == book[f"{task} %"].replace(",", ".")
            if cell:
                assert 0 <= float(cell) <= 100


def test_feedback_for_each_student_who_sent_a_file(graded: tuple[Path, BatchResult]) -> None:
    out, _ = graded
    assert sorted(p.name for p in (out / "feedback").iterdir()) == ["s01.md", "s02.md"]
    text = (out / "feedback" / "s02.md").read_text(encoding="utf-8")
    for task in TASKS:
        assert f"## Task {task}," in text
    assert "wrong" in text


def test_outputs_follow_the_umask(course: Course, tmp_path: Path) -> None:
    folder = tmp_path / "in"
    _by_task(folder, course.manifest)
    old = os.umask(0o022)
    try:
        grade_folder(folder, course.manifest, tmp_path / "shared")
        generate(["8.3"], course.roster, tmp_path / "class", seed=5)
        os.umask(0o077)
        grade_folder(folder, course.manifest, tmp_path / "private")
    finally:
        os.umask(old)
    for out, mode in ((tmp_path / "shared", 0o644), (tmp_path / "class", 0o644),
                      (tmp_path / "private", 0o600)):  # fmt: skip
        files = [p for p in out.rglob("*") if p.is_file()]
        assert files and {p.stat().st_mode & 0o777 for p in files} == {mode}, out
    assert not [p for p in tmp_path.rglob("*.tmp")]


def test_a_manifest_from_a_folder_is_the_one_written(course: Course) -> None:
    assert load_manifest(course.folder / "manifest.json") == course.manifest


def test_an_untouched_template_is_graded_not_refused(course: Course) -> None:
    from dynagrade.batch import grade_file_tasks

    for task in TASKS:
        (grade,) = grade_file_tasks(course.folder / "answers" / task / "s02.yaml", course.manifest)
        assert grade.status == "graded", grade.reason
        assert grade.score == 0 and {v.status for v in grade.verdicts} == {"missing"}


def test_new_students_get_the_tasks_named_and_a_rerun_changes_nothing(tmp_path: Path) -> None:
    roster = tmp_path / "r.csv"
    roster.write_text("id,name\na,A\nb,B\n", encoding="utf-8")
    folder = tmp_path / "c"
    first = generate([ADDED], roster, folder, seed=3)
    text = (folder / "manifest.json").read_bytes()
    sheets = _files(folder)
    assert generate([ADDED], roster, folder, seed=3) == first  # a re-run: same manifest ...
    assert (folder / "manifest.json").read_bytes() == text
    assert _files(folder) == sheets  # ... and no sheet rewritten
    roster.write_text("id,name\na,A\nb,B\nc,C\n", encoding="utf-8")
    grown = generate([ADDED], roster, folder, seed=3)
    assert grown.students[:2] == first.students and grown.students[2].id == "c"
    assert (folder / "answers" / ADDED / "c.yaml").is_file()
    assert _files(folder).items() >= sheets.items()


def test_the_key_lists_answers_in_the_sheets_order(course: Course) -> None:
    """Keys come back from manifest.json sorted by name; the key shows them as the sheet asks."""
    from dynagrade.sheets import _md, key_rows

    md = (course.folder / "key.md").read_text(encoding="utf-8")
    overview = md[md.index("## Overview") : md.index("\n\n## Task")]
    assert any(
        list(_key(course.manifest, a).answers) != list(a.answers) for a in course.manifest.students
    )
    for a in course.manifest.students:
        key = _key(course.manifest, a)
        symbol = {n: _md(r.symbol) for n, r in zip(key.answers, key_rows(key), strict=True)}
        line = next(x for x in overview.splitlines() if x.startswith(f"| {a.task} | {a.variant} |"))
        places = [
            line.index(f" {symbol[n]} = ") if n != a.answers[0] else line.index(f"| {symbol[n]} = ")
            for n in a.answers
        ]
        assert places == sorted(places), (a.task, a.variant, line)
