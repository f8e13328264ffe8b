"""The figure checker: each contract property on small hand-written SVGs, passing and failing."""

from __future__ import annotations

import math
from collections.abc import Callable

import pytest

from dynagrade import figcheck as fc

NS = 'xmlns="http://www.w3.org/2000/svg"'


def svg(body: str, w: int = 200, h: int = 100, extra: str = "") -> str:
    """Return a 200 x 100 figure around ``body`` (a white paper rect first)."""
    return (
        f'<svg {NS} width="{w}" height="{h}" viewBox="0 0 {w} {h}" fill="none" stroke="black"'
        f"{extra}>"
        f'<rect x="0" y="0" width="{w}" height="{h}" fill="white" stroke="none"/>{body}</svg>'
    )


def label(
    name: str, x: float, y: float, text: str | None = None, size: float = 12, anchor: str = "start"
) -> str:
    return (
        f'<text data-role="label" data-name="{name}" x="{x}" y="{y}" font-size="{size}" '
        f'text-anchor="{anchor}">{text if text is not None else name}</text>'
    )


DISC = '<g data-role="body" data-name="{n}"><circle cx="{x}" cy="{y}" r="{r}" fill="{f}"/></g>'
WALL = '<g data-role="support" data-name="wall"><rect x="0" y="0" width="10" height="100" fill="{f}"/></g>'
ARROW = (
    '<g data-role="coordinate" data-name="x"><line x1="20" y1="90" x2="60" y2="90"/>'
    '<polygon points="60,90 54,87 54,93" fill="black"/></g>'
)


ARC = (  # a dashed level and an arc of radius 20 at (100, 50), from 0 to 30 deg
    '<g data-role="angle" data-name="alpha"><line x1="100" y1="50" x2="130" y2="50" '
    'stroke-dasharray="3 3"/><path d="M 120,50 A 20 20 0 0 0 117.32,40"/></g>'
)


def disc(n: str, x: float, y: float, r: float, fill: str = "white") -> str:
    return DISC.format(n=n, x=x, y=y, r=r, f=fill)


def thread(x1: float, y1: float, x2: float, y2: float, extra: str = "") -> str:
    return (
        f'<line data-role="thread" data-name="T#0" x1="{x1}" y1="{y1}" x2="{x2}" y2="{y2}"{extra}/>'
    )


def root_of(text: str):
    root, problems = fc.parse(text)
    assert root is not None, problems
    return root


