"""Task 8.2: the theorem of the change in kinetic energy, for a reconstructed 1-DOF scene."""

from __future__ import annotations

from pathlib import Path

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
from dynagrade.tasks.common import EngineTask, SceneHooks, differing, scene_digest
from dynagrade.tasks.sheet_text import answer_help, assumed_rows
from dynagrade.tasks.t82.scene import (
    COLUMNS,
    EXAMPLE_COLUMNS,
    VARIANTS_DIR,
    load_variant,
    table,
)

ASKED = {
    "v1": ("v1", "velocity of body 1 when it has travelled s", "m/s"),
    "a1": ("a1", "acceleration of body 1 at that moment", "m/s^2"),
}
UNITS = {
    "R2": "cm",
    "R3": "cm",
    "i2": "cm",
    "i3": "cm",
    "alpha": "°",
    "beta": "°",
    "delta": "cm",
    "s": "m",
    "r2": "cm",
    "r3": "cm",
    "R5": "cm",
    "l": "cm",
}


class Task82(EngineTask):
    """The task-type interface of 8.2 (see ``dynagrade.tasks.registry.TaskType``); a scene is
    the variant file's path (the row and the reconstruction are read from it)."""

    id = "8.2"

    def validate(self, path: Path) -> None:
        """A variant file must load and have its row in Table 1."""
        variant = load_variant(path)
        rows = table(path.parent if (path.parent / "table.yaml").exists() else self.directory)
        if variant.variant not in rows:
            raise ValueError(f"{path}: variant {variant.variant!r} has no row in Table 1")

    def answer_key(self, scene: Path) -> AnswerKey:  # type: ignore[override]
        """Solve by the energy theorem; record what named mistakes give."""
        from dynagrade.tasks.t82.solver import solve

        variant = load_variant(scene)
        result = solve(scene, "energy")
        answers: dict[str, Answer] = {}
        for name, value in (("v1", result.v1), ("a1", result.a1)):
            symbol, _, unit = ASKED[name]
            tol = variant.tolerance.get(name, Tolerance())
            answers[name] = QuantityAnswer(name=name, label=symbol, value=value, unit=unit,
                                           display_unit=unit, tolerance=tol)  # fmt: skip
        return AnswerKey(
            task=self.id, variant=variant.variant, scene_hash=_digest(scene), method="energy theorem",
            answers=answers, mistakes=_mistakes(scene, result),
            steps=(DerivationStep(text=f"A(s) v1²/2 = W(0→s): v1 = {result.v1:.4g} m/s"),
                   DerivationStep(text=f"A a1 + A' v1²/2 = Q − Π' at s: a1 = {result.a1:.4g} m/s²")),
        )  # fmt: skip

    def sheet_data(self, scene: Path) -> SheetData:  # type: ignore[override]
        """Return what the sheet shows."""
        variant = load_variant(scene)
        row = table(scene.parent)[variant.variant]
        data = []
        for name in (*COLUMNS, *EXAMPLE_COLUMNS):  # the worked example's own columns too
            raw = getattr(row, name)
            if raw is None:
                continue
            text = f"{raw} m" if name.startswith("m") else f"{raw} {UNITS.get(name, '')}".strip()
            if name.startswith("m"):
                text = "m" if raw == "1" else f"{raw} m"
            symbol = {"alpha": "α", "beta": "β", "delta": "δ"}.get(name, name)
            data.append(DataRow(symbol=symbol, text=text.replace(" °", "°")))
        assumed, notes = assumed_rows(variant.assumed)
        data += assumed
        return SheetData(
            task=self.id, task_title=self.title, variant=variant.variant, statement=self.statement,
            scheme_title=variant.title, picture=variant.picture, figure_svg=self.figure(scene),
            data=tuple(data), asked=tuple(AskedRow(name=n, symbol=s, meaning=m, unit=u) for n, (s, m, u) in ASKED.items()),
            assumptions=variant.assumptions,
            answer_help=answer_help(self.text.answer_help, self.text.answer_examples, list(ASKED)),
            key_notes=tuple(notes),
        )  # fmt: skip


def _digest(path: Path) -> str:
    return scene_digest(path, table(path.parent)[load_variant(path).variant].model_dump_json())


def _mistakes(path: Path, reference) -> dict[str, dict[str, float]]:  # type: ignore[no-untyped-def]
    from dynagrade.scene.dynamics import energy_theorem
    from dynagrade.tasks.t82.solver import motion

    variant = load_variant(path)
    row = table(path.parent)[variant.variant]
    trials: dict[str, dict] = {"g=10": {"g": 10.0}}
    if row.f is not None:
        trials["friction-forgotten"] = {"overrides": {"f": 0.0}}
    if row.delta is not None:
        trials["rolling-friction-forgotten"] = {"overrides": {"delta": 0.0}}
    out: dict[str, dict[str, float]] = {}
    # The book's method (Example 8.2): a1 = d(v1²)/(2 ds) with the coefficients of T frozen,
    # i.e. the mean v1²/(2s) over the path, not the acceleration at s where A(s) varies.
    _, s = motion(path)
    book = differing({"a1": reference.v1**2 / (2.0 * s)}, {"a1": reference.a1})
    if book:
        out["book-mean-acceleration"] = book
    for name, kw in trials.items():
        try:
            v1, a1 = energy_theorem(*motion(path, **kw))
        except ValueError:
            continue
        diff = differing({"v1": v1, "a1": a1}, {"v1": reference.v1, "a1": reference.a1})
        if diff:
            out[name] = diff
    return out


def _check(path: Path) -> list:  # type: ignore[type-arg]
    from dynagrade.tasks.t82.check import check_file

    return check_file(path)


def _hooks() -> SceneHooks:
    from dynagrade.tasks.t82.solver import _model, values

    return SceneHooks(_model, table, values, _check)


TASK = Task82(VARIANTS_DIR, _hooks())
