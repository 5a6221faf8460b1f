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

from .csr import distinct, from_arrays, is_small, ranges, transposed_product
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
    direct = np.zeros(c, dtype=bool)
    indices = mdp.outcomes.indices
    for start in range(0, len(indices), 1 << 20):  # (all at once: 4 bytes an entry)
        targets = indices[start:start + (1 << 20)] % mdp.width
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
    # (in int32 where they fit: the classes live through the count, ring of 20 shelves
    # 5.3 bytes a configuration less at its peak)
    kind = np.int32 if mdp.n_chance + c < 2**31 else np.int64
    classes = classes.astype(kind)
    chance_class = np.full(mdp.n_chance, -1, dtype=kind)
    first = mdp.chance.indices[mdp.chance.indptr[:-1][whole]]
    chance_class[whole] = classes[first]
    return classes, chance_class


def _successor_pattern(mdp: TimedMDP, classes: np.ndarray, chance_class: np.ndarray):
    """Which (delay, class) each class can reach in one choice, chance nodes expanded:
    (matrix class × used pairs, each used pair as delay · n_classes + class).

    The (class, delay, class) triples are made a piece of configurations at a time, each
    piece's kept once as one integer key, so no array has an element per outcome entry of
    the whole model (ring_20 at 60 s: 121 bytes per configuration at the count's peak with
    the configurations' patterns made all at once)."""
    n_classes = int(classes.max()) + 1
    depth = mdp.max_delay + 1
    pairs = depth * n_classes
    index = np.int32 if max(mdp.n_configs, pairs) < 2**31 else np.int64
    assert n_classes * pairs < 2**63  # (a class and a pair in one key)
    keys = [distinct(np.sort(_piece_keys(mdp, classes, chance_class, configs, entries, pairs)))
            for configs, _, entries in _config_pieces(mdp)]
    key = _joined(keys)
    key.sort()
    if len(key) > 1:
        new = np.empty(len(key), bool)
        new[0] = True
        np.not_equal(key[1:], key[:-1], out=new[1:])
        key = key[new]
        del new
    source: np.ndarray = np.empty(len(key), index)
    pair: np.ndarray = np.empty(len(key), index)
    for start in range(0, len(key), 1 << 20):  # (at once: two arrays of 8 bytes a key)
        part = slice(start, start + (1 << 20))
        source[part], pair[part] = np.divmod(key[part], pairs)
    del key
    indptr = np.zeros(n_classes + 1, index)
    np.cumsum(np.bincount(source, minlength=n_classes), out=indptr[1:])
    del source
    occurs = np.zeros(pairs, dtype=bool)  # keep only the (delay, class) pairs used
    occurs[pair] = True
    used = np.flatnonzero(occurs).astype(index)
    del occurs
    # Each pair's rank among those used, found in them (a running count over every possible
    # pair, Δmax+1 a class, took 4 bytes a pair: uv_tiny at 10 min, a third of the count's
    # own arrays). (Ones in 32-bit floats: the sweep only asks which sums are not zero.)
    compact = np.searchsorted(used, pair).astype(index)
    del pair
    successors = from_arrays(np.ones(len(compact), np.float32), compact, indptr,
                             (n_classes, len(used)), is_small(mdp.outcomes))
    return successors, used


