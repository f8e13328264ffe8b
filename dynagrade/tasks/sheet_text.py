"""Rows the tasks' ``sheet_data`` share: assumed values, and what only the instructor reads.

The sheet prints an assumed value only when it changes an answer (its ``changes_answer`` flag,
see :mod:`dynagrade.assumed`), marked :data:`ASSUMED_NOTE`; why it was assumed, and that the
others cancel, goes to the instructor's key (``SheetData.key_notes``).  Text here is in the
variant files' notation (``R2``, ``4*R2``); :func:`dynagrade.sheets.textbook` typesets it.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Callable, Mapping, Sequence
from typing import Protocol

from dynagrade.models import DataRow

ASSUMED_NOTE = "assumed: figure lost"
"""The note of every assumed value on a student's sheet."""


class AssumedValue(Protocol):
    """An ``assumed:`` entry of a variant file (8.2-8.5 and 8.6 share this shape)."""

    @property
    def value(self) -> float | int | str: ...
    @property
    def unit(self) -> str: ...
    @property
    def why(self) -> str: ...
    @property
    def changes_answer(self) -> bool: ...


def value_text(value: float | int | str, unit: str) -> str:
    """Return ``30°``, ``10 cm``, ``4*R2 m`` (an expression keeps its unit), ``0.15``."""
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    text = str(value)
    if unit == "deg":
        return f"{text}°" if not isinstance(value, str) else f"({text})°"
    return f"{text} {unit}".strip()


def assumed_rows(
    assumed: Mapping[str, AssumedValue], symbol: Callable[[str], str] = str
) -> tuple[list[DataRow], list[str]]:
    """Return the sheet's rows of the assumed values that change an answer, and the key's notes."""
    rows, notes = [], []
    for name, a in assumed.items():
        shown = value_text(a.value, a.unit)
        where = "printed on the sheet" if a.changes_answer else "not on the sheet (cancels)"
        notes.append(f"Assumed {name} = {shown}, {where}: {a.why}")
        if a.changes_answer:
            rows.append(DataRow(symbol=symbol(name), text=shown, note=ASSUMED_NOTE))
    return rows, notes


def answer_help(
    help_text: str, examples: Mapping[str, str], asked: Sequence[str], **fields: str
) -> str:
    """Return the task's answer help with the examples of the answers asked, in their order.

    ``examples`` keys are answer names or patterns (``a*``); ``{name}`` in an example is the
    answer's name, other ``{...}`` fields (the coordinates ``q1``, ``q2``) come from ``fields``.
    """
    shown, used = [], set()
    for name in asked:
        key = next((k for k in examples if fnmatch.fnmatchcase(name, k)), None)
        if key is not None and key not in used:  # one example per pattern: a1, not a1 and a3
            used.add(key)
            shown.append(examples[key].format(name=name, **fields))
    text = help_text.format(**fields)
    if not shown:
        return text
    return f"{text} Example{'s' if len(shown) > 1 else ''}: " + "; ".join(shown) + "."
