"""The safe expression language of answers: ``0.58*x + 0.1*x^2``, ``sqrt(2*9.81*h)``.

Student text is untrusted.  It is parsed with :mod:`ast` and then checked against a strict whitelist
(numbers, the given variables, ``pi``, ``e``, ``+ - * / ^``, and one-argument calls of
:data:`FUNCTIONS`); it is never handed to ``eval``, ``sympify`` or ``parse_expr``.  Limits on
length, nesting depth, node count and exponents are checked before anything is evaluated, so that
``9**9**9**9`` is rejected at once instead of hanging the grader.

The result is a small immutable tree (:class:`Expr`) that evaluates with numpy (for sampling) and
converts exactly to sympy (decimal literals become rationals: ``0.2`` -> ``1/5``).
"""

from __future__ import annotations

import ast
import math
import operator
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy

MAX_LENGTH = 500
MAX_DEPTH = 30
MAX_NODES = 200
LAW_LENGTH = 3000
LAW_NODES = 1200
"""Limits for a law with parameters (8.6: q(t) in m, r, P, b … can be long by nature)."""
MAX_EXPONENT = 10.0
MAX_POWER_DEGREE = 100
"""Largest product of nested exponents, ``(x^10)^10``; bounds the size of exact sympy numbers."""
MAX_MAGNITUDE = 1e300
"""Largest size of any intermediate value of a constant in an answer (far beyond physics)."""

_SYMBOLIC_OPS: dict[str, Callable[[sympy.Expr, sympy.Expr], sympy.Expr]] = {
    "+": operator.add, "-": operator.sub, "*": operator.mul, "/": operator.truediv,
}  # fmt: skip
"""Binary operators on sympy terms; any other operator is the power."""

CONSTANTS: dict[str, float] = {"pi": math.pi, "e": math.e}

FUNCTIONS: dict[str, Callable[[np.ndarray], np.ndarray]] = {
    "sqrt": np.sqrt,
    "sin": np.sin,
    "cos": np.cos,
    "tan": np.tan,
    "asin": np.arcsin,
    "acos": np.arccos,
    "atan": np.arctan,
    "exp": np.exp,
    "log": np.log,
    "abs": np.abs,
}

_SYMPY_FUNCTIONS: dict[str, Callable[[sympy.Expr], sympy.Expr]] = {
    "sqrt": sympy.sqrt,
    "sin": sympy.sin,
    "cos": sympy.cos,
    "tan": sympy.tan,
    "asin": sympy.asin,
    "acos": sympy.acos,
    "atan": sympy.atan,
    "exp": sympy.exp,
    "log": sympy.log,
    "abs": sympy.Abs,
}

# Decimal literals only: no hex, no underscores, no complex; exponent of at most three digits so
# that Fraction("1e-999999999") cannot build a gigantic integer.
_DECIMAL = re.compile(r"(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d{1,3})?")
_ALLOWED_CHARS = re.compile(r"[A-Za-z0-9_.,+\-*/^() ]*")

_BINARY_OPS: dict[type[ast.operator], str] = {
    ast.Add: "+",
    ast.Sub: "-",
    ast.Mult: "*",
    ast.Div: "/",
    ast.Pow: "^",
}
_PRECEDENCE = {"+": 1, "-": 1, "*": 2, "/": 2, "neg": 3, "^": 4}
_ATOM = 5


class ExprError(ValueError):
    """An expression is not in the language; the message is meant for the student.

    ``code`` is a stable machine code: ``too-long`` or ``unparsable``.
    """

    def __init__(self, message: str, code: str = "unparsable") -> None:
        super().__init__(message)
        self.code = code


# --------------------------------------------------------------------------- the tree


