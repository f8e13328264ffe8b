"""Fuzz the grader with a seeded folder of mutated answer files; time hostile against ordinary.

    python scripts/fuzz_grade.py --files 20000          # the nightly fuzz run (asserts, files/s)
    python scripts/fuzz_grade.py --bench --files 1000   # 1,000 hostile vs 1,000 ordinary files

The fuzz run checks what ``tests/test_fuzz.py`` checks on 2,000 files: no internal error, one row
per file and per missing student, nothing written outside the output folder, the submission
folder byte-identical before and after, a second run byte-identical to the first.  ``--bench``
reports the median of ``--repeats`` runs of ``grade_folder`` on each folder and their ratio (the
issue's budget: hostile within 10x of ordinary).  Nothing is asserted on times.
"""

from __future__ import annotations

import argparse
import codecs
import hashlib
import random
import statistics
import sys
import tempfile
import time
from pathlib import Path

from dynagrade.manifest import Assignment, Manifest
from dynagrade.models import AnswerKey, EquationsAnswer, ExpressionAnswer, QuantityAnswer, Tolerance

TASK, VARIANT = "8.1", "3"

CORRECT = {
    "v_C": "9.84 m/s",
    "tau": "2.0 s",
    "N": "2.05 kN",
    "k": "36.91 1/s",
    "share": "5/7 G",
    "path_BC": "0.268*x + 0.183*x^2",
    "x_t": "0.2*exp(-20*b*t/(17*m))",
    "equations": "(m1+m2)*x'' = P",
}
HOSTILE = [
    "sin(exp(exp(20))) m/s",
    "9.84 m^9^9^9",
    "exp(exp(exp(1000))) m/s",
    "tan(exp(1e308)) m/s",
    "atan(0^-10) m/s",
    "(asin(sin(1e300)))^2 m/s",
    "9**9**9**9",
    "x^9^9^9",
    "(" * 200 + "1" + ")" * 200,
    "1e999999 m/s",
    "sqrt(" * 40 + "2" + ")" * 40,
    "exp(exp(exp(x)))",
    "e^(e^(e^(x*1e300)))",
    "!!float abc",
    "!!bool maybe",
    "!!timestamp 2024-99-99",
    "!!binary ????",
    "!!python/object/apply:os.system ['ls']",
    "*alias",
    "&anchor 1",
    "x''*(m1+m2+x+P)^10*(m1+P)^10 = (m2+x')^10",
    "x'' = sin(exp(exp(20)))",
    "9.84 м/с",
    "36.91 Hz",
    "40 J",
    "5/7 G G G",
    "0.268x(0.183x)",
    "1" * 5000,
    "\u202e9.84 m/s",
    "\ud800",
    "9.84\x00 m/s",
]
"""Answers that were slow, crashed or were refused before (issue 11), and their relatives."""


def fuzz_key() -> AnswerKey:
    """Return the key the fuzzed files are graded against: every kind of answer."""

    def q(name: str, value: float, unit: str, display: str | None = None) -> QuantityAnswer:
        return QuantityAnswer(name=name, label=name, value=value, unit=unit,
                              display_unit=display or unit)  # fmt: skip

    return AnswerKey(
        task=TASK, variant=VARIANT, scene_hash="fuzz", method="fuzz",
        answers={
            "v_C": q("v_C", 9.84, "m/s"), "tau": q("tau", 2.0, "s"), "N": q("N", 2.05, "kN"),
            "k": q("k", 36.91, "1/s"), "share": q("share", 5 / 7, "G"),
            "path_BC": ExpressionAnswer(
                name="path_BC", label="y(x)", variable="x", unit="m", domain=(0.0, 4.0),
                expr="0.26794919243112275*x + 0.1830127018922193*x^2",
            ),
            "x_t": ExpressionAnswer(
                name="x_t", label="x(t)", variable="t", unit="m", domain=(0.0, 2.0),
                expr="0.2*exp(-20*b*t/(17*m))", parameters={"b": (1.0, 2.0), "m": (5.0, 10.0)},
            ),
            "equations": EquationsAnswer(
                name="equations", label="equations", equations=("(m1+m2)*x'' = P",),
                coordinates=("x",), parameters={"m1": (1.0, 2.0), "m2": (1.0, 2.0), "P": (1.0, 5.0)},
                state_ranges={"x": (-1.0, 1.0), "x'": (-1.0, 1.0)}, tolerance=Tolerance(),
            ),
        },
        mistakes={"g=10": {"tau": 1.9}},
    )  # fmt: skip


