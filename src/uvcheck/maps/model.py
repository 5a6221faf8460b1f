"""A topological map as plain data: named nodes with coordinates, timed directed edges.

This is the common currency of the maps package: the STRANDS importer and the floor
generators produce a ``TopoMap``, the ``.uvm`` writer and the plotter consume one.
Travel times are kept in seconds (floats); the ``.uvm`` language rounds them up to steps.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import networkx as nx
import numpy as np

from uvcheck.errors import MapError

# Far beyond any model's durations (10^7 steps of an hour are 3.6e10 s), and far enough
# below the largest float that the sums of a tour over a million edges stay finite.
MAX_TRAVEL_SECONDS = 1e15


@dataclass(frozen=True)
class Node:
    """A map node at metric coordinates ``(x, y)`` in metres."""

    name: str
    x: float
    y: float


@dataclass
class TopoMap:
    """Nodes, directed edges with travel times in seconds, a start node and task nodes.

    >>> m = TopoMap("demo")
    >>> m.add_node("base", 0, 0); m.add_node("room", 3, 4)
    >>> m.add_edge("base", "room", 10.0, both_ways=True)
    >>> sorted(m.edges)
    [('base', 'room'), ('room', 'base')]
    """

    name: str
    nodes: dict[str, Node] = field(default_factory=dict)
    edges: dict[tuple[str, str], float] = field(default_factory=dict)
    start: str | None = None
    tasks: list[str] = field(default_factory=list)
    source: str = ""  # one line saying where the map came from, for the file header
    original_names: dict[str, str] = field(default_factory=dict)  # renamed -> as in source
    notes: list[str] = field(default_factory=list)  # what an import left out, for the user

    def add_node(self, name: str, x: float, y: float) -> None:
        if name in self.nodes:
            raise MapError(f"duplicate node {name!r}")
        self.nodes[name] = Node(name, float(x), float(y))

    def add_edge(self, a: str, b: str, seconds: float, both_ways: bool = False) -> None:
        """Add ``a -> b`` (and ``b -> a``); a parallel edge keeps the faster time. A time
        beyond MAX_TRAVEL_SECONDS (coordinates far apart at a low speed, up to an overflow)
        is an error, not an edge whose sums overflow and leave its target unreachable."""
        if not 0 <= seconds <= MAX_TRAVEL_SECONDS:  # (and not NaN)
            raise MapError(f"the travel time from {a} to {b} is {seconds:g} s, more than "
                           f"{MAX_TRAVEL_SECONDS:g} s: the nodes are too far apart for the "
                           "speed")
        for u, v in ((a, b), (b, a)) if both_ways else ((a, b),):
            old = self.edges.get((u, v))
            self.edges[(u, v)] = seconds if old is None else min(old, seconds)

    def distance(self, a: str, b: str) -> float:
        """Straight-line distance between two nodes in metres."""
        na, nb = self.nodes[a], self.nodes[b]
        return float(np.hypot(na.x - nb.x, na.y - nb.y))

    def coordinates(self, names: list[str] | None = None) -> np.ndarray:
        """An ``(n, 2)`` array of node coordinates, in ``names`` order (default: all)."""
        names = list(self.nodes) if names is None else names
        return np.array([[self.nodes[n].x, self.nodes[n].y] for n in names], dtype=float)

    def graph(self) -> nx.DiGraph:
        """The map as a networkx digraph with ``seconds`` on every edge."""
        g: nx.DiGraph[str] = nx.DiGraph()
        g.add_nodes_from(self.nodes)
        g.add_weighted_edges_from(((a, b, t) for (a, b), t in self.edges.items()),
                                  weight="seconds")
        return g

    def unreachable_tasks(self) -> list[str]:
        """Task nodes the robot cannot reach from the start node."""
        if self.start is None:
            return list(self.tasks)
        reach = nx.descendants(self.graph(), self.start) | {self.start}
        return [t for t in self.tasks if t not in reach]