@dataclass(frozen=True)
class Expr:
    """A node of a parsed expression (immutable)."""

    @property
    def variables(self) -> frozenset[str]:
        """Return the variable names the expression uses (constants excluded)."""
        raise NotImplementedError

    def evaluate(self, env: Mapping[str, np.ndarray | float]) -> np.ndarray:
        """Evaluate vectorised over ``env``; non-finite results become nan, no warnings escape."""
        missing = self.variables - env.keys()
        if missing:
            raise ExprError(f"no value for variable {min(missing)!r}")
        arrays = {name: np.asarray(value, dtype=float) for name, value in env.items()}
        with np.errstate(all="ignore"):
            result = np.asarray(self._eval(arrays), dtype=float)
            return np.where(np.isfinite(result), result, np.nan)

    def to_sympy(
        self, symbols: Mapping[str, sympy.Symbol] | None = None, *, numeric: bool = False
    ) -> sympy.Expr:
        """Convert exactly to sympy; variables not in ``symbols`` become plain ``Symbol(name)``.

        ``numeric``: each constant part (no variables) becomes a sympy Float evaluated within
        :func:`bounded_value`, so sympy never does exact arithmetic on an untrusted number; raise
        ExprError when a constant part is over budget.
        """
        if numeric:
            return _folded(self, symbols or {})
        return self._sympy(symbols or {})

    def _eval(self, env: Mapping[str, np.ndarray]) -> np.ndarray:
        raise NotImplementedError

    def _sympy(self, symbols: Mapping[str, sympy.Symbol]) -> sympy.Expr:
        raise NotImplementedError

    def _precedence(self) -> int:
        return _ATOM


@dataclass(frozen=True)
class Number(Expr):
    """A non-negative decimal literal, kept as written so that it converts exactly."""

    text: str

    @property
    def variables(self) -> frozenset[str]:
        return frozenset()

    @property
    def value(self) -> Fraction:
        """Return the exact value of the literal."""
        return Fraction(self.text)

    def _eval(self, env: Mapping[str, np.ndarray]) -> np.ndarray:
        return np.asarray(float(self.text))

    def _sympy(self, symbols: Mapping[str, sympy.Symbol]) -> sympy.Expr:
        exact = self.value
        return sympy.Rational(exact.numerator, exact.denominator)

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class Name(Expr):
    """A variable or one of the :data:`CONSTANTS`."""

    id: str

    @property
    def variables(self) -> frozenset[str]:
        return frozenset() if self.id in CONSTANTS else frozenset({self.id})

    def _eval(self, env: Mapping[str, np.ndarray]) -> np.ndarray:
        if self.id in CONSTANTS:
            return np.asarray(CONSTANTS[self.id])
        return env[self.id]

    def _sympy(self, symbols: Mapping[str, sympy.Symbol]) -> sympy.Expr:
        if self.id == "pi":
            return sympy.pi
        if self.id == "e":
            return sympy.E
        return symbols.get(self.id) or sympy.Symbol(self.id)

    def __str__(self) -> str:
        return self.id


@dataclass(frozen=True)
class Negative(Expr):
    """Unary minus (unary plus is dropped at parse time)."""

    operand: Expr

    @property
    def variables(self) -> frozenset[str]:
        return self.operand.variables

    def _eval(self, env: Mapping[str, np.ndarray]) -> np.ndarray:
        return np.negative(self.operand._eval(env))

    def _sympy(self, symbols: Mapping[str, sympy.Symbol]) -> sympy.Expr:
        return -self.operand._sympy(symbols)

    def _precedence(self) -> int:
        return _PRECEDENCE["neg"]

    def __str__(self) -> str:
        inner = str(self.operand)
        # -x^2 reads as -(x^2) in this language, so a power needs no parentheses.
        if self.operand._precedence() < _PRECEDENCE["^"]:
            inner = f"({inner})"
        return f"-{inner}"


@dataclass(frozen=True)
class Binary(Expr):
    """``left op right`` with op one of ``+ - * / ^``."""

    op: str
    left: Expr
    right: Expr

    @property
    def variables(self) -> frozenset[str]:
        return self.left.variables | self.right.variables

    def _eval(self, env: Mapping[str, np.ndarray]) -> np.ndarray:
        return self._eval_values(self.left._eval(env), self.right._eval(env))

    def _eval_values(self, a: np.ndarray | float, b: np.ndarray | float) -> np.ndarray:
        if self.op == "+":
            return np.add(a, b)
        if self.op == "-":
            return np.subtract(a, b)
        if self.op == "*":
            return np.multiply(a, b)
        if self.op == "/":
            return np.divide(a, b)
        return np.power(a, b)

    def _sympy(self, symbols: Mapping[str, sympy.Symbol]) -> sympy.Expr:
        a, b = self.left._sympy(symbols), self.right._sympy(symbols)
        return _SYMBOLIC_OPS.get(self.op, operator.pow)(a, b)

    def _precedence(self) -> int:
        return _PRECEDENCE[self.op]

    def __str__(self) -> str:
        mine = self._precedence()
        left, right = str(self.left), str(self.right)
        if self.op == "^":
            # Right-associative: (a^b)^c and (-a)^b need parentheses on the left, a^-b does not.
            if self.left._precedence() <= mine:
                left = f"({left})"
            if self.right._precedence() < mine and not isinstance(self.right, Negative):
                right = f"({right})"
            return f"{left}^{right}"
        if self.left._precedence() < mine:
            left = f"({left})"
        # Left-associative: keep the tree's grouping, so a - (b - c) and a + (b + c) stay apart.
        if self.right._precedence() <= mine or isinstance(self.right, Negative):
            right = f"({right})"
        if self.op in "+-":
            return f"{left} {self.op} {right}"
        return f"{left}{self.op}{right}"


