"""The TimedMDP of a free-navigation variant over its reachable configurations only.

The same model as `free_navigation.build_free_navigation` restricted to what the horizon
reaches: the same action names in the same order, the same choice slots (so ties in
policies break alike), the same factors; only the numbering differs (`ReachableLayout`,
in order of earliest arrival). An outcome whose target is not reachable within the horizon
can only happen past it, where every outcome ends the mission: it points at the end column.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np

from uvcheck.engine.timed import TimedMDP

from .entries import EntryCollector
from .free_navigation import STOP_SLOT, level_rewards
from .reachable import Distributions, ReachableLayout, explore
from .variants import Variant


def build_reachable(layout: ReachableLayout) -> TimedMDP:
    mission, dists = layout.mission, layout.dists
    out = EntryCollector(mission.reward_structures)
    serve_actions, move_actions = _actions(out, layout)
    node, code, served = layout.codec.header(layout.keys)
    by_node = np.argsort(node, kind="stable")
    bounds = np.searchsorted(node[by_node], np.arange(len(mission.nodes) + 1))
    at = lambda n: by_node[bounds[n]:bounds[n + 1]]  # noqa: E731 - configurations at node n
    out.add(np.arange(layout.n_configs), STOP_SLOT, out.action("stop"), [0], [1.0],
            [layout.end_column])
    for k, task in enumerate(mission.tasks):
        here = at(task.node)
        here = here[served[here] == 0]
        level = layout.codec.level(layout.keys[here], k)
        for (low, high), action in serve_actions[k].items():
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
    first_slot = 1 + max((s.max_level for s in mission.services.values()), default=0)
    slots: dict[int, int] = {}
    for (source, target, steps, probs), action in zip(dists.edges, move_actions):
        slot = first_slot + slots.get(source, 0)
        slots[source] = slots.get(source, 0) + 1
        rows = at(source)
        code_there = dists.n_difficulties if dists.draws[target] else 0
        successor = layout.codec.with_header(layout.keys[rows], target, code_there, 0)
        _add(out, layout, rows, slot, action, steps, probs, successor)
    initial = _initial_column(layout)
    mdp = out.assemble(layout.horizon_steps, layout.n_configs, layout.n_chance,
                       layout.chance_matrix(), initial, layout.factors())
    return dataclasses.replace(mdp, earliest=layout.earliest,
                               chance_earliest=layout.chance_earliest)


def _actions(out: EntryCollector, layout: ReachableLayout):
    """Register every action in the dense builder's order (its ids are part of the model)."""
    mission, single = layout.mission, layout.dists.single
    out.action("stop")
    serves = []
    for task in mission.tasks:
        top = mission.services[task.service].max_level
        name = mission.nodes[task.node].name
        serves.append({(low, high): out.action(f"serve {name} {low}->{high}")
                       for low in range(top)
                       for high in (range(low + 1, top + 1) if single else (low + 1,))})
    moves = [out.action(f"move {mission.nodes[e.source].name}->{mission.nodes[e.target].name}")
             for e in mission.edges]
    return serves, moves


def _add(out, layout, rows, slot, action, steps, probs, successor, rewards=None):
    if not len(rows):
        return
    target = layout.column_of(successor)
    target[target < 0] = layout.end_column  # reachable only past the horizon
    out.add(rows, slot, action, steps, probs,
            np.broadcast_to(target[:, None], (len(rows), len(steps))), rewards)


def _initial_column(layout: ReachableLayout) -> int:
    mission = layout.mission
    start = np.array([mission.start])
    zero = layout.codec.encode(start, [0], [0], np.zeros((1, layout.codec.n_tasks)))
    code = layout.dists.n_difficulties if layout.dists.draws[mission.start] else 0
    return int(layout.column_of(layout.codec.with_header(zero, start, code, 0))[0])


AUTO_DENSE_SHARE = 0.95  # measured: below it the reachable layout is faster (uv_tiny, 10 min)


def dense_configs(mission, variant) -> int:
    """The dense layout's configuration count, in Python integers (no overflow)."""
    dists = Distributions.of(mission, variant)
    per_node = [(dists.n_difficulties if dists.draws[n] else 1)
                * (2 if dists.single and dists.node_task[n] >= 0 else 1)
                for n in range(len(mission.nodes))]
    return math.prod(int(c) for c in dists.level_counts) * sum(per_node)


def build_if_reachable(mission, variant, horizon_steps: int, budget: int,
                       auto: bool) -> TimedMDP | None:
    """The reachable layout's TimedMDP; with `auto`, None where nearly every dense
    configuration is reachable (the dense layout is then faster). BudgetError as soon as
    the exploration passes `budget`."""
    give_up = int(AUTO_DENSE_SHARE * dense_configs(mission, variant)) if auto else None
    layout = explore(mission, variant, horizon_steps, budget, give_up,
                     lambda fits: _way_out(mission, variant, horizon_steps, budget, fits))
    return None if layout is None else build_reachable(layout)


def _way_out(mission, variant, horizon_steps: int, budget: int, fits: int) -> str:
    """The hint of the exploration's stop: simpler models that fit (by the dense guard's
    estimate, an upper side), and the longest horizon whose configurations fit."""
    from .build import SUPPORTED
    from .memory import SIMPLER, _gb, estimate_bytes
    models = []
    for name in SIMPLER:
        if name in SUPPORTED and name != variant.name:
            need = estimate_bytes(mission, Variant.parse(name), horizon_steps)
            if need <= budget:
                models.append(f"{name} ({_gb(need)})")
    hint = f"; a simpler model that fits: {', '.join(models[:3])}" if models else ""
    if fits >= 0:
        return hint + (f"; {'or ' if models else ''}a horizon of at most {fits} steps "
                       f"({fits * mission.time_step:g} s)")
    return hint or "; no simpler model fits either: split the map"
