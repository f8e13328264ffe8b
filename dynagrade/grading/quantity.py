"""Read a submitted "value unit" (``2,50 s``, ``30°``, ``35 km/h``) or a multiple (``0.93 G``).

The text is untrusted: number and unit are split with a regex, the unit is checked against a
whitelist of characters before pint sees it, and every pint error becomes :class:`AnswerInvalid`.
pint treats radians as dimensionless, so angles are told apart by their root unit (radian).
"""

from __future__ import annotations

import math
import re
from functools import lru_cache

import pint

from dynagrade.expr import ExprError, evaluate_constant
from dynagrade.grading.notation import implicit_products
from dynagrade.models import UnitPolicy
from dynagrade.units import ureg

MAX_ANSWER_LENGTH = 100
MAX_UNIT_LENGTH = 30

# A decimal number, with '.' or ',' as the decimal mark (students in Ukraine write 2,50).
_NUMBER = r"[+-]?(?:\d+(?:[.,]\d*)?|[.,]\d+)(?:[eE][+-]?\d{1,3})?"
_VALUE_UNIT = re.compile(rf"(?P<number>{_NUMBER})\s*(?P<unit>.*)")
_UNIT_CHARS = re.compile(r"(?:1/)?[A-Za-z°µ][A-Za-z0-9°µ²³*/^·() -]*")  # "1/s" too
_DECIMAL_COMMA = re.compile(r"(?<=\d),(?=\d)")
_STACKED_POWER = re.compile(r"(?:\^|\*\*)\s*\(?\s*[+-]?[\d.]*\s*\)?\s*(?:\^|\*\*)")

_DIMENSION_NAMES = {
    "[time]": "a time",
    "[length]": "a length",
    "[mass]": "a mass",
    "[length] / [time]": "a speed",
    "[length] / [time] ** 2": "an acceleration",
    "[mass] * [length] / [time] ** 2": "a force",
    "[mass] * [length] ** 2 / [time] ** 2": "an energy",
    "[mass] * [length] ** 2": "a moment of inertia",
    "1 / [time]": "a frequency or angular velocity",
    "1 / [time] ** 2": "an angular acceleration",
    "dimensionless": "a plain number",
}


class AnswerInvalid(ValueError):
    """A submitted answer cannot be read; ``code`` is a stable note, the message is for the student."""

    def __init__(self, code: str, message: str) -> None:
        super().__init__(message)
        self.code = code
        self.message = message


def parse_quantity(text: str | float, *, expected_unit: str, policy: UnitPolicy) -> float:
    """Return the submitted value converted to ``expected_unit``; raise AnswerInvalid."""
    expected = _units(expected_unit)
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        raise AnswerInvalid("unparsable", "the answer must be a number with a unit, e.g. '2.5 s'")
    if isinstance(text, (int, float)):
        return _bare(float(text), _needs_unit(expected), expected_unit, policy)
    value, unit_text = _split(_clean(text))
    if not unit_text:
        return _bare(value, _needs_unit(expected), expected_unit, policy)
    unit = _student_units(unit_text)
    if _is_energy_for_moment(unit, expected):
        raise AnswerInvalid(
            "wrong-dimension",
            f"{unit_text!r} is a unit of energy (work); a moment of force is measured in "
            f"N·m (e.g. in {expected_unit}), even though both are kg·m²/s²",
        )
    factor = _factor(unit, expected)
    if factor is None:
        example = f" (e.g. in {expected_unit})" if _needs_unit(expected) else ""
        raise AnswerInvalid(
            "wrong-dimension",
            f"the answer should be {_kind(expected)}{example}, but {unit_text!r} is {_kind(unit)}",
        )
    if _is_cyclic_for_angular(unit, expected):
        raise CyclicFrequencyGiven(_finite(value * factor), unit_text)
    return _finite(value * factor)


