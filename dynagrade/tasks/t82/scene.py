"""Task 8.2 records: a row of Table 1 and the reconstructed scene that goes with it.

The row's numbers stay in ``variants/8.2/table.yaml`` (one transcription, one place); a variant
file ``variants/8.2/vNN.yaml`` holds the reconstruction: the engine scene, values the table does
not give (``assumed``, each with its reason), and givens documented as cancelling.

Units: masses are multiples of m (m = 1 kg: every answer is independent of m), radii in cm,
angles in degrees, δ in cm, s in m, as in the table; the solver converts to SI.
"""

from __future__ import annotations

import functools
from fractions import Fraction
from pathlib import Path
from typing import Literal

from pydantic import Field

from dynagrade.constants import MASS_UNIT_KG
from dynagrade.models import Record, Tolerance
from dynagrade.resources import variants_dir
from dynagrade.scene.model import Scene as EngineScene
from dynagrade.yamlfile import TableRow

VARIANTS_DIR = variants_dir("8.2")
COLUMNS = ("m1", "m2", "m3", "m4", "R2", "R3", "i2", "i3", "alpha", "beta", "f", "delta", "s")
EXAMPLE_COLUMNS = ("m5", "r2", "r3", "R5", "l")
"""Columns only the worked example has (its roller 5, step radii and connecting rod)."""
CM = ("R2", "R3", "i2", "i3", "delta", "r2", "r3", "R5", "l")


class Row(TableRow):
    """One row of Table 1, as transcribed (``None`` = not given)."""

    variant: int | str
    m1: str | None = None
    m2: str | None = None
    m3: str | None = None
    m4: str | None = None
    R2: float | None = None
    R3: float | None = None
    i2: float | None = None
    i3: float | None = None
    alpha: float | None = None
    beta: float | None = None
    f: str | None = None
    delta: str | None = None
    s: str | None = None
    m5: str | None = None
    r2: float | None = None
    r3: float | None = None
    R5: float | None = None
    l: float | None = None  # noqa: E741  (the book's symbol for the rod length)


class Assumed(Record):
    """A value the table does not give, and why it was chosen.

    ``value`` is a number in ``unit`` (``"cm"``, ``"m"``, ``"deg"``, ``""``) or an expression in
    the other parameters (``"R2/2"``), evaluated in SI.
    """

    value: float | str
    unit: Literal["", "cm", "m", "deg", "kg"] = ""
    why: str
    changes_answer: bool
    """Whether the value changes an answer (then the sheet prints it): found by perturbing it,
    see :mod:`dynagrade.assumed`; ``tests/test_assumed.py`` checks the flag."""


class Coordinate(Record):
    """What the scene's coordinate is, as the sheet asks about it (an author's own problem).

    ``unit``: the unit its answers are given in (8.5: the amplitude and the law, and the row's
    y0, ẏ0 per s): ``cm``, ``mm``, ``m`` for a travel, ``rad``, ``deg`` for a turn;
    ``meaning``: what it measures, with its sense ("the turn of the drum, counter-clockwise").
    """

    unit: Literal["cm", "mm", "m", "rad", "deg"]
    meaning: str


class Variant(Record):
    """A reconstructed 8.2 variant."""

    task: Literal["8.2", "8.4", "8.5"]
    variant: str
    title: str
    picture: str
    assumptions: tuple[str, ...]
    reasoning: str
    assumed: dict[str, Assumed] = Field(default_factory=dict)
    cancels: dict[str, str] = Field(default_factory=dict, description="given -> why it cancels")
    scene: EngineScene
    tolerance: dict[str, Tolerance] = Field(default_factory=dict)
    coordinate: Coordinate | None = None
    """What the coordinate is (8.5; 8.2 reads only its meaning); left out: the book's (the
    travel of body 1 in 8.2, the downward deflection y of load 1 in cm in 8.5)."""


@functools.cache
def table(directory: Path = VARIANTS_DIR) -> dict[str, Row]:
    """Load Table 1 by variant id."""
    from dynagrade.yamlfile import load_rows

    return load_rows(directory / "table.yaml", Row)


def row_values(row: Row) -> dict[str, float]:
    """Return the row's given values in SI (masses in kg with m = 1 kg, angles in degrees)."""
    out: dict[str, float] = {}
    for name in COLUMNS + EXAMPLE_COLUMNS:
        raw = getattr(row, name)
        if raw is None:
            continue
        if name.startswith("m"):
            out[name] = float(Fraction(raw)) * MASS_UNIT_KG
        elif name == "s":
            out[name] = _number(str(raw))
        else:
            out[name] = float(raw) / 100.0 if name in CM else float(raw)
    return out


def _number(text: str) -> float:
    from dynagrade.expr import parse_number

    return float(parse_number(text))


def load_variant(path: Path) -> Variant:
    """Read and validate a variant file; errors name the file, the line and the field."""
    from dynagrade.yamlfile import load

    return load(path, Variant)
