"""Solve a system of equations for the unknowns a variant asks for, block by block.

A task's equations relate its quantities; a variant fixes some of them (the givens) and asks for
others.  :func:`plan` orders the equations into the smallest blocks that can be solved one after
another (a block-triangular decomposition found by brute force over the few equations of a
scene), so that

* a variant with too few givens is refused (a wanted unknown is in no block),
* a variant with too many is refused (an equation is fixed by the givens alone),
* each block is a small problem: one equation in one unknown most of the time.

Two interchangeable backends execute a plan:

* :func:`solve_exact` uses ``sympy.solve`` on each block (exact numbers in, 40 digits out);
* :func:`solve_numeric` finds every root of each block by scanning the unknown's physical range
  and polishing with ``brentq`` (one unknown) or ``scipy.optimize.root`` from several starts; its
  residuals are plain callables, so a caller may replace a closed form by a numerical integration.

Both keep every physically admissible root as a separate branch and refuse real ambiguity.
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.optimize
import sympy as sp


class SolveError(ValueError):
    """The givens do not fix the wanted unknowns: too few, too many, inconsistent or ambiguous."""


@dataclass(frozen=True)
class Domain:
    """The physical range of a quantity: ``lo < x < hi`` (``<=`` where closed).

    ``scan`` chooses the grid a numerical root search uses: ``"linear"`` for bounded ranges
    (angles), ``"log"`` for positive quantities of unknown scale, ``"signed"`` for any real.
    """

    lo: float = -math.inf
    hi: float = math.inf
    lo_closed: bool = False
    hi_closed: bool = False
    scan: str = "signed"

    def contains(self, x: float, *, slack: float = 1e-12) -> bool:
        """Say whether x lies in the range (with a relative slack for round-off)."""
        if not math.isfinite(x):
            return False
        eps = slack * max(1.0, abs(x))
        lo_ok = x >= self.lo - eps if self.lo_closed else x > self.lo
        hi_ok = x <= self.hi + eps if self.hi_closed else x < self.hi
        return lo_ok and hi_ok

    def grid(self, per_decade: int = 100) -> np.ndarray:
        """Return the scan grid for a numerical search of roots in this range.

        ``per_decade`` sets the density (points per decade of a log scan; 7x that over a
        bounded range); a costly residual (an ODE solve) is scanned more coarsely.
        """
        if self.scan == "linear":
            return np.linspace(self.lo, self.hi, 7 * per_decade + 2)[1:-1]
        decades = np.geomspace(1e-7, 1e7, 14 * per_decade + 1)
        if self.scan == "log":
            lo = self.lo if self.lo > 0 else 0.0
            return np.concatenate(([lo + 1e-12], lo + decades))
        return np.concatenate((-decades[::-1], [0.0], decades))


@dataclass(frozen=True)
class Equation:
    """One relation ``residual = 0`` between named quantities, with the text a person reads."""

    name: str
    text: str
    residual: sp.Expr


@dataclass(frozen=True)
class Block:
    """Equations that together fix exactly as many unknowns as there are equations."""

    equations: tuple[Equation, ...]
    unknowns: tuple[sp.Symbol, ...]


@dataclass(frozen=True)
class Plan:
    """The order in which blocks are solved; ``wanted`` are the unknowns asked for."""

    blocks: tuple[Block, ...]
    wanted: tuple[sp.Symbol, ...]
    givens: tuple[sp.Symbol, ...]
    unused: tuple[Equation, ...] = field(default=())


def plan(
    equations: Sequence[Equation],
    givens: Mapping[sp.Symbol, sp.Expr],
    wanted: Sequence[sp.Symbol],
    *,
    where: str,
) -> Plan:
    """Order the equations into solvable blocks; refuse too few or too many givens.

    ``where`` names the variant in error messages.
    """
    known = set(givens)
    substituted = [(eq, eq.residual.subs(givens)) for eq in equations]
    free = {eq.name: frozenset(r.free_symbols) - known for eq, r in substituted}
    for eq, _ in substituted:
        if not free[eq.name]:
            raise SolveError(
                f"{where}: too many givens: equation {eq.text} involves only given values"
            )
    remaining = [eq for eq, _ in substituted]
    blocks: list[Block] = []
    while remaining:
        block = _smallest_block(remaining, free, known)
        if block is None:
            break
        blocks.append(block)
        known.update(block.unknowns)
        remaining = [eq for eq in remaining if eq not in block.equations]
        for eq in remaining:
            if not (free[eq.name] - known):
                raise SolveError(
                    f"{where}: too many givens: once {', '.join(map(str, block.unknowns))} "
                    f"is known, equation {eq.text} is over-determined"
                )
    missing = [str(w) for w in wanted if w not in known]
    if missing:
        raise SolveError(
            f"{where}: too few givens: {', '.join(missing)} cannot be determined from them"
        )
    return Plan(tuple(blocks), tuple(wanted), tuple(givens), tuple(remaining))


def _smallest_block(
    remaining: Sequence[Equation], free: Mapping[str, frozenset[sp.Symbol]], known: set[sp.Symbol]
) -> Block | None:
    for size in range(1, len(remaining) + 1):
        for combo in itertools.combinations(remaining, size):
            unknowns = frozenset().union(*(free[eq.name] for eq in combo)) - known
            if len(unknowns) == size:
                ordered = tuple(sorted(unknowns, key=str))
                return Block(tuple(combo), ordered)
    return None


Branch = dict[sp.Symbol, float]


def _admissible(values: Mapping[sp.Symbol, float], domains: Mapping[sp.Symbol, Domain]) -> bool:
    return all(domains[s].contains(v) for s, v in values.items())


def _dedupe(branches: list[Branch], keys: Sequence[sp.Symbol], tol: float = 1e-9) -> list[Branch]:
    out: list[Branch] = []
    for b in branches:
        if not any(
            all(math.isclose(b[k], o[k], rel_tol=tol, abs_tol=tol) for k in keys) for o in out
        ):
            out.append(b)
    return out


def _single_branch(branches: list[Branch], plan_: Plan, where: str, tol: float = 1e-9) -> Branch:
    if not branches:
        raise SolveError(f"{where}: no physically admissible solution (see the scene's ranges)")
    unique = _dedupe(branches, plan_.wanted, tol)
    if len(unique) > 1:
        listing = "; ".join(", ".join(f"{w} = {b[w]:.6g}" for w in plan_.wanted) for b in unique)
        raise SolveError(f"{where}: ambiguous: several admissible solutions ({listing})")
    return unique[0]


# --------------------------------------------------------------------------- exact backend


def structural(givens: Mapping[sp.Symbol, sp.Expr]) -> dict[sp.Symbol, sp.Expr]:
    """Return the givens that change an equation's structure: those equal to zero.

    ``P = 0`` removes ``P/M`` (and with it M), ``alpha = 0`` removes ``v_B*sin(alpha)``; such
    givens are substituted before anything is solved or compiled.
    """
    return {s: v for s, v in givens.items() if sp.sympify(v).is_zero}


@functools.lru_cache(maxsize=512)
def block_formulas(
    residuals: tuple[sp.Expr, ...], unknowns: tuple[sp.Symbol, ...]
) -> tuple[dict[sp.Symbol, sp.Expr], ...]:
    """Solve a block once in symbols: each root as a formula in the block's known quantities."""
    roots = sp.solve(list(residuals), list(unknowns), dict=True)
    return tuple(r for r in roots if set(r) == set(unknowns))


