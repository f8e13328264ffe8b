"""Grade a folder of answer files against a class's manifest and write the gradebooks.

Any layout is read (see :mod:`dynagrade.layout`): the file's own ``id`` and ``task`` decide, and
one file may carry several tasks.  Every file yields one row per task it carries: graded,
rejected (with a reason that names the file and the field), or duplicate; every (student, task)
of the manifest without a file yields a "missing" row.  One bad file never stops the batch, and
the folder is only ever opened read-only.

Duplicates: when several files claim one student's task, the one modified last counts (ties:
the last by path); the others are still graded, shown in their own rows with status
``duplicate``, and every one of them is named in the counting row's reason.

Answer names are matched as written, else ignoring case where exactly one name of the sheet
fits (the feedback says so); an unknown name close to one of the sheet's gets "did you mean".

Outputs in ``out`` (the ``feedback/`` folder exchanged for a complete new one in one step, then
each other file written atomically, the course gradebook last, so a crash leaves every file
either the old one or the new one, never half of one)::

    feedback/<id>.md         every student with a file whose id can be read: per task the
                             verdicts, or why the file was refused and their own template
    grades.json              every row with the full Grade records
    summary.md               counts, mean score, per-answer rates, named mistakes, rejected files
    report.html              the class report with plots (dynagrade.report_html)
    gradebook-<task>.csv     a row per student of the task: per answer what they wrote, verdict,
                             points; the other students' keys wrong answers match (copy check)
    moodle.csv               Moodle's grade import: id number, email, a percentage per task
    gradebook.csv            a row per student: score, max and percent per task, the total

The outputs hold no timestamps and no absolute paths: the same inputs give byte-identical files.
Stale ``feedback/*.md`` files of an earlier run are gone with the old folder, so that it always
describes the latest run only.  Copy detection (:mod:`dynagrade.copies`) is for the instructor:
the gradebook, ``summary.md`` and ``report.html`` show it, feedback and scores never do.
"""

from __future__ import annotations

import difflib
import itertools
import os
import shutil
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cache
from pathlib import Path
from types import MappingProxyType
from typing import Literal

from pydantic import TypeAdapter
from typing_extensions import TypedDict  # pydantic reads typing's only from Python 3.12

from dynagrade import gradebook, reports
from dynagrade.copies import CopyCheckFailed, CopyIndex, Finding
from dynagrade.grading.grade import (
    SubmissionRejected,
    grade_submission,
    match_answer_names,
    read_submissions_with_notes,
)
from dynagrade.layout import (
    Entry,
    Roster,
    display,
    owner_of,
    read_limited,
    safe_name,
    walk,
)
from dynagrade.manifest import Assignment, Manifest, write_atomic
from dynagrade.models import AnswerKey, Grade, Submission

__all__ = ["BatchResult", "Names", "Row", "grade_file", "grade_folder", "match_names", "safe_name"]

RowStatus = Literal["graded", "rejected", "duplicate", "missing"]
SHOWN_TEXT = 60
"""Untrusted text (an id, a variant) is cut to this many characters in a reason."""
CLOSE_NAME = 0.6
"""difflib ratio from which an unknown answer name gets "did you mean"."""


# --------------------------------------------------------------------------- records


@dataclass(frozen=True)
class Names:
    """How a submission's answer names were matched to the sheet's.

    ``renamed``: (as written, as on the sheet) pairs matched ignoring case; ``ignored``: names
    left unknown; ``suggested``: (as written, close name on the sheet) for some of those.
    """

    renamed: tuple[tuple[str, str], ...] = ()
    suggested: tuple[tuple[str, str], ...] = ()
    ignored: tuple[str, ...] = ()

    def notes(self) -> tuple[str, ...]:
        """Say what was matched, for the row's reason."""
        out = [f"answer {w!r} read as {s!r} (names matched ignoring case)" for w, s in self.renamed]
        out += [f"unknown answer {w!r}: did you mean {s!r}?" for w, s in self.suggested]
        return tuple(out)


