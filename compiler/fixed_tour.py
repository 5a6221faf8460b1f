"""Fixed-navigation (TSP) state spaces: the robot follows the mission's tour (`tour.py`) and
only the current stop's level is part of the state (mission model §4, navigation TSP).

Configuration = (position i in the tour, level l of stop i, difficulty d). Stop 0 is the start
node: it carries the start node's task if there is one, and otherwise no task (its only
choices are next and stop). Configurations are numbered stop by stop: stop i owns
(L_i + 1)·D_i consecutive indices, L_i being its service's top level (0 without a task) and
D_i the number of difficulties observed there (1 without a task, or when difficulty is not
modelled). Index = offset[i] + l·D_i + d.

Chance nodes draw the difficulty: on arrival at stop i (level 0) in the AD and ST models,
and in the I-AD model also after every service step at stop i (one per level reached). The
ND models have none.

Choices, in slot order (ties in the policy go to the first optimal choice):
- slot 0, `stop`: the mission ends now;
- incremental service (I): slot 1, `serve <node> l->l+1` while l < L_i;
  single service (S): slots 1..L_i, `serve <node> 0->l'` for every l' > 0, from level 0
  only. Every stop is visited once and arrives at level 0, so a level above 0 means this
  visit has served: the level itself is the served-on-this-visit flag of the FN models.
  S-AD is S-ST (no step after which to re-draw), as in `build.normalise`;
- slot 1 + L_max (L_max over the mission's services), `next <node>-><node>`: the leg to
  stop i+1 along its shortest path, one action whose duration is the leg's step
  distribution; the robot arrives with level 0 and draws a fresh difficulty. At the last
  stop, `next <node>->end` ends the mission: it is written exactly like stop (delay 0 to
  the end column), so it never changes a value, but the flat MDP (and its PRISM export)
  keeps it as a separate choice.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from uvcheck.engine.timed import TimedMDP

from . import model as m
from .entries import EntryCollector
from .free_navigation import level_rewards, service_steps
from .tour import Tour, plan_tour
from .variants import DifficultyMode, ServiceMode, Variant

STOP_SLOT = 0


def redraws(variant: Variant) -> bool:
    """Whether the difficulty is re-drawn after a service step (I-AD only)."""
    return (variant.difficulty is DifficultyMode.ADAPTIVE
            and variant.service is ServiceMode.INCREMENTAL)


def serve_targets(layout: "FixedTourLayout", i: int):
    """(low, high) of every serve choice at stop i: l→l+1 for incremental service, 0→l' for
    single service (see the module docstring)."""
    top = int(layout.level_counts[i]) - 1
    if layout.variant.service is ServiceMode.SINGLE:
        return [(0, high) for high in range(1, top + 1)]
    return [(low, low + 1) for low in range(top)]


@dataclass(frozen=True, eq=False)
class FixedTourLayout:
    mission: m.Mission
    variant: Variant
    tour: Tour
    tasks: tuple[int | None, ...]  # task index of each stop (None: the start without a task)
    level_counts: np.ndarray  # L_i + 1 per stop
    difficulties: np.ndarray  # D_i per stop
    offsets: np.ndarray  # first configuration of each stop (plus the total at the end)
    chance_offsets: np.ndarray  # first chance node of each stop (-1 where none)
    n_chance: int

    @classmethod
    def of(cls, mission: m.Mission, variant: Variant, tour: Tour | None = None
           ) -> "FixedTourLayout":
        tour = tour or plan_tour(mission)
        tasks = tuple(mission.task_at(node) for node in tour.stops)
        counts = np.array([1 if k is None else
                           mission.services[mission.tasks[k].service].max_level + 1
                           for k in tasks], dtype=np.int64)
        observed = variant.difficulty is not DifficultyMode.NONE
        difficulties = np.array([len(mission.difficulty_names) if observed and k is not None
                                 else 1 for k in tasks], dtype=np.int64)
        offsets = np.concatenate([[0], np.cumsum(counts * difficulties)]).astype(np.int64)
        # chance nodes per stop: I-AD one per level (arrival at 0, then after each step),
        # otherwise one (arrival)
        chance_counts = np.zeros(len(tasks), dtype=np.int64)
        if observed:
            per_stop = counts if redraws(variant) else 1
            chance_counts = np.where([k is not None for k in tasks], per_stop, 0)
        firsts = np.concatenate([[0], np.cumsum(chance_counts)[:-1]])
        chance_offsets = np.where(chance_counts > 0, firsts, -1).astype(np.int64)
        return cls(mission, variant, tour, tasks, counts, difficulties, offsets, chance_offsets,
                   int(chance_counts.sum()))

    @property
    def n_stops(self) -> int:
        return len(self.tasks)

    @property
    def n_configs(self) -> int:
        return int(self.offsets[-1])

    @property
    def end_column(self) -> int:
        return self.n_configs + self.n_chance

    def node(self, i: int) -> int:
        return self.tour.stops[i]

    def config(self, i: int, level, difficulty=0):
        return self.offsets[i] + np.asarray(level) * self.difficulties[i] + difficulty

    def arrival(self, i: int, level):
        """The column reached at stop i with `level` when the difficulty is (re)drawn: a
        chance node, or the configuration itself where no difficulty is observed."""
        if self.chance_offsets[i] >= 0:
            return self.n_configs + self.chance_offsets[i] + np.asarray(level)
        return self.config(i, level)

    def factors(self) -> dict[str, np.ndarray]:
        """Per configuration: node, difficulty (-1 where none is observed), stop (position in
        the tour) and level (of the current stop). Other locations' levels are not in the
        state; see `tour_location_levels`."""
        sizes = self.level_counts * self.difficulties
        stop = np.repeat(np.arange(self.n_stops), sizes)
        local = np.arange(self.n_configs) - self.offsets[stop]
        per_level = self.difficulties[stop]
        observed = (self.chance_offsets >= 0)[stop]
        nodes = np.asarray(self.tour.stops, dtype=np.int64)[stop]
        return {"node": nodes.astype(np.int32),
                "difficulty": np.where(observed, local % per_level, -1).astype(np.int8),
                "stop": stop.astype(np.int32),
                "level": (local // per_level).astype(np.int8)}

    def chance_matrix(self) -> sp.csr_matrix:
        rows, cols, vals = [], [], []
        adaptive = redraws(self.variant)
        for i, k in enumerate(self.tasks):
            if self.chance_offsets[i] < 0:
                continue
            levels = np.arange(self.level_counts[i] if adaptive else 1)
            for d, p in enumerate(self.mission.tasks[k].difficulty):
                if p > 0:
                    rows.append(self.chance_offsets[i] + levels)
                    cols.append(self.config(i, levels, d))
                    vals.append(np.full(len(levels), p))
        if not rows:
            return sp.csr_matrix((0, self.n_configs))
        return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows),
                                                     np.concatenate(cols))),
                             shape=(self.n_chance, self.n_configs))


def tour_location_levels(layout: FixedTourLayout):
    """The `location_levels` callable of `labels.config_mask` for a TSP layout.

    A TSP state keeps only the current stop's level: a location already left has a level
    the state has forgotten. So no location's level column is known, and a label over
    levels raises ModelError (labels over `at`, `difficulty`, `time` and "end" work)."""
    def location_levels(location: int):
        return None
    return location_levels


def build_fixed_tour(mission: m.Mission, variant: Variant, horizon_steps: int,
                     tour: Tour | None = None) -> TimedMDP:
    """The time-layered MDP of a TSP variant (see the module docstring)."""
    layout = FixedTourLayout.of(mission, variant, tour)
    out = EntryCollector(mission.reward_structures)
    end = layout.end_column
    out.add(np.arange(layout.n_configs), STOP_SLOT, out.action("stop"), [0], [1.0], [end])
    next_slot = _add_services(out, layout)
    _add_next(out, layout, next_slot)
    initial = int(layout.arrival(0, 0))
    return out.assemble(horizon_steps, layout.n_configs, layout.n_chance,
                        layout.chance_matrix(), initial, layout.factors())


def _add_services(out: EntryCollector, layout: FixedTourLayout) -> int:
    """Serve choices in slots 1..L_max (the service branch: `serve_targets`); returns the
    slot of `next`."""
    mission, variant = layout.mission, layout.variant
    observed = variant.difficulty is not DifficultyMode.NONE
    single = variant.service is ServiceMode.SINGLE
    for i, k in enumerate(layout.tasks):
        if k is None:
            continue
        task = mission.tasks[k]
        name = mission.nodes[task.node].name
        for low, high in serve_targets(layout, i):
            rewards = level_rewards(mission, task.service, low, high)
            action = out.action(f"serve {name} {low}->{high}")
            slot = high if single else 1
            for d in range(int(layout.difficulties[i])):
                steps, probs = service_steps(mission, task, low, high, d if observed else None)
                if redraws(variant):
                    target = layout.arrival(i, high)
                else:
                    target = layout.config(i, high, d)
                out.add([layout.config(i, low, d)], slot, action, steps, probs,
                        np.full(len(steps), target), rewards)
    return 1 + max((s.max_level for s in mission.services.values()), default=0)


def _add_next(out: EntryCollector, layout: FixedTourLayout, slot: int) -> None:
    mission = layout.mission
    for i in range(layout.n_stops):
        here = np.arange(layout.offsets[i], layout.offsets[i + 1])
        name = mission.nodes[layout.node(i)].name
        if i + 1 == layout.n_stops:
            out.add(here, slot, out.action(f"next {name}->end"), [0], [1.0],
                    [layout.end_column])
            continue
        leg = layout.tour.legs[i]
        action = out.action(f"next {name}->{mission.nodes[layout.node(i + 1)].name}")
        out.add(here, slot, action, leg.steps, leg.probs,
                np.full(len(leg.steps), layout.arrival(i + 1, 0)))
