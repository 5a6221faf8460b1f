"""Free navigation over the configurations a time bound reaches (the reachable layout).

The same planning model as `free_navigation.py` restricted to what the horizon reaches:
the same actions, the same choice slots (so ties in policies break alike), the same factors;
only the numbering differs (`reachable.ReachableLayout`, in order of earliest arrival). An
outcome whose target is not reachable within the horizon can only happen past it, where
every outcome ends the mission: it points at the end column.
"""
from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from uvcheck.engine.csr import coded
from uvcheck.engine.layers import prefix_layers_for, sweeps_by_prefixes
from uvcheck.engine.timed import TimedMDP

from .. import model as m
from ..variants import SIMPLER, SUPPORTED, Variant
from .base import STOP, Action, ActionTable, ChoiceKind, highest_level, level_rewards
from .entries import EntryCollector
from .free_navigation import STOP_SLOT, FreeNavigationStates, free_navigation_actions
from .reachable import Distributions, ReachableLayout, SolveNeeds, explore

AUTO_DENSE_SHARE = 0.95  # measured: below it the reachable layout is faster (uv_tiny, 10 min)


@dataclass(frozen=True, eq=False)
class ReachableFreeNavigationSpace(FreeNavigationStates):
    """An FN state space numbered over its reachable configurations (see the module
    docstring); it is made for one horizon."""

    mission: m.Mission
    variant: Variant
    reached: ReachableLayout
    layout = "reachable"

    @property
    def n_configs(self) -> int:
        return self.reached.n_configs

    @cached_property
    def actions(self) -> ActionTable:
        return free_navigation_actions(self.mission, self.variant)

    def factors(self) -> Mapping[str, np.ndarray]:
        return self.reached.factors()

    def config_of_factors(self, node, levels, difficulty, served, strict: bool = False
                          ) -> np.ndarray:
        """The configuration of each (node, levels, difficulty, served), -1 where the
        horizon does not reach it; a difficulty or served flag the node does not keep is
        ignored, or with `strict` gives -1."""
        dists = self.reached.dists
        node = np.asarray(node, np.int64)
        difficulty, served = np.asarray(difficulty, np.int64), np.asarray(served, np.int64)
        keeps_served = dists.single & (dists.node_task[node] >= 0)
        config = self.reached.lookup(node, levels, np.where(dists.draws[node], difficulty, 0),
                                     np.where(keeps_served, served, 0))
        if not strict:
            return config
        ok = (np.where(dists.draws[node], difficulty < dists.n_difficulties, difficulty == 0)
              & (difficulty >= 0) & ((served == 0) | keeps_served & (served == 1)))
        return np.where(ok, config, -1)

    def build(self, horizon_steps: int) -> TimedMDP:
        if horizon_steps != self.reached.horizon_steps:
            raise ValueError("a reachable space is built for the horizon it explored")
        return build_reachable(self.reached, self.actions)


def reachable_space(mission: m.Mission, variant: Variant, horizon_steps: int, budget: int,
                    auto: bool, needs: SolveNeeds | None = None
                    ) -> ReachableFreeNavigationSpace | None:
    """The reachable space of FN `variant`; with `auto`, None where nearly every dense
    configuration is reachable (the dense layout is then faster). BudgetError as soon as the
    exploration passes `budget` (counting what the runs after it ask, `needs`)."""
    give_up = int(AUTO_DENSE_SHARE * dense_configs(mission, variant)) if auto else None
    reached = explore(mission, variant, horizon_steps, budget, give_up,
                      lambda fits: _way_out(mission, variant, horizon_steps, budget, fits),
                      needs)
    return None if reached is None else ReachableFreeNavigationSpace(mission, variant, reached)


def build_reachable(layout: ReachableLayout, actions: ActionTable) -> TimedMDP:
    out = _collect_choices(layout, actions)
    # The lookup's sorted keys and the configurations' headers are done with: dropped
    # before the assembly, the build's peak (ring of 40 shelves: 64 bytes per configuration).
    chance, initial = layout.chance_matrix(), _initial_column(layout)
    layout.forget_index()
    # Swept a piece of rows at a time (prefix layers), the probabilities are kept as a code
    # per entry into a table of the few distinct ones (ring of 40 shelves: 8 bytes an
    # entry, 64 a configuration, to one), decoded by pieces to the same float64 values; the
    # assembly keeps the codes it writes (never all the entries in float64 where no choice
    # repeats a column: ring of 20 shelves, 63 bytes a configuration at the build's peak).
    width, steps = layout.n_configs + layout.n_chance + 1, layout.horizon_steps
    mdp = out.assemble(steps, layout.n_configs, layout.n_chance, chance, initial,
                       layout.factors(), lambda delay: prefix_layers_for(width, steps, delay))
    mdp = dataclasses.replace(mdp, earliest=layout.earliest,
                              chance_earliest=layout.chance_earliest)
    if not sweeps_by_prefixes(mdp):
        return mdp
    return dataclasses.replace(mdp, outcomes=coded(mdp.outcomes))  # (if not coded yet)


