"""The scene figure: well-formed, deterministic SVG, to scale, with the threads where they touch."""

from __future__ import annotations

import itertools
import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

from dynagrade import figcheck, svgread
from dynagrade.scene.figure import BOX, MB, MT, H, W, _add, draw, layout, outline
from dynagrade.scene.figure_names import force_letter, geometric_parameters, named_points
from dynagrade.scene.figure_svg import pretty_expr, seg_dist
from dynagrade.scene.model import Model, Scene
from dynagrade.tasks.t82 import solver
from dynagrade.tasks.t82.scene import table

ROOT = Path(__file__).parent.parent
SCENES = Path(__file__).parent / "scenes"
V82 = dict(m1=1.0, R2=0.12, r2=0.06, i2=0.08, R3=0.12, r3=0.09, i3=0.10, l=0.48, R5=0.20,
           f=0.1, delta=0.002, g=9.81)  # fmt: skip
V84 = dict(m=1.0, r=0.1, f=0.2, g=9.81)


def load(name: str) -> Model:
    return Model(Scene.model_validate(yaml.safe_load((SCENES / name).read_text("utf-8"))))


def v01() -> tuple[Model, dict[str, float]]:
    path = ROOT / "variants" / "8.2" / "v01.yaml"
    variant, model = solver._model(path)
    return model, solver.values(variant, table(path.parent)[variant.variant])


@pytest.fixture(scope="module")
def cases() -> dict[str, tuple[Model, dict[str, float]]]:
    return {"82": (load("example82.yaml"), V82), "84": (load("example84.yaml"), V84), "v01": v01()}


@pytest.mark.parametrize("name", ["82", "84", "v01"])
@pytest.mark.parametrize("q", [None, [0.3]])
def test_svg_is_well_formed_deterministic_and_labelled(cases, name: str, q) -> None:  # type: ignore[no-untyped-def]
    model, values = cases[name]
    svg = draw(model, values, q=q, notes=["to scale", "a < b & c"])
    assert svg == draw(model, values, q=q, notes=["to scale", "a < b & c"])
    root = ET.fromstring(svg)
    height = int(root.get("height", ""))
    assert root.get("width") == str(W) and height <= H
    assert root.get("viewBox") == f"0 0 {W} {height}"
    assert not re.search(r"nan|inf", svg, re.IGNORECASE)
    texts = ["".join(t.itertext()) for t in root.iter("{http://www.w3.org/2000/svg}text")]
    for body in model.scene.bodies:
        assert body.name in texts
    assert "a < b & c" in texts
    # Every computed number (coordinates, radii, rotations) is written with two decimals.
    geometry = [v for e in root.iter() for k, v in e.attrib.items()
                if k in {"x", "y", "cx", "cy", "r", "points", "d", "transform"}]  # fmt: skip
    numbers = [x for v in geometry for x in re.findall(r"-?\d+(?:\.\d+)?", v)]
    assert len(numbers) > 50
    assert all(re.fullmatch(r"-?\d+\.\d\d", x) or x in {"0", "1"} for x in numbers)


def test_labels_replace_body_names(cases) -> None:  # type: ignore[no-untyped-def]
    model, values = cases["84"]
    svg = draw(model, values, labels={"1": "load A", "2": "drum"})
    texts = {
        "".join(t.itertext()) for t in ET.fromstring(svg).iter("{http://www.w3.org/2000/svg}text")
    }
    assert {"load A", "drum", "3", "4"} <= texts
    assert "1" not in texts


def test_everything_fits_the_canvas(cases) -> None:  # type: ignore[no-untyped-def]
    for model, values in cases.values():
        lay = layout(model, values)
        points = [p for _, _, a, b in lay.segments for p in (a, b)]
        points += [s.centre for s in lay.shapes.values()]
        points += [p for s in lay.surfaces for p in s.ends]
        assert all(0 < x < W and 0 < y < H for x, y in points)
        for sh in lay.shapes.values():
            if sh.kind == "circle":
                assert sh.radius < sh.centre[0] < W - sh.radius


