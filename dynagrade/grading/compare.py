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
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal
from functools import lru_cache, partial

import numpy as np

from dynagrade.expr import LAW_LENGTH, LAW_NODES, MAX_LENGTH, Expr, ExprError, Negative, parse
from dynagrade.grading.notation import expression_text, quantity_text
from dynagrade.grading.quantity import (
    MAX_ANSWER_LENGTH,
    AnswerInvalid,
    CyclicFrequencyGiven,
    parse_multiple,
    parse_quantity,
)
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
    return read_quantity(answer, raw, policy)[0]


def read_quantity(
    answer: QuantityAnswer, raw: object, policy: UnitPolicy
) -> tuple[float, tuple[str, ...]]:
    """Return a submitted quantity in ``answer.unit`` and notes on its notation; AnswerInvalid.

    Raise :class:`~dynagrade.grading.quantity.CyclicFrequencyGiven` for Hz where 1/s is asked.
    """
    value = _scalar(raw)
    reader = _read_cached if _cacheable(value, MAX_ANSWER_LENGTH) else _read_cached.__wrapped__
    read = reader(value, answer.unit, answer.display_unit, policy)
    if isinstance(read, AnswerInvalid):
        raise read.with_traceback(None)  # the one instance, raised afresh
    return read


def _cacheable(value: object, limit: int) -> bool:
    """Tell whether a read may be kept: never a text over the length any answer may have (it
    is refused as too long), so a batch of huge files cannot fill the memory with them."""
    return not isinstance(value, str) or len(value) <= limit


def forget_answers() -> None:
    """Empty the caches of what students wrote (a benchmark's runs each start afresh)."""
    _read_cached.cache_clear()
    _read_expression_cached.cache_clear()


@lru_cache(maxsize=4096, typed=True)
def _read_cached(
    value: str | int | float, unit: str, display_unit: str, policy: UnitPolicy
) -> tuple[float, tuple[str, ...]] | AnswerInvalid:
    """Read a value once (grading, naming the mistake and the copy check each ask for it,
    and students of one variant often write the same text); AnswerInvalid is returned."""
    try:
        notes: tuple[str, ...] = ()
        if isinstance(value, str):
            value, notes = quantity_text(value)
        if unit in SYMBOLIC_BASES:
            return parse_multiple(value, unit, policy=policy), notes
        shown = parse_quantity(value, expected_unit=display_unit, policy=policy)
        return _convert(shown, display_unit, unit), notes
    except AnswerInvalid as error:
        return error


def compare_quantity(answer: QuantityAnswer, raw: object, policy: UnitPolicy) -> Verdict:
    """Grade a submitted "value unit" against a quantity answer."""
    reply = partial(
        verdict, answer.name, answer.weight, expected=_expected_quantity(answer), raw=raw
    )
    if _is_blank(raw):
        return reply("missing", "missing", "no answer given")
    try:
        value, notes = read_quantity(answer, raw, policy)
    except CyclicFrequencyGiven as given:
        matches = within_tolerance(2 * math.pi * given.cycles, answer.value, answer.tolerance)
        hint = MISTAKE_HINTS["cyclic-frequency"] if matches else str(given)
        message = f"{str(raw).strip()[:RECEIVED_LENGTH]} is not the circular frequency; {hint}"
        return reply("wrong", "wrong-value", message).model_copy(
            update={"mistake": "cyclic-frequency"}
        )
    except AnswerInvalid as error:
        return reply("invalid", error.code, error.message)
    if within_tolerance(value, answer.value, answer.tolerance):
        return reply("correct", "correct", _with_notes("correct", notes))
    shown_unit = _shown_unit(answer)
    shown = _convert(value, answer.unit, shown_unit)
    reference = _convert(answer.value, answer.unit, shown_unit)
    bound = describe_tolerance(answer.tolerance, shown_unit, reference)
    written = as_written(str(raw), shown, shown_unit)
    message = f"{written} is outside {bound}".replace("  ", " ")
    return reply("wrong", "wrong-value", _with_notes(message, notes))


