"""A planning model's policy: its compiled model and a choice for every (τ, configuration);
and the randomised policy of a constrained multi-objective query, a mixture of several."""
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
from uvcheck.engine.weighted import Reach, settled_flags
from uvcheck.errors import UsageError
from uvcheck.vocabulary import Direction, QueryKind


class _OnCompiledModel:
    """What a policy, deterministic or mixed, takes from the compiled model it is for."""

    if TYPE_CHECKING:  # a field of Policy, a property of MixedPolicy
        @property
        def compiled(self) -> CompiledModel: ...

    @property
    def variant(self) -> Variant:
        return self.compiled.variant


@dataclass(frozen=True, eq=False)
class FlagMemory:
    """What a policy of the multi-objective product remembers along a run: one flag per
    reachability objective (`objectives`: their texts, in the flags' order; `reaches`:
    theirs for `engine.weighted`), set once the run settles that objective, and a table of
    choices per combination of the flags (`tables[flags]`, bit i for objective i)."""

    objectives: tuple[str, ...]
    reaches: tuple[Reach, ...]
    tables: tuple[pol.PolicyTable, ...]

    def settled_at(self, tau: int) -> np.ndarray:
        """Per configuration of the policy model, the flags being there at τ sets."""
        return settled_flags(self.tables[0].mdp, self.reaches, tau)


@dataclass(eq=False)
class Policy(_OnCompiledModel):
    """A planning model's policy: the compiled model, its table, and its optimal value at
    the initial state (None when unknown). With `memory`, a policy of the multi-objective
    product: it chooses by the flags too, and `table` is that of no flag set."""

    compiled: CompiledModel
    table: pol.PolicyTable
    value: float | None = None
    prop: m.AnyProperty | None = None  # the property it is optimal for (None: the reward)
    memory: FlagMemory | None = None


def product_flags(compiled: CompiledModel, prop: m.MultiProperty
                  ) -> tuple[tuple[str, ...], tuple[Reach, ...]]:
    """The flags of `prop`'s product: the texts of its reachability objectives and their
    `Reach`es, in the flags' order."""
    from uvcheck.engine.multi import flagged
    objectives, _ = compiled.objectives(prop)
    texts = tuple(o.text for o, objective in zip(prop.objectives, objectives)
                  if objective.reach is not None)
    return texts, flagged(objectives, compiled.horizon_steps)


def flag_memory(compiled: CompiledModel, prop: m.MultiProperty,
                tables: list[pol.PolicyTable]) -> FlagMemory:
    """The flags of `prop`'s product with a table for each combination of them."""
    texts, reaches = product_flags(compiled, prop)
    assert len(tables) == 2 ** len(reaches), "a table per combination of the flags"
    return FlagMemory(texts, reaches, tuple(tables))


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
    """A randomised policy: follow `policies[i]` with probability `weights[i]` (summing to
    1), drawn once at the start — the optimum of a constrained multi-objective query
    (`engine.multi`), at most one deterministic policy per objective. `value` is its value
    of the first objective."""

    policies: tuple[Policy, ...]
    weights: tuple[float, ...]
    value: float | None = None
    prop: m.MultiProperty | None = None

    @property
    def compiled(self) -> CompiledModel:
        return self.policies[0].compiled

    @property
    def components(self) -> tuple[tuple[Policy, float], ...]:
        return tuple(zip(self.policies, self.weights))

    def with_one_memory(self) -> MixedPolicy:
        """The mixture with every policy keyed by the flags where one of them is (one file
        of one set of columns): a policy without memory chooses alike under every flag."""
        memory = next((p.memory for p in self.policies if p.memory is not None), None)
        if memory is None:
            return self
        policies = tuple(p if p.memory is not None else Policy(
            p.compiled, p.table, p.value, p.prop,
            FlagMemory(memory.objectives, memory.reaches, (p.table,) * len(memory.tables)))
            for p in self.policies)
        return MixedPolicy(policies, self.weights, self.value, self.prop)


def vertex_policy(compiled: CompiledModel, prop: m.MultiProperty, number: int,
                  workers: int | None = None) -> Policy:
    """The deterministic policy of the `number`-th vertex (from 1) of the Pareto front of
    `prop` (every objective `=?`), in the front's order; its value is the first objective's.
    The search sweeps in `workers` processes (as `constrained_policy`)."""
    from uvcheck.engine.multi import pareto_front
    objectives, home = compiled.objectives(prop)
    front = pareto_front(compiled.mdp, objectives, home, workers=workers)
    if not 1 <= number <= len(front):
        raise UsageError(f"the Pareto front of {prop.text} has {len(front)} "
                         f"{'vertex' if len(front) == 1 else 'vertices'}: there is no vertex "
                         f"{number}")
    return _deterministic(compiled, prop, front[number - 1])


def _deterministic(compiled: CompiledModel, prop: m.MultiProperty, vertex) -> Policy:
    """A vertex's policy: over (τ, configuration), or, where it needs to remember which
    objectives were settled, over the product's flags too (`FlagMemory`)."""
    mdp = compiled.mdp
    undecided = _undecided(mdp)
    if vertex.policy.ndim == 2:
        return Policy(compiled, pol.PolicyTable(mdp, vertex.policy, undecided),
                      vertex.values[0], prop)
    memory = flag_memory(compiled, prop, [pol.PolicyTable(mdp, flags, undecided)
                                          for flags in vertex.policy])
    return Policy(compiled, memory.tables[0], vertex.values[0], prop, memory)


def constrained_policy(compiled: CompiledModel, prop: m.MultiProperty,
                       workers: int | None = None) -> Policy | MixedPolicy | None:
    """The optimal policy of `multi(A, B>=b, ...)`: one deterministic policy, or the
    mixture of several; None if no policy meets the thresholds. The search sweeps in
    `workers` processes (None: `engine.multi.default_workers`)."""
    from uvcheck.engine.multi import constrained_optimum
    bounds = [o.threshold.value for o in prop.objectives[1:] if o.threshold is not None]
    assert len(bounds) == len(prop.objectives) - 1, "a constrained query"
    objectives, home = compiled.objectives(prop)
    optimum = constrained_optimum(compiled.mdp, objectives, bounds, home, workers=workers)
    if optimum is None:
        return None

    if optimum.deterministic:
        return _deterministic(compiled, prop, optimum.vertices[0])
    return MixedPolicy(tuple(_deterministic(compiled, prop, v) for v in optimum.vertices),
                       optimum.weights, optimum.values[0], prop)
