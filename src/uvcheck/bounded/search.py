"""The focused search: raise the lower bound by solving the I-AD-FN world near the start,
over the states a near-optimal policy visits (docs/bounds.md, "The focused search").

The world is acyclic in time (every action lasts at least one step), so its states from the
start form a DAG of time layers. The search keeps the states it has met (merged by identity:
τ, node, levels, difficulty), each with an interval [L(s), U(s)]:

- U(s): the Lagrangian bound from s (`StateUpper`, the per-location real-time problems at
  the best slot prices scaled by each of `PRICE_SCALES`, the least), valid for every policy
  continued from s;
- L(s): the exact value of the fallback controller (the fixed tour's policy) taken over at
  s, computed for all new states of a round at once (`forward.values_from`: the states the
  fallback reaches from all of them, forward, then their values backward).

Each round it expands the frontier states where the gap U − L weighted by the probability
of reaching them under the upper bound's greedy choices is largest (AO*-style), then backs
both bounds up layer by layer from the last time to the first (vectorised over each
layer's actions): U(s) = min(its own bound, max(0, max_a Q_U(s, a))), L(s) = max(its own,
max_a Q_L(s, a)). It stops when the start's gap is at most the target, the state budget or
the time limit is spent, or no frontier state has a gap.

The policy it returns follows, at every expanded state, the action of the best lower bound
where that beats handing over, and hands over to the fallback controller everywhere else:
its value is exactly the start's backed-up L, and `execution.forward` recomputes it over
the states it reaches (`SearchedPolicy`).
"""
from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from uvcheck.compiler import model as m
from uvcheck.compiler.relaxation import Relaxation, least_travel
from uvcheck.engine.weakly_coupled import timed_values
from uvcheck.errors import BudgetError
from uvcheck.execution.controllers import Controller, SearchedPolicy, state_keys
from uvcheck.execution.forward import values_from
from uvcheck.execution.world import WorldModel

__all__ = ["RecedingSearch", "SearchResult", "StateUpper", "focused_search", "state_upper"]

FIRST_BATCH = 16  # states a round expands at least
# a round expands 1/GROWTH as many states as are expanded, and at least one per time layer
# left from its root: small rounds follow the gap where it moves, and a round's fixed part
# (passes over those layers) stays below its batch's (docs/bounds.md, "The focused search")
GROWTH = 16
TOLERANCE = 1e-9  # gaps below this (relative to the start's U) count as closed
NEGLIGIBLE = 1e-12  # a frontier state whose weighted gap is below this share of U waits
# the factors the bound from a state scales the fitted slot prices by: 1/4 to 2, three a
# doubling (docs/bounds.md, "The bound from any state")
PRICE_SCALES = tuple(2.0 ** (np.arange(-6, 4) / 3))


@dataclass(frozen=True, eq=False)
class StateUpper:
    """U(s) = min over price vectors λ of Σ_{t ≥ τ} λ_t + Σ_v W_v(λ; s) for world states s
    (docs/bounds.md, "The bound from any state"), read off the per-location tables of one
    backward pass per vector (each table's first axis is the vector's)."""

    horizon: int
    tail: np.ndarray  # (P, H + 2): Σ_{t ≥ τ} λ_t
    present: np.ndarray  # (P, H + 1, K, L + 1, D): v's problem present at (t, level, difficulty)
    away: np.ndarray  # (P, H + 2, K, L + 1): away at a level, charged from t at the earliest
    lead: np.ndarray  # (nodes, K): dist(n, v) − e_in(v); H + 1 where v cannot be reached
    task_node: np.ndarray  # (K,)

    def __call__(self, tau, node, levels, difficulty) -> np.ndarray:
        tau, node = np.asarray(tau, np.int64), np.asarray(node, np.int64)
        levels = np.asarray(levels, np.int64).reshape(len(node), -1)
        k = len(self.task_node)
        if not k:
            return self.tail[:, tau].min(axis=0)
        tasks = np.arange(k)[None, :]
        here = self.task_node[None, :] == node[:, None]
        at = np.minimum(tau, self.horizon)[:, None]
        drawn = np.asarray(difficulty, np.int64)[:, None]
        begins = np.minimum(tau[:, None] + self.lead[node], self.horizon + 1)
        least = np.full(len(node), np.inf)
        for present, away, tail in zip(self.present, self.away, self.tail):
            found = np.where(here, present[at, tasks, levels, drawn],
                             away[begins, tasks, levels]).sum(axis=1)
            least = np.minimum(least, tail[tau] + found)
        return least


