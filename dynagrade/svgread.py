"""Read a figure SVG: its drawn elements in paint order, their geometry and label boxes.

The elements are what a browser paints (shapes and texts, ``defs`` and the like left out), each
with what it inherits: the nearest ``data-role`` / ``data-name``, the transform (only
``translate`` and ``rotate``, so lengths and font sizes stay px), the fill and opacity, the
font-size.  Geometry is in canvas px (y down), as shapely geometries: areas for
circle/ellipse/rect/polygon and closed paths, lines for line/polyline/open paths; curves are
flattened finely (chord error well under 0.05 px at figure sizes).  A label's box is the figure
contract's estimate: width 0.6 * font-size per character (a Greek letter or a subscript character
counts as one, a ``tspan`` at its own font-size), height font-size, baseline at y::

        x-w/2        x        x+w/2          (text-anchor="middle")
          +-------------------+   y - font-size
          |       v_A         |
          +-------------------+   y  (baseline)

shapely is imported inside the functions: the library's runtime does not need it.
"""

from __future__ import annotations

import itertools
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import Any

SVG_NS = "http://www.w3.org/2000/svg"
SHAPES = frozenset({"circle", "ellipse", "rect", "line", "polyline", "polygon", "path"})
DRAWN = SHAPES | {"text"}
HIDDEN = frozenset({"defs", "marker", "symbol", "clipPath", "mask", "pattern", "title", "desc"})
Matrix = tuple[float, float, float, float, float, float]  # a b c d e f, as SVG's matrix()
IDENTITY: Matrix = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
Pt = tuple[float, float]
NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


class FigureError(ValueError):
    """An attribute the checker cannot read (a malformed number, path or transform)."""


@dataclass(frozen=True)
class Drawn:
    """One drawn element in document order, with what it inherits from its ancestors."""

    element: ET.Element
    tag: str
    role: str | None
    name: str | None
    owner: ET.Element | None  # the nearest element carrying data-role (None: no role)
    matrix: Matrix
    fill: str
    opacity: float
    font_size: str | None
    index: int


# --------------------------------------------------------------------------- parsing


