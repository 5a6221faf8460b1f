"""Value iteration for general (possibly cyclic) explicit MDPs.

The mission models are acyclic in time and solved exactly by `sweep.solve`. This solver is
for explicit MDPs where that does not hold (hand-built or imported models with cycles). It
is Jacobi value iteration from 0 with PRISM's default stopping criterion: stop when
max_s |V'(s) - V(s)| / |V'(s)| < epsilon (relative, 1e-6), taking the absolute difference
where V'(s) = 0. Values are therefore approximations within that criterion, as in PRISM and
Storm. For reward queries the target must be reached with probability 1 under the policies
considered (the usual assumption); otherwise the values grow without bound and the solver
stops after `max_iterations` with NoConvergence.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from uvcheck.errors import UvcheckError
from uvcheck.vocabulary import Direction, QueryKind

__all__ = ["ExplicitMDP", "NoConvergence", "value_iteration"]


class NoConvergence(UvcheckError):
    """Value iteration did not meet its stopping criterion within the allowed iterations."""


@dataclass(frozen=True, eq=False)
class ExplicitMDP:
    """A flat MDP: `transitions` has one row per choice (rows of state s are
    `choice_starts[s]:choice_starts[s+1]`, at least one per state) and one column per state."""

    transitions: sp.csr_matrix
    choice_starts: np.ndarray

    @property
    def n_states(self) -> int:
        return len(self.choice_starts) - 1


def value_iteration(mdp: ExplicitMDP, kind: QueryKind | str, direction: Direction | str,
                    target: np.ndarray, reward: np.ndarray | None = None,
                    epsilon: float = 1e-6, max_iterations: int = 100_000
                    ) -> tuple[np.ndarray, int]:
    """(values per state, iterations) of `R{reward}max|min=? [ F target ]` (kind R) or
    `Pmax|min=? [ F target ]` (kind P); kind and direction as enums or their text.

    >>> import numpy as np, scipy.sparse as sp
    >>> # state 0: try (p .4 to the goal, else back), reward 1 per try; state 1: the goal
    >>> mdp = ExplicitMDP(sp.csr_matrix([[0.6, 0.4], [0.0, 1.0]]), np.array([0, 1, 2]))
    >>> values, _ = value_iteration(mdp, "R", "max", np.array([False, True]),
    ...                             np.array([1.0, 0.0]))
    >>> round(float(values[0]), 4)
    2.5
    """
    reduce = np.maximum if Direction(direction) is Direction.MAX else np.minimum
    at_target = 1.0 if QueryKind(kind) is QueryKind.PROBABILITY else 0.0
    starts = mdp.choice_starts[:-1]
    gain = np.zeros(mdp.transitions.shape[0]) if reward is None else reward
    values = np.where(target, at_target, 0.0)
    for iteration in range(1, max_iterations + 1):
        updated = reduce.reduceat(mdp.transitions @ values + gain, starts)
        updated[target] = at_target
        scale = np.where(updated != 0, np.abs(updated), 1.0)
        if np.max(np.abs(updated - values) / scale, initial=0.0) < epsilon:
            return updated, iteration
        values = updated
    raise NoConvergence(f"value iteration did not converge within {max_iterations} iterations "
                        f"(relative epsilon {epsilon:g}); is the target reached with "
                        "probability 1?")
