"""Task 8.6: Lagrange's equations of the second kind for a two-degree-of-freedom scene.

Answers: the two differential equations of motion, symbolic in the table's letters (m, r, g,
P, M, f, b …) and graded through the accelerations they imply; and, where the equations are
linear with constant coefficients, the laws q1(t), q2(t) from the table's initial conditions.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from dynagrade.expr import matrix_text
from dynagrade.models import AnswerKey, AskedRow, DataRow, DerivationStep, SheetData
from dynagrade.tasks.common import EngineTask, SceneHooks, scene_digest
from dynagrade.tasks.sheet_text import answer_help, assumed_rows
from dynagrade.tasks.t86.check import check_file
from dynagrade.tasks.t86.scene import INITIAL_NAMES, VARIANTS_DIR, Row, model_of, table
from dynagrade.tasks.t86.solver import answers, solve

SYMBOL_OF = {"xi": "ξ", "phi": "φ", "phi1": "φ1", "phi2": "φ2"}


def _values(variant: Any, row: Row) -> dict[str, float]:
    """Not used: :meth:`Task86.scene_values` needs the file (its check values and row)."""
    raise NotImplementedError("8.6 scene values come from Task86.scene_values")


class Task86(EngineTask):
    """The task-type interface of 8.6; a scene is the variant file's path."""

    id = "8.6"

    def scene_values(self, path: Path) -> tuple[Any, dict[str, float]]:
        """Return the model and every parameter's number at the check values (for drawing)."""
        from dynagrade.tasks.t86.check import _numbers_by_name

        _, model = model_of(path)
        return model, _numbers_by_name(path, solve(path))

    def answer_key(self, scene: Path) -> AnswerKey:  # type: ignore[override]
        """Form the equations (and laws) of a variant file."""
        sol = solve(scene)
        steps = [DerivationStep(text=f"A = {matrix_text(sol.eom.mass)}"),
                 DerivationStep(text=f"A q'' = {matrix_text(sol.eom.rhs)}")]  # fmt: skip
        if sol.laws is None:
            steps.append(DerivationStep(text=f"no closed-form laws: {sol.why_no_laws}"))
        return AnswerKey(
            task=self.id, variant=sol.variant.variant,
            scene_hash=scene_digest(scene, sol.row.model_dump_json()),
            method="Lagrange's equations of the second kind", answers=answers(scene),
            steps=tuple(steps),
        )  # fmt: skip

    def sheet_data(self, scene: Path) -> SheetData:  # type: ignore[override]
        """Return what the sheet shows: the row, the coordinates, assumptions, what to find.

        Symbols are the table's (φ1, ξ̇0); the names a student types for them (``phi1``,
        ``xidot0``) are given where the sheet asks for laws.
        """
        sol = solve(scene)
        row, variant = sol.row, sol.variant
        data = []
        for n in ("m1", "m2", "m3", "m4", "m5", "m6", "m7"):
            cell = getattr(row, n)
            if cell is not None:
                data.append(DataRow(symbol=n, text=f"{cell}m" if cell != "1" else "m"))
        for n in ("i2y", "i3y"):
            if getattr(row, n) is not None:
                data.append(DataRow(symbol=n, text=getattr(row, n)))
        for n, label in (("P", "Constant forces"), ("M", "Couples")):
            if getattr(row, n):
                data.append(DataRow(symbol="", text=f"{label}: {', '.join(getattr(row, n))}"))
        if row.f == "0":
            data.append(DataRow(symbol="", text="No sliding friction (the table gives none)."))
        elif row.f is not None:
            data.append(DataRow(symbol="", text=f"Coefficient of sliding friction: {row.f}"))
        if row.b == "0":
            data.append(DataRow(symbol="", text="No viscous resistance (the table gives none)."))
        elif row.b is not None:
            data.append(DataRow(symbol="", text=f"Viscous resistance R = −{row.b} v "
                                "(v relative to body 2)"))  # fmt: skip
        q1, q2 = row.coordinates()
        data.append(
            DataRow(symbol="", text=f"Generalized coordinates: q1 = {row.q1}, q2 = {row.q2}")
        )
        (a, b), (c, d) = ((_table_letter(x) for x in pair) for pair in row.initial())
        data.append(DataRow(symbol="", text=f"Initial conditions: {row.q1}(0) = {a}, "
                            f"{row.q2}(0) = {b}, {_dot(row.q1)}(0) = {c}, {_dot(row.q2)}(0) = {d}"))  # fmt: skip
        for name, meaning in variant.letters.items():
            data.append(DataRow(symbol="", text=f"{name}: {meaning}"))
        assumed, notes = assumed_rows(variant.assumed)
        data += assumed
        assumptions = list(variant.assumptions)
        if sol.direction is not None:
            assumptions.append("Friction: write it for the sense of sliding at the start (the "
                               "equations hold while that sense lasts).")  # fmt: skip
        asked = [AskedRow(name="equations", symbol="Equations of motion",
                          meaning=f"the differential equations in {row.q1}, {row.q2}",
                          unit="")]  # fmt: skip
        help_text = self.text.answer_help
        if sol.laws is not None:
            for q, shown in ((q1, row.q1), (q2, row.q2)):
                asked.append(AskedRow(name=f"{q}_t", symbol=f"{shown}(t)",
                                      meaning="the law of motion, t in s",
                                      unit="rad" if q.startswith("phi") else "m"))  # fmt: skip
            typed = [f"`{x}` for {_table_letter(x)}" for pair in row.initial() for x in pair
                     if x != "0" and _table_letter(x) != x]  # fmt: skip
            if typed:
                help_text += " Type the initial values as " + ", ".join(typed) + "."
        else:
            assumptions.append(f"The equations do not integrate in closed form ({sol.why_no_laws}): "
                               "only the equations are graded.")  # fmt: skip
        names = [a.name for a in asked]
        return SheetData(
            task=self.id, task_title=self.title, variant=variant.variant, statement=self.statement,
            scheme_title=variant.title, picture=variant.picture, figure_svg=self.figure(scene),
            data=tuple(data), asked=tuple(asked), assumptions=tuple(assumptions),
            answer_help=answer_help(help_text, self.text.answer_examples, names, q1=q1, q2=q2),
            key_notes=tuple(notes),
        )  # fmt: skip


def _table_letter(typed: str) -> str:
    """Return the table's symbol of an initial value's typed letter (``xidot0`` → ``ξ̇0``)."""
    return {v: k for k, v in INITIAL_NAMES.items()}.get(typed, typed)


def _dot(symbol: str) -> str:
    """Put a dot over a coordinate's letter: ``x1`` → ``ẋ1``, ``φ`` → ``φ̇``."""
    return symbol[0] + "\u0307" + symbol[1:]


TASK = Task86(VARIANTS_DIR, SceneHooks(model_of, table, _values, check_file))
__all__ = ["TASK", "check_file", "solve"]
