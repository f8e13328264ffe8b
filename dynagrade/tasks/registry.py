"""The tasks dynagrade knows, behind one small interface that the pipeline and the CLI use.

:func:`get_task` returns a :class:`CachedTask`: the task type of ``dynagrade.tasks.t8x``, imported
only when something has to be computed, with its answer keys, figures, sheet data and check
results kept in the on-disk cache (:mod:`dynagrade.cache`).  A cached answer needs neither the
task's module nor sympy, scipy or pint: that is what makes ``dynagrade solve`` answer at once.

An entry depends on the variant file and the task's shared files (``task.yaml``, ``table.yaml``,
``schemes.yaml``; the bundled ones and any beside an instructor's file), hashed whole: a table's
top-level lists (which variants have friction, which mechanisms are horizontal) change what a row
means, so a digest of the row alone could trust a stale key.

:func:`run_checks` and :func:`prebuild` spread the work over worker processes: each worker walks
its own stretch of the jobs, a task at a time, and takes jobs from the others' ends when its own
are done; the workers fork from a server that imported the solvers once.
"""

from __future__ import annotations

import functools
import importlib
import os
from collections.abc import Callable, Iterator, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, TypeVar

from dynagrade import cache
from dynagrade.resources import variants_dir

if TYPE_CHECKING:
    from dynagrade.models import AnswerKey, SheetData

V = TypeVar("V")
VARIANTS_ROOT = variants_dir()
MODULES = {f"8.{n}": f"dynagrade.tasks.t8{n}" for n in range(1, 7)}
"""Task id -> the module whose ``TASK`` implements it."""
SHARED = ("task.yaml", "table.yaml", "schemes.yaml")
"""The files of a task's folder that every variant's answers may depend on."""
VALID = "valid"
"""Cache kind recording that a variant file passed its task's validation."""
SCENE_IS_FILE = b"the scene is the file"


