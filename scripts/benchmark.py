"""Benchmark dynagrade: solve time, speed vs accuracy, grading throughput (8.1); 8.2 and 8.4.

Usage::

    python scripts/benchmark.py [--quick] [--out bench-out] [--repeats N] [--budget S]

Writes ``<out>/speed_accuracy.csv``, ``<out>/speed_accuracy.png`` (8.1),
``<out>/speed_accuracy_82.png`` (8.2) and ``<out>/summary.json`` and prints a summary table.  Every timing is ``time.perf_counter`` wall time in this single
process (the grader is single-threaded, so it runs on one core); nothing is asserted.
See scripts/README.md.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

QUICK_VARIANTS = ("1", "8", "11", "22", "example")
"""The --quick subset: a slope, a driven ramp, variant 11 (only P/M fixed), 22, the example."""

QUICK_82 = ("1", "4", "20", "24", "example")
"""The --quick subset of 8.2: a constant-A scene (1) and four position-dependent ones."""

QUICK_84 = ("1", "2", "7", "18", "example")
"""The --quick subset of 8.4: one and two weights, a slope, the example."""

ZERO_FLOOR = 1e-17
"""A relative error of exactly 0 is drawn at this value on the log chart."""

COLD_CHILD = r"""
import json, sys, time
t0 = time.perf_counter()
from dynagrade.tasks.t81 import TASK
from dynagrade.tasks.t81.key import answer_key
t1 = time.perf_counter()
per = {}
for v in json.loads(sys.argv[1]):
    s = time.perf_counter()
    answer_key(TASK.load(v))
    per[v] = time.perf_counter() - s
t2 = time.perf_counter()
print(json.dumps({"import_s": t1 - t0, "keys_s": t2 - t1, "per_variant_s": per}))
"""

COLD_SCENE_CHILD = r"""
import importlib, json, sys, time
t0 = time.perf_counter()
modules = [importlib.import_module(name) for name in json.loads(sys.argv[1])]
TASK = modules[0].TASK
t1 = time.perf_counter()
per = {}
for v in json.loads(sys.argv[2]):
    s = time.perf_counter()
    TASK.answer_key(TASK.load(v))
    per[v] = time.perf_counter() - s
t2 = time.perf_counter()
print(json.dumps({"import_s": t1 - t0, "keys_s": t2 - t1, "per_variant_s": per}))
"""


# --------------------------------------------------------------------------- configurations


@dataclass(frozen=True)
class Config:
    """One way of solving: a method and its keyword arguments."""

    method: str
    label: str
    kwargs: dict = field(default_factory=dict)

    @property
    def config(self) -> str:
        return " ".join(f"{k}={v}" for k, v in self.kwargs.items()) or "-"


def default_configs() -> list[Config]:
    """The solver's methods at their default settings (section 1: warm solve time)."""
    return [
        Config("exact", "exact"),
        Config("closed", "closed"),
        Config("numeric", "numeric xtol=1e-14 (default)", {"xtol": 1e-14}),
        Config(
            "ode",
            "ode RK45 rtol=1e-10 (default)",
            {"ode_method": "RK45", "rtol": 1e-10, "xtol": 1e-14},
        ),
    ]


def grid_configs(quick: bool) -> list[Config]:
    """The speed-accuracy grid (section 2); the defaults of section 1 are added to it."""
    if quick:
        return [
            Config("numeric", "numeric xtol=1e-06", {"xtol": 1e-6}),
            Config(
                "ode", "ode RK45 rtol=1e-06", {"ode_method": "RK45", "rtol": 1e-6, "xtol": 1e-6}
            ),
        ]
    out = [Config("numeric", f"numeric xtol={x:.0e}", {"xtol": x}) for x in (1e-3, 1e-6, 1e-10)]
    for ode in ("RK23", "RK45", "DOP853"):
        for tol in (1e-3, 1e-6, 1e-9):
            kw = {"ode_method": ode, "rtol": tol, "xtol": tol}
            out.append(Config("ode", f"ode {ode} rtol={tol:.0e}", kw))
    for ode in ("LSODA", "Radau"):
        kw = {"ode_method": ode, "rtol": 1e-6, "xtol": 1e-6}
        out.append(Config("ode", f"ode {ode} rtol=1e-06", kw))
    return out


# --------------------------------------------------------------------------- measuring solves


@dataclass
class Run:
    """What one configuration did over the variants."""

    cfg: Config
    repeats: int = 0
    times: dict[str, list[float]] = field(default_factory=dict)  # per variant, each repeat
    values: dict[str, dict[str, float]] = field(default_factory=dict)  # last solution's values
    failures: dict[str, str] = field(default_factory=dict)  # variant -> "Error: message"
    warnings: int = 0
    last: dict[str, object] = field(default_factory=dict)  # last solution object per variant

    def median_per_variant(self) -> dict[str, float]:
        return {v: statistics.median(t) for v, t in self.times.items()}


def one_pass(run: Run, scenes: dict, solve: Callable) -> float:
    """Solve every variant once by the run's configuration; return the pass's wall time."""
    start = time.perf_counter()
    for v, scene in scenes.items():
        if v in run.failures:
            continue
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            t0 = time.perf_counter()
            try:
                sol = solve(scene, run.cfg.method, **run.cfg.kwargs)
            except Exception as exc:  # a failing method is a result, not a crash
                run.failures[v] = f"{type(exc).__name__}: {exc}"
                run.times.pop(v, None)
                continue
            dt = time.perf_counter() - t0
        run.warnings += len(caught)
        run.times.setdefault(v, []).append(dt)
        run.values[v] = sol.values
        run.last[v] = sol
    return time.perf_counter() - start


def measure(cfg: Config, scenes: dict, solve: Callable, repeats: int, budget: float) -> Run:
    """Median over up to ``repeats`` passes; no new pass starts once ``budget`` s are spent."""
    run = Run(cfg)
    first = one_pass(run, scenes, solve)
    run.repeats = 1
    wanted = min(repeats, max(1, int(budget / max(first, 1e-9))))
    while run.repeats < wanted:
        one_pass(run, scenes, solve)
        run.repeats += 1
    return run


def errors(run: Run, reference: Run, given_of: Callable[[str], object]) -> dict[str, float]:
    """Max relative error over every solved (non-given) value, per variant, vs ``reference``.

    ``given_of(variant)`` holds the names not to compare (the givens).  A value whose exact
    value is 0 is measured by its absolute error instead.  A variant whose solution lacks a
    value the reference has is counted as failed.
    """
    out = {}
    for v, ref in reference.values.items():
        if v not in run.values:
            continue
        given = given_of(v)
        worst = 0.0
        for name, x in ref.items():
            if name in given:
                continue
            y = run.values[v].get(name)
            if y is None or not math.isfinite(y):
                run.failures[v] = f"missing or non-finite value {name} = {y}"
                break
            worst = max(worst, abs(y - x) / abs(x) if x != 0 else abs(y))
        else:
            out[v] = worst
    for v in run.failures:
        out.pop(v, None)
    return out


def make_rows(
    task_id: str,
    runs: list[Run],
    reference: Run,
    given_of: Callable[[str], object],
    n_variants: int,
    groups: dict[str, bool] | None = None,
) -> list[dict]:
    """One row per configuration: times, errors vs ``reference``, failures.

    With ``groups`` (variant -> position-dependent), the max error is also given per group.
    """
    rows = []
    for r in runs:
        errs = errors(r, reference, given_of)
        med = r.median_per_variant()
        ok = len(errs)
        row = {
            "task": task_id,
            "method": r.cfg.method,
            "config": r.cfg.config,
            "label": r.cfg.label,
            "kwargs": dict(r.cfg.kwargs),
            "variants_ok": ok,
            "variants_failed": n_variants - ok,
            "median_time_s": statistics.median(med.values()) if med else None,
            "total_time_s": sum(med.values()) if med else None,
            "mean_time_s": statistics.fmean(med.values()) if med else None,
            "max_rel_error": max(errs.values()) if errs else None,
            "median_rel_error": statistics.median(errs.values()) if errs else None,
            "repeats": r.repeats,
            "warnings": r.warnings,
            "worst_variant": max(errs, key=errs.get) if errs and max(errs.values()) else None,
            "failures": dict(r.failures),
            "per_variant_median_s": med,
            "per_variant_rel_error": errs,
        }
        if groups is not None:
            pos = [e for v, e in errs.items() if groups.get(v)]
            const = [e for v, e in errs.items() if groups.get(v) is False]
            row["max_rel_error_pos_dep"] = max(pos) if pos else None
            row["max_rel_error_const_a"] = max(const) if const else None
        rows.append(row)
    return rows


