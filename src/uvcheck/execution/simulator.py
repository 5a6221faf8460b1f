"""A discrete-event simulator of the world model, vectorised across executions.

The world is given as plain numpy arrays (`WorldArrays`): the map's edges with their travel
step distributions, every task's service step distributions per (from level, to level,
difficulty), the difficulty distribution of every task, the rewards. The simulator samples
these distributions directly; it never looks at a compiled MDP, so it is an implementation
of the world's semantics independent of the compiler's state spaces. `world.py` builds the
arrays from a mission; a *controller* (`controllers.py`: a policy translated from a planning
model, or the baseline) decides what to do.

One world state per execution: node n, the level of every task location, the difficulty d
observed at n (0 where none is observed), whether the current visit has served (single
service worlds), elapsed steps τ. All executions advance together: at each round the
controller is asked for one world action per execution still running, then every duration is
drawn at once. World actions (`STOP`, `SERVE`, `MOVE`):

- `STOP`: the execution ends now.
- `SERVE` with argument t: at a task location with level l < t, takes δ ~ P(δ | l→t, d); if
  τ+δ ≤ H the level becomes t, the reward of l→t is earned and, in an adaptive world, the
  difficulty is re-drawn; otherwise the execution ends and nothing is earned for the step.
- `MOVE` with argument e (an edge from n): δ ~ P_e; if τ+δ ≤ H the robot arrives at the edge's
  target with a fresh difficulty (drawn from the target's distribution where it has a task)
  and a fresh visit; otherwise the execution ends.

Every categorical draw is an inverse-CDF lookup of one uniform number from the given
`numpy.random.Generator`, so a seed fixes every execution.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from uvcheck.compiler.spaces.base import ChoiceKind

STOP, SERVE, MOVE = ChoiceKind.STOP, ChoiceKind.SERVE, ChoiceKind.MOVE
KIND_NAMES: dict[int, str] = {STOP: "stop", SERVE: "serve", MOVE: "move"}


@dataclass(frozen=True, eq=False)
class WorldArrays:
    """The world model as arrays (K task locations, E directed edges, D difficulties).

    Categorical distributions are padded tables: `*_steps[..., j]` the j-th outcome in steps,
    `*_cdf[..., j]` the cumulative probability up to it (exactly 1 from the last outcome on,
    padding included). A service table row that the world does not allow has steps 0.
    """

    horizon_steps: int
    start: int
    node_task: np.ndarray  # (n_nodes,) task index at each node, -1 for none
    task_node: np.ndarray  # (K,)
    max_level: np.ndarray  # (K,) L of each task's service
    difficulty_cdf: np.ndarray  # (K, D): P_v(d) cumulated
    edge_source: np.ndarray  # (E,)
    edge_target: np.ndarray  # (E,)
    edge_steps: np.ndarray  # (E, J)
    edge_cdf: np.ndarray  # (E, J)
    serve_steps: np.ndarray  # (K, Lmax, Lmax + 1, D, J): from level, to level, difficulty
    serve_cdf: np.ndarray  # same shape
    serve_reward: np.ndarray  # (K, Lmax, Lmax + 1): reward of raising l -> t
    observed: bool  # the difficulty is part of the state (False: durations marginalised, D = 1)
    adaptive: bool  # the difficulty is re-drawn after every service step
    single: bool  # one service action per visit

    @property
    def n_tasks(self) -> int:
        return len(self.task_node)


@dataclass(frozen=True)
class Decision:
    """One world action per execution asked: `kind` (STOP, SERVE, MOVE), `arg` (the target
    level of SERVE, the edge of MOVE) and whether the controller had to use its fallback rule."""

    kind: np.ndarray
    arg: np.ndarray
    fallback: np.ndarray


class Controller(Protocol):
    """Chooses world actions; may keep memory per execution (a macro action in progress)."""

    def start(self, runs: int) -> None:
        """Forget everything: `runs` fresh executions begin."""

    def act(self, runs: np.ndarray, tau: np.ndarray, node: np.ndarray, levels: np.ndarray,
            difficulty: np.ndarray, served: np.ndarray) -> Decision:
        """The next world action of each execution in `runs` (indices into 0..runs-1)."""


@dataclass(frozen=True)
class Event:
    """One world action of one execution: taken at `tau` at `node` with the difficulty
    observed there (`difficulty`), lasted `steps` (0 for stop); `completed` is False when it
    would have ended after the bound (the mission ended)."""

    tau: int
    node: int
    difficulty: int
    kind: str
    arg: int
    steps: int
    completed: bool
    reward: float
    fallback: bool


@dataclass(eq=False)
class Simulation:
    """The outcome of N executions."""

    rewards: np.ndarray  # total reward of each execution
    final_tau: np.ndarray  # elapsed steps when it ended (the bound is exceeded by an overrun)
    actions: np.ndarray  # world actions taken per execution (stop included)
    fallbacks: np.ndarray  # decisions per execution that used the controller's fallback rule
    trace: list[list[Event]] | None = field(default=None, repr=False)

    @property
    def runs(self) -> int:
        return len(self.rewards)

    def summary(self) -> dict[str, float]:
        return summarize(self.rewards)


def summarize(rewards: np.ndarray) -> dict[str, float]:
    """Mean, sample standard deviation (ddof = 1), standard error, min and max."""
    r = np.asarray(rewards, dtype=float)
    n = len(r)
    std = float(r.std(ddof=1)) if n > 1 else 0.0
    return {"runs": n, "mean": float(r.mean()), "std": std,
            "sem": std / np.sqrt(n) if n else float("nan"),
            "min": float(r.min()), "max": float(r.max())}


def draw(cdf: np.ndarray, values: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Inverse-CDF draws: row i of (`cdf`, `values`) with uniform u[i] in [0, 1)."""
    j = (cdf <= u[:, None]).sum(axis=1)
    return values[np.arange(len(u)), j]


