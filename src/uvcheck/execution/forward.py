"""A controller's exact value in its world, over the states *it* reaches, at any map size.

The world's semantics are read from `WorldArrays` (the simulator's tables, the mission's own
distributions), never from a compiled world: the probability mass of each world state (node,
levels, difficulty, served flag) with the controller's memory is pushed forward one time
layer τ = 0..H at a time. At τ the controller decides once for every state of the layer;
each outcome of the chosen action moves the state's mass to the layer of its end time (time
strictly increases, so each layer is complete when it is reached), and a completed service
step adds its reward times the mass that completed it. Nothing enumerates configurations:
the work follows the states the controller meets.

A controller may say which levels it never reads again (`Controller.forgotten_levels`, a
tour's stops already left); those are set to 0 before a layer is merged, so states that
behave the same from then on are one state. Every later decision and transition is the
same for them, so the value is unchanged.
"""
from __future__ import annotations

import functools
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from uvcheck.compiler.spaces.base import ChoiceKind

from .controllers import Controller


@dataclass(frozen=True)
class ForwardValue:
    """The controller's exact expected total reward, its probability of ending at home (stop
    at the start node within the bound), and the largest layer it met."""

    reward: float
    home: float
    widest_layer: int


_FIELDS = ("node", "difficulty", "served", "memory", "levels", "mass", "origin")


