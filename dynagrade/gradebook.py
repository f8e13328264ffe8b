"""Gradebooks a spreadsheet and an LMS take as they are: per task, for the course, for Moodle.

Pure functions from the batch's rows (:class:`dynagrade.batch.Row`) to CSV text:

* ``gradebook-<task>.csv``: a row per student of the task (manifest order): id, name, variant,
  file, status, score, max, percent; then per answer, in the sheet's order, what the student
  wrote (whitespace collapsed, a decimal comma read as a point), the verdict and the points;
  then the reason, and ``copy check``: the other students' keys the file's wrong answers match
  (:mod:`dynagrade.copies`; for the instructor, never in feedback or the score).
* ``gradebook.csv``: a row per student: score, max and percent per task, then the total
  (points summed over the student's tasks, a task without a graded file counting 0 of its
  max) and notes naming the tasks not graded.
* ``moodle.csv``: Moodle's "Import grades from CSV": ``ID number`` (the roster id), ``Email
  address`` when the roster has emails, and a column per task with the percentage (0-100;
  empty when nothing was graded, which Moodle's import leaves alone).

A text cell that a spreadsheet would run as a formula (``=``, ``+``, ``-``, ``@`` ...) gets a
leading apostrophe.  The Excel dialect (``--excel``) is UTF-8 with a BOM, ``;`` between cells and
a decimal comma in numbers, as Excel in Ukrainian or Russian opens a CSV file.
"""

from __future__ import annotations

import csv
import io
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from dynagrade import reports
from dynagrade.manifest import Assignment, Manifest

if TYPE_CHECKING:
    from dynagrade.batch import Row

TASK_COLUMNS = ("id", "name", "variant", "file", "status", "score", "max", "percent")
_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")
_DECIMAL_COMMA = re.compile(r"(?<=\d),(?=\d)")


@dataclass(frozen=True)
class Dialect:
    """How a gradebook is written: cell separator, decimal mark, text encoding."""

    delimiter: str
    decimal: str
    encoding: str


PLAIN = Dialect(",", ".", "utf-8")
EXCEL = Dialect(";", ",", "utf-8-sig")  # utf-8-sig writes the BOM Excel needs for Cyrillic


def answer_names(manifest: Manifest, task: str | None = None) -> list[str]:
    """Return the answer names of a task's sheets (all tasks if None), in the sheets' order."""
    names: dict[str, None] = {}
    for a in manifest.students:
        if task is None or a.task == task:
            names.update(dict.fromkeys(a.answers))
    return list(names)


def max_points(manifest: Manifest, a: Assignment) -> float:
    """The most a student can score on an assignment (the weights of its key)."""
    key = manifest.key_of(a)
    return sum(answer.weight for answer in key.answers.values())


def normalised(text: str | None) -> str:
    """What a student wrote, for the gradebook: whitespace collapsed, decimal comma as point."""
    if text is None:
        return ""
    return _DECIMAL_COMMA.sub(".", " ".join(text.split()))


def task_csv(manifest: Manifest, task: str, rows: Sequence[Row], dialect: Dialect = PLAIN) -> str:
    """Return ``gradebook-<task>.csv``: one row per student of the task."""
    names = answer_names(manifest, task)
    writer, buffer = _writer(dialect)
    header = [*TASK_COLUMNS]
    for name in names:
        header += [name, f"{name} verdict", f"{name} points"]
    writer.writerow([*header, "reason", "copy check"])
    for row in rows:
        if not row.roster or row.task != task:
            continue
        grade = row.grade if row.status == "graded" else None
        verdicts = {v.name: v for v in grade.verdicts} if grade else {}
        cells = [
            *(_cell(v) for v in (row.id, row.name, row.variant, row.file)),
            row.status,
            _num(grade.score, dialect) if grade else "",
            _num(grade.max_score, dialect) if grade else "",
            _pct(grade.score, grade.max_score, dialect) if grade else "",
        ]
        for name in names:
            v = verdicts.get(name)
            if v is None:
                cells += ["", "", ""]
            else:
                cells += [_cell(normalised(v.received)), v.status, _num(v.score, dialect)]
        copies = "; ".join(m.describe() for m in row.copies) if grade else ""
        writer.writerow([*cells, _cell(row.reason), _cell(copies)])
    return buffer.getvalue()


