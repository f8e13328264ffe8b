"""Task 8.5: every reconstructed variant is a stable rest, simulation agrees, givens matter;
the worked example recomputed (its printed amplitude is a slip)."""

from __future__ import annotations

import math

import pytest

from dynagrade.grading.compare import compare_expression, compare_quantity
from dynagrade.models import UnitPolicy
from dynagrade.tasks.t85 import TASK, answers, check_file, solve

VARIANTS = TASK.variant_ids()


@pytest.mark.slow  # dynagrade check in CI runs these checks on every variant
@pytest.mark.parametrize("variant", VARIANTS)
def test_every_check_passes(variant):
    results = check_file(TASK.load(variant))
    assert [f"{r.name}: {r.message}" for r in results if not r.ok] == []
    assert {"stable equilibrium", "simulation agrees", "drawing consistent"} <= {
        r.name for r in results
    }


@pytest.mark.parametrize("variant", VARIANTS)
def test_key_has_the_four_answers(variant):
    key = TASK.answer_key(TASK.load(variant))
    assert set(key.answers) == {"k", "T", "a", "y_t"}
    assert key.answers["T"].value == pytest.approx(2 * math.pi / key.answers["k"].value)


def test_worked_example():
    # The book's own formulas: A = m1 + m2/2 + 16/3 m6 + 6 m4 = 24 kg, C = 9c - 8 G6/l.
    a_red = 1 + 2 / 2 + 16 / 3 * 3 + 6 * 1
    stiff = 9 * 2000 - 8 * 3 * 9.81 / 0.6
    vib = solve(TASK.load("example"))
    assert pytest.approx(a_red, rel=1e-12) == vib.A0
    assert pytest.approx(stiff, rel=1e-12) == vib.C
    k = math.sqrt(stiff / a_red)
    assert vib.k == pytest.approx(k, rel=1e-12)  # book: 27.1 1/s
    assert vib.period == pytest.approx(0.2320, abs=1e-4)  # book: 0.23 s
    amplitude = answers(TASK.load("example"))["a"].value
    # The book prints a = 3.6·10⁻² m; from its own numbers a = √(0.2² + (8/k)²) cm = 3.6·10⁻³ m.
    assert amplitude == pytest.approx(math.hypot(0.2, 8 / k), rel=1e-12)
    assert amplitude == pytest.approx(0.3567, abs=1e-4)


@pytest.mark.parametrize(
    ("raw", "status"),
    [
        ("0.2*cos(27.09*t) + 0.2954*sin(27.09*t)", "correct"),
        ("0.3567*sin(27.09*t + 0.5951)", "correct"),
        ("y = 0.3567*cos(27.09*t - 0.9757)", "correct"),
        ("0.2*cos(27.09*t)", "wrong"),
        ("0.3567*sin(27.09*t)", "wrong"),
    ],
)
def test_law_is_graded_as_a_function(raw, status):
    law = answers(TASK.load("example"))["y_t"]
    assert compare_expression(law, raw).status == status


@pytest.mark.parametrize("raw", ["27.09 1/s", "27.09 s^-1", "27.09 rad/s", "27.09"])
def test_frequency_units(raw):
    k = answers(TASK.load("example"))["k"]
    assert compare_quantity(k, raw, UnitPolicy()).status == "correct"
