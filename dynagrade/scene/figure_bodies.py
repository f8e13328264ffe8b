"""Draw the bodies: wheels, boxes, hulls (a cart on wheels, a toothed rack), rods, arms, bars,
a screw's threaded shaft, a pendulum's radius, and the bodies' numbers."""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence

from dynagrade.scene.connections import (
    Attached,
    Carried,
    Circle,
    CrankSlider,
    Fixed,
    Screw,
    Slides,
)
from dynagrade.scene.figure import BOX, Layout, Pt, Shape, _edge
from dynagrade.scene.figure_marks import Label, Marks, area, circle_lines, outline_lines
from dynagrade.scene.figure_names import POINT
from dynagrade.scene.figure_svg import Canvas, add, circle, line, n2, polygon, pretty, pts, unit


def draw_bodies(cv: Canvas, lay: Layout, names: Mapping[str, str], marks: Marks,
            links: Sequence[tuple[str, Pt, Pt]], kinds: Mapping[str, str | None],
            aliases: Mapping[str, str]) -> None:  # fmt: skip
    """Draw every body, largest filled first, and queue its label (``aliases``: the bodies the
    text calls by their points, see :func:`~.figure_names.sheet_names`)."""
    filled = sorted((n for n, sh in lay.shapes.items() if area(sh) > 0),
                    key=lambda n: -area(lay.shapes[n]))  # fmt: skip
    still = still_wheels(lay)
    # under the wheel and the nut: the shaft runs out of the one into the other
    _screws(cv, lay, marks)
    for name in filled:
        sh = lay.shapes[name]
        if sh.kind == "circle":
            body = circle(sh.centre, sh.radius, 'fill="white" stroke-width="1.5"')
            if name in still:  # a fixed ring or drum: a thick rim
                body = circle(sh.centre, sh.radius, 'fill="white" stroke-width="3"')
            if sh.inner:
                body += circle(sh.centre, sh.inner, 'fill="none" stroke-width="1"')
            cv.add("body", name, body, outline_lines(sh))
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
                   outline_lines(sh))  # fmt: skip
        else:  # a hull: a plate, a cart (on wheels), a prism
            body = polygon(sh.poly, 'fill="white" stroke-width="1.5"')
            edges = outline_lines(sh)
            if sh.teeth:  # a rack: its teeth up to the pitch line
                body += f'<polyline points="{pts(*sh.teeth)}" stroke-width="1.1"/>'
                edges += list(zip(sh.teeth, sh.teeth[1:], strict=False))
            if kinds.get(name) == "cart":
                wheels = _cart_wheels(sh, lay, name)
                body += "".join(circle(c, 4.5, 'fill="white" stroke-width="1.2"') for c in wheels)
                edges += [seg for c in wheels for seg in circle_lines(c, 4.5)]
            cv.add("body", name, body, edges)
    for c in lay.ev.model.scene.connections:  # a body on a circle: its radius from the pivot
        if isinstance(c, Circle):
            sh = lay.shapes[c.body]
            pivot = lay.px(lay.world.pivots[c.body])
            end = _edge(sh, sh.centre, pivot) if sh.kind in ("box", "hull") else sh.centre
            if math.dist(pivot, end) > 1.0:
                cv.add("body", c.body, line(pivot, end, 1.6), [(pivot, end)])
                cv.bars.append((pivot, sh.centre))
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
                   circle_lines(sh.centre, 4.0))  # fmt: skip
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
                   outline_lines(sh))  # fmt: skip
        elif sh.kind == "thread" and sh.ends:
            cv.add("body", name, line(*sh.ends, 3.0, color="#555"), [sh.ends])
    crank_bodies = [c.crank for c in lay.ev.model.scene.connections
                    if isinstance(c, CrankSlider)]  # fmt: skip
    for name, sh in lay.shapes.items():
        text = pretty(names[name]) if POINT.match(names[name]) else names[name]
        if name in aliases:  # "the crank OA": named along its arm, as the sheet names it
            _crank_label(lay, name, aliases[name], crank_bodies, bars, marks)
            continue
        if sh.kind == "circle":
            inside = sh.radius >= 20 and (not sh.inner or sh.radius - sh.inner > 14)
            if inside:
                marks.put(0, Label(sh.centre, text, name, dist=max(6.0, 0.42 * sh.radius - 6)))
            else:
                marks.put(0, Label(sh.centre, text, name, dist=sh.radius + 3))
        elif sh.kind == "box":  # inside a level box; beside a tilted one (it would cross it)
            level = abs(math.sin(math.radians(sh.tilt))) < 0.2
            marks.put(0, Label(sh.centre, text, name, fixed=level, dist=BOX[0] / 2 + 3))
        elif sh.kind == "hull":
            cx = sum(p[0] for p in sh.poly) / len(sh.poly)
            cy = sum(p[1] for p in sh.poly) / len(sh.poly)
            marks.put(0, Label((cx, cy), text, name, fixed=True, dist=6))
        else:
            a, b = sh.ends or (sh.centre, sh.centre)
            if sh.kind == "arm":
                a, b = sh.centre, sh.arms[0]
            mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
            u = unit(a, b)
            marks.put(0, Label(mid, text, name, dist=6, prefer=(-u[1], u[0])))


