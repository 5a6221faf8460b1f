"""The per-location problems of the Lagrangian bounds (docs/bounds.md), from a checked mission.

This is compilation: the mission's step distributions (`Mission.in_steps`, the rounding
every state space uses) and its map become one `engine.weakly_coupled.Location` per task
location, plus the budget H − O of the accounting. Quantities, per task location v:
e_in(v) the least step count of any edge into v; d(v) the least travel time from the start
(each edge weighted by its least step count); τ0(v) = d(v) − e_in(v) (0 at the start);
g(v) = the least round trip out of v and back, minus e_in(v); the cap C_v = H − τ0(v).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from uvcheck.engine.weakly_coupled import Location

from . import model as m
from .spaces.base import level_rewards, service_steps, top_level

NO_RETURN = 1 << 40  # a return delay no cap reaches


@dataclass(frozen=True, eq=False)
class Relaxation:
    """The per-location problems and the budget of the shared slots."""

    locations: tuple[Location, ...]
    budget: int  # H − O: the slots any run can charge at all
    earliest: np.ndarray  # τ0(v) per task location (a huge number: unreachable)


def least_travel(mission: m.Mission) -> np.ndarray:
    """(nodes × nodes) least travel times in steps, each edge at its least outcome."""
    n = len(mission.nodes)
    weight: dict[tuple[int, int], int] = {}
    for edge, (steps, _) in zip(mission.edges, mission.in_steps.edges):
        key = (edge.source, edge.target)
        weight[key] = min(weight.get(key, int(steps[0])), int(steps[0]))
    if not weight:
        far = np.full((n, n), np.inf)
        np.fill_diagonal(far, 0.0)
        return far
    rows, cols = zip(*weight)
    graph = csr_matrix((list(weight.values()), (rows, cols)), shape=(n, n))
    return dijkstra(graph, directed=True)


def relaxation(mission: m.Mission, horizon_steps: int) -> Relaxation:
    """The per-location problems for I-AD-FN with the mission's reward "reward" (the same
    problems serve the one-price and the time-indexed bound)."""
    travel = least_travel(mission)
    cheapest_in = np.full(len(mission.nodes), np.inf)
    for edge, (steps, _) in zip(mission.edges, mission.in_steps.edges):
        cheapest_in[edge.target] = min(cheapest_in[edge.target], int(steps[0]))
    locations, earliest = [], []
    for task in mission.tasks:
        v = task.node
        e_in = cheapest_in[v]
        at_start = v == mission.start
        tau0 = 0.0 if at_start else travel[mission.start, v] - e_in
        trips = [int(s[0]) + travel[edge.target, v]
                 for edge, (s, _) in zip(mission.edges, mission.in_steps.edges)
                 if edge.source == v]
        round_trip = min(trips, default=np.inf)
        reachable = at_start or np.isfinite(tau0)
        cap = horizon_steps - int(tau0) if reachable else -1
        arrival = int(e_in) if np.isfinite(e_in) else NO_RETURN
        delay = int(round_trip - e_in) if np.isfinite(round_trip) else NO_RETURN
        locations.append(_location(mission, task, cap, at_start, arrival, delay))
        earliest.append(tau0 if reachable else np.inf)
    first = min([t for t in earliest if np.isfinite(t)], default=horizon_steps)
    return Relaxation(tuple(locations), max(horizon_steps - int(first), 0),
                      np.array(earliest))


def _location(mission: m.Mission, task: m.Task, cap: int, at_start: bool, arrival: int,
              delay: int) -> Location:
    """One task location's tables: step l→l+1 at each difficulty, rounded as compiled."""
    top = top_level(mission, task)
    n_diff = len(task.difficulty)
    dists = [[service_steps(mission, task, low, low + 1, d) for d in range(n_diff)]
             for low in range(top)]
    width = max([len(s) for row in dists for s, _ in row] + [1])
    steps = np.ones((top, n_diff, width), np.int64)
    probs = np.zeros((top, n_diff, width))
    for low, row in enumerate(dists):
        for d, (s, p) in enumerate(row):
            steps[low, d, :len(s)] = s
            probs[low, d, :len(s)] = p / p.sum()
    reward = np.array([level_rewards(mission, task.service, low, low + 1).get("reward", 0.0)
                       for low in range(top)])
    draw = np.asarray(task.difficulty, float)
    return Location(cap, at_start, arrival, delay, reward, steps, probs, draw / draw.sum())