@dataclass(frozen=True)
class Row:
    """One row of the batch: a file's grade for one task, or a student's missing task.

    ``status`` is the Grade's own (graded/rejected), or ``duplicate`` (another file for the same
    student and task counts), or ``missing`` (no file: ``file`` and ``grade`` are None).
    ``task``/``variant`` are the assigned ones on an assignment's row (``roster``), the claimed
    ones otherwise.
    """

    status: RowStatus
    reason: str
    id: str | None
    name: str | None
    task: str | None
    variant: str | None
    file: str | None
    grade: Grade | None
    roster: bool
    names: Names = Names()
    modified: int = 0
    copies: tuple[Finding, ...] = ()
    """Other students' keys this file's wrong answers match (:mod:`dynagrade.copies`): for the
    instructor's gradebook and reports only, never for feedback or the score."""


@dataclass(frozen=True)
class BatchResult:
    """What :func:`grade_folder` did.

    ``rows``: one per assignment (manifest order), then every file row that counts for none.
    ``files``: one row per file and task it carries, sorted by relative path.
    ``counts``: rows by status over the files plus the missing assignments.
    ``written``: the output files, in the order written (a file outside ``feedback/`` that
    already held exactly the new text is left alone but listed).
    """

    rows: tuple[Row, ...]
    files: tuple[Row, ...]
    counts: Mapping[str, int]
    written: tuple[Path, ...]

    @property
    def grades(self) -> tuple[Grade, ...]:
        """The Grade of every file row, sorted by relative path."""
        return tuple(row.grade for row in self.files if row.grade is not None)

    def row_for(self, file: str, task: str | None = None) -> Row:
        """Return the row of a file (relative, '/'-separated) and task; KeyError if none."""
        for row in self.files:
            if row.file == file and (task is None or row.task == task):
                return row
        raise KeyError(file if task is None else f"{file} (task {task})")


# --------------------------------------------------------------------------- one file


def match_names(sub: Submission, key: AnswerKey) -> tuple[Submission, Names]:
    """Map the submission's unknown answer names onto the key's, ignoring case if unambiguous."""
    if all(name in key.answers for name in sub.answers):
        return sub, Names()  # every name as on the sheet: the usual file
    expected = list(key.answers)
    given = dict(sub.answers)
    unknown = [n for n in given if n not in key.answers]
    renamed = []
    for name in unknown:
        fits = [e for e in expected if e.casefold() == name.casefold() and e not in given]
        rivals = [n for n in unknown if n.casefold() == name.casefold()]
        if len(fits) == 1 and len(rivals) == 1:
            renamed.append((name, fits[0]))
    answers = {n: v for n, v in given.items() if n not in dict(renamed)}
    answers.update({sheet: given[written] for written, sheet in renamed})
    suggested = []
    left = [e for e in expected if e not in answers]
    folded = {e.casefold(): e for e in left}
    for name in unknown:
        if name in dict(renamed):
            continue
        close = difflib.get_close_matches(name.casefold(), list(folded), n=1, cutoff=CLOSE_NAME)
        if close:
            suggested.append((name, folded[close[0]]))
    ignored = tuple(n for n in unknown if n not in dict(renamed))
    names = Names(tuple(renamed), tuple(suggested), ignored)
    return sub.model_copy(update={"answers": answers}), names


_Graded = tuple[Grade, Names, tuple[Finding, ...]]
"""One task of a file: its grade, how its answer names were matched, the copy matches."""


