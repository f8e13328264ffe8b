"""Connection primitives: each turns into holonomic relations between body poses.

Angles are in degrees in the data (measured counter-clockwise from the x axis), radians inside.
Every body starts from its drawn (reference) configuration, where all rotations are zero and
every slide coordinate is zero; the relations hold for displacements from there.

Thread segment (straight, fixed direction e from end ``a`` to end ``b``)::

        a ●────────────► ● b        length L = (P_b - P_a)·e
          wound on a wheel at radius r, the tangent point lies on the
          "left" (k×e side) or "right" of the segment; the rim then adds -r·θ (left)
          or +r·θ (right) to P·e.  Without slip the segment's material moves as one,
          so both ends move equally along e: one relation per segment.

Planetary gear: a ``carried`` wheel's centre rides on a turning cage; a ``gear`` with a
``carrier`` counts both rotations relative to the cage (Willis).  A ``carried`` body with
``rigid: true`` is welded to the cage (a rod fixed to a pulley): it turns with it.

Rolling without slipping on a line of direction e (surface on the right of e)::

          ( ● )   θ = -s/R         s: displacement of the centre along e
        ───────► e

A screw of ``pitch`` p (travel per turn) advances its nut along e as the screw turns
counter-clockwise (a right-hand thread seen from the tip of e x k)::

        ══╪══╪══╪══► e      (ΔP_nut − ΔP_screw)·e = p (θ_screw − θ_nut) / 2π

A point on a circle (a pendulum bob, a joint on a crank) has its polar angle φ as a coordinate::

            ● P = C + ρ (cos(φ0 + φ), sin(φ0 + φ))
           /
          C ·····  φ0 drawn, φ from the drawing, counter-clockwise
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Annotated, Literal

import sympy as sp
from pydantic import Field, model_validator

from dynagrade.algebra import Equation
from dynagrade.models import Record
from dynagrade.scene.bodies import pose_symbols
from dynagrade.scene.expressions import angle, value

Num = str | float | int


class Fixed(Record):
    """The centre of a body is fixed at (x, y); the body rotates (or not: ``rotates: false``).

    ``coordinate`` makes its rotation (rad, counter-clockwise from the drawing) a generalized
    coordinate: φ of a wheel or a cage on a fixed axle.
    """

    kind: Literal["fixed"] = "fixed"
    body: str
    x: Num = 0
    y: Num = 0
    rotates: bool = True
    coordinate: str | None = None

    @model_validator(mode="after")
    def _turning(self) -> Fixed:
        if self.coordinate is not None and not self.rotates:
            raise ValueError(f"fixed {self.body}: a coordinate needs a body that rotates")
        return self


class Slides(Record):
    """The centre moves along a line through (x, y) at ``angle``; ``coordinate`` is its travel.

    The body translates (``rotates: false``, a load or slider) or also turns (a movable pulley);
    ``coordinate`` names a generalized coordinate of the scene, or is left out.
    """

    kind: Literal["slides"] = "slides"
    body: str
    x: Num = 0
    y: Num = 0
    angle: Num = 0
    coordinate: str | None = None
    rotates: bool = False
    carrier: str | None = None
    """The line is fixed in this body (a groove in a cart, the face of a prism) and moves and
    turns with it; ``coordinate`` is then the travel relative to it (ξ).  Place ``carrier`` first."""


class Rolls(Record):
    """The body rolls without slipping along a line (surface on the right of its direction);
    with ``carrier`` the surface belongs to that body (a cylinder on a cart): θ = θ_carrier − s/R."""

    kind: Literal["rolls"] = "rolls"
    body: str
    x: Num = 0
    y: Num = 0
    angle: Num = 0
    radius: Num
    coordinate: str | None = None
    carrier: str | None = None


class End(Record):
    """One end of a thread segment: a fixed point, a body's centre, or a body's rim."""

    body: str | None = None
    radius: Num | None = None
    side: Literal["left", "right"] | None = None


class Segment(Record):
    """A straight thread segment from ``a`` to ``b`` in a fixed direction (degrees)."""

    a: End
    b: End
    angle: Num


class Thread(Record):
    """An inextensible thread made of straight segments (over pulleys whose rims are ends)."""

    kind: Literal["thread"] = "thread"
    name: str
    segments: tuple[Segment, ...]


class Gear(Record):
    """Two wheels in contact at radii ``ra``, ``rb``: external gears turn opposite ways.

    With a ``carrier`` (the cage of a planetary gear) the rotations are counted relative to it:
    ``ra (θa − θc) ± rb (θb − θc) = 0``.
    """

    kind: Literal["gear"] = "gear"
    a: str
    ra: Num
    b: str
    rb: Num
    external: bool = True
    carrier: str | None = None


class Attached(Record):
    """The centre of ``body`` is fixed in ``to`` (an axle in a cart): they translate together;
    ``body`` may still turn about its centre, and ``coordinate`` makes that rotation (rad,
    counter-clockwise from the drawing) a generalized coordinate (a cage hinged on a moving axle)."""

    kind: Literal["attached"] = "attached"
    body: str
    to: str
    along: Num | None = None
    """Couple the motion only along this direction (degrees), where the other is fixed anyway."""
    coordinate: str | None = None


class Carried(Record):
    """The centre of ``body`` is pinned to the cage ``carrier`` at distance ``radius`` from the
    cage's centre, at ``angle`` degrees in the drawn configuration (the cage turns it)."""

    kind: Literal["carried"] = "carried"
    body: str
    carrier: str
    radius: Num
    angle: Num = 0
    rigid: bool = False
    """The body is rigidly fixed to the cage (a rod welded to a pulley): it also turns with it,
    ``θ_body = θ_carrier``.  Without it the body's rotation is left to other connections."""


