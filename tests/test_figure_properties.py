"""The figure contract, checked from the SVG of every bundled variant of tasks 8.2-8.6.

For each figure (:mod:`dynagrade.figcheck`): well-formed, canvas size, every element with its
role and name, no body hidden under filled elements drawn later, every thread end on a body's
outline or a support, no two labels overlapping, text >= 12 px; labelled: every body's number,
every point the variant's text names, every geometric given of the scene; every coordinate drawn
with an arrow; no label box crossing a drawn line (issue 9).  Today's figures of 8.2 v5 and
8.6 v5 (before the fix) are kept under ``tests/data/figures`` and must fail the same checks.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

from dynagrade import figcheck
from dynagrade.scene.figure_names import geometric_parameters, named_points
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
    needed = [b.name for b in scene.bodies]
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
    assert t.figure(t.load(variant)) == figure(task, variant)[0]


@pytest.mark.parametrize(("task", "variant"), [("8.2", "5"), ("8.6", "5")])
def test_todays_figures_failed_and_the_new_ones_pass(task: str, variant: str) -> None:
    old = (DATA / f"old_{task}_v{int(variant):02d}.svg").read_text(encoding="utf-8")
    svg, needed, coordinates = figure(task, variant)
    before = figcheck.check(old, labels=needed, coordinates=coordinates)
    assert any("data-role" in p or "role" in p for p in before)
    assert any("no label named" in p for p in before)
    assert any("coordinate" in p for p in before)
    assert figcheck.check(svg, labels=needed, coordinates=coordinates) == []
