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
backward induction in time (a ring of the future times an action can reach);
`group_policies` also the optimal policy's occupation (every time kept, then a forward
pass), which `GroupProblems` hands to `weakly_coupled.time_indexed_bound` as the groups'
columns.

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

from .weakly_coupled import Location, Policies, PriceBound, timed_values

__all__ = ["Group", "GroupExit", "GroupMove", "GroupProblems", "group_policies", "grouped_bound",
           "group_values"]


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


@dataclass(frozen=True, eq=False)
class GroupProblems:
    """The groups as the time-indexed bound's joint problems
    (`weakly_coupled.JointProblems`): `covers` (G × K) marks each group's locations."""

    groups: tuple[Group, ...]
    covers: np.ndarray
    horizon: int

    @classmethod
    def of(cls, groups: Sequence[Group], grouped: Sequence[Sequence[int]], k: int,
           horizon: int) -> GroupProblems:
        """From each group's location indices among the K locations."""
        covers = np.zeros((len(groups), k), bool)
        for g, members in enumerate(grouped):
            covers[g, list(members)] = True
        return cls(tuple(groups), covers, horizon)

    def values(self, slot_prices: np.ndarray, owed_price: float,
               gateway_price: float) -> np.ndarray:
        return group_values(self.groups, self.horizon, slot_prices, owed_price, gateway_price)

    def policies(self, slot_prices: np.ndarray, owed_price: float,
                 gateway_price: float) -> Policies:
        return group_policies(self.groups, self.horizon, slot_prices, owed_price,
                              gateway_price)


def group_values(groups: Sequence[Group], horizon: int, slot_prices: np.ndarray,
                 owed_price: float = 0.0, gateway_price: float = 0.0) -> np.ndarray:
    """W_g(λ, μ, ν) of every group: its optimum of reward less the prices of its charged
    slots, owed slots and gateway shares, from outside at its earliest slot."""
    cum = np.concatenate([[0.0], np.cumsum(np.asarray(slot_prices, float))])
    return np.array([_value(g, horizon, cum, owed_price, gateway_price) for g in groups])


def group_policies(groups: Sequence[Group], horizon: int, slot_prices: np.ndarray,
                   owed_price: float = 0.0, gateway_price: float = 0.0) -> Policies:
    """W_g(λ, μ, ν) of every group and its optimal policy's expected reward, charged slots,
    owed slots and gateway slots (the group's column in the occupation LP of
    `weakly_coupled.time_indexed_bound`): the backward pass keeps every time (its table,
    members × combinations per slot, is small where a group is), then a forward pass."""
    cum = np.concatenate([[0.0], np.cumsum(np.asarray(slot_prices, float))])
    found = []
    for group in groups:
        solved = _Pass(group, horizon, cum, owed_price, gateway_price)
        value = solved.backward(keep=True)
        found.append((value,) + solved.forward())
    values, rewards, charge, owed, gateway = zip(*found) if found else ((),) * 5
    return Policies(np.array(values, float), np.array(rewards, float),
                    np.array(charge, float).reshape(len(found), horizon),
                    np.array(owed, float), np.array(gateway, float))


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
    return _Pass(group, h, cum, owed_price, gateway_price).backward(keep=False)


