"""Copy detection: wrong answers that equal another student's key are shown to the instructor only.

The rule is :mod:`dynagrade.copies`'s docstring; every row of :data:`CASES` is one student's file
and what the instructor must (or must not) be told about it.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

import pytest

from dynagrade.batch import BatchResult, grade_file, grade_folder
from dynagrade.copies import CopyIndex, CopyMatch
from dynagrade.manifest import Assignment, Manifest
from dynagrade.models import (
    Answer,
    AnswerKey,
    EquationsAnswer,
    ExpressionAnswer,
    QuantityAnswer,
    Tolerance,
)

# Task 8.1, variants 1-6: tau (s), h (m) and the path y(x) = A x^2 on 0..2 m.
TAU = {1: 1.3, 2: 1.6, 3: 1.9, 4: 2.2, 5: 2.5, 6: 2.8}
H = {1: 0.7, 2: 0.9, 3: 1.1, 4: 1.3, 5: 1.5, 6: 1.7}
A = {1: 0.1, 2: 0.2, 3: 0.3, 4: 0.4, 5: 0.5, 6: 0.6}
G10 = {5: {"tau": TAU[1]}}  # variant 5's g = 10 mistake happens to give variant 1's tau
# Task 8.3, one answer P (N): three variants share 100 N, variant 6 is 0.13 % from variant 5.
P = {1: 120.0, 2: 100.0, 3: 100.0, 4: 100.0, 5: 150.0, 6: 150.2}
P_TOLERANCE = {6: Tolerance(rel=0.002)}

VARIANTS_81 = {"s1": 1, "s2": 2, "s3": 3, "s4": 4, "s5": 5, "s6": 6, "s7": 6}
VARIANTS_83 = {"s1": 1, "s2": 2, "s3": 3, "s4": 4, "s5": 5, "s6": 6}


def _key81(v: int) -> AnswerKey:
    answers: dict[str, Answer] = {
        "tau": QuantityAnswer(name="tau", label="τ", value=TAU[v], unit="s", display_unit="s"),
        "h": QuantityAnswer(name="h", label="h", value=H[v], unit="m", display_unit="m"),
        "y": ExpressionAnswer(
            name="y", label="y(x)", expr=f"{A[v]}*x^2", variable="x", unit="m", domain=(0, 2)
        ),
    }
    return AnswerKey(
        task="8.1",
        variant=str(v),
        scene_hash=f"s{v}",
        method="test",
        answers=answers,
        mistakes={"g=10": G10.get(v, {})},
    )


def _key83(v: int) -> AnswerKey:
    tol = P_TOLERANCE.get(v, Tolerance())
    answer = QuantityAnswer(
        name="P", label="P", value=P[v], unit="N", display_unit="N", tolerance=tol
    )
    return AnswerKey(
        task="8.3", variant=str(v), scene_hash=f"p{v}", method="test", answers={"P": answer}
    )


def _manifest() -> Manifest:
    students = [
        Assignment(
            id=sid,
            name=f"Student {sid}",
            task=task,
            variant=str(v),
            sheet=f"{sid}.md",
            answer_template=f"{sid}.yaml",
            answers=names,
        )
        for task, variants, names in (
            ("8.1", VARIANTS_81, ("tau", "h", "y")),
            ("8.3", VARIANTS_83, ("P",)),
        )
        for sid, v in variants.items()
    ]
    keys = {f"8.1/{v}": _key81(v) for v in TAU} | {f"8.3/{v}": _key83(v) for v in P}
    return Manifest(
        dynagrade="test", seed=1, tasks=("8.1", "8.3"), students=tuple(students), keys=keys
    )


def _right81(v: int) -> dict[str, str]:
    return {"tau": f"{TAU[v]} s", "h": f"{H[v]} m", "y": f"{A[v]}*x^2"}


# (file, student, task, answers, the matches the instructor is told: (variant, students, answers))
CASES = [
    # s1 and s2 swapped their files: both reported, each naming the other
    ("s1-81.yaml", "s1", "8.1", _right81(2), [("2", ("s2",), ("tau", "h", "y"))]),
    ("s2-81.yaml", "s2", "8.1", _right81(1), [("1", ("s1",), ("tau", "h", "y"))]),
    # one coincident number is weak evidence: not reported
    ("s3-81.yaml", "s3", "8.1", {**_right81(3), "tau": f"{TAU[4]} s"}, []),
    # two answers of variant 6, held by s6 and s7: both named, 2 of 3 said
    (
        "s4-81.yaml",
        "s4",
        "8.1",
        {**_right81(4), "tau": f"{TAU[6]} s", "h": f"{H[6]} m"},
        [("6", ("s6", "s7"), ("tau", "h"))],
    ),
    # tau is explained by the student's own g = 10 mistake: only h is left, one answer
    ("s5-81.yaml", "s5", "8.1", {**_right81(5), "tau": f"{TAU[1]} s", "h": f"{H[1]} m"}, []),
    # all right, and wrong values that match no key
    ("s6-81.yaml", "s6", "8.1", _right81(6), []),
    ("s7-81.yaml", "s7", "8.1", {"tau": "9.9 s", "h": "0.01 m", "y": "7*x"}, []),
    # one-answer task: 100 N is the key of three other variants, a common value: not reported
    ("s1-83.yaml", "s1", "8.3", {"P": "100 N"}, []),
    # one-answer task: its only answer is variant 1's key
    ("s5-83.yaml", "s5", "8.3", {"P": "120 N"}, [("1", ("s1",), ("P",))]),
    # 151.4 N passes variant 5's 1 %, but variant 5's 150 N is within this key's own 0.2 %
    ("s6-83.yaml", "s6", "8.3", {"P": "151.4 N"}, []),
]


def _text(sid: str, task: str, answers: dict[str, str]) -> str:
    variant = (VARIANTS_81 if task == "8.1" else VARIANTS_83)[sid]
    lines = [f'id: "{sid}"', f'task: "{task}"', f"variant: {variant}", "answers:"]
    return "\n".join([*lines, *(f'  {n}: "{v}"' for n, v in answers.items())]) + "\n"


@pytest.fixture(scope="module")
def graded(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, BatchResult]:
    root = tmp_path_factory.mktemp("copies")
    folder = root / "submissions"
    folder.mkdir()
    for file, sid, task, answers, _ in CASES:
        (folder / file).write_text(_text(sid, task, answers), encoding="utf-8")
    out = root / "out"
    return folder, out, grade_folder(folder, _manifest(), out)


@pytest.mark.parametrize(("file", "sid", "task", "answers", "expected"), CASES)
def test_what_the_instructor_is_told(
    graded: tuple[Path, Path, BatchResult],
    file: str,
    sid: str,
    task: str,
    answers: dict[str, str],
    expected: list[tuple[str, tuple[str, ...], tuple[str, ...]]],
) -> None:
    row = graded[2].row_for(file)
    assert row.status == "graded" and row.roster and (row.id, row.task) == (sid, task)
    assert [(m.variant, m.students, m.answers) for m in row.copies] == expected
    for match in row.copies:
        assert match.asked == len(answers)


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_grades_are_what_they_are_without_detection(
    graded: tuple[Path, Path, BatchResult], case: tuple
) -> None:
    folder, _, result = graded
    file = case[0]
    assert result.row_for(file).grade == grade_file(folder / file, _manifest(), file=file)


def test_the_swapped_pair_is_graded_wrong(graded: tuple[Path, Path, BatchResult]) -> None:
    for file in ("s1-81.yaml", "s2-81.yaml"):
        grade = graded[2].row_for(file).grade
        assert grade is not None and grade.score == 0.0
        assert [v.status for v in grade.verdicts] == ["wrong"] * 3


def test_feedback_never_mentions_it(graded: tuple[Path, Path, BatchResult]) -> None:
    out = graded[1]
    texts = {p.stem: p.read_text(encoding="utf-8") for p in (out / "feedback").glob("*.md")}
    assert set(texts) == {f"s{n}" for n in range(1, 8)}
    for sid, text in texts.items():
        others = [f"s{n}" for n in range(1, 8) if f"s{n}" != sid]
        assert not any(f"({other})" in text or f" {other}" in text for other in others), sid
        assert "key of" not in text and "copy" not in text.lower()
        assert "match the key" not in text and "another student" not in text


def test_the_gradebook_column(graded: tuple[Path, Path, BatchResult]) -> None:
    out = graded[1]
    for task in ("8.1", "8.3"):
        rows = list(csv.DictReader(io.StringIO((out / f"gradebook-{task}.csv").read_text())))
        told = {r["id"]: r["copy check"] for r in rows}
        expected = {sid: "" for sid in (VARIANTS_81 if task == "8.1" else VARIANTS_83)}
        for file, sid, t, _, matches in CASES:
            if t == task and matches:
                expected[sid] = "; ".join(m.describe() for m in graded[2].row_for(file).copies)
        assert told == expected
    rows = list(csv.DictReader(io.StringIO((out / "gradebook-8.1.csv").read_text())))
    cell = {r["id"]: r["copy check"] for r in rows}
    assert cell["s1"] == "tau, h, y (3 of 3 answers) match the key of s2's variant 2"
    assert cell["s4"] == "tau, h (2 of 3 answers) match the key of variant 6 (s6, s7)"
    moodle = (out / "moodle.csv").read_text() + (out / "gradebook.csv").read_text()
    assert "key of" not in moodle


def test_the_instructor_reports(graded: tuple[Path, Path, BatchResult]) -> None:
    out = graded[1]
    summary = (out / "summary.md").read_text(encoding="utf-8")
    section = summary.split("## Answers that match another student's key")[1].split("\n## ")[0]
    lines = [line for line in section.splitlines() if line.startswith("- ")]
    assert len(lines) == 4
    assert any(line.startswith("- s1 (") and "s2's variant 2" in line for line in lines)
    assert any(line.startswith("- s2 (") and "s1's variant 1" in line for line in lines)
    assert any(
        line.startswith("- s5 (") and "task 8.3" in line and "P (1 of 1" in line for line in lines
    )
    html = (out / "report.html").read_text(encoding="utf-8")
    table = html.split('id="copies-8.1"')[1].split("</table>")[0]
    assert table.count("<tr data-row=") == 3
    assert 'data-row="s1"' in table and "s2&#39;s variant 2" in table
    table83 = html.split('id="copies-8.3"')[1].split("</table>")[0]
    assert table83.count("<tr data-row=") == 1 and "s1&#39;s variant 1" in table83


def test_no_copies_no_rows(tmp_path: Path) -> None:
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "s6.yaml").write_text(_text("s6", "8.1", _right81(6)), encoding="utf-8")
    grade_folder(folder, _manifest(), tmp_path / "out")
    html = (tmp_path / "out" / "report.html").read_text(encoding="utf-8")
    assert 'id="copies-8.1"' not in html and "none found" in html
    summary = (tmp_path / "out" / "summary.md").read_text(encoding="utf-8")
    section = summary.split("## Answers that match another student's key")[1].split("\n## ")[0]
    assert section.rstrip().endswith("\nnone")


def test_students_are_grouped_by_key() -> None:
    index = CopyIndex(_manifest())
    assert {g[1]: s for g, s in index.tasks["8.1"].groups.items()}["6"] == ["s6", "s7"]
    assert len(index.tasks["8.1"].groups) == 6 and len(index.tasks["8.3"].groups) == 6


@pytest.mark.parametrize(
    ("match", "said"),
    [
        (
            CopyMatch("2", ("s2",), ("tau", "h"), 3),
            "tau, h (2 of 3 answers) match the key of s2's variant 2",
        ),
        (
            CopyMatch("6", ("s6", "s7"), ("P",), 1),
            "P (1 of 1 answers) match the key of variant 6 (s6, s7)",
        ),
        (
            CopyMatch("6", ("a", "b", "c", "d", "e"), ("x", "y"), 2),
            "x, y (2 of 2 answers) match the key of variant 6 (a, b, c and 2 others)",
        ),
    ],
)
def test_describe(match: CopyMatch, said: str) -> None:
    assert match.describe() == said


def _fresh_manifest(students: int) -> Manifest:
    """A class in which every student has a key of their own (as fresh data sets give)."""
    keys = {}
    entries = []
    for n in range(students):
        a = 0.5 + 0.003 * n  # within 1 % of each other only for neighbours
        answers: dict[str, Answer] = {
            "tau": QuantityAnswer(
                name="tau",
                label="τ",
                value=1 + 0.01 * n,
                unit="s",
                display_unit="s",
                tolerance=Tolerance(rel=0.001),
            ),
            "y": ExpressionAnswer(
                name="y",
                label="y(x)",
                expr=f"{a}*x^2",
                variable="x",
                unit="m",
                domain=(0, 1 + 0.001 * n),
                tolerance=Tolerance(rel=0.001),
            ),
        }
        keys[f"8.1/{n + 1}"] = AnswerKey(
            task="8.1", variant=str(n + 1), scene_hash=f"f{n}", method="test", answers=answers
        )
        entries.append(
            Assignment(
                id=f"f{n}",
                name=f"F {n}",
                task="8.1",
                variant=str(n + 1),
                sheet="-",
                answer_template="-",
                answers=("tau", "y"),
            )
        )
    return Manifest(dynagrade="test", seed=1, tasks=("8.1",), students=tuple(entries), keys=keys)


def test_a_key_per_student_costs_a_few_full_comparisons(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import dynagrade.copies as copies

    manifest = _fresh_manifest(300)
    full: list[object] = []
    real = copies.expression_matches

    def counted(prepared: copies.PreparedExpression, student: object) -> bool:
        full.append(prepared)
        return real(prepared, student)  # type: ignore[arg-type]

    monkeypatch.setattr(copies, "expression_matches", counted)
    folder = tmp_path / "in"
    folder.mkdir()
    key = manifest.keys["8.1/201"]
    copied = {"tau": f"{key.answers['tau'].value} s", "y": key.answers["y"].expr}  # type: ignore[union-attr]
    lines = ['id: "f7"', 'task: "8.1"', "variant: 8", "answers:"]
    text = "\n".join([*lines, *(f'  {n}: "{v}"' for n, v in copied.items())]) + "\n"
    (folder / "f7.yaml").write_text(text, encoding="utf-8")
    result = grade_folder(folder, manifest, tmp_path / "out")
    [match] = result.row_for("f7.yaml").copies
    assert (match.variant, match.students, match.answers) == ("201", ("f200",), ("tau", "y"))
    # the probe leaves the copied key and its neighbours, not 300 full comparisons
    assert 1 <= len(full) <= 6


def _spring(v: int, equation: str) -> AnswerKey:
    answer = EquationsAnswer(
        name="eq",
        label="x''",
        equations=(equation,),
        coordinates=("x",),
        parameters={"m": (1, 2)},
        state_ranges={"x": (-0.1, 0.1), "x'": (-1, 1)},
    )
    return AnswerKey(
        task="8.5", variant=str(v), scene_hash=f"e{v}", method="test", answers={"eq": answer}
    )


@pytest.mark.parametrize(
    ("student", "written", "expected"),
    [
        (1, "m*x'' + 30*x = 0", [("2", ("e2",))]),  # variant 2's system
        (1, "x'' = -30*x/m", [("2", ("e2",))]),  # the same, solved for x''
        (2, "m*x'' + 10*x = 0", [("1", ("e1",)), ("3", ("e3",))]),  # one system, two keys
        (1, "m*x'' + 70*x = 0", []),  # no key's system
    ],
)
def test_equations_match_by_the_accelerations_they_imply(
    tmp_path: Path, student: int, written: str, expected: list[tuple[str, tuple[str, ...]]]
) -> None:
    systems = {1: "m*x'' + 10*x = 0", 2: "m*x'' + 30*x = 0", 3: "2*m*x'' + 20*x = 0"}
    manifest = Manifest(
        dynagrade="test",
        seed=1,
        tasks=("8.5",),
        keys={f"8.5/{v}": _spring(v, e) for v, e in systems.items()},
        students=tuple(
            Assignment(
                id=f"e{v}",
                name=f"E {v}",
                task="8.5",
                variant=str(v),
                sheet="-",
                answer_template="-",
                answers=("eq",),
            )
            for v in systems
        ),
    )
    folder = tmp_path / "in"
    folder.mkdir()
    lines = [f'id: "e{student}"', 'task: "8.5"', f"variant: {student}", "answers:"]
    text = "\n".join([*lines, f'  eq: "{written}"']) + "\n"
    (folder / "e.yaml").write_text(text, encoding="utf-8")
    row = grade_folder(folder, manifest, tmp_path / "out").row_for("e.yaml")
    assert row.grade is not None and row.grade.verdicts[0].status == "wrong"
    assert [(m.variant, m.students) for m in row.copies] == expected


def test_a_failing_check_is_said_and_the_grade_stands(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def broken(*args: object) -> tuple[CopyMatch, ...]:
        raise RuntimeError("boom")

    monkeypatch.setattr(CopyIndex, "matches", broken)
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "s1.yaml").write_text(_text("s1", "8.1", _right81(2)), encoding="utf-8")
    result = grade_folder(folder, _manifest(), tmp_path / "out")
    assert result.row_for("s1.yaml").grade == grade_file(
        folder / "s1.yaml", _manifest(), file="s1.yaml"
    )
    rows = list(csv.DictReader(io.StringIO((tmp_path / "out" / "gradebook-8.1.csv").read_text())))
    said = {r["id"]: r["copy check"] for r in rows}["s1"]
    assert said == "copy check failed (internal error: RuntimeError: boom); please report it"
    assert "boom" not in (tmp_path / "out" / "feedback" / "s1.md").read_text(encoding="utf-8")
