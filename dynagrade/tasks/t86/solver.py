"""Task 8.6: Lagrange's equations of a variant, their closed-form laws, and the answers.

Friction of sliding is ``f N`` against the relative velocity; with two coordinates its sense is
a property of the motion, so it is fixed once from the start: the initial velocity if it makes
the body slide, else the initial acceleration (found with friction assumed in that sense and
checked to agree).  The equations hold while that sense lasts, which the sheet says.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import sympy as sp

from dynagrade.expr import from_sympy
from dynagrade.grading.equations import ACCELERATION_SUFFIX, VELOCITY_SUFFIX, student_notation
from dynagrade.models import Answer, EquationsAnswer, ExpressionAnswer, Tolerance
from dynagrade.scene.connections import Rolls, Slides
from dynagrade.scene.expressions import angle
from dynagrade.scene.forces import Friction, Viscous
from dynagrade.scene.lagrange import (
    EquationsOfMotion,
    NoClosedFormError,
    T,
    closed_form,
    equations_of_motion,
    linear_system,
)
from dynagrade.scene.model import G, Model, Scene
from dynagrade.tasks.common import by_content
from dynagrade.tasks.t86.scene import (
    ANGULAR,
    Row,
    Variant,
    letter_symbols,
    model_of,
    substitutions,
    table,
)

G_VALUE = 9.81
PARAMETER_SPREAD = (0.5, 1.5)
"""Grading samples every letter within these factors of its check value (masses stay > 0)."""


@dataclass(frozen=True)
class Solution:
    """What a variant's answers come from (symbols of the letters, g kept as a symbol)."""

    variant: Variant
    row: Row
    eom: EquationsOfMotion
    direction: tuple[float, ...] | None
    laws: tuple[sp.Expr, ...] | None
    why_no_laws: str
    q0: tuple[sp.Expr, ...]
    qd0: tuple[sp.Expr, ...]
    numbers: dict[sp.Symbol, float]


def check_numbers(variant: Variant, model_symbols: dict[str, sp.Symbol]) -> dict[sp.Symbol, float]:
    """Return the check values by symbol, with g."""
    out = {model_symbols.get(k, sp.Symbol(k, positive=True)): v
           for k, v in variant.check_values.items()}  # fmt: skip
    out[G] = G_VALUE
    return out


def _substituted(eom: EquationsOfMotion, subs: dict[sp.Symbol, sp.Expr]) -> EquationsOfMotion:
    return EquationsOfMotion(
        eom.model,
        eom.mass.subs(subs).applyfunc(sp.simplify),
        eom.rhs.subs(subs).applyfunc(sp.expand),
    )


def sense_of_motion(
    path: Path, subs: dict[sp.Symbol, sp.Expr], numbers: dict[sp.Symbol, float]
) -> tuple[float, ...] | None:
    """Return a generalized velocity along which friction is to oppose the motion (or None).

    A friction whose surfaces already slide at the start takes the sense of the initial slip;
    one that starts at rest takes the sense of the initial relative acceleration, found with
    friction assumed in that sense and required to agree (else friction holds: an error).
    """
    variant, model = model_of(path)
    frictions = [f for f in variant.scene.forces if isinstance(f, Friction)]
    if not frictions:
        return None
    row = table(path.parent)[variant.variant]
    letters = letter_symbols(model)
    q0, qd0 = row.initial()

    def number(cell: str) -> float:
        return 0.0 if cell == "0" else numbers[letters.get(cell, sp.Symbol(cell, positive=True))]

    v0 = np.array([number(c) for c in qd0])
    start = {q: number(c) for q, c in zip(model.q, q0, strict=True)}
    start |= {qd: number(c) for qd, c in zip(model.qd, qd0, strict=True)}
    rates = [_slip_rate(model, f.body, subs, numbers) for f in frictions]
    resting = [k for k, rate in enumerate(rates) if abs(rate @ v0) <= 1e-12 * (1 + abs(v0).max())]
    guess = _accelerations(path, subs, numbers, "state", start, skip_friction=True)
    for _ in range(4):
        direction = v0 + 1e-9 * guess / max(float(np.abs(guess).max()), 1e-300)
        acc = _accelerations(path, subs, numbers, tuple(float(x) for x in direction), start)
        if all(np.sign(rates[k] @ acc) == np.sign(rates[k] @ guess) != 0 for k in resting):
            return tuple(float(x) for x in direction)
        guess = acc
    names = ", ".join(frictions[k].body for k in resting)
    raise ValueError(
        f"{path}: friction holds body {names} at the start: it does not slide in either sense"
    )


