"""Draw a scene to scale as a standalone SVG, from the same data (and poses) the solver uses.

World: metres, x right, y UP, the model's poses at the coordinates q (default 0: the drawn
configuration).  SVG: px = origin + scale * (x, -y), one uniform scale that fits everything::

                      ///////   a fixed thread end {}: extended to the frame top, anchored
          .--.           |
         ( 2 ●)----------+     segment a -> b, direction e: a rim end touches at
          '/^'           |     C + r n, n = k×e ("left") or -(k×e) ("right"), a centre
          /////         (3)    end is the centre C (under a load's box)
       [1]  n = k×e      |
      //     ^           [4]   rolls: the surface R below the centre, on the right of e;
    //  α    ●──► e            slides (a load): the plane through the bottom of its box;
   ///......                   an inclined line: an arc from the horizontal, α or 30°

Loads are boxes (on their slide line; level when hanging), wheels circles out to their largest
rim (a step pulley also shows its smallest), rods thick lines (a crank slider's rod from the pin
A to the slider B; a rod welded to a cage runs along its offset from the cage's centre).  A
point body is drawn as what it is: a cage as its arms to what it carries, "rod 6" as a bar
across its spring points, "heavy thread 3" as a piece of thread on its line, and a body others
ride on (a plate, a cart, a prism) as one outline: the convex hull of their faces dropped onto
its own ground (a cart gets wheels).  A thread end at a body's centre ends on its outline (a
box's edge, a movable block's hook on the rim).  Two fixed faces meeting near their ends are
joined into a wedge.  Arrows count in the fit: never clipped.  The SVG itself (roles, labels,
bearings, coordinates, givens) is written by :mod:`dynagrade.scene.figure_draw` and its parts.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from dynagrade.scene.connections import (
    Carried,
    Circle,
    CrankSlider,
    End,
    Fixed,
    Gear,
    Joint,
    Rack,
    Rolls,
    Slides,
    Thread,
)
from dynagrade.scene.expressions import angle, value
from dynagrade.scene.figure_names import called, carriers, force_letter
from dynagrade.scene.figure_svg import GREEK, Pt
from dynagrade.scene.figure_svg import add as _add
from dynagrade.scene.forces import BrakeShoe, Couple, Push, Spring
from dynagrade.scene.model import Model

W, H = 560, 400
ML, MR, MT, MB = 44, 44, 36, 32  # margins (px); each note adds a line at the bottom
BOX = (26.0, 16.0)  # a load's box (px)
NODE = 5.0  # a massless joint between springs: a small ring (px; below 5 reads as schematic)
TOOTH, RACK = 5.0, 14.0  # a rack: tooth height and bar depth from its pitch line (px)


@dataclass(frozen=True)
class Shape:
    """A body as drawn (px): a ``box``, a ``circle`` (``inner``: a step), or a ``rod``."""

    kind: str
    centre: Pt
    radius: float = 0.0
    inner: float = 0.0
    tilt: float = 0.0  # a box's rotation, SVG degrees
    ends: tuple[Pt, Pt] | None = None
    arms: tuple[Pt, ...] = ()  # a cage: the centres of what it carries
    poly: tuple[Pt, ...] = ()  # a hull: its outline
    teeth: tuple[Pt, ...] = ()  # a rack: the zigzag of its teeth along the pitch line


@dataclass(frozen=True)
class Surface:
    """A hatched line from ``ends[0]`` to ``ends[1]``, ticks towards ``side``; its angle label.

    ``moving``: the face of a moving body (a cart's deck, a slot): a plain double line, not the
    hatching of the fixed ground."""

    ends: tuple[Pt, Pt]
    side: Pt
    label: str
    moving: bool = False
    name: str = ""  # the angle's parameter (alpha), if it has one
    body: str = ""  # the body that moves on it
    ridge: Pt | None = None  # where it meets another face (a wedge's top)


@dataclass(frozen=True)
class Layout:
    """Everything to draw, in SVG px."""

    scale: float
    origin: Pt
    shapes: dict[str, Shape]
    segments: tuple[tuple[str, int, Pt, Pt], ...]  # thread, segment index, from, to
    anchors: tuple[tuple[Pt, Pt], ...]  # a fixed thread end and its outward direction
    surfaces: tuple[Surface, ...]
    supports: tuple[str, ...]
    pins: tuple[Pt, ...]
    arrows: tuple[tuple[Pt, Pt, str, str], ...]  # tail, tip, name (G4), text (G₄)
    couples: tuple[tuple[Pt, float, bool, str, str], ...]  # centre, radius, ccw, name, text
    springs: tuple[tuple[Pt, Pt, bool, str, str], ...] = ()  # body point, end, a wall, c, name
    brakes: tuple[tuple[Pt, Pt, str, str], ...] = ()  # rim point, outward unit, press name, text
    ev: Any = None  # the numbers (:class:`_Eval`) and the world (:class:`_World`) it came from
    world: Any = None
    height: int = H  # the canvas: W wide, as tall as the scene needs (at most H)

    def px(self, p: Pt) -> Pt:
        """Return the SVG point of a world point (m, y up)."""
        return self.origin[0] + self.scale * p[0], self.origin[1] - self.scale * p[1]


def _math(text: str | float | int) -> str:
    """Return a quantity as printed: ``m*g`` as m·g."""
    return str(text).replace("**", "^").replace("*", "·")


def _angle_label(text: str | float | int, model: Model, incline: float) -> str:
    """Return the label of an inclined line: its angle parameter (α, β) or the degrees."""
    names = sorted(str(s) for s in value(text, model.symbols, "figure").free_symbols)
    return GREEK.get(names[0], names[0]) if names else f"{incline:.4g}°"


class _Eval:
    """The numbers of a model at parameter values (by name) and coordinates q."""

    def __init__(self, model: Model, values: Mapping[str, float], q: Sequence[float]) -> None:
        self.model, sym = model, model.symbols
        self.subs = {sym[k]: v for k, v in values.items() if k in sym}
        self.subs.update(zip(model.q, q, strict=True))

    def __call__(self, expr: sp.Expr) -> float:
        out = complex(sp.sympify(expr).subs(self.subs).evalf())
        if abs(out.imag) > 1e-9 or not math.isfinite(out.real):
            raise ValueError(f"scene {self.model.scene.title!r}: {expr} is not a finite number")
        return out.real

    def val(self, text: str | float | int | None) -> float:
        return self(value(text, self.model.symbols, "figure"))

    def unit(self, text: str | float | int) -> Pt:
        """Return the unit vector at the angle ``text`` (degrees)."""
        a = self(angle(text, self.model.symbols, "figure"))
        return math.cos(a), math.sin(a)


@dataclass
class _World:
    """The scene in metres: centres, wheel radii, rims, lines (direction, rolling R, angle)."""

    pose: dict[str, Pt]
    radius: dict[str, float]
    rims: dict[str, list[float]]
    lines: dict[str, tuple[Pt, float | None, str | float | int]]
    rods: dict[str, tuple[Pt, Pt]]
    pins: list[Pt]
    theta: dict[str, float] | None = None
    carried: frozenset[str] = frozenset()
    """Bodies whose line belongs to a moving body (a slot, a cart's deck): not ground."""
    pivots: dict[str, Pt] = field(default_factory=dict)
    """A body on a ``circle``: the fixed centre of its circle."""
    racks: dict[str, tuple[Pt, Pt, Pt]] = field(default_factory=dict)
    """A rack: its pitch point on the pinion, its direction e and the normal away from the pinion."""
    joints: frozenset[str] = frozenset()
    """Massless joints between springs in series (drawn as nodes)."""


def _point(ev: _Eval, w: _World, body: str, radius: object, at: str | float | int) -> Pt:
    """Return a point of a body: its centre, or at ``radius`` and ``at`` degrees (turning)."""
    if radius is None:
        return w.pose[body]
    a = ev(angle(at, ev.model.symbols, "figure")) + (w.theta or {}).get(body, 0.0)
    return _add(w.pose[body], (math.cos(a), math.sin(a)), ev.val(radius))  # type: ignore[arg-type]


def _world(model: Model, ev: _Eval) -> _World:
    full = {n: tuple(ev(c) for c in p) for n, p in model.poses.items()}
    carried = frozenset(c.body for c in model.scene.connections
                        if isinstance(c, (Slides, Rolls)) and c.carrier is not None)  # fmt: skip
    w = _World({n: (p[0], p[1]) for n, p in full.items()}, {}, {}, {}, {}, [], carried=carried)
    w.theta = {n: p[2] for n, p in full.items()}
    w.joints = frozenset(c.body for c in model.scene.connections if isinstance(c, Joint))
    along: dict[str, float] = {}  # a rod welded to a cage: the direction of its offset
    for c in model.scene.connections:
        if isinstance(c, Carried) and c.rigid and abs(ev.val(c.radius)) > 1e-12:
            sign = 1.0 if ev.val(c.radius) > 0 else -1.0
            a = ev(angle(c.angle, model.symbols, "figure")) + full[c.carrier][2]
            along[c.body] = a if sign > 0 else a + math.pi
    for c in model.scene.connections:
        if isinstance(c, Thread):
            for end in (end for seg in c.segments for end in (seg.a, seg.b)):
                if end.body is not None and end.radius is not None:
                    w.rims.setdefault(end.body, []).append(ev.val(end.radius))
        elif isinstance(c, Gear):
            w.rims.setdefault(c.a, []).append(ev.val(c.ra))
            w.rims.setdefault(c.b, []).append(ev.val(c.rb))
        elif isinstance(c, (Slides, Rolls)):
            rolling = ev.val(c.radius) if isinstance(c, Rolls) else None
            if rolling is not None:  # a roller touches its plane: its rim is the rolling one
                w.rims.setdefault(c.body, []).append(rolling)
            w.lines[c.body] = (ev.unit(c.angle), rolling, c.angle)
        elif isinstance(c, CrankSlider):
            w.lines[c.slider] = (ev.unit(c.angle), None, c.angle)
            x, y, th = full[c.crank]
            a = th + ev(angle(c.pin_angle, model.symbols, "figure"))
            pin = (x + ev.val(c.pin) * math.cos(a), y + ev.val(c.pin) * math.sin(a))
            w.pins.append(pin)
            if c.rod is not None:
                w.rods[c.rod] = (pin, w.pose[c.slider])
        elif isinstance(c, Circle):
            w.pivots[c.body] = (ev.val(c.x), ev.val(c.y))
        elif isinstance(c, Rack):
            _mesh(ev, w, c)
    for f in model.scene.forces:  # a spring's point on a wheel is a rim of it too
        if isinstance(f, Spring) and f.radius is not None and f.body in full:
            w.rims.setdefault(f.body, []).append(ev.val(f.radius))
    lengths = {b.name: ev.val(b.length) for b in model.scene.bodies if b.length is not None}
    rod_reach: dict[str, float] = {}
    for c in model.scene.connections:
        if isinstance(c, Carried) and c.rigid and c.body in lengths:
            reach = abs(ev.val(c.radius)) + lengths[c.body] / 2
            rod_reach[c.carrier] = max(rod_reach.get(c.carrier, 0.0), reach)
    for b in model.scene.bodies:
        x, y, th = full[b.name]
        if b.shape == "rod" and b.name not in w.rods:
            h = ev.val(b.length) / 2
            th = along.get(b.name, th)
            w.rods[b.name] = ((x - h * math.cos(th), y - h * math.sin(th)),
                              (x + h * math.cos(th), y + h * math.sin(th)))  # fmt: skip
        elif b.shape not in ("point", "rod"):
            rims = w.rims.get(b.name) or [ev.val(b.gyration)] if b.radius is None else []
            w.radius[b.name] = ev.val(b.radius) if b.radius is not None else max(rims)
            # Draw the wheel out to its largest rim (a spring may act on a larger step), but
            # not out to the tip of a rod welded to it (a link tied there, "radius l").
            reach = rod_reach.get(b.name, 0.0)
            steps = [r for r in w.rims.get(b.name, []) if b.radius is None or r > reach + 1e-9]
            w.radius[b.name] = max([w.radius[b.name], *steps])
            w.rims[b.name] = [r for r in w.rims.get(b.name, [])
                              if r <= w.radius[b.name] + 1e-12]  # fmt: skip
    return w


def _mesh(ev: _Eval, w: _World, c: Rack) -> None:
    """Put a rack's teeth on its pinion's pitch circle: keep its place along e, move it across
    onto the pitch line (a rack's centre across its line is no datum; its mesh is)::

          ( pinion )     T = C + r n,  n = k×e ("left") or -(k×e) ("right")
        ─────T──────► e  the rack's pose P -> P - ((P - T)·n) n
        ▓▓▓▓▓▓▓▓▓▓▓▓
    """
    r = ev.val(c.radius) if c.radius is not None else ev.val(c.pitch) / (2 * math.pi)
    e = ev.unit(c.angle)
    n = (-e[1], e[0]) if c.side == "left" else (e[1], -e[0])
    tip = _add(w.pose[c.pinion], n, r)
    p = w.pose[c.body]
    across = (p[0] - tip[0]) * n[0] + (p[1] - tip[1]) * n[1]
    w.pose[c.body] = _add(p, n, -across)
    w.racks[c.body] = (tip, e, n)
    w.rims.setdefault(c.pinion, []).append(r)


def _segments(
    model: Model, ev: _Eval, w: _World
) -> list[tuple[str, int, Pt | None, Pt | None, Pt]]:
    """Return each thread segment's ends (a tangent point, a centre, or None: fixed) and e."""

    def tip(end: End, e: Pt) -> Pt | None:
        if end.body is None:
            return None
        r = 0.0 if end.radius is None else ev.val(end.radius) * (1 if end.side == "left" else -1)
        return _add(w.pose[end.body], (-e[1], e[0]), r)  # C + r (k × e), or minus on the right

    out = []
    for c in model.scene.connections:
        if isinstance(c, Thread):
            for j, seg in enumerate(c.segments):
                e = ev.unit(seg.angle)
                out.append((c.name, j, tip(seg.a, e), tip(seg.b, e), e))
    return out


def _box(points: Sequence[Pt]) -> tuple[float, float, float, float]:
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    return min(xs), max(xs), min(ys), max(ys)


def _anchor(base: Pt, d: Pt, box: tuple[float, float, float, float]) -> Pt:
    """Return where a thread from ``base`` along ``d`` is tied: the frame top (or bottom) or
    a quarter of the scene's size away."""
    x0, x1, y0, y1 = box
    span = max(x1 - x0, y1 - y0, 1e-6)
    if abs(d[1]) > 0.3:
        goal = y1 + 0.1 * span if d[1] > 0 else y0 - 0.1 * span
        return _add(base, d, max((goal - base[1]) / d[1], 0.1 * span))
    return _add(base, d, 0.25 * span)


def _surface_bodies(w: _World) -> list[str]:
    """Return the body of each surface :func:`_surfaces` draws, in its order."""
    return [n for n, (e, rolling, _) in w.lines.items()
            if rolling is not None or n in w.racks
            or (n not in w.radius and abs(e[0]) > 1e-6)]  # fmt: skip


def _surfaces(model: Model, w: _World, ext: float) -> list[tuple[Pt, Pt, Pt, str, bool, str]]:
    """Return the slide/roll surfaces (world ends, ground side, angle label, under a box, the
    angle's parameter)."""
    out: list[tuple[Pt, Pt, Pt, str, bool, str]] = []
    for name, (e, rolling, text) in w.lines.items():
        if rolling is not None:
            side, foot, boxed = (e[1], -e[0]), rolling, False
        elif name in w.racks:  # the guide behind the bar, away from the pinion
            side, foot, boxed = w.racks[name][2], 0.0, True
        elif name not in w.radius and abs(e[0]) > 1e-6:
            side, foot, boxed = ((e[1], -e[0]) if e[0] > 0 else (-e[1], e[0])), 0.0, True
        else:
            continue
        mid = _add(w.pose[name], side, foot)
        incline = math.degrees(math.atan2(abs(e[1]), abs(e[0])))
        label = _angle_label(text, model, incline) if 1e-3 < incline < 90 - 1e-3 else ""
        label = "" if label in {t[3] for t in out} else label  # each angle is marked once
        back, ahead = (2.5 * ext if label and up else ext for up in (e[1] > 0, e[1] < 0))
        ends = (_add(mid, e, -foot - back), _add(mid, e, foot + ahead))  # room below for α
        names = sorted(str(x) for x in value(text, model.symbols, "figure").free_symbols)
        out.append((*ends, side, label, boxed, names[0] if names and label else ""))
    return out


def layout(
    model: Model,
    values: Mapping[str, float],
    q: Sequence[float] | None = None,
    *,
    notes: int = 0,
    text: str = "",
) -> Layout:
    """Place the scene at q (default 0), uniformly scaled to fit the canvas with margins.

    ``text`` (the variant's title and picture) says what a point body looks like where the
    scene cannot ("rod 6", "heavy thread 3")."""
    ev = _Eval(model, values, q or [0.0] * len(model.q))
    w = _world(model, ev)
    raw = _segments(model, ev, w)
    core = [*w.pose.values(), *(p for r in w.rods.values() for p in r), *w.pins]
    core += [*w.pivots.values(), *(m[0] for m in w.racks.values())]
    core += [_add(w.pose[n], d, r) for n, r in w.radius.items() for d in ((1, 1), (-1, -1))]
    core += [p for seg in raw for p in seg[2:4] if p is not None]
    springs = [f for f in model.scene.forces if isinstance(f, Spring) and f.drawn]
    tips = [_point(ev, w, f.body, f.radius, f.at) for f in springs]
    core += tips
    core += [_point(ev, w, f.to, f.to_radius, f.to_angle) for f in springs if f.to is not None]
    box = _box(core)
    threads: list[tuple[str, int, Pt, Pt]] = []
    anchors: list[tuple[Pt, Pt]] = []
    for name, j, pa, pb, e in raw:
        if pa is not None and pb is not None:
            threads.append((name, j, pa, pb))
        elif pa is not None or pb is not None:
            d = e if pb is None else (-e[0], -e[1])
            far = _anchor(pa or pb, d, box)  # type: ignore[arg-type]
            anchors.append((far, d))
            threads.append((name, j, pa or far, pb or far))
    span = max(box[1] - box[0], box[3] - box[2], 1e-6)
    coils: list[tuple[Pt, Pt, bool, str, str]] = []
    for f, tip in zip(springs, tips, strict=True):
        if f.to is not None:
            other = _point(ev, w, f.to, f.to_radius, f.to_angle)
            coils.append((tip, other, False, _math(f.c), f.name))
        else:  # a fixed anchor a quarter of the scene's size back from the point, against e
            coils.append((tip, _add(tip, ev.unit(f.angle), -0.25 * span), True, _math(f.c), f.name))
    surf = _surfaces(model, w, 0.12 * span)
    lines_w = [t[2:] for t in threads] + list(w.rods.values())
    shoes = [(f, _shoe(w, f.body, ev.val(f.radius), lines_w))
             for f in model.scene.forces if isinstance(f, BrakeShoe)]  # fmt: skip
    world = core + [p for t in threads for p in t[2:]] + [p for t in surf for p in t[:2]]
    world += [c[1] for c in coils]
    # Points a fixed number of px off a world point (arrows, couples, shoes): (world, px offset).
    extra = [(p, (0.0, 0.0)) for p in world]
    for p in world:  # room for labels and marks around everything
        extra += [(p, (28.0, 0.0)), (p, (-28.0, 0.0)), (p, (0.0, 22.0)), (p, (0.0, -22.0))]
    for force in model.scene.forces:
        rw = w.radius.get(force.body, 0.0)
        rb = 0.0 if force.body in w.radius or force.body in w.rods else BOX[0] / 2
        if isinstance(force, Push) and force.radius is not None:  # at a point of the body
            e = ev.unit(force.angle)
            extra.append(
                (_point(ev, w, force.body, force.radius, force.at), (e[0] * 70, -e[1] * 70))
            )
        elif isinstance(force, Push):
            e = ev.unit(force.angle)
            extra.append((_add(w.pose[force.body], e, rw), (e[0] * (rb + 70), -e[1] * (rb + 70))))
        elif isinstance(force, Couple):
            for d in ((1, 1), (-1, -1)):
                extra.append(
                    (_add(w.pose[force.body], d, rw), (d[0] * (rb + 30), -d[1] * (rb + 30)))
                )
    for _brake, (rim, n) in shoes:
        extra.append((rim, (n[0] * 72, -n[1] * 72)))
    aw, ah = W - ML - MR, H - MT - MB - 16 * notes
    s, origin, used = _fit(extra, aw, ah)
    # A wide scene leaves rows empty above and below it: the canvas loses them, so a sheet
    # does not carry a band of white paper (the 8.2 example printed on two pages).
    height = min(H, math.ceil(H - (ah - used)))
    origin = (origin[0], origin[1] - (H - height) / 2)
    px = Layout(s, origin, {}, (), (), (), (), (), (), ()).px
    kinds = {b.name: called(text, b.name) for b in model.scene.bodies}
    riders = carriers(model.scene)
    shapes: dict[str, Shape] = {}
    for b in model.scene.bodies:
        c = px(w.pose[b.name])
        if b.name in w.rods:
            shapes[b.name] = Shape("rod", c, ends=(px(w.rods[b.name][0]), px(w.rods[b.name][1])))
        elif b.name in w.radius:
            r, small = w.radius[b.name], min(w.rims.get(b.name) or [math.inf])
            shapes[b.name] = Shape("circle", c, s * r, s * small if small < r * 0.999 else 0.0)
        elif b.name in w.racks:
            pinion = next(x.pinion for x in model.scene.connections
                          if isinstance(x, Rack) and x.body == b.name)  # fmt: skip
            shapes[b.name] = _rack(px, w.racks[b.name], c, s * w.radius.get(pinion, 0.0))
        elif b.name in w.joints:
            shapes[b.name] = Shape("circle", c, NODE)
        else:
            e = w.lines[b.name][0] if b.name in w.lines else (1.0, 0.0)
            level = abs(e[0]) < 1e-6  # a hanging load
            tilt = 0.0 if level else 90 - (math.degrees(math.atan2(e[1], e[0])) + 90) % 180
            shapes[b.name] = _point_shape(b.name, c, tilt, kinds[b.name], model, ev, w, px)
    surfaces = []
    moving = {(t[0], t[1]) for t, name in zip(surf, _surface_bodies(w), strict=True)
              if name in w.carried}  # fmt: skip
    owner = dict(zip([(t[0], t[1]) for t in surf], _surface_bodies(w), strict=True))
    for p, p2, (nx, ny), label, boxed, pname in surf:
        shift = (RACK if owner[(p, p2)] in w.racks else BOX[1] / 2) if boxed else 0.0
        ends = (_add(px(p), (nx, -ny), shift), _add(px(p2), (nx, -ny), shift))
        surfaces.append(Surface(ends, (nx, -ny), label, moving=(p, p2) in moving,
                                name=pname, body=owner[(p, p2)]))  # fmt: skip
    surfaces = _join(surfaces)
    for name in riders:  # a body others ride on: its outline takes in their faces
        if shapes[name].kind == "box" and any(r in w.lines for r in riders[name]):
            shapes[name] = _hull(shapes[name], name, riders[name], surfaces)
    arrows: list[Any] = []
    couples: list[Any] = []
    for force in model.scene.forces:
        sh = shapes[force.body]
        r = sh.radius or BOX[0] / 2
        if isinstance(force, Push):
            d = (ev.unit(force.angle)[0], -ev.unit(force.angle)[1])
            fname, ftext = force_letter(force.magnitude)
            if force.radius is not None:
                at = px(_point(ev, w, force.body, force.radius, force.at))
                arrows.append((at, _add(at, d, 50), fname, ftext))
            elif sh.kind == "circle":  # at the axle: from the centre out across the rim
                arrows.append((sh.centre, _add(sh.centre, d, r + 46), fname, ftext))
            else:
                start = _edge(sh, sh.centre, _add(sh.centre, d, 100))
                arrows.append((start, _add(start, d, 46), fname, ftext))
        elif isinstance(force, Couple):
            fname, ftext = force_letter(force.moment)
            ccw = ev.val(force.moment) >= 0
            couples.append((sh.centre, r + 11, ccw, fname, ftext))
    brakes = [(px(rim), (n[0], -n[1]), *force_letter(force.press)) for force, (rim, n) in shoes]
    supports = tuple(c.body for c in model.scene.connections if isinstance(c, Fixed))
    segments = _clip_threads(model, threads, shapes, px)
    coil_px = []
    for wa, wb, wall, ctext, cname in coils:
        pa, pb = px(wa), px(wb)
        spring = next(f for f in springs if f.name == cname)
        holder = shapes.get(spring.body)
        if (
            holder is not None
            and (holder.kind in ("box", "hull") or spring.body in w.joints)
            and math.dist(pa, holder.centre) < 1e-6
        ):
            pa = _edge(holder, pa, pb)
        if spring.to in w.joints and math.dist(pb, shapes[spring.to].centre) < 1e-6:
            pb = _edge(shapes[spring.to], pb, pa)  # a joint node: the spring ends on its ring
        coil_px.append((pa, pb, wall, ctext, cname))
    return Layout(
        s, origin, shapes, tuple(segments),
        tuple((px(p), (d[0], -d[1])) for p, d in anchors),
        tuple(surfaces), supports, tuple(px(p) for p in w.pins), tuple(arrows), tuple(couples),
        tuple(coil_px), tuple(brakes), ev=ev, world=w, height=height,
    )  # fmt: skip


def _rack(px: Any, mesh: tuple[Pt, Pt, Pt], c: Pt, pitch: float) -> Shape:
    r"""Return a rack (px): a bar behind its pitch line, teeth up to it, running past the pinion
    and past its own drawn place ``c``::

        /\/\/\/\/\/\   tips on the pitch line (depth 0), roots at TOOTH
        ▓▓▓▓▓▓▓▓▓▓▓▓   bar from TOOTH to RACK, its back on the guide
    """
    tip, (ex, ey), (nx, ny) = px(mesh[0]), mesh[1], mesh[2]
    e, n = (ex, -ey), (nx, -ny)
    t_c = (c[0] - tip[0]) * e[0] + (c[1] - tip[1]) * e[1]
    half = max(1.6 * pitch, 45.0)
    t0, t1 = min(-half, t_c - 20), max(half, t_c + 20)

    def at(t: float, depth: float) -> Pt:
        return _add(_add(tip, e, t), n, depth)

    poly = (at(t0, TOOTH), at(t1, TOOTH), at(t1, RACK), at(t0, RACK))
    steps = max(int((t1 - t0) / 8), 2)
    teeth = tuple(at(t0 + (t1 - t0) * k / steps, 0.0 if k % 2 else TOOTH) for k in range(steps + 1))
    return Shape("hull", at((t0 + t1) / 2, (TOOTH + RACK) / 2), poly=poly, teeth=teeth)


def _join(surfaces: list[Surface]) -> list[Surface]:
    """Join fixed faces that meet near their ends into wedges: each runs to the ridge.  The
    pairs that need the least extension go first; a face is joined once."""
    out = list(surfaces)
    pairs = []
    for i, a in enumerate(out):
        for k in range(i + 1, len(out)):
            b = out[k]
            met = None if a.moving or b.moving else _meet(a.ends, b.ends)
            if met is None:
                continue
            x: Pt = met
            ia = min((0, 1), key=lambda j: math.dist(a.ends[j], x))
            ib = min((0, 1), key=lambda j: math.dist(b.ends[j], x))
            da, db = math.dist(a.ends[ia], x), math.dist(b.ends[ib], x)
            if da > 1.5 * math.dist(*a.ends) or db > 1.5 * math.dist(*b.ends):
                continue
            # the ridge must lie on the far side of both grounds (a wedge, not a valley)
            if (x[0] - a.ends[ia][0]) * a.side[0] + (x[1] - a.ends[ia][1]) * a.side[1] > 1:
                continue
            pairs.append((da + db, i, k, ia, ib, x))
    joined: set[int] = set()
    for _, i, k, ia, ib, x in sorted(pairs):
        if i in joined or k in joined:
            continue
        joined |= {i, k}
        for n, j in ((i, ia), (k, ib)):
            f = out[n]
            ends = (x, f.ends[1]) if j == 0 else (f.ends[0], x)
            out[n] = Surface(ends, f.side, f.label, f.moving, f.name, f.body, ridge=x)
    return out


def _meet(p: tuple[Pt, Pt], q: tuple[Pt, Pt]) -> Pt | None:
    """Return where the lines through two segments meet (None if parallel)."""
    (x1, y1), (x2, y2) = p
    (x3, y3), (x4, y4) = q
    den = (x1 - x2) * (y3 - y4) - (y1 - y2) * (x3 - x4)
    if abs(den) < 1e-6 * max(math.dist(*p) * math.dist(*q), 1e-9):
        return None
    t = ((x1 - x3) * (y3 - y4) - (y1 - y3) * (x3 - x4)) / den
    return x1 + t * (x2 - x1), y1 + t * (y2 - y1)


def _point_shape(name: str, c: Pt, tilt: float, kind: str | None, model: Model, ev: _Eval,
                 w: _World, px: Any) -> Shape:  # fmt: skip
    """Return how a body without a radius or length looks: a cage's arms to what it carries, a
    rod across its spring points ("rod 6"), a piece of heavy thread, or a load's box."""
    arms = [px(w.pose[c2.body]) for c2 in model.scene.connections
            if isinstance(c2, Carried) and c2.carrier == name and abs(ev.val(c2.radius)) > 1e-9]  # fmt: skip
    if arms and name not in w.lines:
        return Shape("arm", c, ends=(c, arms[0]), arms=tuple(arms))
    if kind == "rod":
        tips = [px(_point(ev, w, f.body, f.radius, f.at)) for f in model.scene.forces
                if isinstance(f, Spring) and f.body == name and f.radius is not None]  # fmt: skip
        if len(tips) >= 2:
            a, b = max(((p, q) for p in tips for q in tips), key=lambda pq: math.dist(*pq))
        else:
            a, b = (c[0] - 40, c[1]), (c[0] + 40, c[1])
        return Shape("rod", c, ends=(a, b))
    if kind == "thread":
        e = w.lines[name][0] if name in w.lines else (1.0, 0.0)
        u = (e[0], -e[1])
        return Shape("thread", c, ends=(_add(c, u, -22), _add(c, u, 22)))
    return Shape("box", c, tilt=tilt)


def _hull(sh: Shape, name: str, riders: Sequence[str], surfaces: Sequence[Surface]) -> Shape:
    """Return a body that carries others on its faces (a plate, a cart, a prism): the convex
    hull of its box, the faces, and the faces dropped onto its own ground line."""
    own = [s for s in surfaces if s.body == name]
    faces = [s for s in surfaces if s.body in riders]
    # On its own ground the body runs from the faces down to it and takes in its centre and
    # the foot of its box (where its thread or force acts); elsewhere it keeps its box.
    pts = list(_box_corners(sh))
    if own and faces:
        side = own[0].side
        pts = [*sorted(pts, key=lambda p: -(p[0] * side[0] + p[1] * side[1]))[:2], sh.centre]
    for f in faces:
        pts += list(f.ends)
        for g in own:  # the face's ends dropped onto the ground line
            u = _unit(*g.ends)
            for p in f.ends:
                t = (p[0] - g.ends[0][0]) * u[0] + (p[1] - g.ends[0][1]) * u[1]
                pts.append(_add(g.ends[0], u, t))
    return Shape("hull", sh.centre, tilt=sh.tilt, poly=tuple(_convex(pts)))


def _unit(p: Pt, q: Pt) -> Pt:
    n = math.hypot(q[0] - p[0], q[1] - p[1]) or 1.0
    return (q[0] - p[0]) / n, (q[1] - p[1]) / n


def _convex(points: Sequence[Pt]) -> list[Pt]:
    """Return the convex hull (Andrew's monotone chain), counter-clockwise in SVG terms."""
    ps = sorted({(round(x, 6), round(y, 6)) for x, y in points})
    if len(ps) < 3:
        return ps

    def cross(o: Pt, a: Pt, b: Pt) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[Pt] = []
    upper: list[Pt] = []
    for p in ps:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 1e-9:
            lower.pop()
        lower.append(p)
    for p in reversed(ps):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 1e-9:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def _box_corners(sh: Shape) -> list[Pt]:
    """Return a box's corners (px), turned by its tilt."""
    a = math.radians(sh.tilt)
    u, v = (math.cos(a), math.sin(a)), (-math.sin(a), math.cos(a))
    hw, hh = BOX[0] / 2, BOX[1] / 2
    return [_add(_add(sh.centre, u, sx * hw), v, sy * hh)
            for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))]  # fmt: skip


