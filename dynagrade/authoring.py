"""Start an instructor's own variant from a bundled one: ``dynagrade new``.

A variant file finds its numbers in the ``table.yaml`` beside it (one row per variant id), so a
starting copy is two things: the variant file, renamed to its own id, and its table row, added
to (or starting) the table of the folder it is written to.  Nothing existing is overwritten.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from dynagrade.manifest import write_atomic
from dynagrade.tasks.common import variant_file

_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")
_VARIANT_LINE = re.compile(r'^variant:\s*"?[^"\n]*"?\s*$', re.MULTILINE)


def new_variant(task: str, source: str, out: Path, variant: str | None = None) -> list[Path]:
    """Write a copy of bundled variant ``source`` of ``task`` to ``out`` under the id ``variant``
    (default: the file's stem) and its table row to ``out``'s folder; return the files written.

    Raises ValueError (naming the file) if ``out`` exists, if the folder's table already has a
    row with that id, or if the id is not a plain name.
    """
    from dynagrade.tasks.registry import get_task

    t = get_task(task)
    directory = Path(t.directory)  # type: ignore[attr-defined]
    src = variant_file(directory, task, source)
    vid = variant or out.stem
    if not _ID.fullmatch(vid):
        raise ValueError(f"{out}: the variant id {vid!r} must be letters, digits, - or _ "
                         "(give --variant)")  # fmt: skip
    if out.exists():
        raise ValueError(f"{out}: exists already (nothing was written)")
    text = src.read_text(encoding="utf-8")
    if not _VARIANT_LINE.search(text):
        raise ValueError(f"{src}: no top-level 'variant:' line to rename")
    body = _VARIANT_LINE.sub(f'variant: "{vid}"', text, count=1)
    header = (f"# Started from variant {source} of task {task} by `dynagrade new` "
              f"({src.name}); its numbers are row {vid!r} of the table.yaml beside this file.\n"
              "# Check it with: dynagrade check --file <this file> -v\n")  # fmt: skip
    written = []
    table = directory / "table.yaml"
    if table.is_file():
        written.append(_add_row(table, source, out.parent / "table.yaml", vid))
    out.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(out, header + body)
    return [out, *written]


def _add_row(source_table: Path, source: str, target: Path, vid: str) -> Path:
    """Copy row ``source`` of a task's table into ``target`` as row ``vid`` (a new table starts
    with the source's header keys; a list naming the source variant names the copy too)."""
    data = yaml.safe_load(source_table.read_text(encoding="utf-8"))
    rows = [r for r in data["rows"] if str(r["variant"]) == source]
    if not rows:
        raise ValueError(f"{source_table}: no row {source!r}")
    row = dict(rows[0]) | {"variant": vid}
    if target.is_file():
        table: dict[str, Any] = yaml.safe_load(target.read_text(encoding="utf-8")) or {}
        if str(table.get("task", data.get("task"))) != str(data.get("task")):
            raise ValueError(f"{target}: a table of task {table.get('task')}, not {data['task']}")
        if any(str(r.get("variant")) == vid for r in table.get("rows", [])):
            raise ValueError(f"{target}: has a row {vid!r} already (nothing was written)")
    else:
        table = {k: v for k, v in data.items() if k != "rows"} | {"rows": []}
    for key, value in list(table.items()):
        if key != "rows" and isinstance(value, list) and source in {str(v) for v in value}:
            table[key] = [*value, vid]
    table["rows"] = [*table.get("rows", []), row]
    write_atomic(target, yaml.safe_dump(table, sort_keys=False, allow_unicode=True, width=100))
    return target


__all__ = ["new_variant"]