class CheckResult(Protocol):
    """One check of one variant (see ``dynagrade.tasks.t81.check.Check``), read-only."""

    @property
    def variant(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def ok(self) -> bool: ...
    @property
    def message(self) -> str: ...


@dataclass(frozen=True)
class CheckRecord:
    """A check result as the cache and the process pool carry it."""

    variant: str
    name: str
    ok: bool
    message: str


class TaskType(Protocol):
    """What every task of section 8 provides."""

    id: str
    title: str

    def variant_ids(self) -> list[str]:
        """Return the variants on disk, in table order (``example`` last)."""
        ...

    def load(self, variant: str) -> object:
        """Return the scene of a bundled variant."""
        ...

    def load_file(self, path: Path) -> object:
        """Return the scene of a variant file (an instructor's own)."""
        ...

    def answer_key(self, scene: object) -> AnswerKey:
        """Solve the scene."""
        ...

    def figure(self, scene: object) -> str:
        """Draw the scene as SVG."""
        ...

    def sheet_data(self, scene: object) -> SheetData:
        """Return what a sheet shows for the scene."""
        ...

    def check(self, scene: object) -> list[CheckResult]:
        """Run the mechanical checks of the scene."""
        ...


class CachedTask:
    """A task type whose results go through the on-disk cache; the module is imported lazily.

    The file-based methods (:meth:`key_file`, :meth:`figure_file`, :meth:`sheet_file`,
    :meth:`check_file`) look the cache up from the file's bytes alone and load the scene (unless
    given) only to build a missing entry.  The :class:`TaskType` methods take a scene from
    :meth:`load` or :meth:`load_file` (which remember its file); any other attribute is the task
    module's own.
    """

    def __init__(self, task_id: str) -> None:
        self.id = task_id
        self.directory = variants_dir(task_id)
        self._files: dict[int, tuple[object, Path]] = {}

    @functools.cached_property
    def inner(self) -> Any:
        """The task module's own task type (imported on first use: it pulls in sympy, scipy)."""
        return importlib.import_module(MODULES[self.id]).TASK

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self.inner, name)

    @functools.cached_property
    def title(self) -> str:
        """The task's title from its ``task.yaml``."""
        from dynagrade.tasks.common import TaskText

        return TaskText.load(self.directory).title

    def variant_ids(self) -> list[str]:
        """Return the variants on disk (``vNN.yaml``) in table order, then ``example``."""
        numbered = sorted(int(p.stem[1:]) for p in self.directory.glob("v[0-9][0-9].yaml"))
        example = ["example"] if (self.directory / "example.yaml").is_file() else []
        return [str(n) for n in numbered] + example

    def path(self, variant: str) -> Path:
        """Return the file of a bundled variant; the error lists the available ones."""
        name = f"v{int(variant):02d}.yaml" if variant.isdigit() else f"{variant}.yaml"
        path = self.directory / name
        if "/" in variant or "\\" in variant or not path.is_file():
            raise ValueError(f"task {self.id} has no variant {variant!r}; available: "
                             f"{', '.join(self.variant_ids())}")  # fmt: skip
        return path

    # ------------------------------------------------------------------ the TaskType interface

    def load(self, variant: str) -> object:
        """Return the scene of a bundled variant (validated by the task, see :meth:`load_file`)."""
        return self.load_file(self.path(variant))

    def load_file(self, path: Path) -> object:
        """Return the scene of a variant file, validated by the task.

        Where the task's scene is the file itself (8.2-8.6) and the cache records that this very
        file passed validation under this very code, the file is returned as is: validating it
        again (YAML, records, the table) would give the same answer at the cost of importing the
        task's solvers.
        """
        if cache.enabled() and cache.read(VALID, self.digest(VALID, path)) == SCENE_IS_FILE:
            return path
        scene = self.inner.load_file(path)
        if cache.enabled():
            mark = SCENE_IS_FILE if scene == path else b"a scene object"
            cache.write(VALID, self.digest(VALID, path), mark)
        return self._remember(scene, path)

    def answer_key(self, scene: object) -> AnswerKey:
        """Return the scene's answer key, from the cache when the scene came from a file."""
        return self._through(scene, self.key_file, self.inner.answer_key)

    def figure(self, scene: object) -> str:
        """Return the scene's SVG drawing, cached likewise."""
        return self._through(scene, self.figure_file, self.inner.figure)

    def sheet_data(self, scene: object) -> SheetData:
        """Return what a sheet shows for the scene, cached likewise."""
        return self._through(scene, self.sheet_file, self.inner.sheet_data)

    def check(self, scene: object) -> list[CheckRecord]:
        """Run (or recall) the mechanical checks of the scene."""
        return self._through(scene, self.check_file, self.inner.check)

    # ------------------------------------------------------------------ by file, through the cache

    def digest(self, kind: str, path: Path) -> str:
        """Return the cache address of one kind of result of a variant file."""
        folders = dict.fromkeys([self.directory, path.parent])
        return cache.entry_digest(kind, self.id, [path, *(d / n for d in folders for n in SHARED)])

    def key_file(self, path: Path, scene: object = None) -> AnswerKey:
        """Return the answer key of a variant file."""
        from dynagrade.models import AnswerKey

        return self._fetch("key", path, scene, lambda s: self.inner.answer_key(s),
                           lambda k: k.model_dump_json().encode(),
                           AnswerKey.model_validate_json)  # fmt: skip

    def figure_file(self, path: Path, scene: object = None) -> str:
        """Return the SVG drawing of a variant file."""
        return self._fetch("figure", path, scene, lambda s: self.inner.figure(s),
                           str.encode, bytes.decode)  # fmt: skip

    def sheet_file(self, path: Path, scene: object = None) -> SheetData:
        """Return the sheet data of a variant file."""
        from dynagrade.models import SheetData

        return self._fetch("sheet", path, scene, lambda s: self.inner.sheet_data(s),
                           lambda d: d.model_dump_json().encode(),
                           SheetData.model_validate_json)  # fmt: skip

    def check_file(self, path: Path, scene: object = None) -> list[CheckRecord]:
        """Return the check results of a variant file."""
        import json

        def build(scene: object) -> list[CheckRecord]:
            return [
                CheckRecord(r.variant, r.name, r.ok, r.message) for r in self.inner.check(scene)
            ]

        def load(raw: bytes) -> list[CheckRecord]:
            return [CheckRecord(**item) for item in json.loads(raw)]

        return self._fetch("check", path, scene, build,
                           lambda rs: json.dumps([asdict(r) for r in rs]).encode(), load)  # fmt: skip

    def text(self, kind: str, path: Path, make: Callable[[], str]) -> str:
        """Return a text derived from the file's results (``solve``'s output), cached likewise."""
        return cache.fetch(kind, self.digest(kind, path), make, str.encode, bytes.decode)

    def cached(self, kind: str, path: Path) -> bool:
        """Return whether the cache holds a valid entry of this kind for the file."""
        return cache.enabled() and cache.read(kind, self.digest(kind, path)) is not None

    def _fetch(
        self,
        kind: str,
        path: Path,
        scene: object,
        build: Callable[[object], V],
        dump: Callable[[V], bytes],
        load: Callable[[bytes], V],
    ) -> V:
        def make() -> V:  # a miss: the scene given, else the file loaded (and validated) now
            return build(scene if scene is not None else self.inner.load_file(path))

        return cache.fetch(kind, self.digest(kind, path), make, dump, load)

    def _remember(self, scene: object, path: Path) -> object:
        self._files[id(scene)] = (scene, path)  # keeps the scene alive, so its id stays unique
        return scene

    def _through(
        self, scene: object, by_file: Callable[[Path, object], V], direct: Callable[..., V]
    ) -> V:
        if isinstance(scene, Path):
            return by_file(scene, scene)
        remembered = self._files.get(id(scene))
        if remembered is not None and remembered[0] is scene:
            return by_file(remembered[1], scene)
        return direct(scene)  # a scene built elsewhere: no file to address it by