def _values_on(
    branch: Mapping[sp.Symbol, sp.Expr],
    formulas: Sequence[Mapping[sp.Symbol, sp.Expr]],
    residuals: Sequence[sp.Expr],
    unknowns: Sequence[sp.Symbol],
    digits: int,
) -> list[dict[sp.Symbol, sp.Expr]]:
    """Return each formula's values of the unknowns on a branch, to ``digits`` digits.

    A formula may be singular where the block is not: sympy solves b - d + h/tan(beta) = 0 as
    b = (d tan(beta) - h)/tan(beta), which is nan at beta = 90 deg although b = d there.  If a
    formula gives nan or an infinity, the block is solved again with the branch's numbers put
    in first; roots that are still not finite are dropped.
    """
    out = [{s: sp.N(f[s].subs(branch), digits) for s in unknowns} for f in formulas]
    if all(_finite(v) for values in out for v in values.values()):
        return out
    numbers = [r.subs(branch) for r in residuals]
    if any(r.has(sp.nan, sp.zoo) for r in numbers):
        return []
    roots = sp.solve(numbers, list(unknowns), dict=True)
    out = [{s: sp.N(r[s], digits) for s in unknowns} for r in roots if set(r) == set(unknowns)]
    return [values for values in out if all(_finite(v) for v in values.values())]


def _finite(value: sp.Expr) -> bool:
    """Return False for nan and the infinities; True for finite numbers and for expressions
    still holding a symbol (those are skipped by the caller, not here)."""
    return not value.is_number or value.is_finite is True


