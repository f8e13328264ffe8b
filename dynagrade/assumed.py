"""Which assumed values change an answer: perturb each one and re-solve.

A variant file's ``assumed:`` values are not in the book's table (the figure is lost).  One that
changes an answer is part of the problem the student solves, so the sheet must print it; one that
cancels may stay off.  :func:`sensitivity` finds out mechanically: it scales the value by
:data:`SCALE` (an angle in degrees is turned by :data:`TURN_DEG` instead), solves the perturbed
file and compares every answer with the reference at a tenth of its grading tolerance.

Solving is slow (sympy), so the result is recorded in the variant files as each value's
``changes_answer`` flag; ``tests/test_assumed.py`` re-derives it and checks the files agree.
"""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import yaml

from dynagrade.grading.compare import compare_expression, within_tolerance
from dynagrade.grading.equations import compare_equations
from dynagrade.models import (
    Answer,
    AnswerKey,
    EquationsAnswer,
    ExpressionAnswer,
    QuantityAnswer,
    Tolerance,
)
from dynagrade.tasks.registry import get_task

SCALE = 1.1
"""A length, mass or ratio is multiplied by this (10 %)."""
TURN_DEG = 5.0
"""An angle (``unit: deg``) is turned by this many degrees."""
TIED_BY_TABLE = "the table says"
"""How a task refuses values that break the row's own relation (``dynagrade.tasks.t84.scene``)."""
FRACTION = 0.1
"""An answer "changes" when it moves by more than this fraction of its grading tolerance."""


def perturbed(value: float | str, unit: str) -> float | str:
    """Return ``value`` changed by 10 % (an angle in degrees by 5°); an expression stays one."""
    if unit == "deg":
        return value + TURN_DEG if not isinstance(value, str) else f"({value}) + {TURN_DEG:g}"
    if isinstance(value, str):
        return f"({value})*11/10"
    return value * SCALE


def _tenth(tol: Tolerance) -> Tolerance:
    if tol.sigfigs is not None:
        # Half a unit of the last figure kept, as a relative bound.
        return Tolerance(rel=FRACTION * 0.5 * 10.0 ** (1 - tol.sigfigs), abs=FRACTION * tol.abs)
    return Tolerance(rel=FRACTION * tol.rel, abs=FRACTION * tol.abs)


def answer_changed(reference: Answer, other: Answer) -> bool:
    """Tell whether ``other`` differs from ``reference`` by more than a tenth of its tolerance."""
    tol = _tenth(reference.tolerance)
    if isinstance(reference, QuantityAnswer):
        assert isinstance(other, QuantityAnswer)
        return not within_tolerance(other.value, reference.value, tol)
    if isinstance(reference, ExpressionAnswer):
        assert isinstance(other, ExpressionAnswer)
        verdict = compare_expression(reference.model_copy(update={"tolerance": tol}), other.expr)
        return verdict.status != "correct"
    assert isinstance(reference, EquationsAnswer) and isinstance(other, EquationsAnswer)
    strict = reference.model_copy(update={"tolerance": tol})
    return compare_equations(strict, "\n".join(other.equations)).status != "correct"


def keys_differ(reference: AnswerKey, other: AnswerKey) -> list[str]:
    """Return the names of the answers that differ (a missing or new answer differs too)."""
    names = sorted(reference.answers.keys() | other.answers.keys())
    return [
        n
        for n in names
        if n not in reference.answers
        or n not in other.answers
        or answer_changed(reference.answers[n], other.answers[n])
    ]


@contextmanager
def _workspace(directory: Path) -> Iterator[Path]:
    """A scratch copy of a task's variant directory (the table and task text beside the files)."""
    with tempfile.TemporaryDirectory(prefix="dynagrade-assumed-") as tmp:
        work = Path(tmp) / directory.name
        shutil.copytree(directory, work)
        yield work


def sensitivity(path: Path) -> dict[str, list[str]]:
    """Return, for each assumed value of a variant file, the answers its perturbation changes.

    A perturbation that makes the variant unsolvable changes every answer (the value matters),
    except one the task refuses because the table ties the value to another assumed one
    (``r2 = r3``): the table prints that relation, so the value is not free (an empty list).
    """
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    assumed = data.get("assumed") or {}
    if not assumed:
        return {}
    task = get_task(str(data["task"]))
    reference = task.answer_key(task.load_file(path))
    out: dict[str, list[str]] = {}
    with _workspace(path.parent) as work:
        for index, (name, entry) in enumerate(assumed.items()):
            changed = dict(data)
            changed["assumed"] = dict(assumed) | {
                name: dict(entry) | {"value": perturbed(entry["value"], entry.get("unit", ""))}
            }
            trial = work / f"{path.stem}-perturbed-{index}.yaml"
            trial.write_text(yaml.safe_dump(changed, allow_unicode=True), encoding="utf-8")
            try:
                other = task.answer_key(task.load_file(trial))
            except ValueError as exc:
                out[name] = [] if TIED_BY_TABLE in str(exc) else [f"unsolvable: {exc}"]
                continue
            out[name] = keys_differ(reference, other)
    return out
