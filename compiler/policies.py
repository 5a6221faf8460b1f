"""A planning model's policy: its compiled model and a choice for every (τ, configuration)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from uvcheck.engine import policy as pol
from uvcheck.engine.query import END, Direction, Query, QueryKind
from uvcheck.engine.sweep import solve

from . import model as m
from .build import CompiledModel, build
from .variants import Variant


@dataclass(eq=False)
class Policy:
    """A planning model's policy: the compiled model, its table, and its optimal value at
    the initial state (None when unknown)."""

    compiled: CompiledModel
    table: pol.PolicyTable
    value: float | None = None

    @property
    def variant(self) -> Variant:
        return self.compiled.variant


def reward_query(compiled: CompiledModel) -> Query:
    """R{"reward"}max=? [ F "end" ]: the query every policy and controller is judged by."""
    return Query(QueryKind.REWARD, Direction.MAX, END, compiled.mdp.rewards["reward"])


def optimal_policy(mission: m.Mission, horizon_steps: int, variant: Variant,
                   max_memory: int | None = None, compiled: CompiledModel | None = None
                   ) -> Policy:
    """The optimal policy of R{"reward"}max=? [ F "end" ] in `variant` (ties: first choice)."""
    compiled = compiled or build(mission, horizon_steps, variant, max_memory)
    mdp = compiled.mdp
    solution = solve(mdp, reward_query(compiled), keep_policy=True)
    assert solution.policy is not None  # kept, as asked
    return Policy(compiled, pol.PolicyTable(mdp, solution.policy, _undecided(mdp)),
                  solution.initial_value)


def _undecided(mdp) -> np.ndarray | None:
    """Where a policy has no decision of its own: the (τ, configuration) pairs before the
    configuration's earliest arrival, which a layout that sweeps only the reachable pairs
    (`engine.prefix`) leaves unsolved. Their entry is stop, marked as the fallback rule's."""
    if mdp.earliest is None:
        return None
    taus = np.arange(mdp.horizon_steps + 1)[:, None]
    return np.where(taus < mdp.earliest[None, :], pol.STOPPED, pol.OWN).astype(np.int8)
