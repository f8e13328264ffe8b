"""Find the answer files of a submission folder, whatever its layout, and read them safely.

Any layout is read: ``answers/<task>/<id>.yaml`` (as ``generate`` writes the templates), a flat
folder, one folder per student with a file per task, or a mix.  The file's own ``id`` and
``task`` decide what it is; names of files and folders are used only to say whose a file is
when its content cannot be read (a binary file named ``s05.yaml``, malformed YAML whose id line
is still legible), so that the student is told why it was refused.

The folder is only ever opened read-only; symbolic links are never followed.
"""

from __future__ import annotations

import errno
import os
import re
import stat
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from dynagrade.grading.grade import MAX_SUBMISSION_BYTES, SubmissionRejected
from dynagrade.manifest import Manifest

ANSWER_SUFFIXES = (".yaml", ".yml")
_OPEN_FLAGS = (
    os.O_RDONLY
    | getattr(os, "O_NOFOLLOW", 0)  # a symlink swapped in after listing is still refused
    | getattr(os, "O_NONBLOCK", 0)  # a FIFO swapped in does not hang the batch
    | getattr(os, "O_CLOEXEC", 0)
    | getattr(os, "O_BINARY", 0)
)
_UNSAFE_NAME = re.compile(r"[^A-Za-z0-9._-]")
_FIELD_LINE = re.compile(r"""^(id|task)[ \t]*:[ \t]*(["']?)([^"'#\n\r]*?)\2[ \t]*(?:#.*)?$""", re.M)


@dataclass(frozen=True)
class Entry:
    """One entry found under the folder: ``file`` relative, '/'-separated, printable."""

    file: str
    path: Path
    problem: str | None  # why it is not read at all
    modified: int = 0  # st_mtime_ns: the latest of several files for one task counts


def walk(folder: Path, prefix: str = "") -> Iterator[Entry]:
    """List every entry under ``folder`` without following symbolic links."""
    try:
        with os.scandir(folder) as listing:
            items = list(listing)
    except OSError as error:
        if not prefix:
            raise ValueError(f"{folder}: cannot list the folder: {os_reason(error)}") from None
        name = prefix.rstrip("/")
        yield Entry(name, folder, f"{name}: cannot list the folder: {os_reason(error)}")
        return
    for item in items:
        file = prefix + display(item.name)
        path = Path(item.path)
        try:
            if item.is_symlink():
                yield Entry(file, path, f"{file}: symbolic link not followed")
                continue
            if item.is_dir(follow_symlinks=False):
                yield from walk(path, file + "/")
                continue
            info = item.stat(follow_symlinks=False)
        except OSError as error:
            yield Entry(file, path, f"{file}: cannot read the file: {os_reason(error)}")
            continue
        mode, modified = info.st_mode, info.st_mtime_ns
        if not stat.S_ISREG(mode):
            yield Entry(file, path, f"{file}: not a regular file ({kind(mode)})", modified)
        elif any(part.startswith(".") for part in file.split("/")):
            problem = (
                f"{file}: hidden file, not graded "
                "(rename it without the leading '.' to have it graded)"
            )
            yield Entry(file, path, problem, modified)
        elif not item.name.lower().endswith(ANSWER_SUFFIXES):
            problem = f"{file}: not an answer file (expected .yaml or .yml)"
            yield Entry(file, path, problem, modified)
        else:
            yield Entry(file, path, None, modified)


def read_limited(path: Path, file: str) -> bytes:
    """Read a regular file, refusing it unread when it is over the limit."""
    try:
        fd = os.open(path, _OPEN_FLAGS)
    except OSError as error:
        if error.errno == errno.ELOOP:
            raise SubmissionRejected(f"{file}: symbolic link not followed") from None
        raise SubmissionRejected(f"{file}: cannot read the file: {os_reason(error)}") from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise SubmissionRejected(f"{file}: not a regular file ({kind(info.st_mode)})")
        if info.st_size > MAX_SUBMISSION_BYTES:
            raise SubmissionRejected(
                f"{file}: file too large ({info.st_size} bytes > {MAX_SUBMISSION_BYTES}); not read"
            )
        chunks = []
        left = MAX_SUBMISSION_BYTES + 1
        while left > 0:
            chunk = os.read(fd, left)
            if not chunk:
                break
            chunks.append(chunk)
            left -= len(chunk)
        data = b"".join(chunks)
    except OSError as error:
        raise SubmissionRejected(f"{file}: cannot read the file: {os_reason(error)}") from None
    finally:
        os.close(fd)
    if len(data) > MAX_SUBMISSION_BYTES:  # it grew after the size check
        raise SubmissionRejected(
            f"{file}: file too large (more than {MAX_SUBMISSION_BYTES} bytes); not read"
        )
    return data