def _crank_label(lay: Layout, name: str, alias: str, cranks: Sequence[str],
                 bars: Sequence[tuple[str, Pt, Pt]], marks: Marks) -> None:  # fmt: skip
    """Queue the label of a crank the text calls ``alias`` ("OA") in the middle of its arm: to
    its crank pin, or along its first bar; nothing where a rod of that name is drawn."""
    if alias in lay.shapes:
        return  # the arm is a body of its own, labelled OA
    sh = lay.shapes[name]
    arms = [lay.pins[k] for k, c in enumerate(cranks) if c == name]
    arms += [b if math.dist(a, sh.centre) < 1.0 else a for n, a, b in bars if n == name]
    pin = arms[0] if arms else sh.centre
    u = unit(sh.centre, pin) if arms else (1.0, 0.0)
    mid = ((sh.centre[0] + pin[0]) / 2, (sh.centre[1] + pin[1]) / 2)
    marks.put(0, Label(mid, pretty(alias), alias, dist=6 if arms else sh.radius + 3,
                       prefer=(-u[1], u[0])))  # fmt: skip
    marks.named.add(alias)


def _screws(cv: Canvas, lay: Layout, marks: Marks) -> None:
    """Draw each screw as a threaded shaft along its axis from the turning body's centre through
    the nut and a little beyond (the nut's box is drawn over it), its lead named beside it::

        ( ● )=/=/=/=/=[nut]=/=
                 p
    """
    for c in lay.ev.model.scene.connections:
        if not isinstance(c, Screw):
            continue
        screw, nut = lay.shapes[c.turns], lay.shapes[c.body].centre
        e = lay.ev.unit(c.angle)
        u = (e[0], -e[1])
        t = (nut[0] - screw.centre[0]) * u[0] + (nut[1] - screw.centre[1]) * u[1]
        u = (u[0], u[1]) if t >= 0 else (-u[0], -u[1])
        rim = screw.radius if screw.kind == "circle" else 0.0
        a = add(screw.centre, u, rim)  # out of the wheel's rim (or the hub's centre)
        length = max(abs(t) - rim, 0.0) + BOX[0]
        v = (-u[1], u[0])
        sides = [(add(a, v, k), add(add(a, u, length), v, k)) for k in (-3.5, 3.5)]
        ticks = [(add(add(a, u, x), v, -3.5), add(add(a, u, x + 3.0), v, 3.5))
                 for x in (5.0 * k for k in range(int((length - 3.0) / 5.0) + 1))]  # fmt: skip
        d = " ".join(f"M {pts(p)} L {pts(q)}" for p, q in sides + ticks)
        body = f'<path d="{d}" stroke-width="1"/>'
        cv.add("body", c.turns, body, sides + ticks)
        lead = re.fullmatch(r"\s*-?\s*([A-Za-z_]\w*)\s*", str(c.pitch))  # p, or -p left-handed
        if lead is not None and lead[1] in lay.ev.model.scene.parameters:
            mid = add(a, u, max(abs(t) - rim, 0.0) / 2)
            marks.put(3, Label(mid, pretty(lead[1]), lead[1], dist=8, prefer=v))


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


def still_wheels(lay: Layout) -> set[str]:
    """Return the wheels fixed without turning (a ring gear, a fixed drum)."""
    return {c.body for c in lay.ev.model.scene.connections
            if isinstance(c, Fixed) and not c.rotates and lay.shapes[c.body].kind == "circle"}  # fmt: skip