@functools.cache
def tasks() -> dict[str, CachedTask]:
    """Return the registered task types by id (nothing heavy is imported yet)."""
    return {task_id: CachedTask(task_id) for task_id in MODULES}


def get_task(task_id: str) -> CachedTask:
    """Return a task type; the error lists the known ones."""
    known = tasks()
    if task_id not in known:
        raise ValueError(f"unknown task {task_id!r}; available: {', '.join(sorted(known))}")
    return known[task_id]


def task_of_file(path: Path) -> CachedTask:
    """Return the task type a variant file declares (its ``task`` field)."""
    import yaml

    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the variant file: {exc}") from exc
    if not isinstance(data, dict) or "task" not in data:
        raise ValueError(f'{path}: field task: missing (expected e.g. task: "8.1")')
    return get_task(str(data["task"]))


# --------------------------------------------------------------------------- in parallel


@dataclass(frozen=True)
class Job:
    """One variant file of one task: what a worker process checks or builds."""

    task: str
    label: str
    path: Path


def jobs_of(task_id: str | None = None) -> list[Job]:
    """Return every bundled variant (of one task, or of all) as a job, in table order."""
    chosen = [get_task(task_id)] if task_id else list(tasks().values())
    return [Job(t.id, v, t.path(v)) for t in chosen for v in t.variant_ids()]


def workers(requested: int | None = None) -> int:
    """Return how many processes to use: the request, else every core the process may use."""
    if requested is not None:
        if requested < 1:
            raise ValueError(f"--jobs: expected a number of processes >= 1, got {requested}")
        return requested
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def run_checks(
    jobs: Sequence[Job], processes: int = 1, advance: Callable[[], None] | None = None
) -> Iterator[tuple[Job, list[CheckRecord] | str]]:
    """Check every job (cached results are recalled), yielding results in the jobs' order.

    A variant that cannot be loaded or solved yields its error message instead of results.
    ``advance`` is called as each job finishes (a progress bar), in whatever order they do.
    """
    yield from _in_pool(_check_job, jobs, processes, advance)


def prebuild(
    jobs: Sequence[Job],
    kinds: Sequence[str] = ("key", "sheet"),
    processes: int = 1,
    advance: Callable[[], None] | None = None,
) -> int:
    """Build the missing cache entries of the jobs in parallel; return how many jobs needed it.

    Errors are not raised here: the caller meets them, with their messages, when it computes.
    """
    if not cache.enabled():
        return 0
    missing = [j for j in jobs if not all(get_task(j.task).cached(k, j.path) for k in kinds)]
    for _ in _in_pool(
        functools.partial(_build_job, kinds=tuple(kinds)), missing, processes, advance
    ):
        pass
    return len(missing)


def _check_job(job: Job) -> list[CheckRecord] | str:
    try:
        return get_task(job.task).check_file(job.path)
    except ValueError as exc:  # a bad file, an unsolvable scene (SolveError is a ValueError)
        return str(exc)


def _build_job(job: Job, kinds: tuple[str, ...]) -> str | None:
    task = get_task(job.task)
    build = {"key": task.key_file, "figure": task.figure_file,
             "sheet": task.sheet_file, "check": task.check_file}  # fmt: skip
    try:
        for kind in kinds:
            build[kind](job.path)
    except ValueError as exc:
        return str(exc)
    return None


ORDER = ("8.6", "8.3", "8.5", "8.2", "8.4", "8.1")
"""Tasks in the order the pool lays them out: the symbolic tasks (8.6, 8.3) first, so that the
jobs the workers take from each other at the end (:func:`_next_index`) are the short 8.1 solves."""


def _schedule(jobs: Sequence[Job]) -> list[int]:
    """Return the jobs' indices grouped by task (in :data:`ORDER`), a worked example first."""

    def rank(i: int) -> tuple[int, bool]:
        job = jobs[i]
        return (ORDER.index(job.task) if job.task in ORDER else 0), job.label != "example"

    return sorted(range(len(jobs)), key=rank)


