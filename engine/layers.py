"""The value layers of the backward sweep (`engine.sweep`).

Layer τ depends only on layers τ+1..τ+Δmax, so only Δmax+1 layers of values are needed at
once: a sliding window of up to 2(Δmax+1) rows, or on large models a ring of Δmax+1 rows,
keeps memory at O(Δmax · width) instead of O(H · width); where the model knows its earliest
arrivals, large models keep only each layer's prefix (`PrefixLayers`). All offer `layer(τ)`
(the row to write layer τ's values into), `successor_values(outcomes, τ)` (a prefix of
the model's outcomes times layers τ..τ+Δmax) and `reset(fill)` (as made anew, for the next
sweep of the same model: no new buffers to allocate and fault in).
"""
from __future__ import annotations

from collections import deque
from typing import TypeAlias
from weakref import WeakKeyDictionary

import numpy as np

from .csr import Matrix, entry_values, from_arrays, is_small, with_arrays
from .timed import TimedMDP

__all__ = ["PREFIX_BYTES", "SLIDING_BYTES", "LayerRing", "PrefixLayers", "SlidingLayers",
           "ValueLayers", "prefix_layers_for", "product_into", "share_entry_codes",
           "sweeps_by_prefixes",
           "value_layers", "value_layers_bytes"]


# Where two windows of layers take more than this, the sweep keeps one (`LayerRing`):
# below it the sliding window's copies cost less time than the ring's rotated columns
# (measured: uv_tiny at 20 min, 44 MB of layers, solves 20% faster sliding).
SLIDING_BYTES = 128 * 2**20
# Where the model knows its earliest arrivals and two windows take more than this, the
# sweep keeps only each layer's prefix (`PrefixLayers`): as fast as the window from there on
# and a fraction of its memory (measured: library_10 at 100 s, a 92 MB window, 0.25 s
# either way, 29 MB of prefixes), slower below (uv_tiny at 10 min, 38 MB: 0.20 s sliding,
# 0.28 s by prefixes).
PREFIX_BYTES = 48 * 2**20
# The entry codes are turned into offsets this many at a time: a take of all of them at once
# copies the codes to a full-size intp array and buffers its output (ring_20 at 50 s: 26 MB
# at the solve's peak), and in pieces that stay in cache it is about 2.5x faster.
TAKE_CHUNK = 1 << 16
# Large models' choice values are made this many rows at a time, so the entries' moved
# columns are kept for one piece only (ring_20 at 50 s: 8.5 MB less at the solve's peak).
PIECE_ROWS = 1 << 16


ValueLayers: TypeAlias = "SlidingLayers | LayerRing | PrefixLayers"


def value_layers(mdp: TimedMDP, fill: float) -> ValueLayers:
    """The value layers of a sweep, all at `fill` (the value past the horizon)."""
    return _layers_class(mdp)(mdp, fill)


def value_layers_bytes(mdp: TimedMDP) -> int:
    """The bytes the buffers of `value_layers(mdp, ...)` take (the entry codes of
    `PrefixLayers` not counted: they are kept per model, not per sweep)."""
    return _layers_class(mdp).bytes_for(mdp)


def sweeps_by_prefixes(mdp: TimedMDP) -> bool:
    """Whether the sweeps of `mdp` keep `PrefixLayers` (its large reachable models'), which
    read the outcomes a piece of rows at a time (a coded matrix's values decoded by
    pieces, `engine.csr.CodedCsr`)."""
    return _layers_class(mdp) is PrefixLayers


def share_entry_codes(mdp: TimedMDP) -> None:
    """Make now the entry codes that the model's `PrefixLayers` read (if it has those), so
    that worker processes forked after this share one copy instead of each making its
    own (a pass over the entries and a byte each)."""
    if _layers_class(mdp) is PrefixLayers:
        _entry_codes(mdp)


def prefix_layers_for(width: int, horizon_steps: int, max_delay: int) -> bool:
    """Whether a model of this width, horizon and longest delay that knows its earliest
    arrivals is swept by `PrefixLayers` (`sweeps_by_prefixes`), before the model is made."""
    return _sliding_bytes(width, horizon_steps, max_delay) > PREFIX_BYTES


def _sliding_bytes(width: int, horizon_steps: int, max_delay: int) -> int:
    return min(horizon_steps + max_delay + 1, 2 * (max_delay + 1)) * width * 8


