"""Real public STRANDS / L-CAS maps, each node and edge compared with an independent
reading of the file: a plain ``yaml.safe_load`` walk, the speed rule min(robot, edge limit)
and the straight-line length written out here again.

The maps are in tests/data/real_maps/ (origin and licence: its README.md), each behind a
header of ``#`` lines naming them; the checksums are of the original bytes below it.
"""
from __future__ import annotations

import functools
import hashlib
import math
from pathlib import Path

import pytest
import yaml

from uvcheck.maps import import_strands

FOLDER = Path(__file__).resolve().parent / "data" / "real_maps"
# name -> (repository, commit, path there, licence file beside the maps, SHA-256 of the
# original)
ORIGIN = {
    "aaf_simulation.yaml": (
        "https://github.com/strands-project/aaf_deployment",
        "a5c112b76b5532eec02e7d88c60378d00aab4966", "aaf_simulation/maps/aaf_simulation.yaml",
        "LICENSE-aaf_deployment",
        "99ce5157acb06c9882b1280eba67cd9b392034f5c9d54a5618ab259f3ebb1a82"),
    "riseholme.tmap2": (
        "https://github.com/LCAS/topological_navigation",
        "2779d160730a695a7039489cbed31564d16926fc", "topological_navigation/maps/riseholme.tmap2",
        "LICENSE-topological_navigation",
        "3faf609e9bc12c79960b1cde71e75dee8eb8b7eac916e39073e6fe37cfa6fd0d"),
    "network_autogen.tmap2.yaml": (
        "https://github.com/LCAS/topological_navigation",
        "78db0a5b10e23121024224673fb32ccd28e6942c",
        "topological_navigation/test/conf/network_autogen.tmap2.yaml",
        "LICENSE-topological_navigation",
        "8758776bd67d3a08bba00c9c0ec1625bd9575a22980635882508cf16d33c87f3"),
}


def split_header(data: bytes) -> tuple[str, bytes]:
    """The ``#`` lines put on top here, and the original file below them (none of the
    originals opens with one; network_autogen has ``#`` lines further down)."""
    lines = data.splitlines(keepends=True)
    count = next((i for i, line in enumerate(lines) if not line.startswith(b"#")), len(lines))
    return b"".join(lines[:count]).decode(), b"".join(lines[count:])


def real_map(name: str) -> Path:
    path = FOLDER / name
    original = split_header(path.read_bytes())[1]
    assert hashlib.sha256(original).hexdigest() == ORIGIN[name][-1], "another version"
    return path


@pytest.mark.parametrize("name", sorted(ORIGIN))
def test_each_map_names_its_origin_and_licence_and_is_that_version(name):
    *origin, licence, _ = ORIGIN[name]
    header = split_header(real_map(name).read_bytes())[0]
    assert all(part in header for part in origin) and "MIT licence" in header
    assert licence in header and (FOLDER / licence).read_text().startswith("The MIT License")


@functools.cache
def plain_reading(path: Path):
    """``yaml.safe_load`` of the file (the pure-Python loader, not the importer's), read once
    for all the tests: they only look at it."""
    return yaml.safe_load(path.read_text(encoding="utf-8"))


def entries(doc) -> list[dict]:
    return doc if isinstance(doc, list) else doc["nodes"]


def limit(edge: dict) -> float | None:
    """The edge's own speed limit, read the plain way."""
    found = []
    if edge.get("top_vel"):
        found.append(edge["top_vel"])
    config = edge.get("config") or []
    if isinstance(config, dict):
        found += [config[k] for k in ("top_vel", "max_vel_x") if config.get(k)]
    else:
        found += [c["value"] for c in config if c.get("name") in ("top_vel", "max_vel_x")
                  and c["value"]]
    return min(found) if found else None


def expected_edges(path: Path, speed: float, keep=lambda entry, edge: True) -> dict:
    """(source, target) -> seconds, from the file alone (self-loops dropped, parallel edges
    the fastest)."""
    doc = plain_reading(path)
    xy = {e["node"]["name"]: (e["node"]["pose"]["position"]["x"],
                              e["node"]["pose"]["position"]["y"]) for e in entries(doc)}
    edges: dict = {}
    for entry in entries(doc):
        name = entry["node"]["name"]
        for edge in entry["node"].get("edges") or []:
            if edge["node"] == name or not keep(entry, edge):
                continue
            edge_limit = limit(edge)
            cruise = speed if edge_limit is None else min(speed, edge_limit)
            seconds = math.dist(xy[name], xy[edge["node"]]) / cruise
            key = (name, edge["node"])
            edges[key] = min(seconds, edges.get(key, math.inf))
    return edges


def imported_edges(m) -> dict:
    original = {new: old for new, old in m.original_names.items()}
    return {(original.get(a, a), original.get(b, b)): t for (a, b), t in m.edges.items()}


@pytest.mark.parametrize("name, nodes, edges", [
    ("aaf_simulation.yaml", 91, 222),
    ("riseholme.tmap2", 138, 308),
    ("network_autogen.tmap2.yaml", 190, 437),   # 439 edge entries: two are self-loops
])
@pytest.mark.parametrize("speed", [0.3, 0.8])
def test_every_edge_of_a_real_map_as_the_file_says(name, nodes, edges, speed):
    path = real_map(name)
    m = import_strands(path, speed=speed)
    assert len(m.nodes) == nodes and len(m.edges) == edges
    expected = expected_edges(path, speed)
    got = imported_edges(m)
    assert got.keys() == expected.keys()
    for key, seconds in expected.items():
        assert got[key] == pytest.approx(seconds, rel=1e-12), key


