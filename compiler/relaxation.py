"""The per-location problems of the Lagrangian bounds (docs/bounds.md), from a checked mission.

This is compilation: the mission's step distributions (`Mission.in_steps`, the rounding
every state space uses) and its map become one `engine.weakly_coupled.Location` per task
location, plus the budget H − O of the accounting. Quantities, per task location v:
e_in(v) the least step count of any edge into v; d(v) the least travel time from the start
(each edge weighted by its least step count); τ0(v) = d(v) − e_in(v) (0 at the start);
g(v) = the least round trip out of v and back, minus e_in(v); the cap C_v = H − τ0(v).

The exit variant (`exits=True`) also charges the way out of the region R(v) that v
dominates (the nodes reachable from the start only through v): e_in(v) counts only edges
from outside R(v), a move leaving R(v) charges its first x(v) slots to v, y(v) is the least
delay from the end of that charge to the next entry's, q(v) the least free round trip from
v inside R(v), and a run that ends inside regions owes at most M of their exits.

Both also give each location its share of the gateway slots (`gateway_shares`): the first
entry into a node without a task that guards it, a move no location is charged for.

The exit variant also gives its *groups* (`aisle_groups`): where a location's region holds
other locations and nothing else (a dead-end aisle of shelves), the region's locations as
one `engine.groups.Group`, solved jointly with every move inside it charged in full.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from uvcheck.engine.groups import Group, GroupExit, GroupMove
from uvcheck.engine.weakly_coupled import NO_DETOUR, Location, stacked

from . import model as m
from .spaces.base import level_rewards, service_steps, top_level

NO_RETURN = 1 << 40  # a return delay no cap reaches
GROUP_CELLS = 1 << 15  # a group's members × level combinations at most (its table per time)


@dataclass(frozen=True, eq=False)
class Relaxation:
    """The per-location problems and the budget of the shared slots."""

    locations: tuple[Location, ...]
    budget: int  # H − O: the slots any run can charge at all
    earliest: np.ndarray  # τ0(v) per task location (a huge number: unreachable)
    owed: int = 0  # M: exit slots a run can owe at its end (exit variant only)
    # the exit variant's groups and, per group, its members' task indices (member order)
    groups: tuple[Group, ...] = ()
    grouped: tuple[tuple[int, ...], ...] = ()


def least_travel(mission: m.Mission) -> np.ndarray:
    """(nodes × nodes) least travel times in steps, each edge at its least outcome."""
    n = len(mission.nodes)
    weight = _least_edges(mission)
    if not weight:
        far = np.full((n, n), np.inf)
        np.fill_diagonal(far, 0.0)
        return far
    rows, cols = zip(*weight)
    graph = csr_matrix((list(weight.values()), (rows, cols)), shape=(n, n))
    return dijkstra(graph, directed=True)


def relaxation(mission: m.Mission, horizon_steps: int, exits: bool = False) -> Relaxation:
    """The per-location problems for I-AD-FN with the mission's reward "reward" (the same
    problems serve the one-price and the time-indexed bound); `exits`: the exit variant."""
    if exits:
        return _exit_relaxation(mission, horizon_steps)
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
    shares = gateway_shares(mission, locations, int(first), heads={})
    return Relaxation(_with_gateways(locations, shares), max(horizon_steps - int(first), 0),
                      np.array(earliest))


def _least_edges(mission: m.Mission) -> dict[tuple[int, int], int]:
    """The least step count of each (source, target) pair joined by an edge."""
    weight: dict[tuple[int, int], int] = {}
    for edge, (steps, _) in zip(mission.edges, mission.in_steps.edges):
        key = (edge.source, edge.target)
        weight[key] = min(weight.get(key, int(steps[0])), int(steps[0]))
    return weight


def _reachable(n: int, weight: dict[tuple[int, int], int], start: int,
               removed: int | None = None) -> np.ndarray:
    """The nodes reachable from `start` (none if it is `removed`), avoiding `removed`."""
    seen = np.zeros(n, bool)
    if start == removed:
        return seen
    out: dict[int, list[int]] = {}
    for a, b in weight:
        out.setdefault(a, []).append(b)
    frontier = [start]
    seen[start] = True
    while frontier:
        a = frontier.pop()
        for b in out.get(a, ()):
            if b != removed and not seen[b]:
                seen[b] = True
                frontier.append(b)
    return seen


def regions(mission: m.Mission) -> np.ndarray:
    """(tasks × nodes): R(v), the nodes that task location v dominates (reachable from the
    start, not once v is removed; v itself included; everything reachable for the start)."""
    n = len(mission.nodes)
    weight = _least_edges(mission)
    reach = _reachable(n, weight, mission.start)
    rows = [reach & ~_reachable(n, weight, mission.start, removed=task.node)
            for task in mission.tasks]
    return np.array(rows, bool).reshape(len(mission.tasks), n)


def _exit_relaxation(mission: m.Mission, horizon_steps: int) -> Relaxation:
    """The exit variant of docs/bounds.md: charged entries from outside R(v) only, the
    first x(v) slots of every move leaving R(v), the detours inside R(v) free."""
    n = len(mission.nodes)
    weight = _least_edges(mission)
    travel = least_travel(mission)
    region = regions(mission)
    task_at = {task.node: i for i, task in enumerate(mission.tasks)}
    e_in = np.full(len(mission.tasks), np.inf)
    for (a, b), w in weight.items():
        if b in task_at and not region[task_at[b], a]:
            e_in[task_at[b]] = min(e_in[task_at[b]], w)
    size = region.sum(axis=1)
    given = np.full(len(mission.tasks), np.inf)  # x(v): least head over R(v)'s exit edges
    innermost: dict[tuple[int, int], int] = {}  # a move leaving regions: the innermost one
    for (a, b), w in weight.items():
        leaving = np.flatnonzero(region[:, a] & ~region[:, b])
        if not len(leaving):
            continue
        entry = e_in[task_at[b]] if b in task_at and not region[task_at[b], a] else 0
        inner = innermost[a, b] = int(leaving[np.argmin(size[leaving])])
        for region_of in leaving:
            given[region_of] = min(given[region_of], w - entry if region_of == inner else 0)
    given = np.where(np.isfinite(given), given, 0).astype(np.int64)
    locations, earliest = [], []
    for i, task in enumerate(mission.tasks):
        v, inside = task.node, region[i]
        at_start = v == mission.start
        tau0 = 0.0 if at_start else travel[mission.start, v] - e_in[i]
        reachable = at_start or np.isfinite(tau0)
        cap = horizon_steps - int(tau0) if reachable else -1
        x = int(given[i])
        after_exit = min([w - x + travel[b, v] - e_in[i] for (a, b), w in weight.items()
                          if inside[a] and not inside[b]], default=np.inf)
        arrival = int(e_in[i]) if np.isfinite(e_in[i]) else NO_RETURN
        delay = int(after_exit) if np.isfinite(after_exit) else NO_RETURN
        location = _location(mission, task, cap, at_start, arrival, delay)
        locations.append(replace(location, exit=x, detour=_detour(n, weight, inside, v)))
        earliest.append(tau0 if reachable else np.inf)
    first = min([t for t in earliest if np.isfinite(t)], default=horizon_steps)
    owed = int(max((given[:, None] * region).sum(axis=0).max(initial=0), 0))
    heads = {move: int(given[inner]) for move, inner in innermost.items()}  # x charged on it
    shares = gateway_shares(mission, locations, int(first), heads)
    located = _with_gateways(locations, shares)
    found = aisle_groups(mission, located, region, heads, e_in, travel, horizon_steps)
    return Relaxation(located, max(horizon_steps - int(first), 0), np.array(earliest), owed,
                      tuple(g for g, _ in found), tuple(members for _, members in found))


def aisle_groups(mission: m.Mission, locations: Sequence[Location], region: np.ndarray,
                 heads: dict[tuple[int, int], int], e_in: np.ndarray, travel: np.ndarray,
                 horizon_steps: int) -> list[tuple[Group, tuple[int, ...]]]:
    """The exit variant's groups (docs/bounds.md, "Aisles solved jointly"): every region R(r)
    of a task location r (not the start) whose nodes are all task locations, at least two,
    whose table (members × level combinations) is at most `GROUP_CELLS`, and that lies in
    no other such region; each with its members' task indices (r first).
    A move inside the region is charged in full; a move out of it charges the head the exit
    variant charges on it (`heads`); the run owes, ending at a member, the exits of the
    members' regions it is in (`Location.exit`), as the locations alone would."""
    task_at = {task.node: i for i, task in enumerate(mission.tasks)}
    is_task = np.zeros(len(mission.nodes), bool)
    is_task[list(task_at)] = True

    def cells(i: int) -> int:
        members = np.flatnonzero(region[i] & is_task)
        return len(members) * int(np.prod([len(locations[task_at[int(v)]].reward) + 1
                                           for v in members]))

    candidates = [i for i, task in enumerate(mission.tasks)
                  if task.node != mission.start and locations[i].cap >= 0
                  and region[i].sum() >= 2 and is_task[region[i]].all()
                  and cells(i) <= GROUP_CELLS]
    roots = [i for i in candidates
             if not any(j != i and (region[i] <= region[j]).all() for j in candidates)]
    return [_group(mission, locations, region, heads, e_in, travel, horizon_steps, r)
            for r in roots]