def solve_exact(
    plan_: Plan,
    equations_givens: Mapping[sp.Symbol, sp.Expr],
    domains: Mapping[sp.Symbol, Domain],
    *,
    where: str,
    digits: int = 40,
) -> Branch:
    """Execute the plan with ``sympy.solve``; return every solved quantity as a float.

    Each block is solved once in symbols (cached, so variants that share a scheme share the
    work); the book's exact numbers are substituted late and evaluated to ``digits`` digits.
    """
    zeros = structural(equations_givens)
    branches: list[dict[sp.Symbol, sp.Expr]] = [dict(equations_givens)]
    for block in plan_.blocks:
        residuals = tuple(eq.residual.subs(zeros) for eq in block.equations)
        try:
            formulas = block_formulas(residuals, block.unknowns)
        except NotImplementedError as exc:  # pragma: no cover - depends on sympy
            raise SolveError(f"{where}: sympy cannot solve for {block.unknowns}: {exc}") from exc
        grown: list[dict[sp.Symbol, sp.Expr]] = []
        for branch in branches:
            for values in _values_on(branch, formulas, residuals, block.unknowns, digits):
                if any(not v.is_number for v in values.values()):
                    continue  # the formula needs a quantity this branch does not fix
                if any(abs(sp.im(v)) > 10 ** (-digits // 2) for v in values.values()):
                    continue
                floats = {s: float(sp.re(v)) for s, v in values.items()}
                if _admissible(floats, domains):
                    grown.append({**branch, **{s: sp.re(v) for s, v in values.items()}})
        branches = grown
        if not branches:
            break
    floats_out = [
        {s: float(v) for s, v in b.items() if s not in equations_givens} for b in branches
    ]
    return _single_branch(floats_out, plan_, where)


# --------------------------------------------------------------------------- closed-form backend


@functools.lru_cache(maxsize=512)
def _compiled_formulas(
    residuals: tuple[sp.Expr, ...], unknowns: tuple[sp.Symbol, ...]
) -> tuple[tuple[tuple[sp.Symbol, ...], Callable[..., tuple[complex, ...]]], ...]:
    out = []
    for formula in block_formulas(residuals, unknowns):
        exprs = [formula[u] for u in unknowns]
        args = tuple(sorted(set().union(*(e.free_symbols for e in exprs)), key=str))
        out.append((args, sp.lambdify(args, exprs, modules="numpy")))
    return tuple(out)


def solve_closed(
    plan_: Plan,
    givens: Mapping[sp.Symbol, sp.Expr],
    domains: Mapping[sp.Symbol, Domain],
    *,
    where: str,
) -> Branch:
    """Execute the plan with each block's symbolic solution compiled to numpy (fast, exact in
    double precision); complex intermediates are allowed, complex results are dropped."""
    zeros = structural(givens)
    branches: list[dict[sp.Symbol, complex]] = [{s: complex(v) for s, v in givens.items()}]
    for block in plan_.blocks:
        residuals = tuple(eq.residual.subs(zeros) for eq in block.equations)
        grown: list[dict[sp.Symbol, complex]] = []
        for args, fn in _compiled_formulas(residuals, block.unknowns):
            for branch in branches:
                if any(a not in branch for a in args):
                    continue
                with np.errstate(all="ignore"):
                    roots = [complex(r) for r in fn(*(branch[a] for a in args))]
                if any(not np.isfinite(r) or abs(r.imag) > 1e-9 * max(1.0, abs(r)) for r in roots):
                    continue
                found = dict(zip(block.unknowns, (r.real for r in roots), strict=True))
                if _admissible(found, domains):
                    grown.append({**branch, **found})
        branches = grown
        if not branches:
            break
    floats = [{s: v.real for s, v in b.items() if s not in givens} for b in branches]
    return _single_branch(floats, plan_, where)


# --------------------------------------------------------------------------- numeric backend

Residual = Callable[[Mapping[sp.Symbol, float]], float]


def lambdified_residuals(equations: Sequence[Equation]) -> dict[str, Residual]:
    """Compile each equation's residual into a float function of a symbol->value mapping."""
    out: dict[str, Residual] = {}
    for eq in equations:
        symbols = sorted(eq.residual.free_symbols, key=str)
        fn = sp.lambdify(symbols, eq.residual, modules="math")

        def residual(v: Mapping[sp.Symbol, float], fn=fn, symbols=symbols) -> float:
            return float(fn(*(v[s] for s in symbols)))

        out[eq.name] = residual
    return out


def solve_numeric(
    plan_: Plan,
    givens: Mapping[sp.Symbol, float],
    domains: Mapping[sp.Symbol, Domain],
    residuals: Mapping[str, Residual],
    *,
    where: str,
    xtol: float = 1e-14,
    per_decade: int = 100,
    guess: Mapping[sp.Symbol, float] | None = None,
) -> Branch:
    """Execute the plan by numerical root finding; return every solved quantity.

    A block of one unknown is searched over the unknown's whole range.  A coupled block is
    polished by ``scipy.optimize.root`` from ``guess`` when one is given (shooting with a costly
    residual), else from a small grid of typical values.
    """
    branches: list[Branch] = [dict(givens)]
    for block in plan_.blocks:
        grown: list[Branch] = []
        for branch in branches:
            roots = _block_roots(block, branch, domains, residuals, xtol, per_decade, guess)
            for root in roots:
                grown.append({**branch, **root})
        branches = grown
        if not branches:
            break
    solved = [{s: v for s, v in b.items() if s not in givens} for b in branches]
    return _single_branch(solved, plan_, where, max(1e-9, 1e3 * xtol))


def _block_roots(
    block: Block,
    branch: Branch,
    domains: Mapping[sp.Symbol, Domain],
    residuals: Mapping[str, Residual],
    xtol: float,
    per_decade: int,
    guess: Mapping[sp.Symbol, float] | None = None,
) -> list[Branch]:
    fns = [residuals[eq.name] for eq in block.equations]
    if len(block.unknowns) == 1:
        (u,) = block.unknowns
        roots = scalar_roots(lambda x: fns[0]({**branch, u: x}), domains[u], xtol, per_decade)
        return [{u: x} for x in roots]

    def vector(x: np.ndarray) -> np.ndarray:
        v = {**branch, **dict(zip(block.unknowns, map(float, x), strict=True))}
        return np.array([fn(v) for fn in fns])

    found: list[Branch] = []
    if guess is not None:
        starts = [np.array([guess[u] for u in block.unknowns])]
    else:
        starts = _starts(block.unknowns, domains)
    for start in starts:
        with np.errstate(all="ignore"):
            sol = scipy.optimize.root(vector, start, method="hybr", options={"xtol": xtol})
        accept = max(1e-9, 100 * xtol) * (1 + np.abs(sol.x).max())
        # Judge by the residual, not by sol.success: a noisy (ODE) residual stalls hybr's
        # step test long after the root is as good as the residual allows.
        if np.all(np.abs(vector(sol.x)) < accept):
            cand = dict(zip(block.unknowns, map(float, sol.x), strict=True))
            # A start may slide into a trivial root on an open bound (T = d = h = 0 of a flight).
            near_bound = any(
                domains[u].scan == "log" and abs(v - domains[u].lo) < 1e-8 for u, v in cand.items()
            )
            if _admissible(cand, domains) and not near_bound:
                found.append(cand)
    return _dedupe(found, block.unknowns, max(1e-9, 1e3 * xtol))


def _starts(unknowns: Sequence[sp.Symbol], domains: Mapping[sp.Symbol, Domain]) -> list[np.ndarray]:
    def typical(d: Domain) -> list[float]:
        if d.scan == "linear":
            return [d.lo + (d.hi - d.lo) * t for t in (0.25, 0.5, 0.75)]
        if d.scan == "log":
            return [1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1000.0]
        return [-100.0, -10.0, -1.0, 1.0, 10.0, 100.0]

    grids = [typical(domains[u]) for u in unknowns]
    return [np.array(p) for p in itertools.product(*grids)]


def scalar_roots(
    fn: Callable[[float], float], domain: Domain, xtol: float = 1e-14, per_decade: int = 100
) -> list[float]:
    """Find every root of ``fn`` in ``domain``: scan its grid for sign changes, polish by brentq.

    A root where ``fn`` touches zero without changing sign (a double root) is not found; such
    tangency means the variant sits at the edge of solvability and is refused upstream.
    """
    xs = domain.grid(per_decade)
    with np.errstate(all="ignore"):
        ys = np.array([_safe(fn, x) for x in xs])
    roots: list[float] = []
    for i in range(len(xs) - 1):
        y0, y1 = ys[i], ys[i + 1]
        if not (np.isfinite(y0) and np.isfinite(y1)):
            continue
        if y0 == 0.0:
            roots.append(float(xs[i]))
        elif y0 * y1 < 0.0:
            r = scipy.optimize.brentq(fn, xs[i], xs[i + 1], xtol=xtol, rtol=4 * np.finfo(float).eps)
            roots.append(float(r))
    return [r for r in roots if domain.contains(r)]


def _safe(fn: Callable[[float], float], x: float) -> float:
    try:
        return fn(float(x))
    except (ValueError, ZeroDivisionError, OverflowError):
        return math.nan


def jacobian_condition(
    block: Block, values: Mapping[sp.Symbol, float], residuals: Mapping[str, Residual]
) -> float:
    """Return the condition number of the block's Jacobian at the solution (inf if singular)."""
    n = len(block.unknowns)
    jac = np.zeros((n, n))
    for j, u in enumerate(block.unknowns):
        h = 1e-6 * max(1.0, abs(values[u]))
        plus = {**values, u: values[u] + h}
        minus = {**values, u: values[u] - h}
        for i, eq in enumerate(block.equations):
            jac[i, j] = (residuals[eq.name](plus) - residuals[eq.name](minus)) / (2 * h)
    with np.errstate(all="ignore"):
        return float(np.linalg.cond(jac))