class CrankSlider(Record):
    """A crank pin at radius ``pin`` on body ``crank`` drives a rod of length ``length`` whose
    other end is a slider on the line through (x, y) at ``angle``; ``side`` (+1/-1) picks the
    assembly of the drawn configuration.  The rod, if it has mass, is body ``rod``."""

    kind: Literal["crank_slider"] = "crank_slider"
    crank: str
    pin: Num
    pin_angle: Num = 0
    slider: str
    rod: str | None = None
    length: Num
    x: Num = 0
    y: Num = 0
    angle: Num = 0
    side: Literal[1, -1] = 1


class Turn(Record):
    """Make the rotation of ``body`` (counter-clockwise, radians, from the drawing) the
    generalized coordinate ``coordinate``; the body may be anywhere (a cylinder unwinding from
    threads, a coupler): other connections place its centre."""

    kind: Literal["turn"] = "turn"
    body: str
    coordinate: str


class Circle(Record):
    """The centre of ``body`` moves on the circle of ``radius`` about the fixed point (x, y); in
    the drawing it is at ``angle`` degrees from that point.  ``coordinate`` makes the turn φ of
    the radius (rad, counter-clockwise from the drawing) a generalized coordinate.

    ``rigid: true``: the body turns with the radius (a pendulum rod, θ = φ); ``rotates: false``:
    it translates (θ = 0); otherwise its rotation is left to other connections.
    """

    kind: Literal["circle"] = "circle"
    body: str
    x: Num = 0
    y: Num = 0
    radius: Num
    angle: Num = 0
    coordinate: str | None = None
    rigid: bool = False
    rotates: bool = True

    @model_validator(mode="after")
    def _turning(self) -> Circle:
        if self.rigid and not self.rotates:
            raise ValueError(
                f"circle {self.body}: rigid: true turns the body, rotates: false forbids it"
            )
        return self


class Screw(Record):
    """A screw of ``pitch`` (travel per turn, m) on body ``turns`` drives the nut ``body`` along
    the direction ``angle`` (degrees): a counter-clockwise turn advances it along that direction
    (a negative pitch for a left-hand thread).  Both are placed by other connections first; the
    relation counts travel and turn relative to each other (a screw in a moving frame)::

        (ΔP_body − ΔP_turns)·e = pitch (θ_turns − θ_body) / 2π
    """

    kind: Literal["screw"] = "screw"
    body: str
    turns: str
    pitch: Num
    angle: Num


