"""docs/walkthrough.md, run as written: each ``console`` block's command in one folder, in
order, its output compared line by line with the page (``time`` lines excepted: they vary).

The page runs from the root of a checkout, on the repository's files it names (the real
STRANDS map in tests/data/real_maps/, models/robot.toml): they are copied to the same
places in a temporary folder, so the files the page writes land there.
"""
from __future__ import annotations

import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck.cli import main

REPO = Path(__file__).resolve().parent.parent
PAGE = REPO / "docs" / "walkthrough.md"
CHECKOUT_FILES = ("tests/data/real_maps/aaf_simulation.yaml", "models/robot.toml")
BLOCK = re.compile(r"```(console|python)\n(.*?)```", re.S)


def steps(text: str):
    """(command, expected lines) of each console block; the python block is the script."""
    script, found = None, []
    for kind, body in BLOCK.findall(text):
        if kind == "python":
            script = body
            continue
        command, *output = body.rstrip("\n").split("\n")
        assert command.startswith("$ ")
        found.append((command[2:], output))
    return script, found


def shown(lines):
    return [re.sub(r"^time .*", "time ...", line) for line in lines]


def run(command: str) -> list[str]:
    words = shlex.split(command)
    if words[0] == "python":
        done = subprocess.run([sys.executable, *words[1:]], capture_output=True, text=True,
                              check=True)
        return (done.stdout + done.stderr).splitlines()
    if words[0] == "grep":
        pattern, path = words[1], words[2]
        return [line for line in Path(path).read_text().splitlines() if re.search(pattern, line)]
    assert words[0] == "uvcheck"
    result = CliRunner().invoke(main, words[1:], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    return (result.stdout + result.stderr).splitlines()  # the notes come after the output


@pytest.mark.slow
def test_the_walkthrough_runs_as_written(tmp_path, monkeypatch):
    for name in CHECKOUT_FILES:
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(REPO / name, tmp_path / name)
    script, found = steps(PAGE.read_text(encoding="utf-8"))
    (tmp_path / "make_amcl_log.py").write_text(script)
    monkeypatch.chdir(tmp_path)
    assert [c.split()[:2] for c, _ in found][:2] == [["uvcheck", "maps"], ["python",
                                                                             "make_amcl_log.py"]]
    for command, expected in found:
        assert shown(run(command)) == shown(expected), command
    for picture in ("aaf.png", "plots/uv_heatmap.png", "plots/uv_difficulty.png"):
        assert (tmp_path / picture).stat().st_size > 0


def test_the_walkthrough_names_its_map_and_licence():
    text = PAGE.read_text(encoding="utf-8")
    assert "strands-project/aaf_deployment" in text and "MIT licence" in text
    assert "a5c112b76b5532eec02e7d88c60378d00aab4966" in text
