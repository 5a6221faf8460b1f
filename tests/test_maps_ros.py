"""What ROS users expect of an import: robot restrictions, tagged tasks, a dock to start
from, actions that take time, and the map's frame."""
from __future__ import annotations

import math
import textwrap

import pytest
from click.testing import CliRunner

from uvcheck.cli import main
from uvcheck.errors import UsageError
from uvcheck.maps import MapError, import_strands
from uvcheck.maps.actions import TYPICAL, action_times
from uvcheck.maps.restrictions import allows


def node(name, x, y, edges, restriction="'True'", extra=""):
    lines = [f"- meta: {{map: m, node: {name}, pointset: p{extra}}}",
             "  node:", f"    name: {name}", "    parent_frame: map",
             f"    pose: {{position: {{x: {x}, y: {y}, z: 0}}, orientation: {{w: 1}}}}",
             f"    restrictions_planning: {restriction}", "    edges:"]
    lines += [f"    - {{action: {action}, edge_id: {name}_{target}, node: {target}, config: [], "
              f"restrictions_planning: {r}}}" for target, action, r in edges]
    return "\n".join(lines if edges else lines[:-1] + ["    edges: []"])


# dock_0 (0,0) -> r1 (4,0) <-> r2 (4,3): r2 is for the tall robot only, the dock one-way.
SITE = "\n".join([
    "meta: {last_updated: x}", "name: site", "metric_map: m", "nodes:",
    node("dock_0", 0, 0, [("r1", "undocking", "'True'")]),
    node("r1", 4, 0, [("r2", "row_change", "robot_tall"), ("dock_0", "docking", "'True'")],
         extra=", tag: [row_1]"),
    node("r2", 4, 3, [("r1", "row_change", "robot_short | robot_tall")], "robot_tall",
         extra=", tag: [row_1, row_2]"),
])


@pytest.fixture
def site(tmp_path):
    path = tmp_path / "site.tmap2.yaml"
    path.write_text(SITE)
    return str(path)


def test_restriction_expressions_as_the_restrictions_manager_reads_them():
    assert allows("robot_short | robot_tall", "short") and not allows("robot_tall", "short")
    assert allows("~robot_tall", "short") and not allows("!robot_short", "robot_short")
    assert allows("True", "short") is True and allows("False", "short") is False
    assert allows("robot_short & obstacleFree_1", "short")  # runtime atoms: satisfied
    assert allows({"robot_type": ["short", "tall"]}, "tall") and allows("robot_tall", None)
    with pytest.raises(MapError, match="not a boolean expression"):
        allows("robot_short |", "short")


def test_robot_type_keeps_only_what_that_robot_may_use(site):
    every = import_strands(site)
    assert set(every.nodes) == {"dock_0", "r1", "r2"} and len(every.edges) == 4
    assert "all kept (--robot-type to choose)" in every.notes[0]
    short = import_strands(site, robot_type="short")
    assert set(short.nodes) == {"dock_0", "r1"}
    assert set(short.edges) == {("dock_0", "r1"), ("r1", "dock_0")}
    assert "robot type short: left out 1 node(s) and 2 edge(s)" in short.notes[0]
    tall = import_strands(site, robot_type="robot_tall")
    assert set(tall.edges) == set(every.edges)
    with pytest.raises(MapError, match="the map's robot types are short, tall"):
        import_strands(site, robot_type="wide")


def test_legacy_restrictions_with_robot_type(tmp_path):
    legacy = textwrap.dedent("""\
        - meta: {map: m, node: A, pointset: p}
          node:
            name: A
            pose: {position: {x: 0, y: 0}}
            edges: [{action: move_base, edge_id: A_B, node: B}]
        - meta: {map: m, node: B, pointset: p}
          node:
            name: B
            pose: {position: {x: 1, y: 0}}
            restrictions: {robot_type: [big]}
            edges: [{action: move_base, edge_id: B_A, node: A}]
        - meta: {map: m, node: C, pointset: p}
          node:
            name: C
            pose: {position: {x: 0, y: 1}}
            restrictions: {robot_type: small}
            edges: [{action: move_base, edge_id: C_A, node: A}]
        """)
    path = tmp_path / "legacy.yaml"
    path.write_text(legacy)
    assert set(import_strands(path, robot_type="small").nodes) == {"A", "C"}
    assert set(import_strands(path, robot_type="big").nodes) == {"A", "B"}


def test_tasks_by_tag_and_the_dock_as_start(site):
    m = import_strands(site, tasks_tag="row_2")
    assert m.start == "dock_0" and m.tasks == ["r2"]
    assert import_strands(site, tasks_tag="row_1").tasks == ["r1", "r2"]
    assert "start dock_0: the first dock (--start to choose another)" in m.notes
    with pytest.raises(MapError, match="--tasks-tag 'row_9': no node has this tag"):
        import_strands(site, tasks_tag="row_9")
    with pytest.raises(MapError, match="give --tasks or --tasks-tag, not both"):
        import_strands(site, tasks="r1", tasks_tag="row_1")


