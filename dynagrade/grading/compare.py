"""Compare one submitted answer with its reference: small, named, pure functions.

Every comparison returns a :class:`~dynagrade.models.Verdict` (the STACK shape): status, score,
a stable ``note`` code and a message for the student.  Input that cannot be read is ``invalid``,
never ``wrong``.  Messages never reveal the reference; ``expected`` (for the instructor) does.

Answers whose true value is 0 need ``tolerance.abs`` in the variant YAML: with ``abs = 0`` a
relative tolerance of a zero reference is zero, and only an exact 0 passes.
"""

from __future__ import annotations

import math
import re
from decimal import ROUND_HALF_UP, Decimal
from functools import partial

import numpy as np

from dynagrade.expr import LAW_LENGTH, LAW_NODES, ExprError, parse
from dynagrade.grading.quantity import AnswerInvalid, parse_multiple, parse_quantity
from dynagrade.models import (
    ExpressionAnswer,
    QuantityAnswer,
    Tolerance,
    UnitPolicy,
    Verdict,
    VerdictStatus,
)
from dynagrade.units import ureg

SYMBOLIC_BASES = frozenset({"G"})
"""Units that name a symbolic base, not a pint unit (pint would read ``G`` as gauss).

An answer with ``unit: G`` is graded with :func:`~dynagrade.grading.quantity.parse_multiple`.
"""

SAMPLES = 64
PARAMETER_SEED = 85
"""Seed of the parameter samples of a law with parameters (8.6): reproducible verdicts."""
RECEIVED_LENGTH = 80
BOUNDARY_SLACK = 1e-9
"""Relative slack on the tolerance bound, so that a value exactly at 1 % passes despite rounding."""


# --------------------------------------------------------------------------- tolerance


def within_tolerance(x: float, ref: float, tol: Tolerance) -> bool:
    """Tell whether ``x`` matches ``ref`` under ``tol`` (see :class:`Tolerance`); ties pass."""
    if not (math.isfinite(x) and math.isfinite(ref)):
        return False
    error = abs(x - ref)
    if tol.sigfigs is not None:
        # The absolute floor still applies, so that a reference of 0 is gradable.
        return error <= tol.abs or round_sigfigs(x, tol.sigfigs) == round_sigfigs(ref, tol.sigfigs)
    return error <= max(tol.rel * abs(ref), tol.abs) * (1.0 + BOUNDARY_SLACK)


def round_sigfigs(x: float, figures: int) -> Decimal:
    """Round ``x`` half-up to ``figures`` significant figures, as written in decimal."""
    # repr gives the shortest decimal that reads back as x: 1.425 rounds up, as on paper.
    value = Decimal(repr(x))
    if value == 0:
        return Decimal(0)
    exponent = value.adjusted() - figures + 1
    return value.quantize(Decimal(1).scaleb(exponent), rounding=ROUND_HALF_UP)


def format_sig(value: float, figures: int = 4) -> str:
    """Format ``value`` with ``figures`` significant figures (for people, not for computing)."""
    text = f"{value:#.{figures}g}"
    return text.rstrip(".") if "e" not in text else text


def describe_tolerance(tol: Tolerance, unit: str, ref: float) -> str:
    """Say in words how close an answer must be, without giving the reference."""
    if tol.sigfigs is not None:
        return f"{tol.sigfigs} significant figures of the reference"
    if tol.abs > tol.rel * abs(ref):
        return f"± {tol.abs:g} {unit} of the reference".replace("  ", " ")
    return f"{tol.rel * 100:g} % of the reference"


# --------------------------------------------------------------------------- quantities


def measure_quantity(answer: QuantityAnswer, raw: object, policy: UnitPolicy) -> float:
    """Return a submitted quantity in ``answer.unit``; raise AnswerInvalid."""
    if answer.unit in SYMBOLIC_BASES:
        return parse_multiple(_scalar(raw), answer.unit, policy=policy)
    shown = parse_quantity(_scalar(raw), expected_unit=answer.display_unit, policy=policy)
    return _convert(shown, answer.display_unit, answer.unit)


def compare_quantity(answer: QuantityAnswer, raw: object, policy: UnitPolicy) -> Verdict:
    """Grade a submitted "value unit" against a quantity answer."""
    reply = partial(
        verdict, answer.name, answer.weight, expected=_expected_quantity(answer), raw=raw
    )
    if _is_blank(raw):
        return reply("missing", "missing", "no answer given")
    try:
        value = measure_quantity(answer, raw, policy)
    except AnswerInvalid as error:
        return reply("invalid", error.code, error.message)
    if within_tolerance(value, answer.value, answer.tolerance):
        return reply("correct", "correct", "correct")
    shown_unit = _shown_unit(answer)
    shown = _convert(value, answer.unit, shown_unit)
    reference = _convert(answer.value, answer.unit, shown_unit)
    bound = describe_tolerance(answer.tolerance, shown_unit, reference)
    message = f"{shown:.4g} {shown_unit} is outside {bound}".replace("  ", " ")
    return reply("wrong", "wrong-value", message)


# --------------------------------------------------------------------------- expressions