def cold_start(variants: list[str], modules: list[str] | None = None) -> dict:
    """Run a fresh interpreter that imports dynagrade and builds every answer key.

    Without ``modules`` the task is 8.1 (``t81.key.answer_key``); with them, the first module's
    ``TASK.answer_key`` (8.2, 8.4), every module being imported before the clock of the keys.
    """
    child = [COLD_CHILD] if modules is None else [COLD_SCENE_CHILD, json.dumps(modules)]
    start = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-c", *child, json.dumps(variants)],
        capture_output=True,
        text=True,
        check=False,
    )
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        return {"error": proc.stderr.strip().splitlines()[-1:], "wall_s": wall}
    child = json.loads(proc.stdout.strip().splitlines()[-1])
    return {"wall_s": wall, **child}


# --------------------------------------------------------------------------- the class


def write_roster(path: Path, n: int, variants: list[str]) -> None:
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["id", "name", "variant"])
        for i in range(n):
            w.writerow([f"s{i:05d}", f"Student {i}", variants[i % len(variants)]])


def keys_manifest(manifest, variants: list[str], task) -> object:
    """One student per numbered variant, plus the example's key.

    ``generate`` cannot assign "example" (``assign`` checks the roster against the numbered
    variants), so its key is solved here and added to the manifest's keys.
    """
    from dynagrade.manifest import key_id
    from dynagrade.tasks.t81.key import answer_key

    keys = dict(manifest.keys)
    for v in variants:
        if key_id("8.1", v) not in keys:
            keys[key_id("8.1", v)] = answer_key(task.load(v))
    first: dict[str, object] = {}
    for s in manifest.students:
        first.setdefault(s.variant, s)
    return manifest.model_copy(update={"students": tuple(first.values()), "keys": keys})


def _scaled(key, answers: dict[str, str], names, factor: float) -> None:
    for name in names:
        a = key.answers[name]
        if a.kind == "quantity":
            answers[name] = f"{factor * a.value:.4g} {a.unit}".strip()


def _own_digits(answers: dict[str, str], student: int) -> None:
    """Give each student's numbers digits of their own, as a class writes them: a relative
    change of at most 0.4 %, inside the 1 % tolerance, in 41 steps, written to 6 figures.
    Without it, the 33 students of a variant write the same texts, and a cache of read
    answers would make grading look faster than it is for a real class."""
    factor = 1 + (student % 41 - 20) * 2e-4
    for name, text in answers.items():
        number, _, unit = text.partition(" ")
        try:
            value = float(number)
        except ValueError:
            continue  # an expression or equations: kept
        answers[name] = f"{factor * value:.6g} {unit}".strip()


def write_submissions(manifest, folder: Path) -> dict[str, int]:
    """Write one file per student (as dynagrade/demo.py does); return how many of each kind.

    Out of 20: 8 right, 4 partly right (last answer 10 % off), 3 wrong by g = 10 (or 30 % off
    where g does not matter), 2 wrong (every answer 50 % off), 2 malformed YAML, 1 binary junk.
    """
    from dynagrade.demo import right_answers, submission_text

    folder.mkdir(parents=True, exist_ok=True)
    kinds = ["right"] * 8 + ["partly right"] * 4 + ["g=10"] * 3 + ["wrong"] * 2
    kinds += ["malformed YAML"] * 2 + ["binary junk"]
    counts: dict[str, int] = {}
    for i, s in enumerate(manifest.students):
        key = manifest.key_of(s)
        answers = right_answers(key)
        kind = kinds[i % len(kinds)]
        path = folder / f"{s.id}.yaml"
        counts[kind] = counts.get(kind, 0) + 1
        if kind == "malformed YAML":
            path.write_text("id: [unclosed\nanswers: {\n", encoding="utf-8")
            continue
        if kind == "binary junk":
            path.write_bytes(bytes(range(256)) * 8)
            continue
        if kind == "partly right":
            _scaled(key, answers, [next(reversed(key.answers))], 1.1)
        elif kind == "g=10":
            g10 = key.mistakes.get("g=10", {})
            for name, value in g10.items():
                answers[name] = f"{value:.4g} {key.answers[name].unit}".strip()
            if not g10:
                _scaled(key, answers, key.answers, 1.3)
        elif kind == "wrong":
            _scaled(key, answers, key.answers, 1.5)
        _own_digits(answers, i)
        path.write_text(submission_text(s.id, s.task, s.variant, answers), encoding="utf-8")
    return counts


def throughput(files: list[Path], manifest, scratch: Path, runs: int) -> dict:
    """Files per second: (a) read + parse, (b) grade_folder with outputs, (c) grade_file."""
    from dynagrade.batch import grade_file, grade_folder
    from dynagrade.grading.compare import forget_answers
    from dynagrade.grading.grade import SubmissionRejected, read_submission_with_notes

    def read_parse() -> None:
        for p in files:
            with contextlib.suppress(SubmissionRejected):
                read_submission_with_notes(p.read_bytes(), source=p.name)

    statuses: dict[str, int] = {}

    def batch(i: int) -> None:
        forget_answers()  # each run reads its answers afresh, as a new process does
        result = grade_folder(files[0].parent, manifest, scratch / f"out{i}")
        statuses.clear()
        statuses.update(result.counts)

    def grade_only() -> None:
        for p in files:
            grade_file(p, manifest, file=p.name)

    def timed(fn: Callable[[], None]) -> list[float]:
        out = []
        for _ in range(runs):
            t0 = time.perf_counter()
            fn()
            out.append(time.perf_counter() - t0)
        return out

    n = len(files)
    times = {
        "read_parse": timed(read_parse),
        "grade_folder": [],
        "grade_file": timed(grade_only),
    }
    for i in range(runs):
        t0 = time.perf_counter()
        batch(i)
        times["grade_folder"].append(time.perf_counter() - t0)
    out = {
        name: {
            "runs_s": t,
            "median_s": statistics.median(t),
            "files_per_s": n / statistics.median(t),
        }
        for name, t in times.items()
    }
    out["statuses"] = dict(statuses)
    return out


# --------------------------------------------------------------------------- 8.2 and 8.4


@dataclass(frozen=True)
class Solved:
    """What a solve of 8.2 or 8.4 gave: the answers by name (SI, tensions in G), the object."""

    values: dict[str, float]
    raw: object = None


def warm_configs_82() -> list[Config]:
    """8.2's public entry points at their defaults (warm solve time)."""
    return [
        Config("solve", "solve energy (default)", {"how": "energy"}),
        Config("solve", "solve ode (DOP853 rtol=1e-10)", {"how": "ode"}),
        Config("key", "answer_key (+ mistakes)"),
    ]


def grid_configs_82() -> list[Config]:
    """8.2's speed-accuracy grid: the energy theorem (the reference, first) and integrations."""
    out = [Config("energy", "energy theorem (reference)")]
    for ode in ("DOP853", "RK45", "LSODA"):
        for tol in (1e-3, 1e-6, 1e-9):
            out.append(Config("ode", f"ode {ode} rtol={tol:.0e}", {"ode_method": ode, "rtol": tol}))
    out.append(
        Config("ode", "ode DOP853 rtol=1e-10 (default)", {"ode_method": "DOP853", "rtol": 1e-10})
    )
    return out


def warm_configs_84() -> list[Config]:
    return [Config("solve", "solve (general equation)"), Config("key", "answer_key (+ mistakes)")]


