"""Speed against accuracy for tasks 8.3 (virtual work), 8.5 (vibrations) and 8.6 (Lagrange),
and the solve times of 8.3, 8.5 and 8.6.

* 8.6: the closed-form laws q(t) against numerical integration of the same equations with
  scipy's integrators (RK45, DOP853, LSODA, Radau, BDF) at several tolerances, on an ordinary
  case (the worked example) and a stiff one (the same system with a large viscosity b), plus a
  fixed-step explicit RK4 that diverges on the stiff case.
* 8.5: the closed-form frequency k = √(C/A) against the frequency measured on a simulation of
  the full nonlinear model, at several release amplitudes and tolerances.
* 8.3: the unknown from first-order virtual work at the drawing against the one from finite
  differences of the positions (Newton on the connections) at steps ε = 1e-1 … 1e-10, every
  variant: truncation error at large ε, round-off at small ε.
* Solve time per variant (cold key building) of 8.3, 8.5 and 8.6.

Usage::

    python scripts/bench_dynamics.py [--quick] [--out DIR]

Writes ``DIR/dynamics.json``, ``DIR/speed_accuracy_86.png``, ``_85.png`` and ``_83.png``
(matplotlib from the ``bench`` extra), and prints a table.  Timings are medians of several
wall-clock runs on one core; nothing is asserted (the tests assert the accuracy).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import platform
import statistics
import time
from collections.abc import Callable
from functools import partial
from pathlib import Path

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from dynagrade.scene.lagrange import T, compile_equations, stiffness

METHODS = ("RK45", "DOP853", "LSODA", "Radau", "BDF")
TOLERANCES = (1e-3, 1e-6, 1e-9, 1e-12)
STIFF_B = 1e4
"""N·s/m: the example's damper made stiff (its rate b/μ ≈ 1e3 1/s against a 1 s horizon)."""
NFEV_CAP = 2_000_000


def median_time(fn: Callable[[], object], runs: int) -> tuple[float, object]:
    """Return (median wall time over ``runs`` calls, the last result)."""
    times, out = [], None
    for _ in range(runs):
        start = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), out


