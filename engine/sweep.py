"""Exact solution of a time-layered MDP: one backward sweep over τ = H, H-1, ..., 0.

Layer τ depends only on layers τ+1..τ+Δmax (every action takes at least one step), so the
values are exact, not a fixed-point approximation. Only Δmax+1 layers of values are needed at
once (`engine.layers` keeps them), so memory is O(Δmax · width) instead of O(H · width).
"""
from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING
from weakref import WeakKeyDictionary

import numpy as np

from .csr import with_arrays
from .layers import value_layers
from .prefix import LayerPrefixes, first_rows
from .query import Direction, Query, QueryKind
from .timed import TimedMDP

if TYPE_CHECKING:
    from .csr import Matrix

__all__ = ["TimedSolution", "evaluate", "solve"]

# The layer prefixes, with their row views kept, of the models inside `shared_prefixes`.
_SHARED: WeakKeyDictionary[TimedMDP, LayerPrefixes] = WeakKeyDictionary()


@contextmanager
def shared_prefixes(mdp: TimedMDP) -> Iterator[None]:
    """Sweeps of `mdp` inside share one set of layer prefixes and row views: a
    multi-objective query sweeps the same model many times, and making the views is a fixed
    cost per layer; keeping them costs memory, so only while this lasts."""
    _SHARED[mdp] = LayerPrefixes(mdp, keep_views=True)
    try:
        yield
    finally:
        _SHARED.pop(mdp, None)


def _prefixes(mdp: TimedMDP) -> LayerPrefixes:
    return _SHARED.get(mdp) or LayerPrefixes(mdp)


@dataclass(frozen=True, eq=False)
class TimedSolution:
    """Values at τ = 0 and, if asked for, the optimal choice of every (τ, configuration).

    `policy[τ, c]` is the index of the chosen choice within configuration c's choices.
    Where the model knows its earliest arrivals (`TimedMDP.earliest`), only the pairs with
    τ ≥ e(c) are computed: the others (never reached) hold no meaningful value or choice.
    """

    initial_value: float
    values_at_start: np.ndarray  # over the width of layer 0 (configurations, chance, end)
    policy: np.ndarray | None
    # with `initial_by_layer`: the value of the initial column in every layer τ = 0..H
    initial_by_layer: np.ndarray | None = None

    def curve(self) -> np.ndarray:
        """The value for every horizon h = 0..H: the initial column's value at layer H - h
        (valid where the query does not depend on the absolute time: no time bound, no
        label over the time; the callers check that)."""
        assert self.initial_by_layer is not None, "solved without initial_by_layer"
        return self.initial_by_layer[::-1].copy()


def _duration_mass(mdp: TimedMDP, rows: np.ndarray) -> Matrix:
    """(len(rows), Δmax+1): probability that choice rows[i] takes exactly δ steps."""
    sub = mdp.outcomes[rows]
    delays = sub.indices // mdp.width
    return with_arrays(sub, sub.data, delays, sub.indptr, (len(rows), mdp.max_delay + 1))


def _reduce(mdp: TimedMDP, q: np.ndarray, direction: Direction, n: int) -> np.ndarray:
    starts = mdp.choice_starts[:n]
    return (np.maximum if direction is Direction.MAX else np.minimum).reduceat(q, starts)


def _best_choice(mdp: TimedMDP, q: np.ndarray, best: np.ndarray,
                 local_index: np.ndarray, choice_config: np.ndarray) -> np.ndarray:
    """Per configuration (of the first len(best)), the first choice attaining the optimum."""
    n = len(q)
    hits = np.where(q == best[choice_config[:n]], local_index[:n],
                    np.iinfo(local_index.dtype).max)
    return np.minimum.reduceat(hits, mdp.choice_starts[:len(best)])


def solve(mdp: TimedMDP, query: Query, keep_policy: bool = False,
          progress: Callable[[int], None] | None = None,
          initial_by_layer: bool = False) -> TimedSolution:
    """Optimal values of `query` by one exact backward sweep over the time layers.

    With `keep_policy`, also the optimal choice of every (τ, configuration); ties go to the
    first optimal choice. With `initial_by_layer`, also the initial column's value in every
    layer (`TimedSolution.curve`). See tests/test_engine.py for hand-built examples.
    """
    if query.complement:  # G phi: one minus the opposite optimum of F !phi, same policy
        return _complemented(solve(mdp, query.dual(), keep_policy, progress,
                                   initial_by_layer))
    policy = None
    if keep_policy:
        dtype = np.int8 if np.diff(mdp.choice_starts).max() < 127 else np.int32
        policy = np.zeros((mdp.horizon_steps + 1, mdp.n_configs), dtype=dtype)
        choice_config = mdp.choice_config()
        local_index = (np.arange(mdp.n_choices) - mdp.choice_starts[choice_config]).astype(dtype)

    def decide(tau: int, q: np.ndarray, n: int) -> np.ndarray:
        best = _reduce(mdp, q, query.direction, n)
        if policy is not None:
            policy[tau, :n] = _best_choice(mdp, q, best, local_index, choice_config)
        return best

    trace = np.zeros(mdp.horizon_steps + 1) if initial_by_layer else None
    value, start = _sweep(mdp, query, decide, progress, trace)
    return TimedSolution(value, start, policy, trace)