def outline(sh: Shape) -> list[Pt]:
    """Return the closed outline of a box or hull (px)."""
    return list(sh.poly) if sh.kind == "hull" else _box_corners(sh)


def _edge(sh: Shape, c: Pt, toward: Pt) -> Pt:
    """Return where the ray from c (inside ``sh``) towards ``toward`` leaves the body's
    outline: a box's or hull's edge, a circle's rim; c itself for a line-like body."""
    u = _unit(c, toward)
    if sh.kind == "circle":
        return _add(sh.centre, u, sh.radius)
    if sh.kind not in ("box", "hull"):
        return c
    poly = outline(sh)
    best = None
    for k in range(len(poly)):
        a, b = poly[k], poly[(k + 1) % len(poly)]
        d = (b[0] - a[0], b[1] - a[1])
        den = u[0] * d[1] - u[1] * d[0]
        if abs(den) < 1e-12:
            continue
        t = ((a[0] - c[0]) * d[1] - (a[1] - c[1]) * d[0]) / den
        v = ((a[0] - c[0]) * u[1] - (a[1] - c[1]) * u[0]) / den
        if t >= -1e-9 and -1e-9 <= v <= 1 + 1e-9 and (best is None or t < best):
            best = t
    if best is None:  # c outside a hull: the nearest corner
        return min(poly, key=lambda p: math.dist(p, toward))
    return _add(c, u, best)


