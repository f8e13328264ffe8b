"""Batch grading of a folder: one row per file, nothing skipped, outputs atomic and repeatable."""

from __future__ import annotations

import csv
import hashlib
import io
import json
import os
import re
import stat
from pathlib import Path

import pytest

from dynagrade.batch import BatchResult, grade_file, grade_folder, safe_name
from dynagrade.grading.grade import MAX_SUBMISSION_BYTES
from dynagrade.manifest import Assignment, Manifest
from dynagrade.models import AnswerKey, QuantityAnswer, Tolerance

TAU = 2.4977
TAU_G10 = 2.4739
H = 1.25

# With the default 1 % tolerance the g = 10 value (0.95 % off, tau ~ 1/sqrt(g)) would pass as
# correct, so tau gets 0.2 % here; test_g10_passes_under_the_default_tolerance pins that down.
TAU_TOLERANCE = Tolerance(rel=0.002)


def _key(variant: str, tau_tolerance: Tolerance = TAU_TOLERANCE) -> AnswerKey:
    return AnswerKey(
        task="8.1",
        variant=variant,
        scene_hash="test",
        method="test",
        answers={
            "tau": QuantityAnswer(
                name="tau",
                label="τ, time on AB",
                value=TAU,
                unit="s",
                display_unit="s",
                tolerance=tau_tolerance,
            ),
            "h": QuantityAnswer(
                name="h", label="h, height", value=H, unit="m", display_unit="m", weight=0.5
            ),
        },
        mistakes={"g=10": {"tau": TAU_G10}},
    )


STUDENTS = (
    ("s1", "Ann Adams", "4"),
    ("s2", "Bob Brown", "4"),
    ("s3", "Cyd Clark", "4"),
    ("s4", "Dan Dale", "4"),
    ("s5", "Eve Evans", "4"),  # hands in nothing
    ("s6", "Fay Fox", "4"),  # claims variant 5
    ("s7", "Оля Коваль", "4"),  # cp1251 file
)


def _manifest(tau_tolerance: Tolerance = TAU_TOLERANCE) -> Manifest:
    return Manifest(
        dynagrade="test",
        seed=1,
        tasks=("8.1",),
        students=tuple(
            Assignment(
                id=sid,
                name=name,
                task="8.1",
                variant=variant,
                sheet=f"{sid}.md",
                answer_template=f"{sid}.yaml",
                answers=("tau", "h"),
            )
            for sid, name, variant in STUDENTS
        ),
        keys={"8.1/4": _key("4", tau_tolerance), "8.1/5": _key("5", tau_tolerance)},
    )


def _answers(sid: str, tau: str, h: str, variant: str = "4") -> bytes:
    return (
        f'id: "{sid}"\ntask: "8.1"\nvariant: {variant}\nanswers:\n  tau: {tau}\n  h: {h}\n'.encode()
    )


# file -> expected row status
EXPECTED = {
    "s1.yaml": "graded",  # correct
    "s2.yaml": "graded",  # partly right
    "s3.yaml": "graded",  # tau from g = 10
    "s4-first.yaml": "graded",  # modified last: it counts
    "s4-second.yml": "duplicate",
    "s6.yaml": "rejected",  # wrong variant
    "s7.yaml": "graded",  # cp1251
    "malformed.yaml": "rejected",
    "junk.yaml": "rejected",
    "huge.yaml": "rejected",
    "stranger.yaml": "rejected",
    "notes.txt": "rejected",
    ".s1.yaml": "rejected",
    "empty.yaml": "rejected",
    "sub/link.yaml": "rejected",
    "sub/deep.YAML": "rejected",  # unknown id, in a subfolder
}
REASONS = {
    "s6.yaml": "claims variant 5, but variant 4 was assigned",
    "malformed.yaml": "not valid YAML",
    "junk.yaml": "binary",
    "huge.yaml": "too large",
    "stranger.yaml": "unknown student id 'x9' (not in the manifest)",
    "notes.txt": "not an answer file (expected .yaml or .yml)",
    ".s1.yaml": "hidden file",
    "empty.yaml": "not empty",
    "sub/link.yaml": "symbolic link not followed",
    "sub/deep.YAML": "unknown student id 'nobody'",
    "s4-first.yaml": "duplicate resolved: 2 files claim s4 task 8.1 (s4-first.yaml, s4-second.yml)",
    "s4-second.yml": "s4-first.yaml, modified later, counts",
}


