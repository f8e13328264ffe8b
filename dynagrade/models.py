"""Typed records of every stage: Variant -> Scene -> AnswerKey -> Submission -> Grade.

All records are immutable and reject unknown keys (``extra="forbid"``): a missing or misspelt key
is an error at the boundary, never a silent default.  Values are kept at full precision; rounding
happens only where something is shown to a person.
"""

from __future__ import annotations

import math
import re
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator


class Record(BaseModel):
    """Base of all dynagrade records: frozen, strict about keys."""

    model_config = ConfigDict(extra="forbid", frozen=True)


# --------------------------------------------------------------------------- tolerance


class Tolerance(Record):
    """How close a submitted number must be to the reference to count as correct.

    A value x is correct against reference r when ``|x - r| <= max(rel * |r|, abs)``, with ``abs``
    in the answer's unit.  With ``sigfigs`` set, the submission must instead equal r rounded to
    that many significant figures (its own rounding to the same figures is compared).

    The default ``rel = 0.01`` (1 %) sits between PrairieLearn (1 %) and STACK (5 %): a student who
    carries three significant figures passes, one who rounds an intermediate to two does not.
    """

    rel: float = Field(default=0.01, ge=0.0, le=1.0)
    abs: float = Field(default=0.0, ge=0.0)
    sigfigs: int | None = Field(default=None, ge=1, le=15)


# --------------------------------------------------------------------------- answer key


class QuantityAnswer(Record):
    """A reference number with a unit, e.g. ``tau = 1.4278... s``.

    ``value`` is at full precision in ``unit``; ``display_unit`` is what the sheet asks for
    (and what a unitless submission is read in, see :class:`UnitPolicy`).
    """

    kind: Literal["quantity"] = "quantity"
    name: str
    label: str
    value: float
    unit: str
    display_unit: str
    tolerance: Tolerance = Tolerance()
    weight: float = Field(default=1.0, gt=0.0)


class ExpressionAnswer(Record):
    """A reference function of one variable, e.g. the path ``y(x)`` on BC.

    ``expr`` is in the safe expression language of :mod:`dynagrade.expr` (``x^2``, ``sqrt``,
    ``sin`` ...).  The variable and the result are both measured in ``unit``.  Comparison samples
    ``domain`` (in ``unit``), the physical range of the variable, never an arbitrary default one.
    """

    kind: Literal["expression"] = "expression"
    name: str
    label: str
    expr: str
    variable: str
    unit: str
    domain: tuple[float, float]
    parameters: dict[str, tuple[float, float]] = {}
    """Symbols the law may also contain (m, P, x0 ...) with their physical sampling ranges."""
    mistakes: dict[str, str] = Field(default_factory=dict)
    """Named wrong expressions (a mistake model re-solved) a wrong submission is matched against."""
    tolerance: Tolerance = Tolerance()
    weight: float = Field(default=1.0, gt=0.0)


MAX_EQUATIONS = 4
"""Most equations (coordinates) a system of equations of motion may have."""
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


class EquationsAnswer(Record):
    """A reference system of equations of motion, one per generalized coordinate.

    ``equations`` are in the student notation of this module (``x''``, ``phi'`` ...).
    ``parameters`` maps every parameter the equations may use to its physical sampling range
    (masses > 0, lengths > 0; ``g: (9.81, 9.81)`` fixes a value).  ``state_ranges`` gives the range
    of every coordinate and every velocity, keyed as written: ``x``, ``x'``, ``phi``, ``phi'``.

    Graded by :func:`dynagrade.grading.equations.compare_equations` (the student notation is
    documented there).
    """

    kind: Literal["equations"] = "equations"
    name: str
    label: str
    equations: tuple[str, ...]
    coordinates: tuple[str, ...]
    parameters: dict[str, tuple[float, float]]
    state_ranges: dict[str, tuple[float, float]]
    mistakes: dict[str, tuple[str, ...]] = Field(default_factory=dict)
    """Named wrong systems (``inertia-forgotten`` …) a submission is matched against when wrong."""
    tolerance: Tolerance = Tolerance()
    weight: float = Field(default=1.0, gt=0.0)

    @model_validator(mode="after")
    def _check(self) -> EquationsAnswer:
        if not 1 <= len(self.coordinates) <= MAX_EQUATIONS:
            raise ValueError(f"between 1 and {MAX_EQUATIONS} coordinates are needed")
        if len(set(self.coordinates)) != len(self.coordinates):
            raise ValueError("coordinates must be distinct")
        if len(self.equations) != len(self.coordinates):
            raise ValueError("one reference equation per coordinate is needed")
        from dynagrade.expr import CONSTANTS, FUNCTIONS

        reserved = CONSTANTS.keys() | FUNCTIONS.keys()
        for name in (*self.coordinates, *self.parameters):
            if not _IDENTIFIER.fullmatch(name) or "__" in name or name in reserved:
                raise ValueError(f"{name!r} cannot name a coordinate or a parameter")
        clash = set(self.coordinates) & self.parameters.keys()
        if clash:
            raise ValueError(f"{min(clash)!r} is both a coordinate and a parameter")
        states = {name for q in self.coordinates for name in (q, q + "'")}
        if set(self.state_ranges) != states:
            raise ValueError(
                "state_ranges must give exactly the coordinates and velocities: "
                + ", ".join(sorted(states))
            )
        for name, (low, high) in (*self.parameters.items(), *self.state_ranges.items()):
            if not (math.isfinite(low) and math.isfinite(high) and low <= high):
                raise ValueError(f"range of {name!r} must be finite with low <= high")
        return self