# --------------------------------------------------------------------------- whose is it


@dataclass(frozen=True)
class Owner:
    """Whose a refused file is, as far as it can be told, and how that was told."""

    id: str | None
    task: str | None
    how: str  # "" when the file's own id and task lines said it


@dataclass(frozen=True)
class Roster:
    """The manifest's ids as a file may name them, and each id's tasks (built once a batch)."""

    names: dict[str, str]
    """Every name a file or folder may give a roster id by (the id, its file stems) -> the id."""
    tasks: dict[str, list[str]]

    @classmethod
    def of(cls, manifest: Manifest) -> Roster:
        ids = {e.id for e in manifest.students}
        names = {safe_name(i): i for i in ids} | {_template_name(i): i for i in ids}
        tasks: dict[str, list[str]] = {}
        for e in manifest.students:
            tasks.setdefault(e.id, []).append(e.task)
        return cls(names | {i: i for i in ids}, tasks)


def owner_of(
    file: str, data: bytes | None, manifest: Manifest, roster: Roster | None = None
) -> Owner:
    """Tell whose a file that cannot be read as a submission is (id and task), if anyone's.

    The file's own ``id:``/``task:`` lines count first (when only they are legible); else a
    roster id named by the file or a folder (``s05.yaml``, ``s05/8.2.yaml``) and a task named
    by a folder or the file (``8.2/s05.yaml``), or the student's only task.  ``roster``: the
    manifest's :class:`Roster`, built once for a batch of files.
    """
    roster = roster if roster is not None else Roster.of(manifest)
    fields = _field_lines(data)
    parts = file.split("/")
    stems = [*parts[:-1], _stem(parts[-1])]
    how: list[str] = []
    student = fields.get("id")
    if student is None:
        found = [roster.names[p] for p in stems if p in roster.names]
        if len(set(found)) == 1:
            student = found[0]
            how.append("id")
    task = fields.get("task")
    if task is None:
        found = [p for p in stems if p in manifest.tasks]
        if len(set(found)) == 1:
            task = found[0]
            how.append("task")
        elif student is not None:
            own = roster.tasks.get(student, [])
            if len(own) == 1:
                task = own[0]
                how.append("task")
    said = " and ".join(how)
    return Owner(student, task, f"{said} told by the file's name and folder" if said else "")


def _field_lines(data: bytes | None) -> dict[str, str]:
    """The top-level ``id:`` and ``task:`` lines of a text, when each appears exactly once."""
    if data is None or b"\x00" in data:
        return {}
    text = data.removeprefix(b"\xef\xbb\xbf").decode("utf-8", "replace")
    found: dict[str, list[str]] = {}
    for match in _FIELD_LINE.finditer(text):
        value = match[3].strip()
        if value:
            found.setdefault(match[1], []).append(value)
    return {name: values[0] for name, values in found.items() if len(set(values)) == 1}


def _stem(name: str) -> str:
    for suffix in ANSWER_SUFFIXES:
        if name.lower().endswith(suffix):
            return name[: -len(suffix)]
    return name


# --------------------------------------------------------------------------- names


def safe_name(student_id: str) -> str:
    """Turn an id into a file name stem: only ``[A-Za-z0-9._-]``, never hidden, never empty."""
    stem = _UNSAFE_NAME.sub("_", student_id)[:100]
    if not stem or stem.startswith("."):
        stem = "_" + stem
    return stem


def _template_name(student_id: str) -> str:
    """The stem ``generate`` gives a student's template (dynagrade.generate.safe_name)."""
    return _UNSAFE_NAME.sub("_", student_id) or "_"


def display(name: str) -> str:
    """A printable file name: undecodable bytes shown as \\xNN, not as lone surrogates."""
    return name.encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace")


def os_reason(error: OSError) -> str:
    return error.strerror or str(error)


def kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a named pipe"
    if stat.S_ISSOCK(mode):
        return "a socket"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    return "not a regular file"