def rk4(rhs: Callable, y0: np.ndarray, times: np.ndarray) -> np.ndarray:  # type: ignore[type-arg]
    """Classic explicit RK4 on the output grid (fixed step)."""
    y, out = y0.copy(), [y0]
    for t0, t1 in itertools.pairwise(times):
        h = t1 - t0
        k1 = rhs(t0, y)
        k2 = rhs(t0 + h / 2, y + h / 2 * k1)
        k3 = rhs(t0 + h / 2, y + h / 2 * k2)
        k4 = rhs(t1, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(y)
    return np.array(out).T


def lagrange_case(name: str, b_value: float | None, runs: int, tolerances: tuple) -> dict:  # type: ignore[type-arg]
    """Time and error of each integrator against the closed form for the 8.6 example."""
    from dynagrade.tasks.t86 import TASK, solve

    sol = solve(TASK.load("example"))
    numbers = dict(sol.numbers)
    if b_value is not None:
        numbers[sp.Symbol("b", positive=True)] = b_value
    horizon = sol.variant.law_horizon
    times = np.linspace(0.0, horizon, 201)
    laws = [sp.lambdify(T, law.subs(numbers), "numpy") for law in sol.laws or ()]
    closed_time, exact = median_time(
        lambda: np.array([np.broadcast_to(f(times), times.shape) for f in laws]), runs
    )
    motion = compile_equations(sol.eom, numbers)
    y0 = np.array([float(sp.sympify(v).subs(numbers)) for v in (*sol.q0, *sol.qd0)])
    scale = np.maximum(np.abs(exact).max(axis=1, keepdims=True), 1e-12)
    rows = [{"case": name, "method": "closed form", "rtol": None, "time_s": closed_time,
             "error": 0.0, "nfev": 0, "ok": True}]  # fmt: skip
    for method in METHODS:
        for rtol in tolerances:

            def run(method: str = method, rtol: float = rtol) -> object:
                return solve_ivp(motion.rhs, (0.0, horizon), y0, method=method, t_eval=times,
                                 rtol=rtol, atol=rtol * 1e-3)  # fmt: skip

            if method in ("RK45", "DOP853") and b_value is not None and rtol < 1e-6:
                reps = 1  # the explicit methods crawl on the stiff case: one pass is enough
            else:
                reps = runs
            elapsed, res = median_time(run, reps)
            ok = bool(res.success) and res.y.shape[1] == times.size  # type: ignore[attr-defined]
            err = float((np.abs(res.y[:2] - exact) / scale).max()) if ok else math.inf  # type: ignore[attr-defined]
            rows.append({"case": name, "method": method, "rtol": rtol, "time_s": elapsed,
                         "error": err, "nfev": int(res.nfev), "ok": ok})  # type: ignore[attr-defined]  # fmt: skip
    with np.errstate(all="ignore"):
        elapsed, fixed = median_time(lambda: rk4(motion.rhs, y0, times), runs)
    fixed_q = np.asarray(fixed)[:2]
    finite = bool(np.all(np.isfinite(fixed_q)))
    err = float((np.abs(fixed_q - exact) / scale).max()) if finite else math.inf
    rows.append({"case": name, "method": "RK4 fixed step", "rtol": None, "time_s": elapsed,
                 "error": err, "nfev": 4 * (times.size - 1), "ok": finite and err < 1e-2})  # fmt: skip
    return {
        "case": name,
        "b": float(numbers[sp.Symbol("b", positive=True)]),
        "stiffness": stiffness(motion, y0, horizon),
        "rows": rows,
    }


def vibration_case(variant: str, runs: int) -> dict:  # type: ignore[type-arg]
    """Closed-form k against the simulated frequency of the nonlinear model (8.5)."""
    from dynagrade.scene.vibration import simulated_frequency, small_vibrations
    from dynagrade.tasks.t85 import TASK

    model, values = TASK.scene_values(TASK.load(variant))
    params = {k: v for k, v in values.items() if k in model.symbols}
    closed_time, vib = median_time(lambda: small_vibrations(model, params), runs)
    rows = [{"method": "closed form", "amplitude": None, "rtol": None, "time_s": closed_time,
             "error": 0.0}]  # fmt: skip
    for amplitude in (1e-2, 1e-3, 1e-4):
        for rtol in (1e-6, 1e-9, 1e-12):
            elapsed, k_sim = median_time(
                lambda a=amplitude, r=rtol: simulated_frequency(model, params, a, rtol=r), runs
            )
            rows.append({"method": "simulation", "amplitude": amplitude, "rtol": rtol,
                         "time_s": elapsed, "error": abs(k_sim - vib.k) / vib.k})  # type: ignore[attr-defined,operator]  # fmt: skip
    return {"variant": variant, "k": vib.k, "rows": rows}  # type: ignore[attr-defined]


STEPS_83 = (1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-8, 1e-10)


def statics_case(runs: int, quick: bool) -> dict:  # type: ignore[type-arg]
    """8.3: virtual work at the drawing (method 1) against finite differences of the positions
    (method 2) at several steps ε, over every variant: the error of the unknown found."""
    from dynagrade.scene.statics import (
        StaticsError,
        solve_by_finite_differences,
        solve_equilibrium,
    )
    from dynagrade.tasks import t83

    ids = ["example", "1", "11", "21"] if quick else t83.TASK.variant_ids()
    rows = []
    for v in ids:
        path = t83.TASK.load(v)
        variant, model = t83._model(path)
        row = t83.table(path.parent)[variant.variant]
        vals = t83.values(variant, row)
        exact_time, eq = median_time(partial(solve_equilibrium, model, row.determine, vals), runs)
        rows.append({"variant": v, "method": "virtual work (first order)", "eps": None,
                     "time_s": exact_time, "error": 0.0})  # fmt: skip
        for eps in STEPS_83:
            fd = partial(solve_by_finite_differences, model, row.determine, vals, eps)
            try:
                elapsed, got = median_time(fd, runs)
                err = abs(float(got) - eq.value) / abs(eq.value)  # type: ignore[arg-type,attr-defined]
                failure = ""
            except StaticsError as exc:  # ε too large: the mechanism leaves its assembly
                elapsed, err, failure = math.nan, math.inf, str(exc)
            rows.append({"variant": v, "method": "finite differences", "eps": eps,
                         "time_s": elapsed, "error": err, "failure": failure})  # fmt: skip
    return {"variants": ids, "rows": rows}


def chart_83(case: dict, path: Path) -> None:  # type: ignore[type-arg]
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4.5))
    fd = [r for r in case["rows"] if r["method"] == "finite differences"]
    fine = [r for r in fd if math.isfinite(r["error"])]
    for eps in STEPS_83:
        errs = [max(r["error"], 1e-17) for r in fine if r["eps"] == eps]
        ax.scatter([eps] * len(errs), errs, s=8, color="tab:blue", alpha=0.5)
        failed = sum(1 for r in fd if r["eps"] == eps and not math.isfinite(r["error"]))
        if failed:
            ax.annotate(f"{failed} fail", (eps, 1.0), fontsize=7, color="crimson", ha="center")
    steps = [e for e in STEPS_83 if any(r["eps"] == e for r in fine)]
    med = [statistics.median(max(r["error"], 1e-17) for r in fine if r["eps"] == e) for e in steps]
    worst = [max(max(r["error"], 1e-17) for r in fine if r["eps"] == e) for e in steps]
    ax.loglog(steps, med, "o-", color="tab:blue", label="median over the variants")
    ax.loglog(steps, worst, "s--", color="tab:red", label="worst variant (that assembles)")
    ax.set_xlabel("virtual displacement ε (m or rad of q)")
    ax.set_ylabel("relative error of the unknown (P, M, Q, c, h)")
    ax.set_title(
        f"8.3: finite differences vs first-order virtual work ({len(case['variants'])} variants)"
    )
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def solve_times(task_id: str, variants: list[str] | None) -> dict:  # type: ignore[type-arg]
    """Time answer_key per variant in this (warm-import) process, caches cleared first."""
    from dynagrade.tasks.registry import get_task

    task = get_task(task_id)
    ids = variants or task.variant_ids()
    out = {}
    for v in ids:
        start = time.perf_counter()
        task.answer_key(task.load(v))
        out[v] = time.perf_counter() - start
    return {"per_variant_s": out, "total_s": sum(out.values()),
            "median_s": statistics.median(out.values()) if out else None}  # fmt: skip