def _make_folder(root: Path) -> Path:
    folder = root / "submissions"
    (folder / "sub").mkdir(parents=True)
    (folder / "s1.yaml").write_bytes(_answers("s1", "2.50 s", "125 cm"))
    (folder / "s2.yaml").write_bytes(_answers("s2", "2,498 s", "2 m"))
    (folder / "s3.yaml").write_bytes(_answers("s3", "2.474 s", "1.25 m"))
    (folder / "s4-first.yaml").write_bytes(_answers("s4", "2.5 s", "1.25 m"))
    (folder / "s4-second.yml").write_bytes(_answers("s4", "3 s", "1.25 m"))
    os.utime(folder / "s4-first.yaml", ns=(2_000_000_000_000_000_000, 2_000_000_000_000_000_000))
    os.utime(folder / "s4-second.yml", ns=(1_000_000_000_000_000_000, 1_000_000_000_000_000_000))
    (folder / "s6.yaml").write_bytes(_answers("s6", "2.5 s", "1.25 m", variant="5"))
    cyrillic = "# Відповідь Олі\n" + _answers("s7", "2.5 с", "1.25 m").decode()
    (folder / "s7.yaml").write_bytes(cyrillic.replace("2.5 с", "2.5 s").encode("cp1251"))
    (folder / "malformed.yaml").write_bytes(b'id: "s1\ntask: [8.1\nanswers: {tau: }}\n')
    (folder / "junk.yaml").write_bytes(bytes(range(256)) * 4)
    with open(folder / "huge.yaml", "wb") as fh:
        fh.truncate(10 * 1024 * 1024)  # sparse: 10 MB that take no disk
    (folder / "stranger.yaml").write_bytes(_answers("x9", "2.5 s", "1.25 m"))
    (folder / "notes.txt").write_bytes(_answers("s1", "2.5 s", "1.25 m"))
    (folder / ".s1.yaml").write_bytes(_answers("s1", "9 s", "9 m"))
    (folder / "empty.yaml").write_bytes(b"")
    (folder / "sub" / "link.yaml").symlink_to(folder / "s1.yaml")
    (folder / "sub" / "deep.YAML").write_bytes(_answers("nobody", "2.5 s", "1.25 m"))
    return folder


def _snapshot(folder: Path) -> dict[str, str]:
    """Hash every entry (a link by its target) so that any change to the folder shows."""
    out = {}
    for path in sorted(folder.rglob("*")):
        rel = path.relative_to(folder).as_posix()
        info = path.lstat()
        if stat.S_ISLNK(info.st_mode):
            out[rel] = "link:" + os.readlink(path)
        elif stat.S_ISREG(info.st_mode):
            out[rel] = hashlib.sha256(path.read_bytes()).hexdigest() + f":{info.st_mode:o}"
        else:
            out[rel] = f"dir:{info.st_mode:o}"
    return out


def _outputs(out: Path) -> dict[str, bytes]:
    return {
        p.relative_to(out).as_posix(): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()
    }


@pytest.fixture
def batch(tmp_path: Path) -> tuple[Path, Path, BatchResult]:
    folder = _make_folder(tmp_path)
    out = tmp_path / "out"
    return folder, out, grade_folder(folder, _manifest(), out)


def _gradebook(out: Path) -> list[dict[str, str]]:
    text = (out / "gradebook-8.1.csv").read_bytes().decode("utf-8")
    assert "\r" not in text and not text.startswith("\ufeff")
    return list(csv.DictReader(io.StringIO(text)))


# --------------------------------------------------------------------------- rows


def test_every_file_has_exactly_one_row(batch: tuple[Path, Path, BatchResult]) -> None:
    _, _, result = batch
    assert sorted(row.file for row in result.files) == sorted(EXPECTED)
    for file, status in EXPECTED.items():
        row = result.row_for(file)
        assert row.status == status, (file, row.reason)
        if status not in ("graded",):
            assert file in row.reason, row.reason
        if file in REASONS:
            assert REASONS[file] in row.reason, row.reason
    gradebook_files = [row.file for row in result.rows if row.file is not None]
    assert sorted(gradebook_files) == sorted(EXPECTED)  # each file once in grades.json too
    assert result.counts == {"graded": 5, "rejected": 10, "duplicate": 1, "missing": 1}


