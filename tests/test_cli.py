"""The dynagrade command: exit codes, output, the JSON shape other tools rely on, conventions."""

from __future__ import annotations

import csv
import hashlib
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from dynagrade import __version__
from dynagrade.cli import app, id_ranges

runner = CliRunner()
COMMANDS = [c.name or (c.callback.__name__ if c.callback else "") for c in app.registered_commands]


def run(*args: str):
    return runner.invoke(app, list(args), catch_exceptions=False)


def test_tasks_lists_the_variants_as_ranges():
    res = run("tasks")
    assert res.exit_code == 0
    assert res.output.count("variants: 1-30, example\n") == 6
    assert "(31)" not in res.output


@pytest.mark.parametrize(
    ("ids", "shown"),
    [
        (["1", "2", "3", "5", "example"], "1-3, 5, example"),
        (["4"], "4"),
        (["7", "8", "10", "11", "12"], "7-8, 10-12"),
        (["example"], "example"),
        ([], ""),
    ],
)
def test_id_ranges(ids, shown):
    assert id_ranges(ids) == shown


def test_version():
    res = run("--version")
    assert res.exit_code == 0 and res.output == f"dynagrade {__version__}\n"


def test_the_commands_are_the_documented_ones():
    assert {"tasks", "solve", "figure", "generate", "grade", "check", "demo"} <= set(COMMANDS)


@pytest.mark.parametrize("command", [None, *COMMANDS])
def test_help_follows_conventions(command):
    """-h works; flags show no value placeholder; usage writes required args bare; examples."""
    args = [command] if command else []
    short, long = (
        runner.invoke(app, [*args, flag], prog_name="dynagrade") for flag in ("-h", "--help")
    )
    assert short.exit_code == long.exit_code == 0
    assert short.output == long.output
    text = short.output
    assert "<bool>" not in text
    usage = next(line for line in text.splitlines() if "Usage:" in line)
    words = usage.split("Usage:")[1].split()
    assert words[: 2 if command else 1] == ["dynagrade", command][: 2 if command else 1]
    assert "{" not in usage
    assert all(w.strip("[].").isupper() for w in words[2 if command else 1 :]), usage
    assert "Examples:" in text
    examples = text.split("Examples:")[1]
    named = [line.strip(" │") for line in examples.splitlines() if "dynagrade " in line]
    assert named and all(line.startswith("dynagrade ") for line in named)
    if command:
        assert all(f" {command}" in line for line in named)


def test_grade_json_on_a_folder_is_an_error(assignment, tmp_path):
    _, _, out = assignment
    res = runner.invoke(app, ["grade", str(tmp_path), "--manifest", str(out / "manifest.json"),
                              "--out", str(tmp_path / "r"), "--json"])  # fmt: skip
    assert res.exit_code == 2 and "--json" in res.output and "folder" in res.output
    assert not (tmp_path / "r").exists()


def test_grade_out_on_a_file_is_an_error(assignment, tmp_path):
    _, _, out = assignment
    sub = tmp_path / "a1.yaml"
    sub.write_text('id: "a1"\ntask: "8.1"\nvariant: "4"\nanswers: {}\n', encoding="utf-8")
    res = runner.invoke(app, ["grade", str(sub), "--manifest", str(out / "manifest.json"),
                              "--out", str(tmp_path / "r")])  # fmt: skip
    assert res.exit_code == 2 and "--out" in res.output and "is a file" in res.output
    assert not (tmp_path / "r").exists()


def test_grade_a_missing_path_is_an_error(assignment, tmp_path):
    _, _, out = assignment
    res = runner.invoke(app, ["grade", str(tmp_path / "nope.yaml"),
                              "--manifest", str(out / "manifest.json")])  # fmt: skip
    assert res.exit_code == 2 and "nope.yaml" in res.output


def test_solve_file_and_a_variant_together_is_an_error():
    src = Path(__file__).parents[1] / "variants" / "8.1" / "v01.yaml"
    res = runner.invoke(app, ["solve", "8.1", "4", "--file", str(src)])
    assert res.exit_code == 2 and "not both" in res.output


