"""The safe expression language: what it accepts, what it refuses, and how fast it refuses."""

from __future__ import annotations

import re
import time

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from dynagrade.expr import (
    Binary,
    Call,
    Expr,
    ExprError,
    Name,
    Negative,
    Number,
    from_sympy,
    parse,
    parse_number,
)

X = frozenset({"x"})

# (text, canonical form) — accepted input and how it prints back.
ACCEPTED = [
    ("0.58*x + 0.1*x^2", "0.58*x + 0.1*x^2"),
    ("x*(0.58+0.1*x)", "x*(0.58 + 0.1*x)"),
    ("x**2", "x^2"),
    ("-x^2", "-x^2"),
    ("(-x)^2", "(-x)^2"),
    ("2^-1", "2^-1"),
    ("+x", "x"),
    ("x - (1 - x)", "x - (1 - x)"),
    ("sqrt(2*9.81*x)/3", "sqrt(2*9.81*x)/3"),
    ("x^(1/3)", "x^(1/3)"),
    ("2*pi*x + e", "2*pi*x + e"),
    ("abs(sin(x)) + atan(x)", "abs(sin(x)) + atan(x)"),
    ("  x\n", "x"),
]


@pytest.mark.parametrize(("text", "canonical"), ACCEPTED)
def test_accepted_and_canonical(text: str, canonical: str) -> None:
    expr = parse(text, X)
    assert str(expr) == canonical
    assert parse(str(expr), X) == expr


def _balanced(leaves: int) -> str:
    """Return a sum of ``leaves`` x's as a balanced tree: many nodes, little depth."""
    if leaves == 1:
        return "x"
    half = leaves // 2
    return f"({_balanced(half)}+{_balanced(leaves - half)})"


# (hostile or malformed text, words the message must contain)
REFUSED = [
    ("__import__('os')", "not allowed"),
    ("__import__", "unknown name '__import__'"),
    ("9**9**9**9", "exponent too large"),
    ("2**(3**5)", "exponent too large"),
    ("((((9^10)^10)^10)^10)", "nested too deeply"),
    ("x**x", "exponent must be a number"),
    ("lambda: 1", "not allowed"),
    ("lambda", "cannot read"),
    ("().__class__", "attribute access"),
    ("x.real", "attribute access"),
    ("z + 1", "unknown name 'z': use x"),
    ("open(x)", "function 'open' is not allowed"),
    ("sin", "needs an argument"),
    ("sin(x, 2)", "exactly one argument"),
    ("sin(x=1)", "not allowed"),
    ("x(2)", "not a function"),
    ("2x", "write products with '*'"),
    ("0,2", "decimals with '.'"),
    ("1e999", "too large"),
    ("1e-99999", "out of range"),
    ("0x10", "decimal notation"),
    ("1_000", "decimal notation"),
    ("True", "not allowed"),
    ("1j", "not allowed"),
    ("x // 2", "'//'"),
    ("x if x else 1", "not allowed"),
    ("x < 1", "not allowed"),
    ("(x", "not closed"),
    ("x)", "no matching"),
    ("", "empty"),
    ("x; 1", "not allowed"),
    ("x" * 600, "expression too long (600 > 500 characters)"),
    ("(" * 1000 + "x" + ")" * 1000, "too long"),
    ("(" * 40 + "x" + ")" * 40, "too deeply nested"),
    ("-" * 400 + "x", "too deeply nested"),
    ("+".join(["x"] * 40), "too deeply nested"),  # a flat sum is a chain: at most 30 terms
    (_balanced(101), "too complex"),
    ("\x00\xff\xfe binary", "not allowed"),
    ("x" * 10_000_000, "too long"),
]


@pytest.mark.parametrize(("text", "words"), REFUSED, ids=lambda v: repr(v)[:30])
def test_refused_quickly_with_a_clear_message(text: str, words: str) -> None:
    start = time.perf_counter()
    with pytest.raises(ExprError) as caught:
        parse(text, X)
    assert time.perf_counter() - start < 2.0  # generous guard; typically well under 1 ms
    assert words in str(caught.value)


