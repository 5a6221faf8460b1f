"""Which (configuration, τ) states are reachable, and how big the flat MDP over them is.

A forward sweep over τ = 0..H mirrors the backward solve: layer τ's reachable choices mark
their targets in layers τ+1..τ+Δmax. The counts are those of the flat explicit MDP (what
PRISM or Storm would build from the same model): reachable states plus the end state (and
an initial state when the start draws a difficulty), one row per choice, and one transition
per distinct successor (outcomes past the horizon all go to the end state).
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


def _entry_weights(mdp: TimedMDP) -> tuple[np.ndarray, np.ndarray]:
    """Per outcome entry: flat transitions it becomes, and its delay."""
    delays, targets = mdp.delays_and_targets()
    support = np.ones(mdp.width, dtype=np.int64)
    support[mdp.n_configs:mdp.end_column] = np.diff(mdp.chance.indptr)
    weights = support[targets]
    weights[targets == mdp.end_column] = 0  # counted with the overflow transition
    return weights, delays


def reachable_layers(mdp: TimedMDP, visit: Callable[[int, np.ndarray], None]) -> None:
    """Call visit(τ, reachable_config_mask) for τ = 0..H in increasing order."""
    depth = mdp.max_delay + 1
    c, width = mdp.n_configs, mdp.width
    pattern = mdp.outcomes.copy()
    pattern.data[:] = 1.0
    pattern_t = pattern.T.tocsr()
    chance_t = mdp.chance.T.tocsr()
    future = np.zeros((depth, c), dtype=bool)  # ring buffer indexed by τ mod depth
    first = np.zeros(width)
    first[mdp.initial] = 1.0
    future[0] = _expand(first, mdp, chance_t)
    counts = np.diff(mdp.choice_starts)
    for tau in range(mdp.horizon_steps + 1):
        here = future[tau % depth].copy()
        future[tau % depth] = False
        visit(tau, here)
        active = np.repeat(here, counts).astype(float)
        hits = (pattern_t @ active).reshape(depth, width)
        for delay in range(1, min(depth, mdp.horizon_steps - tau + 1)):
            if hits[delay].any():
                future[(tau + delay) % depth] |= _expand(hits[delay], mdp, chance_t)


def _expand(columns: np.ndarray, mdp: TimedMDP, chance_t: sp.csr_matrix) -> np.ndarray:
    reached = columns[:mdp.n_configs] > 0
    if mdp.n_chance:
        reached |= (chance_t @ columns[mdp.n_configs:mdp.end_column]) > 0
    return reached


def model_size(mdp: TimedMDP) -> ModelSize:
    """States, choices and transitions of the equivalent flat MDP."""
    weights, delays = _entry_weights(mdp)
    per_choice = sp.csr_matrix((weights.astype(float), delays, mdp.outcomes.indptr),
                               shape=(mdp.n_choices, mdp.max_delay + 1))
    row_of_entry = np.repeat(np.arange(mdp.n_choices), np.diff(mdp.outcomes.indptr))
    longest = np.zeros(mdp.n_choices, dtype=np.int64)
    np.maximum.at(longest, row_of_entry, delays)
    ends_now = np.zeros(mdp.n_choices, dtype=bool)
    _, targets = mdp.delays_and_targets()
    ends_now[row_of_entry[targets == mdp.end_column]] = True
    counts = np.diff(mdp.choice_starts)
    totals = {"states": 0, "choices": 0, "transitions": 0}

    def visit(tau: int, here: np.ndarray) -> None:
        active = np.repeat(here, counts)
        slack = mdp.horizon_steps - tau
        by_delay = per_choice.T @ active.astype(float)
        totals["states"] += int(here.sum())
        totals["choices"] += int(active.sum())
        totals["transitions"] += int(round(by_delay[:slack + 1].sum()))
        totals["transitions"] += int(np.count_nonzero(active & ((longest > slack) | ends_now)))

    reachable_layers(mdp, visit)
    states, choices, transitions = totals["states"] + 1, totals["choices"] + 1, \
        totals["transitions"] + 1  # the end state and its self-loop
    if mdp.initial >= mdp.n_configs:  # a start that draws its difficulty: one more state
        support = int(np.diff(mdp.chance.indptr)[mdp.initial - mdp.n_configs])
        states, choices, transitions = states + 1, choices + 1, transitions + support
    return ModelSize(states, choices, transitions)