def _draw_difficulty(world: WorldArrays, tasks: np.ndarray, rng: np.random.Generator):
    cdf = world.difficulty_cdf[tasks]
    u = rng.random(len(tasks))
    return (cdf <= u[:, None]).sum(axis=1)


def simulation_bytes(world: WorldArrays, runs: int) -> int:
    """About the peak memory of `simulate` for `runs` executions: every execution's state
    and a round's temporaries over all of them at once (the executions advance together, so
    the draws of one round interleave them and cannot be split into chunks without changing
    the numbers of a seed). Measured with tracemalloc: 1,831 bytes per execution for a
    translated policy on 6 task locations, 1,233 for the baseline on 20.

    >>> from uvcheck.api import load
    >>> from uvcheck.execution.world import WorldModel
    >>> world = WorldModel.of(load("models/uv_tiny.uvm"), 12).arrays
    >>> simulation_bytes(world, 1000)
    1920000
    """
    return runs * 64 * (world.n_tasks + 24)


def simulate(world: WorldArrays, controller: Controller, runs: int,
             rng: np.random.Generator, trace: bool = False) -> Simulation:
    """Execute `controller` `runs` times in `world` (see the module docstring)."""
    if runs < 1:
        raise ValueError("at least one execution is needed")
    horizon = world.horizon_steps
    n_tasks = world.n_tasks
    node = np.full(runs, world.start, dtype=np.int64)
    levels = np.zeros((runs, n_tasks), dtype=np.int64)
    difficulty = np.zeros(runs, dtype=np.int64)
    served = np.zeros(runs, dtype=bool)
    tau = np.zeros(runs, dtype=np.int64)
    reward = np.zeros(runs)
    actions = np.zeros(runs, dtype=np.int64)
    fallbacks = np.zeros(runs, dtype=np.int64)
    active = np.ones(runs, dtype=bool)
    first_task = world.node_task[world.start]
    if first_task >= 0 and world.observed:
        difficulty[:] = _draw_difficulty(world, np.full(runs, first_task), rng)
    events: list[list[Event]] | None = [[] for _ in range(runs)] if trace else None
    controller.start(runs)
    rounds = 0
    while True:
        idx = np.flatnonzero(active)
        if len(idx) == 0:
            break
        rounds += 1
        if rounds > 10 * (horizon + 2) * (1 + n_tasks):
            raise RuntimeError("the simulation does not terminate: a controller keeps taking "
                               "actions without time passing")
        decision = controller.act(idx, tau[idx], node[idx], levels[idx], difficulty[idx],
                                  served[idx])
        kind = np.asarray(decision.kind, dtype=np.int64)
        arg = np.asarray(decision.arg, dtype=np.int64)
        actions[idx] += 1
        fallbacks[idx] += np.asarray(decision.fallback, dtype=bool)
        if trace:
            before = (node[idx].copy(), difficulty[idx].copy())
        steps = np.zeros(len(idx), dtype=np.int64)
        gain = np.zeros(len(idx))
        completed = np.zeros(len(idx), dtype=bool)

        serve = kind == SERVE
        if serve.any():
            runs_s = idx[serve]
            task = world.node_task[node[runs_s]]
            if (task < 0).any():
                raise ValueError("a controller served at a node without a task")
            low = levels[runs_s, task]
            high = arg[serve]
            if ((high <= low) | (high > world.max_level[task])).any() or (
                    world.single and served[runs_s].any()):
                raise ValueError("a controller asked for a service step the world does not have")
            cdf = world.serve_cdf[task, low, high, difficulty[runs_s]]
            values = world.serve_steps[task, low, high, difficulty[runs_s]]
            delta = draw(cdf, values, rng.random(len(runs_s)))
            if (delta <= 0).any():
                raise ValueError("a controller asked for a service step the world does not have")
            ok = tau[runs_s] + delta <= horizon
            steps[serve] = delta
            completed[serve] = ok
            done = runs_s[ok]
            levels[done, task[ok]] = high[ok]
            gain[np.flatnonzero(serve)[ok]] = world.serve_reward[task[ok], low[ok], high[ok]]
            tau[runs_s] += delta
            if world.single:
                served[done] = True
            if world.adaptive and world.observed and len(done):
                difficulty[done] = _draw_difficulty(world, task[ok], rng)

        move = kind == MOVE
        if move.any():
            runs_m = idx[move]
            edge = arg[move]
            if (world.edge_source[edge] != node[runs_m]).any():
                raise ValueError("a controller took an edge that does not leave its node")
            delta = draw(world.edge_cdf[edge], world.edge_steps[edge], rng.random(len(runs_m)))
            ok = tau[runs_m] + delta <= horizon
            steps[move] = delta
            completed[move] = ok
            done = runs_m[ok]
            node[done] = world.edge_target[edge[ok]]
            served[done] = False
            tau[runs_m] += delta
            difficulty[done] = 0
            task = world.node_task[node[done]]
            drawn = task >= 0
            if world.observed and drawn.any():
                difficulty[done[drawn]] = _draw_difficulty(world, task[drawn], rng)

        reward[idx] += gain
        stop = kind == STOP
        ended = stop | ((serve | move) & ~completed)
        active[idx[ended]] = False
        if events is not None:  # tracing
            fb = np.asarray(decision.fallback, dtype=bool)
            for pos, run in enumerate(idx):
                events[run].append(Event(int(tau[run] - steps[pos]), int(before[0][pos]),
                                         int(before[1][pos]), KIND_NAMES[int(kind[pos])],
                                         int(arg[pos]), int(steps[pos]),
                                         bool(completed[pos] or stop[pos]), float(gain[pos]),
                                         bool(fb[pos])))
    return Simulation(reward, tau, actions, fallbacks, events)
