"""Grade a system of differential equations of motion (task 8.6, Lagrange's equations).

Notation a student writes
-------------------------
* The generalized coordinates are named by the sheet (``x``, ``phi``, ``xi`` or ``x1``, ``x2``).
* Derivatives are written with primes directly after a coordinate: ``x'`` is the velocity,
  ``x''`` the acceleration (``phi'^2`` is the square of the angular velocity).  The typographic
  primes ``′ ″`` and the apostrophe ``’`` are read as ``'``.  Primes may follow only a coordinate,
  and at most two of them (``x'''`` and ``m'`` are rejected); a double quote ``x"`` is rejected
  with a hint to write ``x''``.
* Parameters are the sheet's letters (``m``, ``r``, ``g``, ``P``, ``M``, ``f``, ``b``, ``c`` ...),
  with numbers, ``pi``, ``+ - * / ^`` (or ``**``) and the functions of :mod:`dynagrade.expr`
  (``sin``, ``cos``, ``sqrt`` ...): ``3*m*x'' + 2*m*phi''*r = P - b*x'``.
* One equation per line, or equations separated by ``;``; blank lines and a trailing ``;`` are
  ignored.  Each equation has exactly one ``=``; there is one equation per coordinate.
* Names with a double underscore are reserved (internally ``x''`` becomes ``x__dd`` and ``x'``
  becomes ``x__d`` before the safe parser of :mod:`dynagrade.expr` sees the text).

Student text is never evaluated: each side of each equation goes through
:func:`dynagrade.expr.parse` (an AST whitelist with limits), and only its result is converted to
sympy.  The whole answer is limited to :data:`MAX_TEXT_LENGTH` characters and
:data:`MAX_EQUATIONS` equations.

How a system is compared
------------------------
Equations of motion are equivalent under scaling, adding multiples of one to another,
rearranging and solving for the accelerations, so the equations themselves are not compared.
Both systems are written with sympy as ``A(q, q', p) q'' = b(q, q', p)``
(:func:`sympy.linear_eq_to_matrix`; a system that is not linear in the accelerations is wrong),
and the accelerations ``q'' = A^-1 b`` they imply are compared at :data:`SAMPLES` deterministic
pseudo-random points (seed :data:`SEED`) of the parameters and states, drawn uniformly from the
answer's physical ranges.  The matrices are evaluated with numpy by walking the sympy tree (no
``lambdify``, no generated code).

At every point each acceleration must satisfy ``|s - r| <= max(rel * |r|, floor)``, where the floor
is ``max(abs, rel * max |r|)`` over the samples of that acceleration (the typical size of it; for an
acceleration that is identically 0 in the reference, the largest of all accelerations is used).
``tolerance.sigfigs`` does not apply.

:class:`~dynagrade.models.EquationsAnswer` (``kind: equations``) is the reference record.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from functools import lru_cache, partial, reduce

import numpy as np
import sympy
from sympy.solvers.solveset import NonlinearError

from dynagrade.expr import Binary, Expr, ExprError, parse
from dynagrade.grading.compare import BOUNDARY_SLACK, format_sig, verdict
from dynagrade.grading.notation import LOOKALIKES, expression_text
from dynagrade.grading.quantity import AnswerInvalid
from dynagrade.models import MAX_EQUATIONS, EquationsAnswer, Verdict

MAX_TEXT_LENGTH = 800
"""Longest accepted answer (all equations together), in characters."""
SAMPLES = 32
"""Number of sampled (parameters, state) points; at least 20."""
SEED = 86
"""Seed of the sampling: the same answer and submission always give the same verdict."""
SINGULAR_RATIO = 1e-12
"""A matrix whose smallest singular value is below this fraction of the largest (after scaling its
rows and columns to a largest entry of 1) is singular."""

VELOCITY_SUFFIX = "__d"
ACCELERATION_SUFFIX = "__dd"

_PRIMED = re.compile(r"(\w+)('+)")
_DUNDER = re.compile(r"\w*__\w*")
_TYPOGRAPHIC = str.maketrans({"′": "'", "’": "'", "″": "''"})
_SEPARATORS = re.compile(r"[;\n\r]")


MISTAKE_HINTS = {
    "inertia-forgotten": (
        "your equations match the wheels' rotational inertia left out — include J ω²/2 in T"
    ),
    "friction-forgotten": "your equations match the result without friction — include f N",
    "viscosity-forgotten": "your equations match the result without the viscous force −b v",
    "friction-sense": (
        "your equations match friction taken in the other sense — friction opposes the sliding "
        "that starts the motion"
    ),
    "viscosity-absolute": (
        "your equations match −b v with the absolute velocity — v is relative to body 2"
    ),
}
"""What the feedback says when a wrong system matches a named mistake."""


# --------------------------------------------------------------------------- notation


def plain_names(equation: str, coordinates: Sequence[str]) -> str:
    """Replace ``x''`` by ``x__dd`` and ``x'`` by ``x__d``; raise AnswerInvalid on misused primes."""
    text = equation.translate(_TYPOGRAPHIC)
    dunder = _DUNDER.search(text)
    if dunder:
        raise AnswerInvalid("unparsable", f"names with '__' are not allowed: {dunder.group()!r}")
    if '"' in text:
        raise AnswerInvalid(
            "unparsable", "write a second derivative with two primes, x'', not a double quote"
        )
    known = ", ".join(coordinates)

    def replace(match: re.Match[str]) -> str:
        name, primes = match.group(1), match.group(2)
        if name not in coordinates:
            raise AnswerInvalid(
                "unparsable",
                f"a prime can only follow a coordinate ({known}), not {name!r}",
            )
        if len(primes) > 2:
            raise AnswerInvalid(
                "unparsable",
                f"only first and second derivatives belong here: {name}{primes}",
            )
        following = text[match.end() : match.end() + 1]
        if following and (following.isalnum() or following in "_."):
            raise AnswerInvalid(
                "unparsable",
                f"write an operator after {name}{primes}, e.g. {name}{primes}*{following}",
            )
        return name + (ACCELERATION_SUFFIX if len(primes) == 2 else VELOCITY_SUFFIX)

    plain = _PRIMED.sub(replace, text)
    if "'" in plain:
        raise AnswerInvalid(
            "unparsable",
            f"a prime must directly follow a coordinate ({known}), as in {coordinates[0]}'",
        )
    return plain


