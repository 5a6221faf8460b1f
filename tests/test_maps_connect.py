"""The fully connected variant: straight-line times, written as seconds, rounded up to steps."""
from __future__ import annotations

import math

import pytest
from click.testing import CliRunner

from uvcheck.maps import TopoMap, fully_connected, map_block
from uvcheck.maps.cli import maps

# A (0, 0), B (3, 4), C (1, 1): |AB| = 5, |AC| = sqrt(2), |BC| = sqrt(13) metres.
SPEED = 0.5
HAND = {("A", "B"): 10.0, ("A", "C"): 2 * math.sqrt(2), ("B", "C"): 2 * math.sqrt(13)}
WRITTEN = {("A", "B"): "10 s", ("A", "C"): "2.828 s", ("B", "C"): "7.211 s"}
STEPS_5S = {("A", "B"): 2, ("A", "C"): 1, ("B", "C"): 2}   # ceil(10/5), ceil(2.83/5), ceil(7.21/5)


def triangle() -> TopoMap:
    m = TopoMap("tri")
    for name, x, y in (("A", 0, 0), ("B", 3, 4), ("C", 1, 1)):
        m.add_node(name, x, y)
    m.add_edge("A", "B", 99.0)   # the map's own edges are replaced, not kept
    m.start, m.tasks = "A", ["B", "C"]
    return m


def test_times_are_euclidean_distance_over_speed_both_ways():
    fc = fully_connected(triangle(), SPEED)
    expected = {**HAND, **{(b, a): t for (a, b), t in HAND.items()}}
    assert fc.edges == pytest.approx(expected)
    assert fc.name == "tri_fc" and fc.start == "A" and fc.tasks == ["B", "C"]


def test_written_seconds():
    block = map_block(fully_connected(triangle(), SPEED))
    for (a, b), text in WRITTEN.items():
        assert f"edge {a} -- {b} : {text};" in block
    assert "->" not in block


MODEL_HEAD = """\
model "tri_fc" { time_step = 5 s; horizon = 2 min; }
difficulty localisation { low, medium, high }
service uv {
  level D90 reward 100;
  duration loglinear (1) { low: {40 s: 1}; medium: {45 s: 1}; high: {50 s: 1}; }
}
distribution difficulty_B = {low: 0.5, high: 0.5};
distribution difficulty_C = {medium: 1};
"""


def test_core_rounds_written_seconds_up_to_steps(tmp_path):
    api = pytest.importorskip("uvcheck.api", reason="the core's loader is not available yet")
    path = tmp_path / "tri_fc.uvm"
    path.write_text(MODEL_HEAD + map_block(fully_connected(triangle(), SPEED))
                    + "\nplanner { model = I-AD-FN; }\n")
    mission = api.load(path)
    names = [n.name for n in mission.nodes]
    steps = {}
    for edge in mission.edges:
        values, probs = edge.travel.steps(mission.time_step)
        assert list(probs) == [1.0]
        steps[(names[edge.source], names[edge.target])] = int(values[0])
    for (a, b), k in STEPS_5S.items():
        assert steps[(a, b)] == steps[(b, a)] == k == math.ceil(HAND[(a, b)] / 5)


def test_cli_fully_connected_import_of_shipped_map(models, tmp_path):
    out = tmp_path / "lib_fc.uvm"
    result = CliRunner().invoke(maps, [
        "import", str(models / "maps" / "strands_library.yaml"), "--out", str(out),
        "--tasks", "WayPoint.*", "--fully-connected", "--speed", "0.5", "--domain", "map"])
    assert result.exit_code == 0, result.output
    edges = [line for line in out.read_text().splitlines() if line.strip().startswith("edge")]
    assert len(edges) == 11 * 10 // 2   # every pair of the 11 nodes, once, two-way
    # ChargingPoint (0, 0) to WayPoint6 (10, 5): sqrt(125) m at 0.5 m/s = 22.3607 s
    assert "  edge ChargingPoint -- WayPoint6 : 22.361 s;" in edges


@pytest.mark.parametrize("connected", [False, True])
def test_tour_times_are_the_planners_shortest_paths_without_python_dijkstra(
        models, monkeypatch, connected):
    from uvcheck.compiler.tour import stop_costs
    from uvcheck.maps import generate_floor, import_strands
    from uvcheck.maps.tour import alpha1_horizon, shortest_seconds
    floors = [import_strands(models / "maps" / "strands_library.yaml", tasks="WayPoint.*"),
              generate_floor("office", 30, seed=2)]
    for m in (fully_connected(f, SPEED) if connected else f for f in floors):
        stops = [m.start, *m.tasks]
        expected, _ = stop_costs(m.graph(), stops, weight="seconds")
        assert shortest_seconds(m, stops) == pytest.approx(expected, rel=1e-12)
        horizon = alpha1_horizon(m, {})
        monkeypatch.setattr("networkx.single_source_dijkstra", None)  # no Python Dijkstra
        assert alpha1_horizon(m, {}) == horizon
        monkeypatch.undo()