@dataclass(frozen=True)
class Call(Expr):
    """A call of one of the :data:`FUNCTIONS` with one argument."""

    func: str
    arg: Expr

    @property
    def variables(self) -> frozenset[str]:
        return self.arg.variables

    def _eval(self, env: Mapping[str, np.ndarray]) -> np.ndarray:
        return FUNCTIONS[self.func](self.arg._eval(env))

    def _sympy(self, symbols: Mapping[str, sympy.Symbol]) -> sympy.Expr:
        return _SYMPY_FUNCTIONS[self.func](self.arg._sympy(symbols))

    def __str__(self) -> str:
        return f"{self.func}({self.arg})"


# --------------------------------------------------------------------------- parsing


def parse(
    text: str,
    variables: frozenset[str] | set[str],
    *,
    max_length: int = MAX_LENGTH,
    max_nodes: int = MAX_NODES,
) -> Expr:
    """Parse untrusted ``text`` into an :class:`Expr` using only ``variables``; raise ExprError.

    ``max_length``/``max_nodes`` may be raised (never lifted) for answers that are long by
    nature: the laws of task 8.6 (:data:`LAW_LENGTH`, :data:`LAW_NODES`).
    """
    if not isinstance(text, str):
        raise ExprError("the expression must be text")
    if len(text) > max_length:
        raise ExprError(
            f"expression too long ({len(text)} > {max_length} characters)", code="too-long"
        )
    clashes = set(variables) & (CONSTANTS.keys() | FUNCTIONS.keys())
    if clashes:
        raise ValueError(f"variable name {min(clashes)!r} is reserved")
    source = re.sub(r"[\t\r\n]", " ", text).strip()
    if not source:
        raise ExprError("the expression is empty")
    bad = _ALLOWED_CHARS.fullmatch(source)
    if bad is None:
        char = next(c for c in source if not _ALLOWED_CHARS.fullmatch(c))
        raise ExprError(f"character {char!r} is not allowed in an expression")
    _check_parentheses(source)
    source = source.replace("^", "**")
    try:
        tree = ast.parse(source, mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError) as error:
        raise ExprError(
            "cannot read the expression: write products with '*' (2*x, not 2x) "
            "and powers with '^' (x^2)"
        ) from error
    return _Builder(source, frozenset(variables), max_nodes).build(tree.body)


def evaluate_constant(text: str) -> float:
    """Return the value of an untrusted constant expression (``30*sqrt(2)``, ``5/7``) as a float.

    Evaluated node by node in floating point with every intermediate value checked against
    :data:`MAX_MAGNITUDE` (never by sympy, whose exact arithmetic on ``sin(exp(exp(20)))`` does
    not finish); raise ExprError (code ``too-large`` or ``undefined``) when the budget is exceeded.
    """
    return bounded_value(parse(text, frozenset()))


def bounded_value(expr: Expr) -> float:
    """Evaluate a constant tree in floating point within :data:`MAX_MAGNITUDE`; raise ExprError."""
    if expr.variables:
        raise ExprError(f"unknown name {min(expr.variables)!r}: only numbers, pi and e are allowed")
    with np.errstate(all="ignore"):
        return _bounded(expr)


def _bounded(expr: Expr) -> float:
    if isinstance(expr, Binary):
        value = float(expr._eval_values(_bounded(expr.left), _bounded(expr.right)))
    elif isinstance(expr, Call):
        value = float(FUNCTIONS[expr.func](np.asarray(_bounded(expr.arg))))
    elif isinstance(expr, Negative):
        value = -_bounded(expr.operand)
    else:
        value = float(expr._eval({}))
    if math.isnan(value):
        raise ExprError(f"{expr} is not a real number", code="undefined")
    if not abs(value) <= MAX_MAGNITUDE:
        raise ExprError(
            f"a value in the answer is too large ({expr} exceeds {MAX_MAGNITUDE:g})",
            code="too-large",
        )
    return value


