"""Importing STRANDS topological maps: both formats, hand-computed travel times, bad input."""
from __future__ import annotations

import re
import textwrap

import pytest
import yaml
from click.testing import CliRunner

from uvcheck.cli import main
from uvcheck.maps import MapError, import_strands, map_block, quick_tour, yaml_marks
from uvcheck.maps.cli import maps
from uvcheck.maps.yaml_marks import load_marked, where

# Three nodes: A (0, 0), B (3, 4), C (3, 0). |AB| = 5 m, |AC| = 3 m, |BC| = 4 m.
LEGACY = """\
- meta: {map: test_map, node: A, pointset: test_set}
  node:
    name: A
    map: test_map
    pointset: test_set
    pose:
      position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    edges:
    - {action: move_base, edge_id: A_B, node: B, top_vel: 0.5, inflation_radius: 0.0, map_2d: test_map, recovery_behaviours_config: ''}
    - {action: move_base, edge_id: A_C, node: C, top_vel: 0.0, inflation_radius: 0.0, map_2d: test_map, recovery_behaviours_config: ''}
    localise_by_topic: ''
    verts: [{x: 0.69, y: 0.287}, {x: -0.69, y: 0.287}]
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta: {map: test_map, node: B, pointset: test_set}
  node:
    name: B
    pose:
      position: {x: 3.0, y: 4.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    edges:
    - {action: move_base, edge_id: B_A, node: A, top_vel: 0.5}
    - {action: move_base, edge_id: B_C, node: C}
- meta: {map: test_map, node: C, pointset: test_set}
  node:
    name: C
    pose:
      position: {x: 3.0, y: 0.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    edges:
    - {action: move_base, edge_id: C_A, node: A, top_vel: 1.0}
"""  # noqa: E501 - the STRANDS file as written

TMAP2 = """\
meta: {last_updated: 2024-01-01_00-00-00}
metric_map: test_map
name: test_tmap2
pointset: test_tmap2
nodes:
- meta: {map: test_map, node: A, pointset: test_tmap2}
  node:
    name: A
    parent_frame: map
    pose:
      position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    properties: {xy_goal_tolerance: 0.3, yaw_goal_tolerance: 0.1}
    edges:
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config: []
      edge_id: A_B
      fail_policy: fail
      fluid_navigation: true
      node: B
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
- meta: {map: test_map, node: B, pointset: test_tmap2}
  node:
    name: B
    parent_frame: map
    pose:
      position: {x: 3.0, y: 4.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    edges:
    - action: move_base
      config:
      - {namespace: move_base/DWAPlannerROS, name: max_vel_x, value: 0.2}
      edge_id: B_A
      node: A
    - {action: move_base, config: [], edge_id: B_r1.5-ca, node: r1.5-ca}
- meta: {map: test_map, node: r1.5-ca, pointset: test_tmap2}
  node:
    name: r1.5-ca
    parent_frame: map
    pose:
      position: {x: 3.0, y: 0.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    edges: []
"""


@pytest.fixture
def write(tmp_path):
    def write(text: str, name: str) -> str:
        path = tmp_path / name
        path.write_text(textwrap.dedent(text))
        return str(path)
    return write


def test_legacy_nodes_edges_and_times(write):
    m = import_strands(write(LEGACY, "legacy.yaml"), speed=2.0)
    assert {n: (v.x, v.y) for n, v in m.nodes.items()} == {
        "A": (0.0, 0.0), "B": (3.0, 4.0), "C": (3.0, 0.0)}
    assert m.edges == pytest.approx({
        ("A", "B"): 5 / 0.5,    # top_vel 0.5
        ("A", "C"): 3 / 2.0,    # top_vel 0 -> robot speed
        ("B", "A"): 5 / 0.5,
        ("B", "C"): 4 / 2.0,    # no top_vel -> robot speed
        ("C", "A"): 3 / 1.0,
    })
    assert m.start == "A" and m.tasks == ["B", "C"]   # default: all but the first node
    assert m.name == "test_set"


def test_legacy_writes_two_way_edges_once_and_one_way_edges_as_arrows(write):
    block = map_block(import_strands(write(LEGACY, "legacy.yaml"), speed=2.0))
    edges = sorted(line.strip() for line in block.splitlines() if "edge" in line)
    assert edges == ["edge A -- B : 10 s;", "edge A -> C : 1.5 s;", "edge B -> C : 2 s;",
                     "edge C -> A : 3 s;"]