def solve_82(scene: Path, method: str, **kw: object) -> Solved:
    """One 8.2 solve: ``key``, ``solve`` (the public solve, ``how``), ``energy`` or ``ode``.

    ``energy`` and ``ode`` both start from ``motion(path)`` (the compiled A, A', Π', Q and s),
    so their times compare the two methods on the same footing.
    """
    from dynagrade.scene.dynamics import energy_theorem, integrate
    from dynagrade.tasks.t82 import TASK
    from dynagrade.tasks.t82.solver import motion, solve

    if method == "key":
        key = TASK.answer_key(scene)
        return Solved({n: a.value for n, a in key.answers.items()}, key)
    if method == "solve":
        r = solve(scene, str(kw["how"]))
        return Solved({"v1": r.v1, "a1": r.a1}, r)
    mo, s = motion(scene)
    if method == "energy":
        v1, a1 = energy_theorem(mo, s)
    else:
        v1, a1 = integrate(mo, s, rtol=float(kw["rtol"]), method=str(kw["ode_method"]))
    return Solved({"v1": v1, "a1": a1})


def solve_84(scene: Path, method: str, **kw: object) -> Solved:
    """One 8.4 solve: ``key`` (answer_key) or ``solve`` (accelerations and tensions)."""
    from dynagrade.tasks.t84 import TASK, answers_of, solve

    if method == "key":
        key = TASK.answer_key(scene)
        return Solved({n: a.value for n, a in key.answers.items()}, key)
    r = solve(scene)
    return Solved({n: v for n, (v, _) in answers_of(r).items()}, r)


def position_dependent_82(scene: Path) -> bool:
    """True if A(q) or the driving force Q − Π'(q) changes along the path 0..s.

    Where both are constant the motion is uniformly accelerated, which a Runge-Kutta method
    follows exactly; only the position-dependent scenes test the integrator.
    """
    from dynagrade.tasks.t82.solver import motion

    mo, s = motion(scene)
    qs = [s * k / 16 for k in range(17)]

    def varies(fn: Callable[[float], float]) -> bool:
        ys = [fn(q) for q in qs]
        return max(ys) - min(ys) > 1e-12 * max(abs(y) for y in ys)

    return varies(mo.inertia) or varies(lambda q: mo.force(q) - mo.potential_slope(q))


def time_cached_keys(path: Path, task_id: str, variants: list[str], passes: int) -> dict:
    """Median time of ``load_manifest`` + ``key_for`` of every variant, and of the look-ups."""
    from dynagrade.manifest import key_id, load_manifest

    runs, lookups = [], []
    for _ in range(passes):
        t0 = time.perf_counter()
        m = load_manifest(path)
        for v in variants:
            m.key_for(task_id, v)
        runs.append(time.perf_counter() - t0)
    for _ in range(passes):
        t0 = time.perf_counter()
        for v in variants:
            m.key_for(task_id, v)
        lookups.append(time.perf_counter() - t0)
    assert all(key_id(task_id, v) in m.keys for v in variants)
    return {
        "manifest_bytes": path.stat().st_size,
        "load_and_lookup_s_median": statistics.median(runs),
        "lookup_only_s_median": statistics.median(lookups),
        "runs_s": runs,
    }


def scene_task(
    task_id: str,
    modules: list[str],
    variants: list[str],
    solve_fn: Callable,
    configs: list[Config],
    *,
    repeats: int,
    budget: float,
    tmp: Path,
) -> tuple[dict, dict[str, Path], list[Run]]:
    """Section 4 for one task: cold keys, first pass here, warm per config, cached keys."""
    import importlib

    from dynagrade import __version__
    from dynagrade.manifest import Manifest, dump_manifest, key_id

    task = importlib.import_module(modules[0]).TASK
    for name in modules[1:]:
        importlib.import_module(name)
    print(f"    {task_id}: cold start (fresh interpreter) ...", flush=True)
    cold = cold_start(variants, modules)
    scenes, load_failures = {}, {}
    for v in variants:
        try:
            scenes[v] = task.load(v)
        except Exception as exc:  # a variant that does not load is a result, not a crash
            load_failures[v] = f"{type(exc).__name__}: {exc}"
    print(f"    {task_id}: first pass here, then warm ...", flush=True)
    first = Run(Config("key", "first pass"))
    first_s = one_pass(first, scenes, solve_fn)  # the derivations, compiled once per scene
    runs = [measure(c, scenes, solve_fn, repeats, budget) for c in configs]
    key_run = next(r for r in runs if r.cfg.method == "key")
    keys = {key_id(task_id, v): sol.raw for v, sol in key_run.last.items()}
    manifest = Manifest(dynagrade=__version__, seed=0, tasks=(task_id,), students=(), keys=keys)
    path = tmp / f"keys-{task_id}.json"
    path.write_text(dump_manifest(manifest), encoding="utf-8")
    keyed = [v for v in variants if key_id(task_id, v) in keys]
    cached = time_cached_keys(path, task_id, keyed, max(repeats, 5))
    warm = {}
    for r in runs:
        med = r.median_per_variant()
        warm[r.cfg.label] = {
            "method": r.cfg.method,
            "config": r.cfg.config,
            "repeats": r.repeats,
            "median_time_s": statistics.median(med.values()) if med else None,
            "total_time_s": sum(med.values()) if med else None,
            "max_time_s": max(med.values()) if med else None,
            "slowest_variant": max(med, key=med.get) if med else None,
            "warnings": r.warnings,
            "per_variant_median_s": med,
            "failures": dict(r.failures),
        }
    out = {
        "variants": variants,
        "load_failures": load_failures,
        "cold": cold,
        "first_pass_here_s": first_s,
        "first_pass_failures": dict(first.failures),
        "warm": warm,
        "cached_keys": {
            "manifest": f"a Manifest built here: no students, the answer_key of every {task_id} "
            "variant",
            "keys": len(keys),
            **cached,
        },
    }
    return out, scenes, runs


def tension_crosscheck_84(run: Run) -> dict:
    """Largest relative gap between 8.4's two tensions (weight alone vs the rest of the system)."""
    worst, where = 0.0, None
    for v, sol in run.last.items():
        a = sol.raw
        for name, t in a.tensions.items():
            rest = a.tensions_rest.get(name)
            if rest is None:
                continue
            gap = abs(t - rest) / abs(t) if t else abs(rest)
            if gap >= worst:
                worst, where = gap, f"{v} {name}"
    return {"max_rel_gap": worst, "where": where}


# --------------------------------------------------------------------------- the chart


METHOD_STYLES_81 = {
    "exact": ("tab:red", "*"),
    "closed": ("tab:green", "D"),
    "numeric": ("tab:blue", "o"),
    "ode": ("tab:purple", "s"),
}
ODE_MARKS_81 = {"RK23": "v", "RK45": "s", "DOP853": "^", "LSODA": "P", "Radau": "X"}
ODE_COLORS_82 = {"DOP853": "tab:blue", "RK45": "tab:purple", "LSODA": "tab:orange"}
RTOL_MARKS_82 = {1e-3: "o", 1e-6: "s", 1e-9: "^", 1e-10: "D"}


def style_81(r: dict) -> tuple[str, str]:
    """8.1: colour by method, marker by integrator for the ode points."""
    color, marker = METHOD_STYLES_81[r["method"]]
    if r["method"] == "ode":
        marker = ODE_MARKS_81.get(r["kwargs"].get("ode_method"), marker)
    return color, marker


def style_82(r: dict) -> tuple[str, str]:
    """8.2: the energy theorem a red star; ode coloured by integrator, marker by rtol."""
    if r["method"] == "energy":
        return "tab:red", "*"
    kw = r["kwargs"]
    return ODE_COLORS_82.get(kw["ode_method"], "grey"), RTOL_MARKS_82.get(kw["rtol"], "o")


def legend_82() -> list:
    from matplotlib.lines import Line2D

    def mark(marker: str, color: str, label: str, filled: bool = True) -> Line2D:
        return Line2D([], [], ls="", marker=marker, ms=7, color=color, label=label,
                      markerfacecolor=color if filled else "none", markeredgecolor=color)  # fmt: skip

    out = [mark("*", "tab:red", "energy theorem (reference)")]
    out += [mark("o", c, f"ode {name}") for name, c in ODE_COLORS_82.items()]
    out += [mark(m, "grey", f"rtol = {tol:.0e}") for tol, m in RTOL_MARKS_82.items()]
    out.append(mark("o", "grey", "filled: all variants", True))
    out.append(mark("o", "grey", "hollow: constant-A variants only", False))
    return out


