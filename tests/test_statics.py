"""The statics module: drawn configuration, first-order kinematics, δA = 0, and the
finite-difference check, on small scenes whose answers are known by hand."""

from __future__ import annotations

import pytest

from dynagrade.scene.statics import (
    DrawnModel,
    StaticScene,
    StaticsError,
    finite_difference_work,
    kinematic_parameters,
    solve_by_finite_differences,
    solve_equilibrium,
    virtual_work,
)

# A four-bar O-A-B-O1 with the crank OA and the rocker O1B both vertical: AB translates
# instantaneously, so v_A = v_B, ω1 OA = ω2 O1B and the couples balance as M1/OA = −M2/O1B.
FOUR_BAR = {
    "title": "four-bar",
    "parameters": {"a": "m", "b": "m", "d": "m", "M1": "N*m", "M2": "N*m"},
    "coordinates": ["q"],
    "vertical": False,
    "bodies": [
        {"name": "1", "mass": 0, "shape": "disk", "radius": "a"},
        {"name": "2", "mass": 0},
        {"name": "3", "mass": 0, "shape": "disk", "radius": "b"},
    ],
    "connections": [
        {"kind": "fixed", "body": "1", "x": 0, "y": 0},
        {"kind": "turn", "body": "1", "coordinate": "q"},
        {"kind": "fixed", "body": "3", "x": "d", "y": 0},
        {"kind": "free", "body": "2", "x": "d/2", "y": "(a + b)/2"},
        {"kind": "pin", "body": "2", "to": "1", "x": 0, "y": "a"},
        {"kind": "pin", "body": "2", "to": "3", "x": "d", "y": "b"},
    ],
    "forces": [
        {"kind": "couple", "body": "1", "moment": "M1"},
        {"kind": "couple", "body": "3", "moment": "M2"},
    ],
}
VALUES = {"a": 0.1, "b": 0.15, "d": 0.3, "M1": 2.0, "g": 9.81}


def model(scene=FOUR_BAR, values=VALUES) -> DrawnModel:
    s = StaticScene.model_validate(scene)
    names = kinematic_parameters(s)
    return DrawnModel(s, tuple(sorted((k, v) for k, v in values.items() if k in names)))


def test_four_bar_first_order_kinematics():
    m = model()
    kin = m.kinematics
    assert kin.gap < 1e-15
    # ω3/ω1 = OA/O1B: the rocker turns by a/b per radian of the crank, the same sense.
    assert m.poses["3"][2].diff(m.q[0]) == pytest.approx(0.1 / 0.15, rel=1e-12)
    assert kinematic_parameters(StaticScene.model_validate(FOUR_BAR)) == {"a", "b", "d"}


def test_four_bar_equilibrium_both_methods():
    m = model()
    eq = solve_equilibrium(m, "M2", VALUES)
    assert eq.value == pytest.approx(-2.0 * 0.15 / 0.1, rel=1e-12)
    fd = finite_difference_work(m, VALUES | {"M2": eq.value})
    assert fd.relative < 1e-8
    assert fd.order > 1.9  # no work to first order either way
    assert solve_by_finite_differences(m, "M2", VALUES) == pytest.approx(eq.value, rel=1e-7)
    off = finite_difference_work(m, VALUES | {"M2": eq.value * 1.01})
    assert off.relative > 1e-3


def test_virtual_work_is_linear_in_the_forces():
    w = virtual_work(model())
    assert {str(s) for s in w.free_symbols} == {"M1", "M2"}


