"""Collects a model's outcome entries group by group, then assembles the TimedMDP.

A *group* is many configurations that take the same action with the same duration
distribution (for example: serve at shelf 3 at level 1 with difficulty high, for every
combination of the other locations' levels). Groups are few; configurations are many; so the
Python loop runs over groups and numpy broadcasts over configurations.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from uvcheck.engine.timed import ChoiceBlock, TimedMDP, assemble_blocks

from .base import Action, ActionTable

if TYPE_CHECKING:
    from collections.abc import Callable, Mapping

    import numpy.typing as npt

    from uvcheck.engine.csr import Matrix


class EntryCollector:
    """Outcome entries of one space's choices, each filed under one of its `actions`."""

    def __init__(self, reward_names, actions: ActionTable):
        self.reward_names = tuple(reward_names)
        self.actions = actions
        self.parts: list[ChoiceBlock] = []

    def add(self, configs: npt.ArrayLike, slot: int, action: Action, delays: npt.ArrayLike,
            probs: npt.ArrayLike, targets: npt.ArrayLike, rewards: dict[str, float] | None = None):
        """Every config in `configs` gets one choice in `slot` with the outcomes
        (delays[j], targets[i, j]) with probability probs[j] (targets: shape (G, m), (G, 1)
        for one target per config, or (m,))."""
        configs = _compact(np.asarray(configs, dtype=np.int64))
        delays = np.asarray(delays, dtype=np.int32)
        g, m = len(configs), len(delays)
        if g == 0 or m == 0:
            return
        # Compact dtypes, and nothing per entry: the entries of a large model are many, and
        # all alive at once here (`assemble_blocks` writes them straight into the matrix).
        targets = np.broadcast_to(_compact(np.asarray(targets, dtype=np.int64)), (g, m))
        self.parts.append(ChoiceBlock(configs, slot, delays, targets,
                                      np.asarray(probs, dtype=float), self.actions.ids[action],
                                      {k: float(v) for k, v in (rewards or {}).items()}))

    def assemble(self, horizon_steps: int, n_configs: int, n_chance: int,
                 chance: Matrix, initial: int, factors: Mapping,
                 keep_codes: Callable[[int], bool] | None = None) -> TimedMDP:
        """The model (`keep_codes`: as `assemble_blocks` takes it)."""
        parts, self.parts = self.parts, []
        return assemble_blocks(horizon_steps, n_configs, n_chance, parts, self.actions.names,
                               self.reward_names, chance, initial, factors, keep_codes)


def _compact(index: np.ndarray) -> np.ndarray:
    """Indices as int32 where they fit (a part of int64 makes the whole column int64)."""
    if index.size and (index.max() >= 2**31 or index.min() < -2**31):
        return index
    return index.astype(np.int32)
