"""Reading submission files and grading them against an answer key, mistakes named."""

from __future__ import annotations

import codecs
import math
import time

import pytest

from dynagrade.grading.grade import (
    SubmissionRejected,
    grade_submission,
    read_submission,
    read_submission_with_notes,
)
from dynagrade.models import (
    AnswerKey,
    ExpressionAnswer,
    Grade,
    QuantityAnswer,
    Submission,
    Tolerance,
    UnitPolicy,
)

GOOD = """\
id: "2023-017"
task: 8.1
variant: 17
answers:
  tau: 2.50 s
  alpha: 30 deg
  y: 0.58*x + 0.1*x^2
"""


def test_reads_a_good_file() -> None:
    sub = read_submission(GOOD.encode(), source="a.yaml")
    assert sub == Submission(
        id="2023-017",
        task="8.1",
        variant="17",
        answers={"tau": "2.50 s", "alpha": "30 deg", "y": "0.58*x + 0.1*x^2"},
    )


def test_numbers_and_blanks_become_text() -> None:
    data = b"id: 7\ntask: '8.4'\nvariant: example\nanswers: {T: 0.93, n: 3, f: , g: ''}\n"
    sub = read_submission(data, source="b.yaml")
    assert sub.id == "7" and sub.variant == "example"
    assert sub.answers == {"T": "0.93", "n": "3", "f": "", "g": ""}


def test_scalars_stay_as_typed() -> None:
    data = (
        b"id: 007\ntask: 8.1\nvariant: 017\nanswers: {tau: 2.50, t: 1:30, ok: yes, d: 2024-01-01}\n"
    )
    sub = read_submission(data, source="c.yaml")
    assert (sub.id, sub.task, sub.variant) == ("007", "8.1", "17")
    assert sub.answers == {"tau": "2.50", "t": "1:30", "ok": "yes", "d": "2024-01-01"}


def test_bom_is_dropped() -> None:
    sub = read_submission(codecs.BOM_UTF8 + GOOD.encode(), source="bom.yaml")
    assert sub.id == "2023-017"


def test_cp1251_is_read_and_noted() -> None:
    text = GOOD.replace('"2023-017"', "Шевченко Тарас")
    sub, notes = read_submission_with_notes(text.encode("cp1251"), source="cp.yaml")
    assert sub.id == "Шевченко Тарас"
    assert notes == ("decoded as cp1251, not UTF-8",)
    _, utf8_notes = read_submission_with_notes(text.encode("utf-8"), source="u.yaml")
    assert utf8_notes == ()


BOMB = """\
a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]
b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
"""