def test_v01_thread_goes_straight_down_from_pulley_2_to_block_3(cases) -> None:  # type: ignore[no-untyped-def]
    model, values = cases["v01"]
    lay = layout(model, values)
    segs = {(n, j): (a, b) for n, j, a, b in lay.segments}
    a, b = segs[("1-2-3-ceiling", 1)]
    two, three = lay.shapes["2"], lay.shapes["3"]
    # Pulley 2's left side for a downward segment is +x: x = R2; block 3's right side is -x.
    assert a[0] == pytest.approx(b[0], abs=1e-9)
    assert a == pytest.approx((two.centre[0] + two.radius, two.centre[1]), abs=1e-9)
    assert b == pytest.approx((three.centre[0] - three.radius, three.centre[1]), abs=1e-9)
    assert three.radius / two.radius == pytest.approx(values["R3"] / values["R2"])
    # The last segment rises from block 3's right rim to the ceiling (above everything), anchored.
    c, top = segs[("1-2-3-ceiling", 2)]
    assert c == pytest.approx((three.centre[0] + three.radius, three.centre[1]), abs=1e-9)
    assert top[0] == pytest.approx(c[0]) and top[1] < two.centre[1] - two.radius
    assert lay.anchors and lay.anchors[0][0] == pytest.approx(top)
    # Load 4 hangs under block 3: from the bottom of its rim (the hook) to the top of the box.
    hook, top4 = segs[("3-4", 0)]
    four = lay.shapes["4"]
    assert hook == pytest.approx((three.centre[0], three.centre[1] + three.radius))
    assert top4 == pytest.approx((four.centre[0], four.centre[1] - BOX[1] / 2))
    # Load 1 slides on β = 60°: its box is turned with the plane, the plane marked β.
    assert lay.shapes["1"].tilt == pytest.approx(-60.0)
    assert [s.label for s in lay.surfaces] == ["β"]
    assert lay.supports == ("2",)


def test_v01_moves_with_q(cases) -> None:  # type: ignore[no-untyped-def]
    model, values = cases["v01"]
    lay0, lay1 = layout(model, values), layout(model, values, [0.4])
    # Block 3 rises half as far as load 1 travels (at the same scale or not: compare in metres).
    rise = (lay0.shapes["3"].centre[1] - lay0.origin[1]) / lay0.scale
    rise -= (lay1.shapes["3"].centre[1] - lay1.origin[1]) / lay1.scale
    assert rise == pytest.approx(0.2, abs=1e-9)


def test_84_step_pulley_and_loop(cases) -> None:  # type: ignore[no-untyped-def]
    model, values = cases["84"]
    lay = layout(model, values)
    two, three = lay.shapes["2"], lay.shapes["3"]
    r = values["r"] * lay.scale
    assert (two.radius, two.inner) == pytest.approx((2 * r, r))
    assert three.inner == 0.0
    segs = {(n, j): (a, b) for n, j, a, b in lay.segments}
    left = segs[("2-3 left branch (drum r to block 3)", 0)]
    right = segs[("2-3 right branch (drum R to block 3)", 0)]
    assert left[0][0] == pytest.approx(two.centre[0] - r) == pytest.approx(left[1][0])
    assert right[0][0] == pytest.approx(two.centre[0] + 2 * r) == pytest.approx(right[1][0])
    # Load 1's thread leaves drum R at its upper left (the tangent point of a 240° thread) for
    # the centre of load 1 (the scene puts it a little off that 240° line).
    a, b = segs[("1-2", 0)]
    assert a == pytest.approx(
        (two.centre[0] - 2 * r * math.sin(math.radians(60)), two.centre[1] - r)
    )
    # ... and ends on the edge of load 1's box, on the line from the tangent point to its centre.
    one = lay.shapes["1"]
    assert b != one.centre
    assert math.dist(a, b) + math.dist(b, one.centre) == pytest.approx(math.dist(a, one.centre))
    edges = outline(one)
    assert min(seg_dist(b, edges[k], edges[(k + 1) % 4]) for k in range(4)) < 1e-6
    assert [s.label for s in lay.surfaces] == ["60°"]


