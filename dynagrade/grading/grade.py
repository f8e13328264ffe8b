"""Read one submission file and grade it against one answer key.

A submission file is untrusted YAML::

    id: "2023-017"
    task: "8.1"
    variant: 17
    answers:
      tau: 2.50 s
      alpha: 30 deg
      y: 0.58*x + 0.1*x^2

It is size-checked before decoding, decoded as UTF-8 (a BOM is dropped) or else cp1251, scanned
for YAML anchors and aliases (the billion-laughs bomb) and only then loaded by a ``SafeLoader``
that resolves no implicit types but null: every answer stays the text the student typed, so YAML
1.1 cannot turn ``variant: 017`` into 15, ``1:30`` into 90 or ``yes`` into True.
"""

from __future__ import annotations

import codecs
import math
import re
from collections.abc import Sequence

import yaml

from dynagrade.grading.compare import (
    SYMBOLIC_BASES,
    compare_expression,
    compare_quantity,
    measure_quantity,
    within_tolerance,
)
from dynagrade.grading.equations import compare_equations
from dynagrade.grading.quantity import AnswerInvalid
from dynagrade.models import (
    AnswerKey,
    EquationsAnswer,
    ExpressionAnswer,
    Grade,
    QuantityAnswer,
    Submission,
    UnitPolicy,
    Verdict,
)
from dynagrade.units import ureg

MAX_SUBMISSION_BYTES = 64 * 1024
MAX_YAML_DEPTH = 10
SUBMISSION_KEYS = ("id", "task", "variant", "answers")
DEFAULT_POLICY = UnitPolicy()  # frozen, so one shared default is safe

MISTAKE_MESSAGES = {
    "g=10": "your value matches what g = 10 m/s² gives — use g = 9.81 m/s²",
    "degrees-as-radians": (
        "your value matches an angle in degrees taken as radians (or the reverse) — "
        "check the angle mode of your calculator"
    ),
    "friction-forgotten": "your value matches the result without friction — include the friction force",
    "friction-sign": (
        "your value matches friction pointing the wrong way — friction opposes the sliding"
    ),
    "inertia-forgotten": (
        "your value matches the result without the rotational inertia — include J·ε of the bodies"
    ),
    "cm-as-m": "your value is off by a factor of 100 — check the conversion between cm and m",
    "premature-rounding": (
        "your value matches rounding an intermediate result too early — "
        "keep at least four significant figures until the end"
    ),
}
"""What to tell a student whose value matches a named mistake model."""

_SLIPS = (("cm-as-m", 100.0), ("cm-as-m", 0.01))


_Base: type = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml is ~10x faster where built


class _TextLoader(_Base):  # type: ignore[misc, valid-type]
    """Safe YAML loading in which plain scalars stay text (only ``~``/empty/null become None)."""


