"""Task 8.4: true direction of motion, accelerations, tensions by two cuts, checks per variant."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from dynagrade.algebra import SolveError
from dynagrade.scene.model import Model, Scene
from dynagrade.tasks.t84 import TASK, check_file, solve
from dynagrade.tasks.t84.solver import analyse

VARIANTS = TASK.variant_ids()
G = 9.81
EXAMPLE = Path(__file__).parent / "scenes" / "example84.yaml"


@pytest.mark.slow  # dynagrade check in CI runs these checks on every variant
@pytest.mark.parametrize("variant", VARIANTS)
def test_every_check_passes(variant):
    results = check_file(TASK.load(variant))
    assert [f"{r.name}: {r.message}" for r in results if not r.ok] == []
    assert {"moves", "tensions agree", "threads taut", "friction as stated"} <= {
        r.name for r in results
    }


@pytest.mark.parametrize("variant", VARIANTS)
def test_key_answers_in_units_of_g(variant):
    key = TASK.answer_key(TASK.load(variant))
    assert any(a.unit == "G" for a in key.answers.values())
    assert all(a.value > 0 for a in key.answers.values())


def test_variant_1_by_hand():
    # Weight 1 (G) on drum R = 2r of pulley 2 (G, i = r√2); drum r lifts the movable solid disk
    # block 3 (3G) at a quarter of v1: A = m1 + m2 i²/R² + m3 (1/16 + 1/32), Q = G1 − G3/4.
    a_eff = 1 + 1 * 2 / 4 + 3 * (1 / 16 + 1 / 32)
    a1 = (G - 3 * G / 4) / a_eff
    res = solve(TASK.load("1"))
    assert res.accelerations["1"] == pytest.approx(a1, rel=1e-12)
    assert res.tensions["T_1-2"] == pytest.approx((G - a1) / G, rel=1e-12)


def _example(f: float = 0.2):
    model = Model(Scene.model_validate(yaml.safe_load(EXAMPLE.read_text(encoding="utf-8"))))
    return analyse(model, {"m": 1.0, "r": 0.1, "f": f, "g": G}, where="example")


def test_worked_example_of_8_4():
    # The book: g(√3 − f − 0.5)/3.41 = 2.96 m/s² with √3 rounded; the coefficient is exactly
    # 2 + 1 + 1/16 + 9/32 + 1/16 = 109/32 = 3.40625, so a1 = 2.972 m/s².
    res = _example()
    a1 = G * (3**0.5 - 0.2 - 0.5) / (109 / 32)
    assert res.accelerations["1"] == pytest.approx(a1, rel=1e-12)
    assert res.accelerations["4"] == pytest.approx(a1 / 4, rel=1e-12)  # book: 0.74
    # T_1-2 = G1 sin 60° − F − m1 a1 (book 0.93 G); T_3-4 = G4 + m4 a4 (book 1.08 G).
    assert res.tensions["T_1-2"] == pytest.approx(2 * 3**0.5 / 2 - 0.2 - 2 * a1 / G, rel=1e-12)
    assert res.tensions["T_3-4"] == pytest.approx(1 + a1 / 4 / G, rel=1e-12)
    assert res.tensions == pytest.approx(res.tensions_rest, rel=1e-12)


def test_friction_that_holds_the_system_is_reported():
    with pytest.raises(SolveError, match="friction holds the system at rest"):
        _example(f=5.0)
