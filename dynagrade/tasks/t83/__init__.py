"""Task 8.3: the principle of virtual work for a mechanism in equilibrium (one unknown).

A variant file reconstructs the mechanism (the figures are lost) in a definite configuration,
drawn at q = 0; the table row gives the numbers (lengths in cm, Q and P in N, M in N·m, c in
N/cm, h in cm) and what to determine: P, M, Q, c or h (in an author's own row any parameter,
with ``determine_unit``; other givens as ``quantities`` with units).  The answer solves δA = 0
at q = 0 (:func:`dynagrade.scene.statics.solve_equilibrium`); the second method is the work of
the active forces over q = ±ε from the positions alone
(:func:`~dynagrade.scene.statics.finite_difference_work`).

Sign conventions: P, M, Q act in the sense the scene draws them and the answer is their
magnitude (it must come out positive); h is the magnitude of the spring's deflection, as the
compression (``static_extension: -h``) or extension (``static_extension: h``) that the scene states.
"""

from __future__ import annotations

import functools
import math
import re
from pathlib import Path
from typing import Any, Literal

import sympy as sp
from pydantic import Field

from dynagrade.constants import g as G_SI
from dynagrade.expr import parse
from dynagrade.models import (
    Answer,
    AnswerKey,
    AskedRow,
    DataRow,
    DerivationStep,
    QuantityAnswer,
    Record,
    SheetData,
    Tolerance,
)
from dynagrade.resources import variants_dir
from dynagrade.scene.connections import CrankSlider
from dynagrade.scene.expressions import value
from dynagrade.scene.forces import Spring
from dynagrade.scene.statics import (
    DrawnModel,
    Equilibrium,
    Pin,
    StaticScene,
    StaticsError,
    finite_difference_work,
    kinematic_parameters,
    solve_equilibrium,
)
from dynagrade.tasks.common import (
    EngineTask,
    SceneHooks,
    differing,
    load_record,
    resolve,
    scene_digest,
)
from dynagrade.tasks.sheet_text import ASSUMED_NOTE, answer_help, assumed_rows
from dynagrade.tasks.t81.check import Check
from dynagrade.tasks.t82.scene import Assumed
from dynagrade.yamlfile import TableRow

VARIANTS_DIR = variants_dir("8.3")
STEP = 1e-4
"""Relative perturbation of a given in the "every given matters" check."""
CENTRAL_TOL = 1e-7
"""Largest |δA| / Σ|δA_i| of the finite-difference check (round-off is ~1e-9)."""
TEXTBOOK_OPS = 400
"""Larger expressions are printed as they are (simplify's time grows fast with size)."""
ORDER_MIN = 1.9
"""Smallest order p of the one-sided works A(±ε) ~ ε^p (2 in equilibrium, 1 out of it)."""
FORCES = ("Q", "P", "M", "c", "h")
UNITS = {"Q": "N", "P": "N", "M": "N*m", "c": "N/cm", "h": "cm"}
TO_SI = {"Q": 1.0, "P": 1.0, "M": 1.0, "c": 100.0, "h": 0.01}
"""Factor from the table's unit to SI (c: N/cm -> N/m, h: cm -> m)."""


class Row(TableRow):
    """One row of Table 2 (``None`` = not given); lengths in cm, ``angles`` in degrees."""

    variant: int | str
    dimensions: dict[str, str] = Field(default_factory=dict)
    relations: dict[str, str] = Field(default_factory=dict)
    angles: dict[str, str] = Field(default_factory=dict)
    Q: str | None = None
    P: str | None = None
    M: str | None = None
    c: str | None = None
    h: str | None = None
    quantities: dict[str, str] = Field(default_factory=dict)
    """Other givens by name, each a number and its unit (``"1.5 kN"``, ``"40 N/cm"``): an
    author's own problem is not bound to the table's columns."""
    determine: str
    """The unknown: a column (P, M, Q, c, h) or any parameter of the scene."""
    determine_unit: str | None = None
    """The unit the answer is asked in (``"N"``, ``"kN"``, ``"N*m"``, ``"N/cm"``, ``"mm"`` ...);
    the table's unit for its columns, required for any other unknown."""
    determine_meaning: str | None = None
    """What the unknown is, printed on the sheet (the columns have their own)."""
    vertical: bool
    spring: Literal["compressed", "stretched"] | None = None
    neglect_weight: tuple[str, ...] = ()
    P_is_weight: bool = False


