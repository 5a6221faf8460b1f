"""Which rows a time layer needs, when configurations are numbered by earliest arrival.

A configuration c cannot occur before step e(c) (`TimedMDP.earliest`). With the rows sorted
by e(c), the configurations of layer τ are a prefix, and so are their choices (rows of
`outcomes`) and the chance nodes they can reach. Every successor of c through an outcome of
δ steps has e ≤ e(c) + δ, so it lies in the prefix of layer τ + δ: what the prefix reads at
τ has been computed. Without `earliest`, every layer is the whole model.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .csr import first_rows
from .timed import TimedMDP

if TYPE_CHECKING:
    from .csr import Matrix

__all__ = ["LayerPrefixes", "first_rows"]


class LayerPrefixes:
    """Per layer τ: `configs[τ]`, `choices[τ]`, `chance[τ]` rows in the prefix."""

    def __init__(self, mdp: TimedMDP, keep_views: bool = False):
        taus = np.arange(mdp.horizon_steps + 1)
        if mdp.earliest is None or mdp.chance_earliest is None:  # dense: every row, always
            self.configs = np.full(len(taus), mdp.n_configs, np.int64)
            self.chance = np.full(len(taus), mdp.n_chance, np.int64)
        else:
            self.configs = np.searchsorted(mdp.earliest, taus, side="right")
            self.chance = np.searchsorted(mdp.chance_earliest, taus, side="right")
        self.choices = mdp.choice_starts[self.configs]
        # With `keep_views`, each row view is made once and kept (for many sweeps of one
        # model); else made when asked, so a single sweep holds no more than one at a time.
        self._views: dict[tuple[str, int], Matrix] | None = {} if keep_views else None
        self._matrices = {"outcomes": mdp.outcomes, "chance": mdp.chance}  # not the model

    def outcomes(self, rows: int) -> Matrix:
        """The first `rows` rows of the model's outcomes (a view)."""
        return self._view("outcomes", rows)

    def chance_rows(self, rows: int) -> Matrix:
        """The first `rows` chance nodes' distributions (a view)."""
        return self._view("chance", rows)

    def _view(self, name: str, rows: int) -> Matrix:
        if self._views is None:
            return first_rows(self._matrices[name], rows)
        view = self._views.get((name, rows))
        if view is None:
            view = self._views[(name, rows)] = first_rows(self._matrices[name], rows)
        return view

