"""The plan over time: the exact forward distribution of a policy's induced Markov chain.

A deterministic policy picks one choice per (τ, configuration), so the mission model under it
is a Markov chain over (configuration, τ). Its forward pass from the initial state gives, for
every step t = 0..H, where the robot is and what it has done:

- *at a node*: deciding there, serving its task, or stopped there for good;
- *travelling*: on a map edge (free navigation) or a tour leg (TSP), from its start step
  until its arrival; a travel whose arrival falls past the bound is still under way at H;
- each task location's *level* (its latest level; 0 until served);
- the expected reward collected by t, which at H is the policy's value.

An action taken at τ stays "in progress" over steps τ..τ+δ-1 and its outcome arrives at τ+δ,
so every summary is a difference array over time: the choice's mass is added at its start
and taken off at each outcome's arrival, and one cumulative sum gives every step at once.
The pass itself is vectorised over the configurations reached at each step (the rows of
the sparse outcome matrix), never a loop over states.

>>> from uvcheck.api import prepare
>>> from uvcheck.execution.policies import optimal_policy
>>> job = prepare("models/uv_tiny.uvm", horizon="1min")
>>> policy = optimal_policy(job.mission, job.horizon_steps, job.variant)
>>> plan = plan_over_time(policy.compiled, policy.table.choice)
>>> round(float(plan.reward[-1]), 6) == round(policy.value, 6)
True
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from uvcheck.compiler.build import CompiledModel
from uvcheck.compiler.spaces.base import ChoiceKind
from uvcheck.engine.csr import ranges

__all__ = ["PlanOverTime", "plan_over_time"]


@dataclass(frozen=True, eq=False)
class PlanOverTime:
    """The forward distribution's summaries, one row per step t = 0..H.

    - `at_node[t, v]`: P(the robot is at node v at t, not travelling; stopped there or not);
    - `stopped_at[t, v]`: P(the mission has ended by a stop at node v by t);
    - `travel[t, j]`: P(the robot is on travel j, `travels[j]` = (from node, to node));
    - `levels[t, k, l]`: P(task location k is at level l at t);
    - `reward[t]`: the expected reward collected by t (at H: the policy's value).
    """

    time_step: float
    at_node: np.ndarray
    stopped_at: np.ndarray
    travels: tuple[tuple[int, int], ...]
    travel: np.ndarray
    levels: np.ndarray
    reward: np.ndarray

    @property
    def times_seconds(self) -> np.ndarray:
        return np.arange(self.at_node.shape[0]) * self.time_step

    @property
    def stopped(self) -> np.ndarray:
        """P(the mission has ended by a stop by t)."""
        return self.stopped_at.sum(axis=1)


def plan_over_time(compiled: CompiledModel, choice: np.ndarray) -> PlanOverTime:
    """The forward distribution of the chain that `choice[τ, c]` (a local choice per step and
    configuration, e.g. `PolicyTable.choice`) induces on `compiled` (see the module
    docstring)."""
    mdp = compiled.mdp
    h, c, width = mdp.horizon_steps, mdp.n_configs, mdp.width
    parts = _ChoiceParts.of(compiled)
    outcomes, draws = _Rows.of(mdp.outcomes), _Rows.of(mdp.chance)
    reward = mdp.rewards["reward"]
    depth = mdp.max_delay + 1
    n_tasks, n_levels = len(compiled.mission.tasks), parts.n_levels
    position = np.zeros((h + 2, parts.n_positions))  # difference arrays over time
    level = np.zeros((h + 2, n_tasks * n_levels + 1))  # + the spare cell (`_ChoiceParts`)
    earned = np.zeros(h + 2)
    pending: list[list[tuple[np.ndarray, np.ndarray]]] = [[] for _ in range(depth)]
    pending[0].append((np.array([mdp.initial]), np.ones(1)))
    for tau in range(h + 1):
        columns, mass = _summed(pending[tau % depth])
        pending[tau % depth] = []
        configs, mass = _arrived(columns, mass, c, draws)
        if not len(configs):
            continue
        rows = mdp.choice_starts[configs] + choice[tau, configs].astype(np.int64)
        np.add.at(position[tau], parts.position[rows], mass)
        held = parts.levels[configs]  # (configs, cells): flat (task, level) cells
        np.add.at(level[tau], held.ravel(), np.repeat(mass, held.shape[1]))
        entry_row, indices, probs = outcomes.entries(rows)
        delay, target = np.divmod(indices, width)
        flow = mass[entry_row] * probs
        arrive = tau + delay
        inside = arrive <= h  # past the bound: still under way at H
        end = target == mdp.end_column
        at, row = arrive[inside], rows[entry_row[inside]]
        np.add.at(position, (at, parts.position[row]), -flow[inside])
        np.add.at(earned, at, flow[inside] * reward[row])
        stops = inside & end
        np.add.at(position, (arrive[stops], parts.stopped_position(configs[entry_row[stops]])),
                  flow[stops])
        moving = inside & ~end & ~parts.keeps_levels[rows[entry_row]]
        leaving = held[entry_row[moving]]
        np.add.at(level, (np.repeat(arrive[moving], held.shape[1]), leaving.ravel()),
                  -np.repeat(flow[moving], held.shape[1]))
        onward = inside & ~end
        for d in np.unique(delay[onward]):
            now = onward & (delay == d)
            pending[(tau + d) % depth].append((target[now], flow[now]))
    position = np.cumsum(position[:h + 1], axis=0)
    levels = np.cumsum(level[:h + 1, :-1], axis=0).reshape(h + 1, n_tasks, n_levels)
    levels[:, :, 0] = 1.0 - levels[:, :, 1:].sum(axis=2)  # not reached yet: level 0
    n_nodes = len(compiled.mission.nodes)
    stopped_at = position[:, parts.n_positions - n_nodes:]
    at_node = position[:, :n_nodes] + stopped_at
    return PlanOverTime(compiled.mission.time_step, at_node, stopped_at, parts.travels,
                        position[:, n_nodes:parts.n_positions - n_nodes], levels,
                        np.cumsum(earned[:h + 1]))


def _summed(pieces: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
    """The (column, mass) pieces with each column once, its masses added."""
    if not pieces:
        return np.zeros(0, np.int64), np.zeros(0)
    columns = np.concatenate([p[0] for p in pieces])
    mass = np.concatenate([p[1] for p in pieces])
    unique, inverse = np.unique(columns, return_inverse=True)
    return unique, np.bincount(inverse, weights=mass, minlength=len(unique))


def _arrived(columns: np.ndarray, mass: np.ndarray, n_configs: int, draws: _Rows
             ) -> tuple[np.ndarray, np.ndarray]:
    """Arrivals at configurations and chance nodes as configurations: a chance node's mass
    is spread by its difficulty draw."""
    direct = columns < n_configs
    entry_row, configs, probs = draws.entries(columns[~direct] - n_configs)
    drawn = mass[~direct][entry_row] * probs
    configs, mass = _summed([(columns[direct], mass[direct]), (configs, drawn)])
    keep = mass > 0
    return configs[keep], mass[keep]


@dataclass(frozen=True, eq=False)
class _Rows:
    """A CSR matrix's arrays, for taking the entries of a few rows at a time (one numpy
    gather, without building a sub-matrix each step)."""

    indptr: np.ndarray
    indices: np.ndarray
    data: np.ndarray

    @classmethod
    def of(cls, matrix) -> _Rows:
        return cls(np.asarray(matrix.indptr, np.int64), np.asarray(matrix.indices, np.int64),
                   np.asarray(matrix.data, float))

    def entries(self, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(position in `rows`, column, value) of every entry of the rows `rows`."""
        starts = self.indptr[rows]
        counts = self.indptr[rows + 1] - starts
        at = ranges(starts, counts)
        return np.repeat(np.arange(len(rows)), counts), self.indices[at], self.data[at]