def parse_number(text: str) -> sympy.Expr:
    """Parse a constant expression such as ``9.81``, ``1/3`` or ``30*sqrt(2)`` to an exact number."""
    value = parse(text, frozenset()).to_sympy()
    if not (value.is_extended_real and value.is_finite):
        raise ExprError(f"{text!r} is not a finite real number")
    return value


def _folded(expr: Expr, symbols: Mapping[str, sympy.Symbol]) -> sympy.Expr:
    """Convert to sympy with every constant subtree evaluated in bounded floating point."""
    if not expr.variables:
        value = bounded_value(expr)
        if value.is_integer() and abs(value) < 1e15:
            return sympy.Integer(int(value))
        return sympy.Float(value)
    if isinstance(expr, Name):
        return expr._sympy(symbols)
    if isinstance(expr, Negative):
        return -_folded(expr.operand, symbols)
    if isinstance(expr, Call):
        return _SYMPY_FUNCTIONS[expr.func](_folded(expr.arg, symbols))
    if isinstance(expr, Binary):
        a, b = _folded(expr.left, symbols), _folded(expr.right, symbols)
        return _SYMBOLIC_OPS.get(expr.op, operator.pow)(a, b)
    raise TypeError(f"unknown node {expr!r}")


def _check_parentheses(source: str) -> None:
    # Checked on the text, before ast.parse, which would itself choke on 1000 nested levels.
    depth = 0
    for char in source:
        if char == "(":
            depth += 1
            if depth > MAX_DEPTH:
                raise ExprError(f"expression too deeply nested (more than {MAX_DEPTH} levels)")
        elif char == ")":
            depth -= 1
            if depth < 0:
                raise ExprError("unbalanced parentheses: a ')' has no matching '('")
    if depth:
        raise ExprError("unbalanced parentheses: a '(' is not closed")


class _Builder:
    """Turn a whitelisted Python AST into an :class:`Expr`, enforcing every limit on the way."""

    def __init__(self, source: str, variables: frozenset[str], max_nodes: int = MAX_NODES) -> None:
        self.source = source
        self.single_ascii_line = source.isascii() and "\n" not in source and "\r" not in source
        self.variables = variables
        self.nodes = 0
        self.max_nodes = max_nodes

    def build(self, node: ast.expr) -> Expr:
        expr, _ = self._build(node, 1)
        return expr

    def _build(self, node: ast.expr, depth: int) -> tuple[Expr, int]:
        """Return the node and its power degree (product of nested exponents)."""
        if depth > MAX_DEPTH:
            raise ExprError(f"expression too deeply nested (more than {MAX_DEPTH} levels)")
        self.nodes += 1
        if self.nodes > self.max_nodes:
            raise ExprError(f"expression too complex (more than {self.max_nodes} parts)")
        if isinstance(node, ast.Constant):
            return self._number(node), 1
        if isinstance(node, ast.Name):
            return self._name(node.id), 1
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            operand, degree = self._build(node.operand, depth + 1)
            return (Negative(operand) if isinstance(node.op, ast.USub) else operand), degree
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY_OPS:
            return self._binary(node, depth)
        if isinstance(node, ast.Call):
            return self._call(node, depth)
        if isinstance(node, ast.Tuple):
            raise ExprError("a ',' is not allowed here: write decimals with '.', e.g. 0.2")
        raise ExprError(f"{_describe(node)} is not allowed in an expression")

    def _number(self, node: ast.Constant) -> Number:
        value = node.value
        if type(value) not in (int, float):
            raise ExprError(f"{_describe(node)} is not allowed in an expression")
        text = self._segment(node)
        if re.fullmatch(r"[\d.]+[eE][+-]?\d{4,}", text):
            raise ExprError(f"number {text!r} is out of range")
        if not _DECIMAL.fullmatch(text):
            raise ExprError(f"number {text!r} must be written in decimal notation, e.g. 0.25")
        if not math.isfinite(float(text)):
            raise ExprError(f"number {text!r} is too large")
        return Number(text)

    def _segment(self, node: ast.expr) -> str:
        """The source text of a node; a slice where offsets are characters (one ASCII line),
        since ``ast.get_source_segment`` splits the whole source into lines on every call."""
        if self.single_ascii_line:
            return self.source[node.col_offset : node.end_col_offset]
        return ast.get_source_segment(self.source, node) or ""

    def _name(self, name: str) -> Name:
        if name in self.variables or name in CONSTANTS:
            return Name(name)
        if name in FUNCTIONS:
            raise ExprError(f"function {name!r} needs an argument in parentheses, e.g. {name}(x)")
        if not self.variables:
            raise ExprError(f"unknown name {name!r}: only numbers, pi and e are allowed here")
        allowed = ", ".join(sorted(self.variables))
        hint = f"use {allowed}" if len(self.variables) == 1 else f"use one of {allowed}"
        raise ExprError(f"unknown name {name!r}: {hint}")

    def _binary(self, node: ast.BinOp, depth: int) -> tuple[Expr, int]:
        op = _BINARY_OPS[type(node.op)]
        left, left_degree = self._build(node.left, depth + 1)
        right, right_degree = self._build(node.right, depth + 1)
        if op != "^":
            return Binary(op, left, right), max(left_degree, right_degree)
        if left == Name("e") and right.variables:
            return Call("exp", right), right_degree  # e^(-b*t) is exp(-b*t)
        if right.variables:
            raise ExprError("an exponent must be a number, not contain a variable")
        # The exponent subtree has already passed these checks, so evaluating it is cheap.
        exponent = float(right.evaluate({}))
        if not abs(exponent) <= MAX_EXPONENT:  # also rejects nan
            raise ExprError(
                f"exponent too large: it must be between -{MAX_EXPONENT:g} and {MAX_EXPONENT:g}"
            )
        degree = left_degree * max(1, math.ceil(abs(exponent)))
        if degree > MAX_POWER_DEGREE:
            raise ExprError("powers are nested too deeply")
        return Binary(op, left, right), degree

    def _call(self, node: ast.Call, depth: int) -> tuple[Expr, int]:
        if not isinstance(node.func, ast.Name):
            raise ExprError(f"{_describe(node.func)} cannot be called")
        func = node.func.id
        if func not in FUNCTIONS:
            if func in self.variables:
                raise ExprError(f"{func!r} is not a function: write {func}*(...) for a product")
            raise ExprError(f"function {func!r} is not allowed")
        if len(node.args) != 1 or node.keywords or isinstance(node.args[0], ast.Starred):
            raise ExprError(f"function {func!r} takes exactly one argument")
        arg, degree = self._build(node.args[0], depth + 1)
        return Call(func, arg), degree


