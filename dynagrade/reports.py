"""Markdown for people: a student's feedback and the instructor's batch summary.

Pure functions from :class:`~dynagrade.models.Grade` records to text, so that
:mod:`dynagrade.batch` stays about orchestration.  Everything here is deterministic (no clock,
no absolute paths), so that re-grading the same folder gives byte-identical files.

What a student sees is the verdict's ``message`` (and its own ``received`` text) only: the
``expected`` field, the reference, is for the instructor and never appears in feedback.
Every text that may come from a submission (ids, file names, answers, reasons) is escaped.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

from dynagrade.models import Grade, Verdict

if TYPE_CHECKING:
    from dynagrade.copies import Finding

ROW_STATUSES = ("graded", "rejected", "duplicate", "missing")
VERDICT_STATUSES = ("correct", "wrong", "invalid", "missing")

_MD_SPECIAL = re.compile(r"([\\`*_\[\]|#~])")


# --------------------------------------------------------------------------- text helpers


def md(text: object) -> str:
    """Escape text for inline Markdown: one line, HTML specials as entities, emphasis escaped."""
    text = str(text)
    return _md_cached(text) if len(text) <= CACHED_TEXT else _md(text)


CACHED_TEXT = 300
"""Texts up to this length are escaped once per batch (labels, messages and names repeat over
a class's feedback); longer, untrusted ones are not kept."""


def _md(text: str) -> str:
    out = " ".join(text.split())  # newlines and tabs would break the list structure
    out = out.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return _MD_SPECIAL.sub(r"\\\1", out)


def code(text: object) -> str:
    """Show text as an inline code span (one line) whose fence beats any backtick run in it."""
    text = str(text)
    return _code_cached(text) if len(text) <= CACHED_TEXT else _code(text)


def _code(text: str) -> str:
    out = " ".join(text.split())
    longest = max((len(m) for m in re.findall(r"`+", out)), default=0)
    fence = "`" * (longest + 1)
    pad = " " if out.startswith("`") or out.endswith("`") or not out else ""
    return f"{fence}{pad}{out}{pad}{fence}"


_md_cached = lru_cache(maxsize=4096)(_md)
_code_cached = lru_cache(maxsize=4096)(_code)


@lru_cache(maxsize=1024)  # a class has few distinct scores, and every gradebook cell asks
def number(value: float) -> str:
    """Format a score for people and for the gradebook: ``1``, ``0.5``, ``2.25``."""
    text = f"{value:.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("", "-0") else text


def percent(score: float, max_score: float) -> str:
    """Return ``score / max_score`` as a percentage with one decimal, or ``""`` without a max."""
    return f"{100.0 * score / max_score:.1f}" if max_score > 0 else ""


def strip_source(reason: str, file: str | None) -> str:
    """Drop the leading ``"<file>: "`` of a reason when the file is shown next to it anyway."""
    prefix = f"{file}: "
    return reason[len(prefix) :] if file and reason.startswith(prefix) else reason


# --------------------------------------------------------------------------- feedback


@dataclass(frozen=True)
class FeedbackFile:
    """One file a student handed in, as feedback shows it: its grade, or why it was not graded.

    ``status``/``reason`` are the batch row's (``duplicate`` for a file that does not count);
    ``renamed``, ``suggested`` and ``ignored`` say how answer names were matched (see
    :class:`dynagrade.batch.Names`).
    """

    file: str
    grade: Grade
    status: str = ""
    reason: str = ""
    renamed: tuple[tuple[str, str], ...] = ()
    suggested: tuple[tuple[str, str], ...] = ()
    ignored: tuple[str, ...] = ()


@dataclass(frozen=True)
class FeedbackTask:
    """What a student is told about one task: the file that counts, the others, a template."""

    task: str
    variant: str
    counted: FeedbackFile | None
    others: tuple[FeedbackFile, ...] = ()
    template: str | None = None  # shown when no file of theirs was graded
    labels: Mapping[str, str] | None = None


def feedback_markdown(
    student_id: str,
    student_name: str,
    tasks: Sequence[FeedbackTask],
    *,
    stray: Sequence[FeedbackFile] = (),
) -> str:
    """Return a student's feedback: per task the verdicts, or why a file was refused.

    ``stray``: files with the student's id that belong to none of their tasks (an unreadable
    task, a task not assigned to them).  A task whose file was refused, or that has no file
    while others have, shows the student's own answer file to fill in.
    """
    lines = [f"# Feedback: {md(student_name)} ({md(student_id)})", ""]
    for section in tasks:
        lines += _feedback_task(section)
    if stray:
        lines += ["## Files that belong to none of your tasks", ""]
        for entry in stray:
            lines += [f"- {code(entry.file)}: {md(strip_source(entry.grade.reason, entry.file))}"]
        lines += [
            "",
            "Write the task and variant your sheet gives (see the answer files above).",
            "",
        ]
    return "\n".join(lines).rstrip("\n") + "\n"


def _feedback_task(section: FeedbackTask) -> list[str]:
    lines = [f"## Task {md(section.task)}, variant {md(section.variant)}", ""]
    counted = section.counted
    if counted is None:
        lines += ["No file for this task was received.", ""]
    else:
        lines += _feedback_file(counted, section.labels or {})
    if section.others:
        names = ", ".join(code(f.file) for f in section.others)
        lines += [
            f"Other files for this task: {names}. They do not count: when several files are "
            "handed in for one task, the one modified last counts.",
            "",
        ]
    if section.template is not None:
        fence = "`" * max(
            3, max((len(m) for m in re.findall(r"`+", section.template)), default=0) + 1
        )
        lines += [
            "A valid answer file for this task looks like this (your own template):",
            "",
            f"{fence}yaml",
            section.template.rstrip("\n"),
            fence,
            "",
        ]
    return lines


def _feedback_file(entry: FeedbackFile, labels: Mapping[str, str]) -> list[str]:
    grade = entry.grade
    lines = [f"File: {code(entry.file)}", ""]
    if grade.status != "graded":
        reason = strip_source(grade.reason, grade.file)
        lines += [
            f"**Not graded**: {md(reason)}",
            "",
            "Fix the file and hand it in again, or ask your instructor.",
            "",
        ]
        return lines
    lines += [
        f"**Score: {number(grade.score)} / {number(grade.max_score)}**"
        + (f" ({percent(grade.score, grade.max_score)} %)" if grade.max_score > 0 else ""),
        "",
    ]
    written = {sheet: as_written for as_written, sheet in entry.renamed}
    guesses: dict[str, list[str]] = {}
    for as_written, sheet in entry.suggested:
        guesses.setdefault(sheet, []).append(as_written)
    for verdict in grade.verdicts:
        lines += _feedback_verdict(
            verdict, labels.get(verdict.name), written.get(verdict.name), guesses.get(verdict.name)
        )
    suggested = {w for w, _ in entry.suggested}
    others = [n for n in entry.ignored if n not in suggested]
    if others:
        shown = ", ".join(code(n) for n in others)
        lines += [f"Answers not on your sheet were ignored: {shown}.", ""]
    return lines


def _feedback_verdict(
    verdict: Verdict, label: str | None, written: str | None, guesses: list[str] | None
) -> list[str]:
    title = md(verdict.name) + (f" ({md(label)})" if label and label != verdict.name else "")
    lines = [f"### {title}: {verdict.status}", ""]
    if written is not None:
        lines.append(
            f"- read from {code(written)}: answer names are matched ignoring case here, "
            f"but write {code(verdict.name)} as the sheet does"
        )
    if verdict.received is not None and verdict.received.strip():
        lines.append(f"- your answer: {code(verdict.received)}")
    if verdict.status != "correct":
        lines.append(f"- {md(verdict.message)}")
    for guess in guesses or ():
        lines.append(
            f"- you wrote an answer named {code(guess)}: did you mean {code(verdict.name)}?"
        )
    if verdict.mistake is not None:
        lines.append(f"- likely mistake: {md(verdict.mistake)}")
    lines += [f"- score: {number(verdict.score)} / {number(verdict.weight)}", ""]
    return lines


# --------------------------------------------------------------------------- summary


@dataclass(frozen=True)
class SummaryRow:
    """What the summary needs of one batch row (see :class:`dynagrade.batch.Row`)."""

    status: str
    reason: str
    id: str | None
    file: str | None
    grade: Grade | None
    task: str | None = None


@dataclass(frozen=True)
class CopyLine:
    """A counted file whose wrong answers match other students' keys (instructor only)."""

    task: str
    id: str
    name: str
    variant: str
    file: str
    matches: tuple[Finding, ...]


COPY_RULE = (
    "Wrong answers without a named mistake that the grader, with the other key's tolerance, "
    "would grade correct against another student's key of the task; reported when two or more "
    "answers (the only answer of a one-answer task) match the same key, leaving out answers "
    "that match the student's own key as well and common values (matching many keys). "
    "Evidence to look at, not proof; grades are unchanged and students are not told."
)


def summary_markdown(
    rows: Sequence[SummaryRow],
    *,
    roster_size: int,
    answer_names: Mapping[str, Sequence[str]],
    copies: Sequence[CopyLine] = (),
) -> str:
    """Return the instructor's summary of a batch.

    ``rows`` are the accounting rows: one per file and task, then one per missing task of a
    student (so every count adds up).  ``answer_names`` maps each task to its answer names in
    the sheets' order.  Score statistics use the rows whose status is ``graded``: a duplicate
    that does not count is left out.  ``copies``: the counted files whose wrong answers match
    another student's key (:mod:`dynagrade.copies`), listed for the instructor.
    """
    files = [row for row in rows if row.file is not None]
    counts = Counter(row.status for row in rows)
    lines = [
        "# Grading summary",
        "",
        f"Roster: {roster_size} students. Files found: {len(files)}.",
        "",
        "## Rows by status",
        "",
        "| status | rows |",
        "| --- | ---: |",
    ]
    lines += [f"| {status} | {counts.get(status, 0)} |" for status in ROW_STATUSES]
    lines.append("")
    graded = [row.grade for row in rows if row.status == "graded" and row.grade is not None]
    lines += _scores(graded)
    for task, names in answer_names.items():
        lines += _answer_rates([g for g in graded if g.task == task], names, task)
    lines += _mistakes(graded)
    lines += _copies(copies)
    lines += _listing(
        "Rejected files",
        [row for row in files if row.status == "rejected"],
        "none",
    )
    lines += _listing(
        "Duplicates (not counted: a later file for the same task counts)",
        [row for row in files if row.status == "duplicate"],
        "none",
    )
    missing = [row for row in rows if row.status == "missing"]
    lines += ["## Missing (a student's task without a file)", ""]
    if missing:
        lines += [
            f"- {md(row.id)}" + (f" (task {md(row.task)})" if row.task else "") for row in missing
        ]
    else:
        lines.append("none")
    lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


def _scores(graded: Sequence[Grade]) -> list[str]:
    lines = ["## Scores", ""]
    if not graded:
        return [*lines, "No file was graded.", ""]
    with_max = [g for g in graded if g.max_score > 0]
    mean_points = sum(g.score for g in graded) / len(graded)
    mean_max = sum(g.max_score for g in graded) / len(graded)
    lines.append(
        f"Graded files (duplicates excluded): {len(graded)}; "
        f"mean score {number(round(mean_points, 4))} / {number(round(mean_max, 4))}"
    )
    if with_max:
        mean_percent = sum(100.0 * g.score / g.max_score for g in with_max) / len(with_max)
        lines[-1] += f" (mean {mean_percent:.1f} %)"
    lines[-1] += "."
    return [*lines, ""]


def _answer_rates(graded: Sequence[Grade], answer_names: Sequence[str], task: str) -> list[str]:
    tally: dict[str, Counter[str]] = {name: Counter() for name in answer_names}
    for grade in graded:
        for verdict in grade.verdicts:
            tally.setdefault(verdict.name, Counter())[verdict.status] += 1
    lines = [
        f"## Answers of task {md(task)}",
        "",
        "| answer | correct rate | correct | wrong | invalid | missing |",
        "| --- | ---: | ---: | ---: | ---: | ---: |",
    ]
    for name, counter in tally.items():
        total = sum(counter.values())
        rate = f"{100.0 * counter['correct'] / total:.1f} %" if total else "n/a"
        cells = " | ".join(str(counter[status]) for status in VERDICT_STATUSES)
        lines.append(f"| {md(name)} | {rate} | {cells} |")
    return [*lines, ""]


def _mistakes(graded: Iterable[Grade]) -> list[str]:
    counter = Counter(
        verdict.mistake
        for grade in graded
        for verdict in grade.verdicts
        if verdict.mistake is not None
    )
    lines = ["## Named mistakes", ""]
    if not counter:
        return [*lines, "none", ""]
    for mistake, count in sorted(counter.items(), key=lambda item: (-item[1], item[0])):
        lines.append(f"- {md(mistake)}: {count} answer{'s' if count != 1 else ''}")
    return [*lines, ""]


def _copies(copies: Sequence[CopyLine]) -> list[str]:
    lines = ["## Answers that match another student's key", "", COPY_RULE, ""]
    if not copies:
        return [*lines, "none", ""]
    for line in copies:
        for match in line.matches:
            lines.append(
                f"- {md(line.id)} ({md(line.name)}, task {md(line.task)}, variant "
                f"{md(line.variant)}, {code(line.file)}): {md(match.describe())}"
            )
    return [*lines, ""]


def _listing(title: str, rows: Sequence[SummaryRow], empty: str) -> list[str]:
    lines = [f"## {title}", ""]
    if not rows:
        return [*lines, empty, ""]
    for row in rows:
        lines.append(f"- {code(row.file)}: {md(strip_source(row.reason, row.file))}")
    return [*lines, ""]
