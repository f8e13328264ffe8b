"""Task 8.5: free small vibrations of a 1-DOF conservative scene (k, period, amplitude, law).

The scene is drawn at rest (static elongation of its springs); its coordinate ``y`` is the
DOWNWARD deflection of load 1 in m.  The table gives c in N/cm, y0 in cm and ẏ0 in cm/s (the
header's m/s is not what the worked example uses: see ``ydot0_unit_decision`` in table.yaml).
Answers: k (1/s), T (s), the amplitude a (cm) and y(t) in cm with t in s.  A variant file of
an author's own may name its coordinate anything and declare its unit (``coordinate: {unit:
rad, meaning: ...}``): the row's y0, ẏ0, the amplitude and the law ``<name>_t`` are then in it.
"""

from __future__ import annotations

import functools
from pathlib import Path

from dynagrade.expr import parse
from dynagrade.models import (
    Answer,
    AnswerKey,
    AskedRow,
    DataRow,
    DerivationStep,
    ExpressionAnswer,
    QuantityAnswer,
    SheetData,
    Tolerance,
)
from dynagrade.resources import variants_dir
from dynagrade.scene.model import Model, NotEquilibriumError, thread_misalignments
from dynagrade.scene.vibration import (
    UnstableError,
    Vibration,
    law,
    probe_amplitude,
    simulated_frequency,
    small_vibrations,
)
from dynagrade.tasks.common import EngineTask, SceneHooks, by_content, scene_digest
from dynagrade.tasks.sheet_text import answer_help, assumed_rows
from dynagrade.tasks.t81.check import Check
from dynagrade.tasks.t82.scene import Coordinate, Variant, load_variant
from dynagrade.yamlfile import TableRow

VARIANTS_DIR = variants_dir("8.5")
STEP = 1e-4
PERIODS_SAMPLED = 3


class Row(TableRow):
    """One row of Table 4 (``None`` = not given)."""

    variant: int | str
    l: str | None = None  # noqa: E741  (the book's symbol for the rod length)
    ix: str | None = None
    ix_prime: str | None = None
    r4: str | None = None
    m1: str | None = None
    m2: str | None = None
    m345: str | None = None
    m6: str | None = None
    c: str | None = None
    y0: str | None = None
    ydot0: str | None = None


@functools.cache
def table(directory: Path = VARIANTS_DIR) -> dict[str, Row]:
    """Load Table 4 by variant id."""
    from dynagrade.yamlfile import load_rows

    return load_rows(directory / "table.yaml", Row)


def values(
    variant: Variant, row: Row, *, overrides: dict[str, float] | None = None
) -> dict[str, float]:
    """Return every scene parameter in SI: the row (c from N/cm), assumed radii, then i, i'."""
    overrides = overrides or {}
    out: dict[str, float] = {"g": 9.81}
    for name in ("l", "r4", "m1", "m2", "m345", "m6"):
        raw = getattr(row, name)
        if raw is not None:
            out[name] = float(raw)
    if row.c is not None:
        out["c"] = float(row.c) * 100.0  # N/cm -> N/m
    out |= {k: v for k, v in overrides.items() if k not in ("ix", "ix_prime")}
    for name, a in variant.assumed.items():
        if isinstance(a.value, str):
            out[name] = float(parse(a.value, set(out)).evaluate(out))
        else:
            out[name] = float(a.value) * {"cm": 0.01}.get(a.unit, 1.0)
    for name in ("ix", "ix_prime"):
        text = getattr(row, name)
        if text is not None:
            out[name] = overrides.get(name, float(parse(text, set(out)).evaluate(out)))
    return out


def initial(row: Row) -> tuple[float, float]:
    """Return (y0, ẏ0) in the coordinate's unit (the book's: cm, cm/s)."""
    return float(row.y0 or 0), float(row.ydot0 or 0)


def givens(row: Row) -> list[str]:
    """Return the scene parameters the row gives (for the sensitivity check)."""
    return [
        n
        for n in ("l", "r4", "m1", "m2", "m345", "m6", "c", "ix", "ix_prime")
        if getattr(row, n) is not None
    ]


BOOK = Coordinate(unit="cm", meaning="the downward deflection of load 1")
"""The book's coordinate y: what a variant file that declares none has."""