@dataclass
class _Layer:
    """States of one time layer: node, difficulty, served, memory, levels (n × K), mass, and
    the origin (`values_from`: the state a pushed row came from)."""

    node: np.ndarray
    difficulty: np.ndarray
    served: np.ndarray
    memory: np.ndarray
    levels: np.ndarray
    mass: np.ndarray
    origin: np.ndarray

    @classmethod
    def joined(cls, parts: list["_Layer"]) -> "_Layer":
        return cls(*(np.concatenate([getattr(p, f) for p in parts]) for f in _FIELDS))

    def take(self, index) -> "_Layer":
        return _Layer(*(getattr(self, f)[index] for f in _FIELDS))

    def merged(self) -> tuple["_Layer", np.ndarray]:
        """Equal states as one, their masses summed (and which merged state each row is).
        The states are grouped by a 64-bit hash of their bytes (sorting integers is about
        twice as fast as sorting whole rows), and every group is checked to hold equal
        states only; where one does not (a collision), they are grouped by the rows
        themselves."""
        words = self._words()
        with np.errstate(over="ignore"):  # the hash is arithmetic modulo 2**64
            hashed = words @ _multipliers(words.shape[1]) if len(words) else words[:, 0]
        _, first, inverse = np.unique(hashed, return_index=True, return_inverse=True)
        inverse = inverse.ravel()
        if not np.array_equal(words, words[first[inverse]]):
            rows = np.ascontiguousarray(words).view(np.dtype((np.void, 8 * words.shape[1])))
            _, first, inverse = np.unique(rows.ravel(), return_index=True, return_inverse=True)
            inverse = inverse.ravel()
        out = self.take(first)
        out.mass = np.bincount(inverse, weights=self.mass, minlength=len(first))
        return out, inverse

    def _words(self) -> np.ndarray:
        """Each state's fields as 64-bit words (n × w): the header as 32-bit integers, the
        levels as bytes, zero-padded to whole words."""
        n = len(self.mass)
        key = np.column_stack([self.node, self.difficulty, self.served, self.memory]) \
            .astype(np.int32).view(np.uint8).reshape(n, -1)
        levels = self.levels.view(np.uint8).reshape(n, -1)
        width = key.shape[1] + levels.shape[1]
        rows = np.zeros((n, -(-width // 8) * 8), np.uint8)
        rows[:, :key.shape[1]] = key
        rows[:, key.shape[1]:width] = levels
        return rows.view(np.uint64)


@functools.cache
def _multipliers(count: int) -> np.ndarray:
    """Fixed odd 64-bit multipliers of the row hash (seeded: every run merges alike)."""
    return np.random.default_rng(20261224).integers(0, 2**63, count, np.uint64) * 2 + 1


def _level_dtype(arrays) -> np.dtype:
    """The narrowest integer type of the levels: a layer's rows are mostly levels, and
    copying, joining and merging them is most of the pass's work on a large map."""
    return np.min_scalar_type(int(arrays.max_level.max(initial=0)))


def _probabilities(cdf: np.ndarray) -> np.ndarray:
    """Per-outcome probabilities of padded cumulative tables (last axis)."""
    return np.diff(cdf, axis=-1, prepend=0.0)


def forward_value(controller: Controller,
                  progress: Callable[[int, int], None] | None = None) -> ForwardValue:
    """The exact value of `controller` in its world (see the module docstring).

    >>> from uvcheck.api import load
    >>> from uvcheck.execution.world import WorldModel
    >>> from uvcheck.execution.controllers import Baseline
    >>> world = WorldModel.of(load("models/uv_tiny.uvm"), 24)
    >>> value = forward_value(Baseline(world))
    >>> round(value.reward, 6), value.widest_layer
    (126.626, 6)
    """
    arrays = controller.world.arrays
    horizon = arrays.horizon_steps
    draws = _probabilities(arrays.difficulty_cdf)
    pending: dict[int, list[_Layer]] = defaultdict(list)
    start = _Layer(np.array([arrays.start]), np.zeros(1, np.int64), np.zeros(1, bool),
                   np.zeros(1, np.int64), np.zeros((1, arrays.n_tasks), _level_dtype(arrays)),
                   np.ones(1), np.zeros(1, np.int64))
    pending[0].append(_arrived(arrays, draws, start))
    reward = home = 0.0
    widest = 0
    for tau in range(horizon + 1):
        if progress:
            progress(tau, horizon)
        if tau not in pending:
            continue
        layer, _ = _forgetting(controller, _Layer.joined(pending.pop(tau))).merged()
        widest = max(widest, len(layer.mass))
        stop, (_, mass, earned) = _decided(controller, draws, layer, tau, pending)
        home += float(layer.mass[stop & (layer.node == arrays.start)].sum())
        reward += float(mass @ earned)
    return ForwardValue(reward, home, widest)


def values_from(controller: Controller, tau, node, levels, difficulty) -> np.ndarray:
    """The controller's exact expected reward from each of the given world states (time,
    node, levels, the difficulty observed there), each taken over idle (memory 0): the
    states the controller reaches from all of them, found forward layer by layer and merged
    across them, then their values backward from the bound.

    >>> from uvcheck.api import load
    >>> from uvcheck.execution.world import WorldModel
    >>> from uvcheck.execution.controllers import Baseline
    >>> world = WorldModel.of(load("models/uv_tiny.uvm"), 24)
    >>> values_from(Baseline(world), [0, 20], [0, 0], [[0] * 6] * 2, [0, 0]).round(6)
    array([126.626,   0.   ])
    """
    arrays = controller.world.arrays
    draws = _probabilities(arrays.difficulty_cdf)
    tau = np.asarray(tau, np.int64)
    n = len(tau)
    # a pending row is an edge: from the state numbered `origin` (−1 − k: the k-th given
    # state) with probability `mass`
    given = _Layer(np.asarray(node, np.int64), np.asarray(difficulty, np.int64),
                   np.zeros(n, bool), np.zeros(n, np.int64),
                   np.asarray(levels).reshape(n, arrays.n_tasks).astype(_level_dtype(arrays)),
                   np.ones(n),
                   -1 - np.arange(n, dtype=np.int64))
    pending: dict[int, list[_Layer]] = defaultdict(list)
    _push(pending, tau, given)
    start = np.zeros(n, np.int64)
    sources, targets, probs, rewards, bounds = [], [], [], [], [0]
    for t in range(arrays.horizon_steps + 1):
        if t not in pending:
            continue
        joined = _forgetting(controller, _Layer.joined(pending.pop(t)))
        layer, which = joined.merged()
        number = bounds[-1] + which  # each row's merged state, numbered over all layers
        edge = joined.origin >= 0
        sources.append(joined.origin[edge])
        targets.append(number[edge])
        probs.append(joined.mass[edge])
        start[-1 - joined.origin[~edge]] = number[~edge]
        layer.origin = bounds[-1] + np.arange(len(layer.mass))
        layer.mass = np.ones(len(layer.mass))
        _, (origin, mass, earned) = _decided(controller, draws, layer, t, pending)
        rewards.append(np.bincount(origin - bounds[-1], weights=mass * earned,
                                   minlength=len(layer.mass)))
        bounds.append(bounds[-1] + len(layer.mass))
    value = np.concatenate(rewards) if rewards else np.zeros(0)
    source = np.concatenate(sources).astype(np.int64) if sources else np.zeros(0, np.int64)
    order = np.argsort(source, kind="stable")
    source = source[order]
    target = np.concatenate(targets).astype(np.int64)[order] if targets else source
    prob = np.concatenate(probs)[order] if probs else np.zeros(0)
    cuts = np.searchsorted(source, bounds)
    for lo, hi in zip(cuts[-2::-1], cuts[:0:-1]):  # the last layer first
        np.add.at(value, source[lo:hi], prob[lo:hi] * value[target[lo:hi]])
    return value[start]


def _forgetting(controller: Controller, layer: _Layer) -> _Layer:
    """`layer` with the levels the controller never reads again set to 0."""
    world = controller.world
    state = world.state(layer.node, layer.levels, layer.difficulty, layer.served)
    forgotten = controller.forgotten_levels(state, layer.memory)
    if forgotten is not None:
        layer.levels = np.where(forgotten, 0, layer.levels)
    return layer


def _decided(controller: Controller, draws, layer: _Layer, tau: int, pending):
    """The controller's decision for every state of the merged `layer` at `tau`, each
    action's completed outcomes pushed to their layers: (the states that stop, (origin,
    mass, reward) of every completed service step)."""
    world = controller.world
    arrays = world.arrays
    state = world.state(layer.node, layer.levels, layer.difficulty, layer.served)
    action, memory, _ = controller.decide(tau, state, layer.memory)
    kind = world.actions.kind[action]
    arg = world.actions.arg[action]
    layer.memory = np.asarray(memory, np.int64)
    serve = np.flatnonzero(kind == ChoiceKind.SERVE)
    done = (np.zeros(0, np.int64), np.zeros(0), np.zeros(0))
    if len(serve):
        done = _serve(arrays, draws, layer.take(serve), state["task"][serve],
                      state["level"][serve], arg[serve], tau, pending)
    move = np.flatnonzero(kind == ChoiceKind.MOVE)
    if len(move):
        _move(arrays, draws, layer.take(move), arg[move], tau, pending)
    return kind == ChoiceKind.STOP, done


def _serve(arrays, draws, here: _Layer, task, low, high, tau: int, pending):
    """Push the completed outcomes of service steps low→high: (origin, mass, reward) of
    each."""
    steps = arrays.serve_steps[task, low, high, here.difficulty]  # (n, J)
    probs = _probabilities(arrays.serve_cdf[task, low, high, here.difficulty])
    row, j = np.nonzero((probs > 0) & (tau + steps <= arrays.horizon_steps))
    done = here.take(row)
    done.mass = done.mass * probs[row, j]
    done.levels[np.arange(len(row)), task[row]] = high[row]  # a copy: row indexes
    done.served = np.full(len(row), arrays.single)
    completed = (done.origin, done.mass, arrays.serve_reward[task[row], low[row], high[row]])
    if arrays.adaptive and arrays.observed:
        done = _drawn(draws, done, task[row])
        _push(pending, tau + np.repeat(steps[row, j], draws.shape[1]), done)
    else:
        _push(pending, tau + steps[row, j], done)
    return completed


def _move(arrays, draws, here: _Layer, edge, tau: int, pending) -> None:
    """Push the completed outcomes of moves along `edge`."""
    steps = arrays.edge_steps[edge]
    probs = _probabilities(arrays.edge_cdf[edge])
    row, j = np.nonzero((probs > 0) & (tau + steps <= arrays.horizon_steps))
    moved = here.take(row)
    moved.mass = moved.mass * probs[row, j]
    moved.node = arrays.edge_target[edge[row]]
    moved.served = np.zeros(len(row), bool)
    moved.difficulty = np.zeros(len(row), np.int64)
    arrive = tau + steps[row, j]
    task = arrays.node_task[moved.node]
    drawing = (task >= 0) & arrays.observed
    if drawing.any():
        _push(pending, np.repeat(arrive[drawing], draws.shape[1]),
              _drawn(draws, moved.take(drawing), task[drawing]))
    if (~drawing).any():
        _push(pending, arrive[~drawing], moved.take(~drawing))


def _arrived(arrays, draws, start: _Layer) -> _Layer:
    """The start state, with its difficulty drawn where the start carries a task."""
    task = arrays.node_task[start.node]
    if arrays.observed and task[0] >= 0:
        return _drawn(draws, start, task)
    return start


def _drawn(draws: np.ndarray, states: _Layer, task: np.ndarray) -> _Layer:
    """Each state once per difficulty of its task's distribution, mass split by it."""
    n_diff = draws.shape[1]
    out = states.take(np.repeat(np.arange(len(states.mass)), n_diff))
    out.difficulty = np.tile(np.arange(n_diff), len(states.mass))
    out.mass = out.mass * draws[task].reshape(-1)
    return out


def _push(pending, when: np.ndarray, states: _Layer) -> None:
    """Each state into the layer of its time (states of probability 0 dropped): sorted by
    time once, each layer's part a slice of that."""
    keep = np.flatnonzero(states.mass > 0)
    order = keep[np.argsort(when[keep], kind="stable")]
    when, states = when[order], states.take(order)
    starts = np.flatnonzero(np.diff(when, prepend=-1))  # sorted: where each time begins
    ends = np.append(starts[1:], len(when))
    for t, a, b in zip(when[starts].tolist(), starts.tolist(), ends.tolist()):
        pending[t].append(states.take(slice(a, b)))
