"""Turn a solved 8.1 scene into an AnswerKey: reference answers, derivation, mistake models."""

from __future__ import annotations

import math

import sympy as sp

from dynagrade.algebra import SolveError
from dynagrade.expr import polynomial_text
from dynagrade.models import (
    Answer,
    AnswerKey,
    DerivationStep,
    ExpressionAnswer,
    QuantityAnswer,
    Tolerance,
)
from dynagrade.tasks.t81.equations import Physics, path_expression
from dynagrade.tasks.t81.scene import PATH, QUANTITIES, Scene
from dynagrade.tasks.t81.solver import Solution, solve
from dynagrade.units import ureg

NOMINAL_PATH_SPAN = "l cos(alpha)"
"""Where the landing point is not fixed (variant 22), the path is compared over AB's own span."""


def to_display(name: str, si_value: float) -> float:
    """Convert an SI value of quantity ``name`` into the unit the sheet asks for."""
    spec = QUANTITIES[name]
    if spec.si_unit == spec.display_unit:
        return si_value
    return float(ureg.Quantity(si_value, spec.si_unit or "dimensionless").to(spec.display_unit).m)


def path_domain(sol: Solution) -> tuple[float, float]:
    """Return the x-range of the flight B->C in m (over AB's span where C is not fixed)."""
    v = sol.values
    if "d" in v:
        return (0.0, v["d"])
    return (0.0, v["l"] * math.cos(v["alpha"]) if "l" in v else 1.0)


def answers(sol: Solution) -> dict[str, Answer]:
    """Return the reference answers the variant asks for, at full precision."""
    out: dict[str, Answer] = {}
    overrides = sol.scene.variant.tolerance
    for name in sol.scene.variant.determine:
        tol = overrides.get(name, Tolerance())
        if name == PATH:
            c1, c2 = path_expression(sol["alpha"], sol["v_B"], sol.scene, sol.physics)
            out[name] = ExpressionAnswer(
                name=name, label="y(x) on BC", expr=polynomial_text((0, c1, c2), "x"), variable="x",
                unit="m", domain=path_domain(sol), tolerance=tol,
            )  # fmt: skip
            continue
        spec = QUANTITIES[name]
        out[name] = QuantityAnswer(
            name=name, label=spec.label, value=to_display(name, sol[name]),
            unit=spec.display_unit, display_unit=spec.display_unit, tolerance=tol,
        )  # fmt: skip
    return out


def steps(sol: Solution) -> tuple[DerivationStep, ...]:
    """Return the derivation: one line per block, in the order it was solved."""
    out = []
    for block in sol.plan.blocks:
        eqs = "; ".join(eq.text for eq in block.equations)
        found = ", ".join(
            f"{QUANTITIES[str(u)].label} = {to_display(str(u), sol[str(u)]):.4g}"
            f" {QUANTITIES[str(u)].display_unit}".rstrip()
            for u in block.unknowns
        )
        out.append(DerivationStep(text=f"{eqs}  ⇒  {found}"))
    return tuple(out)


def mistake_scenes(scene: Scene) -> dict[str, tuple[Scene, Physics]]:
    """Return the named mistake models that apply to this scene, as (scene, physics) pairs."""
    out: dict[str, tuple[Scene, Physics]] = {"g=10": (scene, Physics(g=sp.Integer(10)))}
    given = scene.given_values()
    if given.get("f", 0) != 0:
        forgot = scene.variant.model_copy(update={"given": {**scene.variant.given, "f": "0"}})
        out["friction-forgotten"] = (scene.model_copy(update={"variant": forgot}), Physics())
    if given.get("f", 1) != 0 or "f" in scene.variant.nonzero:
        out["friction-sign"] = (scene, Physics(friction_sign=-1))
    return out


def mistakes(scene: Scene, reference: Solution) -> dict[str, dict[str, float]]:
    """Return what each applicable mistake model gives, where it differs from the reference."""
    out: dict[str, dict[str, float]] = {}
    for name, (wrong_scene, physics) in mistake_scenes(scene).items():
        try:
            sol = solve(wrong_scene, "numeric", physics=physics)
        except SolveError:
            continue  # the mistake leads to no admissible answer: it cannot be what was submitted
        values = {
            n: to_display(n, sol[n])
            for n in scene.variant.determine
            if n != PATH
            and n in sol.values
            and not math.isclose(sol[n], reference[n], rel_tol=1e-9, abs_tol=1e-12)
        }
        if values:
            out[name] = values
    return out


def answer_key(scene: Scene) -> AnswerKey:
    """Solve the scene exactly (numerically if sympy cannot) and build its AnswerKey."""
    try:
        sol = solve(scene, "exact")
    except NotImplementedError:
        sol = solve(scene, "numeric")
    return AnswerKey(
        task="8.1", variant=scene.variant.variant, scene_hash=scene.digest(), method=sol.method,
        answers=answers(sol), mistakes=mistakes(scene, sol), steps=steps(sol),
    )  # fmt: skip
