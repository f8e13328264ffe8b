"""Free small vibrations of a conservative 1-DOF scene about its drawn rest position (task 8.5).

The drawn configuration q = 0 is the position of rest (the springs at their static extensions,
which follow from equilibrium unless the scene gives them: see ``Model.static_extensions``).
With ``T = A(q) q'^2 / 2`` and ``Π(q)``::

    T ≈ A(0) q'^2 / 2,   Π ≈ Π''(0) q^2 / 2   (Π'(0) = 0: checked)   =>   q'' + k^2 q = 0,
    k^2 = C / A(0),  C = Π''(0),  period 2π/k,  q = q0 cos kt + (q'0/k) sin kt.

``C ≤ 0`` is an unstable (or, at zero, neutral) equilibrium: :class:`UnstableError`, never a
frequency.  The independent second method, :func:`simulated_frequency`, integrates the full
nonlinear equation ``A(q) q'' + A'(q) q'^2 / 2 = -Π'(q)`` with the SAME Π (not truncated: the
exact poses under gravity and each spring's exact extension along its fixed direction) from
rest at q = amplitude, and measures the period between zero crossings; it differs from k by
O(amplitude²) (the anharmonic terms Π''', Π'''', A', A'' of the exact equation).

Only gravity and springs may act: the task neglects resistance, and other force elements
(friction, pushes, couples) are not in the model's Π.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from dynagrade.scene.expressions import value
from dynagrade.scene.forces import Spring, TorsionSpring
from dynagrade.scene.model import G, Model, NotEquilibriumError, UndeterminedStaticsError, numeric

__all__ = [
    "NotEquilibriumError",
    "UndeterminedStaticsError",
    "UnstableError",
    "Vibration",
    "law",
    "phase",
    "probe_amplitude",
    "simulated_frequency",
    "small_vibrations",
]

EQUILIBRIUM_RTOL = 1e-9
"""|Π'(0)| allowed, relative to the gross generalized force Σ|m g y_n'| + Σ|c f_st λ'| at q = 0."""
NEUTRAL_RTOL = 1e-12
"""|Π''(0)| below this fraction of the gross stiffness (Σ of the shares' sizes) is neutral."""


class UnstableError(ValueError):
    """The rest position is not stable: C = Π''(0) ≤ 0 (``kind``: "unstable" or "neutral")."""

    def __init__(self, message: str, kind: str, stiffness: float) -> None:
        super().__init__(message)
        self.kind = kind
        self.stiffness = stiffness


@dataclass(frozen=True)
class Vibration:
    """Small free vibrations about q = 0 (SI units of the scene's coordinate).

    ``k2`` = k² (1/s²), ``k`` the cyclic frequency (1/s), ``period`` 2π/k (s), ``A0`` the reduced
    inertia A(0) (T = A q'²/2), ``C`` the reduced stiffness Π''(0) (Π ≈ C q²/2), and
    ``static_extensions`` the springs' static extensions used (by spring name).
    """

    k2: float
    k: float
    period: float
    A0: float
    C: float
    static_extensions: Mapping[str, float] = field(default_factory=dict)


def _check(model: Model) -> None:
    if len(model.q) != 1:
        raise ValueError("small vibrations: the scene must have one coordinate")
    others = [f.kind for f in model.scene.forces if not isinstance(f, (Spring, TorsionSpring))]
    if others:
        raise ValueError(
            "free vibrations of a conservative system: only gravity and springs may act, "
            f"the scene has {', '.join(sorted(set(others)))}"
        )