def roster(students: int) -> Manifest:
    """Return a manifest of ``students`` on one variant of the fuzz key."""
    return Manifest(
        dynagrade="fuzz", seed=1, tasks=(TASK,),
        students=tuple(
            Assignment(id=f"s{i:05d}", name=f"Student {i}", task=TASK, variant=VARIANT,
                       sheet=f"s{i}.md", answer_template=f"s{i}.yaml",
                       answers=tuple(fuzz_key().answers))
            for i in range(students)
        ),
        keys={f"{TASK}/{VARIANT}": fuzz_key()},
    )  # fmt: skip


def _yaml_text(student: str, answers: dict[str, str]) -> str:
    lines = [f"id: {student}", f'task: "{TASK}"', f"variant: {VARIANT}", "answers:"]
    for name, value in answers.items():
        if value.startswith("!!") or value.startswith(("*", "&")):
            lines.append(f"  {name}: {value}")  # a YAML tag or alias, on purpose
        elif "\n" in value:
            lines.append(f"  {name}: |\n" + "\n".join("    " + v for v in value.split("\n")))
        else:
            lines.append(f"  {name}: {_quoted(value)}")
    return "\n".join(lines) + "\n"


def _quoted(value: str) -> str:
    escaped = value.encode("unicode_escape").decode("ascii").replace('"', '\\"')
    return f'"{escaped}"'


def ordinary_file(rng: random.Random, student: str) -> bytes:
    """Return a plausible file: right, wrong, missing or oddly written answers."""
    answers = {}
    for name, good in CORRECT.items():
        roll = rng.random()
        if roll < 0.15:
            continue
        if roll < 0.35 and name not in ("path_BC", "x_t", "equations", "share"):
            number, _, unit = good.partition(" ")
            good = f"{float(number) * rng.choice((0.5, 0.99, 1.02, -1, 1000)):.4g} {unit}"
        answers[name] = good
    return _yaml_text(student, answers).encode()


def hostile_file(rng: random.Random, student: str) -> bytes:
    """Return a file whose every answer is hostile."""
    return _yaml_text(student, {name: rng.choice(HOSTILE) for name in CORRECT}).encode()


def _mutate(rng: random.Random, data: bytes) -> bytes:
    """Apply one random mutation to a file's bytes."""
    kind = rng.randrange(12)
    if kind == 0 and data:  # flip bytes
        out = bytearray(data)
        for _ in range(rng.randint(1, 5)):
            out[rng.randrange(len(out))] = rng.randrange(256)
        return bytes(out)
    if kind == 1:  # truncate
        return data[: rng.randrange(len(data) + 1)]
    if kind == 2:  # a hostile answer replaces one
        text = data.decode("utf-8", "replace").split("\n")
        lines = [i for i, line in enumerate(text) if line.startswith("  ")]
        if lines:
            i = rng.choice(lines)
            name = text[i].split(":")[0]
            text[i] = f"{name}: {rng.choice(HOSTILE)}"
        return "\n".join(text).encode("utf-8", "surrogatepass")
    if kind == 3:  # UTF-16 as Notepad writes it
        return codecs.BOM_UTF16_LE + data.decode("utf-8", "replace").encode("utf-16-le")
    if kind == 4:  # tabs
        return data.replace(b"  ", b"\t")
    if kind == 5:  # a duplicated line
        rows = data.split(b"\n")
        i = rng.randrange(len(rows))
        rows.insert(i, rows[i])
        return b"\n".join(rows)
    if kind == 6:  # Cyrillic
        return data.decode("utf-8", "replace").replace("m/s", "м/с").replace("x", "х").encode()
    if kind == 7:  # cp1251
        return data.decode("utf-8", "replace").replace("s", "с").encode("cp1251", "replace")
    if kind == 8:  # case of names
        return data.replace(b"v_C", b"V_C").replace(b"tau", b"Tau")
    if kind == 9:  # insert random bytes
        i = rng.randrange(len(data) + 1)
        return data[:i] + bytes(rng.randrange(256) for _ in range(rng.randint(1, 20))) + data[i:]
    if kind == 10:  # another student's or a wrong variant/task
        return data.replace(b"variant: 3", rng.choice((b"variant: 4", b"variant: 03", b"variant:")))
    return data  # unchanged