class Variant(Record):
    """A reconstructed 8.3 variant (schema: ``variants/8.3/README.md``)."""

    task: Literal["8.3"]
    variant: str
    title: str
    picture: str
    configuration: tuple[str, ...] = Field(min_length=1)
    """The drawn position (angles, which way things point), printed on the sheet."""
    assumptions: tuple[str, ...]
    reasoning: str
    hand: str
    """The answer by hand: an expression in the parameters giving the unknown in SI."""
    assumed: dict[str, Assumed] = Field(default_factory=dict)
    cancels: dict[str, str] = Field(default_factory=dict, description="given -> why it cancels")
    scene: StaticScene
    tolerance: dict[str, Tolerance] = Field(default_factory=dict)


@functools.cache
def table(directory: Path = VARIANTS_DIR) -> dict[str, Row]:
    """Load Table 2 (and the worked example's row) by variant id."""
    from dynagrade.yamlfile import load_rows

    return load_rows(directory / "table.yaml", Row)


def givens(row: Row) -> list[str]:
    """Return the parameters the row gives: lengths, relation-defined lengths, angles, forces."""
    names = [*row.dimensions, *row.relations, *row.angles]
    return names + [n for n in FORCES if getattr(row, n) is not None] + list(row.quantities)


def unit_of(row: Row) -> str:
    """Return the unit of the unknown as the sheet asks for it."""
    if row.determine_unit is not None:
        return row.determine_unit
    if row.determine in UNITS:
        return UNITS[row.determine]
    raise ValueError(f"variant {row.variant}: determine_unit is needed for the unknown "
                     f"{row.determine!r} (the table's columns P, M, Q, c, h have theirs)")  # fmt: skip


def to_si(unit: str) -> float:
    """Return the factor from ``unit`` to SI (``"N/cm"`` → 100, ``"kN"`` → 1000)."""
    from dynagrade.units import Q_

    return float(Q_(1.0, unit.replace("·", "*")).to_base_units().magnitude)


def _quantity(name: str, text: str, where: str) -> float:
    """Return a given written as a number and a unit (``"1.5 kN"``) in SI."""
    from dynagrade.units import Q_

    try:
        amount: Any = Q_(str(text).replace("·", "*").replace(",", "."))
        return float(amount.to_base_units().magnitude)  # a bare number: a ratio, as it is
    except Exception as exc:  # pint raises many kinds (UndefinedUnitError, TokenError ...)
        raise ValueError(f"{where}: quantities.{name}: {text!r} is not a number with a unit "
                         f"({exc})") from exc  # fmt: skip


def values(
    variant: Variant, row: Row, *, overrides: dict[str, float] | None = None
) -> dict[str, float]:
    """Return every parameter in SI (lengths m, forces N, M N·m, c N/m, h m; angles in degrees):
    the row, then the assumed values and the row's relations, in whatever order they refer to
    each other.  ``overrides`` (SI) replace givens before anything derived from them."""
    overrides = overrides or {}
    where = f"task 8.3, variant {variant.variant}"
    out: dict[str, float] = {"g": G_SI}
    out |= {k: float(v) / 100.0 for k, v in row.dimensions.items()}
    out |= {k: float(v) for k, v in row.angles.items()}
    out |= {n: float(getattr(row, n)) * TO_SI[n] for n in FORCES if getattr(row, n) is not None}
    out |= {n: _quantity(n, text, where) for n, text in row.quantities.items()}
    out |= {k: v for k, v in overrides.items() if k not in row.relations}
    pending: dict[str, str | float] = {n: a.value for n, a in variant.assumed.items()}
    units = {n: a.unit for n, a in variant.assumed.items()}
    pending |= {n: overrides.get(n, text) for n, text in row.relations.items()}
    out |= resolve(pending, out, units, where)
    return out


