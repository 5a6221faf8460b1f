"""The tour through a map's task nodes, and the default horizon it sizes.

The tour is the TSP planner's (`uvcheck.compiler.tour.stop_order`: exact up to 10 stops
after the start, else nearest neighbour + 2-opt) over shortest-path travel times along the
map's directed edges (scipy's Dijkstra), so it never takes a one-way edge backwards. It
illustrates a visiting order and sizes a horizon; the planner computes its tour from the
written model.
"""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from uvcheck.alpha import bound_seconds
from uvcheck.compiler.tour import path_cost, stop_order
from uvcheck.errors import MapError

from .model import TopoMap


def shortest_seconds(m: TopoMap, stops: list[str]) -> np.ndarray:
    """Shortest travel times (s) along the directed edges between ``stops``, inf where
    there is no path: the costs of `uvcheck.compiler.tour.stop_costs`, computed by
    scipy's Dijkstra, fast also on fully connected maps (n² edges).

    >>> m = TopoMap("m"); [m.add_node(n, 0, 0) for n in "abc"]
    [None, None, None]
    >>> m.add_edge("a", "b", 2.0); m.add_edge("b", "c", 3.0)
    >>> shortest_seconds(m, ["a", "c"]).tolist()
    [[0.0, 5.0], [inf, 0.0]]
    """
    index = {name: i for i, name in enumerate(m.nodes)}
    n = len(index)
    rows = np.array([index[a] for a, _ in m.edges], dtype=np.int64)
    cols = np.array([index[b] for _, b in m.edges], dtype=np.int64)
    # a sparse matrix's explicit entries are edges, so a zero-second edge stays one
    graph = csr_matrix((np.fromiter(m.edges.values(), dtype=float, count=len(m.edges)),
                        (rows, cols)), shape=(n, n))
    at = np.array([index[s] for s in stops], dtype=np.int64)
    return dijkstra(graph, directed=True, indices=at)[:, at]


def _stops_and_order(m: TopoMap) -> tuple[list[str], np.ndarray, list[int]]:
    assert m.start is not None, "a tour leaves from the map's start node"
    stops = [m.start] + [t for t in m.tasks if t != m.start]
    times = shortest_seconds(m, stops)
    order, _ = stop_order(times)
    if not np.isfinite(path_cost(times, order)):
        raise MapError(_no_order(stops, times))
    return stops, times, order


def _no_order(stops: list[str], times: np.ndarray) -> str:
    """Why no tour exists: a task the start cannot reach, or two tasks that cannot reach
    each other (each lies behind one-way edges that lead away from the other)."""
    reach = np.isfinite(times)
    hint = "; choose tasks that one path can visit with --tasks"
    if not reach[0].all():
        lost = [stops[j] for j in np.flatnonzero(~reach[0])]
        return f"tasks unreachable from {stops[0]}: {', '.join(lost)}"
    apart = np.argwhere(~reach & ~reach.T)
    i, j = (int(k) for k in apart[0])
    return (f"no tour through the tasks exists along the map's directed edges: neither of "
            f"{stops[i]} and {stops[j]} can be reached from the other{hint}")


def quick_tour(m: TopoMap) -> list[str]:
    """Start node followed by every task once, short in total travel time.

    >>> m = TopoMap("line"); [m.add_node(n, x, 0) for n, x in (("b", 0), ("t2", 2), ("t1", 1))]
    [None, None, None]
    >>> m.add_edge("b", "t1", 1, True); m.add_edge("t1", "t2", 1, True)
    >>> m.start, m.tasks = "b", ["t2", "t1"]; quick_tour(m)
    ['b', 't1', 't2']
    """
    stops, _, order = _stops_and_order(m)
    return [stops[i] for i in order]


def alpha1_horizon(m: TopoMap, service_seconds: dict[str, float]) -> str:
    """A horizon of about enough time to bring every task to level 1: H(α = 1) of mission
    model 6 (`uvcheck.alpha.bound_seconds`) over the tour and each task's
    expected level-1 time, rounded up to whole minutes and written as a ``.uvm`` duration.

    >>> m = TopoMap("line"); m.add_node("b", 0, 0); m.add_node("t", 1, 0)
    >>> m.add_edge("b", "t", 30.0, True); m.start, m.tasks = "b", ["t"]
    >>> alpha1_horizon(m, {"t": 70.0})
    '2 min'
    """
    _, times, order = _stops_and_order(m)
    seconds = bound_seconds(path_cost(times, order),
                            sum(service_seconds.get(t, 0.0) for t in m.tasks))
    return f"{max(1, int(np.ceil(seconds / 60)))} min"