def _layers_class(mdp: TimedMDP) -> type[SlidingLayers | LayerRing | PrefixLayers]:
    sliding = _sliding_bytes(mdp.width, mdp.horizon_steps, mdp.max_delay)
    known = mdp.earliest is not None and mdp.chance_earliest is not None
    if known and sliding > PREFIX_BYTES:
        return PrefixLayers
    return SlidingLayers if sliding <= SLIDING_BYTES else LayerRing


class SlidingLayers:
    """Value rows for absolute layers; keeps the newest `depth` layers while sweeping down
    in a window of up to twice that, slid down (copied) when it runs out.

    Where the model knows its earliest arrivals, a slide copies only each layer's prefix
    (`engine.prefix`: the configurations and chance nodes with e ≤ τ, and the end column),
    all that the sweep reads of it; the rest of a row holds no meaningful value."""

    def __init__(self, mdp: TimedMDP, fill: float):
        self.depth = mdp.max_delay + 1
        self.total = mdp.horizon_steps + self.depth  # layers 0 .. H + Δmax
        self.size = self.rows_for(mdp)
        self.rows = np.empty((self.size, mdp.width))
        self.products = np.empty(mdp.outcomes.shape[0])
        self.horizon, self.n_configs, self.end = mdp.horizon_steps, mdp.n_configs, mdp.end_column
        self.prefixes: tuple[np.ndarray, np.ndarray] | None = None  # (configs, chance) by τ
        if mdp.earliest is not None and mdp.chance_earliest is not None:
            taus = np.arange(self.horizon + 1)
            self.prefixes = (np.searchsorted(mdp.earliest, taus, side="right"),
                             np.searchsorted(mdp.chance_earliest, taus, side="right"))
        self.reset(fill)

    def reset(self, fill: float) -> None:
        self.base = self.total - self.size
        self.rows.fill(fill)

    @classmethod
    def bytes_for(cls, mdp: TimedMDP) -> int:
        """The rows and the products' buffer."""
        return 8 * (cls.rows_for(mdp) * mdp.width + mdp.outcomes.shape[0])

    @staticmethod
    def rows_for(mdp: TimedMDP) -> int:
        # A slide copies Δmax rows every Δmax+1 layers (measured: less slack costs time).
        return min(mdp.horizon_steps + mdp.max_delay + 1, 2 * (mdp.max_delay + 1))

    def layer(self, tau: int) -> np.ndarray:
        if tau < self.base:
            self._slide(tau)
        return self.rows[tau - self.base]

    def successor_values(self, outcomes: Matrix, tau: int) -> np.ndarray:
        """`outcomes` (a prefix of the model's rows) times layers τ..τ+Δmax."""
        if tau < self.base:
            self._slide(tau)
        start = tau - self.base
        return product_into(outcomes, self.rows[start:start + self.depth].reshape(-1),
                        self.products)

    def _slide(self, tau: int) -> None:
        keep = self.depth - 1  # layers τ+1 .. τ+Δmax stay alive
        new_base = max(0, tau + self.depth - self.size)
        offset = self.base - new_base
        if self.prefixes is None:
            self.rows[offset:offset + keep] = self.rows[:keep]
        else:  # each layer's prefix, the last first (rows may overlap: moved up, as memmove)
            configs, chance = self.prefixes
            for row in range(keep - 1, -1, -1):
                layer = self.base + row
                source, target = self.rows[row], self.rows[offset + row]
                if layer > self.horizon:
                    target[:] = source
                    continue
                nc, na = int(configs[layer]), int(chance[layer])
                target[:nc] = source[:nc]
                target[self.n_configs:self.n_configs + na] = source[self.n_configs:
                                                                    self.n_configs + na]
                target[self.end] = source[self.end]
        self.base = new_base


