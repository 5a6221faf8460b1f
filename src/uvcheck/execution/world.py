"""The world model of the simulator: a free-navigation variant (normally I-AD-FN) of a mission.

`WorldModel` bundles what the simulator and the exact evaluation of a controller need:
- `arrays`: the mission's own distributions as plain numpy tables for
  `uvcheck.engine.simulate` (edge travel steps, service steps per (task, l, l', d), the
  difficulty distribution per task, rewards). These come from the `Mission`, not from the
  compiled MDP, so the simulator is an independent implementation of the world's semantics;
- `actions`: the world's actions: those of its free-navigation state space (0 = stop, then
  every service step the variant has, then one move per edge), as lookup tables;
- `state(...)`: world states by their factors, as controllers read them (no enumeration
  of configurations: any map size);
- `factors`, `compiled()`, `local_choice`: the state of every configuration, the world's
  TimedMDP (built on first use, on the reachable layout, within the memory budget) and its
  choices by action, on which a controller is evaluated exactly (`execution.exact_value`).
  Only the exact evaluation needs these.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from uvcheck.compiler import model as m
from uvcheck.compiler.build import CompiledModel, build
from uvcheck.compiler.errors import ModelError
from uvcheck.compiler.spaces import ActionTable, ChoiceKind
from uvcheck.compiler.spaces.base import level_rewards, service_steps, top_level
from uvcheck.compiler.spaces.free_navigation import FreeNavigationSpace
from uvcheck.compiler.variants import WORLD, Variant

from .simulator import WorldArrays


def _padded(dists) -> tuple[np.ndarray, np.ndarray]:
    """(steps, cdf) tables of equal width from a list of (steps, probs) (None: not allowed)."""
    width = max([len(d[0]) for d in dists if d is not None] + [1])
    steps = np.zeros((len(dists), width), dtype=np.int64)
    cdf = np.ones((len(dists), width))
    for i, dist in enumerate(dists):
        if dist is None:
            continue
        s, p = dist
        steps[i, :len(s)] = s
        steps[i, len(s):] = s[-1]
        cumulative = np.cumsum(p) / np.sum(p)
        cumulative[-1] = 1.0
        cdf[i, :len(s)] = cumulative
    return steps, cdf


def world_arrays(mission: m.Mission, variant: Variant, horizon_steps: int) -> WorldArrays:
    """The mission's distributions as the simulator's arrays (see the module docstring)."""
    observed = variant.observes_difficulty
    n_diff = len(mission.difficulty_names) if observed else 1
    n_tasks = len(mission.tasks)
    top = max([mission.services[t.service].max_level for t in mission.tasks] + [1])
    node_task = np.full(len(mission.nodes), -1, dtype=np.int64)
    for k, task in enumerate(mission.tasks):
        node_task[task.node] = k
    dists = {}
    for k, task in enumerate(mission.tasks):
        for low, high in variant.serve_pairs(top_level(mission, task)):
            for d in range(n_diff):
                dists[(k, low, high, d)] = service_steps(mission, task, low, high,
                                                         d if observed else None)
    keys = [(k, low, high, d) for k in range(n_tasks) for low in range(top)
            for high in range(top + 1) for d in range(n_diff)]
    steps, cdf = _padded([dists.get(key) for key in keys])
    steps[[key not in dists for key in keys]] = 0
    shape = (n_tasks, top, top + 1, n_diff, steps.shape[1])
    reward = np.zeros((n_tasks, top, top + 1))
    for k, task in enumerate(mission.tasks):
        for low, high in variant.serve_pairs(top_level(mission, task)):
            reward[k, low, high] = level_rewards(mission, task.service, low, high)["reward"]
    edge_steps, edge_cdf = _padded(list(mission.in_steps.edges))
    diff_cdf = np.ones((n_tasks, n_diff))
    if observed and n_tasks:
        diff_cdf = np.cumsum(np.array([t.difficulty for t in mission.tasks], dtype=float), axis=1)
        diff_cdf /= diff_cdf[:, -1:]
        diff_cdf[:, -1] = 1.0
    return WorldArrays(
        horizon_steps=horizon_steps, start=mission.start, node_task=node_task,
        task_node=np.array([t.node for t in mission.tasks], dtype=np.int64),
        max_level=np.array([mission.services[t.service].max_level for t in mission.tasks],
                           dtype=np.int64),
        difficulty_cdf=diff_cdf,
        edge_source=np.array([e.source for e in mission.edges], dtype=np.int64),
        edge_target=np.array([e.target for e in mission.edges], dtype=np.int64),
        edge_steps=edge_steps, edge_cdf=edge_cdf,
        serve_steps=steps.reshape(shape), serve_cdf=cdf.reshape(shape), serve_reward=reward,
        observed=observed, adaptive=variant.redraws, single=variant.single)


@dataclass(frozen=True, eq=False)
class WorldActions:
    """The world's actions (its space's `ActionTable`) as the lookups controllers need."""

    table: ActionTable
    serve_id: np.ndarray  # (K, Lmax, Lmax + 1): id of serve l -> t, -1 if the world has none
    edge_id: np.ndarray  # (E,): id of the move along edge e

    @classmethod
    def of(cls, mission: m.Mission, table: ActionTable) -> "WorldActions":
        top = max([top_level(mission, t) for t in mission.tasks] + [1])
        serve_id = np.full((len(mission.tasks), top, top + 1), -1, dtype=np.int64)
        edge_id = np.zeros(len(mission.edges), dtype=np.int64)
        serve = table.kind == ChoiceKind.SERVE
        serve_id[table.task[serve], table.low[serve], table.high[serve]] = np.flatnonzero(serve)
        move = table.kind == ChoiceKind.MOVE
        edge_id[table.edge[move]] = np.flatnonzero(move)
        return cls(table, serve_id, edge_id)

    @property
    def names(self) -> tuple[str, ...]:
        return self.table.names

    @cached_property
    def kind(self) -> np.ndarray:
        """The simulator's action kind (`ChoiceKind` STOP, SERVE, MOVE) per action id."""
        return self.table.kind

    @cached_property
    def arg(self) -> np.ndarray:
        """The simulator's argument: the level reached (SERVE), the edge (MOVE)."""
        return np.where(self.table.kind == ChoiceKind.MOVE, self.table.edge,
                        np.maximum(self.table.high, 0))

    @property
    def task(self) -> np.ndarray:
        return self.table.task

    @property
    def low(self) -> np.ndarray:
        return self.table.low


