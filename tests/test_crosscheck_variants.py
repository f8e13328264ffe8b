"""Our equations of motion agree with sympy.physics.mechanics: every authoring primitive (turn,
circle, screw, rack, joint, torsion spring), the scenes of tests/scenes, a sample of 8.2, 8.3,
8.4 and 8.5 variants (all of 8.3 and 8.5 under ``slow``; 8.6 is cross-checked by its own check),
crank-slider, planetary cage, movable blocks, brake shoe and attached axles among them."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp
import yaml

from dynagrade.scene.crosscheck import lagrange_with_mechanics, largest_gap
from dynagrade.scene.model import Model, Scene, numeric
from dynagrade.tasks import t83, t84, t85
from dynagrade.tasks.t82 import TASK as T82
from dynagrade.tasks.t82.scene import table as table82
from dynagrade.tasks.t82.solver import _model as model82
from dynagrade.tasks.t82.solver import values as values82
from dynagrade.tasks.t84.scene import table as table84
from dynagrade.tasks.t84.scene import values as values84
from tests import test_primitives as primitives
from tests.sweep import variants
from tests.test_scene_engine import G_SI, SCENES, velocity_terms

SAMPLE_82 = ["1", "4", "5", "14", "17", "22", "example"]
SAMPLE_84 = ["2", "9", "13", "21", "27", "example"]


def _compare(model, values, points) -> None:  # type: ignore[no-untyped-def]
    mech_m, mech_f = lagrange_with_mechanics(model)
    (q,), (qd,) = model.q, model.qd
    engine_f = sp.Matrix([
        qi - sp.diff(model.potential, c) - ci
        for qi, c, ci in zip(model.generalized_forces((1,)), model.q, velocity_terms(model), strict=True)
    ])  # fmt: skip
    params = {k: v for k, v in values.items() if k in model.symbols}
    for speed in (0.0, 0.5):
        pairs = [(model.mass_matrix, mech_m), (engine_f.subs(qd, speed), mech_f.subs(qd, speed))]
        for ours, theirs in pairs:
            a, b = numeric(ours, params, model), numeric(theirs, params, model)
            for point in points:
                for x, y in zip(a.subs(q, point), b.subs(q, point), strict=True):
                    assert float(x) == pytest.approx(float(y), rel=1e-9, abs=1e-11)


@pytest.mark.parametrize(
    "variant", variants(SAMPLE_82, every=len(SAMPLE_82), always=("1", "14", "example"))
)
def test_82_engine_agrees_with_mechanics(variant):
    path = T82.load(variant)
    var, model = model82(path)
    vals = values82(var, table82(path.parent)[var.variant])
    _compare(model, vals, (0.0, 0.4 * vals["s"], 0.9 * vals["s"]))


@pytest.mark.parametrize("variant", SAMPLE_84)
def test_84_engine_agrees_with_mechanics(variant):
    path = t84.TASK.load(variant)
    var, model = t84._model(path)
    vals = values84(var, table84(path.parent)[var.variant])
    _compare(model, vals, (0.0, 0.05))


# --------------------------------------------------------------------------- every primitive

PRIMITIVE_VALUES = {"m": 2.0, "M": 5.0, "mw": 1.5, "l": 0.8, "R": 0.12, "r": 0.09, "p": 0.01,
                    "c": 12.0, "c1": 300.0, "c2": 600.0, "M0": 3.0, "g": G_SI}  # fmt: skip
STATES_1 = [(0.0, 0.0), (0.04, 0.5), (-0.03, 0.2)]


def geared_torsion_scene() -> dict:
    """Two wheels on fixed axles in mesh (r1, r2); a spiral spring between wheel 2 and wheel 1
    (``to``), so its twist θ2 − θ1 = −(r1/r2 + 1) φ: a torsion spring relative to a moving body."""
    return {
        "parameters": {"m": "kg", "R": "m", "r": "m", "c": "N*m"},
        "coordinates": ["phi"],
        "vertical": False,
        "bodies": [{"name": "1", "mass": "m", "shape": "disk", "radius": "R"},
                   {"name": "2", "mass": "m", "shape": "disk", "radius": "r"}],
        "connections": [{"kind": "fixed", "body": "1", "coordinate": "phi"},
                        {"kind": "fixed", "body": "2", "x": "R + r"},
                        {"kind": "gear", "a": "1", "ra": "R", "b": "2", "rb": "r"}],
        "forces": [{"kind": "torsion_spring", "name": "O2", "body": "2", "to": "1", "c": "c",
                    "static_twist": "0.1"}],
    }  # fmt: skip


def _rack(how: dict) -> dict:
    return {
        "parameters": {"m": "kg", "M": "kg", "r": "m", "M0": "N*m"},
        "coordinates": ["th"],
        "vertical": False,
        "bodies": [{"name": "pinion", "mass": "m", "shape": "disk", "radius": "r"},
                   {"name": "rack", "mass": "M"}],
        "connections": [{"kind": "fixed", "body": "pinion", "coordinate": "th"},
                        {"kind": "slides", "body": "rack", "x": 0, "y": -1, "angle": 0},
                        {"kind": "rack", "body": "rack", "pinion": "pinion", "angle": 0,
                         "side": "right", **how}],
        "forces": [{"kind": "couple", "body": "pinion", "moment": "M0"}],
    }  # fmt: skip


def _unwinding() -> dict:
    return {
        "parameters": {"m": "kg", "R": "m"},
        "coordinates": ["phi"],
        "bodies": [{"name": "cyl", "mass": "m", "shape": "disk", "radius": "R"}],
        "connections": [
            {"kind": "slides", "body": "cyl", "x": 0, "y": -1, "angle": 270, "rotates": True},
            {"kind": "turn", "body": "cyl", "coordinate": "phi"},
            {"kind": "thread", "name": "t",
             "segments": [{"a": {}, "b": {"body": "cyl", "radius": "R", "side": "left"},
                           "angle": 270}]},
        ],
    }  # fmt: skip


def _pendulum_on_circle() -> dict:
    return {
        "parameters": {"m": "kg", "l": "m"},
        "coordinates": ["phi"],
        "bodies": [{"name": "bob", "mass": "m", "shape": "rod", "length": "l"}],
        "connections": [{"kind": "circle", "body": "bob", "radius": "l/2", "angle": 300,
                         "coordinate": "phi", "rigid": True}],
    }  # fmt: skip


PRIMITIVE_SCENES = {
    "joint (springs in series)": primitives.series_scene,
    "torsion spring, hanging": lambda: primitives.pendulum_with_torsion(270),
    "torsion spring, horizontal": lambda: primitives.pendulum_with_torsion(0),
    "torsion spring to a turning body": geared_torsion_scene,
    "screw": primitives.screw_drive,
    "rack by radius": lambda: _rack({"radius": "r"}),
    "rack by pitch": lambda: _rack({"pitch": "2*pi*r"}),
    "turn (unwinding cylinder)": _unwinding,
    "circle (rigid rod)": _pendulum_on_circle,
}


@pytest.mark.parametrize("name", list(PRIMITIVE_SCENES))
def test_every_primitive_agrees_with_mechanics(name: str) -> None:
    """Each authoring primitive (connections turn, circle, screw, rack, joint; the torsion
    spring, fixed and relative) gives mechanics' equations at states away from the drawing."""
    model = primitives.model(PRIMITIVE_SCENES[name]())
    values = {k: v for k, v in PRIMITIVE_VALUES.items() if k in model.symbols}
    assert largest_gap(model, values, STATES_1) < 1e-12