Check = Callable[..., list[str]]
CASES: list[tuple[str, Check, str, str | None]] = [
    # (case, check, svg, a word of the expected problem; None: no problem)
    ("canvas ok", fc.check_canvas, svg(""), None),
    (
        "canvas width differs from viewBox",
        fc.check_canvas,
        svg("").replace('width="200"', 'width="400"', 1),
        "differ",
    ),
    ("canvas too large", fc.check_canvas, svg("", w=700), "larger"),
    ("canvas viewBox offset", fc.check_canvas, svg("").replace("0 0 200", "5 0 200"), "viewBox"),
    ("roles ok", fc.check_roles, svg(disc("1", 50, 50, 20) + label("1", 45, 55)), None),
    ("roles missing", fc.check_roles, svg('<circle cx="50" cy="50" r="20"/>'), "no data-role"),
    (
        "roles unknown",
        fc.check_roles,
        svg('<g data-role="wheel" data-name="1"><circle cx="5" cy="5" r="2"/></g>'),
        "not one of",
    ),
    (
        "roles no name",
        fc.check_roles,
        svg('<g data-role="body"><circle cx="5" cy="5" r="2"/></g>'),
        "no data-name",
    ),
    (
        "roles: a text must be a label",
        fc.check_roles,
        svg(
            '<g data-role="dimension" data-name="d"><text x="1" y="20" font-size="12">d</text></g>'
        ),
        "not 'label'",
    ),
    (
        "roles: a label group's text",
        fc.check_roles,
        svg('<g data-role="label" data-name="d"><text x="1" y="20" font-size="12">d</text></g>'),
        None,
    ),
    (
        "roles paper must be unstroked",
        fc.check_roles,
        svg("").replace('stroke="none"/>', "/>"),
        "no data-role",
    ),
    ("unsupported: none", fc.check_unsupported, svg(disc("1", 50, 50, 20)), None),
    ("unsupported: use", fc.check_unsupported, svg('<use href="#wheel"/>'), "cannot be checked"),
    (
        "transform translate/rotate",
        fc.check_transforms,
        svg('<g transform="translate(3 4) rotate(30, 5, 5)"/>'),
        None,
    ),
    (
        "transform scale forbidden",
        fc.check_transforms,
        svg('<g transform="scale(2)"/>'),
        "only translate",
    ),
    (
        "transform matrix forbidden",
        fc.check_transforms,
        svg('<g transform="matrix(1 0 0 1 0 0)"/>'),
        "only translate",
    ),
    (
        "transform garbage",
        fc.check_transforms,
        svg('<g transform="translate(1) xyz"/>'),
        "cannot read",
    ),
    # a small wheel drawn after the big one on its axle stays visible; drawn before, it is hidden
    (
        "covered: small after big",
        fc.check_covered_bodies,
        svg(disc("1", 50, 50, 30) + disc("2", 50, 50, 10)),
        None,
    ),
    (
        "covered: small before big",
        fc.check_covered_bodies,
        svg(disc("2", 50, 50, 10) + disc("1", 50, 50, 30)),
        "body 2",
    ),
    (
        "covered: later one unfilled",
        fc.check_covered_bodies,
        svg(disc("2", 50, 50, 10) + disc("1", 50, 50, 30, "none")),
        None,
    ),
    (
        "covered: partly",
        fc.check_covered_bodies,
        svg(disc("2", 75, 50, 10) + disc("1", 50, 50, 30)),
        None,
    ),
    (
        "covered: same size",
        fc.check_covered_bodies,
        svg(disc("2", 50, 50, 30) + disc("1", 50, 50, 30)),
        "body 2",
    ),
    (
        "covered: translucent",
        fc.check_covered_bodies,
        svg(
            disc("2", 50, 50, 10)
            + disc("1", 50, 50, 30).replace("<circle", '<circle fill-opacity="0.5"')
        ),
        None,
    ),
    (
        "covered: by a support",
        fc.check_covered_bodies,
        svg(disc("2", 5, 50, 4) + WALL.format(f="white")),
        "body 2",
    ),
    (
        "covered: two later pieces",
        fc.check_covered_bodies,
        svg(disc("2", 50, 50, 10) + disc("1", 40, 50, 16) + disc("3", 60, 50, 16)),
        "body 2",
    ),
    (
        "covered: rod (a line) under a plate",
        fc.check_covered_bodies,
        svg(
            '<g data-role="body" data-name="6"><line x1="20" y1="50" x2="40" y2="50"/></g><g data-role="body" data-name="3"><rect x="10" y="40" width="40" height="20" fill="white"/></g>'
        ),
        "body 6",
    ),
    (
        "covered: moved away by translate",
        fc.check_covered_bodies,
        svg(f'<g transform="translate(100 0)">{disc("2", 50, 50, 10)}</g>' + disc("1", 50, 50, 30)),
        None,
    ),
    (
        "covered: moved under by translate",
        fc.check_covered_bodies,
        svg(
            f'<g transform="translate(-100 0)">{disc("2", 150, 50, 10)}</g>' + disc("1", 50, 50, 30)
        ),
        "body 2",
    ),
    (
        "covered: rotated out from under",
        fc.check_covered_bodies,
        svg(
            f'<g transform="rotate(180 100 50)">{disc("2", 50, 50, 10)}</g>' + disc("1", 50, 50, 30)
        ),
        None,
    ),
    (
        "thread: on outlines",
        fc.check_thread_ends,
        svg(disc("1", 50, 50, 20) + disc("2", 150, 50, 20) + thread(50, 30, 150, 30.8)),
        None,
    ),
    (
        "thread: end in the air",
        fc.check_thread_ends,
        svg(disc("1", 50, 50, 20) + thread(50, 30, 150, 30)),
        "from any body",
    ),
    (
        "thread: end at the centre, not the outline",
        fc.check_thread_ends,
        svg(disc("1", 50, 50, 20) + thread(50, 30, 50, 50)),
        "20.0 px",
    ),
    (
        "thread: end 1.5 px off",
        fc.check_thread_ends,
        svg(
            disc("1", 50, 50, 20)
            + thread(50, 30, 50, 88.5)
            + WALL.format(f="none").replace(
                'y="0" width="10" height="100"', 'y="90" width="200" height="10"'
            )
        ),
        "1.5 px",
    ),
    (
        "thread: to a support",
        fc.check_thread_ends,
        svg(WALL.format(f="white") + disc("1", 50, 50, 20) + thread(10, 50, 30, 50)),
        None,
    ),
    (
        "thread: wrap arc path",
        fc.check_thread_ends,
        svg(
            disc("1", 50, 50, 20)
            + '<path data-role="thread" data-name="T#1" d="M 30,50 A 20 20 0 0 1 50,30"/>'
        ),
        None,
    ),
    (
        "thread: rotated into place",
        fc.check_thread_ends,
        svg(
            disc("1", 50, 50, 20)
            + f'<g transform="rotate(90 50 50)">{thread(50, 30, 50, 10)}</g>'
            + disc("2", 100, 50, 10)
        ),
        None,
    ),
    (
        "thread: rotated away",
        fc.check_thread_ends,
        svg(
            disc("1", 50, 50, 20)
            + f'<g transform="rotate(45 50 50)">{thread(50, 30, 50, 10)}</g>'
            + disc("2", 100, 50, 10)
        ),
        "from any body",
    ),
    (
        "thread: a rect body's edge",
        fc.check_thread_ends,
        svg(
            '<g data-role="body" data-name="1"><rect x="40" y="60" width="20" height="20" fill="white"/></g>'
            + WALL.format(f="white")
            + thread(50, 60, 10, 20)
        ),
        None,
    ),
    ("labels apart", fc.check_label_overlaps, svg(label("A", 10, 20) + label("B", 30, 20)), None),
    (
        "labels overlap",
        fc.check_label_overlaps,
        svg(label("A", 10, 20) + label("B", 14, 24)),
        "overlap",
    ),
    # "A" at 12 px is 7.2 px wide: B 0.4 px into it is within the tolerance, 0.6 px is not
    (
        "labels touch within 0.5 px",
        fc.check_label_overlaps,
        svg(label("A", 10, 20) + label("B", 16.8, 20)),
        None,
    ),
    (
        "labels overlap by 0.6 px",
        fc.check_label_overlaps,
        svg(label("A", 10, 20) + label("B", 16.6, 20)),
        "overlap",
    ),
    (
        "labels: end anchor reaches back",
        fc.check_label_overlaps,
        svg(label("A", 10, 20) + label("alpha", 40, 20, "α = 30°", anchor="end")),
        "overlap",
    ),
    (
        "labels: middle anchor",
        fc.check_label_overlaps,
        svg(label("A", 10, 20) + label("B", 24, 20, "BB", anchor="middle")),
        None,
    ),
    (
        "labels: one above the other",
        fc.check_label_overlaps,
        svg(label("A", 10, 20) + label("B", 10, 32.5)),
        None,
    ),
    (
        "labels: subscript run at its size",
        fc.check_label_overlaps,
        svg(label("v_A", 10, 20, 'v<tspan font-size="9" dy="3">A</tspan>') + label("B", 22.8, 20)),
        None,
    ),
    (
        "labels: subscript run too close",
        fc.check_label_overlaps,
        svg(label("v_A", 10, 20, 'v<tspan font-size="9" dy="3">A</tspan>') + label("B", 21.5, 20)),
        "overlap",
    ),
    ("font 12", fc.check_font_sizes, svg(label("A", 10, 20)), None),
    ("font 11", fc.check_font_sizes, svg(label("A", 10, 20, size=11)), "11 < 12"),
    (
        "font missing",
        fc.check_font_sizes,
        svg('<text data-role="label" data-name="A" x="1" y="20">A</text>'),
        "no font-size",
    ),
    (
        "font inherited",
        fc.check_font_sizes,
        svg(
            '<text data-role="label" data-name="A" x="1" y="20">A</text>', extra=' font-size="13px"'
        ),
        None,
    ),
    (
        "font in style",
        fc.check_font_sizes,
        svg(
            '<text data-role="label" data-name="A" x="1" y="20" font-size="14" style="font-size: 10px">A</text>'
        ),
        "10 < 12",
    ),
    ("coordinate with head", fc.check_coordinate, svg(ARROW), None),
    (
        "coordinate with marker",
        fc.check_coordinate,
        svg(
            '<g data-role="coordinate" data-name="x"><line x1="1" y1="1" x2="9" y2="1" marker-end="url(#h)"/></g>'
        ),
        None,
    ),
    ("coordinate missing", fc.check_coordinate, svg(disc("1", 50, 50, 20)), "no coordinate"),
    (
        "coordinate without head",
        fc.check_coordinate,
        svg('<g data-role="coordinate" data-name="x"><line x1="1" y1="1" x2="9" y2="1"/></g>'),
        "no arrow",
    ),
    (
        "coordinate only a head",
        fc.check_coordinate,
        svg(
            '<g data-role="coordinate" data-name="x"><polygon points="60,90 54,87 54,93" fill="black"/></g>'
        ),
        "no arrow",
    ),
    (
        "label clear of lines",
        fc.labels_crossing_lines,
        svg(disc("1", 50, 50, 20) + label("1", 46, 55)),
        None,
    ),
    (
        "label on a line",
        fc.labels_crossing_lines,
        svg(disc("1", 50, 50, 20) + label("1", 27, 55)),
        "crosses",
    ),
    (
        "label over a thread",
        fc.labels_crossing_lines,
        svg(thread(0, 50, 100, 50) + label("T", 40, 55)),
        "crosses",
    ),
    (
        "an angle arc drawn over the body it lies on",
        fc.check_hidden_marks,
        svg(disc("2", 100, 50, 40) + ARC),
        None,
    ),
    (
        "an angle arc under a body drawn later (8.6 v4's tube on its cart)",
        fc.check_hidden_marks,
        svg(ARC + disc("2", 100, 50, 40)),
        "under filled elements",
    ),
    (
        "an angle arc a fifth under an axle's bearing",
        fc.check_hidden_marks,
        svg(
            ARC + '<g data-role="support" data-name="b"><rect x="122" y="20" width="18" '
            'height="40" fill="white"/></g>'
        ),
        None,
    ),
    ("all on the canvas", fc.check_inside, svg(disc("1", 50, 50, 20) + label("1", 46, 55)), None),
    ("a wheel cut by the edge", fc.check_inside, svg(disc("1", 50, 90, 20)), "reaches off"),
    ("a label past the edge", fc.check_inside, svg(label("v_B", 190, 50)), "reaches off"),
    (
        "a rotated load past the edge",
        fc.check_inside,
        svg(
            '<g data-role="body" data-name="1" transform="rotate(90 100 50)">'
            '<rect x="20" y="45" width="160" height="10"/></g>'
        ),
        "reaches off",
    ),
]