class LayerRing:
    """Value rows of the Δmax+1 newest layers while sweeping down: layer τ lives in row
    τ mod (Δmax+1), so nothing is copied and only the layers a choice can reach are kept.

    Layers τ..τ+Δmax are the ring rotated by τ mod (Δmax+1) rows; `successor_values`
    multiplies by the outcomes with their columns rotated the same way instead of
    rotating the values. The product sums each row's entries in the same order as the
    unrotated product, so the values are the same to the last bit.
    """

    def __init__(self, mdp: TimedMDP, fill: float):
        self.depth = mdp.max_delay + 1
        self.width = mdp.width
        self.rows = np.full((self.depth, mdp.width), fill)
        self.flat = self.rows.reshape(-1)
        self.products = np.empty(mdp.outcomes.shape[0])
        span = self.depth * self.width
        fits = 2 * span < np.iinfo(mdp.outcomes.indices.dtype).max
        self.rotated = np.empty(mdp.outcomes.nnz, mdp.outcomes.indices.dtype if fits
                                else np.int64)

    def reset(self, fill: float) -> None:
        self.rows.fill(fill)

    @staticmethod
    def bytes_for(mdp: TimedMDP) -> int:
        """The ring, the products' buffer and the rotated columns (at most 8 bytes each)."""
        return 8 * ((mdp.max_delay + 1) * mdp.width + mdp.outcomes.shape[0]
                    + mdp.outcomes.nnz)

    def layer(self, tau: int) -> np.ndarray:
        return self.rows[tau % self.depth]

    def successor_values(self, outcomes: Matrix, tau: int) -> np.ndarray:
        """`outcomes` (a prefix of the model's rows) times layers τ..τ+Δmax."""
        shift = tau % self.depth
        if shift == 0:
            return product_into(outcomes, self.flat, self.products)
        span = self.depth * self.width
        rotated = self.rotated[:outcomes.nnz]
        np.add(outcomes.indices, shift * self.width, out=rotated)
        np.subtract(rotated, span, out=rotated, where=rotated >= span)
        turned = with_arrays(outcomes, outcomes.data, rotated, outcomes.indptr, outcomes.shape)
        return product_into(turned, self.flat, self.products)