@dataclass
class _Grader:
    """The manifest, indexed once for a batch by (student id, task)."""

    manifest: Manifest
    detect_copies: bool = False
    assignments: dict[tuple[str, str], Assignment] = field(init=False)
    students: dict[str, list[Assignment]] = field(init=False)
    copies: CopyIndex | None = field(init=False, default=None)
    roster: Roster | None = field(init=False, default=None)

    def __post_init__(self) -> None:
        self.assignments = {(a.id, a.task): a for a in self.manifest.students}
        self.students = {}
        for a in self.manifest.students:
            self.students.setdefault(a.id, []).append(a)
        if self.detect_copies:
            self.copies = CopyIndex(self.manifest)

    def grade(self, path: Path, file: str) -> list[_Graded]:
        """Grade one file (one Grade per task it carries); never raise for a bad file."""
        data: bytes | None = None
        try:
            data = read_limited(path, file)
            subs, notes = read_submissions_with_notes(data, source=file)
        except SubmissionRejected as error:
            return [(self.refused(file, str(error), data), Names(), ())]
        except Exception as error:  # a bug in reading must cost one row, not the batch
            return [(self.refused(file, _internal(file, error), data), Names(), ())]
        return [self._one(sub, file, notes) for sub in subs]

    def _one(self, sub: Submission, file: str, notes: Sequence[str]) -> _Graded:
        assignment = self.assignments.get((sub.id, sub.task))
        try:
            if sub.id not in self.students:
                raise SubmissionRejected(
                    f"{file}: unknown student id {_show(sub.id)} (not in the manifest)"
                )
            if assignment is None:
                given = ", ".join(a.task for a in self.students[sub.id])
                raise SubmissionRejected(
                    f"{file}: the file claims task {_show(sub.task, quote=False)}, "
                    f"but that task was not assigned to {sub.id} (assigned: {given})"
                )
            if sub.variant != _normal_variant(assignment.variant):
                raise SubmissionRejected(
                    f"{file}: the file claims variant {_show(sub.variant, quote=False)}, "
                    f"but variant {assignment.variant} was assigned to {assignment.id}"
                )
            try:
                key = self.manifest.key_of(assignment)
            except KeyError:
                raise SubmissionRejected(
                    f"{file}: the manifest has no answer key for task {assignment.task} "
                    f"variant {assignment.variant} (a broken manifest, not the student's fault)"
                ) from None
            matched, names = match_names(sub, key)
            grade = grade_submission(
                matched, key, policy=self.manifest.policy, file=file, name=assignment.name,
                notes=(*notes, *names.notes()),
            )  # fmt: skip
            return (
                _in_sheet_order(grade, assignment),
                names,
                self._copies(assignment, key, grade, matched),
            )
        except SubmissionRejected as error:
            return _rejected(file, str(error), sub, assignment), Names(), ()
        except Exception as error:  # a bug in grading must cost one row, not the batch
            return _rejected(file, _internal(file, error), sub, assignment), Names(), ()

    def _copies(
        self, assignment: Assignment, key: AnswerKey, grade: Grade, sub: Submission
    ) -> tuple[Finding, ...]:
        """The other keys this file's wrong answers match; () when not asked or nothing wrong."""
        if self.copies is None or not any(v.status == "wrong" for v in grade.verdicts):
            return ()
        lookup, _ = match_answer_names(sub.answers, key.answers)
        answers = {name: sub.answers.get(lookup.get(name, name)) for name in key.answers}
        try:
            return self.copies.matches(assignment, key, grade, answers)
        except Exception as error:  # advice: a bug in it must never cost a grade, nor hide
            return (CopyCheckFailed(f"{type(error).__name__}: {error}"),)

    def refused(self, file: str, reason: str, data: bytes | None) -> Grade:
        """A file that could not be read: say whose it is where its id or name tells."""
        if self.roster is None:
            self.roster = Roster.of(self.manifest)
        owner = owner_of(file, data, self.manifest, self.roster)
        known = owner.id in self.students
        assignment = self.assignments.get((owner.id or "", owner.task or ""))
        if known and owner.how:
            reason += f" ({owner.how}: {owner.id}" + (
                f", task {owner.task})" if owner.task else ")"
            )
        return Grade(
            file=file,
            id=owner.id,
            name=self.students[owner.id][0].name if known and owner.id else None,
            task=owner.task,
            variant=assignment.variant if assignment else None,
            status="rejected",
            reason=reason,
            score=0.0,
            max_score=0.0,
        )


def _in_sheet_order(grade: Grade, assignment: Assignment) -> Grade:
    if tuple(v.name for v in grade.verdicts) == assignment.answers:
        return grade
    place = {name: n for n, name in enumerate(assignment.answers)}
    verdicts = sorted(grade.verdicts, key=lambda v: place.get(v.name, len(place)))
    return grade.model_copy(update={"verdicts": tuple(verdicts)})


def _internal(file: str, error: Exception) -> str:
    return (
        f"{file}: internal error while grading ({type(error).__name__}: {error}); please report it"
    )


def grade_file(path: Path, manifest: Manifest, *, file: str | None = None) -> Grade:
    """Grade one submission file against the manifest; never raise for a bad file.

    ``file`` is the name recorded in the Grade and its reasons (default: ``path`` as given).
    A file of several tasks gives the Grade of its first task (see :func:`grade_file_tasks`).
    """
    return grade_file_tasks(path, manifest, file=file)[0]


def grade_file_tasks(path: Path, manifest: Manifest, *, file: str | None = None) -> list[Grade]:
    """Grade one submission file: one Grade per task it carries."""
    name = file if file is not None else display(str(path))
    return [grade for grade, _, _ in _Grader(manifest).grade(Path(path), name)]