def test_no_cache_neither_reads_nor_writes(tmp_path, monkeypatch):
    from dynagrade import cache

    monkeypatch.setenv("DYNAGRADE_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(cache, "_enabled", None)  # the flag below sets it for the process
    res = run("--no-cache", "solve", "8.1", "4", "--json")
    assert res.exit_code == 0 and json.loads(res.output)["variant"] == "4"
    assert not (tmp_path / "cache").exists()
    monkeypatch.setattr(cache, "_enabled", None)
    assert run("solve", "8.1", "4").exit_code == 0
    assert list((tmp_path / "cache").rglob("*.json"))


@pytest.mark.slow  # a whole task cold on two processes; test_cache.py runs the pool on a sample
def test_check_a_task_on_two_processes_reports_in_table_order(tmp_path, monkeypatch):
    """Two worker processes, results printed in the table's order (the cache is a fresh one)."""
    monkeypatch.setenv("DYNAGRADE_CACHE", str(tmp_path / "cache"))
    res = run("check", "8.4", "-j", "2")
    assert res.exit_code == 0, res.output
    lines = [line for line in res.output.splitlines() if line.startswith("ok   8.4 ")]
    assert [line.split()[2].rstrip(":") for line in lines] == [*map(str, range(1, 31)), "example"]
    assert "31/31 variants pass" in res.output
    again = run("check", "8.4", "-j", "2")  # from the cache now: the same report
    assert again.output == res.output


def test_check_jobs_must_be_positive():
    res = runner.invoke(app, ["check", "8.1", "-j", "0"])
    assert res.exit_code == 2 and "--jobs" in res.output


def test_solve_json_shape():
    res = run("solve", "8.1", "4", "--json")
    assert res.exit_code == 0
    data = json.loads(res.output)
    assert data["task"] == "8.1" and data["variant"] == "4"
    assert set(data["answers"]) == {"alpha", "T"}
    assert data["answers"]["alpha"]["unit"] == "deg"
    assert data["answers"]["alpha"]["value"] == pytest.approx(29.9663, abs=1e-4)


def test_solve_path_answer_is_an_expression():
    data = json.loads(run("solve", "8.1", "22", "--json").output)
    path = data["answers"]["path_BC"]
    assert path["variable"] == "x" and path["unit"] == "m" and "x^2" in path["expr"]


def test_solve_prints_a_law_to_six_figures_and_json_keeps_every_digit():
    """8.5 v1: y(t) = 0.1 cos kt + (v0/k) sin kt with k = √(C/A) = √(16000/18) 1/s."""
    k = (16000 / 18) ** 0.5
    line = next(s for s in run("solve", "8.5", "1").output.splitlines() if "y(t) =" in s)
    assert f"cos({k:.6g}*t)" in line and f"sin({k:.6g}*t)" in line
    assert "0.1*cos" in line  # a short decimal is printed as it is
    expr = json.loads(run("solve", "8.5", "1", "--json").output)["answers"]["y_t"]["expr"]
    assert f"{k!r}"[:15] in expr  # full precision where a program reads it


def test_solve_file(tmp_path):
    src = Path(__file__).parents[1] / "variants" / "8.1" / "v01.yaml"
    mine = tmp_path / "mine.yaml"
    mine.write_text(src.read_text(encoding="utf-8").replace("l: 10 m", "l: 12 m"), encoding="utf-8")
    res = run("solve", "--file", str(mine), "--json")
    assert res.exit_code == 0
    assert json.loads(res.output)["answers"]["tau"]["value"] > 2.5


def test_solve_bad_file_names_the_field(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text('task: "8.1"\nvariant: "x"\nscheme: "1"\nsource: s\nreasoning: r\n'
                   "given: {speed: 3 m/s}\ndetermine: [tau]\n", encoding="utf-8")  # fmt: skip
    res = runner.invoke(app, ["solve", "--file", str(bad)])
    assert res.exit_code == 2
    assert "bad.yaml" in res.output and "speed" in res.output


def test_solve_unknown_variant():
    res = runner.invoke(app, ["solve", "8.1", "99"])
    assert res.exit_code == 2 and "no variant '99'" in res.output


def test_figure_writes_svg(tmp_path):
    out = tmp_path / "fig.svg"
    res = run("figure", "8.1", "4", "-o", str(out))
    assert res.exit_code == 0 and out.read_text().startswith("<svg")


def test_check_one_variant_file():
    src = Path(__file__).parents[1] / "variants" / "8.1" / "v17.yaml"
    res = run("check", "--file", str(src), "-v")
    assert res.exit_code == 0
    assert "ok   v_A" not in res.output  # v_A is not a given of variant 17
    assert "well-posed" in res.output and "1/1 variants pass" in res.output


def test_check_fails_on_a_broken_variant(tmp_path):
    src = Path(__file__).parents[1] / "variants" / "8.1" / "v01.yaml"
    broken = tmp_path / "broken.yaml"
    broken.write_text(src.read_text(encoding="utf-8").replace("  l: 10 m\n", ""), encoding="utf-8")
    res = runner.invoke(app, ["check", "--file", str(broken)])
    assert res.exit_code == 1
    assert "too few givens" in res.output


def _digest(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}  # fmt: skip


@pytest.fixture(scope="module")
def assignment(tmp_path_factory):
    root = tmp_path_factory.mktemp("class")
    roster = root / "roster.csv"
    roster.write_text("id,name,variant\na1,Ann,4\nb2,Bob,\nc3,Cid,22\n", encoding="utf-8")
    out = root / "out"
    res = run(
        "generate", "--task", "8.1", "--roster", str(roster), "--out", str(out), "--seed", "7"
    )
    assert res.exit_code == 0, res.output
    return root, roster, out


def test_generate_is_deterministic(assignment, tmp_path):
    _, roster, out = assignment
    again = tmp_path / "again"
    run("generate", "--task", "8.1", "--roster", str(roster), "--out", str(again), "--seed", "7")
    assert _digest(out) == _digest(again)
    manifest = json.loads((out / "manifest.json").read_text())
    assert [s["variant"] for s in manifest["students"]][0::2] == ["4", "22"]
    assert (out / "sheets" / "8.1" / "a1.html").is_file()
    assert "Ann" in (out / "sheets" / "8.1" / "a1.html").read_text(encoding="utf-8")


def test_generate_refuses_a_bad_roster(tmp_path):
    roster = tmp_path / "r.csv"
    roster.write_text("student,name\n1,A\n", encoding="utf-8")
    res = runner.invoke(
        app, ["generate", "--task", "8.1", "--roster", str(roster), "--out", str(tmp_path / "o")]
    )
    assert res.exit_code == 2 and "r.csv" in res.output and "header" in res.output


def _answer(manifest: dict, sid: str, answers: dict[str, str]) -> str:
    s = next(s for s in manifest["students"] if s["id"] == sid)
    body = "".join(f'  {k}: "{v}"\n' for k, v in answers.items())
    return f'id: "{sid}"\ntask: "8.1"\nvariant: "{s["variant"]}"\nanswers:\n{body}'


def test_grade_one_file_and_a_folder(assignment, tmp_path):
    _, _, out = assignment
    manifest = json.loads((out / "manifest.json").read_text())
    key4 = manifest["keys"]["8.1/4"]["answers"]
    folder = tmp_path / "subs"
    folder.mkdir()
    right = _answer(manifest, "a1", {"alpha": f"{key4['alpha']['value']:.4g} deg",
                                     "T": f"{key4['T']['value']:.4g} s"})  # fmt: skip
    (folder / "a1.yaml").write_text(right, encoding="utf-8")
    (folder / "junk.yaml").write_bytes(b"\x00\x01binary")
    res = run("grade", str(folder / "a1.yaml"), "--manifest", str(out / "manifest.json"), "--json")
    assert res.exit_code == 0
    grade = json.loads(res.output)
    assert grade["status"] == "graded" and grade["score"] == grade["max_score"] == 2
    res = runner.invoke(
        app, ["grade", str(folder / "junk.yaml"), "--manifest", str(out / "manifest.json")]
    )
    assert res.exit_code == 1 and "binary" in res.output
    before = _digest(folder)
    results = tmp_path / "results"
    res = run("grade", str(folder), "--manifest", str(out / "manifest.json"), "--out", str(results))
    assert res.exit_code == 0, res.output
    assert _digest(folder) == before
    rows = list(
        csv.DictReader((results / "gradebook-8.1.csv").read_text(encoding="utf-8").splitlines())
    )
    assert [(r["id"], r["file"], r["status"]) for r in rows] == [
        ("a1", "a1.yaml", "graded"), ("b2", "", "missing"), ("c3", "", "missing")
    ]  # fmt: skip
    records = json.loads((results / "grades.json").read_text(encoding="utf-8"))
    junk = next(r for r in records if r["file"] == "junk.yaml")
    assert junk["status"] == "rejected" and "binary" in junk["reason"]
    assert "report.html" in res.output


def test_grade_one_file_of_several_tasks(assignment, tmp_path):
    _, _, out = assignment
    manifest = json.loads((out / "manifest.json").read_text())
    key4 = manifest["keys"]["8.1/4"]["answers"]
    sub = tmp_path / "all.yaml"
    sub.write_text('id: "a1"\ntasks:\n  "8.1":\n    variant: "4"\n    answers:\n'
                   f'      alpha: "{key4["alpha"]["value"]:.4g} deg"\n', encoding="utf-8")  # fmt: skip
    res = run("grade", str(sub), "--manifest", str(out / "manifest.json"), "--json")
    assert res.exit_code == 0, res.output
    grade = json.loads(res.output)
    assert grade["task"] == "8.1" and grade["score"] == 1 and grade["max_score"] == 2


def test_grade_folder_needs_out(assignment, tmp_path):
    _, _, out = assignment
    res = runner.invoke(app, ["grade", str(tmp_path), "--manifest", str(out / "manifest.json")])
    assert res.exit_code == 2 and "--out" in res.output


def test_grade_with_a_broken_manifest(tmp_path):
    bad = tmp_path / "manifest.json"
    bad.write_text("{not json", encoding="utf-8")
    res = runner.invoke(
        app, ["grade", str(tmp_path), "--manifest", str(bad), "--out", str(tmp_path / "r")]
    )
    assert res.exit_code == 2 and "manifest.json" in res.output and "not JSON" in res.output


@pytest.mark.slow  # six tasks for ten students, cold (~90 CPU-s): CI runs it; test_course.py runs a course by default
def test_demo_runs_the_whole_course(tmp_path):
    res = run("demo", "--out", str(tmp_path / "demo"))
    assert res.exit_code == 0, res.output
    results = tmp_path / "demo" / "results"
    assert f"report:      {results / 'report.html'}" in res.output
    for task in ("8.1", "8.2", "8.3", "8.4", "8.5", "8.6"):
        text = (results / f"gradebook-{task}.csv").read_text(encoding="utf-8")
        rows = list(csv.DictReader(text.splitlines()))
        assert len(rows) == 10 and {r["status"] for r in rows} >= {"graded", "rejected"}
    for case in (
        "malformed YAML",
        "binary junk",
        "a hostile expression",
        "an unknown student",
        "nothing handed in",
        "misspelt answer names",
        "a duplicate",
        "a named mistake",
    ):
        assert case in res.output
    # s04 (malformed 8.1) and s05 (binary 8.1) are told why, with their own template
    for sid in ("s04", "s05"):
        text = (results / "feedback" / f"{sid}.md").read_text(encoding="utf-8")
        first = text[text.index("## Task 8.1") : text.index("## Task 8.2")]
        assert "Not graded" in first and f'id: "{sid}"' in first
    assert "did you mean" in (results / "feedback" / "s09.md").read_text(encoding="utf-8")
    course = list(csv.DictReader((results / "gradebook.csv").read_text("utf-8").splitlines()))
    assert course[7]["total %"] != "" and course[7]["notes"] == ""  # s08: one file, six tasks


def test_demo_replaces_its_own_folder(tmp_path):
    from dynagrade.demo import prepare

    out = tmp_path / "demo"
    prepare(out)
    (out / "old.txt").write_text("from the last run")
    prepare(out)
    assert (out / ".dynagrade-demo").is_file() and not (out / "old.txt").exists()


def test_demo_refuses_to_wipe_a_foreign_folder(tmp_path):
    (tmp_path / "precious.txt").write_text("keep me")
    res = runner.invoke(app, ["demo", "--out", str(tmp_path)])
    assert res.exit_code == 2 and (tmp_path / "precious.txt").exists()


@pytest.mark.parametrize(("task", "names"), [("8.2", {"v1", "a1"}), ("8.4", {"a1", "T_1-2"})])
def test_solve_scene_tasks(task, names):
    res = run("solve", task, "1", "--json")
    assert res.exit_code == 0
    assert set(json.loads(res.output)["answers"]) == names


def test_generate_and_grade_84_in_units_of_g(tmp_path):
    roster = tmp_path / "r.csv"
    roster.write_text("id,name,variant\nx1,Xena,example\n", encoding="utf-8")
    out = tmp_path / "out"
    assert (
        run("generate", "--task", "8.4", "--roster", str(roster), "--out", str(out)).exit_code == 0
    )
    assert (out / "figures" / "8.4" / "example.svg").read_text().startswith("<svg")
    sub = tmp_path / "x1.yaml"
    sub.write_text('id: "x1"\ntask: "8.4"\nvariant: "example"\nanswers:\n  a1: "2.97 m/s^2"\n'
                   '  a4: "0,743 m/s^2"\n  T_1-2: "0.93G"\n  T_3-4: "1.2 G"\n', encoding="utf-8")  # fmt: skip
    grade = json.loads(
        run("grade", str(sub), "--manifest", str(out / "manifest.json"), "--json").output
    )
    status = {v["name"]: v["status"] for v in grade["verdicts"]}
    assert status == {"a1": "correct", "a4": "correct", "T_1-2": "correct", "T_3-4": "wrong"}


def test_a_warm_solve_imports_neither_typer_nor_a_solver_library(tmp_path, monkeypatch):
    """The console script answers a cached solve before typer, sympy, scipy or pint load."""
    import subprocess
    import sys

    monkeypatch.setenv("DYNAGRADE_CACHE", str(tmp_path / "cache"))
    assert run("solve", "8.1", "4").exit_code == 0  # fills the cache
    code = (
        "import sys\n"
        "sys.argv = ['dynagrade', 'solve', '8.1', '4']\n"
        "from dynagrade.launch import main\n"
        "main()\n"
        "print(sorted(m for m in ('typer', 'pydantic', 'sympy', 'scipy', 'numpy', 'pint')\n"
        "             if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "α = 29.9663 deg" in out.stdout
    assert out.stdout.strip().splitlines()[-1] == "[]"


@pytest.mark.parametrize("json_flag", [[], ["--json"]])
def test_the_launcher_prints_what_the_command_prints(tmp_path, monkeypatch, json_flag):
    from dynagrade.launch import cached_solve

    monkeypatch.setenv("DYNAGRADE_CACHE", str(tmp_path / "cache"))
    assert cached_solve(["solve", "8.2", "3", *json_flag]) is None  # not cached yet: typer's job
    res = run("solve", "8.2", "3", *json_flag)
    assert cached_solve(["solve", "8.2", "3", *json_flag]) + "\n" == res.output


@pytest.mark.parametrize(
    "argv",
    [
        [],
        ["tasks"],
        ["solve", "8.1"],
        ["solve", "8.1", "4", "--json", "--json"],
        ["solve", "8.1", "4", "-h"],
        ["solve", "--file", "v.yaml"],
        ["--no-cache", "solve", "8.1", "4"],
        ["solve", "9.9", "4"],
        ["solve", "8.1", "99"],
        ["solve", "8.1", "../8.2/v01"],
    ],
)
def test_the_launcher_leaves_every_other_command_line_to_typer(argv):
    from dynagrade.launch import cached_solve

    assert cached_solve(argv) is None
