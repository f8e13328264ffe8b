"""Generate a class's assignment: a variant per student and task, sheets, templates, key, manifest.

Deterministic: the same roster, tasks and seed give byte-identical files.  Each distinct variant is
solved once per run.  A class folder is a course: running ``generate`` again with another task
adds it and keeps every earlier entry of the manifest, its key and its sheets as they are; what
was handed out (a student's variant of a task, the seed) is never changed without ``force``.
Layout of ``out``::

    manifest.json                 who has which variant of which task, with the answer keys
    key.html, key.md              the instructor's answer key: overview table, then per student
    sheets/<task>/<id>.html|.md   one sheet per student and task
    answers/<task>/<id>.yaml      the answer-file template, pre-filled
    figures/<task>/<variant>.svg  the drawing of each variant used (``<variant>-<digest>.svg``
                                  for a student's own data set)
    data/<task>/<id>-<digest>/    a student's own data set (``--fresh``, :mod:`dynagrade.fresh`):
                                  the variant file and the table.yaml with the changed row
"""

from __future__ import annotations

import csv
import io
import random
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from dynagrade import __version__
from dynagrade.manifest import (
    Assignment,
    Manifest,
    dump_manifest,
    entry_key_id,
    load_manifest,
    write_atomic,
)
from dynagrade.models import AnswerKey, SheetData, UnitPolicy
from dynagrade.tasks.registry import get_task

ROSTER_COLUMNS = ("id", "name")
OPTIONAL_COLUMNS = ("variant", "email")
MANIFEST = "manifest.json"


@dataclass(frozen=True)
class Student:
    """One roster row."""

    id: str
    name: str
    variant: str | None
    email: str | None = None


def read_roster(path: Path) -> list[Student]:
    """Read ``id,name[,variant]`` rows; errors name the file, the line and the field."""
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ValueError(f"{path}: cannot read the roster: {exc.strerror}") from exc
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = raw.decode("cp1251")
    reader = csv.DictReader(io.StringIO(text))
    header = [h.strip() for h in reader.fieldnames or []]
    missing = [c for c in ROSTER_COLUMNS if c not in header]
    unknown = [c for c in header if c not in ROSTER_COLUMNS + OPTIONAL_COLUMNS]
    if missing or unknown:
        raise ValueError(
            f"{path}: header: expected columns id,name (and optionally variant, email), "
            f"got {','.join(header) or 'nothing'}"
        )
    students: list[Student] = []
    seen: set[str] = set()
    for line, row in enumerate(reader, start=2):
        row = {k.strip(): (v or "").strip() for k, v in row.items() if k is not None}
        if not row["id"]:
            raise ValueError(f"{path}: line {line}: field id is empty")
        if row["id"] in seen:
            raise ValueError(f"{path}: line {line}: id {row['id']!r} appears twice")
        seen.add(row["id"])
        students.append(
            Student(
                row["id"], row.get("name", ""), row.get("variant") or None, row.get("email") or None
            )
        )
    if not students:
        raise ValueError(f"{path}: the roster has no students")
    return students


def assign(
    students: list[Student], variants: list[str], seed: int, allowed: list[str] | None = None
) -> list[str]:
    """Give each student a variant: the roster's choice, else a seeded shuffle of the table.

    Every variant is used once before any repeats, so neighbours rarely share one. A roster may
    name any variant in ``allowed`` (the worked example too); the shuffle draws from ``variants``.
    """
    rng = random.Random(seed)
    pool: list[str] = []
    out = []
    for s in students:
        if s.variant is not None:
            if s.variant not in (allowed or variants):
                raise ValueError(f"roster: student {s.id}: variant {s.variant!r} does not exist")
            out.append(s.variant)
            continue
        if not pool:
            pool = variants.copy()
            rng.shuffle(pool)
        out.append(pool.pop())
    return out


def safe_name(student_id: str) -> str:
    """Turn an id into a file name (letters, digits, dot, dash, underscore)."""
    return re.sub(r"[^A-Za-z0-9._-]", "_", student_id) or "_"


