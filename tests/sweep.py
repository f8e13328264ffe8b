"""Per-variant sweeps: a sample in the default run, every variant under ``-m slow``.

The default ``python -m pytest`` keeps the worked example and every :data:`EVERY`-th variant
of a sweep; the others are marked ``slow`` and ``sweep``, and ``.ci/run`` runs them all
(``-m "slow and sweep"``), so every variant is still tested before a change lands.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import pytest

EVERY = 8
"""1 in 8 variants by default: 4 of 30, plus the worked example (as test_figure_properties.py)."""


def variants(
    ids: Iterable[str], *, every: int = EVERY, always: Sequence[str] = ("example",)
) -> list[object]:
    """Parameters of a sweep over ``ids``: a sample runs by default, the rest under slow."""
    out: list[object] = []
    for i, variant in enumerate(ids):
        default = variant in always or i % every == 0
        marks = () if default else (pytest.mark.slow, pytest.mark.sweep)
        out.append(pytest.param(variant, id=str(variant), marks=marks))
    return out
