"""The class report, ``report.html``: per task the scores, answers, mistakes, variants and files.

One self-contained page (plots drawn as SVG and inlined; no script, no network),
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

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from markupsafe import escape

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
    asked: Counter[str] = Counter()
    right: Counter[str] = Counter()
    for r in graded:
        for v in r.grade.verdicts if r.grade else ():
            asked[v.name] += 1
            right[v.name] += v.status == "correct"
    answers = [AnswerRate(name, asked[name], right[name]) for name in answer_names(manifest, task)]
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


PX_PER_INCH = 72
"""The plots are drawn in points (1/72 inch), shown 90 mm wide by the page's style."""
_FONT = 'font-family="DejaVu Sans, Arial, sans-serif"'


@dataclass(frozen=True)
class _Axes:
    """A plot area of a chart, in points: the data range of each axis mapped onto it."""

    left: float
    top: float
    width: float
    height: float
    x_range: tuple[float, float]
    y_range: tuple[float, float]

    def x(self, value: float) -> float:
        low, high = self.x_range
        return self.left + self.width * (value - low) / (high - low)

    def y(self, value: float) -> float:
        low, high = self.y_range
        return self.top + self.height * (1 - (value - low) / (high - low))


def _chart(
    size: tuple[float, float], margins: tuple[float, float, float, float],
    x_range: tuple[float, float], y_range: tuple[float, float],
) -> tuple[_Axes, list[str]]:  # fmt: skip
    """Start a chart of ``size`` inches with (left, right, bottom, top) margins in inches."""
    width, height = size[0] * PX_PER_INCH, size[1] * PX_PER_INCH
    left, right, bottom, top = (m * PX_PER_INCH for m in margins)
    axes = _Axes(left, top, width - left - right, height - top - bottom, x_range, y_range)
    head = (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:g}pt" height="{height:g}pt" '
        f'viewBox="0 0 {width:g} {height:g}" {_FONT} font-size="8">'
    )
    return axes, [head, f'<rect width="{width:g}" height="{height:g}" fill="#fff"/>']


def _finish(parts: list[str], axes: _Axes, title: str, x_label: str, y_label: str) -> str:
    """Draw the axis lines, the title and the labels; close the chart."""
    bottom, right = axes.top + axes.height, axes.left + axes.width
    parts += [
        f'<path d="M{axes.left:.2f} {axes.top:.2f}V{bottom:.2f}H{right:.2f}" fill="none" '
        f'stroke="#000" stroke-width="0.8"/>',
        f'<text x="{axes.left + axes.width / 2:.2f}" y="{axes.top - 7:.2f}" font-size="9" '
        f'text-anchor="middle">{escape(title)}</text>',
        f'<text x="{axes.left + axes.width / 2:.2f}" y="{bottom + 24:.2f}" '
        f'text-anchor="middle">{escape(x_label)}</text>',
    ]
    if y_label:
        middle = axes.top + axes.height / 2
        parts.append(
            f'<text transform="translate({axes.left - 24:.2f} {middle:.2f}) rotate(-90)" '
            f'text-anchor="middle">{escape(y_label)}</text>'
        )
    return "".join([*parts, "</svg>"])


def _ticks_x(parts: list[str], axes: _Axes, ticks: Sequence[tuple[float, str]]) -> None:
    bottom = axes.top + axes.height
    for value, label in ticks:
        x = axes.x(value)
        parts.append(
            f'<path d="M{x:.2f} {bottom:.2f}v3.5" stroke="#000" stroke-width="0.8"/>'
            f'<text x="{x:.2f}" y="{bottom + 12:.2f}" text-anchor="middle">{escape(label)}</text>'
        )


def _ticks_y(parts: list[str], axes: _Axes, ticks: Sequence[tuple[float, str]]) -> None:
    for value, label in ticks:
        y = axes.y(value)
        parts.append(
            f'<path d="M{axes.left:.2f} {y:.2f}h-3.5" stroke="#000" stroke-width="0.8"/>'
            f'<text x="{axes.left - 5:.2f}" y="{y + 3:.2f}" text-anchor="end">{escape(label)}</text>'
        )


