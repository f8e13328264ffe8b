"""The block-triangular solver: planning, refusal of ill-posed systems, root finding."""

from __future__ import annotations

import math

import pytest
import sympy as sp

from dynagrade import algebra
from dynagrade.algebra import Domain, Equation, SolveError

x, y, z = sp.symbols("x y z", real=True)
POS = Domain(0, math.inf, False, False, "log")
DOMAINS = {x: POS, y: POS, z: POS}


def eqs(*pairs):
    return [Equation(f"E{i}", str(r), r) for i, r in enumerate(pairs)]


def test_plan_orders_blocks_from_the_givens():
    system = eqs(x * y - 6, y + z - 5)
    p = algebra.plan(system, {x: sp.Integer(2)}, [z], where="t")
    assert [b.unknowns for b in p.blocks] == [(y,), (z,)]


def test_plan_finds_a_coupled_block():
    system = eqs(x + y - 3, x - y - 1, z - x * y)
    p = algebra.plan(system, {}, [z], where="t")
    assert [len(b.unknowns) for b in p.blocks] == [2, 1]


def test_too_few_givens_names_the_unknown():
    with pytest.raises(SolveError, match="too few givens: z"):
        algebra.plan(eqs(x * y - 6, y + z - x), {}, [z], where="t")


def test_too_many_givens_is_refused():
    with pytest.raises(SolveError, match="too many givens"):
        algebra.plan(eqs(x * y - 6), {x: sp.Integer(2), y: sp.Integer(3)}, [x], where="t")


@pytest.mark.parametrize("method", ["exact", "closed", "numeric"])
def test_methods_pick_the_physical_root(method):
    # x^2 = 4 has the root -2 too; the domain x > 0 leaves one.
    system = eqs(x**2 - 4, y - x / 2)
    p = algebra.plan(system, {}, [y], where="t")
    if method == "exact":
        got = algebra.solve_exact(p, {}, DOMAINS, where="t")
    elif method == "closed":
        got = algebra.solve_closed(p, {}, DOMAINS, where="t")
    else:
        got = algebra.solve_numeric(p, {}, DOMAINS, algebra.lambdified_residuals(system), where="t")
    assert got[x] == pytest.approx(2.0, rel=1e-14)
    assert got[y] == pytest.approx(1.0, rel=1e-14)


@pytest.mark.parametrize("method", ["exact", "numeric"])
def test_real_ambiguity_is_refused(method):
    # (x - 1)(x - 3) = 0 with x > 0: two admissible answers.
    system = eqs((x - 1) * (x - 3))
    p = algebra.plan(system, {}, [x], where="t")
    with pytest.raises(SolveError, match="ambiguous"):
        if method == "exact":
            algebra.solve_exact(p, {}, DOMAINS, where="t")
        else:
            algebra.solve_numeric(p, {}, DOMAINS, algebra.lambdified_residuals(system), where="t")


def test_no_admissible_root_is_refused():
    system = eqs(x + 1)  # x = -1, outside x > 0
    p = algebra.plan(system, {}, [x], where="t")
    with pytest.raises(SolveError, match="no physically admissible"):
        algebra.solve_closed(p, {}, DOMAINS, where="t")


def test_bracketing_misses_a_double_root():
    # The documented failure mode of a sign-change scan: a tangency is not bracketed.
    assert algebra.scalar_roots(lambda v: (v - 2.0) ** 2, POS) == []
    assert algebra.scalar_roots(lambda v: v - 2.0, POS) == [pytest.approx(2.0, rel=1e-14)]


def test_structural_zero_removes_a_symbol():
    # P = 0 removes P/M and with it M, which is then not needed.
    P, M, a = sp.symbols("P M a", real=True)
    p = algebra.plan(eqs(a - P / M - 1), {P: sp.Integer(0)}, [a], where="t")
    got = algebra.solve_closed(p, {P: sp.Integer(0)}, {a: Domain()}, where="t")
    assert got[a] == 1.0


@pytest.mark.parametrize("method", ["exact", "closed"])
def test_a_formula_singular_where_the_block_is_not_still_solves(method):
    """8.1's worked example with a vertical rock face: b = d - h/tan(beta) at beta = 90 deg.

    sympy solves the block as b = (d tan(beta) - h)/tan(beta), which is zoo/zoo = nan there; the
    exact backend solves the block again with the numbers put in (it raised "Invalid NaN
    comparison" before), the closed one meets tan(pi/2) = 1.6e16 in floats.
    """
    b, d, h, beta = sp.symbols("b d h beta", real=True)
    givens = {d: sp.Rational(21, 10), h: sp.Integer(5), beta: sp.pi / 2}
    domains = {b: POS, d: POS, h: POS, beta: Domain(0, math.pi / 2, False, True, "lin")}
    p = algebra.plan(eqs(b - d + h / sp.tan(beta)), givens, [b], where="t")
    solve = algebra.solve_exact if method == "exact" else algebra.solve_closed
    assert solve(p, givens, domains, where="t")[b] == pytest.approx(2.1, rel=1e-14)


def test_a_block_that_stays_singular_is_refused_not_crashed():
    # y = 2 from the first block, then x = 1/(y - 2): no finite root, however it is solved.
    p = algebra.plan(eqs(y - 2, x * (y - 2) - 1), {}, [x], where="t")
    assert [b.unknowns for b in p.blocks] == [(y,), (x,)]
    with pytest.raises(SolveError, match="no physically admissible"):
        algebra.solve_exact(p, {}, DOMAINS, where="t")
