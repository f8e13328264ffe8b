"""Grade one submission against one answer key; reading the file is :mod:`.read`."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from functools import lru_cache

from dynagrade.grading.compare import (
    SYMBOLIC_BASES,
    compare_expression,
    compare_quantity,
    measure_quantity,
    within_tolerance,
)
from dynagrade.grading.compare import verdict as make_verdict
from dynagrade.grading.equations import compare_equations
from dynagrade.grading.quantity import AnswerInvalid
from dynagrade.grading.read import (
    MAX_SUBMISSION_BYTES,
    SubmissionRejected,
    read_submission,
    read_submission_with_notes,
    read_submissions_with_notes,
)
from dynagrade.models import (
    Answer,
    AnswerKey,
    EquationsAnswer,
    ExpressionAnswer,
    Grade,
    QuantityAnswer,
    Submission,
    UnitPolicy,
    Verdict,
)
from dynagrade.units import ureg

__all__ = [
    "MAX_SUBMISSION_BYTES",
    "SubmissionRejected",
    "grade_submission",
    "read_submission",
    "read_submission_with_notes",
    "read_submissions_with_notes",
]

DEFAULT_POLICY = UnitPolicy()  # frozen, so one shared default is safe

MISTAKE_MESSAGES = {
    "g=10": "your value matches what g = 10 m/s² gives — use g = 9.81 m/s²",
    "degrees-as-radians": (
        "your value matches an angle in degrees taken as radians (or the reverse) — "
        "check the angle mode of your calculator"
    ),
    "friction-forgotten": "your value matches the result without friction — include the friction force",
    "friction-sign": (
        "your value matches friction pointing the wrong way — friction opposes the sliding"
    ),
    "inertia-forgotten": (
        "your value matches the result without the rotational inertia — include J·ε of the bodies"
    ),
    "cm-as-m": "your value is off by a factor of 100 — check the conversion between cm and m",
    "factor-1000": (
        "your value is off by a factor of 1000 — check the prefixes: kN and N, km and m, kg and g"
    ),
    "sign-error": (
        "your value has the right size but the opposite sign — check the sense you took as "
        "positive and the signs of the forces and moments"
    ),
    "cyclic-frequency": (
        "your value matches a cyclic frequency ν = k/2π (cycles or revolutions per second) — the "
        "circular frequency k (an angular velocity ω) is asked, in 1/s (rad/s)"
    ),
    "book-mean-acceleration": (
        "your a1 matches the book's shortcut a1 = v1²/(2s), the mean of d(v²)/(2 ds) over the "
        "path; for this mechanism the coefficients of the kinetic energy change with the "
        "position, so find a1 at s itself: differentiate the energy theorem with respect to time "
        "(or use the equation of motion) at s"
    ),
    "initial-velocity-forgotten": (
        "your law matches the one with a zero initial velocity — check the initial conditions: "
        "the table gives q'(0)"
    ),
    "initial-position-forgotten": (
        "your law matches the one with a zero initial coordinate — check the initial conditions: "
        "the table gives q(0)"
    ),
    "friction-sense": (
        "your law matches friction taken in the other sense — friction opposes the sliding "
        "that starts the motion"
    ),
    "premature-rounding": (
        "your value matches rounding an intermediate result too early — "
        "keep at least four significant figures until the end"
    ),
}
"""What to tell a student whose value matches a named mistake model (what to check, not the
answer)."""

_SLIPS = (
    ("sign-error", -1.0),
    ("cm-as-m", 100.0),
    ("cm-as-m", 0.01),
    ("factor-1000", 1000.0),
    ("factor-1000", 0.001),
)
"""Slips found by scaling the reference (not values: the factor a slip multiplies by)."""
_ANGULAR_SLIPS = (("cyclic-frequency", 1 / (2 * math.pi)),)
"""Slips of an angular frequency or velocity (1/s): ν = k/2π given for k."""


# --------------------------------------------------------------------------- grading


def grade_submission(
    sub: Submission,
    key: AnswerKey,
    *,
    policy: UnitPolicy = DEFAULT_POLICY,
    file: str,
    name: str | None,
    notes: Sequence[str] = (),
) -> Grade:
    """Grade every answer of ``key`` (in key order); raise SubmissionRejected on a key mismatch."""
    if (sub.task, sub.variant) != (key.task, key.variant):
        raise SubmissionRejected(
            f"{file}: the submission is for task {sub.task} variant {sub.variant}, "
            f"but the key is for task {key.task} variant {key.variant}"
        )
    lookup, renamed = match_answer_names(sub.answers, key.answers)
    verdicts = []
    for answer_name, answer in key.answers.items():
        raw = sub.answers.get(lookup.get(answer_name, answer_name))
        try:
            verdicts.append(grade_answer(answer, raw, key, policy))
        except Exception as error:  # a bug must cost one answer, never the rest of the file
            verdicts.append(
                make_verdict(
                    answer.name, answer.weight, "invalid", "internal-error",
                    f"this answer could not be graded (internal error: {type(error).__name__}); "
                    "please report it",
                    expected="", raw=raw,
                )
            )  # fmt: skip
    used = set(lookup.values())
    unknown = [n for n in sub.answers if n not in key.answers and n not in used]
    reasons = ["graded", *notes]
    if renamed:
        reasons.append("answer names matched ignoring case: " + ", ".join(renamed))
    if unknown:
        reasons.append("ignored unknown answers: " + ", ".join(unknown))
    return Grade(
        file=file,
        id=sub.id,
        name=name,
        task=sub.task,
        variant=sub.variant,
        status="graded",
        reason="; ".join(reasons),
        score=sum(verdict.score for verdict in verdicts),
        max_score=sum(verdict.weight for verdict in verdicts),
        verdicts=tuple(verdicts),
    )


def grade_answer(answer: Answer, raw: object, key: AnswerKey, policy: UnitPolicy) -> Verdict:
    """Grade one submitted answer (None: not given) and name its mistake if it is wrong."""
    if isinstance(answer, ExpressionAnswer):
        return compare_expression(answer, raw)
    if isinstance(answer, EquationsAnswer):
        return compare_equations(answer, raw)
    graded = compare_quantity(answer, raw, policy)
    if graded.status == "wrong" and graded.mistake is None:
        graded = name_mistake(graded, answer, raw, key, policy)
    return graded


def match_answer_names(
    submitted: Mapping[str, str], expected: Mapping[str, object]
) -> tuple[dict[str, str], list[str]]:
    """Map key answer names to the submitted names that differ only in case, where unambiguous.

    Return ``(key name -> submitted name, notes "V_C → v_C")``.  A name is matched only when no
    submitted name equals it exactly, exactly one submitted name folds to it, and no other key
    name folds the same way (``T`` and ``t`` in one key are never guessed).
    """
    if all(name in submitted for name in expected):
        return {}, []  # every name as the key writes it: nothing to match
    folded_keys: dict[str, list[str]] = {}
    for name in expected:
        folded_keys.setdefault(name.casefold(), []).append(name)
    folded_subs: dict[str, list[str]] = {}
    for name in submitted:
        if name not in expected:
            folded_subs.setdefault(name.strip().casefold(), []).append(name)
    lookup: dict[str, str] = {}
    notes = []
    for name in expected:
        if name in submitted:
            continue
        fold = name.casefold()
        candidates = folded_subs.get(fold, [])
        if len(candidates) == 1 and len(folded_keys[fold]) == 1:
            lookup[name] = candidates[0]
            notes.append(f"{candidates[0]} → {name}")
    return lookup, notes


def name_mistake(
    verdict: Verdict, answer: QuantityAnswer, raw: object, key: AnswerKey, policy: UnitPolicy
) -> Verdict:
    """Attach the first mistake model (or unit slip) whose value the wrong answer matches."""
    try:
        value = measure_quantity(answer, raw, policy)
    except AnswerInvalid:
        return verdict
    mistake = _matching_mistake(value, answer, key)
    if mistake is None:
        return verdict
    hint = MISTAKE_MESSAGES.get(mistake, f"your value matches the mistake '{mistake}'")
    return verdict.model_copy(update={"mistake": mistake, "message": f"{verdict.message}; {hint}"})


def _matching_mistake(value: float, answer: QuantityAnswer, key: AnswerKey) -> str | None:
    for mistake, produced in key.mistakes.items():
        if answer.name in produced and within_tolerance(
            value, produced[answer.name], answer.tolerance
        ):
            return mistake
    if answer.value == 0:
        return None
    slips = _slips(answer.unit)
    for mistake, factor in slips:
        if within_tolerance(value, answer.value * factor, answer.tolerance):
            return mistake
    return None


@lru_cache(maxsize=256)
def _slips(unit_text: str) -> tuple[tuple[str, float], ...]:
    """The slips a value in ``unit_text`` may carry (cached per unit: pint is slow to ask)."""
    if unit_text in SYMBOLIC_BASES:
        return (("sign-error", -1.0),)
    unit = ureg.parse_units(unit_text)
    if unit.dimensionless:
        if ureg.get_root_units(unit)[1] != ureg.radian:
            return (("sign-error", -1.0),)
        return (
            ("sign-error", -1.0),
            ("degrees-as-radians", 180 / math.pi),
            ("degrees-as-radians", math.pi / 180),
        )
    if str(unit.dimensionality) == "1 / [time]":
        return (*_SLIPS, *_ANGULAR_SLIPS)
    return _SLIPS