def compare_expression(answer: ExpressionAnswer, raw: object) -> Verdict:
    """Grade a function of one variable by sampling it over the answer's physical domain.

    Each of :data:`SAMPLES` points must satisfy ``|s - r| <= max(rel * |r|, floor)`` with the
    floor ``max(abs, rel * max |r|)``; in effect the largest error is compared with ``rel`` times
    the function's largest size.  ``tolerance.sigfigs`` does not apply to expressions.
    """
    variable = answer.variable
    names = {variable, *answer.parameters}
    limits = {"max_length": LAW_LENGTH, "max_nodes": LAW_NODES} if answer.parameters else {}
    reference = parse(answer.expr, names, **limits)
    reply = partial(
        verdict, answer.name, answer.weight, expected=f"{reference} ({answer.unit})", raw=raw
    )
    if _is_blank(raw):
        return reply("missing", "missing", "no answer given")
    try:
        text = _strip_lhs(str(_scalar(raw)), variable, answer.name)
        student = parse(text, names, **limits)
    except AnswerInvalid as error:
        return reply("invalid", error.code, error.message)
    except ExprError as error:
        return reply("invalid", error.code, str(error))
    points = sample_points(answer.domain)
    env = {variable: points, **sample_parameters(answer.parameters, len(points))}
    # A constant (y = 3) evaluates to a scalar: spread it over the samples.
    ref_values = np.broadcast_to(reference.evaluate(env), points.shape)
    if not np.all(np.isfinite(ref_values)):
        raise ValueError(f"reference of {answer.name!r} is not finite on {answer.domain}")
    values = np.broadcast_to(student.evaluate(env), points.shape)
    undefined = ~np.isfinite(values)
    if undefined.any():
        where = format_sig(float(points[np.argmax(undefined)]), 3)
        message = f"your expression is undefined at {variable} = {where} {_variable_unit(answer)}, inside the domain"
        return reply("wrong", "undefined", message)
    # The floor scales with the function's size, so a sample near a zero of it does not fail.
    tol = answer.tolerance
    floor = max(tol.abs, tol.rel * float(np.max(np.abs(ref_values))))
    bound = np.maximum(tol.rel * np.abs(ref_values), floor) * (1.0 + BOUNDARY_SLACK)
    off = np.abs(values - ref_values) > bound
    if not off.any():
        return reply("correct", "correct", "correct")
    where = format_sig(float(points[np.argmax(off)]), 3)
    message = (
        f"your expression differs from the reference by more than {tol.rel * 100:g} % "
        f"at {variable} = {where} {_variable_unit(answer)}"
    )
    return reply("wrong", "wrong-value", message)


def sample_parameters(
    ranges: dict[str, tuple[float, float]], count: int = SAMPLES
) -> dict[str, np.ndarray]:
    """Return deterministic uniform samples of each parameter over its range (seeded by name
    order, so the same answer always meets the same points)."""
    rng = np.random.default_rng(PARAMETER_SEED)
    return {name: rng.uniform(*ranges[name], count) for name in sorted(ranges)}


def sample_points(domain: tuple[float, float], count: int = SAMPLES) -> np.ndarray:
    """Return ``count`` deterministic points: the midpoints of equal cells of ``domain``."""
    low, high = domain
    # Midpoints stay off the ends, where a square root of "0" may round to a negative.
    return low + (high - low) * (np.arange(count) + 0.5) / count


# --------------------------------------------------------------------------- helpers


def _variable_unit(answer: ExpressionAnswer) -> str:
    """Return the unit of the variable: seconds for a law in t, else the answer's unit (y(x))."""
    return "s" if answer.variable == "t" else answer.unit


def _strip_lhs(text: str, variable: str, name: str) -> str:
    """Drop a leading ``y =``, ``y(x) =`` or ``<name> =``."""
    heads = "|".join(re.escape(head) for head in sorted({"y", name}))
    pattern = rf"\s*(?:{heads})\s*(?:\(\s*{re.escape(variable)}\s*\))?\s*=(?!=)"
    match = re.match(pattern, text)
    return text[match.end() :] if match else text


def _scalar(raw: object) -> str | int | float:
    if isinstance(raw, bool) or not isinstance(raw, (str, int, float)):
        raise AnswerInvalid("unparsable", "the answer must be a number or text")
    return raw


def _is_blank(raw: object) -> bool:
    return raw is None or (isinstance(raw, str) and not raw.strip())


def _convert(value: float, source: str, target: str) -> float:
    if source == target or source in SYMBOLIC_BASES:
        return value
    return float(ureg.Quantity(value, source).to(target).magnitude)


def _shown_unit(answer: QuantityAnswer) -> str:
    return answer.unit if answer.unit in SYMBOLIC_BASES else answer.display_unit


def _expected_quantity(answer: QuantityAnswer) -> str:
    unit = _shown_unit(answer)
    return f"{format_sig(_convert(answer.value, answer.unit, unit))} {unit}".strip()


def verdict(
    name: str,
    weight: float,
    status: VerdictStatus,
    note: str,
    message: str,
    *,
    expected: str,
    raw: object,
) -> Verdict:
    received = None if raw is None else str(raw)[:RECEIVED_LENGTH]
    return Verdict(
        name=name,
        status=status,
        score=weight if status == "correct" else 0.0,
        weight=weight,
        note=note,
        message=message,
        expected=expected,
        received=received,
    )