class PrefixLayers:
    """Layers that keep only their prefix, for models that know their earliest arrivals.

    Layer τ is read only at configurations and chance nodes with e ≤ τ and at the end
    column (`engine.prefix`), so once written it is stored as those pieces, each for as
    long as an entry can still read it: the configurations' piece for the longest delay of
    an entry into a configuration, the chance nodes' and the end's for the longest delay of
    an entry into those (a mission's moves into configurations take a few steps, its
    services into chance nodes up to Δmax: ring of 20 shelves, 4 and 26). Each kind of
    piece lives in a circular buffer of its own (`_Pieces`). The layer being written is a
    full-width row (`layer(τ)`, as the other layers give), stored when the sweep asks for
    the next one. Layers past the horizon are one cell at the fill value.

    All that the products read lives in one buffer, `values` = [the end of the layer being
    written | the one cell past the horizon | stored configurations | stored chance nodes
    and ends] (an entry of no delay leads to the end: every action takes a step), so
    `successor_values` is one product as with the other layers: each entry's column
    δ·width + j moves by an offset that depends only on (δ, kind of j) at layer τ, `code` =
    3δ + kind (configuration, chance node, end). The product sums each row's entries in the
    same order over the same values, so the values are the same to the last bit.
    """

    CONFIG, CHANCE, END = 0, 1, 2

    def __init__(self, mdp: TimedMDP, fill: float):
        assert mdp.earliest is not None and mdp.chance_earliest is not None
        self.depth = mdp.max_delay + 1
        self.horizon = mdp.horizon_steps
        self.width, self.n_configs, self.end = mdp.width, mdp.n_configs, mdp.end_column
        taus = np.arange(self.horizon + 1)
        self.configs = np.searchsorted(mdp.earliest, taus, side="right")
        self.chance = np.searchsorted(mdp.chance_earliest, taus, side="right")
        codes = _entry_codes(mdp)
        reach_configs, reach_chance = codes.reach()
        low = 2  # (the end of the layer being written, the cell past the horizon)
        size_configs = self.stored_bytes(self.configs, reach_configs) // 8
        self.stored_configs = _Pieces(low, low + size_configs, reach_configs)
        size_chance = self.stored_bytes(self.chance + 1, reach_chance) // 8
        self.stored_chance = _Pieces(low + size_configs, low + size_configs + size_chance,
                                     reach_chance)
        self.values = np.empty(low + size_configs + size_chance)
        self.scratch = np.empty(self.width)  # (apart: a sweep may hand it over, `row_zero`)
        self.current: int | None = None
        self.reset(fill)
        self.code = codes.code
        self.rows_total = mdp.outcomes.shape[0]
        self.deltas = np.arange(self.depth)
        big = len(self.values) + (self.depth + 1) * self.width >= 2**31
        self.position_type = np.int64 if big else mdp.outcomes.indices.dtype
        self.positions = np.empty(_most_entries(mdp.outcomes), self.position_type)
        self._products: np.ndarray | None = None  # (made for a whole layer's product only)
        self.piece = np.empty(0)  # one piece's choice values (`successor_pieces`)

    @property
    def products(self) -> np.ndarray:
        """A value per choice: where a whole layer's choice values are asked for at once
        (the sweeps that keep a policy); the others take them piece by piece."""
        if self._products is None:
            self._products = np.empty(self.rows_total)
        return self._products

    def reset(self, fill: float) -> None:
        self.values[:2] = fill  # the end being written, past the horizon
        self.scratch[:] = fill
        self.stored_configs.reset(self.horizon)
        self.stored_chance.reset(self.horizon)
        self.current = None

    @classmethod
    def bytes_for(cls, mdp: TimedMDP) -> int:
        """The row being written, the values (its end, the cell past the horizon and the
        stored pieces), the offsets, the products' buffer and the moved columns (at most 8
        bytes each)."""
        assert mdp.earliest is not None and mdp.chance_earliest is not None
        taus = np.arange(mdp.horizon_steps + 1)
        configs = np.searchsorted(mdp.earliest, taus, side="right")
        chance = np.searchsorted(mdp.chance_earliest, taus, side="right")
        reach_configs, reach_chance = _entry_codes(mdp).reach()
        return (8 * (mdp.width + 2) + cls.stored_bytes(configs, reach_configs)
                + cls.stored_bytes(chance + 1, reach_chance)
                + 8 * (2 * len(taus) + mdp.outcomes.shape[0] + _most_entries(mdp.outcomes)))

    @staticmethod
    def stored_bytes(sizes: np.ndarray, reach: int) -> int:
        """A circular buffer for pieces of these sizes (non-decreasing in τ), each kept while
        the `reach` layers below it may read it: the most that `reach` consecutive pieces
        take, plus the largest (what a wrap may leave unused: with the sizes falling as
        they are stored, that always leaves room). None kept where `reach` is 0."""
        if not len(sizes) or reach < 1:
            return 0
        window = np.convolve(sizes, np.ones(reach, np.int64))
        return 8 * int(window.max() + sizes[-1])

    def layer(self, tau: int) -> np.ndarray:
        if self.current is not None and tau < self.current:
            self._store(self.current)
        self.current = tau
        return self.scratch

    def row_zero(self) -> np.ndarray:
        """Layer 0's row itself, for a sweep whose layers are done with (no copy of it
        beside the stored layers at the sweep's end: ring of 20 shelves, 10.6 bytes a
        configuration); the layers are not to be used again."""
        return self.scratch

    def _store(self, tau: int) -> None:
        """Keep layer τ's pieces (the sweep moves on to τ - 1): the configurations' values,
        then the chance nodes' with the end's, each where an entry can still read it."""
        nc, na = int(self.configs[tau]), int(self.chance[tau])
        piece = self.stored_configs.store(self.values, tau, nc)
        if piece is not None:
            piece[:] = self.scratch[:nc]
        piece = self.stored_chance.store(self.values, tau, na + 1)
        if piece is not None:
            piece[:na] = self.scratch[self.n_configs:self.n_configs + na]
            piece[-1] = self.scratch[self.end]

    def _offsets(self, tau: int) -> tuple[np.ndarray, int | None]:
        """Per entry code 3δ + kind, what moves its column δ·width + j to its value: layer τ's
        end is at 0, a stored layer's pieces where they are (configurations, chance nodes
        less n_configs, end less its column; those no entry reads any more at a place they
        no longer hold); and the least code past the horizon (None: none is), whose entries
        read the one cell at 1 (`_moved`)."""
        later = np.minimum(tau + self.deltas, self.horizon)
        na = self.chance[later]
        configs, chance = self.stored_configs.offset[later], self.stored_chance.offset[later]
        table = np.stack([configs, chance - self.n_configs, chance + na - self.end], 1)
        table[0] = -self.end  # (in layer τ itself the end alone, at 0: δ ≥ 1 but to the end)
        table[tau + self.deltas > self.horizon] = 1
        table -= (self.deltas * self.width)[:, None]
        past = 3 * (self.horizon - tau + 1) if tau + self.depth - 1 > self.horizon else None
        return table.reshape(-1).astype(self.position_type), past

    def successor_values(self, outcomes: Matrix, tau: int) -> np.ndarray:
        """`outcomes` (a prefix of the model's rows) times layers τ..τ+Δmax, PIECE_ROWS rows
        at a time (scipy's matrices; a small one in one piece), into the layers' own buffer
        (valid until the next call)."""
        rows, indptr, offsets = outcomes.shape[0], outcomes.indptr, self._offsets(tau)
        self.values[0] = self.scratch[self.end]
        shape = (rows, len(self.values))
        if is_small(outcomes) or rows <= PIECE_ROWS:
            moved = self._moved(outcomes, *offsets, 0, outcomes.nnz, indptr, shape)
            return product_into(moved, self.values, self.products)
        values = self.products[:rows]
        for start in range(0, rows, PIECE_ROWS):
            stop = min(start + PIECE_ROWS, rows)
            low, high = int(indptr[start]), int(indptr[stop])
            piece = self._moved(outcomes, *offsets, low, high, indptr[start:stop + 1] - low,
                                (stop - start, len(self.values)))
            part = values[start:stop]
            product = product_into(piece, self.values, part)
            if product is not part:  # (made by scipy's own product)
                part[:] = product
        return values

    def successor_pieces(self, outcomes: Matrix, tau: int, starts: np.ndarray, n: int):
        """`successor_values` for the first n configurations (`starts`: their first choices)
        a piece of configurations at a time, so that no value per choice of the whole layer
        is kept (ring of 40 shelves: 8 of the solve's 360 bytes per configuration): yields
        (first configuration, end, first choice, the piece's choice values), the values
        valid until the next piece. The same products, row by row, as `successor_values`."""
        indptr, offsets = outcomes.indptr, self._offsets(tau)
        self.values[0] = self.scratch[self.end]
        bounds = _config_pieces(starts, n)
        for first, end in zip(bounds[:-1], bounds[1:]):
            low_row, high_row = int(starts[first]), int(starts[end])
            low, high = int(indptr[low_row]), int(indptr[high_row])
            if high - low > len(self.positions):
                self.positions = np.empty(high - low, self.position_type)
            if high_row - low_row > len(self.piece):
                self.piece = np.empty(max(high_row - low_row, PIECE_ROWS))
            piece = self._moved(outcomes, *offsets, low, high,
                                indptr[low_row:high_row + 1] - low,
                                (high_row - low_row, len(self.values)))
            part = self.piece[:high_row - low_row]
            product = product_into(piece, self.values, part)
            if product is not part:  # (made by scipy's own product)
                part[:] = product
            yield int(first), int(end), low_row, part

    def _moved(self, outcomes: Matrix, offsets: np.ndarray, past: int | None, low: int,
               high: int, indptr: np.ndarray, shape: tuple[int, int]) -> Matrix:
        """The entries low..high of `outcomes` with their columns moved to their values (those
        of codes from `past` on to the one cell past the horizon: every layer there holds
        the fill, so one cell instead of a row of them)."""
        positions = self.positions[:high - low]
        for start in range(low, high, TAKE_CHUNK):  # (one take would copy the codes to intp)
            part = slice(start, min(start + TAKE_CHUNK, high))
            moved = positions[part.start - low:part.stop - low]
            code = self.code[part]
            np.take(offsets, code, out=moved, mode="clip")  # (unbuffered)
            moved += outcomes.indices[part]
            if past is not None:
                moved[code >= past] = 1
        values = entry_values(outcomes, low, high)  # (a coded matrix's: decoded)
        if indptr is outcomes.indptr:
            return with_arrays(outcomes, values, positions, indptr, shape)
        return from_arrays(values, positions, indptr, shape, small=False)


