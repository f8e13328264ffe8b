"""One HTML page with every bundled figure of every task, for review by eye.

The book's figures are lost; an instructor who owns the printed book compares each drawing with
it and corrects the variant file.  Each figure is shown with its task, variant, title and the
scene's picture (what the drawing should show, in words), all taken from the task's own
:meth:`~dynagrade.tasks.registry.TaskType.sheet_data`, so the gallery shows exactly what a
sheet would.  A variant whose figure cannot be drawn is shown with the error, never skipped.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from dynagrade.manifest import write_atomic
from dynagrade.sheets import COURSE, environment

if TYPE_CHECKING:
    from dynagrade.tasks.registry import CachedTask

PAGE = "gallery.html"
TEMPLATE = "gallery.html.j2"


@dataclass(frozen=True)
class Entry:
    """One variant's figure, or the reason it could not be drawn (``svg`` is then empty)."""

    task: str
    variant: str
    title: str
    picture: str
    svg: str
    schematic: bool = False  # the figure says it is not to scale
    error: str = ""


@dataclass(frozen=True)
class TaskSection:
    """The figures of one task, in table order."""

    task: str
    title: str
    entries: tuple[Entry, ...]


def _entry(task: CachedTask, variant: str) -> Entry:
    try:
        data = task.sheet_data(task.load(variant))
    except Exception as exc:  # any failure is shown on the page and in the exit code, not hidden
        return Entry(task.id, variant, "", "", "", error=f"{type(exc).__name__}: {exc}")
    schematic = 'data-scale="schematic"' in data.figure_svg
    return Entry(
        data.task, data.variant, data.scheme_title, data.picture, data.figure_svg, schematic
    )


def collect(
    selection: Mapping[str, Sequence[str] | None] | None = None,
    progress: Callable[[str], None] | None = None,
) -> tuple[TaskSection, ...]:
    """Return the figures of the selected tasks and variants (None: every task, every variant).

    ``selection`` maps a task id to its variants (None: all of them); an unknown task or
    variant is a ValueError naming it and what is available.
    """
    from dynagrade.tasks.registry import get_task, tasks

    chosen = selection if selection is not None else dict.fromkeys(tasks())
    sections = []
    for task_id, wanted in chosen.items():
        task = get_task(task_id)
        ids = task.variant_ids()
        unknown = [v for v in wanted or () if v not in ids]
        if unknown:
            raise ValueError(
                f"task {task_id} has no variant {unknown[0]!r}; available: {', '.join(ids)}"
            )
        entries = []
        for variant in wanted or ids:
            if progress:
                progress(f"{task_id} {variant}")
            entries.append(_entry(task, variant))
        sections.append(TaskSection(task_id, task.title, tuple(entries)))
    return tuple(sections)


def render(sections: Sequence[TaskSection]) -> str:
    """Return the gallery page (HTML; the figures' SVG inlined as trusted markup)."""
    template = environment().get_template(TEMPLATE)
    return template.render(
        course=COURSE,
        sections=sections,
        count=sum(len(s.entries) for s in sections),
        failed=[e for s in sections for e in s.entries if e.error],
    )


def write_gallery(
    out: Path,
    selection: Mapping[str, Sequence[str] | None] | None = None,
    progress: Callable[[str], None] | None = None,
) -> tuple[Path, tuple[TaskSection, ...]]:
    """Write ``out/gallery.html`` atomically; return its path and what it shows."""
    sections = collect(selection, progress)
    path = out / PAGE
    write_atomic(path, render(sections))
    return path, sections