MISTAKE_HINTS = {
    "cyclic-frequency": (
        "your value is the cyclic frequency ν = k/2π (in Hz, cycles per second) — the circular "
        "frequency k is asked, in 1/s (rad/s)"
    ),
}
"""Hints of the mistakes the comparison itself recognises (the rest are in grade.py)."""


def as_written(text: str, value: float, unit: str) -> str:
    """Show a submission with the digits the student wrote, and its value in ``unit`` if the
    student wrote another unit or an expression (never rounded to look right)."""
    written = " ".join(text.split())[:RECEIVED_LENGTH]
    match = _LEADING_NUMBER.fullmatch(written)
    if match is not None:
        number = float(match["number"].replace(",", "."))
        if number == value and match["unit"].strip() in ("", unit):
            return written if match["unit"].strip() else f"{written} {unit}".strip()
    return f"{written} (= {value:.12g} {unit})".replace(" )", ")")


_LEADING_NUMBER = re.compile(
    r"(?P<number>[+-]?(?:\d+(?:[.,]\d*)?|[.,]\d+)(?:[eE][+-]?\d+)?)(?P<unit>.*)"
)


def _with_notes(message: str, notes: tuple[str, ...]) -> str:
    return "; ".join((message, *notes))


# --------------------------------------------------------------------------- expressions

START_SHARE = 0.1
"""At a path's start point (x at the domain's start) the path must be this much closer than
elsewhere: ``|s - r| <= max(abs, START_SHARE * rel * max(max |r|, span))``.  Rounded coefficients
never move the start point; a constant offset (``+ 0.03``) does."""

EXPRESSION_HINTS = {
    "y-upward": (
        "your path matches y measured upward — the sheet's y axis points down from B: check the "
        "sign of the gravity term"
    ),
    "sign-error": "your expression matches the reference with the opposite sign — check the sense "
    "you took as positive",
}
"""Hints of the mistakes found by transforming the reference itself."""


def compare_expression(answer: ExpressionAnswer, raw: object) -> Verdict:
    """Grade a function of one variable by sampling it over the answer's physical domain.

    Each of :data:`SAMPLES` points must satisfy ``|s - r| <= max(rel * |r|, floor)`` with the
    floor ``max(abs, rel * max |r|)``; in effect the largest error is compared with ``rel`` times
    the function's largest size.  At a path's start point the bound is tighter (:data:`START_SHARE`).
    ``tolerance.sigfigs`` does not apply to expressions.  A wrong expression is matched against
    the key's mistakes and the reference with the opposite sign (y measured upward on a path).
    """
    prepared = prepare_expression(answer)
    reference, points, env, ref_values = (
        prepared.reference, prepared.points, prepared.env, prepared.ref_values,
    )  # fmt: skip
    variable, tol, scale, start = answer.variable, answer.tolerance, prepared.scale, prepared.start
    low = answer.domain[0]
    reply = partial(
        verdict, answer.name, answer.weight, expected=f"{reference} ({answer.unit})", raw=raw
    )
    if _is_blank(raw):
        return reply("missing", "missing", "no answer given")
    try:
        student, notes = read_expression(answer, raw)
    except AnswerInvalid as error:
        return reply("invalid", error.code, error.message)
    except ExprError as error:
        return reply("invalid", error.code, str(error))
    values = np.broadcast_to(student.evaluate(env), points.shape)
    undefined = ~np.isfinite(values[1:])
    if undefined.any():
        where = format_sig(float(points[1:][np.argmax(undefined)]), 3)
        message = f"your expression is undefined at {variable} = {where} {_variable_unit(answer)}, inside the domain"
        return reply("wrong", "undefined", _with_notes(message, notes))
    off = _off(values, ref_values, tol, scale, start)
    if not off.any():
        return reply("correct", "correct", _with_notes("correct", notes))
    if not off[1:].any():
        where_start = format_sig(low, 3)
        what = (
            "a path must pass through its start point"
            if prepared.is_path
            else "check the initial value"
        )
        message = (
            f"at {variable} = {where_start} {_variable_unit(answer)} your expression gives "
            f"{values[0]:.4g} {answer.unit}: {what}"
        )
        return reply("wrong", "start-point", _with_notes(message, notes))
    where = format_sig(float(points[np.argmax(off)]), 3)
    message = (
        f"your expression differs from the reference by more than {tol.rel * 100:g} % "
        f"at {variable} = {where} {_variable_unit(answer)}"
    )
    wrong = reply("wrong", "wrong-value", _with_notes(message, notes))
    flipped = "y-upward" if variable == "x" else "sign-error"
    candidates = [*answer.mistakes.items(), (flipped, None)]
    for mistake, expr in candidates:
        try:
            model = (
                Negative(reference)
                if expr is None
                else _reference(expr, prepared.names, bool(answer.parameters))
            )
        except ExprError:
            continue  # a mistake model that cannot be read is not offered
        model_values = np.broadcast_to(model.evaluate(env), points.shape)
        if (
            np.all(np.isfinite(model_values))
            and not _off(values, model_values, tol, scale, start).any()
        ):
            hint = EXPRESSION_HINTS.get(mistake) or _law_hint(mistake)
            return wrong.model_copy(
                update={"mistake": mistake, "message": f"{wrong.message}; {hint}"}
            )
    return wrong


