"""Render a :class:`~dynagrade.scene.figure.Layout` as the SVG a student solves from.

Drawing order (nothing filled is drawn over a smaller body)::

    surfaces (hatched) -> filled bodies, largest first -> rods, arms -> incline angles (on a
    body that carries the face, too) -> bearings (outside the wheel, on the free side, strut
    to the centre) -> threads, anchors -> springs, walls -> brake shoes, forces, couples ->
    axle dots -> coordinates -> angles and dimensions -> labels

Labels are placed last, most important first (body numbers, forces, coordinates, givens,
points), each on the first free spot around its anchor (:class:`~.figure_svg.Canvas`).
What the text names but the drawing cannot place is listed in ``data-unplaced`` on the root.

The parts, by mechanics: :mod:`.figure_bodies` (wheels, boxes, hulls, racks, rods, screws),
:mod:`.figure_supports` (surfaces, bearings, pivots), :mod:`.figure_elastic` (threads, linear
and spiral springs), :mod:`.figure_forces` (forces, couples, coordinates), :mod:`.figure_givens`
(radii, dimensions, angles), :mod:`.figure_points` (named points); :mod:`.figure_marks` holds
the label queue they share.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from xml.sax.saxutils import escape

from dynagrade.scene.figure import Pt, W, layout
from dynagrade.scene.figure_bodies import draw_bodies
from dynagrade.scene.figure_elastic import draw_springs, draw_threads
from dynagrade.scene.figure_forces import draw_coordinates, draw_forces
from dynagrade.scene.figure_givens import draw_givens
from dynagrade.scene.figure_marks import Marks, circle_lines
from dynagrade.scene.figure_names import called, sheet_names
from dynagrade.scene.figure_points import draw_points
from dynagrade.scene.figure_supports import draw_bearings, draw_inclines, draw_surfaces
from dynagrade.scene.figure_svg import SIZE, Canvas, circle, n2
from dynagrade.scene.model import Model


def render(
    model: Model,
    values: Mapping[str, float],
    *,
    q: Sequence[float] | None = None,
    labels: Mapping[str, str] | None = None,
    notes: Sequence[str] = (),
    text: str = "",
    links: Sequence[tuple[str, Pt, Pt]] = (),
) -> str:
    """Return the scene at q (default 0) as a standalone SVG (byte-identical for equal input).

    ``text``: the variant's title and picture (the points it names, what it calls a body);
    ``links``: extra bars of bodies (world ends), e.g. a crank's arm or links joined by pins."""
    lay = layout(model, values, q, notes=len(notes), text=text)
    names = {b.name: (labels or {}).get(b.name, b.name) for b in model.scene.bodies}
    h = lay.height
    cv = Canvas(W, h)
    marks = Marks()
    shapes = lay.shapes
    draw_surfaces(cv, lay)
    kinds = {b.name: called(text, b.name) for b in model.scene.bodies}
    draw_bodies(cv, lay, names, marks, links, kinds, sheet_names(model.scene, text))
    draw_inclines(cv, lay, marks)
    draw_bearings(cv, lay, model)
    draw_threads(cv, lay, model)
    draw_springs(cv, lay, marks)
    draw_forces(cv, lay, marks)
    dots: list[Pt] = []
    for name, sh in shapes.items():  # axle dots last: a smaller wheel never hides them
        if sh.kind == "circle" and all(math.dist(sh.centre, p) > 1.0 for p in dots):
            dots.append(sh.centre)
            cv.add("body", name, circle(sh.centre, 2.2, 'fill="black" stroke="none"'),
                   circle_lines(sh.centre, 2.2))  # fmt: skip
    draw_coordinates(cv, lay, model, marks)
    draw_givens(cv, lay, model, values, marks)
    draw_points(cv, lay, model, text, marks)
    for _, lab in sorted(marks.queue, key=lambda t: t[0]):
        if lab.fixed:
            w = 0.6 * SIZE * len(lab.text)
            box = (lab.anchor[0] - w / 2, lab.anchor[1] - SIZE / 2,
                   lab.anchor[0] + w / 2, lab.anchor[1] + SIZE / 2)  # fmt: skip
            if cv.free(box, 0.0) < 1.0:
                cv.labels.append(box)
                cv.add("label", lab.name,
                       f'<text x="{n2(lab.anchor[0])}" y="{n2(box[3])}" '
                       f'text-anchor="middle" font-size="{SIZE}" fill="black" stroke="none">'
                       f"{escape(lab.text)}</text>")  # fmt: skip
                continue
        cv.label(lab.anchor, lab.text, lab.name, dist=lab.dist, prefer=lab.prefer)
    for k, note in enumerate(notes):
        cv.note((8, h - 8 - 16 * (len(notes) - 1 - k)), note)
    small = [n for n, sh in shapes.items() if sh.kind == "circle" and sh.radius < 5.0]
    scale = "schematic" if small else "true"
    attrs = f' data-scale="{scale}"'
    if marks.unplaced:
        attrs += f' data-unplaced="{escape(" ".join(marks.unplaced))}"'
    head_ = (
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {W} {h}" width="{W}" height="{h}" '
        'font-family="DejaVu Sans, Arial, Helvetica, sans-serif" stroke="black" fill="none"'
        f"{attrs}>\n<title>{escape(model.scene.title)}</title>"
    )
    return head_ + "\n" + "\n".join(cv.out) + "\n</svg>\n"
