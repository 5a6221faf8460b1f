"""The fixed tour of the TSP planning models (mission model §4, navigation TSP).

The tour is an open path that starts at the start node and visits every task location once,
ordered to minimise the total *expected* travel time. Between two consecutive stops the
robot takes the shortest path of the directed map graph, where an edge weighs its mean
travel time in seconds (Dijkstra). A leg's duration is the sum of its edges' durations,
each rounded up to whole steps as everywhere else: the exact distribution is the
convolution of the edges' step distributions.

Ordering the stops is an asymmetric open-path travelling-salesman problem:
- up to `EXACT_LIMIT` stops after the start, exactly, by Held–Karp dynamic programming over
  subsets (vectorised over all subsets of one size at a time);
- beyond that, nearest neighbour from the start followed by 2-opt on the open path
  (best improving segment reversal, repeated until none improves). A reversal turns the
  edges inside the segment around, so its cost is recomputed for the directed distances.
  The nearest neighbour steps only to stops that still reach every stop left, so with
  one-way edges it finds an order whenever one exists.

Both are deterministic: ties go to the lower stop index (stops after the start are the task
locations in file order).
"""
from __future__ import annotations

import textwrap
from dataclasses import dataclass

import networkx as nx
import numpy as np

from . import model as m
from .errors import ModelError

EXACT_LIMIT = 10  # stops after the start ordered exactly; more use the heuristic


@dataclass(frozen=True, eq=False)
class Leg:
    """Travel from one stop to the next along a shortest path.

    `steps`/`probs` are the leg's duration distribution in whole time steps (increasing
    steps, positive probabilities); `expected_seconds` is the sum of the edges' mean travel
    times in seconds (before rounding to steps), the quantity the tour minimises.
    """

    source: int
    target: int
    path: tuple[int, ...]
    steps: np.ndarray
    probs: np.ndarray
    expected_seconds: float

    def expected_steps(self) -> float:
        return float(np.dot(self.steps, self.probs))


@dataclass(frozen=True, eq=False)
class Tour:
    """`stops`: node indices in visiting order, the start node first; `legs[i]` goes from
    stops[i] to stops[i+1]; `exact` tells whether the order is optimal (Held–Karp) or
    heuristic (nearest neighbour + 2-opt)."""

    stops: tuple[int, ...]
    legs: tuple[Leg, ...]
    exact: bool

    @property
    def expected_seconds(self) -> float:
        """Total expected travel time of the tour in seconds."""
        return float(sum(leg.expected_seconds for leg in self.legs))


# ---- leg distributions -----------------------------------------------------------------
def convolve_steps(parts) -> tuple[np.ndarray, np.ndarray]:
    """The distribution of a sum of independent step counts, each given as (steps, probs);
    exact (probability vectors indexed by step, `numpy.convolve`)."""
    total = np.ones(1)
    for steps, probs in parts:
        vector = np.zeros(int(np.max(steps)) + 1)
        np.add.at(vector, np.asarray(steps, dtype=np.int64), np.asarray(probs, dtype=float))
        total = np.convolve(total, vector)
    support = np.flatnonzero(total > 0)
    return support.astype(np.int64), total[support]


# ---- the stop order ----------------------------------------------------------------------
def path_cost(cost: np.ndarray, order) -> float:
    """Cost of the open path visiting `order` (indices into `cost`)."""
    order = np.asarray(order, dtype=np.int64)
    return float(cost[order[:-1], order[1:]].sum()) if len(order) > 1 else 0.0


def held_karp_order(cost: np.ndarray) -> list[int]:
    """The cheapest open path from index 0 through every index of the square matrix `cost`
    (asymmetric allowed, inf = no path), by Held–Karp dynamic programming over subsets.

    rest[S, j] is the cheapest path that starts at stop j and visits exactly the set S of
    other stops (j ∉ S); it is computed for all S of one size at once. The path is then
    read forwards from the start, taking at each step the lowest-index stop that still
    completes an optimal path (within a relative 1e-9), so among equally cheap orders the
    lexicographically first is returned.
    """
    n = len(cost)
    k = n - 1  # stops after the start; stop j+1 is bit j
    if k <= 1:
        return list(range(n))
    inner = cost[1:, 1:]
    bits = 1 << np.arange(k)
    rest = np.full((1 << k, k), np.inf)
    rest[0] = 0.0
    masks = np.arange(1 << k)
    sizes = np.array([bin(x).count("1") for x in range(1 << k)])
    for size in range(1, k):
        layer = masks[sizes == size]
        for u in range(k):  # u = the first stop of S visited after j
            sets = layer[(layer & bits[u]) != 0]
            via = inner[:, u][None, :] + rest[sets ^ bits[u], u][:, None]  # (sets, j)
            rest[sets] = np.minimum(rest[sets], via)
    full = (1 << k) - 1
    total = cost[0, 1:] + rest[full ^ bits, np.arange(k)]
    best = float(total.min())
    if not np.isfinite(best):
        return list(range(n))  # no order exists; the caller sees the infinite cost
    slack = 1e-9 * max(1.0, abs(best))
    order, here, left, spent = [0], None, full, 0.0
    while left:
        for j in range(k):
            if not left & bits[j]:
                continue
            step = cost[0, j + 1] if here is None else inner[here, j]
            if spent + step + rest[left ^ bits[j], j] <= best + slack:
                break
        order.append(j + 1)
        spent += cost[0, j + 1] if here is None else inner[here, j]
        here, left = j, left ^ bits[j]
    return order


