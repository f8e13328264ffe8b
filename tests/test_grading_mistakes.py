"""Named mistakes on real keys, re-solved by the task solvers (a few variants: keys are slow).

The values a mistake gives come from the key builders, never from this file: the test takes the
key's own mistake value (or transforms the key's reference) and checks that grading names it.
"""

from __future__ import annotations

import math

import pytest

from dynagrade.grading.compare import compare_expression
from dynagrade.grading.equations import compare_equations
from dynagrade.grading.grade import grade_submission
from dynagrade.models import AnswerKey, Submission


def _verdicts(key: AnswerKey, **answers: str) -> dict[str, object]:
    sub = Submission(id="s", task=key.task, variant=key.variant, answers=answers)
    return {v.name: v for v in grade_submission(sub, key, file="s.yaml", name=None).verdicts}


@pytest.mark.parametrize(
    ("variant", "book", "true"), [("example", 0.115, -0.0983), ("28", 3.489, 0.755)]
)
def test_82_book_method_is_named(variant: str, book: float, true: float) -> None:
    """The issue's numbers: a1 at s against the book's mean v1²/(2s)."""
    from dynagrade.tasks.t82 import TASK

    key = TASK.answer_key(TASK.load(variant))
    a1 = key.answers["a1"]
    mean = key.mistakes["book-mean-acceleration"]["a1"]
    assert math.isclose(a1.value, true, rel_tol=2e-3)
    assert math.isclose(mean, book, rel_tol=2e-3)
    v1 = key.answers["v1"].value
    verdicts = _verdicts(key, v1=f"{v1:.4g} m/s", a1=f"{mean:.4g} m/s^2")
    assert verdicts["v1"].status == "correct"  # type: ignore[attr-defined]
    wrong = verdicts["a1"]
    assert wrong.mistake == "book-mean-acceleration"  # type: ignore[attr-defined]
    assert "v1²/(2s)" in wrong.message and f"{true:.3g}" not in wrong.message  # type: ignore[attr-defined]


def test_85_cyclic_frequency_is_named() -> None:
    from dynagrade.tasks.t85 import TASK

    key = TASK.answer_key(TASK.load("1"))
    k = key.answers["k"].value
    for text in (f"{k / (2 * math.pi):.4g} Hz", f"{k / (2 * math.pi):.4g} 1/s", f"{k:.4g} Hz"):
        verdict = _verdicts(key, k=text)["k"]
        assert (verdict.status, verdict.mistake) == ("wrong", "cyclic-frequency"), text  # type: ignore[attr-defined]
    assert _verdicts(key, k=f"{k:.4g} 1/s")["k"].status == "correct"  # type: ignore[attr-defined]


def test_81_y_upward_and_offset() -> None:
    from dynagrade.tasks.t81 import TASK

    key = TASK.answer_key(TASK.load("2"))
    path = key.answers["path_BC"]
    assert compare_expression(path, path.expr).status == "correct"  # type: ignore[arg-type]
    upward = compare_expression(path, f"-({path.expr})")  # type: ignore[arg-type]
    assert upward.mistake == "y-upward"
    offset = compare_expression(path, f"{path.expr} + 0.03")  # type: ignore[arg-type]
    assert (offset.status, offset.note) == ("wrong", "start-point")


@pytest.mark.parametrize("variant", ["10", "2"])
def test_86_law_mistakes_are_named(variant: str) -> None:
    from dynagrade.tasks.t86 import TASK

    key = TASK.answer_key(TASK.load(variant))
    named = 0
    for answer in key.answers.values():
        models = getattr(answer, "mistakes", {})
        for mistake, text in models.items():
            if answer.kind == "equations":
                verdict = compare_equations(answer, "\n".join(text))
            else:
                verdict = compare_expression(answer, text)
            assert (verdict.status, verdict.mistake) == ("wrong", mistake)
            named += 1
    assert named >= 1
    if variant == "10":  # friction starts the motion here: its sense is a named mistake
        assert "friction-sense" in key.answers["x_t"].mistakes  # type: ignore[union-attr]