def _rejected(
    file: str, reason: str, sub: Submission | None, assignment: Assignment | None
) -> Grade:
    return Grade(
        file=file,
        id=sub.id if sub else None,
        name=assignment.name if assignment else None,
        task=sub.task if sub else None,
        variant=sub.variant if sub else None,
        status="rejected",
        reason=reason,
        score=0.0,
        max_score=0.0,
    )


# --------------------------------------------------------------------------- the folder


def grade_folder(
    folder: Path,
    manifest: Manifest,
    out: Path,
    *,
    progress: bool = False,
    excel: bool = False,
) -> BatchResult:
    """Grade every file under ``folder`` and write the outputs into ``out`` (see the module).

    ``excel``: the gradebooks as Excel in Ukrainian or Russian opens them (UTF-8 with BOM,
    ``;`` between cells, decimal comma); ``moodle.csv`` stays plain CSV.
    Raise ValueError if ``folder`` is not a readable directory, or if ``out`` is ``folder`` or
    inside it (the submission folder is never written to).
    """
    folder, out = Path(folder), Path(out)
    _check_paths(folder, out)
    entries = sorted(walk(folder), key=lambda e: e.file.split("/"))
    grader = _Grader(manifest, detect_copies=True)
    file_rows: list[Row] = []
    with _progress(len(entries), enabled=progress) as advance:
        for entry in entries:
            file_rows.extend(_rows_of(entry, grader))
            advance()
    rows, files, accounting = _arrange(file_rows, grader)
    counts = {status: 0 for status in reports.ROW_STATUSES}
    for row in accounting:
        counts[row.status] += 1
    written = _write_outputs(out, grader, rows, accounting, excel=excel)
    return BatchResult(
        rows=tuple(rows), files=tuple(files), counts=MappingProxyType(counts),
        written=tuple(written),
    )  # fmt: skip


def _rows_of(entry: Entry, grader: _Grader) -> list[Row]:
    if entry.problem is not None:
        graded: list[_Graded] = [(_rejected(entry.file, entry.problem, None, None), Names(), ())]
    else:
        graded = grader.grade(entry.path, entry.file)
    return [
        Row(
            g.status,
            g.reason,
            g.id,
            g.name,
            g.task,
            g.variant,
            g.file,
            g,
            roster=False,
            names=names,
            modified=entry.modified,
            copies=copies,
        )
        for g, names, copies in graded
    ]


def _check_paths(folder: Path, out: Path) -> None:
    if not folder.is_dir():
        raise ValueError(f"{folder}: not a directory of answer files")
    real_folder = folder.resolve()
    real_out = out.resolve()
    if real_out == real_folder or real_folder in real_out.parents:
        raise ValueError(
            f"the output folder {out} is inside the submission folder {folder}: "
            "choose an output folder outside it (the submissions are never written to)"
        )
    feedback = real_out / "feedback"
    if real_folder == feedback or feedback in real_folder.parents:
        raise ValueError(f"the submission folder {folder} is inside {out}/feedback")


# --------------------------------------------------------------------------- rows