def _bar(parts: list[str], x0: float, y0: float, x1: float, y1: float, colour: str) -> None:
    """A bar between two corners in points (drawn only when it has an area)."""
    width, height = abs(x1 - x0), abs(y1 - y0)
    if width > 0 and height > 0:
        parts.append(
            f'<rect x="{min(x0, x1):.2f}" y="{min(y0, y1):.2f}" width="{width:.2f}" '
            f'height="{height:.2f}" fill="{colour}" stroke="{_INK}" stroke-width="0.8"/>'
        )


def _count_ticks(top: int) -> list[tuple[float, str]]:
    """Whole-number ticks 0..top, at most about six of them."""
    nice = (n * 10**k for k in range(12) for n in (1, 2, 5))
    step = next(n for n in nice if top / n <= 6)
    top = -(-top // step) * step  # up to a whole step
    return [(float(n), str(n)) for n in range(0, top + 1, step)]


PERCENT_TICKS = [(float(n), str(n)) for n in range(0, 101, 20)]


def distribution_svg(stats: TaskStats) -> str:
    """A histogram of the graded students' percentages (bins of 10; 100 % in the last)."""
    counts = [0] * (len(BINS) - 1)
    for value in stats.percents:
        counts[min(int(value // 10), len(counts) - 1) if value >= 0 else 0] += 1
    top = max(max(counts, default=0), 1)
    ticks = _count_ticks(top)
    axes, parts = _chart((4.2, 2.4), (0.5, 0.15, 0.5, 0.3), (0, 100), (0, ticks[-1][0] or 1))
    for n, count in enumerate(counts):
        _bar(parts, axes.x(BINS[n]), axes.y(0), axes.x(BINS[n + 1]), axes.y(count), _ACCENT)
    _ticks_x(parts, axes, PERCENT_TICKS)
    _ticks_y(parts, axes, ticks)
    return _finish(parts, axes, "score distribution", "score (%)", "students")


def answers_svg(stats: TaskStats) -> str:
    """Horizontal bars: the success rate of each answer some graded sheet asks."""
    asked = [a for a in stats.answers if a.asked]
    longest = max((len(a.name) for a in asked), default=1)
    height = 0.9 + 0.22 * max(1, len(asked))
    margins = (0.25 + 0.07 * longest, 0.15, 0.5, 0.3)
    axes, parts = _chart((4.2, height), margins, (0, 100), (len(asked) - 0.5, -0.5))
    for n, answer in enumerate(asked):
        _bar(parts, axes.x(0), axes.y(n - 0.4), axes.x(answer.rate), axes.y(n + 0.4), _ACCENT)
        y = axes.y(n)
        parts.append(
            f'<path d="M{axes.left:.2f} {y:.2f}h-3.5" stroke="#000" stroke-width="0.8"/>'
            f'<text x="{axes.left - 5:.2f}" y="{y + 3:.2f}" text-anchor="end">'
            f"{escape(answer.name)}</text>"
        )
    _ticks_x(parts, axes, PERCENT_TICKS)
    return _finish(parts, axes, "success rate per answer", "correct (%)", "")


def variants_svg(stats: TaskStats) -> str:
    """Bars of the mean score per variant, flagged ones in red, the task's mean dashed."""
    width = max(4.2, 0.35 * len(stats.variants) + 1.5)
    slots = max(len(stats.variants), 3)
    axes, parts = _chart((width, 2.4), (0.5, 0.15, 0.5, 0.3), (-0.75, slots - 0.25), (0, 100))
    for n, v in enumerate(stats.variants):
        colour = _FLAG if v.flagged else _ACCENT
        _bar(parts, axes.x(n - 0.3), axes.y(0), axes.x(n + 0.3), axes.y(v.mean), colour)
    _ticks_x(parts, axes, [(float(n), v.variant) for n, v in enumerate(stats.variants)])
    _ticks_y(parts, axes, PERCENT_TICKS)
    if stats.mean is not None:
        y = axes.y(stats.mean)
        parts.append(
            f'<path d="M{axes.left:.2f} {y:.2f}h{axes.width:.2f}" stroke="{_INK}" '
            f'stroke-width="0.8" stroke-dasharray="3 2"/>'
        )
    title = "mean score per variant (dashed: the task's mean)"
    return _finish(parts, axes, title, "variant", "mean score (%)")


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
