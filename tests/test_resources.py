"""The package carries its data: variants/ and templates/ are found through importlib.resources."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

from dynagrade.resources import templates_dir, variants_dir

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
SETUPTOOLS = PYPROJECT["tool"]["setuptools"]
DATA = {"dynagrade.variants": ROOT / "variants", "dynagrade.templates": ROOT / "templates"}


def test_every_task_folder_is_found():
    for task in ("8.1", "8.2", "8.3", "8.4", "8.5", "8.6"):
        assert (variants_dir(task) / "task.yaml").is_file()
        assert (variants_dir(task) / "example.yaml").is_file()
    assert variants_dir("8.1").parent == variants_dir()
    assert (templates_dir() / "sheet.html.j2").is_file()


def test_the_package_list_has_every_package():
    """The explicit list (needed by the package-dir mapping) misses no package of dynagrade/."""
    found = {
        ".".join(p.parent.relative_to(ROOT).parts)
        for p in (ROOT / "dynagrade").rglob("__init__.py")
    }
    assert set(SETUPTOOLS["packages"]) == found | set(DATA)
    assert SETUPTOOLS["package-dir"] == {"dynagrade": "dynagrade", "dynagrade.variants": "variants",
                                         "dynagrade.templates": "templates"}  # fmt: skip


def test_the_package_data_globs_take_every_data_file():
    """Every file of variants/ and templates/ goes into the wheel (nothing but __init__.py left)."""
    for package, folder in DATA.items():
        taken = {p for pattern in SETUPTOOLS["package-data"][package] for p in folder.glob(pattern)}
        files = {
            p for p in folder.rglob("*")
            if p.is_file() and "__pycache__" not in p.parts and p.name != "__init__.py"
        }  # fmt: skip
        assert files - taken == set(), f"{package}: not shipped: {sorted(files - taken)}"


def test_no_code_finds_data_through_file_parents():
    pattern = re.compile(r"__file__\)?(\.resolve\(\))?\.parents?\b")
    offenders = [
        str(p.relative_to(ROOT))
        for p in (ROOT / "dynagrade").rglob("*.py")
        if pattern.search(p.read_text(encoding="utf-8"))
    ]
    assert offenders == []
