"""Task 8.2: every reconstructed variant passes its checks; the energy theorem and the
integration of the equation of motion agree; hand recomputations of chosen variants."""

from __future__ import annotations

import math

import pytest

from dynagrade.tasks.t82 import TASK
from dynagrade.tasks.t82.check import check_file
from dynagrade.tasks.t82.solver import solve
from tests.sweep import variants

VARIANTS = TASK.variant_ids()
G = 9.81


@pytest.mark.slow  # dynagrade check in CI runs these checks on every variant
@pytest.mark.parametrize("variant", VARIANTS)
def test_every_check_passes(variant):
    results = check_file(TASK.load(variant))
    assert [f"{r.name}: {r.message}" for r in results if not r.ok] == []
    names = {r.name for r in results}
    assert {"moves", "integration agrees", "sliding friction as stated"} <= names


@pytest.mark.parametrize("variant", variants(VARIANTS))
def test_energy_theorem_agrees_with_integration(variant):
    path = TASK.load(variant)
    energy, ode = solve(path, "energy"), solve(path, "ode")
    assert ode.v1 == pytest.approx(energy.v1, rel=1e-8)
    assert ode.a1 == pytest.approx(energy.a1, rel=1e-8, abs=1e-10)
    assert energy.v1 > 0


@pytest.mark.parametrize("variant", VARIANTS)
def test_key_and_sheet(variant):
    path = TASK.load(variant)
    key = TASK.answer_key(path)
    assert set(key.answers) == {"v1", "a1"}
    assert key.answers["v1"].unit == "m/s"
    assert "g=10" in key.mistakes


def test_variant_1_by_hand():
    # Load 1 down a 60° plane (f = 0.1), fixed disk pulley 2 (4m), movable disk block 3 (m/5)
    # carrying load 4 (4m/3): A = m1 + m2/2 + 3 m3/8 + m4/4, driving force per unit travel
    # m1 g (sin β - f cos β) - (m3 + m4) g / 2.
    beta = math.radians(60)
    a_eff = 1 + 4 / 2 + 3 * (1 / 5) / 8 + (4 / 3) / 4
    drive = G * (math.sin(beta) - 0.1 * math.cos(beta)) - (1 / 5 + 4 / 3) * G / 2
    res = solve(TASK.load("1"))
    assert res.a1 == pytest.approx(drive / a_eff, rel=1e-12)
    assert res.v1 == pytest.approx(math.sqrt(2 * drive * 2.0 / a_eff), rel=1e-12)