def test_rows_are_sorted_by_relative_path(batch: tuple[Path, Path, BatchResult]) -> None:
    _, _, result = batch
    files = [row.file for row in result.files]
    assert files == sorted(files, key=lambda f: f.split("/"))


def test_scores_and_verdicts(batch: tuple[Path, Path, BatchResult]) -> None:
    _, _, result = batch
    s1, s2, s3, s7 = (result.row_for(f).grade for f in ("s1.yaml", "s2.yaml", "s3.yaml", "s7.yaml"))
    assert s1 is not None and (s1.score, s1.max_score) == (1.5, 1.5)
    assert s2 is not None and [v.status for v in s2.verdicts] == ["correct", "wrong"]
    assert s3 is not None and s3.verdicts[0].status == "wrong"
    assert s3.verdicts[0].mistake == "g=10"
    assert s7 is not None and s7.score == 1.5 and "cp1251" in s7.reason


def test_wrong_variant_is_rejected_by_grade_file(tmp_path: Path) -> None:
    path = tmp_path / "v.yaml"
    path.write_bytes(_answers("s1", "2.5 s", "1.25 m", variant="05"))
    grade = grade_file(path, _manifest(), file="v.yaml")
    assert grade.status == "rejected"
    assert grade.reason == "v.yaml: the file claims variant 5, but variant 4 was assigned to s1"


