"""Check a figure SVG against the figure contract; every check returns a list of problems.

An empty list means the figure is fine.  The contract (``FIGURE_CONTRACT.md``) in short:

* ``<svg width=W height=H viewBox="0 0 W H">``, W <= 640, H <= 440, 1 user unit = 1 px;
* every drawn element sits in an element carrying ``data-role`` (one of :data:`ROLES`) and
  ``data-name``; the one exception is the paper: a first, unstroked rect covering the canvas;
* ``transform`` only as ``translate(...)`` and ``rotate(...)`` (lengths and font sizes stay px);
* no body element fully covered by filled bodies or supports drawn after it;
* both ends of every thread within 1 px of a body's outline or of a support;
* no two label boxes overlapping (0.5 px tolerance), every text at font-size >= 12;
* the labels a variant needs (points, bodies, givens) and a coordinate with an arrow present.

Geometry is in canvas px (y down).  Shapes are turned into shapely geometries: areas for
circle/ellipse/rect/polygon and closed paths, lines for line/polyline/open paths; curves are
flattened finely (chord error well under 0.05 px at figure sizes).  A label's box is estimated as
the contract says: width 0.6 * font-size per character (a Greek letter or a subscript character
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
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

SVG_NS = "http://www.w3.org/2000/svg"
ROLES = frozenset(
    {"body", "support", "thread", "spring", "force", "couple", "dimension", "angle", "label"}
    | {"coordinate"}
)
SHAPES = frozenset({"circle", "ellipse", "rect", "line", "polyline", "polygon", "path"})
DRAWN = SHAPES | {"text"}
HIDDEN = frozenset({"defs", "marker", "symbol", "clipPath", "mask", "pattern", "title", "desc"})
MAX_W, MAX_H = 640.0, 440.0
MIN_FONT = 12.0
LABEL_TOLERANCE = 0.5  # px two label boxes may share
END_TOLERANCE = 1.0  # px between a thread end and an outline
LINE_CLEARANCE = 1.0  # px a label box may reach into a line (see labels_crossing_lines)

Matrix = tuple[float, float, float, float, float, float]  # a b c d e f, as SVG's matrix()
IDENTITY: Matrix = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
Pt = tuple[float, float]
_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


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


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _float(element: ET.Element, attr: str, default: float | None = None) -> float:
    raw = element.get(attr)
    if raw is None:
        if default is None:
            raise FigureError(f"<{_local(element.tag)}> has no {attr}")
        return default
    m = re.fullmatch(rf"\s*({_NUM})\s*(px)?\s*", raw)
    if not m:
        raise FigureError(f"<{_local(element.tag)}> {attr}={raw!r}: expected a number (px)")
    return float(m[1])


def _style(element: ET.Element, prop: str) -> str | None:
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
        nums = [float(x) for x in re.findall(_NUM, args)]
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
        tag = _local(el.tag)
        if tag in HIDDEN:
            return
        if el.get("transform"):
            m = _multiply(m, parse_transform(el.get("transform", "")))
        if el.get("data-role") is not None:
            owner = el
        state = dict(inherit)
        for prop in ("fill", "font-size"):
            value = _style(el, prop)
            if value is not None:
                state[prop] = value
        for prop in ("opacity", "fill-opacity"):
            value = _style(el, prop)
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
    tokens = re.findall(rf"[MmLlHhVvCcSsQqTtAaZz]|{_NUM}", d)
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
        if len(vals) < k or any(re.fullmatch(_NUM, v) is None for v in vals):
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


def _points_attr(element: ET.Element) -> list[Pt]:
    vals = [float(v) for v in re.findall(_NUM, element.get("points", ""))]
    if len(vals) < 4 or len(vals) % 2:
        raise FigureError(
            f"<{_local(element.tag)}> points={element.get('points')!r}: expected x,y pairs"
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
        r = _float(el, "r")
        areas.append(_circle_pts(_float(el, "cx", 0.0), _float(el, "cy", 0.0), r, r))
    elif tag == "ellipse":
        areas.append(
            _circle_pts(
                _float(el, "cx", 0.0), _float(el, "cy", 0.0), _float(el, "rx"), _float(el, "ry")
            )
        )
    elif tag == "rect":
        x, y, w, h = (
            _float(el, "x", 0.0),
            _float(el, "y", 0.0),
            _float(el, "width"),
            _float(el, "height"),
        )
        areas.append([(x, y), (x + w, y), (x + w, y + h), (x, y + h)])
    elif tag == "line":
        lines.append(
            [
                (_float(el, "x1", 0.0), _float(el, "y1", 0.0)),
                (_float(el, "x2", 0.0), _float(el, "y2", 0.0)),
            ]
        )
    elif tag == "polyline":
        lines.append(_points_attr(el))
    elif tag == "polygon":
        areas.append(_points_attr(el))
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
    m = re.fullmatch(rf"\s*({_NUM})\s*(px)?\s*", raw or "")
    return float(m[1]) if m else None


def text_runs(item: Drawn) -> list[tuple[str, float]]:
    """Return the text's runs as (characters, font-size): its own text, then each tspan's."""
    size = font_size(item) or 16.0
    runs = [(item.element.text or "", size)]
    for span in item.element.iter():
        if span is item.element:
            continue
        own = _style(span, "font-size")
        m = re.fullmatch(rf"\s*({_NUM})\s*(px)?\s*", own or "")
        runs.append((span.text or "", float(m[1]) if m else size))
        runs.append((span.tail or "", size))
    return [(t.strip("\n"), s) for t, s in runs if t.strip()]


def label_box(item: Drawn) -> Any:
    """Return the estimated box of a text (shapely polygon in canvas px)."""
    from shapely.geometry import Polygon

    size = font_size(item) or 16.0
    width = sum(0.6 * s * len(t) for t, s in text_runs(item))
    x, y = _float(item.element, "x", 0.0), _float(item.element, "y", 0.0)
    anchor = _style(item.element, "text-anchor") or "start"
    left = x - {"start": 0.0, "middle": width / 2, "end": width}.get(anchor, 0.0)
    corners = [(left, y - size), (left + width, y - size), (left + width, y), (left, y)]
    return Polygon([apply(item.matrix, p) for p in corners])


def text_of(item: Drawn) -> str:
    return "".join(item.element.itertext()).strip()


# --------------------------------------------------------------------------- checks


def check_canvas(root: ET.Element) -> list[str]:
    """Check width/height against the viewBox "0 0 W H" and the maximum size."""
    box = [float(v) for v in re.findall(_NUM, root.get("viewBox", ""))]
    if len(box) != 4 or box[:2] != [0.0, 0.0]:
        return [f"viewBox={root.get('viewBox')!r}: expected '0 0 W H'"]
    try:
        w, h = _float(root, "width"), _float(root, "height")
    except FigureError as exc:
        return [str(exc)]
    problems = []
    if (w, h) != (box[2], box[3]):
        problems.append(f"width/height {w:g}x{h:g} differ from the viewBox {box[2]:g}x{box[3]:g}")
    if w > MAX_W or h > MAX_H:
        problems.append(f"canvas {w:g}x{h:g} larger than {MAX_W:g}x{MAX_H:g}")
    return problems


def _is_paper(item: Drawn, root: ET.Element) -> bool:
    """Return whether the element is the page background: the first, unstroked, full-canvas rect."""
    if item.index != 0 or item.tag != "rect" or item.role is not None:
        return False
    box = [float(v) for v in re.findall(_NUM, root.get("viewBox", ""))]
    el = item.element
    return (
        len(box) == 4
        and _style(el, "stroke") == "none"
        and [
            _float(el, "x", 0.0),
            _float(el, "y", 0.0),
            _float(el, "width", 0.0),
            _float(el, "height", 0.0),
        ]
        == box
    )


def check_roles(root: ET.Element) -> list[str]:
    """Check every drawn element sits in an element with a known data-role and a data-name."""
    problems = []
    for item in drawn(root):
        what = f"<{item.tag}> #{item.index}"
        if item.owner is None:
            if not _is_paper(item, root):
                problems.append(f"{what} has no data-role (itself or a parent)")
        elif item.role not in ROLES:
            problems.append(f"{what}: data-role={item.role!r} is not one of {sorted(ROLES)}")
        elif not item.name:
            problems.append(f"{what} (data-role={item.role}) has no data-name")
    return problems


def check_transforms(root: ET.Element) -> list[str]:
    """Check every transform is a list of translate(...) and rotate(...)."""
    problems = []
    for el in root.iter():
        if el.get("transform") is not None:
            try:
                parse_transform(el.get("transform", ""))
            except FigureError as exc:
                problems.append(f"<{_local(el.tag)}>: {exc}")
    return problems


def check_covered_bodies(root: ET.Element) -> list[str]:
    """Check no body element is fully covered by filled bodies/supports drawn after it."""
    from shapely.ops import unary_union

    items = [(i, geometry(i)) for i in drawn(root) if i.tag in SHAPES]
    problems = []
    for k, (item, geom) in enumerate(items):
        if item.role != "body" or geom is None or geom.is_empty:
            continue
        later = [
            g
            for other, g in items[k + 1 :]
            if other.role in ("body", "support")
            and other.owner is not item.owner
            and is_filled(other)
            and g.area > 0
        ]
        if later and unary_union(later).buffer(0.01).covers(geom):
            problems.append(
                f"body {item.name}: its <{item.tag}> #{item.index} is fully covered by filled elements drawn after it"
            )
    return problems


def thread_ends(item: Drawn) -> tuple[Pt, Pt] | None:
    """Return the two ends of a thread element (line, polyline or open path), None otherwise."""
    el = item.element
    if item.tag == "line":
        a = (_float(el, "x1", 0.0), _float(el, "y1", 0.0))
        b = (_float(el, "x2", 0.0), _float(el, "y2", 0.0))
    elif item.tag == "polyline":
        pts = _points_attr(el)
        a, b = pts[0], pts[-1]
    elif item.tag == "path":
        subs = path_subpaths(el.get("d", ""))
        if not subs:
            return None
        a, b = subs[0][0][0], subs[-1][0][-1]
    else:
        return None
    return apply(item.matrix, a), apply(item.matrix, b)


def check_thread_ends(root: ET.Element, roles: Iterable[str] = ("thread",)) -> list[str]:
    """Check both ends of every thread are within 1 px of a body outline or a support."""
    from shapely.geometry import Point

    wanted = set(roles)
    items = drawn(root)
    anchors = []
    for item in items:
        if item.tag in SHAPES and item.role in ("body", "support"):
            geom = geometry(item)
            anchors.append(outline(geom) if item.role == "body" else geom)
    problems = []
    for item in items:
        if item.role not in wanted:
            continue
        ends = thread_ends(item)
        if ends is None:
            problems.append(
                f"{item.role} {item.name}: <{item.tag}> #{item.index} is not a line, polyline or open path"
            )
            continue
        for end in ends:
            gap = min((a.distance(Point(end)) for a in anchors), default=math.inf)
            if gap > END_TOLERANCE:
                problems.append(
                    f"{item.role} {item.name}: end ({end[0]:.1f}, {end[1]:.1f}) is {gap:.1f} px from any body outline or support"
                )
    return problems


def _texts(root: ET.Element) -> list[Drawn]:
    return [i for i in drawn(root) if i.tag == "text" and text_of(i)]


def check_label_overlaps(root: ET.Element) -> list[str]:
    """Check no two text boxes overlap by more than 0.5 px."""
    shrink = LABEL_TOLERANCE / 2
    boxes = [(t, label_box(t).buffer(-shrink, join_style="mitre")) for t in _texts(root)]
    problems = []
    for k, (a, box_a) in enumerate(boxes):
        for b, box_b in boxes[k + 1 :]:
            if box_a.intersection(box_b).area > 1e-6:
                problems.append(
                    f"labels {text_of(a)!r} ({a.name}) and {text_of(b)!r} ({b.name}) overlap"
                )
    return problems


def check_font_sizes(root: ET.Element) -> list[str]:
    """Check every text has a font-size (px) of at least 12."""
    problems = []
    for t in _texts(root):
        size = font_size(t)
        if size is None:
            problems.append(f"text {text_of(t)!r}: no font-size in px")
        elif size < MIN_FONT:
            problems.append(f"text {text_of(t)!r}: font-size {size:g} < {MIN_FONT:g}")
    return problems


def check_required_labels(root: ET.Element, names: Iterable[str]) -> list[str]:
    """Check each name appears as the data-name of a non-empty label text."""
    have = {t.element.get("data-name") or t.name for t in _texts(root) if t.role == "label"}
    return [f"no label named {n!r}" for n in dict.fromkeys(names) if n not in have]


def _has_arrowhead(items: list[Drawn]) -> bool:
    for i in items:
        if i.element.get("marker-end") or i.element.get("marker-start"):
            return True
        if i.tag in ("polygon", "path") and is_filled(i):
            return True
    return False


def check_coordinate(root: ET.Element, names: Iterable[str] | None = None) -> list[str]:
    """Check a data-role="coordinate" element with a line and an arrowhead exists (each name)."""
    groups: dict[str, list[Drawn]] = {}
    for i in drawn(root):
        if i.role == "coordinate" and i.tag in SHAPES:
            groups.setdefault(i.name or "", []).append(i)
    wanted = list(names) if names is not None else None
    if wanted is None:
        if not groups:
            return ["no coordinate (data-role='coordinate') drawn"]
        wanted = list(groups)
    problems = []
    for n in wanted:
        items = groups.get(n)
        if not items:
            problems.append(f"no coordinate named {n!r}")
        elif not _has_arrowhead(items) or all(is_filled(i) for i in items):
            problems.append(f"coordinate {n!r} has no arrow (a line and a filled head or marker)")
    return problems


def labels_crossing_lines(root: ET.Element, clearance: float = LINE_CLEARANCE) -> list[str]:
    """Return labels whose box (shrunk by ``clearance``) meets a stroke or a filled shape's edge.

    Not in the contract's list but in the issue ("no label crossing a line"); texts inside a
    body (its number) are fine as long as they stay clear of its outline.
    """
    items = drawn(root)
    strokes = []
    for i in items:
        if i.tag not in SHAPES or _is_paper(i, root):
            continue
        geom = geometry(i)
        if geom is not None:
            strokes.append((i, outline(geom)))
    problems = []
    for t in _texts(root):
        box = label_box(t).buffer(-clearance, join_style="mitre")
        if box.is_empty:
            continue
        for i, line in strokes:
            if box.intersects(line):
                problems.append(
                    f"label {text_of(t)!r} ({t.name}) crosses <{i.tag}> of {i.role} {i.name}"
                )
                break
    return problems


def check(
    svg: str, labels: Iterable[str] = (), coordinates: Iterable[str] | None = None
) -> list[str]:
    """Return every contract problem of a figure: well-formed, canvas, roles, geometry, labels."""
    root, problems = parse(svg)
    if root is None:
        return problems
    problems += check_canvas(root) + check_transforms(root)
    if problems:
        return problems  # geometry needs readable transforms
    try:
        for fn in (
            check_roles,
            check_covered_bodies,
            check_thread_ends,
            check_label_overlaps,
            check_font_sizes,
        ):
            problems += fn(root)
        problems += check_required_labels(root, labels)
        problems += check_coordinate(root, coordinates)
    except FigureError as exc:
        problems.append(str(exc))
    return problems
