"""What a figure must name, derived from the scene and the variant's text (title and picture).

* the points the text names: O, O1, A, B, C3, K ... (a point letter is one of ``ABCDEKO``, with
  an index; "OA", "AB", "O1D" name two points each; "A" opening a sentence is the article);
* the geometric givens: every parameter the geometry uses (radii, lengths, arms, positions,
  angles), never a radius of gyration, a coefficient or a force;
* the letters of forces as the sheet writes them: ``m4*g`` is the weight G4, ``P`` is P;
* what the text calls a body ("rod 6", "heavy thread 3", "cart 2"), where the scene alone does
  not say how it looks, and the bodies it names by their points, never by number ("the crank
  OA" of crank 1).
"""

from __future__ import annotations

import re

import sympy as sp

from dynagrade.scene.connections import Carried, CrankSlider, Fixed, Rolls, Screw, Slides, Thread
from dynagrade.scene.model import Scene

POINT = re.compile(r"^(?:[ABCDEKO]\d*)+$")
_PART = re.compile(r"[ABCDEKO]\d*")
GEOMETRIC_UNITS = {"m", "cm", "deg", "rad", "°"}


def named_points(text: str) -> list[str]:
    """Return the point letters the text names, in order of appearance (each once)."""
    out: list[str] = []
    for m in re.finditer(r"\b([A-Z][A-Z0-9]*)\b", text):
        token = m.group(1)
        if not POINT.match(token):
            continue
        if token == "A":
            before = text[: m.start()].rstrip()
            after = text[m.end() :]
            if (not before or before[-1] in ".:;!?(") and re.match(r"\s+[a-z]", after):
                continue  # the article
        for part in _PART.findall(token):
            if part not in out:
                out.append(part)
    return out


def named_pairs(text: str) -> list[tuple[str, str]]:
    """Return the two-point names of the text ("OA", "AB", "O1D") as pairs of letters."""
    out: list[tuple[str, str]] = []
    for m in re.finditer(r"\b([A-Z][A-Z0-9]*)\b", text):
        parts = _PART.findall(m.group(1))
        if POINT.match(m.group(1)) and len(parts) == 2 and (parts[0], parts[1]) not in out:
            out.append((parts[0], parts[1]))
    return out


def _names(expr: object) -> set[str]:
    if expr is None or isinstance(expr, bool):
        return set()
    try:
        return {str(s) for s in sp.sympify(str(expr)).free_symbols}
    except (sp.SympifyError, TypeError):
        return set()


def geometric_parameters(scene: Scene) -> list[str]:
    """Return the parameters (in the scene's order) a length or angle of the drawing uses."""
    used: set[str] = set()
    for b in scene.bodies:
        used |= _names(b.radius) | _names(b.length)
    for c in scene.connections:
        for key in ("x", "y", "angle", "radius", "pin", "pin_angle", "length", "ra", "rb"):
            used |= _names(getattr(c, key, None))
        if isinstance(c, Thread):
            for seg in c.segments:
                used |= _names(seg.angle) | _names(seg.a.radius) | _names(seg.b.radius)
        if isinstance(c, Screw):  # the lead, named beside the threaded shaft
            used |= _names(c.pitch)
    for f in scene.forces:
        for key in ("angle", "radius", "at", "to_radius", "to_angle"):
            used |= _names(getattr(f, key, None))
    units = scene.parameters
    return [n for n in units if n in used and units[n].strip() in GEOMETRIC_UNITS]


def sheet_names(scene: Scene, text: str) -> dict[str, str]:
    """Return the bodies the text calls by their points instead of their number: the hub "1" on
    the fixed axle O of "the crank OA" when the text never says "1" and OA is a given (or a
    body) of the scene.  The figure labels such a body by that name (and its length once)."""
    crank = re.search(r"\b(?:crank|lever)\s+((?:[ABCDEKO]\d*){2})\b", text)
    if crank is None or not (crank[1] in scene.parameters
                             or any(b.name == crank[1] for b in scene.bodies)):  # fmt: skip
        return {}
    fixed = {c.body for c in scene.connections if isinstance(c, Fixed)}
    cranks = {c.crank for c in scene.connections if isinstance(c, CrankSlider)}
    out: dict[str, str] = {}
    for b in scene.bodies:
        own = re.search(rf"(?<![\w.,]){re.escape(b.name)}(?![\w.,])", text)
        if b.name.isdigit() and own is None and b.name in fixed and (b.name in cranks or not out):
            out = {b.name: crank[1]}  # one crank: the crank-slider's, else the one fixed hub
    return out


def force_letter(magnitude: object) -> tuple[str, str]:
    """Return (data-name, printed text) of a force or couple: ``m4*g`` is G4 (printed G₄)."""
    from dynagrade.scene.figure_svg import pretty

    text = str(magnitude).replace(" ", "")
    m = re.fullmatch(r"(?:m(\w*)\*g|g\*m(\w*))", text)
    if m:
        name = "G" + (m.group(1) or m.group(2) or "")
        return name, pretty(name)
    m = re.fullmatch(r"-?([A-Za-z]\w*)", text)
    if m:
        return m.group(1), pretty(m.group(1))
    return text, pretty(text)


def called(text: str, body: str) -> str | None:
    """Return what the text calls body ``body`` ("rod", "thread", "cart", "plate" ...), if it
    says "<word> <body>" with one of the words of a drawn kind."""
    kinds = {"rod": "rod", "bar": "rod", "beam": "rod", "lever": "rod", "thread": "thread",
             "rope": "thread", "chain": "thread", "cart": "cart", "trolley": "cart",
             "carriage": "cart", "plate": "plate", "prism": "prism", "wedge": "prism",
             "slab": "plate", "platform": "plate"}  # fmt: skip
    for word, kind in kinds.items():
        if re.search(rf"\b{word}s?\s+{re.escape(body)}\b", text, re.IGNORECASE):
            return kind
    return None


def carriers(scene: Scene) -> dict[str, list[str]]:
    """Return, per body, the bodies riding on it (on its face, on its axle, pinned to it)."""
    out: dict[str, list[str]] = {}
    for c in scene.connections:
        carrier = c.carrier if isinstance(c, (Slides, Rolls, Carried)) else None
        if carrier is not None:
            out.setdefault(carrier, []).append(c.body)  # type: ignore[union-attr]
    return out
