"""What the engine is asked: a reachability reward or probability, maximised or minimised.

The query's kind, direction and the comparisons of state formulas are enums, from the parser
to the solvers. They are `str` enums whose values are the text of the language, so they
print, compare and hash as that text:

>>> QueryKind("R") is QueryKind.REWARD, f"{Direction.MAX}", Comparison("<=").holds(2, 3)
(True, 'max', True)
"""
from __future__ import annotations

import operator
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

__all__ = ["END", "Comparison", "Direction", "Query", "QueryKind", "Target"]


class QueryKind(StrEnum):
    """`R{...}` (expected reward until the target) or `P` (probability of reaching it)."""

    REWARD = "R"
    PROBABILITY = "P"


class Direction(StrEnum):
    """The optimum asked for over the policies."""

    MAX = "max"
    MIN = "min"


class Comparison(StrEnum):
    """A comparison of a state formula (`level shelf >= 2`, `time < 5 min`); the same text
    in the language and in PRISM's."""

    EQ = "="
    NE = "!="
    LT = "<"
    LE = "<="
    GT = ">"
    GE = ">="

    def holds(self, left, right):
        """`left OP right`, elementwise for arrays."""
        return _COMPARE[self](left, right)


_COMPARE = {Comparison.EQ: operator.eq, Comparison.NE: operator.ne, Comparison.LT: operator.lt,
            Comparison.LE: operator.le, Comparison.GT: operator.gt, Comparison.GE: operator.ge}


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
    """`R{reward}max=? [ F target ]` (kind R) or `Pmax=? [ F target ]` (kind P).

    `reward` has one entry per choice of the model the query is asked of. Kind and direction
    may be given as their text ("R", "max"); they are stored as the enums.
    """

    kind: QueryKind
    direction: Direction
    target: Target
    reward: np.ndarray | None = None

    def __post_init__(self):
        object.__setattr__(self, "kind", QueryKind(self.kind))
        object.__setattr__(self, "direction", Direction(self.direction))

    def end_value(self) -> float:
        """The value of the end state: it reaches nothing more and earns nothing more."""
        if self.kind is QueryKind.PROBABILITY:
            return 1.0 if self.target.at_end else 0.0
        return 0.0 if self.target.at_end else np.inf

    def target_value(self) -> float:
        return 1.0 if self.kind is QueryKind.PROBABILITY else 0.0