@dataclass(frozen=True)
class PreparedExpression:
    """A key's expression made ready to compare: the samples and the bounds of its answer.

    ``points[0]`` is the domain's start, then the :data:`SAMPLES` midpoints; ``env`` adds the
    parameters' samples; ``start`` is the tight bound at a path's start point (None for a law).
    """

    reference: Expr
    names: frozenset[str]
    points: np.ndarray
    env: dict[str, np.ndarray]
    ref_values: np.ndarray
    scale: float
    start: float | None
    is_path: bool
    tolerance: Tolerance


def prepare_expression(answer: ExpressionAnswer) -> PreparedExpression:
    """Sample a key's expression over its domain (raise ValueError if it is not finite there).

    Cached: a class meets each key's expression once per student, and it is the same samples.
    """
    parameters = tuple(sorted(answer.parameters.items()))
    return _prepare(
        answer.name, answer.expr, answer.variable, answer.domain, parameters, answer.tolerance
    )


@lru_cache(maxsize=512)
def _prepare(
    name: str,
    expr: str,
    variable: str,
    domain: tuple[float, float],
    parameters: tuple[tuple[str, tuple[float, float]], ...],
    tol: Tolerance,
) -> PreparedExpression:
    names = frozenset({variable, *dict(parameters)})
    reference = _reference(expr, names, bool(parameters))
    low = domain[0]
    points = np.concatenate(([low], sample_points(domain)))
    env = {variable: points, **sample_parameters(dict(parameters), len(points))}
    for samples in env.values():
        samples.setflags(write=False)  # shared by every comparison with this key
    # A constant (y = 3) evaluates to a scalar: spread it over the samples.
    ref_values = np.broadcast_to(reference.evaluate(env), points.shape)
    if not np.all(np.isfinite(ref_values)):
        raise ValueError(f"reference of {name!r} is not finite on {domain}")
    scale = float(np.max(np.abs(ref_values)))
    is_path = variable == "x" and not parameters
    span = domain[1] - domain[0]
    start = max(tol.abs, START_SHARE * tol.rel * max(scale, span)) if is_path else None
    return PreparedExpression(reference, names, points, env, ref_values, scale, start, is_path, tol)


