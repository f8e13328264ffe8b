"""Tolerance rules and comparisons; the tables are the documentation of how grading behaves."""

from __future__ import annotations

import math
import time

import pytest
from hypothesis import given
from hypothesis import strategies as st

from dynagrade.grading.compare import (
    compare_expression,
    compare_quantity,
    round_sigfigs,
    sample_points,
    within_tolerance,
)
from dynagrade.models import ExpressionAnswer, QuantityAnswer, Tolerance, UnitPolicy

ONE_PERCENT = Tolerance()
ACCEPT = UnitPolicy(missing_unit="accept")
REJECT = UnitPolicy(missing_unit="reject")

# (x, reference, tolerance, correct?)
TOLERANCE = [
    (2.02, 2.0, ONE_PERCENT, True),  # exactly at 1 %: ties go to the student
    (1.98, 2.0, ONE_PERCENT, True),
    (2.0201, 2.0, ONE_PERCENT, False),  # just outside
    (-2.02, -2.0, ONE_PERCENT, True),  # sign does not matter for the bound
    (2.0, -2.0, ONE_PERCENT, False),
    (0.0, 0.0, ONE_PERCENT, True),  # zero reference, no floor: only exact 0 passes
    (1e-12, 0.0, ONE_PERCENT, False),
    (0.004, 0.0, Tolerance(abs=0.005), True),  # ... so the YAML sets abs for such answers
    (0.006, 0.0, Tolerance(abs=0.005), False),
    (0.0104, 0.01, Tolerance(rel=0.01, abs=0.001), True),  # floor wider than 1 % of a small ref
    (2.0, 2.0, Tolerance(rel=0.0), True),
    (2.0000001, 2.0, Tolerance(rel=0.0), False),
    (1.43, 1.4278, Tolerance(sigfigs=3), True),
    (1.4278, 1.4278, Tolerance(sigfigs=3), True),  # more figures are rounded first
    (1.425, 1.4278, Tolerance(sigfigs=3), True),  # 1.425 -> 1.43, half-up as on paper
    (1.42, 1.4278, Tolerance(sigfigs=3), False),
    (1.4, 1.4278, Tolerance(sigfigs=3), False),  # too few figures
    (9.996, 9.9961, Tolerance(sigfigs=3), True),  # both round to 10.0
    (0.0, 0.0, Tolerance(sigfigs=3), True),
    (0.001, 0.0, Tolerance(sigfigs=3), False),
    (0.001, 0.0, Tolerance(sigfigs=3, abs=0.01), True),  # abs is a floor in sigfigs mode too
    (math.nan, 2.0, ONE_PERCENT, False),
    (math.inf, math.inf, ONE_PERCENT, False),
]


@pytest.mark.parametrize(("x", "ref", "tol", "correct"), TOLERANCE)
def test_within_tolerance(x: float, ref: float, tol: Tolerance, correct: bool) -> None:
    assert within_tolerance(x, ref, tol) is correct


@given(
    st.floats(min_value=1e-6, max_value=1e6),
    st.floats(min_value=-0.05, max_value=0.05),
    st.floats(min_value=1e-3, max_value=1e3),
)
def test_tolerance_is_scale_free(ref: float, offset: float, scale: float) -> None:
    x = ref * (1 + offset)
    if abs(abs(offset) - 0.01) < 1e-6:
        return  # at the boundary scaling may round either way
    assert within_tolerance(x, ref, ONE_PERCENT) == within_tolerance(
        x * scale, ref * scale, ONE_PERCENT
    )


def test_round_sigfigs() -> None:
    assert str(round_sigfigs(1.4278, 3)) == "1.43"
    assert str(round_sigfigs(0.0012345, 2)) == "0.0012"
    assert round_sigfigs(12345.0, 2) == 12000


TAU = QuantityAnswer(name="tau", label="τ", value=2.0, unit="s", display_unit="s")
SPEED = QuantityAnswer(name="v", label="v", value=10.0, unit="m/s", display_unit="km/h")
ALPHA = QuantityAnswer(name="alpha", label="α", value=math.pi / 6, unit="rad", display_unit="deg")
FRICTION = QuantityAnswer(name="f", label="f", value=0.2, unit="", display_unit="")
TENSION = QuantityAnswer(name="T", label="T", value=0.93, unit="G", display_unit="G")
HEIGHT = QuantityAnswer(name="h", label="h", value=1.25, unit="m", display_unit="cm")