def _group(mission: m.Mission, locations: Sequence[Location], region: np.ndarray,
           heads: dict[tuple[int, int], int], e_in: np.ndarray, travel: np.ndarray,
           horizon_steps: int, root: int) -> tuple[Group, tuple[int, ...]]:
    """The group of R(root)'s task locations (see `aisle_groups`)."""
    task_at = {task.node: i for i, task in enumerate(mission.tasks)}
    nodes = [mission.tasks[root].node] + sorted(int(v) for v in np.flatnonzero(region[root])
                                                if v != mission.tasks[root].node)
    member = {v: k for k, v in enumerate(nodes)}
    tasks = tuple(task_at[v] for v in nodes)
    own = [locations[k] for k in tasks]
    steps, probs, reward, draw, _ = stacked(own)
    moves, exits = [], []
    arrival = int(e_in[root])
    for edge, (outcomes, chance) in zip(mission.edges, mission.in_steps.edges):
        a, b = edge.source, edge.target
        if a in member and b in member and a != b:
            moves.append(GroupMove(member[a], member[b], np.asarray(outcomes, np.int64),
                                   np.asarray(chance, float) / np.sum(chance)))
        elif a in member and b not in member:
            head = heads.get((a, b), 0)
            back = int(outcomes[0]) - head + travel[b, nodes[0]] - arrival
            delay = int(back) if np.isfinite(back) else NO_RETURN
            exits.append(GroupExit(member[a], head, delay))
    owed = np.array([sum(loc.exit for k, loc in zip(tasks, own) if region[k, v])
                     for v in nodes], np.int64)
    earliest = horizon_steps - own[0].cap
    group = Group(earliest, arrival, reward, steps, probs, draw,
                  np.array([len(loc.reward) for loc in own], np.int64), tuple(moves),
                  tuple(dict.fromkeys(exits)), owed,
                  np.array([loc.gateway for loc in own], float))
    return group, tasks


