"""The tasks dynagrade knows, behind one small interface that the pipeline and the CLI use."""

from __future__ import annotations

from pathlib import Path
from typing import Protocol

from dynagrade.models import AnswerKey, SheetData
from dynagrade.resources import variants_dir

VARIANTS_ROOT = variants_dir()


class CheckResult(Protocol):
    """One check of one variant (see ``dynagrade.tasks.t81.check.Check``)."""

    variant: str
    name: str
    ok: bool
    message: str


class TaskType(Protocol):
    """What every task of section 8 provides."""

    id: str
    title: str

    def variant_ids(self) -> list[str]:
        """Return the variants on disk, in table order (``example`` last)."""
        ...

    def load(self, variant: str) -> object:
        """Return the scene of a bundled variant."""
        ...

    def load_file(self, path: Path) -> object:
        """Return the scene of a variant file (an instructor's own)."""
        ...

    def answer_key(self, scene: object) -> AnswerKey:
        """Solve the scene."""
        ...

    def figure(self, scene: object) -> str:
        """Draw the scene as SVG."""
        ...

    def sheet_data(self, scene: object) -> SheetData:
        """Return what a sheet shows for the scene."""
        ...

    def check(self, scene: object) -> list[CheckResult]:
        """Run the mechanical checks of the scene."""
        ...


def tasks() -> dict[str, TaskType]:
    """Return the registered task types by id."""
    from dynagrade.tasks.t81 import TASK as T81
    from dynagrade.tasks.t82 import TASK as T82
    from dynagrade.tasks.t83 import TASK as T83
    from dynagrade.tasks.t84 import TASK as T84
    from dynagrade.tasks.t85 import TASK as T85
    from dynagrade.tasks.t86 import TASK as T86

    registered: list[TaskType] = [T81, T82, T83, T84, T85, T86]  # type: ignore[list-item]  # own scenes
    return {t.id: t for t in registered}


def get_task(task_id: str) -> TaskType:
    """Return a task type; the error lists the known ones."""
    known = tasks()
    if task_id not in known:
        raise ValueError(f"unknown task {task_id!r}; available: {', '.join(sorted(known))}")
    return known[task_id]


def task_of_file(path: Path) -> TaskType:
    """Return the task type a variant file declares (its ``task`` field)."""
    import yaml

    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the variant file: {exc}") from exc
    if not isinstance(data, dict) or "task" not in data:
        raise ValueError(f'{path}: field task: missing (expected e.g. task: "8.1")')
    return get_task(str(data["task"]))