@pytest.mark.parametrize(("case", "check", "text", "expected"), CASES, ids=[c[0] for c in CASES])
def test_property(case: str, check: Check, text: str, expected: str | None) -> None:
    problems = check(root_of(text))
    if expected is None:
        assert problems == []
    else:
        assert problems and any(expected in p for p in problems), problems


def test_every_check_can_fail() -> None:
    """Each property of the table has at least one failing and one passing case."""
    for check in {c[1] for c in CASES}:
        outcomes = {c[3] is None for c in CASES if c[1] is check}
        assert outcomes == {True, False}, check.__name__


@pytest.mark.parametrize(
    ("names", "missing"),
    [
        (["A", "1"], []),
        (["A", "alpha"], ["alpha"]),
        (["A", "A"], []),
        (["dimension-d"], ["dimension-d"]),
    ],
)
def test_required_labels(names: list[str], missing: list[str]) -> None:
    # the dimension's own text is not a label: only data-role="label" counts
    text = svg(
        disc("1", 50, 50, 20)
        + label("1", 46, 55)
        + label("A", 100, 20)
        + '<g data-role="dimension" data-name="dimension-d"><text x="1" y="90" font-size="12">d</text></g>'
        + '<text data-role="label" data-name="alpha" x="150" y="90" font-size="12"> </text>'
    )
    assert fc.check_required_labels(root_of(text), names) == [
        f"no label named {n!r}" for n in missing
    ]


