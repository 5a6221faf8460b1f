"""How likely the choices that earn a reward are to finish within the steps left
(`engine.sweep`: a reward counts only if its choice ends by the bound).

A choice's chance of finishing within s steps is the sum of its outcomes' probabilities
with δ ≤ s, in entry order: the product of its row, the delays as columns, with a 0/1
vector over δ. The earning choices of a model share a few duration distributions (the
sequence of (δ, probability) of their entries: six among 274,842 choices on ring_20), so
`DurationMass` keeps one table of those sums per distribution and step count and each
choice's distribution, instead of a copy of the choices' rows (ring_20 at 50 s: 1.5 MB
instead of 27 MB).

>>> import numpy as np
>>> from .csr import from_coo
>>> # choices 0 and 2 take 1 or 2 steps (1/4, 3/4), choice 1 two steps; width 2
>>> outcomes = from_coo(np.array([0.25, 0.75, 1.0, 0.25, 0.75]), np.array([0, 0, 1, 2, 2]),
...                     np.array([2, 5, 4, 3, 4]), (3, 6))
>>> mass = DurationMass(outcomes, 2, 2, np.array([0, 1, 2]))
>>> mass.finished(3, 1).tolist(), mass.finished(3, 2).tolist(), len(mass.table[0])
([0.25, 0.0, 0.25], [1.0, 1.0, 1.0], 2)
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .csr import SmallCsr

if TYPE_CHECKING:
    from .csr import Matrix

__all__ = ["DurationMass"]

# Rows are read this many at a time (their entries' gathered copies stay small).
ROW_CHUNK = 1 << 16


class DurationMass:
    """For the choices `rows` (sorted) of `outcomes` (columns δ·width + j, δ ≤ max_delay):
    `finished(paid, s)`, the probability that each of the first `paid` finishes within s
    steps, to the last bit as the product of their rows (delays as columns) with the 0/1
    vector of δ ≤ s."""

    def __init__(self, outcomes: Matrix, width: int, max_delay: int, rows: np.ndarray):
        self.max_delay = max_delay
        kind, firsts = _distinct_rows(outcomes, width, np.asarray(rows, np.int64))
        # The distributions' own rows (a few), summed as the choices' rows would be.
        starts, ends = outcomes.indptr[firsts], outcomes.indptr[firsts + 1]
        entries = _entries(starts, ends - starts)
        indptr = np.zeros(len(firsts) + 1, np.int64)
        np.cumsum(ends - starts, out=indptr[1:])
        own = SmallCsr(outcomes.data[entries], outcomes.indices[entries] // width, indptr,
                       (len(firsts), max_delay + 1))
        steps = np.arange(max_delay + 1)
        # table[s, k]: distribution k finishes within s steps (s = Δmax: every outcome).
        self.table = np.stack([own @ (steps <= s).astype(float) for s in steps])
        self.kind = kind.astype(np.int16 if len(firsts) < 2**15 else np.int64)
        self.finishing = self.table[max_delay][self.kind]

    def finished(self, paid: int, steps_left: int) -> np.ndarray:
        """For the first `paid` rows, the probability of finishing within `steps_left`."""
        if steps_left >= self.max_delay:
            return self.finishing[:paid]
        return self.table[steps_left][self.kind[:paid]]


def _entries(starts: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """The entry positions of rows that start at `starts` with `counts` entries, in order."""
    total = int(counts.sum())
    firsts = np.cumsum(counts) - counts
    return np.repeat(starts - firsts, counts) + np.arange(total)


def _distinct_rows(outcomes: Matrix, width: int, rows: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """(each row's distribution, each distribution's first row): rows with the same entry
    sequence of (δ, probability) share one. Rows are grouped by a hash of that sequence,
    then checked entry by entry against their group's first row: a row that differs (two
    sequences of one hash) gets a distribution of its own, so the grouping is exact."""
    indptr = outcomes.indptr
    hashes = np.empty(len(rows), np.uint64)
    for at in range(0, len(rows), ROW_CHUNK):
        part = rows[at:at + ROW_CHUNK]
        hashes[at:at + ROW_CHUNK] = _hashes(outcomes, width, indptr[part],
                                            indptr[part + 1] - indptr[part])
    _, first, kind = np.unique(hashes, return_index=True, return_inverse=True)
    del hashes
    firsts = rows[first]
    same = np.empty(len(rows), bool)
    for at in range(0, len(rows), ROW_CHUNK):
        part = rows[at:at + ROW_CHUNK]
        same[at:at + ROW_CHUNK] = _same_entries(outcomes, width, part,
                                                firsts[kind[at:at + ROW_CHUNK]])
    differ = np.flatnonzero(~same)
    if len(differ):
        kind[differ] = len(firsts) + np.arange(len(differ))
        firsts = np.concatenate([firsts, rows[differ]])
    return kind, firsts


def _hashes(outcomes: Matrix, width: int, starts: np.ndarray, counts: np.ndarray
            ) -> np.ndarray:
    """A 64-bit hash of each row's sequence of (δ, probability bits) and its length."""
    entries = _entries(starts, counts)
    delay = (outcomes.indices[entries] // width).astype(np.uint64)
    place = (entries - np.repeat(starts, counts)).astype(np.uint64)
    mixed = outcomes.data[entries].view(np.uint64) * np.uint64(0x9E3779B97F4A7C15)
    mixed ^= (delay + np.uint64(1)) * np.uint64(0xC2B2AE3D27D4EB4F)
    mixed ^= mixed >> np.uint64(29)
    mixed *= (place + np.uint64(1)) * np.uint64(0x165667B19E3779F9) | np.uint64(1)
    firsts = np.cumsum(counts) - counts
    hashes = np.zeros(len(counts), np.uint64)
    nonempty = counts > 0
    hashes[nonempty] = np.add.reduceat(mixed, firsts[nonempty]) if len(mixed) else 0
    hashes += counts.astype(np.uint64) * np.uint64(0x27D4EB2F165667C5)
    return hashes


def _same_entries(outcomes: Matrix, width: int, rows: np.ndarray, others: np.ndarray
                  ) -> np.ndarray:
    """Whether each row has the same sequence of (δ, probability) as the other given."""
    indptr = outcomes.indptr
    counts = indptr[rows + 1] - indptr[rows]
    same = counts == indptr[others + 1] - indptr[others]
    rows, others, counts = rows[same], others[same], counts[same]
    mine = _entries(indptr[rows], counts)
    theirs = _entries(indptr[others], counts)
    # (the probabilities' bits, not their values: the sums must be the same to the last bit)
    equal = outcomes.data[mine].view(np.uint64) == outcomes.data[theirs].view(np.uint64)
    equal &= outcomes.indices[mine] // width == outcomes.indices[theirs] // width
    firsts = np.cumsum(counts) - counts
    whole = np.ones(len(rows), bool)
    if len(equal):
        nonempty = counts > 0
        whole[nonempty] = np.logical_and.reduceat(equal, firsts[nonempty])
    same[same] = whole
    return same
