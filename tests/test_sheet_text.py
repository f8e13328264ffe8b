"""Every bundled sheet reads as a textbook problem: no code notation, no transcription notes.

Renders the sheet of every variant of every task in HTML and Markdown (the figure is stubbed:
its SVG is the figure tests' business and costs most of the time) and checks the text a student
reads, i.e. everything outside ``<code>``/``<pre>`` and Markdown code spans, which show what
the student types into the answer file.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass

import pytest
import yaml

from dynagrade.generate import Student, answer_template
from dynagrade.models import SheetData
from dynagrade.sheets import key_entry, key_rows, render_key, render_sheet, textbook
from dynagrade.tasks.registry import VARIANTS_ROOT, tasks
from dynagrade.tasks.sheet_text import ASSUMED_NOTE, value_text

STUB_SVG = '<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10" viewBox="0 0 10 10"/>'
STUDENT = Student("2023-017", "Anna Petrova", None)
ANSWER_FILE = "answers/{task}/2023-017.yaml"

FORBIDDEN = {
    "power as code": r"\*\*|\^\d|\^\(",
    "product as code": r"[\w)]\s*\*\s*[\w(]",
    "sqrt(": r"sqrt\(",
    "subscript as code": r"[A-Za-zα-ω]_\{?[A-Za-z0-9]",
    "m/s^2": r"m/s\^2",
    "spelled-out Greek": r"(?<![A-Za-z])(alpha|beta|gamma|delta|phi|psi|xi|tau|omega)\d*(?![A-Za-z])",
    "unit deg": r"\d\s*deg\b",
    "transcription note": r"printed '|\bOCR\b|decimal comma",
    "unknown as a given": r"≠ 0 \(unknown\)",
    "key = value: text": r"\b(relation|plane|spring|initial|forces|moments|viscosity|data) = ",
    "next to this sheet": r"next to this sheet",
    "≠ spelled !=": r"!=",
}


@dataclass(frozen=True)
class Rendered:
    task: str
    variant: str
    data: SheetData
    html: str
    md: str


SAMPLE = {
    "8.1": ("10", "11", "example"),  # drawn not to scale; transcription notes
    "8.2": ("20", "26", "example"),  # assumed values that change the answer and that cancel
    "8.3": ("13", "29", "example"),
    "8.4": ("7", "13", "example"),
    "8.5": ("8", "13", "example"),
    "8.6": ("11", "20", "example"),
}
"""The default run's sheets: 16 assumed values that change an answer, 16 that cancel."""


class Sheets(list):  # list[Rendered]
    """The rendered sheets: every bundled variant's (``slow``) or the sample's."""

    def __init__(self, items: Iterator[Rendered], every: bool) -> None:
        super().__init__(items)
        self.every = every


def _render_all(every: bool = True) -> Iterator[Rendered]:
    with pytest.MonkeyPatch.context() as mp:
        for task_id, task in tasks().items():
            mp.setattr(task, "figure", lambda scene: STUB_SVG)
            for variant in task.variant_ids() if every else SAMPLE[task_id]:
                data = task.sheet_data(task.load(variant))
                template = answer_template(data, STUDENT)
                html, md = (
                    render_sheet(
                        data,
                        student_id=STUDENT.id,
                        student_name=STUDENT.name,
                        answer_template=template,
                        fmt=fmt,
                        figure_file="f.svg",
                        answer_file=ANSWER_FILE.format(task=task_id),
                    )
                    for fmt in ("html", "md")
                )
                yield Rendered(task_id, variant, data, html, md)


@pytest.fixture(
    scope="module", params=["sample", pytest.param("all_variants", marks=pytest.mark.slow)]
)
def sheets(request: pytest.FixtureRequest) -> Sheets:
    """The sheets of the sample, or of every variant (slow: ~100 CPU-seconds of solving, cold)."""
    every = request.param == "all_variants"
    return Sheets(_render_all(every), every)


