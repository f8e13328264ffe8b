"""Equations of motion (8.6): equivalent systems are right, broken ones are named; the tables are
the documentation of how a system is graded."""

from __future__ import annotations

import math
import time

import pytest
from pydantic import ValidationError

from dynagrade.grading.equations import (
    MAX_TEXT_LENGTH,
    SAMPLES,
    EquationsAnswer,
    compare_equations,
    plain_names,
    sample_env,
    student_notation,
)
from dynagrade.grading.quantity import AnswerInvalid
from dynagrade.models import Tolerance

# A cart (mass m1, pushed by P) with a pendulum (point mass m2 on a rod of length l).
EQ1 = "(m1+m2)*x'' + m2*l*phi''*cos(phi) - m2*l*phi'^2*sin(phi) = P"
EQ2 = "l*phi'' + x''*cos(phi) + g*sin(phi) = 0"

CART = EquationsAnswer(
    name="eqs",
    label="equations of motion",
    equations=(EQ1, EQ2),
    coordinates=("x", "phi"),
    parameters={
        "m1": (0.5, 5.0),
        "m2": (0.5, 5.0),
        "l": (0.3, 2.0),
        "g": (9.81, 9.81),
        "P": (-20, 20),
    },
    state_ranges={"x": (-1, 1), "x'": (-2, 2), "phi": (-math.pi, math.pi), "phi'": (-3, 3)},
)

# A linear system with constant coefficients: two masses, a damper b and a spring c.
LINEAR = EquationsAnswer(
    name="eqs",
    label="equations of motion",
    equations=("3*m*x1'' + 2*m*x2'' = P - b*x1'", "2*m*x1'' + 4*m*x2'' = -c*x2"),
    coordinates=("x1", "x2"),
    parameters={"m": (0.5, 5.0), "b": (0.1, 3.0), "c": (10, 200), "P": (5, 50)},
    state_ranges={"x1": (-0.5, 0.5), "x1'": (-2, 2), "x2": (-0.5, 0.5), "x2'": (-2, 2)},
)

X_SOLVED = "x'' = (P + m2*l*phi'^2*sin(phi) + m2*g*sin(phi)*cos(phi))/(m1 + m2*sin(phi)^2)"
PHI_SOLVED = (
    "phi'' = -(cos(phi)*(P + m2*l*phi'^2*sin(phi) + m2*g*sin(phi)*cos(phi))"
    "/(m1 + m2*sin(phi)^2) + g*sin(phi))/l"
)

