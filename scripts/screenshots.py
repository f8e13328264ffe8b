"""Render one figure per task and the figure gallery to PNG with headless Chromium.

    python scripts/screenshots.py                 # variant 1 of every task -> scripts/results/
    python scripts/screenshots.py --variant 8.1=10 --out /tmp/shots

Writes ``figure_8.1.png`` ... ``figure_8.6.png`` (each at the SVG's own size, 1 px = 1 user
unit, as the sheet prints it) and ``gallery.png`` (the top of a gallery of the same variants and
each task's worked example).  Needs Debian's ``chromium`` on PATH.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from dynagrade.gallery import write_gallery  # noqa: E402
from dynagrade.tasks.registry import get_task, tasks  # noqa: E402

RESULTS = ROOT / "scripts" / "results"
GALLERY_SIZE = (1340, 1600)


def chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        found = shutil.which(name)
        if found:
            return found
    raise SystemExit("error: headless Chromium not found (apt-get install chromium)")


def shoot(browser: str, page: Path, png: Path, size: tuple[int, int]) -> None:
    """Screenshot a local file at the given window size (px)."""
    with tempfile.TemporaryDirectory() as profile:
        cmd = [
            browser, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            f"--user-data-dir={profile}", "--hide-scrollbars", f"--window-size={size[0]},{size[1]}",
            f"--screenshot={png}", page.resolve().as_uri(),
        ]  # fmt: skip
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=False)
    if done.returncode != 0 or not png.is_file():
        raise SystemExit(f"error: chromium failed on {page}: {done.stderr.strip()[-400:]}")


def svg_size(svg: str) -> tuple[int, int]:
    root = ET.fromstring(svg)
    return round(float(root.get("width", "640"))), round(float(root.get("height", "440")))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", type=Path, default=RESULTS, help="directory for the PNGs")
    ap.add_argument("--variant", action="append", default=[], metavar="TASK=V",
                    help="the variant shown for a task (default 1)")  # fmt: skip
    args = ap.parse_args(argv)
    chosen = dict.fromkeys(tasks(), "1")
    for item in args.variant:
        task, eq, variant = item.partition("=")
        if not eq or task not in chosen:
            ap.error(f"--variant {item!r}: expected TASK=V with TASK one of {', '.join(chosen)}")
        chosen[task] = variant
    browser = chromium()
    args.out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for task_id, variant in chosen.items():
            task = get_task(task_id)
            svg = task.figure(task.load(variant))
            page = Path(tmp) / f"figure_{task_id}.svg"
            page.write_text(svg, encoding="utf-8")
            png = args.out / f"figure_{task_id}.png"
            shoot(browser, page, png, svg_size(svg))
            print(f"wrote {png} (task {task_id}, variant {variant})")
        selection = {t: list(dict.fromkeys([v, "example"])) for t, v in chosen.items()}
        html, _ = write_gallery(Path(tmp) / "gallery", selection)
        png = args.out / "gallery.png"
        shoot(browser, html, png, GALLERY_SIZE)
        print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