def _clip_threads(model: Model, threads: Sequence[tuple[str, int, Pt, Pt]],
                  shapes: Mapping[str, Shape], px: Any) -> list[tuple[str, int, Pt, Pt]]:  # fmt: skip
    """Return the thread segments in px, an end at a body's centre moved to its outline (a
    box's edge, a movable block's hook on the rim)."""
    ends = {(c.name, j): (seg.a, seg.b) for c in model.scene.connections if isinstance(c, Thread)
            for j, seg in enumerate(c.segments)}  # fmt: skip
    out = []
    for name, j, a, b in threads:
        pa, pb = px(a), px(b)
        ea, eb = ends[(name, j)]
        if ea.body is not None and ea.radius is None and ea.body in shapes:
            pa = _edge(shapes[ea.body], pa, pb)
        if eb.body is not None and eb.radius is None and eb.body in shapes:
            pb = _edge(shapes[eb.body], pb, pa)
        out.append((name, j, pa, pb))
    return out


def _fit(points: Sequence[tuple[Pt, Pt]], aw: float, ah: float) -> tuple[float, Pt, float]:
    """Return the largest scale at which every world point, moved by its px offset (SVG, y
    down), fits aw x ah px, the origin centring it, and the height (px) it takes."""

    def extent(s: float) -> tuple[float, float, float, float]:
        xs = [s * p[0] + o[0] for p, o in points]
        ys = [-s * p[1] + o[1] for p, o in points]
        return min(xs), max(xs), min(ys), max(ys)

    x0, x1, y0, y1 = _box([p for p, _ in points])
    s = min(aw / max(x1 - x0, 1e-9), ah / max(y1 - y0, 1e-9))
    if any(o != (0.0, 0.0) for _, o in points):

        def fits(t: float) -> bool:
            a, b, c, d = extent(t)
            return b - a <= aw + 1e-9 and d - c <= ah + 1e-9

        if not fits(s):
            lo, hi = 0.0, s
            for _ in range(60):
                lo, hi = ((lo + hi) / 2, hi) if fits((lo + hi) / 2) else (lo, (lo + hi) / 2)
            s = lo
        a, b, c, d = extent(s)
        return s, (ML + (aw - (b - a)) / 2 - a, MT + (ah - (d - c)) / 2 - c), d - c
    used = s * (y1 - y0)
    return s, (ML + (aw - s * (x1 - x0)) / 2 - s * x0, MT + (ah - used) / 2 + s * y1), used


