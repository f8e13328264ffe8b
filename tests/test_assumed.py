"""Assumed values: the files' ``changes_answer`` flags agree with a fresh perturbation sweep.

The full sweep solves every variant once per assumed value (minutes): it is ``slow``; a sample
(``-k sample``) runs in CI, and the default run checks the machinery on small records and on two
quick variants (one value that changes the answer, one that cancels).
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from dynagrade.assumed import answer_changed, keys_differ, perturbed, sensitivity
from dynagrade.models import (
    AnswerKey,
    EquationsAnswer,
    ExpressionAnswer,
    QuantityAnswer,
    Tolerance,
)
from dynagrade.tasks.registry import VARIANTS_ROOT, get_task

FAST = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml: every xdist worker collects this
FILES = sorted(
    p
    for p in VARIANTS_ROOT.glob("8.*/*.yaml")
    if (yaml.load(p.read_text(encoding="utf-8"), Loader=FAST) or {}).get("assumed")
)
SAMPLE = ("8.2/v28", "8.4/v04", "8.6/v06")
"""A changed acceleration, values tied by the table's r2 = r3, equations of motion."""


def flags(path: Path) -> dict[str, bool]:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    return {name: entry["changes_answer"] for name, entry in data["assumed"].items()}


def test_there_are_assumed_values_everywhere_but_81() -> None:
    tasks = {p.parent.name for p in FILES}
    assert tasks == {"8.2", "8.3", "8.4", "8.5", "8.6"}
    assert sum(len(flags(p)) for p in FILES) > 150


@pytest.mark.parametrize(
    ("value", "unit", "expected"),
    [
        (10, "cm", 11.0),
        (2.5, "", 2.75),
        (30, "deg", 35.0),
        ("4*R2", "m", "(4*R2)*11/10"),
        ("90 - beta", "deg", "(90 - beta) + 5"),
    ],
)
def test_perturbation(value: float | str, unit: str, expected: float | str) -> None:
    got = perturbed(value, unit)
    assert got == pytest.approx(expected) if isinstance(expected, float) else got == expected


def quantity(value: float, rel: float = 0.01) -> QuantityAnswer:
    return QuantityAnswer(name="v1", label="v1", value=value, unit="m/s", display_unit="m/s",
                          tolerance=Tolerance(rel=rel))  # fmt: skip


@pytest.mark.parametrize(
    ("other", "changed"),
    [(1.0, False), (1.0009, False), (1.0011, True), (0.998, True), (1.5, True)],
)
def test_a_quantity_changes_beyond_a_tenth_of_its_tolerance(other: float, changed: bool) -> None:
    assert answer_changed(quantity(1.0), quantity(other)) is changed


def test_expressions_and_equations_are_compared_as_graded() -> None:
    def law(expr: str) -> ExpressionAnswer:
        return ExpressionAnswer(name="y_t", label="y(t)", expr=expr, variable="t", unit="cm",
                                domain=(0.0, 1.0))  # fmt: skip

    assert not answer_changed(law("0.2*cos(27.1*t)"), law("0.2*cos(27.1*t + 0)"))
    assert answer_changed(law("0.2*cos(27.1*t)"), law("0.2*cos(27.4*t)"))

    def eqs(*equations: str) -> EquationsAnswer:
        return EquationsAnswer(name="equations", label="equations", equations=equations,
                               coordinates=("x",), parameters={"m": (1.0, 2.0), "g": (9.81, 9.81)},
                               state_ranges={"x": (0.0, 1.0), "x'": (0.0, 1.0)})  # fmt: skip

    assert not answer_changed(eqs("3*m*x'' = m*g"), eqs("6*m*x'' = 2*m*g"))
    assert answer_changed(eqs("3*m*x'' = m*g"), eqs("3.3*m*x'' = m*g"))


def test_a_missing_answer_differs() -> None:
    key = AnswerKey(
        task="8.2", variant="1", scene_hash="x", method="m", answers={"v1": quantity(1)}
    )
    other = key.model_copy(update={"answers": {}})
    assert keys_differ(key, other) == ["v1"]
    assert keys_differ(key, key) == []


@pytest.mark.parametrize(("name", "changes"), [("8.3/v12", True), ("8.5/v11", False)])
def test_quick_variants_agree_with_their_flags(name: str, changes: bool) -> None:
    path = VARIANTS_ROOT / f"{name}.yaml"
    found = sensitivity(path)
    assert {n: bool(c) for n, c in found.items()} == flags(path)
    assert any(flags(path).values()) is changes


def test_a_flag_is_required(tmp_path: Path) -> None:
    directory = tmp_path / "8.3"
    shutil.copytree(VARIANTS_ROOT / "8.3", directory)
    path = directory / "v12.yaml"
    path.write_text(path.read_text(encoding="utf-8").replace(", changes_answer: true", ""),
                    encoding="utf-8")  # fmt: skip
    with pytest.raises(ValueError, match="changes_answer"):
        get_task("8.3").load_file(path)


def _agree(path: Path) -> None:
    found = sensitivity(path)
    derived = {n: bool(c) for n, c in found.items()}
    assert derived == flags(path), {n: found[n] for n in derived if derived[n] != flags(path)[n]}


@pytest.mark.slow
@pytest.mark.parametrize("name", SAMPLE)
def test_flags_agree_sample(name: str) -> None:
    _agree(VARIANTS_ROOT / f"{name}.yaml")


@pytest.mark.slow
@pytest.mark.parametrize("path", FILES, ids=[f"{p.parent.name}/{p.stem}" for p in FILES])
def test_flags_agree(path: Path) -> None:
    _agree(path)