def heuristic_order(cost: np.ndarray) -> list[int]:
    """Nearest neighbour from index 0, then 2-opt on the open path (index 0 stays first).

    The nearest neighbour only steps to a stop from which every stop still to visit can be
    reached (when there is one), so it never walks into a dead end of one-way edges: it
    finds an order of finite cost whenever one exists. Where every stop reaches every
    other this is plain nearest neighbour. Missing paths (inf) are replaced by a penalty
    larger than any path of finite edges, so 2-opt never trades a finite order for one
    with a missing path.

    >>> heuristic_order(np.array([[0, 1, 2], [np.inf, 0, np.inf], [np.inf, 5, 0]]))
    [0, 2, 1]
    """
    n = len(cost)
    if n <= 2:
        return list(range(n))
    reach = np.isfinite(cost)
    finite = cost[reach]
    penalty = (float(finite.max()) + 1.0) * (n + 1) * 10.0 if len(finite) else 1.0
    c = np.where(reach, cost, penalty)
    order, left = [0], np.ones(n, dtype=bool)
    left[0] = False
    while left.any():
        ready = left & (reach | ~left[None, :]).all(axis=1)  # reaches every stop left
        row = np.where(ready if ready.any() else left, c[order[-1]], np.inf)
        nxt = int(np.argmin(row))
        order.append(nxt)
        left[nxt] = False
    return two_opt(c, order)


def stop_order(cost: np.ndarray) -> tuple[list[int], bool]:
    """The visiting order of the stops of `cost` (index 0 first) and whether it is exact:
    Held–Karp for up to `EXACT_LIMIT` stops after the start, else the heuristic.
    Its cost (`path_cost`) is inf only when no order exists.

    >>> stop_order(np.array([[0, 1, 9], [9, 0, 1], [1, 9, 0]]))
    ([0, 1, 2], True)
    """
    exact = len(cost) - 1 <= EXACT_LIMIT
    return (held_karp_order(cost) if exact else heuristic_order(cost)), exact


def two_opt(cost: np.ndarray, order) -> list[int]:
    """Best-improvement 2-opt for an open path with a fixed first stop and directed costs:
    reversing positions a..b (1 ≤ a < b) gives
    prefix(a-1) + c[p_{a-1}, p_b] + reversed inner edges + c[p_a, p_{b+1}] + suffix(b+1)."""
    p = np.asarray(order, dtype=np.int64)
    n = len(p)
    a_idx, b_idx = np.triu_indices(n, k=1)
    keep = a_idx >= 1
    a_idx, b_idx = a_idx[keep], b_idx[keep]
    for _ in range(100 * n * n):  # every pass strictly improves; this only bounds the loop
        forward = np.concatenate([[0.0], np.cumsum(cost[p[:-1], p[1:]])])
        backward = np.concatenate([[0.0], np.cumsum(cost[p[1:], p[:-1]])])
        current = forward[-1]
        inside = backward[b_idx] - backward[a_idx]
        join = cost[p[a_idx - 1], p[b_idx]]
        has_tail = b_idx < n - 1
        tail_start = np.minimum(b_idx + 1, n - 1)
        tail = np.where(has_tail, cost[p[a_idx], p[tail_start]] + forward[-1]
                        - forward[tail_start], 0.0)
        candidate = forward[a_idx - 1] + join + inside + tail
        move = int(np.argmin(candidate))  # first minimum: the lowest (a, b) wins ties
        if not candidate[move] < current - 1e-9 * max(1.0, abs(current)):
            break
        a, b = a_idx[move], b_idx[move]
        p[a:b + 1] = p[a:b + 1][::-1].copy()
    return [int(x) for x in p]


def stop_costs(graph: nx.DiGraph, stops, weight: str = "weight") -> tuple[np.ndarray,
                                                                          "StopPaths"]:
    """Shortest-path costs between `stops` (Dijkstra over `weight`; inf where there is no
    path) and the paths themselves, keyed by (i, j) positions in `stops`.

    >>> g = nx.DiGraph(); g.add_edge("a", "b", weight=2.0); g.add_edge("b", "c", weight=3.0)
    >>> cost, paths = stop_costs(g, ["a", "c"])
    >>> cost.tolist(), paths[(0, 1)]
    ([[0.0, 5.0], [inf, 0.0]], ['a', 'b', 'c'])
    """
    nodes = list(graph.nodes)
    index = {node: k for k, node in enumerate(nodes)}
    n = len(stops)
    cost = np.full((n, n), np.inf)
    # Each source's shortest-path tree as the predecessor of every node (-1: none). The
    # paths themselves, n^2 lists as long as the map, took 2.9 GB on a chain of 1000 nodes.
    before = np.full((n, len(nodes)), -1, dtype=np.int64 if len(nodes) >= 2**31 else np.int32)
    for i, source in enumerate(stops):
        # The first predecessor is the one networkx's own paths go through (a tie keeps the
        # one found first), so the tour is the same as with single_source_dijkstra's paths.
        pred, distance = nx.dijkstra_predecessor_and_distance(graph, source, weight=weight)
        for node, preceding in pred.items():
            if preceding:
                before[i, index[node]] = index[preceding[0]]
        for j, target in enumerate(stops):
            if target in distance:
                cost[i, j] = distance[target]
    return cost, StopPaths(nodes, index, list(stops), before, cost)