def test_82_crank_slider_rod_and_step_rims(cases) -> None:  # type: ignore[no-untyped-def]
    model, values = cases["82"]
    lay = layout(model, values)
    three, rod, slider = lay.shapes["3"], lay.shapes["4"], lay.shapes["B"]
    s = lay.scale
    assert rod.kind == "rod" and rod.ends is not None
    pin, end = rod.ends
    assert pin == pytest.approx((three.centre[0], three.centre[1] - values["R3"] * s))
    assert end == pytest.approx(slider.centre)
    assert math.dist(pin, end) == pytest.approx(values["l"] * s)
    assert lay.shapes["2"].inner == pytest.approx(values["r2"] * s)
    assert three.inner == pytest.approx(values["r3"] * s)
    # Roller 5 rolls on the horizontal: its surface is R5 under its centre.
    five = lay.shapes["5"]
    level = [x for x in lay.surfaces if x.body == "5"]
    assert [x.ends[k][1] for x in level for k in (0, 1)] == pytest.approx(
        [five.centre[1] + five.radius] * 2
    )
    assert level[0].side == pytest.approx((0.0, 1.0))
    # The 30° incline runs up to the level top where roller 5 rolls: one ridge, both faces.
    ridge = level[0].ridge
    assert ridge is not None and ridge in level[0].ends
    assert [x.ridge for x in lay.surfaces if x.label] == [ridge]
    assert [x.label for x in lay.surfaces if x.label] == ["30°"]


def test_forces_and_couples_are_drawn_friction_is_not() -> None:
    data = yaml.safe_load((SCENES / "example84.yaml").read_text("utf-8"))
    data["forces"] += [
        {"kind": "couple", "body": "2", "moment": "m*r"},
        {"kind": "couple", "body": "3", "moment": "-m*r"},
        {"kind": "force", "body": "1", "magnitude": "m", "angle": 150},
    ]
    model = Model(Scene.model_validate(data))
    lay = layout(model, V84)
    ((start, end, name, text),) = lay.arrows
    assert (name, text) == ("m", "m")
    assert math.degrees(math.atan2(-(end[1] - start[1]), end[0] - start[0])) == pytest.approx(150)
    assert [(c, ccw, t) for c, _, ccw, _, t in lay.couples] == [
        (lay.shapes["2"].centre, True, "m·r"),
        (lay.shapes["3"].centre, False, "-m·r"),
    ]
    ET.fromstring(draw(model, V84))
    assert layout(load("example84.yaml"), V84).arrows == ()  # friction on load 1: not drawn


V85 = dict(m1=1.0, m2=2.0, m4=1.0, m6=3.0, l=0.6, r4=0.1, c=2000.0)


def test_spring_zigzag_to_a_wall_or_to_a_body() -> None:
    model = load("example85.yaml")
    lay = layout(model, V85)
    ((tip, wall, fixed, text, _),) = lay.springs
    assert fixed and text == "c"
    # K is 3l/4 above the axis of pulley 2 (on rod 6); the anchor lies back along -e (to the left).
    two = lay.shapes["2"].centre
    assert tip == pytest.approx((two[0], two[1] - 0.75 * V85["l"] * lay.scale))
    assert wall[1] == pytest.approx(tip[1]) and wall[0] < tip[0]
    assert all(0 < x < W and 0 < y < H for x, y in (tip, wall))
    data = yaml.safe_load((SCENES / "example85.yaml").read_text("utf-8"))
    data["forces"][0].update(to="4")
    lay = layout(Model(Scene.model_validate(data)), V85)
    ((tip, end, fixed, _, _),) = lay.springs
    assert not fixed and end == pytest.approx(lay.shapes["4"].centre)
    svg = draw(Model(Scene.model_validate(data)), V85)
    assert "<polyline" in svg and ET.fromstring(svg) is not None


