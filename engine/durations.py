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
>>> mass.table[1][mass.kind].tolist(), mass.table[2][mass.kind].tolist(), len(mass.table[0])
([0.25, 0.0, 0.25], [1.0, 1.0, 1.0], 2)
>>> values = np.zeros(4)  # the three choices' rewards 2, 0 and 8 at 1, 2 and 3
>>> gains = mass.gains(np.array([1, 2, 3]), np.array([0, 2.0, 0, 8.0]))
>>> gains.add(values, 3, 1)  # with one step left
>>> values.tolist()
[0.0, 0.5, 0.0, 2.0]
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .csr import SmallCsr, ranges, values_at

if TYPE_CHECKING:
    from .csr import Matrix

__all__ = ["DurationMass", "Gains"]

# Rows are read this many at a time (their entries' gathered copies stay small).
ROW_CHUNK = 1 << 14


class DurationMass:
    """For the choices `rows` (sorted) of `outcomes` (columns δ·width + j, δ ≤ max_delay):
    the probability that each finishes within s steps, `table[s][kind]`, to the last bit as
    the product of their rows (delays as columns) with the 0/1 vector of δ ≤ s."""

    def __init__(self, outcomes: Matrix, width: int, max_delay: int, rows: np.ndarray):
        self.max_delay = max_delay
        kind, firsts = _distinct_rows(outcomes, width, np.asarray(rows, np.int64))
        # The distributions' own rows (a few), summed as the choices' rows would be.
        starts, ends = outcomes.indptr[firsts], outcomes.indptr[firsts + 1]
        entries = ranges(starts, ends - starts)
        indptr = np.zeros(len(firsts) + 1, np.int64)
        np.cumsum(ends - starts, out=indptr[1:])
        own = SmallCsr(values_at(outcomes, entries), outcomes.indices[entries] // width,
                       indptr, (len(firsts), max_delay + 1))
        steps = np.arange(max_delay + 1)
        # table[s, k]: distribution k finishes within s steps (s = Δmax: every outcome).
        self.table = np.stack([own @ (steps <= s).astype(float) for s in steps])
        self.kind = kind.astype(np.int16 if len(firsts) < 2**15 else np.int64)

    def gains(self, rows: np.ndarray, rewards: np.ndarray) -> Gains:
        """What the choices `rows` (those this table was made for) earn by `rewards` (per
        choice of the model), for the layers of one sweep (`Gains`)."""
        return Gains(self, rows, rewards)


class Gains:
    """Per earning choice, its reward times the probability that it finishes within the
    steps left, added to a layer's choice values (`add`), made for the choices a layer or
    a piece of it reads only (a copy of the earning choices' rewards and gains would cost
    16 bytes each for the whole sweep: ring of 20 shelves, 16 bytes a configuration).

    (The module docstring has an example.)"""

    def __init__(self, mass: DurationMass, rows: np.ndarray, rewards: np.ndarray):
        self.mass, self.rows, self.rewards = mass, rows, rewards

    def _gained(self, low: int, high: int, steps_left: int) -> np.ndarray:
        """The gains of the earning choices rows[low:high] with `steps_left` steps left."""
        mass = self.mass
        gained = mass.table[min(steps_left, mass.max_delay)][mass.kind[low:high]]
        gained *= self.rewards[self.rows[low:high]]
        return gained

    def add(self, values: np.ndarray, paid: int, steps_left: int) -> None:
        """values[rows[:paid]] += the first `paid` choices' gains with `steps_left` steps
        left (by `np.add.at`: the rows are distinct, so each value gets the one sum, the
        same bits as `+=` on the fancy index, and faster on numpy 2)."""
        if not paid:  # (none yet; at 0 steps the table is empty, of integers)
            return
        np.add.at(values, self.rows[:paid], self._gained(0, paid, steps_left))

    def add_within(self, values: np.ndarray, row: int, end: int, steps_left: int) -> None:
        """As `add`, for the earning choices among row..end-1 only, into `values` of those
        choices (values[c - row]): the gains of a piece of a layer's choices."""
        # (the bounds in the rows' own type: else numpy searches a converted copy of them)
        low, high = (int(i) for i in np.searchsorted(
            self.rows, np.array([row, end], self.rows.dtype)))
        if high <= low:
            return
        np.add.at(values, self.rows[low:high] - row, self._gained(low, high, steps_left))


def _distinct_rows(outcomes: Matrix, width: int, rows: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """(each row's distribution, each distribution's first row): rows with the same entry
    sequence of (δ, probability) share one. Rows are grouped by a hash of that sequence,
    then checked entry by entry against their group's first row: a row that differs (two
    sequences of one hash) gets a distribution of its own, so the grouping is exact."""
    starts = outcomes.indptr[rows].astype(np.int64)
    counts = outcomes.indptr[rows + 1] - starts
    hashes = np.empty(len(rows), np.uint64)
    for part, length in _pieces(counts):
        delay, bits = _sequences(outcomes, width, starts[part], length)
        mixed = np.full(len(part), length, np.uint64)
        for j in range(length):  # (FNV-1a over the entries' delays and probability bits)
            mixed ^= delay[:, j]
            mixed *= _PRIME
            mixed ^= bits[:, j]
            mixed *= _PRIME
        hashes[part] = mixed
    _, first, kind = np.unique(hashes, return_index=True, return_inverse=True)
    del hashes
    same = np.empty(len(rows), bool)
    for part, length in _pieces(counts):
        delay, bits = _sequences(outcomes, width, starts[part], length)
        mine = first[kind[part]]
        fits = counts[mine] == length
        theirs = _sequences(outcomes, width, starts[mine[fits]], length)
        same[part[~fits]] = False
        same[part[fits]] = ((delay[fits] == theirs[0]).all(1)
                            & (bits[fits] == theirs[1]).all(1))
    firsts = rows[first]
    differ = np.flatnonzero(~same)
    if len(differ):
        kind[differ] = len(firsts) + np.arange(len(differ))
        firsts = np.concatenate([firsts, rows[differ]])
    return kind, firsts


_PRIME = np.uint64(0x100000001B3)


def _pieces(counts: np.ndarray):
    """(rows, their length) for the rows of each length, ROW_CHUNK rows at a time."""
    for length in np.flatnonzero(np.bincount(counts)):  # (np.unique would import numpy.ma)
        group = np.flatnonzero(counts == length)
        for at in range(0, len(group), ROW_CHUNK):
            yield group[at:at + ROW_CHUNK], int(length)


def _sequences(outcomes: Matrix, width: int, starts: np.ndarray, length: int
               ) -> tuple[np.ndarray, np.ndarray]:
    """The delays and the probabilities' bits (both as uint64) of rows of `length` entries
    that start at `starts`, one row of the result per row."""
    at = starts[:, None] + np.arange(length)
    delay = (outcomes.indices[at] // width).astype(np.uint64)
    return delay, values_at(outcomes, at).view(np.uint64)
