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

from .csr import from_arrays, from_coo, is_small, ranges, transposed_product, with_arrays
from .prefix import LayerPrefixes
from .timed import TimedMDP


@dataclass(frozen=True)
class ModelSize:
    states: int
    choices: int
    transitions: int


def _per_config_sums(mdp: TimedMDP, per_choice: np.ndarray) -> np.ndarray:
    """Per configuration, the sum over its choices (every configuration has one)."""
    if not mdp.n_configs:
        return np.zeros(0)
    return np.add.reduceat(per_choice, mdp.choice_starts[:-1])


def reach_classes(mdp: TimedMDP) -> tuple[np.ndarray, np.ndarray]:
    """A class id per configuration such that a class's configurations are always reachable
    at exactly the same times: those reached only through one chance node (never a direct
    target, not the start) form its class; every other configuration is a class of its own.
    Also, per chance node, its class if its whole support is that class, else -1.

    In the adaptive-difficulty models every difficulty at a location shares a class, so the
    forward sweep runs over (node, levels) instead of (node, levels, difficulty). Where the
    model knows its earliest arrivals, classes are numbered in that order: the classes a
    layer can reach are then a prefix (`class_prefixes`).
    """
    c = mdp.n_configs
    targets = mdp.outcomes.indices % mdp.width
    direct = np.zeros(c, dtype=bool)
    direct[targets[targets < c]] = True
    if mdp.initial < c:
        direct[mdp.initial] = True
    chance_row = np.repeat(np.arange(mdp.n_chance), np.diff(mdp.chance.indptr))
    owner = np.full(c, -1, dtype=np.int64)
    owner[mdp.chance.indices] = chance_row
    once = np.bincount(mdp.chance.indices, minlength=c) == 1
    shared = (owner >= 0) & once & ~direct
    key = np.where(shared, owner, mdp.n_chance + np.arange(c))
    used = np.zeros(mdp.n_chance + c, dtype=bool)
    used[key] = True
    classes = (np.cumsum(used) - 1)[key]  # dense ids in key order, without a sort
    if mdp.earliest is not None:  # number the classes by earliest arrival (see below)
        earliest = np.concatenate([mdp.chance_earliest, mdp.earliest])[np.flatnonzero(used)]
        rank = np.empty(len(earliest), dtype=np.int64)
        rank[np.argsort(earliest, kind="stable")] = np.arange(len(earliest))
        classes = rank[classes]
    whole = np.ones(mdp.n_chance, dtype=bool)
    np.logical_and.at(whole, chance_row, shared[mdp.chance.indices])
    chance_class = np.full(mdp.n_chance, -1, dtype=np.int64)
    first = mdp.chance.indices[mdp.chance.indptr[:-1][whole]]
    chance_class[whole] = classes[first]
    return classes, chance_class


