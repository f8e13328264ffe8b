"""Task 8.4: the general equation of dynamics; accelerations of the weights, thread tensions."""

from __future__ import annotations

from pathlib import Path

from dynagrade.algebra import SolveError
from dynagrade.models import (
    Answer,
    AnswerKey,
    AskedRow,
    DataRow,
    DerivationStep,
    QuantityAnswer,
    SheetData,
    Tolerance,
)
from dynagrade.scene.model import Model, thread_misalignments
from dynagrade.tasks.common import EngineTask, SceneHooks, by_content, differing, scene_digest
from dynagrade.tasks.sheet_text import answer_help, assumed_rows
from dynagrade.tasks.t81.check import Check
from dynagrade.tasks.t82.scene import Variant, load_variant
from dynagrade.tasks.t84.scene import VARIANTS_DIR, givens, table, values
from dynagrade.tasks.t84.solver import COORDINATE, Analysis, analyse

STEP = 1e-4


def _build_model(path: Path) -> tuple[Variant, Model]:
    variant = load_variant(path)
    if variant.task != "8.4":
        raise ValueError(f'{path}: task: expected "8.4"')
    if variant.scene.coordinates != (COORDINATE,):
        raise ValueError(f"{path}: scene.coordinates must be [{COORDINATE}]")
    return variant, Model(variant.scene)


_model = by_content(_build_model)  # one model per variant file, whatever folder holds it


def solve(
    path: Path, *, overrides: dict[str, float] | None = None, g: float | None = None
) -> Analysis:
    """Analyse a variant file at the start of the motion."""
    variant, model = _model(path)
    row = table(path.parent)[variant.variant]
    vals = values(variant, row, **({"g": g} if g is not None else {}), overrides=overrides)
    return analyse(model, vals, where=f"task 8.4, variant {variant.variant}")


def answers_of(result: Analysis) -> dict[str, tuple[float, str]]:
    """Return answer name -> (value, unit): accelerations a<k> in m/s², tensions in G."""
    out = {f"a{k}": (v, "m/s^2") for k, v in result.accelerations.items()}
    out |= {name: (v, "G") for name, v in result.tensions.items()}
    return out


class Task84(EngineTask):
    """The task-type interface of 8.4; a scene is the variant file's path."""

    id = "8.4"

    def answer_key(self, scene: Path) -> AnswerKey:  # type: ignore[override]
        """Solve and record the named mistakes."""
        variant, _ = _model(scene)
        result = solve(scene)
        answers: dict[str, Answer] = {
            name: QuantityAnswer(name=name, label=name, value=v, unit=u, display_unit=u,
                                 tolerance=variant.tolerance.get(name, Tolerance()))
            for name, (v, u) in answers_of(result).items()
        }  # fmt: skip
        return AnswerKey(
            task=self.id, variant=variant.variant, scene_hash=_digest(scene),
            method="general equation of dynamics", answers=answers,
            mistakes=_mistakes(scene, answers_of(result)),
            steps=(DerivationStep(text=f"true motion: q {'increases' if result.direction > 0 else 'decreases'}; "
                                       f"A q'' = Q − Π' gives |q''| = {abs(result.qdd):.4g} m/s²"),),
        )  # fmt: skip

    def sheet_data(self, scene: Path) -> SheetData:  # type: ignore[override]
        """Return what the sheet shows."""
        variant, _ = _model(scene)
        row = table(scene.parent)[variant.variant]
        data = [DataRow(symbol=f"G{k}", text="G" if getattr(row, f"G{k}") == "1" else f"{getattr(row, f'G{k}')} G")
                for k in "1234" if getattr(row, f"G{k}") is not None]  # fmt: skip
        for col, label in (
            ("R_over_r", "R/r"),
            ("i2x", "i2x"),
            ("i3x", "i3x"),
            ("f", "f"),
            ("supplementary", ""),  # relations between radii, printed as they are
        ):
            if getattr(row, col) is not None:
                data.append(DataRow(symbol=label, text=str(getattr(row, col))))
        if row.P is not None:
            data.append(DataRow(symbol="P", text=f"{row.P} G"))
        assumed, notes = assumed_rows(variant.assumed)
        data += assumed
        result = solve(scene)
        asked = tuple(
            AskedRow(name=n, symbol=n, meaning=("acceleration of weight " + n[1:]) if n.startswith("a")
                     else f"tension of thread {n[2:]}", unit=u)
            for n, (_, u) in answers_of(result).items()
        )  # fmt: skip
        return SheetData(
            task=self.id, task_title=self.title, variant=variant.variant, statement=self.statement,
            scheme_title=variant.title, picture=variant.picture, figure_svg=self.figure(scene),
            data=tuple(data), asked=asked, assumptions=variant.assumptions,
            answer_help=answer_help(self.text.answer_help, self.text.answer_examples,
                                    [a.name for a in asked]),
            key_notes=tuple(notes),
        )  # fmt: skip


