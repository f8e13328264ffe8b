"""Fresh data per student (``generate --fresh``): rules, determinism, the data followed, grading.

The 200-per-task sweep (every data set distinct, every one passing the task's checks, refusals
counted by reason) is ``slow``; a sample of it runs by default.
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from dynagrade import fresh
from dynagrade.batch import grade_file
from dynagrade.cli import app
from dynagrade.demo import right_answers, submission_text
from dynagrade.generate import generate
from dynagrade.manifest import dump_manifest, entry_key_id, load_manifest
from dynagrade.tasks.registry import get_task

TASKS = ("8.1", "8.2", "8.3", "8.4", "8.5", "8.6")


def _roster(path: Path, ids: list[str], variant: str | None = None) -> Path:
    lines = ["id,name,variant"] + [f"{i},Student {i},{variant or ''}" for i in ids]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _tree(folder: Path) -> dict[str, bytes]:
    return {p.relative_to(folder).as_posix(): p.read_bytes()
            for p in sorted(folder.rglob("*")) if p.is_file()}  # fmt: skip


# --------------------------------------------------------------------------- the rules files


@pytest.mark.parametrize("task_id", TASKS)
def test_rules_cover_every_column_of_every_row(task_id: str) -> None:
    rules = fresh.load_rules(fresh.rules_path(task_id), task_id)
    task = get_task(task_id)
    for variant in task.variant_ids():
        row, _ = fresh.book_row(Path(task.directory), task.path(variant))
        assert fresh.unknown_columns(rules, row) == [], f"{task_id} v{variant}"


def test_rules_unknown_key_names_file_line_and_key(tmp_path: Path) -> None:
    path = tmp_path / "fresh.yaml"
    path.write_text('task: "8.4"\ntries: 5\nvary:\n  G1: {kind: multiple, spread: 0.2, '
                    'step: "1/2", sprad: 1}\nfixed: {}\nhold: {}\n')  # fmt: skip
    with pytest.raises(ValueError, match=r"fresh\.yaml:4: vary\.G1\.sprad: Extra inputs"):
        fresh.load_rules(path, "8.4")


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("vary: {G1: {kind: multiple, spread: 0.2}}\nfixed: {}", "exactly one of step and figures"),
        ('vary: {G1: {kind: multiple, spread: 0.9, step: "1"}}\nfixed: {}', "less than or equal"),
        ('vary: {G1: {kind: multiple, spread: 0.2, step: "0"}}\nfixed: {}', "positive step"),
        ('vary: {G1: {kind: weight, spread: 0.2, step: "1"}}\nfixed: {}', "Input should be"),
        ('vary: {G1: {kind: multiple, spread: 0.2, step: "1"}}\nfixed: {G1: x}', "both varied"),
    ],
)
def test_rules_errors(tmp_path: Path, body: str, message: str) -> None:
    path = tmp_path / "fresh.yaml"
    path.write_text(f'task: "8.4"\ntries: 5\n{body}\nhold: {{}}\n')
    with pytest.raises(ValueError, match=message):
        fresh.load_rules(path, "8.4")


def test_rules_hold_only_varied_columns(tmp_path: Path) -> None:
    path = tmp_path / "fresh.yaml"
    path.write_text('task: "8.4"\ntries: 5\nvary: {G1: {kind: multiple, spread: 0.2, step: "1"}}\n'
                    'fixed: {f: x}\nhold: {"3": {f: y}}\n')  # fmt: skip
    with pytest.raises(ValueError, match=r"hold\.3: not varied columns: f"):
        fresh.load_rules(path, "8.4")


def test_rules_of_another_task_are_refused() -> None:
    with pytest.raises(ValueError, match="task: expected '8.4', got '8.2'"):
        fresh.load_rules(fresh.rules_path("8.2"), "8.4")


# --------------------------------------------------------------------------- drawing


def test_rounding_writes_cells_as_the_table_does() -> None:
    """Multiples of m stay fractions of the book's denominator; decimals keep their places."""
    from fractions import Fraction as F

    half = fresh.Rule(kind="multiple", spread=0.2, step="1/2")
    assert (half.rounding(F(4)), half.rounding(F(1, 20)), half.rounding(F(4, 3))) == (
        F(1, 2), F(1, 40), F(1, 6))  # fmt: skip
    two = fresh.Rule(kind="force", spread=0.2, figures=2)
    assert (two.rounding(F(5000)), two.rounding(F(250)), two.rounding(F(5, 100))) == (
        F(100), F(10), F(1, 1000))  # fmt: skip
    assert fresh._write(F(5, 2), "2", F(1, 2), "", "multiple") == "5/2"
    assert fresh._write(F(3, 20), "0.10", F(1, 20), "", "coefficient") == "0.15"
    assert fresh._write(F(45), 30, F(5), "", "angle") == 45
    assert fresh._write(F(98, 10), "9.8 m", F(1, 10), "m", "length") == "9.8 m"