def _piece_keys(mdp: TimedMDP, classes: np.ndarray, chance_class: np.ndarray,
                configs: slice, entries: slice, pairs: int) -> np.ndarray:
    """source class · pairs + delay · n_classes + target class, for every outcome in time
    of the configurations `configs` (their outcome entries `entries`), chance nodes that
    are not one class expanded to their configurations' classes."""
    c, width = mdp.n_configs, mdp.width
    n_classes = pairs // (mdp.max_delay + 1)
    per_config = np.diff(mdp.outcomes.indptr[mdp.choice_starts[configs.start:configs.stop + 1]])
    source = np.repeat(classes[configs], per_config)
    delay, target = np.divmod(mdp.outcomes.indices[entries].astype(np.int64), width)
    in_time = target != mdp.end_column  # the end leads nowhere
    source, delay, target = source[in_time], delay[in_time], target[in_time]
    ends = np.empty(len(target), np.int64)
    direct = target < c
    ends[direct] = classes[target[direct]]
    ends[~direct] = chance_class[target[~direct] - c]
    split = ~direct
    split[split] = ends[split] < 0  # a chance node of several classes: expanded
    parts = [(source[~split], delay[~split], ends[~split])]
    if split.any():
        node = target[split] - c
        starts, counts = mdp.chance.indptr[node], np.diff(mdp.chance.indptr)[node]
        parts.append((np.repeat(source[split], counts), np.repeat(delay[split], counts),
                      classes[mdp.chance.indices[ranges(starts, counts)]]))
    return np.concatenate([s.astype(np.int64) * pairs + d * n_classes + e
                           for s, d, e in parts])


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
    successors, pairs = _successor_pattern(mdp, classes, chance_class)
    prefixes = class_prefixes(mdp, classes)
    future = np.zeros((depth, successors.shape[0]), dtype=bool)  # ring buffer: τ mod depth
    # The layer's buffers, reused: fresh ones each layer cost page faults (measured: a third
    # of the count's time in system calls at 20 min on uv_tiny).
    here = np.empty(successors.shape[0], dtype=bool)
    weights = np.empty(successors.shape[0], successors.data.dtype)
    mask = np.empty(len(classes), dtype=bool)
    width = successors.shape[0]
    ring = future.reshape(-1)
    # Each (δ, class) pair's cell of the ring at τ = 0, δ · width + class: the pair's own
    # number (plus a layer's shift: below two rings).
    where = pairs.astype(np.int32 if 2 * ring.size < 2**31 else np.int64, copy=False)
    del pairs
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
        # (flags, not the hits' positions: an int64 each was the count's peak, ring of 20
        # shelves 8 bytes a configuration)
        hit = transposed_product(successors, weights[:n]) != 0
        if mdp.horizon_steps - tau < mdp.max_delay:  # near the horizon: only what is in time
            hit &= where < (mdp.horizon_steps - tau + 1) * width  # (δ ≤ the steps left)
        at = where[hit]  # (δ, class) as a cell of the ring, shifted to layer τ
        at += tau % depth * width
        at[at >= ring.size] -= ring.size
        ring[at] = True


def _config_pieces(mdp: TimedMDP, entries: int = 1 << 16):
    """The configurations in pieces of about `entries` outcome entries (a configuration
    with more is a piece of its own): (their slice, their choices' slice, their entries'
    slice). A configuration's choices are consecutive rows, so its entries are one run of
    the outcomes' arrays."""
    starts, indptr = mdp.choice_starts, mdp.outcomes.indptr
    firsts = indptr[starts]  # (each configuration's first entry)
    bounds = distinct(np.append(np.searchsorted(firsts, np.arange(0, int(firsts[-1]),
                                                                  entries)), mdp.n_configs))
    del firsts
    for first, end in zip(bounds[:-1].tolist(), bounds[1:].tolist()):
        rows = slice(int(starts[first]), int(starts[end]))
        yield slice(first, end), rows, slice(int(indptr[rows.start]), int(indptr[rows.stop]))


def _sums(values: np.ndarray, counts: np.ndarray, dtype) -> np.ndarray:
    """Per group of `counts` consecutive values (a count may be 0), their sum."""
    out = np.zeros(len(counts), dtype)
    nonempty = counts > 0
    if nonempty.any():
        firsts = (np.cumsum(counts) - counts)[nonempty].astype(np.intp)
        out[nonempty] = np.add.reduceat(values, firsts, dtype=dtype)
    return out