def _scales(model: Model, values: Mapping[str, float]) -> tuple[float, float]:
    """Return the gross sizes of Π'(0) and Π''(0): the sums of the absolute shares of every
    weight (m g y_n', m g y_n'') and spring (c f_st λ'; c λ'² and c f_st λ''), at q = 0."""
    (q,) = model.q
    first: list[sp.Expr] = []
    second: list[sp.Expr] = []
    if model.scene.vertical:
        for n, (m, _) in model.inertia.items():
            y = model.poses[n][1]
            first.append(m * G * sp.diff(y, q))
            second.append(m * G * sp.diff(y, q, 2))
    statics = model.static_extensions
    for spring in model.elastic:
        c = value(spring.c, model.symbols, f"spring {spring.name!r}: c")
        lam, f = model.spring_extensions[spring.name], statics[spring.name]
        first.append(c * f * sp.diff(lam, q))
        second += [c * sp.diff(lam, q) ** 2, c * f * sp.diff(lam, q, 2)]

    def gross(terms: list[sp.Expr]) -> float:
        return sum((abs(float(numeric(t, values, model).subs(q, 0))) for t in terms), 0.0)

    return gross(first), gross(second)


def small_vibrations(model: Model, values: Mapping[str, float]) -> Vibration:
    """Return k², k, the period, A(0) and C = Π''(0) of small free vibrations about q = 0.

    Raises :class:`NotEquilibriumError` if Π'(0) ≠ 0 (the drawn position is not a rest),
    :class:`UnstableError` if C ≤ 0, :class:`UndeterminedStaticsError` if the springs' static
    extensions are open and matter (see ``Model.static_extensions``).
    """
    _check(model)
    (q,) = model.q
    pot = model.potential
    a0 = float(numeric(model.mass_matrix[0, 0], values, model).subs(q, 0))
    slope = float(numeric(sp.diff(pot, q), values, model).subs(q, 0))
    gross, scale = _scales(model, values)
    if abs(slope) > EQUILIBRIUM_RTOL * gross:
        raise NotEquilibriumError(
            f"scene {model.scene.title!r}: the drawn position is not an equilibrium: "
            f"dΠ/dq(0) = {slope:.6g} (weights and springs: {gross:.6g})"
        )
    if not a0 > 0:
        raise ValueError(f"scene {model.scene.title!r}: the reduced inertia A(0) = {a0:g} ≤ 0")
    stiff = float(numeric(sp.diff(pot, q, 2), values, model).subs(q, 0))
    statics = {n: float(numeric(e, values, model)) for n, e in model.static_extensions.items()}
    # C is a sum of shares of the size of the springs' and weights' terms; a cancellation down
    # to round-off is a neutral equilibrium, not a tiny frequency.
    if stiff <= NEUTRAL_RTOL * scale:
        kind = "neutral" if abs(stiff) <= NEUTRAL_RTOL * scale else "unstable"
        raise UnstableError(
            f"scene {model.scene.title!r}: the rest position is {kind} (C = Π''(0) = "
            f"{stiff:.6g} ≤ 0): there are no small vibrations about it",
            kind,
            stiff,
        )
    k2 = stiff / a0
    k = math.sqrt(k2)
    return Vibration(k2, k, 2 * math.pi / k, a0, stiff, statics)


def law(vib: Vibration, y0: float, yd0: float, digits: int = 4) -> tuple[float, str]:
    """Return (amplitude, text) of y(t) = y0 cos kt + (yd0/k) sin kt.

    The amplitude a = sqrt(y0² + (yd0/k)²) is in the unit of ``y0`` (``yd0`` in that unit per
    second); the text writes the coefficients and k with ``digits`` significant digits.
    """
    c2 = yd0 / vib.k
    amplitude = math.hypot(y0, c2)
    k = _g(vib.k, digits)
    text = f"y(t) = {_g(y0, digits)} cos({k} t)"
    text += f" {'-' if c2 < 0 else '+'} {_g(abs(c2), digits)} sin({k} t)"
    return amplitude, text


def phase(vib: Vibration, y0: float, yd0: float) -> float:
    """Return β of y = a sin(kt + β), in (-π, π]: sin β = y0/a, cos β = (yd0/k)/a."""
    return math.atan2(y0, yd0 / vib.k)


