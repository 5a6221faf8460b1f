"""The section tour: the best policy that visits small sections of locations in a fixed
order, navigating freely inside each, solved exactly by backward induction in time.

A `Section` is a handful of locations joined by direct moves (an aisle, or a stretch of
one). Inside a section the robot may serve the location it is at (one level step: its
duration drawn from the level and the difficulty seen, the difficulty re-drawn after it),
move to another member, stop, or *leave* along a `Leg` to a member of a later section. Every
action completes only if it ends within the horizon H; an action that would end later ends
the run with nothing more. A section is entered with its levels all 0 (it was never visited
before), so its state is (time, member, the members' levels, the difficulty seen): small
enough for exact backward induction, section by section from the last, each section's
leaving value read from the later sections' entry values.

Levels above `cap` are never served (a restriction of the policy, which keeps the table of
level combinations small). The result is a real policy's exact value and decisions
(`Plan`), so it is a lower bound on the optimum of any model whose dynamics these are.

>>> steps = np.array([[[2]]]); probs = np.array([[[1.0]]])
>>> one = Section(tasks=np.array([0]), reward=np.array([[5.0]]), steps=steps[None],
...               probs=probs[None], draw=np.array([[1.0]]), cap=1, moves=(),
...               tops=np.array([1]))
>>> plan = solve(Problem((one, one), (Leg(-1, 0, 0, 0, np.array([1]), np.array([1.0])),
...                                   Leg(0, 0, 1, 0, np.array([1]), np.array([1.0]))), None), 6)
>>> plan.value  # arrive at 1, serve until 3, travel until 4, serve until 6
10.0
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["LEAVE", "Leg", "Move", "Plan", "Problem", "SERVE", "STOP", "Section", "ceiling",
           "solve"]

STOP, SERVE, LEAVE = 0, 1, 2  # decision codes; MOVE_BASE + j: the section's move j
MOVE_BASE = 3


@dataclass(frozen=True, eq=False)
class Move:
    """A move between two members of a section: its step distribution and a label of the
    caller's (which edge or path it takes)."""

    source: int
    target: int
    steps: np.ndarray
    probs: np.ndarray
    label: int = 0


@dataclass(frozen=True, eq=False)
class Section:
    """Members 0..n−1: `tasks` (the caller's task ids), per member the reward of each level
    step (n, top), its durations `steps`/`probs` (n, top, D, J; probability 0 pads) and the
    difficulty distribution `draw` (n, D), its top level `tops` (n,); levels 0..`cap` are
    tracked (a member is served up to min(cap, its top))."""

    tasks: np.ndarray
    reward: np.ndarray
    steps: np.ndarray
    probs: np.ndarray
    draw: np.ndarray
    cap: int
    moves: tuple[Move, ...]
    tops: np.ndarray

    @property
    def combinations(self) -> int:
        return (self.cap + 1) ** len(self.tasks)


@dataclass(frozen=True, eq=False)
class Leg:
    """Travel from member `source_member` of section `source` (−1: from the start) to
    member `target_member` of the later section `target`, its duration `steps`/`probs`."""

    source: int
    source_member: int
    target: int
    target_member: int
    steps: np.ndarray
    probs: np.ndarray


@dataclass(frozen=True, eq=False)
class Problem:
    """The sections in visiting order, the legs, and where the run starts: (section,
    member) when the start is a member, else None (the run begins with a leg from the
    start, or stops)."""

    sections: tuple[Section, ...]
    legs: tuple[Leg, ...]
    start: tuple[int, int] | None


@dataclass(frozen=True, eq=False)
class Plan:
    """The optimal section-tour policy: its value, per section the decision code of every
    (τ, member, level combination, difficulty) (int8, (H + 1, n, C, D)), the leg each
    member leaves by at each τ (−1: stop instead; (n, H + 1)), and the start's leg (−1:
    stop; None when the run starts in a section)."""

    value: float
    decisions: tuple[np.ndarray, ...]
    leaving: tuple[np.ndarray, ...]
    start_leg: int | None

    @staticmethod
    def combination(section: Section, levels: np.ndarray) -> np.ndarray:
        """The level-combination index of members' levels (states × n), each ≤ cap."""
        stride = (section.cap + 1) ** np.arange(len(section.tasks))
        return np.asarray(levels, np.int64) @ stride