def test_rigidly_carried_rod_runs_along_its_offset() -> None:
    model = load("example85.yaml")
    lay = layout(model, V85)
    rod, two = lay.shapes["6"], lay.shapes["2"]
    assert rod.ends is not None
    a, b = rod.ends  # from the axis of pulley 2 straight up, length l
    assert a == pytest.approx(two.centre) and b[0] == pytest.approx(a[0])
    assert a[1] - b[1] == pytest.approx(V85["l"] * lay.scale)
    lay = layout(model, V85, [0.03])  # the pulley turns clockwise by 4y/l: the rod with it
    a, b = lay.shapes["6"].ends  # type: ignore[misc]
    tilt = math.degrees(math.atan2(-(b[1] - a[1]), b[0] - a[0]))
    assert tilt == pytest.approx(90 - math.degrees(4 * 0.03 / V85["l"]))


def test_brake_shoe_presses_on_the_rim() -> None:
    data = yaml.safe_load((SCENES / "example84.yaml").read_text("utf-8"))
    data["forces"].append({"kind": "brake", "body": "2", "press": "m*g", "radius": "2*r", "f": "f"})
    model = Model(Scene.model_validate(data))
    lay = layout(model, V84)
    ((rim, n, name, text),) = lay.brakes
    two = lay.shapes["2"]
    # The press m·g is the weight G, as the sheet writes it (never code like m·g).
    assert (name, text) == ("G", "G") and math.hypot(*n) == pytest.approx(1.0)
    assert rim == pytest.approx(_add(two.centre, n, 2 * V84["r"] * lay.scale))
    assert all(0 < x < W and 0 < y < H for x, y in (rim, _add(rim, n, 58)))
    svg = draw(model, V84)
    assert 'data-role="force" data-name="G"' in svg and "m·g" not in svg


def test_force_arrows_are_in_the_bounds() -> None:
    data = yaml.safe_load((SCENES / "example84.yaml").read_text("utf-8"))
    data["forces"] += [{"kind": "force", "body": b["name"], "magnitude": "m", "angle": a}
                       for b in data["bodies"] for a in (0, 90, 180, 270)]  # fmt: skip
    data["forces"] += [
        {"kind": "couple", "body": b["name"], "moment": "m*r"} for b in data["bodies"]
    ]
    lay = layout(Model(Scene.model_validate(data)), V84)
    assert len(lay.arrows) == 4 * len(data["bodies"])
    for p, q, _, _ in lay.arrows:
        assert all(0 < x < W and 0 < y < H for x, y in (p, q))
        assert q[1] - 6 > 8  # the label above the tip too
    for c, r, _, _, _ in lay.couples:
        assert r < c[0] < W - r and r < c[1] < H - r


@pytest.mark.parametrize(
    ("text", "points"),
    [
        ("A planetary gear: sun 2 turns about the fixed axle O.", ["O"]),
        ("The lever OA turns about O; the link AB joins A to the slider B.", ["O", "A", "B"]),
        ("The rocker O1D turns about O1. A block slides in it.", ["O1", "D"]),
        ("Load 1 hangs on block 2 of radius R2; the couple M and the force P act.", []),
        ("The link BC ties B to the axle C3 of roller 3.", ["B", "C", "C3"]),
    ],
)
def test_named_points(text: str, points: list[str]) -> None:
    assert named_points(text) == points


