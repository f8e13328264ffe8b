"""Draw forces, brake shoes, couples and the generalized coordinates' arrows (a travel beside
its body, a turn about its axle or, for a body on a circle, about the pivot)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from dynagrade.scene.connections import Circle, Rolls, Slides
from dynagrade.scene.figure import BOX, Layout, Pt, Shape
from dynagrade.scene.figure_marks import Label, Marks, room
from dynagrade.scene.figure_svg import (
    Canvas,
    add,
    arc,
    arc_points,
    arrow,
    polygon,
    pretty,
    seg_dist,
    unit,
)
from dynagrade.scene.model import Model


def draw_forces(cv: Canvas, lay: Layout, marks: Marks) -> None:
    for rim, n, name, text in lay.brakes:
        t = (-n[1], n[0])
        corners = [add(add(rim, t, a), n, b) for a, b in ((-12, 0), (12, 0), (12, 8), (-12, 8))]
        cv.add("support", "shoe", polygon(corners, 'fill="lightgray" stroke-width="1.2"'),
               list(zip(corners, [*corners[1:], corners[0]], strict=True)))  # fmt: skip
        tail, tip = add(rim, n, 56), add(rim, n, 9)
        cv.add("force", name, arrow(tail, tip), [(tail, tip)])
        marks.put(1, Label(tail, text, name, dist=4, prefer=n))
    for p, q, name, text in lay.arrows:
        cv.add("force", name, arrow(p, q), [(p, q)])
        marks.put(1, Label(q, text, name, dist=5, prefer=unit(p, q)))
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
        marks.couples.append((c, mid))
        marks.put(1, Label(add(c, (math.cos(mid), math.sin(mid)), r + 2), text, name, dist=4,
                            prefer=(math.cos(mid), math.sin(mid))))  # fmt: skip


def draw_coordinates(cv: Canvas, lay: Layout, model: Model, marks: Marks) -> None:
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
                sides.sort(key=lambda v: -room(cv, add(sh.centre, v, half + 16), lay.shapes))
            v = sides[0]
            p0 = add(add(sh.centre, v, half + 14), u, -16)
            p1 = add(p0, u, 36)
            cv.add("coordinate", coord, arrow(p0, p1, 1.2), [(p0, p1)])
            marks.put(1, Label(p1, pretty(coord), coord, dist=4, prefer=u))
        elif isinstance(src, Circle):  # the radius's turn: from the drawn radius, about the pivot
            c = lay.px(lay.world.pivots[src.body])
            r = min(max(0.45 * math.dist(c, sh.centre), 24.0), 60.0)
            a0 = math.atan2(sh.centre[1] - c[1], sh.centre[0] - c[0])
            a1 = a0 - 0.7  # counter-clockwise as seen: SVG angle decreasing
            cv.add("coordinate", coord, arc(c, r, a0, a1, 1.1, tip=True), arc_points(c, r, a0, a1))
            tip = add(c, (math.cos(a1), math.sin(a1)), r)
            marks.put(1, Label(tip, pretty(coord), coord, dist=4,
                               prefer=(math.cos(a1), math.sin(a1))))  # fmt: skip
        else:
            r = max(sh.radius if sh.kind == "circle" else 0.0, 12.0) + 22
            taken = [m for at, m in marks.couples if math.dist(at, sh.centre) < 1.0]
            mid = _free_arc(cv, sh.centre, r, lay.shapes, taken)
            a0, a1 = mid + 0.6, mid - 0.6  # counter-clockwise as seen: SVG angle decreasing
            cv.add("coordinate", coord, arc(sh.centre, r, a0, a1, 1.1, tip=True),
                   arc_points(sh.centre, r, a0, a1))  # fmt: skip
            tip = add(sh.centre, (math.cos(a1), math.sin(a1)), r)
            marks.put(1, Label(tip, pretty(coord), coord, dist=4,
                                prefer=(math.cos(a1), math.sin(a1))))  # fmt: skip


def _free_arc(cv: Canvas, c: Pt, r: float, shapes: Mapping[str, Shape],
              taken: Sequence[float] = ()) -> float:  # fmt: skip
    """Return the middle (SVG angle) of the arc of radius r about c that comes least near the
    drawn lines and other wheels, and off the side of a couple's arc about c (``taken``, their
    middles): a turn drawn alongside its couple, 11 px apart, reads as one crowded double arc."""
    best = None
    options = [math.radians(d) for d in (-60, -120, 60, 120, -30, -150, 30, 150, -90, 90)]
    apart = [m for m in options
             if all(abs((m - t + math.pi) % (2 * math.pi) - math.pi) > 1.6 for t in taken)]  # fmt: skip
    for mid in apart or options:
        segs = arc_points(c, r, mid - 0.6, mid + 0.6)
        trouble = sum(1 for s in segs for o in cv.lines if seg_dist(s[0], *o) < 12)
        trouble += sum(1 for sh in shapes.values() if sh.kind == "circle" and sh.centre != c
                       for s in segs if math.dist(s[0], sh.centre) < sh.radius + 3)  # fmt: skip
        if best is None or trouble < best[0]:
            best = (trouble, mid)
    assert best is not None
    return best[1]
