"""Copied answers: wrong answers that equal the key of another student's sheet of the task.

For the instructor only: a match is shown in ``gradebook-<task>.csv`` (the ``copy check``
column), ``summary.md`` and ``report.html``; it never reaches a student's feedback and never
changes a grade.  Should the check itself fail on a file (a bug), that is said in its place
(:class:`CopyCheckFailed`) and the grade stands.

The rule (a coincidence must not accuse anyone):

* Only answers graded ``wrong`` with no named mistake are compared (a named mistake such as
  g = 10 explains the value).  Every key comes from :meth:`Manifest.key_of`, so a student with a
  data set of their own has a key of their own.
* An answer *points at* another key of the task when the grader's own comparator, with that
  key's tolerance, would grade it correct against that key (numbers: :func:`within_tolerance`
  in the key's unit; expressions: sampled over that key's domain; equations: the accelerations
  they imply), and that key's answer is not itself within the student's own tolerance of the
  student's own key (then the answer cannot tell the two apart).
* A *common* value is no evidence: an answer that points at more than
  ``max(COMMON_MIN, COMMON_SHARE * other keys)`` other keys of the task is dropped.
* A file is reported against another key when at least :data:`MIN_MATCHES` of its answers point
  at that key, or when the task asks one answer and it does.  The report names the students
  whose sheets carry that key and says how many answers matched ("2 of 3").

Cost: students are grouped by key, so a wrong answer meets each *distinct* key once (30 for a
task of 30 variants, not one per student); numbers are looked up in a sorted index by bisection
within the widest tolerance, so a class with a key per student costs a few comparisons per
wrong answer, not one per student.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from dynagrade.expr import Expr, ExprError
from dynagrade.grading.compare import (
    BOUNDARY_SLACK,
    SAMPLES,
    SYMBOLIC_BASES,
    PreparedExpression,
    expression_matches,
    measure_quantity,
    prepare_expression,
    read_expression,
    sample_bounds,
    within_tolerance,
)
from dynagrade.grading.equations import compare_equations
from dynagrade.grading.quantity import AnswerInvalid
from dynagrade.manifest import Assignment, Manifest
from dynagrade.models import (
    AnswerKey,
    EquationsAnswer,
    ExpressionAnswer,
    Grade,
    QuantityAnswer,
    UnitPolicy,
)
from dynagrade.units import ureg

MIN_MATCHES = 2
"""Answers that must point at one other key before a file is reported (one-answer tasks: 1)."""
COMMON_SHARE = 0.1
COMMON_MIN = 2
"""An answer pointing at more than max(COMMON_MIN, COMMON_SHARE * other keys) keys is common."""
NAMED_STUDENTS = 3
"""Students named per match in a report line; the rest are counted."""

GroupId = tuple[str, str, str]
"""A distinct key: (task, variant, scene hash)."""


@dataclass(frozen=True)
class CopyMatch:
    """Answers of one file that equal the key of other students' sheets of the task."""

    variant: str
    """The variant of the matching key."""
    students: tuple[str, ...]
    """Ids of the students whose sheet carries that key (manifest order)."""
    answers: tuple[str, ...]
    """The answer names that match, in the key's order."""
    asked: int
    """How many answers the task asks."""

    def describe(self) -> str:
        """Say it in one line: ``tau, h (2 of 2 answers) match the key of s2's variant 5``."""
        said = f"{', '.join(self.answers)} ({len(self.answers)} of {self.asked} answers) match"
        if len(self.students) == 1:
            return f"{said} the key of {self.students[0]}'s variant {self.variant}"
        shown = ", ".join(self.students[:NAMED_STUDENTS])
        more = len(self.students) - NAMED_STUDENTS
        if more > 0:
            shown += f" and {more} other{'s' if more != 1 else ''}"
        return f"{said} the key of variant {self.variant} ({shown})"


@dataclass(frozen=True)
class CopyCheckFailed:
    """Copy detection could not check a file (a bug in it): the instructor is told, the grade
    stands as graded."""

    error: str

    def describe(self) -> str:
        return f"copy check failed (internal error: {self.error}); please report it"


Finding = CopyMatch | CopyCheckFailed
"""What the instructor is told about one file: a match, or that the check failed."""