def _slip_rate(
    model: Model, body: str, subs: dict[sp.Symbol, sp.Expr], numbers: dict[sp.Symbol, float]
) -> np.ndarray:
    """Return d(slip)/dq' of a body along its line (relative to its carrier) at the start."""
    conn = next(c for c in model.scene.connections
                if isinstance(c, (Slides, Rolls)) and c.body == body)  # fmt: skip
    a = angle(conn.angle, model.symbols, f"friction on {body}")
    jac = model.jacobian(body)[0:2, :]
    if conn.carrier is not None:
        jac = jac - model.jacobian(conn.carrier)[0:2, :]
    rate = sp.Matrix([[sp.cos(a), sp.sin(a)]]) * jac
    zero = {s: 0 for s in (*model.q, *model.qd)}
    return np.array(rate.subs(zero).subs(subs).subs(numbers), dtype=float).ravel()


def _accelerations(
    path: Path,
    subs: dict[sp.Symbol, sp.Expr],
    numbers: dict[sp.Symbol, float],
    direction: tuple[float, ...] | str | None,
    start: dict[sp.Symbol, float],
    *,
    skip_friction: bool = False,
) -> np.ndarray:
    """Return q'' at the start state (q0, q'0) at the check values; ``skip_friction`` drops
    the friction forces (their ``sign`` of the state law, ``direction="state"``)."""
    eom = raw_equations(path, direction)
    rhs = eom.rhs
    if skip_friction:
        rhs = rhs.replace(lambda e: isinstance(e, sp.sign), lambda e: sp.Integer(0))
    zero = start
    mass = np.array(eom.mass.subs(subs).subs(zero).subs(numbers), dtype=float)
    force = np.array(rhs.subs(subs).subs(zero).subs(numbers), dtype=float).ravel()
    return np.linalg.solve(mass, force)


def _raw_equations(path: Path, direction: tuple[float, ...] | str | None) -> EquationsOfMotion:
    """Return Lagrange's equations in the scene's own parameters (before the row's values)."""
    return equations_of_motion(model_of(path)[1], direction)


raw_equations = by_content(_raw_equations, size=256)  # by the variant file, not its folder


@functools.lru_cache(maxsize=128)
def solve(path: Path, bump: tuple[str, float] | None = None) -> Solution:
    """Return Lagrange's equations of a variant file and, where they exist, the closed laws."""
    variant, model = model_of(path)
    row = table(path.parent)[variant.variant]
    subs = substitutions(variant, row, model, bump=bump)
    letters = letter_symbols(model)
    numbers = check_numbers(variant, letters)
    direction = sense_of_motion(path, subs, numbers)
    eom = _substituted(raw_equations(path, direction), subs)
    (a, b), (c, d) = row.initial()

    def sym(cell: str) -> sp.Expr:
        return sp.Integer(0) if cell == "0" else letters.get(cell, sp.Symbol(cell, positive=True))

    q0, qd0 = (sym(a), sym(b)), (sym(c), sym(d))
    if bump is not None:
        # A perturbed given that leaves the equations alone cannot move the laws: skip them.
        return Solution(variant, row, eom, direction, None, "not formed", q0, qd0, numbers)
    try:
        laws: tuple[sp.Expr, ...] | None = closed_form(linear_system(eom), q0, qd0, numbers)
        why = ""
    except NoClosedFormError as exc:
        laws, why = None, str(exc)
    return Solution(variant, row, eom, direction, laws, why, q0, qd0, numbers)


