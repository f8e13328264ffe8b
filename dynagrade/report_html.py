"""The class report, ``report.html``: per task the scores, answers, mistakes, variants and files.

One self-contained page (plots drawn by matplotlib as SVG and inlined; no script, no network),
computed from the same rows as the gradebooks, so that its numbers are theirs:

* the score distribution of the graded files that count (percent, in bins of 10);
* the success rate of each answer: correct verdicts over the graded files whose sheet asks it;
* the most frequent named mistakes;
* the mean score per variant, a variant flagged when its mean is :data:`FLAG_BELOW` percentage
  points or more below the mean of the task's other graded files (a hint that a reconstruction
  or a tolerance may be wrong, not proof: with few students per variant, look at the files);
* the files whose wrong answers match another student's key (:mod:`dynagrade.copies`), with
  the answers and the students named;
* the accounting: students graded, refused or missing, files superseded by a later one, and
  every refused file with its reason.

Deterministic: the SVG ids are salted with a constant and carry no date.
"""

from __future__ import annotations

import io
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from dynagrade import reports
from dynagrade.gradebook import answer_names

if TYPE_CHECKING:
    from dynagrade.batch import Row
    from dynagrade.manifest import Manifest

FLAG_BELOW = 30.0
"""Percentage points below the task's other files from which a variant's mean is flagged."""
TOP_MISTAKES = 8
BINS = tuple(range(0, 101, 10))
_INK, _ACCENT, _FLAG = "#1f4e79", "#6a9fd4", "#c0392b"


@dataclass(frozen=True)
class AnswerRate:
    name: str
    asked: int  # graded files whose sheet asks this answer
    correct: int

    @property
    def rate(self) -> float:
        return 100.0 * self.correct / self.asked if self.asked else 0.0


@dataclass(frozen=True)
class VariantMean:
    variant: str
    files: int
    mean: float  # percent
    others: float | None  # mean percent of the task's other graded files
    flagged: bool


@dataclass(frozen=True)
class TaskStats:
    """Everything the report shows of one task (percentages at full precision)."""

    task: str
    students: int
    status: dict[str, int]  # graded / rejected / missing, over the task's students
    superseded: int  # files that do not count: a later file of the same student counts
    percents: tuple[float, ...]  # one per graded student
    answers: tuple[AnswerRate, ...]
    mistakes: tuple[tuple[str, int], ...]
    variants: tuple[VariantMean, ...]
    refused: tuple[tuple[str, str], ...]  # (file, reason) of the task's rejected files

    @property
    def mean(self) -> float | None:
        return sum(self.percents) / len(self.percents) if self.percents else None


def task_stats(
    manifest: Manifest, task: str, rows: Sequence[Row], accounting: Sequence[Row]
) -> TaskStats:
    """Compute what the report shows of ``task`` from the batch's rows."""
    own = [r for r in rows if r.roster and r.task == task]
    status = Counter(r.status for r in own)
    graded = [r for r in own if r.status == "graded" and r.grade is not None]
    percents = []
    by_variant: dict[str, list[float]] = {}
    for r in graded:
        assert r.grade is not None and r.variant is not None
        value = 100.0 * r.grade.score / r.grade.max_score if r.grade.max_score > 0 else 0.0
        percents.append(value)
        by_variant.setdefault(r.variant, []).append(value)
    answers = []
    for name in answer_names(manifest, task):
        verdicts = [v for r in graded if r.grade for v in r.grade.verdicts if v.name == name]
        answers.append(
            AnswerRate(name, len(verdicts), sum(v.status == "correct" for v in verdicts))
        )
    mistakes = Counter(
        v.mistake for r in graded if r.grade for v in r.grade.verdicts if v.mistake is not None
    )
    variants = []
    for variant in sorted(by_variant, key=_variant_order):
        values = by_variant[variant]
        mean = sum(values) / len(values)
        rest = [p for v, ps in by_variant.items() if v != variant for p in ps]
        others = sum(rest) / len(rest) if rest else None
        flagged = others is not None and others - mean >= FLAG_BELOW
        variants.append(VariantMean(variant, len(values), mean, others, flagged))
    files = [r for r in accounting if r.file is not None and r.task == task]
    refused = tuple(
        (r.file or "", reports.strip_source(r.reason, r.file))
        for r in files
        if r.status == "rejected"
    )
    return TaskStats(
        task=task,
        students=len(own),
        status={s: status.get(s, 0) for s in ("graded", "rejected", "missing")},
        superseded=sum(1 for r in files if r.status == "duplicate"),
        percents=tuple(percents),
        answers=tuple(answers),
        mistakes=tuple(sorted(mistakes.items(), key=lambda kv: (-kv[1], kv[0]))[:TOP_MISTAKES]),
        variants=tuple(variants),
        refused=refused,
    )


def _variant_order(variant: str) -> tuple[int, str]:
    return (int(variant), "") if variant.isdigit() else (10**6, variant)