def chart_86(cases: list[dict], path: Path) -> None:  # type: ignore[type-arg]
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(cases), figsize=(6 * len(cases), 4.5), squeeze=False)
    markers = dict(zip(METHODS, "os^Dv", strict=True))
    for ax, case in zip(axes[0], cases, strict=True):
        for method in METHODS:
            pts = [r for r in case["rows"] if r["method"] == method and r["ok"]]
            ax.loglog([r["time_s"] for r in pts], [max(r["error"], 1e-16) for r in pts],
                      marker=markers[method], label=method)  # fmt: skip
        closed = next(r for r in case["rows"] if r["method"] == "closed form")
        ax.axvline(closed["time_s"], color="k", ls="--", lw=1, label="closed form (exact)")
        fixed = next(r for r in case["rows"] if r["method"] == "RK4 fixed step")
        if not fixed["ok"]:
            ax.text(0.02, 0.95, "explicit RK4, h = 5 ms: diverges", transform=ax.transAxes,
                    va="top", color="crimson")  # fmt: skip
        ax.set_title(f"8.6 example, b = {case['b']:g} N·s/m (|λ|·T = {case['stiffness']:.2g})")
        ax.set_xlabel("time per integration (s)")
        ax.set_ylabel("largest relative error of q(t)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def chart_85(case: dict, path: Path) -> None:  # type: ignore[type-arg]
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4.5))
    for amplitude in (1e-2, 1e-3, 1e-4):
        pts = [r for r in case["rows"] if r["amplitude"] == amplitude]
        ax.loglog([r["time_s"] for r in pts], [max(r["error"], 1e-16) for r in pts], marker="o",
                  label=f"simulation from {amplitude:g} m (rtol 1e-6…1e-12)")  # fmt: skip
    closed = case["rows"][0]
    ax.axvline(closed["time_s"], color="k", ls="--", lw=1, label="closed form k = √(C/A)")
    ax.set_title(f"8.5 variant {case['variant']}: k = {case['k']:.4g} 1/s")
    ax.set_xlabel("time per solve (s)")
    ax.set_ylabel("relative gap to the closed-form k")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a short smoke run")
    ap.add_argument("--out", type=Path, default=Path("bench-out"))
    args = ap.parse_args(argv)
    runs = 1 if args.quick else 5
    tolerances = (1e-3, 1e-9) if args.quick else TOLERANCES
    args.out.mkdir(parents=True, exist_ok=True)
    summary: dict = {  # type: ignore[type-arg]
        "python": platform.python_version(),
        "cpus": os.cpu_count(),
        "load_average": os.getloadavg()[0] if hasattr(os, "getloadavg") else None,
        "runs": runs,
    }
    cases = [lagrange_case("ordinary", None, runs, tolerances),
             lagrange_case("stiff", STIFF_B, runs, tolerances)]  # fmt: skip
    summary["lagrange"] = cases
    summary["vibration"] = vibration_case("example", runs)
    summary["statics"] = statics_case(runs, args.quick)
    quick_ids = ["example", "1"] if args.quick else None
    summary["solve_times"] = {t: solve_times(t, quick_ids) for t in ("8.3", "8.5", "8.6")}
    (args.out / "dynamics.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
    try:
        chart_86(cases, args.out / "speed_accuracy_86.png")
        chart_85(summary["vibration"], args.out / "speed_accuracy_85.png")
        chart_83(summary["statics"], args.out / "speed_accuracy_83.png")
    except ImportError:
        print("matplotlib missing (pip install -e .[bench]): no charts")
    for case in cases:
        print(f"\n8.6 example, b = {case['b']:g} N·s/m, stiffness |λ|·T = {case['stiffness']:.3g}")
        print(f"{'method':>15} {'rtol':>8} {'time':>10} {'error':>9} {'nfev':>8}")
        for r in case["rows"]:
            rtol = "" if r["rtol"] is None else f"{r['rtol']:.0e}"
            print(f"{r['method']:>15} {rtol:>8} {r['time_s'] * 1e3:>8.2f}ms "
                  f"{r['error']:>9.1e} {r['nfev']:>8}")  # fmt: skip
    vib = summary["vibration"]
    print(f"\n8.5 variant {vib['variant']}: k = {vib['k']:.6g} 1/s")
    for r in vib["rows"]:
        print(f"  {r['method']:>12} a={r['amplitude']} rtol={r['rtol']} "
              f"{r['time_s'] * 1e3:.2f} ms gap {r['error']:.1e}")  # fmt: skip
    st = summary["statics"]
    print(f"\n8.3 finite differences vs virtual work, {len(st['variants'])} variants")
    for eps in STEPS_83:
        at = [r for r in st["rows"] if r["eps"] == eps]
        errs = [r["error"] for r in at if math.isfinite(r["error"])]
        times = [r["time_s"] for r in at if math.isfinite(r["error"])]
        failed = len(at) - len(errs)
        print(f"  eps {eps:.0e}: median error {statistics.median(errs):.1e}, worst {max(errs):.1e}, "
              f"median time {statistics.median(times) * 1e3:.2f} ms, {failed} cannot move that far")  # fmt: skip
    first = [r["time_s"] for r in st["rows"] if r["eps"] is None]
    print(f"  first-order virtual work: median time {statistics.median(first) * 1e3:.2f} ms")
    for t, s in summary["solve_times"].items():
        print(f"\n{t}: {len(s['per_variant_s'])} keys in {s['total_s']:.2f} s "
              f"(median {s['median_s']:.3f} s per variant)")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