def read_expression(answer: ExpressionAnswer, raw: object) -> tuple[Expr, tuple[str, ...]]:
    """Parse a submitted expression in the answer's names; raise AnswerInvalid or ExprError."""
    names = frozenset({answer.variable, *answer.parameters})
    law = bool(answer.parameters)  # a law of 8.6: long by nature, with higher limits
    text = str(_scalar(raw))
    limit = LAW_LENGTH if law else MAX_LENGTH
    reader = (
        _read_expression_cached if _cacheable(text, limit) else _read_expression_cached.__wrapped__
    )
    read = reader(text, answer.variable, answer.name, names, law)
    if isinstance(read, (AnswerInvalid, ExprError)):
        raise read.with_traceback(None)  # the one instance, raised afresh
    return read


@lru_cache(maxsize=1024)
def _read_expression_cached(
    raw: str, variable: str, name: str, names: frozenset[str], law: bool
) -> tuple[Expr, tuple[str, ...]] | AnswerInvalid | ExprError:
    """Parse a submitted expression once (grading and the copy check both read it); the
    error is returned.  An Expr is immutable, so one parse may serve both."""
    limits = {"max_length": LAW_LENGTH, "max_nodes": LAW_NODES} if law else {}
    try:
        text, notes = expression_text(raw)
        return parse(_strip_lhs(text, variable, name), names, **limits), notes
    except (AnswerInvalid, ExprError) as error:
        return error


def expression_matches(prepared: PreparedExpression, student: Expr) -> bool:
    """Tell whether a parsed expression passes against a prepared key expression (as
    :func:`compare_expression` grades it correct)."""
    values = np.broadcast_to(student.evaluate(prepared.env), prepared.points.shape)
    if not np.all(np.isfinite(values[1:])):
        return False
    off = _off(values, prepared.ref_values, prepared.tolerance, prepared.scale, prepared.start)
    return not off.any()


@lru_cache(maxsize=512)
def _reference(text: str, names: frozenset[str], law: bool) -> Expr:
    """Parse a key's expression once per batch (keys are trusted, but parsed like any text)."""
    limits = {"max_length": LAW_LENGTH, "max_nodes": LAW_NODES} if law else {}
    return parse(text, names, **limits)


def _off(
    values: np.ndarray, ref_values: np.ndarray, tol: Tolerance, scale: float, start: float | None
) -> np.ndarray:
    """Return where ``values`` miss ``ref_values`` (index 0 is the domain's start).

    ``start``: the tight absolute bound at the start of a path, or None to treat index 0 like
    every other sample.
    """
    return np.abs(values - ref_values) > sample_bounds(ref_values, tol, scale, start)


def sample_bounds(
    ref_values: np.ndarray, tol: Tolerance, scale: float, start: float | None
) -> np.ndarray:
    """Return how far a sampled expression may miss each reference value (see :func:`_off`)."""
    floor = max(tol.abs, tol.rel * scale)
    bound = np.maximum(tol.rel * np.abs(ref_values), floor) * (1.0 + BOUNDARY_SLACK)
    if start is not None:
        bound[0] = start * (1.0 + BOUNDARY_SLACK)
    return bound


def _law_hint(mistake: str) -> str:
    from dynagrade.grading.grade import MISTAKE_MESSAGES

    return MISTAKE_MESSAGES.get(mistake, f"your expression matches the mistake '{mistake}'")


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
    """Drop a leading ``<any name>(<variable>) =`` (``x1(t) =``), or ``y =``/``<name> =``."""
    heads = "|".join(re.escape(head) for head in sorted({"y", name, name.removesuffix("_t")}))
    call = rf"\s*[A-Za-z_]\w*\s*\(\s*{re.escape(variable)}\s*\)\s*=(?!=)"
    bare = rf"\s*(?:{heads})\s*=(?!=)"
    match = re.match(call, text) or re.match(bare, text)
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
    return value * _conversion(source, target)


@lru_cache(maxsize=256)
def _conversion(source: str, target: str) -> float:
    """The factor from one key unit to another (cached: a class converts the same few pairs;
    every unit of a key is multiplicative, no temperatures)."""
    return float(ureg.Quantity(1.0, source).to(target).magnitude)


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