@pytest.mark.parametrize("speed", [0.25, 0.75, 2.0])
def test_the_robot_never_goes_faster_than_its_speed_nor_an_edge_allows(write, speed):
    m = import_strands(write(LEGACY, "legacy.yaml"), speed=speed)
    assert m.edges == pytest.approx({
        ("A", "B"): 5 / min(speed, 0.5), ("A", "C"): 3 / speed,
        ("B", "A"): 5 / min(speed, 0.5), ("B", "C"): 4 / speed,
        ("C", "A"): 3 / min(speed, 1.0)})


def test_early_tmap2_config_mapping_caps_the_speed(write):
    early = TMAP2.replace("""      config:
      - {namespace: move_base/DWAPlannerROS, name: max_vel_x, value: 0.2}""",
                          "      config: {top_vel: 0.55, max_vel_x: 0.2, inflation_radius: 0}")
    early = early.replace("{action: move_base, config: [],",
                          "{action: move_base, config: {top_vel: 0.8},")
    m = import_strands(write(early, "early.tmap2.yaml"), speed=0.5)
    assert m.edges == pytest.approx({
        ("A", "B"): 5 / 0.5,          # config [] -> robot speed
        ("B", "A"): 5 / 0.2,          # the lowest limit of the mapping
        ("B", "r1_5_ca"): 4 / 0.5,    # top_vel 0.8 is above the robot speed
    })


def test_tmap2_speed_from_config_and_renamed_nodes(write):
    m = import_strands(write(TMAP2, "map.tmap2.yaml"), speed=0.5, tasks="B", start="A")
    assert m.name == "test_tmap2"
    assert set(m.nodes) == {"A", "B", "r1_5_ca"}
    assert m.original_names == {"r1_5_ca": "r1.5-ca"}
    assert m.edges == pytest.approx({
        ("A", "B"): 5 / 0.5,       # config [] -> robot speed
        ("B", "A"): 5 / 0.2,       # max_vel_x reconfigured to 0.2 m/s on this edge
        ("B", "r1_5_ca"): 4 / 0.5,
    })
    assert m.tasks == ["B"]


def test_task_patterns_select_by_regex_and_list(write):
    path = write(TMAP2, "map.tmap2.yaml")
    assert import_strands(path, tasks="r1.5-ca,B").tasks == ["B", "r1_5_ca"]
    assert import_strands(path, tasks=r"r\d.*").tasks == ["r1_5_ca"]
    with pytest.raises(MapError, match="matches no node"):
        import_strands(path, tasks="WayPoint.*")


@pytest.mark.parametrize("speed", [0.55, 0.5])  # the legacy corridors' top_vel, and below
def test_shipped_formats_agree_at_or_below_the_legacy_corridor_speed(models, speed):
    legacy = import_strands(models / "maps" / "strands_library.yaml", tasks="WayPoint.*",
                            speed=speed)
    tmap2 = import_strands(models / "maps" / "strands_library.tmap2.yaml",
                           tasks="WayPoint.*", speed=speed)
    assert legacy.nodes == tmap2.nodes and legacy.tasks == tmap2.tasks
    assert legacy.edges == pytest.approx(tmap2.edges)
    # WayPoint2 -> WayPoint4: (2, 5) -> (6, 5) is 4 m at top_vel 0.3; one way only
    assert legacy.edges[("WayPoint2", "WayPoint4")] == pytest.approx(4 / 0.3)
    assert ("WayPoint4", "WayPoint2") not in legacy.edges


