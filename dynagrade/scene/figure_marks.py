"""Labels waiting to be placed, and the room around a point (shared by the figure's parts)."""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from dynagrade.scene.figure import BOX, Pt, Shape, outline
from dynagrade.scene.figure_svg import Canvas, add, circle_points, seg_dist

DIRS8 = [(0.0, 1.0), (0.71, 0.71), (-0.71, 0.71), (1.0, 0.0), (-1.0, 0.0), (0.71, -0.71),
         (-0.71, -0.71), (0.0, -1.0)]  # fmt: skip
"""Unit directions (SVG, y down), the ones below first: a bearing stands under its wheel."""


@dataclass
class Label:
    anchor: Pt
    text: str
    name: str
    dist: float = 8.0
    prefer: Pt | None = None
    fixed: bool = False


@dataclass
class Marks:
    """Labels waiting to be placed, by priority, and what could not be placed."""

    queue: list[tuple[int, Label]] = field(default_factory=list)
    unplaced: list[str] = field(default_factory=list)
    named: set[str] = field(default_factory=set)
    """Givens a body's own label already prints (a crank labelled OA): no second text."""
    couples: list[tuple[Pt, float]] = field(default_factory=list)
    """The couples' arcs drawn: centre and middle (SVG angle), for a turn to keep away from."""

    def put(self, rank: int, lab: Label) -> None:
        self.queue.append((rank, lab))


def outline_lines(sh: Shape) -> list[tuple[Pt, Pt]]:
    if sh.kind == "circle":  # the rim and the hub circle drawn inside it
        rims = [sh.radius, sh.inner] if sh.inner else [sh.radius]
        return [seg for r in rims for seg in circle_lines(sh.centre, r)]
    if sh.kind in ("box", "hull"):
        ps = outline(sh)
        return list(zip(ps, [*ps[1:], ps[0]], strict=True))
    if sh.kind == "arm":
        return [(sh.centre, p) for p in sh.arms]
    return [sh.ends] if sh.ends else []


def circle_lines(c: Pt, r: float) -> list[tuple[Pt, Pt]]:
    return list(itertools.pairwise(circle_points(c, r)))


def area(sh: Shape) -> float:
    if sh.kind == "circle":
        return math.pi * sh.radius**2
    if sh.kind == "hull":
        ps = sh.poly
        return abs(sum(ps[k][0] * ps[(k + 1) % len(ps)][1] - ps[(k + 1) % len(ps)][0] * ps[k][1]
                       for k in range(len(ps)))) / 2  # fmt: skip
    return BOX[0] * BOX[1] if sh.kind == "box" else 0.0


def room(cv: Canvas, p: Pt, shapes: Mapping[str, Shape], skip: str = "") -> float:
    """Return the distance from p to the nearest drawn line or body outline (px)."""
    best = min((seg_dist(p, a, b) for a, b in cv.lines), default=math.inf)
    for name, sh in shapes.items():
        if name != skip and sh.kind == "circle":
            best = min(best, abs(math.dist(p, sh.centre) - sh.radius))
    return best


def free_dir(cv: Canvas, c: Pt, r: float, shapes: Mapping[str, Shape], skip: str = "",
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
        scores.append(min(room(probe_cv, p, around, skip) for p in probe))
    good = [d for d, s in zip(dirs, scores, strict=True) if s > 10.0]
    return good[0] if good else dirs[scores.index(max(scores))]
