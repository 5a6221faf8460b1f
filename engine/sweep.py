"""Exact solution of a time-layered MDP: one backward sweep over τ = H, H-1, ..., 0.

Layer τ depends only on layers τ+1..τ+Δmax (every action takes at least one step), so the
values are exact, not a fixed-point approximation. Only Δmax+1 layers of values are needed at
once (`engine.layers` keeps them), so memory is O(Δmax · width) instead of O(H · width).
"""
from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from weakref import WeakKeyDictionary

import numpy as np

from uvcheck.vocabulary import Direction, QueryKind

from .csr import CodedVector
from .durations import DurationMass
from .layers import (
    PrefixLayers,
    ValueLayers,
    product_into,
    share_entry_codes,
    value_layers,
    value_layers_bytes,
)
from .prefix import LayerPrefixes
from .query import Query
from .timed import TimedMDP

__all__ = ["TimedSolution", "evaluate", "scratch_bytes", "share_before_forking", "solve"]

@dataclass(eq=False)
class _Scratch:
    """What the sweeps inside `shared_sweeps` reuse: written by every sweep, so one sweep
    at a time uses it (the search's worker processes each have their own copy)."""

    masses: dict[bytes, DurationMass] = field(default_factory=dict)
    decisions: dict[Direction, _Decision] = field(default_factory=dict)
    layers: ValueLayers | None = None


@dataclass(eq=False)
class _Shared:
    """What the sweeps of one model inside `shared_sweeps` share: the layer prefixes (read
    only) and the `_Scratch`."""

    prefixes: LayerPrefixes
    scratch: _Scratch = field(default_factory=_Scratch)


_SHARED: WeakKeyDictionary[TimedMDP, _Shared] = WeakKeyDictionary()


@contextmanager
def shared_sweeps(mdp: TimedMDP) -> Iterator[None]:
    """Sweeps of `mdp` inside share one set of layer prefixes with their row views, and
    reuse the duration mass of the choices that earn, the table the choices are decided in
    and the value layers: a multi-objective query sweeps the same model many times, and
    making these is a fixed cost per sweep or layer; keeping them costs memory, so only
    while this lasts. One sweep at a time (each worker process of a search has its own
    copy of what is reused)."""
    _SHARED[mdp] = _Shared(LayerPrefixes(mdp, keep_views=True))
    try:
        yield
    finally:
        _SHARED.pop(mdp, None)


def _prefixes(mdp: TimedMDP) -> LayerPrefixes:
    shared = _SHARED.get(mdp)
    return LayerPrefixes(mdp) if shared is None else shared.prefixes


def _masses(mdp: TimedMDP, earning: np.ndarray) -> DurationMass:
    """The duration mass of the `earning` choices (kept within `shared_sweeps`)."""
    shared = _SHARED.get(mdp)
    if shared is None:
        return _duration_mass(mdp, earning)
    masses = shared.scratch.masses
    key = earning.tobytes()
    if key not in masses:
        masses[key] = _duration_mass(mdp, earning)
    return masses[key]


def _earning(mdp: TimedMDP, reward: np.ndarray) -> np.ndarray:
    """The choices that earn (a reward other than 0)."""
    earning = (reward.nonzero_positions() if isinstance(reward, CodedVector)
               else np.flatnonzero(reward))
    return earning.astype(np.int32 if mdp.n_choices < 2**31 else np.int64)


def share_before_forking(mdp: TimedMDP, queries) -> None:
    """Within `shared_sweeps`: make now what the sweeps of `queries` read and never write
    (the duration mass of the choices that earn, the layers' entry codes), so that the
    worker processes forked after this share one copy of it instead of each making its
    own."""
    share_entry_codes(mdp)
    for query in queries:
        if query.kind is QueryKind.REWARD and query.reward is not None:
            _masses(mdp, _earning(mdp, query.reward))


def _duration_mass(mdp: TimedMDP, earning: np.ndarray) -> DurationMass:
    return DurationMass(mdp.outcomes, mdp.width, mdp.max_delay, earning)