def student_notation(text: str) -> str:
    """Turn internal names back into primes (``x__dd`` -> ``x''``), for messages."""
    text = re.sub(rf"\b([A-Za-z_]\w*?){ACCELERATION_SUFFIX}\b", r"\1''", text)
    return re.sub(rf"\b([A-Za-z_]\w*?){VELOCITY_SUFFIX}\b", r"\1'", text)


def split_equations(text: str) -> list[str]:
    """Split an answer into its equations (lines or ``;``), dropping blank pieces."""
    return [piece.strip() for piece in _SEPARATORS.split(text) if piece.strip()]


def parse_equations(
    text: str, coordinates: Sequence[str], parameters: Sequence[str]
) -> tuple[Expr, ...]:
    """Parse a system into one expression ``lhs - rhs`` per equation; raise AnswerInvalid."""
    if len(text) > MAX_TEXT_LENGTH:
        raise AnswerInvalid(
            "too-long", f"answer too long ({len(text)} > {MAX_TEXT_LENGTH} characters)"
        )
    pieces = split_equations(text)
    count = len(coordinates)
    if len(pieces) > MAX_EQUATIONS or len(pieces) != count:
        raise AnswerInvalid(
            "equation-count",
            f"expected {count} equation{'s' if count > 1 else ''}, one per coordinate "
            f"({', '.join(coordinates)}); got {len(pieces)}",
        )
    names = _variables(coordinates, parameters)
    system = []
    for number, piece in enumerate(pieces, start=1):
        where = f"equation {number}" if count > 1 else "the equation"
        if piece.count("=") != 1:
            raise AnswerInvalid("no-equals", f"{where} must contain exactly one '='")
        left, right = plain_names(piece.translate(LOOKALIKES), coordinates).split("=")
        sides = []
        for side in (left, right):
            try:
                sides.append(parse(expression_text(side)[0], names))
            except ExprError as error:
                message = student_notation(str(error))
                raise AnswerInvalid(error.code, f"{where}: {message}") from error
        system.append(Binary("-", sides[0], sides[1]))
    return tuple(system)


