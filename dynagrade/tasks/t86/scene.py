"""Task 8.6 records: a row of Table 5 and the reconstructed two-degree-of-freedom scene.

Table 5 is symbolic: masses are multiples of m, radii of gyration multiples of r, and P, M, f,
b are letters.  The answers are therefore expressions in those letters (and g).  A variant file
``variants/8.6/vNN.yaml`` names its masses ``m1`` … ``m5`` (and gyration radii ``i2y``,
``i3y``) exactly as the table's columns; :func:`substitutions` replaces them by the row's
multiples (``m1 = 2 m``).  ``check_values`` gives every remaining letter a number (SI) for the
numerical checks and the grading ranges; no number of the problem itself is typed anywhere else.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Literal

import sympy as sp
import yaml
from pydantic import Field

from dynagrade.models import Record, Tolerance
from dynagrade.resources import variants_dir
from dynagrade.scene.expressions import value
from dynagrade.scene.model import Model
from dynagrade.scene.model import Scene as EngineScene
from dynagrade.tasks.common import by_content, load_record
from dynagrade.yamlfile import TableRow, load_rows

VARIANTS_DIR = variants_dir("8.6")
MASSES = ("m1", "m2", "m3", "m4", "m5", "m6", "m7")
GYRATIONS = ("i2y", "i3y")
COORDINATE_NAMES = {"x": "x", "ξ": "xi", "φ": "phi", "φ1": "phi1", "φ2": "phi2",
                    "x1": "x1", "x2": "x2"}  # fmt: skip
"""The table's generalized coordinates and the names a student types for them."""
INITIAL_NAMES = {"x0": "x0", "ξ0": "xi0", "ẋ0": "xdot0", "ξ̇0": "xidot0", "φ̇10": "phidot10",
                 "ẋ20": "xdot20"}  # fmt: skip
"""The table's initial values and the letters the answers use for them."""
ANGULAR = ("phi", "phi1", "phi2")


class Row(TableRow):
    """One row of Table 5 as transcribed (``None`` = not given)."""

    variant: int | str
    m1: str | None = None
    m2: str | None = None
    m3: str | None = None
    m4: str | None = None
    m5: str | None = None
    m6: str | None = None
    m7: str | None = None
    i2y: str | None = None
    i3y: str | None = None
    P: list[str] | None = None
    M: list[str] | None = None
    f: str | None = None
    b: str | None = None
    q1: str
    q2: str
    q10: str
    q20: str
    qdot10: str
    qdot20: str
    supplementary: str | None = None
    supplementary_parsed: dict[str, str] | None = None
    supplementary_resolved: str | None = None
    """A "the same" (ditto) note resolved to the note it repeats (read in ``supplementary_parsed``)."""

    def coordinates(self) -> tuple[str, str]:
        """Return the typed names of the recommended coordinates (``xi`` for ξ)."""
        return COORDINATE_NAMES[self.q1], COORDINATE_NAMES[self.q2]

    def initial(self) -> tuple[tuple[str, str], tuple[str, str]]:
        """Return ((q10, q20), (q'10, q'20)) as letters of the answers or "0"."""

        def name(cell: str) -> str:
            return cell if cell == "0" else INITIAL_NAMES[cell]

        return (name(self.q10), name(self.q20)), (name(self.qdot10), name(self.qdot20))

    def letters(self) -> list[str]:
        """Return the letters the row gives: forces, moments, f, b, nonzero initial values."""
        out = [*(self.P or []), *(self.M or [])]
        out += [c for c in (self.f, self.b) if c not in (None, "0")]  # type: ignore[misc]
        (a, b), (c, d) = self.initial()
        return out + [x for x in (a, b, c, d) if x != "0"]


class Assumed(Record):
    """A quantity the table does not give: an angle (``unit: deg``, a number) or an expression
    in the letters (``"2*r"``), with the reason."""

    value: str | float | int
    unit: Literal["", "deg"] = ""
    why: str
    changes_answer: bool
    """Whether the value changes an answer (then the sheet prints it): found by perturbing it,
    see :mod:`dynagrade.assumed`; ``tests/test_assumed.py`` checks the flag."""


