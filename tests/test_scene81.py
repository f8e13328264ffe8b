"""Variant files of 8.1: exact values, units, and errors that name the file and the field."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from dynagrade.tasks.t81.solver import load_scene
from dynagrade.tasks.t81.values import parse_given

ROOT = Path(__file__).parents[1] / "variants" / "8.1"


@pytest.mark.parametrize(
    ("name", "raw", "exact"),
    [
        ("alpha", "30 deg", sp.pi / 6),
        ("f", "0.2", sp.Rational(1, 5)),
        ("l", "9.8 m", sp.Rational(49, 5)),
        ("P", "2.2 kN", sp.Integer(2200)),
        ("h", "30*sqrt(2) m", 30 * sp.sqrt(2)),
        ("l", "250 cm", sp.Rational(5, 2)),
        ("f", 0, sp.Integer(0)),
    ],
)
def test_given_values_are_exact_in_si(name, raw, exact):
    assert sp.simplify(parse_given(name, raw, "t") - exact) == 0


@pytest.mark.parametrize(
    ("name", "raw", "message"),
    [
        ("l", "10", "has no unit"),
        ("v_A", 0, "has no unit"),
        ("l", "10 s", "cannot express"),
        ("alpha", "thirty deg", "is not a number"),
    ],
)
def test_bad_given_values_are_named(name, raw, message):
    with pytest.raises(ValueError, match=message):
        parse_given(name, raw, "t")


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "v.yaml"
    path.write_text(text, encoding="utf-8")
    return path


BASE = (ROOT / "v01.yaml").read_text(encoding="utf-8")


def test_unknown_key_is_an_error(tmp_path):
    with pytest.raises(ValueError, match=r"v\.yaml:\d+: colour: Extra inputs are not permitted"):
        load_scene(_write(tmp_path, BASE + "colour: red\n"))


def test_missing_key_is_an_error(tmp_path):
    with pytest.raises(ValueError, match=r"v\.yaml:\d+: determine: Field required"):
        load_scene(_write(tmp_path, BASE.replace("determine: [tau, h]\n", "")))


def test_unknown_scheme_is_an_error(tmp_path):
    with pytest.raises(ValueError, match="scheme: unknown '9'"):
        load_scene(_write(tmp_path, BASE.replace('scheme: "1"', 'scheme: "9"')))


def test_unknown_quantity_to_determine(tmp_path):
    with pytest.raises(ValueError, match="cannot determine 'speed'"):
        load_scene(_write(tmp_path, BASE.replace("determine: [tau, h]", "determine: [speed]")))


def test_every_bundled_file_records_its_reasoning():
    for path in sorted(ROOT.glob("[ve]*.yaml")):
        scene = load_scene(path)
        assert len(scene.variant.reasoning) > 80, path.name
        assert scene.variant.source, path.name