class Rack(Record):
    """A rack ``body`` meshing with the pinion ``pinion`` moves along ``angle`` (degrees) with the
    pinion's pitch circle; the teeth engage on the ``side`` of e (as a thread's rim end, see
    :class:`Segment`).  Give the pitch ``radius`` or the ``pitch`` of the rack per turn of the
    pinion (teeth × tooth pitch = 2π r)."""

    kind: Literal["rack"] = "rack"
    body: str
    pinion: str
    angle: Num
    side: Literal["left", "right"]
    radius: Num | None = None
    pitch: Num | None = None

    @model_validator(mode="after")
    def _one(self) -> Rack:
        if (self.radius is None) == (self.pitch is None):
            raise ValueError(f"rack {self.body}: give exactly one of radius, pitch")
        return self


class Joint(Record):
    """A massless joint ``body`` (between two springs in series) moving along the line through
    (x, y) at ``angle``: its travel is no coordinate, it follows from the balance of the springs
    on it (Π stationary in the travel; :attr:`dynagrade.scene.model.Model.joint_laws`)::

        ├─VVV─○─VVV─● load        c1 λ1 ∂λ1/∂u + c2 λ2 ∂λ2/∂u = 0  fixes u(q)
    """

    kind: Literal["joint"] = "joint"
    body: str
    x: Num = 0
    y: Num = 0
    angle: Num = 0

    def travel(self) -> sp.Symbol:
        """Return the symbol of the joint's travel along its line (m)."""
        return joint_symbol(self.body)


def joint_symbol(body: str) -> sp.Symbol:
    """Return the symbol ``u_<body>`` of a massless joint's travel."""
    return sp.Symbol(f"u_{body}", real=True)


Connection = Annotated[
    Fixed
    | Slides
    | Rolls
    | Thread
    | Gear
    | CrankSlider
    | Carried
    | Attached
    | Turn
    | Circle
    | Screw
    | Rack
    | Joint,
    Field(discriminator="kind"),
]


