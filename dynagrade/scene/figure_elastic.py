"""Draw the threads (their anchors) and the springs: a linear spring as a zigzag (its wall), a
torsion spring as a spiral at its body's axle anchored to the frame (or to its ``to`` body)."""

from __future__ import annotations

import itertools
import math

from dynagrade.scene.figure import Layout, Pt, _edge, _math
from dynagrade.scene.figure_marks import DIRS8, Label, Marks, free_dir
from dynagrade.scene.figure_svg import Canvas, add, circle, hatch, line, pretty, pts, unit, zigzag
from dynagrade.scene.forces import TorsionSpring
from dynagrade.scene.model import Model

TURNS = 2.25  # turns of a drawn spiral spring


def draw_threads(cv: Canvas, lay: Layout, model: Model) -> None:
    for name, j, a, b in lay.segments:
        cv.add("thread", f"{name}#{j}", line(a, b, 1.2), [(a, b)])
    for p, d in lay.anchors:
        across = (d[1] * 12, -d[0] * 12)
        p0, p1 = add(p, across, -1), add(p, across)
        cv.add("support", "anchor", hatch(p0, p1, d), [(p0, p1), (add(p0, d, 6), add(p1, d, 6))])
    del model


def draw_springs(cv: Canvas, lay: Layout, marks: Marks) -> None:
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
        marks.put(2, Label(mid, pretty(text), text, dist=9, prefer=(-u[1], u[0])))
    for f in lay.ev.model.scene.forces:
        if isinstance(f, TorsionSpring):
            _spiral(cv, lay, f, marks)


def _spiral(cv: Canvas, lay: Layout, f: TorsionSpring, marks: Marks) -> None:
    """Draw a torsion spring: an Archimedean spiral about the body's centre (on a large wheel's
    face, around a small one), its outer end led out to the frame's hatched anchor (or to the
    body ``to``)::

           @  ))  ─┤///    inner end at the axle, outer end r_s, then out to the anchor
    """
    sh = lay.shapes[f.body]
    c = sh.centre
    rim = sh.radius if sh.kind == "circle" else 0.0
    if rim >= 34.0:  # on the wheel's face, from the axle dot out
        r0, rs = 2.7, min(0.45 * rim, 18.0)
    else:  # around the hub or a small wheel
        r0 = rim + 0.5 if rim else 2.7
        rs = r0 + 11.0
    other = lay.shapes.get(f.to) if f.to is not None else None
    reach = max(rim, rs) + 12.0
    if other is not None and math.dist(other.centre, c) > reach:
        end = (
            _edge(other, other.centre, c)
            if other.kind != "circle"
            else add(other.centre, unit(other.centre, c), other.radius)
        )
        d = unit(c, end)
    else:
        d = free_dir(cv, c, max(rim, rs), lay.shapes, dirs=DIRS8, reach=18.0)
        end = add(c, d, reach)
    sweep = TURNS * 2 * math.pi
    start = math.atan2(d[1], d[0]) - sweep
    steps = int(TURNS * 24)
    ps: list[Pt] = []
    for k in range(steps + 1):
        t = k / steps
        a, r = start + sweep * t, r0 + (rs - r0) * t
        ps.append(add(c, (math.cos(a), math.sin(a)), r))
    ps.append(end)
    cv.add("spring", f.name, f'<polyline points="{pts(*ps)}" stroke-width="1.1"/>',
           list(itertools.pairwise(ps)))  # fmt: skip
    if other is None:  # the frame
        v = (-d[1], d[0])
        p0, p1 = add(end, v, -9), add(end, v, 9)
        cv.add("support", f"frame-{f.name}", hatch(p0, p1, d),
               [(p0, p1), (add(p0, d, 6), add(p1, d, 6))])  # fmt: skip
    elif math.dist(other.centre, c) <= reach:  # a coaxial body: a pin of it holds the end
        cv.add("body", f.to or "", circle(end, 2.5, 'fill="black" stroke="none"'))
    text = _math(f.c)
    marks.put(2, Label(add(c, d, rs), pretty(text), text, dist=8, prefer=(d[1], -d[0])))