def evaluate(mdp: TimedMDP, query: Query, policy_at: Callable[[int], np.ndarray],
             progress: Callable[[int], None] | None = None) -> TimedSolution:
    """The value of a fixed policy: `policy_at(τ)` gives each configuration's local choice.

    This is the induced Markov chain of the policy, solved by the same exact sweep
    (`query.direction` is ignored).
    """
    if query.complement:
        return _complemented(evaluate(mdp, query.dual(), policy_at, progress))
    firsts = mdp.choice_starts[:-1]

    def decide(tau: int, q: np.ndarray, n: int) -> np.ndarray:
        return q[firsts[:n] + policy_at(tau)[:n]]

    value, start = _sweep(mdp, query, decide, progress)
    return TimedSolution(value, start, None)


def _complemented(solution: TimedSolution) -> TimedSolution:
    trace = solution.initial_by_layer
    return TimedSolution(1.0 - solution.initial_value, 1.0 - solution.values_at_start,
                         solution.policy, None if trace is None else 1.0 - trace)


def _sweep(mdp: TimedMDP, query: Query, decide, progress,
           trace: np.ndarray | None = None) -> tuple[float, np.ndarray]:
    """The backward sweep; `decide(τ, choice_values, n)` turns the choice values of the
    first n configurations into their values (layer τ needs only those, `engine.prefix`).
    `trace[τ]` receives the initial column's value of layer τ.

    Past a time bound nothing counts any more: those layers are 0 (a choice there keeps the
    default, stop). An outcome past the horizon ends the mission after a decision within it,
    so it reads the end value (the fill of the layers past H)."""
    horizon = mdp.horizon_steps
    last = horizon if query.upper is None else min(horizon, query.upper)
    lower = 0 if query.bound is None else query.bound.lower
    c, a = mdp.n_configs, mdp.n_chance
    end_value, target_value = query.end_value(), query.target_value()
    layers = value_layers(mdp, end_value)  # layers past H stay at the end value
    rewarded = None  # (choices that earn, what they earn, their duration mass)
    if query.kind is QueryKind.REWARD and query.reward is not None:
        earning = np.flatnonzero(query.reward)
        rewarded = (earning, query.reward[earning], _duration_mass(mdp, earning))
    home = None  # the choices that end at home, where the target differs from the end's
    if query.home_choices is not None and query.home_value() != end_value:
        home = np.sort(np.asarray(query.home_choices, np.int64))
    alive = np.zeros(mdp.max_delay + 1)
    prefix = _prefixes(mdp)
    for tau in range(horizon, -1, -1):
        layer = layers.layer(tau)
        if tau > last:
            layer[:] = 0.0
            if progress is not None:
                progress(horizon - tau + 1)
            continue
        layer[mdp.end_column] = end_value
        n, rows = int(prefix.configs[tau]), int(prefix.choices[tau])
        q = layers.successor_values(prefix.outcomes(rows), tau)
        if rewarded is not None:
            reward_rows, reward_values, mass = rewarded
            alive[:] = 0
            alive[:last - tau + 1] = 1
            paid = int(np.searchsorted(reward_rows, rows))
            q[reward_rows[:paid]] += reward_values[:paid] * (first_rows(mass, paid) @ alive)
        if home is not None:
            q[home[:int(np.searchsorted(home, rows))]] = query.home_value()
        best = decide(tau, q, n)
        if query.safe is not None:  # safe U target: a state outside both fails
            unsafe = (np.ones(n, bool) if query.safe.configs_at is None
                      else ~query.safe.configs_at(tau)[:n])
            best[unsafe] = 0.0
        if query.target.configs_at is not None and tau >= lower:
            best[query.target.configs_at(tau)[:n]] = target_value
        layer[:n] = best
        if a:
            drawn = int(prefix.chance[tau])
            layer[c:c + drawn] = prefix.chance_rows(drawn) @ layer[:c]
        if trace is not None:
            trace[tau] = layer[mdp.initial]
        if progress is not None:
            progress(horizon - tau + 1)
    start = layers.layer(0).copy()
    return float(start[mdp.initial]), start
