"""The section tour of a mission (docs/bounds.md, "The lower bound"): its sections, legs and
tables for `engine.section_tour`, from the checked mission.

- **Sections**, of at most `MAX_MEMBERS` task locations each, visited in the order of the
  TSP tour, cut one of three ways (`CUTS`): "stops", runs of consecutive stops of the tour;
  "aisles", the groups of task locations joined by direct edges (an aisle of shelves),
  each walked breadth first from its location nearest the start and cut into runs, ordered
  by where the tour first reaches one of their locations; "aisles at every level", the same
  walks cut into the longest runs whose tables afford every level (at long bounds the
  level cap of six locations leaves the top levels out, and shorter runs keep them).
- **Moves** inside a section: the map's edges between two of its members, and between any
  two members the shortest path by expected travel time (as the tour's legs) where it has
  more than one edge and passes no other member of the section.
- **Legs**: from each member (and from the start) to each member of every later section,
  along the shortest path by expected travel time, the duration the convolution of the
  edges' step distributions; a leg whose path passes another member of its target section
  first is left out (that member is where it would enter).
- **Levels tracked**: up to the highest cap whose decision table (time × member × level
  combination × difficulty, one byte each) stays within `TABLE_CELLS`.

Every route of more than one edge (a leg, a move along a path) is numbered in `routes`: the
legs first, in the order of `Problem.legs`, then the moves, whose label is their route's
number. Durations come from `Mission.in_steps`, the rounding every state space uses.
"""
from __future__ import annotations

from dataclasses import dataclass

import networkx as nx
import numpy as np

from uvcheck.engine.section_tour import Leg, Move, Problem, Section

from . import model as m
from .relaxation import least_travel, service_tables
from .spaces.base import top_level
from .tour import convolve_steps, plan_tour

MAX_MEMBERS = 6  # locations per section
TABLE_CELLS = 25_000_000  # decision-table cells per section (bytes)


@dataclass(frozen=True, eq=False)
class SectionTour:
    """The engine's problem, and what executing its plan needs: each section's member
    nodes and each route's path as the mission's edge indices (see the module)."""

    problem: Problem
    members: tuple[tuple[int, ...], ...]  # node of each member, per section
    routes: tuple[tuple[int, ...], ...]  # edge indices of each leg, then of each move


def section_tour(mission: m.Mission, horizon_steps: int, cut: str = "stops") -> SectionTour:
    """The section tour problem of `mission` at H = `horizon_steps`, its sections cut by
    `cut` (one of `CUTS`; see the module)."""
    stops = [v for v in plan_tour(mission).stops if mission.task_at(v) is not None]
    order = CUTS[cut](mission, stops, horizon_steps)
    member_of = {v: (g, i) for g, nodes in enumerate(order) for i, v in enumerate(nodes)}
    graph, edge_of = _graph(mission)
    routes = {v: nx.single_source_dijkstra_path(graph, v, weight="weight")
              for v in [mission.start] + stops}
    legs, paths = _legs(mission, order, member_of, routes, edge_of)
    sections = []
    for nodes in order:
        moves, more = _moves(mission, nodes, member_of, routes, edge_of, len(paths))
        sections.append(_section(mission, nodes, moves, horizon_steps))
        paths.extend(more)
    start = member_of.get(mission.start)
    return SectionTour(Problem(tuple(sections), tuple(legs), start), tuple(map(tuple, order)),
                       tuple(paths))


def _by_stops(mission: m.Mission, stops: list[int], horizon_steps: int) -> list[list[int]]:
    return [stops[i:i + MAX_MEMBERS] for i in range(0, len(stops), MAX_MEMBERS)]


def _by_aisles(mission: m.Mission, stops: list[int], horizon_steps: int,
               members: int = MAX_MEMBERS) -> list[list[int]]:
    cut = [walk[i:i + members] for walk in _aisle_walks(mission, stops)
           for i in range(0, len(walk), members)]
    reached = {v: i for i, v in enumerate(stops)}
    return sorted(cut, key=lambda nodes: min(reached[v] for v in nodes))


def _by_aisles_at_every_level(mission: m.Mission, stops: list[int],
                              horizon_steps: int) -> list[list[int]]:
    """The aisles cut into the longest runs (at most `MAX_MEMBERS`) whose decision tables
    track every level of their locations."""
    for members in range(MAX_MEMBERS, 1, -1):
        cut = _by_aisles(mission, stops, horizon_steps, members)
        if all(_affords_every_level(mission, nodes, horizon_steps) for nodes in cut):
            return cut
    return _by_aisles(mission, stops, horizon_steps, 1)


def _aisle_walks(mission: m.Mission, stops: list[int]) -> list[list[int]]:
    """Each group of task locations joined by direct edges, walked breadth first from its
    location nearest the start."""
    joined: dict[int, set[int]] = {v: set() for v in stops}
    for edge in mission.edges:
        if edge.source in joined and edge.target in joined:
            joined[edge.source].add(edge.target)
            joined[edge.target].add(edge.source)
    travel = least_travel(mission)
    seen: set[int] = set()
    walks: list[list[int]] = []
    for root in sorted(stops, key=lambda v: (travel[mission.start, v], v)):
        if root in seen:
            continue
        walk, frontier = [], [root]
        seen.add(root)
        while frontier:
            node = frontier.pop(0)
            walk.append(node)
            for nxt in sorted(joined[node] - seen):
                seen.add(nxt)
                frontier.append(nxt)
        walks.append(walk)
    return walks