@pytest.mark.parametrize(
    ("magnitude", "name", "printed"),
    [
        ("m4*g", "G4", "G₄"),
        ("g*m1", "G1", "G₁"),
        ("m*g", "G", "G"),
        ("P", "P", "P"),
        ("M2", "M2", "M₂"),
        ("-Q", "Q", "Q"),
    ],
)
def test_force_letters_are_the_sheets(magnitude: str, name: str, printed: str) -> None:
    assert force_letter(magnitude) == (name, printed)


@pytest.mark.parametrize(
    ("expr", "printed"),
    [
        ("2*r", "2r"),
        ("R2 + 2*R3", "R₂+2R₃"),
        ("O1D", "O₁D"),
        ("alpha", "α"),
        ("R_over_r*r", None),
        ("OA*cos(phi*pi/180)", None),
    ],
)
def test_expressions_are_printed_as_a_textbook_does(expr: str, printed: str | None) -> None:
    assert pretty_expr(expr) == printed


# --------------------------------------------------------------------------- issue 13's primitives

SVG_NS = "{http://www.w3.org/2000/svg}"


def _groups(svg: str, role: str, name: str) -> list[ET.Element]:
    root = ET.fromstring(svg)
    return [g for g in root.iter(f"{SVG_NS}g")
            if g.get("data-role") == role and g.get("data-name") == name]  # fmt: skip


def _points(el: ET.Element) -> list[tuple[float, float]]:
    nums = [float(x) for x in re.findall(r"-?\d+\.\d+", el.get("points", ""))]
    return list(zip(nums[::2], nums[1::2], strict=True))


def _centre(svg: str, body: str) -> tuple[float, float, float]:
    """Return (cx, cy, r) of a body's largest circle."""
    circles = [c for g in _groups(svg, "body", body) for c in g.iter(f"{SVG_NS}circle")]
    c = max(circles, key=lambda c: float(c.get("r", "0")))
    return float(c.get("cx", "0")), float(c.get("cy", "0")), float(c.get("r", "0"))


def _torsion_drum(svg: str) -> None:
    """The spiral winds twice about the drum's axle from next to it; its outer end is led out
    of the drum to the frame's hatched anchor; both ends touch a drawn outline."""
    cx, cy, r = _centre(svg, "drum")
    (spiral,) = [e for g in _groups(svg, "spring", "S") for e in g.iter(f"{SVG_NS}polyline")]
    ps = _points(spiral)
    turn = sum(
        (math.atan2(b[1] - cy, b[0] - cx) - math.atan2(a[1] - cy, a[0] - cx) + math.pi)
        % (2 * math.pi)
        - math.pi
        for a, b in itertools.pairwise(ps[:-1])
    )
    assert abs(turn) > 4 * math.pi
    assert math.dist(ps[0], (cx, cy)) < 4 and math.dist(ps[-1], (cx, cy)) > r
    assert _groups(svg, "support", "frame-S")
    root, _ = figcheck.parse(svg)
    assert root is not None and figcheck.check_thread_ends(root, roles=("spring",)) == []


def _torsion_hub(svg: str) -> None:
    """On a point hub (a pendulum's axle) the spiral is drawn about the hub, anchored."""
    assert _groups(svg, "spring", "O") and _groups(svg, "support", "frame-O")


def _screw(svg: str) -> None:
    """A threaded shaft leaves the flywheel's rim along the screw's axis and runs through the
    nut (the nut's box sits on the shaft's axis, the shaft passes beyond it)."""
    cx, cy, r = _centre(svg, "screw")
    paths = [p for g in _groups(svg, "body", "screw") for p in g.iter(f"{SVG_NS}path")]
    assert paths, "no threaded shaft"
    ys = [float(y) for y in re.findall(r"-?\d+\.\d+,(-?\d+\.\d+)", paths[0].get("d", ""))]
    xs = [float(x) for x in re.findall(r"(-?\d+\.\d+),-?\d+\.\d+", paths[0].get("d", ""))]
    (nut,) = [e for g in _groups(svg, "body", "nut") for e in g.iter(f"{SVG_NS}rect")]
    nut_y = float(nut.get("y", "0")) + float(nut.get("height", "0")) / 2
    nut_x = float(nut.get("x", "0")) + float(nut.get("width", "0")) / 2
    assert min(ys) == pytest.approx(cy + r, abs=0.01) and max(ys) > nut_y + 5
    assert max(abs(x - cx) for x in xs) <= 3.5 + 1e-6 and nut_x == pytest.approx(cx, abs=0.01)