@dataclass(frozen=True, eq=False)
class _ChoiceParts:
    """What the summaries need of each choice and configuration.

    Positions are numbered: nodes 0..N-1 (at the node), then the travels, then N stopped
    positions. `levels` holds the flat (task, level) cells a configuration's state knows;
    a TSP state knows only its current stop's level, so there a location keeps the level it
    had when the robot left it (`keeps_levels`: its travels do not take the level off)."""

    position: np.ndarray  # per choice
    keeps_levels: np.ndarray  # per choice: its outcomes leave the level cells in place
    node: np.ndarray  # per configuration
    # (configs, cells): the flat (task, level) cells a configuration holds; one with none
    # (the TSP start) holds a spare cell past the tasks', dropped at the end
    levels: np.ndarray
    travels: tuple[tuple[int, int], ...]
    n_levels: int
    n_nodes: int

    @property
    def n_positions(self) -> int:
        return 2 * self.n_nodes + len(self.travels)

    def stopped_position(self, configs: np.ndarray) -> np.ndarray:
        return self.n_nodes + len(self.travels) + self.node[configs]

    @classmethod
    def of(cls, compiled: CompiledModel) -> _ChoiceParts:
        mission, mdp, actions = compiled.mission, compiled.mdp, compiled.actions
        n_nodes = len(mission.nodes)
        n_levels = 1 + max([mission.services[t.service].max_level for t in mission.tasks]
                           + [0])
        factors = mdp.factors
        node = np.asarray(factors["node"], np.int64)
        owner = mdp.choice_config()
        kind = actions.kind[mdp.choice_actions]
        if compiled.tour is None:
            travels = tuple((e.source, e.target) for e in mission.edges)
            travel_of = actions.edge[mdp.choice_actions]
        else:
            stops = compiled.tour.stops
            travels = tuple((stops[i], stops[i + 1]) for i in range(len(stops) - 1))
            travel_of = actions.leg[mdp.choice_actions]
        moves = (kind == ChoiceKind.MOVE) | ((kind == ChoiceKind.NEXT) & (travel_of >= 0))
        position = np.where(moves, n_nodes + travel_of, node[owner])
        tasks = np.arange(len(mission.tasks))
        known = [compiled.space.location_levels(factors, k) for k in range(len(tasks))]
        kept = [levels for levels in known if levels is not None]
        if len(kept) == len(known):
            levels = (tasks * n_levels + np.stack(kept, axis=1).astype(np.int64)
                      if len(tasks) else np.zeros((len(node), 0), np.int64))
            keeps = np.zeros(len(kind), bool)
        else:  # a fixed tour: the current stop's level only
            task_of = np.array([mission.task_at(v) if mission.task_at(v) is not None else -1
                                for v in range(n_nodes)], np.int64)[node]
            cells = task_of * n_levels + np.asarray(factors["level"], np.int64)
            levels = np.where(task_of >= 0, cells, len(tasks) * n_levels)[:, None]
            keeps = kind == ChoiceKind.NEXT
        return cls(position.astype(np.int64), keeps, node, levels, travels, n_levels, n_nodes)
