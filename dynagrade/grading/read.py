"""Decode and parse one untrusted submission file into a :class:`~dynagrade.models.Submission`.

A submission file is YAML::

    id: "2023-017"
    task: "8.1"
    variant: 17
    answers:
      tau: 2.50 s
      alpha: 30 deg
      y: 0.58*x + 0.1*x^2

It is size-checked before decoding; decoded as UTF-16 when it starts with a UTF-16 byte-order mark
(Windows Notepad), else as UTF-8 (a BOM is dropped), else as cp1251; scanned for YAML anchors and
aliases (the billion-laughs bomb), deep nesting and duplicated keys; and only then loaded by a
``SafeLoader`` that resolves no implicit types but null: every answer stays the text the student
typed, so YAML 1.1 cannot turn ``variant: 017`` into 15, ``1:30`` into 90 or ``yes`` into True.
An explicit standard tag (``!!float abc``, ``!!bool maybe``, ``!!timestamp …``) is dropped and its
text kept, so a bad value is graded as that one answer, never a crash.  A tab that YAML chokes on
is named in the message.
"""

from __future__ import annotations

import codecs
import re

import yaml

from dynagrade.models import Submission

MAX_SUBMISSION_BYTES = 64 * 1024
MAX_YAML_DEPTH = 10
SUBMISSION_KEYS = ("id", "task", "variant", "answers")
STANDARD_TAGS = ("int", "float", "bool", "timestamp", "binary", "str")
"""Explicit ``!!tag`` values kept as their text (the tag is dropped)."""

_Base: type = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml is ~10x faster where built


class _TextLoader(_Base):  # type: ignore[misc, valid-type]
    """Safe YAML loading in which scalars stay text (only ``~``/empty/null become None)."""

    def resolve(self, kind: type[yaml.Node], value: str, implicit: tuple[bool, bool]) -> str:
        """Tag a node as the resolvers below do, without their regex per scalar: a plain
        null word is null, every other scalar text."""
        if kind is yaml.ScalarNode:
            return _NULL_TAG if implicit[0] and value in _NULL_WORDS else _STR_TAG
        return _SEQ_TAG if kind is yaml.SequenceNode else _MAP_TAG


_TextLoader.yaml_implicit_resolvers = {
    first: [(tag, regex) for tag, regex in resolvers if tag == "tag:yaml.org,2002:null"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_TextLoader.yaml_constructors = dict(yaml.SafeLoader.yaml_constructors)
for _tag in STANDARD_TAGS:
    _TextLoader.yaml_constructors[f"tag:yaml.org,2002:{_tag}"] = _TextLoader.construct_scalar
_TextLoader.yaml_constructors["tag:yaml.org,2002:null"] = lambda loader, node: (
    None if node.value in ("", "~", "null", "Null", "NULL") else loader.construct_scalar(node)
)


class SubmissionRejected(ValueError):
    """A submission file cannot be graded; the message names the file and the field."""


def read_submission(data: bytes, *, source: str) -> Submission:
    """Parse an untrusted submission file; raise SubmissionRejected with the reason."""
    submission, _ = read_submission_with_notes(data, source=source)
    return submission


def read_submission_with_notes(data: bytes, *, source: str) -> tuple[Submission, tuple[str, ...]]:
    """Parse a submission file; also return notes on how it was read (e.g. its encoding)."""
    text, notes = decode(data, source)
    return _submission(load_yaml(text, source), source), notes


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
    text, notes = decode(data, source)
    document = load_yaml(text, source)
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


def decode(data: bytes, source: str) -> tuple[str, tuple[str, ...]]:
    """Return the text of a file and notes on its encoding; raise SubmissionRejected."""
    if not isinstance(data, bytes):
        raise TypeError("read_submission takes the file's bytes")
    if len(data) > MAX_SUBMISSION_BYTES:
        raise SubmissionRejected(
            f"{source}: file too large ({len(data)} bytes > {MAX_SUBMISSION_BYTES})"
        )
    if data.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)) and not data.startswith(
        codecs.BOM_UTF32_LE
    ):
        try:
            text = data.decode("utf-16")
        except UnicodeDecodeError as error:
            raise SubmissionRejected(f"{source}: not valid UTF-16 text (it has a BOM)") from error
        if "\x00" in text:
            raise SubmissionRejected(f"{source}: binary file (it contains NUL characters)")
        return text, ("decoded as UTF-16",)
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