def local_name(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def attr_float(element: ET.Element, attr: str, default: float | None = None) -> float:
    raw = element.get(attr)
    if raw is None:
        if default is None:
            raise FigureError(f"<{local_name(element.tag)}> has no {attr}")
        return default
    m = re.fullmatch(rf"\s*({NUM})\s*(px)?\s*", raw)
    if not m:
        raise FigureError(f"<{local_name(element.tag)}> {attr}={raw!r}: expected a number (px)")
    return float(m[1])


def style_of(element: ET.Element, prop: str) -> str | None:
    """Return a presentation property: the style attribute wins over the attribute."""
    for decl in (element.get("style") or "").split(";"):
        key, _, value = decl.partition(":")
        if key.strip() == prop:
            return value.strip()
    return element.get(prop)


def _multiply(m: Matrix, n: Matrix) -> Matrix:
    """Return m * n (apply n first)."""
    a, b, c, d, e, f = m
    a2, b2, c2, d2, e2, f2 = n
    return (
        a * a2 + c * b2,
        b * a2 + d * b2,
        a * c2 + c * d2,
        b * c2 + d * d2,
        a * e2 + c * f2 + e,
        b * e2 + d * f2 + f,
    )


def parse_transform(text: str) -> Matrix:
    """Return the matrix of ``translate(tx[,ty])`` / ``rotate(deg[,cx,cy])`` lists; else raise."""
    m = IDENTITY
    rest = text.strip()
    for op, args in re.findall(r"(\w+)\s*\(([^)]*)\)", text):
        rest = rest.replace(f"{op}({args})", "", 1)
        nums = [float(x) for x in re.findall(NUM, args)]
        if op == "translate" and len(nums) in (1, 2):
            step: Matrix = (1.0, 0.0, 0.0, 1.0, nums[0], nums[1] if len(nums) == 2 else 0.0)
        elif op == "rotate" and len(nums) in (1, 3):
            t = math.radians(nums[0])
            cx, cy = (nums[1], nums[2]) if len(nums) == 3 else (0.0, 0.0)
            cs, sn = math.cos(t), math.sin(t)
            step = (cs, sn, -sn, cs, cx - cs * cx + sn * cy, cy - sn * cx - cs * cy)
        else:
            raise FigureError(
                f"transform {op}({args}): only translate(tx[,ty]) and rotate(a[,cx,cy]) are allowed"
            )
        m = _multiply(m, step)
    if rest.replace(",", "").strip():
        raise FigureError(f"transform {text!r}: cannot read {rest.strip()!r}")
    return m


def apply(m: Matrix, p: Pt) -> Pt:
    """Return the point p transformed by m."""
    a, b, c, d, e, f = m
    return a * p[0] + c * p[1] + e, b * p[0] + d * p[1] + f


def parse(svg: str) -> tuple[ET.Element | None, list[str]]:
    """Return the root element, or None and the well-formedness problem."""
    try:
        root = ET.fromstring(svg)
    except ET.ParseError as exc:
        return None, [f"not well-formed XML: {exc}"]
    if root.tag != f"{{{SVG_NS}}}svg":
        return None, [f"root element is {root.tag!r}, expected <svg> in the SVG namespace"]
    return root, []


def drawn(root: ET.Element) -> list[Drawn]:
    """Return the drawn elements (shapes and texts) in document (= paint) order."""
    out: list[Drawn] = []

    def walk(el: ET.Element, owner: ET.Element | None, m: Matrix, inherit: dict[str, Any]) -> None:
        tag = local_name(el.tag)
        if tag in HIDDEN:
            return
        if el.get("transform"):
            m = _multiply(m, parse_transform(el.get("transform", "")))
        if el.get("data-role") is not None:
            owner = el
        state = dict(inherit)
        for prop in ("fill", "font-size"):
            value = style_of(el, prop)
            if value is not None:
                state[prop] = value
        for prop in ("opacity", "fill-opacity"):
            value = style_of(el, prop)
            if value is not None:
                state["opacity"] *= float(value)
        if tag in DRAWN:
            role = owner.get("data-role") if owner is not None else None
            name = owner.get("data-name") if owner is not None else None
            out.append(
                Drawn(
                    el,
                    tag,
                    role,
                    name,
                    owner,
                    m,
                    state["fill"],
                    state["opacity"],
                    state["font-size"],
                    len(out),
                )
            )
        if tag == "text":
            return  # tspans are the text's runs, not drawn elements of their own
        for child in el:
            walk(child, owner, m, state)

    walk(root, None, IDENTITY, {"fill": "black", "opacity": 1.0, "font-size": None})
    return out


# --------------------------------------------------------------------------- geometry


def _arc_points(
    p0: Pt, rx: float, ry: float, phi: float, large: bool, sweep: bool, p1: Pt
) -> list[Pt]:
    """Return points along an SVG elliptical arc (endpoint parametrisation, SVG spec F.6.5)."""
    if rx == 0 or ry == 0 or p0 == p1:
        return [p1]
    rx, ry = abs(rx), abs(ry)
    cs, sn = math.cos(math.radians(phi)), math.sin(math.radians(phi))
    dx, dy = (p0[0] - p1[0]) / 2, (p0[1] - p1[1]) / 2
    x1, y1 = cs * dx + sn * dy, -sn * dx + cs * dy
    lam = (x1 / rx) ** 2 + (y1 / ry) ** 2
    if lam > 1:
        rx, ry = rx * math.sqrt(lam), ry * math.sqrt(lam)
    num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1
    den = rx * rx * y1 * y1 + ry * ry * x1 * x1
    k = math.sqrt(max(num, 0.0) / den) * (-1 if large == sweep else 1)
    cxp, cyp = k * rx * y1 / ry, -k * ry * x1 / rx
    cx = cs * cxp - sn * cyp + (p0[0] + p1[0]) / 2
    cy = sn * cxp + cs * cyp + (p0[1] + p1[1]) / 2
    t0 = math.atan2((y1 - cyp) / ry, (x1 - cxp) / rx)
    t1 = math.atan2((-y1 - cyp) / ry, (-x1 - cxp) / rx)
    dt = t1 - t0
    if sweep and dt < 0:
        dt += 2 * math.pi
    elif not sweep and dt > 0:
        dt -= 2 * math.pi
    n = max(8, int(abs(dt) * max(rx, ry) / 2) + 1)
    pts = []
    for i in range(1, n + 1):
        t = t0 + dt * i / n
        ex, ey = rx * math.cos(t), ry * math.sin(t)
        pts.append((cx + cs * ex - sn * ey, cy + sn * ex + cs * ey))
    pts[-1] = p1
    return pts


def _bezier(ctrl: list[Pt]) -> list[Pt]:
    """Return points along a quadratic or cubic Bézier (its first point excluded)."""
    length = sum(math.dist(p, q) for p, q in itertools.pairwise(ctrl))
    n = max(8, int(length / 2) + 1)
    out = []
    for i in range(1, n + 1):
        t = i / n
        pts = list(ctrl)
        while len(pts) > 1:  # de Casteljau
            pts = [
                ((1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1])
                for a, b in itertools.pairwise(pts)
            ]
        out.append(pts[0])
    return out


def path_subpaths(d: str) -> list[tuple[list[Pt], bool]]:
    """Return the flattened subpaths of a path's ``d`` as (points, closed)."""
    tokens = re.findall(rf"[MmLlHhVvCcSsQqTtAaZz]|{NUM}", d)
    subs: list[tuple[list[Pt], bool]] = []
    pts: list[Pt] = []
    cur: Pt = (0.0, 0.0)
    start: Pt = cur
    last_ctrl: Pt | None = None
    cmd = ""
    i = 0

    def nums(k: int) -> list[float]:
        nonlocal i
        vals = tokens[i : i + k]
        if len(vals) < k or any(re.fullmatch(NUM, v) is None for v in vals):
            raise FigureError(f"path d={d!r}: command {cmd} needs {k} numbers")
        i += k
        return [float(v) for v in vals]

    while i < len(tokens):
        if re.fullmatch("[A-Za-z]", tokens[i]):
            cmd = tokens[i]
            i += 1
        elif not cmd:
            raise FigureError(f"path d={d!r}: must start with a command")
        rel = cmd.islower()
        c = cmd.upper()
        ox, oy = cur if rel else (0.0, 0.0)
        ctrl: Pt | None = None
        if c == "Z":
            if pts:
                subs.append((pts, True))
            pts, cur = [], start
            cmd = ""
            continue
        if c == "M":
            x, y = nums(2)
            if len(pts) > 1:
                subs.append((pts, False))
            cur = start = (ox + x, oy + y)
            pts = [cur]
            cmd = "l" if rel else "L"  # further pairs are line-tos
            continue
        if not pts:
            pts = [cur]
        if c == "L":
            x, y = nums(2)
            new = [(ox + x, oy + y)]
        elif c == "H":
            (x,) = nums(1)
            new = [((ox + x), cur[1])]
        elif c == "V":
            (y,) = nums(1)
            new = [(cur[0], oy + y)]
        elif c in "QT":
            if c == "Q":
                x1, y1, x, y = nums(4)
                ctrl = (ox + x1, oy + y1)
            else:
                x, y = nums(2)
                ctrl = (2 * cur[0] - last_ctrl[0], 2 * cur[1] - last_ctrl[1]) if last_ctrl else cur
            new = _bezier([cur, ctrl, (ox + x, oy + y)])
        elif c in "CS":
            if c == "C":
                x1, y1, x2, y2, x, y = nums(6)
                first = (ox + x1, oy + y1)
            else:
                x2, y2, x, y = nums(4)
                first = (2 * cur[0] - last_ctrl[0], 2 * cur[1] - last_ctrl[1]) if last_ctrl else cur
            ctrl = (ox + x2, oy + y2)
            new = _bezier([cur, first, ctrl, (ox + x, oy + y)])
        elif c == "A":
            rx, ry, phi, large, sweep, x, y = nums(7)
            new = _arc_points(cur, rx, ry, phi, bool(large), bool(sweep), (ox + x, oy + y))
        else:
            raise FigureError(f"path d={d!r}: unknown command {cmd}")
        last_ctrl = ctrl
        pts += new
        cur = new[-1]
    if len(pts) > 1:
        subs.append((pts, False))
    return subs


def points_attr(element: ET.Element) -> list[Pt]:
    vals = [float(v) for v in re.findall(NUM, element.get("points", ""))]
    if len(vals) < 4 or len(vals) % 2:
        raise FigureError(
            f"<{local_name(element.tag)}> points={element.get('points')!r}: expected x,y pairs"
        )
    return list(zip(vals[::2], vals[1::2], strict=True))


def _circle_pts(cx: float, cy: float, rx: float, ry: float) -> list[Pt]:
    n = max(64, int(2 * math.pi * max(rx, ry) / 1.5))
    return [
        (cx + rx * math.cos(2 * math.pi * k / n), cy + ry * math.sin(2 * math.pi * k / n))
        for k in range(n)
    ]


def geometry(item: Drawn) -> Any:
    """Return the element's shapely geometry in canvas px (area or line), None for text."""
    from shapely.geometry import LineString, MultiLineString, Polygon
    from shapely.ops import unary_union

    el, tag = item.element, item.tag
    areas: list[list[Pt]] = []
    lines: list[list[Pt]] = []
    if tag == "circle":
        r = attr_float(el, "r")
        areas.append(_circle_pts(attr_float(el, "cx", 0.0), attr_float(el, "cy", 0.0), r, r))
    elif tag == "ellipse":
        areas.append(
            _circle_pts(
                attr_float(el, "cx", 0.0),
                attr_float(el, "cy", 0.0),
                attr_float(el, "rx"),
                attr_float(el, "ry"),
            )
        )
    elif tag == "rect":
        x, y, w, h = (
            attr_float(el, "x", 0.0),
            attr_float(el, "y", 0.0),
            attr_float(el, "width"),
            attr_float(el, "height"),
        )
        areas.append([(x, y), (x + w, y), (x + w, y + h), (x, y + h)])
    elif tag == "line":
        lines.append(
            [
                (attr_float(el, "x1", 0.0), attr_float(el, "y1", 0.0)),
                (attr_float(el, "x2", 0.0), attr_float(el, "y2", 0.0)),
            ]
        )
    elif tag == "polyline":
        lines.append(points_attr(el))
    elif tag == "polygon":
        areas.append(points_attr(el))
    elif tag == "path":
        for pts, closed in path_subpaths(el.get("d", "")):
            (areas if closed and len(pts) >= 3 else lines).append(pts)
    else:
        return None
    parts: list[Any] = []
    for ring in areas:
        poly = Polygon([apply(item.matrix, p) for p in ring])
        parts.append(poly if poly.is_valid else poly.buffer(0))
    if lines:
        parts.append(
            MultiLineString([LineString([apply(item.matrix, p) for p in ln]) for ln in lines])
        )
    return unary_union(parts) if len(parts) > 1 else parts[0]


def is_filled(item: Drawn) -> bool:
    """Return whether the element paints an opaque area (fill set and not none, full opacity)."""
    return (
        item.fill not in ("none", "transparent")
        and item.opacity >= 1.0
        and item.tag not in ("line", "polyline", "text")
    )


def outline(geom: Any) -> Any:
    """Return the drawn outline of a geometry: an area's boundary, a line itself."""
    return geom.boundary if geom.area > 0 else geom


# --------------------------------------------------------------------------- text boxes


def font_size(item: Drawn) -> float | None:
    """Return the text's font-size in px, or None when it has none (or not in px)."""
    raw = item.font_size
    m = re.fullmatch(rf"\s*({NUM})\s*(px)?\s*", raw or "")
    return float(m[1]) if m else None


def text_runs(item: Drawn) -> list[tuple[str, float]]:
    """Return the text's runs as (characters, font-size): its own text, then each tspan's."""
    size = font_size(item) or 16.0
    runs = [(item.element.text or "", size)]
    for span in item.element.iter():
        if span is item.element:
            continue
        own = style_of(span, "font-size")
        m = re.fullmatch(rf"\s*({NUM})\s*(px)?\s*", own or "")
        runs.append((span.text or "", float(m[1]) if m else size))
        runs.append((span.tail or "", size))
    return [(t.strip("\n"), s) for t, s in runs if t.strip()]


def label_box(item: Drawn) -> Any:
    """Return the estimated box of a text (shapely polygon in canvas px)."""
    from shapely.geometry import Polygon

    size = font_size(item) or 16.0
    width = sum(0.6 * s * len(t) for t, s in text_runs(item))
    x, y = attr_float(item.element, "x", 0.0), attr_float(item.element, "y", 0.0)
    anchor = style_of(item.element, "text-anchor") or "start"
    left = x - {"start": 0.0, "middle": width / 2, "end": width}.get(anchor, 0.0)
    corners = [(left, y - size), (left + width, y - size), (left + width, y), (left, y)]
    return Polygon([apply(item.matrix, p) for p in corners])


def text_of(item: Drawn) -> str:
    return "".join(item.element.itertext()).strip()
