"""Mechanical checks of one 8.1 variant: well posed, every given matters, physics sane.

Each check returns a :class:`Check`; ``dynagrade check`` prints them and fails on any failure.
"""

from __future__ import annotations

import math

import sympy as sp

from dynagrade import algebra
from dynagrade.algebra import SolveError
from dynagrade.models import Record
from dynagrade.tasks.t81.equations import path_expression
from dynagrade.tasks.t81.scene import PATH, Scene
from dynagrade.tasks.t81.simulate import simulate
from dynagrade.tasks.t81.solver import Solution, _compiled, solve

SIMULATION_RTOL = 1e-6
SENSITIVITY_STEP = 1e-5
ZERO_STEP = 1e-2


class Check(Record):
    """The result of one check of one variant."""

    variant: str
    name: str
    ok: bool
    message: str


def answer_vector(sol: Solution) -> list[float]:
    """Return the asked answers as numbers (the path by its two coefficients)."""
    out: list[float] = []
    for name in sol.scene.variant.determine:
        if name == PATH:
            out.extend(path_expression(sol["alpha"], sol["v_B"], sol.scene, sol.physics))
        else:
            out.append(sol[name])
    return out


def check_scene(scene: Scene) -> list[Check]:
    """Run every check on a scene; a failed solve fails the first check and skips the rest."""
    vid = scene.variant.variant

    def result(name: str, ok: bool, message: str) -> Check:
        return Check(variant=vid, name=name, ok=ok, message=message)

    try:
        exact = solve(scene, "exact")
    except (SolveError, ValueError) as exc:
        return [result("well-posed", False, str(exc))]
    out = [well_posed(exact, result)]
    for method in ("closed", "numeric"):
        other = solve(scene, method)
        worst = max(_rel(other[k], exact[k]) for k in exact.values)
        out.append(result(f"{method} agrees", worst < 1e-9, f"max relative difference {worst:.1e}"))
    sim = simulate(exact)
    worst = max(_rel(sim[k], exact[k]) for k in sim)
    out.append(result("simulation agrees", worst < SIMULATION_RTOL,
                      f"ODE with events vs exact: max relative difference {worst:.1e}"))  # fmt: skip
    out.extend(sensitivity(exact, result))
    return out


def well_posed(sol: Solution, result) -> Check:  # type: ignore[no-untyped-def]
    """Each block's Jacobian is regular at the solution: the givens fix the unknowns locally."""
    eqs = [eq for b in sol.plan.blocks for eq in b.equations]
    givens = {s: sp.Float(sol.values[str(s)]) for s in sol.plan.givens}
    residuals = _compiled(eqs, givens)
    values = {s: v for s, v in ((sp.Symbol(k, real=True), x) for k, x in sol.values.items())}
    worst = max(algebra.jacobian_condition(b, values, residuals) for b in sol.plan.blocks)
    ok = math.isfinite(worst) and worst < 1e10
    return result(
        "well-posed", ok, f"{len(sol.plan.blocks)} blocks, worst Jacobian condition {worst:.2g}"
    )


def sensitivity(sol: Solution, result) -> list[Check]:  # type: ignore[no-untyped-def]
    """Every given changes some answer: perturb it slightly and re-solve.

    A given at the end of its range (a rock face at beta = 90 deg) is moved inwards instead.
    """
    base = answer_vector(sol)
    out = []
    for name in sol.scene.variant.given:
        value = sol.values[name]
        # A zero given (v_A = 0) may act only to second order: bump it by a finite amount.
        step = SENSITIVITY_STEP * abs(value) if value else ZERO_STEP
        try:
            try:
                moved = answer_vector(solve(_bump(sol.scene, name, value + step), "closed"))
            except SolveError as exc:
                if "out of range" not in str(exc):
                    raise
                step = -step
                moved = answer_vector(solve(_bump(sol.scene, name, value + step), "closed"))
        except SolveError as exc:
            if value == 0 and "too few givens" in str(exc):
                out.append(result(f"{name} matters", True, f"{name} = 0 removes a term "
                                  f"(structural): with {name} != 0 {exc}"))  # fmt: skip
            else:
                out.append(result(f"{name} matters", False, f"perturbed {name}: {exc}"))
            continue
        change = max(_rel(a, b) for a, b in zip(moved, base, strict=True))
        out.append(result(f"{name} matters", change > 1e-9,
                          f"{name} {value:.4g} -> {value + step:.4g} (SI) moves the answers by "
                          f"{change:.1e} (relative)"))  # fmt: skip
    return out


def _bump(scene: Scene, name: str, si_value: float) -> Scene:
    from dynagrade.tasks.t81.scene import QUANTITIES

    unit = QUANTITIES[name].si_unit
    given = {**scene.variant.given, name: f"{si_value!r} {unit}".strip()}
    return scene.model_copy(update={"variant": scene.variant.model_copy(update={"given": given})})


def _rel(a: float, b: float) -> float:
    return abs(a - b) / max(abs(b), 1e-12)
