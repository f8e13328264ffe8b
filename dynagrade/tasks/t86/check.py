"""Mechanical checks of a task 8.6 variant: two methods agree, the scene honours the table.

* ``mechanics agrees``: our Lagrange equations equal those of ``sympy.physics.mechanics``
  (compared at sampled states and the check values);
* ``laws agree with integration``: where a closed form exists, it matches a numerical
  integration of the equations (DOP853, or LSODA when stiff) over the law's horizon;
* ``inertia``: the mass matrix is positive definite;
* ``plane``: vertical or horizontal as the statement says (variants 6, 9, 11, 20, 22, 30);
* ``friction normal``: N = m g cos α is exact (the body does not accelerate across its line);
* ``coordinates``, ``drawing consistent``, and every given of the row matters.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import sympy as sp

from dynagrade.scene.connections import Rolls, Slides
from dynagrade.scene.crosscheck import lagrange_with_mechanics
from dynagrade.scene.expressions import angle
from dynagrade.scene.forces import Friction
from dynagrade.scene.lagrange import T, compile_equations, integrate
from dynagrade.scene.model import thread_misalignments
from dynagrade.tasks.t81.check import Check
from dynagrade.tasks.t86.scene import MASSES, horizontal, model_of, substitutions
from dynagrade.tasks.t86.solver import Solution, solve

BUMP = 1.25
STATES = 6


def check_file(path: Path) -> list[Check]:
    """Run every check of a variant file."""
    variant, model = model_of(path)
    vid = variant.variant

    def result(name: str, ok: bool, message: str) -> Check:
        return Check(variant=vid, name=name, ok=ok, message=message)

    try:
        sol = solve(path)
    except (ValueError, ZeroDivisionError) as exc:
        return [result("equations formed", False, str(exc))]
    out = [
        result("equations formed", True, f"{len(model.q)} equations in {model.scene.coordinates}")
    ]
    out.append(_inertia(sol, result))
    out.append(_mechanics(path, sol, result))
    out.append(_laws(sol, result))
    expected_vertical = vid not in horizontal(path.parent)
    out.append(result("plane", model.scene.vertical == expected_vertical,
                      f"the statement puts variant {vid} in a "
                      f"{'vertical' if expected_vertical else 'horizontal'} plane"))  # fmt: skip
    out.extend(_friction(path, sol, result))
    skew = thread_misalignments(model, _numbers_by_name(path, sol))
    out.append(result("drawing consistent", not skew,
                      "; ".join(skew) or "every thread runs in its declared direction"))  # fmt: skip
    out.extend(_givens(path, sol, result))
    out.append(_letters(sol, result))
    return out


def _letters(sol: Solution, result) -> Check:  # type: ignore[no-untyped-def]
    """The answers use only m, r, g, the row's letters and the declared ones."""
    used = {
        s.name for e in (*sol.eom.mass, *sol.eom.rhs, *(sol.laws or ())) for s in e.free_symbols
    }
    used -= {str(q) for q in (*sol.eom.model.q, *sol.eom.model.qd)} | {"t"}
    allowed = {"m", "r", "g", *sol.row.letters(), *sol.variant.letters}
    extra = sorted(used - allowed)
    idle = sorted(set(sol.variant.letters) - used)
    ok = not extra and not idle
    message = (f"letters {', '.join(sorted(used))}" if ok else
               (f"undeclared letters {extra} (declare them under letters:)" if extra else "")
               + (f" declared but unused {idle}" if idle else ""))  # fmt: skip
    return result("letters", ok, message)


def _numbers_by_name(path: Path, sol: Solution) -> dict[str, float]:
    """Return every scene parameter's number at the check values (m1 = 2 m → 2.0 …)."""
    _, model = model_of(path)
    subs = substitutions(sol.variant, sol.row, model)
    out = {s.name: v for s, v in sol.numbers.items()}
    for sym, expr in subs.items():
        out[sym.name] = float(sp.sympify(expr).subs(sol.numbers))
    return out


def _inertia(sol: Solution, result) -> Check:  # type: ignore[no-untyped-def]
    zero = {s: 0 for s in (*sol.eom.model.q, *sol.eom.model.qd)}
    mass = np.array(sol.eom.mass.subs(zero).subs(sol.numbers), dtype=float)
    eig = np.linalg.eigvalsh((mass + mass.T) / 2)
    return result(
        "inertia", bool(eig.min() > 0), f"mass matrix eigenvalues {eig.round(6).tolist()}"
    )


def _mechanics(path: Path, sol: Solution, result) -> Check:  # type: ignore[no-untyped-def]
    """Compare A q'' = rhs with sympy.physics.mechanics at sampled states."""
    variant, model = model_of(path)
    subs = substitutions(variant, sol.row, model)
    try:
        mass, forcing = lagrange_with_mechanics(model, sol.direction)
    except TypeError as exc:
        return result("mechanics agrees", False, str(exc))
    rng = np.random.default_rng(86)
    worst = 0.0
    for _ in range(STATES):
        state = {
            s: float(v)
            for s, v in zip((*model.q, *model.qd), rng.uniform(-0.3, 0.3, 4), strict=True)
        }
        ours_a = np.array(sol.eom.mass.subs(state).subs(sol.numbers), dtype=float)
        ours_b = np.array(sol.eom.rhs.subs(state).subs(sol.numbers), dtype=float).ravel()
        theirs_a = np.array(mass.subs(subs).subs(state).subs(sol.numbers), dtype=float)
        theirs_b = np.array(forcing.subs(subs).subs(state).subs(sol.numbers), dtype=float).ravel()
        scale = max(np.abs(ours_a).max(), 1e-12)
        worst = max(worst, float(np.abs(ours_a - theirs_a).max() / scale))
        scale_b = max(np.abs(ours_b).max(), 1e-12)
        worst = max(worst, float(np.abs(ours_b - theirs_b).max() / scale_b))
    return result("mechanics agrees", worst < 1e-9,
                  f"largest relative gap to sympy.physics.mechanics {worst:.1e}")  # fmt: skip