class _Pass:
    """One group's backward induction in time (per level combination: the values on arrival
    at each member, before the draw, and outside) and, where every time is kept, the
    forward pass of its optimal policy's occupation."""

    def __init__(self, group: Group, h: int, cum: np.ndarray, owed_price: float,
                 gateway_price: float):
        if group.arrival < 1 or any(ex.head + ex.delay < 1 for ex in group.exits):
            raise ValueError("an entry, and an exit with its delay, must last at least one slot")
        self.group, self.h, self.cum = group, h, cum
        self.n, self.combos = len(group.tops), group.combinations
        stride = np.cumprod(np.concatenate([[1], np.asarray(group.tops[:-1], np.int64) + 1]))
        self.owes = -owed_price * np.asarray(group.owed, float)
        self.serving = [_serving(group, i, stride, self.combos, gateway_price)
                        for i in range(self.n)]
        self.ring = 1
        self.drawn = np.zeros((1, self.n, self.combos))
        self.outside = np.zeros((1, self.combos))

    def priced(self, until, t: int) -> np.ndarray:
        return self.cum[np.minimum(until, self.h)] - self.cum[t]

    def backward(self, keep: bool) -> float:
        """W_g; `keep`: every time's values are kept (for `forward`), else only a ring of
        the future times an action can read (t + 1 .. t + reach)."""
        group, h, n = self.group, self.h, self.n
        if group.earliest > h:
            return 0.0
        self.ring = h + 2 if keep else _reach(group, h) + 1
        self.drawn = np.zeros((self.ring, n, self.combos))
        self.outside = np.zeros((self.ring, self.combos))
        start = 0.0
        for t in range(h, -1, -1):
            here = np.empty((n, self.combos))
            for i in range(n):
                best = np.max([value for _, value in self.leaving(i, t)], axis=0)
                here[i] = np.maximum(best[:, None], self.serve(i, t)) @ group.draw[i]
            self.drawn[t % self.ring] = here
            self.outside[t % self.ring] = self.outside_options(t).max(axis=0)
            if t == group.earliest:  # (the ring holds only the last few times)
                start = float(self.outside[t % self.ring, 0])
        return start

    def leaving(self, i: int, t: int) -> list[tuple[GroupMove | GroupExit | None, np.ndarray]]:
        """At member i at time t, per level combination: ending (None, owing), each move to
        another member and each exit, with its value."""
        group, h, ring = self.group, self.h, self.ring
        found: list[tuple[GroupMove | GroupExit | None, np.ndarray]] = [
            (None, np.full(self.combos, self.owes[i]))]
        for mv in group.moves:
            if mv.source == i:
                after = t + mv.steps
                fits = after <= h
                ahead = self.drawn[after[fits] % ring, mv.target]  # (outcomes that fit, C)
                value = mv.probs[fits] @ (ahead - self.priced(after[fits], t)[:, None])
                found.append((mv, value + mv.probs[~fits].sum() * self.owes[i]))
        for ex in group.exits:
            if ex.member == i and t + ex.head <= h:
                back = t + ex.head + ex.delay
                later = self.outside[back % ring] if back <= h else np.zeros(self.combos)
                found.append((ex, later - self.priced(t + ex.head, t)))
        return found

    def serve(self, i: int, t: int) -> np.ndarray:
        """Serving member i's next level at time t, per (combination, difficulty); −inf at
        its top level."""
        serve = np.full((self.combos, self.group.draw.shape[1]), -np.inf)
        for step in self.serving[i]:
            serve[step.combos] = step.value(t, self.h, self.ring, self.drawn[:, i],
                                            self.priced, self.owes[i])
        return serve

    def outside_options(self, t: int) -> np.ndarray:
        """Outside at time t, per level combination: end, wait one slot, enter (charged
        until the arrival at the entrance)."""
        group, h, ring = self.group, self.h, self.ring
        wait = self.outside[(t + 1) % ring] if t < h else np.zeros(self.combos)
        enter = np.full(self.combos, -np.inf)
        if t + group.arrival <= h:
            enter = (self.drawn[(t + group.arrival) % ring, 0]
                     - self.priced(t + group.arrival, t))
        return np.stack([np.zeros(self.combos), wait, enter])

    def forward(self) -> tuple[float, np.ndarray, float, float]:
        """The optimal policy's expected reward, charged slots (H,), owed exit slots and
        gateway slots, by pushing its probability mass forward in time from outside at the
        earliest slot (after `backward(keep=True)`; every action lasts a slot or more)."""
        group, h = self.group, self.h
        flow = _Flow(h, self.n, self.combos)
        if group.earliest <= h:
            flow.outside[group.earliest, 0] = 1.0
        for t in range(group.earliest, h + 1):
            for i in range(self.n):
                present = flow.arriving[t, i][:, None] * group.draw[i][None, :]  # (C, D)
                if present.any():
                    self._member(flow, i, t, present)
            mass = flow.outside[t]
            if mass.any():
                choice = np.argmax(self.outside_options(t), axis=0)
                if t < h:
                    flow.outside[t + 1] += np.where(choice == 1, mass, 0.0)
                entering = np.where(choice == 2, mass, 0.0)
                if entering.any():
                    flow.charged(np.array([entering.sum()]), t, np.array([t + group.arrival]))
                    flow.arriving[t + group.arrival, 0] += entering
        return flow.reward, np.cumsum(flow.charge)[:h], flow.owed, flow.gateway

    def _member(self, flow: _Flow, i: int, t: int, present: np.ndarray) -> None:
        """The optimal choices of the mass present at member i at time t, pushed on."""
        group, h = self.group, self.h
        options = self.leaving(i, t)
        values = np.stack([value for _, value in options])
        serving = np.where(self.serve(i, t) > values.max(axis=0)[:, None], present, 0.0)
        leaving, best = (present - serving).sum(axis=1), np.argmax(values, axis=0)
        for choice, (action, _) in enumerate(options):
            mass = np.where(best == choice, leaving, 0.0)
            if not mass.any():
                continue
            if action is None:  # ends here, owing the exits
                flow.owed += mass.sum() * group.owed[i]
            elif isinstance(action, GroupMove):
                after = t + action.steps
                fits = after <= h
                flow.charged(mass.sum() * action.probs[fits], t, after[fits])
                for arrival, chance in zip(after[fits], action.probs[fits]):
                    flow.arriving[arrival, action.target] += chance * mass
                flow.owed += mass.sum() * action.probs[~fits].sum() * group.owed[i]
            else:
                flow.charged(np.array([mass.sum()]), t, np.array([t + action.head]))
                if t + action.head + action.delay <= h:
                    flow.outside[t + action.head + action.delay] += mass
        for level, step in enumerate(self.serving[i]):
            mass = serving[step.combos]  # (combinations at this level, D)
            if not mass.any():
                continue
            if level == 0:
                flow.gateway += mass.sum() * float(group.gateway[i])
            outcomes = mass @ step.chances  # (combinations, durations)
            after = t + step.durations
            fits = after <= h
            done = outcomes[:, fits]
            flow.charged(done.sum(axis=0), t, after[fits])
            flow.reward += done.sum() * step.reward
            for arrival, landing in zip(after[fits], done.T):
                flow.arriving[arrival, i, step.above] += landing  # one level up
            flow.owed += outcomes[:, ~fits].sum() * group.owed[i]


class _Flow:
    """The probability mass of a group's forward pass and what it has earned and spent."""

    def __init__(self, h: int, n: int, combos: int):
        self.arriving = np.zeros((h + 2, n, combos))
        self.outside = np.zeros((h + 2, combos))
        self.charge = np.zeros(h + 2)  # mass starting a charged slot at t, less mass ending
        self.reward = self.owed = self.gateway = 0.0

    def charged(self, amounts: np.ndarray, t: int, until: np.ndarray) -> None:
        """Mass `amounts[j]` charged from slot t until slot `until[j]`."""
        self.charge[t] += amounts.sum()
        np.add.at(self.charge, until, -amounts)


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
