"""A quick open tour through the task nodes, for drawing on a map.

Nearest neighbour from the start, then 2-opt on the open path, over shortest-path travel
times. It illustrates a visiting order; the planner computes its own tour.
"""
from __future__ import annotations

import networkx as nx
import numpy as np

from .model import TopoMap


def travel_matrix(m: TopoMap, stops: list[str]) -> np.ndarray:
    """Shortest-path travel times (s) between ``stops`` (inf where unreachable)."""
    g = m.graph()
    times = np.full((len(stops), len(stops)), np.inf)
    for i, a in enumerate(stops):
        lengths = nx.single_source_dijkstra_path_length(g, a, weight="seconds")
        times[i] = [lengths.get(b, np.inf) for b in stops]
    return times


def quick_tour(m: TopoMap) -> list[str]:
    """Start node followed by every task once, short in total travel time.

    >>> m = TopoMap("line"); [m.add_node(n, x, 0) for n, x in (("b", 0), ("t2", 2), ("t1", 1))]
    [None, None, None]
    >>> m.add_edge("b", "t1", 1, True); m.add_edge("t1", "t2", 1, True)
    >>> m.start, m.tasks = "b", ["t2", "t1"]; quick_tour(m)
    ['b', 't1', 't2']
    """
    stops = [m.start] + [t for t in m.tasks if t != m.start]
    times = travel_matrix(m, stops)
    order = _nearest_neighbour(times)
    return [stops[i] for i in _two_opt(order, times)]


def _nearest_neighbour(times: np.ndarray) -> list[int]:
    order, left = [0], set(range(1, len(times)))
    while left:
        here = order[-1]
        nxt = min(left, key=lambda j: (times[here, j], j))
        order.append(nxt)
        left.remove(nxt)
    return order


def _two_opt(order: list[int], times: np.ndarray, rounds: int = 50) -> list[int]:
    """Reverse segments (never moving the start) while that shortens the open path.

    Times may be asymmetric (one-way edges), so a reversal's gain includes the
    segment's own arcs run backwards; prefix sums make each candidate O(1).
    """
    n = len(order)
    for _ in range(rounds):
        o = np.array(order)
        fwd, bwd = times[o[:-1], o[1:]], times[o[1:], o[:-1]]
        cf, cb = np.concatenate([[0], np.cumsum(fwd)]), np.concatenate([[0], np.cumsum(bwd)])
        best, move = -1e-9, None
        for i in range(1, n - 1):
            for j in range(i + 1, n):
                after = times[o[i], o[j + 1]] - times[o[j], o[j + 1]] if j + 1 < n else 0.0
                gain = (times[o[i - 1], o[i]] - times[o[i - 1], o[j]] - after
                        + (cf[j] - cf[i]) - (cb[j] - cb[i]))
                if gain > -best:
                    best, move = -gain, (i, j)
        if move is None:
            break
        i, j = move
        order = order[:i] + order[i:j + 1][::-1] + order[j + 1:]
    return order


def tour_seconds(m: TopoMap, tour: list[str]) -> float:
    """Total shortest-path travel time (s) of visiting ``tour`` in order."""
    times = travel_matrix(m, tour)
    return float(sum(times[i, i + 1] for i in range(len(tour) - 1)))


def alpha1_horizon(m: TopoMap, service_seconds: dict[str, float]) -> str:
    """A horizon of about enough time to bring every task to level 1 (mission model 6).

    Quick-tour travel time plus each task's expected level-1 time, rounded up to whole
    minutes and written as a ``.uvm`` duration.
    """
    total = tour_seconds(m, quick_tour(m)) + sum(service_seconds.get(t, 0.0) for t in m.tasks)
    return f"{max(1, int(np.ceil(total / 60)))} min"
