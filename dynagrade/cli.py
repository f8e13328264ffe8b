"""The ``dynagrade`` command: a thin typer layer over the library.

Exit codes: 0 success; 1 a check or a grade found problems the user must look at; 2 bad input
(a clear message names the file and the field).

Conventions: ``-h``/``--help`` and ``--version`` everywhere; flags take no value; a value option
shows what it takes (``--out DIR``); a usage line writes required arguments bare and optional
ones in brackets (``PATH``, ``[TASK]``); every help page ends with examples; an option that does
not apply to what was asked is an error, never silently ignored.  Answers come through the
on-disk cache (:mod:`dynagrade.cache`; ``dynagrade --no-cache ...`` bypasses it), and the
import stays light (sympy, scipy, pint only when something must be computed).
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from typer.core import TyperArgument, TyperCommand, TyperGroup

from dynagrade.launch import SOLVE_JSON, SOLVE_TEXT

if TYPE_CHECKING:
    from collections.abc import Callable

    from dynagrade.models import AnswerKey
    from dynagrade.tasks.registry import CachedTask


class _FlagHelp:
    """``-h/--help`` is a flag: its help line shows no value placeholder."""

    def get_help_option(self, ctx: Any) -> Any:
        option = super().get_help_option(ctx)  # type: ignore[misc]
        if option is not None:
            option.metavar = ""
        return option


class Group(_FlagHelp, TyperGroup):
    """The ``dynagrade`` group."""


class Command(_FlagHelp, TyperCommand):
    """A command whose usage line reads ``dynagrade grade [OPTIONS] PATH`` (required bare)."""

    def collect_usage_pieces(self, ctx: Any) -> list[str]:
        pieces = [self.options_metavar] if self.options_metavar else []
        for param in self.get_params(ctx):
            if isinstance(param, TyperArgument):
                name = param.metavar or (param.name or "").upper()
                pieces.append(name if param.required else f"[{name}]")
        return pieces


class App(typer.Typer):
    """A typer app whose every command is a :class:`Command`."""

    def command(self, *args: Any, cls: Any = None, **kwargs: Any) -> Any:  # type: ignore[override]
        return super().command(*args, cls=cls or Command, **kwargs)


app = App(
    cls=Group,
    add_completion=False,
    no_args_is_help=True,
    context_settings={"help_option_names": ["-h", "--help"]},
    epilog="Examples:  dynagrade tasks  ·  dynagrade solve 8.1 4  ·  dynagrade demo --out demo-out",
)

FLAG = {"metavar": ""}
"""Option settings of a flag: it takes no value, so its help shows none."""

# The arguments that name one variant, shared by `solve` and `figure`.
TaskArgument = Annotated[
    str | None, typer.Argument(metavar="TASK", help="task, e.g. 8.1", show_default=False)
]
VariantArgument = Annotated[
    str | None,
    typer.Argument(metavar="VARIANT", help="variant, e.g. 4 or example", show_default=False),
]
VariantFileOption = Annotated[
    Path | None,
    typer.Option(
        "--file", metavar="FILE", help="a variant file of your own (instead of TASK VARIANT)"
    ),
]


def _examples(*lines: str) -> str:
    """Return a help epilog listing example command lines, one per line."""
    return "Examples:\n" + "\n".join(f"  {line}" for line in lines)


def _fail(message: str, code: int = 2) -> typer.Exit:
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(code)


def _version(value: bool) -> None:
    if value:
        from dynagrade import __version__

        typer.echo(f"dynagrade {__version__}")
        raise typer.Exit()


@app.callback()
def options(
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_version, is_eager=True, help="print the version and exit", **FLAG
        ),
    ] = False,
    no_cache: Annotated[
        bool,
        typer.Option(
            "--no-cache",
            help="compute everything afresh: neither read nor write the key cache",
            **FLAG,
        ),
    ] = False,
) -> None:
    """Auto-grading homework engine for Dolgov's Theoretical Mechanics, section 8.

    Answer keys, figures and check results are cached in the user's cache folder
    (DYNAGRADE_CACHE=DIR overrides it, DYNAGRADE_CACHE=off or --no-cache bypasses it).
    """
    if no_cache:
        from dynagrade import cache

        cache.configure(enabled=False)


def _variant_file(
    task: str | None, variant: str | None, file: Path | None
) -> tuple[CachedTask, Path]:
    """Return the task and the variant file that TASK VARIANT or --file name."""
    from dynagrade.tasks.registry import get_task, task_of_file

    if file is not None:
        if task is not None or variant is not None:
            raise ValueError("give either TASK VARIANT or --file FILE, not both")
        if not file.is_file():
            raise ValueError(f"{file}: no such variant file")
        return task_of_file(file), file
    if task is None or variant is None:
        raise ValueError("give TASK and VARIANT (e.g. 8.1 4) or --file my_variant.yaml")
    t = get_task(task)
    return t, t.path(variant)


def key_text(key: AnswerKey) -> str:
    """Return the answer key as ``solve`` prints it (6 significant figures, then the steps)."""
    from dynagrade.expr import round_decimals

    def six(v: float) -> str:
        return f"{v:.6g}"

    lines = [f"task {key.task}, variant {key.variant}  (method: {key.method})"]
    for a in key.answers.values():
        if a.kind == "quantity":
            lines.append(f"  {a.label} = {a.value:.6g} {a.unit}".rstrip())
        elif a.kind == "equations":
            lines.append(f"  {a.label}:")
            lines.extend(f"    {equation}" for equation in a.equations)
        else:
            units = (f"t in s, result in {a.unit}" if a.variable == "t"
                     else f"{a.variable} and the result in {a.unit}")  # fmt: skip
            # to 6 figures, as the numbers above it (--json prints every digit)
            lines.append(f"  {a.label} = {round_decimals(a.expr, six)}   ({units})")
    lines.extend(f"    {step.text}" for step in key.steps)
    return "\n".join(lines)


def key_json_text(key: AnswerKey) -> str:
    """Return the answer key as ``solve --json`` prints it (schema: :mod:`dynagrade.keyjson`)."""
    import json

    from dynagrade.keyjson import key_json

    return json.dumps(key_json(key), indent=2, ensure_ascii=False, allow_nan=False)


def id_ranges(ids: list[str]) -> str:
    """Return variant ids as ``1-30, example``: runs of consecutive numbers joined by a dash."""
    numbers = sorted(int(i) for i in ids if i.isdigit())
    runs: list[str] = []
    start = prev = None
    for n in [*numbers, None]:
        if n is not None and prev is not None and n == prev + 1:
            prev = n
            continue
        if start is not None:
            runs.append(str(start) if start == prev else f"{start}-{prev}")
        start = prev = n
    return ", ".join(runs + [i for i in ids if not i.isdigit()])


@contextmanager
def _progress(total: int, what: str) -> Iterator[Callable[[], None]]:
    """Show a progress bar on stderr (a terminal only); yield the function that advances it."""
    if not sys.stderr.isatty() or total <= 1:
        yield lambda: None
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

    with Progress(
        "[progress.description]{task.description}", BarColumn(), MofNCompleteColumn(),
        TimeElapsedColumn(), console=Console(stderr=True), transient=True,
    ) as bar:  # fmt: skip
        task_id = bar.add_task(what, total=total)
        yield lambda: bar.advance(task_id)


@app.command(epilog=_examples("dynagrade tasks"))
def tasks() -> None:
    """List the tasks and their variants."""
    from dynagrade.tasks.registry import tasks as registered

    for task in registered().values():
        ids = task.variant_ids()
        typer.echo(f"{task.id}  {task.title}")
        typer.echo(f"     variants: {id_ranges(ids)}")


@app.command(epilog=_examples(
    "dynagrade solve 8.1 4", "dynagrade solve 8.6 example --json",
    "dynagrade solve --file my_variant.yaml"))  # fmt: skip
def solve(
    task: TaskArgument = None,
    variant: VariantArgument = None,
    file: VariantFileOption = None,
    as_json: Annotated[
        bool, typer.Option("--json", help="print JSON (the schema is in the README)", **FLAG)
    ] = False,
) -> None:
    """Print the answer key of one variant (from the cache when it holds it)."""
    try:
        t, path = _variant_file(task, variant, file)
        if as_json:
            text = t.text(SOLVE_JSON, path, lambda: key_json_text(t.key_file(path)))
        else:
            text = t.text(SOLVE_TEXT, path, lambda: key_text(t.key_file(path)))
    except ValueError as exc:
        raise _fail(str(exc)) from exc
    typer.echo(text)


@app.command(epilog=_examples(
    "dynagrade figure 8.1 4", "dynagrade figure 8.6 example -o fig.svg",
    "dynagrade figure --file my_variant.yaml -o mine.svg"))  # fmt: skip
def figure(
    task: TaskArgument = None,
    variant: VariantArgument = None,
    file: VariantFileOption = None,
    output: Annotated[
        Path, typer.Option("-o", "--output", metavar="SVG", help="SVG file to write")
    ] = Path("figure.svg"),
) -> None:
    """Draw the scene of one variant as SVG."""
    from dynagrade.manifest import write_atomic

    try:
        t, path = _variant_file(task, variant, file)
        write_atomic(output, t.figure_file(path))
    except ValueError as exc:
        raise _fail(str(exc)) from exc
    typer.echo(f"wrote {output}")


@app.command(epilog=_examples(
    "dynagrade generate --task 8.1 --roster roster.csv --out class/",
    "dynagrade generate --task 8.1 --task 8.4 --roster roster.csv --out class/ --seed 7",
    "dynagrade generate --task 8.4 --roster roster.csv --out class/ --fresh"))  # fmt: skip
def generate(
    task: Annotated[
        list[str], typer.Option("--task", metavar="TASK", help="task id; repeat for several")
    ],
    roster: Annotated[
        Path, typer.Option("--roster", metavar="CSV", help="CSV with id,name[,variant][,email]")
    ],
    out: Annotated[
        Path, typer.Option("--out", metavar="DIR", help="class folder to write into (or add to)")
    ],
    seed: Annotated[
        int, typer.Option("--seed", metavar="N", help="seed of the variant assignment")
    ] = 0,
    force: Annotated[
        bool,
        typer.Option(
            "--force", help="allow changing variants or the seed already handed out", **FLAG
        ),
    ] = False,
    fresh: Annotated[
        bool,
        typer.Option(
            "--fresh",
            help="give every student a checked data set of their own, drawn from their "
            "variant's row (variants/8.x/fresh.yaml)",
            **FLAG,
        ),
    ] = False,
) -> None:
    """Write sheets, answer templates, the answer key and manifest.json; add tasks to a class.

    Keys not in the cache yet are built first, on every core; with --fresh the students' data
    sets are drawn and checked on every core.
    """
    from dynagrade.algebra import SolveError
    from dynagrade.generate import generate as run
    from dynagrade.generate import read_roster
    from dynagrade.tasks.registry import workers

    try:
        if not fresh:
            _prebuild(task, roster, seed)
        total = len(read_roster(roster)) * len(task) if fresh else 0
        with _progress(total, "drawing fresh data") as advance:
            manifest = run(task, roster, out, seed=seed, force=force, fresh=fresh,
                           processes=workers(), advance=advance)  # fmt: skip
    except (ValueError, SolveError) as exc:
        raise _fail(str(exc)) from exc
    typer.echo(
        f"tasks {', '.join(manifest.tasks)}: {len(manifest.students)} sheets, "
        f"{len(manifest.keys)} distinct variants -> {out}"
    )
    typer.echo(f"manifest: {out / 'manifest.json'}; answer key: {out / 'key.html'}")


def _prebuild(task_ids: list[str], roster: Path, seed: int) -> None:
    """Build the keys and sheet data the roster's variants need, in parallel, before generating."""
    from dynagrade import cache
    from dynagrade.generate import assign, read_roster
    from dynagrade.tasks.registry import Job, get_task, prebuild, workers

    if not cache.enabled():
        return
    students = read_roster(roster)
    jobs: dict[Path, Job] = {}
    for task_id in task_ids:
        t = get_task(task_id)
        every = t.variant_ids()
        chosen = assign(students, [v for v in every if v != "example"], seed, allowed=every)
        jobs |= {t.path(v): Job(t.id, v, t.path(v)) for v in chosen}
    with _progress(len(jobs), "building keys") as advance:
        prebuild(list(jobs.values()), processes=workers(), advance=advance)


