"""Task 8.3: every reconstructed variant passes its checks, both methods agree, the worked
example is recomputed (its printed h = 1.74 cm is a slip for 1.732 cm), and the pipeline runs."""

from __future__ import annotations

import math

import pytest
import sympy as sp
import yaml
from typer.testing import CliRunner

from dynagrade.cli import app
from dynagrade.scene.statics import finite_difference_work, solve_by_finite_differences
from dynagrade.tasks.t83 import (
    TASK,
    _model_at,
    _variant,
    answer_value,
    check_file,
    solve,
    table,
    values,
)
from tests.sweep import variants

VARIANTS = TASK.variant_ids()
runner = CliRunner()


def test_table_is_complete():
    rows = table(TASK.directory)
    assert [r for r in rows if r != "example"] == [str(n) for n in range(1, 31)]
    vertical = {int(k) for k, r in rows.items() if k != "example" and r.vertical}
    assert vertical == {3, 6, 10, 14, 16, 18, 19, 25, 30}
    data = yaml.safe_load((TASK.directory / "table.yaml").read_text(encoding="utf-8"))
    assert data["vertical"] == sorted(vertical)
    assert rows["7"].spring == rows["8"].spring == "compressed" and rows["14"].spring == "stretched"
    assert rows["18"].determine == "h" and rows["18"].P_is_weight


@pytest.mark.slow  # dynagrade check in CI runs these checks on every variant
@pytest.mark.parametrize("variant", VARIANTS)
def test_every_check_passes(variant):
    results = check_file(TASK.load(variant))
    assert [f"{r.name}: {r.message}" for r in results if not r.ok] == []
    assert {"assembled", "one degree of freedom", "well posed", "virtual work vanishes",
            "no work either way", "hand computation agrees", "answer sane"} <= {r.name for r in results}  # fmt: skip


@pytest.mark.parametrize("variant", variants(VARIANTS))
def test_both_methods_agree(variant):
    path = TASK.load(variant)
    v = _variant(path)
    row = table(path.parent)[v.variant]
    vals = values(v, row)
    model = _model_at(path, vals)
    exact = solve(path).value
    by_fd = solve_by_finite_differences(model, row.determine, vals)
    assert by_fd == pytest.approx(exact, rel=1e-6)
    fd = finite_difference_work(model, vals | {row.determine: exact})
    assert fd.relative < 1e-7 and fd.order > 1.9
    off = finite_difference_work(model, vals | {row.determine: exact * 1.01})
    assert off.relative > 1e-4  # the check does see a 1 % error


PILOTS = {  # variant: (answer in the sheet's unit, by hand from the reasoning)
    "1": 20 / 0.1,  # P = M/OA
    "2": 100 * 0.2 / math.sin(math.radians(30)),  # M = P O1A / sin φ
    "3": 100 * 0.3 / (0.2 * 0.4),  # Q = M r2/(r1 r3)
    "4": 200 * 5 / (4 * 4),  # c = P OA/(h OC), N/cm
    "5": 10 / (2 * 1.0 * math.sin(math.radians(30))),  # P = M/(2 OA sin α)
}


@pytest.mark.parametrize("variant", sorted(set(PILOTS) & set(VARIANTS)))
def test_pilot_answers(variant):
    assert answer_value(solve(TASK.load(variant))) == pytest.approx(PILOTS[variant], rel=1e-12)


def test_worked_example_by_the_books_two_methods():
    Q, c, r1, r2, r3, l = 100.0, 500.0, 0.20, 0.40, 0.10, 0.50  # noqa: E741  (N, N/m, m; the book's l)
    alpha, beta = math.radians(30), math.radians(90)
    # 1. Virtual displacements: δs_Q -> δφ1 = δs_Q/r1 -> δs_K = (r2/r1) δs_Q -> δφ3 = δs_K/r3
    #    -> δs_A = l δφ3 -> δs_B = (PB/PA) δs_A with PB/PA = 1/cos 30°.
    ds_q = 1.0
    ds_b = (l * (r2 / r1) * ds_q / r3) / math.cos(alpha)
    h_displacements = Q * ds_q / (c * ds_b)
    # 2. Virtual velocities: the instantaneous centre P of AB is where OA meets the normal to
    #    the guide at B; v_B = ω_AB PB with ω_AB = v_A / PA (coordinates, nothing assumed).
    ab = 0.6  # any length of AB
    phi = math.pi + alpha - beta  # direction of OA
    ax, ay = l * math.cos(phi), l * math.sin(phi)
    bx, by = ax + ab * math.cos(alpha), ay + ab * math.sin(alpha)
    t = bx / math.cos(phi)  # P = t (cos φ, sin φ) on line OA with x_P = x_B (the normal at B)
    px, py = t * math.cos(phi), t * math.sin(phi)
    omega = 1.0
    v_q, v_a = omega * r1, omega * (r2 / r3) * l
    v_b = v_a / math.hypot(ax - px, ay - py) * math.hypot(bx - px, by - py)
    h_velocities = Q * v_q / (c * v_b)
    h = solve(TASK.load("example")).value
    path = TASK.load("example")
    vals = values(_variant(path), table(path.parent)["example"])
    by_fd = solve_by_finite_differences(_model_at(path, vals), "h", vals)
    formula = Q * r1 * r3 * math.cos(alpha) / (c * r2 * l)
    for got in (h, by_fd, h_displacements, h_velocities):
        assert got == pytest.approx(formula, rel=1e-6)
    assert h == pytest.approx(formula, rel=1e-12)
    # The book prints h = 1.74 cm; its own formula gives 1.732 cm (a slip in the last digit).
    assert h * 100 == pytest.approx(1.7320508, abs=1e-7)
    assert abs(h * 100 - 1.74) > 0.005


