"""A quick open tour through a map's task nodes, and the default horizon it sizes.

The tour is the compiler's heuristic (`uvcheck.compiler.tour.heuristic_order`: nearest
neighbour from the start, then 2-opt) over shortest-path travel times on the map. It
illustrates a visiting order and sizes a horizon; the planner computes its own tour.
"""
from __future__ import annotations

import numpy as np

from uvcheck.compiler.alpha import bound_seconds
from uvcheck.compiler.tour import heuristic_order, path_cost, stop_costs

from .model import TopoMap


def _stops_and_order(m: TopoMap) -> tuple[list[str], np.ndarray, list[int]]:
    assert m.start is not None, "a tour leaves from the map's start node"
    stops = [m.start] + [t for t in m.tasks if t != m.start]
    times, _ = stop_costs(m.graph(), stops, weight="seconds")
    return stops, times, heuristic_order(times)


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
    model 6 (`uvcheck.compiler.alpha.bound_seconds`) over the quick tour and each task's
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
