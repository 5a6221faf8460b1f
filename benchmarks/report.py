"""How long `uvcheck report` takes and how large its page is, on the tiny library, the
walkthrough's real STRANDS map (AAF, remade here as docs/walkthrough.md makes it) and a
100-location library floor; with --screenshots, the pages as headless Chromium shows them
(the pictures of docs/report.md).

    python benchmarks/report.py [--runs 1000] [--screenshots docs/img]

Each report runs as the command a user types, in a fresh process (start-up included); the
table gives its wall-clock and CPU time, the page's size and the plan's number of steps.
"""
from __future__ import annotations

import argparse
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
BROWSER_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--no-first-run"]


def uvcheck(*args: object, cwd: Path) -> str:
    done = subprocess.run([sys.executable, "-m", "uvcheck.cli", *map(str, args)], cwd=cwd,
                          check=True, capture_output=True, text=True)
    return done.stderr


def walkthrough_model(folder: Path) -> None:
    """The walkthrough's aaf_uv.uvm: the AAF map imported with three stops, a stand-in
    AMCL log (the walkthrough's own script) and the UV domain's distributions from it."""
    page = (REPO / "docs" / "walkthrough.md").read_text(encoding="utf-8")
    script = re.search(r"```python\n(.*?)```", page, re.S)
    assert script is not None, "the walkthrough's AMCL stand-in"
    (folder / "make_amcl_log.py").write_text(script.group(1), encoding="utf-8")
    uvcheck("maps", "import", REPO / "tests/data/real_maps/aaf_simulation.yaml", "--tasks",
            "Eingang,WayPoint2,WayPoint8", "--horizon", "5min", "--out", "aaf.uvm", cwd=folder)
    subprocess.run([sys.executable, "make_amcl_log.py"], cwd=folder, check=True)
    uvcheck("uv", "generate", "--robot", REPO / "models/robot.toml", "--amcl", "amcl.csv",
            "--map", "aaf.uvm", "--time-window", "30:", "--samples", "500", "--out",
            "aaf_uv.uvm", cwd=folder)


def cases(folder: Path) -> list[tuple[str, Path, str, list[str]]]:
    """(name, folder to run in, model as the page names it, options)."""
    walkthrough_model(folder)
    return [("uv_tiny", REPO, "models/uv_tiny.uvm", ["-T", "10min"]),
            ("aaf_strands", folder, "aaf_uv.uvm", ["-T", "5min"]),
            ("library_100", REPO, "models/maps/library_100.uvm",
             ["--model", "S-ST-TSP", "--no-exact"]),
            ("library_100 exact", REPO, "models/maps/library_100.uvm",
             ["--model", "S-ST-TSP"])]


def screenshot(page_path: Path, out: Path, whole: bool, fraction: float = 0.4) -> None:
    """The map, the plan over time with the slider moved to `fraction` of the bound, and
    (`whole`) the page."""
    from playwright.sync_api import sync_playwright
    with sync_playwright() as driver:
        browser = driver.chromium.launch(executable_path="/usr/bin/chromium", args=BROWSER_ARGS)
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        page.set_default_timeout(300_000)
        page.goto(page_path.as_uri(), wait_until="load")
        rail = page.locator("#plan-map .slider-rail-touch-rect").first
        rail.scroll_into_view_if_needed()
        box = rail.bounding_box()
        assert box is not None
        page.mouse.click(box["x"] + fraction * box["width"], box["y"] + box["height"] / 2)
        page.wait_for_timeout(1500)
        page.locator("#plan-map").screenshot(path=str(out.with_name(out.stem + "_plan.png")))
        page.locator("#mission-map").screenshot(path=str(out.with_name(out.stem + "_map.png")))
        if whole:
            page.screenshot(path=str(out), full_page=True)
        browser.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=1000)
    parser.add_argument("--screenshots", type=Path, help="folder for the PNG pictures")
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch)
        for name, where, model, options in cases(folder):
            out = folder / (name.replace(" ", "_") + ".html")
            start, cpu = time.perf_counter(), _children_cpu()
            log = uvcheck("report", model, *options, "--runs", args.runs, "--out", out,
                          cwd=where)
            seconds, cpu = time.perf_counter() - start, _children_cpu() - cpu
            steps = re.search(r"planning over time: ([\d,]+) steps of (\S+)", log)
            assert steps is not None, log
            rows.append((name, steps.group(2), steps.group(1), " ".join(options), seconds,
                         cpu, out.stat().st_size / 1e6))
            if args.screenshots is not None and not name.endswith("exact"):
                screenshot(out, args.screenshots.resolve() / f"report_{name}.png",
                           whole=not rows[:-1])
    print(f"{'model':<18} {'planning model':<15} {'steps':>6}  {'options':<28} "
          f"{'wall (s)':>8} {'CPU (s)':>8} {'page (MB)':>9}")
    for name, variant, steps, options, seconds, cpu, size in rows:
        print(f"{name:<18} {variant:<15} {steps:>6}  {options:<28} {seconds:>8.1f} "
              f"{cpu:>8.1f} {size:>9.2f}")


def _children_cpu() -> float:
    """CPU seconds (user + system) of the finished child processes: on a shared machine
    the time a report needs, where the wall clock also counts the others' work."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


if __name__ == "__main__":
    main()