@dataclass
class _Numbers:
    """The values of one answer name in one unit over the task's distinct keys, sorted."""

    values: list[float] = field(default_factory=list)
    entries: list[tuple[GroupId, QuantityAnswer]] = field(default_factory=list)
    scanned: list[tuple[GroupId, QuantityAnswer]] = field(default_factory=list)
    """Keys whose tolerance gives no window (significant figures, rel ≥ 0.5): compared one by one."""
    rel: float = 0.0
    abs: float = 0.0

    def add(self, group: GroupId, answer: QuantityAnswer) -> None:
        tol = answer.tolerance
        if tol.sigfigs is not None or tol.rel >= 0.5 or not math.isfinite(answer.value):
            self.scanned.append((group, answer))
            return
        at = bisect.bisect_left(self.values, answer.value)
        self.values.insert(at, answer.value)
        self.entries.insert(at, (group, answer))
        self.rel, self.abs = max(self.rel, tol.rel), max(self.abs, tol.abs)

    def near(self, value: float) -> list[tuple[GroupId, QuantityAnswer]]:
        """The keys whose reference ``value`` passes against (the window, then each exactly)."""
        if not math.isfinite(value):
            return []
        # |x - r| <= max(rel |r|, abs) with |r| <= |x| + d bounds d by this window.
        rel = self.rel * (1 + BOUNDARY_SLACK)
        width = max(rel * abs(value) / (1 - rel), self.abs) * (1 + BOUNDARY_SLACK) * 1.001
        low = bisect.bisect_left(self.values, value - width)
        high = bisect.bisect_right(self.values, value + width)
        candidates = [*self.entries[low:high], *self.scanned]
        return [(g, a) for g, a in candidates if within_tolerance(value, a.value, a.tolerance)]


@dataclass
class _Expressions:
    """One answer name's distinct expressions over the task's keys, and one probe sample each.

    A law passes only if it passes at every sample, so the probe (the same sample of every
    key, evaluated for all keys in one call) rules most keys out before the full comparison.
    """

    entries: list[tuple[PreparedExpression, ExpressionAnswer, list[GroupId]]] = field(
        default_factory=list
    )
    _probes: dict[frozenset[str], _Probe] = field(default_factory=dict)

    def add(self, group: GroupId, answer: ExpressionAnswer) -> None:
        for _, known, groups in self.entries:
            if known == answer:
                groups.append(group)
                return
        try:
            self.entries.append((prepare_expression(answer), answer, [group]))
        except (ValueError, ExprError):
            return  # a key the grader cannot use either; grading reports it
        self._probes.clear()

    def passing(self, raw: object) -> list[tuple[PreparedExpression, list[GroupId]]]:
        """The expressions (and their keys) that ``raw`` passes against."""
        out = []
        for probe in self._probe_sets().values():
            student = _parse(self.entries[probe.entries[0]][1], raw)
            if student is None:
                continue
            values = np.broadcast_to(student.evaluate(probe.env), probe.reference.shape)
            close = np.isfinite(values) & (np.abs(values - probe.reference) <= probe.bound)
            for n in np.flatnonzero(close):
                prepared, _, groups = self.entries[probe.entries[n]]
                if expression_matches(prepared, student):
                    out.append((prepared, groups))
        return out

    def _probe_sets(self) -> dict[frozenset[str], _Probe]:
        if not self._probes:
            by_names: dict[frozenset[str], list[int]] = {}
            for n, (prepared, _, _) in enumerate(self.entries):
                by_names.setdefault(prepared.names, []).append(n)
            for names, indices in by_names.items():
                chosen = [self.entries[n][0] for n in indices]
                env = {name: np.array([p.env[name][PROBE] for p in chosen]) for name in names}
                reference = np.array([p.ref_values[PROBE] for p in chosen])
                bound = np.array([
                    sample_bounds(p.ref_values, p.tolerance, p.scale, p.start)[PROBE]
                    for p in chosen
                ])  # fmt: skip
                self._probes[names] = _Probe(tuple(indices), env, reference, bound)
        return self._probes


@dataclass(frozen=True)
class _Probe:
    entries: tuple[int, ...]
    env: dict[str, np.ndarray]
    reference: np.ndarray
    bound: np.ndarray


PROBE = SAMPLES // 2
"""The sample every key is probed at first (a midpoint of the domain, never a path's start)."""


@dataclass
class _TaskIndex:
    """One task's distinct keys and, per answer name, what a wrong answer is compared with."""

    groups: dict[GroupId, list[str]] = field(default_factory=dict)
    keys: dict[GroupId, AnswerKey] = field(default_factory=dict)
    numbers: dict[tuple[str, str], _Numbers] = field(default_factory=dict)
    """(answer name, unit) -> sorted values."""
    expressions: dict[str, _Expressions] = field(default_factory=dict)
    """answer name -> each distinct expression with the keys that carry it."""
    equations: dict[str, list[tuple[EquationsAnswer, list[GroupId]]]] = field(default_factory=dict)

    def add_key(self, group: GroupId, key: AnswerKey) -> None:
        self.keys[group] = key
        for name, answer in key.answers.items():
            if isinstance(answer, QuantityAnswer):
                self.numbers.setdefault((name, answer.unit), _Numbers()).add(group, answer)
            elif isinstance(answer, ExpressionAnswer):
                self.expressions.setdefault(name, _Expressions()).add(group, answer)
            else:
                systems = self.equations.setdefault(name, [])
                for known_system, groups in systems:
                    if known_system == answer:
                        groups.append(group)
                        break
                else:
                    systems.append((answer, [group]))


