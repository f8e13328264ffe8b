"""Read an instructor's YAML file so that an error names the line and the key.

PyYAML's composer keeps the position (a *mark*) of every node; a pydantic error gives the path
of the field (``scene.connections.3.radius``).  :func:`read` keeps both, :func:`describe` joins
them: ``my.yaml:27: scene.connections.3 (slides).radius: Field required``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, Field, ValidationError

from dynagrade.models import Record

R = TypeVar("R", bound=BaseModel)
Marks = dict[tuple[str | int, ...], int]
"""Line (1-based) of each key or item, by its path from the top of the document."""


class Doubt(Record):
    """A doubt about one cell of a transcribed row (``column: row`` for the whole row)."""

    column: str
    text: str


class TableRow(Record):
    """What every row of a task's ``table.yaml`` may carry besides its columns: the
    transcription's notes, which only the instructor reads.  Any other key is an error (a
    misspelled column must never be read as "not given")."""

    doubts: tuple[Doubt | str, ...] = ()
    corrections: dict[str, str] = Field(default_factory=dict)
    """OCR corrections by column: what was printed and why it was read otherwise."""
    notes: str | None = None


def read(path: Path) -> tuple[Any, Marks]:
    """Return the YAML data of ``path`` and the line of every key and list item in it."""
    text = path.read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    marks: Marks = {}
    node = yaml.compose(text, Loader=yaml.SafeLoader)
    if node is not None:
        _walk(node, (), marks)
    return data, marks


def _walk(node: yaml.Node, at: tuple[str | int, ...], marks: Marks) -> None:
    marks.setdefault(at, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        for key, item in node.value:
            here = (*at, str(key.value))
            marks[here] = key.start_mark.line + 1
            _walk(item, here, marks)
    elif isinstance(node, yaml.SequenceNode):
        for k, item in enumerate(node.value):
            _walk(item, (*at, k), marks)


def line_of(marks: Marks, loc: tuple[Any, ...]) -> tuple[int | None, str]:
    """Return the line of the deepest part of ``loc`` found in the file, and the path as it
    reads there; parts that are not in the file (a union's tag such as ``slides``) are shown in
    brackets and skipped, a missing last key is named at the line of its mapping."""
    found: tuple[str | int, ...] = ()
    line = marks.get((), None)
    shown = []
    for k, part in enumerate(loc):
        key = part if isinstance(part, int) else str(part)
        if (*found, key) in marks:
            found = (*found, key)
            line = marks[found]
            shown.append(str(part))
        elif k == len(loc) - 1:
            shown.append(str(part))  # a missing key: the line is its mapping's
        else:
            shown.append(f"({part})")
    return line, ".".join(shown).replace(".(", " (") or "(top level)"


def describe(path: Path, exc: Exception, marks: Marks) -> str:
    """Say where in the file a validation error is, one line per error (at most three)."""
    if not isinstance(exc, ValidationError):
        return f"{path}: {exc}"
    parts = []
    for err in exc.errors()[:3]:
        line, where = line_of(marks, tuple(err["loc"]))
        at = f"{path}:{line}" if line is not None else f"{path}"
        message = str(err["msg"]).removeprefix("Value error, ")
        parts.append(f"{at}: {where}: {message}")
    more = f" (+{exc.error_count() - 3} more)" if exc.error_count() > 3 else ""
    return "; ".join(parts) + more


def load(path: Path, record: type[R]) -> R:
    """Read a YAML file into a record; an error names the file, the line and the key."""
    try:
        data, marks = read(path)
    except OSError as exc:
        raise ValueError(f"{path}: cannot read the file: {exc}") from exc
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f"{path}:{mark.line + 1}" if mark is not None else f"{path}"
        raise ValueError(f"{at}: not valid YAML: {getattr(exc, 'problem', exc)}") from exc
    try:
        return record.model_validate(data)
    except ValidationError as exc:
        raise ValueError(describe(path, exc, marks)) from exc
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from exc


def load_rows(path: Path, record: type[R]) -> dict[str, R]:
    """Read the ``rows`` of a task's ``table.yaml`` into records by variant id; an error names
    the file, the line and the key of the row."""
    try:
        data, marks = read(path)
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the table: {exc}") from exc
    if not isinstance(data, dict) or not isinstance(data.get("rows"), list):
        raise ValueError(f"{path}:1: rows: missing (expected a list of rows)")
    out: dict[str, R] = {}
    for k, raw in enumerate(data["rows"]):
        try:
            row = record.model_validate(raw)
        except ValidationError as exc:
            shifted = ValidationError.from_exception_data(
                exc.title,
                [{"type": e["type"], "loc": ("rows", k, *e["loc"]), "input": e.get("input"),
                  "ctx": e.get("ctx", {})} if "ctx" in e else
                 {"type": e["type"], "loc": ("rows", k, *e["loc"]), "input": e.get("input")}
                 for e in exc.errors()],
            )  # fmt: skip
            raise ValueError(describe(path, shifted, marks)) from exc
        out[str(row.variant)] = row  # type: ignore[attr-defined]
    return out
