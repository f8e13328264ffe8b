"""Normalise the notation students really use before an answer is read.

The book is used in Ukrainian and Russian, so answers arrive with Cyrillic units (GOST
abbreviations: ``9.84 м/с``, ``2.05 кН``) and with Cyrillic letters that look like Latin ones
(``0.268*х`` with a Cyrillic х).  Both are mapped to their Latin meaning and a note says so, so
the student sees what was read.  Other notation handled here:

* quantities: ``º`` (U+00BA) and ``˚`` (U+02DA) as the degree sign ``°``; ``·10^`` and ``×10^``
  (the book's ``3.21·10^-1``) as ``*10^``; ``·`` between a number and its unit as a space;
* expressions: decimal commas between digits (``0,268*x``), ``·``/``×`` as ``*``, ``π`` as ``pi``,
  and implicit products where they are unambiguous: a number or ``)`` directly followed by a
  letter or ``(`` (``0.268x``, ``2(x+1)``, ``(x+1)(x-1)``), never inside a name (``x1``) or a
  number (``2e-3``).

Nothing here evaluates anything: it only rewrites text, which :mod:`dynagrade.expr` then parses.
"""

from __future__ import annotations

import re

MAX_TEXT = 4000
"""Longer text is returned unchanged: the readers reject it as too long without this work."""

GOST_UNITS = {
    "м": "m",
    "см": "cm",
    "мм": "mm",
    "км": "km",
    "с": "s",
    "мин": "min",
    "ч": "h",
    "кг": "kg",
    "г": "g",
    "т": "t",
    "Н": "N",
    "кН": "kN",
    "мН": "mN",
    "Дж": "J",
    "кДж": "kJ",
    "Вт": "W",
    "кВт": "kW",
    "рад": "rad",
    "град": "deg",
    "Гц": "Hz",
}
"""Cyrillic (GOST 8.417) unit abbreviations and their Latin (SI) spelling."""
GOST_PHRASES = {"об/мин": "rpm", "об/с": "rps"}
"""Units written with a slash that are one name in pint (revolutions per minute/second)."""

LOOKALIKES = str.maketrans(
    {
        "а": "a", "е": "e", "о": "o", "р": "p", "с": "c", "у": "y", "х": "x", "к": "k",
        "м": "m", "т": "t", "і": "i", "А": "A", "В": "B", "Е": "E", "К": "K", "М": "M",
        "Н": "H", "О": "O", "Р": "P", "С": "C", "Т": "T", "Х": "X", "І": "I",
    }
)  # fmt: skip
"""Cyrillic letters that look like Latin ones, as they are read in an expression."""
_UNIT_LETTERS = str.maketrans(
    {"м": "m", "с": "s", "г": "g", "ч": "h", "т": "t", "Н": "N", "к": "k"}
)
"""Single Cyrillic letters inside a unit word, by their GOST meaning (``kг`` -> ``kg``)."""

_CYRILLIC = re.compile("[\u0400-\u04ff]")
_WORD = re.compile(r"[^\W\d_]+")
_DEGREE_SIGNS = str.maketrans({"º": "°", "˚": "°"})
_TIMES_TEN = re.compile(r"\s*[·×]\s*(?=10\s*\^)")
_TIMES_UNIT = re.compile(r"(?<=\d)\s*[·×]\s*(?=[^\W\d_])")
_DECIMAL_COMMA = re.compile(r"(?<=\d),(?=\d)")
_TOKEN = re.compile(
    r"(?P<number>(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)|(?P<name>[A-Za-z_]\w*)|(?P<other>\S)|\s+"
)


def has_cyrillic(text: str) -> bool:
    """Tell whether ``text`` holds a Cyrillic letter."""
    return _CYRILLIC.search(text) is not None


def quantity_text(text: str) -> tuple[str, tuple[str, ...]]:
    """Return a "value unit" text in the notation the quantity reader knows, and notes."""
    if len(text) > MAX_TEXT:
        return text, ()
    out = text.translate(_DEGREE_SIGNS)
    out = _TIMES_TEN.sub("*", out)
    out = _TIMES_UNIT.sub(" ", out)
    notes: list[str] = []
    if has_cyrillic(out):
        latin = cyrillic_units(out)
        notes.append(f"read the Cyrillic {text.strip()!r} as {latin.strip()!r}")
        out = latin
    return out, tuple(notes)


def cyrillic_units(text: str) -> str:
    """Map Cyrillic unit names (GOST) in ``text`` to Latin ones; unknown words stay as they are."""
    for phrase, latin in GOST_PHRASES.items():
        text = text.replace(phrase, latin)

    def word(match: re.Match[str]) -> str:
        run = match.group()
        if not has_cyrillic(run):
            return run
        if run in GOST_UNITS:
            return GOST_UNITS[run]
        return run.translate(_UNIT_LETTERS).translate(LOOKALIKES)  # rаd with a Cyrillic а

    return _WORD.sub(word, text)


def expression_text(text: str) -> tuple[str, tuple[str, ...]]:
    """Return an expression in the notation of :mod:`dynagrade.expr`, and notes."""
    if len(text) > MAX_TEXT:
        return text, ()
    notes: list[str] = []
    out = text.replace("\u2212", "-").replace("\u00a0", " ")
    if has_cyrillic(out):
        latin = out.translate(LOOKALIKES)
        if latin != out:
            letters = sorted({c for c in out if has_cyrillic(c) and c.translate(LOOKALIKES) != c})
            notes.append(
                "read the Cyrillic letter"
                + ("s " if len(letters) > 1 else " ")
                + ", ".join(f"{c!r} as {c.translate(LOOKALIKES)!r}" for c in letters)
            )
        out = latin
    out = _DECIMAL_COMMA.sub(".", out)
    out = out.replace("·", "*").replace("×", "*").replace("π", "pi")
    return implicit_products(out), tuple(notes)


def implicit_products(text: str) -> str:
    """Insert ``*`` where a number or ``)`` is directly followed by a name or ``(``."""
    pieces: list[str] = []
    previous = ""  # kind of the previous token: number, name, close, other
    for match in _TOKEN.finditer(text):
        kind = match.lastgroup
        token = match.group()
        if kind is None:  # white space: kept, but it does not separate a product
            pieces.append(token)
            continue
        opening = kind == "name" or token == "("
        if opening and previous in ("number", "close"):
            pieces.append("*")
        pieces.append(token)
        previous = "close" if token == ")" else (kind if kind in ("number", "name") else "other")
    return "".join(pieces)