def _build_model(path: Path) -> tuple[Variant, Model]:
    variant = load_variant(path)
    if variant.task != "8.5":
        raise ValueError(f'{path}: task: expected "8.5"')
    if len(variant.scene.coordinates) != 1:
        raise ValueError(f"{path}: scene.coordinates: free vibrations of one coordinate")
    return variant, Model(variant.scene)


_model = by_content(_build_model)  # one model per variant file, whatever folder holds it


def coordinate(variant: Variant) -> tuple[str, Coordinate]:
    """Return the coordinate's name and what it is (the file's declaration, else the book's)."""
    (name,) = variant.scene.coordinates
    return name, variant.coordinate or BOOK


def reduced_units(variant: Variant) -> tuple[str, str]:
    """Return the units of the reduced inertia A and stiffness C for the coordinate."""
    if coordinate(variant)[1].unit in ("rad", "deg"):
        return "kg·m²", "N·m/rad"
    return "kg", "N/m"


def asked_rows(variant: Variant) -> tuple[AskedRow, ...]:
    """Return what the sheet asks for: k, T, the amplitude and the law of the coordinate."""
    name, what = coordinate(variant)
    of = "load 1" if variant.coordinate is None else name
    return (
        AskedRow(name="k", symbol="k", meaning="circular frequency of small vibrations",
                 unit="1/s"),
        AskedRow(name="T", symbol="T", meaning="period", unit="s"),
        AskedRow(name="a", symbol="a", meaning=f"amplitude of {of}", unit=what.unit),
        AskedRow(name=f"{name}_t", symbol=f"{name}(t)",
                 meaning=f"law of motion: {what.meaning} (t in s)", unit=what.unit),
    )  # fmt: skip


def solve(path: Path, *, overrides: dict[str, float] | None = None) -> Vibration:
    """Return the small vibrations of a variant file."""
    variant, model = _model(path)
    vals = values(variant, table(path.parent)[variant.variant], overrides=overrides)
    return small_vibrations(model, {k: v for k, v in vals.items() if k in model.symbols})


def answers(path: Path) -> dict[str, Answer]:
    """Return k, T, a and y(t) of a variant file."""
    variant, _ = _model(path)
    row = table(path.parent)[variant.variant]
    vib = solve(path)
    y0, yd0 = initial(row)
    amplitude, _ = law(vib, y0, yd0)
    tol = variant.tolerance

    def q(name: str, label: str, value: float, unit: str) -> QuantityAnswer:
        return QuantityAnswer(name=name, label=label, value=value, unit=unit, display_unit=unit,
                              tolerance=tol.get(name, Tolerance()))  # fmt: skip

    terms = [f"{c!r}*{f}({vib.k!r}*t)" for c, f in ((y0, "cos"), (yd0 / vib.k, "sin")) if c]
    expr = " + ".join(terms).replace("+ -", "- ") or "0"
    name, what = coordinate(variant)
    return {
        "k": q("k", "k", vib.k, "1/s"),
        "T": q("T", "T", vib.period, "s"),
        "a": q("a", "a", amplitude, what.unit),
        f"{name}_t": ExpressionAnswer(
            name=f"{name}_t",
            label=f"{name}(t)",
            expr=expr,
            variable="t",
            unit=what.unit,
            domain=(0.0, PERIODS_SAMPLED * vib.period),
            tolerance=tol.get(f"{name}_t", Tolerance()),
        ),
    }


