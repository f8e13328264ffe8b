"""Generate a class's assignment: a variant per student, sheets, answer templates, key, manifest.

Deterministic: the same roster, tasks and seed give byte-identical files.  Each distinct variant is
solved once.  Layout of ``out``::

    manifest.json                 who has which variant, with the answer keys
    key.html, key.md              the instructor's answer key
    sheets/<task>/<id>.html|.md   one sheet per student and task
    answers/<task>/<id>.yaml      the answer-file template, pre-filled
    figures/<task>/<variant>.svg  the drawing of each variant used
"""

from __future__ import annotations

import csv
import io
import random
import re
from dataclasses import dataclass
from pathlib import Path

from dynagrade import __version__
from dynagrade.manifest import Assignment, Manifest, dump_manifest, key_id, write_atomic
from dynagrade.models import AnswerKey, SheetData
from dynagrade.tasks.registry import get_task

ROSTER_COLUMNS = ("id", "name")
OPTIONAL_COLUMNS = ("variant",)


@dataclass(frozen=True)
class Student:
    """One roster row."""

    id: str
    name: str
    variant: str | None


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
            f"{path}: header: expected columns id,name (and optionally variant), "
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
        students.append(Student(row["id"], row.get("name", ""), row.get("variant") or None))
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
    lines = [
        f"# dynagrade answer file: task {data.task}, variant {data.variant}",
        f"# Student: {student.name}",
        "# Write each answer after its name, as the sheet shows.",
        "# Do not change id, task or variant.",
        f"id: {_yaml_str(student.id)}",
        f"task: {_yaml_str(data.task)}",
        f"variant: {_yaml_str(data.variant)}",
        "answers:",
    ]
    for row in data.asked:
        unit = "" if row.unit in ("", "—") else f", in {row.unit}"
        lines.append(f"  {row.name}:   # {row.symbol}: {row.meaning}{unit}")
    return "\n".join(lines) + "\n"


def _yaml_str(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def generate(task_ids: list[str], roster: Path, out: Path, *, seed: int = 0) -> Manifest:
    """Write the assignment of ``task_ids`` for ``roster`` into ``out``; return the manifest."""
    from dynagrade import sheets

    students = read_roster(roster)
    keys: dict[str, AnswerKey] = {}
    data_cache: dict[str, SheetData] = {}
    assignments: list[Assignment] = []
    key_entries = []
    for task_id in task_ids:
        task = get_task(task_id)
        every = task.variant_ids()
        variants = [v for v in every if v != "example"]
        chosen = assign(students, variants, seed, allowed=every)
        for student, variant in zip(students, chosen, strict=True):
            kid = key_id(task_id, variant)
            if kid not in keys:
                scene = task.load(variant)
                keys[kid] = task.answer_key(scene)
                data_cache[kid] = task.sheet_data(scene)
                write_atomic(out / "figures" / task_id / f"{safe_name(variant)}.svg",
                             data_cache[kid].figure_svg)  # fmt: skip
            data = data_cache[kid]
            name = safe_name(student.id)
            template = answer_template(data, student)
            figure_rel = f"../../figures/{task_id}/{safe_name(variant)}.svg"
            sheet_base = out / "sheets" / task_id / name
            for fmt in sheets.FORMATS:
                text = sheets.render_sheet(
                    data, student_id=student.id, student_name=student.name,
                    answer_template=template, fmt=fmt, figure_file=figure_rel,
                    answer_file=f"answers/{task_id}/{name}.yaml",
                )  # fmt: skip
                write_atomic(sheet_base.with_suffix(f".{fmt}"), text)
            template_path = out / "answers" / task_id / f"{name}.yaml"
            write_atomic(template_path, template)
            assignments.append(Assignment(
                id=student.id, name=student.name, task=task_id, variant=variant,
                sheet=str(sheet_base.with_suffix(".html").relative_to(out)),
                answer_template=str(template_path.relative_to(out)),
            ))  # fmt: skip
            key_entries.append(
                sheets.key_entry(keys[kid], data, student_id=student.id, student_name=student.name)
            )
    write_atomic(out / "key.html", sheets.render_key(key_entries, fmt="html"))
    write_atomic(out / "key.md", sheets.render_key(key_entries, fmt="md"))
    manifest = Manifest(
        dynagrade=__version__, seed=seed, tasks=tuple(task_ids),
        students=tuple(assignments), keys=dict(sorted(keys.items())),
    )  # fmt: skip
    write_atomic(out / "manifest.json", dump_manifest(manifest))
    return manifest
