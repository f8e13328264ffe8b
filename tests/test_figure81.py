"""The drawn figure of every task 8.1 variant: the figure contract, labels, scale, the path."""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

from dynagrade import figcheck
from dynagrade.tasks.t81.figure import MIN_AB, SCHEMATIC_RATIO, draw, layout
from dynagrade.tasks.t81.scene import PATH, QUANTITIES
from dynagrade.tasks.t81.solver import VARIANTS_DIR, Solution, load_scene, solve

NS = "{http://www.w3.org/2000/svg}"
FILES = sorted(  # variant files: every YAML here with a "variant" key (not schemes, not task)
    p for p in VARIANTS_DIR.glob("*.yaml") if "variant" in (yaml.safe_load(p.read_text()) or {})
)
IDS = [p.stem for p in FILES]
STATEMENT = yaml.safe_load((VARIANTS_DIR / "task.yaml").read_text())["statement"]
_SOLVED: dict[Path, Solution] = {}


def solved(path: Path) -> Solution:
    if path not in _SOLVED:
        _SOLVED[path] = solve(load_scene(path), "numeric")
    return _SOLVED[path]


def landing(sol: Solution) -> bool:
    return "d" in sol.values and "h" in sol.values


def expected_labels(sol: Solution) -> list[str]:
    """Return the labels a student needs: named points, geometric data, velocities, axes."""
    sc, var = sol.scene.scheme, sol.scene.variant
    text = " ".join([sc.picture, var.source])
    points = sorted({ch for word in re.findall(r"\b[A-E]{1,2}\b", text) for ch in word})
    if not landing(sol):  # no C without a landing surface (the figure says so)
        points = [p for p in points if p != "C"]
    geometric = ["l"] + (["alpha"] if sc.ramp != "level" else [])
    if landing(sol):
        geometric += ["d", "h"] + (["beta"] if sc.target in ("slope", "ledge") else [])
        geometric += ["b"] if sc.target == "ledge" else []
    velocities = ["v_A", "v_B"] + (["v_C"] if landing(sol) else [])
    asked = [n for n in var.determine if n in ("T", PATH)]
    return points + geometric + velocities + asked + ["x", "y"]


def test_there_are_variants() -> None:
    assert len(FILES) == 31


def test_expected_labels_read_the_picture() -> None:
    """Scheme 1 names the plane BD, the example its points D and E: both must be labelled."""
    assert "D" in expected_labels(solved(VARIANTS_DIR / "v01.yaml"))
    assert {"D", "E", "b", "beta"} <= set(expected_labels(solved(VARIANTS_DIR / "example.yaml")))
    assert "alpha" not in expected_labels(solved(VARIANTS_DIR / "v26.yaml"))  # AB level
    assert "A" in STATEMENT and "B" in STATEMENT and "C" in STATEMENT


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_figure_meets_the_contract(path: Path) -> None:
    sol = solved(path)
    svg = draw(sol)
    assert svg == draw(sol), "not deterministic"
    coordinates = ["x", "y", "v_B"] + (["v_C"] if landing(sol) else [])
    problems = figcheck.check(svg, labels=expected_labels(sol), coordinates=coordinates)
    root, _ = figcheck.parse(svg)
    assert root is not None
    problems += figcheck.labels_crossing_lines(root)
    assert problems == []


def shapes(root: ET.Element, role: str, name: str | None = None) -> list:
    return [
        figcheck.geometry(i)
        for i in figcheck.drawn(root)
        if i.role == role and (name is None or i.name == name) and i.tag in figcheck.SHAPES
    ]


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_velocities_cross_no_dimension(path: Path) -> None:
    """v_A, v_B, v_C stay clear of the dimension lines (8.1 v11: v_B crossed d's line)."""
    root, _ = figcheck.parse(draw(solved(path)))
    assert root is not None
    dims = [
        figcheck.geometry(i)
        for i in figcheck.drawn(root)
        if i.role == "dimension" and i.element.get("class") == "dimension-line"
    ]
    assert dims
    for name in ("v_A", "v_B", "v_C"):
        for arrow in shapes(root, "coordinate", name):
            assert not any(arrow.intersects(d) for d in dims), name


def texts(root: ET.Element) -> dict[str, str]:
    return {t.get("data-name", ""): "".join(t.itertext()) for t in root.iter(f"{NS}text")}


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_values_and_questions_are_shown(path: Path) -> None:
    sol = solved(path)
    svg = draw(sol)
    assert not re.search(r"nan|inf", svg, re.IGNORECASE)
    shown = " | ".join(texts(ET.fromstring(svg)).values())
    for name in sol.scene.variant.determine:  # every asked quantity is marked "= ?"
        label = "y(x)" if name == PATH else QUANTITIES[name].label.replace("_", "")
        assert f"{label} = ?" in shown, name
    for name in sol.scene.variant.given:  # every given is shown with its value
        label = QUANTITIES[name].label.replace("_", "")
        assert re.search(rf"(^|[ (|]){re.escape(label)} = [0-9]", shown), name
    for name in sol.scene.variant.nonzero:
        assert f"{QUANTITIES[name].label} ≠ 0" in shown, name


