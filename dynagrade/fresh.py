"""Fresh data per student: a variant's table row with its numbers changed, kept only if checked.

A fresh data set is the book row of a student's variant with the numbers that
``variants/8.x/fresh.yaml`` lets vary drawn within the stated spread and rounded to the stated
step (a multiple of m or G as the table writes it, ``"5/2"``; a length in whole cm; an angle in
whole 5°; a coefficient to 0.05).  It is *materialised* as a folder holding the variant file, a
``table.yaml`` whose only row is the changed one, and the task's other shared files, so that the
solvers, the figure, the sheet, the checks and the cache read it exactly as they read a bundled
variant (the row comes from the table beside the variant file).  8.1 keeps its numbers in the
variant file (``given``); its fresh file is the variant file with those changed.

A candidate is kept only if every check of the task passes on it (``CachedTask.check_file``) and
no earlier student of the class got the same numbers; the refusals are counted by reason.

Determinism: student ``s`` of task ``t`` draws from ``random.Random`` seeded by SHA-256 of
(manifest seed, task, student id), one draw per varied cell per candidate in the rules' order, so
the same roster and seed give the same data and adding a student changes no one else's.
"""

from __future__ import annotations

import hashlib
import itertools
import random
import shutil
import tempfile
from collections import Counter
from collections.abc import Iterator, Mapping
from fractions import Fraction
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import Field, field_validator, model_validator

from dynagrade.manifest import FreshData, write_atomic
from dynagrade.models import Record

RULES = "fresh.yaml"
_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml where built: tables are long
SHARED = ("task.yaml", "table.yaml", "schemes.yaml")
Kind = Literal["multiple", "length", "angle", "coefficient", "force", "moment", "stiffness",
               "mass", "speed", "time"]  # fmt: skip


class Rule(Record):
    """How one table column varies: ``spread`` relative (0.2 = ±20 %), then rounded.

    Give one of ``step`` and ``figures``.  ``step`` is a number or a fraction as text (``"5"``,
    ``"0.05"``, ``"1/2"``) in the column's unit; for a ``multiple`` (of m or G) it is in units
    of the book value's denominator, so ``"1/2"`` varies ``"4"`` by halves and ``"1/20"`` by
    fortieths.  ``figures`` rounds to that many significant figures (forces of 50 N to 5000 N).
    ``quoted``: phrases (``"R = "``) whose presence in the variant's title, picture or
    assumptions means that sheet text quotes the column's value, so the cell is held there.
    """

    kind: Kind
    spread: float = Field(gt=0, le=0.5)
    step: str | None = None
    figures: int | None = Field(default=None, ge=1, le=4)
    quoted: tuple[str, ...] = ()

    @field_validator("step")
    @classmethod
    def _positive_step(cls, step: str | None) -> str | None:
        if step is None:
            return None
        try:
            value = Fraction(step)
        except (ValueError, ZeroDivisionError):
            raise ValueError(
                f"expected a number or a fraction such as 0.05 or 1/2, got {step!r}"
            ) from None
        if value <= 0:
            raise ValueError(f"expected a positive step, got {step!r}")
        return step

    @model_validator(mode="after")
    def _one_rounding(self) -> Rule:
        if (self.step is None) == (self.figures is None):
            raise ValueError("give exactly one of step and figures")
        return self

    def rounding(self, book: Fraction) -> Fraction:
        """Return the step of a cell whose book value is ``book``."""
        if self.step is not None:
            step = Fraction(self.step)
            return step / book.denominator if self.kind == "multiple" else step
        figures = self.figures or 1
        return Fraction(10) ** (len(str(int(abs(book)))) - figures) if book >= 1 else Fraction(
            1, 10 ** (figures + _leading_zeros(book))
        )  # fmt: skip


class Rules(Record):
    """A task's ``fresh.yaml``: every column of its rows either varies or stays, with why.

    ``hold``: per variant, varied columns it keeps as printed, with why (its sheet text
    reasons with the book's numbers: "pulled harder: 2mg on 2m + 2m + m").
    """

    task: str
    tries: int = Field(ge=1, le=10_000)
    vary: dict[str, Rule]
    fixed: dict[str, str]
    hold: dict[str, dict[str, str]]

    @model_validator(mode="after")
    def _disjoint(self) -> Rules:
        both = sorted(set(self.vary) & set(self.fixed))
        if both:
            raise ValueError(f"columns both varied and fixed: {', '.join(both)}")
        for variant, columns in self.hold.items():
            unknown = sorted(set(columns) - set(self.vary))
            if unknown:
                raise ValueError(f"hold.{variant}: not varied columns: {', '.join(unknown)}")
        return self