def test_actions_add_their_time_only_when_asked(site):
    plain = import_strands(site, speed=0.5)
    assert plain.edges[("dock_0", "r1")] == pytest.approx(4 / 0.5)
    assert any("docking, row_change, undocking are timed as straight-line" in n
               for n in plain.notes)
    timed = import_strands(site, speed=0.5, action_times=action_times(["typical",
                                                                        "docking=1min"]))
    assert timed.edges[("dock_0", "r1")] == pytest.approx(8 + TYPICAL["undocking"])
    assert timed.edges[("r1", "dock_0")] == pytest.approx(8 + 60)
    assert timed.edges[("r1", "r2")] == pytest.approx(6 + TYPICAL["row_change"])
    with pytest.raises(UsageError, match="expected ACTION=DURATION"):
        action_times(["docking"])


TURNED = ("\ntransformation: {child: topo_map, parent: map, "
          "rotation: {w: 0.7071067811865476, x: 0, y: 0, z: 0.7071067811865476}, "
          "translation: {x: 10, y: 0, z: 0}}\n")


def test_a_transformation_moves_the_nodes_given_in_its_child_frame(tmp_path):
    path = tmp_path / "turned.tmap2.yaml"
    path.write_text(SITE.replace("parent_frame: map", "parent_frame: topo_map") + TURNED)
    m = import_strands(path)
    assert (m.nodes["r1"].x, m.nodes["r1"].y) == pytest.approx((10, 4))
    assert (m.nodes["dock_0"].x, m.nodes["dock_0"].y) == pytest.approx((10, 0))
    assert m.edges[("r1", "r2")] == pytest.approx(3 / 0.5)  # a rigid move keeps lengths
    assert ("positions of 3 node(s) moved from frame 'topo_map' into 'map' by the map's "
            "transformation (yaw 90 deg, offset 10, 0 m)") in m.notes


def test_nodes_in_the_parent_frame_stay_and_the_transformation_is_noted(tmp_path):
    path = tmp_path / "turned.tmap2.yaml"
    path.write_text(SITE + TURNED)  # the nodes say parent_frame: map, as the manager writes
    m = import_strands(path)
    assert (m.nodes["r1"].x, m.nodes["r1"].y) == (4.0, 0.0)
    assert any("transformation ('topo_map' in 'map') is not the identity; no node is given "
               "in 'topo_map'" in n for n in m.notes)
    identity = TURNED.replace("w: 0.7071067811865476", "w: 1").replace(
        "z: 0.7071067811865476", "z: 0").replace("x: 10", "x: 0")
    path.write_text(SITE.replace("parent_frame: map", "parent_frame: topo_map") + identity)
    plain = import_strands(path)
    assert not any("frame" in n for n in plain.notes)
    assert math.isclose(plain.nodes["r1"].x, 4)


def test_cli_options_and_one_line_errors(site, tmp_path):
    out = tmp_path / "site.uvm"
    ok = CliRunner().invoke(main, ["maps", "import", site, "--robot-type", "short",
                                   "--action-time", "undocking=10s", "--out", str(out)])
    assert ok.exit_code == 0, ok.output
    assert "edge dock_0 -> r1 : 18 s;" in out.read_text()
    bad = CliRunner().invoke(main, ["maps", "import", site, "--robot-type", "wide",
                                    "--out", str(out)])
    assert bad.exit_code == 2 and bad.stderr == (
        f"{site}: --robot-type 'wide': the map's robot types are short, tall\n")


def test_plot_draws_a_strands_map_as_a_robot_type_may_use_it(site, tmp_path):
    out = tmp_path / "site.png"
    result = CliRunner().invoke(main, ["maps", "plot", site, "--robot-type", "short",
                                       "--tasks-tag", "row_1", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert result.stdout == f"wrote {out}: 2 nodes, 1 tasks\n" and out.stat().st_size > 0


def test_tmap_text_edges_carry_their_action(tmp_path):
    path = tmp_path / "site.tmap"
    path.write_text("node:\n\tChargingPoint\n\twaypoint:\n\t\t0,0,0,0,0,0,1\n\tedges:\n"
                    "\t\tStation, undocking\nnode:\n\tStation\n\twaypoint:\n\t\t2,0,0,0,0,0,1\n"
                    "\tedges:\n\t\tChargingPoint, docking\n")
    m = import_strands(path, speed=0.5, action_times=action_times(["typical"]))
    assert m.edges == pytest.approx({("ChargingPoint", "Station"): 4 + TYPICAL["undocking"],
                                     ("Station", "ChargingPoint"): 4 + TYPICAL["docking"]})
