"""End to end: the shipped cleaning models, solved by the core, against independent numbers.

The small model's value is recomputed here by a plain recursive Bellman equation over
(node, levels, dirtiness, time) written straight from the mission model (section 3), with
the durations and archetypes taken from the Python tables, not from the compiled model.
"""
from __future__ import annotations

import math
import re
from functools import cache

import numpy as np
import pytest

from uvcheck.cleaning.archetypes import ARCHETYPES
from uvcheck.cleaning.durations import LEVELS, STEP_MINUTES
from uvcheck.cleaning.floors import small_floor
from uvcheck.maps import read_model_map

STEP = 10.0  # seconds, the cleaning models' time step


def _api():
    return pytest.importorskip("uvcheck.api", reason="the core (uvcheck.api) is not available")


def _check(path, horizon):
    api = _api()
    try:
        return api.check(path, horizon=horizon)
    except Exception as e:  # the core may not support every planning model yet
        if "not yet supported" in str(e):
            pytest.skip(f"core: {e}")
        raise


def _archetypes(path) -> dict[str, str]:
    text = path.read_text()
    return dict(re.findall(r"task (\w+) cleaning difficulty (\w+);", text))


def independent_small_value(archetype: dict[str, str], horizon_steps: int) -> float:
    """Max expected reward of I-AD-FN on the small floor (mission model section 3)."""
    m = small_floor()
    tasks = m.tasks
    moves = {n: [(b, math.ceil(t / STEP - 1e-9)) for (a, b), t in m.edges.items() if a == n]
             for n in m.nodes}
    p_dirt = {v: ARCHETYPES[archetype[v]] for v in tasks}
    steps = [{d: [(minutes * 6, p) for minutes, p in table.items()]
              for d, table in level.items()} for level in STEP_MINUTES]
    rewards = [r for _, r in LEVELS]
    names = ("clean", "dirty", "filthy")

    def arrive(node, levels, tau):
        if node not in p_dirt:
            return value(node, levels, -1, tau)
        return sum(q * value(node, levels, d, tau) for d, q in enumerate(p_dirt[node]) if q)

    @cache
    def value(node, levels, dirt, tau):
        best = 0.0  # stop
        for target, k in moves[node]:
            if tau + k <= horizon_steps:  # else the mission ends with nothing more
                best = max(best, arrive(target, levels, tau + k))
        if node in p_dirt and levels[tasks.index(node)] < len(LEVELS):
            i = tasks.index(node)
            level = levels[i]
            raised = levels[:i] + (level + 1,) + levels[i + 1:]
            serve = 0.0
            for k, p in steps[level][names[dirt]]:
                if tau + k <= horizon_steps:  # adaptive: dirtiness re-drawn after the step
                    serve += p * (rewards[level] + arrive(node, raised, tau + k))
            best = max(best, serve)
        return best

    return arrive(m.start, (0,) * len(tasks), 0)


def test_small_model_value_matches_an_independent_bellman_recursion(models):
    path = models / "cleaning_small.uvm"
    result = _check(path, "10min")
    expected = independent_small_value(_archetypes(path), horizon_steps=60)
    # the file writes 1/3 as 0.333334/0.333333: agreement to 1e-4 is the rounding's share
    assert result.values["best"] == pytest.approx(expected, abs=1e-4)
    # four vacuum steps alone take at least 4 x 3 min > 10 min
    assert result.values["p_all_vacuumed"] == 0.0


def test_small_model_default_horizon_is_about_enough_to_vacuum_every_room(models):
    result = _check(models / "cleaning_small.uvm", None)
    assert result.values["p_all_vacuumed"] > 0.9
    assert 400 <= result.values["best"] <= 4 * sum(r for _, r in LEVELS)


def test_office_model_value_lies_between_simple_policy_and_knapsack_bounds(models):
    path = models / "cleaning_office.uvm"
    result = _check(path, "10min")
    best = result.values["best"]
    # Upper bound, ignoring travel: in 60 steps, at most 3 vacuum steps of >= 18 steps each
    # (the best reward rate: mopping and sanitising earn 50/24 and 25/12 per step).
    assert best <= 300 + 1e-9
    # Lower bound: go to the tour's first room, vacuum once, stop. Whatever room that is,
    # it is at most `far` steps from the base and vacuuming it fits with probability >= p.
    lower = 100 * min(_vacuum_fits(arch, 60 - _steps_from_base(path, room))
                      for room, arch in _archetypes(path).items())
    assert best >= lower - 1e-9 and lower > 50


def _steps_from_base(path, room) -> int:
    import networkx as nx

    m = read_model_map(path).map
    g = nx.DiGraph()
    g.add_weighted_edges_from((a, b, math.ceil(t / STEP - 1e-9)) for (a, b), t in m.edges.items())
    return nx.shortest_path_length(g, m.start, room, weight="weight")


def _vacuum_fits(archetype: str, steps_left: int) -> float:
    p = ARCHETYPES[archetype]
    fits = [sum(q for minutes, q in STEP_MINUTES[0][d].items() if minutes * 6 <= steps_left)
            for d in ("clean", "dirty", "filthy")]
    return float(np.dot(p, fits))