class _Pieces:
    """One kind of the stored layers' pieces (`PrefixLayers`) in values[low:top], a
    circular buffer: layer τ's piece is kept while the sweep is at τ - `reach` or later."""

    def __init__(self, low: int, top: int, reach: int):
        self.low, self.top, self.reach = low, top, reach
        self.live: deque[tuple[int, int, int]] = deque()  # (τ, start, end), oldest first
        self.offset = np.zeros(0, np.int64)  # of each layer's piece in the values

    def reset(self, horizon: int) -> None:
        self.live.clear()
        self.offset = np.zeros(horizon + 1, np.int64)

    def store(self, values: np.ndarray, tau: int, size: int) -> np.ndarray | None:
        """Room for layer τ's piece of `size` values (None where no entry reads it), the
        pieces the sweep at τ - 1 reads no more dropped."""
        if self.reach < 1:
            return None
        while self.live and self.live[0][0] > tau + self.reach - 1:
            self.live.popleft()
        start = self._place(size)
        self.offset[tau] = start
        self.live.append((tau, start, start + size))
        return values[start:start + size]

    def _place(self, size: int) -> int:
        if not self.live:
            return self.low
        oldest, newest = self.live[0][1], self.live[-1][2]
        if self.live[-1][1] >= oldest:  # one run [oldest, newest): room after it, or wrap
            if self.top - newest >= size:
                return newest
            free = oldest - self.low
        else:  # wrapped: room between the newest and the oldest
            free = oldest - newest
        if free < size:
            raise AssertionError("prefix layers: the circular buffer is too small")
        return self.low if self.live[-1][1] >= oldest else newest