def _arrange(file_rows: list[Row], grader: _Grader) -> tuple[list[Row], list[Row], list[Row]]:
    """Return (gradebook rows, file rows with duplicates resolved, accounting rows)."""
    claims: dict[tuple[str, str], list[int]] = {}
    for n, row in enumerate(file_rows):
        pair = (row.id or "", row.task or "")
        if pair in grader.assignments:
            claims.setdefault(pair, []).append(n)
    counted: dict[tuple[str, str], int] = {}
    resolved = list(file_rows)
    for pair, indices in claims.items():
        winner = max(indices, key=lambda n: (file_rows[n].modified, file_rows[n].file or ""))
        counted[pair] = winner
        if len(indices) == 1:
            resolved[winner] = replace(file_rows[winner], roster=True)
            continue
        names = ", ".join(file_rows[n].file or "" for n in indices)
        said = f"{len(indices)} files claim {pair[0]} task {pair[1]} ({names})"
        best = file_rows[winner]
        for n in indices:
            row = file_rows[n]
            if n == winner:
                reason = f"{row.reason}; duplicate resolved: {said}; the latest modified counts"
                resolved[n] = replace(row, reason=reason, roster=True)
            else:
                reason = (
                    f"{row.file}: duplicate: {said}; {best.file}, modified later, counts; "
                    f"this file: {reports.strip_source(row.reason, row.file)}"
                )
                resolved[n] = replace(row, status="duplicate", reason=reason)
    unattributed = sum(1 for r in file_rows if r.id is None and r.status == "rejected")
    assignment_rows: list[Row] = []
    missing_rows: list[Row] = []
    for a in grader.manifest.students:
        n = counted.get((a.id, a.task), -1)
        if n >= 0:
            row = resolved[n]
            assignment_rows.append(replace(row, name=a.name, task=a.task, variant=a.variant))
            continue
        reason = f"no answer file for task {a.task} claims this id"
        if unattributed:
            plural = "s" if unattributed != 1 else ""
            reason += (
                f" ({unattributed} rejected file{plural} could not be attributed to a student; "
                "see summary.md)"
            )
        row = Row("missing", reason, a.id, a.name, a.task, a.variant, None, None, roster=True)
        assignment_rows.append(row)
        missing_rows.append(row)
    extras = [row for row in resolved if not row.roster]
    return assignment_rows + extras, resolved, resolved + missing_rows


# --------------------------------------------------------------------------- outputs


def _write_outputs(
    out: Path, grader: _Grader, rows: list[Row], accounting: list[Row], *, excel: bool
) -> list[Path]:
    from dynagrade import report_html

    manifest = grader.manifest
    written: list[Path] = []
    feedback = _feedback(grader, accounting)
    feedback_dir = out / "feedback"
    _commit_feedback(feedback_dir, feedback)
    written += [feedback_dir / name for name in feedback]
    dialect = gradebook.EXCEL if excel else gradebook.PLAIN
    summary_rows = [
        reports.SummaryRow(r.status, r.reason, r.id, r.file, r.grade, r.task) for r in accounting
    ]
    copies = copy_lines(rows)
    documents: list[tuple[str, str, str]] = [
        ("grades.json", _grades_json(rows), "utf-8"),
        (
            "summary.md",
            reports.summary_markdown(
                summary_rows,
                roster_size=len(grader.students),
                answer_names={t: gradebook.answer_names(manifest, t) for t in manifest.tasks},
                copies=copies,
            ),
            "utf-8",
        ),
        ("report.html", report_html.render(manifest, rows, accounting, copies=copies), "utf-8"),
    ]
    for task in manifest.tasks:
        text = gradebook.task_csv(manifest, task, rows, dialect)
        documents.append((f"gradebook-{task}.csv", text, dialect.encoding))
    totals = gradebook.student_totals(manifest, rows)
    documents.append(("moodle.csv", gradebook.moodle_csv(manifest, rows, totals=totals), "utf-8"))
    course = gradebook.course_csv(manifest, rows, dialect, totals=totals)
    documents.append(("gradebook.csv", course, dialect.encoding))
    for name, text, encoding in documents:  # the course gradebook last: the one people import
        path = out / name
        _write_if_changed(path, text, encoding=encoding)
        written.append(path)
    return written


def copy_lines(rows: Sequence[Row]) -> list[reports.CopyLine]:
    """The counted files with copy matches, in gradebook order (for summary.md, report.html)."""
    return [
        reports.CopyLine(
            r.task or "", r.id or "", r.name or "", r.variant or "", r.file or "", r.copies
        )
        for r in rows
        if r.roster and r.status == "graded" and r.copies
    ]


def _write_if_changed(path: Path, text: str, *, encoding: str = "utf-8") -> None:
    """Write atomically, unless the file already holds exactly this text (a re-run)."""
    try:
        data = text.encode(encoding)
    except UnicodeEncodeError:
        text = _printable(text)
        data = text.encode(encoding)
    try:
        if path.read_bytes() == data:
            return
    except OSError:
        pass
    tmp = path.with_name(f".{path.name}.{os.getpid()}-{next(_TEMPORARY)}.tmp")
    try:
        # O_CREAT applies the umask to 0o666, as an ordinary open does (0644 under 0022).
        fd = os.open(tmp, _TEMPORARY_FLAGS, 0o666)
    except FileExistsError:  # a leftover of a crashed run with the same pid: a random name
        write_atomic(path, text, encoding=encoding)
        return
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)  # a reader sees the old file or the new one, never half of one
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