def _successor_pattern(mdp: TimedMDP, classes: np.ndarray, chance_class: np.ndarray):
    """Which (delay, class) each class can reach in one choice, chance nodes expanded:
    (matrix class × used pairs, delay of each pair, class of each pair)."""
    c, width = mdp.n_configs, mdp.width
    n_classes = int(classes.max()) + 1
    # A configuration's choices are consecutive rows, so its entries are one run of the
    # outcomes' arrays: their columns, deduplicated per configuration, are its pattern.
    per_config = with_arrays(mdp.outcomes, np.ones(mdp.outcomes.nnz, dtype=bool),
                             mdp.outcomes.indices.copy(),
                             mdp.outcomes.indptr[mdp.choice_starts], (c, mdp.outcomes.shape[1]))
    per_config.sum_duplicates()
    index = np.int32 if max(c, n_classes * (mdp.max_delay + 1)) < 2**31 else np.int64
    in_time = per_config.indices % width != mdp.end_column  # the end leads nowhere
    source = np.repeat(np.arange(c, dtype=index), np.diff(per_config.indptr))[in_time]
    delay, target = np.divmod(per_config.indices[in_time], width)
    del per_config, in_time
    classes, chance_class = classes.astype(index), chance_class.astype(index)
    direct = target < c
    rows = [source[direct]]
    delays, ends = [delay[direct]], [classes[target[direct]]]
    chance = target >= c
    whole = np.zeros_like(chance)
    whole[chance] = chance_class[target[chance] - c] >= 0
    rows.append(source[whole])  # a chance node that is one class: no expansion
    delays.append(delay[whole])
    ends.append(chance_class[target[whole] - c])
    split = chance & ~whole
    del direct, chance, whole
    if split.any():
        node = target[split] - c
        starts, counts = mdp.chance.indptr[node], np.diff(mdp.chance.indptr)[node]
        rows.append(np.repeat(source[split], counts))
        delays.append(np.repeat(delay[split], counts))
        ends.append(classes[mdp.chance.indices[ranges(starts, counts)]])
        del node, starts, counts
    del source, delay, target, split
    # (The parts are freed as they are joined: the pattern's build is the count's peak.)
    sources = classes[_joined(rows)]
    cols: np.ndarray = _joined(delays).astype(index)
    cols *= n_classes
    cols += _joined(ends)
    wide = from_coo(np.ones(len(sources), dtype=bool), sources, cols,
                    (n_classes, (mdp.max_delay + 1) * n_classes), is_small(mdp.outcomes))
    del sources, cols
    wide.sum_duplicates()  # per-row sorts: far cheaper than one global unique
    occurs = np.zeros(wide.shape[1], dtype=bool)  # keep only the (delay, class) pairs used
    occurs[wide.indices] = True
    used = np.flatnonzero(occurs).astype(index)
    del occurs
    # Each pair's rank among those used, found in them (a running count over every possible
    # pair, Δmax+1 a class, took 4 bytes a pair: uv_tiny at 10 min, a third of the count's
    # own arrays). (Ones in 32-bit floats: the sweep only asks which sums are not zero.)
    compact = np.searchsorted(used, wide.indices).astype(index)
    successors = with_arrays(wide, np.ones(wide.nnz, np.float32), compact,
                             wide.indptr, (n_classes, len(used)))
    return successors, used // n_classes, used % n_classes


def _joined(parts: list[np.ndarray]) -> np.ndarray:
    """np.concatenate(parts), emptying the list (so each part is freed once copied)."""
    joined = np.concatenate(parts)
    parts.clear()
    return joined


def class_prefixes(mdp: TimedMDP, classes: np.ndarray) -> np.ndarray:
    """Per layer τ, how many classes (numbered by `reach_classes`) it can reach."""
    if mdp.earliest is None:
        n_classes = int(classes.max()) + 1 if len(classes) else 0
        return np.full(mdp.horizon_steps + 1, n_classes, dtype=np.int64)
    # (Correct for any numbering: the prefix of τ ends after the last class met by τ.)
    met = np.searchsorted(mdp.earliest, np.arange(mdp.horizon_steps + 1), side="right")
    last = np.maximum.accumulate(classes) + 1 if len(classes) else np.zeros(1, np.int64)
    return np.where(met > 0, last[np.maximum(met - 1, 0)], 0)