# A weight Q on a thread over a drum of radius r balanced by a spring on the rim at radius R,
# stretched by h: Q r = c h R (a vertical scene; the spring pulls the rim's top to the left).
DRUM = {
    "title": "drum",
    "parameters": {"r": "m", "R": "m", "Q": "N", "c": "N/m", "h": "m"},
    "coordinates": ["q"],
    "vertical": True,
    "bodies": [
        {"name": "1", "mass": 0, "shape": "disk", "radius": "R"},
        {"name": "Q", "mass": "Q/g"},
    ],
    "connections": [
        {"kind": "fixed", "body": "1", "x": 0, "y": 0},
        {"kind": "slides", "body": "Q", "x": "r", "y": "-R", "angle": 270, "coordinate": "q"},
        {"kind": "thread", "name": "t", "segments": [
            {"a": {"body": "1", "radius": "r", "side": "left"}, "b": {"body": "Q"}, "angle": 270}]},
    ],
    "forces": [
        {"kind": "spring", "name": "s", "body": "1", "radius": "R", "at": 90, "c": "c",
         "angle": 0, "static_extension": "h"},
    ],
}  # fmt: skip


@pytest.mark.parametrize("unknown", ["Q", "c", "h"])
def test_drum_each_unknown(unknown):
    vals = {"r": 0.1, "R": 0.3, "Q": 90.0, "c": 1000.0, "h": 0.03, "g": 9.81}
    given = {k: v for k, v in vals.items() if k != unknown}
    m = model(DRUM, given)
    eq = solve_equilibrium(m, unknown, given)
    assert eq.value == pytest.approx(vals[unknown], rel=1e-12)
    fd = finite_difference_work(m, vals)
    assert fd.relative < 1e-8 and fd.order > 1.9
    assert solve_by_finite_differences(m, unknown, given) == pytest.approx(vals[unknown], rel=1e-6)


def test_horizontal_plane_has_no_weights():
    scene = DRUM | {"vertical": False}
    m = model(scene, {"r": 0.1, "R": 0.3, "c": 1000.0, "h": 0.03, "g": 9.81})
    with pytest.raises(StaticsError, match="does no virtual work"):
        solve_equilibrium(m, "Q", {"r": 0.1, "R": 0.3, "c": 1000.0, "h": 0.03, "g": 9.81})


def test_two_degrees_of_freedom_are_refused():
    scene = dict(FOUR_BAR, connections=FOUR_BAR["connections"][:-1])
    with pytest.raises(StaticsError, match="3 degrees of freedom"):
        _ = model(scene).kinematics


def test_dead_point_is_singular():
    # The four-bar folded: crank OA along the coupler AB, driven by the rocker O1B (vertical).
    # B moves across AB while A can only move across OA: the rocker cannot turn (a dead point).
    scene = {
        "title": "dead point",
        "parameters": {"a": "m", "L": "m", "b": "m"},
        "coordinates": ["q"],
        "vertical": False,
        "bodies": [
            {"name": "1", "mass": 0, "shape": "disk", "radius": "a"},
            {"name": "2", "mass": 0},
            {"name": "3", "mass": 0, "shape": "disk", "radius": "b"},
        ],
        "connections": [
            {"kind": "fixed", "body": "1", "x": 0, "y": 0},
            {"kind": "fixed", "body": "3", "x": "a + L", "y": "-b"},
            {"kind": "turn", "body": "3", "coordinate": "q"},
            {"kind": "free", "body": "2", "x": "a + L/2", "y": 0},
            {"kind": "pin", "body": "2", "to": "1", "x": "a", "y": 0},
            {"kind": "pin", "body": "2", "to": "3", "x": "a + L", "y": 0},
        ],
    }
    with pytest.raises(StaticsError, match="singular"):
        _ = model(scene, {"a": 0.1, "L": 0.3, "b": 0.2}).kinematics


def test_not_assembled_is_refused():
    # Moving the coupler's drawn centre after its pins were made breaks the pins in the drawing.
    wrong = dict(FOUR_BAR)
    wrong["connections"] = [*FOUR_BAR["connections"], {"kind": "free", "body": "2", "x": 0, "y": 0}]
    with pytest.raises(StaticsError, match="not assembled"):
        _ = model(wrong).kinematics


def test_unplaced_body_is_refused():
    scene = dict(FOUR_BAR)
    scene["connections"] = [c for c in FOUR_BAR["connections"] if c["kind"] != "free"]
    with pytest.raises(StaticsError, match="place 2"):
        _ = model(scene).kinematics
