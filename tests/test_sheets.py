"""Rendering of students' sheets and of the answer key (HTML and Markdown)."""

from __future__ import annotations

import re
from html.parser import HTMLParser

import jinja2
import pytest

from dynagrade.models import (
    AnswerKey,
    AskedRow,
    DataRow,
    DerivationStep,
    ExpressionAnswer,
    QuantityAnswer,
    SheetData,
)
from dynagrade.sheets import KeyEntry, KeyRow, environment, key_entry, render_key, render_sheet

SVG = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><text x="1" y="5">A</text></svg>'
TEMPLATE = 'id: "2023-017"\ntask: 8.1\nvariant: 1\nanswers:\n  tau: \n  h: \n'


def sheet_data(**changes: object) -> SheetData:
    fields = dict(
        task="8.1",
        task_title="Motion of a particle under constant forces",
        variant="1",
        statement="A body slides from rest down the incline AB and lands at C. Find τ and h.",
        scheme_title="A body slides down the incline AB and lands on the slope BD",
        picture="AB falls to B at alpha; BD falls at beta.",
        figure_svg=SVG,
        data=(
            DataRow(symbol="α", text="30°"),
            DataRow(symbol="v_A", text="0 m/s"),
            DataRow(symbol="f", text="0.2"),
            DataRow(symbol="i3y", text="sqrt(2)*r", note="assumed: figure lost"),
            DataRow(symbol="", text="v_B = 2*v_A"),
        ),
        asked=(
            AskedRow(name="tau", symbol="τ", meaning="time of motion along AB", unit="s"),
            AskedRow(name="h", symbol="h", meaning="height of B above C", unit="m"),
        ),
        assumptions=("The landing plane BD passes through the edge B.",),
        answer_help="Write one number per line after the colon, with its unit: `tau: 2.5 s`.",
        unknown=("P != 0 is unknown (not asked)",),
        key_notes=("f: printed '0,2': decimal comma",),
    )
    return SheetData(**(fields | changes))


class _Strict(HTMLParser):
    """Collect unbalanced tags (html.parser itself never raises)."""

    VOID = frozenset({"meta", "br", "img", "hr", "link", "input", "col"})

    def __init__(self) -> None:
        super().__init__()
        self.stack: list[str] = []
        self.errors: list[str] = []

    def handle_starttag(self, tag: str, attrs: list) -> None:
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_startendtag(self, tag: str, attrs: list) -> None:
        pass

    def handle_endtag(self, tag: str) -> None:
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes <{self.stack[-1] if self.stack else None}>")
        else:
            self.stack.pop()


def well_formed(html: str) -> None:
    parser = _Strict()
    parser.feed(html)
    parser.close()
    assert not parser.errors, parser.errors
    assert not parser.stack, parser.stack


def render(fmt: str, name: str = "Anna Petrova", **kw: object) -> str:
    return render_sheet(
        sheet_data(), student_id="2023-017", student_name=name, answer_template=TEMPLATE,
        fmt=fmt, answer_file="answers/8.1/2023-017.yaml", **kw,
    )  # fmt: skip


@pytest.mark.parametrize("fmt", ["html", "md"])
def test_sheet_shows_everything(fmt: str) -> None:
    text = render(fmt, figure_file="fig_v01.svg")
    for piece in (
        "Anna Petrova",
        "2023-017",
        "Task 8.1",
        "30°",
        "0.2",
        "= √2 r",
        "(assumed: figure lost)",
        "P ≠ 0 is unknown (not asked)",
        "answers/8.1/2023-017.yaml",
        "The book's figure is lost; the drawing is reconstructed from the text.",
        "passes through the edge B",
        "Write one number per line",
        "time of motion",
    ):
        assert piece in text, piece
    assert "answers:\n  tau: \n  h: \n" in text
    assert "decimal comma" not in text  # a transcription note: the key's only
    if fmt == "html":
        well_formed(text)
        assert SVG in text  # the figure is inline
        assert "v<sub>A</sub> = 0 m/s" in text
        assert "<li>v<sub>B</sub> = 2 v<sub>A</sub></li>" in text
        assert "<code>tau: 2.5 s</code>" in text
        assert "@page" in text and "size: A4" in text and "<pre" in text
        assert "http" not in text.replace('xmlns="http://www.w3.org/2000/svg"', "")
    else:
        assert "](fig_v01.svg)" in text
        assert "v<sub>A</sub> = 0 m/s" in text
        assert "- v<sub>B</sub> = 2 v<sub>A</sub>\n" in text
        assert "i₃<sub>y</sub>" not in text and "i<sub>3y</sub> = √2 r" in text
        assert "`tau: 2.5 s`" in text


