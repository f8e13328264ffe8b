"""The ``dynagrade`` command: a thin typer layer over the library.

Exit codes: 0 success; 1 a check or a grade found problems the user must look at; 2 bad input
(a clear message names the file and the field).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

if TYPE_CHECKING:
    from dynagrade.tasks.registry import TaskType

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="Auto-grading homework engine for Dolgov's Theoretical Mechanics, section 8.",
)


def _fail(message: str, code: int = 2) -> typer.Exit:
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(code)


def _scene(task: str | None, variant: str | None, file: Path | None):  # type: ignore[no-untyped-def]
    from dynagrade.tasks.registry import get_task, task_of_file

    if file is not None:
        t = task_of_file(file)
        return t, t.load_file(file)
    if task is None or variant is None:
        raise ValueError("give TASK and VARIANT (e.g. 8.1 4) or --file my_variant.yaml")
    t = get_task(task)
    return t, t.load(variant)


def key_json(key) -> dict:  # type: ignore[no-untyped-def]
    """Return the public JSON shape of an answer key (values at full precision)."""
    answers = {}
    for name, a in key.answers.items():
        if a.kind == "quantity":
            answers[name] = {"value": a.value, "unit": a.unit}
        else:
            answers[name] = {"expr": a.expr, "variable": a.variable, "unit": a.unit}
    return {"task": key.task, "variant": key.variant, "answers": answers}


@app.command()
def tasks() -> None:
    """List the tasks and their variants."""
    from dynagrade.tasks.registry import tasks as registered

    for task in registered().values():
        ids = task.variant_ids()
        typer.echo(f"{task.id}  {task.title}")
        typer.echo(f"     variants: {', '.join(ids)} ({len(ids)})")


@app.command()
def solve(
    task: Annotated[str | None, typer.Argument(help="task, e.g. 8.1")] = None,
    variant: Annotated[str | None, typer.Argument(help="variant, e.g. 4 or example")] = None,
    file: Annotated[Path | None, typer.Option("--file", help="a variant file of your own")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print JSON")] = False,
) -> None:
    """Print the answer key of one variant."""
    from dynagrade.algebra import SolveError

    try:
        t, scene = _scene(task, variant, file)
        key = t.answer_key(scene)
    except (ValueError, SolveError) as exc:
        raise _fail(str(exc)) from exc
    if as_json:
        typer.echo(json.dumps(key_json(key), indent=2, ensure_ascii=False))
        return
    typer.echo(f"task {key.task}, variant {key.variant}  (method: {key.method})")
    for a in key.answers.values():
        if a.kind == "quantity":
            typer.echo(f"  {a.label} = {a.value:.6g} {a.unit}".rstrip())
        elif a.kind == "equations":
            typer.echo(f"  {a.label}:")
            for equation in a.equations:
                typer.echo(f"    {equation}")
        else:
            units = (f"t in s, result in {a.unit}" if a.variable == "t"
                     else f"{a.variable} and the result in {a.unit}")  # fmt: skip
            typer.echo(f"  {a.label} = {a.expr}   ({units})")
    for step in key.steps:
        typer.echo(f"    {step.text}")


@app.command()
def figure(
    task: Annotated[str | None, typer.Argument()] = None,
    variant: Annotated[str | None, typer.Argument()] = None,
    file: Annotated[Path | None, typer.Option("--file")] = None,
    output: Annotated[Path, typer.Option("-o", "--output", help="SVG file to write")] = Path(
        "figure.svg"
    ),
) -> None:
    """Draw the scene of one variant as SVG."""
    from dynagrade.algebra import SolveError
    from dynagrade.manifest import write_atomic

    try:
        t, scene = _scene(task, variant, file)
        write_atomic(output, t.figure(scene))
    except (ValueError, SolveError) as exc:
        raise _fail(str(exc)) from exc
    typer.echo(f"wrote {output}")


@app.command()
def generate(
    task: Annotated[list[str], typer.Option("--task", help="task id; repeat for several")],
    roster: Annotated[Path, typer.Option("--roster", help="CSV with id,name[,variant]")],
    out: Annotated[Path, typer.Option("--out", help="folder to write into")],
    seed: Annotated[int, typer.Option("--seed", help="seed of the variant assignment")] = 0,
) -> None:
    """Write sheets, answer templates, the answer key and manifest.json for a roster."""
    from dynagrade.algebra import SolveError
    from dynagrade.generate import generate as run

    try:
        manifest = run(task, roster, out, seed=seed)
    except (ValueError, SolveError) as exc:
        raise _fail(str(exc)) from exc
    typer.echo(f"{len(manifest.students)} sheets, {len(manifest.keys)} distinct variants -> {out}")
    typer.echo(f"manifest: {out / 'manifest.json'}; answer key: {out / 'key.html'}")


@app.command()
def grade(
    path: Annotated[Path, typer.Argument(help="an answer file, or a folder of them")],
    manifest: Annotated[Path, typer.Option("--manifest", help="manifest.json from generate")],
    out: Annotated[Path | None, typer.Option("--out", help="results folder (for a folder)")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print the grade as JSON")] = False,
) -> None:
    """Grade one answer file, or a folder of them into a gradebook."""
    from dynagrade.batch import grade_file, grade_folder
    from dynagrade.manifest import load_manifest

    try:
        m = load_manifest(manifest)
    except ValueError as exc:
        raise _fail(str(exc)) from exc
    if path.is_dir():
        if out is None:
            raise _fail("grading a folder needs --out RESULTS")
        try:
            result = grade_folder(path, m, out, progress=sys.stderr.isatty())
        except ValueError as exc:
            raise _fail(str(exc)) from exc
        counts = ", ".join(f"{k}: {v}" for k, v in sorted(result.counts.items()))
        typer.echo(f"{len(result.rows)} rows ({counts})")
        typer.echo(f"gradebook: {out / 'gradebook.csv'}; feedback: {out / 'feedback'}; "
                   f"summary: {out / 'summary.md'}")  # fmt: skip
        return
    if not path.exists():
        raise _fail(f"{path}: no such file or folder")
    g = grade_file(path, m)
    if as_json:
        typer.echo(json.dumps(g.model_dump(mode="json"), indent=2, ensure_ascii=False))
    else:
        typer.echo(f"{g.file}: {g.status}  {g.score:g}/{g.max_score:g}  {g.reason}".rstrip())
        for v in g.verdicts:
            hint = f"  [{v.mistake}]" if v.mistake else ""
            typer.echo(f"  {v.name}: {v.status} - {v.message}{hint}")
    if g.status == "rejected":
        raise typer.Exit(1)


@app.command()
def check(
    task: Annotated[str | None, typer.Argument(help="only this task")] = None,
    file: Annotated[Path | None, typer.Option("--file", help="check one variant file")] = None,
    verbose: Annotated[
        bool, typer.Option("-v", "--verbose", help="show passed checks too")
    ] = False,
) -> None:
    """Validate every variant: schema, well-posedness, agreement of methods, every given matters."""
    from dynagrade.algebra import SolveError
    from dynagrade.tasks.registry import get_task, task_of_file
    from dynagrade.tasks.registry import tasks as registered

    jobs: list[tuple[TaskType, str, Path | None]] = []
    try:
        if file is not None:
            jobs.append((task_of_file(file), file.name, file))
        else:
            for t in [get_task(task)] if task else registered().values():
                jobs.extend((t, v, None) for v in t.variant_ids())
    except ValueError as exc:
        raise _fail(str(exc)) from exc
    failed = 0
    for t, label, path in jobs:
        try:
            results = t.check(t.load_file(path) if path else t.load(label))
        except (ValueError, SolveError) as exc:
            failed += 1
            typer.echo(f"FAIL {t.id} {label}: {exc}")
            continue
        bad = [r for r in results if not r.ok]
        failed += bool(bad)
        typer.echo(
            f"{'FAIL' if bad else 'ok  '} {t.id} {label}: {len(results) - len(bad)}/{len(results)} checks"
        )
        for r in results if verbose else bad:
            typer.echo(f"       {'ok  ' if r.ok else 'FAIL'} {r.name}: {r.message}")
    typer.echo(f"{len(jobs) - failed}/{len(jobs)} variants pass")
    if failed:
        raise typer.Exit(1)


@app.command()
def demo(
    out: Annotated[Path, typer.Option("--out", help="folder for the demo class")] = Path(
        "demo-out"
    ),
) -> None:
    """Run the main job on the bundled example class: generate, fake submissions, grade."""
    from dynagrade.demo import run_demo

    try:
        report = run_demo(out, echo=typer.echo)
    except ValueError as exc:
        raise _fail(str(exc)) from exc
    typer.echo(report)


@app.command()
def gallery(
    out: Annotated[Path, typer.Option("--out", help="directory for gallery.html")] = Path(
        "gallery"
    ),
    task: Annotated[
        list[str] | None, typer.Option("--task", help="only this task (repeat)")
    ] = None,
    variant: Annotated[
        list[str] | None, typer.Option("--variant", help="only this variant of each task (repeat)")
    ] = None,
) -> None:
    """Write one HTML page with the figure of every bundled variant, for review by eye."""
    from dynagrade.gallery import write_gallery
    from dynagrade.tasks.registry import tasks as registered

    selection = dict.fromkeys(task or registered(), variant or None)
    try:
        path, sections = write_gallery(out, selection, progress=lambda s: typer.echo(s, err=True))
    except ValueError as exc:
        raise _fail(str(exc)) from exc
    failed = [e for s in sections for e in s.entries if e.error]
    for e in failed:
        typer.echo(f"error: task {e.task} variant {e.variant}: {e.error}", err=True)
    shown = sum(len(s.entries) for s in sections) - len(failed)
    typer.echo(f"wrote {path} ({shown} figures, {len(failed)} failed)")
    if failed:
        raise typer.Exit(1)


def main() -> None:
    """Entry point of the console script."""
    app()


if __name__ == "__main__":
    main()