class Task85(EngineTask):
    """The task-type interface of 8.5; a scene is the variant file's path."""

    id = "8.5"

    def answer_key(self, scene: Path) -> AnswerKey:  # type: ignore[override]
        """Solve; the mistake model g=10 changes nothing for a spring-gravity system at rest, so
        only unit slips are named (by the grader)."""
        variant, _ = _model(scene)
        vib = solve(scene)
        row = table(scene.parent)[variant.variant]
        inertia, stiffness = reduced_units(variant)
        return AnswerKey(
            task=self.id, variant=variant.variant,
            scene_hash=scene_digest(scene, row.model_dump_json()),
            method="T and Π to second order about the rest position", answers=answers(scene),
            steps=(DerivationStep(text=f"A = {vib.A0:.4g} {inertia}, C = Π''(0) = {vib.C:.4g} {stiffness}: "
                                       f"k = √(C/A) = {vib.k:.4g} 1/s, T = 2π/k = {vib.period:.4g} s"),),
        )  # fmt: skip

    def sheet_data(self, scene: Path) -> SheetData:  # type: ignore[override]
        """Return what the sheet shows."""
        variant, _ = _model(scene)
        row = table(scene.parent)[variant.variant]
        units = {"l": "m", "r4": "m", "m1": "kg", "m2": "kg", "m345": "kg", "m6": "kg", "c": "N/cm",
                 "y0": coordinate(variant)[1].unit, "ydot0": f"{coordinate(variant)[1].unit}/s"}  # fmt: skip
        labels = {"m345": "m3/m4/m5", "ix": "i_x", "ix_prime": "i'_x", "ydot0": "ẏ0"}
        data = [DataRow(symbol=labels.get(n, n), text=f"{getattr(row, n)} {units.get(n, '')}".strip())
                for n in ("l", "ix", "ix_prime", "r4", "m1", "m2", "m345", "m6", "c", "y0", "ydot0")
                if getattr(row, n) is not None]  # fmt: skip
        assumed, notes = assumed_rows(variant.assumed)
        data += assumed
        asked = asked_rows(variant)
        return SheetData(
            task=self.id, task_title=self.title, variant=variant.variant, statement=self.statement,
            scheme_title=variant.title, picture=variant.picture, figure_svg=self.figure(scene),
            data=tuple(data), asked=asked, assumptions=variant.assumptions,
            answer_help=answer_help(self.text.answer_help, self.text.answer_examples,
                                    [a.name for a in asked]),
            key_notes=tuple(notes),
        )  # fmt: skip


def check_file(path: Path) -> list[Check]:
    """At rest, stable, the nonlinear simulation agrees, threads drawn true, givens matter."""
    variant, model = _model(path)
    vid = variant.variant

    def result(name: str, ok: bool, message: str) -> Check:
        return Check(variant=vid, name=name, ok=ok, message=message)

    try:
        base = solve(path)
    except (NotEquilibriumError, UnstableError, ValueError) as exc:
        return [result("stable equilibrium", False, str(exc))]
    inertia, stiffness = reduced_units(variant)
    out = [
        result(
            "stable equilibrium",
            True,
            f"A = {base.A0:.4g} {inertia}, C = {base.C:.4g} {stiffness}, k = {base.k:.4g} 1/s",
        )
    ]
    row = table(path.parent)[vid]
    vals = values(variant, row)
    params = {k: v for k, v in vals.items() if k in model.symbols}
    amplitude = probe_amplitude(model, params, 1e-4)
    k_sim = simulated_frequency(model, params, amplitude)
    gap = abs(k_sim - base.k) / base.k
    out.append(result("simulation agrees", gap < 1e-4,
                      f"nonlinear simulation from {model.scene.coordinates[0]} = {amplitude:.3g}: "
                      f"k = {k_sim:.6g} (relative gap {gap:.1e})"))  # fmt: skip
    skew = thread_misalignments(model, params)
    out.append(
        result(
            "drawing consistent",
            not skew,
            "; ".join(skew) or "every thread runs in its declared direction",
        )
    )
    if int(vid) in (5, 6, 14, 23) if vid.isdigit() else False:
        rigid = any(getattr(c, "kind", "") == "carried" and getattr(c, "body", "") == "6"
                    and getattr(c, "carrier", "") == "4" and getattr(c, "rigid", False)
                    for c in variant.scene.connections)  # fmt: skip
        out.append(
            result(
                "rod 6 fixed to disk 4", rigid, "the statement fixes rod 6 rigidly to disk 4 here"
            )
        )
    for name in givens(row):
        try:
            moved = solve(path, overrides={name: vals[name] * (1 + STEP)})
        except (NotEquilibriumError, UnstableError, ValueError) as exc:
            out.append(result(f"{name} matters", False, f"perturbed {name}: {exc}"))
            continue
        change = abs(moved.k - base.k) / base.k
        if name in variant.cancels:
            out.append(
                result(
                    f"{name} cancels",
                    change < 1e-9,
                    f"{variant.cancels[name]}; change {change:.1e}",
                )
            )
        else:
            out.append(
                result(
                    f"{name} matters",
                    change > 1e-9,
                    f"a relative change {STEP:g} moves k by {change:.1e}",
                )
            )
    return out


TASK = Task85(VARIANTS_DIR, SceneHooks(_model, table, values, check_file))
__all__ = ["TASK", "check_file", "solve"]
