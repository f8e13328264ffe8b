"""The one-pass reader of a submission's YAML (``read._plain``) against PyYAML's own path.

``load_yaml`` builds a plain document (text, null, mappings, sequences) in one pass and hands
anything else to ``_check_tree`` and PyYAML's constructor, with the resolvers of a SafeLoader
cut down to null.  Both paths must give the same document, or the same refusal, for any text.
"""

from __future__ import annotations

from unittest import mock

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from dynagrade.grading import read
from dynagrade.grading.read import SubmissionRejected, load_yaml


def _reference(text: str) -> object:
    """What load_yaml returned before the one-pass reader: PyYAML's resolver (its regexes cut
    to null), the node checks, PyYAML's constructor; the same messages for what is refused."""

    def slow(node: yaml.Node, depth: int) -> object:
        raise read._NotPlain

    with (
        mock.patch.object(read, "_plain", slow),
        mock.patch.object(read._TextLoader, "resolve", yaml.resolver.BaseResolver.resolve),
    ):
        return load_yaml(text, "f.yaml")


def _outcome(load, text: str) -> tuple[str, str]:  # type: ignore[no-untyped-def]
    try:
        return "document", repr(load(text))  # repr: the order of keys matters too
    except SubmissionRejected as error:
        return "refused", str(error)


def _new(text: str) -> object:
    return load_yaml(text, "f.yaml")


TRICKY = [
    'id: "s01"\ntask: "8.1"\nvariant: 017\nanswers:\n  tau: 2,50 s\n  alpha: 30 deg\n',
    "answers:\n  a: ~\n  b: null\n  c: Null\n  d: NULL\n  e:\n  f: ''\n  g: \"~\"\n  h: 'null'\n",
    "a: !!float abc\nb: !!int 07\nc: !!bool maybe\nd: !!str 1\ne: !!timestamp 2001\n",
    "a: !!binary aGk=\nb: !!null ''\nc: !!null x\n",
    "a: !!set {x, y}\n",
    "a: !!omap [x: 1]\n",
    "a: !!map {x: 1}\nb: !!seq [1, 2]\n",
    "a: !foo bar\n",
    "a: !!python/object:os.system x\n",
    "a: 1\na: 2\n",
    "answers:\n  v: 1\n  v: 2\n",
    '"a": 1\na: 2\n',
    "~: 1\nnull: 2\n",
    "[1]: x\n",
    "{a: 1}: x\n",
    "<<: {a: 1}\n",
    "a: &x v\nb: *x\n",
    "a: &x [1, 2]\nb: *x\n",
    "a: " + "[" * 12 + "1" + "]" * 12 + "\n",
    "a: " + "[" * 9 + "1" + "]" * 9 + "\n",
    "a: " + "[" * 10 + "1" + "]" * 10 + "\n",
    'a: "\\ud800"\n',
    'a: "\\u00e9\\t\\x41"\n',
    "a: [1, [2, {b: ~}]]\n",
    "- a\n- ~\n- {b: 1}\n",
    "just text\n",
    "",
    "# nothing but a comment\n",
    "a: |\n  two\n  lines\n",
    "a: >\n  folded\n  text\n",
    "? a\n: 1\n",
]


@pytest.mark.parametrize("text", TRICKY, ids=lambda t: repr(t)[:40])
def test_the_one_pass_reader_agrees_on_tricky_files(text: str) -> None:
    assert _outcome(_new, text) == _outcome(_reference, text)


_KEYS = ["a", "b", "A", '"a"', "'b'", "~", "null", "1", "!!int 1", "!!str a", "[1]", "<<"]
_VALUES = [
    "", "~", "null", "Null", "NULL", "x", '"x"', "'y'", "2.5 m", "0.58*x + 0.1*x^2",
    '"\\u00e9"', '"\\ud800"', "!!float abc", "!!int 07", "!!bool yes", "!!null ''", "!!str 1",
    "!!binary aGk=", "!foo bar", "!!set {a}", "!!map {a: 1}", "!!seq [1]", "[1, ~, x]",
    "{a: 1, b: ~}", "{a: 1, a: 2}", "[[[[[[[[[[[1]]]]]]]]]]]", "&k v", "*k", "yes", "1:30",
]  # fmt: skip


@st.composite
def _documents(draw: st.DrawFn) -> str:
    """A YAML text of two levels of keys drawn from a vocabulary of awkward pieces."""
    lines = []
    for key in draw(st.lists(st.sampled_from(_KEYS), min_size=1, max_size=5)):
        if draw(st.booleans()):
            lines.append(f"{key}: {draw(st.sampled_from(_VALUES))}")
        else:
            lines.append(f"{key}:")
            for inner in draw(st.lists(st.sampled_from(_KEYS), min_size=1, max_size=4)):
                lines.append(f"  {inner}: {draw(st.sampled_from(_VALUES))}")
    return "\n".join(lines) + "\n"


@settings(max_examples=400, deadline=None)
@given(_documents())
def test_the_one_pass_reader_agrees_on_any_file(text: str) -> None:
    assert _outcome(_new, text) == _outcome(_reference, text)


def test_the_one_pass_reader_takes_a_plain_file(monkeypatch: pytest.MonkeyPatch) -> None:
    """An ordinary answer file never reaches PyYAML's constructor (the speed is real)."""

    def refuse(*args: object) -> None:
        raise AssertionError("the slow path was taken")

    monkeypatch.setattr(read, "_check_tree", refuse)
    text = 'id: "s01"\ntask: "8.1"\nvariant: 7\nanswers:\n  tau: 2.5 s\n  y: 0.5*x^2\n  v: ~\n'
    assert load_yaml(text, "f.yaml") == {
        "id": "s01",
        "task": "8.1",
        "variant": "7",
        "answers": {"tau": "2.5 s", "y": "0.5*x^2", "v": None},
    }
