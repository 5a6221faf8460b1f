"""What the engine is asked: a reachability reward or probability, maximised or minimised,
possibly time-bounded, constrained to a set of safe states (until), or the complement of one
(globally).

The query's kind and direction are the language's own words (`uvcheck.vocabulary`), shared
from the parser to the solvers.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from uvcheck.vocabulary import Direction, QueryKind

__all__ = ["END", "Query", "StepBound", "Target"]


@dataclass(frozen=True)
class Target:
    """The states to reach: configurations (by time step) and/or the end states.

    `configs_at(tau)` returns a boolean mask over configurations, or None when the target
    holds at no configuration. `at_home`: whether it holds in the end state reached by the
    query's home choices (`Query.home_choices`); by default as in the other end state.
    """

    at_end: bool
    configs_at: Callable[[int], np.ndarray] | None = None
    at_home: bool | None = None

    @property
    def home(self) -> bool:
        return self.at_end if self.at_home is None else self.at_home


END = Target(at_end=True)


@dataclass(frozen=True)
class StepBound:
    """Steps `lower..upper` of a time-bounded probability: the target counts at a
    configuration only at τ in the interval, and an end state only if the mission ended by a
    decision at τ ≤ upper (the end state then persists into the interval). For a reward, the
    reward of the choices that finish by `upper` (`C<=upper`; `lower` is 0)."""

    lower: int
    upper: int


@dataclass(frozen=True)
class Query:
    """`R{reward}max=? [ F target ]` (kind R) or `Pmax=? [ F target ]` (kind P), and the
    path operators built on them:

    - `bound`: `F[lower,upper]` (kind P), or the cumulative reward `C<=upper` (kind R, with
      the target END);
    - `safe` (kind P): `safe U target`, states outside both score 0;
    - `complement` (kind P): the value is 1 minus that of the opposite direction, so
      `G phi` is asked as the complement of `F !phi` (and `G<=k` of `F<=k`);
    - `home_choices`: the choices that end the mission in the "home" end state, where the
      target holds as `target.home` says (the other end state: `target.at_end`);
    - `terminal`: the values of the two end states given directly (a weighted sum of
      objectives, `engine.multi`).

    `reward` has one entry per choice of the model the query is asked of. Kind and direction
    may be given as their text ("R", "max"); they are stored as the enums.
    """

    kind: QueryKind
    direction: Direction
    target: Target
    reward: np.ndarray | None = None
    bound: StepBound | None = None
    safe: Target | None = None
    complement: bool = False
    home_choices: np.ndarray | None = None
    terminal: tuple[float, float] | None = None  # (end, home) values, instead of the target's

    def __post_init__(self):
        object.__setattr__(self, "kind", QueryKind(self.kind))
        object.__setattr__(self, "direction", Direction(self.direction))

    def end_value(self) -> float:
        """The value of the end state: it reaches nothing more and earns nothing more."""
        if self.terminal is not None:
            return self.terminal[0]
        return self._terminal(self.target.at_end)

    def home_value(self) -> float:
        """The value of the home end state."""
        if self.terminal is not None:
            return self.terminal[1]
        return self._terminal(self.target.home)

    def _terminal(self, holds: bool) -> float:
        if self.kind is QueryKind.PROBABILITY:
            return 1.0 if holds else 0.0
        return 0.0 if holds else np.inf

    def target_value(self) -> float:
        return 1.0 if self.kind is QueryKind.PROBABILITY else 0.0

    @property
    def upper(self) -> int | None:
        """The last step that counts (None: every step)."""
        return None if self.bound is None else self.bound.upper

    def dual(self) -> Query:
        """The query whose complement this is (`complement`): the opposite direction."""
        return replace(self, direction=self.direction.opposite(), complement=False)
