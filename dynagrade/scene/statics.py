"""Statics of a 1-DOF scene at its drawn configuration: the principle of virtual work.

A mechanism in equilibrium is studied at one configuration only, the drawn one (q = 0), so the
kinematics are needed there to first order and no more.  The connections give residuals
R(z, q) = 0 in the unknowns z (every body's pose and the auxiliary travels of sliders); the
drawn configuration z0 is every body's reference centre with rotation 0 (the engine's
convention), and the virtual displacements follow by implicit differentiation::

        R(z0, 0) = 0                      assembled in the drawn configuration
        R_z dz/dq = -R_q   at (z0, 0)     one degree of freedom: R_z square and regular

This needs no choice of branch for a closed loop (a four-bar, a rocker with a sliding pin): the
drawing picks it.  The relations are derived once per scene in symbols (:func:`loop`) and
compiled; at given lengths and angles the drawing and dz/dq are numbers in double precision
(never rounded).  :class:`DrawnModel` is a :class:`~dynagrade.scene.model.Model` whose poses are
z0 + (dz/dq) q, exact to first order, so Π'(0) and Q(0) of the engine are exact to round-off.

Two methods, independent of each other:

* :func:`solve_equilibrium`: δA = (-Π'(0) + Q(0)) δq = 0 is linear in the unknown parameter
  (P, M, Q, c or h; the other force parameters stay symbols too); it is solved for the unknown
  in symbols, then the numbers are substituted (decimals as exact rationals).
* :func:`finite_difference_work`: positions at q = ±ε by Newton on the full (nonlinear)
  residuals from z0; the work of the active forces (gravity, springs, forces, couples) from the
  drawn configuration to each, evaluated from the positions alone.  In equilibrium the central
  difference vanishes to round-off and each one-sided work is O(ε²);
  :func:`solve_by_finite_differences` finds the unknown that makes it vanish.

Extra primitives for loops (this module's :data:`StaticConnection` adds them to the engine's):
``free`` places a body without constraining it, ``pin`` hinges two bodies (or a body to the
ground) at a point of the drawing, ``turn`` makes the rotation of a body the coordinate.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Annotated, Any, Literal, Union, get_args

import mpmath
import numpy as np
import sympy as sp
from pydantic import Field, model_validator

from dynagrade.models import Record
from dynagrade.scene.bodies import pose_symbols
from dynagrade.scene.connections import Connection, Turn, relations
from dynagrade.scene.expressions import value
from dynagrade.scene.forces import Couple, Push, Spring, TorsionSpring
from dynagrade.scene.model import Model, Scene

Num = str | float | int
EPS = 1e-6
"""Default virtual displacement of the numerical check, relative: the fastest body's centre
moves this fraction of the drawing's size, or it turns this many radians (:func:`step`)."""


class StaticsError(ValueError):
    """The drawn configuration is not assembled, not 1-DOF, singular, or not well posed."""


class Free(Record):
    """Place ``body`` with its centre at (x, y) in the drawing, unconstrained (pins hold it)."""

    kind: Literal["free"] = "free"
    body: str
    x: Num = 0
    y: Num = 0


class Pin(Record):
    """Hinge the point of ``body`` at (x, y) of the drawing to the point of ``to`` there (or to
    the ground without ``to``): two relations.  Both bodies are placed first::

        body ●───────○ (x, y) ───────● to      the two material points stay together
    """

    kind: Literal["pin"] = "pin"
    body: str
    to: str | None = None
    x: Num
    y: Num


_ENGINE = get_args(get_args(Connection)[0])
StaticConnection = Annotated[
    Union[(*_ENGINE, Free, Pin)],  # type: ignore[valid-type]
    Field(discriminator="kind"),
]
"""The engine's connections (``turn`` among them) plus ``free`` and ``pin``."""