@dataclass(frozen=True)
class StudentTotal:
    """One student's line of the course gradebook (numbers at full precision)."""

    id: str
    name: str
    email: str | None
    scores: dict[str, float | None]  # task -> points, None when not graded
    maxima: dict[str, float]  # task -> most points, for the tasks the student has
    statuses: dict[str, str]

    @property
    def total(self) -> float:
        return sum(s for s in self.scores.values() if s is not None)

    @property
    def total_max(self) -> float:
        return sum(self.maxima.values())


def student_totals(manifest: Manifest, rows: Sequence[Row]) -> list[StudentTotal]:
    """Return each student's scores per task, in the manifest's order of students."""
    by_pair = {(r.id, r.task): r for r in rows if r.roster}
    out: dict[str, StudentTotal] = {}
    for a in manifest.students:
        total = out.setdefault(a.id, StudentTotal(a.id, a.name, a.email, {}, {}, {}))
        row = by_pair.get((a.id, a.task))
        graded = row is not None and row.status == "graded" and row.grade is not None
        total.scores[a.task] = row.grade.score if graded and row and row.grade else None
        total.maxima[a.task] = max_points(manifest, a)
        total.statuses[a.task] = row.status if row else "missing"
    return list(out.values())


def course_csv(
    manifest: Manifest,
    rows: Sequence[Row],
    dialect: Dialect = PLAIN,
    *,
    totals: Sequence[StudentTotal] | None = None,
) -> str:
    """Return ``gradebook.csv``: one row per student, score/max/percent per task, the total.

    ``totals``: :func:`student_totals` of the rows, when the caller has them already.
    """
    writer, buffer = _writer(dialect)
    emails = any(a.email for a in manifest.students)
    header = ["id", "name", *(["email"] if emails else [])]
    for task in manifest.tasks:
        header += [f"{task} score", f"{task} max", f"{task} %"]
    writer.writerow([*header, "total", "total max", "total %", "notes"])
    for s in totals if totals is not None else student_totals(manifest, rows):
        cells = [_cell(s.id), _cell(s.name), *([_cell(s.email)] if emails else [])]
        for task in manifest.tasks:
            if task not in s.maxima:
                cells += ["", "", ""]
                continue
            score = s.scores[task]
            cells += [
                _num(score, dialect) if score is not None else "",
                _num(s.maxima[task], dialect),
                _pct(score, s.maxima[task], dialect) if score is not None else "",
            ]
        notes = [f"{t}: {status}" for t, status in s.statuses.items() if status != "graded"]
        cells += [
            _num(s.total, dialect),
            _num(s.total_max, dialect),
            _pct(s.total, s.total_max, dialect),
            _cell("; ".join(notes)),
        ]
        writer.writerow(cells)
    return buffer.getvalue()


def moodle_csv(
    manifest: Manifest, rows: Sequence[Row], *, totals: Sequence[StudentTotal] | None = None
) -> str:
    """Return ``moodle.csv`` for Moodle's grade import (plain CSV, UTF-8, percentages)."""
    writer, buffer = _writer(PLAIN)
    emails = any(a.email for a in manifest.students)
    writer.writerow(
        [
            "ID number",
            *(["Email address"] if emails else []),
            *(f"Task {t}" for t in manifest.tasks),
        ]
    )
    for s in totals if totals is not None else student_totals(manifest, rows):
        cells = [_cell(s.id), *([_cell(s.email)] if emails else [])]
        for task in manifest.tasks:
            score = s.scores.get(task)
            cells.append(_pct(score, s.maxima[task], PLAIN) if score is not None else "")
        writer.writerow(cells)
    return buffer.getvalue()


def _writer(dialect: Dialect) -> tuple[Any, io.StringIO]:
    buffer = io.StringIO()
    return csv.writer(buffer, delimiter=dialect.delimiter, lineterminator="\n"), buffer


def _num(value: float, dialect: Dialect) -> str:
    return reports.number(value).replace(".", dialect.decimal)


def _pct(score: float, max_score: float, dialect: Dialect) -> str:
    return reports.percent(score, max_score).replace(".", dialect.decimal)


def _cell(text: str | None) -> str:
    """A text cell; one a spreadsheet would run as a formula gets a leading apostrophe."""
    if text is None:
        return ""
    return "'" + text if text.startswith(_FORMULA_START) else text