def _decision(mdp: TimedMDP, direction: Direction) -> _Decision:
    """The table the choices are decided in (kept within `shared_sweeps`)."""
    shared = _SHARED.get(mdp)
    if shared is None:
        return _Decision(mdp, direction)
    decisions = shared.scratch.decisions
    if direction not in decisions:
        decisions[direction] = _Decision(mdp, direction)
    return decisions[direction]


def _layers(mdp: TimedMDP, fill: float) -> ValueLayers:
    """Value layers all at `fill` (within `shared_sweeps`, the last sweep's, reset)."""
    shared = _SHARED.get(mdp)
    if shared is None:
        return value_layers(mdp, fill)
    scratch = shared.scratch
    if scratch.layers is None:
        scratch.layers = value_layers(mdp, fill)
    else:
        scratch.layers.reset(fill)
    return scratch.layers


def scratch_bytes(mdp: TimedMDP) -> int:
    """What the sweeps of `mdp` inside `shared_sweeps` allocate in one process (a worker of
    a multi-objective search) beyond the model and what they share (`share_before_forking`),
    in bytes, with n_choices choices, C configurations, w the most choices of one, H steps:

        the value layers (`value_layers_bytes`)
        + the decision table: 12·w·C + 10·C (or 9·n_choices by segments)
        + 2·(H + 1)·C (a sweep's policy, one byte a choice, and the copy handed back)
        + 36·n_choices (a weighted reward, the choices that earn, the table's making)
        + 32·n_choices (what the choices that earn gain, `Gains`: at most all choices)
        + 26·C + 8·width (a layer's decided values and choices, the values at τ = 0)

    benchmarks/worker_memory.py checks it against what a forked worker allocates."""
    most = int(np.diff(mdp.choice_starts).max())
    policy = (mdp.horizon_steps + 1) * mdp.n_configs * (1 if most < 127 else 4)
    return (value_layers_bytes(mdp) + _Decision.bytes_for(mdp) + 2 * policy
            + 68 * mdp.n_choices
            + 26 * mdp.n_configs + 8 * mdp.width)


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


