"""Generated floors, the plot, and the shipped map files."""
from __future__ import annotations

import math
import re

import networkx as nx
import pytest
from click.testing import CliRunner

from uvcheck.cli import main
from uvcheck.maps import generate_floor, read_model_map
from uvcheck.maps.cli import maps
from uvcheck.maps.generate import STOP_SPACING

SIZES = (20, 50, 100)


@pytest.mark.parametrize("kind", ["office", "library"])
@pytest.mark.parametrize("n", SIZES)
def test_floor_has_exactly_n_reachable_tasks_and_metric_times(kind, n):
    m = generate_floor(kind, n, seed=4, speed=0.5)
    assert len(m.tasks) == len(set(m.tasks)) == n
    assert m.start == "base" and m.start not in m.tasks
    assert nx.is_strongly_connected(m.graph())
    for (a, b), seconds in m.edges.items():
        assert m.edges[(b, a)] == seconds   # corridors and doors are two-way
        assert seconds == pytest.approx(math.dist(
            (m.nodes[a].x, m.nodes[a].y), (m.nodes[b].x, m.nodes[b].y)) / 0.5)
        assert seconds > 0


def test_floor_is_deterministic_for_a_seed_and_varies_with_it():
    a, b = generate_floor("library", 50, seed=7), generate_floor("library", 50, seed=7)
    assert a.nodes == b.nodes and a.edges == b.edges
    assert generate_floor("library", 50, seed=8).nodes != a.nodes


def test_library_stops_are_two_metres_apart_along_an_aisle():
    m = generate_floor("library", 20, seed=1)
    assert m.distance("shelf_a00_0", "shelf_a00_1") == pytest.approx(STOP_SPACING)


def test_plot_writes_a_png(tmp_path, models):
    out = tmp_path / "office.png"
    result = CliRunner().invoke(maps, ["plot", str(models / "cleaning_office.uvm"),
                                       "--out", str(out), "--tour", "quick"])
    assert result.exit_code == 0, result.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 20_000


def test_plot_rejects_an_unknown_tour_node(tmp_path, models):
    result = CliRunner().invoke(main, ["maps", "plot", str(models / "cleaning_small.uvm"), "--out",
                                       str(tmp_path / "p.png"), "--tour", "base,nowhere"])
    assert result.exit_code == 2
    assert result.stderr == "uvcheck: error: --tour: unknown nodes nowhere\n"
    assert not (tmp_path / "p.png").exists()


def test_cli_generate_writes_a_complete_model(tmp_path):
    out = tmp_path / "lib.uvm"
    result = CliRunner().invoke(maps, ["generate", "--kind", "library", "--tasks", "20",
                                       "--seed", "1", "--out", str(out)])
    assert result.exit_code == 0, result.output
    text = out.read_text()
    assert text.count("\n  task ") == 20 and text.count("distribution d_") == 20
    assert re.search(r'^model "lib" \{ time_step = 5 s; horizon = \d+ min; \}$', text, re.M)
    # no library beside it: the model carries the UV library whole, so it solves there
    assert "include" not in text and "service uv {" in text
    assert "planner { model = I-ST-TSP; }" in text


# name: (nodes, two-way edges written with "--", tasks) of the shipped generated maps
SHIPPED = {"library_20": 20, "library_50": 50, "library_100": 100,
           "office_50": 50, "office_100": 100}


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_shipped_generated_maps_match_the_generator(name, models):
    kind, n = name.split("_")
    scanned = read_model_map(models / "maps" / f"{name}.uvm")
    fresh = generate_floor(kind, int(n), seed=1)
    assert set(scanned.map.nodes) == set(fresh.nodes)
    assert scanned.map.tasks == fresh.tasks and len(scanned.map.tasks) == SHIPPED[name]
    assert scanned.map.edges == pytest.approx(fresh.edges, abs=5e-4)   # written to 1 ms