def load_yaml(text: str, source: str) -> object:
    """Load YAML text safely (see the module); raise SubmissionRejected naming the line."""
    loader = _TextLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        if "&" not in text and not _SURROGATE.search(text):  # no anchor, so no alias
            try:
                return _plain(node, 1)
            except _NotPlain:
                pass
        _check_tree(node, source)
        return loader.construct_document(node)  # a SafeLoader: no arbitrary objects
    except yaml.YAMLError as error:
        where = getattr(error, "problem_mark", None)
        line = f" at line {where.line + 1}" if where is not None else ""
        problem = getattr(error, "problem", None) or "syntax error"
        if "nesting depth" in problem:  # libyaml's own guard fired before ours
            raise SubmissionRejected(f"{source}: YAML nested too deeply") from error
        if where is not None and "\t" in _line(text, where.line):
            problem += " (a tab: YAML indents with spaces only, replace the tab by spaces)"
        raise SubmissionRejected(f"{source}: not valid YAML{line}: {problem}") from error
    finally:
        loader.dispose()


def _line(text: str, index: int) -> str:
    lines = text.splitlines()
    return lines[index] if 0 <= index < len(lines) else ""


_SURROGATE = re.compile("[\ud800-\udfff]")


_NULL_TAG = "tag:yaml.org,2002:null"
_STR_TAG = "tag:yaml.org,2002:str"
_NULL_WORDS = frozenset(("", "~", "null", "Null", "NULL"))
_TEXT_TAGS = frozenset(f"tag:yaml.org,2002:{tag}" for tag in STANDARD_TAGS)
_MAP_TAG = "tag:yaml.org,2002:map"
_SEQ_TAG = "tag:yaml.org,2002:seq"


class _NotPlain(Exception):
    """The tree needs the full checks (for their message) or the full constructor."""


def _plain(node: yaml.Node, depth: int) -> object:
    """Build the document of a plain tree in one pass: text, null, mappings and sequences.

    What the tree may hold of anything else (another tag, a key given twice, a non-text key,
    deep nesting, a lone surrogate) raises _NotPlain, and :func:`_check_tree` with PyYAML's
    constructor take over: they name the problem, or build what this does not.  The caller
    has made sure the text has no anchor, so no node is reached twice.  Several times faster
    than PyYAML's constructor, which is most of reading a submission.
    """
    if isinstance(node, yaml.ScalarNode):
        if node.tag == _NULL_TAG:
            return None if node.value in _NULL_WORDS else node.value
        if node.tag not in _TEXT_TAGS or (node.style == '"' and _SURROGATE.search(node.value)):
            raise _NotPlain  # an escape in double quotes can make a surrogate
        return node.value
    if depth > MAX_YAML_DEPTH:
        raise _NotPlain
    if isinstance(node, yaml.MappingNode) and node.tag == _MAP_TAG:
        mapping: dict[object, object] = {}
        for key, value in node.value:
            if not isinstance(key, yaml.ScalarNode):
                raise _NotPlain
            name = _plain(key, depth + 1)
            if name in mapping:
                raise _NotPlain
            mapping[name] = _plain(value, depth + 1)
        return mapping
    if isinstance(node, yaml.SequenceNode) and node.tag == _SEQ_TAG:
        return [_plain(item, depth + 1) for item in node.value]
    raise _NotPlain


def _check_tree(root: yaml.Node, source: str) -> None:
    """Refuse aliases (a node reached twice: the billion-laughs bomb), deep nesting and a key
    given twice in one mapping (YAML would keep one of them silently)."""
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
            keys: set[str] = set()
            for key, value in node.value:
                if isinstance(key, yaml.ScalarNode):
                    if key.value in keys:
                        where = f" at line {key.start_mark.line + 1}" if key.start_mark else ""
                        raise SubmissionRejected(
                            f"{source}: key {_path_to(root, node) + key.value!r} is given "
                            f"twice{where}; keep only the one you mean"
                        )
                    keys.add(key.value)
                    stack.append((value, depth + 1))
                stack.append((key, depth + 1))
        elif isinstance(node, yaml.SequenceNode):
            stack.extend((child, depth + 1) for child in node.value)
        else:
            if _SURROGATE.search(node.value):
                raise SubmissionRejected(
                    f"{source}: the text holds an invalid character (a lone surrogate)"
                )
            continue
        if depth > MAX_YAML_DEPTH:
            raise SubmissionRejected(f"{source}: YAML nested too deeply")


def _path_to(root: yaml.Node, target: yaml.Node) -> str:
    """The dotted keys leading to ``target`` (``answers.``), for a message (found only then)."""
    stack: list[tuple[yaml.Node, str]] = [(root, "")]
    while stack:
        node, path = stack.pop()
        if node is target:
            return path
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                if isinstance(key, yaml.ScalarNode):
                    stack.append((value, f"{path}{key.value}."))
        elif isinstance(node, yaml.SequenceNode):
            stack.extend((child, path) for child in node.value)
    return ""


def _keys() -> str:
    return ", ".join(SUBMISSION_KEYS)


def _text_field(value: object, field: str, source: str) -> str:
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
