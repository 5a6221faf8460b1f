"""End to end: the shipped map models load in the core exactly as the map files say."""
from __future__ import annotations

import math
from pathlib import Path

import pytest

from uvcheck.maps import import_strands, read_model_map

MODELS = Path(__file__).resolve().parent.parent / "models"
SHIPPED = sorted(p.relative_to(MODELS).as_posix() for p in (MODELS / "maps").glob("*.uvm")) + [
    "cleaning_small.uvm", "cleaning_office.uvm"]


def _load(relative: str):
    api = pytest.importorskip("uvcheck.api", reason="the core (uvcheck.api) is not available")
    path = MODELS / relative
    for library in read_model_map(path).missing_includes:
        pytest.skip(f"{relative} includes {library}, which does not exist yet")
    return api.load(path)


@pytest.mark.parametrize("relative", SHIPPED)
def test_core_sees_the_written_nodes_tasks_and_rounded_edges(relative):
    mission = _load(relative)
    scanned = read_model_map(MODELS / relative).map
    names = [n.name for n in mission.nodes]
    assert set(names) == set(scanned.nodes)
    assert names[mission.start] == scanned.start
    assert sorted(names[t.node] for t in mission.tasks) == sorted(scanned.tasks)
    steps = {}
    for edge in mission.edges:
        values, _ = edge.travel.steps(mission.time_step)
        steps[(names[edge.source], names[edge.target])] = int(values[0])
    assert steps == {e: math.ceil(t / mission.time_step - 1e-9) for e, t in scanned.edges.items()}


def test_shipped_import_matches_a_fresh_import():
    fresh = import_strands(MODELS / "maps" / "strands_library.yaml", tasks="WayPoint.*",
                           speed=0.55)  # as make_maps.py imports it: the corridors' top_vel
    shipped = read_model_map(MODELS / "maps" / "strands_library.uvm").map
    assert shipped.edges == pytest.approx(fresh.edges, abs=5e-4)
    assert shipped.tasks == fresh.tasks and shipped.start == fresh.start == "ChargingPoint"
    fc = read_model_map(MODELS / "maps" / "strands_library_fc.uvm").map
    assert len(fc.edges) == 11 * 10   # every ordered pair of the 11 nodes


@pytest.mark.parametrize("relative", ["maps/strands_library.uvm", "maps/library_20.uvm"])
def test_uv_map_models_solve_within_reward_bounds(relative):
    api = pytest.importorskip("uvcheck.api", reason="the core (uvcheck.api) is not available")
    _load(relative)
    try:
        result = api.check(MODELS / relative, horizon="10min")
    except Exception as e:
        if "not yet supported" in str(e):
            pytest.skip(f"core: {e}")
        raise
    tasks = len(read_model_map(MODELS / relative).map.tasks)
    assert 0 < result.values["best"] <= tasks * (100 + 50 + 25)
