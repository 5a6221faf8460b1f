"""The flat explicit MDP of a time-layered one: every reachable (configuration, τ) a state.

The solver never needs this form (the time-layered sweep is exact and far smaller); it is
what PRISM and Storm build, and what a user can inspect or hand to another tool: one CSR row
per state-action choice, the choice offsets of each state, an action name and one reward per
choice and structure, and a bit-vector per label. States are numbered layer by layer
(τ = 0..H, configurations in index order), after an initial `observe` state when the start
draws its difficulty, and the end state comes last. Built layer by layer with numpy: no
Python loop over states.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from .csr import ranges
from .iterative import ExplicitMDP
from .query import Target
from .reachability import reachable_layers
from .timed import TimedMDP

__all__ = ["FlatMDP", "flatten"]


@dataclass(frozen=True, eq=False)
class FlatMDP(ExplicitMDP):
    """An `ExplicitMDP` with what a model checker reports about it."""

    initial: int = 0
    time: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # τ per state
    config: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # -1: none
    action_names: tuple[str, ...] = ()
    choice_actions: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))
    rewards: dict[str, np.ndarray] = field(default_factory=dict)
    labels: dict[str, np.ndarray] = field(default_factory=dict)


def _expand_chance(mdp: TimedMDP, rows, nodes, probs):
    """Entries (row, chance node, p) → (row, configuration, p·q) through the chance rows."""
    starts, counts = mdp.chance.indptr[nodes], np.diff(mdp.chance.indptr)[nodes]
    at = ranges(starts, counts)
    return (np.repeat(rows, counts), mdp.chance.indices[at],
            np.repeat(probs, counts) * mdp.chance.data[at])


class _RowMajor:
    """Transition entries added a run of consecutive choices at a time (`add`, then
    `close`), kept in CSR order as they come: no triplet form of the whole matrix, whose
    row, column and value arrays would be its peak."""

    def __init__(self, n_states: int):
        self.index_type = np.int32 if n_states < 2**31 else np.int64
        self.indices: list[np.ndarray] = []
        self.data: list[np.ndarray] = []
        self.counts: list[np.ndarray] = []
        self.run: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []

    def add(self, rows: np.ndarray, cols: np.ndarray, vals: np.ndarray) -> None:
        self.run.append((rows, cols, vals))

    def close(self, first_row: int, n_rows: int) -> None:
        """The run added since the last close is rows first_row..first_row+n_rows-1."""
        rows = np.concatenate([r for r, _, _ in self.run]) - first_row
        order = np.argsort(rows, kind="stable")
        self.indices.append(np.concatenate([c for _, c, _ in self.run])[order]
                            .astype(self.index_type))
        self.data.append(np.concatenate([v for _, _, v in self.run])[order])
        self.counts.append(np.bincount(rows, minlength=n_rows))
        self.run = []

    def matrix(self, shape: tuple[int, int]) -> sp.csr_matrix:
        indptr = np.zeros(shape[0] + 1, np.int64)
        np.cumsum(np.concatenate(self.counts), out=indptr[1:])
        data, self.data = np.concatenate(self.data), []
        indices, self.indices = np.concatenate(self.indices), []
        return sp.csr_matrix((data, indices, indptr), shape=shape)


def flatten(mdp: TimedMDP, targets: dict[str, Target] | None = None,
            home_choices: np.ndarray | None = None,
            earned_by: dict[str, tuple[str, int]] | None = None) -> FlatMDP:
    """The flat explicit MDP of `mdp`, with a bit-vector for each named target.

    `earned_by[name] = (structure, k)` adds the reward structure `name`: that of the
    choices' outcomes that finish by step k (a cumulative reward `C<=k` as a reward to the
    end, which is how Storm and PRISM can ask it of the flat MDP).

    Its state, choice and transition counts are `reachability.model_size(mdp)`. With
    `home_choices` (a query's `Query.home_choices`), the mission ended by one of them goes
    to a second end state, last, as in the PRISM export (one state, choice and transition
    more), where each target holds as its `Target.home` says.
    """
    horizon, c = mdp.horizon_steps, mdp.n_configs
    layers: list[np.ndarray] = []
    reachable_layers(mdp, lambda tau, here: layers.append(np.flatnonzero(here)))
    pseudo = 1 if mdp.initial >= c else 0
    first_id = np.concatenate([[0], np.cumsum([len(r) for r in layers])]) + pseudo
    end = int(first_id[-1])
    home_end = end + 1 if home_choices is not None else None
    n_states = end + 1 + (home_end is not None)
    is_home = np.zeros(mdp.n_choices, bool)
    if home_choices is not None:
        is_home[np.asarray(home_choices, np.int64)] = True

    def state_ids(tau: np.ndarray, configs: np.ndarray) -> np.ndarray:
        ids = np.full(len(tau), end, dtype=np.int64)
        for t in np.unique(tau[tau <= horizon]):
            pick = tau == t
            ids[pick] = first_id[t] + np.searchsorted(layers[t], configs[pick])
        return ids

    earned_by = earned_by or {}
    rewards: dict[str, list[np.ndarray]] = {k: [] for k in [*mdp.rewards, *earned_by]}
    entries = _RowMajor(n_states)
    actions: list[np.ndarray] = []
    choice_counts, next_row = [], 0
    if pseudo:  # the start draws its difficulty: one `observe` choice at τ = 0
        node = np.array([mdp.initial - c])
        r, cfg, p = _expand_chance(mdp, np.zeros(1, np.int64), node, np.ones(1))
        entries.add(r, state_ids(np.zeros(len(cfg), np.int64), cfg), p)
        entries.close(0, 1)
        actions.append(np.array([len(mdp.action_names)], np.int32))
        for k in rewards:
            rewards[k].append(np.zeros(1))
        choice_counts.append(np.array([1]))
        next_row = 1
    per_config = np.diff(mdp.choice_starts)
    for tau, configs in enumerate(layers):
        counts = per_config[configs]
        choice = ranges(mdp.choice_starts[configs], counts)
        sub = mdp.outcomes[choice]
        local = np.repeat(np.arange(len(choice)), np.diff(sub.indptr)) + next_row
        delay, target = np.divmod(sub.indices, mdp.width)
        arrive = tau + delay
        in_time = arrive <= horizon
        direct = in_time & (target < c)
        chance = in_time & (target >= c) & (target < mdp.end_column)
        entries.add(local[direct], state_ids(arrive[direct], target[direct]),
                    sub.data[direct])
        if chance.any():
            r, cfg, p = _expand_chance(mdp, local[chance], target[chance] - c, sub.data[chance])
            arrival = np.repeat(arrive[chance], np.diff(mdp.chance.indptr)[target[chance] - c])
            entries.add(r, state_ids(arrival, cfg), p)
        gone = ~direct & ~chance  # past the horizon, or stop: the end state (or home's)
        at_home = np.repeat(is_home[choice], np.diff(sub.indptr))[gone]
        entries.add(local[gone], np.where(at_home, end + 1, end), sub.data[gone])
        entries.close(next_row, len(choice))
        ends_in_time = np.bincount(local[in_time] - next_row, weights=sub.data[in_time],
                                   minlength=len(choice))
        for k, per_choice in mdp.rewards.items():
            rewards[k].append(per_choice[choice] * ends_in_time)
        for k, (structure, by) in earned_by.items():
            ends_by = np.bincount(local[arrive <= by] - next_row,
                                  weights=sub.data[arrive <= by], minlength=len(choice))
            rewards[k].append(mdp.rewards[structure][choice] * ends_by)
        actions.append(mdp.choice_actions[choice])
        choice_counts.append(counts)
        next_row += len(choice)
    ends = [end] if home_end is None else [end, home_end]
    entries.add(next_row + np.arange(len(ends)), np.array(ends), np.ones(len(ends)))
    entries.close(next_row, len(ends))  # the end states' self-loops
    actions.append(np.full(len(ends), len(mdp.action_names) + 1, np.int32))
    for k in rewards:
        rewards[k].append(np.zeros(len(ends)))
    choice_counts.append(np.ones(len(ends), np.int64))
    n_choices = next_row + len(ends)
    transitions = entries.matrix((n_choices, n_states))
    transitions.sum_duplicates()
    time = np.concatenate([[0] * pseudo] + [np.full(len(r), t) for t, r in enumerate(layers)]
                          + [[horizon + 1] * len(ends)]).astype(np.int64)
    config = np.concatenate([[-1] * pseudo] + layers + [[-1] * len(ends)]).astype(np.int64)
    labels = {}
    for name, labelled in (targets or {}).items():
        bits = np.zeros(n_states, dtype=bool)
        bits[end] = labelled.at_end
        if home_end is not None:
            bits[home_end] = labelled.home
        if labelled.configs_at is not None:
            for t, r in enumerate(layers):
                bits[first_id[t]:first_id[t + 1]] = labelled.configs_at(t)[r]
        labels[name] = bits
    return FlatMDP(transitions, np.concatenate([[0], np.cumsum(np.concatenate(choice_counts))]),
                   initial=0, time=time, config=config,
                   action_names=mdp.action_names + ("observe", "end"),
                   choice_actions=np.concatenate(actions).astype(np.int32),
                   rewards={k: np.concatenate(v) for k, v in rewards.items()}, labels=labels)
