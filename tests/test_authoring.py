"""Authoring without code: AUTHORING.md run literally, ``dynagrade new``, errors at their line,
names that are the author's own, and checks free of the scene's scale."""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from dynagrade.authoring import new_variant
from dynagrade.cli import app
from dynagrade.yamlfile import load

ROOT = Path(__file__).resolve().parents[1]
GUIDE = ROOT / "variants" / "AUTHORING.md"
SCREW = Path(__file__).parent / "scenes" / "screw83"
runner = CliRunner()


def shell_blocks(text: str) -> list[str]:
    """Return the fenced ``sh`` blocks of a Markdown text, in order."""
    return re.findall(r"```sh\n(.*?)```", text, re.S)


def test_guide_runs_literally(tmp_path: Path) -> None:
    """Every command of AUTHORING.md, as written, in an empty folder, with the installed CLI;
    what the guide says the commands print, they print."""
    text = GUIDE.read_text(encoding="utf-8")
    blocks = shell_blocks(text)
    assert len(blocks) >= 3
    env = os.environ | {"PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    assert shutil.which("dynagrade", path=env["PATH"]) is not None
    done = subprocess.run(["bash", "-e", "-c", "\n".join(blocks)], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=900)  # fmt: skip
    assert done.returncode == 0, done.stdout + done.stderr
    out = done.stdout
    assert "ok   8.5 drum.yaml: 5/5 checks" in out
    assert "phi(t) = 0.1*cos(15.8114*t)" in out  # k = √(C/A) = √250 1/s, to 6 figures
    quoted = "drum/broken.yaml:25: scene.connections.0 (fixed).coordinte: Extra inputs"
    assert quoted in text and quoted in out
    assert "ok   8.4 v07-book.yaml" in out
    assert (tmp_path / "drum" / "drum.svg").read_text().startswith("<svg")
    row = yaml.safe_load((tmp_path / "book" / "table.yaml").read_text())["rows"][0]
    assert row["variant"] == "v07-book" and row["G1"] == "3"


def test_new_writes_copy_and_row(tmp_path: Path) -> None:
    """The copy is renamed to its own id; a second copy extends the table; nothing is
    overwritten; a list that names the source variant (8.6's horizontal) names the copy."""
    out = tmp_path / "mine.yaml"
    written = new_variant("8.6", "3", out)
    assert written == [out, tmp_path / "table.yaml"]
    assert re.search(r'^variant: "mine"$', out.read_text(), re.M)
    source = yaml.safe_load((ROOT / "variants" / "8.6" / "table.yaml").read_text())
    table = yaml.safe_load((tmp_path / "table.yaml").read_text())
    for key, value in source.items():
        if isinstance(value, list) and key != "rows":
            assert ("mine" in table[key]) == ("3" in {str(v) for v in value})
    new_variant("8.6", "4", tmp_path / "other.yaml")
    table = yaml.safe_load((tmp_path / "table.yaml").read_text())
    assert [r["variant"] for r in table["rows"]] == ["mine", "other"]
    before = out.read_text()
    with pytest.raises(ValueError, match="exists already"):
        new_variant("8.6", "5", out)
    assert out.read_text() == before
    (tmp_path / "again.yaml").write_text("", encoding="utf-8")
    with pytest.raises(ValueError, match="has a row 'mine' already"):
        new_variant("8.6", "5", tmp_path / "x.yaml", variant="mine")
    with pytest.raises(ValueError, match="must be letters"):
        new_variant("8.6", "5", tmp_path / "bad id.yaml")


def test_new_command(tmp_path: Path) -> None:
    result = runner.invoke(app, ["new", "--task", "8.2", "--from", "18", "-o",
                                 str(tmp_path / "v18.yaml")])  # fmt: skip
    assert result.exit_code == 0, result.output
    assert "wrote" in result.output
    again = runner.invoke(app, ["new", "--task", "8.2", "--from", "18", "-o",
                                str(tmp_path / "v18.yaml")])  # fmt: skip
    assert again.exit_code == 2 and "exists already" in again.output
    unknown = runner.invoke(app, ["new", "--task", "8.2", "--from", "99", "-o",
                                  str(tmp_path / "x.yaml")])  # fmt: skip
    assert unknown.exit_code == 2 and "no variant '99'" in unknown.output


# --------------------------------------------------------------------------- errors at their line


@pytest.mark.parametrize(
    "edit, expected",
    [
        (("radius: r}", "radios: r}"), r"press\.yaml:24: scene\.bodies\.0\.radios: Extra inputs"),
        (("{kind: force, body: ram, magnitude: Q, angle: 90}", "{kind: force, body: ram, angle: 90}"),
         r"press\.yaml:32: scene\.forces\.1 \(force\)\.magnitude: Field required"),
        (("hand: ", "hand: [\n"), r"press\.yaml:\d+: not valid YAML"),
    ],
)  # fmt: skip
def test_errors_name_line_and_key(tmp_path: Path, edit: tuple[str, str], expected: str) -> None:
    from dynagrade.tasks.t83 import Variant

    text = (SCREW / "handle.yaml").read_text(encoding="utf-8")
    assert edit[0] in text
    path = tmp_path / "press.yaml"
    path.write_text(text.replace(edit[0], edit[1], 1), encoding="utf-8")
    with pytest.raises(ValueError, match=expected):
        load(path, Variant)


# --------------------------------------------------------------------------- scale-free 8.3


@pytest.mark.parametrize("name", ["handle", "travel"])
def test_screw_press_passes_with_either_coordinate(name: str) -> None:
    """1e4 N moving 1e-9 m per radian against 4e-5 N on a 0.25 m handle: every check passes
    whether the coordinate is the handle's turn or the ram's travel (steps 1e-6 rad vs 1e-15 m)."""
    result = runner.invoke(app, ["check", "--file", str(SCREW / f"{name}.yaml"), "-v"])
    assert result.exit_code == 0, result.output
    assert "FAIL" not in result.output
    assert "no work either way" in result.output and "virtual work vanishes" in result.output
    key = runner.invoke(app, ["solve", "--file", str(SCREW / f"{name}.yaml"), "--json"])
    assert key.exit_code == 0, key.output
    expected = 1e4 * 6.283185307e-9 / (2 * math.pi * 0.25)  # Q p / (2π r)
    assert yaml.safe_load(key.output)["answers"]["P"]["value"] == pytest.approx(expected, rel=1e-12)


def test_screw_press_wrong_answer_is_seen(tmp_path: Path) -> None:
    """The scale-free test still sees a P off by 1 %: the finite-difference work is then not
    zero (|δA| / Σ|δA_i| ≈ 5e-3) and grows to first order in ε."""
    from dynagrade.scene.statics import finite_difference_work
    from dynagrade.tasks.t83 import _model_at, _variant, solve, table, values

    path = SCREW / "travel.yaml"
    variant = _variant(path)
    vals = values(variant, table(path.parent)[variant.variant])
    model = _model_at(path, vals)
    right = solve(path).value
    fd = finite_difference_work(model, vals | {"P": right * 1.01})
    assert fd.relative > 1e-3
    assert fd.order < 1.5


def test_unknown_of_any_name(tmp_path: Path) -> None:
    """An 8.3 unknown that is none of the table's columns: the handle force F in mN, the lead
    given as a quantity with its unit."""
    for name in ("handle.yaml",):
        text = (SCREW / name).read_text(encoding="utf-8")
        text = text.replace("magnitude: P", "magnitude: F").replace("P: N", "F: N")
        (tmp_path / name).write_text(text, encoding="utf-8")
    table = yaml.safe_load((SCREW / "table.yaml").read_text(encoding="utf-8"))
    row = table["rows"][0]
    row |= {"determine": "F", "determine_unit": "mN", "determine_meaning": "force on the handle"}
    (tmp_path / "table.yaml").write_text(yaml.safe_dump(table, sort_keys=False), "utf-8")
    result = runner.invoke(app, ["check", "--file", str(tmp_path / "handle.yaml")])
    assert result.exit_code == 0, result.output
    key = runner.invoke(app, ["solve", "--file", str(tmp_path / "handle.yaml"), "--json"])
    answer = yaml.safe_load(key.output)["answers"]["F"]
    expected = 1e4 * 6.283185307e-9 / (2 * math.pi * 0.25) * 1e3  # in mN
    assert answer["unit"] == "mN" and answer["value"] == pytest.approx(expected, rel=1e-12)
    row["determine_unit"] = None
    other = tmp_path / "without-unit"  # tables are read once per folder
    other.mkdir()
    (other / "table.yaml").write_text(yaml.safe_dump(table, sort_keys=False), "utf-8")
    shutil.copy(tmp_path / "handle.yaml", other / "handle.yaml")
    missing = runner.invoke(app, ["solve", "--file", str(other / "handle.yaml")])
    assert missing.exit_code == 2 and "determine_unit is needed" in missing.output


# --------------------------------------------------------------------------- names are the author's


def test_82_names_are_free(tmp_path: Path) -> None:
    """Variant 5 of 8.2 with its load called "block" and its coordinate x: every check passes
    (no body "1", no coordinate s1 is assumed) and the answers are the bundled ones."""
    from dynagrade.tasks.t82.check import check_file
    from dynagrade.tasks.t82.solver import solve

    out = tmp_path / "renamed.yaml"
    new_variant("8.2", "5", out)
    text = out.read_text(encoding="utf-8")
    text = re.sub(r'(body|name): "1"', r"\1: block", text).replace("s1", "x")
    text = text.replace('{a: {body: "1"}', "{a: {body: block}")
    out.write_text(text, encoding="utf-8")
    assert '"1"' not in text.split("scene:")[1]
    checks = check_file(out)
    assert all(c.ok for c in checks), [c for c in checks if not c.ok]
    bundled = solve(ROOT / "variants" / "8.2" / "v05.yaml")
    mine = solve(out)
    assert (mine.v1, mine.a1) == pytest.approx((bundled.v1, bundled.a1), rel=1e-12)


def test_82_rolling_friction_on_a_body_that_does_not_roll(tmp_path: Path) -> None:
    from dynagrade.tasks.t82.check import check_file

    out = tmp_path / "v02.yaml"
    new_variant("8.2", "2", out)
    text = out.read_text(encoding="utf-8")
    scene = yaml.safe_load(text)["scene"]
    rolling = [f for f in scene["forces"] if f["kind"] == "rolling_friction"]
    assert rolling, "variant 2 has rolling friction"
    body = rolling[0]["body"]
    others = [b["name"] for b in scene["bodies"] if b["name"] != body]
    text = text.replace(f"kind: rolling_friction, body: \"{body}\"",
                        f"kind: rolling_friction, body: \"{others[0]}\"")  # fmt: skip
    out.write_text(text, encoding="utf-8")
    failed = {c.name for c in check_file(out) if not c.ok}
    assert "rolling friction as stated" in failed


def test_table_errors_name_line_and_key(tmp_path: Path) -> None:
    from dynagrade.tasks.t83 import table

    text = (SCREW / "table.yaml").read_text(encoding="utf-8")
    (tmp_path / "table.yaml").write_text(
        text.replace("vertical: false", "vertical: maybe"), "utf-8"
    )
    line = next(k for k, t in enumerate(text.splitlines(), 1) if "vertical: false" in t)
    with pytest.raises(ValueError, match=rf"table\.yaml:{line}: rows\.0\.vertical: Input should"):
        table(tmp_path)
