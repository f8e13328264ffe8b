"""The SVG canvas of a scene figure: elements with their roles, and labels placed off each other.

Every element is written inside ``<g data-role=... data-name=...>`` (the figure contract,
``FIGURE_CONTRACT.md``).  Labels are placed by trying candidate spots around their anchor, nearest
first, and taking the first whose box (0.6·size per character, height = size) neither overlaps a
placed label nor crosses a drawn line; failing that, the spot with the least trouble::

        7  0  1        candidates: 8 directions at 1, 1.7 and 2.5 times the distance,
        6  ●  2        then the anchor itself
        5  4  3

Numbers are written with two decimals: the output is deterministic.
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from xml.sax.saxutils import escape

Pt = tuple[float, float]
Box = tuple[float, float, float, float]  # x0, y0, x1, y1 (SVG px, y down)
SIZE = 13  # label font size (px); the contract's least is 12
GREEK = {"alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "phi": "φ", "theta": "θ",
         "psi": "ψ", "omega": "ω", "xi": "ξ", "eta": "η"}  # fmt: skip
SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
POLYGON = re.compile(r'<polygon points="([^"]*)"')  # a drawn polygon's points (obstacles)


def n2(v: float) -> str:
    """Return a number with two decimals (never "-0.00")."""
    text = f"{v:.2f}"
    return "0.00" if text == "-0.00" else text


def pts(*ps: Pt) -> str:
    return " ".join(f"{n2(x)},{n2(y)}" for x, y in ps)


def add(p: Pt, u: Pt, t: float = 1.0) -> Pt:
    return p[0] + t * u[0], p[1] + t * u[1]


def unit(p: Pt, q: Pt) -> Pt:
    n = math.hypot(q[0] - p[0], q[1] - p[1]) or 1.0
    return (q[0] - p[0]) / n, (q[1] - p[1]) / n


def pretty(name: str) -> str:
    """Return a parameter or symbol as printed: ``alpha`` as α, ``R2`` as R₂, ``m*g`` as m·g."""
    if re.fullmatch(r"(?:[ABCDEKO]\d*){2,}", name):  # a segment named by its points: O₁D
        return name.translate(SUB)
    base = name.rstrip("0123456789")
    digits = name[len(base) :]
    if base.endswith("_"):
        base = base[:-1]
    base = GREEK.get(base, base)
    return (base + digits.translate(SUB)).replace("**", "^").replace("*", "·")


def pretty_expr(expr: object) -> str | None:
    """Return an expression as printed (``2*R3 + R2`` as 2R₃+R₂), or None when it is not one a
    student reads off a drawing (a function of an angle, a helper name with ``_``)."""
    text = str(expr).replace(" ", "")
    if "_" in text or re.search(r"\b(?:sin|cos|tan|sqrt|atan|pi)\b", text):
        return None
    out = re.sub(r"(\d)\*(?=[A-Za-z(])", r"\1", text)  # 2*r as 2r
    out = re.sub(r"[A-Za-z]\w*", lambda m: pretty(m.group(0)), out)
    return out.replace("**", "^").replace("*", "·")


def text_width(text: str, size: float) -> float:
    """Return the contract's estimate of a text's width (every character counts as one)."""
    return 0.6 * size * len(text)


def seg_dist(p: Pt, a: Pt, b: Pt) -> float:
    """Return the distance (px) from p to the segment a-b."""
    d = (b[0] - a[0], b[1] - a[1])
    t = ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / ((d[0] ** 2 + d[1] ** 2) or 1.0)
    c = add(a, d, min(max(t, 0.0), 1.0))
    return math.hypot(p[0] - c[0], p[1] - c[1])


def _cross(a: Pt, b: Pt, c: Pt, d: Pt) -> bool:
    def o(p: Pt, q: Pt, r: Pt) -> float:
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    return o(a, b, c) * o(a, b, d) < 0 and o(c, d, a) * o(c, d, b) < 0


def box_hits(box: Box, a: Pt, b: Pt) -> bool:
    """Return True if the segment a-b enters the box."""
    x0, y0, x1, y1 = box
    if max(a[0], b[0]) < x0 or min(a[0], b[0]) > x1 or max(a[1], b[1]) < y0 or min(a[1], b[1]) > y1:
        return False
    if any(x0 <= p[0] <= x1 and y0 <= p[1] <= y1 for p in (a, b)):
        return True
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    return any(_cross(a, b, corners[k], corners[(k + 1) % 4]) for k in range(4))


def circle_points(c: Pt, r: float, n: int = 24) -> list[Pt]:
    return [add(c, (math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n)), r)
            for k in range(n + 1)]  # fmt: skip


@dataclass
class Canvas:
    """The drawn elements in order, the lines labels must avoid, and the labels placed."""

    width: float
    height: float
    out: list[str] = field(default_factory=list)
    lines: list[tuple[Pt, Pt]] = field(default_factory=list)
    labels: list[Box] = field(default_factory=list)
    bars: list[tuple[Pt, Pt]] = field(default_factory=list)  # links drawn (point lookup)

    def add(self, role: str, name: str, body: str, lines: Sequence[tuple[Pt, Pt]] = ()) -> None:
        """Append a group of SVG elements with its role and name; ``lines`` are obstacles.

        The edges of every polygon in ``body`` (arrow heads, brackets) are obstacles too."""
        self.out.append(f'<g data-role="{role}" data-name="{escape(name, {chr(34): "&quot;"})}">'
                        f"{body}</g>")  # fmt: skip
        self.lines += lines
        for m in POLYGON.finditer(body):
            ps = [(float(x), float(y)) for x, y in re.findall(r"(-?[\d.]+),(-?[\d.]+)", m[1])]
            self.lines += list(zip(ps, [*ps[1:], ps[0]], strict=True))

    def box(self, at: Pt, text: str, anchor: str, size: float) -> Box:
        w = text_width(text, size)
        x0 = at[0] - {"start": 0.0, "middle": w / 2, "end": w}[anchor]
        return x0, at[1] - size, x0 + w, at[1]

    def free(self, box: Box, pad: float = 1.0) -> float:
        """Return how much trouble a label box is in: 0 when free and inside the canvas."""
        x0, y0, x1, y1 = box[0] - pad, box[1] - pad, box[2] + pad, box[3] + pad
        bad = 0.0
        if x0 < 1 or y0 < 1 or x1 > self.width - 1 or y1 > self.height - 1:
            bad += 100.0
        for b in self.labels:
            if x0 < b[2] and b[0] < x1 and y0 < b[3] and b[1] < y1:
                bad += 10.0
        bad += sum(1.0 for a, c in self.lines if box_hits((x0, y0, x1, y1), a, c))
        return bad

    def label(self, anchor: Pt, text: str, name: str, *, dist: float = 10.0,
              role: str = "label", prefer: Pt | None = None, size: float = SIZE,
              extra: str = "") -> Pt:  # fmt: skip
        """Place ``text`` near ``anchor`` (px) where it is free; return the box centre.

        Tries 8 directions, then the 8 between them, at growing distances (up to 10 * dist):
        the first spot free of lines, labels and the canvas edge wins, else the one in least
        trouble.  The box tested is the one the contract reads (baseline at its foot).
        ``prefer``: a unit direction tried first (a label beside its arrow's tip)."""
        dirs = [(0.0, -1.0), (0.71, -0.71), (1.0, 0.0), (0.71, 0.71), (0.0, 1.0),
                (-0.71, 0.71), (-1.0, 0.0), (-0.71, -0.71)]  # fmt: skip
        dirs += [(math.cos(a), math.sin(a)) for a in (math.pi * (2 * k + 1) / 8 for k in range(8))]
        if prefer is not None:
            dirs.sort(key=lambda d: -(d[0] * prefer[0] + d[1] * prefer[1]))
        w, h = text_width(text, size), size
        best: tuple[float, Box] | None = None
        for k in (1.0, 1.7, 2.5, 3.5, 5.0, 7.0, 10.0):
            for d in dirs:
                # The box's centre sits at dist along d, pushed out by half its extent along d.
                off = k * dist + abs(d[0]) * w / 2 + abs(d[1]) * h / 2
                cx, cy = anchor[0] + d[0] * off, anchor[1] + d[1] * off
                box = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
                trouble = self.free(box) + 0.01 * k
                if best is None or trouble < best[0]:
                    best = (trouble, box)
                if trouble < 0.05:
                    break
            if best is not None and best[0] < 0.05:
                break
        assert best is not None
        x0, y0, x1, y1 = best[1]
        self.labels.append(best[1])
        self.add(role if role != "label" else "label", name,
                 f'<text x="{n2((x0 + x1) / 2)}" y="{n2(y1)}" text-anchor="middle" '
                 f'font-size="{size:g}" fill="black" stroke="none"{extra}>{escape(text)}</text>')  # fmt: skip
        return (x0 + x1) / 2, (y0 + y1) / 2

    def note(self, at: Pt, text: str, size: float = 12) -> None:
        """Write a fixed note (a line at the bottom), as a label of its own."""
        self.labels.append(self.box(at, text, "start", size))
        self.add("label", "note", f'<text x="{n2(at[0])}" y="{n2(at[1])}" text-anchor="start" '
                                  f'font-size="{size:g}" fill="black" stroke="none">'
                                  f"{escape(text)}</text>")  # fmt: skip


# --------------------------------------------------------------------------- primitives


def line(p: Pt, q: Pt, width: float = 1.0, dash: str = "", color: str = "") -> str:
    d = f' stroke-dasharray="{dash}"' if dash else ""
    c = f' stroke="{color}"' if color else ""
    return (f'<line x1="{n2(p[0])}" y1="{n2(p[1])}" x2="{n2(q[0])}" y2="{n2(q[1])}" '
            f'stroke-width="{width:g}"{d}{c}/>')  # fmt: skip


def circle(c: Pt, r: float, attrs: str) -> str:
    return f'<circle cx="{n2(c[0])}" cy="{n2(c[1])}" r="{n2(r)}" {attrs}/>'


def polygon(ps: Sequence[Pt], attrs: str) -> str:
    return f'<polygon points="{pts(*ps)}" {attrs}/>'


def head(q: Pt, u: Pt, size: float = 8.0) -> str:
    """Return a filled arrow head with its tip at q, pointing along the unit vector u."""
    b = add(q, u, -size)
    h1, h2 = add(b, (-u[1], u[0]), 0.38 * size), add(b, (u[1], -u[0]), 0.38 * size)
    return polygon((q, h1, h2), 'fill="black" stroke="none"')


def arrow(p: Pt, q: Pt, width: float = 1.4) -> str:
    u = unit(p, q)
    return line(p, add(q, u, -6), width) + head(q, u)


def hatch(p: Pt, q: Pt, side: Pt, step: float = 7.0) -> str:
    """Return the line p-q with slanted ticks towards ``side`` (a unit vector, px)."""
    n = math.hypot(q[0] - p[0], q[1] - p[1]) or 1.0
    u = ((q[0] - p[0]) / n, (q[1] - p[1]) / n)
    if u[0] * side[1] - u[1] * side[0] < 0:  # ticks lean "backwards" along the line
        u = (-u[0], -u[1])
        p, q = q, p
    t = add(side, u, -0.7)
    ticks = [f"M {pts(add(p, u, 3 + k * step))} l {n2(6 * t[0])},{n2(6 * t[1])}"
             for k in range(int((n - 3) // step) + 1)]  # fmt: skip
    return line(p, q, 1.6) + f'<path d="{" ".join(ticks)}" stroke-width="0.7"/>'


def arc(c: Pt, r: float, a0: float, a1: float, width: float = 1.1, tip: bool = False) -> str:
    """Return an arc about c from SVG angle a0 to a1 (radians, y down), an arrow head at a1."""
    p, q = add(c, (math.cos(a0), math.sin(a0)), r), add(c, (math.cos(a1), math.sin(a1)), r)
    big = int(abs(a1 - a0) > math.pi)
    sweep = int(a1 > a0)
    out = f'<path d="M {pts(p)} A {n2(r)} {n2(r)} 0 {big} {sweep} {pts(q)}" stroke-width="{width:g}"/>'
    if tip:
        s = 1.0 if a1 > a0 else -1.0
        out += head(q, (-s * math.sin(a1), s * math.cos(a1)), 7.0)
    return out


def arc_points(c: Pt, r: float, a0: float, a1: float, n: int = 8) -> list[tuple[Pt, Pt]]:
    """Return an arc as short segments (label obstacles)."""
    ps = [add(c, (math.cos(a0 + (a1 - a0) * k / n), math.sin(a0 + (a1 - a0) * k / n)), r)
          for k in range(n + 1)]  # fmt: skip
    return list(itertools.pairwise(ps))


def zigzag(a: Pt, b: Pt, teeth: int = 7, amp: float = 5.0) -> tuple[str, list[Pt]]:
    """Return a zigzag spring from a to b (its ends exactly at a and b) and its points."""
    n = math.hypot(b[0] - a[0], b[1] - a[1]) or 1.0
    u = ((b[0] - a[0]) / n, (b[1] - a[1]) / n)
    v = (-u[1], u[0])
    lead = min(10.0, 0.2 * n)
    ps = [a, add(a, u, lead)]
    step = (n - 2 * lead) / (2 * teeth)
    for k in range(2 * teeth):
        ps.append(add(add(a, u, lead + (k + 0.5) * step), v, amp if k % 2 == 0 else -amp))
    ps += [add(b, u, -lead), b]
    return f'<polyline points="{pts(*ps)}" stroke-width="1.2"/>', ps
