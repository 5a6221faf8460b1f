"""Service levels and cleaning durations per dirtiness level.

A room is brought up one level at a time (mission model, section 4): 0 -> 1 vacuumed,
1 -> 2 mopped, 2 -> 3 sanitised (high-touch surfaces wiped). Each step's duration is a
categorical distribution in whole minutes for an office room of about 15 m^2, longer for
dirtier rooms: vacuuming 3-4 min when clean, 6-10 min when filthy (a robot vacuum covers
roughly 3-5 m^2/min on a clear floor and needs repeated passes on soiled carpet).

A multi-level step l -> l' (single-service models) is the sum of the independent
incremental steps, i.e. the convolution of their distributions, so single and
incremental service agree in distribution (needed to execute one's policy in the other).
"""
from __future__ import annotations

import numpy as np

from .archetypes import DIRTINESS

# (name, reward) of levels 1..3; reward halves per level like the UV domain's R1, R1/2, R1/4.
LEVELS = (("vacuumed", 100), ("mopped", 50), ("sanitised", 25))

# STEP_MINUTES[l][d] = {minutes: probability} for the step l -> l+1 at dirtiness d.
STEP_MINUTES: tuple[dict[str, dict[int, float]], ...] = (
    {"clean": {3: 0.6, 4: 0.4},                 # vacuum
     "dirty": {4: 0.3, 5: 0.5, 6: 0.2},
     "filthy": {6: 0.3, 8: 0.5, 10: 0.2}},
    {"clean": {4: 0.7, 5: 0.3},                 # mop
     "dirty": {5: 0.4, 6: 0.4, 8: 0.2},
     "filthy": {8: 0.3, 10: 0.5, 12: 0.2}},
    {"clean": {2: 0.8, 3: 0.2},                 # sanitise
     "dirty": {2: 0.3, 3: 0.5, 4: 0.2},
     "filthy": {3: 0.3, 4: 0.4, 5: 0.3}},
)


def step_distribution(level: int, dirtiness: str) -> tuple[np.ndarray, np.ndarray]:
    """(seconds, probabilities) of the incremental step ``level -> level + 1``.

    >>> step_distribution(0, "clean")
    (array([180, 240]), array([0.6, 0.4]))
    """
    table = STEP_MINUTES[level][dirtiness]
    return np.array(list(table)) * 60, np.array(list(table.values()))


def convolve(a, b) -> tuple[np.ndarray, np.ndarray]:
    """The distribution of the sum of two independent durations, outcomes sorted.

    >>> convolve((np.array([1, 2]), np.array([.5, .5])), (np.array([1, 2]), np.array([.5, .5])))
    (array([2, 3, 4]), array([0.25, 0.5 , 0.25]))
    """
    total = np.add.outer(a[0], b[0]).ravel()
    mass = np.multiply.outer(a[1], b[1]).ravel()
    outcomes, inverse = np.unique(total, return_inverse=True)
    return outcomes, np.bincount(inverse, weights=mass)


def transition_distribution(level: int, target: int, dirtiness: str):
    """(seconds, probabilities) of serving ``level -> target``: the sum of its steps.

    >>> t, p = transition_distribution(0, 2, "clean"); int(t.min()), int(t.max())
    (420, 540)
    """
    if not 0 <= level < target <= len(LEVELS) or dirtiness not in DIRTINESS:
        raise ValueError(f"no transition {level} -> {target} at {dirtiness!r}")
    dist = step_distribution(level, dirtiness)
    for step in range(level + 1, target):
        dist = convolve(dist, step_distribution(step, dirtiness))
    return dist


def transitions(incremental_only: bool = False) -> list[tuple[int, int]]:
    """The (l, l') pairs a service needs: l -> l+1 for incremental, all l < l' for single.

    >>> transitions(True)
    [(0, 1), (1, 2), (2, 3)]
    """
    n = len(LEVELS)
    return [(l, l + 1) for l in range(n)] if incremental_only else [
        (l, t) for l in range(n) for t in range(l + 1, n + 1)]