def test_length_error_has_its_own_code() -> None:
    with pytest.raises(ExprError) as caught:
        parse("x" * 812, X)
    assert caught.value.code == "too-long"
    assert str(caught.value) == "expression too long (812 > 500 characters)"


def test_names_several_variables_in_the_hint() -> None:
    with pytest.raises(ExprError, match="use one of t, x"):
        parse("q", {"t", "x"})


def test_reserved_variable_names_are_a_programming_error() -> None:
    with pytest.raises(ValueError, match="reserved"):
        parse("pi", {"pi"})


def test_evaluate_is_vectorised_and_quiet() -> None:
    expr = parse("sqrt(x) + 1/x", X)
    values = expr.evaluate({"x": np.array([-1.0, 0.0, 4.0])})
    assert np.isnan(values[0]) and np.isnan(values[1])  # domain error, division by zero
    assert values[2] == pytest.approx(2.25)
    assert parse("2^-1", X).evaluate({}) == 0.5  # integers never hit numpy's int power rule


def test_evaluate_needs_every_variable() -> None:
    with pytest.raises(ExprError, match="no value for variable 'x'"):
        parse("x + 1", X).evaluate({})


def test_to_sympy_is_exact() -> None:
    x = sympy.Symbol("x", positive=True)
    assert parse("0.2*x", X).to_sympy({"x": x}) == sympy.Rational(1, 5) * x
    assert parse("1.5e-3", X).to_sympy() == sympy.Rational(3, 2000)
    assert parse("2*pi*e", X).to_sympy() == 2 * sympy.pi * sympy.E


def test_variables() -> None:
    assert parse("sin(x) + pi + e", X).variables == {"x"}
    assert parse("t*x", {"t", "x"}).variables == {"t", "x"}


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("9.81", sympy.Rational(981, 100)),
        ("1/3", sympy.Rational(1, 3)),
        ("30*sqrt(2)", 30 * sympy.sqrt(2)),
        ("-0.5", sympy.Rational(-1, 2)),
    ],
)
def test_parse_number(text: str, value: sympy.Expr) -> None:
    assert parse_number(text) == value


@pytest.mark.parametrize("text", ["0,2", "x", "1/0", "sqrt(-1)", "log(0)"])
def test_parse_number_refuses(text: str) -> None:
    with pytest.raises(ExprError):
        parse_number(text)


x_, t_ = sympy.symbols("x t")


@pytest.mark.parametrize(
    "expr",
    [
        sympy.Rational(1, 3) * x_**2 - sympy.Float(0.58) * x_ + 3,
        30 * sympy.sqrt(2),
        -sympy.Rational(1, 3),
        sympy.exp(-t_) * sympy.sin(2 * sympy.pi * t_),
        x_ ** sympy.Rational(-1, 2),
        x_ ** sympy.Rational(1, 3) + sympy.Abs(x_ - 1),
        -2 * x_ / (x_ + 1),
        sympy.log(x_) * sympy.E + sympy.acos(x_ / 2),
    ],
)
def test_from_sympy_round_trip(expr: sympy.Expr) -> None:
    symbols = {symbol.name: symbol for symbol in expr.free_symbols}
    text = from_sympy(expr)
    back = parse(text, set(symbols)).to_sympy(symbols)
    assert sympy.simplify(back - expr) == 0


def test_from_sympy_refuses_what_the_language_lacks() -> None:
    with pytest.raises(ValueError):
        from_sympy(sympy.I * x_)
    with pytest.raises(TypeError):
        from_sympy("x + 1")  # text must go through parse, never sympify


# --------------------------------------------------------------------------- property

_leaves = st.one_of(
    st.sampled_from([Name("x"), Name("pi"), Name("e")]),
    st.from_regex(r"(0|[1-9][0-9]{0,3})(\.[0-9]{1,3})?", fullmatch=True).map(Number),
)