@dataclass(eq=False)
class WorldModel:
    """A mission's world model for one horizon (see the module docstring)."""

    mission: m.Mission
    variant: Variant
    horizon_steps: int
    max_memory: int | None = None
    notes: tuple[str, ...] = ()
    _compiled: CompiledModel | None = field(default=None, repr=False)

    @classmethod
    def of(cls, mission: m.Mission, horizon_steps: int, variant: Variant | None = None,
           max_memory: int | None = None, compiled: CompiledModel | None = None
           ) -> "WorldModel":
        """The world `variant` (default I-AD-FN) of `mission`; any free-navigation variant."""
        variant, notes = (variant or WORLD).normalised()
        if not variant.free_navigation:
            raise ModelError(f"the world model must be a free-navigation model (e.g. I-AD-FN), "
                             f"not {variant}: the world is the map as the robot meets it")
        if compiled is not None and (compiled.variant != variant
                                     or compiled.horizon_steps != horizon_steps):
            raise ValueError("the compiled model is not this world")
        return cls(mission, variant, horizon_steps, max_memory, notes, compiled)

    @cached_property
    def arrays(self) -> WorldArrays:
        return world_arrays(self.mission, self.variant, self.horizon_steps)

    @cached_property
    def space(self) -> FreeNavigationSpace:
        return FreeNavigationSpace.of(self.mission, self.variant)

    @cached_property
    def actions(self) -> WorldActions:
        return WorldActions.of(self.mission, self.space.actions)

    @cached_property
    def factors(self) -> dict[str, np.ndarray]:
        """`state` of every configuration of the world MDP (for the exact evaluation), in
        the numbering of the world's compiled model, whatever its layout."""
        f = self.compiled().mdp.factors
        return self.state(f["node"], f["levels"], np.maximum(f["difficulty"], 0), f["served"])

    @property
    def is_compiled(self) -> bool:
        """Whether the world's TimedMDP is already built (given, or by `compiled()`)."""
        return self._compiled is not None

    def compiled(self) -> CompiledModel:
        """The world's TimedMDP (built once, within the memory budget): on the reachable
        layout, the configurations the horizon reaches from the start under any choice,
        which hold every configuration any controller meets; so its size follows the
        map's reachable configurations, not its level combinations. BudgetError when
        the exploration passes the budget."""
        if self._compiled is None:
            self._compiled = build(self.mission, self.horizon_steps, self.variant,
                                   self.max_memory, layout="auto")
        return self._compiled

    def state(self, node, levels, difficulty, served) -> dict[str, np.ndarray]:
        """World states by their factors (arrays, one entry per state), with `task` (the
        task at the node, -1) and `level` (that task's level, 0) added: what controllers
        read. Nothing here enumerates configurations, so any map size works."""
        node = np.asarray(node, np.int64)
        # any integer type: not copied (the width given: none can be inferred from 0 rows)
        levels = np.asarray(levels).reshape(len(node), len(self.mission.tasks))
        task = self.arrays.node_task[node]
        if levels.shape[1]:
            level = np.where(task >= 0, levels[np.arange(len(node)), np.maximum(task, 0)],
                             0).astype(np.int64)
        else:
            level = np.zeros(len(node), np.int64)
        return {"node": node, "levels": levels,
                "difficulty": np.asarray(difficulty, np.int64),
                "served": np.asarray(served, bool), "task": task, "level": level}

    def valid(self, state: dict, action: np.ndarray) -> np.ndarray:
        """Whether world action ids `action` are available in the world states `state`."""
        acts = self.actions
        action = np.asarray(action, np.int64)
        kind = acts.kind[action]
        serve_ok = ((acts.task[action] == state["task"]) & (acts.low[action] == state["level"])
                    & ~state["served"])
        if len(self.arrays.edge_source):
            edge = np.where(kind == ChoiceKind.MOVE, acts.arg[action], 0)
            move_ok = self.arrays.edge_source[edge] == state["node"]
        else:
            move_ok = np.zeros(len(action), bool)
        return np.where(kind == ChoiceKind.STOP, True,
                        np.where(kind == ChoiceKind.SERVE, serve_ok, move_ok))

    @cached_property
    def local_choice(self) -> np.ndarray:
        """(C, number of world action ids): the local choice index of each action in each
        configuration of the compiled world MDP (-1 where the action is not available). The
        world MDP is built from the world's own space, so its action ids are the world's."""
        mdp = self.compiled().mdp
        table = np.full((mdp.n_configs, len(self.actions.names)), -1,
                        dtype=np.int16 if len(self.actions.names) < 32000 else np.int32)
        owner = mdp.choice_config()
        table[owner, mdp.choice_actions] = np.arange(mdp.n_choices) - mdp.choice_starts[owner]
        return table