class CyclicFrequencyGiven(AnswerInvalid):
    """A value in Hz was given where an angular (circular) frequency in 1/s is asked.

    ``cycles`` is the number written, read in the expected unit (Hz taken as 1/s): it is ν, and
    2πν would be k.
    """

    def __init__(self, cycles: float, unit_text: str) -> None:
        super().__init__(
            "cyclic-frequency",
            f"{unit_text!r} measures a cyclic frequency ν (cycles per second), but the circular "
            "frequency k (or an angular velocity ω) is asked, in 1/s (rad/s): k = 2πν",
        )
        self.cycles = cycles


@lru_cache(maxsize=1024)
def _is_energy_for_moment(unit: pint.Unit, expected: pint.Unit) -> bool:
    """Tell whether a unit of energy (J) is given where a moment (N·m) is asked."""
    return "joule" in str(unit) and "newton" in str(expected) and "joule" not in str(expected)


@lru_cache(maxsize=1024)
def _is_cyclic_for_angular(unit: pint.Unit, expected: pint.Unit) -> bool:
    """Tell whether Hz is given where an angular frequency (1/s, rad/s) is asked."""
    return (
        "hertz" in str(unit)
        and "hertz" not in str(expected)
        and str(expected.dimensionality) == "1 / [time]"
    )


@lru_cache(maxsize=1024)
def _factor(unit: pint.Unit, expected: pint.Unit) -> float | None:
    """Return the factor from ``unit`` to ``expected``, or None if they measure different things.

    Cached because grading a class converts the same few unit pairs thousands of times; every
    unit a student may write here is multiplicative (no temperatures).
    """
    if _is_angle(expected) != _is_angle(unit) or expected.dimensionality != unit.dimensionality:
        return None
    try:
        return float(ureg.Quantity(1.0, unit).to(expected).magnitude)
    except pint.PintError:
        return None


def parse_multiple(text: str | float, base: str, *, policy: UnitPolicy | None = None) -> float:
    """Return the factor of an answer written as a multiple of ``base``: ``0.93 G`` -> 0.93.

    The factor may be a constant expression: ``5/7 G``, ``8/7*G``, ``sqrt(2)/2 G``, ``-G``.
    """
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        raise AnswerInvalid(
            "unparsable", f"write the answer as a multiple of {base}, e.g. 0.5 {base}"
        )
    if isinstance(text, (int, float)):
        return _bare(float(text), True, base, policy or UnitPolicy())
    cleaned = _clean(text)
    head = cleaned[: -len(base)] if cleaned.endswith(base) else None
    if head is not None and not re.search(r"[A-Za-z_]$", head):
        factor = head.strip()
        factor = factor[:-1].strip() if factor.endswith("*") else factor
        if factor in ("", "+"):
            return 1.0
        if factor == "-":
            return -1.0
        return _constant(factor)
    try:
        value = _constant(cleaned)
    except AnswerInvalid as error:
        if error.code == "unparsable" and re.search(r"[A-Za-z]", cleaned):
            raise AnswerInvalid(
                "wrong-dimension",
                f"the answer should be a multiple of {base}, e.g. 0.5 {base}; got {cleaned!r}",
            ) from None
        raise
    return _bare(value, True, base, policy or UnitPolicy())


# --------------------------------------------------------------------------- helpers


def _clean(text: str) -> str:
    if len(text) > MAX_ANSWER_LENGTH:
        raise AnswerInvalid(
            "too-long", f"answer too long ({len(text)} > {MAX_ANSWER_LENGTH} characters)"
        )
    # Typographic minus and no-break space arrive from word processors.
    cleaned = text.replace("\u2212", "-").replace("\u00a0", " ").strip()
    if not cleaned:
        raise AnswerInvalid("missing", "no answer given")
    return cleaned


