"""Free-navigation state spaces: the robot may take any edge, and every task location's level
is part of the state. Configuration = (node n, levels ℓ of all locations, difficulty d).

Configurations are numbered node by node: node n owns Λ·D_n·S_n consecutive indices, where
Λ = Π_k (L_k + 1) is the number of level combinations, D_n the number of difficulties
observable at n (1 at a node without a task, or when difficulty is not modelled) and S_n = 2
for single service at a task node (a flag: served on this visit, after which only moves and
stop remain) else 1. Index = offset[n] + (λ·D_n + d)·S_n + served, λ = Σ_k ℓ_k · stride_k.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from uvcheck.engine.timed import TimedMDP

from . import model as m
from .entries import EntryCollector
from .variants import DifficultyMode, ServiceMode, Variant

STOP_SLOT = 0


@dataclass(frozen=True)
class FreeNavigationLayout:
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
    def of(cls, mission: m.Mission, variant: Variant) -> "FreeNavigationLayout":
        counts = np.array([mission.services[t.service].max_level + 1 for t in mission.tasks],
                          dtype=np.int64)
        strides = np.concatenate([[1], np.cumprod(counts)[:-1]]).astype(np.int64)
        n_levels = int(np.prod(counts)) if len(counts) else 1
        observed = variant.difficulty is not DifficultyMode.NONE
        task_nodes = {t.node for t in mission.tasks}
        difficulties = np.array([len(mission.difficulty_names) if observed and n in task_nodes
                                 else 1 for n in range(len(mission.nodes))], dtype=np.int64)
        single = variant.service is ServiceMode.SINGLE
        visit_flags = np.array([2 if single and n in task_nodes else 1
                                for n in range(len(mission.nodes))], dtype=np.int64)
        offsets = np.concatenate([[0], np.cumsum(difficulties * visit_flags * n_levels)]
                                 ).astype(np.int64)
        chance_offsets = {}
        if observed:
            for k, node in enumerate(sorted(task_nodes)):
                chance_offsets[node] = k * n_levels
        return cls(mission, variant, counts, strides, n_levels, difficulties, visit_flags,
                   offsets, chance_offsets)

    @property
    def n_configs(self) -> int:
        return int(self.offsets[-1])

    @property
    def n_chance(self) -> int:
        return len(self.chance_offsets) * self.n_levels

    @property
    def end_column(self) -> int:
        return self.n_configs + self.n_chance

    def config(self, node: int, lam, difficulty=0, served=0):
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

    def chance_matrix(self) -> sp.csr_matrix:
        rows, cols, vals = [], [], []
        lam = np.arange(self.n_levels)
        for node, first in self.chance_offsets.items():
            task = self.mission.tasks[self.mission.task_at(node)]
            for d, p in enumerate(task.difficulty):
                if p > 0:
                    rows.append(first + lam)
                    cols.append(self.config(node, lam, d))
                    vals.append(np.full(self.n_levels, p))
        if not rows:
            return sp.csr_matrix((0, self.n_configs))
        return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows),
                                                     np.concatenate(cols))),
                             shape=(self.n_chance, self.n_configs))


def service_steps(mission: m.Mission, task: m.Task, low: int, high: int, difficulty: int | None):
    """(steps, probs) of serving `task` from level low to high; difficulty None = marginalised
    over the location's difficulty distribution (the ND models)."""
    service = mission.services[task.service]
    if difficulty is not None:
        return service.duration(low, high, difficulty).steps(mission.time_step)
    steps, probs = [], []
    for d, weight in enumerate(task.difficulty):
        if weight > 0:
            s, p = service.duration(low, high, d).steps(mission.time_step)
            steps.append(s)
            probs.append(p * weight)
    unique, inverse = np.unique(np.concatenate(steps), return_inverse=True)
    merged = np.zeros(len(unique))
    np.add.at(merged, inverse, np.concatenate(probs))
    return unique, merged


def level_rewards(mission: m.Mission, service: str, low: int, high: int) -> dict[str, float]:
    """Reward per structure for raising a location of `service` from level low to high."""
    return {name: sum(table.get((service, level), 0.0) for level in range(low + 1, high + 1))
            for name, table in mission.reward_structures.items()}


def build_free_navigation(mission: m.Mission, variant: Variant, horizon_steps: int) -> TimedMDP:
    layout = FreeNavigationLayout.of(mission, variant)
    out = EntryCollector(mission.reward_structures)
    all_levels = np.arange(layout.n_levels)
    end = layout.end_column
    stop = out.action("stop")
    for node in range(len(mission.nodes)):
        first, last = layout.offsets[node], layout.offsets[node + 1]
        out.add(np.arange(first, last), STOP_SLOT, stop, [0], [1.0], [end])
    slot_after_service = _add_services(out, layout, all_levels)
    _add_moves(out, layout, all_levels, slot_after_service)
    start = mission.start
    initial = int(layout.arrival(start, 0))
    return out.assemble(horizon_steps, layout.n_configs, layout.n_chance,
                        layout.chance_matrix(), initial, layout.factors())


def _add_services(out: EntryCollector, layout: FreeNavigationLayout, all_levels) -> int:
    """Serve choices in slots 1..L_max; returns the first free slot for moves."""
    mission, variant = layout.mission, layout.variant
    single = variant.service is ServiceMode.SINGLE
    observed = variant.difficulty is not DifficultyMode.NONE
    for k, task in enumerate(mission.tasks):
        node, service = task.node, mission.services[task.service]
        name = mission.nodes[node].name
        level = layout.level_of(all_levels, k)
        for low in range(service.max_level):
            lam = all_levels[level == low]
            highs = range(low + 1, service.max_level + 1) if single else (low + 1,)
            for high in highs:
                action = out.action(f"serve {name} {low}->{high}")
                rewards = level_rewards(mission, task.service, low, high)
                raised = lam + (high - low) * layout.strides[k]
                for d in range(layout.difficulties[node]):
                    steps, probs = service_steps(mission, task, low, high, d if observed else None)
                    if variant.difficulty is DifficultyMode.ADAPTIVE and not single:
                        target = layout.arrival(node, raised)
                    else:  # static (or none): the difficulty stays; single: served now
                        target = layout.config(node, raised, d, served=int(single))
                    out.add(layout.config(node, lam, d), high - low if single else 1, action,
                            steps, probs,
                            np.broadcast_to(target[:, None], (len(lam), len(steps))), rewards)
    return 1 + max((s.max_level for s in mission.services.values()), default=0)


def _add_moves(out: EntryCollector, layout: FreeNavigationLayout, all_levels, first_slot):
    mission = layout.mission
    slots: dict[int, int] = {}
    for edge in mission.edges:
        slot = first_slot + slots.get(edge.source, 0)
        slots[edge.source] = slots.get(edge.source, 0) + 1
        steps, probs = edge.travel.steps(mission.time_step)
        action = out.action(f"move {mission.nodes[edge.source].name}->"
                            f"{mission.nodes[edge.target].name}")
        target = layout.arrival(edge.target, all_levels)
        for d in range(layout.difficulties[edge.source]):
            for served in range(layout.visit_flags[edge.source]):
                out.add(layout.config(edge.source, all_levels, d, served), slot, action, steps,
                        probs, np.broadcast_to(target[:, None], (layout.n_levels, len(steps))))