# (answer, raw, policy, status, note)
QUANTITIES = [
    (TAU, "2.00 s", ACCEPT, "correct", "correct"),
    (TAU, "2,02 s", ACCEPT, "correct", "correct"),
    (TAU, "2.43 s", ACCEPT, "wrong", "wrong-value"),
    (TAU, "2000 ms", ACCEPT, "correct", "correct"),
    (TAU, "2", ACCEPT, "correct", "correct"),
    (TAU, "2", REJECT, "invalid", "no-unit"),
    (TAU, "2 m", ACCEPT, "invalid", "wrong-dimension"),
    (TAU, "two", ACCEPT, "invalid", "unparsable"),
    (TAU, "", ACCEPT, "missing", "missing"),
    (TAU, None, ACCEPT, "missing", "missing"),
    (TAU, ["2 s"], ACCEPT, "invalid", "unparsable"),
    (TAU, "x" * 10_000_000, ACCEPT, "invalid", "too-long"),
    (SPEED, "36 km/h", ACCEPT, "correct", "correct"),
    (SPEED, "10 m/s", ACCEPT, "correct", "correct"),
    (SPEED, "36", ACCEPT, "correct", "correct"),  # bare number read in the sheet's km/h
    (SPEED, "10", ACCEPT, "wrong", "wrong-value"),
    (ALPHA, "30°", ACCEPT, "correct", "correct"),
    (ALPHA, "0.5236 rad", ACCEPT, "correct", "correct"),
    (ALPHA, "30", ACCEPT, "correct", "correct"),
    (ALPHA, "30 m", ACCEPT, "invalid", "wrong-dimension"),
    (FRICTION, "0.2", REJECT, "correct", "correct"),
    (FRICTION, "0,2", ACCEPT, "correct", "correct"),
    (TENSION, "0.93 G", ACCEPT, "correct", "correct"),
    (TENSION, "0.93G", ACCEPT, "correct", "correct"),
    (TENSION, "0.5 G", ACCEPT, "wrong", "wrong-value"),
    (TENSION, "0.93 N", ACCEPT, "invalid", "wrong-dimension"),
    (HEIGHT, "125 cm", ACCEPT, "correct", "correct"),
    (HEIGHT, "1.25 m", ACCEPT, "correct", "correct"),
    (HEIGHT, "1.25", ACCEPT, "wrong", "wrong-value"),  # bare number is in cm: 1.25 cm
]


@pytest.mark.parametrize(
    ("answer", "raw", "policy", "status", "note"), QUANTITIES, ids=lambda v: repr(v)[:20]
)
def test_compare_quantity(
    answer: QuantityAnswer, raw: object, policy: UnitPolicy, status: str, note: str
) -> None:
    start = time.perf_counter()
    verdict = compare_quantity(answer, raw, policy)
    assert time.perf_counter() - start < 2.0
    assert (verdict.status, verdict.note) == (status, note)
    assert verdict.score == (answer.weight if status == "correct" else 0.0)
    assert verdict.received is None or len(verdict.received) <= 80


def test_wrong_message_hides_the_reference() -> None:
    verdict = compare_quantity(TAU, "2.43 s", ACCEPT)
    assert verdict.message == "2.43 s is outside 1 % of the reference"
    assert verdict.expected == "2.000 s"
    assert compare_quantity(SPEED, "1 km/h", ACCEPT).expected == "36.00 km/h"


def test_absolute_floor_is_described() -> None:
    zero = QuantityAnswer(
        name="a", label="a", value=0.0, unit="m/s^2", display_unit="m/s^2",
        tolerance=Tolerance(abs=0.01),
    )  # fmt: skip
    assert compare_quantity(zero, "0.005 m/s^2", ACCEPT).status == "correct"
    verdict = compare_quantity(zero, "0.5 m/s^2", ACCEPT)
    assert verdict.status == "wrong"
    assert "± 0.01 m/s^2" in verdict.message


PATH = ExpressionAnswer(
    name="y", label="y(x)", expr="0.58*x + 0.1*x^2", variable="x", unit="m", domain=(0.0, 5.0)
)
SINE = ExpressionAnswer(
    name="y", label="y(t)", expr="0.1*sin(2*pi*t)", variable="t", unit="s", domain=(0.0, 2.0)
)