def _rack(svg: str) -> None:
    """The rack is a toothed bar whose tooth tips touch the pinion's pitch circle below it."""
    cx, cy, r = _centre(svg, "pinion")
    bar = _groups(svg, "body", "rack")
    (teeth,) = [e for g in bar for e in g.iter(f"{SVG_NS}polyline")]
    tips = _points(teeth)
    assert len(tips) > 10
    assert min(math.dist(p, (cx, cy)) for p in tips) == pytest.approx(r, abs=0.05)
    assert all(p[1] >= cy + r - 0.05 for p in tips)  # below the pinion, none inside it
    assert [e for g in bar for e in g.iter(f"{SVG_NS}polygon")]
    assert _groups(svg, "support", "ground-rack")


def _joint(svg: str) -> None:
    """The massless joint is a small ring, not a box, and both springs end on it."""
    assert not [e for g in _groups(svg, "body", "J") for e in g.iter(f"{SVG_NS}rect")]
    assert _centre(svg, "J")[2] == pytest.approx(5.0)
    root, _ = figcheck.parse(svg)
    assert root is not None and figcheck.check_thread_ends(root, roles=("spring",)) == []


def _turn(svg: str) -> None:
    """A rotation coordinate on a body on no axle: a curved arrow about the cylinder."""
    (g,) = _groups(svg, "coordinate", "phi")
    assert "A " in next(g.iter(f"{SVG_NS}path")).get("d", "")


def _circle(svg: str) -> None:
    """A bob on a circle: a hinge at the pivot, the radius to the bob, φ curved about the pivot
    starting at the drawn radius."""
    (hinge,) = _groups(svg, "support", "pivot-bob")
    (pin,) = list(hinge.iter(f"{SVG_NS}circle"))
    px, py = float(pin.get("cx", "0")), float(pin.get("cy", "0"))
    (radius,) = [e for g in _groups(svg, "body", "bob") for e in g.iter(f"{SVG_NS}line")]
    assert (float(radius.get("x1", "0")), float(radius.get("y1", "0"))) == pytest.approx((px, py))
    (g,) = _groups(svg, "coordinate", "phi")
    d = next(g.iter(f"{SVG_NS}path")).get("d", "")
    m = re.match(r"M (-?[\d.]+),(-?[\d.]+) A (-?[\d.]+)", d)
    assert m is not None
    start, r = (float(m[1]), float(m[2])), float(m[3])
    assert math.dist(start, (px, py)) == pytest.approx(r, abs=0.02)
    assert start[0] == pytest.approx(px, abs=0.02) and start[1] > py  # on the hanging radius


def _scene(parameters: dict, coordinates: list, bodies: list, connections: list,
           forces: list | None = None, vertical: bool = True) -> dict:  # fmt: skip
    return {"title": "primitive", "parameters": parameters, "coordinates": coordinates,
            "vertical": vertical, "bodies": bodies, "connections": connections,
            "forces": forces or []}  # fmt: skip