def _variables(coordinates: Sequence[str], parameters: Sequence[str]) -> frozenset[str]:
    suffixes = ("", VELOCITY_SUFFIX, ACCELERATION_SUFFIX)
    return frozenset(parameters) | {q + s for q in coordinates for s in suffixes}


# --------------------------------------------------------------------------- the linear system


class _Rejected(Exception):
    """The system is readable but cannot be right (nonlinear, singular); ``code``, message."""

    def __init__(self, code: str, message: str) -> None:
        super().__init__(message)
        self.code = code
        self.message = message


@lru_cache(maxsize=256)
def _linear_system(
    text: str, coordinates: tuple[str, ...], parameters: frozenset[str]
) -> tuple[sympy.Matrix, sympy.Matrix]:
    """Return ``(A, b)`` with ``A q'' = b``; raise AnswerInvalid or _Rejected."""
    system = parse_equations(text, coordinates, sorted(parameters))
    used = frozenset().union(*(expr.variables for expr in system))
    for q in coordinates:
        if q + ACCELERATION_SUFFIX not in used:
            raise AnswerInvalid("missing-acceleration", f"{q}'' does not appear in your equations")
    accelerations = [sympy.Symbol(q + ACCELERATION_SUFFIX) for q in coordinates]
    try:
        # Constants are folded to bounded floats: sympy never does exact arithmetic on them.
        exprs = [e.to_sympy(numeric=True) for e in system]
    except ExprError as error:
        raise AnswerInvalid(error.code, str(error)) from error
    try:
        matrix, rhs = sympy.linear_eq_to_matrix(exprs, accelerations)
    except NonlinearError as error:
        raise _Rejected(
            "nonlinear",
            "equations of motion are linear in the accelerations; yours are not",
        ) from error
    for row in range(matrix.rows):
        if all(entry == 0 for entry in matrix.row(row)):
            where = f"equation {row + 1}" if matrix.rows > 1 else "the equation"
            raise _Rejected("singular", f"{where} contains no acceleration")
    for column, q in enumerate(coordinates):
        if all(entry == 0 for entry in matrix.col(column)):
            raise _Rejected("singular", f"{q}'' cancels out of your equations")
    return sympy.ImmutableMatrix(matrix), sympy.ImmutableMatrix(rhs)