class CopyIndex:
    """The manifest's keys grouped by task and distinct key, indexed for copy detection."""

    def __init__(self, manifest: Manifest) -> None:
        self.policy: UnitPolicy = manifest.policy
        self.tasks: dict[str, _TaskIndex] = {}
        self._same_system: dict[tuple[int, int], bool] = {}
        for entry in manifest.students:
            try:
                key = manifest.key_of(entry)
            except KeyError:
                continue  # grading rejects such a file and says why
            task = self.tasks.setdefault(entry.task, _TaskIndex())
            group = group_of(key)
            if group not in task.groups:
                task.groups[group] = []
                task.add_key(group, key)
            task.groups[group].append(entry.id)

    def matches(
        self, entry: Assignment, key: AnswerKey, grade: Grade, answers: Mapping[str, object]
    ) -> tuple[CopyMatch, ...]:
        """Return the other keys a graded file's wrong answers point at (see the module).

        ``answers`` maps the key's answer names to what the student wrote.
        """
        task = self.tasks.get(entry.task)
        if task is None or grade.status != "graded":
            return ()
        own = group_of(key)
        others = len(task.groups) - (own in task.groups)
        common = max(COMMON_MIN, COMMON_SHARE * others)
        pointed: dict[GroupId, list[str]] = {}
        for v in grade.verdicts:
            if v.status != "wrong" or v.mistake is not None or v.name not in key.answers:
                continue
            raw = answers.get(v.name)
            groups = self._pointed(task, key.answers[v.name], raw) - {own}
            if 0 < len(groups) <= common:
                for group in groups:
                    pointed.setdefault(group, []).append(v.name)
        asked = len(key.answers)
        needed = 1 if asked == 1 else MIN_MATCHES
        order = {name: n for n, name in enumerate(key.answers)}
        found = [
            CopyMatch(
                variant=group[1],
                students=tuple(s for s in task.groups[group] if s != entry.id),
                answers=tuple(sorted(names, key=order.__getitem__)),
                asked=asked,
            )
            for group, names in pointed.items()
            if len(names) >= needed
        ]
        found = [m for m in found if m.students]
        return tuple(sorted(found, key=lambda m: (-len(m.answers), m.students)))

    def _pointed(self, task: _TaskIndex, own: object, raw: object) -> set[GroupId]:
        """The keys of the task an answer passes against, less those its own key cannot be
        told from."""
        if isinstance(own, QuantityAnswer):
            return self._numbers(task, own, raw)
        if isinstance(own, ExpressionAnswer):
            return self._expressions(task, own, raw)
        if isinstance(own, EquationsAnswer):
            return self._equations(task, own, raw)
        return set()

    def _numbers(self, task: _TaskIndex, own: QuantityAnswer, raw: object) -> set[GroupId]:
        try:
            value = measure_quantity(own, raw, self.policy)
        except AnswerInvalid:
            return set()
        out: set[GroupId] = set()
        for (name, unit), index in task.numbers.items():
            if name != own.name:
                continue
            there = _convert(value, own.unit, unit)
            for group, other in index.near(there):
                if not within_tolerance(_convert(other.value, unit, own.unit), own.value,
                                        own.tolerance):  # fmt: skip
                    out.add(group)
        return out

    def _expressions(self, task: _TaskIndex, own: ExpressionAnswer, raw: object) -> set[GroupId]:
        index = task.expressions.get(own.name)
        try:
            mine = prepare_expression(own)
        except (ValueError, ExprError):
            return set()
        out: set[GroupId] = set()
        for prepared, groups in index.passing(raw) if index else ():
            if prepared.names == mine.names and expression_matches(mine, prepared.reference):
                continue  # the other key's law passes as this student's own: no evidence
            out.update(groups)
        return out

    def _equations(self, task: _TaskIndex, own: EquationsAnswer, raw: object) -> set[GroupId]:
        out: set[GroupId] = set()
        for other, groups in task.equations.get(own.name, []):
            if compare_equations(other, raw).status != "correct":
                continue
            pair = (id(own), id(other))
            if pair not in self._same_system:
                text = "\n".join(other.equations)
                self._same_system[pair] = compare_equations(own, text).status == "correct"
            if self._same_system[pair]:
                continue  # the same system as the student's own key: no evidence
            out.update(groups)
        return out


def group_of(key: AnswerKey) -> GroupId:
    """Name a distinct key: students whose sheets share it are one group."""
    return (key.task, key.variant, key.scene_hash)


def _parse(answer: ExpressionAnswer, raw: object) -> Expr | None:
    try:
        return read_expression(answer, raw)[0]
    except (AnswerInvalid, ExprError):
        return None


def _convert(value: float, source: str, target: str) -> float:
    """``value`` in ``target``; NaN when the units cannot be converted (then nothing matches)."""
    if source == target:
        return value
    if source in SYMBOLIC_BASES or target in SYMBOLIC_BASES:
        return math.nan
    try:
        return float(ureg.Quantity(value, source).to(target).magnitude)
    except Exception:  # pint's errors for units of another dimension: no comparison
        return math.nan
