"""Task 8.6: Lagrange's equations of every variant, two methods each, and their grading."""

from __future__ import annotations

import functools
from pathlib import Path

import mpmath
import pytest
import sympy as sp
from typer.testing import CliRunner

from dynagrade.cli import app
from dynagrade.grading.compare import compare_expression
from dynagrade.grading.equations import compare_equations, split_equations
from dynagrade.models import Answer, EquationsAnswer, ExpressionAnswer
from dynagrade.tasks.t86 import TASK, check_file, solve
from dynagrade.tasks.t86.solver import answers
from tests.sweep import variants

DIR = Path(__file__).resolve().parents[1] / "variants" / "8.6"
VARIANTS = TASK.variant_ids()
m, r, g, L, l0, b, P, M = sp.symbols("m r g L l0 b P M", positive=True)


def path(variant: str) -> Path:
    return TASK.load(variant)


@functools.cache
def key_answers(variant: str) -> dict[str, Answer]:
    """The key's answers of a variant, built once per worker (the example's take ~3 s): the
    tests below only read them."""
    return answers(path(variant))


@pytest.mark.slow  # dynagrade check in CI runs these checks on every variant
@pytest.mark.parametrize("variant", VARIANTS)
def test_every_check_passes(variant: str) -> None:
    """Both methods (ours vs sympy.physics.mechanics; closed form vs integration) and the
    table's constraints, on every variant."""
    failed = [f"{c.name}: {c.message}" for c in check_file(path(variant)) if not c.ok]
    assert not failed


@pytest.mark.parametrize("variant", variants(VARIANTS))
def test_equivalent_systems_grade_as_right_and_a_slip_as_wrong(variant: str) -> None:
    key = key_answers(variant)["equations"]
    assert isinstance(key, EquationsAnswer)
    first, second = key.equations
    scaled = f"2*({first.split('=')[0]}) = 2*({first.split('=')[1]}); {second}"
    summed = (f"{first.split('=')[0]} + {second.split('=')[0]} = "
              f"{first.split('=')[1]} + {second.split('=')[1]}; {second}")  # fmt: skip
    assert compare_equations(key, "; ".join(key.equations)).status == "correct"
    assert compare_equations(key, scaled).status == "correct"
    assert compare_equations(key, summed).status == "correct"
    # Forgetting a whole right-hand side is wrong (unless it is identically zero).
    left = first.split("=")[0]
    if first.split("=")[1].strip() != "0":
        assert compare_equations(key, f"{left} = 0; {second}").status == "wrong"


@pytest.mark.parametrize("variant", variants(VARIANTS))
def test_laws_grade_as_right_and_off_by_ten_percent_as_wrong(variant: str) -> None:
    laws = [a for a in key_answers(variant).values() if isinstance(a, ExpressionAnswer)]
    sol = solve(path(variant))
    assert (sol.laws is None) == (not laws)
    for law in laws:
        assert compare_expression(law, law.expr).status == "correct"
        if "t" in law.expr:
            assert compare_expression(law, f"1.1*({law.expr})").status == "wrong"


# --------------------------------------------------------------------------- the worked example


def test_example_kinetic_energy_and_forces_body_by_body() -> None:
    """Fig. 123 rebuilt: A q'' = Q with the book's bodies, recomputed.

    Book slips (the test asserts the true values):
    * T is printed (m/16)[75 ẋ1² + …]; the printed T1…T7 sum to 91 ẋ1²/16·m (T3 = m ẋ1² of the
      heavy thread is left out of the sum), so A11 = 91/8 m, not 75/8 m;
    * δA(m3 g) is printed (m3 g/L)(x1 + l0/2) δx1; the hanging part is l0 + x1 long, so it is
      (m3 g/L)(x1 + l0) δx1 — the book's final equation (2 l0/L) agrees with this.
    """
    sol = solve(path("example"))
    s3 = sp.sqrt(3)
    expected_a = sp.Matrix([[sp.Rational(91, 8) * m, (11 - 2 * s3) / 8 * m],
                            [(11 - 2 * s3) / 8 * m, (99 - 4 * s3) / 8 * m]])  # fmt: skip
    assert sp.simplify(sol.eom.mass - expected_a) == sp.zeros(2, 2)
    # The printed T, coefficient by coefficient: T1 + T2 + T4 + T5 + T6 + T7 + T3.
    t11 = sp.Rational(3, 2) + sp.Rational(1, 2) + 2 + sp.Rational(1, 2) + sp.Rational(3, 16) + 1
    assert t11 == sp.Rational(91, 16)  # the book prints 75/16
    x1 = sol.eom.model.q[0]
    x1d = sol.eom.model.qd[0]
    q1 = sp.Rational(11, 4) * m * g - b * x1d - M / r + 2 * m * g / L * (x1 + l0)
    q2 = P - m * g / 4 - M / r
    assert sp.simplify(sol.eom.rhs - sp.Matrix([q1, q2])) == sp.zeros(2, 1)


