"""Render a :class:`~dynagrade.scene.figure.Layout` as the SVG a student solves from.

Drawing order (nothing filled is drawn over a smaller body)::

    surfaces (hatched) -> filled bodies, largest first -> rods, arms -> bearings (outside the
    wheel, on the free side, strut to the centre) -> threads, anchors -> springs, walls ->
    brake shoes, forces, couples -> axle dots -> coordinates -> angles and dimensions -> labels

Labels are placed last, most important first (body numbers, forces, coordinates, givens,
points), each on the first free spot around its anchor (:class:`~.figure_svg.Canvas`).
What the text names but the drawing cannot place is listed in ``data-unplaced`` on the root.
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from xml.sax.saxutils import escape

import sympy as sp

from dynagrade.scene.connections import (
    Attached,
    Carried,
    CrankSlider,
    Fixed,
    Gear,
    Rolls,
    Slides,
    Thread,
)
from dynagrade.scene.expressions import angle, value
from dynagrade.scene.figure import BOX, H, Layout, Pt, Shape, W, _point, layout, outline
from dynagrade.scene.figure_names import (
    POINT,
    called,
    geometric_parameters,
    named_pairs,
    named_points,
)
from dynagrade.scene.figure_svg import (
    SIZE,
    Canvas,
    add,
    arc,
    arc_points,
    arrow,
    circle,
    circle_points,
    hatch,
    head,
    line,
    n2,
    polygon,
    pretty,
    pretty_expr,
    seg_dist,
    unit,
    zigzag,
)
from dynagrade.scene.forces import BrakeShoe, Spring
from dynagrade.scene.model import Model

DIRS8 = [(0.0, 1.0), (0.71, 0.71), (-0.71, 0.71), (1.0, 0.0), (-1.0, 0.0), (0.71, -0.71),
         (-0.71, -0.71), (0.0, -1.0)]  # fmt: skip
"""Unit directions (SVG, y down), the ones below first: a bearing stands under its wheel."""


@dataclass
class _Label:
    anchor: Pt
    text: str
    name: str
    dist: float = 8.0
    prefer: Pt | None = None
    fixed: bool = False


@dataclass
class _Marks:
    """Labels waiting to be placed, by priority, and what could not be placed."""

    queue: list[tuple[int, _Label]] = field(default_factory=list)
    unplaced: list[str] = field(default_factory=list)

    def put(self, rank: int, lab: _Label) -> None:
        self.queue.append((rank, lab))


def _outline_lines(sh: Shape) -> list[tuple[Pt, Pt]]:
    if sh.kind == "circle":  # the rim and the hub circle drawn inside it
        rims = [sh.radius, sh.inner] if sh.inner else [sh.radius]
        return [seg for r in rims for seg in _circle_lines(sh.centre, r)]
    if sh.kind in ("box", "hull"):
        ps = outline(sh)
        return list(zip(ps, [*ps[1:], ps[0]], strict=True))
    if sh.kind == "arm":
        return [(sh.centre, p) for p in sh.arms]
    return [sh.ends] if sh.ends else []


def _circle_lines(c: Pt, r: float) -> list[tuple[Pt, Pt]]:
    return list(itertools.pairwise(circle_points(c, r)))


def _area(sh: Shape) -> float:
    if sh.kind == "circle":
        return math.pi * sh.radius**2
    if sh.kind == "hull":
        ps = sh.poly
        return abs(sum(ps[k][0] * ps[(k + 1) % len(ps)][1] - ps[(k + 1) % len(ps)][0] * ps[k][1]
                       for k in range(len(ps)))) / 2  # fmt: skip
    return BOX[0] * BOX[1] if sh.kind == "box" else 0.0


def _room(cv: Canvas, p: Pt, shapes: Mapping[str, Shape], skip: str = "") -> float:
    """Return the distance from p to the nearest drawn line or body outline (px)."""
    best = min((seg_dist(p, a, b) for a, b in cv.lines), default=math.inf)
    for name, sh in shapes.items():
        if name != skip and sh.kind == "circle":
            best = min(best, abs(math.dist(p, sh.centre) - sh.radius))
    return best


def _free_dir(cv: Canvas, c: Pt, r: float, shapes: Mapping[str, Shape], skip: str = "",
              dirs: Sequence[Pt] = DIRS8, reach: float = 18.0) -> Pt:  # fmt: skip
    """Return the direction (of ``dirs``, in order) with the most room beyond radius r (the
    lines within r, a wheel's own outline and spokes, do not count)."""
    near = [ln for ln in cv.lines if max(math.dist(ln[0], c), math.dist(ln[1], c)) > r + 1.5]
    probe_cv = Canvas(cv.width, cv.height, lines=near)
    around = {n: sh for n, sh in shapes.items()
              if not (sh.kind == "circle" and math.dist(sh.centre, c) < 1.0)}  # fmt: skip
    scores = []
    for d in dirs:
        probe = [add(c, d, r + k) for k in (reach * 0.4, reach, reach * 1.6)]
        scores.append(min(_room(probe_cv, p, around, skip) for p in probe))
    good = [d for d, s in zip(dirs, scores, strict=True) if s > 10.0]
    return good[0] if good else dirs[scores.index(max(scores))]


def render(
    model: Model,
    values: Mapping[str, float],
    *,
    q: Sequence[float] | None = None,
    labels: Mapping[str, str] | None = None,
    notes: Sequence[str] = (),
    text: str = "",
    links: Sequence[tuple[str, Pt, Pt]] = (),
) -> str:
    """Return the scene at q (default 0) as a standalone SVG (byte-identical for equal input).

    ``text``: the variant's title and picture (the points it names, what it calls a body);
    ``links``: extra bars of bodies (world ends), e.g. a crank's arm or links joined by pins."""
    lay = layout(model, values, q, notes=len(notes), text=text)
    names = {b.name: (labels or {}).get(b.name, b.name) for b in model.scene.bodies}
    cv = Canvas(W, H)
    marks = _Marks()
    shapes = lay.shapes
    _surfaces(cv, lay, marks)
    kinds = {b.name: called(text, b.name) for b in model.scene.bodies}
    _bodies(cv, lay, names, marks, links, kinds)
    _bearings(cv, lay, model)
    _threads(cv, lay, model)
    _springs(cv, lay, marks)
    _forces(cv, lay, marks)
    dots: list[Pt] = []
    for name, sh in shapes.items():  # axle dots last: a smaller wheel never hides them
        if sh.kind == "circle" and all(math.dist(sh.centre, p) > 1.0 for p in dots):
            dots.append(sh.centre)
            cv.add("body", name, circle(sh.centre, 2.2, 'fill="black" stroke="none"'),
                   _circle_lines(sh.centre, 2.2))  # fmt: skip
    _coordinates(cv, lay, model, marks)
    _givens(cv, lay, model, values, marks)
    _points(cv, lay, model, text, marks)
    for _, lab in sorted(marks.queue, key=lambda t: t[0]):
        if lab.fixed:
            w = 0.6 * SIZE * len(lab.text)
            box = (lab.anchor[0] - w / 2, lab.anchor[1] - SIZE / 2,
                   lab.anchor[0] + w / 2, lab.anchor[1] + SIZE / 2)  # fmt: skip
            if cv.free(box, 0.0) < 1.0:
                cv.labels.append(box)
                cv.add("label", lab.name,
                       f'<text x="{n2(lab.anchor[0])}" y="{n2(box[3])}" '
                       f'text-anchor="middle" font-size="{SIZE}" fill="black" stroke="none">'
                       f"{escape(lab.text)}</text>")  # fmt: skip
                continue
        cv.label(lab.anchor, lab.text, lab.name, dist=lab.dist, prefer=lab.prefer)
    for k, note in enumerate(notes):
        cv.note((8, H - 8 - 16 * (len(notes) - 1 - k)), note)
    small = [n for n, sh in shapes.items() if sh.kind == "circle" and sh.radius < 5.0]
    scale = "schematic" if small else "true"
    attrs = f' data-scale="{scale}"'
    if marks.unplaced:
        attrs += f' data-unplaced="{escape(" ".join(marks.unplaced))}"'
    head_ = (
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {W} {H}" width="{W}" height="{H}" '
        'font-family="DejaVu Sans, Arial, Helvetica, sans-serif" stroke="black" fill="none"'
        f"{attrs}>\n<title>{escape(model.scene.title)}</title>"
    )
    return head_ + "\n" + "\n".join(cv.out) + "\n</svg>\n"


# --------------------------------------------------------------------------- parts


def _surfaces(cv: Canvas, lay: Layout, marks: _Marks) -> None:
    hulls = {n for n, sh in lay.shapes.items() if sh.kind == "hull"}
    for s in lay.surfaces:
        if s.moving and any(lay.shapes[h].kind == "hull" for h in hulls):
            continue  # the face is an edge of the body that carries it
        if s.moving:
            inner = (add(s.ends[0], s.side, 3), add(s.ends[1], s.side, 3))
            cv.add("support", f"face-{s.body}", line(*s.ends, 1.2) + line(*inner, 0.6), [s.ends])
            continue
        ends = s.ends
        sh = lay.shapes.get(s.body)
        if sh is not None and sh.kind == "hull":  # the ground runs under the whole body
            u = unit(*ends)
            ts = [(p[0] - ends[0][0]) * u[0] + (p[1] - ends[0][1]) * u[1] for p in sh.poly]
            t0 = min(0.0, min(ts) - 14)
            t1 = max(math.dist(*ends), max(ts) + 14)
            ends = (add(ends[0], u, t0), add(ends[0], u, t1))
        band = (add(ends[0], s.side, 6), add(ends[1], s.side, 6))  # the ticks: kept clear too
        cv.add("support", f"ground-{s.body}", hatch(*ends, s.side), [ends, band])
    for s in lay.surfaces:
        if s.label:
            _incline(cv, s, marks)


def _incline(cv: Canvas, s: object, marks: _Marks) -> None:
    """Mark the angle of an inclined surface at its lower end: a dashed level, an arc, a label."""
    ends, label, name = s.ends, s.label, s.name or s.label  # type: ignore[attr-defined]
    lo, hi = sorted(ends, key=lambda p: -p[1])
    hx = 1.0 if hi[0] > lo[0] else -1.0
    u = unit(lo, hi)
    a0 = 0.0 if hx > 0 else math.pi
    a1 = math.atan2(u[1], u[0])
    if hx < 0 and a1 < 0:
        a1 += 2 * math.pi
    r = 30.0
    body = line(lo, add(lo, (hx, 0.0), 52), 0.7, "3 3") + arc(lo, r, min(a0, a1), max(a0, a1), 1.0)
    cv.add("angle", name, body, [(lo, add(lo, (hx, 0.0), 52))])
    mid = (a0 + a1) / 2
    marks.put(3, _Label(add(lo, (math.cos(mid), math.sin(mid)), r + 2), label, name, dist=6,
                        prefer=(math.cos(mid), math.sin(mid))))  # fmt: skip


def _bodies(cv: Canvas, lay: Layout, names: Mapping[str, str], marks: _Marks,
            links: Sequence[tuple[str, Pt, Pt]], kinds: Mapping[str, str | None]) -> None:  # fmt: skip
    filled = sorted((n for n, sh in lay.shapes.items() if _area(sh) > 0),
                    key=lambda n: -_area(lay.shapes[n]))  # fmt: skip
    still = _still(lay)
    for name in filled:
        sh = lay.shapes[name]
        if sh.kind == "circle":
            body = circle(sh.centre, sh.radius, 'fill="white" stroke-width="1.5"')
            if name in still:  # a fixed ring or drum: a thick rim
                body = circle(sh.centre, sh.radius, 'fill="white" stroke-width="3"')
            if sh.inner:
                body += circle(sh.centre, sh.inner, 'fill="none" stroke-width="1"')
            cv.add("body", name, body, _outline_lines(sh))
            if name in still:
                tips = [(add(sh.centre, (math.cos(a), math.sin(a)), sh.radius),
                         (7 * math.cos(a + 0.5), 7 * math.sin(a + 0.5)))
                        for a in (2 * math.pi * k / 28 for k in range(28))]  # fmt: skip
                ticks = " ".join(
                    f"M {n2(p[0])},{n2(p[1])} l {n2(d[0])},{n2(d[1])}" for p, d in tips
                )
                cv.add("support", f"fixed-{name}", f'<path d="{ticks}" stroke-width="0.7"/>',
                       [(p, add(p, d)) for p, d in tips])  # fmt: skip
        elif sh.kind == "box":
            x, y = sh.centre
            rot = f' transform="rotate({n2(sh.tilt)} {n2(x)} {n2(y)})"' if sh.tilt else ""
            cv.add("body", name,
                   f'<rect x="{n2(x - BOX[0] / 2)}" y="{n2(y - BOX[1] / 2)}" width="{n2(BOX[0])}" '
                   f'height="{n2(BOX[1])}" fill="white" stroke-width="1.4"{rot}/>',
                   _outline_lines(sh))  # fmt: skip
        else:  # a hull: a plate, a cart (on wheels), a prism
            body = polygon(sh.poly, 'fill="white" stroke-width="1.5"')
            edges = _outline_lines(sh)
            if kinds.get(name) == "cart":
                wheels = _cart_wheels(sh, lay, name)
                body += "".join(circle(c, 4.5, 'fill="white" stroke-width="1.2"') for c in wheels)
                edges += [seg for c in wheels for seg in _circle_lines(c, 4.5)]
            cv.add("body", name, body, edges)
    for c in lay.ev.model.scene.connections:  # a bracket or hanger: a bar between the centres
        if isinstance(c, (Attached, Carried)):
            owner = c.to if isinstance(c, Attached) else c.carrier
            if lay.shapes[owner].kind == "arm":
                continue  # a cage's arm is the bar
            pa, pb = lay.shapes[owner].centre, lay.shapes[c.body].centre
            if math.dist(pa, pb) > 1.0 and lay.shapes[c.body].kind != "rod":
                cv.add("body", owner, line(pa, pb, 2.0), [(pa, pb)])
                cv.bars.append((pa, pb))
    slotted = {c.carrier for c in lay.ev.model.scene.connections
               if isinstance(c, Slides) and c.carrier is not None}  # fmt: skip
    bars = [(name, lay.px(a), lay.px(b)) for name, a, b in links]
    cranks = [c for c in lay.ev.model.scene.connections if isinstance(c, CrankSlider)]
    for c, pin in zip(cranks, lay.pins, strict=True):
        if c.rod is None:  # a massless connecting rod: a bar from the pin to the slider
            bars.append((f"rod-{c.crank}-{c.slider}", pin, lay.shapes[c.slider].centre))
    for name, pa, pb in bars:
        if math.dist(pa, pb) > 1.0:
            cv.add("body", name, line(pa, pb, 3.0), [(pa, pb)])
            cv.bars.append((pa, pb))
    for name, sh in lay.shapes.items():
        if sh.kind == "rod" and sh.ends and math.dist(*sh.ends) < 1.0:  # a hinge
            cv.add("body", name, circle(sh.centre, 4.0, 'fill="white" stroke-width="1.2"'),
                   _circle_lines(sh.centre, 4.0))  # fmt: skip
        elif sh.kind == "rod" and sh.ends and name in slotted:  # a slotted lever
            u = unit(*sh.ends)
            v = (-u[1] * 3.5, u[0] * 3.5)
            a, b = sh.ends
            ring = [add(a, v), add(b, v), add(b, v, -1), add(a, v, -1)]
            cv.add("body", name, polygon(ring, 'fill="none" stroke-width="1.6"'),
                   [(ring[0], ring[1]), (ring[2], ring[3])])  # fmt: skip
        elif sh.kind == "rod" and sh.ends:
            cv.add("body", name, line(*sh.ends, 4.0), [sh.ends])
        elif sh.kind == "arm":
            cv.add("body", name, "".join(line(sh.centre, p, 3.0) for p in sh.arms),
                   _outline_lines(sh))  # fmt: skip
        elif sh.kind == "thread" and sh.ends:
            cv.add("body", name, line(*sh.ends, 3.0, color="#555"), [sh.ends])
    for name, sh in lay.shapes.items():
        text = pretty(names[name]) if POINT.match(names[name]) else names[name]
        if sh.kind == "circle":
            inside = sh.radius >= 20 and (not sh.inner or sh.radius - sh.inner > 14)
            if inside:
                marks.put(0, _Label(sh.centre, text, name, dist=max(6.0, 0.42 * sh.radius - 6)))
            else:
                marks.put(0, _Label(sh.centre, text, name, dist=sh.radius + 3))
        elif sh.kind == "box":  # inside a level box; beside a tilted one (it would cross it)
            level = abs(math.sin(math.radians(sh.tilt))) < 0.2
            marks.put(0, _Label(sh.centre, text, name, fixed=level, dist=BOX[0] / 2 + 3))
        elif sh.kind == "hull":
            cx = sum(p[0] for p in sh.poly) / len(sh.poly)
            cy = sum(p[1] for p in sh.poly) / len(sh.poly)
            marks.put(0, _Label((cx, cy), text, name, fixed=True, dist=6))
        else:
            a, b = sh.ends or (sh.centre, sh.centre)
            if sh.kind == "arm":
                a, b = sh.centre, sh.arms[0]
            mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
            u = unit(a, b)
            marks.put(0, _Label(mid, text, name, dist=6, prefer=(-u[1], u[0])))


def _cart_wheels(sh: Shape, lay: Layout, name: str) -> list[Pt]:
    """Return the centres of a cart's two wheels: inside its outline, on its ground."""
    ground = [s for s in lay.surfaces if s.body == name and not s.moving]
    if not ground:
        return []
    a, b = ground[0].ends
    u, n = unit(a, b), ground[0].side  # n: into the ground
    on = [p for p in sh.poly if abs((p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1]) < 0.5]
    if len(on) < 2:
        return []
    ts = sorted((p[0] - a[0]) * u[0] + (p[1] - a[1]) * u[1] for p in on)
    lo, hi = ts[0] + 8, ts[-1] - 8
    if hi - lo < 10:
        return []
    return [add(add(a, u, t), n, -4.5) for t in (lo, hi)]


def _still(lay: Layout) -> set[str]:
    """Return the wheels fixed without turning (a ring gear, a fixed drum)."""
    return {c.body for c in lay.ev.model.scene.connections
            if isinstance(c, Fixed) and not c.rotates and lay.shapes[c.body].kind == "circle"}  # fmt: skip


def _bearings(cv: Canvas, lay: Layout, model: Model) -> None:
    """Draw each fixed axle as a bearing outside the largest wheel on it, linked to its centre."""
    still = _still(lay)
    centres: dict[tuple[float, float], list[str]] = {}
    for conn in model.scene.connections:
        if isinstance(conn, Fixed) and conn.body not in still:
            p = lay.shapes[conn.body].centre
            centres.setdefault((round(p[0], 3), round(p[1], 3)), []).append(conn.body)
    for bodies in centres.values():
        c: Pt = lay.shapes[bodies[0]].centre
        r = max((lay.shapes[b].radius for b in bodies if lay.shapes[b].kind == "circle"),
                default=0.0)  # fmt: skip
        ridges = [s.ridge for s in lay.surfaces if s.ridge is not None
                  and r + 4 < math.dist(s.ridge, c) < r + 80]  # fmt: skip
        if ridges:  # a pulley on a wedge's top: a bracket down to the ridge
            ridge = min(ridges, key=lambda x: math.dist(x, c))
            d = unit(c, ridge)
            v = (-d[1], d[0])
            apex = add(c, d, r + 2 if r else 0.0)
            b1, b2 = add(ridge, v, -7), add(ridge, v, 7)
            body = polygon((apex, b1, b2), 'fill="none" stroke-width="1.2"')
            strut = [(c, apex)] if r else []
            body += "".join(line(a, b, 1.6) for a, b in strut)
            cv.add("support", "axle-" + "-".join(bodies), body,
                   [(apex, b1), (apex, b2), (b1, b2), *strut])  # fmt: skip
            continue
        d = _free_dir(cv, c, r, lay.shapes, dirs=DIRS8, reach=22.0)
        v = (-d[1], d[0])
        apex = add(c, d, r + 2 if r else 0.0)
        base = add(apex, d, 16)
        b1, b2 = add(base, v, -9), add(base, v, 9)
        body = polygon((apex, b1, b2), 'fill="none" stroke-width="1.2"')
        h1, h2 = add(b1, v, -4), add(b2, v, 4)
        body += hatch(h1, h2, d)
        strut = [(c, apex)] if r else []
        body += "".join(line(a, b, 1.6) for a, b in strut)
        cv.add("support", "axle-" + "-".join(bodies), body,
               [(apex, b1), (apex, b2), (b1, b2), (h1, h2), (add(h1, d, 6), add(h2, d, 6)),
                *strut])  # fmt: skip


def _threads(cv: Canvas, lay: Layout, model: Model) -> None:
    for name, j, a, b in lay.segments:
        cv.add("thread", f"{name}#{j}", line(a, b, 1.2), [(a, b)])
    for p, d in lay.anchors:
        across = (d[1] * 12, -d[0] * 12)
        p0, p1 = add(p, across, -1), add(p, across)
        cv.add("support", "anchor", hatch(p0, p1, d), [(p0, p1), (add(p0, d, 6), add(p1, d, 6))])
    del model


def _springs(cv: Canvas, lay: Layout, marks: _Marks) -> None:
    for a, b, wall, text, name in lay.springs:
        body, ps = zigzag(a, b)
        cv.add("spring", name, body, list(itertools.pairwise(ps)))
        u = unit(a, b)
        if wall:
            v = (-u[1], u[0])
            p0, p1 = add(b, v, -12), add(b, v, 12)
            cv.add("support", f"wall-{name}", hatch(p0, p1, u),
                   [(p0, p1), (add(p0, u, 6), add(p1, u, 6))])  # fmt: skip
        mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
        marks.put(2, _Label(mid, pretty(text), text, dist=9, prefer=(-u[1], u[0])))


def _forces(cv: Canvas, lay: Layout, marks: _Marks) -> None:
    for rim, n, name, text in lay.brakes:
        t = (-n[1], n[0])
        corners = [add(add(rim, t, a), n, b) for a, b in ((-12, 0), (12, 0), (12, 8), (-12, 8))]
        cv.add("support", "shoe", polygon(corners, 'fill="lightgray" stroke-width="1.2"'),
               list(zip(corners, [*corners[1:], corners[0]], strict=True)))  # fmt: skip
        tail, tip = add(rim, n, 56), add(rim, n, 9)
        cv.add("force", name, arrow(tail, tip), [(tail, tip)])
        marks.put(1, _Label(tail, text, name, dist=4, prefer=n))
    for p, q, name, text in lay.arrows:
        cv.add("force", name, arrow(p, q), [(p, q)])
        marks.put(1, _Label(q, text, name, dist=5, prefer=unit(p, q)))
    for c, r, ccw, name, text in lay.couples:
        sign = -1.0 if ccw else 1.0  # SVG angles grow clockwise (y down)
        best = None
        for mid in (math.radians(a) for a in (-45, -135, 45, 135, -90, 90, 0, 180)):
            a0, a1 = mid - sign * 0.95, mid + sign * 0.95
            segs = arc_points(c, r, a0, a1)
            hits = sum(1 for s in segs for o in cv.lines if seg_dist(s[0], *o) < 3)
            hits += sum(1 for sh in lay.shapes.values() if sh.kind == "circle" and sh.centre != c
                        for s in segs if math.dist(s[0], sh.centre) < sh.radius + 2)  # fmt: skip
            if best is None or hits < best[0]:
                best = (hits, mid, a0, a1)
        assert best is not None
        _, mid, a0, a1 = best
        cv.add("couple", name, arc(c, r, a0, a1, 1.3, tip=True), arc_points(c, r, a0, a1))
        marks.put(1, _Label(add(c, (math.cos(mid), math.sin(mid)), r + 2), text, name, dist=4,
                            prefer=(math.cos(mid), math.sin(mid))))  # fmt: skip


def _coordinates(cv: Canvas, lay: Layout, model: Model, marks: _Marks) -> None:
    """Draw each generalized coordinate with its positive sense: an arrow beside a body moving
    along a line, a curved arrow about an axle."""
    ev = lay.ev
    for coord in model.scene.coordinates:
        src = next((c for c in model.scene.connections
                    if getattr(c, "coordinate", None) == coord), None)  # fmt: skip
        if src is None:
            marks.unplaced.append(coord)
            continue
        sh = lay.shapes[src.body]  # type: ignore[union-attr]
        if isinstance(src, (Slides, Rolls)):
            e = ev.unit(src.angle)
            u = (e[0], -e[1])
            half = sh.radius if sh.kind == "circle" else BOX[1] / 2 + 2
            sides = [(-u[1], u[0]), (u[1], -u[0])]
            surf = [s for s in lay.surfaces if s.body == src.body]
            if surf:  # away from the surface it moves on
                sides.sort(key=lambda v: v[0] * surf[0].side[0] + v[1] * surf[0].side[1])
            else:
                sides.sort(key=lambda v: -_room(cv, add(sh.centre, v, half + 16), lay.shapes))
            v = sides[0]
            p0 = add(add(sh.centre, v, half + 14), u, -16)
            p1 = add(p0, u, 36)
            cv.add("coordinate", coord, arrow(p0, p1, 1.2), [(p0, p1)])
            marks.put(1, _Label(p1, pretty(coord), coord, dist=4, prefer=u))
        else:
            r = max(sh.radius if sh.kind == "circle" else 0.0, 12.0) + 22
            mid = _free_arc(cv, sh.centre, r, lay.shapes)
            a0, a1 = mid + 0.6, mid - 0.6  # counter-clockwise as seen: SVG angle decreasing
            cv.add("coordinate", coord, arc(sh.centre, r, a0, a1, 1.1, tip=True),
                   arc_points(sh.centre, r, a0, a1))  # fmt: skip
            tip = add(sh.centre, (math.cos(a1), math.sin(a1)), r)
            marks.put(1, _Label(tip, pretty(coord), coord, dist=4,
                                prefer=(math.cos(a1), math.sin(a1))))  # fmt: skip


def _free_arc(cv: Canvas, c: Pt, r: float, shapes: Mapping[str, Shape]) -> float:
    best = None
    for deg in (-60, -120, 60, 120, -30, -150, 30, 150):
        mid = math.radians(deg)
        segs = arc_points(c, r, mid - 0.6, mid + 0.6)
        trouble = sum(1 for s in segs for o in cv.lines if seg_dist(s[0], *o) < 10)
        trouble += sum(1 for sh in shapes.values() if sh.kind == "circle" and sh.centre != c
                       for s in segs if math.dist(s[0], sh.centre) < sh.radius + 3)  # fmt: skip
        if best is None or trouble < best[0]:
            best = (trouble, mid)
    assert best is not None
    return best[1]


# --------------------------------------------------------------------------- givens


def _same(expr: object, name: str) -> bool:
    try:
        return str(sp.sympify(str(expr))) == name
    except (sp.SympifyError, TypeError):
        return False


def _uses(expr: object, name: str) -> bool:
    try:
        return name in {str(s) for s in sp.sympify(str(expr)).free_symbols}
    except (sp.SympifyError, TypeError):
        return False


def _givens(cv: Canvas, lay: Layout, model: Model, values: Mapping[str, float],
            marks: _Marks) -> None:  # fmt: skip
    """Mark every geometric given: a radius line, a dimension along a rod or arm, an angle arc."""
    scene, ev = model.scene, lay.ev
    done = {s.name for s in lay.surfaces if s.label and s.name}
    rims: list[tuple[str, object]] = []
    for b in scene.bodies:
        if b.radius is not None:
            rims.append((b.name, b.radius))
    for c in scene.connections:
        if isinstance(c, Thread):
            rims += [(e.body, e.radius) for s in c.segments for e in (s.a, s.b)
                     if e.body is not None and e.radius is not None]  # fmt: skip
        elif isinstance(c, Gear):
            rims += [(c.a, c.ra), (c.b, c.rb)]
        elif isinstance(c, Rolls):
            rims.append((c.body, c.radius))
    rims += [(f.body, f.radius) for f in scene.forces if isinstance(f, BrakeShoe)]
    drawn_r: dict[str, list[float]] = {}
    drawn_len: dict[str, list[float]] = {}
    for pname in geometric_parameters(scene):
        if pname in done:
            continue
        # an exact radius or length first ("OA" is the crank, not the hub of radius OA/8)
        exact = _radius(cv, lay, rims, pname, marks, drawn_r, True, drawn_len) or _length(
            cv, lay, model, pname, marks, True
        )
        if exact or _angle(cv, lay, model, pname, marks):
            continue
        if (
            _radius(cv, lay, rims, pname, marks, drawn_r, False, drawn_len)
            or _length(cv, lay, model, pname, marks, False)
            or _position(cv, lay, model, pname, marks)
        ):
            continue
        marks.unplaced.append(pname)
    # Every other rim of a wheel (a step 2r beside r) gets its radius too, named by its value.
    seen: dict[str, list[float]] = {}
    for body, expr in rims[len([b for b in scene.bodies if b.radius is not None]) :]:
        sh = lay.shapes[body]
        rr = lay.ev.val(expr) * lay.scale
        if sh.kind != "circle" or rr < 8 or rr > sh.radius + 1e-6:
            continue
        known = drawn_len.get(body, []) + seen.get(body, [])
        # only an expression a student reads as printed (2*r, R2 + R3); never a helper name
        if "_" not in str(expr) and all(abs(rr - k) > 0.5 for k in known):
            seen.setdefault(body, []).append(rr)
            name = str(expr).replace(" ", "")
            _radius(cv, lay, [(body, expr)], name, marks, drawn_r, True, drawn_len)
    del values, ev


def _radius(cv: Canvas, lay: Layout, rims: Sequence[tuple[str, object]], pname: str,
            marks: _Marks, drawn: dict[str, list[float]], exact: bool,
            lengths: dict[str, list[float]]) -> bool:  # fmt: skip
    """Draw a radius line of the wheel whose rim is ``pname`` (exactly, or in an expression)."""
    rims = [
        (b, r)
        for b, r in rims
        if lay.shapes[b].kind == "circle"
        and lay.ev.val(r) * lay.scale <= lay.shapes[b].radius + 1e-6
    ]  # a rim, not a rod's tip
    hits = [(b, r) for b, r in rims if _same(r, pname) or str(r).replace(" ", "") == pname]
    if not exact:
        hits = hits or [(b, r) for b, r in rims if _uses(r, pname)]
    if not hits:
        return False
    body, expr = hits[0]
    sh = lay.shapes[body]
    rr = lay.ev.val(expr) * lay.scale
    if rr < 3:
        return False
    used = drawn.setdefault(body, [])
    dirs = [(0.71, -0.71), (-0.71, -0.71), (0.71, 0.71), (-0.71, 0.71), (1.0, 0.0), (-1.0, 0.0),
            (0.0, -1.0), (0.0, 1.0)]  # fmt: skip
    dirs = [d for d in dirs if all(abs(math.atan2(d[1], d[0]) - a) > 0.3 for a in used)] or dirs
    d = max(dirs, key=lambda d: min(_room(cv, add(sh.centre, d, rr * k), {}) for k in (0.4, 0.8)))
    tip = add(sh.centre, d, rr)
    plain = re.fullmatch(r"[A-Za-z]\w*", pname) and _same(expr, pname)
    text = pretty(pname) if plain else pretty_expr(expr)
    if text is None:
        return False
    used.append(math.atan2(d[1], d[0]))
    lengths.setdefault(body, []).append(rr)
    cv.add("dimension", pname, line(sh.centre, add(tip, d, -6), 0.8) + head(tip, d, 7.0),
           [(sh.centre, tip)])  # fmt: skip
    mid = add(sh.centre, d, 0.6 * rr)
    marks.put(4, _Label(mid, text, pname, dist=5, prefer=(-d[1], d[0])))
    return True


def _length(cv: Canvas, lay: Layout, model: Model, pname: str, marks: _Marks, exact: bool) -> bool:
    """Draw a dimension along the rod, crank or arm whose length is ``pname``."""
    ev, w = lay.ev, lay.world
    spans: list[tuple[Pt, Pt, object]] = []
    for body in model.scene.bodies:
        sh = lay.shapes[body.name]
        if body.length is not None and sh.ends and _uses(body.length, pname):
            spans.append((*sh.ends, body.length))
    for c in model.scene.connections:
        if isinstance(c, CrankSlider):
            crank = lay.shapes[c.crank].centre
            pin = lay.pins[
                [x for x in model.scene.connections if isinstance(x, CrankSlider)].index(c)
            ]
            if _uses(c.pin, pname):
                spans.append((crank, pin, c.pin))
            if _uses(c.length, pname):
                spans.append((pin, lay.px(w.pose[c.slider]), c.length))
        elif isinstance(c, Carried) and _uses(c.radius, pname):
            spans.append((lay.shapes[c.carrier].centre, lay.shapes[c.body].centre, c.radius))
    for f in model.scene.forces:
        r = getattr(f, "radius", None)
        if r is not None and _uses(r, pname) and not isinstance(f, BrakeShoe):
            at = lay.px(_point(ev, w, f.body, r, getattr(f, "at", 0)))
            spans.append((lay.shapes[f.body].centre, at, r))
    spans = [s for s in spans if math.dist(s[0], s[1]) > 6 and (not exact or _same(s[2], pname))]
    if not spans:  # a distance the drawing shows: a link's length, between two centres
        want = ev.val(pname) * lay.scale
        centres = [sh.centre for sh in lay.shapes.values()]
        pairs = [(a, b) for n, j, a, b in lay.segments] + [
            (a, b) for k, a in enumerate(centres) for b in centres[k + 1 :]
        ]
        spans = [(a, b, pname) for a, b in pairs
                 if want > 6 and abs(math.dist(a, b) - want) < 1e-6 * max(want, 1.0)]  # fmt: skip
        spans += _link_spans(lay, model, want, pname)
    if not spans:
        return False
    same = [s for s in spans if _same(s[2], pname)]
    spans = same or [s for s in spans if pretty_expr(s[2]) is not None]
    if not spans:
        return False
    a, b, expr = spans[0]
    u = unit(a, b)
    v = (u[1], -u[0])
    if v[1] > 0 or (abs(v[1]) < 1e-9 and v[0] < 0):
        v = (-v[0], -v[1])
    off = 12.0
    pa, pb = add(a, v, off), add(b, v, off)
    svg = (line(add(a, v, 3), add(a, v, off + 4), 0.6) + line(add(b, v, 3), add(b, v, off + 4), 0.6)
            + line(add(pa, u, 6), add(pb, u, -6), 0.8) + head(pa, (-u[0], -u[1]), 6.0)
            + head(pb, u, 6.0))  # fmt: skip
    cv.add("dimension", pname, svg, [(pa, pb)])
    if pname in lay.shapes:
        return True  # the rod's own label ("AB") names its length
    text = pretty(pname) if _same(expr, pname) else pretty_expr(expr) or pname
    marks.put(4, _Label(((pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2), text, pname, dist=4,
                        prefer=v))  # fmt: skip
    return True


def _position(cv: Canvas, lay: Layout, model: Model, pname: str, marks: _Marks) -> bool:
    """Dimension a body's drawn position that ``pname`` gives: from the level (or plumb line)
    of the frame's origin to the body's centre."""
    for c in model.scene.connections:
        for axis in ("y", "x"):
            expr = getattr(c, axis, None)
            body = getattr(c, "body", None)
            if expr is None or body is None or not _uses(expr, pname):
                continue
            size = lay.ev.val(expr) * lay.scale
            if abs(size) < 8 or pretty_expr(expr) is None:
                continue
            end = lay.shapes[body].centre
            o = lay.px((0.0, 0.0))
            if axis == "y":
                start = (end[0], o[1])
                v = (1.0, 0.0)
            else:
                start = (o[0], end[1])
                v = (0.0, -1.0)
            off = 22.0
            pa, pb = add(start, v, off), add(end, v, off)
            u = unit(pa, pb)
            body_svg = (line(start, add(pa, v, 4), 0.6, "2 2") + line(end, add(pb, v, 4), 0.6)
                        + line(add(pa, u, 6), add(pb, u, -6), 0.8) + head(pa, (-u[0], -u[1]), 6.0)
                        + head(pb, u, 6.0))  # fmt: skip
            cv.add("dimension", pname, body_svg, [(pa, pb)])
            text = (pretty_expr(expr) or pname).lstrip("-")
            marks.put(4, _Label(((pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2), text, pname, dist=4,
                                prefer=v))  # fmt: skip
            return True
    return False


def _link_spans(lay: Layout, model: Model, want: float, pname: str) -> list[tuple[Pt, Pt, object]]:
    """Return thread segments between two centres (a link) of length ``want`` (px)."""
    out: list[tuple[Pt, Pt, object]] = []
    for c in model.scene.connections:
        if isinstance(c, Thread):
            for s in c.segments:
                if s.a.body and s.b.body and s.a.radius is None and s.b.radius is None:
                    a, b = lay.shapes[s.a.body].centre, lay.shapes[s.b.body].centre
                    if want > 6 and abs(math.dist(a, b) - want) < 1e-6 * max(want, 1.0):
                        out.append((a, b, pname))
    return out


def _angle(cv: Canvas, lay: Layout, model: Model, pname: str, marks: _Marks) -> bool:
    """Draw an angle given as an arc from its reference direction at the point it turns: a
    direction ``a0 ± α`` (degrees) is marked from the ray a0, a point at (l cos α, l sin α)
    from the level through the origin."""
    ev, sym = lay.ev, model.symbols
    cases: list[tuple[Pt, object]] = []
    for c in model.scene.connections:
        if isinstance(c, CrankSlider) and _uses(c.pin_angle, pname):
            cases.append((lay.shapes[c.crank].centre, c.pin_angle))
        if isinstance(c, (CrankSlider, Slides, Rolls)) and _uses(c.angle, pname):
            body = c.slider if isinstance(c, CrankSlider) else c.body
            cases.append((lay.shapes[body].centre, c.angle))
        if isinstance(c, Carried) and _uses(c.angle, pname):
            cases.append((lay.shapes[c.carrier].centre, c.angle))
        if isinstance(c, Thread):
            for j, s in enumerate(c.segments):
                if _uses(s.angle, pname):
                    seg = next(x for x in lay.segments if x[0] == c.name and x[1] == j)
                    cases.append((seg[2], s.angle))
    for f in model.scene.forces:
        for key in ("angle", "at"):
            val = getattr(f, key, None)
            if val is not None and _uses(val, pname):
                cases.append((lay.shapes[f.body].centre, val))
    found: list[tuple[Pt, float, float]] = []  # where, reference and direction (rad, ccw)
    for at, expr in cases[:1]:
        full = angle(expr, sym, "figure")  # type: ignore[arg-type]
        k = sp.diff(full, sym[pname])
        found.append((at, ev(full - k * sym[pname]), ev(full)))
    for c in model.scene.connections if not found else ():
        x, y = getattr(c, "x", None), getattr(c, "y", None)
        if x is not None and y is not None and (_uses(x, pname) or _uses(y, pname)):
            px_, py_ = ev(value(x, sym, "figure")), ev(value(y, sym, "figure"))
            if math.hypot(px_, py_) > 1e-9:
                found.append((lay.px((0.0, 0.0)), 0.0, math.atan2(py_, px_)))
                break
    if not found:
        return False
    at, ref, a = found[0]
    s0, s1 = -ref, -a  # SVG angles are clockwise
    lo, hi = min(s0, s1), max(s0, s1)
    hub = max((sh.radius for sh in lay.shapes.values()
               if sh.kind == "circle" and math.dist(sh.centre, at) < 1.0), default=0.0)  # fmt: skip
    r = 26.0 if hub == 0.0 or hub > 60 else hub + 14.0
    ray = add(at, (math.cos(s0), math.sin(s0)), r + 16)
    body = line(at, ray, 0.7, "3 3") + arc(at, r, lo, hi, 1.0)
    body += line(at, add(at, (math.cos(s1), math.sin(s1)), r + 6), 0.7)
    cv.add("angle", pname, body, [(at, ray), *arc_points(at, r, lo, hi, 4)])
    mid = (lo + hi) / 2
    marks.put(3, _Label(add(at, (math.cos(mid), math.sin(mid)), r + 2), pretty(pname), pname,
                        dist=4, prefer=(math.cos(mid), math.sin(mid))))  # fmt: skip
    return True


# --------------------------------------------------------------------------- points


def _points(cv: Canvas, lay: Layout, model: Model, text: str, marks: _Marks) -> None:
    """Label the points the text names at the place the scene gives them."""
    scene, shapes = model.scene, lay.shapes
    fixed: list[tuple[str, Pt]] = []
    named = [shapes[n].centre for n in shapes if re.fullmatch(r"O\d*", n)]
    for c in scene.connections:
        if isinstance(c, Fixed):
            p = shapes[c.body].centre
            if all(math.dist(p, f) > 1.0 for _, f in fixed):
                fixed.append((c.body, p))
    # "O" is a fixed centre no body "O1", "O2" stands at (those name their own)
    fixed = [f for f in fixed if f[0] == "O"
             or all(math.dist(f[1], p) > 1.0 for p in named)] or fixed  # fmt: skip
    cranks = [c for c in scene.connections if isinstance(c, CrankSlider)]
    letters = [x for x in named_points(text) if x not in shapes]  # a body's label names it
    placed: dict[str, Pt] = {x: shapes[x].centre for x in named_points(text) if x in shapes}
    for letter in letters:
        at = _where(letter, lay, scene, fixed, cranks)
        if at is not None:
            placed[letter] = at
    for letter, at in _said(text, lay, model).items():
        if letter in letters:
            placed.setdefault(letter, at)
    pairs = named_pairs(text)
    pairs += [(x, y) for n in shapes for x, y in named_pairs(n) if shapes[n].kind == "rod"]
    for _ in range(3):  # "OA" with O placed: A is the other end of a bar from O
        for x, y in pairs:
            for known, other in ((x, y), (y, x)):
                if known in placed and other in letters and other not in placed:
                    end = _other_end(lay, placed[known], cv)
                    if end is not None:
                        placed[other] = end
    for letter in letters:
        if letter not in placed:
            marks.unplaced.append(letter)
            continue
        at = placed[letter]
        if not any(math.dist(at, sh.centre) < 0.5 for sh in shapes.values()):
            cv.add("label", letter, circle(at, 2.0, 'fill="black" stroke="none"'))
        marks.put(5, _Label(at, pretty(letter), letter, dist=5))


def _said(text: str, lay: Layout, model: Model) -> dict[str, Pt]:
    """Return the points the text puts on a spring, a force or a rod's middle: "a spring
    attached at the point C", "the force P at the end D", "the midpoint D of the rocker"."""
    out: dict[str, Pt] = {}
    loc = (r"\s+(?:(?:the|its)\s+)?(?:(?:upper|lower|top|bottom|free|left|right|far)\s+)?"
           r"(?:point\s+|end\s+|pin\s+)?([ABCDEK]\d?)\b")  # fmt: skip
    springs = [f for f in model.scene.forces if isinstance(f, Spring) and f.drawn]
    m = re.search(r"spring\b[^.;]{0,40}?\b(?:at|to|joins|holds|pulls|pushes|on)" + loc, text)
    if m and lay.springs:
        out[m.group(1)] = lay.springs[0][0]
    for a, _b, _wall, _c, name in lay.springs:  # a spring named after its point
        out.setdefault(name, a)
    for p, _q, name, _t in lay.arrows:
        m = re.search(rf"\b{re.escape(name)}\b[^.;]{{0,30}}?\bat" + loc, text)
        if m:
            out.setdefault(m.group(1), p)
    for m in re.finditer(r"\b(?:centre|center|axle|axis)\s+([ABCDEK]\d?)\s+of\s+(?:the\s+)?"
                         r"(?:[a-z]+\s+){0,2}(\w+)\b", text):  # fmt: skip
        if m.group(2) in lay.shapes:
            out.setdefault(m.group(1), lay.shapes[m.group(2)].centre)
    m = re.search(r"\bmidpoint\s+([ABCDEK]\d?)\b", text)
    if m:
        rods = [sh for n, sh in lay.shapes.items() if sh.kind == "rod" and sh.ends
                and m.group(1) not in n and len(named_pairs(n)) == 1]  # fmt: skip
        if rods:
            out.setdefault(m.group(1), rods[0].centre)
    del springs
    return out


def _other_end(lay: Layout, p: Pt, cv: Canvas) -> Pt | None:
    """Return the far end of the longest bar (a rod, arm, crank or link) with an end at p."""
    sticks: list[tuple[Pt, Pt]] = []
    for sh in lay.shapes.values():
        if sh.kind == "rod" and sh.ends:
            sticks.append(sh.ends)
        elif sh.kind == "arm":
            sticks += [(sh.centre, a) for a in sh.arms]
    sticks += cv.bars
    best = None
    for a, b in sticks:
        for u, v in ((a, b), (b, a)):
            longer = best is None or math.dist(u, v) > math.dist(*best)
            if math.dist(u, p) < 1.0 and math.dist(u, v) > 2.0 and longer:
                best = (u, v)
    return best[1] if best else None


def _where(letter: str, lay: Layout, scene: object, fixed: list[tuple[str, Pt]],
           cranks: list[CrankSlider]) -> Pt | None:  # fmt: skip
    shapes = lay.shapes
    if letter in shapes and shapes[letter].kind != "rod":
        return shapes[letter].centre
    idx = letter[1:]
    if letter[0] == "O":
        if idx and idx in dict(fixed):
            return dict(fixed)[idx]
        k = int(idx) if idx else 0
        return fixed[k][1] if k < len(fixed) else None
    if letter[0] == "C" and idx in shapes:
        return shapes[idx].centre
    for name, sh in shapes.items():  # a rod named by its ends: "AB"
        if sh.kind == "rod" and sh.ends and len(name) == 2 and letter in name:
            return sh.ends[name.index(letter)]
    for c in lay.ev.model.scene.connections:  # a link named by its ends: "link BC", "A-B"
        if isinstance(c, Thread):
            for token in re.findall(r"\b([ABCDEKO]\d?-?[ABCDEKO]\d?)\b", c.name):
                parts = re.findall(r"[ABCDEKO]\d?", token)
                if letter in parts:
                    first = parts.index(letter) == 0
                    end = c.segments[0].a if first else c.segments[-1].b
                    segs = [x for x in lay.segments if x[0] == c.name]
                    if end.body is not None and end.radius is None:
                        return shapes[end.body].centre
                    if end.body is not None and segs:
                        return segs[0][2] if first else segs[-1][3]
    if cranks and letter == "A":
        return lay.pins[0]
    if cranks and letter == "B":
        return shapes[cranks[0].slider].centre
    if letter == "K" and lay.springs:
        return lay.springs[0][0]
    if letter == "A":
        for p, _q, _n, _t in lay.arrows:
            if all(math.dist(p, sh.centre) > 1 for sh in shapes.values()):
                return p
    del scene
    return None