_TextLoader.yaml_implicit_resolvers = {
    first: [(tag, regex) for tag, regex in resolvers if tag == "tag:yaml.org,2002:null"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


class SubmissionRejected(ValueError):
    """A submission file cannot be graded; the message names the file and the field."""


# --------------------------------------------------------------------------- reading


def read_submission(data: bytes, *, source: str) -> Submission:
    """Parse an untrusted submission file; raise SubmissionRejected with the reason."""
    submission, _ = read_submission_with_notes(data, source=source)
    return submission


def read_submission_with_notes(data: bytes, *, source: str) -> tuple[Submission, tuple[str, ...]]:
    """Parse a submission file; also return notes on how it was read (e.g. its encoding)."""
    text, notes = _decode(data, source)
    document = _load_yaml(text, source)
    return _submission(document, source), notes


def _submission(document: object, source: str) -> Submission:
    if not isinstance(document, dict):
        kind = "empty" if document is None else f"a {type(document).__name__}"
        raise SubmissionRejected(f"{source}: the file must be a mapping of {_keys()}, not {kind}")
    for key in document:
        if key not in SUBMISSION_KEYS:
            raise SubmissionRejected(f"{source}: unknown key {str(key)!r} (expected {_keys()})")
    for key in SUBMISSION_KEYS:
        if key not in document:
            raise SubmissionRejected(f"{source}: missing key {key!r}")
    answers = document["answers"]
    if answers is None:
        answers = {}
    if not isinstance(answers, dict):
        raise SubmissionRejected(f"{source}: 'answers' must be a mapping of name: value")
    return Submission(
        id=_text_field(document["id"], "id", source),
        task=_text_field(document["task"], "task", source),
        variant=_text_field(document["variant"], "variant", source),
        answers={
            _answer_name(name, source): _answer_value(v, name, source)
            for name, v in answers.items()
        },
    )


# --------------------------------------------------------------------------- several tasks

COURSE_KEYS = ("id", "tasks")
TASK_KEYS = ("variant", "answers")


def read_submissions_with_notes(
    data: bytes, *, source: str
) -> tuple[tuple[Submission, ...], tuple[str, ...]]:
    """Parse a file of one task, or of several for one student::

        id: "s01"
        tasks:
          "8.1": {variant: "4", answers: {alpha: 30 deg, T: 2 s}}
          "8.2": {variant: "17", answers: {v1: 1.2 m/s, a1: 0.4 m/s^2}}

    Return one Submission per task (in file order) and the notes on how the file was read.
    """
    text, notes = _decode(data, source)
    document = _load_yaml(text, source)
    if not (isinstance(document, dict) and "tasks" in document):
        return (_submission(document, source),), notes
    for key in document:
        if key not in COURSE_KEYS:
            raise SubmissionRejected(
                f"{source}: unknown key {str(key)!r} (a file of several tasks has id, tasks)"
            )
    if "id" not in document:
        raise SubmissionRejected(f"{source}: missing key 'id'")
    tasks = document["tasks"]
    if not isinstance(tasks, dict) or not tasks:
        raise SubmissionRejected(f"{source}: 'tasks' must map each task to its variant and answers")
    submissions = []
    for task, entry in tasks.items():
        where = f"{source}: tasks.{task}"
        if not isinstance(entry, dict):
            raise SubmissionRejected(f"{where} must be a mapping of variant, answers")
        for key in entry:
            if key not in TASK_KEYS:
                raise SubmissionRejected(
                    f"{where}: unknown key {str(key)!r} (expected variant, answers)"
                )
        missing = [key for key in TASK_KEYS if key not in entry]
        if missing:
            raise SubmissionRejected(f"{where}: missing key {missing[0]!r}")
        submissions.append(
            _submission({"id": document["id"], "task": task, **entry}, f"{source} (task {task})")
        )
    return tuple(submissions), notes


def _decode(data: bytes, source: str) -> tuple[str, tuple[str, ...]]:
    if not isinstance(data, bytes):
        raise TypeError("read_submission takes the file's bytes")
    if len(data) > MAX_SUBMISSION_BYTES:
        raise SubmissionRejected(
            f"{source}: file too large ({len(data)} bytes > {MAX_SUBMISSION_BYTES})"
        )
    if b"\x00" in data:
        raise SubmissionRejected(f"{source}: binary file (it contains NUL bytes), not YAML text")
    data = data.removeprefix(codecs.BOM_UTF8)
    try:
        return data.decode("utf-8"), ()
    except UnicodeDecodeError:
        pass
    try:
        return data.decode("cp1251"), ("decoded as cp1251, not UTF-8",)
    except UnicodeDecodeError as error:
        raise SubmissionRejected(f"{source}: not UTF-8 or cp1251 text") from error


def _load_yaml(text: str, source: str) -> object:
    loader = _TextLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        _check_tree(node, source)
        return loader.construct_document(node)  # a SafeLoader: no arbitrary objects
    except yaml.YAMLError as error:
        where = getattr(error, "problem_mark", None)
        line = f" at line {where.line + 1}" if where is not None else ""
        problem = getattr(error, "problem", None) or "syntax error"
        if "nesting depth" in problem:  # libyaml's own guard fired before ours
            raise SubmissionRejected(f"{source}: YAML nested too deeply") from error
        raise SubmissionRejected(f"{source}: not valid YAML{line}: {problem}") from error
    finally:
        loader.dispose()


_SURROGATE = re.compile("[\ud800-\udfff]")


def _check_tree(root: yaml.Node, source: str) -> None:
    """Refuse aliases (a node reached twice: the billion-laughs bomb) and deep nesting."""
    seen: set[int] = set()
    stack: list[tuple[yaml.Node, int]] = [(root, 1)]
    while stack:
        node, depth = stack.pop()
        if id(node) in seen:
            raise SubmissionRejected(
                f"{source}: YAML anchors and aliases (& and *) are not allowed"
            )
        seen.add(id(node))
        if isinstance(node, yaml.MappingNode):
            children = [n for pair in node.value for n in pair]
        elif isinstance(node, yaml.SequenceNode):
            children = list(node.value)
        else:
            if _SURROGATE.search(node.value):
                raise SubmissionRejected(
                    f"{source}: the text holds an invalid character (a lone surrogate)"
                )
            continue
        if depth > MAX_YAML_DEPTH:
            raise SubmissionRejected(f"{source}: YAML nested too deeply")
        stack.extend((child, depth + 1) for child in children)


def _keys() -> str:
    return ", ".join(SUBMISSION_KEYS)


def _text_field(value: object, field: str, source: str) -> str:
    # Explicit tags (!!int 17) may still build numbers: they are fine as text too.
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise SubmissionRejected(f"{source}: {field!r} must be text or a number")
    text = str(value).strip()
    if not text:
        raise SubmissionRejected(f"{source}: {field!r} is empty")
    if field == "variant" and text.isdigit():
        text = str(int(text))  # variant 07 is variant 7
    return text


def _answer_name(name: object, source: str) -> str:
    if not isinstance(name, str):
        raise SubmissionRejected(f"{source}: answer name {name!r} must be text")
    return name


def _answer_value(value: object, name: object, source: str) -> str:
    if value is None:
        return ""  # blank: graded as missing
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise SubmissionRejected(f"{source}: answers.{name} must be a number or text")
    return value if isinstance(value, str) else repr(value)


# --------------------------------------------------------------------------- grading


def grade_submission(
    sub: Submission,
    key: AnswerKey,
    *,
    policy: UnitPolicy = DEFAULT_POLICY,
    file: str,
    name: str | None,
    notes: Sequence[str] = (),
) -> Grade:
    """Grade every answer of ``key`` (in key order); raise SubmissionRejected on a key mismatch."""
    if (sub.task, sub.variant) != (key.task, key.variant):
        raise SubmissionRejected(
            f"{file}: the submission is for task {sub.task} variant {sub.variant}, "
            f"but the key is for task {key.task} variant {key.variant}"
        )
    verdicts = []
    for answer_name, answer in key.answers.items():
        raw = sub.answers.get(answer_name)
        if isinstance(answer, ExpressionAnswer):
            verdicts.append(compare_expression(answer, raw))
            continue
        if isinstance(answer, EquationsAnswer):
            verdicts.append(compare_equations(answer, raw))
            continue
        verdict = compare_quantity(answer, raw, policy)
        if verdict.status == "wrong":
            verdict = name_mistake(verdict, answer, raw, key, policy)
        verdicts.append(verdict)
    unknown = [answer_name for answer_name in sub.answers if answer_name not in key.answers]
    reasons = ["graded", *notes]
    if unknown:
        reasons.append("ignored unknown answers: " + ", ".join(unknown))
    return Grade(
        file=file,
        id=sub.id,
        name=name,
        task=sub.task,
        variant=sub.variant,
        status="graded",
        reason="; ".join(reasons),
        score=sum(verdict.score for verdict in verdicts),
        max_score=sum(verdict.weight for verdict in verdicts),
        verdicts=tuple(verdicts),
    )


def name_mistake(
    verdict: Verdict, answer: QuantityAnswer, raw: object, key: AnswerKey, policy: UnitPolicy
) -> Verdict:
    """Attach the first mistake model (or unit slip) whose value the wrong answer matches."""
    try:
        value = measure_quantity(answer, raw, policy)
    except AnswerInvalid:
        return verdict
    mistake = _matching_mistake(value, answer, key)
    if mistake is None:
        return verdict
    hint = MISTAKE_MESSAGES.get(mistake, f"your value matches the mistake '{mistake}'")
    return verdict.model_copy(update={"mistake": mistake, "message": f"{verdict.message}; {hint}"})


def _matching_mistake(value: float, answer: QuantityAnswer, key: AnswerKey) -> str | None:
    for mistake, produced in key.mistakes.items():
        if answer.name in produced and within_tolerance(
            value, produced[answer.name], answer.tolerance
        ):
            return mistake
    if answer.value == 0 or answer.unit in SYMBOLIC_BASES:
        return None
    unit = ureg.parse_units(answer.unit)
    if unit.dimensionless:
        is_angle = ureg.get_root_units(unit)[1] == ureg.radian
        if not is_angle:
            return None
        slips: tuple[tuple[str, float], ...] = (
            ("degrees-as-radians", 180 / math.pi),
            ("degrees-as-radians", math.pi / 180),
        )
    else:
        slips = _SLIPS
    for mistake, factor in slips:
        if within_tolerance(value, answer.value * factor, answer.tolerance):
            return mistake
    return None
