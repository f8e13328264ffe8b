"""Render students' homework sheets and the instructor's answer key (HTML or Markdown).

Generic across tasks: a task fills a :class:`~dynagrade.models.SheetData`; this module only
presents it, through the jinja2 templates in ``templates/`` (``sheet.*.j2``, ``key.*.j2``).

* HTML is autoescaped (a student name ``<script>`` is shown, never run); the figure SVG is the
  one piece of trusted markup and is inlined as is.  The page prints on A4, one sheet per page.
* Markdown is not autoescaped by jinja2; the templates pass every untrusted text through the
  ``md`` filter (HTML special characters and Markdown emphasis escaped), and the answer template
  goes into a code fence longer than any backtick run in it.
* A missing field is an error (``StrictUndefined``), never an empty cell.

The key takes :class:`KeyEntry` records: the answers already as text rows (symbol, value, unit),
so that the key shows exactly what the instructor should read.  :func:`key_rows` builds them from
an :class:`~dynagrade.models.AnswerKey`, converting to the sheet's units and rounding to 4
significant figures (display only: grading always uses the full-precision key).
"""

from __future__ import annotations

import functools
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import jinja2
from markupsafe import Markup
from markupsafe import escape as html_escape

from dynagrade.grading.compare import SYMBOLIC_BASES, format_sig
from dynagrade.models import AnswerKey, EquationsAnswer, ExpressionAnswer, SheetData
from dynagrade.units import ureg

Format = Literal["html", "md"]
FORMATS: tuple[Format, ...] = ("html", "md")
TEMPLATES = Path(__file__).resolve().parents[1] / "templates"
COURSE = "Theoretical Mechanics (after Dolgov), Dynamics"
SIGFIGS = 4


@dataclass(frozen=True)
class StudentSheet:
    """One student's sheet: the variant's data and who it is for."""

    data: SheetData
    student_id: str
    student_name: str
    answer_template: str
    figure_file: str | None = None  # Markdown only: the SVG file the sheet links to


@dataclass(frozen=True)
class KeyRow:
    """One answer as the key prints it: ``τ = 2.498 s``."""

    symbol: str
    value_text: str
    unit: str


@dataclass(frozen=True)
class KeyEntry:
    """One student's (or one variant's) section of the answer key."""

    student_id: str
    student_name: str
    data: SheetData
    answers: tuple[KeyRow, ...]
    steps: tuple[str, ...] = ()


def _md(text: object) -> str:
    """Escape text for Markdown: HTML specials as entities, emphasis and links with backslashes."""
    out = str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return re.sub(r"([\\`*_\[\]|#])", r"\\\1", out)


def _fence(text: str) -> str:
    """Return a backtick fence longer than any run of backticks in ``text``."""
    longest = max((len(m) for m in re.findall(r"`+", text)), default=0)
    return "`" * max(3, longest + 1)


def _sub(text: object) -> Markup:
    """Escape text for HTML and set ``v_A`` as v<sub>A</sub>."""
    return Markup(re.sub(r"_([A-Za-z0-9]+)", r"<sub>\1</sub>", str(html_escape(str(text)))))


@functools.cache
def environment(directory: Path = TEMPLATES) -> jinja2.Environment:
    """Return the jinja2 environment of the sheets (strict, HTML autoescaped)."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(directory),
        autoescape=jinja2.select_autoescape(enabled_extensions=("html", "html.j2")),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["md"] = _md
    env.filters["fence"] = _fence
    env.filters["sub"] = _sub
    env.globals["css"] = Markup((directory / "_style.css").read_text(encoding="utf-8"))
    return env


def _render(name: str, fmt: Format, **context: object) -> str:
    if fmt not in ("html", "md"):
        raise ValueError(f"unknown format {fmt!r}; expected 'html' or 'md'")
    return environment().get_template(f"{name}.{fmt}.j2").render(course=COURSE, **context)


def render_sheets(sheets: Sequence[StudentSheet], *, fmt: Format) -> str:
    """Render several sheets into one document (HTML: one A4 page per sheet)."""
    return _render("sheet", fmt, sheets=list(sheets))


def render_sheet(
    data: SheetData,
    *,
    student_id: str,
    student_name: str,
    answer_template: str,
    fmt: Format,
    figure_file: str | None = None,
) -> str:
    """Render one student's sheet; in Markdown the figure is the file ``figure_file``."""
    sheet = StudentSheet(data, student_id, student_name, answer_template, figure_file)
    return render_sheets([sheet], fmt=fmt)


def render_key(entries: Sequence[KeyEntry], *, fmt: Format, overview: Sequence[object] = ()) -> str:
    """Render the answer key: an overview table (``overview`` rows, see
    :class:`dynagrade.generate.KeyOverviewRow`), then one section per student, answers and steps.
    """
    return _render("key", fmt, entries=list(entries), overview=list(overview))


def _sig_numbers(expr: str) -> str:
    """Round every decimal in an expression to 4 significant figures (for display)."""
    return re.sub(r"\d+\.\d+(?:[eE][+-]?\d+)?", lambda m: format_sig(float(m[0]), SIGFIGS), expr)


def key_rows(key: AnswerKey, symbols: dict[str, str] | None = None) -> tuple[KeyRow, ...]:
    """Return the key's answers as rows in the sheet's units, with 4 significant figures.

    ``symbols`` maps an answer name to the symbol to print (default: the answer's label).
    """
    rows = []
    for name, ans in key.answers.items():
        symbol = (symbols or {}).get(name, ans.label)
        if isinstance(ans, ExpressionAnswer):
            rows.append(KeyRow(symbol, _sig_numbers(ans.expr), ans.unit))
            continue
        if isinstance(ans, EquationsAnswer):
            rows.append(KeyRow(symbol, ";  ".join(ans.equations), ""))
            continue
        unit, value = ans.display_unit, ans.value
        if ans.unit in SYMBOLIC_BASES:
            unit = ans.unit
        elif ans.unit != unit:
            value = float(
                ureg.Quantity(value, ans.unit or "dimensionless").to(unit or "dimensionless").m
            )
        rows.append(KeyRow(symbol, format_sig(value, SIGFIGS), unit))
    return tuple(rows)


def key_entry(
    key: AnswerKey, data: SheetData, *, student_id: str = "", student_name: str = ""
) -> KeyEntry:
    """Build a :class:`KeyEntry` from an :class:`AnswerKey` and the sheet the student got."""
    return KeyEntry(student_id, student_name, data, key_rows(key), tuple(s.text for s in key.steps))
