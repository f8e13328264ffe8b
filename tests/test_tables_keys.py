"""A misspelled key in a table row is an error naming the file, the line and the key (never a
column silently read as "not given"), in the tables of all six tasks (8.1 keeps its rows in the
variant files); the transcription's own keys (doubts, corrections, notes) are read."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

import pytest

from dynagrade.tasks import t83, t85
from dynagrade.tasks.t81.solver import load_scene
from dynagrade.tasks.t82.scene import table as table82
from dynagrade.tasks.t84.scene import table as table84
from dynagrade.tasks.t86.scene import table as table86
from dynagrade.yamlfile import read

ROOT = Path(__file__).resolve().parents[1] / "variants"


def _tables(task: str) -> Callable[[Path], object]:
    return {"8.2": table82, "8.3": t83.table, "8.4": table84, "8.5": t85.table,
            "8.6": table86}[task]  # fmt: skip


# (task, a column, its misspelling): renamed in the first row that has the column after row 2
CASES = [
    ("8.2", "delta", "detla"),
    ("8.2", "m1", "M1"),
    ("8.3", "angles", "angels"),
    ("8.3", "neglect_weight", "neglect_weights"),
    ("8.4", "f", "friction"),
    ("8.4", "supplementary", "suplementary"),
    ("8.5", "ydot0", "y_dot0"),
    ("8.5", "notes", "note"),
    ("8.6", "b", "B"),
    ("8.6", "supplementary_parsed", "supplementary_parse"),
]


def _copy_with(task: str, tmp: Path, key: str, new: str) -> tuple[Path, int, int]:
    """Copy the task's table into ``tmp`` with a row's ``key`` renamed; return the copy, the
    row's index and the line."""
    source = ROOT / task / "table.yaml"
    data, marks = read(source)
    k = next(k for k, row in enumerate(data["rows"]) if k >= 2 and key in row)
    line = marks[("rows", k, key)]
    lines = source.read_text(encoding="utf-8").splitlines(keepends=True)
    head, sep, rest = lines[line - 1].partition(f"{key}:")
    assert sep, f"{source}:{line} does not start with {key}:"
    lines[line - 1] = f"{head}{new}:{rest}"
    out = tmp / "table.yaml"
    out.write_text("".join(lines), encoding="utf-8")
    return out, k, line


@pytest.mark.parametrize(("task", "key", "typo"), CASES)
def test_misspelled_column_names_file_line_and_key(
    tmp_path: Path, task: str, key: str, typo: str
) -> None:
    path, k, line = _copy_with(task, tmp_path, key, typo)
    with pytest.raises(ValueError) as err:
        _tables(task)(tmp_path)
    message = str(err.value)
    assert f"{path}:{line}: rows.{k}.{typo}: Extra inputs are not permitted" in message


@pytest.mark.parametrize("task", ["8.2", "8.3", "8.4", "8.5", "8.6"])
def test_added_key_is_an_error(tmp_path: Path, task: str) -> None:
    """A key no row has (an author's guess at a column) after the first row's variant."""
    source = ROOT / task / "table.yaml"
    _, marks = read(source)
    line = marks[("rows", 0, "variant")]
    lines = source.read_text(encoding="utf-8").splitlines(keepends=True)
    indent = lines[line - 1][: len(lines[line - 1]) - len(lines[line - 1].lstrip(" -"))]
    lines.insert(line, " " * len(indent) + "answer_unit: N\n")
    (tmp_path / "table.yaml").write_text("".join(lines), encoding="utf-8")
    with pytest.raises(ValueError, match=rf"table\.yaml:{line + 1}: rows\.0\.answer_unit: Extra"):
        _tables(task)(tmp_path)


@pytest.mark.parametrize("task", ["8.2", "8.3", "8.4", "8.5", "8.6"])
def test_bundled_tables_read_with_their_notes(task: str) -> None:
    rows = _tables(task)(ROOT / task)
    assert len(rows) == 31  # type: ignore[arg-type]
    assert any(r.doubts or r.corrections for r in rows.values())  # type: ignore[attr-defined]


@pytest.mark.parametrize(("key", "typo"), [("corrections", "corections"), ("tau", "tua")])
def test_81_row_names_file_line_and_key(tmp_path: Path, key: str, typo: str) -> None:
    """8.1 keeps each row in its variant file: the same rule there."""
    source = ROOT / "8.1" / "v05.yaml"
    text = source.read_text(encoding="utf-8")
    line = next(n for n, t in enumerate(text.splitlines(), 1) if t.lstrip().startswith(f"{key}:"))
    path = tmp_path / "v05.yaml"
    path.write_text(text.replace(f"{key}:", f"{typo}:", 1), encoding="utf-8")
    shutil.copy(ROOT / "8.1" / "schemes.yaml", tmp_path / "schemes.yaml")
    with pytest.raises(ValueError) as err:
        load_scene(path)
    message = str(err.value)
    if key == "tau":  # a given: the validator names it, at the line of ``given:``
        given = next(n for n, t in enumerate(text.splitlines(), 1) if t.startswith("given:"))
        assert f"{path}:{given}: given: unknown quantity 'tua'" in message
    else:
        assert f"{path}:{line}: {typo}: Extra inputs are not permitted" in message
