"""Sheets printed by a real browser: one A4 page each (8.6 at most two), the figure on page one.

Headless Chromium prints one document per task holding several sheets (each sheet starts a new
page); ``pdftotext`` finds on which page each sheet starts (its student id) and that its figure is
on that page (a marker label added to the drawing's bottom-right corner, so the whole drawing is
there).  Each sample sheet is printed twice: with its real figure and with a figure of the
largest size the figure contract allows (640 × 440 px), so that the layout holds for any figure.
The default run prints a sample of variants; ``slow`` prints every variant.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from dynagrade.generate import Student, answer_template
from dynagrade.models import SheetData
from dynagrade.sheets import StudentSheet, render_sheets
from dynagrade.tasks.registry import get_task

TOOLS = ("chromium", "pdfinfo", "pdftotext")
MISSING = [t for t in TOOLS if shutil.which(t) is None]
pytestmark = pytest.mark.skipif(
    bool(MISSING),
    reason=f"{', '.join(MISSING)} not installed (Debian: apt-get install chromium poppler-utils)",
)
MAX_PAGES = {"8.6": 2}
SAMPLE = {"8.1": ["11", "example"], "8.2": ["28"], "8.3": ["12"], "8.4": ["11"], "8.5": ["11"],
          "8.6": ["5"]}  # fmt: skip
"""Sheets with long givens, assumptions and statements (the ones that spilled over before)."""
WIDEST = (640, 440)
SVG_NS = "http://www.w3.org/2000/svg"


def with_marker(svg: str, marker: str) -> str:
    """Add a label ``marker`` in the drawing's bottom-right corner."""
    root = ET.fromstring(svg)
    width, height = float(root.get("width", 0)), float(root.get("height", 0))
    label = (f'<text data-role="label" data-name="marker" x="{width - 4:g}" y="{height - 4:g}" '
             f'font-size="12" text-anchor="end">{marker}</text>')  # fmt: skip
    return svg[: svg.rindex("</svg>")] + label + "</svg>"


def widest_figure() -> str:
    w, h = WIDEST
    return (f'<svg xmlns="{SVG_NS}" width="{w}" height="{h}" viewBox="0 0 {w} {h}">'
            f'<rect x="1" y="1" width="{w - 2}" height="{h - 2}" fill="none" stroke="#000"/></svg>')  # fmt: skip


def print_pages(html: str, directory: Path) -> list[str]:
    """Print ``html`` with headless Chromium; return the text of each PDF page."""
    source, pdf = directory / "sheets.html", directory / "sheets.pdf"
    source.write_text(html, encoding="utf-8")
    subprocess.run(
        ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         f"--user-data-dir={directory / 'profile'}", f"--print-to-pdf={pdf}",
         "--no-pdf-header-footer", source.as_uri()],
        check=True, capture_output=True, timeout=300,
    )  # fmt: skip
    info = subprocess.run(["pdfinfo", str(pdf)], check=True, capture_output=True, text=True)
    pages = int(re.search(r"^Pages:\s+(\d+)", info.stdout, re.M)[1])  # type: ignore[index]
    text = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], check=True,
                          capture_output=True, text=True).stdout  # fmt: skip
    out = text.split("\f")[:pages]
    assert len(out) == pages
    return out


def sheets_of(task_id: str, variants: list[str], *, widest: bool) -> list[StudentSheet]:
    task = get_task(task_id)
    out = []
    for variant in variants:
        data: SheetData = task.sheet_data(task.load(variant))
        figures = [data.figure_svg] + ([widest_figure()] if widest else [])
        for k, svg in enumerate(figures):
            ident = f"S{len(out):03d}"
            student = Student(ident, f"{task_id} v{variant} figure {k}", None)
            shown = data.model_copy(update={"figure_svg": with_marker(svg, f"FIG{ident}")})
            out.append(StudentSheet(shown, student.id, student.name,
                                    answer_template(shown, student),
                                    answer_file=f"answers/{task_id}/{ident}.yaml"))  # fmt: skip
    return out


def check_printed(task_id: str, sheets: list[StudentSheet]) -> None:
    from tests.test_sheets import well_formed

    html = render_sheets(sheets, fmt="html")
    well_formed(html)
    for svg in re.findall(r"<svg\b.*?</svg>", html, flags=re.S):
        ET.fromstring(svg)
    with tempfile.TemporaryDirectory(prefix="dynagrade-print-") as tmp:
        pages = print_pages(html, Path(tmp))
    starts = []
    for s in sheets:
        found = [i for i, page in enumerate(pages) if re.search(rf"\b{s.student_id}\b", page)]
        assert found, f"{s.student_name}: its header is on no page"
        starts.append(found[0])
        assert f"FIG{s.student_id}" in pages[found[0]], f"{s.student_name}: figure not on page 1"
    ends = [*starts[1:], len(pages)]
    limit = MAX_PAGES.get(task_id, 1)
    long = [f"{s.student_name}: {e - b} pages" for s, b, e in zip(sheets, starts, ends, strict=True)
            if e - b > limit]  # fmt: skip
    assert not long, f"more than {limit} A4 page(s): {long}"


@pytest.mark.parametrize("task_id", sorted(SAMPLE))
def test_sample_sheets_print_on_one_page(task_id: str) -> None:
    check_printed(task_id, sheets_of(task_id, SAMPLE[task_id], widest=True))


@pytest.mark.slow
@pytest.mark.parametrize("task_id", sorted(SAMPLE))
def test_every_sheet_prints_on_one_page(task_id: str) -> None:
    variants = get_task(task_id).variant_ids()
    check_printed(task_id, sheets_of(task_id, variants, widest=False))