# (answer, submission, status, note)
CASES = [
    # --- equivalent forms of the cart with a pendulum
    (CART, f"{EQ1}\n{EQ2}", "correct", "correct"),
    (CART, f"{EQ1}; {EQ2}", "correct", "correct"),
    (CART, f"{EQ2}\n{EQ1}", "correct", "correct"),  # swapped
    (
        CART,
        "2*(m1+m2)*x'' + 2*m2*l*phi''*cos(phi) - 2*m2*l*phi'^2*sin(phi) = 2*P\n"
        "2*l*phi'' + 2*x''*cos(phi) + 2*g*sin(phi) = 0",
        "correct",
        "correct",
    ),  # both scaled by 2
    (CART, f"{EQ1}\n-3.5*l*phi'' - 3.5*x''*cos(phi) = 3.5*g*sin(phi)", "correct", "correct"),
    (
        CART,
        "(m1+m2)*x'' + m2*l*phi''*cos(phi) - m2*l*phi'^2*sin(phi)"
        " - m2*l*(l*phi'' + x''*cos(phi) + g*sin(phi)) = P\n" + EQ2,
        "correct",
        "correct",
    ),  # the second times m2*l subtracted from the first
    (
        CART,
        "(m1+m2)*x'' + m2*l*phi''*cos(phi) - m2*l^2*phi'' - m2*l*x''*cos(phi)"
        " - m2*l*phi'^2*sin(phi) - m2*l*g*sin(phi) = P\n" + EQ2,
        "correct",
        "correct",
    ),  # ... expanded
    (CART, f"{X_SOLVED}\nphi'' = -(x''*cos(phi) + g*sin(phi))/l", "correct", "correct"),
    (CART, f"{X_SOLVED}\n{PHI_SOLVED}", "correct", "correct"),  # solved for the accelerations
    (CART, f"{PHI_SOLVED}\n{X_SOLVED}", "correct", "correct"),
    (
        CART,
        "  (m1 + m2) * x''+m2*l*phi''*cos( phi )-m2*l*phi'*phi'*sin(phi)=P ;\r\n"
        "\n0 = l*phi''+x''*cos(phi)+g*sin(phi);",
        "correct",
        "correct",
    ),  # spacing, CRLF, blank line, trailing ';', phi'*phi', everything on the right
    (CART, EQ1.replace("^", "**") + "\n" + EQ2, "correct", "correct"),  # ** for a power
    (CART, EQ1.replace("'", "′") + "\n" + EQ2.replace("''", "″"), "correct", "correct"),
    (CART, f"{EQ1}\n{EQ2}".replace("'", "’"), "correct", "correct"),  # a word processor's quote
    # --- wrong physics
    (CART, f"{EQ1}\nl*phi'' + x''*cos(phi) - g*sin(phi) = 0", "wrong", "wrong-value"),  # gravity
    (
        CART,
        f"(m1+m2)*x'' + m2*l*phi''*cos(phi) = P\n{EQ2}",
        "wrong",
        "wrong-value",
    ),  # Coriolis (centripetal) term forgotten
    (CART, f"{EQ1}\nl*phi'' + x''*cos(phi) + g*sin(phi) = P", "wrong", "wrong-value"),
    (CART, f"{EQ1}\nl*phi'' + x''*sin(phi) + g*sin(phi) = 0", "wrong", "wrong-value"),
    (CART, f"{EQ1}\n{EQ1}", "wrong", "singular"),  # the same equation twice
    (CART, f"{EQ1}\n2*l*phi''*0 + m2*x''*0 + x'' + phi'' = 0", "wrong", "wrong-value"),
    (CART, f"{EQ1}\nx''*phi'' = g", "wrong", "nonlinear"),
    (CART, f"{EQ1}\nl*sin(phi'') = g", "wrong", "nonlinear"),
    (CART, f"{EQ1}\nl*phi''^2 + x'' = g", "wrong", "nonlinear"),
    (CART, f"{EQ1}\nl*phi'' + x''*cos(phi) = sqrt(x)", "wrong", "undefined"),  # x < 0 sampled
    (CART, f"{EQ1}\nphi'' - phi'' + x'' = 0", "wrong", "wrong-value"),  # phi'' = 0 there
    (CART, "(m1+m2)*x'' = P\nphi'' - phi'' + x'' = 0", "wrong", "singular"),  # phi'' cancels
    (CART, f"{EQ1}\nm1*phi' = P", "wrong", "singular"),  # no acceleration in equation 2
    (CART, "(m1+m2)*x'' = P\nm1*phi' = P", "invalid", "missing-acceleration"),
    (CART, f"{EQ1}\nl*phi'' + phi''*0 = g + 0*x''", "wrong", "wrong-value"),
    # --- cannot be read
    (CART, EQ1, "invalid", "equation-count"),  # one equation only
    (CART, f"{EQ1}\n{EQ2}\nx'' = 0", "invalid", "equation-count"),  # three
    (CART, "\n".join([EQ2] * 5), "invalid", "equation-count"),
    (CART, f"{EQ1}\n{EQ2} + z", "invalid", "unparsable"),  # unknown symbol
    (CART, f"{EQ1}\nl*phi'' + x''*cos(phi) + g*sin(phi)", "invalid", "no-equals"),
    (CART, f"{EQ1}\nl*phi'' + x''*cos(phi) == -g*sin(phi)", "invalid", "no-equals"),
    (CART, f"{EQ1}\nl*phi'' = -x''*cos(phi) = g*sin(phi)", "invalid", "no-equals"),
    (CART, "x'' = 0\nx'' = 1", "invalid", "missing-acceleration"),
    (CART, f"{EQ1}\nl*z'' + x''*cos(phi) = 0", "invalid", "unparsable"),
    (CART, f"{EQ1}\nl*phi''' + x''*cos(phi) = 0", "invalid", "unparsable"),
    (CART, f"{EQ1}\nl'*phi'' + x''*cos(phi) = 0", "invalid", "unparsable"),
    (CART, f'{EQ1}\nl*phi" + x"*cos(phi) = 0', "invalid", "unparsable"),
    (CART, f"{EQ1}\nl*(phi)'' + x''*cos(phi) = 0", "invalid", "unparsable"),
    (CART, f"{EQ1}\nl*phi''2 + x''*cos(phi) = 0", "invalid", "unparsable"),
    (CART, f"{EQ1}\n2l*phi'' + x''*cos(phi) = 0", "wrong", "wrong-value"),  # 2l is 2*l
    (CART, f"{EQ1}\nl*phi'' + x''cos(phi) = 0", "invalid", "unparsable"),
    (CART, f"{EQ1}\nl*phi__dd + x''*cos(phi) = 0", "invalid", "unparsable"),
    (CART, f"{EQ1}\nl*phi'' + x''*cos(phi) = 1,5", "wrong", "wrong-value"),  # 1,5 is 1.5
    (CART, "", "missing", "missing"),
    (CART, " \n ; ", "missing", "missing"),
    (CART, None, "missing", "missing"),
    (CART, 42, "invalid", "unparsable"),
    # --- hostile input: rejected at once
    (CART, "__import__('os').system('ls') = 0\nphi'' = 0", "invalid", "unparsable"),
    (CART, f"{EQ1}\nphi'' = ().__class__", "invalid", "unparsable"),
    (CART, f"{EQ1}\nphi'' = 9**9**9**9", "invalid", "unparsable"),
    (CART, f"{EQ1}\nphi''^9^9^9 = 0", "invalid", "unparsable"),
    (CART, f"{EQ1}\nphi'' = " + "(" * 100 + "g" + ")" * 100, "invalid", "unparsable"),
    (CART, f"{EQ1}\nphi'' = {'+'.join(['g'] * 300)}", "invalid", "too-long"),
    (CART, f"{EQ1}\nphi'' = {'+'.join(['g'] * 120)}", "invalid", "unparsable"),  # > 200 nodes
    (CART, "x" * 10_000, "invalid", "too-long"),
    (CART, f"{EQ1}\n{EQ2}" + " " * MAX_TEXT_LENGTH, "invalid", "too-long"),
    (
        CART,
        f"{EQ1}\n((x''+phi''+x'+phi'+m1+m2+l+g+P)^10)^10 = 0",
        "wrong",
        "nonlinear",
    ),  # a power of degree 100 in the accelerations is not expanded
    (
        CART,
        f"{EQ1}\nl*phi'' + x''*cos(phi) + ((x'+phi'+x+phi+m1+m2+l+g+P)^10)^10 = 0",
        "wrong",
        "wrong-value",
    ),
    (
        CART,
        "1e200*((m1+m2)*x'' + m2*l*phi''*cos(phi) - m2*l*phi'^2*sin(phi)) = 1e200*P\n"
        "1e-200*(l*phi'' + x''*cos(phi)) = -1e-200*g*sin(phi)",
        "correct",
        "correct",
    ),  # wildly scaled equations are still independent
    (CART, "(x''+phi'')*(m1+m2)^10*(l+g)^10*(P+m1)^10 = 1\nphi'' = 0", "wrong", "wrong-value"),
    # --- a linear system with constant coefficients
    (LINEAR, "3*m*x1'' + 2*m*x2'' = P - b*x1'\n2*m*x1'' + 4*m*x2'' = -c*x2", "correct", "correct"),
    (
        LINEAR,
        "5*m*x1'' + 6*m*x2'' = P - b*x1' - c*x2; 2*m*x1'' + 4*m*x2'' + c*x2 = 0",
        "correct",
        "correct",
    ),  # the sum of both, and the second
    (
        LINEAR,
        "x1'' = (2*(P - b*x1') + c*x2)/(4*m); x2'' = -(3*c*x2 + 2*(P - b*x1'))/(8*m)",
        "correct",
        "correct",
    ),  # solved
    (
        LINEAR,
        "1.5*x1'' + x2'' = (P - b*x1')/(2*m)\nx1'' + 2*x2'' = -c*x2/(2*m)",
        "correct",
        "correct",
    ),
    (LINEAR, "3*m*x1'' + 2*m*x2'' = P - b*x1'\n2*m*x1'' + 4*m*x2'' = c*x2", "wrong", "wrong-value"),
    (LINEAR, "3*m*x1'' + 2*m*x2'' = P\n2*m*x1'' + 4*m*x2'' = -c*x2", "wrong", "wrong-value"),
    (
        LINEAR,
        "3*m*x1'' + 2*m*x2'' = P - b*x1'\n2*m*x1'' + 2*m*x2'' = -c*x2",
        "wrong",
        "wrong-value",
    ),
    (LINEAR, "3*m*x1'' + 2*m*x2'' = P - b*x1'\n6*m*x1'' + 4*m*x2'' = -c*x2", "wrong", "singular"),
    (
        LINEAR,
        "3*m*x1'' + 2*m*x2'' = P - b*x1'\n2*m*x1'' + 4*m*x2'' = -c*x",
        "invalid",
        "unparsable",
    ),
    (LINEAR, "3*m*x1'' + 2*m*x2'' = P - b*x1'", "invalid", "equation-count"),
]


