"""Draw what holds the bodies: hatched surfaces with their angles, the bearings of fixed axles
and the hinges of pivots (a body on a ``circle``)."""

from __future__ import annotations

import math

from dynagrade.scene.connections import Circle, Fixed
from dynagrade.scene.figure import Layout, Pt
from dynagrade.scene.figure_bodies import still_wheels
from dynagrade.scene.figure_marks import DIRS8, Label, Marks, free_dir
from dynagrade.scene.figure_svg import (
    Canvas,
    add,
    arc,
    circle,
    hatch,
    line,
    polygon,
    seg_dist,
    unit,
)
from dynagrade.scene.model import Model

BEARING_DIRS = [d for d in DIRS8 if 0.0 in d] + [d for d in DIRS8 if 0.0 not in d]
"""Below, beside, above, then the diagonals (SVG, y down)."""


def draw_surfaces(cv: Canvas, lay: Layout) -> None:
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


def draw_inclines(cv: Canvas, lay: Layout, marks: Marks) -> None:
    """Mark the angle of every inclined surface; drawn after the bodies, since the arc of a
    face carried by a body (the tube on the cart of 8.6 v4) lies on that body."""
    for s in lay.surfaces:
        if s.label:
            _incline(cv, s, marks)


def _incline(cv: Canvas, s: object, marks: Marks) -> None:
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
    marks.put(3, Label(add(lo, (math.cos(mid), math.sin(mid)), r + 2), label, name, dist=6,
                        prefer=(math.cos(mid), math.sin(mid))))  # fmt: skip


def draw_bearings(cv: Canvas, lay: Layout, model: Model) -> None:
    """Draw each fixed axle as a bearing outside the largest wheel on it, linked to its centre,
    clear of the threads and springs drawn after it."""
    still = still_wheels(lay)
    ahead = Canvas(cv.width, cv.height, lines=[*cv.lines, *_later_lines(lay)])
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
            ahead.lines += [(apex, b1), (apex, b2), (b1, b2), *strut]
            continue
        r, dirs = _outside_ring(lay, c, r, bodies)
        d = free_dir(ahead, c, r, lay.shapes, dirs=dirs, reach=22.0)
        v = (-d[1], d[0])
        apex = add(c, d, r + 2 if r else 0.0)
        base = add(apex, d, 16)
        b1, b2 = add(base, v, -9), add(base, v, 9)
        body = polygon((apex, b1, b2), 'fill="none" stroke-width="1.2"')
        h1, h2 = add(b1, v, -4), add(b2, v, 4)
        body += hatch(h1, h2, d)
        strut = [(c, apex)] if r else []
        body += "".join(line(a, b, 1.6) for a, b in strut)
        drawn = [(apex, b1), (apex, b2), (b1, b2), (h1, h2), (add(h1, d, 6), add(h2, d, 6)),
                 *strut]  # fmt: skip
        cv.add("support", "axle-" + "-".join(bodies), body, drawn)
        ahead.lines += drawn
    for conn in model.scene.connections:
        if isinstance(conn, Circle):
            _hinge(cv, ahead, lay, conn.body)


def _later_lines(lay: Layout) -> list[tuple[Pt, Pt]]:
    """Return the threads and springs (px) as straight lines: drawn later, kept clear now."""
    return [(a, b) for _, _, a, b in lay.segments] + [(a, b) for a, b, *_ in lay.springs]


def _outside_ring(lay: Layout, c: Pt, r: float, bodies: list[str]) -> tuple[float, list[Pt]]:
    """Return how far out a bearing stands and the directions to try, level and plumb first (a
    bearing drawn on a slant reads as a strut).  An axle inside a fixed ring (a planetary gear)
    is borne outside the ring, past its ticks, along a way that crosses no other wheel."""
    rings = [lay.shapes[n].radius for n in still_wheels(lay)
             if math.dist(lay.shapes[n].centre, c) + r < lay.shapes[n].radius]  # fmt: skip
    if not rings:
        return r, BEARING_DIRS
    ring = min(rings)
    others = [sh for n, sh in lay.shapes.items()
              if n not in bodies and sh.kind == "circle" and sh.radius < ring]  # fmt: skip
    clear = [d for d in BEARING_DIRS
             if all(seg_dist(o.centre, add(c, d, r), add(c, d, ring)) > o.radius + 3
                    for o in others)]  # fmt: skip
    return ring + 7.0, clear or BEARING_DIRS


def _hinge(cv: Canvas, ahead: Canvas, lay: Layout, body: str) -> None:
    r"""Draw the fixed pivot of a body on a circle: a hinge on a hatched base, away from the
    body where there is room::

        ////
         /\
          o  pivot
          |  radius
        [bob]
    """
    c = lay.px(lay.world.pivots[body])
    away = unit(lay.shapes[body].centre, c)
    d = free_dir(ahead, c, 4.0, lay.shapes, dirs=[away, *BEARING_DIRS], reach=22.0)
    v = (-d[1], d[0])
    base = add(c, d, 16)
    b1, b2 = add(base, v, -9), add(base, v, 9)
    h1, h2 = add(b1, v, -4), add(b2, v, 4)
    svg = polygon((c, b1, b2), 'fill="none" stroke-width="1.2"') + hatch(h1, h2, d)
    svg += circle(c, 3.0, 'fill="white" stroke-width="1.2"')
    cv.add("support", f"pivot-{body}", svg,
           [(c, b1), (c, b2), (b1, b2), (h1, h2), (add(h1, d, 6), add(h2, d, 6))])  # fmt: skip