def unit(a: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Return the unit vector at angle ``a`` (radians)."""
    return sp.cos(a), sp.sin(a)


def relations(
    conn: Connection,
    symbols: Mapping[str, sp.Expr],
    reference: dict[str, tuple[sp.Expr, sp.Expr]],
    k: int,
) -> list[Equation]:
    """Return the relations a connection imposes; record reference centres it defines."""
    where = f"connection {k + 1} ({conn.kind})"
    if isinstance(conn, Fixed):
        x, y, th = pose_symbols(conn.body)
        x0, y0 = value(conn.x, symbols, where), value(conn.y, symbols, where)
        reference[conn.body] = (x0, y0)
        out = [_eq(f"{conn.body}.x", x - x0), _eq(f"{conn.body}.y", y - y0)]
        if conn.coordinate is not None:
            turn = th - sp.Symbol(conn.coordinate, real=True)
            return [*out, _eq(f"{conn.body}.θ = {conn.coordinate}", turn)]
        return out + ([] if conn.rotates else [_eq(f"{conn.body}.θ", th)])
    if isinstance(conn, (Turn, Circle, Screw, Rack, Joint)):
        return _more_relations(conn, symbols, reference, where)
    if isinstance(conn, (Slides, Rolls)) and conn.carrier is not None:
        return _on_moving_line(conn, symbols, reference, where)
    if isinstance(conn, (Slides, Rolls)):
        x, y, th = pose_symbols(conn.body)
        x0, y0 = value(conn.x, symbols, where), value(conn.y, symbols, where)
        ex, ey = unit(angle(conn.angle, symbols, where))
        s = sp.Symbol(conn.coordinate or f"s_{conn.body}", real=True)
        reference[conn.body] = (x0, y0)
        out = [_eq(f"{conn.body} on its line", (x - x0) * ey - (y - y0) * ex),
               _eq(f"{conn.body} travel", (x - x0) * ex + (y - y0) * ey - s)]  # fmt: skip
        if isinstance(conn, Rolls):
            out.append(_eq(f"{conn.body} rolls", th + s / value(conn.radius, symbols, where)))
        elif not conn.rotates:
            out.append(_eq(f"{conn.body} translates", th))
        return out
    if isinstance(conn, Thread):
        # No slip on any rim: the thread material in a straight segment moves as one, so the
        # ends' velocities along the segment agree: one relation per segment.
        out = []
        for j, seg in enumerate(conn.segments):
            ex, ey = unit(angle(seg.angle, symbols, where))
            term = _end_term(seg.b, ex, ey, symbols, reference, where)
            term -= _end_term(seg.a, ex, ey, symbols, reference, where)
            out.append(_eq(f"thread {conn.name}, segment {j + 1}, is taut", term))
        return out
    if isinstance(conn, Gear):
        ra, rb = value(conn.ra, symbols, where), value(conn.rb, symbols, where)
        tha, thb = pose_symbols(conn.a)[2], pose_symbols(conn.b)[2]
        thc = pose_symbols(conn.carrier)[2] if conn.carrier else sp.Integer(0)
        sign = 1 if conn.external else -1
        return [_eq(f"gear {conn.a}-{conn.b}", ra * (tha - thc) + sign * rb * (thb - thc))]
    if isinstance(conn, Attached):
        x, y, _ = pose_symbols(conn.body)
        xt, yt, _ = pose_symbols(conn.to)
        if conn.body not in reference or conn.to not in reference:
            raise ValueError(f"{where}: place {conn.body} and {conn.to} before attaching them")
        (x0, y0), (xt0, yt0) = reference[conn.body], reference[conn.to]
        dx, dy = (x - x0) - (xt - xt0), (y - y0) - (yt - yt0)
        turn = []
        if conn.coordinate is not None:
            th = pose_symbols(conn.body)[2]
            turn = [
                _eq(
                    f"{conn.body}.θ = {conn.coordinate}", th - sp.Symbol(conn.coordinate, real=True)
                )
            ]
        if conn.along is not None:
            ex, ey = unit(angle(conn.along, symbols, where))
            return [_eq(f"{conn.body} moves with {conn.to}", dx * ex + dy * ey), *turn]
        return [
            _eq(f"{conn.body} moves with {conn.to} (x)", dx),
            _eq(f"{conn.body} moves with {conn.to} (y)", dy),
            *turn,
        ]
    if isinstance(conn, Carried):
        x, y, th = pose_symbols(conn.body)
        xc, yc, thc = pose_symbols(conn.carrier)
        if conn.carrier not in reference:
            raise ValueError(f"{where}: the cage {conn.carrier} must be placed first")
        rho, phi0 = value(conn.radius, symbols, where), angle(conn.angle, symbols, where)
        cx, cy = reference[conn.carrier]
        reference[conn.body] = (cx + rho * sp.cos(phi0), cy + rho * sp.sin(phi0))
        out = [_eq(f"{conn.body}.x on cage {conn.carrier}", x - (xc + rho * sp.cos(thc + phi0))),
               _eq(f"{conn.body}.y on cage {conn.carrier}", y - (yc + rho * sp.sin(thc + phi0)))]  # fmt: skip
        if conn.rigid:
            out.append(_eq(f"{conn.body} turns with {conn.carrier}", th - thc))
        return out
    return _crank_slider(conn, symbols, reference, where)


def _more_relations(
    conn: Turn | Circle | Screw | Rack | Joint,
    symbols: Mapping[str, sp.Expr],
    reference: dict[str, tuple[sp.Expr, sp.Expr]],
    where: str,
) -> list[Equation]:
    """Relations of the turn, circle, screw, rack and joint primitives."""
    if isinstance(conn, Turn):
        th = pose_symbols(conn.body)[2]
        return [
            _eq(f"{conn.body}.θ = {conn.coordinate}", th - sp.Symbol(conn.coordinate, real=True))
        ]
    if isinstance(conn, Circle):
        x, y, th = pose_symbols(conn.body)
        cx, cy = value(conn.x, symbols, where), value(conn.y, symbols, where)
        rho, phi0 = value(conn.radius, symbols, where), angle(conn.angle, symbols, where)
        phi = sp.Symbol(conn.coordinate or f"phi_{conn.body}", real=True)
        reference[conn.body] = (cx + rho * sp.cos(phi0), cy + rho * sp.sin(phi0))
        out = [_eq(f"{conn.body}.x on its circle", x - cx - rho * sp.cos(phi0 + phi)),
               _eq(f"{conn.body}.y on its circle", y - cy - rho * sp.sin(phi0 + phi))]  # fmt: skip
        if conn.rigid:
            out.append(_eq(f"{conn.body} turns with its radius", th - phi))
        elif not conn.rotates:
            out.append(_eq(f"{conn.body} translates", th))
        return out
    if isinstance(conn, Joint):
        x, y, th = pose_symbols(conn.body)
        x0, y0 = value(conn.x, symbols, where), value(conn.y, symbols, where)
        ex, ey = unit(angle(conn.angle, symbols, where))
        reference[conn.body] = (x0, y0)
        return [_eq(f"joint {conn.body} on its line", (x - x0) * ey - (y - y0) * ex),
                _eq(f"joint {conn.body} travel", (x - x0) * ex + (y - y0) * ey - conn.travel()),
                _eq(f"joint {conn.body} translates", th)]  # fmt: skip
    driver = conn.turns if isinstance(conn, Screw) else conn.pinion
    for name in (conn.body, driver):
        if name not in reference:
            raise ValueError(f"{where}: place {name} before the {conn.kind} that couples it")
    ex, ey = unit(angle(conn.angle, symbols, where))
    (xb, yb, thb), (xd, yd, thd) = pose_symbols(conn.body), pose_symbols(driver)
    (xb0, yb0), (xd0, yd0) = reference[conn.body], reference[driver]
    travel = ((xb - xb0) - (xd - xd0)) * ex + ((yb - yb0) - (yd - yd0)) * ey
    if isinstance(conn, Screw):
        lead = value(conn.pitch, symbols, where) / (2 * sp.pi)
        return [_eq(f"screw {conn.turns} drives {conn.body}", travel - lead * (thd - thb))]
    r = (value(conn.radius, symbols, where) if conn.radius is not None
         else value(conn.pitch, symbols, where) / (2 * sp.pi))  # fmt: skip
    rim = -r * thd if conn.side == "left" else r * thd
    return [_eq(f"rack {conn.body} on pinion {conn.pinion}", travel - rim)]


def _on_moving_line(conn: Slides | Rolls, symbols, reference, where) -> list[Equation]:  # type: ignore[no-untyped-def]
    """A body moving along a line fixed in body ``carrier``::

    P = C_carrier + R(θ_carrier) (P0 − C_carrier0 + s e)      s: travel relative to ``carrier`` (ξ)
    """
    assert conn.carrier is not None
    if conn.carrier not in reference:
        raise ValueError(f"{where}: place {conn.carrier} before a body that moves on it")
    x, y, th = pose_symbols(conn.body)
    xc, yc, thc = pose_symbols(conn.carrier)
    x0, y0 = value(conn.x, symbols, where), value(conn.y, symbols, where)
    ex, ey = unit(angle(conn.angle, symbols, where))
    s = sp.Symbol(conn.coordinate or f"s_{conn.body}", real=True)
    cx0, cy0 = reference[conn.carrier]
    reference[conn.body] = (x0, y0)
    dx, dy = x0 - cx0 + s * ex, y0 - cy0 + s * ey
    c, n = sp.cos(thc), sp.sin(thc)
    out = [_eq(f"{conn.body}.x on {conn.carrier}", x - (xc + c * dx - n * dy)),
           _eq(f"{conn.body}.y on {conn.carrier}", y - (yc + n * dx + c * dy))]  # fmt: skip
    if isinstance(conn, Rolls):
        out.append(_eq(f"{conn.body} rolls on {conn.carrier}",
                       th - thc + s / value(conn.radius, symbols, where)))  # fmt: skip
    elif not conn.rotates:
        out.append(_eq(f"{conn.body} turns with {conn.carrier}", th - thc))
    return out


def _eq(text: str, residual: sp.Expr) -> Equation:
    return Equation(text, text, sp.expand(residual))


def _end_term(end: End, ex, ey, symbols, reference, where) -> sp.Expr:  # type: ignore[no-untyped-def]
    """Return the displacement of a thread end along the segment, from the reference."""
    if end.body is None:
        return sp.Integer(0)
    x, y, th = pose_symbols(end.body)
    if end.body not in reference:
        raise ValueError(f"{where}: body {end.body} is used by a thread before it is placed")
    x0, y0 = reference[end.body]
    term = (x - x0) * ex + (y - y0) * ey
    if end.radius is not None:
        if end.side is None:
            raise ValueError(f"{where}: a rim end on body {end.body} needs side: left or right")
        r = value(end.radius, symbols, where)
        term += (-r if end.side == "left" else r) * th
    return term


def _crank_slider(conn: CrankSlider, symbols, reference, where) -> list[Equation]:  # type: ignore[no-untyped-def]
    xc, yc, thc = pose_symbols(conn.crank)
    xs, ys, ths = pose_symbols(conn.slider)
    rho, L = value(conn.pin, symbols, where), value(conn.length, symbols, where)
    phi0 = angle(conn.pin_angle, symbols, where)
    px, py = value(conn.x, symbols, where), value(conn.y, symbols, where)
    ex, ey = unit(angle(conn.angle, symbols, where))
    xa, ya = xc + rho * sp.cos(thc + phi0), yc + rho * sp.sin(thc + phi0)
    if conn.crank not in reference:
        raise ValueError(f"{where}: the crank {conn.crank} must be placed first")
    # The slider's travel u along its line closes the loop |B - A| = L on the drawn side.
    cx, cy = reference[conn.crank]
    ax0, ay0 = cx + rho * sp.cos(phi0), cy + rho * sp.sin(phi0)
    u = sp.Symbol(f"u_{conn.slider}", real=True)
    proj = (px - xa) * ex + (py - ya) * ey
    perp2 = ((px - xa) * ey - (py - ya) * ex) ** 2
    u_of = -proj + conn.side * sp.sqrt(L**2 - perp2)
    proj0 = (px - ax0) * ex + (py - ay0) * ey
    u0 = -proj0 + conn.side * sp.sqrt(L**2 - ((px - ax0) * ey - (py - ay0) * ex) ** 2)
    reference[conn.slider] = (px + u0 * ex, py + u0 * ey)
    out = [
        Equation(f"{conn.slider} closes the loop", "|AB| = L", u - u_of),
        _eq(f"{conn.slider}.x", xs - (px + u * ex)),
        _eq(f"{conn.slider}.y", ys - (py + u * ey)),
        _eq(f"{conn.slider} translates", ths),
    ]
    if conn.rod is not None:
        xr, yr, thr = pose_symbols(conn.rod)
        bx, by = px + u * ex, py + u * ey
        b0x, b0y = reference[conn.slider]
        reference[conn.rod] = ((ax0 + b0x) / 2, (ay0 + b0y) / 2)
        rod0 = sp.atan2(b0y - ay0, b0x - ax0)
        out += [
            _eq(f"{conn.rod}.x", xr - (xa + bx) / 2),
            _eq(f"{conn.rod}.y", yr - (ya + by) / 2),
            Equation(f"{conn.rod}.θ", "rod angle", thr - (sp.atan2(by - ya, bx - xa) - rod0)),
        ]
    return out
