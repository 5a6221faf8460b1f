"""What the engine is asked: a reachability reward or probability, maximised or minimised."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

MAX, MIN = "max", "min"


@dataclass(frozen=True)
class Target:
    """The states to reach: configurations (by time step) and/or the end state.

    `configs_at(tau)` returns a boolean mask over configurations, or None when the target
    holds at no configuration.
    """

    at_end: bool
    configs_at: Callable[[int], np.ndarray] | None = None


END = Target(at_end=True)


@dataclass(frozen=True)
class Query:
    """`R{reward}max=? [ F target ]` (kind "R") or `Pmax=? [ F target ]` (kind "P").

    `reward` has one entry per choice of the model the query is asked of.
    """

    kind: str
    direction: str
    target: Target
    reward: np.ndarray | None = None

    def end_value(self) -> float:
        """The value of the end state: it reaches nothing more and earns nothing more."""
        if self.kind == "P":
            return 1.0 if self.target.at_end else 0.0
        return 0.0 if self.target.at_end else np.inf

    def target_value(self) -> float:
        return 1.0 if self.kind == "P" else 0.0
