"""The figure gallery: every selected figure on one well-formed page; the CLI's exit codes."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path

import pytest
from markupsafe import escape
from typer.testing import CliRunner

from dynagrade.cli import app
from dynagrade.gallery import PAGE, collect, render, write_gallery
from dynagrade.tasks.registry import get_task

SUBSET = {"8.1": ["1", "10", "example"], "8.5": ["1"]}
runner = CliRunner()


class Balanced(HTMLParser):
    """Record tags that are closed out of order or never (html.parser itself never raises)."""

    VOID = frozenset({"meta", "br"})

    def __init__(self) -> None:
        super().__init__()
        self.stack: list[str] = []
        self.errors: list[str] = []
        self.figures: list[tuple[str, str]] = []

    def handle_starttag(self, tag: str, attrs: list) -> None:
        a = dict(attrs)
        if tag == "figure":
            self.figures.append((a.get("data-task", ""), a.get("data-variant", "")))
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag: str) -> None:
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes <{self.stack[-1] if self.stack else None}>")
        else:
            self.stack.pop()


def parsed(html: str) -> Balanced:
    p = Balanced()
    p.feed(html)
    p.close()
    assert p.errors == [] and p.stack == []
    return p


@pytest.fixture(scope="module")
def page() -> str:
    return render(collect(SUBSET))


def test_every_selected_figure_is_on_the_page(page: str) -> None:
    p = parsed(page)
    assert p.figures == [(t, v) for t, vs in SUBSET.items() for v in vs]
    svgs = re.findall(r"<svg\b.*?</svg>", page, re.DOTALL)
    assert len(svgs) == 4
    for svg in svgs:  # each figure is inlined whole: well-formed SVG
        ET.fromstring(svg)
    for task, variants in SUBSET.items():
        t = get_task(task)
        for v in variants:
            data = t.sheet_data(t.load(v))
            assert data.figure_svg in page  # exactly the figure the sheet shows
            for text in (data.scheme_title, data.picture):
                assert str(escape(text)) in page
            assert f"Task {task}, variant {v}" in page


def test_schematic_figures_are_flagged(page: str) -> None:
    # 8.1 v10 draws its 2.5 m ramp beside d = 50 m schematically; v1 is to scale
    blocks = dict(
        re.findall(r'id="figure-8\.1-(\w+)".*?<figcaption>(.*?)</figcaption>', page, re.DOTALL)
    )
    assert "not to scale" in blocks["10"] and "not to scale" not in blocks["1"]


def test_failure_is_shown_not_skipped(monkeypatch: pytest.MonkeyPatch) -> None:
    task = get_task("8.1")

    def boom(scene: object) -> object:
        raise ValueError("variant file v10.yaml: field given.d: expected a length")

    monkeypatch.setattr(task, "sheet_data", boom)
    (section,) = collect({"8.1": ["10"]})
    (entry,) = section.entries
    assert entry.error.endswith("field given.d: expected a length") and entry.svg == ""
    html = render([section])
    parsed(html)
    assert "figure not drawn: ValueError: variant file v10.yaml" in html


def test_unknown_selection_is_an_error() -> None:
    with pytest.raises(ValueError, match=r"task 8.1 has no variant '99'; available: 1, 2"):
        collect({"8.1": ["99"]})
    with pytest.raises(ValueError, match="unknown task '9.9'"):
        collect({"9.9": None})


def test_written_atomically(tmp_path: Path) -> None:
    path, sections = write_gallery(tmp_path / "out", {"8.1": ["10"]})
    assert path == tmp_path / "out" / PAGE and [len(s.entries) for s in sections] == [1]
    assert list(path.parent.iterdir()) == [path]  # no temporary file left
    old = path.read_text(encoding="utf-8")
    with pytest.raises(ValueError):
        write_gallery(tmp_path / "out", {"8.1": ["99"]})
    assert path.read_text(encoding="utf-8") == old


def test_cli(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "g"
    ok = runner.invoke(app, ["gallery", "--out", str(out), "--task", "8.1", "--variant", "10"])
    assert ok.exit_code == 0, ok.output
    assert "(1 figures, 0 failed)" in ok.output
    assert parsed((out / PAGE).read_text(encoding="utf-8")).figures == [("8.1", "10")]

    bad = runner.invoke(app, ["gallery", "--out", str(out), "--task", "8.1", "--variant", "99"])
    assert bad.exit_code == 2 and "no variant '99'" in bad.output

    def boom(scene: object) -> object:
        raise ValueError("cannot draw")

    monkeypatch.setattr(get_task("8.1"), "sheet_data", boom)
    failed = runner.invoke(app, ["gallery", "--out", str(out), "--task", "8.1", "--variant", "10"])
    assert failed.exit_code == 1
    assert "task 8.1 variant 10: ValueError: cannot draw" in failed.output
    assert "figure not drawn" in (out / PAGE).read_text(encoding="utf-8")
