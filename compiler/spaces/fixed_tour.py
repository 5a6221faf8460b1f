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
  S-AD is S-ST (no step after which to re-draw), as in `Variant.normalised`;
- slot 1 + L_max (L_max over the mission's services), `next <node>-><node>`: the leg to
  stop i+1 along its shortest path, one action whose duration is the leg's step
  distribution; the robot arrives with level 0 and draws a fresh difficulty. At the last
  stop, `next <node>->end` ends the mission: it is written exactly like stop (delay 0 to
  the end column), so it never changes a value, but the flat MDP (and its PRISM export)
  keeps it as a separate choice.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from uvcheck.engine.timed import TimedMDP

from .. import model as m
from ..tour import Tour, plan_tour
from ..variants import Variant
from . import base
from .base import STOP, Action, ActionTable, ChoiceKind
from .entries import EntryCollector

if TYPE_CHECKING:
    from uvcheck.engine.csr import Matrix

STOP_SLOT = 0
BYTES_PER_VALUE = 8


@dataclass(frozen=True, eq=False)
class FixedTourSpace:
    """The TSP state space of a mission for one variant and tour (see the module docstring)."""

    mission: m.Mission
    variant: Variant
    tour: Tour
    tasks: tuple[int | None, ...]  # task index of each stop (None: the start without a task)
    level_counts: np.ndarray  # L_i + 1 per stop
    difficulties: np.ndarray  # D_i per stop
    offsets: np.ndarray  # first configuration of each stop (plus the total at the end)
    chance_offsets: np.ndarray  # first chance node of each stop (-1 where none)
    n_chance: int
    layout = "dense"  # every (stop, level, difficulty): the tour keeps the space small

    @classmethod
    def of(cls, mission: m.Mission, variant: Variant, tour: Tour | None = None
           ) -> "FixedTourSpace":
        tour = tour or plan_tour(mission)
        tasks = tuple(mission.task_at(node) for node in tour.stops)
        counts = np.array([1 if k is None else base.top_level(mission, mission.tasks[k]) + 1
                           for k in tasks], dtype=np.int64)
        observed = base.difficulty_count(mission, variant)
        difficulties = np.array([observed if k is not None else 1 for k in tasks],
                                dtype=np.int64)
        offsets = np.concatenate([[0], np.cumsum(counts * difficulties)]).astype(np.int64)
        # chance nodes per stop: I-AD one per level (arrival at 0, then after each step),
        # otherwise one (arrival)
        chance_counts = np.zeros(len(tasks), dtype=np.int64)
        if variant.observes_difficulty:
            per_stop = counts if variant.redraws else 1
            chance_counts = np.where([k is not None for k in tasks], per_stop, 0)
        firsts = np.concatenate([[0], np.cumsum(chance_counts)[:-1]])
        chance_offsets = np.where(chance_counts > 0, firsts, -1).astype(np.int64)
        return cls(mission, variant, tour, tasks, counts, difficulties, offsets, chance_offsets,
                   int(chance_counts.sum()))

    # ---- numbering ---------------------------------------------------------------------------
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

    def config(self, i, level, difficulty=0):
        return self.offsets[i] + np.asarray(level) * self.difficulties[i] + difficulty

    def arrival(self, i: int, level):
        """The column reached at stop i with `level` when the difficulty is (re)drawn: a
        chance node, or the configuration itself where no difficulty is observed."""
        if self.chance_offsets[i] >= 0:
            return self.n_configs + self.chance_offsets[i] + np.asarray(level)
        return self.config(i, level)

    def serve_pairs(self, i: int) -> list[tuple[int, int]]:
        """(low, high) of every serve choice at stop i: l→l+1 for incremental service, 0→l'
        for single service (a stop is visited once, see the module docstring)."""
        pairs = self.variant.serve_pairs(int(self.level_counts[i]) - 1)
        return [(low, high) for low, high in pairs if low == 0 or not self.variant.single]

    @cached_property
    def stop_of_node(self) -> np.ndarray:
        """The tour position of each node, -1 for nodes off the tour."""
        out = np.full(len(self.mission.nodes), -1, dtype=np.int64)
        out[list(self.tour.stops)] = np.arange(self.n_stops)
        return out

    # ---- the protocol ------------------------------------------------------------------------
    @cached_property
    def actions(self) -> ActionTable:
        """stop, then the service actions stop by stop, then one next per stop."""
        serves = [Action(ChoiceKind.SERVE, task=k, low=low, high=high)
                  for i, k in enumerate(self.tasks) if k is not None
                  for low, high in self.serve_pairs(i)]
        nexts = [Action(ChoiceKind.NEXT, leg=i if i + 1 < self.n_stops else -1)
                 for i in range(self.n_stops)]
        return ActionTable.of([STOP, *serves, *nexts], self.mission, self.tour)

    def factors(self) -> dict[str, np.ndarray]:
        """Per configuration: node, difficulty (-1 where none is observed), stop (position in
        the tour) and level (of the current stop). Other locations' levels are not in the
        state (`location_levels`)."""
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

    def location_levels(self, factors, location: int) -> None:
        """A TSP state keeps only the current stop's level: a location already left has a
        level the state has forgotten, so no location's level is known (labels over levels
        then raise ModelError; labels over `at`, `difficulty`, `time` and "end" work)."""
        return None

    def configs_of(self, state: dict[str, np.ndarray]) -> np.ndarray:
        stop = self.stop_of_node[np.asarray(state["node"], np.int64)]
        here = np.maximum(stop, 0)
        d = np.where(self.difficulties[here] > 1, state["difficulty"], 0)
        return np.where(stop >= 0, self.config(here, state["level"], d), -1).astype(np.int64)

    def with_difficulty(self, factors, difficulty: int) -> np.ndarray:
        stop, level = factors["stop"].astype(np.int64), factors["level"].astype(np.int64)
        return np.where(difficulty < self.difficulties[stop],
                        self.config(stop, level, difficulty), -1)

    def describe(self) -> str:
        words = [f"position in the tour of {self.n_stops} stops", "level of the current stop"]
        if self.variant.observes_difficulty:
            words.append("difficulty")
        return ", ".join(words + ["time"])

    # ---- policy files ------------------------------------------------------------------------
    def policy_columns(self) -> list[str]:
        return ["stop", "node", "level", "difficulty"]

    def policy_values(self, factors, configs) -> list[list]:
        names = [n.name for n in self.mission.nodes]
        return [factors["stop"][configs].tolist(), [names[n] for n in factors["node"][configs]],
                factors["level"][configs].tolist(),
                base.difficulty_names_of(self.mission, factors["difficulty"][configs])]

    def configs_from_policy(self, column, rows) -> tuple[np.ndarray, np.ndarray]:
        nodes = {n.name: i for i, n in enumerate(self.mission.nodes)}
        node = np.array([nodes[column("node", r)] for r in rows], np.int64)
        diff = base.difficulties_from_policy(self.mission, column, rows)
        stop = np.array([int(column("stop", r)) for r in rows], np.int64)
        level = np.array([int(column("level", r)) for r in rows], np.int64)
        if ((stop < 0) | (stop >= self.n_stops)).any() or (
                np.asarray(self.tour.stops)[np.clip(stop, 0, self.n_stops - 1)] != node).any():
            raise ValueError("a stop does not match its node")
        ok = (level >= 0) & (level < self.level_counts[stop]) & (diff < self.difficulties[stop])
        return self.config(stop, level, diff), ok

    # ---- export ---------------------------------------------------------------------
    def export_prism(self, horizon_steps: int, properties) -> tuple[str, str]:
        from .prism_fixed_tour import FixedTourExport
        return FixedTourExport(self, horizon_steps).document(properties)

    # ---- the builder -------------------------------------------------------------------------
    def chance_matrix(self) -> Matrix:
        rows, cols, vals = [], [], []
        for i, k in enumerate(self.tasks):
            if self.chance_offsets[i] < 0:
                continue
            assert k is not None  # only the stops with a task have chance nodes
            levels = np.arange(self.level_counts[i] if self.variant.redraws else 1)
            for d, p in enumerate(self.mission.tasks[k].difficulty):
                if p > 0:
                    rows.append(self.chance_offsets[i] + levels)
                    cols.append(self.config(i, levels, d))
                    vals.append(np.full(len(levels), p))
        return base.draw_matrix(rows, cols, vals, self.n_chance, self.n_configs)

    def build(self, horizon_steps: int) -> TimedMDP:
        """The time-layered MDP of this TSP space (see the module docstring)."""
        out = EntryCollector(self.mission.reward_structures, self.actions)
        out.add(np.arange(self.n_configs), STOP_SLOT, STOP, [0], [1.0], [self.end_column])
        self._add_services(out)
        self._add_next(out, 1 + base.highest_level(self.mission))
        initial = int(self.arrival(0, 0))
        return out.assemble(horizon_steps, self.n_configs, self.n_chance,
                            self.chance_matrix(), initial, self.factors())

    def _add_services(self, out: EntryCollector) -> None:
        """Serve choices in slots 1..L_max (`serve_pairs`)."""
        mission, variant = self.mission, self.variant
        for i, k in enumerate(self.tasks):
            if k is None:
                continue
            task = mission.tasks[k]
            for low, high in self.serve_pairs(i):
                rewards = base.level_rewards(mission, task.service, low, high)
                action = Action(ChoiceKind.SERVE, task=k, low=low, high=high)
                slot = high if variant.single else 1
                for d in range(int(self.difficulties[i])):
                    steps, probs = base.service_steps(mission, task, low, high,
                                                 d if variant.observes_difficulty else None)
                    target = (self.arrival(i, high) if variant.redraws
                              else self.config(i, high, d))
                    out.add([self.config(i, low, d)], slot, action, steps, probs,
                            np.full(len(steps), target), rewards)

    def _add_next(self, out: EntryCollector, slot: int) -> None:
        for i in range(self.n_stops):
            here = np.arange(self.offsets[i], self.offsets[i + 1])
            if i + 1 == self.n_stops:
                out.add(here, slot, Action(ChoiceKind.NEXT, leg=-1), [0], [1.0],
                        [self.end_column])
                continue
            leg = self.tour.legs[i]
            out.add(here, slot, Action(ChoiceKind.NEXT, leg=i), leg.steps, leg.probs,
                    np.full(len(leg.steps), self.arrival(i + 1, 0)))


def estimate_bytes(mission: m.Mission, variant: Variant, horizon_steps: int) -> int:
    """Peak bytes of building and solving a TSP variant (an upper-side estimate)."""
    stops = len(mission.tasks) + 1
    top = max(base.highest_level(mission), 1) + 1
    configs = stops * top * max(len(mission.difficulty_names), 1) * 2
    # planning the tour: a shortest-path tree per stop over every node, the stops' costs
    tour = stops * (len(mission.nodes) * 4 + stops * 8)
    return configs * 64 * 20 + configs * BYTES_PER_VALUE * (horizon_steps + 1) // 8 + tour