def prose_html(html: str) -> str:
    """The text a student reads on the HTML sheet (tags, style, code and the template gone)."""
    body = html.split("</style>", 1)[1]
    body = re.sub(r"<(pre|code|svg)\b.*?</\1>", " ", body, flags=re.S)
    return re.sub(r"<[^>]+>", "", body)


def prose_md(md: str) -> str:
    """The text a student reads on the Markdown sheet (fences and code spans gone)."""
    text = re.sub(r"^(`{3,})text\n.*?^\1$", " ", md, flags=re.S | re.M)
    text = re.sub(r"(`+)(?!`).*?(?<!`)\1(?!`)", " ", text, flags=re.S)
    text = re.sub(r"\]\([^)]*\)", "]", text)  # the figure's file name
    text = re.sub(r"(?<!\\)\*", "", text)  # the template's own emphasis
    return re.sub(r"\\(.)", r"\1", text)  # a Markdown escape is not what the reader sees


def test_all_variants_are_rendered(sheets: Sheets) -> None:
    assert len(sheets) == (186 if sheets.every else sum(map(len, SAMPLE.values())))
    assert {s.task for s in sheets} == {"8.1", "8.2", "8.3", "8.4", "8.5", "8.6"}


@pytest.mark.parametrize("name", sorted(FORBIDDEN))
def test_no_code_notation_or_transcription_notes(sheets: list[Rendered], name: str) -> None:
    pattern = re.compile(FORBIDDEN[name])
    bad = []
    for s in sheets:
        for fmt, text in (("html", prose_html(s.html)), ("md", prose_md(s.md))):
            m = pattern.search(text)
            if m:
                around = text[max(0, m.start() - 40) : m.end() + 40].replace("\n", " ")
                bad.append(f"{s.task} v{s.variant} ({fmt}): …{around}…")
    assert not bad, "\n".join(bad[:15])


def test_markdown_has_no_html_entities(sheets: list[Rendered]) -> None:
    bad = [f"{s.task} v{s.variant}" for s in sheets if re.search(r"&(gt|lt|amp|#\d+);", s.md)]
    assert not bad, bad


def test_unknowns_are_asked_never_given(sheets: list[Rendered]) -> None:
    for s in sheets:
        given = {r.symbol for r in s.data.data if r.symbol}
        asked = {r.symbol for r in s.data.asked if r.symbol}
        assert not given & asked, (s.task, s.variant, given & asked)
        assert all("unknown" not in r.text for r in s.data.data), (s.task, s.variant)


def test_help_fits_the_task(sheets: list[Rendered]) -> None:
    for s in sheets:
        asked = {r.name for r in s.data.asked}
        examples = re.findall(r"`([A-Za-z_][A-Za-z0-9_-]*): [^`]*`", s.data.answer_help)
        assert examples, (s.task, s.variant, "no example of an answer")
        assert set(examples) <= asked, (s.task, s.variant, set(examples) - asked)
        if "path_BC" not in asked:
            assert "path" not in s.data.answer_help, (s.task, s.variant)
        assert ANSWER_FILE.format(task=s.task) in s.html
        assert ANSWER_FILE.format(task=s.task) in s.md


def test_template_comments_fit_the_task(sheets: list[Rendered]) -> None:
    for s in sheets:
        template = answer_template(s.data, STUDENT)
        comments = "\n".join(line for line in template.splitlines() if line.startswith("#"))
        for name in re.findall(r"\b([A-Za-z_][A-Za-z0-9_-]*):\s*[-\d.]", comments):
            assert name in {r.name for r in s.data.asked}, (s.task, s.variant, name)
        assert "tau" not in comments or "tau" in {r.name for r in s.data.asked}


def _file(variant: str) -> str:
    return f"v{int(variant):02d}.yaml" if variant.isdigit() else f"{variant}.yaml"


def flagged(task: str, variant: str) -> dict[str, dict]:
    path = VARIANTS_ROOT / task / _file(variant)
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    return {n: a for n, a in (data.get("assumed") or {}).items() if a["changes_answer"]}


