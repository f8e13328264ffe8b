"""Task 8.1: a particle under constant forces, sliding along AB and flying from B to C."""

from __future__ import annotations

from functools import cache
from pathlib import Path

from dynagrade.models import AnswerKey, AskedRow, DataRow, SheetData
from dynagrade.tasks.common import TaskText
from dynagrade.tasks.sheet_text import ASSUMED_NOTE, answer_help
from dynagrade.tasks.t81.scene import PATH, QUANTITIES, Scene


class Task81:
    """The task-type interface of 8.1 (see ``dynagrade.tasks.registry.TaskType``)."""

    id = "8.1"

    def __init__(self, directory: Path | None = None) -> None:
        from dynagrade.tasks.t81.solver import VARIANTS_DIR

        self.directory = directory or VARIANTS_DIR
        self.text = TaskText.load(self.directory)
        self.title, self.statement = self.text.title, self.text.statement
        self.answer_help = self.text.answer_help

    def variant_ids(self) -> list[str]:
        """Return the variants on disk (``vNN.yaml``), in table order, then ``example``.

        Only those names: the folder also holds the task's shared files (``task.yaml``,
        ``schemes.yaml``, ``fresh.yaml``), which are not variants.
        """
        from dynagrade.tasks.common import variant_ids

        return variant_ids(self.directory)

    def path(self, variant: str) -> Path:
        """Return the file of a bundled variant."""
        name = f"v{int(variant):02d}" if variant.isdigit() else variant
        path = self.directory / f"{name}.yaml"
        if not path.is_file():
            raise ValueError(
                f"task 8.1 has no variant {variant!r}; available: {', '.join(self.variant_ids())}"
            )
        return path

    def load(self, variant: str) -> Scene:
        """Return the scene of a bundled variant."""
        return _load(self.path(variant))

    def load_file(self, path: Path) -> Scene:
        """Return the scene of a variant file."""
        from dynagrade.tasks.t81.solver import load_scene

        return load_scene(path, self.directory)

    def answer_key(self, scene: Scene) -> AnswerKey:  # type: ignore[override]
        """Solve the scene exactly and build its key."""
        from dynagrade.tasks.t81.key import answer_key

        return answer_key(scene)

    def figure(self, scene: Scene) -> str:  # type: ignore[override]
        """Draw the scene from its solution."""
        from dynagrade.tasks.t81.figure import draw
        from dynagrade.tasks.t81.solver import solve

        return draw(solve(scene, "closed"))

    def sheet_data(self, scene: Scene) -> SheetData:  # type: ignore[override]
        """Return what the sheet shows: the row, the scheme's values (assumed), what to find.

        The row's OCR corrections go to the key's notes; an unknown the row names without
        asking for it (``P ≠ 0``) is not a given.
        """
        v, s = scene.variant, scene.scheme
        data = tuple(
            DataRow(symbol=QUANTITIES[n].label, text=_shown(raw)) for n, raw in v.given.items()
        ) + tuple(
            DataRow(symbol=QUANTITIES[n].label, text=_shown(raw), note=ASSUMED_NOTE)
            for n, raw in s.fixed.items() if n not in v.given
        ) + tuple(DataRow(symbol="", text=r) for r in v.relations)  # fmt: skip
        unknown = tuple(f"{QUANTITIES[n].label} != 0 is unknown (not asked)" for n in v.nonzero)
        notes = tuple(f"{QUANTITIES[n].label}: {note}" for n, note in v.corrections.items())
        notes += tuple(
            f"{QUANTITIES[n].label} = {raw}: fixed by scheme {s.id} (the figure is lost)"
            for n, raw in s.fixed.items() if n not in v.given
        )  # fmt: skip
        asked = tuple(_asked(n) for n in v.determine)
        return SheetData(
            task=self.id, task_title=self.title, variant=v.variant, statement=self.statement,
            scheme_title=f"Scheme {s.id}: {s.title}", picture=s.picture,
            figure_svg=self.figure(scene), data=data, asked=asked, assumptions=s.assumptions,
            answer_help=answer_help(self.text.answer_help, self.text.answer_examples, v.determine),
            unknown=unknown, key_notes=notes,
        )  # fmt: skip

    def check(self, scene: Scene) -> list:  # type: ignore[override]
        """Run the mechanical checks of the scene."""
        from dynagrade.tasks.t81.check import check_scene

        return check_scene(scene)


@cache
def _load(path: Path) -> Scene:
    from dynagrade.tasks.t81.solver import load_scene

    return load_scene(path)


def _shown(raw: object) -> str:
    return str(raw).replace(" deg", "°")


def _asked(name: str) -> AskedRow:
    if name == PATH:
        return AskedRow(name=name, symbol="y(x)", meaning="equation of the path on BC", unit="m")
    q = QUANTITIES[name]
    return AskedRow(name=name, symbol=q.label, meaning=q.meaning, unit=q.display_unit or "—")


TASK = Task81()
