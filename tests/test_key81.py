"""Answer keys of 8.1: units, tolerance overrides, derivation steps and mistake models."""

from __future__ import annotations

import math

import pytest

from dynagrade.models import QuantityAnswer
from dynagrade.tasks.t81.key import answer_key, path_domain
from dynagrade.tasks.t81.solver import solve
from tests.conftest import VARIANTS_81
from tests.sweep import variants


@pytest.mark.parametrize("variant", variants(VARIANTS_81))
def test_key_answers_what_the_variant_asks(task81, variant):
    scene = task81.load(variant)
    key = answer_key(scene)
    assert list(key.answers) == list(scene.variant.determine)
    assert key.scene_hash == scene.digest() and key.steps
    for name, values in key.mistakes.items():
        for answer, value in values.items():
            ref = key.answers[answer]
            assert isinstance(ref, QuantityAnswer)
            assert not math.isclose(value, ref.value, rel_tol=1e-9), (name, answer)


def test_angles_in_degrees_forces_in_kn(task81):
    key = answer_key(task81.load("13"))
    assert key.answers["P"].unit == "kN"
    assert key.answers["P"].value == pytest.approx(2.0473, abs=1e-4)
    key = answer_key(task81.load("23"))
    assert key.answers["alpha"].unit == "deg"
    assert key.answers["alpha"].value == pytest.approx(30.0, abs=1e-10)


def test_g10_mistake_is_computed_with_g_10(task81):
    # Variant 26: T = sqrt(2h/g), d = v_B T with v_B^2 = v_A^2 - 2 f g l.
    key = answer_key(task81.load("26"))
    g = 10.0
    v_b = math.sqrt(7**2 - 2 * 0.2 * g * 8)
    assert key.mistakes["g=10"]["d"] == pytest.approx(v_b * math.sqrt(2 * 20 / g), rel=1e-12)
    forgot = math.sqrt(49.0) * math.sqrt(2 * 20 / 9.81)
    assert key.mistakes["friction-forgotten"]["d"] == pytest.approx(forgot, rel=1e-12)


def test_friction_sign_only_where_friction_acts(task81):
    assert "friction-sign" not in answer_key(task81.load("4")).mistakes  # f = 0
    assert "friction-sign" in answer_key(task81.load("1")).mistakes


def test_path_domain_is_the_flight(task81):
    sol = solve(task81.load("2"), "exact")
    assert path_domain(sol) == (0.0, pytest.approx(4.0, rel=1e-12))
    sol22 = solve(task81.load("22"), "exact")  # no landing point: AB's horizontal span
    assert path_domain(sol22)[1] == pytest.approx(10 * math.cos(math.pi / 4), rel=1e-12)


def test_tolerance_override_from_yaml(task81):
    from dynagrade.models import Tolerance

    scene = task81.load("1")
    tuned = scene.model_copy(update={"variant": scene.variant.model_copy(
        update={"tolerance": {"h": Tolerance(rel=0.05)}})})  # fmt: skip
    key = answer_key(tuned)
    assert key.answers["h"].tolerance.rel == 0.05 and key.answers["tau"].tolerance.rel == 0.01