def state_upper(mission: m.Mission, horizon_steps: int, problems: Relaxation,
                slot_prices: np.ndarray,
                scales: tuple[float, ...] = PRICE_SCALES) -> StateUpper:
    """The per-state upper bound at `slot_prices` times each of `scales` (any prices ≥ 0
    give a valid bound, so the least of them is one too; the best prices the time-indexed
    bound found give the tightest at the start, and states later in the run, with less left
    to serve, are often held tighter by lower ones). This is the search's one use of the
    bound's engine (`engine.weakly_coupled.timed_values`)."""
    h = horizon_steps
    tails, present, away = [], [], []
    for scale in scales:
        prices = scale * np.asarray(slot_prices, float)
        found = timed_values(problems.locations, h, prices)
        tail = np.zeros(h + 2)
        tail[:h] = np.cumsum(prices[::-1])[::-1]
        tails.append(tail)
        present.append(found.present)
        away.append(found.away)
    task_node = np.array([t.node for t in mission.tasks], np.int64)
    arrival = np.array([loc.arrival for loc in problems.locations], float)
    travel = least_travel(mission)[:, task_node]
    lead = np.where(np.isfinite(travel), np.maximum(travel - arrival[None, :], 0), h + 1)
    return StateUpper(h, np.array(tails), np.array(present), np.array(away),
                      lead.astype(np.int64), task_node)


@dataclass(frozen=True, eq=False)
class SearchResult:
    """The search's interval at the start, its policy and what it spent."""

    lower: float  # the start's backed-up L: the exact value of `policy`
    upper: float  # the start's backed-up U: a bound on every policy
    policy: SearchedPolicy
    expanded: int  # states expanded (each has its actions' outcomes known)
    known: int  # states met (expanded and frontier)
    rounds: int
    stopped: str  # why the search stopped