def make_folder(folder: Path, files: int, students: int, seed: int) -> None:
    """Write ``files`` mutated answer files into ``folder`` (deterministic for a seed)."""
    rng = random.Random(seed)
    folder.mkdir(parents=True, exist_ok=True)
    for n in range(files):
        student = f"s{rng.randrange(students):05d}"
        base = hostile_file(rng, student) if rng.random() < 0.3 else ordinary_file(rng, student)
        for _ in range(rng.choice((0, 1, 1, 2))):
            base = _mutate(rng, base)
        suffix = rng.choice((".yaml",) * 18 + (".yml", ".txt"))
        (folder / f"f{n:05d}{suffix}").write_bytes(base)


def make_plain(folder: Path, files: int, students: int, seed: int, *, hostile: bool) -> None:
    """Write ``files`` unmutated files, ordinary or hostile (for the timing comparison)."""
    rng = random.Random(seed)
    folder.mkdir(parents=True, exist_ok=True)
    make = hostile_file if hostile else ordinary_file
    for n in range(files):
        (folder / f"f{n:05d}.yaml").write_bytes(make(rng, f"s{n % students:05d}"))


def tree_digest(root: Path) -> dict[str, str]:
    """Return relative path -> sha256 of every file under ``root``."""
    return {
        str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(root.rglob("*"))
        if p.is_file()
    }


def check_run(folder: Path, manifest: Manifest, work: Path) -> tuple[int, float]:
    """Grade ``folder`` twice into ``work/out``; raise AssertionError on any broken promise.

    Return (number of files, seconds of the first run).
    """
    from dynagrade.batch import grade_folder

    out = work / "out"
    before = tree_digest(folder)
    outside = {p for p in work.rglob("*") if out not in p.parents and p != out}
    start = time.perf_counter()
    first = grade_folder(folder, manifest, out)
    seconds = time.perf_counter() - start
    written = tree_digest(out)
    second = grade_folder(folder, manifest, out)
    assert tree_digest(out) == written, "a second run wrote different outputs"
    assert tree_digest(folder) == before, "the submission folder changed"
    now = {p for p in work.rglob("*") if out not in p.parents and p != out}
    assert now == outside, f"written outside the output folder: {sorted(now - outside)[:5]}"
    files = sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file())
    assert [row.file for row in first.files] == files, "not one row per file"
    assert sorted(r.file for r in first.rows if r.file is not None) == files
    # A student's task is missing unless some file claims that student *and* that task: a file
    # that names a task the student was not given is refused and leaves the real task missing.
    claimed = {(row.id, row.task) for row in first.files}
    missing = [s for s in manifest.students if (s.id, s.task) not in claimed]
    assert sum(first.counts.values()) == len(files) + len(missing)
    assert first.counts["missing"] == len(missing)
    for row in first.files:
        assert "internal error" not in row.reason, row.reason
        grade = row.grade
        assert grade is not None
        for verdict in grade.verdicts:
            assert "internal" not in verdict.note, verdict.message
    assert second.counts == first.counts
    return len(files), seconds


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--files", type=int, default=20_000)
    parser.add_argument("--students", type=int, default=0, help="roster size (default files/4)")
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--bench", action="store_true", help="hostile vs ordinary timing")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    students = args.students or max(1, args.files // 4)
    manifest = roster(students)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        if args.bench:
            from dynagrade.batch import grade_folder

            times = {}
            for kind in ("ordinary", "hostile"):
                folder = work / kind
                make_plain(folder, args.files, students, args.seed, hostile=kind == "hostile")
                runs = []
                for i in range(args.repeats):
                    start = time.perf_counter()
                    grade_folder(folder, manifest, work / f"out-{kind}-{i}")
                    runs.append(time.perf_counter() - start)
                times[kind] = statistics.median(runs)
                print(f"{kind}: {args.files} files, median {times[kind]:.2f} s of {args.repeats} "
                      f"({args.files / times[kind]:.0f} files/s)")  # fmt: skip
            print(f"hostile / ordinary = {times['hostile'] / times['ordinary']:.2f}")
            return 0
        folder = work / "submissions"
        make_folder(folder, args.files, students, args.seed)
        count, seconds = check_run(folder, manifest, work)
        print(f"fuzz: {count} files, seed {args.seed}, all checks hold; first run {seconds:.1f} s "
              f"({count / seconds:.0f} files/s)")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