PRIMITIVES = {
    "torsion spring on a drum": (
        _scene({"m1": "kg", "m2": "kg", "R": "m", "ct": "N*m"}, ["phi"],
               [{"name": "drum", "mass": "m2", "shape": "disk", "radius": "R"},
                {"name": "load", "mass": "m1"}],
               [{"kind": "fixed", "body": "drum", "coordinate": "phi"},
                {"kind": "slides", "body": "load", "x": "R", "y": -0.6, "angle": 270},
                {"kind": "thread", "name": "t", "segments": [
                    {"a": {"body": "drum", "radius": "R", "side": "left"},
                     "b": {"body": "load"}, "angle": 270}]}],
               [{"kind": "torsion_spring", "name": "S", "body": "drum", "c": "ct"}]),
        {"m1": 1.0, "m2": 2.0, "R": 0.2, "ct": 20.0}, [("spring", "S"), ("label", "ct")],
        _torsion_drum,
    ),
    "torsion spring on a pendulum's hub": (
        _scene({"m": "kg", "l": "m", "c": "N*m"}, ["phi"],
               [{"name": "hub", "mass": 0}, {"name": "rod", "mass": "m", "shape": "rod",
                                             "length": "l"}],
               [{"kind": "fixed", "body": "hub", "coordinate": "phi"},
                {"kind": "carried", "body": "rod", "carrier": "hub", "radius": "l/2",
                 "angle": 0, "rigid": True}],
               [{"kind": "torsion_spring", "name": "O", "body": "hub", "c": "c"}]),
        {"m": 3.0, "l": 0.8, "c": 12.0}, [("spring", "O"), ("label", "c")], _torsion_hub,
    ),
    "screw and nut": (
        _scene({"M": "kg", "mw": "kg", "R": "m", "p": "m"}, ["s"],
               [{"name": "screw", "mass": "mw", "shape": "disk", "radius": "R"},
                {"name": "nut", "mass": "M"}],
               [{"kind": "fixed", "body": "screw"},
                {"kind": "slides", "body": "nut", "y": -0.5, "angle": 270, "coordinate": "s"},
                {"kind": "screw", "body": "nut", "turns": "screw", "pitch": "p",
                 "angle": 270}]),
        {"M": 1.0, "mw": 1.0, "R": 0.2, "p": 0.01}, [("body", "screw"), ("body", "nut")],
        _screw,
    ),
    "rack and pinion": (
        _scene({"m": "kg", "M": "kg", "r": "m", "M0": "N*m"}, ["th"],
               [{"name": "pinion", "mass": "m", "shape": "disk", "radius": "r"},
                {"name": "rack", "mass": "M"}],
               [{"kind": "fixed", "body": "pinion", "coordinate": "th"},
                {"kind": "slides", "body": "rack", "y": -1, "angle": 0},
                {"kind": "rack", "body": "rack", "pinion": "pinion", "angle": 0,
                 "side": "right", "pitch": "2*pi*r"}],
               [{"kind": "couple", "body": "pinion", "moment": "M0"}], vertical=False),
        {"m": 1.0, "M": 1.0, "r": 0.3, "M0": 1.0}, [("body", "rack"), ("couple", "M0")], _rack,
    ),
    "springs in series through a massless joint": (
        _scene({"m": "kg", "c1": "N/m", "c2": "N/m"}, ["y"],
               [{"name": "load", "mass": "m"}, {"name": "J", "mass": 0}],
               [{"kind": "slides", "body": "load", "y": -1, "angle": 270, "coordinate": "y"},
                {"kind": "joint", "body": "J", "y": -0.5, "angle": 270}],
               [{"kind": "spring", "name": "1", "body": "J", "c": "c1", "angle": 270},
                {"kind": "spring", "name": "2", "body": "load", "to": "J", "c": "c2",
                 "angle": 270}]),
        {"m": 2.0, "c1": 300.0, "c2": 600.0}, [("spring", "1"), ("spring", "2")], _joint,
    ),
    "turn of a cylinder unwinding": (
        _scene({"m": "kg", "R": "m"}, ["phi"],
               [{"name": "cyl", "mass": "m", "shape": "disk", "radius": "R"}],
               [{"kind": "slides", "body": "cyl", "y": -1, "angle": 270, "rotates": True},
                {"kind": "turn", "body": "cyl", "coordinate": "phi"},
                {"kind": "thread", "name": "t", "segments": [
                    {"a": {}, "b": {"body": "cyl", "radius": "R", "side": "left"},
                     "angle": 270}]}]),
        {"m": 1.0, "R": 0.2}, [("label", "phi")], _turn,
    ),
    "bob on a circle": (
        _scene({"m": "kg", "l": "m"}, ["phi"], [{"name": "bob", "mass": "m"}],
               [{"kind": "circle", "body": "bob", "radius": "l", "angle": 270,
                 "coordinate": "phi", "rotates": False}]),
        {"m": 1.0, "l": 1.0}, [("dimension", "l"), ("label", "l")], _circle,
    ),
}  # fmt: skip