class _Graph:
    """The states met so far, their bounds, and the expanded states' actions and outcomes.
    A state's bounds are the state's, whatever the search's root, so any part of the graph
    reachable from a state is a valid graph to search from there (`reachable_from`)."""

    def __init__(self, n_tasks: int):
        self.keys = state_keys([], np.zeros(0, np.int64), np.zeros((0, n_tasks)), [])
        self.key_id = np.zeros(0, np.int64)  # the id of each of `keys` (sorted)
        self.rows = np.zeros((0, 3 + n_tasks), np.int64)  # τ, node, difficulty, levels
        self.own_upper = np.zeros(0)
        self.own_lower = np.zeros(0)
        self.expanded = np.zeros(0, bool)
        self.act_parent = np.zeros(0, np.int64)
        self.act_id = np.zeros(0, np.int64)  # world action id
        self.act_reward = np.zeros(0)  # expected reward of the step's completion
        self.out_act = np.zeros(0, np.int64)
        self.out_child = np.zeros(0, np.int64)
        self.out_prob = np.zeros(0)

    def find(self, keys: np.ndarray) -> np.ndarray:
        """The ids of the states `keys` (`state_keys`), −1 where not met."""
        if not len(self.keys):
            return np.full(len(keys), -1, np.int64)
        at = np.minimum(np.searchsorted(self.keys, keys), len(self.keys) - 1)
        return np.where(self.keys[at] == keys, self.key_id[at], -1)

    def ids(self, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The ids of `rows` (new ones appended, bounds still to be set) and which are new."""
        if not len(rows):
            return np.zeros(0, np.int64), np.zeros(0, np.int64)
        keys = state_keys(rows[:, 0], rows[:, 1], rows[:, 3:], rows[:, 2])
        unique, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
        found = self.find(unique)
        new = np.flatnonzero(found < 0)
        found[new] = len(self.rows) + np.arange(len(new))
        at = np.searchsorted(self.keys, unique[new])
        self.keys = np.insert(self.keys, at, unique[new])
        self.key_id = np.insert(self.key_id, at, found[new])
        self.rows = np.concatenate([self.rows, rows[first[new]]])
        self.own_upper = np.concatenate([self.own_upper, np.zeros(len(new))])
        self.own_lower = np.concatenate([self.own_lower, np.zeros(len(new))])
        self.expanded = np.concatenate([self.expanded, np.zeros(len(new), bool)])
        return found[inverse.ravel()], found[new]

    def reachable_from(self, roots: np.ndarray) -> _Graph:
        """The sub-graph of the states reachable from the states `roots` through expanded
        states' outcomes (their ids in the same order), bounds and expansions as here."""
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import breadth_first_order

        n = len(self.rows)
        # one edge per outcome, and a source state n with an edge to every root
        source = np.concatenate([self.act_parent[self.out_act], np.full(len(roots), n)])
        target = np.concatenate([self.out_child, roots])
        edges = csr_matrix((np.ones(len(source), np.int8), (source, target)), (n + 1, n + 1))
        keep = np.zeros(n + 1, bool)
        keep[breadth_first_order(edges, n, directed=True, return_predecessors=False)] = True
        keep = keep[:n]
        renumber = np.cumsum(keep) - 1
        acts = keep[self.act_parent]  # an expanded state's actions, all or none
        outs = acts[self.out_act]
        sub = _Graph(self.rows.shape[1] - 3)
        known = keep[self.key_id]
        sub.keys, sub.key_id = self.keys[known], renumber[self.key_id[known]]
        sub.rows, sub.expanded = self.rows[keep], self.expanded[keep]
        sub.own_upper, sub.own_lower = self.own_upper[keep], self.own_lower[keep]
        sub.act_parent = renumber[self.act_parent[acts]]
        sub.act_id, sub.act_reward = self.act_id[acts], self.act_reward[acts]
        sub.out_act = (np.cumsum(acts) - 1)[self.out_act[outs]]
        sub.out_child, sub.out_prob = renumber[self.out_child[outs]], self.out_prob[outs]
        return sub


def _outcomes(world: WorldModel, rows: np.ndarray):
    """Every action of the world states `rows` but stop, with its completed outcomes:
    (action's state index, world action id, expected reward), (outcome's action index,
    probability, next state row). Steps that do not complete by the bound end the run with
    nothing, so they have no outcome."""
    arrays = world.arrays
    h = arrays.horizon_steps
    tau, node, diff, levels = rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3:]
    draws = np.diff(arrays.difficulty_cdf, axis=-1, prepend=0.0)
    n_diff = draws.shape[1]
    # serve l -> l+1 where the node has a task below its top level
    task = arrays.node_task[node]
    level = np.where(task >= 0, levels[np.arange(len(node)), np.maximum(task, 0)], 0)
    serving = np.flatnonzero((task >= 0) & (level < arrays.max_level[np.maximum(task, 0)]))
    s_task, s_low = task[serving], level[serving]
    steps = arrays.serve_steps[s_task, s_low, s_low + 1, diff[serving]]
    probs = np.diff(arrays.serve_cdf[s_task, s_low, s_low + 1, diff[serving]], axis=-1,
                    prepend=0.0)
    done = (probs > 0) & (tau[serving, None] + steps <= h)
    s_reward = arrays.serve_reward[s_task, s_low, s_low + 1] * (probs * done).sum(axis=1)
    s_id = world.actions.serve_id[s_task, s_low, s_low + 1]
    i, j = np.nonzero(done)
    served = rows[serving[i]].copy()
    served[:, 0] += steps[i, j]
    served[np.arange(len(i)), 3 + s_task[i]] += 1
    s_out = np.repeat(i, n_diff)
    s_prob = (probs[i, j][:, None] * draws[s_task[i]]).ravel()
    s_rows = np.repeat(served, n_diff, axis=0)
    s_rows[:, 2] = np.tile(np.arange(n_diff), len(i))
    # moves along every edge out of the node
    by_source = np.argsort(arrays.edge_source, kind="stable")
    degree = np.bincount(arrays.edge_source, minlength=len(arrays.node_task))
    first = np.concatenate([[0], np.cumsum(degree)])
    count = degree[node]
    mover = np.repeat(np.arange(len(node)), count)
    rank = np.arange(len(mover)) - np.repeat(np.cumsum(count) - count, count)
    edge = by_source[first[node[mover]] + rank] if len(mover) else np.zeros(0, np.int64)
    e_steps = arrays.edge_steps[edge]
    e_probs = np.diff(arrays.edge_cdf[edge], axis=-1, prepend=0.0)
    arrive = (e_probs > 0) & (tau[mover, None] + e_steps <= h)
    m_id = world.actions.edge_id[edge]
    i, j = np.nonzero(arrive)
    moved = rows[mover[i]].copy()
    moved[:, 0] += e_steps[i, j]
    moved[:, 1] = arrays.edge_target[edge[i]]
    target_task = arrays.node_task[moved[:, 1]]
    spread = np.where(target_task >= 0, n_diff, 1)
    m_out = np.repeat(i, spread) + len(serving)
    m_rows = np.repeat(moved, spread, axis=0)
    rank = np.arange(len(m_rows)) - np.repeat(np.cumsum(spread) - spread, spread)
    m_rows[:, 2] = np.where(np.repeat(target_task >= 0, spread), rank, 0)
    m_prob = np.repeat(e_probs[i, j], spread) * np.where(
        np.repeat(target_task >= 0, spread),
        draws[np.maximum(np.repeat(target_task, spread), 0), np.minimum(rank, n_diff - 1)],
        1.0)
    actions = (np.concatenate([serving, mover]), np.concatenate([s_id, m_id]),
               np.concatenate([s_reward, np.zeros(len(mover))]))
    outcomes = (np.concatenate([s_out, m_out]), np.concatenate([s_prob, m_prob]),
                np.concatenate([s_rows, m_rows]))
    return actions, outcomes