def _laws(sol: Solution, result) -> Check:  # type: ignore[no-untyped-def]
    if sol.laws is None:
        return result("laws agree with integration", True, f"no closed form: {sol.why_no_laws}")
    times = np.linspace(0.0, sol.variant.law_horizon, 41)
    motion = compile_equations(sol.eom, sol.numbers)
    y0 = [float(sp.sympify(v).subs(sol.numbers)) for v in (*sol.q0, *sol.qd0)]
    numeric, method = integrate(motion, y0, times)
    exact = np.array([np.broadcast_to(sp.lambdify(T, law.subs(sol.numbers), "numpy")(times),
                                      times.shape) for law in sol.laws])  # fmt: skip
    scale = np.maximum(np.abs(exact).max(axis=1, keepdims=True), 1e-9)
    gap = float((np.abs(exact - numeric) / scale).max())
    return result("laws agree with integration", gap < 1e-7,
                  f"closed form vs {method}: largest relative gap {gap:.1e}")  # fmt: skip


def _friction(path: Path, sol: Solution, result) -> list[Check]:  # type: ignore[no-untyped-def]
    variant, model = model_of(path)
    out = []
    row_f = sol.row.f not in (None, "0")
    has = [f for f in variant.scene.forces if isinstance(f, Friction)]
    out.append(result("friction as the table says", bool(has) == row_f,
                      f"table f = {sol.row.f}; scene has {len(has)} friction force(s)"))  # fmt: skip
    for force in has:
        line = next((c for c in variant.scene.connections
                     if isinstance(c, (Slides, Rolls)) and c.body == force.body), None)  # fmt: skip
        if line is None or force.normal is not None:
            continue
        a = angle(line.angle, model.symbols, "friction line")
        normal = sp.Matrix([[-sp.sin(a), sp.cos(a)]])
        drift = (normal * model.jacobian(force.body)[0:2, :]).applyfunc(sp.simplify)
        ok = drift.is_zero_matrix
        out.append(result(f"friction normal on {force.body}", ok,
                          "N = m g cos α is exact: the body does not move across its line" if ok
                          else "the body moves across its line: N is not m g cos α"))  # fmt: skip
    if has:
        out.append(result("sense of sliding", sol.direction is not None,
                          f"friction opposes the motion along q' ∝ {sol.direction}"))  # fmt: skip
    return out


def _fingerprint(sol: Solution) -> np.ndarray:
    """Numbers that change when the equations change (at the check values)."""
    model = sol.eom.model
    state = {s: 0.1 * (k + 1) for k, s in enumerate((*model.q, *model.qd))}
    parts = [float(e.subs(state).subs(sol.numbers)) for e in (*sol.eom.mass, *sol.eom.rhs)]
    return np.array(parts)


def _givens(path: Path, sol: Solution, result) -> list[Check]:  # type: ignore[no-untyped-def]
    """Every mass and radius of gyration the row gives, and every letter, changes the answers."""
    variant, model = model_of(path)
    base = _fingerprint(sol)
    out = []
    cells = [n for n in (*MASSES, "i2y", "i3y") if getattr(sol.row, n) is not None]
    for name in cells:
        if name not in model.symbols:
            if name in variant.cancels:
                out.append(result(f"{name} cancels", True, variant.cancels[name]))
            else:
                out.append(
                    result(
                        f"{name} matters", False, f"the row gives {name}; the scene does not use it"
                    )
                )
            continue
        moved = _fingerprint(solve(path, (name, BUMP)))
        changed = not np.allclose(moved, base, rtol=1e-9, atol=1e-12)
        out.append(result(f"{name} matters", changed, f"{name} × {BUMP} changes the answers"
                          if changed else f"{name} × {BUMP} changes nothing"))  # fmt: skip
    names = {s.name for e in (*sol.eom.mass, *sol.eom.rhs) for s in e.free_symbols}
    law_names = {s.name for law in (sol.laws or ()) for s in law.free_symbols}
    for letter in sol.row.letters():
        used = letter in names or letter in law_names
        if not used and sol.laws is None and letter in _initial_letters(sol):
            out.append(result(f"{letter} matters", True,
                              f"{letter} is an initial value; no closed law to enter"))  # fmt: skip
            continue
        out.append(result(f"{letter} matters", used, f"{letter} enters the answers" if used
                          else f"{letter} does not appear in the equations or laws"))  # fmt: skip
    return out


def _initial_letters(sol: Solution) -> set[str]:
    (a, b), (c, d) = sol.row.initial()
    return {a, b, c, d} - {"0"}