def test_the_primitives_cover_every_kind() -> None:
    """A new connection or force kind must get a case above (or be one of the book's kinds,
    cross-checked on the sample of 8.2 and 8.4 and on every 8.6 variant by its check)."""
    from typing import get_args

    from dynagrade.scene.connections import Connection
    from dynagrade.scene.forces import Force

    kinds = {c.model_fields["kind"].default for c in get_args(get_args(Connection)[0])}
    kinds |= {f.model_fields["kind"].default for f in get_args(get_args(Force)[0])}
    covered = set()
    for make in PRIMITIVE_SCENES.values():
        data = make()
        covered |= {c["kind"] for c in data["connections"]} | {
            f["kind"] for f in data.get("forces", [])
        }
    book = {"fixed", "slides", "rolls", "thread", "gear", "crank_slider", "carried", "attached",
            "force", "couple", "friction", "rolling_friction", "brake", "viscous", "spring"}  # fmt: skip
    assert kinds - covered <= book, kinds - covered - book


def _generic_values(model) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Distinct positive values for every parameter: the equations are identities in them."""
    names = sorted(n for n in model.scene.parameters)
    return {n: 0.3 + 0.137 * k for k, n in enumerate(names)} | {"g": G_SI}


@pytest.mark.parametrize("name", ["example82.yaml", "example84.yaml", "example85.yaml"])
def test_test_scenes_agree_with_mechanics(name: str) -> None:
    model = Model(Scene.model_validate(yaml.safe_load((SCENES / name).read_text("utf-8"))))
    assert largest_gap(model, _generic_values(model), STATES_1) < 1e-11


# --------------------------------------------------------------------------- 8.3 and 8.5


def gap_83(path: Path) -> float:
    """The engine's δA/δq at the drawing (the first-order poses of statics) against mechanics'
    generalized force there, with the unknown at twice its value (so that δA ≠ 0)."""
    variant = t83._variant(path)
    row = t83.table(path.parent)[variant.variant]
    vals = t83.values(variant, row)
    vals[row.determine] = 2 * t83.solve(path).value
    model = t83._model_at(path, vals)
    return largest_gap(model, vals, [(0.0, 0.0)])


SAMPLE_83 = ["1", "8", "12", "17", "25", "example"]
SAMPLE_85 = ["2", "11", "20", "example"]


@pytest.mark.parametrize("name", ["handle", "travel"])
def test_83_screw_press_agrees_with_mechanics(name: str) -> None:
    """The large-force screw press, either coordinate (1e4 N against 4e-5 N): scale free."""
    assert gap_83(SCENES / "screw83" / f"{name}.yaml") < 1e-9


@pytest.mark.parametrize("variant", SAMPLE_83)
def test_83_engine_agrees_with_mechanics(variant: str) -> None:
    assert gap_83(t83.TASK.load(variant)) < 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("variant", [v for v in t83.TASK.variant_ids() if v not in SAMPLE_83])
def test_83_every_variant_agrees_with_mechanics(variant: str) -> None:
    assert gap_83(t83.TASK.load(variant)) < 1e-9


def gap_85(path: Path) -> float:
    variant, model = t85._model(path)
    vals = t85.values(variant, t85.table(path.parent)[variant.variant])
    return largest_gap(model, vals, STATES_1)


@pytest.mark.parametrize("variant", SAMPLE_85)
def test_85_engine_agrees_with_mechanics(variant: str) -> None:
    assert gap_85(t85.TASK.load(variant)) < 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("variant", [v for v in t85.TASK.variant_ids() if v not in SAMPLE_85])
def test_85_every_variant_agrees_with_mechanics(variant: str) -> None:
    assert gap_85(t85.TASK.load(variant)) < 1e-9
