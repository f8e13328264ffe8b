"""Fuzz the batch grader with seeded, mutated answer files (generator: scripts/fuzz_grade.py).

Asserted by ``check_run``: no internal error, one row per file and per missing student, nothing
written outside the output folder, the submission folder byte-identical before and after, and a
second run byte-identical to the first.  The default run grades 2,000 files; 20,000 run under
``-m slow -k sample`` (a couple of minutes) and nightly as ``python scripts/fuzz_grade.py``.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

_SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "fuzz_grade.py"


def _fuzz():  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location("fuzz_grade", _SCRIPT)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("fuzz_grade", module)
    spec.loader.exec_module(module)
    return module


def _run(tmp_path: Path, files: int, seed: int) -> None:
    fuzz = _fuzz()
    folder = tmp_path / "submissions"
    fuzz.make_folder(folder, files, max(1, files // 4), seed)
    count, _ = fuzz.check_run(folder, fuzz.roster(max(1, files // 4)), tmp_path)
    assert count == files


def test_fuzz_2000_files(tmp_path: Path) -> None:
    _run(tmp_path, 2000, seed=11)


def test_the_generator_is_seeded(tmp_path: Path) -> None:
    fuzz = _fuzz()
    fuzz.make_folder(tmp_path / "a", 50, 10, 5)
    fuzz.make_folder(tmp_path / "b", 50, 10, 5)
    assert fuzz.tree_digest(tmp_path / "a") == fuzz.tree_digest(tmp_path / "b")
    fuzz.make_folder(tmp_path / "c", 50, 10, 6)
    assert fuzz.tree_digest(tmp_path / "a") != fuzz.tree_digest(tmp_path / "c")


def test_the_checks_can_fail(tmp_path: Path) -> None:
    """A folder that changes under grading is caught (the check is not vacuous)."""
    fuzz = _fuzz()
    folder = tmp_path / "submissions"
    fuzz.make_folder(folder, 5, 2, 1)
    manifest = fuzz.roster(2)
    (tmp_path / "out").mkdir()
    original = fuzz.tree_digest

    calls = []

    def digest(root: Path) -> dict[str, str]:
        calls.append(root)
        found = original(root)
        if root == folder and len([c for c in calls if c == folder]) == 2:
            found["extra"] = "changed"
        return found

    fuzz.tree_digest = digest
    with pytest.raises(AssertionError, match="submission folder changed"):
        fuzz.check_run(folder, manifest, tmp_path)


@pytest.mark.slow
def test_fuzz_sample_20000_files(tmp_path: Path) -> None:
    _run(tmp_path, 20_000, seed=20)