def _describe(node: ast.AST) -> str:
    """Name a rejected construct in words a student understands."""
    if isinstance(node, ast.Constant):
        return "text in quotes" if isinstance(node.value, str) else f"the value {node.value!r}"
    if isinstance(node, ast.Attribute):
        return f"attribute access '.{node.attr}'"
    if isinstance(node, ast.Lambda):
        return "lambda"
    if isinstance(node, ast.Compare):
        return "a comparison"
    if isinstance(node, ast.BinOp):
        return "the operator " + {ast.FloorDiv: "'//'", ast.Mod: "'%'"}.get(type(node.op), "used")
    return f"'{type(node).__name__}'"


# --------------------------------------------------------------------------- from sympy

_FROM_SYMPY_FUNCTIONS: dict[type, str] = {
    sympy.sin: "sin",
    sympy.cos: "cos",
    sympy.tan: "tan",
    sympy.asin: "asin",
    sympy.acos: "acos",
    sympy.atan: "atan",
    sympy.exp: "exp",
    sympy.log: "log",
    sympy.Abs: "abs",
}


def tidy_number(value: float, ulps: int = 4) -> sympy.Number:
    """Return a computed coefficient as a textbook prints it: an integer when it is one to
    within a few units in the last place (``0.9999999999999999`` → 1), else the shortest
    decimal that is the same number to that precision (``0.09809999999999998`` → 0.0981)."""
    if not math.isfinite(value):
        raise ValueError(f"cannot print {value}")
    close = ulps * math.ulp(value) if value else 0.0
    if abs(value - round(value)) <= close:
        return sympy.Integer(round(value))
    for digits in range(1, 18):
        text = f"{value:.{digits}g}"
        if abs(float(text) - value) <= close:
            return sympy.Float(text)
    return sympy.Float(repr(value))


_DECIMAL_IN_TEXT = re.compile(r"\d+\.\d+(?:[eE][+-]?\d+)?")