def test_example_key_names_mistakes():
    key = TASK.answer_key(TASK.load("example"))
    assert key.answers["h"].unit == "cm"
    assert key.answers["h"].value == pytest.approx(1.7320508, abs=1e-7)
    assert key.mistakes["c-as-N/m"]["h"] == pytest.approx(173.20508, rel=1e-6)


def test_sheet_prints_configuration():
    sheet = TASK.sheet_data(TASK.load("4"))
    assert "The configuration drawn: " in sheet.picture
    assert {d.symbol for d in sheet.data} >= {"OC", "P", "h"}
    assert "OA" not in {d.symbol for d in sheet.data}  # assumed, and it cancels: off the sheet
    texts = [d.text for d in sheet.data if not d.symbol]
    assert any("plane" in t for t in texts) and any("spring" in t for t in texts)
    assert sheet.asked[0].unit == "N/cm"


@pytest.mark.parametrize(
    ("args", "code"),
    [
        (["solve", "8.3", "example", "--json"], 0),
        (["check", "--file", "variants/8.3/v02.yaml"], 0),
        (["solve", "8.3", "99"], 2),
    ],
)
def test_cli_exit_codes(args, code):
    res = runner.invoke(app, args)
    assert res.exit_code == code, res.output


def test_cli_figure(tmp_path):
    out = tmp_path / "f.svg"
    res = runner.invoke(app, ["figure", "8.3", "example", "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert out.read_text().startswith("<svg")


def test_generate_and_grade(tmp_path):
    roster = tmp_path / "roster.csv"
    roster.write_text("id,name,variant\ns01,Ann,example\n", encoding="utf-8")
    res = runner.invoke(
        app, ["generate", "--task", "8.3", "--roster", str(roster), "--out", str(tmp_path / "c")]
    )
    assert res.exit_code == 0, res.output
    answer = tmp_path / "c" / "answers" / "8.3" / "s01.yaml"
    answer.write_text(
        answer.read_text(encoding="utf-8").replace("  h:", "  h: 1.732 cm"), encoding="utf-8"
    )
    res = runner.invoke(
        app, ["grade", str(answer), "--manifest", str(tmp_path / "c" / "manifest.json"), "--json"]
    )
    assert res.exit_code == 0, res.output
    assert '"correct"' in res.output


def _mutated(tmp_path, variant_file, old, new):
    """Copy the table and one variant file, with one edit, into a fresh folder."""
    (tmp_path / "table.yaml").write_text(
        (TASK.directory / "table.yaml").read_text(encoding="utf-8"), encoding="utf-8"
    )
    text = (TASK.directory / variant_file).read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / variant_file
    path.write_text(text.replace(old, new), encoding="utf-8")
    return path


def test_check_catches_a_flipped_spring(tmp_path):
    path = _mutated(tmp_path, "example.yaml", "static_extension: -h", "static_extension: h")
    failed = {r.name for r in check_file(path) if not r.ok}
    assert {"spring as stated", "answer sane"} <= failed


def test_check_catches_a_wrong_hand_formula(tmp_path):
    path = _mutated(tmp_path, "v03.yaml", 'hand: "M*r2/(r1*r3)"', 'hand: "M*r1/(r2*r3)"')
    assert {r.name for r in check_file(path) if not r.ok} == {"hand computation agrees"}


def test_plane_must_match_the_statement(tmp_path):
    path = _mutated(tmp_path, "v03.yaml", "vertical: true", "vertical: false")
    with pytest.raises(ValueError, match="vertical plane"):
        TASK.load_file(path)


def test_finite_differences_fail_cleanly_when_the_step_is_too_large() -> None:
    """Fig. 109 moved so far that its fastest body travels twice the drawing's size (the
    relative step ε = 2) leaves its assembly (the rod cannot reach the guide): the second method
    says so (StaticsError), never an mpmath error or a wrong number; at the default ε it agrees
    with the first method to 1e-8."""
    from dynagrade.scene.statics import StaticsError, solve_by_finite_differences
    from dynagrade.tasks import t83

    path = t83.TASK.load("example")
    variant, model = t83._model(path)
    row = t83.table(path.parent)[variant.variant]
    vals = t83.values(variant, row)
    with pytest.raises(StaticsError, match="cannot be moved"):
        solve_by_finite_differences(model, row.determine, vals, 2.0)
    exact = t83.solve(path).value
    assert solve_by_finite_differences(model, row.determine, vals) == pytest.approx(exact, rel=1e-8)


_Q, _c, _h, _psi, _M = sp.symbols("Q c h psi M", positive=True)


@pytest.mark.parametrize(
    ("expr", "printed"),
    [
        (0.8660254037844386 * _Q / _c, "sqrt(3)*Q/(2*c)"),
        (0.08660254037844387 * _Q / _c, "sqrt(3)*Q/(20*c)"),
        (0.7071067811865476 * _M, "sqrt(2)*M/2"),
        (0.25 * _Q + 0.5 * _M, "M/2 + Q/4"),
        (_M * sp.sin(sp.pi * _psi / 180), "M*sin(psi°)"),
        (1.23456789 * _Q, "1.23457*Q"),  # a drawing's number: 6 digits, no root found in it
    ],
)
def test_textbook_prints_exact_numbers_and_degrees(expr, printed) -> None:  # type: ignore[no-untyped-def]
    from dynagrade.tasks.t83 import textbook

    assert textbook(expr) == printed


def test_sheet_prints_quantities() -> None:
    from dynagrade.tasks.t83 import quantity_text

    assert quantity_text("6.283185307e-9 m") == "6.283185307·10⁻⁹ m"
    assert quantity_text("2.5e3 N*m") == "2.5·10³ N·m"
    assert quantity_text("1,5 kN") == "1.5 kN"