def focused_search(world: WorldModel, upper: StateUpper, fallback: Controller,
                   max_states: int, gap: float = 0.0, time_limit: float | None = None,
                   progress: Callable[[str], None] | None = None,
                   start: np.ndarray | None = None,
                   known: tuple[float, float] = (-np.inf, np.inf)) -> SearchResult:
    """Expand at most `max_states` states of `world` from the start (see the module
    docstring) until the start's relative gap (U − L)/U is at most `gap` or `time_limit`
    seconds have passed; L from `fallback` taken over at the frontier, U from `upper`.
    `start`: one state row (τ, node, difficulty, levels...) to search from instead.
    `known`: an interval at the start from elsewhere (other policies' values, other
    bounds), which the gap is measured with too."""
    graph = _Graph(world.arrays.n_tasks)
    starts, start_prob = (_start_states(world) if start is None
                          else (np.asarray(start, np.int64).reshape(1, -1), np.ones(1)))
    root, _ = graph.ids(starts)
    _bound_new(graph, root, upper, fallback)
    found = _search(graph, root, start_prob, world, upper, fallback, max_states, gap,
                    time_limit, progress, known)
    # the policy's table: the states it reaches where it does not hand over
    best_l = found.best_lower
    kept = np.flatnonzero((_reach(graph, best_l, root, start_prob) > 0) & (best_l >= 0))
    rows = graph.rows[kept]
    policy = SearchedPolicy(world, rows[:, 0], rows[:, 1], rows[:, 3:], rows[:, 2],
                            graph.act_id[best_l[kept]], fallback,
                            f"searched policy ({len(kept):,} states of its own, the "
                            f"{fallback.description} taken over elsewhere)", found.lower)
    return SearchResult(found.lower, found.upper, policy, int(graph.expanded.sum()),
                        len(graph.rows), found.rounds, found.stopped)