def rules_path(task_id: str) -> Path:
    """Return the bundled ``fresh.yaml`` of a task."""
    from dynagrade.resources import variants_dir

    return variants_dir(task_id) / RULES


def load_rules(path: Path, task_id: str) -> Rules:
    """Read and validate a task's rules; an error names the file, the line and the key."""
    from dynagrade.yamlfile import load

    rules = load(path, Rules)
    if rules.task != task_id:
        raise ValueError(f"{path}: task: expected {task_id!r}, got {rules.task!r}")
    return rules


# --------------------------------------------------------------------------- the book row


def book_row(task_dir: Path, variant_file: Path) -> tuple[dict[str, Any], str]:
    """Return a variant's row as the files write it, and where it is (``table`` or ``given``)."""
    variant = yaml.load(variant_file.read_text(encoding="utf-8"), Loader=_Loader)
    table = task_dir / "table.yaml"
    if not table.is_file():
        return dict(variant["given"]), "given"
    rows = yaml.load(table.read_text(encoding="utf-8"), Loader=_Loader)["rows"]
    vid = str(variant["variant"])
    for row in rows:
        if str(row["variant"]) == vid:
            return dict(row), "table"
    raise ValueError(f"{table}: no row for variant {vid!r} of {variant_file}")


def unknown_columns(rules: Rules, row: Mapping[str, Any]) -> list[str]:
    """Return the row's columns the rules neither vary nor fix."""
    return [c for c in row if c not in rules.vary and c not in rules.fixed]


def _number(cell: Any, where: str) -> tuple[Fraction, str] | None:
    """Split a cell into its number and unit (``"9.8 m"``), or None if it is not a number."""
    if isinstance(cell, bool) or cell is None:
        return None
    if isinstance(cell, int | float):
        return Fraction(str(cell)), ""
    text = str(cell).strip()
    number, _, unit = text.partition(" ") if where == "given" else (text, "", "")
    try:
        return Fraction(number), unit
    except (ValueError, ZeroDivisionError):
        return None  # an expression (30*sqrt(2)) or a symbol (f, x0): held as printed


def _leading_zeros(value: Fraction) -> int:
    """Return how many zeros follow the decimal point of a value below 1 (0.05 -> 1)."""
    zeros = 0
    while value * 10 ** (zeros + 1) < 1:
        zeros += 1
    return zeros


def _decimals(text: str) -> int:
    return len(text.split(".", 1)[1]) if "." in text else 0


def _write(value: Fraction, book: Any, step: Fraction, unit: str, kind: str) -> Any:
    """Write a value as the table writes the book's: an int, a decimal, or (a multiple of m or
    G written without a point) a fraction string such as ``"5/2"``."""
    if isinstance(book, int) and not isinstance(book, bool) and value.denominator == 1:
        return int(value)
    number = str(book).split(" ", 1)[0]
    if kind == "multiple" and "." not in number:
        text = str(value)
    else:
        exact = next(d for d in range(12) if (value * 10**d).denominator == 1)
        digits = max(_decimals(number), exact)  # the book's places, more only where needed
        text = f"{float(value):.{digits}f}"
    return f"{text} {unit}" if unit else text


def variable_cells(
    rules: Rules, row: Mapping[str, Any], where: str, texts: str, variant: str = ""
) -> tuple[list[tuple[str, str | None, Rule]], dict[str, str]]:
    """Return the cells that vary here (column, key in a mapping cell, rule) and why the others
    of the varied columns are held (null, zero, not a number, quoted by the sheet text)."""
    cells: list[tuple[str, str | None, Rule]] = []
    held: dict[str, str] = {}
    for column, rule in rules.vary.items():
        cell = row.get(column)
        items = sorted(cell.items()) if isinstance(cell, dict) else [(None, cell)]
        for key, value in items:
            name = column if key is None else f"{column}.{key}"
            parsed = _number(value, where)
            quoted = [*rule.quoted, *([f"{key} =", f"{key}="] if key is not None else [])]
            if value is None:
                continue
            if column in rules.hold.get(variant, {}):
                held[name] = rules.hold[variant][column]
            elif any(q in texts for q in quoted):
                held[name] = "quoted by the sheet's text"
            elif parsed is None:
                held[name] = "not a number"
            elif parsed[0] == 0:
                held[name] = "zero: an absent force, friction or initial value stays absent"
            else:
                cells.append((column, key, rule))
    return cells, held


