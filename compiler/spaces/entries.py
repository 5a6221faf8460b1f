"""Collects a model's outcome entries group by group, then assembles the TimedMDP.

A *group* is many configurations that take the same action with the same duration
distribution (for example: serve at shelf 3 at level 1 with difficulty high, for every
combination of the other locations' levels). Groups are few; configurations are many; so the
Python loop runs over groups and numpy broadcasts over configurations.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from uvcheck.engine.timed import TimedMDP, assemble

from .base import Action, ActionTable

if TYPE_CHECKING:
    import numpy.typing as npt

    from uvcheck.engine.csr import Matrix


class EntryCollector:
    """Outcome entries of one space's choices, each filed under one of its `actions`."""

    def __init__(self, reward_names, actions: ActionTable):
        self.reward_names = tuple(reward_names)
        self.actions = actions
        self.parts: list[tuple] = []

    def add(self, configs: npt.ArrayLike, slot: int, action: Action, delays: npt.ArrayLike,
            probs: npt.ArrayLike, targets: npt.ArrayLike, rewards: dict[str, float] | None = None):
        """Every config in `configs` gets one choice in `slot` with the outcomes
        (delays[j], targets[i, j]) with probability probs[j] (targets: shape (G, m) or (m,))."""
        configs = _compact(np.asarray(configs, dtype=np.int64))
        delays = np.asarray(delays, dtype=np.int32)
        g, m = len(configs), len(delays)
        if g == 0 or m == 0:
            return
        # Compact dtypes: the entries of a large model are many, and all alive at once here.
        targets = np.broadcast_to(_compact(np.asarray(targets, dtype=np.int64)), (g, m))
        self.parts.append((np.repeat(configs, m), np.full(g * m, slot, dtype=np.int16),
                           np.tile(delays, g),
                           targets.reshape(-1), np.tile(np.asarray(probs, dtype=float), g),
                           self.actions.ids[action],
                           {k: float(v) for k, v in (rewards or {}).items()}))

    def assemble(self, horizon_steps: int, n_configs: int, n_chance: int,
                 chance: Matrix, initial: int, factors: dict) -> TimedMDP:
        parts, self.parts = [list(p) for p in self.parts], []
        sizes = [len(p[0]) for p in parts]
        actions = np.repeat([p[5] for p in parts], sizes).astype(np.int32)
        rewards = {name: np.repeat([p[6].get(name, 0.0) for p in parts], sizes)
                   for name in self.reward_names}
        columns = []
        for i in range(5):  # concatenate one column at a time, freeing the parts' copies
            columns.append(np.concatenate([p[i] for p in parts]))
            for part in parts:
                part[i] = None
        del parts
        rows, slots, delays, targets, probs = columns
        return assemble(horizon_steps, n_configs, n_chance, rows, slots, delays, targets, probs,
                        actions, self.actions.names, rewards, chance, initial, factors)


def _compact(index: np.ndarray) -> np.ndarray:
    """Indices as int32 where they fit (a part of int64 makes the whole column int64)."""
    if index.size and (index.max() >= 2**31 or index.min() < -2**31):
        return index
    return index.astype(np.int32)
