"""Solve a task 8.1 scene: every quantity its givens determine, by one of three methods.

* ``exact``   -- ``sympy.solve`` block by block on the book's exact numbers (the reference);
* ``closed``  -- each block's symbolic solution, derived once and compiled with lambdify (fast);
* ``numeric`` -- the same blocks by bracketing root search (``brentq``) on compiled residuals;
* ``ode``     -- shooting: the motion equations' residuals come from integrating the particle's
  equations of motion with ``scipy.integrate.solve_ivp`` instead of their closed forms.

All three return SI values at full precision; :func:`answer_key` turns one into an AnswerKey.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
import sympy as sp
import yaml
from scipy.integrate import solve_ivp

from dynagrade import algebra
from dynagrade.algebra import Domain, Equation, Plan, Residual, SolveError
from dynagrade.models import describe_validation
from dynagrade.resources import variants_dir
from dynagrade.tasks.t81.equations import MOTION, SYMBOLS, TRUE_PHYSICS, Physics, equations, sigma
from dynagrade.tasks.t81.scene import PATH, QUANTITIES, Scene, Scheme, Variant

Method = Literal["exact", "closed", "numeric", "ode"]
VARIANTS_DIR = variants_dir("8.1")


@dataclass(frozen=True)
class Solution:
    """Every quantity a scene determines (SI units), and how it was found."""

    scene: Scene
    values: dict[str, float]
    method: str
    plan: Plan = field(repr=False)
    physics: Physics = TRUE_PHYSICS

    def __getitem__(self, name: str) -> float:
        return self.values[name]


# --------------------------------------------------------------------------- loading


@functools.cache
def schemes(directory: Path = VARIANTS_DIR) -> dict[str, Scheme]:
    """Load the reconstructed schemes of Fig. 103 from ``schemes.yaml``."""
    path = directory / "schemes.yaml"
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    try:
        items = [Scheme.model_validate(item) for item in data["schemes"]]
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: {describe_validation(exc)}") from exc
    return {s.id: s for s in items}


def load_scene(path: Path, directory: Path = VARIANTS_DIR) -> Scene:
    """Read and validate a variant file; attach its scheme."""
    from dynagrade.yamlfile import load

    variant = load(path, Variant)  # an error names the file, the line and the key
    known = schemes(directory)
    if variant.scheme not in known:
        raise ValueError(
            f"{path}: scheme: unknown {variant.scheme!r}, expected one of {sorted(known)}"
        )
    scene = Scene(variant=variant, scheme=known[variant.scheme])
    scene.given_values()  # validate the values now, with the file's name in the message
    return scene


# --------------------------------------------------------------------------- solving


def _domains(scene: Scene) -> dict[sp.Symbol, Domain]:
    out = {}
    for name, spec in QUANTITIES.items():
        dom = spec.domain
        if name in scene.variant.nonzero:
            dom = Domain(dom.lo, dom.hi, False, dom.hi_closed, dom.scan)
        out[SYMBOLS[name]] = dom
    return out


def wanted(scene: Scene) -> list[sp.Symbol]:
    """Return the symbols an answer needs (the path needs alpha and v_B)."""
    names: list[str] = []
    for name in scene.variant.determine:
        names.extend(("alpha", "v_B") if name == PATH else (name,))
    return [SYMBOLS[n] for n in dict.fromkeys(names)]


def make_plan(scene: Scene, physics: Physics = TRUE_PHYSICS) -> tuple[list[Equation], Plan, dict]:
    """Return the scene's equations, its block plan and its exact givens (by symbol)."""
    givens = {SYMBOLS[k]: v for k, v in scene.given_values().items()}
    for name, value in scene.given_values().items():
        spec = QUANTITIES[name]
        closed = Domain(spec.lo, spec.hi, True, True, spec.scan)
        if not closed.contains(float(value)):
            raise SolveError(
                f"{scene.where}: given {name} = {float(value):g} {spec.si_unit} is out of range"
            )
    for name in scene.variant.nonzero:
        if name in scene.variant.given:
            raise SolveError(f"{scene.where}: {name} is both given and listed as unknown nonzero")
    eqs = equations(scene, physics)
    return eqs, algebra.plan(eqs, givens, wanted(scene), where=scene.where), givens


