"""The assignment manifest: who has which variant of which task, with the computed answer keys.

``generate`` writes it and adds tasks to it over a term; grading reads only it (never the
solver), so a class is graded against exactly the keys its sheets were made from, however the
solver changes later.  An assignment is keyed by (student id, task): one student has one entry
per task handed out.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

from pydantic import ValidationError, model_validator

from dynagrade.models import AnswerKey, Record, UnitPolicy, describe_validation


class FreshData(Record):
    """A student's own data set of a variant (``generate --fresh``, see :mod:`dynagrade.fresh`).

    ``values``: the varied cells as the table writes them (``"G1": "5/2"``); ``held``: varied
    columns left as printed in this variant, with why; ``file``: the materialised variant file,
    relative to the class folder (its ``table.yaml`` beside it holds the changed row);
    ``candidate``: the index taken in the student's stream, seeded by (``seed``, task, student);
    ``refused``: the earlier candidates refused, counted by reason (a failed check's name).
    """

    digest: str
    seed: int
    candidate: int
    values: dict[str, str]
    held: dict[str, str]
    refused: dict[str, int]
    file: str


class Assignment(Record):
    """One student's sheet of one task: the variant given and the files written for it.

    ``answers`` are the answer names in the order the sheet asks them (the key's own order is
    not kept by JSON); ``email`` comes from the roster when it has that column.
    """

    id: str
    name: str
    task: str
    variant: str
    sheet: str
    answer_template: str
    answers: tuple[str, ...]
    email: str | None = None
    fresh: FreshData | None = None
    """The student's own data set, or None for the book's row."""


class Manifest(Record):
    """Everything grading needs: the assignments (one per student and task), keys, unit policy."""

    dynagrade: str
    seed: int
    tasks: tuple[str, ...]
    policy: UnitPolicy = UnitPolicy()
    students: tuple[Assignment, ...]
    keys: dict[str, AnswerKey]

    @model_validator(mode="after")
    def _one_entry_per_student_and_task(self) -> Manifest:
        seen: set[tuple[str, str]] = set()
        for entry in self.students:
            if (entry.id, entry.task) in seen:
                raise ValueError(f"student {entry.id!r} has two entries for task {entry.task}")
            if entry.task not in self.tasks:
                raise ValueError(f"student {entry.id!r}: task {entry.task} is not in tasks")
            seen.add((entry.id, entry.task))
        return self

    def key_for(self, task: str, variant: str) -> AnswerKey:
        """Return the key of a task's variant (KeyError if the manifest has none)."""
        return self.keys[key_id(task, variant)]

    def key_of(self, entry: Assignment) -> AnswerKey:
        """Return the key a student's sheet was made from (KeyError if the manifest has none).

        Grading asks for a student's key through this, never through the variant alone: a
        student given a data set of their own has a key of their own.
        """
        return self.keys[entry_key_id(entry)]

    def assignment(self, student_id: str, task: str) -> Assignment | None:
        """Return the entry of a student's task, or None if that task was not handed to them."""
        for entry in self.students:
            if entry.id == student_id and entry.task == task:
                return entry
        return None


def key_id(task: str, variant: str) -> str:
    """Name a key in the manifest: ``"8.1/4"``."""
    return f"{task}/{variant}"


def entry_key_id(entry: Assignment) -> str:
    """Name the key of a student's sheet: the variant's (``"8.4/7"``) or their own data set's
    (``"8.4/7#3fa2b1c94e0d"``)."""
    kid = key_id(entry.task, entry.variant)
    return f"{kid}#{entry.fresh.digest}" if entry.fresh is not None else kid


def load_manifest(path: Path) -> Manifest:
    """Read and validate a manifest; errors name the file and the field."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        return Manifest.model_validate(data)
    except OSError as exc:
        raise ValueError(f"{path}: cannot read the manifest: {exc.strerror}") from exc
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not JSON (line {exc.lineno}): {exc.msg}") from exc
    except ValidationError as exc:
        raise ValueError(f"{path}: {describe_validation(exc)}") from exc


def current_umask() -> int:
    """Return the process's umask (read from /proc where it can be, without changing it)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0o022)  # no getter elsewhere: set and restore at once
    os.umask(mask)
    return mask


def write_atomic(path: Path, text: str, *, encoding: str = "utf-8") -> None:
    """Write a text file so that a reader sees the old file or the new one, never half of it.

    The file gets the permissions an ordinary ``open`` would give (``0o666 & ~umask``, so 0644
    under umask 0022): mkstemp's private 0600 would keep sheets and feedback from being shared.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, 0o666 & ~current_umask())
        with os.fdopen(fd, "w", encoding=encoding, newline="\n") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def dump_manifest(manifest: Manifest) -> str:
    """Serialise deterministically (sorted keys, full float precision)."""
    return (
        json.dumps(manifest.model_dump(mode="json"), indent=2, sort_keys=True, ensure_ascii=False)
        + "\n"
    )