def check_file(path: Path) -> list[Check]:
    """Moves (or is reported at rest), tensions by two cuts agree, threads taut, givens matter."""
    variant, model = _model(path)
    vid = variant.variant

    def result(name: str, ok: bool, message: str) -> Check:
        return Check(variant=vid, name=name, ok=ok, message=message)

    try:
        base = solve(path)
    except (SolveError, ValueError) as exc:
        return [result("moves", False, str(exc))]
    out = [
        result(
            "moves",
            True,
            f"q {'increases' if base.direction > 0 else 'decreases'}, |q''| = {abs(base.qdd):.4g} m/s²",
        )
    ]
    worst = max((abs(base.tensions[k] - base.tensions_rest[k]) for k in base.tensions), default=0.0)
    out.append(
        result("tensions agree", worst < 1e-9, f"weight alone vs rest of the system: {worst:.1e} G")
    )
    slack = {k: v for k, v in base.tensions.items() if v <= 0}
    out.append(
        result(
            "threads taut",
            not slack,
            f"tensions {', '.join(f'{k} = {v:.3g} G' for k, v in base.tensions.items())}",
        )
    )
    row = table(path.parent)[vid]
    skew = thread_misalignments(model, values(variant, row))
    out.append(result("drawing consistent", not skew,
                      "; ".join(skew) or "every thread runs in its declared direction"))  # fmt: skip
    resisted = any(f.kind in ("friction", "brake") for f in variant.scene.forces)
    out.append(result("friction as stated", resisted == (row.f is not None),
                      f"f {'given' if row.f else 'not given'}; friction {'modelled' if resisted else 'absent'}"))  # fmt: skip
    ref = answers_of(base)
    vals = values(variant, row)
    for name in givens(row):
        try:
            moved = answers_of(solve(path, overrides={name: vals[name] * (1 + STEP)}))
        except (SolveError, ValueError) as exc:
            out.append(result(f"{name} matters", False, f"perturbed {name}: {exc}"))
            continue
        change = max(abs(moved[k][0] - v) / max(abs(v), 1e-12) for k, (v, _) in ref.items())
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
                    f"a relative change {STEP:g} moves the answers by {change:.1e}",
                )
            )
    return out


def _digest(path: Path) -> str:
    variant, _ = _model(path)
    return scene_digest(path, table(path.parent)[variant.variant].model_dump_json())


def _mistakes(path: Path, reference: dict[str, tuple[float, str]]) -> dict[str, dict[str, float]]:
    variant, _ = _model(path)
    row = table(path.parent)[variant.variant]
    trials: dict[str, dict] = {"g=10": {"g": 10.0}}
    if row.f is not None:
        trials["friction-forgotten"] = {"overrides": {"f": 0.0}}
    out: dict[str, dict[str, float]] = {}
    for name, kw in trials.items():
        try:
            got = answers_of(solve(path, **kw))
        except (SolveError, ValueError):
            continue
        diff = differing(
            {k: v for k, (v, _) in got.items()}, {k: v for k, (v, _) in reference.items()}
        )
        if diff:
            out[name] = diff
    return out


TASK = Task84(VARIANTS_DIR, SceneHooks(_model, table, values, check_file))
