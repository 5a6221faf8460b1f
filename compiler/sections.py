"""The section tour of a mission (docs/bounds.md, "The lower bound"): its sections, legs and
tables for `engine.section_tour`, from the checked mission.

- **Sections**: the task locations joined by direct edges form groups (an aisle of shelves);
  each group, walked breadth first from its location nearest the start, is cut into
  sections of at most `MAX_MEMBERS` consecutive locations. Sections are visited in the order
  the TSP tour first reaches one of their locations.
- **Moves** inside a section: the map's edges between two of its members.
- **Legs**: from each member (and from the start) to each member of every later section,
  along the shortest path by expected travel time (as the tour's legs), the duration the
  convolution of the edges' step distributions; a leg whose path passes another member of
  its target section first is left out (that member is where it would enter).
- **Levels tracked**: up to the highest cap whose decision table (time × member × level
  combination × difficulty, one byte each) stays within `TABLE_CELLS`.

Durations come from `Mission.in_steps`, the rounding every state space uses.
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
    nodes and each leg's path as the mission's edge indices."""

    problem: Problem
    members: tuple[tuple[int, ...], ...]  # node of each member, per section
    paths: tuple[tuple[int, ...], ...]  # edge indices of each leg, in order


def section_tour(mission: m.Mission, horizon_steps: int) -> SectionTour:
    """The section tour problem of `mission` at H = `horizon_steps` (see the module)."""
    order = _sections(mission)
    member_of = {v: (g, i) for g, nodes in enumerate(order) for i, v in enumerate(nodes)}
    sections = tuple(_section(mission, nodes, member_of, horizon_steps)
                     for nodes in order)
    legs, paths = _legs(mission, order, member_of)
    start = member_of.get(mission.start)
    return SectionTour(Problem(sections, tuple(legs), start), tuple(map(tuple, order)),
                       tuple(paths))


def _sections(mission: m.Mission) -> list[list[int]]:
    """The member nodes of every section, in visiting order."""
    task_nodes = {t.node for t in mission.tasks}
    joined: dict[int, set[int]] = {v: set() for v in task_nodes}
    for edge in mission.edges:
        if edge.source in task_nodes and edge.target in task_nodes:
            joined[edge.source].add(edge.target)
            joined[edge.target].add(edge.source)
    travel = least_travel(mission)
    seen: set[int] = set()
    cut: list[list[int]] = []
    for root in sorted(task_nodes, key=lambda v: (travel[mission.start, v], v)):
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
        cut.extend(walk[i:i + MAX_MEMBERS] for i in range(0, len(walk), MAX_MEMBERS))
    reached = {v: i for i, v in enumerate(plan_tour(mission).stops)}
    return sorted(cut, key=lambda nodes: min(reached[v] for v in nodes))


def _section(mission: m.Mission, nodes: list[int], member_of, horizon_steps: int) -> Section:
    """One section's tables, moves and the highest level cap its decision table affords."""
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
    cap = 1
    while (cap < top and (horizon_steps + 1) * n * (cap + 2) ** n * n_diff <= TABLE_CELLS):
        cap += 1
    moves = tuple(Move(member_of[e.source][1], member_of[e.target][1], np.asarray(travel),
                       np.asarray(chance), k)
                  for k, (e, (travel, chance)) in enumerate(zip(mission.edges,
                                                                mission.in_steps.edges))
                  if e.source in nodes and e.target in nodes)
    tasks = np.array([task_of[v] for v in nodes])
    tops = np.array([top_level(mission, mission.tasks[k]) for k in tasks])
    return Section(tasks, reward, steps, probs, draw, cap, moves, tops)


def _legs(mission: m.Mission, order: list[list[int]], member_of):
    """Every leg (from each member, and the start, to each member of a later section) and
    its path's edge indices."""
    graph: nx.DiGraph[int] = nx.DiGraph()
    graph.add_nodes_from(range(len(mission.nodes)))
    edge_of: dict[tuple[int, int], int] = {}
    for k, edge in enumerate(mission.edges):
        mean = edge.travel.mean_seconds()
        pair = (edge.source, edge.target)
        if pair not in edge_of or mean < graph.edges[pair]["weight"]:
            graph.add_edge(*pair, weight=mean)
            edge_of[pair] = k
    sources = [(-1, 0, mission.start)] if mission.start not in member_of else []
    sources += [(g, i, v) for g, nodes in enumerate(order) for i, v in enumerate(nodes)]
    legs, paths = [], []
    for g, i, v in sources:
        routes = nx.single_source_dijkstra_path(graph, v, weight="weight")
        for h in range(g + 1, len(order)):
            for j, target in enumerate(order[h]):
                path = routes.get(target)
                if path is None or any(member_of.get(x, (-1,))[0] == h for x in path[1:-1]):
                    continue
                hops = [edge_of[pair] for pair in zip(path, path[1:])]
                steps, probs = convolve_steps(mission.in_steps.edges[k] for k in hops)
                legs.append(Leg(g, i, h, j, steps, probs))
                paths.append(tuple(hops))
    return legs, paths