def dot(root: ET.Element, name: str) -> tuple[float, float] | None:
    for g in root.iter(f"{NS}g"):
        if g.get("data-role") == "label" and g.get("data-name") == name:
            (c,) = g.iter(f"{NS}circle")
            return float(c.get("cx", "nan")), float(c.get("cy", "nan"))
    return None


def span_ratio(sol: Solution) -> float:
    """Return l / (the span of the flight B -> C: B, its end and its apex), in metres."""
    lay = layout(sol)
    assert lay.path
    end = lay.world(lay.path[2])
    core = [(0.0, 0.0), end]
    apex = -lay.c1 / (2 * lay.c2)
    if 0 < apex < end[0]:
        core.append((apex, lay.c1 * apex + lay.c2 * apex**2))
    span = max(max(p[i] for p in core) - min(p[i] for p in core) for i in (0, 1))
    return sol["l"] / span


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_scale_only_where_it_reads(path: Path) -> None:
    sol = solved(path)
    lay, root = layout(sol), ET.fromstring(draw(sol))
    A, B = dot(root, "A"), dot(root, "B")
    assert A is not None and B is not None
    ab = math.dist(A, B)
    assert ab >= MIN_AB, "AB collapses"
    schematic = lay.schematic
    if not (1 / SCHEMATIC_RATIO <= span_ratio(sol) <= SCHEMATIC_RATIO):
        assert schematic, "AB and the flight differ too much in size to share one scale"
    assert root.get("data-scale") == ("schematic" if schematic else "true")
    shown = " | ".join(texts(root).values())
    assert ("not to scale" in shown) is schematic and ("(to scale)" in shown) is not schematic
    if not schematic:  # to scale: AB's drawn length is l at the flight's scale
        assert ab == pytest.approx(sol["l"] * lay.scale, abs=0.02)
    else:
        assert ab == pytest.approx(sol["l"] * lay.ramp_scale, abs=0.02)


@pytest.mark.parametrize(("variant", "schematic"), [("v10", True), ("v11", True), ("v01", False)])
def test_issue_cases(variant: str, schematic: bool) -> None:
    """v10's 2.5 m ramp beside d = 50 m and v11's 40 m ramp beside d = 3 m are schematic."""
    assert layout(solved(VARIANTS_DIR / f"{variant}.yaml")).schematic is schematic


def tolerance(lay, x: float) -> float:
    """Return how far (m, vertically) a point 0.01 px off the curve is, with coordinates to 0.01 px."""
    return 0.01 * (1 + abs(lay.c1 + 2 * lay.c2 * x)) / lay.scale


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_landing_point_on_drawn_path(path: Path) -> None:
    sol = solved(path)
    lay, root = layout(sol), ET.fromstring(draw(sol))
    (path_el,) = [
        p for g in root.iter(f"{NS}g") if g.get("data-name") == PATH for p in g.iter(f"{NS}path")
    ]
    m = re.fullmatch(r"M (\S+),(\S+) Q (\S+),(\S+) (\S+),(\S+)", path_el.get("d", ""))
    assert m
    b, c, e = (tuple(float(m[i]) for i in (k, k + 1)) for k in (1, 3, 5))
    assert b == dot(root, "B")
    for t in (0.0, 0.25, 0.5, 0.75, 1.0):  # the drawn Bezier is the solver's parabola
        px = tuple((1 - t) ** 2 * b[i] + 2 * t * (1 - t) * c[i] + t * t * e[i] for i in (0, 1))
        x, y = lay.world(px)
        assert y == pytest.approx(lay.c1 * x + lay.c2 * x * x, abs=tolerance(lay, x))
    if landing(sol):
        drawn_c = dot(root, "C")
        assert drawn_c == pytest.approx(e, abs=0.006)  # the path ends at the drawn C
        x, y = lay.world(drawn_c)
        assert (x, y) == pytest.approx((sol["d"], sol["h"]), abs=0.01 / lay.scale)
        if sol.scene.scheme.target == "slope":  # and C is on the drawn slope BD
            (x0, y0), (x1, y1) = dict(lay.surfaces)["BD"]
            assert (drawn_c[1] - y0) * (x1 - x0) == pytest.approx(
                (y1 - y0) * (drawn_c[0] - x0), abs=2 * math.hypot(x1 - x0, y1 - y0)
            )
    else:
        assert dot(root, "C") is None


def test_text_is_escaped() -> None:
    sol = solved(VARIANTS_DIR / "v01.yaml")
    scheme = sol.scene.scheme.model_copy(update={"title": "a < b & c"})
    scene = sol.scene.model_copy(update={"scheme": scheme})
    svg = draw(Solution(scene, sol.values, sol.method, sol.plan, sol.physics))
    assert "a &lt; b &amp; c" in svg
    ET.fromstring(svg)
