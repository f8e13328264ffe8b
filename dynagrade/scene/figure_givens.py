"""Mark every geometric given of the scene: a radius line, a dimension along a rod or arm, a
position, an angle arc."""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence

import sympy as sp

from dynagrade.scene.connections import Carried, Circle, CrankSlider, Gear, Rolls, Slides, Thread
from dynagrade.scene.expressions import angle, value
from dynagrade.scene.figure import Layout, Pt, _edge, _point
from dynagrade.scene.figure_marks import Label, Marks, room
from dynagrade.scene.figure_names import geometric_parameters
from dynagrade.scene.figure_svg import (
    Canvas,
    add,
    arc,
    arc_points,
    head,
    line,
    pretty,
    pretty_expr,
    unit,
)
from dynagrade.scene.forces import BrakeShoe
from dynagrade.scene.model import Model

ANGULAR = {"deg", "rad", "°"}
"""The units of a parameter :func:`_angle` marks as an arc."""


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


def draw_givens(cv: Canvas, lay: Layout, model: Model, values: Mapping[str, float],
            marks: Marks) -> None:  # fmt: skip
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
        if pname in marks.named:  # a crank's label names it ("OA"): at most a dimension line
            _length(cv, lay, model, pname, marks, True)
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
            marks: Marks, drawn: dict[str, list[float]], exact: bool,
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
    d = max(dirs, key=lambda d: min(room(cv, add(sh.centre, d, rr * k), {}) for k in (0.4, 0.8)))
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
    marks.put(4, Label(mid, text, pname, dist=5, prefer=(-d[1], d[0])))
    return True


def _length(cv: Canvas, lay: Layout, model: Model, pname: str, marks: Marks, exact: bool) -> bool:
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
        elif isinstance(c, Circle) and _uses(c.radius, pname):
            spans.append((lay.px(w.pivots[c.body]), lay.shapes[c.body].centre, c.radius))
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
    if pname in lay.shapes or pname in marks.named:
        return True  # the rod's own label ("AB"), or the crank's ("OA"), names its length
    text = pretty(pname) if _same(expr, pname) else pretty_expr(expr) or pname
    marks.put(4, Label(((pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2), text, pname, dist=4,
                        prefer=v))  # fmt: skip
    return True


def _position(cv: Canvas, lay: Layout, model: Model, pname: str, marks: Marks) -> bool:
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
            sh = lay.shapes[body]  # the extension line starts at a box's edge, clear of its number
            foot = _edge(sh, end, add(end, v, 100)) if sh.kind in ("box", "hull") else end
            body_svg = (line(start, add(pa, v, 4), 0.6, "2 2") + line(foot, add(pb, v, 4), 0.6)
                        + line(add(pa, u, 6), add(pb, u, -6), 0.8) + head(pa, (-u[0], -u[1]), 6.0)
                        + head(pb, u, 6.0))  # fmt: skip
            cv.add("dimension", pname, body_svg, [(pa, pb)])
            text = (pretty_expr(expr) or pname).lstrip("-")
            marks.put(4, Label(((pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2), text, pname, dist=4,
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


def _angle(cv: Canvas, lay: Layout, model: Model, pname: str, marks: Marks) -> bool:
    """Draw an angle given as an arc from its reference direction at the point it turns: a
    direction ``a0 ± α`` (degrees) is marked from the ray a0, a point at (l cos α, l sin α)
    from the level through the origin.  Only an angle (deg, rad): a length that places a
    point (r in x = r cos α) is no angle, and an arc labelled r reads as one."""
    if model.scene.parameters.get(pname, "").strip() not in ANGULAR:
        return False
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
        if isinstance(c, Circle) and _uses(c.angle, pname):
            cases.append((lay.px(lay.world.pivots[c.body]), c.angle))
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
    marks.put(3, Label(add(at, (math.cos(mid), math.sin(mid)), r + 2), pretty(pname), pname,
                        dist=4, prefer=(math.cos(mid), math.sin(mid))))  # fmt: skip
    return True