@pytest.mark.parametrize("name", list(PRIMITIVES))
def test_primitive_is_drawn(name: str) -> None:
    """Each primitive of issue 13 is drawn as what it is, with its role and name, and the figure
    passes the contract (every body, given and coordinate labelled)."""
    data, values, wanted, looks = PRIMITIVES[name]
    model = Model(Scene.model_validate(data))
    svg = draw(model, {**values, "g": 9.81})
    assert svg == draw(model, {**values, "g": 9.81})
    labels = [b.name for b in model.scene.bodies] + geometric_parameters(model.scene)
    assert figcheck.check(svg, labels=labels, coordinates=model.scene.coordinates) == []
    root, _ = figcheck.parse(svg)
    assert root is not None and figcheck.labels_crossing_lines(root) == []
    for role, element in [*wanted, ("coordinate", model.scene.coordinates[0])]:
        assert _groups(svg, role, element) or ET.fromstring(svg).findall(
            f".//*[@data-role='{role}'][@data-name='{element}']"
        ), f"no {role} {element}"
    looks(svg)


@pytest.mark.parametrize("name", ["82", "84", "v01"])
def test_the_canvas_is_as_tall_as_the_scene(cases, name: str) -> None:  # type: ignore[no-untyped-def]
    """W wide, at most H tall: no empty band above or below the drawing beyond the margins and
    the room kept for labels (22 px) around every point; the wide worked example of 8.2 is cut
    to ~250 px (its sheet printed on two pages at 400)."""
    model, values = cases[name]
    root, _ = figcheck.parse(draw(model, values))
    assert root is not None
    bounds = []
    for item in figcheck.drawn(root):
        text = item.tag == "text" and "".join(item.element.itertext()).strip()
        geom = svgread.label_box(item) if text else figcheck.geometry(item)
        if geom is not None and not geom.is_empty:
            bounds.append(geom.bounds)
    height = float(root.get("height", ""))
    top, bottom = min(b[1] for b in bounds), max(b[3] for b in bounds)
    assert 0 <= top <= MT + 22 and height - MB - 22 <= bottom <= height
    assert (height < 300) == (name == "82")


@pytest.mark.parametrize("name", ["handle", "travel"])
def test_a_screw_is_drawn_threaded_with_its_lead_named(name: str) -> None:
    """The screw press of tests/scenes/screw83: the lead p is a given, so the figure names it
    beside the threaded shaft, and the figure meets the contract with p among its labels."""
    from dynagrade.tasks.registry import get_task

    path = Path(__file__).parent / "scenes" / "screw83" / f"{name}.yaml"
    svg = get_task("8.3").figure(path)
    assert figcheck.check(svg, labels=["p", "r", "screw", "ram", "O"]) == []
    root, _ = figcheck.parse(svg)
    assert root is not None and figcheck.labels_crossing_lines(root) == []
    shaft = next(i for i in figcheck.drawn(root) if i.name == "screw" and i.tag == "path")
    lead = next(i for i in figcheck.drawn(root) if i.tag == "text" and i.name == "p")
    assert svgread.label_box(lead).distance(figcheck.geometry(shaft)) < 12  # beside the shaft
