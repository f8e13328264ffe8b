"""Render students' homework sheets and the instructor's answer key (HTML or Markdown).

Generic across tasks: a task fills a :class:`~dynagrade.models.SheetData`; this module only
presents it, through the jinja2 templates in ``templates/`` (``sheet.*.j2``, ``key.*.j2``).

* HTML is autoescaped (a student name ``<script>`` is shown, never run); the figure SVG is the
  one piece of trusted markup and is inlined as is.  The page prints on A4, one sheet per page.
* Markdown is not autoescaped by jinja2; the templates pass every untrusted text (names, ids)
  through the ``md`` filter (a backslash before every character that could start markup or a
  tag: no HTML entities), and the answer template goes into a code fence longer than any
  backtick run in it.
* Text of the problem goes through :func:`textbook` (filters ``tex`` for HTML, ``mdtex`` for
  Markdown): the variant files' code notation set as a textbook does (√2 r, m/s², α, G₄;
  subscripts as ``<sub>`` in HTML, Unicode subscripts in Markdown where they exist).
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

from dynagrade.expr import round_decimals
from dynagrade.grading.compare import SYMBOLIC_BASES, format_sig
from dynagrade.models import AnswerKey, EquationsAnswer, ExpressionAnswer, SheetData
from dynagrade.resources import templates_dir
from dynagrade.units import ureg

Format = Literal["html", "md"]
FORMATS: tuple[Format, ...] = ("html", "md")
TEMPLATES = templates_dir()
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
    answer_file: str | None = None  # where the student's answer file is (answers/<task>/<id>.yaml)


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


# --------------------------------------------------------------------------- typesetting
#
# The variant files and task texts write symbols as the answer files do (``v_B = 2*v_A``,
# ``sqrt(2)*r``, ``m/s^2``, ``alpha``, ``G4``).  A sheet sets them as a textbook does
# (v_B = 2 v_A with B lowered, √2 r, m/s², α, G₄).  :func:`textbook` does that once, marking
# subscripts and code spans with control characters; the HTML and Markdown filters then render
# the marks.  Text between backticks is what a student types into the answer file: kept verbatim.

_SUB_OPEN, _SUB_CLOSE, _CODE_OPEN, _CODE_CLOSE = "\x01", "\x02", "\x03", "\x04"
_GREEK = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε", "theta": "θ",
    "lambda": "λ", "mu": "μ", "xi": "ξ", "pi": "π", "rho": "ρ", "tau": "τ", "phi": "φ",
    "psi": "ψ", "omega": "ω", "Delta": "Δ", "Omega": "Ω",
}  # fmt: skip
_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")
_SUBSCRIPT = dict(zip("0123456789aehijklmnoprstuvx-", "₀₁₂₃₄₅₆₇₈₉ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ₋", strict=True))
_LETTER = "A-Za-zα-ωΑ-Ωẋẏ"
_NOT_WORD_BEFORE = r"(?<![A-Za-z0-9_.\u0307\u0308α-ωΑ-Ω])"
_NOT_WORD_AFTER = r"(?![A-Za-z0-9_α-ωΑ-Ω])"


def _subscript(text: str) -> str:
    return f"{_SUB_OPEN}{text}{_SUB_CLOSE}"


def _sqrt(text: str) -> str:
    while True:
        m = re.search(r"sqrt\(([^()]*)\)", text)
        if m is None:
            return text
        inner = m[1].strip()
        simple = re.fullmatch(rf"[0-9.{_LETTER}]+", inner)
        text = text[: m.start()] + ("√" + inner if simple else f"√({inner})") + text[m.end() :]


def _point_name(m: re.Match[str]) -> str:
    return re.sub(r"([A-Z])(\d+)", lambda n: n[1] + _subscript(n[2]), m[0])


def _typeset_prose(text: str) -> str:
    text = _sqrt(text.replace("**", "^"))
    text = re.sub(
        r"\^(?:\((-?\d+)\)|(-?\d+))", lambda m: (m[1] or m[2]).translate(_SUPERSCRIPT), text
    )
    text = re.sub(r"(\d)\s*deg\b", "\\1°", text)
    text = re.sub(r"^deg$", "°", text)
    text = re.sub(r"\bN\s*\*\s*m\b", "N·m", text)
    text = re.sub(r"\s*\*\s*(?=π|pi\b)", "", text)
    text = re.sub(r"\s*\*\s*", " ", text)
    text = text.replace("!=", "≠").replace("<=", "≤").replace(">=", "≥")
    names = "|".join(_GREEK)
    text = re.sub(
        rf"(?<![A-Za-z])({names})(\d*)(?![A-Za-z0-9])",
        lambda m: _GREEK[m[1]] + (_subscript(m[2]) if m[2] else ""),
        text,
    )
    # v_A, i'_x, v_{B}, T_1-2: an explicit subscript.
    text = re.sub(
        rf"([{_LETTER}'\u0307])_(?:\{{([^{{}}]*)\}}|([A-Za-z0-9]+(?:-[A-Za-z0-9]+)*))",
        lambda m: m[1] + _subscript(m[2] or m[3]),
        text,
    )
    # Point names with numbered letters: O1D, OO1, O1A.
    text = re.sub(rf"{_NOT_WORD_BEFORE}[A-Z]*[A-Z]\d+[A-Z0-9]*{_NOT_WORD_AFTER}", _point_name, text)
    # A multiple of a numbered letter: 2r3.
    text = re.sub(
        r"(?<=\d)([a-zA-Z])(\d+)(?![A-Za-z0-9_])", lambda m: m[1] + _subscript(m[2]), text
    )
    # One letter and its number (and axis): m1, R2, i2x, ẏ0, φ1.
    return re.sub(
        rf"{_NOT_WORD_BEFORE}([{_LETTER}][\u0307\u0308]?)(\d+[xy]?){_NOT_WORD_AFTER}",
        lambda m: m[1] + _subscript(m[2]),
        text,
    )


def textbook(text: object) -> str:
    """Set code notation as a textbook does; subscripts and `code` spans are marked for the filters."""
    parts = str(text).split("`")
    if len(parts) % 2 == 0:
        raise ValueError(f"unbalanced backticks in sheet text: {text!r}")
    return "".join(
        _CODE_OPEN + part + _CODE_CLOSE if odd else _typeset_prose(part)
        for odd, part in ((i % 2 == 1, p) for i, p in enumerate(parts))
    )


def _html(text: object) -> Markup:
    """Typeset text for HTML: escaped, subscripts as <sub>, code spans as <code>."""
    out = str(html_escape(textbook(text)))
    out = out.replace(_SUB_OPEN, "<sub>").replace(_SUB_CLOSE, "</sub>")
    return Markup(out.replace(_CODE_OPEN, "<code>").replace(_CODE_CLOSE, "</code>"))


def _md_escape(text: str) -> str:
    """Escape Markdown: backslashes before every character that could start markup or a tag."""
    return re.sub(r"([\\`*_\[\]|#<&])", r"\\\1", text)


def _md_subscript(m: re.Match[str]) -> str:
    inner = m[1]
    if all(c in _SUBSCRIPT for c in inner):
        return "".join(_SUBSCRIPT[c] for c in inner)
    return f"<sub>{_md_escape(inner)}</sub>"


def _md_code(m: re.Match[str]) -> str:
    inner = m[1]
    fence = "`" * (max((len(r) for r in re.findall(r"`+", inner)), default=0) + 1)
    pad = " " if inner.startswith("`") or inner.endswith("`") else ""
    return f"{fence}{pad}{inner}{pad}{fence}"


def _md(text: object) -> str:
    """Typeset text for Markdown: escaped, Unicode subscripts (else <sub>), code spans kept."""
    pieces = re.split(
        f"({_SUB_OPEN}[^{_SUB_CLOSE}]*{_SUB_CLOSE}|{_CODE_OPEN}[^{_CODE_CLOSE}]*{_CODE_CLOSE})",
        textbook(text),
    )
    out = []
    for piece in pieces:
        if piece.startswith(_SUB_OPEN):
            out.append(_md_subscript(re.match(f"{_SUB_OPEN}(.*){_SUB_CLOSE}", piece, re.S)))  # type: ignore[arg-type]
        elif piece.startswith(_CODE_OPEN):
            out.append(_md_code(re.match(f"{_CODE_OPEN}(.*){_CODE_CLOSE}", piece, re.S)))  # type: ignore[arg-type]
        else:
            out.append(_md_escape(piece))
    # A leading > would open a block quote.
    return re.sub(r"^>", r"\\>", "".join(out))


def _md_plain(text: object) -> str:
    """Escape untrusted text (a student's name) for Markdown, without typesetting it."""
    return _md_escape(str(text))


def _schematic(svg: str) -> bool:
    """Tell whether a figure says it is drawn schematically (``data-scale="schematic"``)."""
    root = re.search(r"<svg\b[^>]*>", svg)
    return root is not None and 'data-scale="schematic"' in root[0]


def _fence(text: str) -> str:
    """Return a backtick fence longer than any run of backticks in ``text``."""
    longest = max((len(m) for m in re.findall(r"`+", text)), default=0)
    return "`" * max(3, longest + 1)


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
    env.filters["md"] = _md_plain  # untrusted text (names, ids): escaped, never typeset
    env.filters["mdtex"] = _md
    env.filters["fence"] = _fence
    env.filters["tex"] = _html
    env.filters["sub"] = _html  # the key's older name of the filter
    env.tests["schematic"] = _schematic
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
    answer_file: str | None = None,
) -> str:
    """Render one student's sheet; in Markdown the figure is the file ``figure_file``.

    ``answer_file`` is the answer file's path as the student finds it (``answers/8.1/17.yaml``).
    """
    sheet = StudentSheet(data, student_id, student_name, answer_template, figure_file, answer_file)
    return render_sheets([sheet], fmt=fmt)


def render_key(entries: Sequence[KeyEntry], *, fmt: Format, overview: Sequence[object] = ()) -> str:
    """Render the answer key: an overview table (``overview`` rows, see
    :class:`dynagrade.generate.KeyOverviewRow`), then one section per student, answers and steps.
    """
    return _render("key", fmt, entries=list(entries), overview=list(overview))


def _sig_numbers(expr: str) -> str:
    """Round every decimal in an expression to 4 significant figures (for display)."""
    return round_decimals(expr, lambda v: format_sig(v, SIGFIGS))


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