def _load(path: Path) -> Variant:
    variant = load_record(path, Variant)
    row = table(path.parent).get(variant.variant)
    if row is None:
        raise ValueError(f"{path}: variant {variant.variant!r} has no row in table.yaml")
    params = set(variant.scene.parameters)
    missing = [n for n in [*givens(row), row.determine] if n not in params]
    if missing:
        raise ValueError(f"{path}: scene.parameters must include the row's {', '.join(missing)}")
    if variant.scene.vertical != row.vertical:
        plane = "vertical" if row.vertical else "horizontal"
        raise ValueError(f"{path}: scene.vertical: the statement puts variant {variant.variant} "
                         f"in a {plane} plane")  # fmt: skip
    return variant


@functools.cache
def _variant(path: Path) -> Variant:
    return _load(path)


@functools.lru_cache(maxsize=512)
def _drawn(path: Path, geometry: tuple[tuple[str, float], ...], vertical: bool) -> DrawnModel:
    scene = _variant(path).scene
    if vertical != scene.vertical:
        scene = scene.model_copy(update={"vertical": vertical})
    return DrawnModel(scene, geometry)


def _model_at(path: Path, vals: dict[str, float], vertical: bool | None = None) -> DrawnModel:
    variant = _variant(path)
    names = kinematic_parameters(variant.scene)
    geometry = tuple(sorted((k, v) for k, v in vals.items() if k in names))
    return _drawn(path, geometry, variant.scene.vertical if vertical is None else vertical)


def _model(path: Path) -> tuple[Variant, DrawnModel]:
    variant = _variant(path)
    return variant, _model_at(path, values(variant, table(path.parent)[variant.variant]))


def solve(
    path: Path, *, overrides: dict[str, float] | None = None, vertical: bool | None = None
) -> Equilibrium:
    """Solve δA = 0 for the row's unknown (SI); ``vertical`` overrides the plane (a mistake
    model: weights forgotten)."""
    variant = _variant(path)
    row = table(path.parent)[variant.variant]
    vals = values(variant, row, overrides=overrides)
    return solve_equilibrium(_model_at(path, vals, vertical), row.determine, vals)


def answer_value(eq: Equilibrium, row: Row | None = None) -> float:
    """Return the unknown in the sheet's unit (N, N·m, N/cm, cm, or the row's
    ``determine_unit``)."""
    if row is None or (row.determine_unit is None and row.determine in TO_SI):
        return eq.value / TO_SI[eq.unknown]
    return eq.value / to_si(unit_of(row))


def meaning(row: Row, variant: Variant) -> str:
    """Say what the unknown is, with its sign convention."""
    if row.determine == "h":
        return f"deflection of the spring ({spring_state(variant) or 'as drawn'}), magnitude"
    if row.determine_meaning is not None:
        return row.determine_meaning
    if row.determine == "c":
        return "stiffness factor of the spring"
    if row.determine not in ("P", "M", "Q"):
        return f"{row.determine}, magnitude (acting in the sense drawn)"
    what = {"P": "force P", "M": "moment of the couple M", "Q": "force Q"}[row.determine]
    if row.vertical and (row.determine == "Q" or (row.determine == "P" and row.P_is_weight)):
        what = f"weight {row.determine}"
    return f"{what}, magnitude (acting in the sense drawn)"


def spring_state(variant: Variant) -> str | None:
    """Return "compressed" / "stretched" from the springs' static extensions (-h / +h)."""
    states = set()
    for f in variant.scene.forces:
        if isinstance(f, Spring) and f.static_extension is not None:
            text = str(f.static_extension).replace(" ", "")
            states.add("compressed" if text.startswith("-") else "stretched")
    return states.pop() if len(states) == 1 else None