def test_every_assumed_value_that_changes_an_answer_is_on_the_sheet(sheets: Sheets) -> None:
    count = 0
    for s in sheets:
        for name, a in flagged(s.task, s.variant).items():
            shown = value_text(a["value"], a.get("unit", ""))
            rows = [r for r in s.data.data if r.symbol == name and r.note == ASSUMED_NOTE]
            assert rows and rows[0].text == shown, (s.task, s.variant, name)
            html_row = f'{_html_text(name)} = {_html_text(shown)} <span class="note">({ASSUMED_NOTE})</span>'
            assert html_row in s.html, (s.task, s.variant, html_row)
            count += 1
    assert count >= (60 if sheets.every else 16)


def _html_text(text: str) -> str:
    from dynagrade.sheets import _html

    return str(_html(text))


def test_values_that_cancel_stay_off_and_reasons_go_to_the_key(sheets: Sheets) -> None:
    off = 0
    for s in sheets:
        path = VARIANTS_ROOT / s.task / _file(s.variant)
        assumed = yaml.safe_load(path.read_text(encoding="utf-8")).get("assumed") or {}
        on_sheet = {r.symbol for r in s.data.data if r.note == ASSUMED_NOTE}
        for name, a in assumed.items():
            assert (name in on_sheet) is a["changes_answer"], (s.task, s.variant, name)
            off += not a["changes_answer"]
            assert any(note.startswith(f"Assumed {name} = ") for note in s.data.key_notes)
        for note in s.data.key_notes:
            assert note not in s.html and note not in s.md
    assert off >= (51 if sheets.every else 16)


def test_the_key_shows_the_transcription_notes() -> None:
    task = tasks()["8.1"]
    scene = task.load("11")
    data = task.sheet_data(scene).model_copy(update={"figure_svg": STUB_SVG})
    key = task.answer_key(scene)
    assert key_rows(key)
    for fmt in ("html", "md"):
        text = render_key([key_entry(key, data)], fmt=fmt)  # type: ignore[arg-type]
        assert "decimal comma" in text and "Transcription notes" in text


def test_html_is_well_formed(sheets: list[Rendered]) -> None:
    from tests.test_sheets import well_formed

    for s in sheets[::15]:
        well_formed(s.html)
        for svg in re.findall(r"<svg\b.*?</svg>|<svg\b[^>]*/>", s.html, flags=re.S):
            ET.fromstring(svg)


@pytest.mark.parametrize(
    ("code", "textbook_html"),
    [
        ("v_B = 2*v_A", "v<sub>B</sub> = 2 v<sub>A</sub>"),
        ("i3y = sqrt(2)*r", "i<sub>3y</sub> = √2 r"),
        ("a1: m/s^2", "a<sub>1</sub>: m/s²"),
        ("alpha = 30 deg", "α = 30°"),
        ("G4 on O1D", "G<sub>4</sub> on O<sub>1</sub>D"),
        ("s = 0.1*pi m", "s = 0.1π m"),
        ("M = 40 N*m", "M = 40 N·m"),
        ("sqrt(O1O^2 + OA^2)", "√(O<sub>1</sub>O² + OA²)"),
        ("type `v_B: 7.53 m/s`", "type <code>v_B: 7.53 m/s</code>"),
        ("the pin, spin, 8.1 variant 11", "the pin, spin, 8.1 variant 11"),
        ("a1 > g", "a<sub>1</sub> &gt; g"),
        ("T_1-2 = 0.9 G", "T<sub>1-2</sub> = 0.9 G"),
        ("r2 = 2*r3", "r<sub>2</sub> = 2 r<sub>3</sub>"),
        ("r2 = 2r3", "r<sub>2</sub> = 2r<sub>3</sub>"),
    ],
)
def test_typesetting(code: str, textbook_html: str) -> None:
    assert _html_text(code) == textbook_html


def test_unbalanced_backticks_are_an_error() -> None:
    with pytest.raises(ValueError, match="backticks"):
        textbook("a `b")