Answer = Annotated[QuantityAnswer | ExpressionAnswer | EquationsAnswer, Field(discriminator="kind")]


class DerivationStep(Record):
    """One step of the reference solution, for the instructor's key."""

    text: str


class AnswerKey(Record):
    """The reference answers of one variant, at full precision.

    ``mistakes`` maps a mistake model's name (``g=10``, ``degrees-as-radians`` ...) to the answers
    that mistake produces, so that grading can name a likely mistake without re-running a solver.
    ``scene_hash`` ties the key to the exact scene it was computed from.
    """

    task: str
    variant: str
    scene_hash: str
    method: str
    answers: dict[str, Answer]
    mistakes: dict[str, dict[str, float]] = {}
    steps: tuple[DerivationStep, ...] = ()


# --------------------------------------------------------------------------- submission and grade

VerdictStatus = Literal["correct", "wrong", "invalid", "missing"]


class UnitPolicy(Record):
    """What a number without a unit means.

    ``accept``: read it in the sheet's unit (``display_unit``); ``reject``: invalid.
    """

    missing_unit: Literal["accept", "reject"] = "accept"


class Submission(Record):
    """One student's answer file, after parsing (the raw text stays untrusted)."""

    id: str
    task: str
    variant: str
    answers: dict[str, str]


class Verdict(Record):
    """The result for one answer (the STACK shape: status, score, note code, message)."""

    name: str
    status: VerdictStatus
    score: float = Field(ge=0.0)
    weight: float = Field(gt=0.0)
    note: str
    message: str
    expected: str
    received: str | None = None
    mistake: str | None = None


GradeStatus = Literal["graded", "rejected"]


class Grade(Record):
    """The result for one submission file: verdicts, score, or why it was rejected."""

    file: str
    id: str | None
    name: str | None
    task: str | None
    variant: str | None
    status: GradeStatus
    reason: str
    score: float
    max_score: float
    verdicts: tuple[Verdict, ...] = ()


# --------------------------------------------------------------------------- sheets


class DataRow(Record):
    """One given as the sheet prints it: ``α = 30°`` with a note (``assumed: figure lost``).

    A row without a symbol is a statement printed as is (``v_B = 2*v_A``).
    """

    symbol: str
    text: str
    note: str = ""


class AskedRow(Record):
    """One thing to determine: its answer-file name, the book's symbol, what it is, its unit."""

    name: str
    symbol: str
    meaning: str
    unit: str


class SheetData(Record):
    """Everything a task's sheet shows for one variant; presentation lives in templates/.

    Text is in the variant files' notation (``v_B = 2*v_A``, ``sqrt(2)*r``, ``G4``); the sheet
    typesets it (:func:`dynagrade.sheets.textbook`); text between backticks is what a student
    types into the answer file.  ``unknown`` names what the row leaves unknown without asking
    for it (``P ≠ 0``); ``key_notes`` (transcription notes, OCR corrections, why a value was
    assumed) appear in the instructor's key only, never on a student's sheet.
    """

    task: str
    task_title: str
    variant: str
    statement: str
    scheme_title: str
    picture: str
    figure_svg: str
    data: tuple[DataRow, ...]
    asked: tuple[AskedRow, ...]
    assumptions: tuple[str, ...]
    answer_help: str
    unknown: tuple[str, ...] = ()
    key_notes: tuple[str, ...] = ()


def describe_validation(exc: Exception) -> str:
    """Say in one line which field of a record is wrong and why (pydantic's first error)."""
    from pydantic import ValidationError

    if not isinstance(exc, ValidationError):
        return str(exc)
    parts = []
    for err in exc.errors()[:3]:
        where = ".".join(str(p) for p in err["loc"]) or "(top level)"
        parts.append(f"field {where}: {err['msg']}")
    more = f" (+{exc.error_count() - 3} more)" if exc.error_count() > 3 else ""
    return "; ".join(parts) + more
