"""Shared fixtures (the 8.1 variants on disk), the tests' key cache, the fresh-data summary."""

from __future__ import annotations

import os

import pytest

from dynagrade.cache import ENV
from dynagrade.tasks.t81 import TASK as T81

VARIANTS_81 = T81.variant_ids()


@pytest.fixture(scope="session")
def task81():
    """Return the 8.1 task type."""
    return T81


def pytest_configure(config: pytest.Config) -> None:
    """Keep the tests' answer keys in the project's pytest cache, not in the user's.

    A re-run finds them there (warm), and the keys of the tests' throwaway variants do not pile
    up in the user's cache folder.  A ``DYNAGRADE_CACHE`` the caller set wins: a cold run is
    ``DYNAGRADE_CACHE=$(mktemp -d) python -m pytest``.  xdist's workers inherit the variable.
    """
    if os.environ.get(ENV, "").strip() or getattr(config, "cache", None) is None:
        return
    os.environ[ENV] = str(config.cache.mkdir("dynagrade-cache"))


def pytest_terminal_summary(terminalreporter: pytest.TerminalReporter) -> None:
    """Print what tests handed over as ``("fresh data", line)`` (the refusal counts of the fresh
    data sweeps): a report's user properties come back from xdist workers, print() does not."""
    lines = [
        value
        for report in terminalreporter.getreports("passed")
        for name, value in report.user_properties
        if name == "fresh data"
    ]
    if lines:
        terminalreporter.section("fresh data: kept and refused candidates")
        for line in sorted(lines):
            terminalreporter.line(line)
