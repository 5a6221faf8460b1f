"""Reading a model's map back (``read_model_map``): through the compiler's parser, so
constants, distributions and includes mean what they mean to the checker."""
from __future__ import annotations

import pytest
from click.testing import CliRunner

from uvcheck.cli import main
from uvcheck.errors import FileAccessError, MapError
from uvcheck.maps import read_model_map

MODEL = """\
// include "commented_out.uvm";
model "m" { time_step = 5 s; }
include "missing.uvm";
const W = 4;
distribution hard = {low: 0.25, high: 0.75};
map {
  node base at (0, 0);
  node shelf1 at (W, 1);
  node shelf2 at (2 * W, -1.5);
  start base;
  task shelf1 uv difficulty hard;
  task shelf2 uv difficulty {low: 1};
  edge base -- shelf1 : {10 s: 0.25, 15 s: 0.75};
  edge shelf1 -> shelf2 : W s;
  edge shelf2 -> base : 0.5 min;
}
"""


@pytest.fixture
def model(tmp_path):
    path = tmp_path / "m.uvm"
    path.write_text(MODEL)
    return path


def test_constants_distributions_and_units_are_read_as_the_checker_reads_them(model):
    read = read_model_map(model)
    m = read.map
    assert [(n.name, n.x, n.y) for n in m.nodes.values()] == [
        ("base", 0, 0), ("shelf1", 4, 1), ("shelf2", 8, -1.5)]
    assert m.start == "base" and m.tasks == ["shelf1", "shelf2"]
    assert m.edges == {("base", "shelf1"): 13.75, ("shelf1", "base"): 13.75,
                       ("shelf1", "shelf2"): 4.0, ("shelf2", "base"): 30.0}
    assert read.task_difficulty == {"shelf1": {"low": 0.25, "high": 0.75},
                                    "shelf2": {"low": 1.0}}
    assert read.mean_difficulty() == {"shelf1": 1.5, "shelf2": 0.0}


def test_a_missing_include_is_noted_and_an_existing_one_read(model, tmp_path):
    assert read_model_map(model).missing_includes == ["missing.uvm"]
    (tmp_path / "missing.uvm").write_text("difficulty localisation { low, medium, high }\n")
    read = read_model_map(model)
    assert read.missing_includes == [] and read.levels == [("low", "medium", "high")]
    assert read.mean_difficulty()["shelf1"] == 1.5


def test_a_file_that_is_only_a_map_reads(tmp_path):
    path = tmp_path / "map.uvm"
    path.write_text("map {\n  node a at (0, 0);\n  node b at (1, 0);\n  start a;\n"
                    "  task b uv difficulty difficulty_b;\n  edge a -- b : 2 s;\n}\n")
    read = read_model_map(path)
    assert read.map.tasks == ["b"] and read.task_difficulty == {}


def test_errors_name_the_file(tmp_path):
    with pytest.raises(FileAccessError, match=r"nothere\.uvm: no such file$"):
        read_model_map(tmp_path / "nothere.uvm")
    (tmp_path / "lib.uvm").write_text('difficulty d { a }\n')
    with pytest.raises(MapError, match=r"lib\.uvm: no map \{ \.\.\. \} block found"):
        read_model_map(tmp_path / "lib.uvm")


def test_plot_notes_the_missing_include_and_draws(model, tmp_path):
    out = tmp_path / "m.png"
    result = CliRunner().invoke(main, ["maps", "plot", str(model), "--out", str(out),
                                       "--tour", "quick"])
    assert result.exit_code == 0, result.output
    assert result.stderr == (f"note: {model}: included missing.uvm not found; tasks it "
                             "describes are drawn without colour\n")
    assert out.read_bytes()[:4] == b"\x89PNG"


def test_plot_refuses_nodes_without_coordinates(tmp_path):
    path = tmp_path / "map.uvm"
    path.write_text("map {\n  node a at (0, 0);\n  node b;\n  start a;\n  edge a -- b : 2 s;\n}\n")
    result = CliRunner().invoke(main, ["maps", "plot", str(path), "--out",
                                       str(tmp_path / "p.png")])
    assert result.exit_code == 2
    assert result.stderr == ("uvcheck: error: cannot draw nodes without coordinates "
                             "(node NAME at (X, Y);): b\n")