def _segments(count: int, processes: int) -> list[int]:
    """Return ``[start_0, end_0, start_1, end_1, ...]``: the run of jobs each worker begins with."""
    bounds = [count * k // processes for k in range(processes + 1)]
    return [b for k in range(processes) for b in (bounds[k], bounds[k + 1])]


def _next_index(segments: Any, me: int) -> int | None:
    """Take the next job of worker ``me``: the front of its own run, else the back of the longest
    run left (work stealing).  Call with the segments' lock held.

    Each worker so walks one stretch of the schedule, a task at a time, and meets a task's solvers
    (their imports, their per-process caches of compiled models) once; only the stolen tails are
    shared with another worker.
    """
    if segments[2 * me] < segments[2 * me + 1]:
        segments[2 * me] += 1
        return int(segments[2 * me] - 1)
    left = [segments[2 * k + 1] - segments[2 * k] for k in range(len(segments) // 2)]
    victim = max(range(len(left)), key=left.__getitem__)
    if left[victim] <= 0:
        return None
    segments[2 * victim + 1] -= 1
    return int(segments[2 * victim + 1])


def _worker(
    work: Callable[[Job], V], jobs: list[Job], segments: Any, me: int, results: Any, cache_on: bool
) -> None:
    """Run jobs until none is left, sending ``(index, ok, result or traceback)`` to the parent."""
    import traceback

    cache.configure(enabled=cache_on)
    while True:
        with segments.get_lock():
            index = _next_index(segments, me)
        if index is None:
            return
        try:
            results.put((index, True, work(jobs[index])))
        except Exception:  # the parent raises it: a bug, not a bad variant (those are results)
            results.put((index, False, traceback.format_exc()))


def _context(jobs: Sequence[Job]) -> Any:
    """Return the start method: a fork server that has imported the jobs' task modules once,
    where the platform has one (Linux, macOS), else fresh ("spawn") processes.

    Both start from a fresh interpreter, never a fork of the parent (its progress bar runs a
    thread).  Spawned workers would each import sympy, scipy and the solvers (~4 CPU-seconds).
    """
    import multiprocessing

    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(sorted({MODULES[j.task] for j in jobs if j.task in MODULES}))
    return context


def _in_pool(
    work: Callable[[Job], V],
    jobs: Sequence[Job],
    processes: int,
    advance: Callable[[], None] | None,
) -> Iterator[tuple[Job, V]]:
    """Run ``work`` on every job, in this process or in worker processes; yield in jobs' order.

    ``work`` must be picklable (a module-level function or a ``functools.partial`` of one).  An
    exception in a worker is raised here with the worker's traceback; a worker that dies takes
    the run with it (RuntimeError), rather than leaving jobs unreported.
    """
    if processes <= 1 or len(jobs) <= 1:
        for job in jobs:
            result = work(job)
            if advance:
                advance()
            yield job, result
        return
    import queue

    processes = min(processes, len(jobs))
    order = _schedule(jobs)
    scheduled = [jobs[i] for i in order]
    context = _context(jobs)
    segments = context.Array("l", _segments(len(jobs), processes))
    results = context.Queue()
    workers_ = [
        context.Process(
            target=_worker,
            args=(work, scheduled, segments, me, results, cache.enabled()),
            daemon=True,
        )
        for me in range(processes)
    ]
    for p in workers_:
        p.start()
    done: dict[int, V] = {}
    try:
        for position in range(len(jobs)):
            while position not in done:
                try:
                    index, ok, value = results.get(timeout=1.0)
                except queue.Empty:
                    dead = [p.exitcode for p in workers_ if p.exitcode not in (None, 0)]
                    if dead:
                        raise RuntimeError(
                            f"a worker process died (exit code {dead[0]}) with "
                            f"{len(jobs) - len(done)} of {len(jobs)} jobs unreported"
                        ) from None
                    continue
                if not ok:
                    raise RuntimeError(f"{scheduled[index].task} {scheduled[index].label}: "
                                       f"the worker failed:\n{value}")  # fmt: skip
                done[order[index]] = value
                if advance:
                    advance()
            yield jobs[position], done[position]
    finally:
        for p in workers_:
            if p.is_alive():
                p.terminate()
            p.join()
        _stop_fork_server(context)


def _stop_fork_server(context: Any) -> None:
    """Stop the fork server once its workers are done, so that it does not linger holding the
    solvers in memory, and so that its CPU time and its workers' count as this process's children
    (``getrusage``, ``time``) as spawned workers' do.  ``_stop`` is private to multiprocessing:
    where it is missing, the server simply ends with this process."""
    if context.get_start_method() == "forkserver":
        from multiprocessing import forkserver

        stop = getattr(getattr(forkserver, "_forkserver", None), "_stop", None)
        if stop is not None:
            stop()
