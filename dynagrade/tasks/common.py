"""Pieces every task type shares: its printed text, its variant files, digests, mistake diffs."""

from __future__ import annotations

import hashlib
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel

R = TypeVar("R", bound=BaseModel)
T = TypeVar("T")


def by_content(build: Callable[..., T], size: int = 64) -> Callable[..., T]:
    """Cache a function of a variant file (and hashable arguments) by the file's bytes, not
    its path.

    The symbolic model of a scene depends on the variant file alone (its numbers are in the
    table beside it), so the many data sets of one variant (``generate --fresh``: one folder
    each) share one model; an edited file is rebuilt.  At most ``size`` entries are kept.
    """
    from collections import OrderedDict

    memo: OrderedDict[tuple[Any, ...], T] = OrderedDict()

    def cached(path: Path, *args: Any) -> T:
        try:
            key = (path.read_bytes(), *args)
        except OSError:
            return build(path, *args)  # the build names the file in its error
        if key in memo:
            memo.move_to_end(key)
            return memo[key]
        value = memo[key] = build(path, *args)
        if len(memo) > size:
            memo.popitem(last=False)
        return value

    return cached


@dataclass(frozen=True)
class TaskText:
    """What a task's ``task.yaml`` prints on every sheet.

    ``answer_examples`` maps an answer name (or a pattern such as ``a*``) to an example line of
    the answer file; a sheet prints the examples of the answers it asks for.
    """

    title: str
    statement: str
    answer_help: str
    answer_examples: dict[str, str]

    @classmethod
    def load(cls, directory: Path) -> TaskText:
        """Read ``directory/task.yaml``; a missing key names the file and the key."""
        path = directory / "task.yaml"
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        try:
            examples = {str(k): str(v) for k, v in data["answer_examples"].items()}
            return cls(data["title"], data["statement"], data["answer_help"], examples)
        except (KeyError, TypeError, AttributeError) as exc:
            raise ValueError(f"{path}: missing key {exc}") from exc


def variant_ids(directory: Path) -> list[str]:
    """Return the variants on disk (``vNN.yaml``) in table order, then ``example`` if present."""
    numbered = sorted(int(p.stem[1:]) for p in directory.glob("v[0-9][0-9].yaml"))
    return [str(n) for n in numbered] + (
        ["example"] if (directory / "example.yaml").is_file() else []
    )


def variant_file(directory: Path, task: str, variant: str) -> Path:
    """Return the file of a bundled variant; the error lists the available ones."""
    path = directory / (f"v{int(variant):02d}.yaml" if variant.isdigit() else f"{variant}.yaml")
    if not path.is_file():
        raise ValueError(
            f"task {task} has no variant {variant!r}; available: {', '.join(variant_ids(directory))}"
        )
    return path


def scene_digest(path: Path, row_json: str) -> str:
    """Hash a variant file together with its table row: what defines its answers."""
    return hashlib.sha256(path.read_bytes() + row_json.encode()).hexdigest()[:16]


def differing(got: dict[str, float], reference: dict[str, float]) -> dict[str, float]:
    """Keep the answers a mistake model changes (equal ones could never name a mistake)."""
    return {k: v for k, v in got.items()
            if k in reference and not math.isclose(v, reference[k], rel_tol=1e-9, abs_tol=1e-12)}  # fmt: skip


@dataclass(frozen=True)
class SceneHooks:
    """The task-specific functions an :class:`EngineTask` is built from.

    ``model(path) -> (variant, model)`` loads and validates a variant file; ``table(dir)`` reads
    the task's table by variant id; ``values(variant, row) -> parameters``; ``check(path)``.
    """

    model: Callable[[Path], tuple[Any, Any]]
    table: Callable[[Path], Mapping[str, Any]]
    values: Callable[..., dict[str, float]]
    check: Callable[[Path], list[Any]]


class EngineTask:
    """The shared half of the scene-engine tasks (8.2, 8.4, 8.5): a scene is a variant file.

    A subclass sets ``id`` and implements ``answer_key`` and ``sheet_data``; loading, figures and
    checks come from its :class:`SceneHooks`.
    """

    id: str

    def __init__(self, directory: Path, hooks: SceneHooks) -> None:
        self.directory = directory
        self.hooks = hooks
        self.text = TaskText.load(directory)
        self.title, self.statement = self.text.title, self.text.statement
        self.answer_help = self.text.answer_help

    def variant_ids(self) -> list[str]:
        """Return the reconstructed variants on disk, in table order."""
        return variant_ids(self.directory)

    def validate(self, path: Path) -> None:
        """Raise ValueError (naming the file and field) unless the variant file loads."""
        self.hooks.model(path)

    def load(self, variant: str) -> Path:
        """Return the file of a bundled variant, validated."""
        path = variant_file(self.directory, self.id, variant)
        self.validate(path)
        return path

    def load_file(self, path: Path) -> Path:
        """Validate an instructor's variant file (its row comes from the table beside it)."""
        self.validate(path)
        return path

    def scene_values(self, path: Path) -> tuple[Any, dict[str, float]]:
        """Return the model and the parameter values of a variant file."""
        variant, model = self.hooks.model(path)
        return model, self.hooks.values(variant, self.hooks.table(path.parent)[variant.variant])

    def figure(self, scene: Path) -> str:
        """Draw the reconstructed scene in its drawn (initial or rest) configuration; the
        variant's title and picture name its points and say what a body looks like."""
        from dynagrade.scene.figure import draw

        variant, _ = self.hooks.model(scene)
        model, vals = self.scene_values(scene)
        return draw(model, {k: v for k, v in vals.items() if k in model.symbols},
                    text=f"{variant.title}. {variant.picture}")  # fmt: skip

    def check(self, scene: Path) -> list[Any]:
        """Run the task's mechanical checks on a variant file."""
        return self.hooks.check(scene)


def resolve(
    pending: Mapping[str, str | float],
    known: Mapping[str, float],
    units: Mapping[str, str],
    where: str,
) -> dict[str, float]:
    """Return values that may refer to each other (assumed radii, the row's relations) in SI.

    A number is taken in its unit (``cm`` → m); an expression is evaluated once every name it
    uses is known, so the order of the data does not matter; a circle is an error.
    """
    from dynagrade.expr import parse

    out: dict[str, float] = dict(known)
    left = dict(pending)
    while left:
        ready = {}
        for name, raw in left.items():
            if not isinstance(raw, str):
                ready[name] = float(raw) * {"cm": 0.01}.get(units.get(name, ""), 1.0)
                continue
            expr = parse(raw, set(out) | set(left))
            if expr.variables <= set(out):
                ready[name] = float(expr.evaluate(out))
        if not ready:
            raise ValueError(f"{where}: values refer to each other in a circle: {sorted(left)}")
        out |= ready
        left = {k: v for k, v in left.items() if k not in ready}
    return {k: v for k, v in out.items() if k in pending}


def load_record(path: Path, record: type[R]) -> R:
    """Read a YAML file into a record; an error names the file, the line and the field."""
    from dynagrade.yamlfile import load

    return load(path, record)