# how sections are cut (see the module)
CUTS = {"stops": _by_stops, "aisles": _by_aisles,
        "aisles at every level": _by_aisles_at_every_level}


def _graph(mission: m.Mission):
    """The map by expected travel time (the cheapest of parallel edges) and each pair's
    edge index, as the tour plans its legs."""
    graph: nx.DiGraph[int] = nx.DiGraph()
    graph.add_nodes_from(range(len(mission.nodes)))
    edge_of: dict[tuple[int, int], int] = {}
    for k, edge in enumerate(mission.edges):
        mean = edge.travel.mean_seconds()
        pair = (edge.source, edge.target)
        if pair not in edge_of or mean < graph.edges[pair]["weight"]:
            graph.add_edge(*pair, weight=mean)
            edge_of[pair] = k
    return graph, edge_of


def _route(mission: m.Mission, path, edge_of) -> tuple[tuple[int, ...], np.ndarray, np.ndarray]:
    """A path's edge indices and its duration distribution in steps."""
    hops = tuple(edge_of[pair] for pair in zip(path, path[1:]))
    steps, probs = convolve_steps(mission.in_steps.edges[k] for k in hops)
    return hops, steps, probs


def _moves(mission: m.Mission, nodes: list[int], member_of, routes, edge_of, first: int):
    """A section's moves (its members' edges, and the paths of more than one edge between
    them that pass no other member, labelled by route number from `first`) and those
    routes' edge indices."""
    moves: list[Move] = []
    paths: list[tuple[int, ...]] = []
    for k, (e, (travel, chance)) in enumerate(zip(mission.edges, mission.in_steps.edges)):
        if e.source in nodes and e.target in nodes and e.source != e.target:
            moves.append(Move(member_of[e.source][1], member_of[e.target][1],
                              np.asarray(travel), np.asarray(chance), -1 - k))
    for a in nodes:
        for b in nodes:
            path = routes[a].get(b)
            if a == b or path is None or len(path) < 3 or any(x in nodes for x in path[1:-1]):
                continue
            hops, steps, probs = _route(mission, path, edge_of)
            moves.append(Move(member_of[a][1], member_of[b][1], steps, probs,
                              first + len(paths)))
            paths.append(hops)
    return tuple(moves), paths


def _section(mission: m.Mission, nodes: list[int], moves, horizon_steps: int) -> Section:
    """One section's tables and the highest level cap its decision table affords."""
    task_of = {t.node: k for k, t in enumerate(mission.tasks)}
    tables = [service_tables(mission, mission.tasks[task_of[v]]) for v in nodes]
    n = len(nodes)
    top = max(len(reward) for reward, *_ in tables)
    n_diff = max(len(draw) for *_, draw in tables)
    width = max(steps.shape[2] for _, steps, _, _ in tables)
    reward = np.zeros((n, top))
    steps = np.ones((n, top, n_diff, width), np.int64)
    probs = np.zeros((n, top, n_diff, width))
    draw = np.zeros((n, n_diff))
    for i, (r, s, p, d) in enumerate(tables):
        lv, dv, jv = s.shape
        reward[i, :lv], steps[i, :lv, :dv, :jv], probs[i, :lv, :dv, :jv] = r, s, p
        draw[i, :dv] = d
    cap = _level_cap(n, top, n_diff, horizon_steps)
    tasks = np.array([task_of[v] for v in nodes])
    tops = np.array([top_level(mission, mission.tasks[k]) for k in tasks])
    return Section(tasks, reward, steps, probs, draw, cap, moves, tops)


def _level_cap(n: int, top: int, n_diff: int, horizon_steps: int) -> int:
    """The highest level cap whose decision table for `n` members stays within
    `TABLE_CELLS` (at least 1)."""
    cap = 1
    while cap < top and (horizon_steps + 1) * n * (cap + 2) ** n * n_diff <= TABLE_CELLS:
        cap += 1
    return cap


def _affords_every_level(mission: m.Mission, nodes: list[int], horizon_steps: int) -> bool:
    tasks = [mission.tasks[k] for k in map(mission.task_at, nodes) if k is not None]
    top = max(top_level(mission, task) for task in tasks)
    n_diff = max(len(task.difficulty) for task in tasks)
    return _level_cap(len(nodes), top, n_diff, horizon_steps) >= top


def _legs(mission: m.Mission, order: list[list[int]], member_of, routes, edge_of):
    """Every leg (from each member, and the start, to each member of a later section) and
    its path's edge indices."""
    sources = [(-1, 0, mission.start)] if mission.start not in member_of else []
    sources += [(g, i, v) for g, nodes in enumerate(order) for i, v in enumerate(nodes)]
    legs, paths = [], []
    for g, i, v in sources:
        for h in range(g + 1, len(order)):
            for j, target in enumerate(order[h]):
                path = routes[v].get(target)
                if path is None or any(x in order[h] for x in path[1:-1]):
                    continue
                hops, steps, probs = _route(mission, path, edge_of)
                legs.append(Leg(g, i, h, j, steps, probs))
                paths.append(hops)
    return legs, paths