def _split(text: str) -> tuple[float, str]:
    """Split ``text`` into a value and a (possibly empty) unit text."""
    match = _VALUE_UNIT.fullmatch(text)
    if match is not None and not match["unit"].startswith(("*", "/", "(", "^", "·")):
        return _to_float(match["number"]), match["unit"].strip()
    # A constant expression as the number part: "30*sqrt(2) m", "2*pi rad", "1/3", "9.84*m/s".
    cuts = [i for i, char in enumerate(text) if char in " *"] + [len(text)]
    if text.endswith("°"):
        cuts.append(len(text) - 1)
    over_budget: AnswerInvalid | None = None
    for cut in sorted(set(cuts), reverse=True):
        head = text[:cut].strip()
        if not head or head.endswith(("*", "/", "^")):
            continue
        try:
            value = _constant(head)
        except AnswerInvalid as error:
            if error.code in ("too-large", "undefined") and over_budget is None:
                over_budget = error
            continue
        return value, text[cut:].strip().removeprefix("*").strip()
    if over_budget is not None:
        raise over_budget
    raise AnswerInvalid(
        "unparsable", f"cannot read {text!r}: write a number and a unit, e.g. '2.5 s' or '30 deg'"
    )


def _constant(text: str) -> float:
    """Return the value of a constant expression within the evaluation budget; AnswerInvalid."""
    try:
        return _finite(evaluate_constant(implicit_products(_DECIMAL_COMMA.sub(".", text))))
    except ExprError as error:
        if error.code in ("too-large", "undefined"):
            raise AnswerInvalid(error.code, f"cannot use {text[:40]!r}: {error}") from error
        raise AnswerInvalid(
            "unparsable", f"cannot read the number {text[:40]!r}: {error}"
        ) from error


def _to_float(number: str) -> float:
    if number.count(",") + number.count(".") > 1:
        raise AnswerInvalid("unparsable", f"cannot read the number {number!r}")
    return _finite(float(number.replace(",", ".")))


def _finite(value: float) -> float:
    if not math.isfinite(value):
        raise AnswerInvalid("unparsable", "the answer is not a finite number")
    return value


def _bare(value: float, needs_unit: bool, expected_unit: str, policy: UnitPolicy) -> float:
    """Read a number given without a unit according to ``policy``."""
    value = _finite(value)
    if not needs_unit or policy.missing_unit == "accept":
        return value
    raise AnswerInvalid("no-unit", f"no unit given: write e.g. '{value:g} {expected_unit}'")


def _student_units(unit_text: str) -> pint.Unit:
    """Validate a unit written by a student and hand it to pint."""
    if len(unit_text) > MAX_UNIT_LENGTH or not _UNIT_CHARS.fullmatch(unit_text):
        raise AnswerInvalid("unparsable", f"cannot read the unit {unit_text[:MAX_UNIT_LENGTH]!r}")
    if re.search(r"\d{3,}", unit_text) or _STACKED_POWER.search(unit_text):
        # pint evaluates m^9^9^9 exactly: a power of a power is never a unit anyway.
        raise AnswerInvalid("unparsable", f"cannot read the unit {unit_text!r}")
    normalised = unit_text.replace("²", "^2").replace("³", "^3").replace("·", "*")
    if normalised == "°":
        normalised = "degree"
    try:
        return _units(normalised)
    except Exception as error:  # pint raises many types (AssertionError, TokenError ...)
        raise AnswerInvalid("unknown-unit", f"unknown unit {unit_text!r}") from error


@lru_cache(maxsize=512)
def _units(text: str) -> pint.Unit:
    return ureg.parse_units(text)


@lru_cache(maxsize=512)
def _needs_unit(unit: pint.Unit) -> bool:
    """Tell whether a bare number is incomplete: everything but a plain (non-angle) ratio."""
    return not unit.dimensionless or _is_angle(unit)


@lru_cache(maxsize=512)
def _is_angle(unit: pint.Unit) -> bool:
    return bool(unit.dimensionless) and ureg.get_root_units(unit)[1] == ureg.radian


def _kind(unit: pint.Unit) -> str:
    """Name what a unit measures, in words."""
    if _is_angle(unit):
        return "an angle"
    dimensionality = str(unit.dimensionality)
    return _DIMENSION_NAMES.get(dimensionality, f"of dimension {dimensionality}")