class Variant(Record):
    """A reconstructed variant of Table 5 (``variants/8.6/vNN.yaml``; README there)."""

    task: Literal["8.6"]
    variant: str
    title: str
    picture: str
    assumptions: tuple[str, ...]
    reasoning: str
    assumed: dict[str, Assumed] = Field(default_factory=dict)
    letters: dict[str, str] = Field(default_factory=dict)
    """Letters the answers use beyond m, r, g and the row's (a length L …), with their meaning."""
    check_values: dict[str, float]
    """SI values of every letter of the answers (m, r, P, b, x0 …) for the numerical checks."""
    law_horizon: float = Field(default=2.0, gt=0.0)
    """Seconds over which the laws q(t) are sampled and integrated."""
    cancels: dict[str, str] = Field(default_factory=dict)
    tolerance: dict[str, Tolerance] = Field(default_factory=dict)
    scene: EngineScene


@functools.cache
def table(directory: Path = VARIANTS_DIR) -> dict[str, Row]:
    """Load Table 5 by variant id."""
    return load_rows(directory / "table.yaml", Row)  # errors name the file, line and key


@functools.cache
def horizontal(directory: Path = VARIANTS_DIR) -> frozenset[str]:
    """Return the variants the statement puts in a horizontal plane."""
    data = yaml.safe_load((directory / "table.yaml").read_text(encoding="utf-8"))
    return frozenset(str(v) for v in data["horizontal"])


def load_variant(path: Path) -> Variant:
    """Read and validate a variant file; errors name the file and the field."""
    variant = load_record(path, Variant)
    row = table(path.parent).get(variant.variant)
    if row is None:
        raise ValueError(f"{path}: field variant: {variant.variant!r} is not a row of Table 5")
    if variant.scene.coordinates != row.coordinates():
        raise ValueError(
            f"{path}: field scene.coordinates: expected {list(row.coordinates())}, the table's "
            f"q1, q2 = {row.q1}, {row.q2}"
        )
    return variant


def _model_of(path: Path) -> tuple[Variant, Model]:
    """Return the variant and its (symbolic) model."""
    variant = load_variant(path)
    return variant, Model(variant.scene)


model_of = by_content(_model_of)  # one model per variant file, whatever folder holds it


def substitutions(
    variant: Variant, row: Row, model: Model, *, bump: tuple[str, float] | None = None
) -> dict[sp.Symbol, sp.Expr]:
    """Return the row's values of the table-named parameters: m1 → 2 m, i2y → √2 r, assumed
    quantities, and (``bump``) one of them scaled by a factor, for the sensitivity check."""
    letters = {name: sp.Symbol(name, positive=True) for name in ("m", "r")}
    letters |= {n: s for n, s in model.symbols.items()}
    out: dict[sp.Symbol, sp.Expr] = {}
    cells = {n: getattr(row, n) for n in (*MASSES, *GYRATIONS)}
    for name, cell in (row.supplementary_parsed or {}).items():
        if name in cells and cells[name] is None:
            cells[name] = cells.get(cell) if cell in cells else cell
    for name, cell in cells.items():
        if name not in model.symbols:
            continue
        if cell is None:
            raise ValueError(f"scene parameter {name} is not given in row {row.variant}")
        where = f"row {row.variant}: {name}"
        expr = value(cell, letters, where) * (letters["m"] if name in MASSES else 1)
        out[model.symbols[name]] = expr
    for name, a in variant.assumed.items():
        if name not in model.symbols:
            raise ValueError(f"assumed {name!r} is not a scene parameter")
        expr = value(a.value, letters, f"assumed {name}")
        out[model.symbols[name]] = expr
    if bump is not None:
        name, factor = bump
        out[model.symbols[name]] = out[model.symbols[name]] * factor
    # Assumed expressions may use each other's names ("R = 2*r", "d = 3*R").
    for _ in range(3):
        out = {k: sp.sympify(v).subs(out) for k, v in out.items()}
    return out


def letter_symbols(model: Model) -> dict[str, sp.Symbol]:
    """Return the positive symbols of the answers' letters, by name (m, r, g and the scene's)."""
    out = {name: sp.Symbol(name, positive=True) for name in ("m", "r")}
    return out | dict(model.symbols)