@pytest.mark.parametrize(("answer", "raw", "status", "note"), CASES)
def test_compare_equations(answer: EquationsAnswer, raw: object, status: str, note: str) -> None:
    start = time.perf_counter()
    verdict = compare_equations(answer, raw)
    assert time.perf_counter() - start < 2.0
    assert (verdict.status, verdict.note) == (status, note), verdict.message
    assert verdict.score == (answer.weight if status == "correct" else 0.0)
    # Messages speak the student's notation and never show the reference.
    if not (isinstance(raw, str) and "__" in raw):
        assert "__d" not in verdict.message
    assert "m2*l*phi'^2" not in verdict.message


MESSAGES = [
    (f"{EQ1}\n{EQ2} + z", "unknown name 'z'"),
    (f"{EQ1}\n{EQ2} + z", "phi''"),  # the hint lists the names in primes
    (EQ1, "expected 2 equations, one per coordinate (x, phi); got 1"),
    ("(m1+m2)*x'' = P\nm1*phi' = P", "phi'' does not appear in your equations"),
    (f"{EQ1}\nm1*phi' = P", "equation 2 contains no acceleration"),
    ("(m1+m2)*x'' = P\nphi'' - phi'' + x'' = 0", "phi'' cancels out"),
    (f"{EQ1}\nl*phi'' + x''*cos(phi)", "equation 2 must contain exactly one '='"),
    (f"{EQ1}\nl*z'' = 0", "a prime can only follow a coordinate (x, phi), not 'z'"),
    (f"{EQ1}\nl*phi''' = 0", "only first and second derivatives belong here: phi'''"),
    (f'{EQ1}\nl*phi" = 0', "two primes"),
    (f"{EQ1}\nl*phi''2 = 0", "write an operator after phi''"),
    (f"{EQ1}\nphi''(l) = 0", "is not a function: write phi''*(...)"),
    ("__import__('os') = 0\nphi'' = 0", "names with '__' are not allowed"),
    (f"{EQ1}\nl*phi'' + x''*cos(phi) - g*sin(phi) = 0", "x'' implied by your equations differs"),
    (f"{EQ1}\n{EQ1}", "not independent"),
    (f"{EQ1}\nx''*phi'' = g", "linear in the accelerations"),
    (f"{EQ1}\nl*phi'' + x''*cos(phi) = sqrt(x)", "undefined at x = "),
]