def test_example_reduced_equation_coefficients() -> None:
    """x1'' + 2n x1' - c x1 = a after eliminating x2''.

    Printed: n = 0,0538 b/m, c = 0,215 g/L (they follow from the slip A11 = 75/8 m); with the
    true A11 = 91/8 m: n = 0.04426 b/m, c = 0.1770 g/L; x2'' = k - 0,0818 x1'' is right.
    """
    a = solve(path("example")).eom.mass / m
    reduced = a[0, 0] - a[0, 1] ** 2 / a[1, 1]
    assert float(1 / (2 * reduced)) == pytest.approx(0.04426, abs=5e-5)
    assert float(2 / reduced) == pytest.approx(0.1770, abs=5e-4)
    assert float(a[0, 1] / a[1, 1]) == pytest.approx(0.0818, abs=5e-5)
    assert float(8 / (99 - 4 * sp.sqrt(3))) == pytest.approx(0.0869, abs=5e-5)  # k's factor
    # The book's own n and c, from its A11 = 75/8: the slip explains the printed numbers.
    slip = sp.Rational(75, 8) - a[0, 1] ** 2 / a[1, 1]
    assert float(1 / (2 * slip)) == pytest.approx(0.0538, abs=5e-5)
    assert float(2 / slip) == pytest.approx(0.215, abs=5e-4)


def test_example_laws_solve_the_equations() -> None:
    sol = solve(path("example"))
    assert sol.laws is not None
    from dynagrade.scene.lagrange import T

    x1, x2 = sol.laws
    q, qd = sol.eom.model.q, sol.eom.model.qd
    state = {q[0]: x1, q[1]: x2, qd[0]: sp.diff(x1, T), qd[1]: sp.diff(x2, T)}
    residual = sol.eom.mass * sp.Matrix([sp.diff(x1, T, 2), sp.diff(x2, T, 2)]) - sol.eom.rhs.subs(
        state
    )
    numbers = dict(sol.numbers)
    # mpmath at 30 digits: the laws' nested roots cancel to ~1e-30; sympy's subs took ~9 s.
    residual_at = sp.lambdify([T, *numbers], list(residual), modules="mpmath")
    with mpmath.workdps(30):
        for t in (0.1, 0.5, 1.0):
            values = residual_at(mpmath.mpf(t), *(mpmath.mpf(v) for v in numbers.values()))
            assert max(abs(v) for v in values) < 1e-20
    assert float(x1.subs(T, 0)) == 0.0
    assert float(sp.diff(x2, T).subs(T, 0).subs(numbers)) == pytest.approx(
        numbers[sp.Symbol("xdot20", positive=True)]
    )


# --------------------------------------------------------------------------- the pipeline


def test_cli_solve_figure_check(tmp_path: Path) -> None:
    runner = CliRunner()
    result = runner.invoke(app, ["solve", "8.6", "example"])
    assert result.exit_code == 0, result.output
    assert "91*m*x1''/8" in result.output
    svg = tmp_path / "example.svg"
    result = runner.invoke(app, ["figure", "8.6", "example", "--output", str(svg)])
    assert result.exit_code == 0, result.output
    assert svg.read_text(encoding="utf-8").startswith("<svg")
    result = runner.invoke(app, ["check", "--file", str(DIR / "example.yaml")])
    assert result.exit_code == 0, result.output


def test_a_scene_with_wrong_coordinates_is_refused(tmp_path: Path) -> None:
    text = (DIR / "example.yaml").read_text(encoding="utf-8").replace("[x1, x2]", "[x2, x1]")
    bad = tmp_path / "example.yaml"
    bad.write_text(text, encoding="utf-8")
    (tmp_path / "table.yaml").write_text(
        (DIR / "table.yaml").read_text(encoding="utf-8"), encoding="utf-8"
    )
    with pytest.raises(ValueError, match="scene.coordinates"):
        TASK.load_file(bad)


def test_equations_answer_file_round_trip() -> None:
    key = TASK.answer_key(path("example"))
    eq = key.answers["equations"]
    assert isinstance(eq, EquationsAnswer)
    assert len(split_equations("; ".join(eq.equations))) == 2


def test_friction_that_holds_is_reported_not_given_a_sense(tmp_path: Path) -> None:
    """Variant 29 with f = 0.9: block 1 on the cart does not slide at the start: an error."""
    text = (DIR / "v29.yaml").read_text(encoding="utf-8")
    assert "f: 0.1" in text
    (tmp_path / "v29.yaml").write_text(text.replace("f: 0.1", "f: 0.9"), encoding="utf-8")
    (tmp_path / "table.yaml").write_text(
        (DIR / "table.yaml").read_text(encoding="utf-8"), encoding="utf-8"
    )
    checks = check_file(tmp_path / "v29.yaml")
    assert [c.name for c in checks if not c.ok] == ["equations formed"]
    assert "friction holds body 1" in checks[0].message


@pytest.mark.parametrize("variant", variants(VARIANTS))
def test_a_classic_mistake_is_named(variant: str) -> None:
    """Each mistake model the key carries (wheels' inertia, friction or viscosity forgotten,
    viscosity on the absolute velocity) is recognised when a student makes it."""
    key = key_answers(variant)["equations"]
    assert isinstance(key, EquationsAnswer)
    for name, system in key.mistakes.items():
        verdict = compare_equations(key, "; ".join(system))
        assert (verdict.status, verdict.mistake) == ("wrong", name)
    assert compare_equations(key, "; ".join(key.equations)).mistake is None


def test_the_example_names_the_forgotten_wheel_inertia() -> None:
    key = key_answers("example")["equations"]
    assert isinstance(key, EquationsAnswer)
    assert {"inertia-forgotten", "viscosity-forgotten"} <= set(key.mistakes)
    verdict = compare_equations(key, "; ".join(key.mistakes["inertia-forgotten"]))
    assert "rotational inertia" in verdict.message