def _typed(expr: sp.Expr, sol: Solution) -> sp.Expr:
    """Rename the model's q, q_dot (and q'' placeholders) to the names a student types."""
    model = sol.eom.model
    names = dict(zip(model.q, model.scene.coordinates, strict=True))
    ren = {q: sp.Symbol(n) for q, n in names.items()}
    ren |= {
        qd: sp.Symbol(names[q] + VELOCITY_SUFFIX) for q, qd in zip(model.q, model.qd, strict=True)
    }
    ren |= {s: sp.Symbol(s.name) for s in expr.free_symbols if s not in ren}
    return expr.xreplace(ren)


def equation_texts(sol: Solution) -> tuple[str, ...]:
    """Return the equations ``Σ A_ij q_j'' = rhs_i`` in the student notation."""
    model = sol.eom.model
    acc = [sp.Symbol(c + ACCELERATION_SUFFIX) for c in model.scene.coordinates]
    out = []
    for i in range(len(acc)):
        left = sum(
            (_typed(sol.eom.mass[i, j], sol) * acc[j] for j in range(len(acc))), sp.Integer(0)
        )
        right = _typed(sol.eom.rhs[i], sol)
        out.append(student_notation(f"{from_sympy(sp.expand(left))} = {from_sympy(right)}"))
    return tuple(out)


def mistaken_scenes(variant: Variant) -> dict[str, Scene]:
    """Return the scene as a student with a classic mistake would see it, by mistake name.

    ``inertia-forgotten``: wheels (disks, rings, gyration radii) as points; ``friction-
    forgotten`` / ``viscosity-forgotten``: those forces left out; ``viscosity-absolute``: the
    relative viscous force taken on the absolute velocity of body 1.
    """
    scene = variant.scene
    out: dict[str, Scene] = {}
    if any(b.shape in ("disk", "ring", "gyration") for b in scene.bodies):
        points = tuple(b.model_copy(update={"shape": "point"})
                       if b.shape in ("disk", "ring", "gyration") else b for b in scene.bodies)  # fmt: skip
        out["inertia-forgotten"] = scene.model_copy(update={"bodies": points})
    for name, kind in (("friction-forgotten", Friction), ("viscosity-forgotten", Viscous)):
        kept = tuple(f for f in scene.forces if not isinstance(f, kind))
        if len(kept) < len(scene.forces):
            out[name] = scene.model_copy(update={"forces": kept})
    if any(isinstance(f, Viscous) and f.to is not None for f in scene.forces):
        absolute = tuple(f.model_copy(update={"to": None}) if isinstance(f, Viscous) else f
                         for f in scene.forces)  # fmt: skip
        out["viscosity-absolute"] = scene.model_copy(update={"forces": absolute})
    return out


def mistakes(path: Path, sol: Solution) -> dict[str, tuple[str, ...]]:
    """Return the equations each mistake produces, where they differ from the right ones and
    still determine the accelerations."""
    variant, model = model_of(path)
    subs = substitutions(variant, sol.row, model)
    zero = {s: 0.1 for s in (*model.q, *model.qd)}
    right = np.array([float(e.subs(zero).subs(sol.numbers)) for e in (*sol.eom.mass, *sol.eom.rhs)])
    out = {}
    for name, scene in mistaken_scenes(variant).items():
        wrong = _substituted(equations_of_motion(Model(scene), sol.direction), subs)
        mass = np.array(wrong.mass.subs(zero).subs(sol.numbers), dtype=float)
        if abs(np.linalg.det(mass)) < 1e-12 * max(np.abs(mass).max(), 1e-300) ** len(model.q):
            continue  # the mistaken system does not determine the accelerations
        got = np.array([float(e.subs(zero).subs(sol.numbers)) for e in (*wrong.mass, *wrong.rhs)])
        if np.allclose(got, right, rtol=1e-9, atol=1e-12):
            continue  # this mistake changes nothing here
        out[name] = equation_texts(replace(sol, eom=wrong))
    reversed_eom = friction_reversed(path, sol)
    if reversed_eom is not None:
        out["friction-sense"] = equation_texts(replace(sol, eom=reversed_eom))
    return out


