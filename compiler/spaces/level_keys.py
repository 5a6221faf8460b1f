"""Free-navigation configurations as packed machine words, for any number of task locations.

A configuration (node, level vector, difficulty code, served flag) is one row of W uint64
words: the level of task k takes `bits` bits at shift (k mod per_word)·bits of word
k // per_word; the header (node, difficulty code, served) sits in the free high bits of the
last level word, or in a word of its own when those are too few. Nothing is ever an index
into the product of the level ranges, so nothing overflows at any map size.

The difficulty code is the observed difficulty d, or `chance` (= the number of difficulties)
for a chance node: an arrival whose difficulty is not drawn yet.

>>> codec = KeyCodec.of(level_counts=[4] * 40, n_nodes=41, n_codes=4)
>>> codec.n_words                          # 80 level bits: more than one word
2
>>> keys = codec.encode([7], [2], [1], np.full((1, 40), 3))
>>> [int(x[0]) for x in codec.header(keys)], int(codec.level(codec.raised(keys, 39, -3), 39)[0])
([7, 2, 1], 0)
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

WORD = 64


@dataclass(frozen=True)
class KeyCodec:
    n_tasks: int
    bits: int  # per level
    per_word: int  # levels per word
    n_words: int  # W
    header_shift: int  # within the last word
    code_bits: int  # difficulty code
    node_bits: int

    @classmethod
    def of(cls, level_counts, n_nodes: int, n_codes: int) -> "KeyCodec":
        """`level_counts`: L_k + 1 per task; `n_codes`: difficulty codes (chance included)."""
        counts = [int(c) for c in level_counts]
        bits = max([max(c - 1, 1).bit_length() for c in counts] + [1])
        per_word = WORD // bits
        level_words = -(-len(counts) // per_word)
        code_bits = max(n_codes - 1, 1).bit_length()
        node_bits = max(n_nodes - 1, 1).bit_length()
        header_bits = node_bits + code_bits + 1
        used = (len(counts) - (level_words - 1) * per_word) * bits if level_words else WORD
        if WORD - used >= header_bits:
            return cls(len(counts), bits, per_word, level_words, used, code_bits, node_bits)
        return cls(len(counts), bits, per_word, level_words + 1, 0, code_bits, node_bits)

    # ---- fields -----------------------------------------------------------------------
    def _slot(self, k):
        if isinstance(k, (int, np.integer)):  # one task: plain integers (this runs per group)
            return np.int64(k // self.per_word), np.uint64(k % self.per_word * self.bits)
        k = np.asarray(k, np.int64)
        return k // self.per_word, ((k % self.per_word) * self.bits).astype(np.uint64)

    def header(self, keys: np.ndarray):
        """(node, difficulty code, served) of each key row."""
        h = keys[:, -1] >> np.uint64(self.header_shift)
        served = (h & np.uint64(1)).astype(np.int64)
        code = ((h >> np.uint64(1)) & np.uint64((1 << self.code_bits) - 1)).astype(np.int64)
        node = (h >> np.uint64(1 + self.code_bits)).astype(np.int64)
        return node, code, served

    def with_header(self, keys: np.ndarray, node, code, served) -> np.ndarray:
        """A copy of `keys` with the header replaced."""
        out = keys.copy()
        h = ((np.asarray(node, np.uint64) << np.uint64(1 + self.code_bits))
             | (np.asarray(code, np.uint64) << np.uint64(1)) | np.asarray(served, np.uint64))
        low = np.uint64((1 << self.header_shift) - 1) if self.header_shift else np.uint64(0)
        out[:, -1] = (out[:, -1] & low) | (h << np.uint64(self.header_shift))
        return out

    def level(self, keys: np.ndarray, k) -> np.ndarray:
        """The level of task k (one k, or one per row) in each key row."""
        word, shift = self._slot(k)
        mask = np.uint64((1 << self.bits) - 1)
        if word.ndim == 0:
            return ((keys[:, int(word)] >> shift) & mask).astype(np.int64)
        return ((keys[np.arange(len(keys)), word] >> shift) & mask).astype(np.int64)

    def raised(self, keys: np.ndarray, k, by) -> np.ndarray:
        """A copy of `keys` with the level of task k (one per row, or one k) changed by `by`."""
        out = keys.copy()
        word, shift = self._slot(k)
        step = np.asarray(by, np.int64).astype(np.uint64) << shift  # wraps for negative `by`
        if word.ndim == 0:  # one task: one column
            out[:, int(word)] += step
            return out
        rows = np.arange(len(keys))
        out[rows, word] += step
        return out

    def encode(self, node, code, served, levels) -> np.ndarray:
        levels = np.asarray(levels, np.int64).reshape(len(node), self.n_tasks)
        keys = np.zeros((len(node), self.n_words), np.uint64)
        for k in range(self.n_tasks):
            word, shift = self._slot(k)
            keys[:, int(word)] |= levels[:, k].astype(np.uint64) << shift
        return self.with_header(keys, node, code, served)

    def levels(self, keys: np.ndarray) -> np.ndarray:
        """(n, K) int8: every task's level."""
        out = np.empty((len(keys), self.n_tasks), np.int8)
        for k in range(self.n_tasks):
            out[:, k] = self.level(keys, k)
        return out

    # ---- sorting and lookup ------------------------------------------------------------
    def sortable(self, keys: np.ndarray) -> np.ndarray:
        """A 1-D view that sorts and compares like the rows (uint64, or bytes for W > 1)."""
        keys = np.ascontiguousarray(keys)
        if self.n_words == 1:
            return keys[:, 0]
        return keys.view(np.dtype((np.void, 8 * self.n_words))).ravel()

    def rows(self, sortable: np.ndarray) -> np.ndarray:
        """The inverse of `sortable`."""
        return np.ascontiguousarray(sortable).view(np.uint64).reshape(-1, self.n_words)



def sorted_unique(values: np.ndarray) -> np.ndarray:
    """np.unique by a sort (numpy's hash-based unique is many times slower on large arrays
    of many distinct keys)."""
    values = np.sort(values)
    if len(values) < 2:
        return values
    keep = np.empty(len(values), bool)
    keep[0] = True
    keep[1:] = values[1:] != values[:-1]  # (no ufunc for the bytes of several words)
    return values[keep]


class SortedRuns:
    """A growing set of keys (1-D sortable arrays) as a few sorted runs of geometric sizes:
    adding is amortised O(n log n) overall, membership a searchsorted per run."""

    def __init__(self):
        self.runs: list[np.ndarray] = []

    def __len__(self) -> int:
        return sum(len(r) for r in self.runs)

    def contains(self, queries: np.ndarray) -> np.ndarray:
        found = np.zeros(len(queries), bool)
        for run in self.runs:
            at = np.minimum(np.searchsorted(run, queries), len(run) - 1)
            found |= run[at] == queries
        return found

    def add(self, new: np.ndarray) -> None:
        """Add sorted keys that are not in the set yet."""
        self.runs.append(new)
        while len(self.runs) > 1 and len(self.runs[-2]) <= 2 * len(self.runs[-1]):
            top = self.runs.pop()
            below = self.runs.pop()
            self.runs.append(np.insert(below, np.searchsorted(below, top), top))