def test_markdown_without_figure_file_says_so() -> None:
    assert "figure is printed on the HTML sheet" in render("md")


def test_html_escapes_the_student_name() -> None:
    text = render("html", name="<script>alert(1)</script>")
    assert "<script>" not in text
    assert "&lt;script&gt;" in text
    well_formed(text)


def test_markdown_escapes_the_student_name() -> None:
    text = render("md", name="<script>*x*</script>")
    assert re.search(r"(?<!\\)<script", text) is None
    assert "\\<script>" in text and "\\*x\\*" in text and "&lt;" not in text


def test_answer_template_fence_survives_backticks() -> None:
    text = render_sheet(sheet_data(), student_id="1", student_name="A", fmt="md",
                        answer_template="a: ```x```\n")  # fmt: skip
    assert "````text\na: ```x```\n````" in text


def test_missing_field_is_an_error() -> None:
    template = environment().get_template("sheet.html.j2")
    with pytest.raises(jinja2.UndefinedError):
        template.render(course="C", sheets=[{"data": sheet_data(), "student_id": "1"}])


def test_unknown_format_is_refused() -> None:
    with pytest.raises(ValueError, match="unknown format"):
        render("pdf")


def make_key() -> AnswerKey:
    return AnswerKey(
        task="8.1", variant="1", scene_hash="abc", method="exact",
        answers={
            "tau": QuantityAnswer(name="tau", label="τ", value=2.4977232, unit="s", display_unit="s"),
            "alpha": QuantityAnswer(name="alpha", label="α", value=0.5230245, unit="rad",
                                    display_unit="deg"),
            "path_BC": ExpressionAnswer(name="path_BC", label="y(x)", expr="x + 0.0981000*x^2",
                                        variable="x", unit="m", domain=(0.0, 5.0)),
        },
        steps=(DerivationStep(text="a = g(sin α − f cos α) = 3.206 m/s²"),),
    )  # fmt: skip


@pytest.mark.parametrize("fmt", ["html", "md"])
def test_key(fmt: str) -> None:
    entry = key_entry(make_key(), sheet_data(), student_id="2023-017", student_name="Anna Petrova")
    assert entry.answers == (
        KeyRow("τ", "2.498", "s"), KeyRow("α", "29.97", "deg"), KeyRow("y(x)", "x + 0.09810*x^2", "m"),
    )  # fmt: skip
    other = KeyEntry(
        "2023-018", "<b>Ivan</b>", sheet_data(variant="2"), (KeyRow("h", "1.175", "m"),)
    )
    text = render_key([entry, other], fmt=fmt)
    for piece in (
        "Anna Petrova",
        "2023-017",
        "variant 1",
        "variant 2",
        "2.498",
        "29.97",
        "0.09810",
        "3.206 m/s²",
        "1.175",
        "decimal comma",
        "Transcription notes",
    ):
        assert piece in text, piece
    assert "<b>Ivan</b>" not in text
    if fmt == "html":
        well_formed(text)
        assert text.count('<section class="sheet key"') == 2


def test_sheet_with_a_real_figure_is_well_formed() -> None:
    from dynagrade.tasks.t81.figure import draw
    from dynagrade.tasks.t81.solver import VARIANTS_DIR, load_scene, solve

    svg = draw(solve(load_scene(VARIANTS_DIR / "example.yaml"), "numeric"))
    text = render_sheet(sheet_data(figure_svg=svg), student_id="1", student_name="A",
                        answer_template=TEMPLATE, fmt="html")  # fmt: skip
    well_formed(text)
    assert svg in text