def ceiling(problem: Problem) -> float:
    """The most any section tour of `problem` can earn: every level step within the caps."""
    total = 0.0
    for section in problem.sections:
        served = np.minimum(section.tops, section.cap)
        steps = np.arange(section.reward.shape[1])[None, :] < served[:, None]
        total += float((section.reward * steps).sum())
    return total


def solve(problem: Problem, horizon: int) -> Plan:
    """Backward induction over the sections (last first), in time within each."""
    h = horizon
    n_sections = len(problem.sections)
    entry: list[np.ndarray] = [np.zeros(0)] * n_sections  # (n, H + 1): arriving, fresh draw
    decisions: list[np.ndarray] = [np.zeros(0, np.int8)] * n_sections
    leaving: list[np.ndarray] = [np.zeros(0, np.int64)] * n_sections
    by_source: dict[tuple[int, int], list[int]] = {}
    for index, leg in enumerate(problem.legs):
        by_source.setdefault((leg.source, leg.source_member), []).append(index)
    for g in range(n_sections - 1, -1, -1):
        section = problem.sections[g]
        best = [_best_leg(problem.legs, by_source.get((g, member), []), entry, h)
                for member in range(len(section.tasks))]
        drawn, decisions[g] = _section(section, np.array([b[0] for b in best]), h)
        entry[g] = drawn[:, :h + 1, 0]
        leaving[g] = np.array([b[1] for b in best])
    start_leg: int | None = None
    if problem.start is not None:
        g, member = problem.start
        value = float(entry[g][member, 0])
    else:
        values, legs = _best_leg(problem.legs, by_source.get((-1, 0), []), entry, h)
        value, start_leg = float(values[0]), int(legs[0])
    return Plan(value, tuple(decisions), tuple(leaving), start_leg)


def _best_leg(legs, indices, entry, h: int) -> tuple[np.ndarray, np.ndarray]:
    """The best of stopping (0, leg −1) and each leg, at every τ = 0..H."""
    best, which = np.zeros(h + 1), np.full(h + 1, -1, np.int64)
    tau = np.arange(h + 1)
    for index in indices:
        leg = legs[index]
        ahead = np.concatenate([entry[leg.target][leg.target_member], np.zeros(1)])
        arrive = tau[:, None] + leg.steps[None, :]
        value = (np.where(arrive <= h, ahead[np.minimum(arrive, h + 1)], 0.0)
                 * leg.probs[None, :]).sum(axis=1)
        better = value > best
        best, which = np.where(better, value, best), np.where(better, index, which)
    return best, which


def _section(section: Section, leave_value: np.ndarray, h: int):
    """Backward induction in time over one section's states: the value on arrival at each
    member before the difficulty is drawn, (n, H + 2, C), and the decisions."""
    n, top = section.reward.shape
    n_diff = section.draw.shape[1]
    combos = section.combinations
    cc = np.arange(combos)
    stride = (section.cap + 1) ** np.arange(n)
    drawn = np.zeros((n, h + 2, combos))
    decisions = np.zeros((h + 1, n, combos, n_diff), np.int8)
    tables = []
    for i in range(n):  # per member: what a service step reads, fixed over time
        level = (cc // stride[i]) % (section.cap + 1)
        can = level < min(section.cap, int(section.tops[i]))
        low = np.minimum(level, top - 1)
        tables.append((can, section.steps[i][low], section.probs[i][low],
                       section.reward[i][low][:, None, None],
                       np.minimum(cc + stride[i], combos - 1)[:, None, None]))
    moves_from = [[(j, mv) for j, mv in enumerate(section.moves) if mv.source == i]
                  for i in range(n)]
    for t in range(h, -1, -1):
        for i in range(n):
            leave = leave_value[i, t]
            best = np.full(combos, max(leave, 0.0))
            code = np.full(combos, LEAVE if leave > 0 else STOP, np.int8)
            for j, mv in moves_from[i]:
                after = t + mv.steps
                fits = after <= h
                value = mv.probs[fits] @ drawn[mv.target, after[fits]]
                better = value > best
                best, code = np.where(better, value, best), np.where(better, MOVE_BASE + j, code)
            can, steps, probs, reward, above = tables[i]
            after = t + steps  # (C, D, J)
            gain = np.where(after <= h, reward + drawn[i, np.minimum(after, h + 1), above], 0.0)
            serve = np.where(can[:, None], (probs * gain).sum(axis=2), -np.inf)
            present = np.maximum(best[:, None], serve)
            decisions[t, i] = np.where(serve > best[:, None], SERVE, code[:, None])
            drawn[i, t] = present @ section.draw[i]
    return drawn, decisions