_TEMPORARY = itertools.count()
_TEMPORARY_FLAGS = (
    os.O_WRONLY
    | os.O_CREAT
    | os.O_EXCL
    | getattr(os, "O_NOFOLLOW", 0)
    | getattr(os, "O_CLOEXEC", 0)
)


class _Record(TypedDict):
    """One line of ``grades.json``."""

    id: str | None
    name: str | None
    task: str | None
    variant: str | None
    file: str | None
    status: str
    reason: str
    grade: Grade | None


@cache
def _record_json() -> TypeAdapter[_Record]:
    return TypeAdapter(_Record)  # built on first use: a schema costs milliseconds at import


def _grades_json(rows: list[Row]) -> str:
    # One record a line: readable and diffable; pydantic's encoder writes a Grade straight to
    # JSON, 5x faster than model_dump and json.dumps.
    encoder = _record_json()
    lines = [encoder.dump_json(_record(row)).decode("utf-8") for row in rows]
    return "[\n" + ",\n".join(lines) + "\n]\n" if lines else "[]\n"


def _record(row: Row) -> _Record:
    return _Record(
        id=row.id,
        name=row.name,
        task=row.task,
        variant=row.variant,
        file=row.file,
        status=row.status,
        reason=row.reason,
        grade=row.grade,
    )


def _feedback(grader: _Grader, accounting: list[Row]) -> dict[str, str]:
    """Return feedback file name -> text for each roster student with a file of theirs."""
    by_id: dict[str, list[Row]] = {}
    for row in accounting:
        if row.file is not None and row.id in grader.students:
            by_id.setdefault(row.id, []).append(row)
    out: dict[str, str] = {}
    taken: set[str] = set()
    for student_id, assignments in grader.students.items():
        own = by_id.get(student_id)
        if not own:
            continue
        sections = []
        for a in assignments:
            files = [r for r in own if r.task == a.task]
            counted = next((r for r in files if r.roster), None)
            others = [r for r in files if not r.roster]
            template = None if counted and counted.status == "graded" else _template(grader, a)
            sections.append(
                reports.FeedbackTask(
                    task=a.task,
                    variant=a.variant,
                    counted=_feedback_file(counted) if counted else None,
                    others=tuple(_feedback_file(r) for r in others),
                    template=template,
                    labels=_labels(grader.manifest, a),
                )
            )
        stray = [r for r in own if (r.id, r.task) not in grader.assignments]
        text = reports.feedback_markdown(
            student_id,
            assignments[0].name,
            sections,
            stray=tuple(_feedback_file(r) for r in stray),
        )
        out[_unique_name(student_id, taken)] = text
    return out


def _feedback_file(row: Row) -> reports.FeedbackFile:
    assert row.grade is not None and row.file is not None
    return reports.FeedbackFile(
        row.file, row.grade, status=row.status, reason=row.reason,
        renamed=row.names.renamed, suggested=row.names.suggested, ignored=row.names.ignored,
    )  # fmt: skip


def _template(grader: _Grader, a: Assignment) -> str | None:
    """The student's own answer file to fill in, rebuilt from the manifest."""
    from dynagrade.generate import template_text

    try:
        key = grader.manifest.key_of(a)
    except KeyError:
        return None
    rows = []
    for name in a.answers or tuple(key.answers):
        answer = key.answers[name]
        unit = getattr(answer, "display_unit", None) or getattr(answer, "unit", "")
        rows.append((name, answer.label + (f", in {unit}" if unit else "")))
    return template_text(a.id, a.name, a.task, _normal_variant(a.variant), rows)


def _labels(manifest: Manifest, a: Assignment) -> dict[str, str]:
    try:
        key = manifest.key_of(a)
    except KeyError:
        return {}
    return {name: answer.label for name, answer in key.answers.items()}


def _unique_name(student_id: str, taken: set[str]) -> str:
    stem = safe_name(student_id)
    name, n = f"{stem}.md", 1
    while name.casefold() in taken:  # casefold: a case-insensitive disk sees A.md == a.md
        n += 1
        name = f"{stem}-{n}.md"
    taken.add(name.casefold())
    return name