class StaticScene(Scene):
    """A scene that may use the loop primitives; one coordinate, drawn at q = 0."""

    connections: tuple[StaticConnection, ...]  # type: ignore[assignment]

    @model_validator(mode="after")
    def _pins(self) -> StaticScene:
        known = {b.name for b in self.bodies}
        for conn in self.connections:
            if isinstance(conn, Pin) and conn.to is not None and conn.to not in known:
                raise ValueError(f"pin: unknown body {conn.to!r}")
        if len(self.coordinates) != 1:
            raise ValueError("a statics scene has one generalized coordinate")
        return self


def _call(f: Any, *args: float) -> np.ndarray:
    """Evaluate a lambdified function as a float array."""
    return np.asarray(f(*args), dtype=np.float64)


def _exact(v: float | int | sp.Expr) -> sp.Expr:
    """Return a number as an exact sympy number (a float as the decimal it prints)."""
    if isinstance(v, sp.Expr):
        return v
    if isinstance(v, int):
        return sp.Integer(v)
    return sp.Rational(repr(float(v)))


def _rot(th: sp.Expr, dx: sp.Expr, dy: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    return sp.cos(th) * dx - sp.sin(th) * dy, sp.sin(th) * dx + sp.cos(th) * dy


def _loop_relations(
    conn: Free | Pin,
    symbols: Mapping[str, sp.Expr],
    reference: dict[str, tuple[sp.Expr, sp.Expr]],
    where: str,
) -> list[tuple[str, sp.Expr]]:
    if isinstance(conn, Free):
        reference[conn.body] = (value(conn.x, symbols, where), value(conn.y, symbols, where))
        return []
    px, py = value(conn.x, symbols, where), value(conn.y, symbols, where)

    def material(body: str) -> tuple[sp.Expr, sp.Expr]:
        if body not in reference:
            raise StaticsError(f"{where}: place {body} before pinning it")
        x, y, th = pose_symbols(body)
        cx, cy = reference[body]
        dx, dy = _rot(th, px - cx, py - cy)
        return x + dx, y + dy

    ax, ay = material(conn.body)
    bx, by = material(conn.to) if conn.to is not None else (px, py)
    name = f"{conn.body}-{conn.to or 'ground'} pin"
    return [(f"{name} (x)", ax - bx), (f"{name} (y)", ay - by)]


@dataclass(frozen=True)
class Loop:
    """The relations of a scene, once, in symbols: residuals R(z, q; p) with p the parameters
    they use, the drawn configuration z0(p), and numpy versions of R, R_z, R_q and z0."""

    q: sp.Symbol
    unknowns: tuple[sp.Symbol, ...]
    residuals: tuple[sp.Expr, ...]
    names: tuple[str, ...]
    params: tuple[sp.Symbol, ...]
    drawn: tuple[sp.Expr, ...]
    functions: tuple[Any, Any, Any, Any]
    """R(z, q, p), R_z(z, q, p), R_q(z, q, p), z0(p), compiled with numpy."""


@dataclass(frozen=True)
class Kinematics:
    """The drawn configuration and its first-order virtual displacements at given numbers.

    ``drawn`` z0 and ``rate`` dz/dq at q = 0 (floats, double precision), ``gap`` the largest
    |R(z0, 0)|, ``conditioning`` σ_min/σ_max of R_z there; ``loop`` and ``p`` the numbers.
    """

    loop: Loop
    p: tuple[float, ...]
    drawn: dict[sp.Symbol, float]
    rate: dict[sp.Symbol, float]
    gap: float
    """Largest |R(z0, 0)| (m or rad): how well the drawing is assembled."""
    conditioning: float
    """σ_min/σ_max of R_z at the drawing (rows and columns scaled): 0 at a dead point."""
    size: float = 1.0
    """The largest |z0| (at least 1): the scale of :attr:`gap`, assembled when gap < 1e-9 size."""

    @property
    def assembled(self) -> bool:
        """Return whether the drawing satisfies the relations to 1e-9 of its size."""
        return self.gap < 1e-9 * self.size

    @property
    def q(self) -> sp.Symbol:
        """Return the coordinate."""
        return self.loop.q

    @property
    def unknowns(self) -> tuple[sp.Symbol, ...]:
        """Return the poses and travels z."""
        return self.loop.unknowns

    @property
    def residuals(self) -> tuple[sp.Expr, ...]:
        """Return the relations R(z, q; p) (symbols)."""
        return self.loop.residuals

    def residual(self, z: np.ndarray, qv: float) -> np.ndarray:
        """Return R(z, q) at these numbers."""
        return _call(self.loop.functions[0], *z, qv, *self.p)

    def jacobian(self, z: np.ndarray, qv: float) -> np.ndarray:
        """Return R_z(z, q) at these numbers."""
        return _call(self.loop.functions[1], *z, qv, *self.p)


_LOOPS: dict[int, tuple[Scene, Loop]] = {}


def loop(scene: Scene, symbols: Mapping[str, sp.Expr]) -> Loop:
    """Return the scene's relations and drawn configuration in symbols (derived once per scene
    object); :class:`StaticsError` if a body has no drawn position or q is unused."""
    hit = _LOOPS.get(id(scene))
    if hit is not None and hit[0] is scene:
        return hit[1]
    where = f"scene {scene.title!r}"
    pairs, reference = _relations(scene, symbols)
    (q,) = (sp.Symbol(c, real=True) for c in scene.coordinates)
    poses = [s for b in scene.bodies for s in pose_symbols(b.name)]
    residuals = [sp.sympify(r) for _, r in pairs]
    known = set(symbols.values())
    free = set().union(*(r.free_symbols for r in residuals))
    aux = sorted(free - set(poses) - {q} - known, key=str)
    if not any(r.has(q) for r in residuals):
        raise StaticsError(f"{where}: no connection uses the coordinate {q}")
    unplaced = [b.name for b in scene.bodies if b.name not in reference]
    if unplaced:
        raise StaticsError(f"{where}: no drawn position for body {', '.join(unplaced)} "
                           "(place it: fixed, slides, carried, free ...)")  # fmt: skip
    drawn: dict[sp.Symbol, sp.Expr] = {q: sp.Integer(0)}
    for b in scene.bodies:
        x, y, th = pose_symbols(b.name)
        cx, cy = reference[b.name]
        drawn |= {x: sp.sympify(cx), y: sp.sympify(cy), th: sp.Integer(0)}
    _drawn_travels(residuals, aux, drawn, where)
    unknowns = tuple(poses + aux)
    if len(residuals) != len(unknowns):
        raise StaticsError(
            f"{where}: {len(residuals)} relations for {len(unknowns)} unknown poses and travels "
            f"with {q} given: the mechanism has {len(unknowns) - len(residuals) + 1} degrees of "
            "freedom, not 1" if len(residuals) < len(unknowns) else
            f"{where}: {len(residuals)} relations for {len(unknowns)} unknowns: redundant "
            "constraints"
        )  # fmt: skip
    z0 = [drawn[s] for s in unknowns]
    used = set().union(free, *(sp.sympify(e).free_symbols for e in z0)) & known
    params = tuple(sorted(used, key=str))
    args = (*unknowns, q, *params)
    mat = sp.Matrix(residuals)
    functions = (
        sp.lambdify(args, residuals, "numpy"),
        sp.lambdify(args, mat.jacobian(sp.Matrix(unknowns)), "numpy"),
        sp.lambdify(args, mat.diff(q), "numpy"),
        sp.lambdify(params, z0, "numpy"),
    )
    out = Loop(q, unknowns, tuple(residuals), tuple(n for n, _ in pairs), params, tuple(z0),
               functions)  # fmt: skip
    if len(_LOOPS) > 256:
        _LOOPS.clear()
    _LOOPS[id(scene)] = (scene, out)
    return out


def kinematics(
    scene: Scene, symbols: Mapping[str, sp.Expr], values: Mapping[str, float]
) -> Kinematics:
    """Return the drawn configuration and dz/dq there at the given numbers (SI, by name);
    :class:`StaticsError` if it is not assembled (residuals off by more than 1e-9), not one
    degree of freedom, or singular (a dead point)."""
    where = f"scene {scene.title!r}"
    lp = loop(scene, symbols)
    left = [str(s) for s in lp.params if str(s) not in values]
    if left:
        raise StaticsError(f"{where}: the kinematics need a value of {', '.join(left)}")
    p = tuple(float(values[str(s)]) for s in lp.params)
    z0 = _call(lp.functions[3], *p)
    at0 = np.abs(_call(lp.functions[0], *z0, 0.0, *p))
    gap = float(at0.max()) if at0.size else 0.0
    # Relative to the drawing's size (a residual in m), at least 1 (a residual in rad).
    size = max(float(np.abs(z0).max()) if z0.size else 0.0, 1.0)
    if not math.isfinite(gap) or gap > 1e-9 * size:
        worst = int(np.nanargmax(np.where(np.isfinite(at0), at0, np.inf)))
        raise StaticsError(f"{where}: not assembled in the drawing: relation "
                           f"{lp.names[worst]!r} is off by {gap:.3g}")  # fmt: skip
    jac = _call(lp.functions[1], *z0, 0.0, *p)
    rhs = -_call(lp.functions[2], *z0, 0.0, *p).reshape(-1)
    sv = np.linalg.svd(_equilibrated(jac), compute_uv=False)
    if sv[-1] <= 1e-9 * sv[0]:
        raise StaticsError(f"{where}: the drawn configuration is singular (a dead point, or "
                           f"more than one degree of freedom): σ_min/σ_max = {sv[-1] / sv[0]:.2g}")  # fmt: skip
    rate = np.linalg.solve(jac, rhs)
    return Kinematics(lp, p, dict(zip(lp.unknowns, map(float, z0), strict=True)),
                      dict(zip(lp.unknowns, map(float, rate), strict=True)), gap,
                      float(sv[-1] / sv[0]), size)  # fmt: skip


def _equilibrated(jac: np.ndarray, sweeps: int = 4) -> np.ndarray:
    """Return R_z with its rows and columns scaled to unit size: the relations mix metres and
    radians (a screw's p/2π ≈ 1e-9 m per radian is no dead point); a true singularity stays."""
    out = np.array(jac, dtype=np.float64)
    for _ in range(sweeps):
        for axis in (1, 0):
            norms = np.linalg.norm(out, axis=axis, keepdims=True)
            out = out / np.where(norms > 0, norms, 1.0)
    return out


def _relations(
    scene: Scene, symbols: Mapping[str, sp.Expr]
) -> tuple[list[tuple[str, sp.Expr]], dict[str, tuple[sp.Expr, sp.Expr]]]:
    """Return the named residuals of every connection and the drawn centres they record."""
    reference: dict[str, tuple[sp.Expr, sp.Expr]] = {}
    pairs: list[tuple[str, sp.Expr]] = []
    for k, conn in enumerate(scene.connections):
        if isinstance(conn, (Free, Pin)):
            pairs += _loop_relations(conn, symbols, reference, f"connection {k + 1} ({conn.kind})")
        else:
            pairs += [(e.name, e.residual) for e in relations(conn, symbols, reference, k)]
    return pairs, reference


def kinematic_parameters(scene: Scene) -> frozenset[str]:
    """Return the names of the parameters the connections use (lengths and angles): the values
    :class:`DrawnModel` needs; the others (forces, stiffness, the unknown) stay symbols."""
    model = Model(scene)
    return frozenset(str(s) for s in loop(scene, model.symbols).params)


def _drawn_travels(
    residuals: list[sp.Expr], aux: list[sp.Symbol], drawn: dict[sp.Symbol, sp.Expr], where: str
) -> None:
    """Fill in the auxiliary travels at the drawing from the relations linear in one of them."""
    pending = set(aux)
    at0 = [r.xreplace(drawn) for r in residuals]
    while pending:
        done = False
        for r0 in at0:
            free = r0.free_symbols & pending
            if len(free) == 1:
                (s,) = free
                slope = sp.diff(r0, s)
                if not slope.has(s) and slope != 0:
                    drawn[s] = sp.expand(-r0.xreplace({s: 0}) / slope)
                    pending.discard(s)
                    at0 = [r.xreplace({s: drawn[s]}) for r in at0]
                    done = True
                    break
        if not done:
            raise StaticsError(
                f"{where}: cannot place {', '.join(map(str, pending))} in the drawing"
            )


@dataclass(frozen=True)
class DrawnModel(Model):
    """A model whose poses are exact to first order about the drawing: z0 + (dz/dq) q.

    ``geometry`` gives the values (SI, by parameter name) the kinematics need; the others (forces,
    stiffness, the unknown) stay symbols in Π and Q.
    """

    geometry: tuple[tuple[str, float], ...] = ()

    @cached_property
    def kinematics(self) -> Kinematics:
        """Return the drawn configuration and its virtual displacements."""
        return kinematics(self.scene, self.symbols, dict(self.geometry))

    @cached_property
    def poses(self) -> dict[str, tuple[sp.Expr, sp.Expr, sp.Expr]]:
        """Return every body's pose to first order in q about the drawing."""
        kin = self.kinematics
        (q,) = self.q
        return {b.name: tuple(sp.Float(kin.drawn[s], 17) + sp.Float(kin.rate[s], 17) * q  # type: ignore[misc]
                              for s in pose_symbols(b.name))
                for b in self.scene.bodies}  # fmt: skip

    @cached_property
    def work(self) -> sp.Expr:
        """Return δA/δq at q = 0 (:func:`virtual_work`), derived once."""
        return virtual_work(self)


def virtual_work(model: Model) -> sp.Expr:
    """Return δA/δq at q = 0: −∂Π/∂q(0) + Q(0) (gravity in a vertical scene, springs, forces,
    couples), in the parameter symbols; zero in equilibrium."""
    (q,) = model.q
    work = -sp.diff(model.potential, q) + model.generalized_forces()[0]
    return sp.expand(work.subs(q, 0))


@dataclass(frozen=True)
class Equilibrium:
    """The unknown that makes δA = 0: its value (SI), exact number, formula, and δA/δq."""

    unknown: str
    value: float
    exact: sp.Expr
    formula: sp.Expr
    work: sp.Expr
    coefficient: float
    """∂(δA/δq)/∂unknown at the values: nonzero for a well-posed problem."""


def solve_equilibrium(model: Model, unknown: str, values: Mapping[str, float]) -> Equilibrium:
    """Solve δA/δq(0) = 0 for the parameter ``unknown`` (linear in it) with the other values
    (SI, by name) substituted exactly; :class:`StaticsError` if it does not enter linearly with
    a nonzero coefficient."""
    where = f"scene {model.scene.title!r}"
    if unknown not in model.symbols:
        raise StaticsError(f"{where}: the unknown {unknown!r} is not a parameter of the scene")
    x = model.symbols[unknown]
    work = model.work if isinstance(model, DrawnModel) else virtual_work(model)
    if sp.expand(sp.diff(work, x, 2)) != 0:
        raise StaticsError(f"{where}: the virtual work is not linear in {unknown}")
    a, b = sp.diff(work, x), work.subs(x, 0)
    formula = -b / a if a != 0 else sp.nan
    subs = {
        model.symbols[k]: _exact(v)
        for k, v in values.items()
        if k in model.symbols and k != unknown
    }
    a_num, b_num = sp.sympify(a).xreplace(subs), sp.sympify(b).xreplace(subs)
    missing = a_num.free_symbols | b_num.free_symbols
    if missing:
        raise StaticsError(f"{where}: no value for {', '.join(sorted(map(str, missing)))}")
    scale = max(abs(float(t.xreplace(subs))) for t in sp.Add.make_args(sp.expand(work.subs(x, 1))))
    if a_num == 0 or abs(float(a_num)) <= 1e-12 * max(scale, 1e-300):
        raise StaticsError(f"{where}: {unknown} does no virtual work: it is not determined")
    exact = -b_num / a_num
    return Equilibrium(unknown, float(exact), exact, formula, work, float(a_num))


# --------------------------------------------------------------------------- second method


@dataclass(frozen=True)
class FiniteDifferenceWork:
    """The work of the active forces from the drawing to q = ±ε and ±ε/2 (J), and its scale.

    ``central`` = (A(+ε) − A(−ε)) / 2ε (J per unit q): zero to round-off in equilibrium;
    ``gross`` = Σ |δA_i/δq| of the forces one by one, the scale to compare with; ``ahead``,
    ``back`` = A(±ε) and ``ahead_half``, ``back_half`` = A(±ε/2): O(ε²) in equilibrium (no net
    work to first order either way); ``newton`` the largest residual left (m or rad).
    """

    eps: float
    central: float
    ahead: float
    back: float
    ahead_half: float
    back_half: float
    gross: float
    newton: float

    @property
    def relative(self) -> float:
        """Return |central| / gross: round-off (≲ 1e-8) in equilibrium."""
        return abs(self.central) / self.gross if self.gross else math.inf

    @property
    def order(self) -> float:
        """Return the smaller order p of A(±ε) ~ ε^p (from ε and ε/2): 2 in equilibrium, 1 out
        of it; ``inf`` when both works are at round-off (a mechanism linear in q)."""
        out = math.inf
        for full, half in ((self.ahead, self.ahead_half), (self.back, self.back_half)):
            if abs(full) > 1e-9 * self.gross * self.eps:
                out = min(out, math.log2(abs(full) / max(abs(half), 1e-300)))
        return out


DIGITS = 40
"""Decimal digits of the finite-difference positions and works (mpmath): the travels of a
scene may differ by many orders (a handle turning a fine screw), so double precision is not
enough to difference positions of points that move 1e-15 of their distance from the origin."""

_PRECISE: dict[int, tuple[Loop, tuple[Any, Any, Any]]] = {}


def _precise(lp: Loop) -> tuple[Any, Any, Any]:
    """Return R(z, q, p), R_z(z, q, p) and z0(p) of a loop compiled for mpmath (once)."""
    hit = _PRECISE.get(id(lp))
    if hit is not None and hit[0] is lp:
        return hit[1]
    args = (*lp.unknowns, lp.q, *lp.params)
    mat = sp.Matrix(lp.residuals)
    fns = (sp.lambdify(args, list(lp.residuals), "mpmath"),
           sp.lambdify(args, mat.jacobian(sp.Matrix(lp.unknowns)), "mpmath"),
           sp.lambdify(lp.params, list(lp.drawn), "mpmath"))  # fmt: skip
    if len(_PRECISE) > 256:
        _PRECISE.clear()
    _PRECISE[id(lp)] = (lp, fns)
    return fns


def _newton(kin: Kinematics, qv: Any, z0: list[Any]) -> tuple[list[Any], float]:
    """Return z at q = qv by Newton (in mpmath, :data:`DIGITS` digits) on the nonlinear
    residuals from z0; raise StaticsError when the mechanism cannot be moved that far."""
    residual, jacobian, _ = _precise(kin.loop)
    p = [mpmath.mpf(v) for v in kin.p]
    z = mpmath.matrix(z0)
    scale = max([abs(v) for v in z0] + [mpmath.mpf(1)])
    tol = scale * mpmath.mpf(10) ** (-DIGITS + 5)
    apart = StaticsError(f"the mechanism cannot be moved to q = {float(qv):g}: it comes apart")
    left = mpmath.inf
    try:
        for _ in range(60):
            r = mpmath.matrix(residual(*z, qv, *p))
            if any(isinstance(v, mpmath.mpc) or not mpmath.isfinite(v) for v in r):
                raise apart  # a loop that cannot close: sqrt of a negative number
            left = mpmath.norm(r, mpmath.inf)
            if left < tol:
                break
            z = z - mpmath.lu_solve(mpmath.matrix(jacobian(*z, qv, *p)), r)
    except (ZeroDivisionError, TypeError, AttributeError, ValueError) as exc:
        raise apart from exc  # mpmath on a complex or singular intermediate
    if left > 1e-12 * scale:
        raise apart
    return list(z), float(left)


def step(kin: Kinematics, bodies: Sequence[str], eps: float = EPS) -> float:
    """Return the finite-difference step in the coordinate's unit, free of scale: the fastest
    centre of ``bodies`` travels ``eps`` times the size of the drawing (the largest distance
    between their centres), and none turns by more than ``eps`` rad.  A handle coordinate and a
    screw-travel coordinate of one mechanism get steps 1e8 apart, each of its own size."""

    def at(name: str, which: dict[sp.Symbol, float]) -> tuple[float, float, float]:
        x, y, th = pose_symbols(name)
        return which[x], which[y], which[th]

    centres = [at(b, kin.drawn)[:2] for b in bodies]
    size = max((math.dist(c, d) for c in centres for d in centres), default=0.0)
    size = size or max((math.hypot(*c) for c in centres), default=0.0) or 1.0
    rates = []
    for b in bodies:
        vx, vy, w = at(b, kin.rate)
        rates += [math.hypot(vx, vy) / size, abs(w)]
    fastest = max(rates, default=0.0)
    if not fastest > 0:
        raise StaticsError("no body moves with the coordinate")
    return eps / fastest


def finite_difference_work(
    model: DrawnModel, values: Mapping[str, float], eps: float = EPS
) -> FiniteDifferenceWork:
    """Evaluate the work of the active forces to q = ±ε, ±ε/2 from the positions alone (Newton on the
    connection residuals from the drawing), every parameter at ``values`` (SI, the unknown too).

    ε is :func:`step` (``eps`` relative to the drawing's size); positions and works are in
    mpmath with :data:`DIGITS` digits, so the test is free of the scene's scale.  Gravity
    (vertical scene): −Σ m g Δy; a force: F·Δr of its point; a couple: M Δθ; a spring:
    −c((f + λ)² − f²)/2 with λ its extension along its fixed direction (f = static extension);
    a torsion spring the same with λ its twist.
    """
    kin = model.kinematics
    sym = model.symbols
    where = f"scene {model.scene.title!r}"
    mp = mpmath.mp
    with mpmath.workdps(DIGITS):

        def num(text: Num | None, what: str) -> Any:
            expr = value(text, sym, f"{where}: {what}").subs(
                {sym[k]: v for k, v in values.items() if k in sym}
            )
            return mpmath.mpf(float(expr))

        h = step(kin, [b.name for b in model.scene.bodies], eps)
        drawn = _precise(kin.loop)[2](*[mpmath.mpf(v) for v in kin.p])
        z0, _ = _newton(kin, mpmath.mpf(0), list(drawn))  # assembled to DIGITS
        index = {s: i for i, s in enumerate(kin.unknowns)}
        states = {}
        worst = 0.0
        for qv in (h, -h, h / 2, -h / 2):
            z, left = _newton(kin, mpmath.mpf(qv), z0)
            states[qv] = z
            worst = max(worst, left)

        def pose(z: list[Any], body: str) -> tuple[Any, Any, Any]:
            return tuple(z[index[s]] for s in pose_symbols(body))  # type: ignore[return-value]

        def point(z: list[Any], body: str, radius: Num | None, at: Num) -> tuple[Any, Any]:
            x, y, th = pose(z, body)
            if radius is None:
                return x, y
            a = num(at, "at") * mp.pi / 180 + th
            rho = num(radius, "radius")
            return x + rho * mpmath.cos(a), y + rho * mpmath.sin(a)

        def along(e: tuple[Any, Any], z: list[Any], body: str, radius: Num | None, at: Num) -> Any:
            (x, y), (x0, y0) = point(z, body, radius, at), point(z0, body, radius, at)
            return e[0] * (x - x0) + e[1] * (y - y0)

        def works(z: list[Any]) -> list[Any]:
            out = []
            if model.scene.vertical:
                g = mpmath.mpf(float(values["g"]))
                out += [-num(b.mass, "mass") * g * (pose(z, b.name)[1] - pose(z0, b.name)[1])
                        for b in model.scene.bodies]  # fmt: skip
            for force in model.scene.forces:
                if isinstance(force, (Push, Spring)):
                    a = num(force.angle, "angle") * mp.pi / 180
                    e = (mpmath.cos(a), mpmath.sin(a))
                if isinstance(force, Push):
                    d = along(e, z, force.body, force.radius, force.at)
                    out.append(num(force.magnitude, "magnitude") * d)
                elif isinstance(force, Couple):
                    turn = pose(z, force.body)[2] - pose(z0, force.body)[2]
                    out.append(num(force.moment, "moment") * turn)
                elif isinstance(force, (Spring, TorsionSpring)):
                    if isinstance(force, Spring):
                        lam = along(e, z, force.body, force.radius, force.at)
                        if force.to is not None:
                            lam -= along(e, z, force.to, force.to_radius, force.to_angle)
                    else:
                        lam = pose(z, force.body)[2] - pose(z0, force.body)[2]
                        if force.to is not None:
                            lam -= pose(z, force.to)[2] - pose(z0, force.to)[2]
                    if force.static_extension is None:
                        raise StaticsError(f"{where}: spring {force.name!r} needs its static "
                                           "extension (static_extension / static_twist)")  # fmt: skip
                    f, c = num(force.static_extension, "static extension"), num(force.c, "c")
                    out.append(-c * ((f + lam) ** 2 - f**2) / 2)
                else:
                    raise StaticsError(f"{where}: {force.kind} is not an active force of statics")
            return out

        ahead, back = works(states[h]), works(states[-h])
        gross = sum(abs(a - b) for a, b in zip(ahead, back, strict=True)) / (2 * h)
        return FiniteDifferenceWork(float(h), float((sum(ahead) - sum(back)) / (2 * h)),
                                    float(sum(ahead)), float(sum(back)),
                                    float(sum(works(states[h / 2]))),
                                    float(sum(works(states[-h / 2]))), float(gross), worst)  # fmt: skip


def solve_by_finite_differences(
    model: DrawnModel, unknown: str, values: Mapping[str, float], eps: float = EPS
) -> float:
    """Return the unknown (SI) that makes the finite-difference work vanish: the central work is
    linear in it, so two evaluations (unknown = 0 and 1) give the root exactly."""
    w0 = finite_difference_work(model, {**values, unknown: 0.0}, eps).central
    w1 = finite_difference_work(model, {**values, unknown: 1.0}, eps).central
    if w1 == w0:
        raise StaticsError(f"scene {model.scene.title!r}: {unknown} does no virtual work")
    return -w0 / (w1 - w0)


__all__ = [
    "DrawnModel",
    "Equilibrium",
    "FiniteDifferenceWork",
    "Free",
    "Kinematics",
    "Pin",
    "StaticConnection",
    "StaticScene",
    "StaticsError",
    "Turn",
    "finite_difference_work",
    "kinematic_parameters",
    "kinematics",
    "loop",
    "solve_by_finite_differences",
    "solve_equilibrium",
    "virtual_work",
]