# --------------------------------------------------------------------------- every given on the sheet

SHOWN_AS = {"alpha": "α", "beta": "β", "delta": "δ", "m345": "m3/m4/m5", "ix": "i_x",
            "ix_prime": "i'_x", "ydot0": "ẏ0", "R_over_r": "R/r"}  # fmt: skip
"""The sheet's symbol of a column whose name is not the symbol."""
DERIVED = {"8.4": {"m1": "G1", "m2": "G2", "m3": "G3", "m4": "G4", "i2": "i2x", "i3": "i3x"}}
"""Scene parameters a task computes from one column (the mass from the weight G_k = m_k g)."""


def declared_givens(task: str, scene: object) -> list[str]:
    """Return every given the variant's data declare: the row's columns (8.1: the file's
    ``given``), 8.3's dimensions, relations, angles and ``quantities``, 8.4's and 8.6's parsed
    supplementary relations, and the assumed values that change an answer."""
    from dynagrade.tasks import t83, t85
    from dynagrade.tasks.t82.scene import COLUMNS, EXAMPLE_COLUMNS
    from dynagrade.tasks.t86.scene import GYRATIONS

    if task == "8.1":
        return list(scene.variant.given)  # type: ignore[attr-defined]
    variant, row = _variant_and_row(task, scene)
    flagged = [n for n, a in variant.assumed.items() if a.changes_answer]
    if task == "8.2":
        cols = [c for c in (*COLUMNS, *EXAMPLE_COLUMNS) if getattr(row, c) is not None]
    elif task == "8.3":
        cols = [n for n in t83.givens(row) if n != row.determine]
    elif task == "8.4":
        cols = [c for c in ("G1", "G2", "G3", "G4", "R_over_r", "i2x", "i3x", "f", "P")
                if getattr(row, c) is not None] + list(row.supplementary_parsed or {})  # fmt: skip
    elif task == "8.5":
        cols = t85.givens(row) + [c for c in ("y0", "ydot0") if getattr(row, c) is not None]
    else:  # f, b = "0": the sheet says there is none
        cols = [c for c in ("m1", "m2", "m3", "m4", "m5", "m6", "m7", *GYRATIONS, "f", "b")
                if getattr(row, c) not in (None, "0")]  # fmt: skip
        cols += [*(row.P or []), *(row.M or []), *(row.supplementary_parsed or {})]
    return cols + flagged


def relation_names(task: str, scene: object) -> set[str]:
    """Return the names 8.4's and 8.6's supplementary notes relate (``i4x = i3x``, ``m6 = m5``):
    the sheet may state them in words, in the data, the picture or the assumptions."""
    if task not in ("8.4", "8.6"):
        return set()
    _, row = _variant_and_row(task, scene)
    return set(row.supplementary_parsed or {})


def _variant_and_row(task: str, path: object):  # type: ignore[no-untyped-def]
    inner = tasks()[task].inner
    variant, _ = inner.hooks.model(path)
    return variant, inner.hooks.table(path.parent)[variant.variant]  # type: ignore[attr-defined]


def unseen(
    task: str, names: list[str], data: SheetData, relations: frozenset[str] | set[str] = frozenset()
) -> list[str]:
    """Return the names a student cannot find on the sheet: not a data row's symbol, nor a
    word of a data row's text (8.6's "Constant forces: P"); a related name (``relations``)
    may also be stated in the picture or the assumptions (8.6's "equal masses m6 = m5")."""
    from dynagrade.tasks.t81.scene import QUANTITIES

    symbols = {r.symbol for r in data.data}
    words = set(re.findall(r"[\w']+", " ".join(f"{r.symbol} {r.text}" for r in data.data)))
    prose = set(re.findall(r"[\w']+", " ".join([data.picture, *data.assumptions])))
    out = []
    for name in names:
        forms = {name, SHOWN_AS.get(name, name)}
        if task == "8.1" and name in QUANTITIES:
            forms.add(QUANTITIES[name].label)
        if name in relations:
            forms |= {f"{name}x"}  # 8.4's i4 is related as i4x
            if forms & (words | prose):
                continue
        if not (forms & symbols or forms & words):
            out.append(name)
    return out