def test_huge_file_is_refused_unread(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "huge.yaml"
    with open(path, "wb") as fh:
        fh.truncate(10 * 1024 * 1024)
    read = []
    real_read = os.read
    monkeypatch.setattr(os, "read", lambda fd, n: read.append(n) or real_read(fd, n))
    grade = grade_file(path, _manifest())
    assert grade.status == "rejected" and "too large" in grade.reason and str(path) in grade.reason
    assert read == []


def test_a_growing_file_is_read_to_the_limit_only(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "grows.yaml"
    path.write_bytes(b"#" * (10 * MAX_SUBMISSION_BYTES))
    real_fstat, real_read = os.fstat, os.read
    read: list[int] = []

    def small_fstat(fd: int) -> os.stat_result:  # as if the file grew after the size check
        info = list(real_fstat(fd))
        info[stat.ST_SIZE] = 10
        return os.stat_result(info)

    def counting_read(fd: int, n: int) -> bytes:
        data = real_read(fd, n)
        read.append(len(data))
        return data

    monkeypatch.setattr(os, "fstat", small_fstat)
    monkeypatch.setattr(os, "read", counting_read)
    grade = grade_file(path, _manifest(), file="grows.yaml")
    assert grade.status == "rejected" and grade.reason.startswith("grows.yaml: file too large")
    assert sum(read) == MAX_SUBMISSION_BYTES + 1


def test_progress_is_silent_off_a_terminal(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = _make_folder(tmp_path)
    grade_folder(folder, _manifest(), tmp_path / "out", progress=True)
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err == ""


def test_the_latest_duplicate_counts(batch: tuple[Path, Path, BatchResult]) -> None:
    _, out, result = batch
    roster = {row.id: row for row in result.rows if row.roster}
    assert roster["s4"].status == "graded" and roster["s4"].file == "s4-first.yaml"
    assert roster["s4"].grade is not None and roster["s4"].grade.score == 1.5
    assert "s4-first.yaml" in roster["s4"].reason and "s4-second.yml" in roster["s4"].reason
    book = [row for row in _gradebook(out) if row["id"] == "s4"]
    assert len(book) == 1 and book[0]["file"] == "s4-first.yaml" and book[0]["score"] == "1.5"
    assert "s4-second.yml" in book[0]["reason"]


def test_duplicate_ties_go_to_the_last_path(tmp_path: Path) -> None:
    (tmp_path / "in").mkdir()
    for name, tau in (("a.yaml", "2.5 s"), ("b.yaml", "3 s")):
        path = tmp_path / "in" / name
        path.write_bytes(_answers("s1", tau, "1.25 m"))
        os.utime(path, ns=(10**18, 10**18))
    result = grade_folder(tmp_path / "in", _manifest(), tmp_path / "out")
    assert result.row_for("b.yaml").status == "graded"
    assert result.row_for("a.yaml").status == "duplicate"


# --------------------------------------------------------------------------- outputs


def test_gradebook(batch: tuple[Path, Path, BatchResult]) -> None:
    _, out, _ = batch
    rows = _gradebook(out)
    header = next(csv.reader(io.StringIO((out / "gradebook-8.1.csv").read_text("utf-8"))))
    assert header == [
        *("id", "name", "variant", "file", "status", "score", "max", "percent"),
        *("tau", "tau verdict", "tau points", "h", "h verdict", "h points", "reason"),
        "copy check",  # one variant in this class: no other key to match (see test_copies.py)
    ]
    assert all(row["copy check"] == "" for row in rows)
    assert [row["id"] for row in rows] == [sid for sid, _, _ in STUDENTS]  # one row each
    by_id = {row["id"]: row for row in rows}
    assert by_id["s1"]["status"] == "graded" and by_id["s1"]["percent"] == "100.0"
    assert (by_id["s1"]["tau"], by_id["s1"]["h"]) == ("2.50 s", "125 cm")
    assert by_id["s2"]["tau"] == "2.498 s"  # normalised: the decimal comma read as a point
    assert by_id["s2"]["tau verdict"] == "correct" and by_id["s2"]["h verdict"] == "wrong"
    assert (by_id["s2"]["tau points"], by_id["s2"]["h points"]) == ("1", "0")
    assert by_id["s2"]["score"] == "1" and by_id["s2"]["max"] == "1.5"
    assert by_id["s5"]["status"] == "missing" and by_id["s5"]["file"] == ""
    assert by_id["s6"]["status"] == "rejected" and by_id["s6"]["variant"] == "4"
    assert by_id["s7"]["name"] == "Оля Коваль"
    course = list(csv.DictReader(io.StringIO((out / "gradebook.csv").read_text("utf-8"))))
    assert [row["id"] for row in course] == [sid for sid, _, _ in STUDENTS]
    s2 = next(row for row in course if row["id"] == "s2")
    assert (s2["8.1 score"], s2["8.1 max"], s2["8.1 %"]) == ("1", "1.5", "66.7")
    assert (s2["total"], s2["total max"], s2["total %"]) == ("1", "1.5", "66.7")
    s5 = next(row for row in course if row["id"] == "s5")
    assert s5["8.1 score"] == "" and s5["total"] == "0" and s5["notes"] == "8.1: missing"


def test_grades_json_follows_the_gradebook(batch: tuple[Path, Path, BatchResult]) -> None:
    _, out, result = batch
    records = json.loads((out / "grades.json").read_text("utf-8"))
    assert [(r["id"], r["file"], r["status"]) for r in records] == [
        (row.id, row.file, row.status) for row in result.rows
    ]
    s3 = next(r for r in records if r["file"] == "s3.yaml")
    assert s3["grade"]["verdicts"][0]["expected"] == "2.498 s"  # for the instructor


def test_feedback_hides_the_reference(batch: tuple[Path, Path, BatchResult]) -> None:
    _, out, _ = batch
    names = sorted(p.name for p in (out / "feedback").iterdir())
    assert names == ["s1.md", "s2.md", "s3.md", "s4.md", "s6.md", "s7.md"]  # not s5: missing
    s3 = (out / "feedback" / "s3.md").read_text("utf-8")
    assert "g = 10" in s3 and "2.474" in s3 and "wrong" in s3 and "0 / 1" in s3
    s2 = (out / "feedback" / "s2.md").read_text("utf-8")
    for text in (s2, s3):
        assert "2.4977" not in text and "2.498" not in text
    assert "1.25" not in s2  # h was wrong for s2: its reference stays hidden
    s4 = (out / "feedback" / "s4.md").read_text("utf-8")
    assert "s4-first.yaml" in s4 and "s4-second.yml" in s4 and "modified last" in s4
    s6 = (out / "feedback" / "s6.md").read_text("utf-8")
    assert "Not graded" in s6 and "variant 5" in s6


def test_summary(batch: tuple[Path, Path, BatchResult]) -> None:
    _, out, _ = batch
    summary = (out / "summary.md").read_text("utf-8")
    assert "| missing | 1 |" in summary and "| duplicate | 1 |" in summary
    assert "- g=10: 1 answer" in summary
    assert "- s5" in summary
    for file, status in EXPECTED.items():
        if status == "rejected":
            assert f"`{file}`" in summary
    assert "| tau | 100.0 % |" not in summary  # s3 got tau wrong


def test_folder_untouched_and_outputs_repeatable(tmp_path: Path) -> None:
    folder = _make_folder(tmp_path)
    before = _snapshot(folder)
    out = tmp_path / "out"
    first = grade_folder(folder, _manifest(), out)
    outputs = _outputs(out)
    second = grade_folder(folder, _manifest(), out)
    assert _snapshot(folder) == before
    assert _outputs(out) == outputs
    assert first.rows == second.rows and first.written == second.written
    assert not [p for p in out.rglob("*") if p.name.endswith(".tmp")]
    for path in first.written:
        assert path.is_file()


def test_stale_feedback_is_removed(tmp_path: Path) -> None:
    folder = _make_folder(tmp_path)
    out = tmp_path / "out"
    grade_folder(folder, _manifest(), out)
    (folder / "s1.yaml").unlink()
    grade_folder(folder, _manifest(), out)
    assert not (out / "feedback" / "s1.md").exists()


def test_out_inside_the_folder_is_refused(tmp_path: Path) -> None:
    folder = _make_folder(tmp_path)
    before = _snapshot(folder)
    for out in (folder, folder / "out", folder / "sub" / "deeper"):
        with pytest.raises(ValueError, match="inside the submission folder"):
            grade_folder(folder, _manifest(), out)
    assert _snapshot(folder) == before


def test_not_a_folder(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="not a directory"):
        grade_folder(tmp_path / "nope", _manifest(), tmp_path / "out")


def test_empty_folder(tmp_path: Path) -> None:
    (tmp_path / "in").mkdir()
    result = grade_folder(tmp_path / "in", _manifest(), tmp_path / "out")
    assert result.counts["missing"] == len(STUDENTS) and result.files == ()
    assert "No file was graded" in (tmp_path / "out" / "summary.md").read_text("utf-8")


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no named pipes here")
def test_fifo_does_not_hang(tmp_path: Path) -> None:
    (tmp_path / "in").mkdir()
    os.mkfifo(tmp_path / "in" / "pipe.yaml")
    result = grade_folder(tmp_path / "in", _manifest(), tmp_path / "out")
    assert result.row_for("pipe.yaml").status == "rejected"
    assert "named pipe" in result.row_for("pipe.yaml").reason


def test_unreadable_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "in").mkdir()
    path = tmp_path / "in" / "locked.yaml"
    path.write_bytes(_answers("s1", "2.5 s", "1.25 m"))
    real_open = os.open

    def refusing_open(file: object, flags: int, *args: object) -> int:  # root reads anything
        if str(file) == str(path):
            raise PermissionError(13, "Permission denied", str(file))
        return real_open(file, flags, *args)  # type: ignore[arg-type]

    monkeypatch.setattr(os, "open", refusing_open)
    row = grade_folder(tmp_path / "in", _manifest(), tmp_path / "out").row_for("locked.yaml")
    assert row.status == "rejected"
    assert row.reason == "locked.yaml: cannot read the file: Permission denied"


def test_hostile_text_stays_inert(tmp_path: Path) -> None:
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "a.yaml").write_bytes(
        b'id: "=HYPERLINK(1)"\ntask: "8.1"\nvariant: 4\nanswers: {tau: 1}\n'
    )
    (tmp_path / "in" / "b.yaml").write_bytes(
        b'id: "s1"\ntask: "8.1"\nvariant: 4\nanswers: {tau: "\\ud800 s", h: "`x` *y*"}\n'
    )
    (tmp_path / "in" / "c.yaml").write_bytes(
        b'id: "s2"\ntask: "8.1"\nvariant: 4\nanswers: {tau: "=HYPERLINK(2)", h: "@x"}\n'
    )
    result = grade_folder(tmp_path / "in", _manifest(), tmp_path / "out")
    assert result.row_for("a.yaml").status == "rejected"
    book = _gradebook(tmp_path / "out")
    s2 = next(r for r in book if r["file"] == "c.yaml")
    assert (s2["tau"], s2["h"]) == ("'=HYPERLINK(2)", "'@x")
    # A lone surrogate cannot be written as UTF-8: the reader refuses the file, naming it.
    surrogate = result.row_for("b.yaml")
    assert surrogate.status == "rejected" and surrogate.reason.startswith("b.yaml: ")


def test_safe_names() -> None:
    assert safe_name("2023-017") == "2023-017"
    assert safe_name("../etc/passwd") == "_.._etc_passwd"
    assert safe_name("Оля") == "___"
    assert safe_name("") == "_"


def test_feedback_names_do_not_collide(tmp_path: Path) -> None:
    base = _manifest()
    students = tuple(
        s.model_copy(update={"id": sid})
        for s, sid in zip(base.students[:3], ("a/b", "a_b", "A_B"), strict=True)
    )
    manifest = base.model_copy(update={"students": students})
    (tmp_path / "in").mkdir()
    for sid, n in (("a/b", 1), ("a_b", 2), ("A_B", 3)):
        (tmp_path / "in" / f"{n}.yaml").write_bytes(_answers(sid, "2.5 s", "1.25 m"))
    grade_folder(tmp_path / "in", manifest, tmp_path / "out")
    names = sorted(p.name for p in (tmp_path / "out" / "feedback").iterdir())
    assert names == ["A_B-3.md", "a_b-2.md", "a_b.md"]


def test_g10_passes_under_the_default_tolerance(tmp_path: Path) -> None:
    """A finding, not a wish: g = 10 shifts tau by 0.95 %, inside the default 1 %."""
    path = tmp_path / "s3.yaml"
    path.write_bytes(_answers("s3", f"{TAU_G10} s", "1.25 m"))
    grade = grade_file(path, _manifest(Tolerance()))
    assert grade.verdicts[0].status == "correct"


# --------------------------------------------------------------------------- names, owners, several tasks


@pytest.mark.parametrize(
    ("written", "answers", "renamed", "suggested", "ignored"),
    [
        ({"tau": "1", "h": "2"}, {"tau", "h"}, (), (), ()),
        ({"Tau": "1", "H": "2"}, {"tau", "h"}, (("Tau", "tau"), ("H", "h")), (), ()),
        # both tau and Tau: Tau is not renamed onto an answer already given
        ({"tau": "1", "Tau": "2"}, {"tau"}, (), (), ("Tau",)),
        # two spellings of tau: ambiguous, neither is renamed; both are close to tau
        ({"TAU": "1", "Tau": "2"}, set(), (), (("TAU", "tau"), ("Tau", "tau")), ("TAU", "Tau")),
        ({"tua": "1"}, set(), (), (("tua", "tau"),), ("tua",)),
        ({"speed": "1"}, set(), (), (), ("speed",)),
    ],
)
def test_answer_names_are_matched(
    written: dict[str, str],
    answers: set[str],
    renamed: tuple[tuple[str, str], ...],
    suggested: tuple[tuple[str, str], ...],
    ignored: tuple[str, ...],
) -> None:
    from dynagrade.batch import match_names
    from dynagrade.models import Submission

    sub = Submission(id="s1", task="8.1", variant="4", answers=written)
    matched, names = match_names(sub, _key("4"))
    assert set(matched.answers) & {"tau", "h"} == answers
    assert (names.renamed, names.suggested, names.ignored) == (renamed, suggested, ignored)


def test_misspelt_names_reach_the_student(tmp_path: Path) -> None:
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "s1.yaml").write_bytes(
        b'id: "s1"\ntask: "8.1"\nvariant: 4\nanswers:\n  Tau: 2.5 s\n  hh: 1.25 m\n  zzz: 1\n'
    )
    result = grade_folder(tmp_path / "in", _manifest(), tmp_path / "out")
    grade = result.row_for("s1.yaml").grade
    assert grade is not None and [v.status for v in grade.verdicts] == ["correct", "missing"]
    assert "'Tau' read as 'tau'" in grade.reason and "did you mean 'h'?" in grade.reason
    text = (tmp_path / "out" / "feedback" / "s1.md").read_text("utf-8")
    assert "read from `Tau`" in text and "did you mean `h`?" in text
    assert "ignored: `zzz`" in text


