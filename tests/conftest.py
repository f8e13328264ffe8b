"""Shared fixtures: the 8.1 variants on disk."""

from __future__ import annotations

import pytest

from dynagrade.tasks.t81 import TASK as T81

VARIANTS_81 = T81.variant_ids()


@pytest.fixture(scope="session")
def task81():
    """Return the 8.1 task type."""
    return T81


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
