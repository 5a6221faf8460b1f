"""Groups of locations solved jointly in real time: the per-location problems of the
Lagrangian bound (`weakly_coupled`) merged where several locations can only be reached
through one of them (docs/bounds.md, "Aisles solved jointly").

A `Group` is a handful of locations, member 0 its entrance, joined by `moves` (each charged
in full at the slot prices: every slot of it is the robot's) and left by `exits` (each
charging its first `head` slots, then `delay` uncharged slots before the next entry's charge
can start). Outside, the group may end, wait one slot, or enter: the `arrival` slots that end
at the entrance are charged and a difficulty is drawn there. Present at a member with
difficulty d it may end (owing `owed[member]` exit slots at the owed price), move, exit, or
serve the member's next level (duration from `steps`/`probs`, reward on completion, a fresh
difficulty after it; the step from level 0 pays the member's `gateway` share at the gateway
price when it starts). An action that cannot end by the horizon ends the problem with nothing
more, owing the member's exits. The state is (time, member, every member's level,
difficulty): every level is tracked, so the value is the group's optimum, not a restriction.

`group_values` gives W_g for slot prices λ_t, the owed price μ and the gateway price ν, by
backward induction in time (a ring of the future times an action can reach).

>>> shelf = dict(reward=np.array([[10.0], [10.0]]), steps=np.full((2, 1, 1, 1), 2),
...              probs=np.ones((2, 1, 1, 1)), draw=np.ones((2, 1)), tops=np.array([1, 1]))
>>> aisle = Group(earliest=0, arrival=1, moves=(GroupMove(0, 1, np.array([1]),
...               np.array([1.0])), GroupMove(1, 0, np.array([1]), np.array([1.0]))),
...               exits=(GroupExit(0, 1, 0),), owed=np.array([1, 2]),
...               gateway=np.zeros(2), **shelf)
>>> group_values([aisle], 5, np.zeros(5)).tolist()  # enter by 1, serve one shelf by 3
[10.0]
>>> group_values([aisle], 5, np.ones(5), owed_price=1.0).tolist()  # 10 less 3 slots and 1 owed
[6.0]
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .weakly_coupled import Location, PriceBound, timed_values

__all__ = ["Group", "GroupExit", "GroupMove", "grouped_bound", "group_values"]


@dataclass(frozen=True, eq=False)
class GroupMove:
    """A move between two members, its duration's step outcomes and their probabilities."""

    source: int
    target: int
    steps: np.ndarray
    probs: np.ndarray


@dataclass(frozen=True)
class GroupExit:
    """A way out of the group from `member`: `head` charged slots, then `delay` slots before
    the next entry's charged part can start."""

    member: int
    head: int
    delay: int


@dataclass(frozen=True, eq=False)
class Group:
    """Members 0..n−1 (0: the entrance). Per member: the reward of each level step (n, top),
    their durations `steps`/`probs` (n, top, D, J; probability 0 pads), the difficulty
    distribution `draw` (n, D) and the top level `tops` (n,); the exit slots owed if the run
    ends there (`owed`, n) and the gateway share (`gateway`, n). `earliest`: the first slot
    an entry's charge can start (beyond the horizon: the group is never entered)."""

    earliest: int
    arrival: int
    reward: np.ndarray
    steps: np.ndarray
    probs: np.ndarray
    draw: np.ndarray
    tops: np.ndarray
    moves: tuple[GroupMove, ...]
    exits: tuple[GroupExit, ...]
    owed: np.ndarray
    gateway: np.ndarray

    @property
    def combinations(self) -> int:
        """Level combinations: every level of every member."""
        return int(np.prod(np.asarray(self.tops, np.int64) + 1))


def group_values(groups: Sequence[Group], horizon: int, slot_prices: np.ndarray,
                 owed_price: float = 0.0, gateway_price: float = 0.0) -> np.ndarray:
    """W_g(λ, μ, ν) of every group: its optimum of reward less the prices of its charged
    slots, owed slots and gateway shares, from outside at its earliest slot."""
    cum = np.concatenate([[0.0], np.cumsum(np.asarray(slot_prices, float))])
    return np.array([_value(g, horizon, cum, owed_price, gateway_price) for g in groups])


def grouped_bound(locations: Sequence[Location], groups: Sequence[Group],
                  grouped: Sequence[Sequence[int]], horizon: int, slot_prices: np.ndarray,
                  owed_price: float, gateway_price: float, owed: int,
                  alone: Sequence[float] | None = None) -> PriceBound:
    """Σ_t λ_t + μ·`owed` + Σ_g W_g + Σ_{v in no group} W_v at these prices, a bound for
    every λ, μ, ν ≥ 0: `grouped` holds each group's location indices, `alone` the
    locations' own W_v at these prices where known (else solved here)."""
    prices = np.asarray(slot_prices, float)
    own = (timed_values(locations, horizon, prices, owed_price, gateway_price).values
           if alone is None else alone)
    joint = group_values(groups, horizon, prices, owed_price, gateway_price)
    members = {k for group in grouped for k in group}
    rest = [float(w) for k, w in enumerate(own) if k not in members]
    upper = float(prices.sum() + owed_price * owed + sum(rest) + joint.sum())
    return PriceBound(upper, float(prices.mean()) if len(prices) else 0.0, 1,
                      tuple(rest) + tuple(joint.tolist()), prices, owed_price, gateway_price)