def _shoe(w: _World, body: str, radius: float, lines: Sequence[tuple[Pt, Pt]]) -> tuple[Pt, Pt]:
    """Return a brake shoe's rim point and outward direction (world): the top of the rim, or
    the first of a side, the bottom that no thread or rod comes near."""
    c = w.pose[body]
    options = [(0.0, 1.0), (1.0, 0.0), (-1.0, 0.0), (0.0, -1.0)]
    room = [_gap(_add(c, n, 1.25 * radius), lines) if lines else math.inf for n in options]
    free = [n for n, g in zip(options, room, strict=True) if g > 0.3 * radius]
    n = free[0] if free else options[room.index(max(room))]
    return _add(c, n, radius), n


def draw(
    model: Model,
    values: Mapping[str, float],
    *,
    q: Sequence[float] | None = None,
    labels: Mapping[str, str] | None = None,
    notes: Sequence[str] = (),
    text: str = "",
    links: Sequence[tuple[str, Pt, Pt]] = (),
) -> str:
    """Return the scene at q (default 0) as a standalone SVG (byte-identical for equal input):
    see :mod:`dynagrade.scene.figure_draw`."""
    from dynagrade.scene.figure_draw import render

    return render(model, values, q=q, labels=labels, notes=notes, text=text, links=links)


def _gap(p: Pt, lines: Sequence[tuple[Pt, Pt]]) -> float:
    """Return the distance from p to the nearest of the line segments."""
    from dynagrade.scene.figure_svg import seg_dist

    return min((seg_dist(p, a, b) for a, b in lines), default=math.inf)