# (file bytes, words the reason must contain) — every one names the file
REJECTED = [
    (b"x" * (64 * 1024 + 1), "file too large (65537 bytes > 65536)"),
    (b"\x00\x01\x02binary\xff", "binary file"),
    (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", "binary file"),
    (b"\x98\x98\x98", "not UTF-8 or cp1251"),
    (BOMB.encode(), "anchors and aliases"),
    (b"- 1\n- 2\n", "must be a mapping of id, task, variant, answers, not a list"),
    (b"", "not empty"),
    (b"just text", "not a str"),
    (b"id: 1\ntask: 8.1\nvariant: 1\nanswers: {}\nscore: 100\n", "unknown key 'score'"),
    (b"id: 1\ntask: 8.1\nanswers: {}\n", "missing key 'variant'"),
    (b"id: 1\ntask: 8.1\nvariant: 1\nanswers: [1, 2]\n", "'answers' must be a mapping"),
    (b"id: 1\ntask: 8.1\nvariant: [1]\nanswers: {}\n", "'variant' must be text or a number"),
    (b"id: ''\ntask: 8.1\nvariant: 1\nanswers: {}\n", "'id' is empty"),
    (b"id: 1\ntask: 8.1\nvariant: 1\nanswers: {tau: [1, 2]}\n", "answers.tau must be"),
    (b"id: 1\ntask: 8.1\nvariant: 1\nanswers: {tau: !!set {a, b}}\n", "answers.tau must be"),
    (b"id: 1\ntask: 8.1\nvariant: 1\nanswers: {tau: 2 s\n", "not valid YAML"),
    (b"id: !!python/object/apply:os.system ['ls']\n", "not valid YAML"),
    (b"a: " + b"[" * 5000 + b"]" * 5000, "nested too deeply"),
]


@pytest.mark.parametrize(("data", "words"), REJECTED, ids=lambda v: repr(v)[:30])
def test_rejected_files(data: bytes, words: str) -> None:
    start = time.perf_counter()
    with pytest.raises(SubmissionRejected) as caught:
        read_submission(data, source="s.yaml")
    assert time.perf_counter() - start < 2.0
    assert str(caught.value).startswith("s.yaml: ")
    assert words in str(caught.value)


# --------------------------------------------------------------------------- grading

KEY = AnswerKey(
    task="8.1",
    variant="17",
    scene_hash="abc",
    method="symbolic",
    answers={
        "tau": QuantityAnswer(name="tau", label="τ", value=2.5, unit="s", display_unit="s"),
        "alpha": QuantityAnswer(
            name="alpha", label="α", value=math.pi / 6, unit="rad", display_unit="deg"
        ),
        "l": QuantityAnswer(
            name="l", label="l", value=1.2, unit="m", display_unit="m", weight=2.0
        ),
        "y": ExpressionAnswer(
            name="y", label="y(x)", expr="0.58*x + 0.1*x^2", variable="x", unit="m",
            domain=(0.0, 5.0),
        ),
    },
    mistakes={"g=10": {"tau": 2.40}, "friction-forgotten": {"l": 1.5}, "odd-model": {"l": 3.0}},
)  # fmt: skip


def _sub(**answers: str) -> Submission:
    return Submission(id="2023-017", task="8.1", variant="17", answers=answers)


def _grade(**answers: str) -> Grade:
    return grade_submission(_sub(**answers), KEY, file="s.yaml", name="Taras")


def test_all_correct() -> None:
    grade = _grade(tau="2.50 s", alpha="30°", l="120 cm", y="x*(0.58 + 0.1*x)")
    assert grade.status == "graded" and grade.reason == "graded"
    assert (grade.score, grade.max_score) == (5.0, 5.0)
    assert [v.name for v in grade.verdicts] == ["tau", "alpha", "l", "y"]  # key order
    assert grade.name == "Taras" and grade.id == "2023-017"


def test_partial_credit_missing_and_unknown() -> None:
    grade = _grade(tau="2.50 s", alpha="", y="0.58x +", extra="1", other="2")
    statuses = {v.name: (v.status, v.note) for v in grade.verdicts}
    assert statuses == {
        "tau": ("correct", "correct"),
        "alpha": ("missing", "missing"),
        "l": ("missing", "missing"),
        "y": ("invalid", "unparsable"),
    }
    assert (grade.score, grade.max_score) == (1.0, 5.0)
    assert grade.reason == "graded; ignored unknown answers: extra, other"


def test_notes_are_carried_into_the_reason() -> None:
    grade = grade_submission(
        _sub(tau="2.5 s"), KEY, file="s.yaml", name=None, notes=("decoded as cp1251, not UTF-8",)
    )
    assert grade.reason == "graded; decoded as cp1251, not UTF-8"


def test_wrong_task_or_variant_is_not_graded_silently() -> None:
    other = Submission(id="1", task="8.1", variant="18", answers={})
    with pytest.raises(
        SubmissionRejected, match="variant 18, but the key is for task 8.1 variant 17"
    ):
        grade_submission(other, KEY, file="s.yaml", name=None)


def test_missing_unit_policy_is_passed_down() -> None:
    grade = grade_submission(
        _sub(tau="2.5"), KEY, policy=UnitPolicy(missing_unit="reject"), file="s.yaml", name=None
    )
    assert (grade.verdicts[0].status, grade.verdicts[0].note) == ("invalid", "no-unit")


# (answer name, raw, mistake named or None, words in the message)
MISTAKES = [
    ("tau", "2.40 s", "g=10", "use g = 9.81 m/s²"),
    ("l", "1.5 m", "friction-forgotten", "without friction"),
    ("l", "3 m", "odd-model", "matches the mistake 'odd-model'"),
    ("l", "120 m", "cm-as-m", "factor of 100"),
    ("l", "0.012 m", "cm-as-m", "factor of 100"),
    ("alpha", "0.5236 deg", "degrees-as-radians", "angle mode"),
    ("alpha", "30 rad", "degrees-as-radians", "angle mode"),
    ("tau", "3.1 s", None, "outside 1 % of the reference"),
    ("tau", "2.5 s", None, "correct"),  # a correct answer is never given a mistake
]


@pytest.mark.parametrize(("answer", "raw", "mistake", "words"), MISTAKES)
def test_mistakes_are_named(answer: str, raw: str, mistake: str | None, words: str) -> None:
    verdict = next(v for v in _grade(**{answer: raw}).verdicts if v.name == answer)
    assert verdict.mistake == mistake
    assert words in verdict.message
    if mistake is not None:
        assert verdict.status == "wrong" and verdict.score == 0.0


def test_mistake_matching_uses_the_answers_tolerance() -> None:
    strict = KEY.model_copy(
        update={
            "answers": {
                "tau": QuantityAnswer(
                    name="tau", label="τ", value=2.5, unit="s", display_unit="s",
                    tolerance=Tolerance(rel=0.001),
                )
            }
        }
    )  # fmt: skip
    verdict = grade_submission(_sub(tau="2.41 s"), strict, file="s.yaml", name=None).verdicts[0]
    assert verdict.status == "wrong" and verdict.mistake is None


def test_explicit_tags_keep_their_text() -> None:
    data = (
        b"id: !!int 7\ntask: !!str 8.1\nvariant: !!int 017\n"
        b"answers: {a: !!float abc, b: !!bool maybe, c: !!timestamp 2024-13-45, d: !!null x}\n"
    )
    sub = read_submission(data, source="t.yaml")
    assert (sub.id, sub.task, sub.variant) == ("7", "8.1", "17")
    assert sub.answers == {"a": "abc", "b": "maybe", "c": "2024-13-45", "d": "x"}


@pytest.mark.parametrize(
    ("data", "key"),
    [
        (b"id: 1\nid: 2\ntask: 8.1\nvariant: 1\nanswers: {}\n", "'id'"),
        (b"id: 1\ntask: 8.1\nvariant: 1\nanswers:\n  tau: 1 s\n  tau: 2 s\n", "'answers.tau'"),
    ],
)
def test_a_key_given_twice_is_named(data: bytes, key: str) -> None:
    with pytest.raises(SubmissionRejected, match=f"{key} is given twice at line"):
        read_submission(data, source="d.yaml")


def test_answer_names_in_another_case_only_when_unambiguous() -> None:
    grade = _grade(TAU="2.5 s", L="1.2 m")
    statuses = {v.name: v.status for v in grade.verdicts}
    assert statuses["tau"] == statuses["l"] == "correct"
    assert "answer names matched ignoring case: TAU → tau, L → l" in grade.reason
    both = KEY.model_copy(
        update={"answers": {"v_C": KEY.answers["tau"].model_copy(update={"name": "v_C"}),
                            "V_C": KEY.answers["tau"].model_copy(update={"name": "V_C"})}}
    )  # fmt: skip
    guessed = grade_submission(_sub(v_c="2.5 s"), both, file="s.yaml", name=None)
    assert [v.status for v in guessed.verdicts] == ["missing", "missing"]  # never guessed
    assert "ignored unknown answers: v_c" in guessed.reason
