"""Solve a task 8.2 variant: v1 and a1 of body 1 after it has moved s from rest.

Method 1 (the task's): the theorem of the change in kinetic energy, A(s) v1^2/2 = W(0 -> s),
with friction and rolling resistance working on the path.  Method 2: integrate the equation of
motion from rest until body 1 has moved s.  a1 comes from the equation of motion at s.
The generalized coordinate is the travel of body 1 (``s1`` in the bundled variants; any name in
an author's own, with ``coordinate.meaning`` saying what it is).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from dynagrade.constants import g as G_SI
from dynagrade.scene.dynamics import Motion1, compile_motion, energy_theorem, integrate
from dynagrade.scene.model import Model
from dynagrade.tasks.common import by_content
from dynagrade.tasks.t82.scene import Row, Variant, load_variant, row_values, table

COORDINATE = "s1"
UNIT_FACTORS = {"": 1.0, "m": 1.0, "kg": 1.0, "deg": 1.0, "cm": 0.01}


@dataclass(frozen=True)
class Result:
    """The answers of one variant (SI) and how they were found."""

    v1: float
    a1: float
    method: str


def values(
    variant: Variant, row: Row, *, g: float = G_SI, overrides: dict[str, float] | None = None
) -> dict[str, float]:
    """Return every scene parameter's value: the row's givens, then the assumed ones, and g.

    ``overrides`` replace givens before the assumed values are worked out, so an assumption
    such as ``l = 4*R2`` follows a perturbed R2.
    """
    out = row_values(row) | (overrides or {})
    where = f"task 8.2, variant {variant.variant}"
    for name, assumed in variant.assumed.items():
        if name in out:
            raise ValueError(f"{where}: assumed {name} is given by the table")
        if isinstance(assumed.value, str):
            from dynagrade.expr import parse

            expr = parse(assumed.value, set(out))
            out[name] = float(expr.evaluate({k: v for k, v in out.items()}))
        else:
            out[name] = float(assumed.value) * UNIT_FACTORS[assumed.unit]
    params = set(variant.scene.parameters)
    missing = params - set(out)
    if missing:
        raise ValueError(f"{where}: no value for scene parameter(s) {', '.join(sorted(missing))}")
    unused = set(row_values(row)) - params - set(variant.cancels) - {"s"}
    if unused:
        raise ValueError(f"{where}: given(s) {', '.join(sorted(unused))} enter no equation "
                         "(use them in the scene or document them under cancels)")  # fmt: skip
    return out | {"g": g}


def _build_model(path: Path) -> tuple[Variant, Model]:
    variant = load_variant(path)
    if len(variant.scene.coordinates) != 1:
        raise ValueError(f"{path}: scene.coordinates: one coordinate, the travel of the body "
                         f"whose v1 and a1 are asked (the book's [{COORDINATE}])")  # fmt: skip
    return variant, Model(variant.scene)


_model = by_content(_build_model)  # one model per variant file, whatever folder holds it


def motion(
    path: Path, *, overrides: dict[str, float] | None = None, g: float = G_SI
) -> tuple[Motion1, float]:
    """Return the compiled motion of a variant file and the distance s (m) to travel."""
    variant, model = _model(path)
    row = table(path.parent)[variant.variant]
    vals = values(variant, row, g=g, overrides=overrides)
    params = {k: v for k, v in vals.items() if k in model.symbols}
    return compile_motion(model, params), vals["s"]


def solve(path: Path, method: str = "energy", **kw: object) -> Result:
    """Solve a variant file by ``energy`` (the theorem) or ``ode`` (integration)."""
    mo, s = motion(path, **kw)  # type: ignore[arg-type]
    if method == "energy":
        v1, a1 = energy_theorem(mo, s)
    else:
        v1, a1 = integrate(mo, s)
    if not (math.isfinite(v1) and math.isfinite(a1)):
        raise ValueError(f"{path}: no finite answer")
    return Result(v1, a1, method)
