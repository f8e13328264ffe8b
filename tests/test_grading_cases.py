"""The grading rules, as one table: reference, submission, verdict, note.

Each row is a case a careful instructor decides one way, and the README's "Grading rules" points
here.  ``verdict`` is the answer's status (correct / wrong / invalid / missing) or, for a whole
file given as bytes, the file's status (graded / rejected).  ``note`` is the verdict's note code
or the named mistake; for a file, ``answer=status/note`` of one of its answers, or words of the
reason it was rejected.  ``words`` must appear in the message the student reads.
"""

from __future__ import annotations

import codecs
import math
import time
from dataclasses import dataclass

import pytest

from dynagrade.grading.grade import SubmissionRejected, grade_submission, read_submission_with_notes
from dynagrade.models import (
    Answer,
    AnswerKey,
    EquationsAnswer,
    ExpressionAnswer,
    QuantityAnswer,
    Submission,
    Tolerance,
)

HANG_S = 2.0
"""A guard against hanging, not a speed measurement (that is scripts/fuzz_grade.py --bench): an
answer that once never finished must now finish well within this, even on a loaded machine."""


def _q(
    name: str, value: float, unit: str, display: str | None = None, **tol: float
) -> QuantityAnswer:
    return QuantityAnswer(
        name=name, label=name, value=value, unit=unit, display_unit=display or unit,
        tolerance=Tolerance(**tol),
    )  # fmt: skip


V_C = _q("v_C", 9.84, "m/s")
ONE = _q("v_C", 1.0, "m/s")
TAU = _q("tau", 2.0, "s")
MASS = _q("m", 389.0, "kg")
FORCE = _q("N", 2.05, "kN")
OMEGA = _q("omega", 29.8, "rad/s")
K = _q("k", 36.91, "1/s")
MOMENT = _q("M", 40.0, "N*m")
ALPHA = _q("alpha", math.pi / 6, "rad", "deg")
SMALL = _q("a", 0.321, "m")
SIGFIGS = _q("a", 0.321, "m", sigfigs=3)
ZERO_FLOOR = _q("v_C", 0.0, "m/s", abs=0.001)
ZERO_STRICT = _q("v_C", 0.0, "m/s")
G_SHARE = _q("N", 5 / 7, "G")
PATH = ExpressionAnswer(
    name="path_BC", label="y(x)", expr="0.26794919243112275*x + 0.1830127018922193*x^2",
    variable="x", unit="m", domain=(0.0, 4.0),
)  # fmt: skip
DAMPED = ExpressionAnswer(
    name="x1_t", label="x1(t)", expr="0.2*exp(-20*b*t/(17*m))", variable="t", unit="m",
    domain=(0.0, 2.0), parameters={"b": (1.0, 2.0), "m": (5.0, 10.0)},
)  # fmt: skip
LAW = ExpressionAnswer(
    name="y_t", label="y(t)", expr="2*cos(10*t)", variable="t", unit="cm", domain=(0.0, 2.0),
    mistakes={"initial-velocity-forgotten": "2*cos(10*t)", "friction-sense": "2*cos(10*t) + 1"},
)  # fmt: skip
"""A law with key-built mistake models (as 8.6 re-solves them); the first equals the reference,
so it is never offered: a correct answer is never a mistake."""

EQS = EquationsAnswer(
    name="equations", label="equations", equations=("(m1+m2)*x'' = P",), coordinates=("x",),
    parameters={"m1": (1.0, 2.0), "m2": (1.0, 2.0), "P": (1.0, 5.0)},
    state_ranges={"x": (-1.0, 1.0), "x'": (-1.0, 1.0)},
)  # fmt: skip

KEY = AnswerKey(
    task="8.1", variant="17", scene_hash="t", method="t",
    answers={"v_C": V_C, "tau": TAU, "path_BC": PATH},
)  # fmt: skip


def _file(answers: str, head: str = 'id: s1\ntask: "8.1"\nvariant: 17\n') -> bytes:
    return (head + "answers:\n" + answers).encode()


GOOD_ANSWERS = "  v_C: 9.84 m/s\n  tau: 2 s\n  path_BC: 0.268*x + 0.183*x^2\n"


@dataclass(frozen=True)
class Case:
    reference: Answer | AnswerKey
    submission: str | bytes
    verdict: str
    note: str
    words: str = ""


