"""Running a controller in its world: in the simulator, and exactly.

The simulator (`simulator.py`) asks an `Executor` for one world action per execution; the
exact evaluation solves the Markov chain that the controller induces on the world MDP.
Both run the same `Controller.prepare`, so a simulated mean and the exact value measure the
same behaviour.
"""
from __future__ import annotations

import numpy as np

from uvcheck.engine import policy as pol

from .controllers import Controller, subset
from .simulator import Decision


class Executor:
    """A controller as the simulator's `Controller`: keeps each execution's memory."""

    def __init__(self, controller: Controller):
        self.controller = controller
        self.world = controller.world
        self.memory = np.zeros(0, np.int64)

    def start(self, runs: int) -> None:
        self.memory = np.zeros(runs, np.int64)

    def act(self, runs, tau, node, levels, difficulty, served) -> Decision:
        state = self.world.state(node, levels, difficulty, served)
        action, nxt, fallback = self.controller.decide(tau, state, self.memory[runs])
        self.memory[runs] = nxt
        acts = self.world.actions
        return Decision(acts.kind[action], acts.arg[action], fallback)


def exact_value(controller: Controller) -> float:
    """The controller's exact expected total reward in its world (the induced Markov chain
    of the world MDP and the controller's memory, `engine.policy.evaluate_controller`)."""
    world = controller.world
    mdp = world.compiled().mdp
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

    return pol.evaluate_controller(mdp, "reward", controller.n_memory, prepare)
