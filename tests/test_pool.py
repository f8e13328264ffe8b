"""The worker pool of ``dynagrade check`` and cold key building (dynagrade/tasks/registry.py).

Each worker walks its own stretch of the jobs (grouped by task) and then steals from the back of
the longest stretch left; every job is taken exactly once; a worker's exception, or a worker
that dies, is raised in the parent instead of leaving jobs unreported.
"""

from __future__ import annotations

import functools
import sys

import pytest

from dynagrade.tasks.registry import (
    Job,
    _build_job,
    _in_pool,
    _next_index,
    _schedule,
    _segments,
    get_task,
)


def _drain(count: int, processes: int, turns: list[int]) -> list[tuple[int, int]]:
    """Let the workers take jobs in the given turn order (then round robin); return (who, job)."""
    segments = _segments(count, processes)
    taken = []
    for me in [*turns, *list(range(processes)) * count]:
        index = _next_index(segments, me)
        if index is not None:
            taken.append((me, index))
    return taken


@pytest.mark.parametrize(("count", "processes"), [(1, 2), (7, 2), (10, 3), (2, 4), (186, 2)])
def test_every_job_is_taken_exactly_once(count: int, processes: int) -> None:
    taken = _drain(count, processes, [])
    assert sorted(index for _, index in taken) == list(range(count))


def test_a_worker_walks_its_stretch_then_steals_from_the_back() -> None:
    # 10 jobs, 2 workers: stretches 0-4 and 5-9; worker 0 is fast, worker 1 takes one job.
    taken = _drain(10, 2, [1, 0, 0, 0, 0, 0, 0, 0, 0, 0])
    assert taken[0] == (1, 5)
    assert [i for who, i in taken if who == 0] == [0, 1, 2, 3, 4, 9, 8, 7, 6]


def test_the_schedule_groups_jobs_by_task_longest_first() -> None:
    jobs = [
        Job(t, v, get_task(t).path(v))
        for t, v in [("8.1", "1"), ("8.6", "2"), ("8.1", "example"), ("8.6", "example")]
    ]
    order = [(jobs[i].task, jobs[i].label) for i in _schedule(jobs)]
    assert order == [("8.6", "example"), ("8.6", "2"), ("8.1", "example"), ("8.1", "1")]


def _jobs_84(*variants: str) -> list[Job]:
    task = get_task("8.4")
    return [Job("8.4", v, task.path(v)) for v in variants]


def test_an_exception_in_a_worker_is_raised_with_its_traceback(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("DYNAGRADE_CACHE", str(tmp_path / "cache"))
    broken = functools.partial(_build_job, kinds=("no such kind",))  # a KeyError, not a result
    with pytest.raises(RuntimeError, match=r"(?s)8\.4 .*the worker failed.*KeyError"):
        list(_in_pool(broken, _jobs_84("1", "2"), 2, None))


def test_a_worker_that_dies_fails_the_run(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("DYNAGRADE_CACHE", str(tmp_path / "cache"))
    with pytest.raises(RuntimeError, match="a worker process died"):
        list(_in_pool(sys.exit, _jobs_84("1", "2"), 2, None))  # SystemExit ends the process