GOOD = svg(
    disc("1", 50, 50, 20)
    + label("1", 46, 55)
    + WALL.format(f="white")
    + thread(10, 50, 30, 50)
    + ARROW
    + label("x", 62, 86)
    + label("A", 120, 20)
)


@pytest.mark.parametrize(
    ("case", "text", "kwargs", "expected"),
    [
        ("good figure", GOOD, {"labels": ["1", "A", "x"], "coordinates": ["x"]}, None),
        ("not well-formed", GOOD[:-3], {}, "not well-formed"),
        ("not svg", "<html/>", {}, "expected <svg>"),
        ("missing label", GOOD, {"labels": ["B"]}, "no label named 'B'"),
        ("missing coordinate", GOOD, {"coordinates": ["s"]}, "no coordinate named 's'"),
        (
            "bad transform stops",
            GOOD.replace("<g ", '<g transform="skewX(3)" ', 1),
            {},
            "only translate",
        ),
        ("bad number", GOOD.replace('r="20"', 'r="2O"'), {}, "expected a number"),
        (
            "bad path",
            GOOD.replace("</svg>", '<path data-role="body" data-name="9" d="M 1 L 2,3"/></svg>'),
            {},
            "needs 2 numbers",
        ),
    ],
)
def test_check(case: str, text: str, kwargs: dict, expected: str | None) -> None:
    problems = fc.check(text, **kwargs)
    if expected is None:
        assert problems == []
    else:
        assert any(expected in p for p in problems), problems