def reachable_layers(mdp: TimedMDP, visit: Callable[[int, np.ndarray], None]) -> None:
    """Call visit(τ, reachable_config_mask) for τ = 0..H in increasing order (the mask is
    reused: it holds during the call only)."""
    depth = mdp.max_delay + 1
    classes, chance_class = reach_classes(mdp)
    successors, delays, targets = _successor_pattern(mdp, classes, chance_class)
    prefixes = class_prefixes(mdp, classes)
    future = np.zeros((depth, successors.shape[0]), dtype=bool)  # ring buffer: τ mod depth
    # The layer's buffers, reused: fresh ones each layer cost page faults (measured: a third
    # of the count's time in system calls at 20 min on uv_tiny).
    here = np.empty(successors.shape[0], dtype=bool)
    weights = np.empty(successors.shape[0], successors.data.dtype)
    mask = np.empty(len(classes), dtype=bool)
    width = successors.shape[0]
    ring = future.reshape(-1)
    # Each (δ, class) pair's cell of the ring at τ = 0 (plus a layer's shift: below two rings).
    where = delays.astype(np.int32 if 2 * ring.size < 2**31 else np.int64) * width + targets
    del targets
    if mdp.initial < mdp.n_configs:
        future[0, classes[mdp.initial]] = True
    else:
        row = mdp.initial - mdp.n_configs
        first = mdp.chance.indices[mdp.chance.indptr[row]:mdp.chance.indptr[row + 1]]
        future[0, classes[first]] = True
    for tau in range(mdp.horizon_steps + 1):
        here[:] = future[tau % depth]
        future[tau % depth] = False
        visit(tau, np.take(here, classes, out=mask))
        # (Measured: a CSC product is faster than gathering the reachable rows' successors,
        # 2x at 12M states; only the classes layer τ can reach take part.)
        n = int(prefixes[tau])
        weights[:n] = here[:n]
        hit = np.flatnonzero(transposed_product(successors, weights[:n]))
        if mdp.horizon_steps - tau < mdp.max_delay:  # near the horizon: only what is in time
            hit = hit[delays[hit] <= mdp.horizon_steps - tau]
        at = where[hit]  # (δ, class) as a cell of the ring, shifted to layer τ
        at += tau % depth * width
        at[at >= ring.size] -= ring.size
        ring[at] = True


def _row_pieces(indptr: np.ndarray, chunk: int = 1 << 16):
    """The rows of a CSR in pieces: (their slice, their entries' slice, the first entry within
    the piece of each non-empty one as intp, which are non-empty). In pieces, a reduceat
    does not copy the whole row pointer to intp, nor are all the entries' delays and
    targets made at once (ring_20 at 50 s: 10 and 17 MB at the count's peak)."""
    rows = len(indptr) - 1
    for start in range(0, rows, chunk):
        stop = min(start + chunk, rows)
        low = int(indptr[start])
        nonempty = indptr[start + 1:stop + 1] > indptr[start:stop]
        firsts = (indptr[start:stop] - low)[nonempty].astype(np.intp)
        yield slice(start, stop), slice(low, int(indptr[stop])), firsts, nonempty