@pytest.mark.parametrize(("raw", "fragment"), MESSAGES)
def test_messages_are_clear(raw: str, fragment: str) -> None:
    assert fragment in compare_equations(CART, raw).message


PRIMES = [
    ("x'' + x' + x", "x__dd + x__d + x"),
    ("phi'^2*sin(phi)", "phi__d^2*sin(phi)"),
    ("x1''-x2'", "x1__dd-x2__d"),
    ("x′′ + x″ + x′", "x__dd + x__dd + x__d"),
    ("xi' + x'", "xi__d + x__d"),  # a coordinate that starts like another one
]


@pytest.mark.parametrize(("text", "plain"), PRIMES)
def test_plain_names(text: str, plain: str) -> None:
    assert plain_names(text, ("x", "phi", "x1", "x2", "xi")) == plain
    assert student_notation(plain).replace("''", "'").replace("'", "") == plain.replace(
        "__dd", ""
    ).replace("__d", "")


@pytest.mark.parametrize("text", ["m'", "x'''", "(x)'", "x'y", "'x'", "x__d", 'x"', "2x'"])
def test_plain_names_rejects(text: str) -> None:
    with pytest.raises(AnswerInvalid):
        plain_names(text, ("x",))


def test_student_notation() -> None:
    assert student_notation("use x__dd, x1__d or phi") == "use x'', x1' or phi"


