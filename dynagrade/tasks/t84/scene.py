"""Task 8.4 records: a row of Table 3, read into parameter values for the variant's scene.

Units: gravity forces and P are multiples of G = m g with m = 1 kg (every answer is independent
of m); R/r is a ratio; radii of gyration are expressions in the scene's radii (``"2*r"``,
``"r2*sqrt(2)"``).  The variant file (same format as 8.2's, ``task: "8.4"``) gives the radii it
assumes; the row's relations (``r2 = 2 r3``) are checked against them.
"""

from __future__ import annotations

import functools
from fractions import Fraction
from pathlib import Path

from dynagrade.constants import MASS_UNIT_KG
from dynagrade.constants import g as G_SI
from dynagrade.expr import parse
from dynagrade.resources import variants_dir
from dynagrade.tasks.common import resolve
from dynagrade.tasks.t82.scene import Variant
from dynagrade.yamlfile import TableRow, load_rows

VARIANTS_DIR = variants_dir("8.4")


class Row(TableRow):
    """One row of Table 3 (``None`` = not given)."""

    variant: int | str
    G1: str | None = None
    G2: str | None = None
    G3: str | None = None
    G4: str | None = None
    R_over_r: str | None = None
    i2x: str | None = None
    i3x: str | None = None
    P: str | None = None
    f: str | None = None
    supplementary: str | None = None
    supplementary_parsed: dict[str, str] | None = None


@functools.cache
def table(directory: Path = VARIANTS_DIR) -> dict[str, Row]:
    """Load Table 3 by variant id."""
    return load_rows(directory / "table.yaml", Row)  # errors name the file, line and key


def _fraction(text: str) -> float:
    return float(Fraction(text))


def values(
    variant: Variant, row: Row, *, g: float = G_SI, overrides: dict[str, float] | None = None
) -> dict[str, float]:
    """Return every parameter value: assumed radii first, then the row (masses, P, f, R/r, i).

    ``overrides`` replace row values before anything derived from them is worked out.
    """
    overrides = overrides or {}
    where = f"task 8.4, variant {variant.variant}"
    out: dict[str, float] = {"g": g} | _row_plain(row, g)
    out |= {k: v for k, v in overrides.items() if k not in ("i2", "i3")}
    # Assumed values and the row's radii of gyration (expressions in radii) may refer to each
    # other in any order: resolve whatever is ready until nothing is left.
    pending: dict[str, str | float] = {n: a.value for n, a in variant.assumed.items()}
    units = {n: a.unit for n, a in variant.assumed.items()}
    for col, name in (("i2x", "i2"), ("i3x", "i3")):
        text = getattr(row, col)
        if text is not None:
            pending[name] = overrides.get(name, text)
    out |= resolve(pending, out, units, where)
    for name, relation in (row.supplementary_parsed or {}).items():
        want = float(parse(relation, set(out)).evaluate(out))
        if name not in out or abs(out[name] - want) > 1e-12 * max(1.0, abs(want)):
            raise ValueError(
                f"{where}: the table says {name} = {relation}; the scene's values break it"
            )
    return out


def _row_plain(row: Row, g: float = G_SI) -> dict[str, float]:
    out: dict[str, float] = {}
    for k in ("G1", "G2", "G3", "G4"):
        raw = getattr(row, k)
        if raw is not None:
            out[f"m{k[1]}"] = _fraction(raw) * MASS_UNIT_KG
    if row.P is not None:
        out["P"] = _fraction(row.P) * MASS_UNIT_KG * g  # P is a multiple of G = m g
    if row.f is not None:
        out["f"] = float(row.f)
    if row.R_over_r is not None:
        out["R_over_r"] = _fraction(row.R_over_r)
    return out


def givens(row: Row) -> list[str]:
    """Return the parameter names the row gives (for the sensitivity check)."""
    names = list(_row_plain(row))
    names += [n for col, n in (("i2x", "i2"), ("i3x", "i3")) if getattr(row, col) is not None]
    return names
