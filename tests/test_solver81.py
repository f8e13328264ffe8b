"""Task 8.1 solver: every variant by every method, against an independent simulation."""

from __future__ import annotations

import math

import pytest

from dynagrade.algebra import SolveError
from dynagrade.tasks.t81.simulate import simulate
from dynagrade.tasks.t81.solver import solve
from tests.conftest import VARIANTS_81


def rel(a: float, b: float) -> float:
    return abs(a - b) / max(abs(b), 1e-12)


def test_all_31_variants_are_bundled():
    assert len(VARIANTS_81) == 31
    assert VARIANTS_81[-1] == "example"


class _Exact(dict):  # type: ignore[type-arg]
    """Each variant's exact solution, solved when a test first asks for it: the xdist workers
    share the variants out, and none solves all 31 (~5 CPU-s)."""

    def __init__(self, task) -> None:  # type: ignore[no-untyped-def]
        super().__init__()
        self.task = task

    def __missing__(self, variant: str):  # type: ignore[no-untyped-def]
        self[variant] = solve(self.task.load(variant), "exact")
        return self[variant]


@pytest.fixture(scope="module")
def exact(task81):
    return _Exact(task81)


@pytest.mark.parametrize("variant", VARIANTS_81)
def test_simulation_with_events_agrees_with_the_exact_solution(exact, variant):
    sol = exact[variant]
    sim = simulate(sol)
    assert {"tau", "v_B"} <= set(sim)
    for name, value in sim.items():
        assert rel(value, sol[name]) < 1e-6, (name, value, sol[name])


@pytest.mark.parametrize("variant", VARIANTS_81)
@pytest.mark.parametrize("method", ["closed", "numeric"])
def test_fast_methods_agree_with_the_exact_solution(task81, exact, variant, method):
    other = solve(task81.load(variant), method)
    assert other.values.keys() == exact[variant].values.keys()
    for name, value in exact[variant].values.items():
        assert rel(other[name], value) < 1e-9, name


@pytest.mark.parametrize("variant", ["1", "8", "12", "17", "22", "30"])
def test_ode_shooting_agrees_with_the_exact_solution(task81, exact, variant):
    other = solve(task81.load(variant), "ode", rtol=1e-10, xtol=1e-12)
    for name, value in exact[variant].values.items():
        assert rel(other[name], value) < 1e-8, name


@pytest.mark.parametrize("variant", VARIANTS_81)
def test_answers_are_determined_and_physical(exact, variant):
    sol = exact[variant]
    for name in sol.scene.variant.determine:
        needed = ("alpha", "v_B") if name == "path_BC" else (name,)
        for n in needed:
            assert math.isfinite(sol[n])
    assert sol["v_B"] > 0
    assert sol.values.get("f", 0.0) >= 0.0
    for name in sol.scene.variant.nonzero:
        if name in sol.values:
            assert sol[name] > 0, f"{name} must come out nonzero"
        else:  # variant 11: P != 0 with M unknown; only P/M = a + g sin(alpha) is fixed
            assert name == "P"
            assert sol["a"] + G * math.sin(sol["alpha"]) > 0


# Hand recomputations, independent of the solver's equations (g = 9.81 m/s^2).
G = 9.81


def test_variant_4_alpha_from_free_sliding():
    # l = a tau^2 / 2 with a = g sin(alpha); the book's 9.8 m suggests it used g = 9.8.
    a = 2 * 9.8 / 2**2
    alpha = math.asin(a / G)
    v_b = a * 2
    t_flight = 2 * v_b * math.cos(alpha) * (math.tan(math.radians(60)) - math.tan(alpha)) / G
    sol = solve(_load("4"), "exact")
    assert sol["alpha"] == pytest.approx(alpha, rel=1e-12)
    assert math.degrees(sol["alpha"]) == pytest.approx(29.966, abs=1e-3)
    assert sol["T"] == pytest.approx(t_flight, rel=1e-12)


def test_variant_17_relation_v_b_equals_2_v_a():
    # l = (v_A + v_B) tau / 2 = 1.5 v_A tau -> v_A = 4, v_B = 8, a = 4 m/s^2.
    sol = solve(_load("17"), "exact")
    assert sol["v_A"] == pytest.approx(4.0, rel=1e-13)
    assert sol["v_B"] == pytest.approx(8.0, rel=1e-13)
    f = (math.sin(math.pi / 4) - 4.0 / G) / math.cos(math.pi / 4)
    assert sol["f"] == pytest.approx(f, rel=1e-12)


def test_variant_30_level_ramp():
    t_fall = math.sqrt(2 * 5 / G)
    v_b = 3 / t_fall
    v_a = math.sqrt(v_b**2 + 2 * 0.25 * G * 4)
    sol = solve(_load("30"), "exact")
    assert sol["v_A"] == pytest.approx(v_a, rel=1e-13)
    assert sol["tau"] == pytest.approx((v_a - v_b) / (0.25 * G), rel=1e-12)


def _load(variant: str):
    from dynagrade.tasks.t81 import TASK

    return TASK.load(variant)


def test_friction_that_holds_the_body_is_refused(task81):
    # Variant 1 with f = 1 > tan 30 deg: the body never leaves A.
    scene = task81.load("1")
    stuck = scene.model_copy(update={"variant": scene.variant.model_copy(
        update={"given": {**scene.variant.given, "f": "1"}})})  # fmt: skip
    with pytest.raises(SolveError, match="friction holds|no physically admissible"):
        solve(stuck, "exact")


def test_too_few_givens_is_refused(task81):
    scene = task81.load("1")
    given = {k: v for k, v in scene.variant.given.items() if k != "l"}
    short = scene.model_copy(update={"variant": scene.variant.model_copy(update={"given": given})})
    with pytest.raises(SolveError, match="too few givens: tau"):
        solve(short, "closed")


def test_too_many_givens_is_refused(task81):
    scene = task81.load("1")
    given = {**scene.variant.given, "tau": "2 s"}
    extra = scene.model_copy(update={"variant": scene.variant.model_copy(update={"given": given})})
    with pytest.raises(SolveError, match="too many givens"):
        solve(extra, "closed")


def test_a_slope_flatter_than_the_ramp_has_no_landing(task81):
    scene = task81.load("1")
    given = {**scene.variant.given, "beta": "20 deg"}
    flat = scene.model_copy(update={"variant": scene.variant.model_copy(update={"given": given})})
    with pytest.raises(SolveError):
        solve(flat, "exact")


SAMPLE = ["3", "14", "26"]
INTEGRATORS = ["RK23", "RK45", "DOP853", "LSODA", "Radau"]


def _ode_agrees(task81, exact, variant, integrator):
    other = solve(task81.load(variant), "ode", rtol=1e-10, xtol=1e-12, ode_method=integrator)
    for name, value in exact[variant].values.items():
        assert rel(other[name], value) < 1e-7, (name, integrator)


@pytest.mark.slow
@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("variant", VARIANTS_81)
def test_ode_shooting_every_variant_every_integrator(task81, exact, variant, integrator):
    _ode_agrees(task81, exact, variant, integrator)


@pytest.mark.slow
@pytest.mark.parametrize("integrator", ["DOP853", "LSODA"])
@pytest.mark.parametrize("variant", SAMPLE)
def test_ode_shooting_sample(task81, exact, variant, integrator):
    _ode_agrees(task81, exact, variant, integrator)
