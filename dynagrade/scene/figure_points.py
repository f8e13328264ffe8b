"""Label the points the variant's text names (O, A, B, C, K ...) where the scene puts them."""

from __future__ import annotations

import math
import re

from dynagrade.scene.connections import Circle, CrankSlider, Fixed, Thread
from dynagrade.scene.figure import Layout, Pt
from dynagrade.scene.figure_marks import Label, Marks
from dynagrade.scene.figure_names import named_pairs, named_points
from dynagrade.scene.figure_svg import Canvas, circle, pretty
from dynagrade.scene.forces import Spring
from dynagrade.scene.model import Model


def draw_points(cv: Canvas, lay: Layout, model: Model, text: str, marks: Marks) -> None:
    """Label the points the text names at the place the scene gives them."""
    scene, shapes = model.scene, lay.shapes
    fixed: list[tuple[str, Pt]] = []
    named = [shapes[n].centre for n in shapes if re.fullmatch(r"O\d*", n)]
    for c in scene.connections:
        if isinstance(c, Fixed):
            p = shapes[c.body].centre
            if all(math.dist(p, f) > 1.0 for _, f in fixed):
                fixed.append((c.body, p))
        elif isinstance(c, Circle):  # a pendulum's pivot is a fixed point too
            p = lay.px(lay.world.pivots[c.body])
            if all(math.dist(p, f) > 1.0 for _, f in fixed):
                fixed.append((f"pivot-{c.body}", p))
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
        marks.put(5, Label(at, pretty(letter), letter, dist=5))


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