class Task83(EngineTask):
    """The task-type interface of 8.3; a scene is the variant file's path."""

    id = "8.3"

    def validate(self, path: Path) -> None:
        """Raise ValueError (naming the file and field) unless the variant file loads."""
        _load(path)

    def figure(self, scene: Path) -> str:  # type: ignore[override]
        """Draw the mechanism in its drawn configuration (the unknown at its solved value, so
        that the senses of the forces and couples are the ones that balance)."""
        from dynagrade.scene.figure import draw, layout

        variant, model = _model(scene)
        row = table(scene.parent)[variant.variant]
        vals = values(variant, row) | {row.determine: solve(scene).value}
        vals = {k: v for k, v in vals.items() if k in model.symbols}
        # The engine draws a crank as its wheel and the pin; the crank arm (centre to pin) and
        # the bars of links joined by pins (centre to pin) are drawn as parts of their bodies.
        lay = layout(model, vals)
        world = lay.world
        cranks = [c for c in model.scene.connections if isinstance(c, CrankSlider)]
        links = [(c.crank, world.pose[c.crank], pin)
                 for c, pin in zip(cranks, world.pins, strict=False)]  # fmt: skip
        sym = {model.symbols[k]: v for k, v in vals.items()}
        for c in model.scene.connections:
            if isinstance(c, Pin):
                at = (float(value(c.x, model.symbols, "figure").subs(sym)),
                      float(value(c.y, model.symbols, "figure").subs(sym)))  # fmt: skip
                links += [(b, world.pose[b], at) for b in (c.body, c.to) if b is not None]
        text = ". ".join([variant.title, variant.picture, *variant.configuration])
        return draw(model, vals, text=text, links=links)

    def answer_key(self, scene: Path) -> AnswerKey:  # type: ignore[override]
        """Solve δA = 0 and record the named mistakes."""
        variant, _ = _model(scene)
        row = table(scene.parent)[variant.variant]
        eq = solve(scene)
        name, unit = row.determine, unit_of(row)
        value = answer_value(eq, row)
        answers: dict[str, Answer] = {
            name: QuantityAnswer(name=name, label=f"{name}: {meaning(row, variant)}",
                                 value=value, unit=unit, display_unit=unit,
                                 tolerance=variant.tolerance.get(name, Tolerance()))
        }  # fmt: skip
        formula = textbook(eq.formula) if eq.formula.free_symbols else ""
        return AnswerKey(
            task=self.id, variant=variant.variant,
            scene_hash=scene_digest(scene, row.model_dump_json()),
            method="principle of virtual work at the drawn configuration", answers=answers,
            mistakes=_mistakes(scene, row, value),
            steps=(DerivationStep(text=f"δA/δq = {textbook(eq.work)} = 0 at q = 0"
                                       + (f": {name} = {formula}" if formula else "")
                                       + f" = {value:.6g} {unit}"),),
        )  # fmt: skip

    def sheet_data(self, scene: Path) -> SheetData:  # type: ignore[override]
        """Return what the sheet shows: the row, the assumed values, the configuration."""
        variant, _ = _model(scene)
        row = table(scene.parent)[variant.variant]
        data = [DataRow(symbol=k, text=f"{_number(v)} cm") for k, v in row.dimensions.items()]
        data += [DataRow(symbol=k, text=v) for k, v in row.relations.items()]
        data += [DataRow(symbol=k, text=f"{v}°") for k, v in row.angles.items()]
        data += [DataRow(symbol=n, text=f"{_number(getattr(row, n))} {_dot(UNITS[n])}")
                 for n in FORCES if getattr(row, n) is not None]  # fmt: skip
        data += [DataRow(symbol=n, text=quantity_text(text)) for n, text in row.quantities.items()]
        assumed, notes = assumed_rows(variant.assumed)
        data += assumed
        plane = ("The mechanism lies in a vertical plane: the weights do work." if row.vertical
                 else "The mechanism lies in a horizontal plane: the weights do no work.")  # fmt: skip
        data.append(DataRow(symbol="", text=plane))
        state = spring_state(variant)
        if state is not None and row.determine != "h":
            data.append(DataRow(symbol="", text=f"The spring is {state} by h.",
                                note="" if row.spring else ASSUMED_NOTE))  # fmt: skip
        asked = (AskedRow(name=row.determine, symbol=row.determine, meaning=meaning(row, variant),
                          unit=unit_of(row)),)  # fmt: skip
        return SheetData(
            task=self.id, task_title=self.title, variant=variant.variant, statement=self.statement,
            scheme_title=variant.title, figure_svg=self.figure(scene), data=tuple(data),
            # The statement says the configuration is stated below the figure: with the picture.
            picture=f"{variant.picture} The configuration drawn: "
                    + "; ".join(c.rstrip(".") for c in variant.configuration) + ".",
            asked=asked, assumptions=variant.assumptions,
            answer_help=answer_help(self.text.answer_help, self.text.answer_examples,
                                    [row.determine]),
            key_notes=tuple(notes),
        )  # fmt: skip


