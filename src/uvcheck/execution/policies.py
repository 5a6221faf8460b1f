"""A planning model's policy: its compiled model and a choice for every (τ, configuration);
and the randomised policy of a constrained multi-objective query, a mixture of two."""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from uvcheck.compiler import model as m
from uvcheck.compiler.build import CompiledModel, build
from uvcheck.compiler.variants import Variant
from uvcheck.engine import policy as pol
from uvcheck.engine.query import END, Query
from uvcheck.engine.sweep import solve
from uvcheck.vocabulary import Direction, QueryKind


class _OnCompiledModel:
    """What a policy, deterministic or mixed, takes from the compiled model it is for."""

    if TYPE_CHECKING:  # a field of Policy, a property of MixedPolicy
        @property
        def compiled(self) -> CompiledModel: ...

    @property
    def variant(self) -> Variant:
        return self.compiled.variant


@dataclass(eq=False)
class Policy(_OnCompiledModel):
    """A planning model's policy: the compiled model, its table, and its optimal value at
    the initial state (None when unknown)."""

    compiled: CompiledModel
    table: pol.PolicyTable
    value: float | None = None
    prop: m.AnyProperty | None = None  # the property it is optimal for (None: the reward)


def reward_query(compiled: CompiledModel) -> Query:
    """R{"reward"}max=? [ F "end" ]: the query every policy and controller is judged by."""
    return Query(QueryKind.REWARD, Direction.MAX, END, compiled.mdp.rewards["reward"])


def optimal_policy(mission: m.Mission, horizon_steps: int, variant: Variant,
                   max_memory: int | None = None, compiled: CompiledModel | None = None,
                   prop: m.Property | None = None) -> Policy:
    """The optimal policy of `prop` (default R{"reward"}max=? [ F "end" ]) in `variant`
    (ties: first choice). A G property's policy is that of its complement (F not), a
    bounded one stops past its bound (nothing counts there any more)."""
    compiled = compiled or build(mission, horizon_steps, variant, max_memory)
    mdp = compiled.mdp
    query = reward_query(compiled) if prop is None else compiled.query(prop)
    solution = solve(mdp, query, keep_policy=True)
    assert solution.policy is not None  # kept, as asked
    return Policy(compiled, pol.PolicyTable(mdp, solution.policy, _undecided(mdp)),
                  solution.initial_value, prop)


def _undecided(mdp) -> np.ndarray | None:
    """Where a policy has no decision of its own: the (τ, configuration) pairs before the
    configuration's earliest arrival, which a layout that sweeps only the reachable pairs
    (`engine.prefix`) leaves unsolved. Their entry is stop, marked as the fallback rule's."""
    if mdp.earliest is None:
        return None
    taus = np.arange(mdp.horizon_steps + 1)[:, None]
    return np.where(taus < mdp.earliest[None, :], pol.STOPPED, pol.OWN).astype(np.int8)


@dataclass(eq=False)
class MixedPolicy(_OnCompiledModel):
    """A randomised policy: follow `first` with probability `weight`, else `second`, drawn
    once at the start — the optimum of a constrained multi-objective query (`engine.multi`).
    `value` is its value of the first objective."""

    first: Policy
    second: Policy
    weight: float
    value: float | None = None
    prop: m.MultiProperty | None = None

    @property
    def compiled(self) -> CompiledModel:
        return self.first.compiled

    @property
    def components(self) -> tuple[tuple[Policy, float], tuple[Policy, float]]:
        return (self.first, self.weight), (self.second, 1.0 - self.weight)


def constrained_policy(compiled: CompiledModel, prop: m.MultiProperty,
                       workers: int | None = None) -> Policy | MixedPolicy | None:
    """The optimal policy of `multi(A, B>=b)`: one deterministic policy, or the mixture of
    two; None if no policy meets the threshold. The search sweeps in `workers` processes
    (None: `engine.multi.default_workers`)."""
    from uvcheck.engine.multi import constrained_optimum
    bound = prop.objectives[1].threshold
    assert bound is not None, "a constrained query"
    mdp = compiled.mdp
    objectives, home = compiled.objectives(prop)
    optimum = constrained_optimum(mdp, objectives, bound.value, home, workers=workers)
    if optimum is None:
        return None

    def deterministic(vertex) -> Policy:
        return Policy(compiled, pol.PolicyTable(mdp, vertex.policy, _undecided(mdp)),
                      vertex.values[0], prop)

    if optimum.first is optimum.second or optimum.weight >= 1.0:
        return deterministic(optimum.first)
    if optimum.weight <= 0.0:
        return deterministic(optimum.second)
    return MixedPolicy(deterministic(optimum.first), deterministic(optimum.second),
                       optimum.weight, optimum.values[0], prop)