@app.command(epilog=_examples(
    "dynagrade grade answers/s01.yaml --manifest class/manifest.json",
    "dynagrade grade answers/s01.yaml --manifest class/manifest.json --json",
    "dynagrade grade answers/ --manifest class/manifest.json --out results/"))  # fmt: skip
def grade(
    path: Annotated[
        Path, typer.Argument(metavar="PATH", help="an answer file, or a folder of them")
    ],
    manifest: Annotated[
        Path, typer.Option("--manifest", metavar="JSON", help="manifest.json from generate")
    ],
    out: Annotated[
        Path | None,
        typer.Option(
            "--out", metavar="DIR", help="results folder: needed for a folder, refused for a file"
        ),
    ] = None,
    as_json: Annotated[
        bool,
        typer.Option("--json", help="print the grade of a file as JSON (not for a folder)", **FLAG),
    ] = False,
    excel: Annotated[
        bool,
        typer.Option(
            "--excel", help="gradebooks for Excel: UTF-8 with BOM, ';', decimal comma", **FLAG
        ),
    ] = False,
) -> None:
    """Grade one answer file, or a folder of them (any layout) into gradebooks and a report."""
    import json

    from dynagrade.batch import grade_file_tasks, grade_folder
    from dynagrade.manifest import load_manifest

    if not path.exists():
        raise _fail(f"{path}: no such file or folder")
    if path.is_dir() and out is None:
        raise _fail(f"{path} is a folder: grading a folder needs --out RESULTS")
    if path.is_dir() and as_json:
        raise _fail(f"{path} is a folder: --json prints one file's grade; "
                    "a folder's grades are written to --out as grades.json")  # fmt: skip
    if not path.is_dir() and out is not None:
        raise _fail(f"{path} is a file: --out is for a folder; a file's grade is printed "
                    "(add --json for JSON)")  # fmt: skip
    try:
        m = load_manifest(manifest)
    except ValueError as exc:
        raise _fail(str(exc)) from exc
    if path.is_dir():
        assert out is not None
        try:
            result = grade_folder(path, m, out, progress=sys.stderr.isatty(), excel=excel)
        except ValueError as exc:
            raise _fail(str(exc)) from exc
        counts = ", ".join(f"{k}: {v}" for k, v in sorted(result.counts.items()))
        typer.echo(f"{len(result.rows)} rows ({counts})")
        typer.echo(f"gradebook: {out / 'gradebook.csv'} (per task: gradebook-<task>.csv; "
                   f"Moodle: moodle.csv); feedback: {out / 'feedback'}")  # fmt: skip
        typer.echo(f"report: {out / 'report.html'}; summary: {out / 'summary.md'}")
        return
    grades = grade_file_tasks(path, m)
    if as_json:
        records = [g.model_dump(mode="json") for g in grades]
        typer.echo(json.dumps(records[0] if len(records) == 1 else records, indent=2,
                              ensure_ascii=False))  # fmt: skip
    else:
        for g in grades:
            typer.echo(f"{g.file}: {g.status}  {g.score:g}/{g.max_score:g}  {g.reason}".rstrip())
            for v in g.verdicts:
                hint = f"  [{v.mistake}]" if v.mistake else ""
                typer.echo(f"  {v.name}: {v.status} - {v.message}{hint}")
    if any(g.status == "rejected" for g in grades):
        raise typer.Exit(1)