CASES = [
    # --- tolerance edges: 1 % of the reference, ties pass
    Case(V_C, "9.84 m/s", "correct", "correct"),
    Case(V_C, "9.9384 m/s", "correct", "correct", "correct"),  # exactly +1 %
    Case(V_C, "9.94 m/s", "wrong", "wrong-value", "9.94 m/s is outside 1 % of the reference"),
    Case(V_C, "9.7416 m/s", "correct", "correct"),  # exactly -1 %
    Case(V_C, "9.74 m/s", "wrong", "wrong-value"),
    Case(V_C, "984 cm/s", "correct", "correct"),
    Case(V_C, "35.42 km/h", "correct", "correct"),
    Case(V_C, "9.84", "correct", "correct"),  # policy: a bare number is in the sheet's unit
    Case(V_C, "", "missing", "missing"),
    Case(V_C, "9.84 s", "invalid", "wrong-dimension", "should be a speed"),
    # --- a reference of 0: only the absolute floor makes it gradable
    Case(ZERO_FLOOR, "0.0009 m/s", "correct", "correct"),
    Case(ZERO_FLOOR, "0.002 m/s", "wrong", "wrong-value", "± 0.001 m/s"),
    Case(ZERO_STRICT, "0 m/s", "correct", "correct"),
    Case(ZERO_STRICT, "1e-12 m/s", "wrong", "wrong-value"),
    # --- significant figures: the submission rounded to 3 figures must equal the reference's
    Case(SIGFIGS, "0.321 m", "correct", "correct"),
    Case(SIGFIGS, "0.3214 m", "correct", "correct"),
    Case(SIGFIGS, "0.3205 m", "correct", "correct"),  # half-up, as on paper
    Case(SIGFIGS, "0.322 m", "wrong", "wrong-value", "3 significant figures"),
    # --- messages show the digits the student wrote, never a rounding that looks right
    Case(ONE, "1.0101 m/s", "wrong", "wrong-value", "1.0101 m/s is outside 1 %"),
    Case(ONE, "101.01 cm/s", "wrong", "wrong-value", "101.01 cm/s (= 1.0101 m/s)"),
    # --- bounded evaluation: over budget is invalid, fast, with a reason
    Case(V_C, "sin(exp(exp(20))) m/s", "invalid", "too-large", "too large"),
    Case(V_C, "exp(exp(exp(1000))) m/s", "invalid", "too-large", "too large"),
    Case(V_C, "tan(exp(1e308)) m/s", "invalid", "too-large"),
    Case(V_C, "atan(0^-10) m/s", "invalid", "too-large"),
    Case(V_C, "(asin(sin(1e300)))^2 m/s", "wrong", "wrong-value"),  # finite: graded
    Case(V_C, "sqrt(-1) m/s", "invalid", "undefined", "not a real number"),
    Case(V_C, "9.84 m^9^9^9", "invalid", "unparsable", "cannot read the unit"),
    Case(V_C, "9**9**9**9 m/s", "invalid", "unparsable"),
    Case(PATH, "exp(exp(exp(x)))", "wrong", "undefined"),
    Case(PATH, "x^9^9^9", "invalid", "unparsable", "exponent too large"),
    # --- Cyrillic GOST units and look-alike letters, said so in the feedback
    Case(V_C, "9.84 м/с", "correct", "correct", "read the Cyrillic"),
    Case(V_C, "9.84 m/с", "correct", "correct", "as '9.84 m/s'"),  # one Cyrillic с
    Case(V_C, "984 см/с", "correct", "correct"),
    Case(V_C, "35.42 км/ч", "correct", "correct"),
    Case(TAU, "2 с", "correct", "correct"),
    Case(_q("t", 120.0, "s"), "2 мин", "correct", "correct"),
    Case(MASS, "389 кг", "correct", "correct"),
    Case(MASS, "389000 г", "correct", "correct"),
    Case(MASS, "0.389 т", "correct", "correct"),
    Case(FORCE, "2.05 кН", "correct", "correct"),
    Case(FORCE, "2050 Н", "correct", "correct"),
    Case(_q("W", 40.0, "J"), "40 Дж", "correct", "correct"),
    Case(_q("P", 1500.0, "W"), "1.5 кВт", "correct", "correct"),
    Case(OMEGA, "29.8 рад/с", "correct", "correct"),
    Case(OMEGA, "29.8 rаd/s", "correct", "correct"),  # a Cyrillic а inside rad
    Case(OMEGA, "284.6 об/мин", "correct", "correct"),
    Case(ALPHA, "30 град", "correct", "correct"),
    Case(_q("f", 5.875, "Hz"), "5.875 Гц", "correct", "correct"),
    Case(PATH, "0.268*х + 0.183*х^2", "correct", "correct", "read the Cyrillic letter 'х' as 'x'"),
    Case(PATH, "у(х) = 0.268*х + 0.183*х^2", "correct", "correct"),
    # --- degree signs and the book's notation of powers of ten
    Case(ALPHA, "30°", "correct", "correct"),
    Case(ALPHA, "30º", "correct", "correct"),  # U+00BA, what a Mac types
    Case(ALPHA, "30˚", "correct", "correct"),  # U+02DA
    Case(SMALL, "3.21·10^-1 m", "correct", "correct"),
    Case(SMALL, "3.21×10^-1 m", "correct", "correct"),
    Case(SMALL, "3.21*10^-1 m", "correct", "correct"),
    # --- constant expressions before a unit or G; '*' between a number and its unit
    Case(G_SHARE, "5/7 G", "correct", "correct"),
    Case(G_SHARE, "8/7*G", "wrong", "wrong-value"),
    Case(G_SHARE, "0.714 G", "correct", "correct"),
    Case(G_SHARE, "-5/7 G", "wrong", "sign-error", "opposite sign"),
    Case(G_SHARE, "5/7 kN", "invalid", "wrong-dimension", "multiple of G"),
    Case(V_C, "9.84*m/s", "correct", "correct"),
    Case(V_C, "9.84·m/s", "correct", "correct"),
    Case(V_C, "5/7 m/s", "wrong", "wrong-value", "5/7 m/s (= 0.714285714286 m/s)"),
    Case(V_C, "2*4.92 m/s", "correct", "correct"),
    Case(V_C, "9,84 m/s", "correct", "correct"),  # decimal comma
    # --- expressions: implicit products, e^(...), name(var) =, decimal commas
    Case(PATH, "0.268x + 0.183x^2", "correct", "correct"),
    Case(PATH, "x*(0.268+0.183x)", "correct", "correct"),
    Case(PATH, "0,268*x + 0,183*x^2", "correct", "correct"),
    Case(PATH, "y(x) = 0.268*x + 0.183*x^2", "correct", "correct"),
    Case(PATH, "path_BC = 0.268*x + 0.183*x^2", "correct", "correct"),
    Case(DAMPED, "0.2*e^(-20*b*t/(17*m))", "correct", "correct"),
    Case(DAMPED, "x1(t) = 0.2*exp(-20*b*t/(17*m))", "correct", "correct"),
    Case(DAMPED, "x1(t) = 0.2*exp(-20*b*t/(17m))", "correct", "correct"),
    Case(EQS, "(m1+m2)*х'' = P", "correct", "correct", "read Cyrillic letters"),
    Case(EQS, "(m1+m2)x'' = P", "correct", "correct"),
    Case(EQS, "(m1+m2)*x'' = P*sin(exp(exp(20)))", "invalid", "too-large"),
    Case(EQS, "(m1+m2)*x'' = 1,5*P", "wrong", "wrong-value"),  # 1,5 is 1.5
    # --- physics first: a path must pass through its start point
    Case(PATH, "0.268*x + 0.183*x^2 + 0.03", "wrong", "start-point", "start point"),
    Case(PATH, "0.268*x + 0.183*x^2 + 0.0004", "correct", "correct"),  # 0.01 % of its size
    Case(PATH, "0.27*x + 0.183*x^2", "correct", "correct"),  # rounded coefficients pass
    # --- physics first: Hz is not 1/s for an angular frequency; J is not N·m for a moment
    Case(K, "36.91 1/s", "correct", "correct"),
    Case(K, "36.91 rad/s", "correct", "correct"),
    Case(K, "36.91 Hz", "wrong", "cyclic-frequency", "k = 2πν"),
    Case(K, "5.875 Hz", "wrong", "cyclic-frequency", "cyclic frequency ν = k/2π"),
    Case(K, "5.875 1/s", "wrong", "cyclic-frequency", "cyclic frequency ν = k/2π"),
    Case(K, "5.875 Гц", "wrong", "cyclic-frequency"),
    Case(MOMENT, "40 N*m", "correct", "correct"),
    Case(MOMENT, "40 N·m", "correct", "correct"),
    Case(MOMENT, "0.04 kN*m", "correct", "correct"),
    Case(MOMENT, "40 J", "invalid", "wrong-dimension", "unit of energy"),
    Case(MOMENT, "40 Дж", "invalid", "wrong-dimension", "a moment of force is measured in N·m"),
    # --- named mistakes found by transforming or re-solving the reference
    Case(V_C, "-9.84 m/s", "wrong", "sign-error", "check the sense you took as positive"),
    Case(FORCE, "2050 kN", "wrong", "factor-1000", "kN and N"),
    Case(FORCE, "2.05 N", "wrong", "factor-1000", "kN and N"),
    Case(SMALL, "32.1 m", "wrong", "cm-as-m", "cm and m"),
    Case(ALPHA, "0.5236 deg", "wrong", "degrees-as-radians", "angle mode"),
    Case(PATH, "-0.268*x - 0.183*x^2", "wrong", "y-upward", "y measured upward"),
    Case(DAMPED, "-0.2*exp(-20*b*t/(17*m))", "wrong", "sign-error"),
    Case(LAW, "2*cos(10*t) + 1", "wrong", "friction-sense", "friction opposes the sliding"),
    Case(LAW, "2*cos(10*t)", "correct", "correct"),
    Case(V_C, "12 m/s", "wrong", "wrong-value", "outside 1 %"),  # no mistake fits: none named
    # --- whole files: the rest of a file is graded whatever one answer holds
    Case(KEY, _file(GOOD_ANSWERS), "graded", "v_C=correct/correct"),
    Case(
        KEY,
        _file("  v_C: exp(exp(exp(1000))) m/s\n  tau: 2 s\n"),
        "graded",
        "v_C=invalid/too-large",
    ),
    Case(
        KEY, _file("  v_C: exp(exp(exp(1000))) m/s\n  tau: 2 s\n"), "graded", "tau=correct/correct"
    ),
    Case(KEY, _file("  v_C: !!float abc\n  tau: 2 s\n"), "graded", "v_C=invalid/unparsable"),
    Case(KEY, _file("  v_C: !!bool maybe\n  tau: 2 s\n"), "graded", "v_C=invalid/unparsable"),
    Case(KEY, _file("  v_C: !!timestamp 2024-13-45\n"), "graded", "v_C=invalid/unparsable"),
    Case(KEY, _file("  v_C: !!int 9.84\n"), "graded", "v_C=correct/correct"),
    Case(
        KEY,
        _file("  V_C: 9.84 m/s\n  Tau: 2 s\n"),
        "graded",
        "v_C=correct/correct",
        "answer names matched ignoring case: V_C → v_C, Tau → tau",
    ),
    Case(
        KEY,
        _file("  v_C: 9.84 m/s\n  v_C: 12 m/s\n"),
        "rejected",
        "key 'answers.v_C' is given twice",
    ),
    Case(
        KEY,
        _file(GOOD_ANSWERS, 'id: s1\nid: s2\ntask: "8.1"\nvariant: 17\n'),
        "rejected",
        "key 'id' is given twice",
    ),
    Case(
        KEY,
        codecs.BOM_UTF16_LE + _file(GOOD_ANSWERS).decode().encode("utf-16-le"),
        "graded",
        "v_C=correct/correct",
        "decoded as UTF-16",
    ),
    Case(
        KEY,
        codecs.BOM_UTF16_BE + _file(GOOD_ANSWERS).decode().encode("utf-16-be"),
        "graded",
        "tau=correct/correct",
    ),
    Case(KEY, _file("\tv_C: 9.84 m/s\n"), "rejected", "a tab: YAML indents with spaces only"),
    Case(
        KEY,
        _file(GOOD_ANSWERS.replace("9.84 m/s", "9.84 м/с")).decode().encode("cp1251"),
        "graded",
        "v_C=correct/correct",
        "decoded as cp1251",
    ),
]


