"""Lagrange's equations of a scene, their closed-form laws, and their numerical integration.

For coordinates q (one or two) the model gives T = q'ᵀ A(q) q' / 2, Π(q) and the
non-conservative forces Q(q, q').  Lagrange's equations of the second kind are::

    d/dt ∂T/∂q' − ∂T/∂q = Q − ∂Π/∂q    ⇔    A(q) q'' = Q − ∂Π/∂q − (A' q' − ∂T/∂q) =: rhs(q, q')

They integrate in closed form here when they are linear with constant coefficients,
``A q'' + C q' + K q = F``, and the damping C and stiffness K act through one combination
s = r·q of the coordinates (C = β_C w r, K = β_K w r): the relative viscosity of two bodies, or
no damping at all (uniform acceleration).  Then s obeys a scalar equation
``s'' + p s' + k s = a_s`` and every coordinate follows by integrating twice.  Any other system
is reported as having no closed form (:class:`NoClosedFormError`), never approximated.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from dynagrade.scene.model import Model

T = sp.Symbol("t", nonnegative=True)
"""Time (s), the variable of the laws q(t)."""


class NoClosedFormError(ValueError):
    """The equations of motion do not integrate in closed form (the reason says why)."""


@dataclass(frozen=True)
class EquationsOfMotion:
    """``mass * q'' = rhs``: Lagrange's equations in the model's symbols (q, q_dot, parameters)."""

    model: Model
    mass: sp.Matrix
    rhs: sp.Matrix


def equations_of_motion(
    model: Model, direction: Sequence[float] | str | None = None
) -> EquationsOfMotion:
    """Form Lagrange's equations; friction opposes the motion with q' along ``direction``
    (``"state"``: the true law, sign of the state's own slip)."""
    q, qd = sp.Matrix(model.q), sp.Matrix(model.qd)
    a = model.mass_matrix
    kinetic = (qd.T * a * qd)[0, 0] / 2
    sense = direction if isinstance(direction, str) or direction is None else tuple(direction)
    forces = sp.Matrix(model.generalized_forces(sense))  # type: ignore[arg-type]
    potential = model.potential
    rhs = []
    for i, qi in enumerate(model.q):
        # d/dt of ∂T/∂q'_i, less its q'' part (which is the row of A):  Σ_k ∂A_ij/∂q_k q'_k q'_j
        convective = sum(
            (
                sp.diff(a[i, j], qk) * qdk * qd[j]
                for j in range(len(q))
                for qk, qdk in zip(q, qd, strict=True)
            ),
            sp.Integer(0),
        )
        rhs.append(forces[i] - sp.diff(potential, qi) - convective + sp.diff(kinetic, qi))
    return EquationsOfMotion(model, a, sp.Matrix([sp.expand(r) for r in rhs]))


@dataclass(frozen=True)
class LinearSystem:
    """``A q'' + C q' + K q = F`` with constant matrices (parameters only)."""

    A: sp.Matrix
    C: sp.Matrix
    K: sp.Matrix
    F: sp.Matrix


def linear_system(eom: EquationsOfMotion) -> LinearSystem:
    """Return the constant-coefficient form of the equations, or raise NoClosedFormError."""
    q, qd = list(eom.model.q), list(eom.model.qd)
    state = set(q) | set(qd)
    if eom.mass.free_symbols & state:
        raise NoClosedFormError("the inertia depends on the configuration (nonlinear equations)")
    c = -eom.rhs.jacobian(qd)
    k = -eom.rhs.jacobian(q)
    if (c.free_symbols | k.free_symbols) & state:
        raise NoClosedFormError(
            "the forces are nonlinear in the coordinates or velocities (e.g. sin φ of a weight "
            "on a turning body, or friction whose sense changes)"
        )
    if any(isinstance(e, sp.sign) for e in eom.rhs.atoms(sp.Function)):
        raise NoClosedFormError("friction whose sense is not fixed")
    zero = {s: 0 for s in state}
    return LinearSystem(eom.mass, c, k, eom.rhs.subs(zero))


def closed_form(
    system: LinearSystem,
    q0: Sequence[sp.Expr],
    qd0: Sequence[sp.Expr],
    sample: Mapping[sp.Symbol, float],
) -> tuple[sp.Expr, ...]:
    """Return q(t) solving the linear system from q(0) = q0, q'(0) = qd0.

    ``sample`` (parameter values) only decides the form of the scalar law (real exponentials or
    damped oscillation) when the discriminant's sign is not evident from the symbols.
    """
    n = system.A.rows
    inv = system.A.inv()
    q0m, qd0m = sp.Matrix(q0), sp.Matrix(qd0)
    a = (inv * system.F).applyfunc(sp.simplify)
    free = q0m + qd0m * T + a * T**2 / 2
    damping = system.C.applyfunc(sp.cancel)
    stiffness = system.K.applyfunc(sp.cancel)
    if damping.is_zero_matrix and stiffness.is_zero_matrix:
        return tuple(sp.expand(e) for e in free)
    base = damping if not damping.is_zero_matrix else stiffness
    i, j = next((i, j) for i in range(n) for j in range(n) if base[i, j] != 0)
    w, r = base[:, j], base[i, :] / base[i, j]
    beta_c, beta_k = damping[i, j] / base[i, j], stiffness[i, j] / base[i, j]
    for name, mat, beta in (("damping", damping, beta_c), ("stiffness", stiffness, beta_k)):
        if not (mat - beta * w * r).applyfunc(sp.cancel).is_zero_matrix:
            raise NoClosedFormError(
                f"the {name} couples the coordinates in more than one combination"
            )
    mu = sp.simplify((r * inv * w)[0, 0])
    if mu == 0:
        raise NoClosedFormError("the damped combination of the coordinates carries no inertia")
    a_s = sp.simplify((r * a)[0, 0])
    s0, sd0 = sp.cancel((r * q0m)[0, 0]), sp.cancel((r * qd0m)[0, 0])
    s = _scalar_law(sp.simplify(mu * beta_c), sp.simplify(mu * beta_k), a_s, s0, sd0, sample)
    # β_C s' + β_K s = (a_s − s'')/μ, integrated twice from 0.
    twice = (a_s * T**2 / 2 - (s - s0 - sd0 * T)) / mu
    return tuple(free[k] - sp.simplify((inv * w)[k] / mu) * twice * mu for k in range(n))


def _scalar_law(
    p: sp.Expr, k: sp.Expr, a: sp.Expr, s0: sp.Expr, v0: sp.Expr, sample: Mapping[sp.Symbol, float]
) -> sp.Expr:
    """Solve s'' + p s' + k s = a, s(0) = s0, s'(0) = v0."""
    if k == 0:
        if p == 0:
            return s0 + v0 * T + a * T**2 / 2
        return s0 + a * T / p + (v0 - a / p) * (1 - sp.exp(-p * T)) / p
    rest = a / k
    disc = sp.simplify(p**2 - 4 * k)
    value = float(disc.subs(sample))
    if abs(value) <= 1e-12 * float((p**2).subs(sample) + abs(k.subs(sample))):
        raise NoClosedFormError("critically damped combination: not handled in closed form")
    if value > 0:
        # z2 = (-p - √disc)/2 has no cancellation for p > 0; z1 = k/z2 (the product of the
        # roots) keeps the slow root accurate when damping is large (a stiff system).
        z2 = (-p - sp.sqrt(disc)) / 2
        z1 = k / z2
        c1 = (v0 - z2 * (s0 - rest)) / (z1 - z2)
        return rest + c1 * sp.exp(z1 * T) + (s0 - rest - c1) * sp.exp(z2 * T)
    omega = sp.sqrt(-disc) / 2
    decay = sp.exp(-p * T / 2)
    c1 = s0 - rest
    c2 = (v0 + p * c1 / 2) / omega
    return rest + decay * (c1 * sp.cos(omega * T) + c2 * sp.sin(omega * T))


# --------------------------------------------------------------------------- numerics


@dataclass(frozen=True)
class CompiledMotion:
    """``q'' = f(q, q')`` at fixed parameter values (SI), for scipy's integrators."""

    n: int
    accel: Callable[[np.ndarray, np.ndarray], np.ndarray]

    def rhs(self, t: float, y: np.ndarray) -> np.ndarray:
        """Return the state derivative (q', q'') of the state y = (q, q')."""
        return np.concatenate([y[self.n :], self.accel(y[: self.n], y[self.n :])])

    def jacobian(self, y: np.ndarray, step: float = 1e-7) -> np.ndarray:
        """Return d(rhs)/dy by central differences (for the stiffness estimate)."""
        size = len(y)
        out = np.empty((size, size))
        for k in range(size):
            dy = np.zeros(size)
            dy[k] = step * max(1.0, abs(y[k]))
            out[:, k] = (self.rhs(0.0, y + dy) - self.rhs(0.0, y - dy)) / (2 * dy[k])
        return out


def compile_equations(eom: EquationsOfMotion, values: Mapping[sp.Symbol, float]) -> CompiledMotion:
    """Bind parameter values (by symbol) and compile the accelerations."""
    q, qd = list(eom.model.q), list(eom.model.qd)
    mass, rhs = eom.mass.subs(values), eom.rhs.subs(values)
    left = (mass.free_symbols | rhs.free_symbols) - set(q) - set(qd)
    if left:
        raise ValueError(f"no value for parameter(s): {', '.join(sorted(map(str, left)))}")
    fm = sp.lambdify([q, qd], mass, modules="numpy")
    fr = sp.lambdify([q, qd], rhs, modules="numpy")

    def accel(qv: np.ndarray, qdv: np.ndarray) -> np.ndarray:
        m = np.asarray(fm(qv, qdv), dtype=float)
        return np.linalg.solve(m, np.asarray(fr(qv, qdv), dtype=float).ravel())

    return CompiledMotion(len(q), accel)


STIFF_RATIO = 200.0
"""Above this |λ_max| · horizon the integration is stiff: an explicit method would need ~|λ|T/3
steps at its stability limit whatever the tolerance, so LSODA (implicit BDF where stiff) is
used; scripts/bench_dynamics.py measures it 25x faster than DOP853 at |λ|T ≈ 900."""


def stiffness(motion: CompiledMotion, y0: np.ndarray, horizon: float) -> float:
    """Return |λ|_max · horizon of the linearized state equation at y0."""
    return float(np.max(np.abs(np.linalg.eigvals(motion.jacobian(y0))))) * horizon


def integrate(
    motion: CompiledMotion,
    y0: Sequence[float],
    times: np.ndarray,
    *,
    method: str = "auto",
    rtol: float = 1e-10,
) -> tuple[np.ndarray, str]:
    """Integrate from y0 = (q0, q'0) and return (q at ``times`` (n x len), method used).

    ``auto`` picks DOP853, or LSODA when the system is stiff over the horizon (a large relative
    viscosity b makes one rate b·μ fast: an explicit method would crawl at its stability limit).
    """
    y = np.asarray(y0, dtype=float)
    horizon = float(times[-1])
    if method == "auto":
        method = "LSODA" if stiffness(motion, y, horizon) > STIFF_RATIO else "DOP853"
    sol = solve_ivp(motion.rhs, (0.0, horizon), y, method=method, t_eval=times,
                    rtol=rtol, atol=rtol * 1e-2)  # fmt: skip
    if not sol.success:
        raise ValueError(f"integration with {method} failed: {sol.message}")
    return sol.y[: motion.n], method