def implied_accelerations(
    matrix: sympy.Matrix, rhs: sympy.Matrix, env: Mapping[str, np.ndarray]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Solve ``A q'' = b`` at every sample of ``env``.

    Return ``(accelerations, defined, regular)``: an array of shape (samples, n) and two masks of
    the samples, where ``A`` and ``b`` are finite, and where ``A`` is not singular.  The
    accelerations are nan where either mask is false.
    """
    size = len(next(iter(env.values())))
    n = matrix.rows
    with np.errstate(all="ignore"):
        a = np.empty((size, n, n))
        b = np.empty((size, n))
        for i in range(n):
            b[:, i] = _numeric(rhs[i, 0], env, size)
            for j in range(n):
                a[:, i, j] = _numeric(matrix[i, j], env, size)
        finite = np.isfinite(a).all(axis=(1, 2)) & np.isfinite(b).all(axis=1)
        a[~finite] = np.eye(n)
        b[~finite] = 0.0
        # Equilibrate rows (an equation times 1e20 is the same equation) and columns (x'' in m/s^2
        # and phi'' in rad/s^2 have unrelated sizes) before judging whether A is singular.
        rows = np.max(np.abs(a), axis=2, keepdims=True)
        rows = np.where(rows > 0, rows, 1.0)
        a, b = a / rows, b / rows[..., 0]
        columns = np.max(np.abs(a), axis=1, keepdims=True)
        columns = np.where(columns > 0, columns, 1.0)
        a = a / columns
        singular_values = np.linalg.svd(a, compute_uv=False)
        regular = singular_values[:, -1] > SINGULAR_RATIO * singular_values[:, 0]
        a[~regular] = np.eye(n)
        solution = np.linalg.solve(a, b[..., None])[..., 0] / columns[:, 0, :]
        defined = np.asarray(finite & np.isfinite(solution).all(axis=1))
        regular &= finite
        solution[~(defined & regular)] = np.nan
    return solution, defined, regular


_NUMPY_FUNCTIONS = {
    sympy.sin: np.sin,
    sympy.cos: np.cos,
    sympy.tan: np.tan,
    sympy.asin: np.arcsin,
    sympy.acos: np.arccos,
    sympy.atan: np.arctan,
    sympy.exp: np.exp,
    sympy.log: np.log,
    sympy.Abs: np.abs,
}


def _numeric(expr: sympy.Basic, env: Mapping[str, np.ndarray], size: int) -> np.ndarray:
    """Evaluate a sympy tree with numpy (no generated code); nan where it is not a real number."""
    try:
        value = _walk(expr, env)
    except (OverflowError, TypeError, ValueError, ZeroDivisionError):
        value = np.asarray(math.nan)
    return np.broadcast_to(np.asarray(value, dtype=float), (size,))


def _walk(expr: sympy.Basic, env: Mapping[str, np.ndarray]) -> np.ndarray:
    if expr.is_Symbol:
        return env[expr.name]
    if expr.is_Number or expr.is_NumberSymbol:
        if expr.is_extended_real and expr.is_finite:
            return np.asarray(float(expr))
        return np.asarray(math.nan)
    if expr.is_Add:
        return reduce(np.add, (_walk(arg, env) for arg in expr.args))
    if expr.is_Mul:
        return reduce(np.multiply, (_walk(arg, env) for arg in expr.args))
    if expr.is_Pow:
        base, exponent = expr.args
        return np.power(_walk(base, env), _walk(exponent, env))
    function = _NUMPY_FUNCTIONS.get(type(expr))
    if function is not None and len(expr.args) == 1:
        return function(_walk(expr.args[0], env))
    # Anything else (the imaginary unit of sqrt(-1) ...) is not a real number.
    return np.asarray(math.nan)


# --------------------------------------------------------------------------- sampling


def sample_env(answer: EquationsAnswer, count: int = SAMPLES) -> dict[str, np.ndarray]:
    """Return deterministic samples of every parameter and state, keyed by internal names."""
    rng = np.random.default_rng(SEED)
    ranges = {name: answer.parameters[name] for name in sorted(answer.parameters)}
    for q in answer.coordinates:
        ranges[q] = answer.state_ranges[q]
        ranges[q + VELOCITY_SUFFIX] = answer.state_ranges[q + "'"]
    return {name: rng.uniform(low, high, count) for name, (low, high) in ranges.items()}


# --------------------------------------------------------------------------- comparison


def compare_equations(answer: EquationsAnswer, raw: object) -> Verdict:
    """Grade a submitted system of equations of motion by the accelerations it implies; say so
    when Cyrillic look-alike letters were read as Latin ones."""
    graded = _compare_equations(answer, raw)
    if isinstance(raw, str) and raw.translate(LOOKALIKES) != raw:
        note = "read Cyrillic letters that look like Latin ones as Latin"
        return graded.model_copy(update={"message": f"{graded.message}; {note}"})
    return graded


def _compare_equations(answer: EquationsAnswer, raw: object) -> Verdict:
    reference_text = "\n".join(answer.equations)
    reply = partial(
        verdict, answer.name, answer.weight, expected="; ".join(answer.equations), raw=raw
    )
    coordinates = answer.coordinates
    parameters = frozenset(answer.parameters)
    try:
        ref_matrix, ref_rhs = _linear_system(reference_text, coordinates, parameters)
    except (AnswerInvalid, _Rejected) as error:
        raise ValueError(f"reference of {answer.name!r} is not usable: {error}") from error
    if raw is None or (isinstance(raw, str) and not split_equations(raw[: MAX_TEXT_LENGTH + 1])):
        return reply("missing", "missing", "no answer given")
    if not isinstance(raw, str):
        return reply("invalid", "unparsable", "the answer must be text: one equation per line")
    try:
        matrix, rhs = _linear_system(raw, coordinates, parameters)
    except AnswerInvalid as error:
        return reply("invalid", error.code, error.message)
    except _Rejected as error:
        return reply("wrong", error.code, error.message)

    env = sample_env(answer)
    reference, ref_defined, ref_regular = implied_accelerations(ref_matrix, ref_rhs, env)
    if not (ref_defined & ref_regular).all():
        raise ValueError(f"reference of {answer.name!r} is singular or undefined in its ranges")
    student, defined, regular = implied_accelerations(matrix, rhs, env)
    if not defined.all():
        where = _describe_state(answer, env, int(np.argmin(defined)))
        return reply("wrong", "undefined", f"your equations are undefined at {where}")
    if not regular.any():
        message = "your equations are not independent: they do not determine the accelerations"
        return reply("wrong", "singular", message)
    if not regular.all():
        where = _describe_state(answer, env, int(np.argmin(regular)))
        message = f"your equations do not determine the accelerations at {where}"
        return reply("wrong", "singular", message)

    tol = answer.tolerance
    size = np.max(np.abs(reference), axis=0)
    typical = np.where(size > 0, size, np.max(size))
    floor = np.maximum(tol.abs, tol.rel * typical)
    bound = np.maximum(tol.rel * np.abs(reference), floor) * (1.0 + BOUNDARY_SLACK)
    off = np.abs(student - reference) > bound
    if not off.any():
        return reply("correct", "correct", "correct")
    sample, column = np.argwhere(off)[0]
    message = (
        f"the acceleration {coordinates[column]}'' implied by your equations differs from the "
        f"reference by more than {tol.rel * 100:g} % at {_describe_state(answer, env, sample)}"
    )
    verdict_ = reply("wrong", "wrong-value", message)
    for name, system in answer.mistakes.items():
        try:
            m_matrix, m_rhs = _linear_system("\n".join(system), coordinates, parameters)
        except (AnswerInvalid, _Rejected):
            continue  # a mistake model that cannot be read is not offered
        implied, ok, regular_ = implied_accelerations(m_matrix, m_rhs, env)
        if not (ok & regular_).all():
            continue
        bound_m = np.maximum(tol.rel * np.abs(implied), floor) * (1.0 + BOUNDARY_SLACK)
        if not (np.abs(student - implied) > bound_m).any():
            hint = MISTAKE_HINTS.get(name, f"your equations match the mistake '{name}'")
            return verdict_.model_copy(update={"mistake": name, "message": f"{message}; {hint}"})
    return verdict_


def _describe_state(answer: EquationsAnswer, env: Mapping[str, np.ndarray], index: int) -> str:
    parts = []
    for q in answer.coordinates:
        parts.append(f"{q} = {format_sig(float(env[q][index]), 3)}")
        parts.append(f"{q}' = {format_sig(float(env[q + VELOCITY_SUFFIX][index]), 3)}")
    return ", ".join(parts)