@pytest.mark.parametrize(
    ("d", "ends", "closed"),
    [
        ("M 0,0 L 10,0 L 10,10 Z", [(0, 0), (10, 10)], True),
        ("m 1 1 l 9 0 v 5 h -3", [(1, 1), (7, 6)], False),
        ("M 0 0 H 10 V 10", [(0, 0), (10, 10)], False),
        ("M 10,0 A 10 10 0 0 1 0,10", [(10, 0), (0, 10)], False),
        ("M 0,0 Q 5,10 10,0", [(0, 0), (10, 0)], False),
        ("M 0,0 C 0,10 10,10 10,0 S 20,-10 20,0", [(0, 0), (20, 0)], False),
    ],
)
def test_path_subpaths(d: str, ends: list[tuple[float, float]], closed: bool) -> None:
    ((pts, is_closed),) = fc.path_subpaths(d)
    assert is_closed is closed
    assert pts[0] == pytest.approx(ends[0]) and pts[-1] == pytest.approx(ends[1])


def test_arc_stays_on_its_circle() -> None:
    # a quarter about (0, 0), sweep 1 (clockwise on screen): from (10, 0) through (7.07, 7.07)
    ((pts, _),) = fc.path_subpaths("M 10,0 A 10 10 0 0 1 0,10")
    assert all(math.hypot(*p) == pytest.approx(10) for p in pts)
    assert all(x >= -1e-9 and y >= -1e-9 for x, y in pts)


def test_transform_composition() -> None:
    m = fc.parse_transform("translate(10, 0) rotate(90)")
    assert fc.apply(m, (1.0, 0.0)) == pytest.approx((10.0, 1.0))
    m = fc.parse_transform("rotate(90 5 5)")
    assert fc.apply(m, (10.0, 5.0)) == pytest.approx((5.0, 10.0))
