"""The public JSON of an answer key (``dynagrade solve T V --json``): one schema for every task.

Every answer has a ``kind`` and the fields of that kind, values at full precision::

    quantity    value (in unit, SI), unit, display_unit (the sheet's unit)
    multiple    value, base          a multiple of a symbolic base: 8.4's tensions, 0.93 G
    expression  expr, variable, unit, domain [lo, hi], parameters {name: [lo, hi]}
    equations   equations [...], coordinates [...], parameters {name: [lo, hi]},
                state_ranges {q: [lo, hi], q': [lo, hi]}

and every answer has ``label`` (the book's symbol) and ``tolerance`` (rel, abs, sigfigs).
:data:`SCHEMA` is the JSON Schema (draft 2020-12) of the whole document; the README shows it.
"""

from __future__ import annotations

from typing import Any

from dynagrade.grading.compare import SYMBOLIC_BASES
from dynagrade.models import AnswerKey, EquationsAnswer, ExpressionAnswer, QuantityAnswer

SCHEMA_ID = "urn:dynagrade:answer-key:1"

_range = {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}
_ranges = {"type": "object", "additionalProperties": _range}
_common = {
    "label": {"type": "string"},
    "tolerance": {
        "type": "object",
        "properties": {
            "rel": {"type": "number", "minimum": 0},
            "abs": {"type": "number", "minimum": 0},
            "sigfigs": {"type": ["integer", "null"], "minimum": 1},
        },
        "required": ["rel", "abs", "sigfigs"],
        "additionalProperties": False,
    },
}


def _kind(name: str, fields: dict[str, Any]) -> dict[str, Any]:
    properties = {"kind": {"const": name}, **_common, **fields}
    return {
        "type": "object",
        "properties": properties,
        "required": list(properties),
        "additionalProperties": False,
    }


SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "$id": SCHEMA_ID,
    "title": "dynagrade answer key",
    "type": "object",
    "properties": {
        "task": {"type": "string", "pattern": r"^8\.[1-6]$"},
        "variant": {"type": "string", "minLength": 1},
        "scene_hash": {"type": "string"},
        "method": {"type": "string"},
        "answers": {
            "type": "object",
            "minProperties": 1,
            "additionalProperties": {
                "oneOf": [
                    _kind("quantity", {"value": {"type": "number"}, "unit": {"type": "string"},
                                       "display_unit": {"type": "string"}}),
                    _kind("multiple", {"value": {"type": "number"},
                                       "base": {"enum": sorted(SYMBOLIC_BASES)}}),
                    _kind("expression", {"expr": {"type": "string", "minLength": 1},
                                         "variable": {"type": "string", "minLength": 1},
                                         "unit": {"type": "string"}, "domain": _range,
                                         "parameters": _ranges}),
                    _kind("equations", {"equations": {"type": "array", "minItems": 1,
                                                      "items": {"type": "string", "minLength": 1}},
                                        "coordinates": {"type": "array", "minItems": 1,
                                                        "items": {"type": "string"}},
                                        "parameters": _ranges, "state_ranges": _ranges}),
                ]
            },
        },
    },
    "required": ["task", "variant", "scene_hash", "method", "answers"],
    "additionalProperties": False,
}  # fmt: skip


def answer_json(answer: QuantityAnswer | ExpressionAnswer | EquationsAnswer) -> dict[str, Any]:
    """Return the JSON of one answer (see the module docstring for the kinds)."""
    out: dict[str, Any] = {"label": answer.label, "tolerance": answer.tolerance.model_dump()}
    if isinstance(answer, QuantityAnswer):
        if answer.unit in SYMBOLIC_BASES:
            return {"kind": "multiple", **out, "value": answer.value, "base": answer.unit}
        return {"kind": "quantity", **out, "value": answer.value, "unit": answer.unit,
                "display_unit": answer.display_unit}  # fmt: skip
    if isinstance(answer, ExpressionAnswer):
        return {"kind": "expression", **out, "expr": answer.expr, "variable": answer.variable,
                "unit": answer.unit, "domain": list(answer.domain),
                "parameters": {k: list(v) for k, v in answer.parameters.items()}}  # fmt: skip
    return {"kind": "equations", **out, "equations": list(answer.equations),
            "coordinates": list(answer.coordinates),
            "parameters": {k: list(v) for k, v in answer.parameters.items()},
            "state_ranges": {k: list(v) for k, v in answer.state_ranges.items()}}  # fmt: skip


def key_json(key: AnswerKey) -> dict[str, Any]:
    """Return the public JSON document of an answer key (validates against :data:`SCHEMA`)."""
    return {
        "task": key.task,
        "variant": key.variant,
        "scene_hash": key.scene_hash,
        "method": key.method,
        "answers": {name: answer_json(a) for name, a in key.answers.items()},
    }
