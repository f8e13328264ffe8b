"""The key cache: found when fresh, rebuilt when stale or corrupt, safe under two processes."""

from __future__ import annotations

import multiprocessing
import shutil
from pathlib import Path

import pytest

from dynagrade import cache
from dynagrade.tasks.registry import get_task

VARIANTS = Path(__file__).resolve().parents[1] / "variants"


@pytest.fixture
def cache_dir(tmp_path, monkeypatch) -> Path:
    """A fresh cache folder of this test only, the cache switched on."""
    folder = tmp_path / "cache"
    monkeypatch.setenv(cache.ENV, str(folder))
    monkeypatch.setattr(cache, "_enabled", None)
    return folder


class Counter:
    """A builder that counts how often it is asked."""

    def __init__(self, value: str = "answer") -> None:
        self.calls = 0
        self.value = value

    def __call__(self) -> str:
        self.calls += 1
        return self.value


def fetch(build, digest="d" * 64):
    return cache.fetch("test", digest, build, str.encode, bytes.decode)


def entry_file(folder: Path) -> Path:
    (path,) = folder.rglob("*.json")
    return path


def test_a_second_fetch_reads_the_entry(cache_dir):
    build = Counter()
    assert fetch(build) == fetch(build) == "answer"
    assert build.calls == 1
    assert entry_file(cache_dir).parent == cache_dir / cache.LAYOUT / "test"