def candidates(
    row: Mapping[str, Any],
    cells: list[tuple[str, str | None, Rule]],
    where: str,
    rng: random.Random,
) -> Iterator[dict[str, Any]]:
    """Yield changed rows forever: each draws one number per varied cell, in order."""
    while True:
        new = {k: (dict(v) if isinstance(v, dict) else v) for k, v in row.items()}
        for column, key, rule in cells:
            book = row[column] if key is None else row[column][key]
            value, unit = _number(book, where)  # type: ignore[misc]
            step = rule.rounding(value)
            drawn = value * Fraction(1 + rng.uniform(-rule.spread, rule.spread))
            rounded = max(step, round(drawn / step) * step)
            cell = _write(rounded, book, step, unit, rule.kind)
            if key is None:
                new[column] = cell
            else:
                new[column][key] = cell
        yield new


def written_cells(
    cells: list[tuple[str, str | None, Rule]], new: Mapping[str, Any]
) -> dict[str, str]:
    """Return the varied cells of a row as written, by name (``G1``, ``dimensions.OA``)."""
    out = {}
    for column, key, _ in cells:
        value = new[column] if key is None else new[column][key]
        out[column if key is None else f"{column}.{key}"] = str(value)
    return out


def stream_seed(seed: int, task_id: str, student_id: str) -> int:
    """Return the seed of one student's candidates of one task (stable across runs and Pythons)."""
    digest = hashlib.sha256(f"dynagrade-fresh\0{seed}\0{task_id}\0{student_id}".encode()).digest()
    return int.from_bytes(digest[:8], "big")


def data_digest(task_id: str, variant: str, row: Mapping[str, Any]) -> str:
    """Return the digest of a data set: the task, the variant and the row as written."""
    text = yaml.safe_dump(dict(row), sort_keys=True, allow_unicode=True)
    return hashlib.sha256(f"{task_id}\0{variant}\0{text}".encode()).hexdigest()[:12]


# --------------------------------------------------------------------------- materialising


def materialise(task_dir: Path, variant_file: Path, row: Mapping[str, Any], where: str,
                folder: Path) -> Path:  # fmt: skip
    """Write a data set as a folder the solvers read like a bundled variant; return its file."""
    folder.mkdir(parents=True, exist_ok=True)
    for name in SHARED:
        if (task_dir / name).is_file() and name != "table.yaml":
            shutil.copyfile(task_dir / name, folder / name)
    text = variant_file.read_text(encoding="utf-8")
    if where == "given":
        data = yaml.safe_load(text)
        data["given"] = dict(row)
        text = (
            "# A fresh data set (dynagrade generate --fresh) of this variant.\n"
            + yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=100)
        )
    else:
        table = yaml.load((task_dir / "table.yaml").read_text(encoding="utf-8"), Loader=_Loader)
        table["rows"] = [dict(row)]
        write_atomic(folder / "table.yaml",
                     "# A fresh data set (dynagrade generate --fresh): the one row of this "
                     "variant, its numbers changed.\n"
                     + yaml.safe_dump(table, sort_keys=False, allow_unicode=True, width=100))  # fmt: skip
    target = folder / variant_file.name
    write_atomic(target, text)
    return target


_counter = itertools.count()  # candidate folders are never reused within a process (path caches)


