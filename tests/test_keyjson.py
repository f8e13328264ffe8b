"""`solve --json`: one schema for every answer kind, and every bundled variant validates."""

from __future__ import annotations

import json

import pytest
from jsonschema import Draft202012Validator
from typer.testing import CliRunner

from dynagrade.cli import app
from dynagrade.keyjson import SCHEMA, answer_json, key_json
from dynagrade.models import AnswerKey, EquationsAnswer, ExpressionAnswer, QuantityAnswer
from dynagrade.tasks.registry import tasks

VALIDATOR = Draft202012Validator(SCHEMA)
EVERY_VARIANT = [(t.id, v) for t in tasks().values() for v in t.variant_ids()]
SAMPLE = [("8.1", "22"), ("8.2", "1"), ("8.3", "4"), ("8.4", "example"), ("8.5", "1"), ("8.6", "1")]
"""One variant of every task, covering every kind: a path y(x), multiples of G, a law, equations."""

QUANTITY = QuantityAnswer(name="tau", label="τ", value=2.5, unit="s", display_unit="s")
MULTIPLE = QuantityAnswer(name="T_1-2", label="T", value=0.93, unit="G", display_unit="G")
EXPRESSION = ExpressionAnswer(name="path_BC", label="y(x)", expr="0.27*x + 0.18*x^2",
                              variable="x", unit="m", domain=(0.0, 2.1))  # fmt: skip
EQUATIONS = EquationsAnswer(
    name="equations", label="equations of motion", equations=("m*x'' = P", "m*xi'' = -b*xi'"),
    coordinates=("x", "xi"), parameters={"m": (0.5, 1.5), "P": (1.0, 2.0), "b": (0.1, 0.2)},
    state_ranges={"x": (-1.0, 1.0), "x'": (-1.0, 1.0), "xi": (-1.0, 1.0), "xi'": (-1.0, 1.0)},
)  # fmt: skip


def validate(doc: dict) -> None:
    errors = sorted(VALIDATOR.iter_errors(doc), key=lambda e: list(e.path))
    assert not errors, "; ".join(f"{list(e.path)}: {e.message}" for e in errors[:3])


def test_the_schema_is_a_valid_json_schema():
    Draft202012Validator.check_schema(SCHEMA)


@pytest.mark.parametrize(
    ("answer", "fields"),
    [
        (QUANTITY, {"kind": "quantity", "value": 2.5, "unit": "s", "display_unit": "s"}),
        (MULTIPLE, {"kind": "multiple", "value": 0.93, "base": "G"}),
        (EXPRESSION, {"kind": "expression", "expr": "0.27*x + 0.18*x^2", "variable": "x",
                      "unit": "m", "domain": [0.0, 2.1], "parameters": {}}),
        (EQUATIONS, {"kind": "equations", "equations": ["m*x'' = P", "m*xi'' = -b*xi'"],
                     "coordinates": ["x", "xi"], "parameters": {"m": [0.5, 1.5], "P": [1.0, 2.0],
                                                                "b": [0.1, 0.2]}}),
    ],
    ids=["quantity", "multiple", "expression", "equations"],
)  # fmt: skip
def test_each_kind_has_its_fields(answer, fields):
    doc = answer_json(answer)
    assert {k: doc[k] for k in fields} == fields
    assert doc["label"] == answer.label
    assert doc["tolerance"] == {"rel": 0.01, "abs": 0.0, "sigfigs": None}
    key = AnswerKey(
        task="8.1", variant="1", scene_hash="h", method="m", answers={answer.name: answer}
    )
    validate(key_json(key))


@pytest.mark.parametrize(
    "breakage",
    [
        lambda d: d["answers"]["tau"].pop("unit"),
        lambda d: d["answers"]["tau"].update(kind="number"),
        lambda d: d["answers"]["tau"].update(extra=1),
        lambda d: d["answers"]["eq"].update(coordinates=[]),
        lambda d: d["answers"]["y"].update(domain=[0.0]),
        lambda d: d["answers"]["T"].update(base="kg"),
        lambda d: d.pop("task"),
        lambda d: d.update(answers={}),
    ],
)
def test_the_schema_refuses_what_is_not_a_key(breakage):
    answers = {"tau": QUANTITY, "T": MULTIPLE, "y": EXPRESSION, "eq": EQUATIONS}
    doc = key_json(AnswerKey(task="8.6", variant="1", scene_hash="h", method="m", answers=answers))
    validate(doc)
    breakage(doc)
    assert not VALIDATOR.is_valid(doc)


def solved(task: str, variant: str) -> dict:
    res = CliRunner().invoke(app, ["solve", task, variant, "--json"], catch_exceptions=False)
    assert res.exit_code == 0, res.output
    return json.loads(res.output)


@pytest.mark.parametrize(("task", "variant"), SAMPLE)
def test_solve_json_sample_validates(task, variant):
    doc = solved(task, variant)
    validate(doc)
    assert (doc["task"], doc["variant"]) == (task, variant)


def test_solve_json_sample_covers_every_kind():
    kinds = {a["kind"] for t, v in SAMPLE for a in solved(t, v)["answers"].values()}
    assert kinds == {"quantity", "multiple", "expression", "equations"}
    eq = solved("8.6", "1")["answers"]["equations"]
    assert len(eq["equations"]) == len(eq["coordinates"]) == 2 and eq["parameters"]
    assert solved("8.4", "example")["answers"]["T_1-2"]["base"] == "G"


@pytest.mark.slow
@pytest.mark.parametrize(("task", "variant"), EVERY_VARIANT)
def test_solve_json_every_variant_validates(task, variant):
    validate(solved(task, variant))