def test_a_students_stream_depends_on_seed_task_and_id_only() -> None:
    assert fresh.stream_seed(0, "8.4", "s01") == fresh.stream_seed(0, "8.4", "s01")
    seeds = {fresh.stream_seed(s, t, i) for s in (0, 1) for t in ("8.4", "8.2") for i in "ab"}
    assert len(seeds) == 8


def test_nothing_to_vary_is_an_error_naming_task_and_variant(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    rules = tmp_path / "fresh.yaml"
    text = fresh.rules_path("8.4").read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    data["fixed"] |= {k: "held for the test" for k in data["vary"]}
    data["vary"] = {}
    data["hold"] = {}
    rules.write_text(yaml.safe_dump(data), encoding="utf-8")
    monkeypatch.setattr(fresh, "rules_path", lambda task_id: rules)
    with pytest.raises(ValueError, match=r"task 8\.4, variant 7: nothing to vary"):
        fresh.draw("8.4", "7", "s01", "s01", 0)


def test_no_passing_candidate_is_an_error_with_the_refusals(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(fresh, "_failed_checks", lambda task, file: ["moves"])
    with pytest.raises(ValueError, match=r"task 8\.4, variant 7: no fresh data set .* moves: \d+"):
        fresh.draw("8.4", "7", "s01", "s01", 0)


NOTHING_TO_VARY = {"8.2": ["26"], "8.6": ["5", "12", "16"]}
"""Variants whose sheet text reasons with the book's numbers (``hold`` in fresh.yaml)."""


@pytest.mark.parametrize("task_id", TASKS)
def test_variants_with_nothing_to_vary_are_refused_by_name(task_id: str) -> None:
    every = get_task(task_id).variant_ids()
    drawn = fresh.fresh_variants(task_id)
    held = [v for v in every if v not in drawn]
    assert held == NOTHING_TO_VARY.get(task_id, [])
    for variant in held:
        with pytest.raises(
            ValueError, match=rf"task {task_id}, variant {variant}: nothing to vary"
        ):
            fresh.draw(task_id, variant, "s01", "s01", 0)


# --------------------------------------------------------------------------- a class


@pytest.fixture(scope="module")
def fresh_class(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A class of three on 8.4 variant 7 with fresh data (one process, the cache warm after)."""
    root = tmp_path_factory.mktemp("fresh")
    roster = _roster(root / "roster.csv", ["s01", "s02", "s03"], variant="7")
    generate(["8.4"], roster, root / "out", seed=3, fresh=True)
    return root


def test_same_roster_and_seed_give_byte_identical_folders(fresh_class: Path) -> None:
    again = fresh_class / "again"
    generate(["8.4"], fresh_class / "roster.csv", again, seed=3, fresh=True)
    assert _tree(again) == _tree(fresh_class / "out")


def test_adding_a_student_leaves_the_others_unchanged(fresh_class: Path) -> None:
    roster = _roster(fresh_class / "more.csv", ["s01", "s02", "s03", "s00"], variant="7")
    more = generate(["8.4"], roster, fresh_class / "more", seed=3, fresh=True)
    before = load_manifest(fresh_class / "out" / "manifest.json")
    old = {e.id: e.fresh for e in before.students}
    new = {e.id: e.fresh for e in more.students}
    assert {k: new[k] for k in old} == old
    assert new["s00"] is not None and new["s00"].digest not in {d.digest for d in old.values() if d}


def test_every_student_has_distinct_checked_data_recorded_in_the_manifest(
    fresh_class: Path,
) -> None:
    manifest = load_manifest(fresh_class / "out" / "manifest.json")
    digests = [e.fresh.digest for e in manifest.students if e.fresh is not None]
    assert len(set(digests)) == len(manifest.students) == 3
    for entry in manifest.students:
        assert entry.fresh is not None and entry.fresh.seed == 3
        folder = fresh_class / "out" / entry.fresh.file
        row = yaml.safe_load((folder.parent / "table.yaml").read_text(encoding="utf-8"))["rows"]
        assert [str(r["variant"]) for r in row] == ["7"]
        manifest_values = {k: str(row[0][k]) for k in entry.fresh.values}
        assert manifest_values == entry.fresh.values
        book, _ = fresh.book_row(Path(get_task("8.4").directory), get_task("8.4").path("7"))
        assert any(str(book[k]) != v for k, v in entry.fresh.values.items())
        assert all(r.ok for r in get_task("8.4").check_file(folder))
    assert load_manifest(fresh_class / "out" / "manifest.json") == manifest
    assert dump_manifest(manifest) == (fresh_class / "out" / "manifest.json").read_text()


def test_key_sheet_and_figure_follow_the_data(fresh_class: Path) -> None:
    out = fresh_class / "out"
    manifest = load_manifest(out / "manifest.json")
    task = get_task("8.4")
    book_key = task.key_file(task.path("7"))
    for entry in manifest.students:
        assert entry.fresh is not None
        key = manifest.key_of(entry)
        assert entry_key_id(entry) == f"8.4/7#{entry.fresh.digest}"
        direct = task.inner.answer_key(task.inner.load_file(out / entry.fresh.file))
        assert key == direct
        assert key.answers != book_key.answers
        sheet = (out / entry.sheet).with_suffix(".md").read_text(encoding="utf-8")
        g1 = entry.fresh.values["G1"]
        assert ("G₁ = G\n" if g1 == "1" else f"G₁ = {g1} G\n") in sheet
        figure = f"figures/8.4/7-{entry.fresh.digest[:10]}.svg"
        assert f"../../{figure}" in sheet and (out / figure).is_file()
    key_md = (out / "key.md").read_text(encoding="utf-8")
    assert key_md.count("own data:") == 3


def test_grading_a_fresh_student_uses_their_own_key(fresh_class: Path) -> None:
    out = fresh_class / "out"
    manifest = load_manifest(out / "manifest.json")
    entry = manifest.students[0]
    own = right_answers(manifest.key_of(entry))
    book = right_answers(get_task("8.4").key_file(get_task("8.4").path("7")))
    mine = fresh_class / "mine.yaml"
    mine.write_text(submission_text(entry.id, "8.4", "7", own), encoding="utf-8")
    theirs = fresh_class / "book.yaml"
    theirs.write_text(submission_text(entry.id, "8.4", "7", book), encoding="utf-8")
    graded = grade_file(mine, manifest)
    assert graded.score == graded.max_score > 0
    assert grade_file(theirs, manifest).score < graded.max_score


def test_a_task_handed_out_with_book_data_refuses_to_turn_fresh(fresh_class: Path) -> None:
    out = fresh_class / "book"
    roster = fresh_class / "roster.csv"
    generate(["8.4"], roster, out, seed=3)
    with pytest.raises(ValueError, match="s01 task 8.4: the book's data -> own data"):
        generate(["8.4"], roster, out, seed=3, fresh=True)


def test_cli_generate_fresh_and_its_errors(
    fresh_class: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    roster = _roster(tmp_path / "one.csv", ["s01"], variant="7")
    runner = CliRunner()
    done = runner.invoke(app, ["generate", "--task", "8.4", "--roster", str(roster),
                               "--out", str(tmp_path / "c"), "--seed", "3", "--fresh"])  # fmt: skip
    assert done.exit_code == 0, done.output
    entry = json.loads((tmp_path / "c" / "manifest.json").read_text())["students"][0]
    first = load_manifest(fresh_class / "out" / "manifest.json").students[0]
    assert entry["fresh"]["digest"] == first.fresh.digest  # type: ignore[union-attr]
    monkeypatch.setattr(fresh, "_failed_checks", lambda task, file: ["moves"])
    failed = runner.invoke(app, ["generate", "--task", "8.4", "--roster", str(roster),
                                 "--out", str(tmp_path / "d"), "--fresh"])  # fmt: skip
    assert failed.exit_code == 2  # a bad input, as every command reports it
    assert "task 8.4, variant 7: no fresh data set" in failed.output
    assert not (tmp_path / "d").exists()


# --------------------------------------------------------------------------- 200 per task


def _sweep(task_id: str, count: int, folder: Path) -> tuple[set[str], Counter[str], list[str]]:
    """Draw ``count`` students over the task's variants in turn; check each kept data set.

    A variant whose distinct data sets run out (every candidate is the book's or another
    student's) is reported as exhausted and the student takes the next variant.
    """
    task = get_task(task_id)
    variants = [v for v in fresh.fresh_variants(task_id, count) if v != "example"]
    digests: set[str] = set()
    refused: Counter[str] = Counter()
    taken: dict[str, set[str]] = {}
    exhausted: list[str] = []
    turn = 0
    for n in range(count):
        while True:
            open_ = [v for v in variants if v not in exhausted]
            variant = open_[turn % len(open_)]
            turn += 1
            mine = taken.setdefault(variant, set())
            try:
                data, row, where = fresh.draw(
                    task_id, variant, f"s{n:03d}", f"s{n:03d}", 0, frozenset(mine)
                )
            except ValueError as exc:
                reasons = str(exc).split("refused: ", 1)[1]
                kinds = {part.rsplit(":", 1)[0] for part in reasons.split(", ")}
                assert kinds <= {"the book's data", "another student's data"}, str(exc)
                exhausted.append(variant)
                continue
            break
        mine.add(data.digest)
        digests.add(data.digest)
        refused.update(data.refused)
        file = fresh.write_data(task_id, variant, row, where, folder / data.file)
        assert all(r.ok for r in task.check_file(file)), f"{task_id} v{variant} {data.values}"
    return digests, refused, exhausted


def _report(
    request: pytest.FixtureRequest,
    task_id: str,
    count: int,
    refused: Counter[str],
    exhausted: list[str],
) -> None:
    """Hand the refusal counts to the run's summary (``conftest.pytest_terminal_summary``)."""
    total = sum(refused.values())
    line = (f"{task_id}: {count} kept, {total} refused: {dict(sorted(refused.items()))}; "
            f"variants exhausted: {', '.join(exhausted) or 'none'}")  # fmt: skip
    request.node.user_properties.append(("fresh data", line))


@pytest.mark.parametrize("task_id", TASKS)
def test_fresh_sample_distinct_and_checked(
    task_id: str, tmp_path: Path, request: pytest.FixtureRequest
) -> None:
    digests, refused, exhausted = _sweep(task_id, 2, tmp_path)
    assert len(digests) == 2
    _report(request, task_id, 2, refused, exhausted)


@pytest.mark.slow
@pytest.mark.parametrize("task_id", TASKS)
def test_fresh_200_distinct_and_checked(
    task_id: str, tmp_path: Path, request: pytest.FixtureRequest
) -> None:
    digests, refused, exhausted = _sweep(task_id, 200, tmp_path)
    assert len(digests) == 200
    _report(request, task_id, 200, refused, exhausted)
