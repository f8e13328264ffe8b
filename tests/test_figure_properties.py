"""The figure contract, checked from the SVG of every bundled variant of tasks 8.2-8.6.

For each figure (:mod:`dynagrade.figcheck`): well-formed, canvas size, every element with its
role and name, no body hidden under filled elements drawn later, every thread end on a body's
outline or a support, no two labels overlapping, text >= 12 px; labelled: every body's number,
every point the variant's text names (a body the text calls by its points, "the crank OA", by
that name), every geometric given of the scene; every coordinate drawn
with an arrow; no label box crossing a drawn line (issue 9).  Today's figures of 8.2 v5 and
8.6 v5 (before the fix) are kept under ``tests/data/figures`` and must fail the same checks.
"""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import pytest
from shapely.geometry import Polygon

from dynagrade import figcheck, svgread
from dynagrade.scene.figure_names import geometric_parameters, named_points, sheet_names
from dynagrade.tasks.registry import get_task

DATA = Path(__file__).parent / "data" / "figures"
TASKS = ("8.2", "8.3", "8.4", "8.5", "8.6")
CASES = [(t, v) for t in TASKS for v in get_task(t).variant_ids()]


@cache
def figure(task: str, variant: str) -> tuple[str, list[str], list[str]]:
    """Return a variant's SVG, the labels it needs and its coordinates."""
    t = get_task(task)
    path = t.load(variant)
    record, model = t.hooks.model(path)  # type: ignore[attr-defined]
    scene = model.scene
    text = ". ".join([record.title, record.picture, *getattr(record, "configuration", [])])
    aliases = sheet_names(scene, text)  # "the crank OA": labelled OA, never by its number 1
    needed = [aliases.get(b.name, b.name) for b in scene.bodies]
    needed += named_points(f"{record.title}. {record.picture}")
    needed += geometric_parameters(scene)
    return t.figure(path), needed, list(scene.coordinates)


def test_every_variant_is_covered() -> None:
    assert len(CASES) == 155


@pytest.mark.parametrize(  # every 8th figure by default (20 of 155: ~125 CPU-s cold for all), all under slow
    ("task", "variant"),
    [
        pytest.param(t, v, id=f"{t}-v{v}", marks=() if i % 8 == 0 else pytest.mark.slow)
        for i, (t, v) in enumerate(CASES)
    ],
)
def test_figure_meets_the_contract(task: str, variant: str) -> None:
    svg, needed, coordinates = figure(task, variant)
    problems = figcheck.check(svg, labels=needed, coordinates=coordinates)
    assert problems == []


@pytest.mark.parametrize(  # every 8th figure by default (20 of 155: ~125 CPU-s cold for all), all under slow
    ("task", "variant"),
    [
        pytest.param(t, v, id=f"{t}-v{v}", marks=() if i % 8 == 0 else pytest.mark.slow)
        for i, (t, v) in enumerate(CASES)
    ],
)
def test_no_label_crosses_a_line(task: str, variant: str) -> None:
    root, problems = figcheck.parse(figure(task, variant)[0])
    assert root is not None, problems
    assert figcheck.labels_crossing_lines(root) == []


@pytest.mark.parametrize(
    ("task", "variant"), CASES[::10], ids=[f"{t}-v{v}" for t, v in CASES[::10]]
)
def test_figure_is_deterministic(task: str, variant: str) -> None:
    t = get_task(task)
    # Drawn anew by the task module itself: the cached figure would be compared with itself.
    assert t.inner.figure(t.load(variant)) == figure(task, variant)[0]


@pytest.mark.parametrize(("task", "variant"), [("8.2", "5"), ("8.6", "5")])
def test_todays_figures_failed_and_the_new_ones_pass(task: str, variant: str) -> None:
    old = (DATA / f"old_{task}_v{int(variant):02d}.svg").read_text(encoding="utf-8")
    svg, needed, coordinates = figure(task, variant)
    before = figcheck.check(old, labels=needed, coordinates=coordinates)
    assert any("data-role" in p or "role" in p for p in before)
    assert any("no label named" in p for p in before)
    assert any("coordinate" in p for p in before)
    assert figcheck.check(svg, labels=needed, coordinates=coordinates) == []