def _config_pieces(starts: np.ndarray, n: int) -> np.ndarray:
    """The bounds of pieces of the first n configurations with about PIECE_ROWS choices
    each (a configuration with more is a piece of its own)."""
    rows = int(starts[n])
    cuts = np.searchsorted(starts[:n + 1], np.arange(0, rows, PIECE_ROWS))
    bounds = np.append(cuts, n)
    keep = np.ones(len(bounds), bool)
    keep[1:] = bounds[1:] != bounds[:-1]
    return bounds[keep]


def _most_entries(outcomes: Matrix) -> int:
    """The most entries that `PrefixLayers.successor_values` moves at once: all of a small
    matrix's, else the most of any PIECE_ROWS rows (or of a prefix of at most that many)."""
    rows = outcomes.shape[0]
    if is_small(outcomes) or rows <= PIECE_ROWS:
        return outcomes.nnz
    return int(np.diff(outcomes.indptr[np.r_[0:rows:PIECE_ROWS, rows]]).max())


def product_into(outcomes: Matrix, values: np.ndarray, out: np.ndarray) -> np.ndarray:
    """`outcomes @ values`, for scipy's matrices into the first rows of `out` (valid until
    the next product; `out` itself where it has as many rows): scipy makes a new array for
    every product, and one of a megabyte or more is mapped and faulted in afresh each time
    (the command line has glibc map every such allocation), at 10 min a third of a
    multi-objective query's CPU time. The same kernel on zeros, so the same values to the
    last bit."""
    if is_small(outcomes) or outcomes.data.dtype != np.float64 or values.dtype != np.float64:
        return outcomes @ values
    try:
        from scipy.sparse import _sparsetools
        matvec = _sparsetools.csr_matvec
    except (ImportError, AttributeError):  # another scipy: its own product
        return outcomes @ values
    rows = outcomes.shape[0]
    result = out if len(out) == rows else out[:rows]
    result.fill(0.0)
    matvec(rows, outcomes.shape[1], outcomes.indptr, outcomes.indices, outcomes.data,
           values, result)
    return result


# The entry codes of the models swept so far, while they live: a model is often swept
# several times (its properties, a multi-objective query), and the codes cost a pass over
# its entries (one byte each to keep).
_CODES: WeakKeyDictionary[TimedMDP, _EntryCodes] = WeakKeyDictionary()


class _EntryCodes:
    """3δ + kind of every outcome entry (kind: configuration 0, chance node 1, end 2), and
    the longest delay of an entry of each kind (0 where there is none)."""

    def __init__(self, code: np.ndarray, longest: np.ndarray):
        self.code, self.longest = code, longest

    def reach(self) -> tuple[int, int]:
        """How many later layers read a layer's configurations, and its chance nodes with
        its end."""
        return int(self.longest[0]), int(self.longest[1:].max())


def _entry_codes(mdp: TimedMDP) -> _EntryCodes:
    codes = _CODES.get(mdp)
    if codes is None:
        codes = _CODES[mdp] = _codes(mdp)
    return codes


def _codes(mdp: TimedMDP, chunk: int = 1 << 20) -> _EntryCodes:
    """The entry codes, in chunks (the delays and targets of all entries at once would cost
    more than the codes)."""
    depth = mdp.max_delay + 1
    code = np.empty(mdp.outcomes.nnz, np.uint8 if 3 * depth <= 256 else np.int32)
    longest = np.zeros(3, np.int64)
    indices = mdp.outcomes.indices
    for start in range(0, len(indices), chunk):
        delay, target = np.divmod(indices[start:start + chunk], mdp.width)
        kind = (target >= mdp.n_configs).astype(np.int8)
        kind += target == mdp.end_column
        for k in range(3):
            longest[k] = max(longest[k], int(delay.max(where=kind == k, initial=0)))
        part = code[start:start + chunk]
        np.multiply(delay, 3, out=delay)
        delay += kind
        part[:] = delay
    return _EntryCodes(code, longest)
