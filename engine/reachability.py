"""Which (configuration, τ) states are reachable, and how big the flat MDP over them is.

A forward sweep over τ = 0..H mirrors the backward solve: layer τ's reachable configurations
mark their successors in layers τ+1..τ+Δmax. The counts are those of the flat explicit MDP
(what PRISM or Storm would build from the same model): reachable states plus the end state
(and an initial state when the start draws a difficulty), one row per choice, and one
transition per distinct successor (outcomes past the horizon all go to the end state).

Per-configuration totals make the count cheap: away from the horizon (slack ≥ Δmax) every
outcome is in time, so a layer's transitions are a dot product with precomputed totals; only
the last Δmax layers need the per-delay detail.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .timed import TimedMDP


@dataclass(frozen=True)
class ModelSize:
    states: int
    choices: int
    transitions: int


def _choice_to_config(mdp: TimedMDP) -> sp.csr_matrix:
    """(n_configs, n_choices) 0/1 matrix: which choices belong to which configuration."""
    return sp.csr_matrix((np.ones(mdp.n_choices), (mdp.choice_config(), np.arange(mdp.n_choices))),
                         shape=(mdp.n_configs, mdp.n_choices))


def reachable_layers(mdp: TimedMDP, visit: Callable[[int, np.ndarray], None]) -> None:
    """Call visit(τ, reachable_config_mask) for τ = 0..H in increasing order."""
    depth = mdp.max_delay + 1
    c, width = mdp.n_configs, mdp.width
    pattern = mdp.outcomes.copy()
    pattern.data[:] = 1.0
    # config × (delay·target); used transposed (a CSC product loops over configurations).
    successors_t = (_choice_to_config(mdp) @ pattern).tocsr().T
    chance_t = mdp.chance.T.tocsr()
    future = np.zeros((depth, c), dtype=bool)  # ring buffer indexed by τ mod depth
    first = np.zeros((1, width))
    first[0, mdp.initial] = 1.0
    future[0] = _expand(first, mdp, chance_t)[0]
    for tau in range(mdp.horizon_steps + 1):
        here = future[tau % depth].copy()
        future[tau % depth] = False
        visit(tau, here)
        reach = min(depth, mdp.horizon_steps - tau + 1)
        if reach <= 1:
            continue
        hits = (successors_t @ here.astype(float)).reshape(depth, width)[1:reach]
        rows = (np.arange(1, reach) + tau) % depth
        future[rows] |= _expand(hits, mdp, chance_t)


def _expand(columns: np.ndarray, mdp: TimedMDP, chance_t: sp.csr_matrix) -> np.ndarray:
    """Rows of layer columns (delays × width) → reached configurations (delays × configs)."""
    reached = columns[:, :mdp.n_configs] > 0
    if mdp.n_chance:
        reached |= (chance_t @ columns[:, mdp.n_configs:mdp.end_column].T).T > 0
    return reached


class _FlatCounter:
    """Transitions per choice of the flat MDP, as a function of the slack H - τ."""

    def __init__(self, mdp: TimedMDP):
        delays, targets = mdp.delays_and_targets()
        support = np.ones(mdp.width)
        support[mdp.n_configs:mdp.end_column] = np.diff(mdp.chance.indptr)
        weights = support[targets]
        weights[targets == mdp.end_column] = 0  # counted with the overflow transition
        entry_choice = np.repeat(np.arange(mdp.n_choices), np.diff(mdp.outcomes.indptr))
        self.by_delay = sp.csr_matrix((weights, delays, mdp.outcomes.indptr),
                                      shape=(mdp.n_choices, mdp.max_delay + 1))
        self.longest = np.zeros(mdp.n_choices, dtype=np.int64)
        np.maximum.at(self.longest, entry_choice, delays)
        self.ends_now = np.zeros(mdp.n_choices, dtype=bool)
        self.ends_now[entry_choice[targets == mdp.end_column]] = True
        to_config = _choice_to_config(mdp)
        # Away from the horizon: every outcome in time; only stop-like choices reach the end.
        in_time = to_config @ np.asarray(self.by_delay.sum(axis=1)).ravel()
        ends = to_config @ self.ends_now.astype(float)
        self.config_far = np.rint(in_time + ends).astype(np.int64)
        self.config_choices = np.diff(mdp.choice_starts)
        self.mdp = mdp

    def transitions(self, tau: int, here: np.ndarray) -> int:
        slack = self.mdp.horizon_steps - tau
        if slack >= self.mdp.max_delay:  # (integer sums: no BLAS in the hot loop)
            return int(self.config_far[here].sum())
        active = np.repeat(here, self.config_choices)
        in_time = (self.by_delay.T @ active.astype(float))[:slack + 1].sum()
        to_end = np.count_nonzero(active & ((self.longest > slack) | self.ends_now))
        return int(round(in_time)) + to_end


def model_size(mdp: TimedMDP) -> ModelSize:
    """States, choices and transitions of the equivalent flat MDP."""
    counter = _FlatCounter(mdp)
    totals = np.zeros(3, dtype=np.int64)

    def visit(tau: int, here: np.ndarray) -> None:
        totals[0] += np.count_nonzero(here)
        totals[1] += int(counter.config_choices[here].sum())
        totals[2] += counter.transitions(tau, here)

    reachable_layers(mdp, visit)
    states, choices, transitions = (int(x) + 1 for x in totals)  # the end state, its self-loop
    if mdp.initial >= mdp.n_configs:  # a start that draws its difficulty: one more state
        support = int(np.diff(mdp.chance.indptr)[mdp.initial - mdp.n_configs])
        states, choices, transitions = states + 1, choices + 1, transitions + support
    return ModelSize(states, choices, transitions)