def gateway_shares(mission: m.Mission, locations: list[Location], first: int,
                   heads: dict[tuple[int, int], int]) -> np.ndarray:
    """Per task location, its share of the gateway slots (docs/bounds.md, "Gateways").

    A gateway is a node h without a task, not the start, that dominates task locations: every
    path from the start to them passes h. A run that serves one of them has entered h before,
    and the uncharged part of that first entry (the least duration of a move into h from a
    node h does not dominate, less the exit head `heads` charges on it, and only its slots
    from `first` = O on) is ê(h) slots no location is charged for. ê(h) is split equally
    among the dominated locations that can be served."""
    n = len(mission.nodes)
    weight = _least_edges(mission)
    reach = _reachable(n, weight, mission.start)
    travel = least_travel(mission)[mission.start]
    task_nodes = np.array([task.node for task in mission.tasks], np.int64)
    servable = np.array([loc.cap >= 0 and len(loc.reward) > 0 for loc in locations], bool)
    shares = np.zeros(len(mission.tasks))
    for h in sorted(set(np.flatnonzero(reach).tolist()) - set(task_nodes.tolist())
                    - {mission.start}):
        behind = reach & ~_reachable(n, weight, mission.start, removed=h)
        served = behind[task_nodes] & servable
        entries = [w - heads.get((a, b), 0) for (a, b), w in weight.items()
                   if b == h and reach[a] and not behind[a]]
        slots = min(min(entries, default=0), int(travel[h]) - first)
        if served.any() and slots > 0:
            shares[served] += slots / served.sum()
    return shares


def _with_gateways(locations: list[Location], shares: np.ndarray) -> tuple[Location, ...]:
    return tuple(replace(loc, gateway=float(share)) if share else loc
                 for loc, share in zip(locations, shares))


def _detour(n: int, weight: dict[tuple[int, int], int], inside: np.ndarray, v: int) -> int:
    """q(v): the least round trip from v back to v that stays inside R(v)."""
    pairs = [(a, b, w) for (a, b), w in weight.items() if inside[a] and inside[b]]
    if not pairs:
        return NO_DETOUR
    rows, cols, vals = zip(*pairs)
    graph = csr_matrix((vals, (rows, cols)), shape=(n, n))
    to_v = dijkstra(graph.T.tocsr(), directed=True, indices=v)  # from each node to v
    loops = [w + to_v[b] for a, b, w in pairs if a == v]
    best = min(loops, default=np.inf)
    return int(best) if np.isfinite(best) else NO_DETOUR


def _location(mission: m.Mission, task: m.Task, cap: int, at_start: bool, arrival: int,
              delay: int) -> Location:
    """One task location's problem: its tables (`service_tables`) and its accounting."""
    reward, steps, probs, draw = service_tables(mission, task)
    return Location(cap, at_start, arrival, delay, reward, steps, probs, draw)


def service_tables(mission: m.Mission, task: m.Task):
    """(reward (top,), steps (top, D, J), probs (top, D, J), draw (D,)) of a task location:
    the step l→l+1 at each difficulty, rounded as compiled, padded with probability 0."""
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
    return reward, steps, probs, draw / draw.sum()