# (answer, raw, status, note)
EXPRESSIONS = [
    (PATH, "0.58*x + 0.1*x^2", "correct", "correct"),
    (PATH, "x*(0.58+0.1*x)", "correct", "correct"),
    (PATH, "y = x*(0.58 + 0.1*x)", "correct", "correct"),
    (PATH, "y(x) = 0.1*x**2 + 0.58*x", "correct", "correct"),
    (PATH, "0.68*x + 0.1*x^2", "wrong", "wrong-value"),
    (PATH, "0.58*x - 0.1*x^2", "wrong", "wrong-value"),
    (PATH, "0.58*x + 0.1*x^2 + 0.001", "correct", "correct"),  # within 1 % of max |y|
    (PATH, "sqrt(x - 1)", "wrong", "undefined"),
    (PATH, "1/(x - 2.5390625)", "wrong", "undefined"),  # a pole on sample 32
    (PATH, "0.58*t", "invalid", "unparsable"),
    (PATH, "0.58x +", "invalid", "unparsable"),
    (PATH, "__import__('os').system('ls')", "invalid", "unparsable"),
    (PATH, "x" * 600, "invalid", "too-long"),
    (PATH, "9**9**9**9", "invalid", "unparsable"),
    (PATH, "   ", "missing", "missing"),
    (PATH, None, "missing", "missing"),
    (SINE, "sin(2*pi*t)/10", "correct", "correct"),  # near its zeros the scaled floor holds
    (SINE, "0.1*sin(2*pi*t) + 0.0005", "correct", "correct"),
    (SINE, "0.1*cos(2*pi*t)", "wrong", "wrong-value"),
    (SINE, "0", "wrong", "wrong-value"),  # a constant is spread over the samples
    (SINE, "1/0", "wrong", "undefined"),
    (SINE, "y = 0.1*sin(6.2832*t)", "correct", "correct"),
]


@pytest.mark.parametrize(
    ("answer", "raw", "status", "note"), EXPRESSIONS, ids=lambda v: repr(v)[:25]
)
def test_compare_expression(answer: ExpressionAnswer, raw: object, status: str, note: str) -> None:
    start = time.perf_counter()
    verdict = compare_expression(answer, raw)
    assert time.perf_counter() - start < 2.0
    assert (verdict.status, verdict.note) == (status, note)


def test_expression_samples_the_physical_domain() -> None:
    points = sample_points((10.0, 20.0))
    assert len(points) == 64
    assert 10.0 < points.min() < 10.1 and 19.9 < points.max() < 20.0
    # A function that only differs outside [-2, 2] is caught.
    far = ExpressionAnswer(
        name="y", label="y", expr="x", variable="x", unit="m", domain=(0.0, 10.0)
    )
    assert compare_expression(far, "x + (x > 5)").status == "invalid"
    assert compare_expression(far, "x + abs(x - 2) - (x - 2)").status == "wrong"


def test_expression_wrong_message_names_where() -> None:
    verdict = compare_expression(PATH, "0.68*x + 0.1*x^2")
    assert verdict.message.startswith("your expression differs from the reference by more than 1 %")
    assert verdict.expected == "0.58*x + 0.1*x^2 (m)"


# --------------------------------------------------------------------------- read once


def test_an_answer_read_again_gives_the_same_verdict_right_or_refused() -> None:
    """Reads are cached per text (grading, the mistake, the copy check each ask); a cached
    refusal is raised afresh, with the same message, however often it is asked."""
    from dynagrade.grading.compare import _read_cached, forget_answers, read_quantity
    from dynagrade.grading.quantity import AnswerInvalid

    forget_answers()
    answer = QuantityAnswer(name="v", label="v", value=2.0, unit="m/s", display_unit="m/s")
    for raw in ("2.0 m/s", "7 km/h", "2 furlongs", "", "x" * 101):
        first = compare_quantity(answer, raw, ACCEPT)
        assert compare_quantity(answer, raw, ACCEPT) == first
    assert _read_cached.cache_info().hits > 0
    messages = set()
    for _ in range(3):
        with pytest.raises(AnswerInvalid) as refused:
            read_quantity(answer, "2 furlongs", ACCEPT)
        messages.add(refused.value.message)
        assert refused.value.__traceback__ is not None
        assert len(list(_walk(refused.value.__traceback__))) < 5  # not one more frame a raise
    assert len(messages) == 1


def test_a_text_too_long_for_any_answer_is_never_kept() -> None:
    from dynagrade.grading.compare import _read_cached, forget_answers

    forget_answers()
    answer = QuantityAnswer(name="v", label="v", value=2.0, unit="m/s", display_unit="m/s")
    huge = "2" * 60_000 + " m/s"  # a 60 KB answer: refused as too long, and not cached
    assert compare_quantity(answer, huge, ACCEPT).note == "too-long"
    assert _read_cached.cache_info().currsize == 0


def _walk(tb):  # type: ignore[no-untyped-def]
    while tb is not None:
        yield tb
        tb = tb.tb_next