def chart(
    rows: list[dict],
    path: Path,
    *,
    title: str,
    ylabel: str,
    caption: str,
    style: Callable[[dict], tuple[str, str]],
    hollow: str | None = None,
    series: Callable[[dict], str | None] | None = None,
    legend: list | None = None,
    xkey: str = "median_time_s",
    xlabel: str = "median solve time per variant [s]  (warm, one core)",
) -> None:
    """Log-log chart of median time per variant vs max relative error, one marker per row.

    ``hollow`` names a second error of the row drawn hollow at the same x (unlabelled);
    rows with the same ``series(row)`` are joined by a thin line.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(11, 7.5))
    drawn = [r for r in rows if r["variants_ok"] and r["max_rel_error"] is not None]
    points, extra = [], []
    lines: dict[str, list[tuple[float, float, str]]] = {}
    for r in drawn:
        x, y = r[xkey], max(r["max_rel_error"], ZERO_FLOOR)
        color, marker = style(r)
        ax.scatter(
            x,
            y,
            s=110 if marker == "*" else 60,
            c=color,
            marker=marker,
            edgecolors="black",
            linewidths=0.5,
            alpha=0.85,
            zorder=3,
        )
        text = r["label"] + (f"  [{r['variants_failed']} failed]" if r["variants_failed"] else "")
        points.append((x, y, text, color))
        name = series(r) if series else None
        if name:
            lines.setdefault(name, []).append((x, y, color))
        if hollow and r.get(hollow) is not None and r["method"] != "energy":
            yh = max(r[hollow], ZERO_FLOOR)
            ax.scatter(x, yh, s=60, marker=marker, facecolors="none", edgecolors=color,
                       linewidths=1.2, zorder=3)  # fmt: skip
            extra.append((x, yh))
    for pts in lines.values():
        pts.sort()
        ax.plot([p[0] for p in pts], [p[1] for p in pts], color=pts[0][2], lw=0.8, alpha=0.45,
                zorder=2)  # fmt: skip
    ax.set_xscale("log")
    ax.set_yscale("log")
    lo, hi = (min(p[0] for p in points), max(p[0] for p in points)) if points else (1e-3, 1)
    ax.set_xlim(lo / 2, hi * 6)  # room for the labels on the right
    ax.set_ylim(ZERO_FLOOR / 5, 1)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="major", alpha=0.4)
    ax.grid(True, which="minor", alpha=0.12)
    ax.axhline(ZERO_FLOOR, color="grey", lw=0.6, ls=":")
    if legend:
        ax.legend(handles=legend, loc="lower right", fontsize=8, framealpha=0.95)
    failed = [r["label"] for r in rows if not r["variants_ok"]]
    if failed:
        caption += "  Not drawn (failed on every variant): " + ", ".join(failed) + "."
    fig.text(0.01, 0.01, caption, fontsize=8, va="bottom")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    _place_labels(fig, ax, points, extra)  # after the layout: it works in display coordinates
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _place_labels(
    fig, ax, points: list[tuple[float, float, str, str]], extra: list[tuple[float, float]] = ()
) -> None:
    """Label each point where the text overlaps no other label, marker, legend or the frame.

    ``extra`` are unlabelled markers the labels must avoid as well.

    Candidate spots are tried nearest first (right, left, above, below, then further up or
    down); if none is free, the least crowded one is taken.  A label moved away from its
    point gets a thin leader line.
    """
    from matplotlib import transforms

    renderer = fig.canvas.get_renderer()
    frame = ax.get_window_extent(renderer)
    marks = [ax.transData.transform((x, y)) for x, y, _, _ in points]
    marks += [ax.transData.transform(xy) for xy in extra]
    taken: list = []
    if ax.get_legend() is not None:
        taken.append(ax.get_legend().get_window_extent(renderer))
    spots = [(8, 0, "left"), (-8, 0, "right"), (0, 11, "center"), (0, -11, "center")]
    for dy in range(12, 120, 12):
        spots += [(8, dy, "left"), (8, -dy, "left"), (-8, dy, "right"), (-8, -dy, "right")]

    def crowding(box, own: int) -> float:
        if box.x0 < frame.x0 or box.x1 > frame.x1 or box.y0 < frame.y0 or box.y1 > frame.y1:
            return math.inf
        cost = 0.0
        for t in taken:
            w = min(box.x1, t.x1) - max(box.x0, t.x0)
            h = min(box.y1, t.y1) - max(box.y0, t.y0)
            cost += max(w, 0) * max(h, 0)
        for i, (mx, my) in enumerate(marks):
            if i != own and box.x0 - 6 < mx < box.x1 + 6 and box.y0 - 6 < my < box.y1 + 6:
                cost += 1e4
        return cost

    def label(i: int, spot: tuple[int, int, str]):
        x, y, text, color = points[i]
        dx, dy, ha = spot
        far = abs(dy) > 11
        return ax.annotate(
            text,
            (x, y),
            xytext=(dx, dy),
            textcoords="offset points",
            fontsize=8,
            color=color,
            ha=ha,
            va="center",
            arrowprops={"arrowstyle": "-", "color": color, "lw": 0.5, "shrinkB": 4}
            if far
            else None,
        )

    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    for i in order:
        best, best_cost, best_box = spots[0], math.inf, None
        for spot in spots:
            # Measure the text alone: a leader line may cross things, the text may not.
            dx, dy, ha = spot
            shift = transforms.ScaledTranslation(dx / 72, dy / 72, fig.dpi_scale_trans)
            x, y, text, _ = points[i]
            probe = ax.text(
                x, y, text, fontsize=8, ha=ha, va="center", transform=ax.transData + shift
            )
            box = probe.get_window_extent(renderer).expanded(1.02, 1.2)
            probe.remove()
            cost = crowding(box, i)
            if cost < best_cost:
                best, best_cost, best_box = spot, cost, box
            if cost == 0:
                break
        label(i, best)
        if best_box is not None:
            taken.append(best_box)


# --------------------------------------------------------------------------- main


def fmt_s(x: float | None) -> str:
    if x is None:
        return "-"
    if x >= 1:
        return f"{x:.2f} s"
    if x >= 1e-3:
        return f"{x * 1e3:.1f} ms"
    return f"{x * 1e6:.0f} µs"


def fmt_e(x: float | None) -> str:
    return "-" if x is None else f"{x:.1e}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a ~30 s smoke run on a few variants")
    ap.add_argument("--out", type=Path, default=Path("bench-out"), help="output folder")
    ap.add_argument(
        "--repeats",
        type=int,
        default=None,
        help="max passes per configuration, median taken (default 5; 1 with --quick)",
    )
    ap.add_argument(
        "--budget",
        type=float,
        default=None,
        help="seconds per configuration after which no further pass is started "
        "(default 15; 3 with --quick); every configuration gets at least one pass",
    )
    ap.add_argument(
        "--students",
        type=int,
        default=None,
        help="roster size = number of submissions (default 1000; 200 with --quick)",
    )
    ap.add_argument(
        "--install",
        action="store_true",
        help="only the install-and-cache figures (warm solve, warm generate, check on 1 vs 2 "
        "cores, grading vs libyaml); --students sets the roster of generate (default 300)",
    )
    ap.add_argument(
        "--check-tasks",
        default=None,
        help="with --install: check only these tasks (comma-separated; default every task)",
    )
    ap.add_argument(
        "--sections",
        default=",".join(SECTIONS),
        help=f"with --install: which figures (comma-separated from {','.join(SECTIONS)})",
    )
    ap.add_argument(
        "--roster-variants",
        type=int,
        default=None,
        help="with --install: the generate roster cycles variants 1..K (default: all drawn)",
    )
    args = ap.parse_args(argv)
    if args.install:
        install_figures(args.out, runs=args.repeats or 5, students=args.students or 300,
                        check_runs=1 if args.quick else 3,
                        check_tasks=args.check_tasks.split(",") if args.check_tasks else None,
                        sections=tuple(args.sections.split(",")),
                        roster_variants=args.roster_variants)  # fmt: skip
        return 0
    repeats = args.repeats or (1 if args.quick else 5)
    budget = args.budget if args.budget is not None else (3.0 if args.quick else 15.0)
    n_students = args.students or (200 if args.quick else 1000)
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    t_all = time.perf_counter()

    env = {
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "cpu_count": os.cpu_count(),
        "loadavg_at_start": os.getloadavg() if hasattr(os, "getloadavg") else None,
        "OPENBLAS_CORETYPE": os.environ.get("OPENBLAS_CORETYPE"),  # read only, never set
        "quick": args.quick,
        "repeats_max": repeats,
        "budget_s_per_config": budget,
        "threads": "single-threaded process: all timings are on one core",
    }

    # 1a. cold ------------------------------------------------------------------------
    t0 = time.perf_counter()
    from dynagrade.tasks.t81 import TASK
    from dynagrade.tasks.t81.solver import solve

    import_here = time.perf_counter() - t0
    variants = [v for v in TASK.variant_ids() if not args.quick or v in QUICK_VARIANTS]
    print(
        f"dynagrade benchmark: {len(variants)} variants of 8.1"
        f"{' (--quick subset)' if args.quick else ''}; repeats <= {repeats}, budget {budget:g} s"
    )
    print("1/5 cold start (fresh interpreter: import + every answer key) ...", flush=True)
    cold = cold_start(variants)

    # 1b. warm per method --------------------------------------------------------------
    print("    warm solve time per method ...", flush=True)
    scenes = {v: TASK.load(v) for v in variants}
    for method in ("exact", "closed", "numeric"):  # fill the caches (plans, lambdified blocks)
        one_pass(Run(Config(method, "warm-up")), scenes, solve)
    defaults = [measure(c, scenes, solve, repeats, budget) for c in default_configs()]
    reference = defaults[0]
    exact_failed = sorted(reference.failures)

    # 1c. from cached keys ---------------------------------------------------------------
    print("    generating the class (manifest with every key) ...", flush=True)
    from dynagrade.generate import generate
    from dynagrade.manifest import dump_manifest, load_manifest

    scratch = tempfile.TemporaryDirectory(prefix="dynagrade-bench-")
    tmp = Path(scratch.name)
    roster = tmp / "roster.csv"
    numbered = [v for v in variants if v != "example"]
    write_roster(roster, n_students, numbered)
    t0 = time.perf_counter()
    manifest = generate(["8.1"], roster, tmp / "class", seed=1)
    generate_s = time.perf_counter() - t0
    small = keys_manifest(manifest, variants, TASK)
    small_path = tmp / "keys-manifest.json"
    small_path.write_text(dump_manifest(small), encoding="utf-8")
    cached = time_cached_keys(small_path, "8.1", variants, max(repeats, 5))

    # 2. speed-accuracy ----------------------------------------------------------------------
    print("2/5 speed vs accuracy ...", flush=True)
    grid = []
    for c in grid_configs(args.quick):
        print(f"    {c.label}", flush=True)
        grid.append(measure(c, scenes, solve, repeats, budget))
    runs = defaults + grid
    rows = make_rows("8.1", runs, reference, lambda v: scenes[v].given_values(), len(variants))
    chart(
        rows,
        out / "speed_accuracy.png",
        title="dynagrade 8.1: speed vs accuracy",
        ylabel="max relative error vs exact  (all solved values, all variants)",
        caption=(
            f"One marker per configuration; {len(variants)} variants of task 8.1.  An error of "
            f"exactly 0 is drawn at {ZERO_FLOOR:g} (dotted line);\n"
            "exact is the reference (0 by definition).  The ode grid uses xtol = rtol; the "
            "defaults (numeric, ode) use xtol = 1e-14."
        ),
        style=style_81,
    )

    # 3. grading throughput ---------------------------------------------------------------
    print(f"3/5 grading throughput ({n_students} submissions) ...", flush=True)
    t0 = time.perf_counter()
    manifest_path = tmp / "class" / "manifest.json"
    big = load_manifest(manifest_path)
    load_big_s = time.perf_counter() - t0
    folder = tmp / "submissions"
    kinds = write_submissions(big, folder)
    files = sorted(folder.iterdir())
    tp = throughput(files, big, tmp / "graded", runs=3)

    # 4. tasks 8.2 and 8.4 ----------------------------------------------------------------
    print("4/5 tasks 8.2 and 8.4 (scene engine) ...", flush=True)
    from dynagrade.tasks.t82 import TASK as T82
    from dynagrade.tasks.t84 import TASK as T84

    v82 = [v for v in T82.variant_ids() if not args.quick or v in QUICK_82]
    v84 = [v for v in T84.variant_ids() if not args.quick or v in QUICK_84]
    t82, scenes82, _ = scene_task(
        "8.2",
        ["dynagrade.tasks.t82", "dynagrade.tasks.t82.solver"],
        v82,
        solve_82,
        warm_configs_82(),
        repeats=repeats,
        budget=budget,
        tmp=tmp,
    )
    t84, _, warm84 = scene_task(
        "8.4",
        ["dynagrade.tasks.t84"],
        v84,
        solve_84,
        warm_configs_84(),
        repeats=repeats,
        budget=budget,
        tmp=tmp,
    )
    t84["tension_crosscheck"] = tension_crosscheck_84(warm84[0])
    print("    8.2 speed vs accuracy ...", flush=True)
    groups = {}
    for v, scene in scenes82.items():
        try:
            groups[v] = position_dependent_82(scene)
        except Exception:  # no motion: the variant fails in every configuration anyway
            groups[v] = None
    t82["position_dependent"] = sorted((v for v, g in groups.items() if g), key=v82.index)
    t82["constant_a"] = sorted((v for v, g in groups.items() if g is False), key=v82.index)
    grid82 = []
    for c in grid_configs_82():
        print(f"    {c.label}", flush=True)
        grid82.append(measure(c, scenes82, solve_82, repeats, budget))
    rows82 = make_rows("8.2", grid82, grid82[0], lambda v: (), len(v82), groups)
    chart(
        rows82,
        out / "speed_accuracy_82.png",
        title="dynagrade 8.2: speed vs accuracy (v1, a1 of body 1 after travelling s)",
        ylabel="max relative error of v1, a1 vs the energy theorem  (all variants)",
        caption=(
            f"One marker per configuration; {len(v82)} variants of task 8.2, "
            f"{len(t82['position_dependent'])} of them position-dependent (A or Q − Π' varies "
            "along s).  Time = motion(path) + the method.\n"
            "Filled: max over all variants; hollow (same x): max over the constant-A variants "
            "only (uniform acceleration: exact for Runge-Kutta).  "
            f"Error 0 is drawn at {ZERO_FLOOR:g} (dotted).  atol = rtol·1e-3·s."
        ),
        style=style_82,
        hollow="max_rel_error_const_a",
        series=lambda r: r["kwargs"].get("ode_method") if r["method"] == "ode" else None,
        legend=legend_82(),
        xkey="mean_time_s",
        xlabel="mean solve time per variant [s]  (total over the variants / their number; warm, "
        "one core)",
    )
    csv_cols = [
        "task",
        "method",
        "config",
        "variants_ok",
        "variants_failed",
        "median_time_s",
        "mean_time_s",
        "max_rel_error",
        "median_rel_error",
        "max_rel_error_pos_dep",
        "max_rel_error_const_a",
    ]
    with (out / "speed_accuracy.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, csv_cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows + rows82)

    # 5. summary --------------------------------------------------------------------------
    summary = {
        "environment": env,
        "variants": variants,
        "exact_failed": exact_failed,
        "cold": cold,
        "import_in_this_process_s": import_here,
        "warm": {
            r["label"]: {
                k: r[k]
                for k in (
                    "repeats",
                    "median_time_s",
                    "total_time_s",
                    "per_variant_median_s",
                    "failures",
                )
            }
            for r in rows[: len(defaults)]
        },
        "cached_keys": {
            "manifest": "generate() output reduced to one student per variant, plus the "
            "example's key (generate cannot assign 'example')",
            **cached,
        },
        "generate_s": generate_s,
        "speed_accuracy": rows,
        "grading": {
            "submissions": len(files),
            "kinds": kinds,
            "manifest_students": len(big.students),
            "manifest_bytes": manifest_path.stat().st_size,
            "load_manifest_s": load_big_s,
            **tp,
            "target_files_per_s": 1000,
        },
        "t82": t82,
        "t84": t84,
        "speed_accuracy_82": rows82,
        "benchmark_wall_s": time.perf_counter() - t_all,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=str) + "\n")
    print_summary(summary, rows, len(variants))
    print_scene_summary(summary, rows82)
    scratch.cleanup()  # the roster, the class, the submissions and the graded outputs
    print(
        f"\nwrote {out / 'speed_accuracy.csv'}, {out / 'speed_accuracy.png'}, "
        f"{out / 'speed_accuracy_82.png'}, {out / 'summary.json'}"
    )
    return 0


def print_summary(s: dict, rows: list[dict], n: int) -> None:
    env = s["environment"]
    la = env["loadavg_at_start"]
    print("\n5/5 summary")
    print(
        f"Python {env['python']}, {env['cpu_count']} CPUs, load average at start "
        f"{'/'.join(f'{x:.2f}' for x in la) if la else '?'}; single-threaded (one core)"
    )
    print(f"\n1. Solve time, {n} variants of 8.1")
    c = s["cold"]
    if "error" in c:
        print(f"  cold start FAILED: {c['error']}")
    else:
        print(
            f"  cold (fresh process, end to end)  {fmt_s(c['wall_s']):>10}"
            f"   import {fmt_s(c['import_s'])}, {n} answer keys {fmt_s(c['keys_s'])}"
            f" ({fmt_s(c['keys_s'] / n)} per key)"
        )
    print(f"  {'warm, per method':<34}{'median/variant':>15}{'total':>10}{'runs':>6}")
    for label, w in s["warm"].items():
        fail = f"  {len(w['failures'])} failed" if w["failures"] else ""
        print(
            f"  {label:<34}{fmt_s(w['median_time_s']):>15}{fmt_s(w['total_time_s']):>10}"
            f"{w['repeats']:>6}{fail}"
        )
    k = s["cached_keys"]
    print(
        f"  {'from cached keys (load+lookup)':<34}{fmt_s(k['load_and_lookup_s_median'] / n):>15}"
        f"{fmt_s(k['load_and_lookup_s_median']):>10}   (lookup only "
        f"{fmt_s(k['lookup_only_s_median'])} for all {n})"
    )
    print("\n2. Speed vs accuracy (relative error vs exact, all solved values)")
    print(
        f"  {'configuration':<32}{'ok':>4}{'fail':>5}{'median/variant':>15}"
        f"{'max err':>10}{'median err':>11}{'runs':>5}"
    )
    for r in rows:
        print(
            f"  {r['label']:<32}{r['variants_ok']:>4}{r['variants_failed']:>5}"
            f"{fmt_s(r['median_time_s']):>15}{fmt_e(r['max_rel_error']):>10}"
            f"{fmt_e(r['median_rel_error']):>11}{r['repeats']:>5}"
        )
    failures = [(r["label"], v, msg) for r in rows for v, msg in r["failures"].items()]
    if failures:
        print("  failures:")
        for label, v, msg in failures:
            print(f"    {label}, variant {v}: {msg[:200]}")
    g = s["grading"]
    print(
        f"\n3. Grading throughput: {g['submissions']} files, manifest of "
        f"{g['manifest_students']} students ({g['manifest_bytes'] // 1024} KiB, loaded in "
        f"{fmt_s(g['load_manifest_s'])}); median of 3 runs, one core"
    )
    print("  mix: " + ", ".join(f"{k} {v}" for k, v in g["kinds"].items()))
    names = {
        "read_parse": "(a) read + parse only",
        "grade_file": "(c) grade_file per file (no output)",
        "grade_folder": "(b) grade_folder (writes outputs)",
    }
    for key, label in names.items():
        t = g[key]
        mark = ">= 1000/s" if t["files_per_s"] >= g["target_files_per_s"] else "< 1000/s"
        mark = "" if key == "read_parse" else f"  target {mark}"
        print(f"  {label:<38}{t['files_per_s']:>9.0f} files/s  ({fmt_s(t['median_s'])}){mark}")
    print("  batch statuses: " + ", ".join(f"{k} {v}" for k, v in g["statuses"].items()))


def print_scene_summary(s: dict, rows82: list[dict]) -> None:
    """Sections 4 (8.2 and 8.4 solve time) and 5 (8.2 speed vs accuracy) of the summary."""
    print("\n4. Solve time, tasks 8.2 and 8.4 (scene engine)")
    for task_id, t in (("8.2", s["t82"]), ("8.4", s["t84"])):
        n = len(t["variants"])
        print(f"  {task_id}, {n} variants")
        c = t["cold"]
        if "error" in c:
            print(f"    cold start FAILED: {c['error']}")
        else:
            per = c["per_variant_s"]
            slow = max(per, key=per.get) if per else None
            print(
                f"    cold (fresh process, end to end) {fmt_s(c['wall_s']):>10}   import "
                f"{fmt_s(c['import_s'])}, {len(per)} answer keys {fmt_s(c['keys_s'])}"
            )
            if per:
                print(
                    f"      per key: median {fmt_s(statistics.median(per.values()))}, "
                    f"min {fmt_s(min(per.values()))}, max {fmt_s(per[slow])} (variant {slow})"
                )
        print(
            f"    first pass in this process         {fmt_s(t['first_pass_here_s']):>10}   "
            "(every answer_key; imports done)"
        )
        print(f"    {'warm':<32}{'median/variant':>15}{'max':>10}{'total':>10}{'runs':>6}")
        for label, w in t["warm"].items():
            fail = f"  {len(w['failures'])} failed" if w["failures"] else ""
            print(
                f"    {label:<32}{fmt_s(w['median_time_s']):>15}{fmt_s(w['max_time_s']):>10}"
                f"{fmt_s(w['total_time_s']):>10}{w['repeats']:>6}{fail}"
            )
        k = t["cached_keys"]
        nk = max(k["keys"], 1)
        print(
            f"    {'from cached keys (load+lookup)':<32}"
            f"{fmt_s(k['load_and_lookup_s_median'] / nk):>15}{'':>10}"
            f"{fmt_s(k['load_and_lookup_s_median']):>10}   (lookup only "
            f"{fmt_s(k['lookup_only_s_median'])} for all {k['keys']}; "
            f"{k['manifest_bytes'] // 1024} KiB)"
        )
        fails = [(lab, v, m) for lab, w in t["warm"].items() for v, m in w["failures"].items()]
        fails += [("load", v, m) for v, m in t["load_failures"].items()]
        for label, v, msg in fails:
            print(f"    FAILED {label}, variant {v}: {msg[:200]}")
    x = s["t84"]["tension_crosscheck"]
    print(
        f"  8.4 tensions, weight alone vs rest of the system: max relative gap "
        f"{fmt_e(x['max_rel_gap'])} ({x['where']})"
    )
    t82 = s["t82"]
    print(
        f"\n5. Speed vs accuracy, 8.2 (max relative error of v1, a1 vs the energy theorem; "
        f"{len(t82['variants'])} variants)"
    )
    print(f"  position-dependent: {', '.join(t82['position_dependent']) or 'none'}")
    print(
        f"  {'configuration':<32}{'ok':>4}{'fail':>5}{'median/var':>11}{'mean/var':>10}"
        f"{'max err':>10}"
        f"{'pos-dep':>10}{'const-A':>10}{'median err':>11}{'worst':>8}{'runs':>5}"
    )
    for r in rows82:
        print(
            f"  {r['label']:<32}{r['variants_ok']:>4}{r['variants_failed']:>5}"
            f"{fmt_s(r['median_time_s']):>11}{fmt_s(r['mean_time_s']):>10}"
            f"{fmt_e(r['max_rel_error']):>10}{fmt_e(r['max_rel_error_pos_dep']):>10}{fmt_e(r['max_rel_error_const_a']):>10}"
            f"{fmt_e(r['median_rel_error']):>11}{r['worst_variant'] or '-':>8}{r['repeats']:>5}"
        )
    failures = [(r["label"], v, msg) for r in rows82 for v, msg in r["failures"].items()]
    warned = [(r["label"], r["warnings"]) for r in rows82 if r["warnings"]]
    if failures:
        print("  failures:")
        for label, v, msg in failures:
            print(f"    {label}, variant {v}: {msg[:200]}")
    else:
        print("  failures: none")
    if warned:
        print("  warnings: " + ", ".join(f"{label} {n}" for label, n in warned))
    print(f"\nbenchmark wall time {fmt_s(s['benchmark_wall_s'])}")


# --------------------------------------------------------------------------- install and cache


CPU_SECONDS: list[float] = []
"""CPU time (user + system) of every ``_cli`` child, its workers included, in call order."""


def _cli(args: list[str], cache: Path) -> float:
    """Run ``dynagrade ARGS`` in a fresh interpreter; return its wall time (it must succeed).

    Its CPU time goes to :data:`CPU_SECONDS`: on a shared machine the wall time mostly measures
    the queue for a core, the CPU time what the command itself costs.
    """
    import resource

    env = {**os.environ, "DYNAGRADE_CACHE": str(cache)}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    script = Path(sys.executable).with_name("dynagrade")  # the console script a user runs
    proc = subprocess.run([str(script), *args], env=env,
                          capture_output=True, text=True, check=False)  # fmt: skip
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    CPU_SECONDS.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
    if proc.returncode != 0:
        raise RuntimeError(f"dynagrade {' '.join(args)}: {proc.stderr.strip()[-500:]}")
    return wall


def _median_of(runs: int, fn: Callable[[], float]) -> dict:
    """Median wall time of ``runs`` calls, and the median CPU time of the commands they ran."""
    times, cpu = [], []
    for _ in range(runs):
        mark = len(CPU_SECONDS)
        times.append(fn())
        cpu.append(sum(CPU_SECONDS[mark:]))
    return {
        "runs_s": times,
        "median_s": statistics.median(times),
        "cpu_median_s": statistics.median(cpu),
    }


PER_JOB = """
import json, sys, time
t0 = time.process_time()
from dynagrade import cache
cache.configure(enabled=False)
from dynagrade.tasks.registry import MODULES, get_task, jobs_of
import importlib
for module in MODULES.values():
    importlib.import_module(module)
