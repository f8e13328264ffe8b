"""An independent check of the scene engine: the same system in ``sympy.physics.mechanics``.

What is **shared** with the engine (:class:`~dynagrade.scene.model.Model`):

* the kinematic poses ``x(q), y(q), theta(q)`` of every body (``model.poses``: the connections
  solved for the configuration), the masses and central moments of inertia (``model.inertia``);
* the scene's force records themselves (which body, f, delta, the line a body moves along, the
  default normal force ``m g |cos(line)|`` of a body on a line, as documented in ``forces.py``).

What is **independent**: the poses become functions of ``q(t)`` (``dynamicsymbols``); mechanics
differentiates them into point velocities and frame angular velocities; the kinetic energy is
that of ``RigidBody``/``Particle`` objects; the non-conservative loads are built as force and
torque vectors from the force records (friction opposes the velocity mechanics computed) and
turned into generalized forces by ``LagrangesMethod`` through its partial velocities; Lagrange's
equations are formed by mechanics, not by the engine's ``mass_matrix``, ``potential`` or
``generalized_forces``.

The result is returned in the engine's plain symbols (``model.q``, ``model.qd``), so that
``M(q) q'' = forcing(q, q')`` can be compared with the engine's
``A q'' = Q - Π' - (velocity terms)`` by substitution.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import sympy as sp
import sympy.physics.mechanics as me

from dynagrade.scene.connections import Rolls, Slides
from dynagrade.scene.expressions import angle, value
from dynagrade.scene.forces import (
    BrakeShoe,
    Couple,
    Friction,
    Push,
    RollingFriction,
    Spring,
    TorsionSpring,
    Viscous,
)
from dynagrade.scene.model import G, Model


def lagrange_with_mechanics(
    model: Model, direction: tuple[float, ...] | None = None
) -> tuple[sp.Matrix, sp.Matrix]:
    """Return (mass matrix, forcing) of Lagrange's equations formed by sympy.physics.mechanics.

    ``direction`` is the sense of the motion that friction-like loads oppose (1-DOF: ``(1,)``
    means q' > 0, the default); ``M q'' = forcing`` in the engine's symbols ``q``, ``q_dot``.
    """
    n = len(model.q)
    direction = direction or (1,) * n
    t = me.dynamicsymbols._t
    qt = list(me.dynamicsymbols(" ".join(f"dg_q{k}" for k in range(n)), seq=True))
    qdt = [c.diff(t) for c in qt]
    to_t = dict(zip(model.q, qt, strict=True))
    sense: dict[sp.Expr, float] = dict(zip(qdt, direction, strict=True))

    frame_n = me.ReferenceFrame("N")
    origin = me.Point("O")
    origin.set_vel(frame_n, 0)
    frames: dict[str, me.ReferenceFrame] = {}
    points: dict[str, me.Point] = {}
    parts: list[me.RigidBody | me.Particle] = []
    potential = sp.Integer(0)
    for k, body in enumerate(model.scene.bodies):
        x, y, theta = (sp.sympify(c).subs(to_t) for c in model.poses[body.name])
        frame = frame_n.orientnew(f"B{k}", "Axis", (theta, frame_n.z))
        point = origin.locatenew(f"P{k}", x * frame_n.x + y * frame_n.y)
        point.set_vel(frame_n, point.pos_from(origin).dt(frame_n))
        frames[body.name], points[body.name] = frame, point
        mass, inertia = model.inertia[body.name]
        if inertia == 0:
            parts.append(me.Particle(f"b{k}", point, mass))
        else:
            dyadic = me.inertia(frame, 0, 0, inertia)
            parts.append(me.RigidBody(f"b{k}", point, frame, mass, (dyadic, point)))
        if model.scene.vertical:
            potential += mass * G * y

    potential += _springs(model, points, frames, origin, frame_n, to_t)
    loads = _loads(model, frame_n, frames, points, sense)
    kinetic = sum((p.kinetic_energy(frame_n) for p in parts), sp.Integer(0))
    method = me.LagrangesMethod(kinetic - potential, qt, forcelist=loads, frame=frame_n)
    method.form_lagranges_equations()
    back = {d: s for d, s in zip(qdt, model.qd, strict=True)}
    back.update({c: s for c, s in zip(qt, model.q, strict=True)})

    def plain(mat: sp.Matrix) -> sp.Matrix:
        # Derivatives first, so that q'(t) is not turned into d(q)/dt of a plain symbol.
        return sp.Matrix(mat).subs({d: back[d] for d in qdt}).subs(back)

    return plain(method.mass_matrix), plain(method.forcing)


Load = tuple[me.Point | me.ReferenceFrame, me.Vector]


def _loads(
    model: Model,
    frame_n: me.ReferenceFrame,
    frames: dict[str, me.ReferenceFrame],
    points: dict[str, me.Point],
    sense: dict[sp.Expr, float],
) -> list[Load]:
    """Return the forcelist of the scene's force records: (Point, force) and (Frame, torque)."""
    syms = model.symbols
    loads: list[Load] = []
    for k, force in enumerate(model.scene.forces):
        where = f"force {k + 1} ({force.kind})"
        point, frame = points[force.body], frames[force.body]
        velocity = point.vel(frame_n)
        spin = frame.ang_vel_in(frame_n).dot(frame_n.z)
        if isinstance(force, Push):
            a = angle(force.angle, syms, where)
            mag = value(force.magnitude, syms, where)
            if force.radius is not None:
                # The point of the body at radius/at in the drawn configuration, turning with it.
                rho = value(force.radius, syms, where)
                at = angle(force.at, syms, where)
                point = point.locatenew(
                    f"F{k}", rho * (sp.cos(at) * frame.x + sp.sin(at) * frame.y)
                )
                point.v2pt_theory(points[force.body], frame_n, frame)
            loads.append((point, mag * (sp.cos(a) * frame_n.x + sp.sin(a) * frame_n.y)))
        elif isinstance(force, Couple):
            loads.append((frame, value(force.moment, syms, where) * frame_n.z))
        elif isinstance(force, Viscous):
            if force.to is not None:
                other = points[force.to]
                relative = velocity - other.vel(frame_n)
                loads.append((point, -value(force.b, syms, where) * relative))
                loads.append((other, value(force.b, syms, where) * relative))
            else:
                loads.append((point, -value(force.b, syms, where) * velocity))
        elif isinstance(force, BrakeShoe):
            torque = (value(force.f, syms, where) * value(force.press, syms, where)
                      * value(force.radius, syms, where))  # fmt: skip
            loads.append((frame, -torque * _sign(spin, sense) * frame_n.z))
        elif isinstance(force, (Friction, RollingFriction)):
            line = _line(model, force.body, where)
            mass = model.inertia[force.body][0]
            normal = (value(force.normal, syms, where) if force.normal is not None
                      else mass * G * sp.Abs(sp.cos(line)))  # fmt: skip
            if isinstance(force, Friction):
                e = sp.cos(line) * frame_n.x + sp.sin(line) * frame_n.y
                carrier = _carrier(model, force.body)
                slip = (velocity - (points[carrier].vel(frame_n) if carrier else 0 * e)).dot(e)
                magnitude = value(force.f, syms, where) * normal
                loads.append((point, -magnitude * _sign(slip, sense) * e))
                if carrier:
                    loads.append((points[carrier], magnitude * _sign(slip, sense) * e))
            else:
                magnitude = value(force.delta, syms, where) * normal
                loads.append((frame, -magnitude * _sign(spin, sense) * frame_n.z))
        elif isinstance(force, (Spring, TorsionSpring)):
            continue  # conservative: in the potential (_springs)
        else:  # pragma: no cover - a new force kind must be added here too
            raise TypeError(f"{where}: no mechanics load for {type(force).__name__}")
    return loads


def _carrier(model: Model, body: str) -> str | None:
    for conn in model.scene.connections:
        if isinstance(conn, (Slides, Rolls)) and conn.body == body:
            return conn.carrier
    return None


def _springs(model: Model, points: dict[str, me.Point], frames: dict[str, me.ReferenceFrame],
             origin: me.Point, frame_n: me.ReferenceFrame,
             to_t: dict[sp.Symbol, sp.Expr]) -> sp.Expr:  # fmt: skip
    """Return the springs' potential c((f+λ)² − f²)/2 from mechanics' own points and frames.

    A linear spring's λ is the displacement of its end along its fixed direction (see
    ``forces.Spring``); a torsion spring's λ is the angle its body's frame has turned from the
    drawing relative to the frame of ``to`` (or N), read off the frames' direction cosines::

        twist = atan2(B.x · A.y, B.x · A.x) − (the same in the drawing)     A: ``to``'s frame or N

    The static extensions are the engine's (they come from equilibrium or the data)."""
    out = sp.Integer(0)
    statics = model.static_extensions
    zero = {v: 0 for v in to_t.values()}
    for spring in model.elastic:
        where = f"spring {spring.name!r}"
        if isinstance(spring, TorsionSpring):
            lam = _twist(frames[spring.body], frames[spring.to] if spring.to else frame_n, zero)
            c = value(spring.c, model.symbols, where)
            f = sp.sympify(statics[spring.name])
            out += c * ((f + lam) ** 2 - f**2) / 2
            continue
        a = angle(spring.angle, model.symbols, where)
        e = sp.cos(a) * frame_n.x + sp.sin(a) * frame_n.y

        def end(body: str, radius, at, e=e, where=where) -> sp.Expr:  # type: ignore[no-untyped-def]
            pos = points[body].pos_from(origin)
            if radius is not None:
                frame = frames[body]
                ang = angle(at, model.symbols, where)
                rho = value(radius, model.symbols, where)
                pos = pos + rho * (sp.cos(ang) * frame.x + sp.sin(ang) * frame.y)
            along = pos.dot(e)
            return along - along.subs(zero)

        lam = end(spring.body, spring.radius, spring.at)
        if spring.to is not None:
            lam -= end(spring.to, spring.to_radius, spring.to_angle)
        c = value(spring.c, model.symbols, where)
        f = sp.sympify(statics[spring.name])
        out += c * ((f + lam) ** 2 - f**2) / 2
    return out


def _twist(body: me.ReferenceFrame, ground: me.ReferenceFrame, zero: dict) -> sp.Expr:  # type: ignore[type-arg]
    """Return the counter-clockwise angle ``body`` has turned relative to ``ground`` since the
    drawing (planar frames about z), from the direction cosines alone."""
    turned = sp.atan2(body.x.dot(ground.y), body.x.dot(ground.x))
    return turned - turned.subs(zero)


def _sign(rate: sp.Expr, sense: dict[sp.Expr, float]) -> sp.Expr:
    """Return the sign of a velocity (linear in q') for the motion in the given sense."""
    return sp.sign(sp.expand(rate).subs(sense))


def _line(model: Model, body: str, where: str) -> sp.Expr:
    """Return the angle (radians) of the line along which ``body`` slides or rolls."""
    for conn in model.scene.connections:
        if isinstance(conn, (Slides, Rolls)) and conn.body == body:
            return angle(conn.angle, model.symbols, where)
    raise ValueError(f"{where}: body {body} does not move along a line; give normal explicitly")


def largest_gap(
    model: Model,
    values: Mapping[str, float],
    states: Sequence[Sequence[float]],
    direction: tuple[float, ...] | None = None,
) -> float:
    """Return the largest relative gap between the engine's ``A q'' = rhs`` and mechanics'
    ``M q'' = forcing`` at the given states ``(q..., q'...)`` and parameter values (SI, by
    name): |ours − theirs| over the entries of A and of rhs, each scaled by the largest entry
    of its matrix over all the states (a rest state's rhs is zero up to round-off)."""
    from dynagrade.scene.lagrange import equations_of_motion

    eom = equations_of_motion(model, direction)
    mass, forcing = lagrange_with_mechanics(model, direction)
    subs = {model.symbols[k]: v for k, v in values.items() if k in model.symbols}
    worst = 0.0
    for ours, theirs in ((eom.mass, mass), (eom.rhs, forcing)):
        pairs = []
        for state in states:
            at = subs | dict(zip((*model.q, *model.qd), state, strict=True))
            pairs.append([np.array(sp.Matrix(m).xreplace(at).evalf(30), dtype=float)
                          for m in (ours, theirs)])  # fmt: skip
        scale = max(float(np.abs(m).max()) for pair in pairs for m in pair)
        if scale > 0:
            worst = max(worst, *(float(np.abs(a - b).max()) / scale for a, b in pairs))
    return worst