class StopPaths:
    """The shortest path from stop i to stop j as a list of nodes, `paths[(i, j)]`, read
    back from the predecessor trees of `stop_costs`."""

    def __init__(self, nodes: list, index: dict, stops: list, before: np.ndarray,
                 cost: np.ndarray):
        self._nodes, self._index, self._stops = nodes, index, stops
        self._before, self._cost = before, cost

    def __getitem__(self, pair: tuple[int, int]) -> list:
        i, j = pair
        if not np.isfinite(self._cost[i, j]):
            raise KeyError(pair)
        source = self._index[self._stops[i]]
        at = self._index[self._stops[j]]
        path = [at]
        while at != source:
            at = int(self._before[i, at])
            path.append(at)
        return [self._nodes[k] for k in reversed(path)]


# ---- the tour of a mission -----------------------------------------------------------------
def tour_stops(mission: m.Mission) -> list[int]:
    """The nodes to visit: the start node, then every other task node in file order."""
    return [mission.start] + [t.node for t in mission.tasks if t.node != mission.start]


def plan_tour(mission: m.Mission) -> Tour:
    """The mission's TSP tour (see the module docstring); raises ModelError when a task
    location cannot be reached from the start node or no visiting order exists."""
    graph: nx.DiGraph[int] = nx.DiGraph()
    graph.add_nodes_from(range(len(mission.nodes)))
    by_pair = {}
    for k, edge in enumerate(mission.edges):
        graph.add_edge(edge.source, edge.target, weight=edge.travel.mean_seconds())
        by_pair[(edge.source, edge.target)] = k
    stops = tour_stops(mission)
    reachable = nx.descendants(graph, mission.start) | {mission.start}
    for node in stops:
        if node not in reachable:
            raise ModelError(f"task node {mission.nodes[node].name!r} is not reachable from "
                             "the start node; a TSP tour needs every task reachable",
                             next((t.pos for t in mission.tasks if t.node == node), None))
    cost, paths = stop_costs(graph, stops)
    order, exact = stop_order(cost)
    if not np.isfinite(path_cost(cost, order)):
        raise ModelError("no visiting order of the task locations exists along the map's "
                         "directed edges; a TSP tour needs a path from each stop to the next")
    legs = []
    for i, j in zip(order, order[1:]):
        path = tuple(int(x) for x in paths[(i, j)])
        hops = [by_pair[pair] for pair in zip(path, path[1:])]
        steps, probs = convolve_steps(mission.in_steps.edges[k] for k in hops)
        legs.append(Leg(stops[i], stops[j], path, steps, probs,
                        float(sum(mission.edges[k].travel.mean_seconds() for k in hops))))
    return Tour(tuple(stops[i] for i in order), tuple(legs), exact)


def format_tour(mission: m.Mission, tour: Tour) -> str:
    """The tour as text: visiting order, each leg's path and travel times, expected total."""
    names = [n.name for n in mission.nodes]
    dt = mission.time_step
    how = ("optimal, Held-Karp" if tour.exact
           else "nearest neighbour + 2-opt, not necessarily optimal")
    order = textwrap.wrap(" -> ".join(names[s] for s in tour.stops), width=88,
                          break_on_hyphens=False)
    lines = [f"{'tour' if k == 0 else '':<12}{part}" for k, part in enumerate(order)]
    lines.append(f"{'':<12}{len(tour.stops)} stops ({how})")
    if tour.legs:
        width = max(len(names[s]) for s in tour.stops)
        lines.append(f"  leg  {'from':<{width}}  {'to':<{width}}  expected  in steps of "
                     f"{dt:g} s        path")
        for k, leg in enumerate(tour.legs, 1):
            low, high = int(leg.steps[0]) * dt, int(leg.steps[-1]) * dt
            span = f"{low:g} s" if low == high else f"{low:g}-{high:g} s"
            rounded = f"{leg.expected_steps() * dt:.1f} s ({span})"
            lines.append(f"  {k:<3}  {names[leg.source]:<{width}}  {names[leg.target]:<{width}}"
                         f"  {leg.expected_seconds:>6.1f} s  {rounded:<20}  "
                         + " ".join(names[x] for x in leg.path))
    lines.append(f"expected    {tour.expected_seconds:.1f} s of travel in total "
                 f"({sum(l.expected_steps() for l in tour.legs) * dt:.1f} s in whole steps)")
    return "\n".join(lines)
