"""The on-disk cache of what is slow to rebuild: answer keys, figures, sheet data, check results.

An entry is addressed by a digest of everything it depends on (:func:`entry_digest`): its kind,
the task, the bytes of the variant file and of the task's shared files (``task.yaml``,
``table.yaml``, ``schemes.yaml``), the dynagrade version and a digest of the package's own source
(:func:`code_digest`), because the version does not change between commits.  A stale entry is
therefore never looked up; it is simply not found.

Layout: ``<cache dir>/v1/<kind>/<digest>.json``.  A file is one header line
``dynagrade-cache <sha256 of the payload>`` and the payload; a read recomputes the checksum, and an
entry that fails it (torn, truncated, edited) is rebuilt, never trusted.  Writes go to a temporary
file in the same folder and are renamed over the entry (``os.replace`` is atomic), so two
processes writing one entry at once each leave a whole, valid file and a reader never sees half
of one.

The folder is ``platformdirs.user_cache_dir("dynagrade")``; ``DYNAGRADE_CACHE=/some/dir``
overrides it and ``DYNAGRADE_CACHE=off`` (or :func:`configure` ``enabled=False``, the CLI's
``--no-cache``) bypasses the cache.  A cache that cannot be written costs speed, never a result:
the value is returned all the same and one line on stderr says why it was not stored.
"""

from __future__ import annotations

import functools
import hashlib
import os
import sys
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TypeVar

T = TypeVar("T")

ENV = "DYNAGRADE_CACHE"
OFF = ("off", "0", "no", "false")
LAYOUT = "v1"
"""Bumped when the entry format changes; old layouts are left alone, never read."""
MAGIC = b"dynagrade-cache "

_enabled: bool | None = None
_warned = False


def configure(*, enabled: bool) -> None:
    """Switch the cache on or off for this process (the CLI's ``--no-cache``)."""
    global _enabled
    _enabled = enabled


def enabled() -> bool:
    """Return whether the cache is used: :func:`configure`, else ``DYNAGRADE_CACHE`` is not off."""
    if _enabled is not None:
        return _enabled
    return os.environ.get(ENV, "").strip().lower() not in OFF


def cache_dir() -> Path:
    """Return the cache folder: ``DYNAGRADE_CACHE`` if set, else the user's cache folder."""
    override = os.environ.get(ENV, "").strip()
    if override and override.lower() not in OFF:
        return Path(override).expanduser()
    import platformdirs

    return Path(platformdirs.user_cache_dir("dynagrade", appauthor=False))


@functools.cache
def code_digest() -> str:
    """Hash the version and every ``.py`` file of the installed package (once per process)."""
    from importlib.resources import files

    from dynagrade import __version__

    h = hashlib.sha256(__version__.encode())
    root = Path(str(files("dynagrade")))
    for path in sorted(root.rglob("*.py")):
        h.update(path.relative_to(root).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def entry_digest(kind: str, task: str, files: Iterable[Path]) -> str:
    """Return the address of an entry: its kind, task, code, and the bytes of its input files.

    A file that does not exist is hashed as absent, so creating it later changes the digest.
    """
    h = hashlib.sha256(f"{LAYOUT}\0{kind}\0{task}\0{code_digest()}\0".encode())
    for path in files:
        h.update(path.name.encode() + b"\0")
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            h.update(b"absent\0")
        else:
            h.update(hashlib.sha256(data).digest())
    return h.hexdigest()


def _entry(kind: str, digest: str) -> Path:
    return cache_dir() / LAYOUT / kind / f"{digest}.json"


def read(kind: str, digest: str) -> bytes | None:
    """Return an entry's payload, or None if it is absent or fails its checksum."""
    try:
        raw = _entry(kind, digest).read_bytes()
    except OSError:
        return None
    header, _, payload = raw.partition(b"\n")
    if header != MAGIC + hashlib.sha256(payload).hexdigest().encode():
        return None
    return payload


def write(kind: str, digest: str, payload: bytes) -> None:
    """Store an entry atomically; a folder that cannot be written is reported once, not raised."""
    path = _entry(kind, digest)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{digest[:16]}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(MAGIC + hashlib.sha256(payload).hexdigest().encode() + b"\n" + payload)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except OSError as exc:
        _warn_once(f"dynagrade: not caching in {cache_dir()}: {exc.strerror or exc}")


def fetch(
    kind: str,
    digest: str,
    build: Callable[[], T],
    dump: Callable[[T], bytes],
    load: Callable[[bytes], T],
) -> T:
    """Return the cached value of an entry, or build, store and return it.

    An entry that passes its checksum but does not ``load`` (a record that no longer validates)
    is rebuilt like a corrupt one.
    """
    if not enabled():
        return build()
    payload = read(kind, digest)
    if payload is not None:
        try:
            return load(payload)
        except ValueError:
            pass
    value = build()
    write(kind, digest, dump(value))
    return value


def _warn_once(message: str) -> None:
    global _warned
    if not _warned:
        _warned = True
        print(message, file=sys.stderr)
