"""Mechanical checks of one 8.2 variant: it moves, two methods agree, every given matters."""

from __future__ import annotations

from pathlib import Path

from dynagrade.scene.connections import Rolls
from dynagrade.scene.dynamics import energy_theorem, integrate
from dynagrade.scene.forces import Friction, RollingFriction
from dynagrade.tasks.t81.check import Check
from dynagrade.tasks.t82.scene import load_variant, row_values, table
from dynagrade.tasks.t82.solver import motion

STEP = 1e-4


def check_file(path: Path) -> list[Check]:
    """Run every check on a variant file; a failed solve stops after the first check."""
    variant = load_variant(path)
    vid = variant.variant

    def result(name: str, ok: bool, message: str) -> Check:
        return Check(variant=vid, name=name, ok=ok, message=message)

    try:
        mo, s = motion(path)
        v1, a1 = energy_theorem(mo, s)
    except ValueError as exc:
        return [result("moves", False, str(exc))]
    start = mo.force(0.0) - mo.potential_slope(0.0)
    out = [result("moves", start > 0, f"driving generalized force at rest {start:.4g} N > 0; "
                  f"v1 = {v1:.4g} m/s, a1 = {a1:.4g} m/s²")]  # fmt: skip
    try:
        v2, a2 = integrate(mo, s)
        worst = max(_rel(v2, v1), _rel(a2, a1))
        out.append(
            result("integration agrees", worst < 1e-6, f"max relative difference {worst:.1e}")
        )
    except ValueError as exc:
        out.append(result("integration agrees", False, str(exc)))
    from dynagrade.scene.model import thread_misalignments
    from dynagrade.tasks.t82.solver import _model, values

    _, model = _model(path)
    skew = thread_misalignments(model, values(variant, table(path.parent)[variant.variant]))
    out.append(result("drawing consistent", not skew,
                      "; ".join(skew) or "every thread runs in its declared direction"))  # fmt: skip
    out.extend(_statement(variant, path, result))
    out.extend(_sensitivity(variant, path, (v1, a1), result))
    return out


def _statement(variant, path: Path, result) -> list[Check]:  # type: ignore[no-untyped-def]
    row = table(path.parent)[variant.variant]
    scene = variant.scene
    # What the file models, whatever its bodies are called: sliding friction iff f is given,
    # rolling resistance iff δ is given, and only on bodies that roll.
    sliding = sorted({f.body for f in scene.forces if isinstance(f, Friction)})
    rolling = sorted({f.body for f in scene.forces if isinstance(f, RollingFriction)})
    rollers = {c.body for c in scene.connections if isinstance(c, Rolls)}
    off = [b for b in rolling if b not in rollers]
    out = [
        result("sliding friction as stated", bool(sliding) == (row.f is not None),
               f"f {'given' if row.f else 'not given'}; sliding friction "
               f"{'on body ' + ', '.join(sliding) if sliding else 'absent'}"),
        result("rolling friction as stated", bool(rolling) == (row.delta is not None) and not off,
               f"δ {'given' if row.delta else 'not given'}; rolling friction "
               f"{'on body ' + ', '.join(rolling) if rolling else 'absent'}"
               + (f" (body {', '.join(off)} does not roll)" if off else "")),
    ]  # fmt: skip
    for body in scene.bodies:
        if body.shape == "gyration" and body.radius is not None:
            from dynagrade.tasks.t82.solver import values

            vals = values(variant, row)
            i, r = (vals.get(str(x), _num(x)) for x in (body.gyration, body.radius))
            out.append(result(f"i < R of body {body.name}", i < r, f"i = {i:.4g} m, R = {r:.4g} m"))
    return out


def _num(x: object) -> float:
    try:
        return float(x)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return float("nan")


def _sensitivity(variant, path: Path, base, result) -> list[Check]:  # type: ignore[no-untyped-def]
    row = table(path.parent)[variant.variant]
    out = []
    for name, value in row_values(row).items():
        try:
            mo, s = motion(path, overrides={name: value * (1 + STEP)})
            moved = energy_theorem(mo, s)
        except ValueError as exc:
            out.append(result(f"{name} matters", False, f"perturbed {name}: {exc}"))
            continue
        change = max(_rel(a, b) for a, b in zip(moved, base, strict=True))
        if name in variant.cancels:
            out.append(result(f"{name} cancels", change < 1e-9,
                              f"documented as cancelling ({variant.cancels[name]}); change {change:.1e}"))  # fmt: skip
        else:
            out.append(result(f"{name} matters", change > 1e-9,
                              f"a relative change {STEP:g} of {name} moves the answers by {change:.1e}"))  # fmt: skip
    return out


def _rel(a: float, b: float) -> float:
    return abs(a - b) / max(abs(b), 1e-12)
