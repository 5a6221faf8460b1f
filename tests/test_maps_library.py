"""A written model solves where it is written; the shipped models are found from any folder.

Every command runs in a temporary folder outside the checkout, as a new user runs it.
"""
from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck.cli import main
from uvcheck.shipped import models_folder, shipped_model
from uvcheck.sweeps import SHIPPED
from uvcheck.sweeps.spec import load_spec

REPO = Path(__file__).resolve().parent.parent
STRANDS = REPO / "models" / "maps" / "strands_library.yaml"


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def solves(model: Path) -> str:
    result = run(model, "-q")
    assert result.exit_code == 0, result.output
    return result.stdout


@pytest.fixture
def away(tmp_path, monkeypatch):
    """A fresh folder outside the checkout, as the current folder."""
    monkeypatch.chdir(tmp_path)
    return tmp_path


@pytest.mark.parametrize("command", [
    ["maps", "generate", "--kind", "library", "--tasks", "3", "--out", "m.uvm"],
    ["maps", "generate", "--kind", "office", "--domain", "cleaning", "--tasks", "3",
     "--out", "m.uvm"],
    ["maps", "import", STRANDS, "--tasks", "WayPoint[1-3]", "--out", "m.uvm"],
    ["cleaning", "model", "--floor", "small", "--planner", "I-AD-FN", "--out", "m.uvm"],
])
def test_a_model_written_with_no_library_in_sight_carries_it_whole(away, command):
    assert run(*command).exit_code == 0
    text = (away / "m.uvm").read_text()
    assert "include" not in text.replace("Include it", "") and "written whole" in text
    assert "best" in solves(away / "m.uvm")


def test_a_library_beside_or_one_up_is_included_and_the_model_solves_there(away):
    (away / "uv_distributions.uvm").write_text((models_folder() / "uv_distributions.uvm")
                                               .read_text())
    (away / "maps").mkdir()
    for out, line in (("m.uvm", 'include "uv_distributions.uvm";'),
                      ("maps/m.uvm", 'include "../uv_distributions.uvm";')):
        assert run("maps", "generate", "--kind", "library", "--tasks", "3", "--out",
                   out).exit_code == 0
        assert line in (away / out).read_text()
        solves(away / out)


def test_an_include_given_from_the_current_folder_is_written_from_the_models_folder(away):
    (away / "lib").mkdir()
    assert run("cleaning", "library", "--out", "lib/clean.uvm").exit_code == 0
    (away / "out").mkdir()
    assert run("cleaning", "model", "--floor", "small", "--planner", "I-AD-FN",
               "--include", "lib/clean.uvm", "--out", "out/m.uvm").exit_code == 0
    assert 'include "../lib/clean.uvm";' in (away / "out" / "m.uvm").read_text()
    solves(away / "out" / "m.uvm")


def test_an_include_that_is_nowhere_is_one_line(away):
    result = run("maps", "generate", "--tasks", "3", "--include", "nothere.uvm", "--out", "m.uvm")
    assert result.exit_code == 2 and not (away / "m.uvm").exists()
    assert result.stderr == ("uvcheck: error: --include: no file 'nothere.uvm' beside m.uvm "
                             "or in the current folder\n")


def test_the_shipped_models_and_the_table1_spec_are_found_from_any_folder(away):
    assert shipped_model("uv_tiny.uvm").is_file()
    assert not shipped_model("uv_tiny.uvm").is_relative_to(away)
    spec = load_spec(SHIPPED["table1"])
    assert [p.name for p in spec.models] == ["uv_tiny.uvm", "uv_tiny_fc.uvm"]
    assert all(p.is_file() for p in spec.models)