def _mistakes(path: Path, row: Row, reference: float) -> dict[str, dict[str, float]]:
    """Named mistakes: weights forgotten (vertical), c in N/cm taken as N/m, h of wrong sign."""
    variant = _variant(path)
    vals = values(variant, row)
    trials: dict[str, dict] = {}
    if row.vertical:
        trials["weights-forgotten"] = {"vertical": False}
    if row.c is not None:
        trials["c-as-N/m"] = {"overrides": {"c": vals["c"] / 100.0}}
    if row.h is not None:
        trials["spring-sign"] = {"overrides": {"h": -vals["h"]}}
    out: dict[str, dict[str, float]] = {}
    for name, kw in trials.items():
        try:
            got = answer_value(solve(path, **kw), row)
        except (StaticsError, ValueError):
            continue
        diff = differing({row.determine: got}, {row.determine: reference})
        if diff:
            out[name] = diff
    return out


def check_file(path: Path) -> list[Check]:
    """Assembled, 1 DOF and regular, well posed, δA = 0 by finite differences both ways, the
    hand computation agrees, plane and spring as stated, answer positive, every given matters."""
    variant = _variant(path)
    vid = variant.variant
    row = table(path.parent)[vid]

    def result(name: str, ok: bool, message: str) -> Check:
        return Check(variant=vid, name=name, ok=ok, message=message)

    vals = values(variant, row)
    try:
        model = _model_at(path, vals)
        kin = model.kinematics
    except (StaticsError, ValueError) as exc:
        return [result("assembled, one degree of freedom", False, str(exc))]
    out = [
        result("assembled", kin.assembled, f"largest residual in the drawing {kin.gap:.1e} "
                                           f"(drawing of size {kin.size:.3g})"),
        result("one degree of freedom", True,
               f"{len(kin.unknowns)} poses and travels, {len(kin.residuals)} relations; "
               f"σ_min/σ_max = {kin.conditioning:.2g} (not singular)"),
    ]  # fmt: skip
    try:
        eq = solve_equilibrium(model, row.determine, vals)
    except (StaticsError, ValueError) as exc:
        return [*out, result("well posed", False, str(exc))]
    out.append(result("well posed", True, f"δA/δq linear in {row.determine}, coefficient "
                                          f"{eq.coefficient:.4g}"))  # fmt: skip
    fd = finite_difference_work(model, vals | {row.determine: eq.value})
    out.append(result("virtual work vanishes", fd.relative < CENTRAL_TOL,
                      f"finite differences (ε = {fd.eps:.3g} {model.scene.coordinates[0]}): "
                      f"|δA| / Σ|δA_i| = {fd.relative:.1e}"))  # fmt: skip
    out.append(result("no work either way", fd.order >= ORDER_MIN,
                      f"A(±ε) = {fd.ahead:.2e}, {fd.back:.2e} J against Σ|δA_i| ε = "
                      f"{fd.gross * fd.eps:.2e} J: order {fd.order:.3g} in ε"))  # fmt: skip
    hand = float(parse(variant.hand, set(vals)).evaluate(vals))
    gap = abs(hand - eq.value) / max(abs(eq.value), 1e-300)
    out.append(result("hand computation agrees", gap < 1e-9,
                      f"{variant.hand} = {hand:.10g}, δA = 0 gives {eq.value:.10g} (SI)"))  # fmt: skip
    state = spring_state(variant)
    springs = [f for f in variant.scene.forces if isinstance(f, Spring)]
    if row.spring is not None or (springs and row.h is not None):
        ok = row.spring is None or state == row.spring
        out.append(result("spring as stated", ok,
                          f"table: {row.spring or 'not said'}; scene: {state or 'mixed'}"))  # fmt: skip
    if (row.c is not None or row.h is not None or row.determine in ("c", "h")) and not springs:
        out.append(
            result("spring modelled", False, "the row gives c or h but the scene has no spring")
        )
    out.append(result("answer sane", eq.value > 0,
                      f"{row.determine} = {answer_value(eq, row):.6g} {unit_of(row)} "
                      "(positive: acts as drawn)"))  # fmt: skip
    for name in givens(row):
        try:
            moved = solve(path, overrides={name: vals[name] * (1 + STEP)})
        except (StaticsError, ValueError) as exc:
            out.append(result(f"{name} matters", False, f"perturbed {name}: {exc}"))
            continue
        change = abs(moved.value - eq.value) / abs(eq.value)
        if name in variant.cancels:
            out.append(result(f"{name} cancels", change < 1e-9,
                              f"{variant.cancels[name]}; change {change:.1e}"))  # fmt: skip
        else:
            out.append(result(f"{name} matters", change > 1e-9,
                              f"a relative change {STEP:g} moves {row.determine} by {change:.1e}"))  # fmt: skip
    return out


