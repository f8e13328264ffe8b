"""Lagrange's equations, closed-form laws and integration (dynagrade.scene.lagrange)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from dynagrade.scene.lagrange import (
    STIFF_RATIO,
    LinearSystem,
    NoClosedFormError,
    T,
    closed_form,
    compile_equations,
    equations_of_motion,
    integrate,
    linear_system,
    stiffness,
)
from dynagrade.scene.model import G, Model, Scene

m, b, P = sp.symbols("m b P", positive=True)


def cart_with_block(viscosity: bool = True) -> Scene:
    """Cart 2 (4m) on a smooth floor, block 1 (m) sliding on it, viscosity b between them::

    ┌──┐ 1 → ξ
    ┴──┴─────────┐ 2 → x      P on the cart
    ─────────────────────
    """
    forces = [{"kind": "force", "body": "2", "magnitude": "P", "angle": 0}]
    if viscosity:
        forces.append({"kind": "viscous", "body": "1", "to": "2", "b": "b"})
    return Scene.model_validate(
        {
            "title": "cart and block",
            "parameters": {"m": "kg", "P": "N", "b": "N*s/m"},
            "coordinates": ["x", "xi"],
            "bodies": [{"name": "2", "mass": "4*m"}, {"name": "1", "mass": "m"}],
            "connections": [
                {"kind": "slides", "body": "2", "angle": 0, "coordinate": "x"},
                {
                    "kind": "slides",
                    "body": "1",
                    "y": 1,
                    "angle": 0,
                    "coordinate": "xi",
                    "carrier": "2",
                },
            ],
            "forces": forces,
        }
    )


def test_relative_viscosity_equations_by_hand() -> None:
    model = Model(cart_with_block())
    eom = equations_of_motion(model)
    xid = model.qd[1]
    # T = (4m x'^2 + m (x' + ξ')^2)/2; Q_x = P; Q_ξ = -b ξ' (the cart feels +b ξ', no work in x).
    assert sp.simplify(eom.mass - sp.Matrix([[5 * m, m], [m, m]])) == sp.zeros(2, 2)
    assert sp.simplify(eom.rhs - sp.Matrix([P, -b * xid])) == sp.zeros(2, 1)


@pytest.mark.parametrize("viscosity", [True, False])
def test_closed_form_agrees_with_integration(viscosity: bool) -> None:
    model = Model(cart_with_block(viscosity))
    eom = equations_of_motion(model)
    v0 = sp.Symbol("v0", positive=True)
    numbers = {m: 1.0, P: 10.0, b: 3.0, v0: 0.5, G: 9.81}
    laws = closed_form(linear_system(eom), (0, 0), (v0, 0), numbers)
    times = np.linspace(0, 2, 21)
    numeric, method = integrate(compile_equations(eom, numbers), [0, 0, 0.5, 0], times)
    assert method == "DOP853"
    exact = np.array([[float(law.subs(numbers).subs(T, t)) for t in times] for law in laws])
    np.testing.assert_allclose(exact, numeric, rtol=1e-8, atol=1e-10)
    # The free motion of the centre of mass: (5m x + m ξ)'' = P, whatever b is.
    centre = 5 * laws[0] + laws[1]
    assert sp.simplify(sp.diff(centre, T, 2) - P / m) == 0


def test_no_closed_form_when_damping_couples_two_combinations() -> None:
    one = sp.Integer(1)
    system = LinearSystem(
        sp.eye(2), sp.Matrix([[1, 0], [0, 2]]), sp.zeros(2, 2), sp.Matrix([one, one])
    )
    with pytest.raises(NoClosedFormError, match="more than one combination"):
        closed_form(system, (0, 0), (0, 0), {})


def test_configuration_dependent_inertia_has_no_closed_form() -> None:
    pendulum = Scene.model_validate(
        {
            "title": "pendulum on a cart",
            "parameters": {"m": "kg", "l": "m"},
            "coordinates": ["x", "phi"],
            "bodies": [{"name": "2", "mass": "m"}, {"name": "1", "mass": "m"}],
            "connections": [
                {"kind": "slides", "body": "2", "angle": 0, "coordinate": "x"},
                {"kind": "carried", "body": "1", "carrier": "2", "radius": "l", "angle": 270},
            ],
        }
    )
    with pytest.raises(ValueError):
        # The cage (body 2) does not turn: phi is not fixed by these connections.
        equations_of_motion(Model(pendulum))


# --------------------------------------------------------------------------- a stiff case


def stiff_case(big_b: float) -> tuple[object, dict[sp.Symbol, float], tuple[sp.Expr, ...]]:
    model = Model(cart_with_block())
    eom = equations_of_motion(model)
    numbers = {m: 1.0, P: 10.0, b: big_b, G: 9.81}
    laws = closed_form(linear_system(eom), (0, 0), (1, 0), numbers)
    return eom, numbers, laws


def rk4_fixed(rhs, y0: np.ndarray, times: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Classic explicit RK4 with the output grid as its step."""
    out = [y0]
    y = y0.copy()
    for t0, t1 in itertools.pairwise(times):
        h = t1 - t0
        k1 = rhs(t0, y)
        k2 = rhs(t0 + h / 2, y + h / 2 * k1)
        k3 = rhs(t0 + h / 2, y + h / 2 * k2)
        k4 = rhs(t1, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(y)
    return np.array(out).T


def test_explicit_integrator_fails_on_large_viscosity_and_the_product_still_answers() -> None:
    """b = 1e4 N·s/m: the relative motion dies out in ~1e-4 s while the cart moves for 2 s.

    An explicit RK4 on a 0.01 s grid is unstable (|λ h| ≫ 2.8) and blows up; RK45 with error
    control survives only by crawling at its stability limit (many thousands of steps).  The
    product's answer does not depend on either: the closed form is exact, and ``integrate``
    detects the stiffness and switches to LSODA (implicit), which agrees with it.
    """
    eom, numbers, laws = stiff_case(1e4)
    motion = compile_equations(eom, numbers)  # type: ignore[arg-type]
    y0 = np.array([0.0, 0.0, 1.0, 0.0])
    times = np.linspace(0, 2, 201)
    assert stiffness(motion, y0, 2.0) > STIFF_RATIO
    exact = np.array([[float(law.subs(numbers).subs(T, t)) for t in times] for law in laws])

    with np.errstate(all="ignore"):
        explicit = rk4_fixed(motion.rhs, y0, times)[:2]
    assert not np.all(np.isfinite(explicit)) or np.abs(explicit - exact).max() > 1e3

    rk45 = solve_ivp(motion.rhs, (0, 2), y0, method="RK45", rtol=1e-8, atol=1e-10)
    radau = solve_ivp(motion.rhs, (0, 2), y0, method="Radau", rtol=1e-8, atol=1e-10)
    assert rk45.nfev > 20 * radau.nfev

    numeric, method = integrate(motion, y0, times)
    assert method == "LSODA"
    np.testing.assert_allclose(numeric, exact, rtol=1e-6, atol=1e-8)


def test_large_viscosity_limit_is_a_rigid_pair() -> None:
    """As b → ∞ the block sticks to the cart: the pair (5m, both at 1 m/s: ξ' = 0) under P."""
    _, numbers, laws = stiff_case(1e4)
    x = float(laws[0].subs(numbers).subs(T, 2.0))
    assert x == pytest.approx(1.0 * 2.0 + 10.0 / 5.0 * 2.0**2 / 2, rel=1e-4)


def test_closed_form_keeps_the_slow_root_accurate_under_large_damping() -> None:
    """With b = 1e4 the roots of s'' + p s' + k s are far apart; (-p + √(p² − 4k))/2 would lose
    ~6 digits to cancellation (the laws were off by 3e-10 against every integrator): the law
    uses z1 = k/z2 instead and agrees with Radau at rtol 1e-12 to 1e-11."""
    from dynagrade.tasks.t86 import TASK, solve

    sol = solve(TASK.load("example"))
    numbers = dict(sol.numbers) | {sp.Symbol("b", positive=True): 1e4}
    motion = compile_equations(sol.eom, numbers)
    times = np.linspace(0.0, 1.0, 51)
    y0 = [float(sp.sympify(v).subs(numbers)) for v in (*sol.q0, *sol.qd0)]
    numeric, _ = integrate(motion, y0, times, method="Radau", rtol=1e-12)
    exact = np.array([sp.lambdify(T, law.subs(numbers), "numpy")(times) for law in sol.laws or ()])
    scale = np.abs(exact).max(axis=1, keepdims=True)
    assert float((np.abs(exact - numeric) / scale).max()) < 1e-11