@dataclass(frozen=True, eq=False)
class _Searched:
    """What a search of a graph ended with: the roots' interval, the best action of L per
    state (`_backup`), its rounds and why it stopped."""

    lower: float
    upper: float
    best_lower: np.ndarray
    rounds: int
    stopped: str


def _search(graph: _Graph, root: np.ndarray, start_prob: np.ndarray, world: WorldModel,
            upper: StateUpper, fallback: Controller, max_states: int, gap: float,
            time_limit: float | None, progress: Callable[[str], None] | None,
            known: tuple[float, float] = (-np.inf, np.inf)) -> _Searched:
    """Expand `graph` (its roots bounded) from `root` until at most `max_states` of its
    states are expanded, those it had already included (see `focused_search`)."""
    clock = time.perf_counter()
    rounds, stopped = 0, "the start's interval is closed"
    layers = world.arrays.horizon_steps - int(graph.rows[root, 0].min())  # left from the root
    while True:
        lower_v, upper_v, best_l, best_u = _backup(graph)
        low, high = float(start_prob @ lower_v[root]), float(start_prob @ upper_v[root])
        expanded = int(graph.expanded.sum())
        if progress:
            progress(f"focused search, round {rounds}: [{low:.6g}, {high:.6g}], "
                     f"{expanded:,} states expanded")
        if high - low <= TOLERANCE * max(abs(high), 1.0):
            break
        narrowest = max(low, known[0]), min(high, known[1])
        if narrowest[1] - narrowest[0] <= gap * narrowest[1]:
            stopped = f"the gap is at most {100 * gap:g} %"
            break
        if expanded >= max_states:
            stopped = f"the state budget ({max_states:,}) is spent"
            break
        if time_limit is not None and time.perf_counter() - clock >= time_limit:
            stopped = f"the time limit ({time_limit:g} s) is spent"
            break
        weight = _reach(graph, best_u, root, start_prob) * (upper_v - lower_v)
        weight[graph.expanded] = 0.0
        open_ = np.flatnonzero(weight > NEGLIGIBLE * max(abs(high), 1.0))
        if not len(open_):
            stopped = "no frontier state has a gap"
            break
        batch = min(max(FIRST_BATCH, expanded // GROWTH, layers),
                    max_states - expanded, len(open_))
        chosen = open_[np.argsort(-weight[open_], kind="stable")[:batch]]
        _expand(graph, world, chosen, upper, fallback)
        rounds += 1
    return _Searched(low, high, best_l, rounds, stopped)


def _start_states(world: WorldModel) -> tuple[np.ndarray, np.ndarray]:
    """The start's states (one per difficulty drawn there, if it carries a task)."""
    arrays = world.arrays
    row = np.zeros((1, 3 + arrays.n_tasks), np.int64)
    row[0, 1] = arrays.start
    task = arrays.node_task[arrays.start]
    if task < 0 or not arrays.observed:
        return row, np.ones(1)
    draws = np.diff(arrays.difficulty_cdf[task], prepend=0.0)
    rows = np.repeat(row, len(draws), axis=0)
    rows[:, 2] = np.arange(len(draws))
    return rows[draws > 0], draws[draws > 0]


def _bound_new(graph: _Graph, new: np.ndarray, upper: StateUpper,
               fallback: Controller) -> None:
    """Each new state's own bounds: U from the relaxation, L the fallback's exact value."""
    if not len(new):
        return
    rows = graph.rows[new]
    graph.own_upper[new] = upper(rows[:, 0], rows[:, 1], rows[:, 3:], rows[:, 2])
    lower = values_from(fallback, rows[:, 0], rows[:, 1], rows[:, 3:], rows[:, 2])
    graph.own_lower[new] = np.maximum(lower, 0.0)
    # both are exact up to float rounding; a policy's value above a bound is a wrong bound
    over = lower > graph.own_upper[new] + 1e-9 * np.maximum(1.0, np.abs(lower))
    if over.any():
        raise RuntimeError("a state's upper bound is below the fallback's value there")
    graph.own_upper[new] = np.maximum(graph.own_upper[new], graph.own_lower[new])


def _expand(graph: _Graph, world: WorldModel, chosen: np.ndarray, upper: StateUpper,
            fallback: Controller) -> None:
    """Add the actions and outcomes of the states `chosen`, and bound the states new."""
    (parent, act_id, reward), (out_act, prob, rows) = _outcomes(world, graph.rows[chosen])
    keep = prob > 0  # a difficulty of probability 0 is never drawn
    out_act, prob, rows = out_act[keep], prob[keep], rows[keep]
    child, new = graph.ids(rows)
    _bound_new(graph, new, upper, fallback)
    graph.out_act = np.concatenate([graph.out_act, out_act + len(graph.act_id)])
    graph.out_child = np.concatenate([graph.out_child, child])
    graph.out_prob = np.concatenate([graph.out_prob, prob])
    graph.act_parent = np.concatenate([graph.act_parent, chosen[parent]])
    graph.act_id = np.concatenate([graph.act_id, act_id])
    graph.act_reward = np.concatenate([graph.act_reward, reward])
    graph.expanded[chosen] = True


def _layers(graph: _Graph):
    """The actions and outcomes grouped by their state's time, latest first: (actions in
    order, outcomes in order, per layer (action slice, outcome slice))."""
    act_tau = graph.rows[graph.act_parent, 0]
    acts = np.argsort(-act_tau, kind="stable")
    outs = np.argsort(-act_tau[graph.out_act], kind="stable")
    taus = np.unique(act_tau)[::-1]
    a_edges = np.searchsorted(-act_tau[acts], -taus, side="left")
    a_ends = np.searchsorted(-act_tau[acts], -taus, side="right")
    o_tau = -act_tau[graph.out_act][outs]
    o_edges = np.searchsorted(o_tau, -taus, side="left")
    o_ends = np.searchsorted(o_tau, -taus, side="right")
    return acts, outs, list(zip(a_edges, a_ends, o_edges, o_ends))


def _backup(graph: _Graph):
    """Both bounds backed up from the last layer to the first: (L, U) per state and the best
    action of each (−1: handing over for L, stopping for U; −1 where not expanded)."""
    lower, upper = graph.own_lower.copy(), graph.own_upper.copy()
    best_l = np.full(len(lower), -1, np.int64)
    best_u = np.full(len(lower), -1, np.int64)
    if not len(graph.act_id):
        return lower, upper, best_l, best_u
    acts, outs, layers = _layers(graph)
    position = np.empty(len(acts), np.int64)
    position[acts] = np.arange(len(acts))
    for a0, a1, o0, o1 in layers:
        mine, theirs = acts[a0:a1], outs[o0:o1]
        where = position[graph.out_act[theirs]] - a0
        child, prob = graph.out_child[theirs], graph.out_prob[theirs]
        states, owner = np.unique(graph.act_parent[mine], return_inverse=True)
        owner = owner.ravel()  # each action's state, numbered within the layer
        for values, best, better in ((lower, best_l, True), (upper, best_u, False)):
            q = graph.act_reward[mine] + np.bincount(where, weights=prob * values[child],
                                                     minlength=len(mine))
            top = np.full(len(states), -np.inf)
            np.maximum.at(top, owner, q)
            # the first action reaching the maximum, per state
            hit = np.flatnonzero(q >= top[owner])[::-1]
            pick = np.full(len(states), -1, np.int64)
            pick[owner[hit]] = mine[hit]
            if better:  # L: the best action where it beats handing over to the fallback
                wins = top > values[states]
                values[states] = np.where(wins, top, values[states])
                best[states] = np.where(wins, pick, -1)
            else:  # U: the least of its own bound and the best action's (stop: 0)
                best[states] = np.where(top > 0, pick, -1)
                values[states] = np.minimum(values[states], np.maximum(top, 0.0))
    return lower, upper, best_l, best_u


def _reach(graph: _Graph, best: np.ndarray, root: np.ndarray,
           start_prob: np.ndarray) -> np.ndarray:
    """The probability of reaching each state under the actions `best` (−1: none followed),
    first layer first."""
    reach = np.zeros(len(graph.rows))
    reach[root] += start_prob
    if not len(graph.act_id):
        return reach
    acts, outs, layers = _layers(graph)
    chosen = np.zeros(len(graph.act_id), bool)
    picked = best[best >= 0]
    chosen[picked] = True
    for _, _, o0, o1 in reversed(layers):
        theirs = outs[o0:o1]
        theirs = theirs[chosen[graph.out_act[theirs]]]
        parent = graph.act_parent[graph.out_act[theirs]]
        np.add.at(reach, graph.out_child[theirs], reach[parent] * graph.out_prob[theirs])
    return reach


KEPT_STATES = 1_000_000  # states the kept sub-graphs waiting for their decisions may hold


class RecedingSearch(Controller):
    """Online re-planning: at every decision, the focused search from the current state and
    the time left, and the first action of its policy (the tour's, where it hands over at
    once). Its graph holds at most `states` expanded states, those kept from the search that
    led here included: after deciding, the sub-graph reachable from the action's outcomes is
    kept, and the decision at an outcome continues the search on the part reachable from it
    (its bounds are the states', valid whatever the root); a state no kept graph holds is
    searched afresh. With `reuse` off every search is fresh.

    Decisions are kept per state, so a state met again is not searched again and the
    controller is a function of the state (the first search of a state decides it). Its value
    is simulated: an exact one would search every state it can reach.

    The world must be the one the bounds were made for (I-AD-FN at the same horizon)."""

    def __init__(self, upper: StateUpper, fallback: Controller, states: int,
                 reuse: bool = True):
        self.world, self.upper, self.fallback, self.states = fallback.world, upper, fallback, \
            states
        self.reuse = reuse
        kept = ", those kept from the previous decision's search included" if reuse else ""
        self.description = (f"receding-horizon search (at most {states:,} states per decision"
                            f"{kept}, the {fallback.description} at its frontier)")
        self.decided: dict[bytes, int] = {}
        self.kept: dict[bytes, int] = {}  # an undecided state → the kept graph holding it
        self.graphs: dict[int, tuple[_Graph, set[bytes]]] = {}  # (graph, states waiting),
        # by the search that kept it, oldest first
        self.kept_states = 0  # states of all kept graphs
        self.searches = 0
        self.reused = 0  # searches that continued a kept graph
        self.expansions = 0  # states expanded by all searches (kept ones not counted again)
        self.limit: int | None = None  # searches allowed in all (None: any number)

    def allow(self, more: int) -> None:
        """Allow `more` searches from now on: beyond them a decision is a BudgetError (the
        exact evaluation, which searches from every state the controller reaches)."""
        self.limit = self.searches + more

    def prepare(self, state, memory, local=None):
        n = len(np.asarray(memory))

        def at(tau):
            times = np.broadcast_to(np.asarray(tau, np.int64), (n,))
            keys = state_keys(times, state["node"], state["levels"], state["difficulty"])
            unique, inverse = np.unique(keys, return_inverse=True)
            first = np.unique(inverse.ravel(), return_index=True)[1]
            chosen = np.array([self._decision(unique[j:j + 1], times[i], state, i)
                               for j, i in enumerate(first)], np.int64)
            action = chosen[inverse.ravel()]
            if local is not None:
                action = local(np.arange(n), action)
            return action, np.zeros(n, np.int64), np.zeros(n, bool)

        return at

    def _decision(self, key: np.ndarray, tau: int, state: dict, i: int) -> int:
        """The world action at one state (`key`: its one `state_keys`), searched once."""
        name = key[0].tobytes()
        if name in self.decided:
            return self.decided[name]
        if self.limit is not None and self.searches >= self.limit:
            raise BudgetError(f"the receding-horizon search would search from more than "
                              f"{self.limit:,} states, which is out of reach: its value here "
                              "is the simulated mean")
        graph, root = self._graph_from(key, tau, state, i)
        before = int(graph.expanded.sum())
        found = _search(graph, root, np.ones(1), self.world, self.upper, self.fallback,
                        self.states, 0.0, None, None)
        self.searches += 1
        self.expansions += int(graph.expanded.sum()) - before
        best = int(found.best_lower[root[0]])
        if best >= 0:
            action = int(graph.act_id[best])
        else:  # the search's policy hands over at once
            one = {factor: value[i:i + 1] for factor, value in state.items()}
            action = int(self.fallback.decide(tau, one, np.zeros(1, np.int64))[0][0])
        self.decided[name] = action
        if self.reuse:
            self._keep(graph, int(root[0]), action)
        return action

    def _graph_from(self, key: np.ndarray, tau: int, state: dict,
                    i: int) -> tuple[_Graph, np.ndarray]:
        """The graph to search from one state: the part of the kept graph holding it that is
        reachable from it, else a fresh one. (graph, the state's id there)"""
        name = key[0].tobytes()
        held = self.kept.pop(name, None)
        if held is not None:
            kept, waiting = self.graphs[held]
            waiting.remove(name)
            if not waiting:  # every state it was kept for is decided
                self._drop(held)
            graph = kept.reachable_from(kept.find(key))
            self.reused += 1
            return graph, graph.find(key)
        graph = _Graph(self.world.arrays.n_tasks)
        row = np.concatenate([[tau, state["node"][i], state["difficulty"][i]],
                              state["levels"][i]]).astype(np.int64)
        root, _ = graph.ids(row[None])
        _bound_new(graph, root, self.upper, self.fallback)
        return graph, root

    def _keep(self, graph: _Graph, root: int, action: int) -> None:
        """Keep the sub-graph reachable from the outcomes of `action` at `root` for their
        decisions (nothing where the search did not expand it, or the action stops)."""
        acts = np.flatnonzero((graph.act_parent == root) & (graph.act_id == action))
        children = np.unique(graph.out_child[np.isin(graph.out_act, acts)])
        if not len(children):
            return
        sub = graph.reachable_from(children)
        waiting = [name for name in (k.tobytes() for k in graph.keys[np.isin(graph.key_id,
                                                                          children)])
                   if name not in self.decided and name not in self.kept]
        if not waiting:
            return
        held = self.searches
        self.graphs[held] = (sub, set(waiting))
        self.kept.update(dict.fromkeys(waiting, held))
        self.kept_states += len(sub.rows)
        while self.kept_states > KEPT_STATES and len(self.graphs) > 1:  # the oldest go
            self._drop(next(iter(self.graphs)))

    def _drop(self, held: int) -> None:
        """Forget a kept graph; the states still waiting for it will be searched afresh."""
        graph, waiting = self.graphs.pop(held)
        self.kept_states -= len(graph.rows)
        for name in waiting:
            del self.kept[name]