def draw(
    task_id: str, variant: str, student_id: str, safe_id: str, seed: int,
    taken: frozenset[str] = frozenset(), start: int = 0,
) -> tuple[FreshData, dict[str, Any], str]:  # fmt: skip
    """Return a student's fresh data set of a variant (the record, the row, where it lives).

    Candidates ``start``.. of the student's stream are tried in turn; the first that differs
    from the book and from ``taken`` (digests of other students' data) and passes every check
    is kept.  Raise ValueError naming the task, the variant and the refusal counts when the
    row has nothing to vary or no candidate within the rules' ``tries`` passes.
    """
    from dynagrade.tasks.registry import get_task

    task = get_task(task_id)
    rules = load_rules(rules_path(task_id), task_id)
    path = task.path(variant)
    row, where = book_row(Path(task.directory), path)
    unknown = unknown_columns(rules, row)
    if unknown:
        raise ValueError(f"{rules_path(task_id)}: columns of variant {variant} neither "
                         f"varied nor fixed: {', '.join(unknown)}")  # fmt: skip
    cells, held = variable_cells(rules, row, where, _sheet_texts(path), variant)
    if not cells:
        raise ValueError(f"task {task_id}, variant {variant}: nothing to vary "
                         f"(held: {_counts(held) or 'no number in the varied columns'})")  # fmt: skip
    book_digest = data_digest(task_id, variant, row)
    refused: Counter[str] = Counter()
    stream = candidates(row, cells, where, random.Random(stream_seed(seed, task_id, student_id)))
    with tempfile.TemporaryDirectory(prefix="dynagrade-fresh-") as scratch:
        for index, new in enumerate(itertools.islice(stream, start + rules.tries)):
            if index < start:
                continue
            digest = data_digest(task_id, variant, new)
            if digest == book_digest:
                refused["the book's data"] += 1
                continue
            if digest in taken:
                refused["another student's data"] += 1
                continue
            folder = Path(scratch) / str(next(_counter))
            file = materialise(Path(task.directory), path, new, where, folder)
            failed = _failed_checks(task, file)
            if failed:
                refused.update(failed)
                continue
            data = FreshData(
                digest=digest, seed=seed, candidate=index, values=written_cells(cells, new),
                held=held, refused=dict(sorted(refused.items())),
                file=f"{fresh_folder(task_id, safe_id, digest)}/{path.name}",
            )  # fmt: skip
            return data, new, where
    raise ValueError(
        f"task {task_id}, variant {variant}: no fresh data set passed the checks in "
        f"{rules.tries} candidates (student {student_id}); refused: {_counts(refused)}"
    )


HEADROOM = 3
"""A variant joins a fresh class only with this many distinct data sets per student it gets:
the checks refuse some candidates, and two students of a variant never share numbers."""


def capacity(row: Mapping[str, Any], cells: list[tuple[str, str | None, Rule]], where: str) -> int:
    """Return how many distinct rows the candidate stream can give (the book's row included)."""
    count = 1
    for column, key, rule in cells:
        book = row[column] if key is None else row[column][key]
        value, _ = _number(book, where)  # type: ignore[misc]
        step = rule.rounding(value)
        low = max(step, round(value * Fraction(1 - rule.spread) / step) * step)
        high = max(step, round(value * Fraction(1 + rule.spread) / step) * step)
        count *= int((high - low) / step) + 1
    return count


