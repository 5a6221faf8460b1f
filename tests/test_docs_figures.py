"""The figures the docs quote cannot go stale silently.

A run time or a memory peak measured once (`took 486 s`, `peaked at 1.96 GB`, `time: 82 s`)
is true of the code it was measured on. So every paragraph, table or list item of README.md
and docs/*.md that quotes one names the benchmark result file it comes from
(`benchmarks/results/...`, which must exist) or carries the date and commit of its
measurement (`measured 2026-12-23 at commit 514d42e`), itself or earlier in its section:
a reader sees how old a figure is, and a new one without either fails here. The stamps'
commits must be in the history; the figures that can be derived from a shipped file (the
100-shelf library's bound) must agree with it.
"""
from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
DOCS = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]
RESULTS = REPO / "benchmarks" / "results"

_NUMBER = r"\d[\d,]*(?:\.\d+)?"
# A measured time or memory: `took 12 s`, `in 0.9 s`, `time: 82 s`, `peaked at 1.96 GB`,
# `1.2 GB resident`; not a model's own times (`a horizon of 10 min`, `in 5 s bins`).
MEASURED = re.compile(
    rf"\b(?:took|takes|take|(?<!fit )in|time:?|ran for|runs in|peak(?:ed)? at|peak of)\s+"
    rf"(?:about\s+|under\s+)?{_NUMBER}\s?(?:ms|s|min|h)\b(?!\s+bins?)"
    rf"|{_NUMBER}\s?(?:MB|GB)\s+(?:resident|peak|RSS)\b"
    rf"|\b(?:peak|resident|RSS)\b[^.\n|]{{0,30}}?{_NUMBER}\s?(?:MB|GB)\b")
STAMP = re.compile(r"\b(20\d\d-\d\d-\d\d)\b[^\n]{0,80}?\bcommit\s+([0-9a-f]{7,40})\b"
                   r"|\bcommit\s+([0-9a-f]{7,40})\b[^\n]{0,80}?\b(20\d\d-\d\d-\d\d)\b")
SOURCE = re.compile(r"benchmarks/results/([\w.-]+)")


def sections(text: str) -> list[list[str]]:
    """The text's sections (split at headings outside code), each as its blocks (split at
    blank lines)."""
    out: list[list[str]] = [[]]
    fenced = False
    block: list[str] = []
    for line in [*text.splitlines(), ""]:
        if line.startswith("```"):
            fenced = not fenced
        if not fenced and line.startswith("#"):
            out[-1].append("\n".join(block))
            block = []
            out.append([])
        if not line.strip() and not fenced:
            out[-1].append("\n".join(block))
            block = []
        else:
            block.append(line)
    return [[b for b in blocks if b.strip()] for blocks in out]


def unstamped(text: str) -> list[str]:
    """The measured figures of `text` with neither a source nor a stamp, in their block or
    earlier in their section, each with the start of its block."""
    missing = []
    for blocks in sections(text):
        covered = False
        for block in blocks:
            covered = covered or bool(STAMP.search(block) or SOURCE.search(block))
            figure = MEASURED.search(block)
            if figure and not covered:
                missing.append(f"{figure.group()!r} in {' '.join(block.split())[:90]!r}")
    return missing


@pytest.mark.parametrize("path", DOCS, ids=lambda p: str(p.relative_to(REPO)))
def test_every_measured_figure_has_its_source_or_its_date_and_commit(path):
    assert unstamped(path.read_text(encoding="utf-8")) == []


def test_the_check_finds_a_figure_without_a_date():
    assert unstamped("# A\n\nThe run took 12 s.\n\n# B\n\nMeasured 2026-12-23 at commit "
                     "514d42e.\n\nThe run took 12 s and peaked at 1.2 GB.\n\n"
                     "## C\n\n| run | peak |\n| --- | --- |\n| a | 1.2 GB resident |\n") == [
        "'took 12 s' in 'The run took 12 s.'",
        "'1.2 GB resident' in '| run | peak | | --- | --- | | a | 1.2 GB resident |'"]
    assert unstamped("Measured on a 2-core machine (benchmarks/results/x.jsonl): took 3 s.") == []
    assert not MEASURED.search("a horizon of 10 min, durations in 5 s bins, two fit in 10 min")


def _stamps() -> list[tuple[str, str, str]]:
    """(file, date, commit) of every stamp in the docs."""
    found = []
    for path in DOCS:
        for hit in STAMP.finditer(path.read_text(encoding="utf-8")):
            date, commit = (hit.group(1), hit.group(2)) if hit.group(1) else \
                (hit.group(4), hit.group(3))
            found.append((path.name, date, commit))
    return found


def test_the_stamps_name_commits_of_the_history():
    if shutil.which("git") is None or not (REPO / ".git").exists():
        pytest.skip("not a git checkout: the commits cannot be looked up")
    known = subprocess.run(["git", "-C", str(REPO), "log", "--all", "--format=%h %H"],
                           capture_output=True, text=True, timeout=60)
    if known.returncode != 0:
        pytest.skip(f"git log failed: {known.stderr.strip()}")
    hashes = known.stdout.split()
    unknown = [(name, date, commit) for name, date, commit in _stamps()
               if not any(h.startswith(commit) for h in hashes)]
    assert unknown == []


def test_the_named_result_files_exist():
    named = {hit.group(1).rstrip(".") for path in DOCS
             for hit in SOURCE.finditer(path.read_text(encoding="utf-8"))}
    assert sorted(n for n in named if not (RESULTS / n).exists() and "*" not in n) == []


def test_the_100_shelf_library_bound_quoted_is_the_models():
    model = (REPO / "models" / "maps" / "library_100.uvm").read_text(encoding="utf-8")
    bound = re.search(r"^model .*horizon = (\d+) min", model, re.M).group(1)
    for path in (REPO / "README.md", REPO / "docs" / "performance.md"):
        quoted = re.findall(r"100-(?:shelf library|location floor)[^|.]*?(\d+) min bound",
                            path.read_text(encoding="utf-8"))
        assert quoted and set(quoted) == {bound}, (path.name, quoted, bound)