# --------------------------------------------------------------------------- plots


def _svg(figure: object) -> str:
    import matplotlib

    buffer = io.StringIO()
    with matplotlib.rc_context({"svg.fonttype": "none", "svg.hashsalt": "dynagrade"}):
        figure.savefig(buffer, format="svg", metadata={"Date": None})  # type: ignore[attr-defined]
    text = buffer.getvalue()
    return text[text.index("<svg") :]  # inline: no XML declaration or DOCTYPE


def _figure(width: float = 4.2, height: float = 2.4, left: float = 0.5):  # type: ignore[no-untyped-def]
    """A figure with fixed margins in inches (a layout engine would draw it twice: 2x slower)."""
    from matplotlib.figure import Figure

    figure = Figure(figsize=(width, height))
    figure.subplots_adjust(
        left=left / width, right=1 - 0.15 / width, bottom=0.5 / height, top=1 - 0.3 / height
    )
    axes = figure.add_subplot()
    axes.spines[["top", "right"]].set_visible(False)
    axes.tick_params(labelsize=8)
    return figure, axes


def distribution_svg(stats: TaskStats) -> str:
    """A histogram of the graded students' percentages."""
    figure, axes = _figure()
    axes.hist(stats.percents, bins=list(BINS), color=_ACCENT, edgecolor=_INK)
    axes.set_xlim(0, 100)
    axes.set_xlabel("score (%)", fontsize=8)
    axes.set_ylabel("students", fontsize=8)
    axes.yaxis.get_major_locator().set_params(integer=True)
    axes.set_title("score distribution", fontsize=9)
    return _svg(figure)


def answers_svg(stats: TaskStats) -> str:
    """Horizontal bars: the success rate of each answer some graded sheet asks."""
    asked = [a for a in stats.answers if a.asked][::-1]
    longest = max((len(a.name) for a in asked), default=1)
    figure, axes = _figure(height=0.9 + 0.22 * max(1, len(asked)), left=0.25 + 0.07 * longest)
    axes.barh([a.name for a in asked], [a.rate for a in asked], color=_ACCENT, edgecolor=_INK)
    axes.set_xlim(0, 100)
    axes.set_xlabel("correct (%)", fontsize=8)
    axes.set_title("success rate per answer", fontsize=9)
    return _svg(figure)


def variants_svg(stats: TaskStats) -> str:
    """Bars of the mean score per variant, flagged ones in red."""
    figure, axes = _figure(width=max(4.2, 0.35 * len(stats.variants) + 1.5))
    labels = [v.variant for v in stats.variants]
    colours = [_FLAG if v.flagged else _ACCENT for v in stats.variants]
    axes.bar(labels, [v.mean for v in stats.variants], width=0.6, color=colours, edgecolor=_INK)
    axes.set_xlim(-0.75, max(len(labels), 3) - 0.25)
    if stats.mean is not None:
        axes.axhline(stats.mean, color=_INK, linestyle="--", linewidth=0.8)
    axes.set_ylim(0, 100)
    axes.set_xlabel("variant", fontsize=8)
    axes.set_ylabel("mean score (%)", fontsize=8)
    axes.set_title("mean score per variant (dashed: the task's mean)", fontsize=9)
    return _svg(figure)


# --------------------------------------------------------------------------- page


def render(
    manifest: Manifest,
    rows: Sequence[Row],
    accounting: Sequence[Row],
    *,
    copies: Sequence[reports.CopyLine] = (),
) -> str:
    """Return the report page; ``copies``: the files whose answers match another student's key."""
    from markupsafe import Markup

    from dynagrade.sheets import environment

    tasks = []
    for task in manifest.tasks:
        stats = task_stats(manifest, task, rows, accounting)
        plots = {}
        if stats.percents:
            plots = {
                "distribution": Markup(distribution_svg(stats)),
                "answers": Markup(answers_svg(stats)),
                "variants": Markup(variants_svg(stats)),
            }
        own_copies = [c for c in copies if c.task == task]
        tasks.append({"stats": stats, "plots": plots, "copies": own_copies})
    files = [r for r in accounting if r.file is not None]
    status: Counter[str] = Counter(r.status for r in accounting)
    stray = [
        (r.file, reports.strip_source(r.reason, r.file))
        for r in files
        if r.task not in manifest.tasks and r.status == "rejected"
    ]
    return (
        environment()
        .get_template("report.html.j2")
        .render(
            course=_course(),
            tasks=tasks,
            files=len(files),
            students=len({a.id for a in manifest.students}),
            status={s: status.get(s, 0) for s in reports.ROW_STATUSES},
            stray=stray,
            flag_below=FLAG_BELOW,
            copy_rule=reports.COPY_RULE,
            number=reports.number,
            fmt=lambda value: f"{value:.1f}",
        )
    )


def _course() -> str:
    from dynagrade.sheets import COURSE

    return COURSE