def test_sampling_is_deterministic_and_physical() -> None:
    env = sample_env(CART)
    assert SAMPLES >= 20
    assert all(len(values) == SAMPLES for values in env.values())
    assert env["m1"].min() >= 0.5 and env["m1"].max() <= 5.0
    assert env["phi"].min() >= -math.pi and env["phi"].max() <= math.pi
    assert (env["g"] == 9.81).all()
    # The same answer written with its dicts in another order samples the same points.
    shuffled = CART.model_copy(
        update={
            "parameters": dict(reversed(CART.parameters.items())),
            "state_ranges": dict(reversed(CART.state_ranges.items())),
        }
    )
    again = sample_env(shuffled)
    assert all((again[name] == env[name]).all() for name in env)
    raw = f"{EQ1}\nl*phi'' + x''*cos(phi) - g*sin(phi) = 0"
    assert compare_equations(CART, raw) == compare_equations(shuffled, raw)


def test_tolerance_applies() -> None:
    # 1 % off in the gravity term passes a 5 % tolerance and fails a 0.1 % one.
    raw = f"{EQ1}\nl*phi'' + x''*cos(phi) + 0.99*g*sin(phi) = 0"
    loose = CART.model_copy(update={"tolerance": Tolerance(rel=0.05)})
    tight = CART.model_copy(update={"tolerance": Tolerance(rel=0.001)})
    assert compare_equations(loose, raw).status == "correct"
    assert compare_equations(tight, raw).status == "wrong"


def test_expected_shows_the_reference_and_weight_counts() -> None:
    heavy = CART.model_copy(update={"weight": 3.0})
    verdict = compare_equations(heavy, f"{EQ2}\n{EQ1}")
    assert verdict.score == 3.0
    assert verdict.expected == f"{EQ1}; {EQ2}"


def test_one_degree_of_freedom() -> None:
    spring = EquationsAnswer(
        name="eq",
        label="x''",
        equations=("m*x'' + c*x = 0",),
        coordinates=("x",),
        parameters={"m": (1, 2), "c": (10, 20)},
        state_ranges={"x": (-1, 1), "x'": (-1, 1)},
    )
    assert compare_equations(spring, "x'' = -c*x/m").status == "correct"
    assert compare_equations(spring, "x'' = c*x/m").status == "wrong"
    assert "expected 1 equation," in compare_equations(spring, "x''=0; x''=1").message


BAD_ANSWERS = [
    {"state_ranges": {"x": (-1, 1), "phi": (-1, 1), "x'": (-1, 1)}},  # phi' missing
    {"state_ranges": {**CART.state_ranges, "z": (0, 1)}},
    {"equations": (EQ1,)},
    {"coordinates": ("x", "x"), "state_ranges": {"x": (0, 1), "x'": (0, 1)}},
    {"parameters": {**CART.parameters, "x": (0, 1)}},  # a coordinate as a parameter
    {"parameters": {**CART.parameters, "e": (0, 1)}},  # reserved
    {"parameters": {**CART.parameters, "m__d": (0, 1)}},
    {"parameters": {**CART.parameters, "m3": (2, 1)}},  # low > high
    {"parameters": {**CART.parameters, "m3": (0, math.inf)}},
]


@pytest.mark.parametrize("change", BAD_ANSWERS)
def test_answer_record_is_checked(change: dict[str, object]) -> None:
    with pytest.raises(ValidationError):
        EquationsAnswer.model_validate({**CART.model_dump(), **change})


@pytest.mark.parametrize(
    "equations",
    [
        (EQ1, "l*phi'' + x''*cos(phi) + q*sin(phi) = 0"),  # unknown name
        (EQ1, EQ1),  # singular
        (EQ1, "l*phi''^2 = 0"),  # nonlinear
    ],
)
def test_a_broken_reference_is_an_error_not_a_verdict(equations: tuple[str, str]) -> None:
    broken = CART.model_copy(update={"equations": equations})
    with pytest.raises(ValueError, match="reference of 'eqs'"):
        compare_equations(broken, f"{EQ1}\n{EQ2}")