def _extend(children: st.SearchStrategy[Expr]) -> st.SearchStrategy[Expr]:
    return st.one_of(
        children.map(Negative),
        st.builds(Binary, st.sampled_from(["+", "-", "*", "/"]), children, children),
        st.builds(Binary, st.just("^"), children, st.sampled_from([Number("2"), Number("0.5")])),
        st.builds(Call, st.sampled_from(["sin", "sqrt", "exp", "abs"]), children),
    )


@settings(max_examples=200, deadline=None)
@given(st.recursive(_leaves, _extend, max_leaves=12))
def test_str_parse_round_trip(expr: Expr) -> None:
    try:
        parsed = parse(str(expr), X)
    except ExprError as error:
        # Only the limits may refuse a generated tree (e.g. nested powers).
        assert "nested" in str(error) or "complex" in str(error)
        return
    assert parsed == expr


# --------------------------------------------------------------------------- keys as a textbook prints them

_t, _g, _m, _b, _x, _p = sympy.symbols("t g m b x P", positive=True)
TEXTBOOK = [
    (-_g * _t**2 / 38 + _t, "-g*t^2/38 + t"),
    (sympy.exp(-22 * _b * _t / (19 * _m)), "exp(-22*b*t/(19*m))"),
    (-(_b * _x) + _g * _m / 2, "-b*x + g*m/2"),
    (-2 * sympy.sqrt(3) * _p - 11 * _g * _m, "-2*sqrt(3)*P - 11*g*m"),
    (-sympy.Rational(3, 2) * _x / _m, "-3*x/(2*m)"),
    (-(_x**2), "-x^2"),
    (-(_x + 1) * _g, "g*(-x - 1)"),
]


@pytest.mark.parametrize(("expr", "text"), TEXTBOOK)
def test_from_sympy_prints_a_negative_product_without_parentheses(expr, text) -> None:  # type: ignore[no-untyped-def]
    assert from_sympy(expr) == text
    back = parse(text, {s.name for s in expr.free_symbols}).to_sympy()
    plain = expr.xreplace({s: sympy.Symbol(s.name) for s in expr.free_symbols})
    assert sympy.simplify(back - plain) == 0


@pytest.mark.parametrize(
    ("value", "printed"),
    [(0.9999999999999999, "1"), (-2.0000000000000004, "-2"), (0.09809999999999998, "0.0981"),
     (0.30000000000000004, "0.3"), (6.2831853070000005e-09, "6.283185307e-09"), (0.125, "0.125")],
)  # fmt: skip
def test_tidy_number(value: float, printed: str) -> None:
    from dynagrade.expr import tidy_number

    tidy = tidy_number(value)
    assert from_sympy(tidy) == printed
    assert float(tidy) == pytest.approx(value, rel=1e-15)


@pytest.mark.parametrize(
    ("coefficients", "text"),
    [((0, 0.9999999999999999, 0.09809999999999998), "x + 0.0981*x^2"),
     ((0, 0.5, -0.0654), "0.5*x - 0.0654*x^2"), ((0, -1.0, -0.2), "-x - 0.2*x^2"),
     ((0, 0, 0), "0"), ((2.0, 0, 1.5), "2 + 1.5*x^2")],
)  # fmt: skip
def test_polynomial_text(coefficients: tuple[float, ...], text: str) -> None:
    from dynagrade.expr import polynomial_text

    assert polynomial_text(coefficients, "x") == text


def test_matrix_text() -> None:
    from dynagrade.expr import matrix_text

    r = sympy.Symbol("r", positive=True)
    mass = sympy.Matrix([[2 * _m * r**2, 3 * _m * r / 2], [3 * _m * r / 2, -9 * _m / 2]])
    assert matrix_text(mass) == "[2*m*r^2, 3*m*r/2; 3*m*r/2, -9*m/2]"
    assert matrix_text(sympy.Matrix([_p, 3 * _g * _m])) == "[P; 3*g*m]"