class _FlatCounter:
    """Transitions per choice of the flat MDP, as a function of the slack H - τ.

    Everything is made a piece of configurations at a time, and only what the layers read
    is kept: per choice the most steps it can take (one byte), per configuration its
    transitions away from the horizon, and for the last Δmax layers its entries in time as
    (delay, weight) in the narrowest types that hold them (ring_20 at 60 s: the count's
    peak 148 bytes per configuration above the model before, with a float32 and an index
    per entry and three arrays per choice). Every sum is of whole numbers, in integers,
    so the counts are exact."""

    def __init__(self, mdp: TimedMDP):
        indices, width, end = mdp.outcomes.indices, mdp.width, mdp.end_column
        support = np.ones(width, np.int64)
        support[mdp.n_configs:end] = np.diff(mdp.chance.indptr)
        support[end] = 0  # counted with the overflow transition
        most = int(support.max(initial=1))
        weight_type = np.uint8 if most < 2**8 else np.uint16 if most < 2**16 else np.int64
        delay_type = (np.int8 if mdp.max_delay < 2**7 - 1 else np.int16
                      if mdp.max_delay < 2**15 - 1 else np.int64)
        # Per choice, the most steps it can take, or Δmax where it can end now (at the end
        # column): near the horizon (slack < Δmax) its flat row has an end transition where
        # this exceeds the slack.
        self.late: np.ndarray = np.zeros(mdp.n_choices, delay_type)
        # transitions, slack ≥ Δmax (a configuration's in int32: numpy sums them in int64)
        bound = (most + 1) * (mdp.outcomes.nnz + mdp.n_choices)
        self.config_far = np.zeros(mdp.n_configs, np.int32 if bound < 2**31 else np.int64)
        in_time = np.zeros(mdp.n_configs + 1, np.int64)  # then: each one's first entry
        starts, indptr = mdp.choice_starts, mdp.outcomes.indptr
        for configs, rows, entries in _config_pieces(mdp):
            delays, targets = np.divmod(indices[entries], width)
            ending = targets == end
            per_choice = np.diff(indptr[rows.start:rows.stop + 1])
            late = self.late[rows]
            late[:] = _max_per_group(delays, per_choice, delay_type)
            ends_now = _sums(ending, per_choice, np.int64) > 0
            late[ends_now] = mdp.max_delay
            per_config = np.diff(indptr[starts[configs.start:configs.stop + 1]])
            choices = np.diff(starts[configs.start:configs.stop + 1])
            # Away from the horizon: every outcome in time; only stop-like choices reach
            # the end.
            self.config_far[configs] = (_sums(support[targets], per_config, np.int64)
                                        + _sums(ends_now, choices, np.int64))
            in_time[configs.start + 1:configs.stop + 1] = _sums(~ending, per_config,
                                                                np.int64)
        np.cumsum(in_time, out=in_time)
        self.entry_starts = in_time.astype(np.int32 if in_time[-1] < 2**31 else np.int64)
        del in_time
        self.delays: np.ndarray = np.empty(int(self.entry_starts[-1]), delay_type)
        self.weights = np.empty(int(self.entry_starts[-1]), weight_type)
        for configs, _, entries in _config_pieces(mdp):
            delays, targets = np.divmod(indices[entries], width)
            kept = targets != end
            at = slice(int(self.entry_starts[configs.start]),
                       int(self.entry_starts[configs.stop]))
            self.delays[at] = delays[kept]
            self.weights[at] = support[targets[kept]]
        self.config_choices = np.diff(mdp.choice_starts).astype(np.int32)  # (sums: int64)
        self.prefix = LayerPrefixes(mdp)  # configurations reachable at τ lie in its prefix
        self.mdp = mdp

    def transitions(self, tau: int, here: np.ndarray) -> int:
        slack = self.mdp.horizon_steps - tau
        if slack >= self.mdp.max_delay:  # (integer sums: no BLAS in the hot loop)
            return int(self.config_far[here].sum())
        n, starts = int(self.prefix.configs[tau]), self.mdp.choice_starts
        in_time = to_end = 0
        for start in range(0, n, 1 << 16):  # (all at once: the count's peak, 5 MB at ring_20)
            stop = min(start + (1 << 16), n)
            first, last = int(self.entry_starts[start]), int(self.entry_starts[stop])
            active = np.repeat(here[start:stop], np.diff(self.entry_starts[start:stop + 1]))
            active &= self.delays[first:last] <= slack
            in_time += int(self.weights[first:last][active].sum(dtype=np.int64))
            first, last = int(starts[start]), int(starts[stop])
            active = np.repeat(here[start:stop], self.config_choices[start:stop])
            to_end += int(np.count_nonzero(active & (self.late[first:last] > slack)))
        return in_time + to_end


def _max_per_group(values: np.ndarray, counts: np.ndarray, dtype) -> np.ndarray:
    """Per group of `counts` consecutive values (a count may be 0: 0), their largest."""
    out = np.zeros(len(counts), dtype)
    nonempty = counts > 0
    if nonempty.any():
        firsts = (np.cumsum(counts) - counts)[nonempty].astype(np.intp)
        out[nonempty] = np.maximum.reduceat(values, firsts).astype(dtype)
    return out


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