class _Decision:
    """Each configuration's optimal value and first optimal choice, from its choices' values.

    Where no configuration has many more choices than the average, the values are laid out
    in a table of choice positions × configurations, and a few passes along its rows find
    both: the best value of each column, then the first row that attains it, by whole-row
    comparisons (no pass per configuration, no branch per value); else by segments. Either
    way the values and choices are the same, to the last bit (a value is read at its
    choice; where a value is NaN, the first NaN is chosen, as an argmax chooses).

    Each row of the table is gathered from the choice values (`source`; a gather is about
    four times as fast as scattering the values into it): a configuration's slots past its
    choices repeat its first choice's value, which changes neither the best value nor the
    first row that attains it (row 0 holds it).
    """

    def __init__(self, mdp: TimedMDP, direction: Direction, tabled: bool | None = None):
        """`tabled`: in a table or not (None: where the choice counts suit one)."""
        self.maximise = direction is Direction.MAX
        self.starts = mdp.choice_starts
        width = int(np.diff(mdp.choice_starts).max())
        self.local_type = np.int8 if width < 127 else np.int32
        self.table: np.ndarray | None = None
        if tabled is None:
            tabled = mdp.n_configs * width <= 2 * mdp.n_choices
        if tabled:
            self.table = np.empty((width, mdp.n_configs))
            counts = np.diff(mdp.choice_starts)
            source = np.repeat(mdp.choice_starts[None, :-1], width, 0)
            for position in range(1, width):  # (the first choice where it has no more)
                source[position] += np.where(counts > position, position, 0)
            self.source = source.astype(np.int32 if mdp.n_choices < 2**31 else np.int64)
            self.configs = np.arange(mdp.n_configs)
            self.found = np.empty(mdp.n_configs, bool)  # scratch of `_first_attaining`
            self.missed = np.empty(mdp.n_configs, bool)
        else:
            self.choice_config = mdp.choice_config()
            local_index = np.arange(mdp.n_choices) - mdp.choice_starts[self.choice_config]
            self.local_index = local_index.astype(self.local_type)

    @staticmethod
    def bytes_for(mdp: TimedMDP) -> int:
        """The table with its slots and scratch (tabled), or the choices' configurations and
        local indices (by segments)."""
        width = int(np.diff(mdp.choice_starts).max())
        if mdp.n_configs * width <= 2 * mdp.n_choices:
            return 12 * width * mdp.n_configs + 10 * mdp.n_configs
        return 9 * mdp.n_choices

    def decide(self, q: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The optimal values of the first n configurations and their first optimal
        (local) choices, from `q`, the values of all their choices."""
        if self.table is not None:
            table = self.table[:, :n]
            for row, source in zip(table, self.source):
                np.take(q, source[:n], out=row, mode="clip")  # (unbuffered; all in range)
            best = table[0].copy()
            extreme = np.maximum if self.maximise else np.minimum
            for row in table[1:]:
                extreme(best, row, out=best)
            if np.isnan(best).any():
                chosen = table.argmax(0) if self.maximise else table.argmin(0)
            else:
                chosen = self._first_attaining(table, best)
            at = chosen.astype(np.intp)
            at *= self.table.shape[1]
            at += self.configs[:n]
            return self.table.reshape(-1)[at], chosen
        starts = self.starts[:n]
        best = (np.maximum if self.maximise else np.minimum).reduceat(q, starts)
        rows = len(q)
        hits = np.where(q == best[self.choice_config[:rows]], self.local_index[:rows],
                        np.iinfo(self.local_index.dtype).max)
        return best, np.minimum.reduceat(hits, starts)

    def _first_attaining(self, table: np.ndarray, best: np.ndarray) -> np.ndarray:
        """Per column of `table`, the first row equal to `best` (one exists): the count of
        rows before it, each row adding one where none so far was equal."""
        n = len(best)
        chosen = np.zeros(n, self.local_type)
        found, missed = self.found[:n], self.missed[:n]
        np.equal(table[0], best, out=found)
        for position in range(1, len(table)):
            np.logical_not(found, out=missed)
            np.add(chosen, missed, out=chosen, casting="unsafe")
            if position < len(table) - 1:
                np.equal(table[position], best, out=missed)
                found |= missed
        return chosen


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
    if keep_policy:
        dtype = np.int8 if np.diff(mdp.choice_starts).max() < 127 else np.int32
        policy = np.zeros((mdp.horizon_steps + 1, mdp.n_configs), dtype=dtype)
        decision = _decision(mdp, query.direction)

        def decide(tau: int, q: np.ndarray, n: int) -> np.ndarray:
            best, policy[tau, :n] = decision.decide(q, n)
            return best
        piece = None
    else:  # the values alone: one reduction over the choices, no table of them to keep
        policy = None
        reduce = np.maximum if query.direction is Direction.MAX else np.minimum
        starts = mdp.choice_starts

        def decide(tau: int, q: np.ndarray, n: int) -> np.ndarray:
            return reduce.reduceat(q, starts[:n])

        def piece(tau: int, q: np.ndarray, first: int, end: int, row: int) -> np.ndarray:
            return reduce.reduceat(q, starts[first:end] - row)

    trace = np.zeros(mdp.horizon_steps + 1) if initial_by_layer else None
    value, start = _sweep(mdp, query, decide, progress, trace, piece)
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

    def piece(tau: int, q: np.ndarray, first: int, end: int, row: int) -> np.ndarray:
        return q[firsts[first:end] - row + policy_at(tau)[first:end]]

    value, start = _sweep(mdp, query, decide, progress, piece=piece)
    return TimedSolution(value, start, None)


def _complemented(solution: TimedSolution) -> TimedSolution:
    trace = solution.initial_by_layer
    return TimedSolution(1.0 - solution.initial_value, 1.0 - solution.values_at_start,
                         solution.policy, None if trace is None else 1.0 - trace)


def _sweep(mdp: TimedMDP, query: Query, decide, progress,
           trace: np.ndarray | None = None, piece=None) -> tuple[float, np.ndarray]:
    """The backward sweep; `decide(τ, choice_values, n)` turns the choice values of the
    first n configurations into their values (layer τ needs only those, `engine.prefix`).
    `trace[τ]` receives the initial column's value of layer τ. Where the layers keep only
    prefixes, `piece(τ, choice_values, first, end, first_choice)` (if given) decides the
    configurations first..end-1 from their choices' values alone, so the choice values
    are made a piece at a time (`PrefixLayers.successor_pieces`), to the same values.

    Past a time bound nothing counts any more: those layers are 0 (a choice there keeps the
    default, stop). An outcome past the horizon ends the mission after a decision within it,
    so it reads the end value (the fill of the layers past H)."""
    horizon = mdp.horizon_steps
    last = horizon if query.upper is None else min(horizon, query.upper)
    lower = 0 if query.bound is None else query.bound.lower
    c, a = mdp.n_configs, mdp.n_chance
    end_value, target_value = query.end_value(), query.target_value()
    prefix = _prefixes(mdp)
    # Per layer, how many of the choices that earn, and of those that end at home, are in
    # its prefix (counted for all layers at once: one search of a scalar costs a pass).
    rewarded = None  # (what the choices that earn gain by the steps left, their counts)
    if query.kind is QueryKind.REWARD and query.reward is not None:  # (made before the
        earning = _earning(mdp, query.reward)                        # layers: below them)
        rewarded = (_masses(mdp, earning).gains(earning, query.reward),
                    np.searchsorted(earning, prefix.choices))
    layers = _layers(mdp, end_value)  # layers past H stay at the end value
    home = None  # the choices that end at home, where the target differs from the end's
    if query.home_choices is not None and query.home_value() != end_value:
        home = np.sort(np.asarray(query.home_choices, np.int64))
        homes = np.searchsorted(home, prefix.choices)
    for tau in range(horizon, -1, -1):
        layer = layers.layer(tau)
        if tau > last:
            layer[:] = 0.0
            if progress is not None:
                progress(horizon - tau + 1)
            continue
        layer[mdp.end_column] = end_value
        n, rows = int(prefix.configs[tau]), int(prefix.choices[tau])
        if piece is not None and isinstance(layers, PrefixLayers):
            # decided straight into the layer's row (the pieces read only later layers and
            # this one's end column): no array of the layer's values besides it
            best = layer[:n]
            for first, end, row, q in layers.successor_pieces(prefix.outcomes(rows), tau,
                                                              mdp.choice_starts, n):
                _choice_terms(q, row, rewarded, home, query, last - tau)
                best[first:end] = piece(tau, q, first, end, row)
        else:
            q = layers.successor_values(prefix.outcomes(rows), tau)
            if rewarded is not None:
                gains, paid = rewarded
                gains.add(q, int(paid[tau]), last - tau)
            if home is not None:
                q[home[:int(homes[tau])]] = query.home_value()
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
            chance = layer[c:c + drawn]  # (the product written into it: no array beside)
            drawn_values = product_into(prefix.chance_rows(drawn), layer[:c], chance)
            if drawn_values is not chance:  # (a small matrix's own product)
                chance[:] = drawn_values
        if trace is not None:
            trace[tau] = layer[mdp.initial]
        if progress is not None:
            progress(horizon - tau + 1)
    # (a sweep's own prefix layers hand their row over: no copy of it beside them)
    if isinstance(layers, PrefixLayers) and _SHARED.get(mdp) is None:
        start = layers.row_zero()
    else:
        start = layers.layer(0).copy()
    return float(start[mdp.initial]), start


def _choice_terms(q: np.ndarray, row: int, rewarded, home, query: Query,
                  steps_left: int) -> None:
    """Add to the choice values q (of choices row..row + len(q) - 1) the rewards of those
    that earn, within `steps_left`, and set those that end at home to its value."""
    end = row + len(q)
    if rewarded is not None:
        rewarded[0].add_within(q, row, end, steps_left)
    if home is not None:
        low, high = np.searchsorted(home, [row, end])
        q[home[low:high] - row] = query.home_value()