def fresh_variants(task_id: str, students: int = 0) -> list[str]:
    """Return the variants of a task that a fresh class of ``students`` draws from (table order).

    A variant stays out when its row has nothing to vary, or when it has fewer distinct data
    sets than :data:`HEADROOM` times the students it would get (an even share of the class), so
    a large class never runs a variant out of numbers: 8.2 v18, which varies only m3, has three.
    """
    from dynagrade.tasks.registry import get_task

    task = get_task(task_id)
    rules = load_rules(rules_path(task_id), task_id)
    sizes = {}
    for variant in task.variant_ids():
        path = task.path(variant)
        row, where = book_row(Path(task.directory), path)
        cells = variable_cells(rules, row, where, _sheet_texts(path), variant)[0]
        if cells:
            sizes[variant] = capacity(row, cells, where) - 1  # the book's own row is refused
    while sizes:  # dropping a small variant gives the others more students: look again
        share = -(-students // max(1, len([v for v in sizes if v != "example"]))) if students else 0
        small = [v for v, n in sizes.items() if n < HEADROOM * share]
        if not small:
            break
        for variant in small:
            del sizes[variant]
    return list(sizes)


def _failed_checks(task: Any, file: Path) -> list[str]:
    """Return the names of the checks a candidate fails (or why it cannot be checked)."""
    try:
        results = task.check_file(file)
    except ValueError as exc:  # a row the solver refuses (SolveError is a ValueError)
        return [f"cannot be solved: {str(exc).split(': ')[-1][:60]}"]
    except (ArithmeticError, TypeError) as exc:  # a solver defect on these numbers (none is
        # known since 8.1's NaN at beta = 90 deg): refused and counted by its type, never kept
        return [f"checks crashed: {type(exc).__name__}: {str(exc)[:40]}"]
    return [r.name for r in results if not r.ok]


def _sheet_texts(path: Path) -> str:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    parts = [data.get("title"), data.get("picture"), *(data.get("assumptions") or []),
             *(data.get("configuration") or [])]  # fmt: skip
    return " ".join(str(p) for p in parts if p)


def _counts(counts: Mapping[str, Any]) -> str:
    if all(isinstance(v, int) for v in counts.values()):
        return ", ".join(f"{k}: {v}" for k, v in sorted(counts.items()))
    return ", ".join(f"{k} ({v})" for k, v in sorted(counts.items()))


def write_data(
    task_id: str, variant: str, row: Mapping[str, Any], where: str, folder: Path
) -> Path:
    """Materialise a kept data set into the class folder; return its variant file."""
    from dynagrade.tasks.registry import get_task

    task = get_task(task_id)
    return materialise(Path(task.directory), task.path(variant), row, where, folder)


def fresh_folder(task_id: str, safe_id: str, digest: str) -> str:
    """Return a data set's folder inside the class folder (named by its digest: never reused)."""
    return f"data/{task_id}/{safe_id}-{digest[:10]}"


# --------------------------------------------------------------------------- a class


def _init_worker(cache_on: bool) -> None:
    from dynagrade import cache

    cache.configure(enabled=cache_on)


def _draw_job(job: tuple[str, str, str, str, int]) -> tuple[FreshData, dict[str, Any], str] | str:
    """Draw one student's data set in a worker and warm the cache with its key and sheet."""
    task_id, variant, student_id, safe_id, seed = job
    try:
        data, row, where = draw(task_id, variant, student_id, safe_id, seed)
        _warm(task_id, variant, row, where)
    except ValueError as exc:
        return str(exc)
    return data, row, where


def _warm(task_id: str, variant: str, row: Mapping[str, Any], where: str) -> None:
    """Build the key and sheet of a kept data set into the cache (addressed by the files' bytes,
    so the class folder's copy finds them)."""
    from dynagrade import cache
    from dynagrade.tasks.registry import get_task

    if not cache.enabled():
        return
    task = get_task(task_id)
    with tempfile.TemporaryDirectory(prefix="dynagrade-fresh-") as scratch:
        file = write_data(task_id, variant, row, where, Path(scratch) / str(next(_counter)))
        task.key_file(file)
        task.sheet_file(file)


def draw_class(
    jobs: list[tuple[str, str, str, str]],
    seed: int,
    taken: Mapping[tuple[str, str], set[str]],
    processes: int = 1,
    advance: Any = None,
) -> list[tuple[FreshData, dict[str, Any], str]]:
    """Draw the data sets of (task, variant, student id, safe id) jobs, in the jobs' order.

    Students draw in parallel; a data set equal to one an earlier student of the same variant
    holds (``taken``, then the jobs before it) is refused and that student draws on, so the
    result is the one a run in roster order would give.  The first error is raised.
    """
    from dynagrade import cache

    work = [(t, v, s, safe, seed) for t, v, s, safe in jobs]
    if processes <= 1 or len(work) <= 1:
        results = []
        for job in work:
            results.append(_draw_job(job))
            if advance:
                advance()
    else:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(
            min(processes, len(work)), mp_context=multiprocessing.get_context("spawn"),
            initializer=_init_worker, initargs=(cache.enabled(),),
        ) as pool:  # fmt: skip
            futures = [pool.submit(_draw_job, job) for job in work]
            for future in futures:
                future.add_done_callback(lambda _: advance() if advance else None)
            results = [f.result() for f in futures]
    out = []
    seen = {k: set(v) for k, v in taken.items()}
    for (task_id, variant, student_id, safe_id, _), result in zip(work, results, strict=True):
        if isinstance(result, str):
            raise ValueError(result)
        mine = seen.setdefault((task_id, variant), set())
        data, row, where = result
        if data.digest in mine:  # rare: two students of one variant drew the same numbers
            more, row, where = draw(task_id, variant, student_id, safe_id, seed,
                                    frozenset(mine), start=data.candidate + 1)  # fmt: skip
            refused = Counter(data.refused) + Counter(more.refused)
            refused["another student's data"] += 1
            data = more.model_copy(update={"refused": dict(sorted(refused.items()))})
        mine.add(data.digest)
        out.append((data, row, where))
    return out