def test_riseholme_config_mappings_cap_the_speed_and_empty_robot_types_bar_nothing():
    path = real_map("riseholme.tmap2")
    doc = plain_reading(path)
    configs = [e.get("config") for n in doc["nodes"] for e in n["node"]["edges"]]
    assert all(isinstance(c, dict) for c in configs) and len(configs) == 308
    assert {c.get("top_vel") for c in configs} == {0.55}
    fast = import_strands(path, speed=1.0)
    assert imported_edges(fast) == pytest.approx(expected_edges(path, 0.55))  # capped
    assert set(import_strands(path, robot_type="any").edges) == set(fast.edges)
    assert fast.start == "dock_0"


def allowed_for(robot: str):
    """The plain reading of the map's restrictions: 'True', or robot atoms joined by '|'."""
    def ok(restriction) -> bool:
        words = [w.strip() for w in str(restriction).split("|")]
        return words == ["True"] or f"robot_{robot}" in words
    return ok


@pytest.mark.parametrize("robot, nodes, edges", [("short", 140, 297), ("tall", 70, 170)])
def test_network_autogen_keeps_what_each_robot_type_may_use(robot, nodes, edges):
    path = real_map("network_autogen.tmap2.yaml")
    ok = allowed_for(robot)
    doc = plain_reading(path)
    kept = {e["node"]["name"] for e in doc["nodes"] if ok(e["node"]["restrictions_planning"])}

    def keep(entry, edge) -> bool:
        return (entry["node"]["name"] in kept and edge["node"] in kept
                and ok(edge["restrictions_planning"]))

    m = import_strands(path, speed=0.5, robot_type=robot)
    assert len(m.nodes) == len(kept) == nodes and len(m.edges) == edges
    assert imported_edges(m) == pytest.approx(expected_edges(path, 0.5, keep))


def test_network_autogen_tall_robot_tasks_are_what_it_can_reach_with_a_note():
    path = real_map("network_autogen.tmap2.yaml")
    ok = allowed_for("tall")
    doc = plain_reading(path)
    kept = {n["node"]["name"] for n in doc["nodes"] if ok(n["node"]["restrictions_planning"])}
    out = {n["node"]["name"]: [e["node"] for e in n["node"]["edges"]
                               if e["node"] in kept and ok(e["restrictions_planning"])]
           for n in doc["nodes"] if n["node"]["name"] in kept}
    reach, todo = {"dock-0"}, ["dock-0"]
    while todo:  # breadth-first along the directed edges the tall robot may use
        for target in out[todo.pop()]:
            if target not in reach:
                reach.add(target)
                todo.append(target)
    m = import_strands(path, robot_type="tall")
    original = {new: old for new, old in m.original_names.items()}
    assert m.start == "dock_0" and original["dock_0"] == "dock-0"
    assert sorted(original.get(t, t) for t in m.tasks) == sorted(reach - {"dock-0"})
    assert len(m.tasks) == 0 and len(kept) - len(reach) == 69  # dock-0 is cut off
    assert any(n.startswith("left out of the tasks, unreachable from dock_0: ") for n in m.notes)
    assert set(import_strands(path, robot_type="short").tasks) > set()


def test_riseholme_docks_are_one_way_edges_each_timed_by_its_action():
    path = real_map("riseholme.tmap2")
    doc = plain_reading(path)
    actions = {(n["node"]["name"], e["node"]): e["action"] for n in doc["nodes"]
               for e in n["node"]["edges"]}
    docks = {key: a for key, a in actions.items() if a in ("dock", "undock")}
    assert len(docks) == 6 and all((b, a) in docks for a, b in docks)  # dock there, undock back
    plain = import_strands(path, speed=0.5)
    timed = import_strands(path, speed=0.5, action_times={"docking": 30.0, "undocking": 10.0})
    for key, action in docks.items():
        assert timed.edges[key] == pytest.approx(plain.edges[key] + (30 if action == "dock"
                                                                     else 10))
    from uvcheck.maps import map_block
    block = map_block(timed)
    assert "edge WayPoint72 -> dock_0 : " in block and "edge dock_0 -> WayPoint72 : " in block


def test_aaf_tags_select_tasks_and_docking_takes_its_time_when_asked():
    path = real_map("aaf_simulation.yaml")
    doc = plain_reading(path)
    tagged = [e["node"]["name"] for e in doc if "walking_group_resting_point"
              in (e["meta"].get("tag") or [])]
    m = import_strands(path, tasks_tag="walking_group_resting_point")
    assert m.tasks == [t for t in tagged if t != m.start] and len(m.tasks) == 5
    docking = [(e["node"]["name"], edge["node"]) for e in doc for edge in e["node"]["edges"]
               if edge["action"] == "docking"]
    timed = import_strands(path, action_times={"docking": 30.0})
    plain = import_strands(path)
    for key in docking:
        assert timed.edges[key] == pytest.approx(plain.edges[key] + 30.0)