def test_every_declared_given_is_on_the_sheet(sheets: list[Rendered]) -> None:
    """The row's columns (8.2's worked example: its roller, step radii and rod too), 8.3's
    ``quantities`` and the assumed values that change an answer: each is printed."""
    missing = {}
    for s in sheets:
        task = tasks()[s.task]
        scene = task.load(s.variant)
        names = declared_givens(s.task, scene)
        if gone := unseen(s.task, names, s.data, relation_names(s.task, scene)):
            missing[(s.task, s.variant)] = gone
    assert not missing


def unseen_letters(path: object, data: SheetData) -> list[str]:
    """Return the letters of an 8.6 key (its answers' parameters) that the sheet does not state:
    in its data (the table's symbol of an initial value, ``ẋ0`` for ``xdot0``; ``m`` in the
    masses 2m), its picture or its assumptions ("disks of radius r")."""
    from dynagrade.tasks.t86.scene import INITIAL_NAMES

    shown = {typed: table for table, typed in INITIAL_NAMES.items()}
    key = tasks()["8.6"].answer_key(path)
    letters = {p for a in key.answers.values() for p in getattr(a, "parameters", {})} - {"g"}
    text = " ".join([*(f"{r.symbol} {r.text}" for r in data.data), data.picture, *data.assumptions])
    masses = any(r.symbol.startswith("m") for r in data.data)
    return [n for n in sorted(letters)
            if not (re.search(rf"(?<![\w]){re.escape(shown.get(n, n))}(?![\w])", text)
                    or (n == "m" and masses))]  # fmt: skip


def test_every_parameter_comes_from_a_given(sheets: list[Rendered]) -> None:
    """Every parameter of a scene (8.2-8.6) is a declared given, an assumed value (one that
    cancels stays off the sheet: tests/test_assumed.py shows it cancels), a relation the sheet
    prints, the unknown, or computed from one column (DERIVED); 8.6's answers are in letters, so
    every letter of its key is on the sheet."""
    orphans = {}
    for s in sheets:
        if s.task == "8.1":
            continue
        inner = tasks()[s.task].inner
        path = inner.load(s.variant)
        variant, model = inner.hooks.model(path)
        row = inner.hooks.table(path.parent)[variant.variant]
        if s.task == "8.6":
            if gone := unseen_letters(path, s.data):
                orphans[(s.task, s.variant)] = gone
            continue
        known = set(declared_givens(s.task, path)) | set(variant.assumed) | {"g"}
        known |= set(getattr(row, "relations", None) or {})
        known |= {getattr(row, "determine", "")} | set(DERIVED.get(s.task, {}))
        if rest := sorted(set(model.scene.parameters) - known):
            orphans[(s.task, s.variant)] = rest
    assert not orphans


def test_authored_83_quantities_are_on_the_sheet() -> None:
    """The screw press of tests/scenes/screw83 gives its lead p as a quantity (6.283185307e-9
    m): the sheet prints it as 6.283185307·10⁻⁹ m, with the handle r and the load Q."""
    from pathlib import Path

    task = tasks()["8.3"]
    path = Path(__file__).parent / "scenes" / "screw83" / "handle.yaml"
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(task.inner, "figure", lambda scene: STUB_SVG)
        data = task.inner.sheet_data(path)
    rows = {r.symbol: r.text for r in data.data}
    assert rows["p"] == "6.283185307·10⁻⁹ m"
    assert rows["r"] == "25 cm" and rows["Q"] == "10000 N"
    assert not unseen("8.3", declared_givens("8.3", path), data)
    html = render_sheet(data, student_id=STUDENT.id, student_name=STUDENT.name,
                        answer_template="", fmt="html", figure_file="f.svg",
                        answer_file="a.yaml")  # fmt: skip
    assert "6.283185307·10⁻⁹ m" in html