def round_decimals(text: str, show: Callable[[float], str]) -> str:
    """Return an expression's text with every decimal in it written by ``show`` (display only:
    a key keeps its full-precision text)."""
    return _DECIMAL_IN_TEXT.sub(lambda m: show(float(m[0])), text)


def polynomial_text(coefficients: Sequence[float], variable: str) -> str:
    """Print c0 + c1 x + c2 x² ... in rising powers as a textbook does (``x - 0.0981*x^2``:
    computed coefficients tidied by :func:`tidy_number`, zero terms left out)."""
    x = sympy.Symbol(variable)
    text = ""
    for power, c in enumerate(coefficients):
        c = tidy_number(float(c))
        if c == 0:
            continue
        term = from_sympy(abs(c) * x**power)
        if not text:
            text = f"-{term}" if c < 0 else term
        else:
            text += f" {'-' if c < 0 else '+'} {term}"
    text = text or "0"
    parse(text, {variable})
    return text


def matrix_text(matrix: sympy.MatrixBase) -> str:
    """Print a matrix row by row, entries as :func:`from_sympy` prints them:
    ``[2*m*r^2, 3*m*r/2; 3*m*r/2, 9*m/2]`` (``;`` ends a row)."""
    rows = ("; ".join(", ".join(from_sympy(sympy.sympify(e)) for e in row)
            for row in [matrix.row(i) for i in range(matrix.rows)]))  # fmt: skip
    return f"[{rows}]"


def from_sympy(expr: sympy.Expr) -> str:
    """Render a sympy expression as text of this language; the text is checked by :func:`parse`."""
    if not isinstance(expr, sympy.Basic):
        raise TypeError(f"expected a sympy expression, got {type(expr).__name__}")
    text = str(_tree_from_sympy(expr))
    parse(text, {symbol.name for symbol in expr.free_symbols}, max_length=LAW_LENGTH,
          max_nodes=LAW_NODES)  # fmt: skip
    return text


def _negate_leading(tree: Expr) -> Expr:
    """Return -tree with the minus on the leftmost factor of a product or quotient."""
    if isinstance(tree, Binary) and tree.op in ("*", "/"):
        return Binary(tree.op, _negate_leading(tree.left), tree.right)
    return Negative(tree)


def _tree_from_sympy(expr: sympy.Basic) -> Expr:
    # Sums are left alone: their sign is a matter of sympy's term order.
    if (expr.is_Number or expr.is_Mul) and expr.could_extract_minus_sign():
        # The minus on the leading factor: -g*t^2/38 (the same number as -(g*t^2/38)).
        return _negate_leading(_tree_from_sympy(-expr))
    if expr.is_Integer:
        return Number(str(int(expr)))
    if expr.is_Rational:
        return Binary("/", Number(str(expr.p)), Number(str(expr.q)))
    if expr.is_Float:
        if not math.isfinite(float(expr)):
            raise ValueError(f"cannot render {expr}")
        return Number(repr(float(expr)))
    if expr == sympy.pi:
        return Name("pi")
    if expr == sympy.E:
        return Name("e")
    if expr.is_Symbol:
        return Name(expr.name)
    if expr.is_Add:
        terms = expr.as_ordered_terms()
        tree = _tree_from_sympy(terms[0])
        for term in terms[1:]:
            if term.could_extract_minus_sign():
                tree = Binary("-", tree, _tree_from_sympy(-term))
            else:
                tree = Binary("+", tree, _tree_from_sympy(term))
        return tree
    if expr.is_Mul:
        numerator, denominator = sympy.fraction(expr)
        if denominator != 1:
            return Binary("/", _tree_from_sympy(numerator), _tree_from_sympy(denominator))
        factors = expr.as_ordered_factors()
        tree = _tree_from_sympy(factors[0])
        for factor in factors[1:]:
            tree = Binary("*", tree, _tree_from_sympy(factor))
        return tree
    if expr.is_Pow:
        base, exponent = expr.args
        if exponent == sympy.Rational(1, 2):
            return Call("sqrt", _tree_from_sympy(base))
        if exponent.could_extract_minus_sign():
            return Binary("/", Number("1"), _tree_from_sympy(base ** (-exponent)))
        return Binary("^", _tree_from_sympy(base), _tree_from_sympy(exponent))
    if type(expr) in _FROM_SYMPY_FUNCTIONS and len(expr.args) == 1:
        return Call(_FROM_SYMPY_FUNCTIONS[type(expr)], _tree_from_sympy(expr.args[0]))
    raise ValueError(f"cannot render {expr} in the answer language")
