"""Write each assumed value's ``changes_answer`` flag into the bundled variant files.

Perturbs every ``assumed:`` value (see :mod:`dynagrade.assumed`), re-solves, and sets the flag
in place (the one-line entry ``name: {value: ..., why: "..."}`` gains or updates
``changes_answer``); nothing else in the file changes.  ``tests/test_assumed.py`` checks the
files agree with a fresh sweep.  Usage: ``python scripts/flag_assumed.py [8.2 ...]``.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

from dynagrade.assumed import sensitivity
from dynagrade.tasks.registry import VARIANTS_ROOT

ENTRY = re.compile(r"^  (?P<name>[A-Za-z_][A-Za-z0-9_']*): \{(?P<body>.*)\}$")
FLAG = re.compile(r",\s*changes_answer: (true|false)")


def flag_file(path: Path) -> dict[str, list[str]]:
    """Set the flags of one file; return the sensitivity found."""
    found = sensitivity(path)
    if found:
        write_flags(path, {name: bool(changed) for name, changed in found.items()})
    return found


def write_flags(path: Path, flags: dict[str, bool]) -> None:
    """Set ``changes_answer`` of each assumed entry of ``path`` as ``flags`` says."""
    lines = path.read_text(encoding="utf-8").split("\n")
    inside = False
    for i, line in enumerate(lines):
        if line.startswith("assumed:"):
            inside = True
            continue
        if inside and not line.startswith("  "):
            inside = False
        m = ENTRY.match(line) if inside else None
        if m is None:
            continue
        body = FLAG.sub("", m["body"])
        flag = "true" if flags[m["name"]] else "false"
        lines[i] = f"  {m['name']}: {{{body}, changes_answer: {flag}}}"
    path.write_text("\n".join(lines), encoding="utf-8")


def main(tasks: list[str]) -> None:
    """Flag every variant file of the given tasks (all tasks by default)."""
    for task in tasks or ["8.2", "8.3", "8.4", "8.5", "8.6"]:
        for path in sorted((VARIANTS_ROOT / task).glob("*.yaml")):
            if path.name in ("task.yaml", "table.yaml"):
                continue
            found = flag_file(path)
            if found:
                print(path.relative_to(VARIANTS_ROOT), found)


if __name__ == "__main__":
    main(sys.argv[1:])