def _g(x: float, digits: int) -> str:
    return f"{x:.{digits}g}"


def probe_amplitude(model: Model, values: Mapping[str, float], rel: float = 1e-4) -> float:
    """Return an amplitude of q, in its own unit, at which the fastest body's centre moves
    ``rel`` of the drawing's size (the largest distance between centres, or from the origin)
    or the fastest body turns ``rel`` rad: small whatever the coordinate measures."""
    (q,) = model.q
    centres, rates = [], []
    for name in model.poses:
        x, y, th = (numeric(c, values, model) for c in model.poses[name])
        centres.append((float(x.subs(q, 0)), float(y.subs(q, 0))))
        rates.append((float(sp.diff(x, q).subs(q, 0)), float(sp.diff(y, q).subs(q, 0)),
                      float(sp.diff(th, q).subs(q, 0))))  # fmt: skip
    size = max((math.dist(a, b) for a in centres for b in centres), default=0.0)
    size = size or max((math.hypot(*c) for c in centres), default=0.0) or 1.0
    fastest = max((max(math.hypot(vx, vy) / size, abs(w)) for vx, vy, w in rates), default=0.0)
    if not fastest > 0:
        raise ValueError(f"scene {model.scene.title!r}: no body moves with the coordinate")
    return rel / fastest


def simulated_frequency(
    model: Model,
    values: Mapping[str, float],
    amplitude: float,
    *,
    periods: int = 8,
    rtol: float = 1e-12,
) -> float:
    """Return k measured on the full nonlinear motion released from rest at q = ``amplitude``.

    Integrates ``A(q) q'' + A'(q) q'^2 / 2 = -Π'(q)`` (the model's exact Π, not its quadratic
    part) with DOP853 over ``periods`` periods of the small-vibration estimate, and takes the
    period between the first and last downward zero crossings (located by the integrator's
    event root finding on its dense output): k_sim = 2π / period.
    """
    _check(model)
    if amplitude == 0:
        raise ValueError("simulated_frequency needs a nonzero amplitude")
    guess = small_vibrations(model, values)
    inertia, slope_a, force = _compiled(model, values)

    def rhs(t: float, s: np.ndarray) -> tuple[float, float]:
        q, v = float(s[0]), float(s[1])
        return v, (force(q) - 0.5 * slope_a(q) * v * v) / inertia(q)

    def crossing(t: float, s: np.ndarray) -> float:
        return float(s[0])

    crossing.direction = -1 if amplitude > 0 else 1  # type: ignore[attr-defined]
    horizon = (periods + 0.5) * guess.period
    sol = solve_ivp(rhs, (0.0, horizon), (amplitude, 0.0), method="DOP853", events=crossing,
                    rtol=rtol, atol=rtol * abs(amplitude) * 1e-2,
                    max_step=guess.period / 20)  # fmt: skip
    if not sol.success:
        raise RuntimeError(f"simulated_frequency: the integration failed: {sol.message}")
    times = sol.t_events[0]
    if times.size < 2:
        raise ValueError(
            f"the motion released at q = {amplitude:g} does not oscillate about q = 0 "
            "(too large an amplitude?)"
        )
    period = float(times[-1] - times[0]) / (times.size - 1)
    return 2 * math.pi / period


def _compiled(
    model: Model, values: Mapping[str, float]
) -> tuple[Callable[[float], float], Callable[[float], float], Callable[[float], float]]:
    """Return A(q), A'(q) and -Π'(q) as float functions, the parameter values bound."""
    (q,) = model.q
    a = numeric(model.mass_matrix[0, 0], values, model)
    force = numeric(-sp.diff(model.potential, q), values, model)
    fns = [sp.lambdify([q], e, modules="math") for e in (a, sp.diff(a, q), force)]
    return (lambda x: float(fns[0](x)), lambda x: float(fns[1](x)),
            lambda x: float(fns[2](x)))  # fmt: skip