def _commit_feedback(feedback_dir: Path, feedback: Mapping[str, str]) -> None:
    """Replace ``feedback/`` by a folder of exactly this run's files, in one step.

    The files are written into a fresh folder beside it, then the two folders are exchanged
    atomically (``renameat2``), so a reader sees the old feedback or the new, never a mix, and
    feedback of an earlier run that this run did not write is gone with the old folder.  Files
    that are not feedback (anything but ``*.md``) are moved into the new folder first: nothing
    of the instructor's is lost.  One folder rename costs less than a rename per file.
    """
    parent = feedback_dir.parent
    parent.mkdir(parents=True, exist_ok=True)
    staging = parent / f".{feedback_dir.name}.{os.getpid()}.tmp"
    if staging.exists():  # a leftover of a crashed run with the same pid
        shutil.rmtree(staging)
    staging.mkdir()
    try:
        _write_new_files(staging, feedback)
        if not feedback_dir.is_dir():
            os.replace(staging, feedback_dir)
            return
        for item in feedback_dir.iterdir():
            if not (item.suffix == ".md" and item.is_file()) and item.name not in feedback:
                os.replace(item, staging / item.name)
        _exchange(staging, feedback_dir)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    shutil.rmtree(staging)  # now the old feedback


_NEW_FILE_FLAGS = _TEMPORARY_FLAGS  # a new file, never through a link


def _write_new_files(folder: Path, texts: Mapping[str, str]) -> None:
    """Create each file of ``texts`` (name -> text) in the empty ``folder``, in UTF-8.

    Names are opened relative to the folder's descriptor and written with ``os.write``: a
    third of the time of a path and a file object per file (a class is a thousand files).
    """
    at = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0)) if _DIR_FD else None
    try:
        for name, text in texts.items():
            # O_CREAT applies the umask to 0o666, as an ordinary open does (0644 under 0022).
            if at is None:
                fd = os.open(folder / name, _NEW_FILE_FLAGS, 0o666)
            else:
                fd = os.open(name, _NEW_FILE_FLAGS, 0o666, dir_fd=at)
            try:
                data = memoryview(_printable(text).encode("utf-8"))
                while data:
                    data = data[os.write(fd, data) :]
            finally:
                os.close(fd)
    finally:
        if at is not None:
            os.close(at)


_DIR_FD = os.open in os.supports_dir_fd  # POSIX; on Windows each file is opened by its path


def _exchange(a: Path, b: Path) -> None:
    """Swap two folders atomically (Linux ``renameat2(RENAME_EXCHANGE)``); elsewhere, or on a
    file system without it, by two renames (the old folder is kept until the new one is in)."""
    import ctypes
    import ctypes.util

    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c"), use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        renameat2 = None
    if renameat2 is not None:
        at_cwd, exchange = -100, 2
        if renameat2(at_cwd, os.fsencode(a), at_cwd, os.fsencode(b), exchange) == 0:
            return
    aside = b.with_name(f".{b.name}.{os.getpid()}.old")
    os.replace(b, aside)
    os.replace(a, b)
    os.replace(aside, a)


# --------------------------------------------------------------------------- helpers


class _NoProgress:
    def __enter__(self):
        return lambda: None

    def __exit__(self, *exc: object) -> None:
        return None


class _RichProgress:
    def __init__(self, total: int) -> None:
        from rich.console import Console
        from rich.progress import Progress

        self.total = total
        self.progress = Progress(console=Console(stderr=True), transient=True)

    def __enter__(self):
        self.progress.__enter__()
        task = self.progress.add_task("grading", total=self.total)
        return lambda: self.progress.advance(task)

    def __exit__(self, *exc: object) -> None:
        self.progress.__exit__(*exc)  # type: ignore[arg-type]


def _progress(total: int, *, enabled: bool) -> _NoProgress | _RichProgress:
    if enabled and sys.stderr is not None and sys.stderr.isatty():
        return _RichProgress(total)
    return _NoProgress()


def _normal_variant(variant: str) -> str:
    """Variant 07 is variant 7 (as the submission reader normalises it)."""
    text = variant.strip()
    return str(int(text)) if text.isdigit() else text


def _show(text: str, *, quote: bool = True) -> str:
    cut = text if len(text) <= SHOWN_TEXT else text[:SHOWN_TEXT] + "..."
    return repr(cut) if quote else cut


def _printable(text: str) -> str:
    """Text safe to write as UTF-8: lone surrogates (from YAML "\\ud800" escapes) escaped."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return text.encode("utf-8", "backslashreplace").decode("utf-8")
    return text