def answer_template(data: SheetData, student: Student) -> str:
    """Return the pre-filled answer file of one student's sheet."""
    rows = []
    for row in data.asked:
        unit = "" if row.unit in ("", "—") else f", in {row.unit}"
        what = f"{row.symbol}: {row.meaning}" if row.symbol else row.meaning
        rows.append((row.name, f"{what}{unit}"))
    return template_text(student.id, student.name, data.task, data.variant, rows)


def template_text(
    student_id: str, student_name: str, task: str, variant: str, rows: Sequence[tuple[str, str]]
) -> str:
    """Return an answer file to fill in: ``rows`` are (answer name, comment) in sheet order."""
    lines = [
        f"# dynagrade answer file: task {task}, variant {variant}",
        f"# Student: {student_name}",
        "# Write each answer after its name, as the sheet shows.",
        "# Do not change id, task or variant.",
        f"id: {_yaml_str(student_id)}",
        f"task: {_yaml_str(task)}",
        f"variant: {_yaml_str(variant)}",
        "answers:",
    ]
    lines += [f"  {name}:   # {comment}" for name, comment in rows]
    return "\n".join(lines) + "\n"


def _yaml_str(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


# --------------------------------------------------------------------------- generate


@dataclass(frozen=True)
class _Sheet:
    """What one variant in use needs for sheets and the key (built once per run)."""

    data: SheetData
    key: AnswerKey


def generate(
    task_ids: list[str], roster: Path, out: Path, *, seed: int = 0, force: bool = False,
    fresh: bool = False, processes: int = 1, advance: Callable[[], None] | None = None,
) -> Manifest:  # fmt: skip
    """Write (or add) the assignment of ``task_ids`` for ``roster`` into ``out``; return the manifest.

    ``fresh``: every student of ``task_ids`` gets a data set of their own, drawn from their
    variant's row and checked (:mod:`dynagrade.fresh`, on ``processes`` processes, ``advance``
    called per student); a task of the folder keeps the kind of data it was handed out with.

    With a manifest already in ``out`` its tasks are kept; a task named again keeps its
    students' variants, and students new to the roster get theirs.  Raise ValueError, naming
    every change, when the roster or the seed would change a variant already handed out (or
    the seed itself), unless ``force``; a forced new seed re-draws every task of the folder.
    """
    students = read_roster(roster)
    earlier = _earlier(out)
    for task_id in task_ids:
        get_task(task_id)  # an unknown task fails before anything is written
    tasks = list(earlier.tasks) if earlier else []
    tasks += [t for t in dict.fromkeys(task_ids) if t not in tasks]
    redraw = set(tasks) if earlier and earlier.seed != seed else set(task_ids)
    entries: list[Assignment] = []
    changes: list[str] = []
    if earlier and earlier.seed != seed:
        changes.append(f"the seed: {earlier.seed} -> {seed} (every task is drawn again)")
    new_sheets: list[tuple[Student, str]] = []  # entries whose sheets are written in this run
    own = {t for t in task_ids if fresh}  # tasks whose students get data sets of their own
    if earlier:  # a task not named keeps the kind of data it was handed out with
        own |= {e.task for e in earlier.students if e.fresh and e.task not in task_ids}
    for task_id in tasks:
        kept = {e.id: e for e in earlier.students if e.task == task_id} if earlier else {}
        if task_id not in redraw:
            entries.extend(kept.values())
            continue
        task = get_task(task_id)
        every = task.variant_ids()
        drawn = [v for v in every if v != "example"]
        if task_id in own:  # a variant whose sheet reasons with the book's numbers stays out
            from dynagrade.fresh import fresh_variants

            drawn = [v for v in fresh_variants(task_id, len(students)) if v != "example"]
        chosen = assign(students, drawn, seed, allowed=every)
        for student, variant in zip(students, chosen, strict=True):
            old = kept.pop(student.id, None)
            same_kind = old is not None and (old.fresh is None) != (task_id in own)
            if old is not None and old.variant == variant and same_kind:
                entries.append(old)
                continue
            if old is not None and old.variant != variant:
                changes.append(f"{student.id} task {task_id}: variant {old.variant} -> {variant}")
            elif old is not None:
                was, now = ("the book's data", "own data")[:: 1 if old.fresh is None else -1]
                changes.append(f"{student.id} task {task_id}: {was} -> {now}")
            entries.append(_placeholder(student, task_id, variant))
            new_sheets.append((student, task_id))
        entries.extend(kept.values())  # students no longer on the roster keep what they had
    if changes and not force:
        raise ValueError(
            f"{out / MANIFEST}: this would change what was already handed out: "
            + "; ".join(changes)
            + ". Nothing was written; run again with --force to change it."
        )
    new = {(student.id, task) for student, task in new_sheets}
    entries = _draw_fresh(out, entries, new, own, seed, processes, advance)
    built = _build(out, entries, earlier)
    entries = [_complete(e, built) if (e.id, e.task) in new else e for e in entries]
    _write_sheets(out, [e for e in entries if (e.id, e.task) in new], built, students)
    _write_key(out, entries, built)
    manifest = Manifest(
        dynagrade=__version__,
        seed=seed, tasks=tuple(tasks), policy=earlier.policy if earlier else UnitPolicy(),
        students=tuple(entries), keys={k: built[k].key for k in sorted(built)},
    )  # fmt: skip
    write_atomic(out / MANIFEST, dump_manifest(manifest))  # last: it names only files written
    return manifest


def _earlier(out: Path) -> Manifest | None:
    path = out / MANIFEST
    if not path.exists():
        return None
    return load_manifest(path)


def _placeholder(student: Student, task_id: str, variant: str) -> Assignment:
    """An entry whose answer names are filled in once its variant is built."""
    name = safe_name(student.id)
    return Assignment(
        id=student.id, name=student.name, task=task_id, variant=variant,
        sheet=f"sheets/{task_id}/{name}.html", answer_template=f"answers/{task_id}/{name}.yaml",
        answers=(), email=student.email,
    )  # fmt: skip


def _draw_fresh(
    out: Path, entries: list[Assignment], new: set[tuple[str, str]], own: set[str], seed: int,
    processes: int, advance: Callable[[], None] | None,
) -> list[Assignment]:  # fmt: skip
    """Give the new entries of the ``own`` tasks their data sets and write them into ``out``.

    Drawn in roster order per task, so that no two students of a variant share numbers (the
    kept entries' data sets count as taken); nothing is written unless every one is found.
    """
    from dynagrade import fresh as fresh_data

    chosen = [e for e in entries if (e.id, e.task) in new and e.task in own]
    taken: dict[tuple[str, str], set[str]] = {}
    for e in entries:
        if e.fresh is not None and (e.id, e.task) not in new:
            taken.setdefault((e.task, e.variant), set()).add(e.fresh.digest)
    jobs = [(e.task, e.variant, e.id, safe_name(e.id)) for e in chosen]
    drawn = fresh_data.draw_class(jobs, seed, taken, processes, advance)
    by_entry = {}
    for e, (data, row, where) in zip(chosen, drawn, strict=True):
        fresh_data.write_data(e.task, e.variant, row, where, out / Path(data.file).parent)
        by_entry[(e.id, e.task)] = e.model_copy(update={"fresh": data})
    return [by_entry.get((e.id, e.task), e) for e in entries]


def _complete(entry: Assignment, built: dict[str, _Sheet]) -> Assignment:
    data = built[entry_key_id(entry)].data
    return entry.model_copy(update={"answers": tuple(row.name for row in data.asked)})


def _build(out: Path, entries: Sequence[Assignment], earlier: Manifest | None) -> dict[str, _Sheet]:
    """Load every variant (or own data set, from its folder in ``out``) in use once: its sheet
    data, and its key unless the manifest has it."""
    built: dict[str, _Sheet] = {}
    for entry in entries:
        kid = entry_key_id(entry)
        if kid in built:
            continue
        task = get_task(entry.task)
        if entry.fresh is not None:
            scene = task.load_file(out / entry.fresh.file)
        else:
            scene = task.load(entry.variant)
        key = earlier.keys.get(kid) if earlier else None
        built[kid] = _Sheet(task.sheet_data(scene), key or task.answer_key(scene))
    return built


def _write_sheets(
    out: Path, entries: Sequence[Assignment], built: dict[str, _Sheet], roster: list[Student]
) -> None:
    from dynagrade import sheets

    by_id = {s.id: s for s in roster}
    figures: set[str] = set()
    for entry in entries:
        kid = entry_key_id(entry)
        data = built[kid].data
        own = f"-{entry.fresh.digest[:10]}" if entry.fresh is not None else ""
        figure = f"figures/{entry.task}/{safe_name(entry.variant)}{own}.svg"
        if figure not in figures and not (out / figure).exists():  # earlier sheets link to it
            write_atomic(out / figure, data.figure_svg)
        figures.add(figure)
        template = answer_template(data, by_id[entry.id])
        sheet = Path(entry.sheet)
        for fmt in sheets.FORMATS:
            text = sheets.render_sheet(
                data, student_id=entry.id, student_name=entry.name, answer_template=template,
                fmt=fmt, figure_file=f"../../{figure}", answer_file=entry.answer_template,
            )  # fmt: skip
            write_atomic(out / sheet.with_suffix(f".{fmt}"), text)
        write_atomic(out / entry.answer_template, template)


@dataclass(frozen=True)
class KeyOverviewRow:
    """One row of the key's overview: a task's variant in use, its answers, who has it."""

    task: str
    variant: str
    answers: tuple[object, ...]  # sheets.KeyRow
    students: tuple[str, ...]


def key_overview(entries: Sequence[Assignment], built: dict[str, _Sheet]) -> list[KeyOverviewRow]:
    """Return the overview rows: by task (manifest order), then variant (table order)."""
    from dynagrade import sheets

    who: dict[str, list[str]] = {}
    shown: dict[str, str] = {}
    for entry in entries:
        kid = entry_key_id(entry)
        who.setdefault(kid, []).append(f"{entry.name} ({entry.id})")
        own = entry.fresh
        shown[kid] = entry.variant + (
            " (own data: " + ", ".join(f"{k} = {v}" for k, v in own.values.items()) + ")"
            if own is not None else "")  # fmt: skip
    order = {task: n for n, task in enumerate(dict.fromkeys(e.task for e in entries))}

    def place(kid: str) -> tuple[int, int, str]:
        task, variant = kid.split("#", 1)[0].split("/", 1)
        return order[task], int(variant) if variant.isdigit() else 10**6, kid

    rows = []
    for kid in sorted(who, key=place):
        task = kid.split("/", 1)[0]
        key = in_sheet_order(built[kid].key, built[kid].data)
        rows.append(KeyOverviewRow(task, shown[kid], sheets.key_rows(key), tuple(who[kid])))
    return rows


def in_sheet_order(key: AnswerKey, data: SheetData) -> AnswerKey:
    """The key with its answers in the order the sheet asks them (JSON keeps them sorted)."""
    names = [row.name for row in data.asked if row.name in key.answers]
    names += [name for name in key.answers if name not in names]
    return key.model_copy(update={"answers": {name: key.answers[name] for name in names}})


def _write_key(out: Path, entries: Sequence[Assignment], built: dict[str, _Sheet]) -> None:
    from dynagrade import sheets

    blocks = []
    for e in entries:
        sheet = built[entry_key_id(e)]
        key = in_sheet_order(sheet.key, sheet.data)
        blocks.append(sheets.key_entry(key, sheet.data, student_id=e.id, student_name=e.name))
    overview = key_overview(entries, built)
    for fmt in sheets.FORMATS:
        write_atomic(out / f"key.{fmt}", sheets.render_key(blocks, fmt=fmt, overview=overview))