@pytest.mark.parametrize("variant", ["1", "5", "9", "11", "12", "20", "22", "26"])
def test_a_crank_is_named_as_the_sheet_names_it(variant: str) -> None:
    """8.3: the text says "the crank OA" and never "1": the figure prints OA along the crank's
    arm (once: the OA dimension carries no second text) and no number 1."""
    svg = figure("8.3", variant)[0]
    root, _ = figcheck.parse(svg)
    assert root is not None
    texts = [(t.name, figcheck.text_of(t)) for t in figcheck.drawn(root)
             if t.tag == "text" and t.role == "label"]  # fmt: skip
    assert [x for x in texts if x[1] == "OA"] == [("OA", "OA")]
    assert "1" not in {x[1] for x in texts}


def _items(task: str, variant: str) -> list[svgread.Drawn]:
    root, problems = figcheck.parse(figure(task, variant)[0])
    assert root is not None, problems
    return svgread.drawn(root)


def _bearings(items: list[svgread.Drawn]) -> list[list[tuple[float, float]]]:
    """Return the triangle (apex first, then the base) of every bearing of a fixed axle."""
    return [svgread.points_attr(i.element) for i in items
            if i.role == "support" and (i.name or "").startswith("axle-") and i.tag == "polygon"]  # fmt: skip


def _rings_checked(task: str, variant: str) -> int:
    """Assert no bearing of the figure lies inside a fixed ring; return how many rings it has."""
    items = _items(task, variant)
    rings = 0
    for fixed in [(i.name or "")[len("fixed-"):] for i in items
                  if i.role == "support" and (i.name or "").startswith("fixed-")]:  # fmt: skip
        circles = [i.element for i in items
                   if i.role == "body" and i.name == fixed and i.tag == "circle"]  # fmt: skip
        ring = max(circles, key=lambda c: float(c.get("r", "0")))
        cx, cy, r = (float(ring.get(k, "0")) for k in ("cx", "cy", "r"))
        rings += 1
        for triangle in _bearings(items):
            assert all(math.dist(p, (cx, cy)) > r for p in triangle), (task, variant)
    return rings


PLANETARY = ["5", "16", "18", "22", "25"]
"""The 8.2 variants whose scene has a fixed ring (the planetary gears)."""


@pytest.mark.parametrize("variant", PLANETARY)
def test_no_bearing_stands_inside_a_fixed_ring(variant: str) -> None:
    """8.2's planetary gears: the sun's axle is borne outside the fixed ring (the frame), not on
    a bearing drawn inside it among the wheels."""
    assert _rings_checked("8.2", variant) >= 1


@pytest.mark.slow
def test_no_bearing_stands_inside_a_fixed_ring_in_any_figure() -> None:
    """The same over all 155 figures; the rings found are exactly the planetary gears'."""
    found = [(t, v) for t, v in CASES if _rings_checked(t, v)]
    assert found == [("8.2", v) for v in PLANETARY]


@pytest.mark.parametrize(("task", "variant"), [("8.5", "20"), ("8.5", "6"), ("8.4", "example")])
def test_a_bearing_stands_level_or_plumb_where_there_is_room(task: str, variant: str) -> None:
    """The bearing's axis (apex to the middle of its base) is vertical or horizontal, and its
    triangle is crossed by no thread (they are drawn after it)."""
    items = _items(task, variant)
    for apex, b1, b2 in _bearings(items):
        mid = ((b1[0] + b2[0]) / 2, (b1[1] + b2[1]) / 2)
        assert min(abs(mid[0] - apex[0]), abs(mid[1] - apex[1])) < 0.05
        tri = Polygon([apex, b1, b2])
        for i in items:
            if i.role == "thread":
                assert not svgread.geometry(i).crosses(tri), i.name


@pytest.mark.parametrize(
    ("task", "variant"), [("8.6", "11"), ("8.6", "20"), ("8.6", "22"), ("8.6", "30")]
)
def test_a_turn_is_not_drawn_alongside_its_couple(task: str, variant: str) -> None:
    """A wheel turned by a couple whose rotation is a coordinate: the two curved arrows stand on
    different sides (drawn 11 px apart side by side they read as one crowded double arc)."""
    items = _items(task, variant)
    arcs = {(i.role, i.name): svgread.geometry(i) for i in items
            if i.role in ("coordinate", "couple") and i.tag == "path"}  # fmt: skip
    pairs = [("phi1", "M1"), ("phi2", "M2"), ("phi", "M")]
    found = 0
    for q, m in pairs:
        if ("coordinate", q) in arcs and ("couple", m) in arcs:
            found += 1
            assert arcs[("coordinate", q)].distance(arcs[("couple", m)]) > 15
    assert found
