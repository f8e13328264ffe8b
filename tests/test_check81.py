"""Every 8.1 variant is well posed, every given matters, and the checks can fail."""

from __future__ import annotations

import pytest

from dynagrade.tasks.t81.check import check_scene
from tests.conftest import VARIANTS_81


@pytest.mark.slow  # dynagrade check in CI runs these checks on every variant
@pytest.mark.parametrize("variant", VARIANTS_81)
def test_every_check_passes(task81, variant):
    results = check_scene(task81.load(variant))
    failed = [f"{r.name}: {r.message}" for r in results if not r.ok]
    assert not failed
    names = {r.name for r in results}
    assert {"well-posed", "closed agrees", "numeric agrees", "simulation agrees"} <= names
    assert {f"{g} matters" for g in task81.load(variant).variant.given} <= names


def _with(scene, **update):
    return scene.model_copy(update={"variant": scene.variant.model_copy(update=update)})


def test_a_given_that_does_not_matter_fails_the_check(task81):
    # Variant 22 asks only f and the path: a height h of the plane would change neither.
    scene = task81.load("22")
    padded = _with(scene, given={**scene.variant.given, "h": "10 m"})
    results = {r.name: r for r in check_scene(padded)}
    assert not results["h matters"].ok
    assert results["l matters"].ok


def test_an_ill_posed_variant_fails_the_first_check(task81):
    scene = task81.load("5")
    results = check_scene(
        _with(scene, given={k: v for k, v in scene.variant.given.items() if k != "tau"})
    )
    assert [(r.name, r.ok) for r in results] == [("well-posed", False)]
    assert "too few givens" in results[0].message


def test_a_vertical_rock_face_is_checked_like_any_other(task81):
    """The worked example at beta = 90 deg: the ledge is as wide as the throw, b = d.

    Fresh data drew this angle (75 deg +25 %); the exact solve crashed on sympy's singular form
    of b = d - h/tan(beta) before (algebra._values_on).
    """
    scene = task81.load("example")
    vertical = _with(scene, given={**scene.variant.given, "beta": "90 deg"})
    results = check_scene(vertical)
    assert [f"{r.name}: {r.message}" for r in results if not r.ok] == []
    from dynagrade.tasks.t81.solver import solve

    values = solve(vertical, "exact").values
    assert values["b"] == pytest.approx(values["d"], rel=1e-14)
    assert values["d"] == pytest.approx(2.103559659301914, rel=1e-12)  # as at 75 deg: the throw