def test_a_refused_file_still_reaches_its_student(tmp_path: Path) -> None:
    folder = tmp_path / "in"
    (folder / "8.1").mkdir(parents=True)
    (folder / "malformed.yaml").write_bytes(b'id: "s1"\ntask: "8.1"\nvariant: 4\nanswers: [\n')
    (folder / "8.1" / "s2.yaml").write_bytes(bytes(range(256)))  # binary, named after s2
    (folder / "s3.yaml").write_bytes(b'id: "s3"\ntask: "8.1"\nvariant: 4\nextra: 1\nanswers: {}\n')
    (folder / "s4.yaml").write_bytes(b'id: "s4"\ntask: "8.2"\nvariant: 4\nanswers: {}\n')
    result = grade_folder(folder, _manifest(), tmp_path / "out")
    roster = {row.id: row for row in result.rows if row.roster}
    for sid, file in (("s1", "malformed.yaml"), ("s2", "8.1/s2.yaml"), ("s3", "s3.yaml")):
        assert roster[sid].status == "rejected" and roster[sid].file == file
        text = (tmp_path / "out" / "feedback" / f"{sid}.md").read_text("utf-8")
        assert "Not graded" in text and f'id: "{sid}"' in text and 'variant: "4"' in text
        assert "  tau:   # τ, time on AB, in s" in text  # their own template
    assert "told by the file's name and folder: s2, task 8.1" in roster["s2"].reason
    # a task that was not assigned: the student is told, the task stays missing
    assert roster["s4"].status == "missing"
    assert "not assigned to s4 (assigned: 8.1)" in result.row_for("s4.yaml").reason
    text = (tmp_path / "out" / "feedback" / "s4.md").read_text("utf-8")
    assert "none of your tasks" in text and "No file for this task" in text