NOT_TEXTBOOK = {
    "sin² + cos²": r"(sin|cos)\(([^()]*)\)\^2 \+ (sin|cos)\(\2\)\^2",
    "1.0*": r"(?<![\d.])1\.0\*|\*1\.0(?![\d])",
    "x/1": r"/1(?![\d.])",
    "double sign": r"--|\+ -|- -|\+-|-\+",
    "round-off in a float": r"\d\.\d*(\d)\1{5,}",
    "angle in radians of degrees": r"(sin|cos|tan)\([^()]*pi/\d+[^()]*\)|pi\*\w+/180",
    "negated product in parentheses": r"-\((?:[\w.']+[*/^])*[\w.']+\)",
    "code power": r"\*\*",
}
"""Forms a textbook would not print (the grader compares numbers; the key is for people)."""


def key_texts(task: str, scene: object) -> list[tuple[str, str]]:
    """Return (answer or "step", text) of every expression, equation and step of a key."""
    from dynagrade.tasks.registry import tasks

    key = tasks()[task].answer_key(scene)
    out = []
    for name, answer in key.answers.items():
        if getattr(answer, "expr", None):
            out.append((name, answer.expr))  # type: ignore[attr-defined]
        out += [(name, e) for e in getattr(answer, "equations", ())]
    return out + [("step", s.text) for s in key.steps]


def unprintable(task: str, scene: object) -> list[str]:
    return [f"{name}: {form}: {text[:120]}" for name, text in key_texts(task, scene)
            for form, pattern in NOT_TEXTBOOK.items() if re.search(pattern, text)]  # fmt: skip


@pytest.mark.parametrize(("form", "bad"), [
    ("sin² + cos²", "g*m*cos(7*pi/36)/(sin(7*pi/36)^2 + cos(7*pi/36)^2)"),
    ("1.0*", "1.0*x + 2"), ("x/1", "a/1 + b"), ("double sign", "a - -b"),
    ("round-off in a float", "0.9999999999999999*x"), ("round-off in a float", "0.3333333*Q"),
    ("angle in radians of degrees", "sin(7*pi/36)*P"), ("angle in radians of degrees", "cos(pi*psi/180)"),
    ("negated product in parentheses", "-(g*t^2/38) + t"), ("code power", "x**2"),
])  # fmt: skip
def test_the_scan_sees_each_form(form: str, bad: str) -> None:
    assert re.search(NOT_TEXTBOOK[form], bad)
    assert not re.search(NOT_TEXTBOOK[form], "-g*t^2/38 + sqrt(3)*Q/2 - 0.0981*x^2 + sin(psi°)")


SAMPLE_KEYS = [("8.1", "22"), ("8.1", "3"), ("8.3", "20"), ("8.3", "29"), ("8.3", "example"),
               ("8.5", "30"), ("8.6", "2"), ("8.6", "4"), ("8.6", "24"), ("8.6", "1")]  # fmt: skip


@pytest.mark.parametrize(("task", "variant"), SAMPLE_KEYS)
def test_sample_keys_print_as_a_textbook(task: str, variant: str) -> None:
    from dynagrade.tasks.registry import tasks

    assert not unprintable(task, tasks()[task].load(variant))


def test_authored_keys_print_as_a_textbook() -> None:
    from pathlib import Path

    from dynagrade.tasks.registry import tasks

    for name in ("handle", "travel"):
        path = Path(__file__).parent / "scenes" / "screw83" / f"{name}.yaml"
        assert not unprintable("8.3", tasks()["8.3"].load_file(path))


@pytest.mark.slow
def test_every_key_prints_as_a_textbook() -> None:
    """Every expression, equation and step of every bundled variant of every task."""
    from dynagrade.tasks.registry import tasks

    bad = {(t, v): found for t, task in tasks().items() for v in task.variant_ids()
           if (found := unprintable(t, task.load(v)))}  # fmt: skip
    assert not bad
