"""Table I from the pipeline: H(α) from the tour rounded to whole steps, the map with real
shortcuts, the baseline's readings and `uv generate` for both tiny maps."""

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from uvcheck import experiments
from uvcheck.alpha import alpha_bound
from uvcheck.api import load
from uvcheck.cli import main

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO / "models"
MINI = (REPO / "tests" / "data" / "mini_two_shelves.uvm").read_text()


def _steps(mission, a, b):
    """Shortest travel between two nodes in seconds of whole steps (Dijkstra by hand)."""
    import networkx as nx
    graph = nx.DiGraph()
    rounded = experiments.rounded_mission(mission)
    for e in rounded.edges:
        graph.add_edge(e.source, e.target, weight=e.travel.mean_seconds())
    return nx.shortest_path_length(graph, mission.node_index(a), mission.node_index(b),
                                   weight="weight")


def test_the_fully_connected_map_rounds_to_the_partial_maps_tour():
    partial, full = load(MODELS / "uv_tiny.uvm"), load(MODELS / "uv_tiny_fc.uvm")
    seconds = sorted({s for e in full.edges for s in e.travel.seconds})
    assert seconds[:3] == [18.0, 21.6, 24.0]
    rounded = sorted({s for e in experiments.rounded_mission(full).edges
                      for s in e.travel.seconds})
    assert rounded[:3] == [20.0, 25.0, 30.0]
    # unrounded F's tour is 117.6 s, rounded it is P's 130 s: the bound of today's
    # --per-map-bounds for F was 13 s short of the time its tour takes in steps
    assert alpha_bound(full, (1, 0, 0)).tour_seconds == pytest.approx(117.6, abs=0.05)
    assert alpha_bound(experiments.rounded_mission(full), (1, 0, 0)).tour_seconds == 130
    assert alpha_bound(experiments.rounded_mission(partial), (1, 0, 0)).tour_seconds == 130


def test_the_shortcut_map_is_really_shorter_after_rounding():
    partial, shortcuts = load(MODELS / "uv_tiny.uvm"), load(MODELS / "uv_tiny_shortcuts.uvm")
    assert len(shortcuts.edges) == 2 * 21  # every pair of the 7 nodes, both ways
    pairs = [("shelf2", "shelf5"), ("shelf1", "shelf6"), ("base", "shelf6"),
             ("shelf3", "shelf4")]
    assert [(_steps(partial, a, b), _steps(shortcuts, a, b)) for a, b in pairs] == [
        (65.0, 25.0), (65.0, 45.0), (65.0, 60.0), (65.0, 45.0)]
    # the tour along the aisles is the same; the shortcuts serve re-routing
    assert alpha_bound(experiments.rounded_mission(shortcuts), (1, 0, 0)).tour_seconds == 130


def test_baseline_readings_score_the_same_runs_two_ways(write_model):
    partial = write_model(MINI.replace("EXTRA", ""), "p.uvm")
    full = write_model(MINI.replace("EXTRA", "edge base -- b : 15 s;"), "f.uvm")
    result = experiments.table1(runs=50, seed=3, partial=partial, full=full, exact=False,
                                rounded_tour=True, readings=True)
    assert result.rounded_tour and set(result.baseline_readings) == {
        (conn, b) for conn in "PF" for b in range(3)}
    for (conn, b), scored in result.baseline_readings.items():
        kept, zero = scored["kept"], scored["nothing on time-out"]
        assert np.array_equal(kept, result.cells[("Baseline", conn, b)].rewards)
        assert ((zero == kept) | (zero == 0)).all()
        assert np.mean(zero != kept) <= result.baseline_timeouts[(conn, b)]
    text = experiments.format_table1(result)
    assert "(tour with travel times rounded up to whole steps)" in text
    assert "Baseline readings" in text and "nothing on time-out" in text


@pytest.mark.slow
def test_generate_maps_writes_both_tiny_maps_from_algorithm_1(tmp_path):
    paths = experiments.generate_maps(tmp_path / "gen", samples=200)
    assert sorted(paths) == ["F", "P"]
    for path in paths.values():
        mission = load(path)
        assert len(mission.tasks) == 6
        low = mission.services["uv"].duration(0, 1, 0)
        assert min(low.seconds) >= 55  # Algorithm 1's durations, not the hand-written 45-55 s
    assert len(load(paths["F"]).edges) == 2 * 21


def test_generated_runs_in_this_process_only(tmp_path):
    out = CliRunner().invoke(main, ["experiment", "table1", "--generated", "--workers", "2",
                                    "--out-dir", str(tmp_path)])
    assert out.exit_code == 2
    assert "--generated runs in this process: leave out --workers and --scheduler" in out.output