def _value(group: Group, h: int, cum: np.ndarray, owed_price: float,
           gateway_price: float) -> float:
    """W_g: backward in time over (member, level combination), outside beside it."""
    if group.earliest > h:
        return 0.0
    if group.arrival < 1 or any(ex.head + ex.delay < 1 for ex in group.exits):
        raise ValueError("an entry, and an exit with its delay, must last at least one slot")
    n, combos = len(group.tops), group.combinations
    stride = np.cumprod(np.concatenate([[1], np.asarray(group.tops[:-1], np.int64) + 1]))
    owes = -owed_price * np.asarray(group.owed, float)
    serving = [_serving(group, i, stride, combos, gateway_price) for i in range(n)]
    ring = _reach(group, h) + 1  # the times an action reads: t + 1 .. t + reach
    drawn = np.zeros((ring, n, combos))  # on arrival at a member, before the draw
    outside = np.zeros((ring, combos))
    start = 0.0

    def priced(until, t: int) -> np.ndarray:
        return cum[np.minimum(until, h)] - cum[t]

    for t in range(h, -1, -1):
        here = np.empty((n, combos))
        for i in range(n):
            best = _leaving(group, i, t, h, ring, drawn, outside, priced, owes[i])
            serve = np.full((combos, group.draw.shape[1]), -np.inf)
            for step in serving[i]:
                serve[step.combos] = step.value(t, h, ring, drawn[:, i], priced, owes[i])
            here[i] = np.maximum(best[:, None], serve) @ group.draw[i]
        enter = np.full(combos, -np.inf)
        if t + group.arrival <= h:
            enter = drawn[(t + group.arrival) % ring, 0] - priced(t + group.arrival, t)
        wait = outside[(t + 1) % ring] if t < h else np.zeros(combos)
        drawn[t % ring] = here
        outside[t % ring] = np.maximum(np.maximum(wait, 0.0), enter)
        if t == group.earliest:  # (the ring holds only the last few times)
            start = float(outside[t % ring, 0])
    return start


def _leaving(group: Group, i: int, t: int, h: int, ring: int, drawn: np.ndarray,
             outside: np.ndarray, priced, owes: float) -> np.ndarray:
    """At member i at time t, per level combination, the best of ending (owing), each move
    to another member and each exit."""
    best = np.full(drawn.shape[2], owes)
    for mv in group.moves:
        if mv.source == i:
            after = t + mv.steps
            fits = after <= h
            ahead = drawn[after[fits] % ring, mv.target]  # (outcomes that fit, C)
            value = mv.probs[fits] @ (ahead - priced(after[fits], t)[:, None])
            best = np.maximum(best, value + mv.probs[~fits].sum() * owes)
    for ex in group.exits:
        if ex.member == i and t + ex.head <= h:
            back = t + ex.head + ex.delay
            later = outside[back % ring] if back <= h else 0.0
            best = np.maximum(best, later - priced(t + ex.head, t))
    return best


@dataclass(frozen=True, eq=False)
class _Step:
    """Member i's service step from one level: the level combinations it applies to, the
    combinations after it, its distinct durations and their chances per difficulty
    (D × U), its reward and the gateway price it pays when it starts."""

    combos: np.ndarray
    above: np.ndarray
    durations: np.ndarray
    chances: np.ndarray
    reward: float
    starts: float

    def value(self, t: int, h: int, ring: int, drawn: np.ndarray, priced, owes: float):
        """Its expected value at time t per (combination, difficulty)."""
        after = t + self.durations
        fits = after <= h
        future = drawn[after[fits] % ring][:, self.above]  # (U that fit, combinations)
        chances = self.chances[:, fits]
        done = chances @ (future - priced(after[fits], t)[:, None])  # (D, combinations)
        ends = self.chances[:, ~fits].sum(axis=1)
        return (done + (self.reward * chances.sum(axis=1) + owes * ends
                        - self.starts)[:, None]).T


def _serving(group: Group, i: int, stride: np.ndarray, combos: int,
             gateway_price: float) -> list[_Step]:
    """Member i's service steps, one per level below its top (fixed over time)."""
    level = (np.arange(combos) // stride[i]) % (int(group.tops[i]) + 1)
    found = []
    for low in range(int(group.tops[i])):
        steps, probs = group.steps[i][low], group.probs[i][low]  # (D, J)
        durations = np.unique(steps[probs > 0])
        chances = np.stack([np.bincount(np.searchsorted(durations, steps[d][probs[d] > 0]),
                                        probs[d][probs[d] > 0], len(durations))
                            for d in range(len(steps))])
        at = np.flatnonzero(level == low)
        starts = gateway_price * float(group.gateway[i]) if low == 0 else 0.0
        found.append(_Step(at, at + stride[i], durations, chances,
                           float(group.reward[i][low]), starts))
    return found


def _reach(group: Group, h: int) -> int:
    """The most time steps ahead (at most h + 1) any action of the group reads."""
    spans = [int(group.steps.max(initial=1)), group.arrival]
    spans += [int(mv.steps.max(initial=1)) for mv in group.moves]
    spans += [ex.head + ex.delay for ex in group.exits]
    return max(min(max(spans), h + 1), 1)