BAD = {
    "syntax": ("- meta: {node: A}\n  node:\n\tname: A\n", r":3:1: YAML syntax"),
    "missing pose": ("- node: {name: A, edges: []}\n", r":1:\d+: node 'A': missing field 'pose'"),
    "missing y": ("- node:\n    name: A\n    pose: {position: {x: 1.0}}\n",
                  r":3:\d+: position of 'A': missing field 'y'"),
    "unknown node": (LEGACY.replace("edge_id: C_A, node: A", "edge_id: C_Z, node: Z"),
                     r":32:7: edge from 'C' to unknown node 'Z'"),
    "not a map": ("just: text\n", "not a STRANDS topological map"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_is_one_clear_line_exit_2_and_no_output(case, write, tmp_path):
    text, expected = BAD[case]
    source = write(text, "bad.yaml")
    out = tmp_path / "out.uvm"
    result = CliRunner().invoke(main, ["maps", "import", source, "--out", str(out)])
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in result.output
    assert lines[0].startswith(f"{source}")
    assert re.search(expected, lines[0]), lines[0]
    assert not out.exists() and list(tmp_path.iterdir()) == [tmp_path / "bad.yaml"]


def test_cli_import_writes_map_block_only(write, tmp_path):
    out = tmp_path / "m.uvm"
    result = CliRunner().invoke(maps, ["import", write(LEGACY, "legacy.yaml"), "--out",
                                       str(out), "--speed", "2", "--domain", "map",
                                       "--tasks", "B"])
    assert result.exit_code == 0, result.output
    text = out.read_text()
    assert "task B uv difficulty difficulty_B;" in text and "edge A -- B : 10 s;" in text
    assert "model " not in text and "planner" not in text


def _node(name: str, x: float, *targets: str, y: float = 0.0) -> str:
    edges = "".join(f"\n    - {{action: move_base, edge_id: {name}_{t}, node: {t}}}"
                    for t in targets)
    return (f"- meta: {{map: m, node: {name}, pointset: rows}}\n  node:\n    name: {name}\n"
            f"    pose: {{position: {{x: {x}, y: {y}, z: 0.0}}}}\n"
            f"    edges:{edges if targets else ' []'}\n")


def one_way_corridor(row_lengths) -> str:
    """A dock that only undocks onto a one-way corridor c0 -> c1 -> ... (2 m apart), with a
    two-way row r<k> of the given length (m) off each corridor node."""
    n = len(row_lengths)
    nodes = [_node("ChargingPoint", -1, "c0")]
    for k, length in enumerate(row_lengths):
        nodes.append(_node(f"c{k}", 2 * k, f"r{k}", *[f"c{k + 1}"] * (k < n - 1)))
        nodes.append(_node(f"r{k}", 2 * k, f"c{k}", y=length))
    return "".join(nodes)


@pytest.mark.filterwarnings("error")
def test_a_one_way_corridor_gets_the_tour_along_it(write, tmp_path):
    # nearest neighbour would take the short row r1 first and never get back to r0
    source = write(one_way_corridor([6, 1, 2]), "rows.yaml")
    m = import_strands(source, speed=1.0, tasks=r"r\d")
    assert quick_tour(m) == ["ChargingPoint", "r0", "r1", "r2"]
    out = tmp_path / "rows.uvm"
    result = CliRunner().invoke(main, ["maps", "import", source, "--out", str(out),
                                       "--speed", "1", "--tasks", r"r\d"])
    assert result.exit_code == 0, result.output
    # tour 1 + 6 + (6 + 2 + 1) + (1 + 2 + 2) = 21 s, three tasks at 70 s: 231 s -> 4 min
    assert "horizon = 4 min;" in out.read_text()


def test_a_large_one_way_map_gets_a_tour_from_the_heuristic(write):
    m = import_strands(write(one_way_corridor([6, 1, 2] * 4), "long.yaml"), tasks=r"r\d+")
    tour = quick_tour(m)  # 12 tasks: beyond the exact limit
    assert tour == ["ChargingPoint"] + [f"r{k}" for k in range(12)]


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("command", ["import", "plot"])
def test_no_tour_along_one_way_edges_is_one_clear_line(write, tmp_path, command):
    two_ends = (_node("ChargingPoint", 0, "A") + _node("A", 2, "row1", "row2")
                + _node("row1", 1) + _node("row2", 6))  # two one-way row ends
    source = write(two_ends, "ends.yaml")
    out = tmp_path / "out.uvm"
    args = ["--tour", "quick"] if command == "plot" else []
    result = CliRunner().invoke(main, ["maps", command, source, "--out", str(out), *args])
    assert result.exit_code == 2
    assert result.stderr.strip().splitlines() == [
        f"{source}: no tour through the tasks exists along the map's directed edges: neither "
        "of row1 and row2 can be reached from the other; choose tasks that one path can "
        "visit with --tasks"]
    assert not out.exists()


# A real map's clutter: a second dock that only undocks, an isolated no_go node and a
# reachable one; none of them can be (or may be) served.
CLUTTERED = (_node("ChargingPoint", 0, "A") + _node("A", 2, "ChargingPoint", "B", "no-go-2")
             + _node("B", 4, "A") + _node("ChargingPoint2", 2, "A", y=2)
             + _node("no_go_1", 9) + _node("no-go-2", 2, "A", y=-2))


@pytest.mark.filterwarnings("error")
def test_default_tasks_leave_out_unreachable_and_no_go_nodes(write, tmp_path):
    source = write(CLUTTERED, "site.yaml")
    m = import_strands(source)
    assert m.start == "ChargingPoint" and m.tasks == ["A", "B"]
    assert import_strands(source, tasks="A,no_go_1").tasks == ["A", "no_go_1"]  # as asked
    out = tmp_path / "site.uvm"
    result = CliRunner().invoke(main, ["maps", "import", source, "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert result.stderr.splitlines() == [
        f"note: {source}: start ChargingPoint: the first dock (--start to choose another)",
        f"note: {source}: left out of the tasks, unreachable from ChargingPoint: "
        "ChargingPoint2, no_go_1",
        f"note: {source}: left out of the tasks, no_go nodes: no_go_2"]
    assert "task A uv" in out.read_text() and "task no_go_2" not in out.read_text()


def test_start_and_tasks_accept_the_map_names_and_the_written_names(write):
    path = write(TMAP2.replace("name: A\n", "name: dock-0\n").replace("node: A}", "node: dock-0}")
                 .replace("node: A\n", "node: dock-0\n"), "renamed.tmap2.yaml")
    for start, tasks in (("dock-0", "r1.5-ca"), ("dock_0", "r1_5_ca"), ("dock_0", r"r1.5-ca")):
        m = import_strands(path, start=start, tasks=tasks)
        assert (m.start, m.tasks) == ("dock_0", ["r1_5_ca"]), (start, tasks)
    assert import_strands(path, start="dock_0", tasks=r"r\d_\d_ca,B").tasks == ["B", "r1_5_ca"]
    with pytest.raises(MapError, match="start node 'dock_1' is not in the map"):
        import_strands(path, start="dock_1")


# The tab-indented text format of topological_utils (tmap_from_waypoints.py writes it).
TMAP_TEXT = """\
node:
\tChargingPoint
\twaypoint:
\t\t0.0,0.0,-4.88295e-05,0,0,-0.0530802,0.99859
\tedges:
\t\tWayPoint1, move_base
\t\t WayPoint2, move_base
\tvertices:
        1.380000,0.574000
        0.574000,1.380000
node:
\tWayPoint1
\twaypoint:
\t\t3.0,4.0,0.0,0,0,0.928319,-0.371784
\tedges:
\t\tChargingPoint, move_base
\t\tWayPoint2, ramp_climb
\tvertices:
        1.380000,0.574000
node:
\tWayPoint2
\twaypoint:
\t\t3.0,0.0,0.00139425,0,0,0.473654,0.880711
\tedges:
\t\tWayPoint1, ramp_climb
\tvertices:
        0.574000,1.380000
""".replace("node:\n", "node: \n")  # the tool writes a space after the keyword


def test_tab_indented_tmap_text_is_read(write, tmp_path):
    source = write(TMAP_TEXT, "site.tmap")
    m = import_strands(source, speed=0.5)
    assert {n: (v.x, v.y) for n, v in m.nodes.items()} == {
        "ChargingPoint": (0.0, 0.0), "WayPoint1": (3.0, 4.0), "WayPoint2": (3.0, 0.0)}
    assert m.edges == pytest.approx({
        ("ChargingPoint", "WayPoint1"): 10.0, ("ChargingPoint", "WayPoint2"): 6.0,
        ("WayPoint1", "ChargingPoint"): 10.0, ("WayPoint1", "WayPoint2"): 8.0,
        ("WayPoint2", "WayPoint1"): 8.0})
    assert m.start == "ChargingPoint" and m.tasks == ["WayPoint1", "WayPoint2"]
    out = tmp_path / "site.uvm"
    result = CliRunner().invoke(main, ["maps", "import", source, "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert "(STRANDS .tmap text format)" in out.read_text()


@pytest.mark.parametrize(("edit", "expected"), [
    (("\t\t3.0,4.0,", "\t\tthree,4.0,"),
     ":14:3: waypoint of 'WayPoint1': expected 'x,y,z,qx,qy,qz,qw', got 'three,4.0,"),
    (("\t\tChargingPoint, move_base", "\t\tDock, move_base"),
     ":16:3: edge from 'WayPoint1' to unknown node 'Dock'"),
])
def test_bad_tmap_text_is_located(write, edit, expected):
    source = write(TMAP_TEXT.replace(*edit), "bad.tmap")
    with pytest.raises(MapError) as error:
        import_strands(source)
    assert str(error.value).startswith(source + expected)


def _marks(obj) -> list:
    """Every (line, column) of a loaded document's mappings and lists, depth first."""
    if isinstance(obj, dict):
        return [where(obj)] + [m for v in obj.values() for m in _marks(v)]
    if isinstance(obj, list):
        return [where(obj)] + [m for v in obj for m in _marks(v)]
    return []


@pytest.mark.parametrize("name", ["strands_library.yaml", "strands_library.tmap2.yaml"])
def test_maps_load_with_libyaml_and_keep_their_positions(models, name):
    if not yaml.__with_libyaml__:
        pytest.skip("PyYAML without libyaml")
    assert issubclass(yaml_marks._MarkedLoader, yaml.CSafeLoader)
    text = (models / "maps" / name).read_text()
    fast = load_marked(text, name)
    plain = yaml.load(text, Loader=yaml_marks._PlainMarkedLoader)  # noqa: S506 - safe loader
    assert fast == plain and _marks(fast) == _marks(plain)
    assert len(_marks(fast)) > 100