def test_one_file_may_carry_several_tasks(tmp_path: Path) -> None:
    from dynagrade.grading.grade import SubmissionRejected, read_submissions_with_notes

    text = b'id: "s1"\ntasks:\n  "8.1": {variant: 4, answers: {tau: 2.5 s}}\n  "8.2": {variant: 1, answers: {}}\n'
    subs, _ = read_submissions_with_notes(text, source="all.yaml")
    assert [(s.id, s.task, s.variant, s.answers) for s in subs] == [
        ("s1", "8.1", "4", {"tau": "2.5 s"}),
        ("s1", "8.2", "1", {}),
    ]
    for bad, reason in (
        (b'id: "s1"\ntasks: {}\n', "'tasks' must map each task"),
        (b'tasks: {"8.1": {variant: 4, answers: {}}}\n', "missing key 'id'"),
        (b'id: "s1"\ntask: "8.1"\ntasks: {}\n', "unknown key 'task'"),
        (b'id: "s1"\ntasks: {"8.1": {variant: 4}}\n', "tasks.8.1: missing key 'answers'"),
        (b'id: "s1"\ntasks: {"8.1": {variant: 4, answers: {}, x: 1}}\n', "unknown key 'x'"),
        (b'id: "s1"\ntasks: {"8.1": [1]}\n', "must be a mapping of variant, answers"),
    ):
        with pytest.raises(SubmissionRejected, match=re.escape(reason)):
            read_submissions_with_notes(bad, source="all.yaml")
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "all.yaml").write_bytes(text)
    result = grade_folder(tmp_path / "in", _manifest(), tmp_path / "out")
    assert result.row_for("all.yaml", "8.1").status == "graded"
    assert "not assigned to s1" in result.row_for("all.yaml", "8.2").reason


def test_feedback_folder_is_replaced_whole_and_keeps_other_files(tmp_path: Path) -> None:
    folder = _make_folder(tmp_path)
    out = tmp_path / "out"
    grade_folder(folder, _manifest(), out)
    first = {p.name: p.read_bytes() for p in (out / "feedback").iterdir()}
    (out / "feedback" / "notes.txt").write_text("the instructor's own note", encoding="utf-8")
    (out / "feedback" / "old").mkdir()
    (out / "feedback" / "gone.md").write_text("an earlier run's feedback", encoding="utf-8")
    grade_folder(folder, _manifest(), out)
    again = {p.name: p for p in (out / "feedback").iterdir()}
    assert set(again) == set(first) | {"notes.txt", "old"}  # gone.md went with the old folder
    assert (out / "feedback" / "notes.txt").read_text("utf-8") == "the instructor's own note"
    assert all(again[name].read_bytes() == data for name, data in first.items())
    assert sorted(p.name for p in out.iterdir() if p.name.startswith(".")) == []  # no leftovers