@app.command(epilog=_examples(
    "dynagrade check", "dynagrade check 8.3 -j 1", "dynagrade check --file my_variant.yaml -v",
    "dynagrade --no-cache check 8.1"))  # fmt: skip
def check(
    task: Annotated[
        str | None, typer.Argument(metavar="TASK", help="only this task", show_default=False)
    ] = None,
    file: Annotated[
        Path | None, typer.Option("--file", metavar="FILE", help="check one variant file")
    ] = None,
    verbose: Annotated[
        bool, typer.Option("-v", "--verbose", help="show passed checks too", **FLAG)
    ] = False,
    jobs: Annotated[
        int | None,
        typer.Option(
            "-j",
            "--jobs",
            metavar="N",
            help="processes to use (default: every core)",
            show_default=False,
        ),
    ] = None,
) -> None:
    """Validate every variant: schema, well-posedness, agreement of methods, every given matters.

    Variants are checked in parallel (a progress bar shows on a terminal); results of unchanged
    variants come from the cache.
    """
    from dynagrade.tasks.registry import Job, jobs_of, run_checks, task_of_file, workers

    try:
        if file is not None:
            if task is not None:
                raise ValueError("give either TASK or --file FILE, not both")
            if not file.is_file():
                raise ValueError(f"{file}: no such variant file")
            todo = [Job(task_of_file(file).id, file.name, file)]
        else:
            todo = jobs_of(task)
        processes = workers(jobs)
    except ValueError as exc:
        raise _fail(str(exc)) from exc
    failed = 0
    with _progress(len(todo), "checking") as advance:
        for job, results in run_checks(todo, processes, advance):
            if isinstance(results, str):
                failed += 1
                typer.echo(f"FAIL {job.task} {job.label}: {results}")
                continue
            bad = [r for r in results if not r.ok]
            failed += bool(bad)
            typer.echo(f"{'FAIL' if bad else 'ok  '} {job.task} {job.label}: "
                       f"{len(results) - len(bad)}/{len(results)} checks")  # fmt: skip
            for r in results if verbose else bad:
                typer.echo(f"       {'ok  ' if r.ok else 'FAIL'} {r.name}: {r.message}")
    typer.echo(f"{len(todo) - failed}/{len(todo)} variants pass")
    if failed:
        raise typer.Exit(1)