def solve(
    scene: Scene,
    method: Method = "exact",
    *,
    physics: Physics = TRUE_PHYSICS,
    rtol: float = 1e-10,
    xtol: float = 1e-14,
    ode_method: str = "RK45",
) -> Solution:
    """Solve the scene by ``method``; refuse an ill-posed or impossible variant with SolveError."""
    eqs, plan_, givens = make_plan(scene, physics)
    domains = _domains(scene)
    if method == "exact":
        solved = algebra.solve_exact(plan_, givens, domains, where=scene.where)
    elif method == "closed":
        solved = algebra.solve_closed(plan_, givens, domains, where=scene.where)
    else:
        residuals = dict(_compiled(eqs, givens))
        floats = {s: float(v) for s, v in givens.items()}
        per_decade, guess = 100, None
        if method == "ode":
            # Shooting: coupled blocks start from the algebraic root, scalar ones scan coarsely.
            guess = algebra.solve_numeric(plan_, floats, domains, residuals, where=scene.where)
            residuals.update(ode_residuals(scene, physics, rtol=rtol, method=ode_method))
            per_decade = 12
        solved = algebra.solve_numeric(
            plan_,
            floats,
            domains,
            residuals,
            where=scene.where,
            xtol=xtol,
            per_decade=per_decade,
            guess=guess,
        )
    values = {str(s): float(v) for s, v in givens.items()} | {str(s): v for s, v in solved.items()}
    solution = Solution(scene, values, method, plan_, physics)
    _check_sane(solution)
    return solution


def _compiled(eqs: list[Equation], givens: Mapping[sp.Symbol, sp.Expr]) -> dict[str, Residual]:
    zeros = algebra.structural(givens)
    return _compiled_cached(tuple((e.name, e.text, e.residual.subs(zeros)) for e in eqs))


@functools.lru_cache(maxsize=256)
def _compiled_cached(eqs: tuple[tuple[str, str, sp.Expr], ...]) -> dict[str, Residual]:
    return algebra.lambdified_residuals([Equation(*e) for e in eqs])


def _check_sane(sol: Solution) -> None:
    """Refuse solutions that break the scene's physics (not caught by the ranges)."""
    v, where = sol.values, sol.scene.where
    slope = sol.scene.scheme.target == "slope" and sol.scene.scheme.ramp == "down"
    if slope and "alpha" in v and "beta" in v and v["beta"] <= v["alpha"]:
        raise SolveError(f"{where}: beta <= alpha: the body would not leave the slope at B")
    scene = sol.scene
    if scene.scheme.drive and "P" in scene.variant.nonzero and "P" not in v:
        # Only P/M is fixed (variant 11): "P != 0" means the drive must push forward.
        ratio = v["a"] - float(sol.physics.g) * (
            sigma(scene) * math.sin(v["alpha"]) - v.get("f", 0.0) * math.cos(v["alpha"])
        )
        if ratio <= 0.0:
            raise SolveError(f"{where}: P/M = {ratio:.4g} N/kg: the drive would have to pull back")
    if v.get("v_A") == 0.0 and "a" in v and v["a"] <= 0.0:
        raise SolveError(f"{where}: friction holds the body at rest at A (a = {v['a']:.4g} m/s²)")


# --------------------------------------------------------------------------- ODE residuals


def ode_residuals(
    scene: Scene, physics: Physics, *, rtol: float, method: str = "RK45"
) -> dict[str, Residual]:
    """Return residuals of the motion equations computed by integrating the motion.

    AB: ``s'' = a`` from (0, v_A) for tau s; flight: ``x'' = 0, y'' = g`` from B for T s.
    """
    s, g, sg = SYMBOLS, float(physics.g), sigma(scene)
    atol = rtol * 1e-3

    def along_ab(v: Mapping[sp.Symbol, float]) -> np.ndarray:
        a = v[s["a"]]
        sol = solve_ivp(
            lambda t, y: (y[1], a),
            (0.0, v[s["tau"]]),
            (0.0, v[s["v_A"]]),
            method=method,
            rtol=rtol,
            atol=atol,
        )
        return sol.y[:, -1]

    def flight(v: Mapping[sp.Symbol, float]) -> np.ndarray:
        al = v[s["alpha"]]
        # A horizontal launch (alpha = 0) falls the same whatever v_B is, so h fixes T before
        # v_B is known; the horizontal motion is then left at rest (F_h does not read it).
        vb = v.get(s["v_B"], 0.0 if math.sin(al) == 0.0 else math.nan)
        start = (0.0, 0.0, vb * math.cos(al), sg * vb * math.sin(al))
        sol = solve_ivp(
            lambda t, y: (y[2], y[3], 0.0, g),
            (0.0, v[s["T"]]),
            start,
            method=method,
            rtol=rtol,
            atol=atol,
        )
        return sol.y[:, -1]

    out: dict[str, Residual] = {
        "E_v": lambda v: float(along_ab(v)[1] - v[s["v_B"]]),
        "E_l": lambda v: float(along_ab(v)[0] - v[s["l"]]),
        "F_d": lambda v: float(flight(v)[0] - v[s["d"]]),
        "F_h": lambda v: float(flight(v)[1] - v[s["h"]]),
        "F_C": lambda v: float(math.hypot(*flight(v)[2:]) - v[s["v_C"]]),
    }
    assert set(out) == set(MOTION)
    return out
