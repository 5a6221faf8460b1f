"""Free-navigation state spaces (FN): the robot may take any edge, and every task location's
level is part of the state. Configuration = (node n, levels ℓ of all locations, difficulty d).

Configurations are numbered node by node: node n owns Λ·D_n·S_n consecutive indices, where
Λ = Π_k (L_k + 1) is the number of level combinations, D_n the number of difficulties
observable at n (1 at a node without a task, or when difficulty is not modelled) and S_n = 2
for single service at a task node (a flag: served on this visit, after which only moves and
stop remain) else 1. Index = offset[n] + (λ·D_n + d)·S_n + served, λ = Σ_k ℓ_k · stride_k.

Chance nodes draw the difficulty on arrival at a task node (one per λ): the AD and ST models;
in I-AD also after every service step. Choices, in slot order (ties in a policy go to the
first optimal choice): slot 0 `stop`; slots 1..L_max the service actions
(`Variant.serve_pairs`; single service: slot = levels raised); then one `move` per edge
leaving the node, in the order of the mission's edges.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from uvcheck.engine.timed import TimedMDP

from .. import model as m
from ..variants import Variant
from .base import (
    STOP,
    Action,
    ActionTable,
    ChoiceKind,
    difficulties_from_policy,
    difficulty_count,
    difficulty_names_of,
    draw_matrix,
    highest_level,
    level_rewards,
    service_steps,
    top_level,
)
from .entries import EntryCollector

if TYPE_CHECKING:
    from uvcheck.engine.csr import Matrix

STOP_SLOT = 0
BYTES_PER_ENTRY = 80  # COO columns, key, inverse and the CSR result while building
BYTES_PER_VALUE = 8


def free_navigation_actions(mission: m.Mission, variant: Variant) -> ActionTable:
    """stop, then every service action task by task, then one move per edge (both layouts)."""
    serves = [Action(ChoiceKind.SERVE, task=k, low=low, high=high)
              for k, task in enumerate(mission.tasks)
              for low, high in variant.serve_pairs(top_level(mission, task))]
    moves = [Action(ChoiceKind.MOVE, edge=e) for e in range(len(mission.edges))]
    return ActionTable.of([STOP, *serves, *moves], mission)


class FreeNavigationStates:
    """What both FN layouts (dense here, reachable in `free_navigation_reachable.py`) share:
    the factors' meaning, the description, the policy-file columns and the export. A layout
    adds its numbering: `config_of_factors` (-1 where it has no such configuration)."""

    mission: m.Mission
    variant: Variant
    tour = None  # free navigation follows no tour

    def config_of_factors(self, node, levels, difficulty, served, strict: bool = False
                          ) -> np.ndarray:
        raise NotImplementedError  # pragma: no cover - every layout defines it

    def location_levels(self, factors, location: int) -> np.ndarray:
        return factors["levels"][:, location]

    def configs_of(self, state: dict[str, np.ndarray]) -> np.ndarray:
        return self.config_of_factors(state["node"], state["levels"], state["difficulty"],
                                      state["served"])

    def with_difficulty(self, factors, difficulty: int) -> np.ndarray:
        return self.config_of_factors(factors["node"], factors["levels"],
                                      np.full(len(factors["node"]), difficulty),
                                      factors["served"], strict=True)

    def describe(self) -> str:
        words = ["node", f"level of {len(self.mission.tasks)} locations"]
        if self.variant.single:
            words.append("served on this visit")
        if self.variant.observes_difficulty:
            words.append("difficulty")
        return ", ".join(words + ["time"])

    def policy_columns(self) -> list[str]:
        nodes = self.mission.nodes
        columns = ["node"] + [f"level.{nodes[t.node].name}" for t in self.mission.tasks]
        return columns + ["difficulty"] + (["served"] if self.variant.single else [])

    def policy_values(self, factors, configs) -> list[list]:
        names = [n.name for n in self.mission.nodes]
        values = [[names[n] for n in factors["node"][configs]]]
        values += [factors["levels"][configs, k].tolist() for k in range(len(self.mission.tasks))]
        values.append(difficulty_names_of(self.mission, factors["difficulty"][configs]))
        if self.variant.single:
            values.append(factors["served"][configs].tolist())
        return values

    def configs_from_policy(self, column, rows) -> tuple[np.ndarray, np.ndarray]:
        nodes = {n.name: i for i, n in enumerate(self.mission.nodes)}
        node = np.array([nodes[column("node", r)] for r in rows], np.int64)
        diff = difficulties_from_policy(self.mission, column, rows)
        levels = np.array([[int(column(f"level.{self.mission.nodes[t.node].name}", r))
                            for t in self.mission.tasks] for r in rows],
                          np.int64).reshape(len(rows), len(self.mission.tasks))
        served = (np.array([int(column("served", r)) for r in rows], np.int64)
                  if self.variant.single else np.zeros(len(rows), np.int64))
        configs = self.config_of_factors(node, levels, diff, served, strict=True)
        return np.maximum(configs, 0), configs >= 0

    def export_prism(self, horizon_steps: int, properties) -> tuple[str, str]:
        from .prism_free_navigation import FreeNavigationExport
        return FreeNavigationExport(self, horizon_steps).document(properties)


@dataclass(frozen=True, eq=False)
class FreeNavigationSpace(FreeNavigationStates):
    """The FN state space of a mission for one variant (see the module docstring).

    >>> from uvcheck.api import load
    >>> space = FreeNavigationSpace.of(load("models/uv_tiny.uvm"), Variant.parse("I-AD-FN"))
    >>> space.n_configs, space.describe()
    (77824, 'node, level of 6 locations, difficulty, time')
    >>> space.actions.names[:2]
    ('stop', 'serve shelf1 0->1')
    """

    mission: m.Mission
    variant: Variant
    level_counts: np.ndarray  # L_k + 1 per task location
    strides: np.ndarray
    n_levels: int  # Λ
    difficulties: np.ndarray  # D_n per node
    visit_flags: np.ndarray  # S_n per node
    offsets: np.ndarray  # first configuration of each node (plus the total at the end)
    chance_offsets: dict[int, int]  # task node -> first chance node (one per λ)

    @classmethod
    def of(cls, mission: m.Mission, variant: Variant) -> "FreeNavigationSpace":
        counts = np.array([top_level(mission, t) + 1 for t in mission.tasks], dtype=np.int64)
        strides = np.cumprod(np.concatenate([[1], counts]))[:len(counts)].astype(np.int64)
        n_levels = int(np.prod(counts)) if len(counts) else 1
        task_nodes = {t.node for t in mission.tasks}
        observed = difficulty_count(mission, variant)
        difficulties = np.array([observed if n in task_nodes else 1
                                 for n in range(len(mission.nodes))], dtype=np.int64)
        visit_flags = np.array([2 if variant.single and n in task_nodes else 1
                                for n in range(len(mission.nodes))], dtype=np.int64)
        offsets = np.concatenate([[0], np.cumsum(difficulties * visit_flags * n_levels)]
                                 ).astype(np.int64)
        chance_offsets = {}
        if variant.observes_difficulty:
            for k, node in enumerate(sorted(task_nodes)):
                chance_offsets[node] = k * n_levels
        return cls(mission, variant, counts, strides, n_levels, difficulties, visit_flags,
                   offsets, chance_offsets)

    # ---- numbering ---------------------------------------------------------------------------
    @property
    def n_configs(self) -> int:
        return int(self.offsets[-1])

    @property
    def n_chance(self) -> int:
        return len(self.chance_offsets) * self.n_levels

    @property
    def end_column(self) -> int:
        return self.n_configs + self.n_chance

    def config(self, node, lam, difficulty=0, served=0):
        flags = self.visit_flags[node]
        return (self.offsets[node] + (np.asarray(lam) * self.difficulties[node] + difficulty)
                * flags + served)

    def arrival(self, node: int, lam):
        """The column a robot lands in on arriving at `node` with levels λ: a chance node
        that draws the difficulty, or the configuration itself where none is observed."""
        if node in self.chance_offsets:
            return self.n_configs + self.chance_offsets[node] + np.asarray(lam)
        return self.config(node, lam)

    def level_of(self, lam: np.ndarray, k: int) -> np.ndarray:
        return (lam // self.strides[k]) % self.level_counts[k]

    layout = "dense"

    def config_of_factors(self, node, levels, difficulty, served, strict: bool = False
                          ) -> np.ndarray:
        """The configuration of each (node, levels, difficulty, served); a difficulty or
        served flag the node does not keep is ignored, or with `strict` gives -1 (as does
        a level out of range)."""
        node = np.asarray(node, np.int64)
        levels = np.asarray(levels, np.int64).reshape(len(node), len(self.level_counts))
        difficulty, served = np.asarray(difficulty, np.int64), np.asarray(served, np.int64)
        d = np.where(self.difficulties[node] > 1, difficulty, 0)
        flag = np.where(self.visit_flags[node] > 1, served, 0)
        config = self.config(node, self._lam(levels, len(node)), d, flag).astype(np.int64)
        if not strict:
            return config
        ok = (((levels >= 0) & (levels < self.level_counts)).all(axis=1)
              & (difficulty >= 0) & (difficulty < self.difficulties[node])
              & (served >= 0) & (served < self.visit_flags[node]))
        return np.where(ok, config, -1)

    def _lam(self, levels: np.ndarray, n: int) -> np.ndarray:
        if not len(self.strides):
            return np.zeros(n, np.int64)
        return np.asarray(levels, np.int64).reshape(n, len(self.strides)) @ self.strides

    # ---- the protocol ------------------------------------------------------------------------
    @cached_property
    def actions(self) -> ActionTable:
        return free_navigation_actions(self.mission, self.variant)

    def factors(self) -> dict[str, np.ndarray]:
        """Per configuration: node, difficulty (-1 where none is observed), levels (C × K),
        served (single service: already served on this visit)."""
        nodes = np.repeat(np.arange(len(self.difficulties)),
                          self.difficulties * self.visit_flags * self.n_levels)
        flags = self.visit_flags[nodes]
        local = (np.arange(self.n_configs) - self.offsets[nodes])
        served = local % flags
        local = local // flags
        per_node = self.difficulties[nodes]
        lam = local // per_node
        observed = np.isin(nodes, list(self.chance_offsets))
        difficulty = np.where(observed, local % per_node, -1)
        levels = np.stack([self.level_of(lam, k) for k in range(len(self.level_counts))],
                          axis=1).astype(np.int8) if len(self.level_counts) else \
            np.zeros((self.n_configs, 0), np.int8)
        return {"node": nodes.astype(np.int32), "difficulty": difficulty.astype(np.int8),
                "levels": levels, "served": served.astype(np.int8)}

    # ---- the builder -------------------------------------------------------------------------
    def chance_matrix(self) -> Matrix:
        rows, cols, vals = [], [], []
        lam = np.arange(self.n_levels)
        for node, first in self.chance_offsets.items():
            k = self.mission.task_at(node)
            assert k is not None  # chance nodes belong to task nodes
            task = self.mission.tasks[k]
            for d, p in enumerate(task.difficulty):
                if p > 0:
                    rows.append(first + lam)
                    cols.append(self.config(node, lam, d))
                    vals.append(np.full(self.n_levels, p))
        return draw_matrix(rows, cols, vals, self.n_chance, self.n_configs)

    def build(self, horizon_steps: int) -> TimedMDP:
        out = EntryCollector(self.mission.reward_structures, self.actions)
        all_levels = np.arange(self.n_levels)
        for node in range(len(self.mission.nodes)):
            first, last = self.offsets[node], self.offsets[node + 1]
            out.add(np.arange(first, last), STOP_SLOT, STOP, [0], [1.0], [self.end_column])
        self._add_services(out, all_levels)
        self._add_moves(out, all_levels, 1 + highest_level(self.mission))
        initial = int(self.arrival(self.mission.start, 0))
        return out.assemble(horizon_steps, self.n_configs, self.n_chance,
                            self.chance_matrix(), initial, self.factors())

    def _add_services(self, out: EntryCollector, all_levels) -> None:
        """Serve choices in slots 1..L_max."""
        mission, variant = self.mission, self.variant
        for action in self.actions.actions:
            if action.kind is not ChoiceKind.SERVE:
                continue
            k, low, high = action.task, action.low, action.high
            task = mission.tasks[k]
            lam = all_levels[self.level_of(all_levels, k) == low]
            rewards = level_rewards(mission, task.service, low, high)
            raised = lam + (high - low) * self.strides[k]
            for d in range(self.difficulties[task.node]):
                steps, probs = service_steps(mission, task, low, high,
                                             d if variant.observes_difficulty else None)
                if variant.redraws:
                    target = self.arrival(task.node, raised)
                else:  # static (or none): the difficulty stays; single: served now
                    target = self.config(task.node, raised, d, served=int(variant.single))
                out.add(self.config(task.node, lam, d), high - low if variant.single else 1,
                        action, steps, probs,
                        np.broadcast_to(target[:, None], (len(lam), len(steps))), rewards)

    def _add_moves(self, out: EntryCollector, all_levels, first_slot: int) -> None:
        mission = self.mission
        slots: dict[int, int] = {}
        for e, edge in enumerate(mission.edges):
            slot = first_slot + slots.get(edge.source, 0)
            slots[edge.source] = slots.get(edge.source, 0) + 1
            steps, probs = mission.in_steps.edges[e]
            target = self.arrival(edge.target, all_levels)
            for d in range(self.difficulties[edge.source]):
                for served in range(self.visit_flags[edge.source]):
                    out.add(self.config(edge.source, all_levels, d, served), slot,
                            Action(ChoiceKind.MOVE, edge=e), steps, probs,
                            np.broadcast_to(target[:, None], (self.n_levels, len(steps))))


def estimate_bytes(mission: m.Mission, variant: Variant, horizon_steps: int) -> int:
    """Peak bytes of building and solving FN `variant` (an upper-side estimate)."""
    # Python integers: from 32 locations of 4 levels on, the product overflows int64.
    n_levels = math.prod(top_level(mission, t) + 1 for t in mission.tasks)
    if n_levels > 2**40:  # more level combinations than any machine holds
        return min(n_levels, 2**62) * len(mission.nodes) * BYTES_PER_VALUE
    space = FreeNavigationSpace.of(mission, variant)
    per_node = space.n_levels * space.difficulties * space.visit_flags
    out_degree = np.zeros(len(mission.nodes))
    for edge in mission.edges:
        out_degree[edge.source] += len(edge.travel.seconds)
    durations = [d for s in mission.services.values() for dists in s.durations.values()
                 for d in dists]
    service_support = max((len(d.seconds) for d in durations), default=1)
    serves = max(highest_level(mission), 1) if variant.single else 1
    entries = float(np.sum(per_node * (1 + out_degree + serves * service_support)))
    depth = int(mission.in_steps.longest) + 2
    window = max(4 * depth, 256) * (space.n_configs + space.n_chance + 1) * BYTES_PER_VALUE
    policy = (horizon_steps + 1) * space.n_configs  # int8 choices, when kept
    return int(entries * BYTES_PER_ENTRY + window + policy)
