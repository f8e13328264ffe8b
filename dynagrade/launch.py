"""The console script: a warm ``dynagrade solve TASK VARIANT [--json]`` answers before typer loads.

Importing typer (and the pydantic it pulls in) is most of what a warm ``solve`` costs, so the
script first looks for exactly that command line's printed answer in the key cache (the entry the
typer command itself writes, under the same address).  Any other command line, a cache that is
off, or an answer not cached yet goes to the typer app (:mod:`dynagrade.cli`), which computes,
stores and prints it; the output is the same either way.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

SOLVE_TEXT = "solve-text"
SOLVE_JSON = "solve-json"
"""Cache kinds of ``solve``'s printed output (text, ``--json``)."""


def cached_solve(argv: Sequence[str]) -> str | None:
    """Return the cached output of ``solve TASK VARIANT [--json]``, or None to ask typer."""
    if not argv or argv[0] != "solve":
        return None
    rest = list(argv[1:])
    as_json = rest.count("--json") == 1
    if as_json:
        rest.remove("--json")
    if len(rest) != 2 or any(a.startswith("-") for a in rest):
        return None
    from dynagrade import cache
    from dynagrade.tasks.registry import MODULES, get_task

    task_id, variant = rest
    if not cache.enabled() or task_id not in MODULES:
        return None
    task = get_task(task_id)
    try:
        path = task.path(variant)
    except ValueError:
        return None  # typer prints the error
    kind = SOLVE_JSON if as_json else SOLVE_TEXT
    payload = cache.read(kind, task.digest(kind, path))
    return None if payload is None else payload.decode()


def main() -> None:
    """Entry point of the ``dynagrade`` console script."""
    text = cached_solve(sys.argv[1:])
    if text is not None:
        print(text)
        return
    from dynagrade.cli import main as typer_main

    typer_main()


if __name__ == "__main__":
    main()
