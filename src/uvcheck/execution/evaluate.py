"""Running a controller in its world: in the simulator, and exactly.

The simulator (`simulator.py`) asks an `Executor` for one world action per execution; the
exact value is the forward pass over the states the controller reaches (`forward.py`), at
any map size. Both run the same `Controller.prepare`, so a simulated mean and the exact value
measure the same behaviour. The Markov chain the controller induces on the world's compiled
MDP (`layout_value`, `layout_home`) gives the same numbers where the world fits: the
cross-check of the forward pass.
"""
from __future__ import annotations

from functools import partial

import numpy as np

from uvcheck.compiler.spaces.base import ChoiceKind
from uvcheck.engine import policy as pol
from uvcheck.engine.multi import objective_query
from uvcheck.engine.query import END, Query
from uvcheck.vocabulary import Direction, QueryKind

from .controllers import Controller, subset
from .forward import forward_value
from .simulator import Decision


class Executor:
    """A controller as the simulator's `Controller`: keeps each execution's memory, and
    notes the executions that ended at home (by stopping at the start node)."""

    def __init__(self, controller: Controller):
        self.controller = controller
        self.world = controller.world
        self.memory = np.zeros(0, np.int64)
        self.home = np.zeros(0, bool)

    def start(self, runs: int) -> None:
        self.memory = np.zeros(runs, np.int64)
        self.home = np.zeros(runs, bool)

    def act(self, runs, tau, node, levels, difficulty, served) -> Decision:
        state = self.world.state(node, levels, difficulty, served)
        action, nxt, fallback = self.controller.decide(tau, state, self.memory[runs])
        self.memory[runs] = nxt
        acts = self.world.actions
        kind = acts.kind[action]
        self.home[runs[(kind == ChoiceKind.STOP) & (node == self.world.arrays.start)]] = True
        return Decision(kind, acts.arg[action], fallback)


def _prepare(controller: Controller):
    """The controller's decisions over the world MDP's configurations (`engine.policy`)."""
    world = controller.world
    table = world.local_choice
    factors = world.factors

    def prepare(configs, memory):
        def local(index, action):
            choice = table[configs[index], action].astype(np.int64)
            if (choice < 0).any():
                raise ValueError("a controller chose an action the world MDP does not have")
            return choice

        at = controller.prepare(subset(factors, configs), memory, local)
        return lambda tau: at(tau)[:2]

    return prepare


def exact_value(controller: Controller) -> float:
    """The controller's exact expected total reward in its world: on the world's compiled
    MDP where that is at hand (the policy model is the world: the policy's own value, to the
    last bit), else the forward pass over the states it reaches (`forward.forward_value`)."""
    if _solved_on_the_world(controller):
        return layout_value(controller)
    return forward_value(controller).reward


def exact_with_home(controller: Controller) -> tuple[float, float]:
    """`exact_value` and the exact probability of ending at home in the world (of stopping
    at the start node within the bound), from one forward pass where the world's compiled
    MDP is not at hand."""
    if _solved_on_the_world(controller):
        return layout_value(controller), layout_home(controller)
    forward = forward_value(controller)
    return forward.reward, forward.home


def _solved_on_the_world(controller: Controller) -> bool:
    """Whether the controller follows a policy solved on the world's own compiled MDP (then
    its value there is the policy's own, to the last bit). Decided by the controller, not by
    whether some earlier job happened to build the world: a study's cells, run apart or
    together, then get the same numbers."""
    policy = getattr(controller, "policy", None)
    return controller.world.is_compiled and policy is not None \
        and policy.compiled is controller.world.compiled()


def layout_value(controller: Controller) -> float:
    """`exact_value` on the world's compiled MDP (the induced Markov chain of the world MDP
    and the controller's memory, `engine.policy.evaluate_controller`): only where the
    world's reachable layout fits the budget."""
    mdp = controller.world.compiled().mdp
    return pol.evaluate_controller(mdp, "reward", controller.n_memory, _prepare(controller))


def layout_home(controller: Controller) -> float:
    """The probability of ending at home on the world's compiled MDP (as `layout_value`)."""
    compiled = controller.world.compiled()
    stops = np.flatnonzero(compiled.actions.kind == ChoiceKind.STOP)
    node = compiled.mdp.factors["node"]
    start = compiled.mission.start

    def home_query(mdp, world_config) -> Query:
        owner = mdp.choice_config()
        home = np.flatnonzero(np.isin(mdp.choice_actions, stops)
                              & (node[world_config[owner]] == start))
        return Query(QueryKind.REWARD, Direction.MAX, END, None, terminal=(0.0, 1.0),
                     home_choices=home)

    return pol.controller_value(compiled.mdp, controller.n_memory, _prepare(controller),
                                home_query)


def exact_objectives(controller: Controller, prop) -> tuple[float, ...]:
    """The exact value of each objective of the multi-objective property `prop` under the
    controller, in its world (built here where it is not; BudgetError past the budget): on
    the induced chain of the world MDP and the controller's memory, as `layout_value`. A
    chain needs no flags: the probability of reaching a target is that of its first
    visit, whatever the run does after."""
    compiled = controller.world.compiled()
    mdp = compiled.mdp
    objectives, home = compiled.objectives(prop)
    values = []
    for objective in objectives:
        query = objective_query(objective, home)
        lifted = _with_indicators(mdp, query)
        values.append(pol.controller_value(lifted, controller.n_memory, _prepare(controller),
                                           partial(_lifted, query)))
    return tuple(values)


# the per-choice arrays of a query, carried into the controller's chain as rewards are
_OWN_REWARD, _HOME = "objective's own reward", "home choice"


def _with_indicators(mdp, query: Query):
    """The world MDP with the query's per-choice reward and its home choices as two more
    rewards, which the controller's chain takes over choice by choice."""
    from dataclasses import replace
    rewards = dict(mdp.rewards)
    rewards[_OWN_REWARD] = (np.zeros(mdp.n_choices) if query.reward is None
                            else np.asarray(query.reward, float))
    indicator = np.zeros(mdp.n_choices)
    if query.home_choices is not None:
        indicator[query.home_choices] = 1.0
    rewards[_HOME] = indicator
    return replace(mdp, rewards=rewards)


def _lifted(query: Query, chain, world_config: np.ndarray) -> Query:
    """`query` of the world MDP as one of the controller's chain over it: its targets at a
    chain configuration are those of its world configuration, its per-choice arrays those
    of the world choice."""
    from dataclasses import replace

    def lift(target):
        if target is None or target.configs_at is None:
            return target
        at = target.configs_at
        return replace(target, configs_at=lambda tau: at(tau)[world_config])

    home = (None if query.home_choices is None
            else np.flatnonzero(chain.rewards[_HOME] > 0))
    reward = None if query.reward is None else chain.rewards[_OWN_REWARD]
    return replace(query, target=lift(query.target), safe=lift(query.safe), reward=reward,
                   home_choices=home)
