"""report.html: its numbers are the gradebooks' numbers, it is self-contained and repeatable."""

from __future__ import annotations

import csv
import io
import json
import os
import re
from collections import Counter
from html.parser import HTMLParser
from pathlib import Path

import pytest

from dynagrade.batch import grade_folder
from dynagrade.manifest import Assignment, Manifest
from dynagrade.models import AnswerKey, QuantityAnswer, Tolerance
from dynagrade.report_html import FLAG_BELOW


def _key(task: str, variant: str, scale: float) -> AnswerKey:
    return AnswerKey(
        task=task, variant=variant, scene_hash="t", method="t",
        answers={
            "tau": QuantityAnswer(name="tau", label="τ", value=2.0 * scale, unit="s",
                                  display_unit="s", tolerance=Tolerance(rel=0.002)),
            "h": QuantityAnswer(name="h", label="h", value=1.0 * scale, unit="m",
                                display_unit="m", weight=0.5),
        },
        mistakes={"g=10": {"tau": 1.9 * scale}},
    )  # fmt: skip


VARIANTS = {"8.1": ("4", "5"), "8.2": ("7", "9")}


def _manifest() -> Manifest:
    students = []
    for task, variants in VARIANTS.items():
        for n in range(8):
            sid = f"s{n}"
            students.append(
                Assignment(id=sid, name=f"Student {n}", task=task, variant=variants[n % 2],
                           sheet="x", answer_template="x", answers=("tau", "h"))
            )  # fmt: skip
    keys = {
        f"{task}/{v}": _key(task, v, 1.0 + k)
        for task, variants in VARIANTS.items()
        for k, v in enumerate(variants)
    }
    return Manifest(
        dynagrade="t", seed=0, tasks=tuple(VARIANTS), students=tuple(students), keys=keys
    )


def _write(
    folder: Path, sid: str, task: str, variant: str, tau: float, h: float, name: str
) -> None:
    path = folder / task / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(
        f'id: "{sid}"\ntask: "{task}"\nvariant: "{variant}"\nanswers:\n  tau: {tau} s\n  h: {h} m\n'
    )


@pytest.fixture(scope="module")
def graded(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("report")
    folder = root / "in"
    m = _manifest()
    for a in m.students:
        n = int(a.id[1:])
        scale = 1.0 + VARIANTS[a.task].index(a.variant)
        if n == 7:
            continue  # missing
        if n == 6:
            (folder / a.task).mkdir(parents=True, exist_ok=True)
            (folder / a.task / f"{a.id}.yaml").write_bytes(b"\x00junk")
            continue
        if a.variant == "5" or a.variant == "9":  # the odd variants: everybody is wrong
            tau = 1.9 * scale if n % 4 == 1 else 3.0 * scale
            _write(folder, a.id, a.task, a.variant, tau, 1.0 * scale, f"{a.id}.yaml")
        else:
            _write(folder, a.id, a.task, a.variant, 2.0 * scale, 1.0 * scale, f"{a.id}.yaml")
        if n == 0:  # an older draft: a duplicate
            _write(folder, a.id, a.task, a.variant, 9.0, 9.0, f"{a.id}-draft.yaml")
            old = folder / a.task / f"{a.id}-draft.yaml"
            os.utime(old, ns=(10**18, 10**18))
            os.utime(folder / a.task / f"{a.id}.yaml", ns=(2 * 10**18, 2 * 10**18))
    out = root / "out"
    grade_folder(folder, m, out)
    return out


class _Tables(HTMLParser):
    """Collect every table with an id: data-row -> the texts of its cells."""

    def __init__(self) -> None:
        super().__init__()
        self.tables: dict[str, dict[str, list[str]]] = {}
        self.spans: dict[str, str] = {}
        self._table: str | None = None
        self._row: str | None = None
        self._span: str | None = None
        self.flagged: set[tuple[str, str]] = set()

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        if tag == "table" and a.get("id"):
            self._table = a["id"]
            self.tables[self._table or ""] = {}
        elif tag == "tr" and self._table and a.get("data-row") is not None:
            self._row = a["data-row"]
            self.tables[self._table][self._row or ""] = []
            if a.get("class") == "flagged":
                self.flagged.add((self._table, self._row or ""))
        elif tag == "td" and self._row is not None:
            self.tables[self._table or ""][self._row].append("")
        elif tag == "span" and a.get("id"):
            self._span = a["id"]

    def handle_endtag(self, tag: str) -> None:
        if tag == "table":
            self._table = None
        elif tag == "tr":
            self._row = None
        elif tag == "span":
            self._span = None

    def handle_data(self, data: str) -> None:
        if self._span:
            self.spans[self._span] = data.strip()
        elif self._table and self._row is not None and self.tables[self._table][self._row]:
            self.tables[self._table][self._row][-1] += data.strip()


def _report(out: Path) -> _Tables:
    parser = _Tables()
    parser.feed((out / "report.html").read_text(encoding="utf-8"))
    return parser


def _book(out: Path, task: str) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO((out / f"gradebook-{task}.csv").read_text("utf-8"))))


