"""Check a figure SVG against the figure contract; every check returns a list of problems.

An empty list means the figure is fine.  The contract (``FIGURE_CONTRACT.md``) in short:

* ``<svg width=W height=H viewBox="0 0 W H">``, W <= 640, H <= 440, 1 user unit = 1 px;
* every drawn element sits in an element carrying ``data-role`` (one of :data:`ROLES`) and
  ``data-name``; the one exception is the paper: a first, unstroked rect covering the canvas;
* ``transform`` only as ``translate(...)`` and ``rotate(...)`` (lengths and font sizes stay px);
  no ``use``, ``image`` or ``foreignObject`` (every shape is drawn where the checker sees it);
* no body element fully covered by filled bodies or supports drawn after it, and no mark (an
  angle arc, a dimension, a coordinate, a force, a couple) more than half hidden so;
* both ends of every thread within 1 px of a body's outline or of a support;
* no two label boxes overlapping (0.5 px tolerance), every text at font-size >= 12;
* every shape and label box on the canvas (0.5 px tolerance);
* the labels a variant needs (points, bodies, givens) and a coordinate with an arrow present.

The SVG is read by :mod:`dynagrade.svgread` (paint order, inherited roles and transforms,
shapely geometry, the contract's label boxes).  shapely is imported inside the functions:
the library's runtime does not need it.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from typing import Any

from dynagrade.svgread import (
    NUM,
    SHAPES,
    Drawn,
    FigureError,
    Pt,
    apply,
    attr_float,
    drawn,
    font_size,
    geometry,
    is_filled,
    label_box,
    local_name,
    outline,
    parse,
    parse_transform,
    path_subpaths,
    points_attr,
    style_of,
    text_of,
)

__all__ = [  # the reading side, for the checks' callers
    "FigureError",
    "apply",
    "drawn",
    "geometry",
    "parse",
    "parse_transform",
    "path_subpaths",
]

ROLES = frozenset(
    {"body", "support", "thread", "spring", "force", "couple", "dimension", "angle", "label"}
    | {"coordinate"}
)
UNSUPPORTED = frozenset({"use", "image", "foreignObject"})
MAX_W, MAX_H = 640.0, 440.0
MIN_FONT = 12.0
LABEL_TOLERANCE = 0.5  # px two label boxes may share
END_TOLERANCE = 1.0  # px between a thread end and an outline
LINE_CLEARANCE = 1.0  # px a label box may reach into a line (see labels_crossing_lines)


# --------------------------------------------------------------------------- checks


def check_canvas(root: ET.Element) -> list[str]:
    """Check width/height against the viewBox "0 0 W H" and the maximum size."""
    box = [float(v) for v in re.findall(NUM, root.get("viewBox", ""))]
    if len(box) != 4 or box[:2] != [0.0, 0.0]:
        return [f"viewBox={root.get('viewBox')!r}: expected '0 0 W H'"]
    try:
        w, h = attr_float(root, "width"), attr_float(root, "height")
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
    box = [float(v) for v in re.findall(NUM, root.get("viewBox", ""))]
    el = item.element
    return (
        len(box) == 4
        and style_of(el, "stroke") == "none"
        and [
            attr_float(el, "x", 0.0),
            attr_float(el, "y", 0.0),
            attr_float(el, "width", 0.0),
            attr_float(el, "height", 0.0),
        ]
        == box
    )


def check_roles(root: ET.Element) -> list[str]:
    """Check every drawn element sits in an element with a known data-role and a data-name,
    and every text in a label."""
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
        elif item.tag == "text" and item.role != "label":
            problems.append(
                f"{what} {text_of(item)!r} sits in data-role={item.role!r}, not 'label'"
            )
    return problems


def check_unsupported(root: ET.Element) -> list[str]:
    """Check for drawn elements the checker cannot see into (``use``, ``image``, ``foreignObject``)."""
    problems = []
    for el in root.iter():
        tag = local_name(el.tag)
        if tag in UNSUPPORTED:
            problems.append(f"<{tag}> cannot be checked: draw the shape itself")
    return problems


def check_transforms(root: ET.Element) -> list[str]:
    """Check every transform is a list of translate(...) and rotate(...)."""
    problems = []
    for el in root.iter():
        if el.get("transform") is not None:
            try:
                parse_transform(el.get("transform", ""))
            except FigureError as exc:
                problems.append(f"<{local_name(el.tag)}>: {exc}")
    return problems


def check_covered_bodies(root: ET.Element) -> list[str]:
    """Check no body element is fully covered by filled bodies/supports drawn after it."""
    from shapely.ops import unary_union

    items = [(i, geometry(i)) for i in drawn(root) if i.tag in SHAPES]
    problems = []
    for k, (item, geom) in enumerate(items):
        if item.role != "body" or geom is None or geom.is_empty:
            continue
        later = _filled_after(items, k)
        if later and unary_union(later).buffer(0.01).covers(geom):
            problems.append(
                f"body {item.name}: its <{item.tag}> #{item.index} is fully covered by filled elements drawn after it"
            )
    return problems


def _filled_after(items: list[tuple[Drawn, Any]], k: int) -> list[Any]:
    """Return the areas of the filled bodies and supports drawn after ``items[k]`` (of another
    element group than its own)."""
    item = items[k][0]
    return [g for other, g in items[k + 1 :]
            if other.role in ("body", "support") and other.owner is not item.owner
            and is_filled(other) and g.area > 0]  # fmt: skip


MARKS = ("angle", "dimension", "coordinate", "force", "couple")
"""Roles whose elements a student must see whole: what marks a given or an unknown."""


def check_hidden_marks(root: ET.Element, most: float = 0.5) -> list[str]:
    """Check no mark (angle arc, dimension, coordinate, force, couple) has more than half of
    its lines under filled bodies or supports drawn after it."""
    from shapely.ops import unary_union

    items = [(i, geometry(i)) for i in drawn(root) if i.tag in SHAPES]
    problems = []
    for k, (item, geom) in enumerate(items):
        if item.role not in MARKS or geom is None or geom.is_empty:
            continue
        later = _filled_after(items, k)
        lines = outline(geom)
        if not later or lines.length == 0:
            continue
        hidden = unary_union(later).buffer(0.01).intersection(lines).length / lines.length
        if hidden > most:
            problems.append(f"{item.role} {item.name}: {hidden:.0%} of its <{item.tag}> "
                            f"#{item.index} is under filled elements drawn after it")  # fmt: skip
    return problems


def thread_ends(item: Drawn) -> tuple[Pt, Pt] | None:
    """Return the two ends of a thread element (line, polyline or open path), None otherwise."""
    el = item.element
    if item.tag == "line":
        a = (attr_float(el, "x1", 0.0), attr_float(el, "y1", 0.0))
        b = (attr_float(el, "x2", 0.0), attr_float(el, "y2", 0.0))
    elif item.tag == "polyline":
        pts = points_attr(el)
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


def check_inside(root: ET.Element, tolerance: float = LABEL_TOLERANCE) -> list[str]:
    """Check every shape and every label box lies on the canvas (a cut figure hides a part)."""
    from shapely.geometry import box

    w, h = attr_float(root, "width"), attr_float(root, "height")
    canvas = box(-tolerance, -tolerance, w + tolerance, h + tolerance)
    problems = []
    for item in drawn(root):
        geom = label_box(item) if item.tag == "text" and text_of(item) else geometry(item)
        if geom is not None and not geom.is_empty and not canvas.covers(geom):
            x0, y0, x1, y1 = geom.bounds
            what = f"label {text_of(item)!r}" if item.tag == "text" else f"{item.tag}"
            problems.append(f"{what} ({item.role} {item.name}) reaches off the {w:g}x{h:g} "
                            f"canvas: x {x0:.1f}..{x1:.1f}, y {y0:.1f}..{y1:.1f}")  # fmt: skip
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
    problems += check_canvas(root) + check_transforms(root) + check_unsupported(root)
    if problems:
        return problems  # geometry needs readable transforms
    try:
        for fn in (
            check_roles,
            check_covered_bodies,
            check_hidden_marks,
            check_thread_ends,
            check_label_overlaps,
            check_font_sizes,
            check_inside,
        ):
            problems += fn(root)
        problems += check_required_labels(root, labels)
        problems += check_coordinate(root, coordinates)
    except FigureError as exc:
        problems.append(str(exc))
    return problems
