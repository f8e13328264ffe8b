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

Loads are boxes (on their slide line; level when hanging), wheels circles (a step pulley
also shows its smallest rim radius), fixed axes a small hatched triangle, rods thick lines (a crank
slider's rod from the pin A to the slider B; a rod welded to a cage runs along its offset from
the cage's centre).  Forces are arrows, couples curved arrows, springs zigzags (a fixed end on a
small hatched wall, opposite to the spring's direction), brake shoes small blocks on the rim
with the pressing force; friction is not drawn.  Arrows count in the fit: never clipped.  Numbers are written with two decimals: the output is deterministic.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any
from xml.sax.saxutils import escape

import sympy as sp

from dynagrade.scene.connections import (
    Attached,
    Carried,
    CrankSlider,
    End,
    Fixed,
    Gear,
    Rolls,
    Slides,
    Thread,
)
from dynagrade.scene.expressions import angle, value
from dynagrade.scene.forces import BrakeShoe, Couple, Push, Spring
from dynagrade.scene.model import Model

W, H = 480, 360
ML, MR, MT, MB = 40, 40, 34, 30  # margins (px); each note adds a line at the bottom
BOX = (26.0, 16.0)  # a load's box (px)
GREEK = {"alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "phi": "φ", "theta": "θ"}
Pt = tuple[float, float]


@dataclass(frozen=True)
class Shape:
    """A body as drawn (px): a ``box``, a ``circle`` (``inner``: a step), or a ``rod``."""

    kind: str
    centre: Pt
    radius: float = 0.0
    inner: float = 0.0
    tilt: float = 0.0  # a box's rotation, SVG degrees
    ends: tuple[Pt, Pt] | None = None


@dataclass(frozen=True)
class Surface:
    """A hatched line from ``ends[0]`` to ``ends[1]``, ticks towards ``side``; its angle label.

    ``moving``: the face of a moving body (a cart's deck, a slot): a plain double line, not the
    hatching of the fixed ground."""

    ends: tuple[Pt, Pt]
    side: Pt
    label: str
    moving: bool = False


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
    arrows: tuple[tuple[Pt, Pt, str], ...]
    couples: tuple[tuple[Pt, float, bool, str], ...]  # centre, radius, counter-clockwise, text
    springs: tuple[tuple[Pt, Pt, bool, str], ...] = ()  # body point, other end, a wall, label
    brakes: tuple[tuple[Pt, Pt, str], ...] = ()  # rim point, outward unit (px), the press

    def px(self, p: Pt) -> Pt:
        """Return the SVG point of a world point (m, y up)."""
        return self.origin[0] + self.scale * p[0], self.origin[1] - self.scale * p[1]


def _n(v: float) -> str:
    text = f"{v:.2f}"
    return "0.00" if text == "-0.00" else text


def _pts(*ps: Pt) -> str:
    return " ".join(f"{_n(x)},{_n(y)}" for x, y in ps)


def _add(p: Pt, u: Pt, t: float = 1.0) -> Pt:
    return p[0] + t * u[0], p[1] + t * u[1]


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
            w.lines[c.body] = (ev.unit(c.angle), rolling, c.angle)
        elif isinstance(c, CrankSlider):
            w.lines[c.slider] = (ev.unit(c.angle), None, c.angle)
            x, y, th = full[c.crank]
            a = th + ev(angle(c.pin_angle, model.symbols, "figure"))
            pin = (x + ev.val(c.pin) * math.cos(a), y + ev.val(c.pin) * math.sin(a))
            w.pins.append(pin)
            if c.rod is not None:
                w.rods[c.rod] = (pin, w.pose[c.slider])
    for f in model.scene.forces:  # a spring's point on a wheel is a rim of it too
        if isinstance(f, Spring) and f.radius is not None and f.body in full:
            w.rims.setdefault(f.body, []).append(ev.val(f.radius))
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
            # Draw the wheel out to its largest rim (a spring may act on a larger step).
            w.radius[b.name] = max([w.radius[b.name], *w.rims.get(b.name, [])])
    return w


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
            if rolling is not None or (n not in w.radius and abs(e[0]) > 1e-6)]  # fmt: skip


def _surfaces(model: Model, w: _World, ext: float) -> list[tuple[Pt, Pt, Pt, str, bool]]:
    """Return the slide/roll surfaces (world ends, ground side, angle label, under a box)."""
    out: list[tuple[Pt, Pt, Pt, str, bool]] = []
    for name, (e, rolling, text) in w.lines.items():
        if rolling is not None:
            side, foot, boxed = (e[1], -e[0]), rolling, False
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
        out.append((*ends, side, label, boxed))
    return out


def layout(
    model: Model, values: Mapping[str, float], q: Sequence[float] | None = None, *, notes: int = 0
) -> Layout:
    """Place the scene at q (default 0), uniformly scaled to fit the canvas with margins."""
    ev = _Eval(model, values, q or [0.0] * len(model.q))
    w = _world(model, ev)
    raw = _segments(model, ev, w)
    core = [*w.pose.values(), *(p for r in w.rods.values() for p in r), *w.pins]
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
    coils: list[tuple[Pt, Pt, bool, str]] = []
    for f, tip in zip(springs, tips, strict=True):
        if f.to is not None:
            coils.append((tip, _point(ev, w, f.to, f.to_radius, f.to_angle), False, _math(f.c)))
        else:  # a fixed anchor a quarter of the scene's size back from the point, against e
            coils.append((tip, _add(tip, ev.unit(f.angle), -0.25 * span), True, _math(f.c)))
    surf = _surfaces(model, w, 0.12 * span)
    lines_w = [t[2:] for t in threads] + list(w.rods.values())
    shoes = [(f, _shoe(w, f.body, ev.val(f.radius), lines_w))
             for f in model.scene.forces if isinstance(f, BrakeShoe)]  # fmt: skip
    world = core + [p for t in threads for p in t[2:]] + [p for t in surf for p in t[:2]]
    world += [c[1] for c in coils]
    # Points a fixed number of px off a world point (arrows, couples, shoes): (world, px offset).
    extra = [(p, (0.0, 0.0)) for p in world]
    for force in model.scene.forces:
        rw = w.radius.get(force.body, 0.0)
        rb = 0.0 if force.body in w.radius or force.body in w.rods else BOX[0] / 2
        if isinstance(force, Push) and force.radius is not None:  # at a point of the body
            e = ev.unit(force.angle)
            extra.append(
                (_point(ev, w, force.body, force.radius, force.at), (e[0] * 58, -e[1] * 58))
            )
        elif isinstance(force, Push):
            e = ev.unit(force.angle)
            extra.append((_add(w.pose[force.body], e, rw), (e[0] * (rb + 58), -e[1] * (rb + 58))))
        elif isinstance(force, Couple):
            for d in ((1, 1), (-1, -1)):
                extra.append(
                    (_add(w.pose[force.body], d, rw), (d[0] * (rb + 14), -d[1] * (rb + 14)))
                )
    for _brake, (rim, n) in shoes:
        extra.append((rim, (n[0] * 60, -n[1] * 60)))
    aw, ah = W - ML - MR, H - MT - MB - 12 * notes
    s, origin = _fit(extra, aw, ah)
    px = Layout(s, origin, {}, (), (), (), (), (), (), ()).px
    shapes: dict[str, Shape] = {}
    for b in model.scene.bodies:
        c = px(w.pose[b.name])
        if b.name in w.rods:
            shapes[b.name] = Shape("rod", c, ends=(px(w.rods[b.name][0]), px(w.rods[b.name][1])))
        elif b.name in w.radius:
            r, small = w.radius[b.name], min(w.rims.get(b.name, [math.inf]))
            shapes[b.name] = Shape("circle", c, s * r, s * small if small < r * 0.999 else 0.0)
        else:
            e = w.lines[b.name][0] if b.name in w.lines else (1.0, 0.0)
            level = abs(e[0]) < 1e-6  # a hanging load
            tilt = 0.0 if level else 90 - (math.degrees(math.atan2(e[1], e[0])) + 90) % 180
            shapes[b.name] = Shape("box", c, tilt=tilt)
    surfaces = []
    moving = {(t[0], t[1]) for t, name in zip(surf, _surface_bodies(w), strict=True)
              if name in w.carried}  # fmt: skip
    for p, p2, (nx, ny), label, boxed in surf:
        shift = BOX[1] / 2 if boxed else 0.0
        ends = (_add(px(p), (nx, -ny), shift), _add(px(p2), (nx, -ny), shift))
        surfaces.append(Surface(ends, (nx, -ny), label, moving=(p, p2) in moving))
    arrows: list[Any] = []
    couples: list[Any] = []
    for force in model.scene.forces:
        sh = shapes[force.body]
        r = sh.radius or BOX[0] / 2
        if isinstance(force, Push) and force.radius is not None:
            d = (ev.unit(force.angle)[0], -ev.unit(force.angle)[1])
            at = px(_point(ev, w, force.body, force.radius, force.at))
            arrows.append((at, _add(at, d, 44), _math(force.magnitude)))
        elif isinstance(force, Push):
            d = (ev.unit(force.angle)[0], -ev.unit(force.angle)[1])
            arrows.append(
                (_add(sh.centre, d, r), _add(sh.centre, d, r + 44), _math(force.magnitude))
            )
        elif isinstance(force, Couple):
            couples.append((sh.centre, r + 9, ev.val(force.moment) >= 0, _math(force.moment)))
    brakes = [(px(rim), (n[0], -n[1]), _math(force.press)) for force, (rim, n) in shoes]
    supports = tuple(c.body for c in model.scene.connections if isinstance(c, Fixed))
    return Layout(
        s, origin, shapes,
        tuple((n, j, px(a), px(b)) for n, j, a, b in threads),
        tuple((px(p), (d[0], -d[1])) for p, d in anchors),
        tuple(surfaces), supports, tuple(px(p) for p in w.pins), tuple(arrows), tuple(couples),
        tuple((px(a), px(b), wall, text) for a, b, wall, text in coils), tuple(brakes),
    )  # fmt: skip


def _fit(points: Sequence[tuple[Pt, Pt]], aw: float, ah: float) -> tuple[float, Pt]:
    """Return the largest scale (and the origin centring it) at which every world point, moved
    by its px offset (SVG, y down), fits aw x ah px."""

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
        return s, (ML + (aw - (b - a)) / 2 - a, MT + (ah - (d - c)) / 2 - c)
    return s, (ML + (aw - s * (x1 - x0)) / 2 - s * x0, MT + (ah - s * (y1 - y0)) / 2 + s * y1)


def _shoe(w: _World, body: str, radius: float, lines: Sequence[tuple[Pt, Pt]]) -> tuple[Pt, Pt]:
    """Return a brake shoe's rim point and outward direction (world): the top of the rim, or
    the first of a side, the bottom that no thread or rod comes near."""
    c = w.pose[body]
    options = [(0.0, 1.0), (1.0, 0.0), (-1.0, 0.0), (0.0, -1.0)]
    room = [_gap(_add(c, n, 1.25 * radius), lines) if lines else math.inf for n in options]
    free = [n for n, g in zip(options, room, strict=True) if g > 0.3 * radius]
    n = free[0] if free else options[room.index(max(room))]
    return _add(c, n, radius), n


# --------------------------------------------------------------------------- SVG helpers


def _text(p: Pt, text: str, anchor: str = "middle", size: int = 12) -> str:
    width = 0.6 * size * len(text)
    lo = {"start": 0.0, "middle": width / 2, "end": width}[anchor]
    x = min(max(p[0], 2 + lo), W - 2 - width + lo)
    return (f'<text x="{_n(x)}" y="{_n(p[1])}" text-anchor="{anchor}" font-size="{size}" '
            f'fill="black" stroke="none">{escape(text)}</text>')  # fmt: skip


def _circle(c: Pt, r: float, attrs: str) -> str:
    return f'<circle cx="{_n(c[0])}" cy="{_n(c[1])}" r="{_n(r)}" {attrs}/>'


def _line(p: Pt, q: Pt, width: float = 1.0, dash: str = "") -> str:
    d = f' stroke-dasharray="{dash}"' if dash else ""
    return f'<path d="M {_pts(p)} L {_pts(q)}" stroke-width="{width}"{d}/>'


def _head(q: Pt, u: Pt, head: float = 7.0) -> str:
    """Return a filled arrow head with its tip at q, pointing along the unit vector u."""
    b = _add(q, u, -head)
    h1, h2 = _add(b, (-u[1], u[0]), 0.38 * head), _add(b, (u[1], -u[0]), 0.38 * head)
    return f'<polygon points="{_pts(q, h1, h2)}" fill="black"/>'


def _arrow(p: Pt, q: Pt) -> str:
    n = math.hypot(q[0] - p[0], q[1] - p[1]) or 1.0
    u = ((q[0] - p[0]) / n, (q[1] - p[1]) / n)
    return _line(p, _add(q, u, -6), 1.4) + _head(q, u)


def _hatch(p: Pt, q: Pt, side: Pt, step: float = 7.0) -> str:
    """Return the line p-q with slanted ticks towards ``side`` (a unit vector, px)."""
    n = math.hypot(q[0] - p[0], q[1] - p[1]) or 1.0
    u = ((q[0] - p[0]) / n, (q[1] - p[1]) / n)
    if u[0] * side[1] - u[1] * side[0] < 0:  # ticks lean "backwards" along the line
        u = (-u[0], -u[1])
        p, q = q, p
    t = _add(side, u, -0.7)
    ticks = [f"M {_pts(_add(p, u, 3 + k * step))} l {_n(6 * t[0])},{_n(6 * t[1])}"
             for k in range(int((n - 3) // step) + 1)]  # fmt: skip
    return _line(p, q, 1.6) + f'<path d="{" ".join(ticks)}" stroke-width="0.7"/>'


def _couple(c: Pt, r: float, ccw: bool) -> str:
    """Return a 240° curved arrow about c, counter-clockwise (as seen) or clockwise."""
    sgn = -1.0 if ccw else 1.0  # SVG angles grow clockwise (y down)
    a0, a1 = math.radians(-30.0), math.radians(-30.0 + sgn * 240)
    p, q = _add(c, (math.cos(a0), math.sin(a0)), r), _add(c, (math.cos(a1), math.sin(a1)), r)
    arc = (
        f'<path d="M {_pts(p)} A {_n(r)} {_n(r)} 0 1 {int(not ccw)} {_pts(q)}" stroke-width="1.2"/>'
    )
    return arc + _head(q, (-sgn * math.sin(a1), sgn * math.cos(a1)))


def _support(c: Pt) -> str:
    """Return a fixed axis: a small triangle under the centre on a hatched base."""
    base = (c[0] - 8, c[1] + 15), (c[0] + 8, c[1] + 15)
    tri = f'<polygon points="{_pts(c, *base)}" fill="white" stroke-width="1.1"/>'
    return tri + _hatch((base[0][0] - 4, base[0][1]), (base[1][0] + 4, base[1][1]), (0.0, 1.0))


def _gap(p: Pt, lines: Sequence[tuple[Pt, Pt]]) -> float:
    """Return the distance (px) from p to the nearest of the line segments."""
    best = math.inf
    for a, b in lines:
        d = (b[0] - a[0], b[1] - a[1])
        t = ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / ((d[0] ** 2 + d[1] ** 2) or 1.0)
        c = _add(a, d, min(max(t, 0.0), 1.0))
        best = min(best, math.hypot(p[0] - c[0], p[1] - c[1]))
    return best


def _spot(sh: Shape, lines: Sequence[tuple[Pt, Pt]]) -> Pt:
    """Return where a wheel's label goes: inside a big one, beside a small one, off the lines."""
    k = sh.radius + 9 if sh.radius < 18 else (max(sh.inner, 6) + sh.radius) / 2
    spots = [_add(sh.centre, d, 0.71 * k) for d in ((1, 1), (1, -1), (-1, 1), (-1, -1))]
    return max(spots, key=lambda p: min(_gap(p, lines), 10.0))


def _incline(s: Surface) -> str:
    """Return the angle arc at the lower end of an inclined surface, with its label."""
    if not s.label:
        return ""
    lo, hi = sorted(s.ends, key=lambda p: -p[1])
    hx = 1.0 if hi[0] > lo[0] else -1.0
    n = math.hypot(hi[0] - lo[0], hi[1] - lo[1])
    p, q = _add(lo, (hx, 0.0), 26), _add(lo, ((hi[0] - lo[0]) / n, (hi[1] - lo[1]) / n), 26)
    arc = f'<path d="M {_pts(p)} A 26.00 26.00 0 0 {int(hx < 0)} {_pts(q)}" stroke-width="0.9"/>'
    at = (lo[0] + 31 * hx, lo[1] - 3)  # beside the arc's foot, above the horizontal
    return (_line(lo, _add(lo, (hx, 0.0), 48), 0.6, "3 3") + arc
            + _text(at, s.label, "start" if hx > 0 else "end"))  # fmt: skip


def _spring(a: Pt, b: Pt, wall: bool, text: str) -> str:
    """Return a zigzag spring from the body point a to b (on a small hatched wall if fixed)."""
    n = math.hypot(b[0] - a[0], b[1] - a[1]) or 1.0
    u = ((b[0] - a[0]) / n, (b[1] - a[1]) / n)
    v = (-u[1], u[0])
    lead, teeth, amp = min(10.0, 0.2 * n), 8, 5.0
    pts = [a, _add(a, u, lead)]
    step = (n - 2 * lead) / (2 * teeth)
    for k in range(2 * teeth):
        pts.append(_add(_add(a, u, lead + (k + 0.5) * step), v, amp if k % 2 == 0 else -amp))
    pts += [_add(b, u, -lead), b]
    out = f'<polyline points="{_pts(*pts)}" stroke-width="1.1"/>' + _circle(a, 2.2, 'fill="black"')
    if wall:
        across = _add((0.0, 0.0), v, 12)
        out += _hatch(_add(b, across, -1), _add(b, across), u)
    mid = _add(_add(a, u, n / 2), v, -14 if v[1] <= 0 else 14)
    return out + _text((mid[0], mid[1] + 4), text)


def _brake(rim: Pt, n: Pt, text: str) -> str:
    """Return a brake shoe on the rim at ``rim`` (outward unit n, px) and its pressing force."""
    t = (-n[1], n[0])
    corners = [_add(_add(rim, t, a), n, b) for a, b in ((-11, 0), (11, 0), (11, 8), (-11, 8))]
    shoe = f'<polygon points="{_pts(*corners)}" fill="lightgray" stroke-width="1.2"/>'
    tail, tip = _add(rim, n, 48), _add(rim, n, 9)
    at = _add(tail, n, 10)
    side = "start" if n[0] > 0.5 else "end" if n[0] < -0.5 else "middle"
    return shoe + _arrow(tail, tip) + _text((at[0] - 6 * n[0], at[1] + 4), text, side)


# --------------------------------------------------------------------------- drawing


def draw(
    model: Model,
    values: Mapping[str, float],
    *,
    q: Sequence[float] | None = None,
    labels: Mapping[str, str] | None = None,
    notes: Sequence[str] = (),
) -> str:
    """Return the scene at q (default 0) as a standalone SVG (byte-identical for equal input)."""
    lay = layout(model, values, q, notes=len(notes))
    names = {b.name: (labels or {}).get(b.name, b.name) for b in model.scene.bodies}
    out = [f"<title>{escape(model.scene.title)}</title>"]
    for link in model.scene.connections:  # a hanger or bracket: thin line between the centres
        if isinstance(link, Attached) and link.body in lay.shapes and link.to in lay.shapes:
            a, b = lay.shapes[link.body].centre, lay.shapes[link.to].centre
            if math.hypot(a[0] - b[0], a[1] - b[1]) > 1.0:
                out.append(_line(a, b, 0.8))
    for s in lay.surfaces:
        if s.moving:
            inner = (_add(s.ends[0], s.side, 3), _add(s.ends[1], s.side, 3))
            out += [_line(*s.ends, 1.2), _line(*inner, 0.6), _incline(s)]
        else:
            out += [_hatch(*s.ends, s.side), _incline(s)]
    circles = {n: s for n, s in lay.shapes.items() if s.kind == "circle"}
    lines = [(a, b) for _, _, a, b in lay.segments]
    lines += [sh.ends for sh in lay.shapes.values() if sh.ends] + [s.ends for s in lay.surfaces]
    for sh in circles.values():
        out.append(_circle(sh.centre, sh.radius, 'fill="white" stroke-width="1.4"'))
        if sh.inner:
            out.append(_circle(sh.centre, sh.inner, 'stroke-width="1"'))
    out += [_support(lay.shapes[n].centre) for n in lay.supports]
    out += [_line(a, b, 1.1) for _, _, a, b in lay.segments]
    for p, d in lay.anchors:
        across = (d[1] * 12, -d[0] * 12)
        out.append(_hatch(_add(p, across, -1), _add(p, across), d))
    for name, sh in lay.shapes.items():
        if sh.kind == "rod" and sh.ends:
            out.append(_line(*sh.ends, 4.0))
            (ax, ay), (bx, by) = sh.ends
            k = math.hypot(bx - ax, by - ay) or 1.0
            nx, ny = (by - ay) / k, (ax - bx) / k  # across the rod, upwards or to the right
            nx, ny = (-nx, -ny) if ny > 1e-9 or (abs(ny) <= 1e-9 and nx < 0) else (nx, ny)
            side = "start" if nx > 0.5 else "middle"
            at = ((ax + bx) / 2 + 8 * nx, (ay + by) / 2 + 8 * ny + (4 if side == "start" else 0))
            out.append(_text(at, names[name], side))
        elif sh.kind == "box":
            x, y = sh.centre
            rot = f' transform="rotate({_n(sh.tilt)} {_pts(sh.centre)})"' if sh.tilt else ""
            out.append(f'<rect x="{_n(x - BOX[0] / 2)}" y="{_n(y - BOX[1] / 2)}" '
                       f'width="{_n(BOX[0])}" height="{_n(BOX[1])}" fill="white" '
                       f'stroke-width="1.3"{rot}/>')  # fmt: skip
            out.append(_text((x, y + 4), names[name], size=11))
    for name, sh in circles.items():
        out.append(_circle(sh.centre, 2.2, 'fill="black"'))
        at = _spot(sh, lines)
        out.append(_text((at[0], at[1] + 4), names[name]))
    out += [_circle(p, 2.6, 'fill="white"') for p in lay.pins]
    for a, b, wall, text in lay.springs:
        out.append(_spring(a, b, wall, text))
    for rim, n, text in lay.brakes:
        out.append(_brake(rim, n, text))
    for p, q2, text in lay.arrows:
        out += [_arrow(p, q2), _text((q2[0], q2[1] - 6), text)]
    for c, r, ccw, text in lay.couples:
        out += [_couple(c, r, ccw), _text((c[0] + 0.87 * r + 5, c[1] - r / 2 - 3), text, "start")]
    for k, note in enumerate(notes):
        out.append(_text((8, H - 8 - 12 * (len(notes) - 1 - k)), note, "start", 10))
    head = (
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {W} {H}" width="{W}" height="{H}" '
        'font-family="DejaVu Sans, Arial, Helvetica, sans-serif" stroke="black" fill="none">\n'
        f'<rect x="0" y="0" width="{W}" height="{H}" fill="white" stroke="none"/>'
    )
    return head + "\n" + "\n".join(o for o in out if o) + "\n</svg>\n"