@pytest.mark.parametrize(
    "damage",
    [
        lambda raw: raw[:-1] + bytes([raw[-1] ^ 1]),  # a flipped bit in the payload
        lambda raw: raw[: len(raw) // 2],  # a torn write
        lambda raw: raw.split(b"\n", 1)[1],  # no header
        lambda raw: b"",
    ],
    ids=["bit-flip", "truncated", "no-header", "empty"],
)
def test_a_corrupt_entry_is_rebuilt_and_replaced(cache_dir, damage):
    build = Counter()
    fetch(build)
    path = entry_file(cache_dir)
    path.write_bytes(damage(path.read_bytes()))
    assert fetch(build) == "answer" and build.calls == 2
    assert cache.read("test", "d" * 64) == b"answer"  # the entry is whole again


def test_an_entry_that_no_longer_loads_is_rebuilt(cache_dir):
    build = Counter()
    cache.write("test", "d" * 64, b"old shape")

    def load(raw: bytes) -> str:
        raise ValueError("not a record of today")

    assert cache.fetch("test", "d" * 64, build, str.encode, load) == "answer"
    assert build.calls == 1


def test_the_digest_follows_the_files_and_the_code(tmp_path, monkeypatch):
    a = tmp_path / "v01.yaml"
    a.write_text("x: 1\n")
    first = cache.entry_digest("key", "8.1", [a, tmp_path / "table.yaml"])
    assert cache.entry_digest("key", "8.1", [a, tmp_path / "table.yaml"]) == first
    assert cache.entry_digest("figure", "8.1", [a]) != cache.entry_digest("key", "8.1", [a])
    (tmp_path / "table.yaml").write_text("rows: []\n")  # a file that appears counts
    assert cache.entry_digest("key", "8.1", [a, tmp_path / "table.yaml"]) != first
    a.write_text("x: 2\n")
    changed = cache.entry_digest("key", "8.1", [a])
    monkeypatch.setattr(cache, "code_digest", lambda: "another commit")
    assert cache.entry_digest("key", "8.1", [a]) != changed


def test_the_code_digest_covers_the_package_source():
    import dynagrade

    digest = cache.code_digest()
    assert len(digest) == 64 and digest == cache.code_digest()
    assert Path(dynagrade.__file__).parent.joinpath("cache.py").is_file()


@pytest.mark.parametrize("setting", ["off", "0", "OFF"])
def test_off_in_the_environment_bypasses(tmp_path, monkeypatch, setting):
    monkeypatch.setenv(cache.ENV, setting)
    monkeypatch.setattr(cache, "_enabled", None)
    monkeypatch.chdir(tmp_path)
    build = Counter()
    fetch(build)
    fetch(build)
    assert build.calls == 2 and not cache.enabled()
    assert not list(tmp_path.rglob("*.json"))


def test_configure_bypasses(cache_dir, monkeypatch):
    monkeypatch.setattr(cache, "_enabled", False)
    build = Counter()
    fetch(build)
    fetch(build)
    assert build.calls == 2 and not cache_dir.exists()


def test_the_default_folder_is_the_users_cache(monkeypatch):
    import platformdirs

    monkeypatch.delenv(cache.ENV, raising=False)
    assert cache.cache_dir() == Path(platformdirs.user_cache_dir("dynagrade", appauthor=False))


def test_an_unwritable_cache_costs_speed_not_results(tmp_path, monkeypatch, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("a file where the cache folder should be")
    monkeypatch.setenv(cache.ENV, str(blocker / "cache"))
    monkeypatch.setattr(cache, "_enabled", None)
    monkeypatch.setattr(cache, "_warned", False)
    build = Counter()
    assert fetch(build) == fetch(build) == "answer"
    assert build.calls == 2
    assert capsys.readouterr().err.count("not caching") == 1


PAYLOADS = (b"A" * 300_000, b"B" * 150_000)


def _writer(folder: str, payload: bytes, times: int) -> None:
    import os

    os.environ[cache.ENV] = folder
    for _ in range(times):
        cache.write("race", "r" * 64, payload)


def test_two_processes_writing_one_entry_leave_it_whole(cache_dir):
    """Readers during the race and after it see one whole payload or nothing, never a mix."""
    context = multiprocessing.get_context("spawn")
    writers = [context.Process(target=_writer, args=(str(cache_dir), p, 150)) for p in PAYLOADS]
    for w in writers:
        w.start()
    seen = set()
    while any(w.is_alive() for w in writers):
        got = cache.read("race", "r" * 64)
        if got is not None:
            assert got in PAYLOADS
            seen.add(got[:1])
    for w in writers:
        w.join()
        assert w.exitcode == 0
    assert cache.read("race", "r" * 64) in PAYLOADS
    assert seen  # the reader did look while the writers ran
    leftovers = [p.name for p in (cache_dir / cache.LAYOUT / "race").iterdir()]
    assert leftovers == ["r" * 64 + ".json"]  # no temporary file left behind


# --------------------------------------------------------------------------- through the registry


def test_a_task_key_is_cached_and_follows_its_file(cache_dir, tmp_path, monkeypatch):
    """A key comes from the cache the second time; an edited variant file gets a new key."""
    task = get_task("8.1")
    mine = tmp_path / "mine.yaml"
    shutil.copy(VARIANTS / "8.1" / "v01.yaml", mine)
    first = task.key_file(mine)
    calls = []
    monkeypatch.setattr(task.inner, "answer_key", lambda s: calls.append(s) or first)
    assert task.key_file(mine) == first and calls == []
    mine.write_text(
        mine.read_text(encoding="utf-8").replace("l: 10 m", "l: 12 m"), encoding="utf-8"
    )
    task.key_file(mine)
    assert len(calls) == 1


def test_the_task_interface_goes_through_the_cache(cache_dir, monkeypatch):
    task = get_task("8.4")
    scene = task.load("1")
    key = task.answer_key(scene)
    assert task.cached("key", task.path("1"))
    monkeypatch.setattr(task.inner, "answer_key", lambda s: pytest.fail("not from the cache"))
    assert task.answer_key(task.load("1")) == key


def test_a_validated_file_is_not_validated_again_until_it_changes(cache_dir, tmp_path, monkeypatch):
    task = get_task("8.4")
    mine = tmp_path / "v01.yaml"
    shutil.copy(VARIANTS / "8.4" / "v01.yaml", mine)
    shutil.copy(VARIANTS / "8.4" / "table.yaml", tmp_path / "table.yaml")
    assert task.load_file(mine) == mine  # validated, and recorded as valid
    real = task.inner.load_file
    monkeypatch.setattr(task.inner, "load_file", lambda p: pytest.fail("validated again"))
    assert task.load_file(mine) == mine
    edited = tmp_path / "v01-edited.yaml"  # a new name: the task memoizes its models by path
    edited.write_text(mine.read_text(encoding="utf-8") + "\nunknown_key: 1\n", encoding="utf-8")
    monkeypatch.setattr(task.inner, "load_file", real)
    with pytest.raises(ValueError, match="unknown_key"):
        task.load_file(edited)


def test_a_scene_that_is_not_its_file_is_always_loaded(cache_dir, monkeypatch):
    task = get_task("8.1")
    first = task.load("4")
    assert not isinstance(first, Path)
    calls = []
    real = task.inner.load_file
    monkeypatch.setattr(task.inner, "load_file", lambda p: calls.append(p) or real(p))
    assert task.load("4") == first and len(calls) == 1


def test_the_pool_keeps_the_jobs_order_and_agrees_with_one_process(cache_dir):
    """Two spawned workers (longest first) give in the jobs' order what one process recalls."""
    from dynagrade.tasks.registry import Job, run_checks

    task = get_task("8.4")
    jobs = [Job("8.4", v, task.path(v)) for v in ("3", "1", "example", "2")]
    advanced = []
    pooled = list(run_checks(jobs, processes=2, advance=lambda: advanced.append(1)))
    assert [job.label for job, _ in pooled] == ["3", "1", "example", "2"]
    assert len(advanced) == len(jobs)
    assert all(not isinstance(r, str) and r and all(c.ok for c in r) for _, r in pooled)
    recalled = list(run_checks(jobs, processes=1))  # from the cache the workers filled
    assert recalled == pooled