imports = time.process_time() - t0
rows = []
for task in json.loads(sys.argv[1]):
    for job in jobs_of(task):
        t = time.process_time()
        try:
            get_task(job.task).check_file(job.path)
        except ValueError:
            pass
        rows.append([job.task, job.label, time.process_time() - t])
print(json.dumps({"imports": imports, "rows": rows}))
"""


def _check_cost_per_job(tasks: list[str] | None) -> dict:
    """CPU time of every variant's checks in one process (imports apart): the critical path.

    With two processes the run cannot take less than the longest job, nor less than half of the
    total, and the imports are paid once before any job starts (the fork server's preload), so
    ``bound_2`` = (imports + total) / (imports + max(longest, total / 2)).
    """
    proc = subprocess.run([sys.executable, "-c", PER_JOB, json.dumps(tasks or [None])],
                          capture_output=True, text=True, check=True)  # fmt: skip
    data = json.loads(proc.stdout)
    rows = data["rows"]
    total = sum(r[2] for r in rows)
    longest = max(rows, key=lambda r: r[2])
    imports = data["imports"]
    by_task: dict[str, float] = {}
    for task, _, cpu in rows:
        by_task[task] = by_task.get(task, 0.0) + cpu
    return {
        "jobs": len(rows),
        "total_cpu_s": total,
        "import_cpu_s": imports,
        "longest": longest,
        "by_task_cpu_s": by_task,
        "bound_2": (imports + total) / (imports + max(longest[2], total / 2)),
        "rows": rows,
    }


def _grading_profile(folder: Path, manifest, scratch: Path) -> list[tuple[str, float]]:
    """Where ``grade_folder`` spends its time: cumulative seconds of its main parts (cProfile)."""
    import cProfile
    import pstats

    from dynagrade.batch import grade_folder

    prof = cProfile.Profile()
    prof.runcall(grade_folder, folder, manifest, scratch / "profiled")
    stats = pstats.Stats(prof)
    parts = {
        "walk the folder, read bytes with limits": (("layout.py", "walk"), ("layout.py", "read_limited")),
        "read + parse (decode, libyaml, node limits, records)": (("read.py", "read_submissions_with_notes"),),
        "compare numbers (pint units, tolerance)": (("compare.py", "compare_quantity"),),
        "compare expressions (safe parser, 64 samples)": (("compare.py", "compare_expression"),),
        "name mistakes": (("grade.py", "name_mistake"),),
        "copy detection (other students' keys)": (("copies.py", "matches"),),
        "all outputs": (("batch.py", "_write_outputs"),),
        "  feedback texts (render)": (("batch.py", "_feedback"),),
        "  feedback folder (write, one exchange)": (("batch.py", "_commit_feedback"),),
        "  report.html": (("report_html.py", "render"),),
        "  gradebooks (render)": (("gradebook.py", "task_csv"), ("gradebook.py", "course_csv"), ("gradebook.py", "moodle_csv")),
        "  grades.json, summary.md (render)": (("batch.py", "_grades_json"), ("reports.py", "summary_markdown")),
        "  gradebooks, grades.json, summary.md (atomic writes)": (("batch.py", "_write_if_changed"),),
    }  # fmt: skip
    out = []
    total = max(v[3] for v in stats.stats.values())  # type: ignore[attr-defined]
    out.append(("grade_folder (total)", total))
    for label, names in parts.items():
        cum = sum(
            v[3]
            for (path, _, fn), v in stats.stats.items()  # type: ignore[attr-defined]
            if any(path.endswith(f"/{where}") and name == fn for where, name in names)
        )
        out.append((label, cum))
    return out


SECTIONS = ("solve", "generate", "check", "grade")


def install_figures(
    out: Path,
    runs: int,
    students: int,
    check_runs: int,
    check_tasks: list[str] | None = None,
    sections: tuple[str, ...] = SECTIONS,
    roster_variants: int | None = None,
) -> dict:
    """The figures of issue 12: warm solve, warm generate, check on 1 vs 2 cores, grading cost.

    ``roster_variants`` K gives the generate roster a variant column cycling 1..K (fewer keys to
    build cold; the warm run renders and writes as many sheets); None lets every variant be drawn.
    """
    import yaml

    from dynagrade.tasks.registry import tasks

    result: dict = {
        "machine": {
            "python": sys.version.split()[0], "platform": platform.platform(),
            "cpu_count": os.cpu_count(),
            "loadavg_at_start": os.getloadavg() if hasattr(os, "getloadavg") else None,
            "note": "a machine shared by several engineers: wall times are noisy, ratios less so",
        },
    }  # fmt: skip
    scratch = tempfile.TemporaryDirectory(prefix="dynagrade-bench-install-")
    tmp = Path(scratch.name)
    warm = tmp / "cache-warm"

    if "solve" in sections:
        print("1/4 solve T 1 with a warm cache, per task ...", flush=True)
        result["python_startup"] = {
            "median_s": statistics.median(_timed_python("pass") for _ in range(runs))
        }
        result["import_cli"] = {
            "median_s": statistics.median(
                _timed_python("import dynagrade.cli") for _ in range(runs)
            )
        }
        solve = {}
        for task in tasks():
            _cli(["solve", task, "1"], warm)  # fills the cache
            solve[task] = _median_of(runs, lambda task=task: _cli(["solve", task, "1"], warm))
            print(
                f"    {task}: {solve[task]['median_s']:.3f} s (CPU {solve[task]['cpu_median_s']:.3f} s)",
                flush=True,
            )
        result["solve_warm"] = solve

    if "generate" in sections:
        print(f"2/4 generate of six tasks for {students} students, warm ...", flush=True)
        roster = tmp / "roster.csv"
        with roster.open("w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(["id", "name", "variant"] if roster_variants else ["id", "name"])
            for i in range(students):
                fixed = [str(1 + i % roster_variants)] if roster_variants else []
                w.writerow([f"s{i:04d}", f"Student {i}", *fixed])
        args = ["generate", *(a for t in tasks() for a in ("--task", t)), "--roster", str(roster)]
        cold_s = _cli([*args, "--out", str(tmp / "class-cold")], warm)
        gen = _median_of(
            runs, lambda: _cli([*args, "--out", str(tmp / f"class-{time.time_ns()}")], warm)
        )
        result["generate_warm"] = {**gen, "students": students, "first_run_s": cold_s,
                                   "variants_per_task": roster_variants or 30}  # fmt: skip
        print(
            f"    first run {cold_s:.1f} s, warm median {gen['median_s']:.2f} s (CPU {gen['cpu_median_s']:.2f} s)",
            flush=True,
        )

    if "check" in sections:
        which = check_tasks or [None]
        print(
            f"3/4 check, cold, on 1 and on 2 processes: {check_tasks or 'every task'} ...",
            flush=True,
        )
        check: dict = {}

        def check_cold(jobs: int) -> float:
            fresh = tmp / f"cache-check-{jobs}-{time.time_ns()}"
            return sum(_cli(["check", *([t] if t else []), "-j", str(jobs)], fresh) for t in which)

        for jobs in (1, 2):
            check[jobs] = _median_of(check_runs, lambda jobs=jobs: check_cold(jobs))
            print(
                f"    -j {jobs}: {check[jobs]['median_s']:.1f} s (CPU {check[jobs]['cpu_median_s']:.1f} s)",
                flush=True,
            )
        result["check_cold"] = {"tasks": check_tasks or "all", "j1": check[1], "j2": check[2],
                                "speedup": check[1]["median_s"] / check[2]["median_s"],
                                "parallel_overhead": check[2]["cpu_median_s"] / check[1]["cpu_median_s"],
                                "per_job": _check_cost_per_job(check_tasks)}  # fmt: skip
        pj = result["check_cold"]["per_job"]
        print(
            f"    per job (one process, cache off): {pj['jobs']} jobs, {pj['total_cpu_s']:.1f} CPU-s; "
            f"longest {pj['longest'][0]} {pj['longest'][1]} {pj['longest'][2]:.2f} s; imports "
            f"{pj['import_cpu_s']:.1f} s; bound on 2 processes {pj['bound_2']:.2f}×",
            flush=True,
        )

    if "grade" in sections:
        print("4/4 grading a folder of 1000 files vs libyaml alone ...", flush=True)
        from dynagrade.batch import grade_folder
        from dynagrade.grading.compare import forget_answers
        from dynagrade.manifest import load_manifest

        classroom = tmp / "class-1000"
        roster1000 = tmp / "roster1000.csv"
        write_roster(roster1000, 1000, [str(v) for v in range(1, 31)])
        _cli(
            ["generate", "--task", "8.1", "--roster", str(roster1000), "--out", str(classroom)],
            warm,
        )
        manifest = load_manifest(classroom / "manifest.json")
        folder = tmp / "submissions"
        write_submissions(manifest, folder)
        files = sorted(folder.iterdir())
        loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

        def libyaml() -> float:
            CPU_SECONDS.append(-time.process_time())
            t0 = time.perf_counter()
            for f in files:
                with contextlib.suppress(yaml.YAMLError, UnicodeDecodeError):
                    yaml.load(f.read_bytes().decode("utf-8"), Loader=loader)  # CSafeLoader: safe
            CPU_SECONDS[-1] += time.process_time()
            return time.perf_counter() - t0

        def folder_grade() -> float:
            forget_answers()  # each run reads its answers afresh, as a new process does
            CPU_SECONDS.append(-time.process_time())
            t0 = time.perf_counter()
            grade_folder(folder, manifest, tmp / f"graded-{time.time_ns()}")
            CPU_SECONDS[-1] += time.process_time()
            return time.perf_counter() - t0

        # In pairs, one of each in turn: this machine's speed drifts by +-30 % from one second
        # to the next, and a pair sees the same drift. At least 9 pairs.
        libyaml(), folder_grade()  # warm: the file cache, the units, the expression parser
        mark = len(CPU_SECONDS)
        pairs = [(libyaml(), folder_grade()) for _ in range(max(runs, 9))]
        cpu = list(zip(CPU_SECONDS[mark::2], CPU_SECONDS[mark + 1 :: 2], strict=True))
        parse_s, graded_s = [p for p, _ in pairs], [g for _, g in pairs]

        def medians(wall: list[float], cpu_s: list[float]) -> dict:
            return {"runs_s": wall, "median_s": statistics.median(wall),
                    "cpu_median_s": statistics.median(cpu_s)}  # fmt: skip

        result["grading"] = {
            "files": len(files),
            "libyaml_parse": medians(parse_s, [p for p, _ in cpu]),
            "grade_folder": medians(graded_s, [g for _, g in cpu]),
            "ratio": statistics.median(g / p for p, g in pairs),
            "cpu_ratio": statistics.median(g / p for p, g in cpu),
            "fastest_ratio": min(graded_s) / min(parse_s),
            "loader": loader.__name__, "profile_s": _grading_profile(folder, manifest, tmp),
        }  # fmt: skip
    result["loadavg_at_end"] = os.getloadavg() if hasattr(os, "getloadavg") else None
    out.mkdir(parents=True, exist_ok=True)
    name = "install.json" if sections == SECTIONS else f"install-{'-'.join(sections)}.json"
    (out / name).write_text(json.dumps(result, indent=2), encoding="utf-8")
    scratch.cleanup()
    print_install(result)
    return result


def _timed_python(code: str) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True)
    return time.perf_counter() - start


def print_install(r: dict) -> None:
    """Print the table of scripts/README.md (section "Install and cache")."""
    m = r["machine"]
    print(f"\nmachine: {m['platform']}, {m['cpu_count']} cores, Python {m['python']}, "
          f"load average {m['loadavg_at_start']} at the start, {r['loadavg_at_end']} at the end")  # fmt: skip
    print("| figure | wall, median | CPU, median | target |")
    print("|---|---|---|---|")
    if "solve_warm" in r:
        print(f"| `python -c pass` / `import dynagrade.cli` | {r['python_startup']['median_s']:.3f} s"
              f" / {r['import_cli']['median_s']:.3f} s | | |")  # fmt: skip
    for task, t in r.get("solve_warm", {}).items():
        print(
            f"| `solve {task} 1`, warm cache | {t['median_s']:.3f} s | {t['cpu_median_s']:.3f} s | < 0.5 s |"
        )
    g = r.get("generate_warm")
    c = r.get("check_cold")
    gr = r.get("grading")
    if g:
        print(f"| `generate` 6 tasks × {g['students']} students, warm (first run {g['first_run_s']:.0f} s) "
              f"| {g['median_s']:.2f} s | {g['cpu_median_s']:.2f} s | < 10 s |")  # fmt: skip
    if c:
        print(f"| `check {c['tasks']}` cold, `-j 1` / `-j 2` | {c['j1']['median_s']:.0f} s / "
              f"{c['j2']['median_s']:.0f} s = {c['speedup']:.2f}× | {c['j1']['cpu_median_s']:.0f} s / "
              f"{c['j2']['cpu_median_s']:.0f} s | ≥ 1.8× |")  # fmt: skip
        pj = c["per_job"]
        print(f"| `check {c['tasks']}`: longest job / all jobs / imports, one process | "
              f"| {pj['longest'][2]:.1f} s ({pj['longest'][0]} {pj['longest'][1]}) / "
              f"{pj['total_cpu_s']:.0f} s / {pj['import_cpu_s']:.1f} s: bound {pj['bound_2']:.2f}× | |")  # fmt: skip
    if gr:
        print(f"| grade {gr['files']} files / libyaml parse, in pairs | {gr['grade_folder']['median_s']:.2f} s / "
              f"{gr['libyaml_parse']['median_s']:.2f} s; median of the pairs' ratios {gr['ratio']:.1f}× "
              f"(fastest / fastest {gr['fastest_ratio']:.1f}×) | {gr['cpu_ratio']:.1f}× | ≤ 5× |")  # fmt: skip
        for label, secs in gr["profile_s"]:
            print(f"    {label}: {secs:.2f} s (profiled)")


if __name__ == "__main__":
    sys.exit(main())