@pytest.mark.parametrize("task", list(VARIANTS))
def test_accounting_agrees_with_the_gradebook(graded: Path, task: str) -> None:
    report = _report(graded)
    book = _book(graded, task)
    counts = Counter(row["status"] for row in book)
    table = report.tables[f"acc-{task}"]
    for status in ("graded", "rejected", "missing"):
        assert int(table[status][1]) == counts[status]
    records = json.loads((graded / "grades.json").read_text("utf-8"))
    duplicates = [r for r in records if r["task"] == task and r["status"] == "duplicate"]
    assert int(table["duplicate"][1]) == len(duplicates) == 1
    assert (counts["graded"], counts["rejected"], counts["missing"]) == (6, 1, 1)


@pytest.mark.parametrize("task", list(VARIANTS))
def test_answer_rates_agree_with_the_gradebook(graded: Path, task: str) -> None:
    table = _report(graded).tables[f"answers-{task}"]
    graded_rows = [row for row in _book(graded, task) if row["status"] == "graded"]
    for name in ("tau", "h"):
        verdicts = [row[f"{name} verdict"] for row in graded_rows]
        asked, correct, rate = table[name][1:]
        assert int(asked) == len(verdicts) and int(correct) == verdicts.count("correct")
        assert rate == f"{100 * verdicts.count('correct') / len(verdicts):.1f}"
    assert table["tau"][2] == "3" and table["h"][2] == "6"


@pytest.mark.parametrize("task", list(VARIANTS))
def test_variant_means_agree_with_the_gradebook(graded: Path, task: str) -> None:
    report = _report(graded)
    table = report.tables[f"variants-{task}"]
    rows = [row for row in _book(graded, task) if row["status"] == "graded"]
    percents = {v: [100 * float(r["score"]) / float(r["max"]) for r in rows if r["variant"] == v]
                for v in VARIANTS[task]}  # fmt: skip
    for variant, values in percents.items():
        files, mean = table[variant][1:3]
        assert int(files) == len(values) and mean == f"{sum(values) / len(values):.1f}"
    every = [p for values in percents.values() for p in values]
    assert report.spans[f"mean-{task}"] == f"{sum(every) / len(every):.1f}"
    low, high = VARIANTS[task][1], VARIANTS[task][0]
    mean_low = sum(percents[low]) / len(percents[low])
    assert sum(percents[high]) / len(percents[high]) - mean_low >= FLAG_BELOW
    assert report.flagged == {(f"variants-{t}", VARIANTS[t][1]) for t in VARIANTS}


def test_mistakes_agree_with_the_grades(graded: Path) -> None:
    report = _report(graded)
    records = json.loads((graded / "grades.json").read_text("utf-8"))
    for task in VARIANTS:
        counted = [r for r in records if r["task"] == task and r["status"] == "graded"]
        named = Counter(
            v["mistake"] for r in counted for v in r["grade"]["verdicts"] if v["mistake"]
        )
        table = report.tables[f"mistakes-{task}"]
        assert {name: int(cells[1]) for name, cells in table.items()} == dict(named)
        assert named["g=10"] == 2  # s1 and s5


def test_the_overall_accounting(graded: Path) -> None:
    table = _report(graded).tables["acc-all"]
    records = json.loads((graded / "grades.json").read_text("utf-8"))
    assert {s: int(cells[1]) for s, cells in table.items()} == {
        "graded": 12, "rejected": 2, "duplicate": 2, "missing": 2
    }  # fmt: skip
    assert sum(1 for r in records if r["status"] == "missing") == 2


def test_self_contained_and_repeatable(graded: Path, tmp_path: Path) -> None:
    html = (graded / "report.html").read_text(encoding="utf-8")
    assert html.count("<svg") == 3 * len(VARIANTS)
    assert "<script" not in html and not re.search(r"""(src|href)=["']?(https?:)?//""", html)
    assert "<?xml" not in html and "dc:date" not in html.lower()
    first = html
    folder = graded.parent / "in"
    grade_folder(folder, _manifest(), tmp_path / "again")
    assert (tmp_path / "again" / "report.html").read_text(encoding="utf-8") == first
