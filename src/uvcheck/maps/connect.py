"""The fully connected variant of a map: every pair of nodes joined in a straight line."""
from __future__ import annotations

import numpy as np

from .model import TopoMap
from .strands import DEFAULT_SPEED


def pairwise_seconds(xy: np.ndarray, speed: float) -> np.ndarray:
    """Straight-line travel times (s) between all rows of an ``(n, 2)`` coordinate array.

    >>> float(pairwise_seconds(np.array([[0.0, 0.0], [3.0, 4.0]]), 0.5)[0, 1])
    10.0
    """
    diff = xy[:, None, :] - xy[None, :, :]
    return np.hypot(diff[..., 0], diff[..., 1]) / speed


def fully_connected(m: TopoMap, speed: float = DEFAULT_SPEED) -> TopoMap:
    """A copy of ``m`` whose edges join every node pair, time = distance / ``speed``.

    >>> base = TopoMap("m"); base.add_node("a", 0, 0); base.add_node("b", 3, 4)
    >>> fully_connected(base, 0.5).edges[("b", "a")]
    10.0
    """
    names = list(m.nodes)
    seconds = pairwise_seconds(m.coordinates(names), speed)
    fc = TopoMap(f"{m.name}_fc", dict(m.nodes), start=m.start, tasks=list(m.tasks),
                 source=f"{m.source}, fully connected at {speed:g} m/s",
                 original_names=dict(m.original_names))
    for i, j in zip(*np.triu_indices(len(names), k=1)):
        fc.add_edge(names[i], names[j], float(seconds[i, j]), both_ways=True)
    return fc