class _FlatCounter:
    """Transitions per choice of the flat MDP, as a function of the slack H - τ."""

    def __init__(self, mdp: TimedMDP):
        indices, indptr, width = mdp.outcomes.indices, mdp.outcomes.indptr, mdp.width
        support = np.ones(width)
        support[mdp.n_configs:mdp.end_column] = np.diff(mdp.chance.indptr)
        support[mdp.end_column] = 0  # counted with the overflow transition
        # Whole numbers: in 32-bit floats while every sum of them is below 2**24 (exact),
        # which halves the largest array the count keeps.
        exact_in_single = len(indices) * float(support.max(initial=1)) < 2**24
        support = support.astype(np.float32 if exact_in_single else float)
        n = mdp.n_choices
        delay_type = (np.int8 if mdp.max_delay < 2**7 - 1 else np.int16
                      if mdp.max_delay < 2**15 - 1 else indices.dtype)
        # Per choice, the most steps it can take, or Δmax where it can end now (at the end
        # column): near the horizon (slack < Δmax) its flat row has an end transition where
        # this exceeds the slack (one small array for two).
        self.late = np.zeros(n, delay_type)
        ends_now = np.zeros(n, bool)
        weight_sums = np.zeros(n, support.dtype)
        # Per configuration, its choices' entries in time by delay (`by_delay`, for the last
        # Δmax layers): the entries to the end column weigh nothing, so they are left out
        # (ring_20: half).
        kept = np.zeros(n + 1, indptr.dtype)
        for rows, entries, firsts, nonempty in _row_pieces(indptr):
            if not len(firsts):
                continue
            delays, targets = np.divmod(indices[entries], width)
            ending = targets == mdp.end_column
            for total, values, reduce in ((self.late, delays, np.maximum),
                                          (ends_now, ending, np.logical_or),
                                          (weight_sums, support[targets], np.add),
                                          (kept[1:], ~ending, np.add)):
                piece = total[rows]
                piece[nonempty] = reduce.reduceat(values, firsts, dtype=total.dtype)
        # Away from the horizon: every outcome in time; only stop-like choices reach the end.
        # (Sums of whole numbers, exact in any order: per configuration over its choices;
        # made before the delays by configuration, so the per-choice sums are gone by then.)
        per_choice = weight_sums  # (in the weights' type: the same bound holds)
        per_choice += ends_now
        self.config_far = np.rint(_per_config_sums(mdp, per_choice)).astype(np.int32)
        del per_choice, weight_sums
        self.late[ends_now] = mdp.max_delay
        del ends_now
        np.cumsum(kept, out=kept)
        by_delays = np.empty(int(kept[-1]), indptr.dtype)
        by_weights = np.empty(int(kept[-1]), support.dtype)
        for rows, entries, _, _ in _row_pieces(indptr):
            delays, targets = np.divmod(indices[entries], width)
            in_time = targets != mdp.end_column
            at = slice(int(kept[rows.start]), int(kept[rows.stop]))
            by_delays[at] = delays[in_time]
            by_weights[at] = support[targets[in_time]]
        # (A configuration's choices are consecutive rows: one row of it for all of them.)
        self.by_delay = from_arrays(by_weights, by_delays, kept[mdp.choice_starts],
                                    (mdp.n_configs, mdp.max_delay + 1), is_small(mdp.outcomes))
        del kept
        self.config_choices = np.diff(mdp.choice_starts).astype(np.int32)  # (sums: int64)
        self.prefix = LayerPrefixes(mdp)  # configurations reachable at τ lie in its prefix
        self.mdp = mdp

    def transitions(self, tau: int, here: np.ndarray) -> int:
        slack = self.mdp.horizon_steps - tau
        if slack >= self.mdp.max_delay:  # (integer sums: no BLAS in the hot loop)
            return int(self.config_far[here].sum())
        n, starts = int(self.prefix.configs[tau]), self.mdp.choice_starts
        in_time = transposed_product(self.by_delay, here[:n].astype(self.by_delay.data.dtype)
                                     )[:slack + 1].sum()
        to_end = 0
        for start in range(0, n, 1 << 16):  # (all at once: the count's peak, 5 MB at ring_20)
            stop = min(start + (1 << 16), n)
            first, last = int(starts[start]), int(starts[stop])
            active = np.repeat(here[start:stop], self.config_choices[start:stop])
            to_end += int(np.count_nonzero(active & (self.late[first:last] > slack)))
        return int(round(in_time)) + to_end


def model_size(mdp: TimedMDP, progress: Callable[[int], None] | None = None) -> ModelSize:
    """States, choices and transitions of the equivalent flat MDP; `progress(layers done)`
    is called after each time layer."""
    counters: list[_FlatCounter] = []  # made at the first layer, once the successor
    totals = np.zeros(3, dtype=np.int64)  # pattern's build (the count's peak) is over

    def visit(tau: int, here: np.ndarray) -> None:
        if not counters:
            counters.append(_FlatCounter(mdp))
        counter = counters[0]
        totals[0] += np.count_nonzero(here)
        totals[1] += int(counter.config_choices[here].sum())
        totals[2] += counter.transitions(tau, here)
        if progress is not None:
            progress(tau + 1)

    reachable_layers(mdp, visit)
    states, choices, transitions = (int(x) + 1 for x in totals)  # the end state, its self-loop
    if mdp.initial >= mdp.n_configs:  # a start that draws its difficulty: one more state
        support = int(np.diff(mdp.chance.indptr)[mdp.initial - mdp.n_configs])
        states, choices, transitions = states + 1, choices + 1, transitions + support
    return ModelSize(states, choices, transitions)