def _grade_file(key: AnswerKey, data: bytes) -> tuple[str, str, dict[str, object]]:
    try:
        sub, notes = read_submission_with_notes(data, source="s.yaml")
    except SubmissionRejected as error:
        return "rejected", str(error), {}
    grade = grade_submission(sub, key, file="s.yaml", name=None, notes=notes)
    return grade.status, grade.reason, {v.name: v for v in grade.verdicts}


def _case_id(case: Case) -> str:
    shown = case.submission if isinstance(case.submission, str) else repr(case.submission[:40])
    return f"{getattr(case.reference, 'name', 'file')}:{shown[:40]}"


@pytest.mark.parametrize("case", CASES, ids=_case_id)
def test_grading_case(case: Case) -> None:
    start = time.perf_counter()
    if isinstance(case.reference, AnswerKey):
        assert isinstance(case.submission, bytes)
        status, reason, verdicts = _grade_file(case.reference, case.submission)
        assert time.perf_counter() - start < HANG_S * len(case.reference.answers)
        assert status == case.verdict, reason
        if status == "rejected":
            assert reason.startswith("s.yaml: ") and case.note in reason
            return
        name, _, expected = case.note.partition("=")
        verdict = verdicts[name]
        assert f"{verdict.status}/{verdict.note}" == expected, verdict.message  # type: ignore[attr-defined]
        assert case.words in reason or case.words in verdict.message  # type: ignore[attr-defined]
        return
    answer = case.reference
    key = AnswerKey(task="8.1", variant="1", scene_hash="t", method="t",
                    answers={answer.name: answer})  # fmt: skip
    sub = Submission(id="s1", task="8.1", variant="1", answers={answer.name: case.submission})
    verdict = grade_submission(sub, key, file="s.yaml", name=None).verdicts[0]
    assert time.perf_counter() - start < HANG_S
    assert verdict.status == case.verdict, verdict.message
    assert (verdict.mistake or verdict.note) == case.note, verdict.message
    assert case.words in verdict.message
    if verdict.status != "correct":
        assert verdict.score == 0.0