def friction_reversed(path: Path, sol: Solution) -> EquationsOfMotion | None:
    """Return the equations with every friction taken in the other sense (None: no friction)."""
    if sol.direction is None:
        return None
    variant, model = model_of(path)
    subs = substitutions(variant, sol.row, model)
    return _substituted(raw_equations(path, tuple(-d for d in sol.direction)), subs)


def law_mistakes(path: Path, sol: Solution) -> dict[str, tuple[sp.Expr, ...]]:
    """Return the laws each classic mistake of integrating gives, by mistake name, re-solved.

    ``initial-velocity-forgotten`` / ``initial-position-forgotten``: the table's q'(0) / q(0)
    taken as zero; ``friction-sense``: the equations with friction in the other sense.
    """
    zero = (sp.Integer(0),) * len(sol.q0)
    trials: dict[str, tuple[EquationsOfMotion, tuple[sp.Expr, ...], tuple[sp.Expr, ...]]] = {}
    if any(v != 0 for v in sol.qd0):
        trials["initial-velocity-forgotten"] = (sol.eom, sol.q0, zero)
    if any(v != 0 for v in sol.q0):
        trials["initial-position-forgotten"] = (sol.eom, zero, sol.qd0)
    reversed_eom = friction_reversed(path, sol)
    if reversed_eom is not None:
        trials["friction-sense"] = (reversed_eom, sol.q0, sol.qd0)
    out = {}
    for name, (eom, q0, qd0) in trials.items():
        try:
            out[name] = closed_form(linear_system(eom), q0, qd0, sol.numbers)
        except NoClosedFormError:
            continue
    return out


def _ranges(sol: Solution, names: set[str]) -> dict[str, tuple[float, float]]:
    low, high = PARAMETER_SPREAD
    out: dict[str, tuple[float, float]] = {}
    for symbol, number in sol.numbers.items():
        if symbol.name not in names:
            continue
        out[symbol.name] = (number, number) if symbol == G else (low * number, high * number)
    missing = names - set(out) - {"t"}
    if missing:
        raise ValueError(
            f"variant {sol.variant.variant}: check_values lacks {', '.join(sorted(missing))}"
        )
    return out


def answers(path: Path) -> dict[str, Answer]:
    """Return the equations of motion and, where they exist, the laws q1(t), q2(t)."""
    sol = solve(path)
    model = sol.eom.model
    coords = model.scene.coordinates
    texts = equation_texts(sol)
    letters = {s.name for e in (*sol.eom.mass, *sol.eom.rhs) for s in e.free_symbols}
    letters -= {str(q) for q in model.q} | {str(q) for q in model.qd}
    tol = sol.variant.tolerance
    states: dict[str, tuple[float, float]] = {}
    for c in coords:
        states[c] = (-1.0, 1.0) if c in ANGULAR else (-0.5, 0.5)
        states[c + "'"] = (-2.0, 2.0)
    out: dict[str, Answer] = {
        "equations": EquationsAnswer(
            name="equations",
            label="equations of motion",
            equations=texts,
            coordinates=coords,
            parameters=_ranges(sol, letters),
            state_ranges=states,
            mistakes=mistakes(path, sol),
            tolerance=tol.get("equations", Tolerance()),
        )
    }
    if sol.laws is None:
        return out
    wrong_laws = law_mistakes(path, sol)

    def as_text(law: sp.Expr) -> sp.Expr:
        return _typed(law, sol).xreplace({T: sp.Symbol("t")})

    for i, (c, law) in enumerate(zip(coords, sol.laws, strict=True)):
        typed = as_text(law)
        names = {s.name for s in typed.free_symbols} - {"t"}
        wrong = {
            name: from_sympy(as_text(laws[i]))
            for name, laws in wrong_laws.items()
            if laws[i] != law and {s.name for s in as_text(laws[i]).free_symbols} <= names | {"t"}
        }
        out[f"{c}_t"] = ExpressionAnswer(
            name=f"{c}_t",
            label=f"{c}(t)",
            expr=from_sympy(typed),
            variable="t",
            unit="rad" if c in ANGULAR else "m",
            domain=(0.0, sol.variant.law_horizon),
            parameters=_ranges(sol, names),
            mistakes=wrong,
            tolerance=tol.get(f"{c}_t", Tolerance()),
        )
    return out
