"""The value layers of the backward sweep (`engine.sweep`).

Layer τ depends only on layers τ+1..τ+Δmax, so only Δmax+1 layers of values are needed at
once: a sliding window of up to 2(Δmax+1) rows, or on large models a ring of Δmax+1 rows,
keeps memory at O(Δmax · width) instead of O(H · width). Both offer `layer(τ)` (the row to
write layer τ's values into) and `successor_values(outcomes, τ)` (a prefix of the model's
outcomes times layers τ..τ+Δmax).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .timed import TimedMDP

__all__ = ["SLIDING_BYTES", "LayerRing", "SlidingLayers", "value_layers"]


# Where two windows of layers take more than this, the sweep keeps one (`LayerRing`):
# below it the sliding window's copies cost less time than the ring's rotated columns
# (measured: uv_tiny at 20 min, 44 MB of layers, solves 20% faster sliding).
SLIDING_BYTES = 128 * 2**20


def value_layers(mdp: TimedMDP, fill: float) -> "SlidingLayers | LayerRing":
    """The value layers of a sweep, all at `fill` (the value past the horizon)."""
    sliding = SlidingLayers.rows_for(mdp) * mdp.width * 8
    return SlidingLayers(mdp, fill) if sliding <= SLIDING_BYTES else LayerRing(mdp, fill)


class SlidingLayers:
    """Value rows for absolute layers; keeps the newest `depth` layers while sweeping down
    in a window of up to twice that, slid down (copied) when it runs out."""

    def __init__(self, mdp: TimedMDP, fill: float):
        self.depth = mdp.max_delay + 1
        self.total = mdp.horizon_steps + self.depth  # layers 0 .. H + Δmax
        self.size = self.rows_for(mdp)
        self.base = self.total - self.size
        self.rows = np.full((self.size, mdp.width), fill)

    @staticmethod
    def rows_for(mdp: TimedMDP) -> int:
        # A slide copies Δmax rows every Δmax+1 layers (measured: less slack costs time).
        return min(mdp.horizon_steps + mdp.max_delay + 1, 2 * (mdp.max_delay + 1))

    def layer(self, tau: int) -> np.ndarray:
        if tau < self.base:
            self._slide(tau)
        return self.rows[tau - self.base]

    def successor_values(self, outcomes: sp.csr_matrix, tau: int) -> np.ndarray:
        """`outcomes` (a prefix of the model's rows) times layers τ..τ+Δmax."""
        if tau < self.base:
            self._slide(tau)
        start = tau - self.base
        return outcomes @ self.rows[start:start + self.depth].reshape(-1)

    def _slide(self, tau: int) -> None:
        keep = self.depth - 1  # layers τ+1 .. τ+Δmax stay alive
        new_base = max(0, tau + self.depth - self.size)
        offset = self.base - new_base
        self.rows[offset:offset + keep] = self.rows[:keep]  # disjoint: no temporary copy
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
        span = self.depth * self.width
        fits = 2 * span < np.iinfo(mdp.outcomes.indices.dtype).max
        self.rotated = np.empty(mdp.outcomes.nnz, mdp.outcomes.indices.dtype if fits
                                else np.int64)

    def layer(self, tau: int) -> np.ndarray:
        return self.rows[tau % self.depth]

    def successor_values(self, outcomes: sp.csr_matrix, tau: int) -> np.ndarray:
        """`outcomes` (a prefix of the model's rows) times layers τ..τ+Δmax."""
        shift = tau % self.depth
        if shift == 0:
            return outcomes @ self.flat
        span = self.depth * self.width
        rotated = self.rotated[:outcomes.nnz]
        np.add(outcomes.indices, shift * self.width, out=rotated)
        np.subtract(rotated, span, out=rotated, where=rotated >= span)
        turned = sp.csr_matrix((outcomes.data, rotated, outcomes.indptr), shape=outcomes.shape,
                               copy=False)
        return turned @ self.flat