TASK = Task83(VARIANTS_DIR, SceneHooks(_model, table, values, check_file))
__all__ = ["TASK", "answer_value", "check_file", "solve", "table", "textbook", "unit_of", "values"]


def textbook(expr: sp.Expr) -> str:
    """Print an expression as a textbook would: decimals that are small fractions (0.5, 0.25)
    or a fraction of √2, √3, √6 (0.866025 = √3/2) exactly, an angle given in degrees as
    ``sin(psi°)`` (not ``sin(pi*psi/180)``), simplified once, powers as ^, other decimals (the
    drawing's numbers) to 6 significant digits (display only: the key's values keep full
    precision)."""
    tidy = _exact_numbers(expr)
    if sp.count_ops(tidy) <= TEXTBOOK_OPS:
        tidy = _exact_numbers(sp.simplify(tidy))
    tidy = _degrees(tidy)
    tidy = tidy.xreplace({f: sp.Float(f, 6) for f in tidy.atoms(sp.Float)})
    return sp.sstr(tidy).replace("**", "^")


ROOTS = (2, 3, 6)
"""Square roots a drawing's angles give (sin 45° = √2/2, cos 30° = √3/2, ...)."""


def _exact_numbers(expr: sp.Expr) -> sp.Expr:
    """Replace each decimal within 1e-12 of a fraction with denominator ≤ 1000, or of a fraction
    (denominator ≤ 1000) of √2, √3 or √6, by it."""
    out: dict[sp.Float, sp.Expr] = {}
    for f in expr.atoms(sp.Float):
        x = float(f)
        close = 1e-12 * max(abs(x), 1e-300)
        r = sp.Rational(str(f)).limit_denominator(1000)
        if abs(float(r) - x) <= close:
            out[f] = r
            continue
        for k in ROOTS:
            c = sp.Rational(x / math.sqrt(k)).limit_denominator(1000)
            if c != 0 and abs(c.p) <= 1000 and abs(float(c) * math.sqrt(k) - x) <= close:
                out[f] = c * sp.sqrt(k)
                break
    return expr.xreplace(out)


def _degrees(expr: sp.Expr) -> sp.Expr:
    """Print sin(pi*psi/180) as sin(psi°): the angle as the table gives it, in degrees."""
    out = {}
    for f in expr.atoms(sp.sin, sp.cos, sp.tan):
        angle = sp.simplify(f.args[0] * 180 / sp.pi)
        if isinstance(angle, sp.Symbol):
            out[f] = f.func(sp.Symbol(f"{angle.name}°"))
    return expr.xreplace(out)


def _number(value: object) -> str:
    """Print 30.0 as 30 and 2.5 as 2.5 (the sheet's data are as the table writes them)."""
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


SUPERSCRIPT = str.maketrans("-+0123456789", "⁻⁺⁰¹²³⁴⁵⁶⁷⁸⁹")
_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+))(?:[eE]([-+]?\d+))?\s*(.*?)\s*$")


def quantity_text(text: str) -> str:
    """Print a given of ``quantities`` as a textbook does: ``6.28e-9 m`` as 6.28·10⁻⁹ m,
    ``2 N*m`` as 2 N·m (the number as the author wrote it, never rounded)."""
    match = _NUMBER.match(str(text).replace(",", "."))
    if match is None:
        return _dot(str(text))
    mantissa, exponent, unit = match.groups()
    number = (
        mantissa
        if exponent is None
        else f"{mantissa}·10{str(int(exponent)).translate(SUPERSCRIPT)}"
    )
    return f"{number} {_dot(unit)}".strip()


def _dot(text: str) -> str:
    """Print a product with a centred dot and a power with ^ (never '··')."""
    return text.replace("**", "^").replace("*", "·")
