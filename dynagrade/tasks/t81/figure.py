"""Draw the figure of a task 8.1 variant from the solved scene, as a standalone SVG.

The book's figures are lost, so the drawing is made from the same numbers the solver uses.
World coordinates are the solver's (metres, origin at B, x right, y DOWN); the SVG keeps the
axis directions and only scales (uniformly) and shifts::

        A                     SVG px = origin + scale * (x, y)
         \\  alpha
          \\                    d
           B ----------------->|------- x
           |    .  path y = c1 x + c2 x^2 (dashed)
           |       .           |  h
           y          C  ------'

Scale only where it reads: when AB and the flight B -> C differ in size by more than
:data:`SCHEMATIC_RATIO` (8.1 v10: a 2.5 m ramp beside d = 50 m; v11: l = 40 m beside d = 3 m),
or AB would be shorter than :data:`MIN_AB` px, the ramp is drawn at its own scale (angles stay true, the flight stays to scale in itself) and
the SVG carries ``data-scale="schematic"`` so that the sheet can say "figure not to scale".

Every element carries the figure contract's ``data-role`` / ``data-name``
(``dynagrade.figcheck``): the surfaces are supports, the sliding body (the motorcycle of
scheme 3) the body, the velocities v_A, v_B, v_C, the path BC and the axes x, y at B are
coordinates (the sense of motion), α and β angles, l, d, h, b dimensions.  Labels are placed last,
each at the first free spot around its anchor (no label over a label or a line).  Givens are
labelled with their value (``α = 30°``), asked quantities with ``= ?``, other solved quantities
with their symbol only (the figure must not give answers away).
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from xml.sax.saxutils import escape, quoteattr

from dynagrade.tasks.t81.equations import path_expression, sigma
from dynagrade.tasks.t81.scene import PATH, QUANTITIES
from dynagrade.tasks.t81.solver import Solution

W, H = 560, 400
ML, MR, MT, MB = 46, 110, 78, 58  # margins: right for h, top for the header and d, bottom notes
FONT, SUB, SMALL = 13, 10, 12  # px: labels, their subscripts, header and notes (contract: >= 12)
SCHEMATIC_RATIO = 3.0  # AB vs the flight's span beyond which true scale collapses a part
DRAWN_RATIO = (0.55, 1.2)  # the drawn AB / flight span of a schematic figure
MIN_AB = 80.0  # px: a shorter AB cannot carry its labels (A, α, v_A, the body): schematic
PAD = 1.5  # px kept free around a label's estimated box
DESCENT = 4.0  # px below the baseline kept free too (descenders, subscripts)
Pt = tuple[float, float]
Seg = tuple[Pt, Pt]


def _n(v: float) -> str:
    text = f"{v:.2f}"
    return "0.00" if text == "-0.00" else text


def _pts(*ps: Pt) -> str:
    return " ".join(f"{_n(x)},{_n(y)}" for x, y in ps)


def _along(p: Pt, u: Pt, t: float, n: Pt = (0.0, 0.0), k: float = 0.0) -> Pt:
    """Return p + t u + k n (px)."""
    return p[0] + t * u[0] + k * n[0], p[1] + t * u[1] + k * n[1]


@dataclass(frozen=True)
class Layout:
    """Key points of the drawing in SVG px; ``path`` is the Bézier B, control, end (or None).

    ``scale`` (px per m) and ``origin`` (B) map the flight part; AB is drawn at ``ramp_scale``,
    equal to ``scale`` unless the figure is ``schematic``.
    """

    scale: float
    ramp_scale: float
    origin: Pt
    points: dict[str, Pt]
    path: tuple[Pt, Pt, Pt] | None
    c1: float
    c2: float
    surfaces: tuple[tuple[str, tuple[Pt, ...]], ...]
    notes: tuple[str, ...]
    u: Pt  # unit vector A -> B (y down)

    @property
    def schematic(self) -> bool:
        return not math.isclose(self.scale, self.ramp_scale, rel_tol=1e-9)

    def px(self, x: float, y: float) -> Pt:
        """Return the SVG point of the world point (x, y) in metres (flight part)."""
        return self.origin[0] + self.scale * x, self.origin[1] + self.scale * y

    def world(self, p: Pt) -> Pt:
        """Return the world point (m, y down from B) of an SVG point (flight part)."""
        return (p[0] - self.origin[0]) / self.scale, (p[1] - self.origin[1]) / self.scale


def layout(solution: Solution) -> Layout:
    """Place the scene: ramp AB, the flight B -> C and the target, uniformly scaled to fit."""
    v, sc = solution.values, solution.scene.scheme
    notes: list[str] = []
    alpha = v.get("alpha", 0.0 if sc.ramp == "level" else math.radians(30))
    if "alpha" not in v:
        notes.append("α not determined: drawn at a nominal 30°")
    u = (math.cos(alpha), sigma(solution.scene) * math.sin(alpha))
    c1 = c2 = 0.0
    has_path = v.get("v_B", 0.0) > 0
    if has_path:
        c1, c2 = path_expression(alpha, v["v_B"], solution.scene, solution.physics)
    landing = has_path and "d" in v and "h" in v
    if landing:
        x_end = v["d"]
    elif has_path:
        drop = 0.8 * v.get("l", 10.0)
        x_end = (-c1 + math.sqrt(c1 * c1 + 4 * c2 * drop)) / (2 * c2)
        notes.append("landing surface not given: the path is drawn over a nominal range")
    else:
        x_end = 0.0
        notes.append("v_B not determined: the path is not drawn")
    length = v.get("l")
    if length is None:
        length = max(x_end, 5.0)
        notes.append("l not determined: AB drawn at a nominal length")
    flight = [(0.0, 0.0), (x_end, c1 * x_end + c2 * x_end**2)]
    apex = -c1 / (2 * c2) if c2 else -1.0
    if 0 < apex < x_end:
        flight.append((apex, c1 * apex + c2 * apex**2))
    w: dict[str, Pt] = {"B": (0.0, 0.0)}
    surfaces: list[tuple[str, tuple[Pt, ...]]] = []
    span = max(max(p[i] for p in flight) - min(p[i] for p in flight) for i in (0, 1))
    ext = 0.25 * (span or length)  # the surfaces run beyond C at the flight's own size
    if landing:
        d, h = v["d"], v["h"]
        w["C"] = (d, h)
        top = min(p[1] for p in flight)
        if sc.target == "slope":
            be = v["beta"]
            far = (d + 1.5 * ext * math.cos(be), h + 1.5 * ext * math.sin(be))
            if re.search(r"\bBD\b", sc.picture):  # the picture names the plane's end D
                w["D"] = far
            surfaces.append(("BD", ((0.0, 0.0), far)))
        elif sc.target == "ground":
            surfaces.append(("ground", ((0.0, 0.0), (0.0, h), (d + ext, h))))
        elif sc.target == "ditch":
            yb = h + max(0.5 * h, ext)
            surfaces.append(("ditch", ((0.0, 0.0), (0.0, yb), (d, yb), (d, h), (d + ext, h))))
        elif sc.target == "wall":
            yg = h + max(0.2 * h, 0.5 * ext)
            surfaces.append(("wall", ((0.0, 0.0), (0.0, yg), (d, yg), (d, top - 0.5 * ext))))
        elif sc.target == "ledge":
            w["D"], w["E"] = (h / math.tan(v["beta"]), h), (0.0, h)
            yb = h + max(0.3 * h, ext)
            surfaces.append(("ledge", ((0.0, 0.0), w["D"], (d, h), (d, yb), (d + ext, yb))))
    part = flight + [p for _, s in surfaces for p in s]
    mt = MT + (26 if sc.ramp == "up" else 0)  # room for v_B above a rising take-off
    aw, ah = W - ML - MR, H - mt - MB

    def fit(drawn: float) -> tuple[float, Pt, Pt]:
        """Return the scale, the origin and A, AB drawn ``drawn`` flight metres long."""
        a = (-drawn * u[0], -drawn * u[1])
        flat = [*part, a]
        x0, x1 = min(p[0] for p in flat), max(p[0] for p in flat)
        y0, y1 = min(p[1] for p in flat), max(p[1] for p in flat)
        s = min(aw / max(x1 - x0, 1e-9), ah / max(y1 - y0, 1e-9))
        return (
            s,
            (ML + (aw - s * (x1 - x0)) / 2 - s * x0, mt + (ah - s * (y1 - y0)) / 2 - s * y0),
            a,
        )

    span = span or length  # AB is compared with the flight B -> C itself
    drawn = length
    s, origin, w["A"] = fit(drawn)
    if not (1 / SCHEMATIC_RATIO <= length / span <= SCHEMATIC_RATIO) or s * length < MIN_AB:
        drawn = min(max(length / span, DRAWN_RATIO[0]), DRAWN_RATIO[1]) * span
        s, origin, w["A"] = fit(drawn)
    base = Layout(s, s * drawn / length, origin, {}, None, c1, c2, (), tuple(notes), u)
    points = {k: base.px(*p) for k, p in w.items()}
    path = None
    if has_path:
        ctrl = base.px(x_end / 2, c1 * x_end / 2)
        path = (points["B"], ctrl, points.get("C", base.px(*flight[1])))
    surf = (
        ("AB", (points["A"], points["B"])),
        *((name, tuple(base.px(*p) for p in poly)) for name, poly in surfaces),
    )
    return Layout(s, base.ramp_scale, origin, points, path, c1, c2, surf, tuple(notes), u)


# --------------------------------------------------------------------------- labels


def _runs(text: str) -> list[tuple[str, bool]]:
    """Split ``v_A = 3 m/s`` into runs (characters, is_subscript): v, A (sub), ' = 3 m/s'."""
    parts = re.split(r"_([A-Za-z0-9]+)", text)
    return [(p, k % 2 == 1) for k, p in enumerate(parts) if p]


def text_width(text: str, size: float = FONT) -> float:
    """Return the contract's estimated width: 0.6 * size per character, subscripts at 3/4 size."""
    return sum(0.6 * (size * 3 // 4 if sub else size) * len(t) for t, sub in _runs(text))


def _seg_hits_box(p: Pt, q: Pt, box: tuple[float, float, float, float]) -> bool:
    """Return whether the segment p q meets the box (left, top, right, bottom): Liang-Barsky."""
    x0, y0, x1, y1 = box
    dx, dy = q[0] - p[0], q[1] - p[1]
    t0, t1 = 0.0, 1.0
    for pk, qk in ((-dx, p[0] - x0), (dx, x1 - p[0]), (-dy, p[1] - y0), (dy, y1 - p[1])):
        if pk == 0:
            if qk < 0:
                return False
            continue
        t = qk / pk
        if pk < 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return False
    return True


DIRECTIONS = ((1, -1), (1, 1), (-1, -1), (-1, 1), (0, -1), (0, 1), (1, 0), (-1, 0))


@dataclass
class Canvas:
    """The SVG parts in paint order, the segments drawn so far and the labels' boxes."""

    parts: list[str] = field(default_factory=list)
    segments: list[Seg] = field(default_factory=list)
    boxes: list[tuple[float, float, float, float]] = field(default_factory=list)
    labels: list[str] = field(default_factory=list)

    def group(self, role: str, name: str, body: str, *lines: Sequence[Pt]) -> None:
        """Add a group of one role and name; ``lines`` are its polylines, kept clear of labels."""
        self.parts.append(f"<g data-role={quoteattr(role)} data-name={quoteattr(name)}>{body}</g>")
        for line in lines:
            self.segments += list(itertools.pairwise(line))

    def free(self, box: tuple[float, float, float, float]) -> bool:
        # below the baseline: descenders and subscripts (dy = 3), which the estimate leaves out
        x0, y0, x1, y1 = box[0] - PAD, box[1] - PAD, box[2] + PAD, box[3] + PAD + DESCENT
        if x0 < 2 or y0 < 2 or x1 > W - 2 or y1 > H - 2:
            return False
        for b in self.boxes:
            if x0 < b[2] and b[0] < x1 and y0 < b[3] and b[1] < y1:
                return False
        return not any(_seg_hits_box(p, q, (x0, y0, x1, y1)) for p, q in self.segments)

    def label(
        self,
        name: str,
        text: str,
        at: Pt | Sequence[Pt],
        prefer: Iterable[tuple[int, int]] = (),
        gap: float = 4.0,
        size: int = FONT,
    ) -> None:
        """Place ``text`` beside ``at`` (a point or candidate points, best first): the first free
        spot, the preferred sides ((0, 0): centred on the point) of every candidate first."""
        anchors: list[Pt] = [at] if isinstance(at[0], float | int) else list(at)  # type: ignore[list-item, arg-type]
        w, h = text_width(text, size), float(size)
        prefer = list(prefer)

        def box(p: Pt, dx: int, dy: int, g: float) -> tuple[float, float, float, float]:
            cx = p[0] + dx * (w / 2 + g)
            cy = p[1] + dy * (h / 2 + g) - (DESCENT if dy < 0 else 0.0)  # above: clear its descent
            return (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)

        spots = [box(p, dx, dy, gap) for p in anchors for dx, dy in prefer]
        sides = list(dict.fromkeys([*prefer, *DIRECTIONS]))
        for g in (gap, gap + 6, gap + 14, gap + 26, gap + 42):
            spots += [box(anchors[0], dx, dy, g) for dx, dy in sides]
        chosen = next((b for b in spots if self.free(b)), spots[0])
        self.place(name, text, (chosen[0], chosen[3]), size)

    def place(self, name: str, text: str, left_baseline: Pt, size: int = FONT) -> None:
        """Put ``text`` with its box's left end at x and its baseline at y."""
        x, y = left_baseline
        self.boxes.append((x, y - size, x + text_width(text, size), y + DESCENT))
        body = ""
        for t, sub in _runs(text):
            if sub:
                body += f'<tspan dy="3" font-size="{size * 3 // 4}">{escape(t)}</tspan>'
            else:
                body += (
                    f'<tspan dy="-3">{escape(t)}</tspan>'
                    if body.endswith("</tspan>")
                    else escape(t)
                )
        self.labels.append(
            f'<text data-role="label" data-name={quoteattr(name)} x="{_n(x)}" y="{_n(y)}" '
            f'font-size="{size}" text-anchor="start" fill="black" stroke="none">{body}</text>'
        )


# --------------------------------------------------------------------------- shapes


def _line(p: Pt, q: Pt, width: float = 1.0, dash: str = "") -> str:
    d = f' stroke-dasharray="{dash}"' if dash else ""
    return f'<path d="M {_pts(p)} L {_pts(q)}" stroke-width="{width}"{d}/>'


def _head(p: Pt, q: Pt, head: float = 7.0) -> tuple[str, Pt, tuple[Pt, Pt, Pt]]:
    """Return the filled head at q of an arrow p -> q, the shaft's end and the head's corners."""
    dx, dy = q[0] - p[0], q[1] - p[1]
    n = math.hypot(dx, dy) or 1.0
    ux, uy = dx / n, dy / n
    b = (q[0] - head * ux, q[1] - head * uy)
    h1 = (b[0] - 0.38 * head * uy, b[1] + 0.38 * head * ux)
    h2 = (b[0] + 0.38 * head * uy, b[1] - 0.38 * head * ux)
    return f'<polygon points="{_pts(q, h1, h2)}" fill="black" stroke="none"/>', b, (q, h1, h2)


def _arrow(c: Canvas, role: str, name: str, p: Pt, q: Pt, width: float = 1.4) -> None:
    """Add an arrow p -> q with a filled head at q."""
    head, b, tri = _head(p, q)
    c.group(role, name, _line(p, b, width) + head, (p, q), (*tri, tri[0]))


def _hatch(poly: Sequence[Pt], step: float = 7.0, size: float = 6.0) -> tuple[str, list[Seg]]:
    """Return a surface line with ticks on the side (-uy, ux) of each segment (below, for x right)."""
    ticks, segs = [], []
    for p, q in itertools.pairwise(poly):
        dx, dy = q[0] - p[0], q[1] - p[1]
        n = math.hypot(dx, dy)
        if n < 1e-9:
            continue
        ux, uy = dx / n, dy / n
        tx, ty = (-uy - ux) * size / math.sqrt(2), (ux - uy) * size / math.sqrt(2)
        for k in range(int((n - 3) // step) + 1):
            a = (p[0] + ux * (3 + k * step), p[1] + uy * (3 + k * step))
            ticks.append(f"M {_pts(a)} l {_n(tx)},{_n(ty)}")
            segs.append((a, (a[0] + tx, a[1] + ty)))
    line = f'<polyline points="{_pts(*poly)}" stroke-width="1.6" fill="none"/>'
    return line + (f'<path d="{" ".join(ticks)}" stroke-width="0.7"/>' if ticks else ""), segs


def _arc_pts(c: Pt, r: float, a0: float, a1: float, n: int = 12) -> list[Pt]:
    return [
        (c[0] + r * math.cos(a0 + (a1 - a0) * k / n), c[1] + r * math.sin(a0 + (a1 - a0) * k / n))
        for k in range(n + 1)
    ]


def _arc(c: Pt, r: float, a0: float, a1: float) -> str:
    """Return an arc of radius r about c from angle a0 to a1 (SVG angles, y down)."""
    p = (c[0] + r * math.cos(a0), c[1] + r * math.sin(a0))
    q = (c[0] + r * math.cos(a1), c[1] + r * math.sin(a1))
    sweep = 1 if a1 > a0 else 0
    return f'<path d="M {_pts(p)} A {_n(r)} {_n(r)} 0 0 {sweep} {_pts(q)}" stroke-width="0.9"/>'


def _dimension(
    c: Canvas, name: str, text: str, p: Pt, q: Pt, p2: Pt, q2: Pt, side: tuple[int, int]
) -> None:
    """Add extension lines p -> p2, q -> q2, the dimension line p2 <-> q2 and its label."""
    mid = ((p2[0] + q2[0]) / 2, (p2[1] + q2[1]) / 2)
    h1, e1, t1 = _head(mid, p2, 6)
    h2, e2, t2 = _head(mid, q2, 6)
    main = _line(e1, e2, 0.8).replace("<path ", '<path class="dimension-line" ')
    body = _line(p, p2, 0.6) + _line(q, q2, 0.6) + main + h1 + h2
    c.group("dimension", name, body, (p, p2), (q, q2), (p2, q2), (*t1, t1[0]), (*t2, t2[0]))
    c.label(name, text, mid, [side])


def _qtext(solution: Solution, name: str) -> str:
    """Return ``α = 30°`` for a given, ``h = ?`` for an asked quantity, else the symbol."""
    scene, spec = solution.scene, QUANTITIES[name]
    if name in scene.variant.determine:
        return f"{spec.label} = ?"
    if name in scene.variant.given or name in scene.scheme.fixed:
        value = solution.values[name]
        if spec.si_unit == "rad":
            return f"{spec.label} = {math.degrees(value):.4g}°"
        if spec.display_unit == "kN":
            return f"{spec.label} = {value / 1000:.4g} kN"
        return f"{spec.label} = {value:.4g} {spec.si_unit}".rstrip()
    if name in scene.variant.nonzero:
        return f"{spec.label} ≠ 0"
    return spec.label


def _relation_text(rel: str) -> str:
    """Return ``v_B = 2*v_A`` as the figure prints it: ``v_B = 2v_A``."""
    return rel.replace("*", "").replace(" ", "").replace("=", " = ")


# --------------------------------------------------------------------------- drawing


def draw(solution: Solution) -> str:
    """Return the variant's figure as a standalone SVG document (byte-identical for equal input)."""
    lay, v, scene = layout(solution), solution.values, solution.scene
    sc, pts, u, asked = scene.scheme, lay.points, lay.u, scene.variant.determine
    n = (-u[1], u[0])  # normal of AB, into the ground
    A, B = pts["A"], pts["B"]

    def q(name: str) -> str:
        return _qtext(solution, name)

    c = Canvas()
    title = f"Task 8.1, variant {scene.variant.variant}: {sc.title}"
    for name, poly in lay.surfaces:
        svg, ticks = _hatch(poly)
        c.group("support", name, svg, poly)
        c.segments += ticks
    ab = math.hypot(B[0] - A[0], B[1] - A[1])

    # the sliding body on AB (scheme 3: the motorcycle, a cart on two wheels), pushed by P
    m = _along(A, u, 0.42 * ab)
    if sc.drive:
        wheels = [_along(m, u, k, n, -4.5) for k in (-7.0, 7.0)]
        frame = [_along(m, u, a, n, b) for a, b in ((-10, -8), (10, -8), (8, -16), (-6, -16))]
        body = f'<polygon points="{_pts(*frame)}" fill="white" stroke-width="1.2"/>'
        body += "".join(
            f'<circle cx="{_n(w[0])}" cy="{_n(w[1])}" r="4.5" fill="white" stroke-width="1.2"/>'
            for w in wheels
        )
        c.group("body", "motorcycle", body, (*frame, frame[0]))
        c.segments += [
            seg for w in wheels for seg in itertools.pairwise(_arc_pts(w, 4.5, 0, 2 * math.pi, 8))
        ]
        tail, tip = _along(m, u, 14, n, -11), _along(m, u, 50, n, -11)
        if v.get("P") != 0:  # P = 0: the engine is off, no force to draw
            _arrow(c, "force", "P", tail, tip, 1.6)
        c.label("P", q("P"), tip, [(1, -1), (0, -1)])
    else:
        frame = [_along(m, u, a, n, b) for a, b in ((-8, 0), (8, 0), (8, -12), (-8, -12))]
        c.group(
            "body",
            "body",
            f'<polygon points="{_pts(*frame)}" fill="white" stroke-width="1.2"/>',
            (*frame, frame[0]),
        )

    # the path B -> C with the sense of motion, and the landing velocity
    if lay.path:
        b, k, e = lay.path
        curve: list[Pt] = [
            ((1 - t) ** 2 * b[0] + 2 * t * (1 - t) * k[0] + t * t * e[0],
             (1 - t) ** 2 * b[1] + 2 * t * (1 - t) * k[1] + t * t * e[1])
            for t in (j / 24 for j in range(25))
        ]  # fmt: skip
        head, _, tri = _head(curve[11], curve[13], 8)
        d = f"M {_pts(b)} Q {_pts(k)} {_pts(e)}"
        c.group(
            "coordinate",
            PATH,
            f'<path d="{d}" stroke-width="1.4" stroke-dasharray="6 4"/>{head}',
            curve,
            (*tri, tri[0]),
        )
    # axes x, y at B (the path's equation is y(x), x right, y down from B)
    _arrow(c, "coordinate", "x", B, (B[0] + 58, B[1]), 1.0)
    _arrow(c, "coordinate", "y", B, (B[0], B[1] + 58), 1.0)
    # alpha at A, between the horizontal and AB
    if sc.ramp != "level":
        r = min(30.0, 0.3 * ab)
        a1 = math.atan2(u[1], u[0])
        c.group("angle", "alpha", _line(A, (A[0] + r + 14, A[1]), 0.6, "3 3") + _arc(A, r, 0.0, a1),
                (A, (A[0] + r + 14, A[1])), _arc_pts(A, r, 0.0, a1))  # fmt: skip
    # beta at B, between the horizontal (the x axis) and the face BD
    if sc.target in ("slope", "ledge") and "C" in pts:
        r = 40.0
        c.group("angle", "beta", _arc(B, r, 0.0, v["beta"]), _arc_pts(B, r, 0.0, v["beta"]))
    # velocities: v_A on AB at A (free side), v_B at B along AB, v_C at C along the path
    va = v.get("v_A", 0.0)
    if va > 0 or "v_A" in asked:
        tail = _along(A, u, 4, n, -7)
        tip_a = _along(A, u, min(46.0, 0.35 * ab), n, -7)
        _arrow(c, "coordinate", "v_A", tail, tip_a, 1.8)
    if lay.path:
        tip_b = _along(B, u, 46)
        _arrow(c, "coordinate", "v_B", B, tip_b)
    if "C" in pts and lay.path:
        C = pts["C"]
        slope = lay.c1 + 2 * lay.c2 * v["d"]
        tip_c = _along(C, (1 / math.hypot(1, slope), slope / math.hypot(1, slope)), 34)
        _arrow(c, "coordinate", "v_C", C, tip_c)

    # dimensions: l along AB on the ground side (above AB when AB is level), d above, h right, b
    side = -1 if sc.ramp == "level" else 1
    off = 22.0 * side
    _dimension(c, "l", q("l"), A, B, _along(A, n, 0, n, off), _along(B, n, 0, n, off),
               (round(math.copysign(1, n[0] * side)) if abs(n[0]) > 0.3 else 0, 1 if side > 0 else -1))  # fmt: skip
    if "C" in pts:
        C = pts["C"]
        geometry = [p for s in c.segments for p in s]
        right = max(p[0] for p in geometry) + 14
        top = min(p[1] for p in geometry if p[0] > B[0] - 2) - 26
        top = max(top, 30.0)
        _dimension(c, "h", q("h"), B, C, (right, B[1]), (right, C[1]), (1, 0))
        _dimension(c, "d", q("d"), B, C, (B[0], top), (C[0], top), (0, -1))
        if sc.target == "ledge":
            D, E = pts["D"], pts["E"]
            c.group(
                "dimension", "ED", _line(B, E, 0.6, "3 3") + _line(E, D, 0.6, "3 3"), (B, E), (E, D)
            )
            low = max(p[1] for _, poly in lay.surfaces for p in poly if p[0] <= C[0] + 1) + 16
            _dimension(c, "b", q("b"), D, C, (D[0], low), (C[0], low), (0, 1))

    # points: a dot each, then every label at its first free spot
    named = ["A", "B", *(p for p in ("C", "D", "E") if p in pts)]
    for p in named:
        x, y = pts[p]
        c.group("label", p, f'<circle cx="{_n(x)}" cy="{_n(y)}" r="2.2" fill="black" stroke="none"/>',
                ((x - 2.2, y - 2.2), (x + 2.2, y - 2.2), (x + 2.2, y + 2.2), (x - 2.2, y + 2.2), (x - 2.2, y - 2.2)))  # fmt: skip
    info = [q(k) for k in ("tau", "f", "M") if q(k) != QUANTITIES[k].label]
    info += [_relation_text(r) for r in scene.variant.relations]
    if info:
        c.place("AB data", "AB: " + ", ".join(info), (8, 18), SMALL)
    foot = H - 10
    if lay.schematic:
        c.place("scale", "schematic: not to scale", (8, foot), SMALL)
    else:
        bar = 10 ** math.floor(math.log10(60 / lay.scale))
        bar *= next(m for m in (5, 2, 1) if m * bar * lay.scale <= 90)
        c.group(
            "dimension",
            "scale",
            f'<path d="M 8,{foot - 8} v 4 h {_n(bar * lay.scale)} v -4" stroke-width="1"/>',
        )
        c.place("scale", f"{bar:g} m (to scale)", (14 + bar * lay.scale, foot), SMALL)
    for row, note in enumerate(lay.notes):
        c.place("note", note, (8, foot - 18 * (len(lay.notes) - row)), SMALL)

    toward = {"down": (-1, -1), "up": (-1, 1), "level": (-1, -1)}[sc.ramp]
    c.label("A", "A", A, [toward, (-1, 0)])
    c.label("B", "B", B, [(-1, -1), (0, -1), (1, -1)] if sc.ramp != "up" else [(0, -1), (-1, -1)])
    for p in ("C", "D", "E"):
        if p in pts:
            c.label(p, p, pts[p], [(1, -1), (-1, -1), (1, 1)])

    def beside(name: str, tail: Pt, tip: Pt, side: float) -> None:
        """Label an arrow: past its tip, else beside it (``side`` of its normal first)."""
        text = q(name)
        e = (tip[0] - tail[0], tip[1] - tail[1])
        length = math.hypot(*e) or 1.0
        e = (e[0] / length, e[1] / length)
        normal = (-e[1] * side, e[0] * side)
        w, h = text_width(text), FONT + DESCENT
        past = abs(e[0]) * w / 2 + abs(e[1]) * h / 2 + 5
        across = abs(normal[0]) * w / 2 + abs(normal[1]) * h / 2 + 5
        spots = [tip, _along(tip, e, past)]
        for f in (1.0, 0.75, 0.5):
            at = _along(tail, e, f * length)
            spots += [_along(at, normal, across), _along(at, normal, -across)]
        c.label(name, text, [(x, y - DESCENT / 2) for x, y in spots], [(0, 0)])

    if va > 0 or "v_A" in asked:
        beside("v_A", _along(A, u, 4, n, -7), tip_a, -1)
    else:
        c.label("v_A", q("v_A"), A, [(-1, 1), (0, 1), (0, -1)])
    if lay.path:
        beside("v_B", B, tip_b, -1)
    if "C" in pts and lay.path:
        beside("v_C", pts["C"], tip_c, 1)
    if sc.ramp != "level":
        mid = math.atan2(u[1], u[0]) / 2
        r = min(30.0, 0.3 * ab)
        spots = [_along(A, (math.cos(mid), math.sin(mid)), r + k) for k in (2, 14, 28)]
        spots.append((A[0] + r + 8, A[1]))  # else beside the reference line, off the angle
        off = 1 if u[1] < 0 else -1
        c.label("alpha", q("alpha"), spots, [(0, 0), (1, 0), (0, off), (1, off)])
    if sc.target in ("slope", "ledge") and "C" in pts:
        be = v["beta"]  # inside the angle, else just below its face BD
        rays = [be * f for f in (0.5, 0.35, 0.65)] + [be + 0.35]
        spots = [_along(B, (math.cos(a), math.sin(a)), r) for a in rays for r in (46, 62, 80, 100)]
        c.label("beta", q("beta"), spots, [(0, 0), (1, 0)])
    if lay.path:
        tags = [("T", q("T"))] if "T" in asked or "T" in scene.variant.given else []
        tags += [(PATH, "y(x) = ?")] if PATH in asked else []
        for name, text in tags:  # beside the path, near its middle
            spots = [curve[k] for k in (12, 14, 10, 16, 8, 18, 6, 20)]
            c.label(name, text, spots, [(1, -1), (-1, 1), (1, 1), (-1, -1)])
    c.label("x", "x", (B[0] + 58, B[1]), [(1, -1), (1, 1), (0, -1)])
    c.label("y", "y", (B[0], B[1] + 58), [(-1, 1), (1, 1), (-1, 0), (1, 0)])

    scale = "schematic" if lay.schematic else "true"
    head = (
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {W} {H}" width="{W}" height="{H}" '
        f'data-scale="{scale}" font-family="DejaVu Sans, Arial, Helvetica, sans-serif" '
        'stroke="black" fill="none">\n'
        f"<title>{escape(title)}</title>\n"
        f'<rect x="0" y="0" width="{W}" height="{H}" fill="white" stroke="none"/>'
    )
    return "\n".join([head, *c.parts, *c.labels, "</svg>\n"])
