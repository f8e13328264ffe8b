"""The data dynagrade ships with: the variant files and the sheet templates.

In the repository they live at the top level (``variants/``, ``templates/``); the build maps them
into the package as ``dynagrade.variants`` and ``dynagrade.templates`` (``pyproject.toml``,
``[tool.setuptools] package-dir``), so a wheel carries them and an editable install sees the
checkout's files.  Code finds them here, through :mod:`importlib.resources`, never through
``__file__``.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path


def _directory(package: str) -> Path:
    """Return the folder of a data package; it must be on the file system (not a zip)."""
    root = files(package)
    if not isinstance(root, Path) or not root.is_dir():
        raise RuntimeError(
            f"{package}: the data of dynagrade must be installed as files (got {root!r}); "
            "install the wheel with pip instead of running it from a zip archive"
        )
    return root


def variants_dir(task: str | None = None) -> Path:
    """Return the bundled ``variants/`` folder, or the folder of one task (``8.1`` ...)."""
    root = _directory("dynagrade.variants")
    return root if task is None else root / task


def templates_dir() -> Path:
    """Return the bundled ``templates/`` folder (jinja2 sheets and keys, the stylesheet)."""
    return _directory("dynagrade.templates")