def _collect_choices(layout: ReachableLayout, actions: ActionTable) -> EntryCollector:
    """Every configuration's choices, block by block (their targets looked up)."""
    mission, dists = layout.mission, layout.dists
    out = EntryCollector(mission.reward_structures, actions)
    node, code, served = (x.astype(np.int32) for x in layout.codec.header(layout.keys))
    by_node = np.argsort(node, kind="stable").astype(np.int32)
    bounds = np.searchsorted(node[by_node], np.arange(len(mission.nodes) + 1))
    at = lambda n: by_node[bounds[n]:bounds[n + 1]]  # noqa: E731 - configurations at node n
    out.add(np.arange(layout.n_configs), STOP_SLOT, STOP, [0], [1.0], [layout.end_column])
    for k, task in enumerate(mission.tasks):
        here = at(task.node)
        here = here[served[here] == 0]
        level = layout.codec.level(layout.keys[here], k)
        for low, high in layout.variant.serve_pairs(int(dists.level_counts[k]) - 1):
            action = Action(ChoiceKind.SERVE, task=k, low=low, high=high)
            rewards = level_rewards(mission, task.service, low, high)
            for d in range(dists.n_difficulties if dists.draws[task.node] else 1):
                rows = here[(level == low) & (code[here] == d)]
                raised = layout.codec.raised(layout.keys[rows], k, high - low)
                if dists.adaptive:
                    successor = layout.codec.with_header(raised, task.node, dists.n_difficulties
                                                         if dists.draws[task.node] else 0, 0)
                else:
                    successor = layout.codec.with_header(raised, task.node, d, int(dists.single))
                steps, probs = dists.serves[(k, low, high, d)]
                _add(out, layout, rows, high - low if dists.single else 1, action, steps, probs,
                     successor, rewards)
    first_slot = 1 + highest_level(mission)
    slots: dict[int, int] = {}
    for e, (source, target, steps, probs) in enumerate(dists.edges):
        action = Action(ChoiceKind.MOVE, edge=e)
        slot = first_slot + slots.get(source, 0)
        slots[source] = slots.get(source, 0) + 1
        rows = at(source)
        code_there = dists.n_difficulties if dists.draws[target] else 0
        successor = layout.codec.with_header(layout.keys[rows], target, code_there, 0)
        _add(out, layout, rows, slot, action, steps, probs, successor)
    return out


def _add(out, layout, rows, slot, action, steps, probs, successor, rewards=None):
    if not len(rows):
        return
    target = layout.column_of(successor)
    target[target < 0] = layout.end_column  # reachable only past the horizon
    out.add(rows, slot, action, steps, probs, target[:, None], rewards)


def _initial_column(layout: ReachableLayout) -> int:
    mission = layout.mission
    start = np.array([mission.start])
    zero = layout.codec.encode(start, [0], [0], np.zeros((1, layout.codec.n_tasks)))
    code = layout.dists.n_difficulties if layout.dists.draws[mission.start] else 0
    return int(layout.column_of(layout.codec.with_header(zero, start, code, 0))[0])


def dense_configs(mission, variant) -> int:
    """The dense layout's configuration count, in Python integers (no overflow)."""
    dists = Distributions.of(mission, variant)
    per_node = [(dists.n_difficulties if dists.draws[n] else 1)
                * (2 if dists.single and dists.node_task[n] >= 0 else 1)
                for n in range(len(mission.nodes))]
    return math.prod(int(c) for c in dists.level_counts) * sum(per_node)


def _way_out(mission, variant, horizon_steps: int, budget: int, fits: int) -> str:
    """The hint of the exploration's stop: simpler models that fit (by the dense guard's
    estimate, an upper side), and the longest horizon whose configurations fit."""
    from uvcheck.resources import size_text

    from . import estimate_bytes
    models = []
    for name in SIMPLER:
        if name in SUPPORTED and name != variant.name:
            need = estimate_bytes(mission, Variant.parse(name), horizon_steps)
            if need <= budget:
                models.append(f"{name} ({size_text(need)})")
    hint = f"; a simpler model that fits: {', '.join(models[:3])}" if models else ""
    if fits >= 0:
        return hint + (f"; {'or ' if models else ''}a horizon of at most {fits} steps "
                       f"({fits * mission.time_step:g} s)")
    return hint or "; no simpler model fits either: split the map"