@app.command(epilog=_examples("dynagrade new --task 8.4 --from 7 -o my.yaml"))
def new(
    task: Annotated[str, typer.Option("--task", metavar="TASK", help="task id, e.g. 8.4")],
    source: Annotated[
        str, typer.Option("--from", metavar="VARIANT", help="bundled variant to start from, e.g. 7")
    ],
    output: Annotated[
        Path, typer.Option("-o", "--output", metavar="FILE", help="variant file to write")
    ],
    variant: Annotated[
        str | None,
        typer.Option("--variant", metavar="ID", help="id of the new variant (default: file stem)"),
    ] = None,
) -> None:
    """Write a starting copy of a bundled variant (and its table row beside it) to edit."""
    from dynagrade.authoring import new_variant

    try:
        written = new_variant(task, source, output, variant)
    except ValueError as exc:
        raise _fail(str(exc)) from exc
    for path in written:
        typer.echo(f"wrote {path}")
    typer.echo(f"next: edit them, then dynagrade check --file {output} -v")


@app.command(epilog=_examples("dynagrade demo", "dynagrade demo --out /tmp/demo"))
def demo(
    out: Annotated[
        Path, typer.Option("--out", metavar="DIR", help="folder for the demo class")
    ] = Path("demo-out"),
) -> None:
    """Run the main job on the bundled example class: generate, fake submissions, grade."""
    from dynagrade.demo import run_demo

    try:
        report = run_demo(out, echo=typer.echo)
    except ValueError as exc:
        raise _fail(str(exc)) from exc
    typer.echo(report)


@app.command(epilog=_examples(
    "dynagrade gallery --out gallery/",
    "dynagrade gallery --out gallery/ --task 8.2 --variant 5 --variant example"))  # fmt: skip
def gallery(
    out: Annotated[
        Path, typer.Option("--out", metavar="DIR", help="directory for gallery.html")
    ] = Path("gallery"),
    task: Annotated[
        list[str] | None, typer.Option("--task", metavar="TASK", help="only this task (repeat)")
    ] = None,
    variant: Annotated[
        list[str] | None,
        typer.Option(
            "--variant", metavar="VARIANT", help="only this variant of each task (repeat)"
        ),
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
    """Run the typer app (the console script is :func:`dynagrade.launch.main`)."""
    app()


if __name__ == "__main__":
    main()
