"""Exact rational solution of a time-layered MDP, to check the float engine on small models.

The same backward recursion as `sweep.solve` — over τ = H, H-1, ..., 0, every choice's
value the probability-weighted values of its outcomes plus its reward if it ends within the
bound, the best choice per configuration, target configurations fixed at the target value —
but in `fractions.Fraction`, so no rounding happens anywhere after the model's numbers are
read. It is written as plain per-state Python loops over the (configuration, τ) pairs
reachable from the initial state: slow, and **for small models only**. A model with more
than `MAX_PAIRS` reachable pairs is refused with `TooLargeForExact` (the float engine is
exact up to rounding and is the tool for large models).

The `TimedMDP` stores floats, so each probability and reward is first turned back into the
rational number the model meant, by `rational` (see there for the rule and why).
Infinite values (a reward to a target that some policy misses) stay `math.inf`, which
compares and adds correctly with Fractions.

>>> rational(0.1), rational(0.1 + 0.2), rational(1 / 3)
(Fraction(1, 10), Fraction(3, 10), Fraction(1, 3))
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from uvcheck.errors import BudgetError
from uvcheck.vocabulary import Direction, QueryKind

from .query import Query
from .timed import TimedMDP

__all__ = ["MAX_PAIRS", "ExactSolution", "TooLargeForExact", "check_fits", "rational",
           "reachable_pairs", "solve_exact"]

MAX_PAIRS = 200_000
SIMPLE_DENOMINATOR = 10**6


class TooLargeForExact(BudgetError):
    """The model has too many reachable (configuration, τ) pairs for the exact mode."""


@functools.lru_cache(maxsize=65536)
def rational(x: float) -> Fraction:
    """The rational number the float `x` stands for.

    Candidates, the one with the smaller denominator wins:

    1. the shortest decimal that reads back as `x` (`repr(x)`), when it has at most 15
       significant digits. Every decimal of up to 15 significant digits survives text →
       float → repr unchanged, so a probability the user wrote as `0.15` comes back as
       exactly 15/100, not as the binary value of the float (0.149999999999999994448...);
    2. the simplest fraction with a denominator of at most 10^6 within 4 units in the last
       place of `x`: what the compiler computed in floats from such decimals — merged
       outcomes (0.1 + 0.2 = 0.30000000000000004 → 3/10), marginals (0.7 · 0.5), and
       constants such as `1/3` or `R1 / 4`.

    With neither (a long decimal combined with others in float arithmetic), the float's
    own binary value `Fraction(x)`, which is what the float engine computes with.
    (`Fraction(x).limit_denominator(10**12)` alone would turn a long decimal the user wrote
    into some other fraction nearby, hence the decimal first.)

    >>> rational(0.15), rational(0.7 * 0.5), rational(100 / 4)
    (Fraction(3, 20), Fraction(7, 20), Fraction(25, 1))
    """
    if not math.isfinite(x):
        raise ValueError(f"not a finite number: {x!r}")
    exact = Fraction(x)
    candidates = []
    text = repr(x)
    mantissa = text.lower().split("e")[0].replace("-", "").replace(".", "").lstrip("0")
    if len(mantissa.rstrip("0")) <= 15:
        candidates.append(Fraction(text))
    simple = exact.limit_denominator(SIMPLE_DENOMINATOR)
    if abs(simple - exact) <= 4 * Fraction(math.ulp(x)):
        candidates.append(simple)
    if not candidates:
        return exact
    return min(candidates, key=lambda f: f.denominator)


@dataclass(frozen=True)
class ExactSolution:
    """The exact value at the initial state (a Fraction, or math.inf) and how many
    (configuration, τ) pairs the recursion visited."""

    initial_value: Fraction | float
    pairs: int

    def __float__(self) -> float:
        return float(self.initial_value)


def reachable_pairs(mdp: TimedMDP, query: Query | None = None,
                    max_pairs: int = MAX_PAIRS) -> list[set[int]]:
    """Per τ = 0..H, the configurations reachable from the initial state (not expanding
    target configurations of `query`, whose value is fixed). Raises TooLargeForExact past
    `max_pairs` pairs."""
    horizon, c = mdp.horizon_steps, mdp.n_configs
    width, end = mdp.width, mdp.end_column
    indptr, indices = mdp.outcomes.indptr, mdp.outcomes.indices
    chance = mdp.chance.tocsr()
    starts = mdp.choice_starts
    layers: list[set[int]] = [set() for _ in range(horizon + 1)]
    count = 0

    def enter(tau: int, column: int) -> None:
        nonlocal count
        if tau > horizon or column == end:
            return
        if column >= c:  # a chance node: every configuration it may draw
            a = column - c
            targets = chance.indices[chance.indptr[a]:chance.indptr[a + 1]].tolist()
        else:
            targets = [column]
        for target in targets:
            if target not in layers[tau]:
                layers[tau].add(target)
                count += 1
                if count > max_pairs:
                    raise TooLargeForExact(
                        f"exact mode: more than {max_pairs:,} (configuration, time) pairs are "
                        "reachable; it is for small models: use the float engine (the "
                        "default) or a shorter horizon")

    enter(0, mdp.initial)
    for tau in range(horizon + 1):
        mask = _target_mask(query, tau)
        for config in sorted(layers[tau]):
            if mask is not None and mask[config]:
                continue
            for row in range(starts[config], starts[config + 1]):
                for k in range(indptr[row], indptr[row + 1]):
                    delay, column = divmod(int(indices[k]), width)
                    if delay == 0 and column != end:
                        raise ValueError("an outcome of zero steps that does not end the "
                                         "mission: the model is not layered in time")
                    enter(tau + delay, column)
    return layers


def _target_mask(query: Query | None, tau: int) -> np.ndarray | None:
    if query is None or query.target.configs_at is None:
        return None
    if query.bound is not None and not query.bound.lower <= tau <= query.bound.upper:
        return None
    return np.asarray(query.target.configs_at(tau), dtype=bool)


def _unsafe_mask(query: Query, tau: int, n: int) -> np.ndarray | None:
    """Configurations outside `safe` of `safe U target` (None: no such query)."""
    if query.safe is None:
        return None
    if query.safe.configs_at is None:
        return np.ones(n, bool)
    return ~np.asarray(query.safe.configs_at(tau), dtype=bool)


def check_fits(mdp: TimedMDP, query: Query, max_pairs: int = MAX_PAIRS) -> None:
    """Raise the TooLargeForExact of `solve_exact(mdp, query)` now, before other work (the
    float solve), if the model is too large for it; the pairs found are kept for it."""
    reachable_pairs(mdp, query.dual() if query.complement else query, max_pairs)


def solve_exact(mdp: TimedMDP, query: Query, max_pairs: int = MAX_PAIRS,
                policy: np.ndarray | None = None) -> ExactSolution:
    """The exact optimal value of `query` at the initial state (see the module docstring);
    with `policy` (`policy[τ, c]`, local choices), the exact value of that policy instead.

    Ties and the policy do not matter for the value, so no policy is kept.
    """
    if query.complement:
        dual = solve_exact(mdp, query.dual(), max_pairs, policy)
        return ExactSolution(1 - dual.initial_value, dual.pairs)
    horizon, c = mdp.horizon_steps, mdp.n_configs
    last = horizon if query.upper is None else min(horizon, query.upper)
    home = frozenset(np.asarray(query.home_choices).tolist()) \
        if query.home_choices is not None else frozenset()
    home_value = _exact(query.home_value())
    width, end = mdp.width, mdp.end_column
    layers = reachable_pairs(mdp, query, max_pairs)
    end_value = _exact(query.end_value())
    target_value = _exact(query.target_value())
    indptr, indices, data = mdp.outcomes.indptr, mdp.outcomes.indices, mdp.outcomes.data
    chance = mdp.chance.tocsr()
    starts = mdp.choice_starts
    reward = query.reward if query.kind is QueryKind.REWARD else None
    better = max if query.direction is Direction.MAX else min
    values: list[dict[int, Fraction | float]] = [dict() for _ in range(horizon + 1)]
    chance_values: dict[tuple[int, int], Fraction | float] = {}

    def value(tau: int, column: int):
        if tau > horizon:
            return end_value
        if tau > last:
            return Fraction(0)
        if column == end:
            return end_value
        if column < c:
            return values[tau][column]
        key = (tau, column)
        if key not in chance_values:
            a = column - c
            total: Fraction | float = Fraction(0)
            for k in range(chance.indptr[a], chance.indptr[a + 1]):
                p = chance.data[k]
                if p > 0:
                    total = total + rational(float(p)) * values[tau][int(chance.indices[k])]
            chance_values[key] = total
        return chance_values[key]

    for tau in range(horizon, -1, -1):
        mask = _target_mask(query, tau)
        unsafe = _unsafe_mask(query, tau, c)
        for config in layers[tau]:
            if tau > last:
                values[tau][config] = Fraction(0)
                continue
            if mask is not None and mask[config]:
                values[tau][config] = target_value
                continue
            if unsafe is not None and unsafe[config]:
                values[tau][config] = Fraction(0)
                continue
            best: Fraction | float | None = None
            rows = (range(starts[config], starts[config + 1]) if policy is None
                    else (int(starts[config] + policy[tau, config]),))
            for row in rows:
                if row in home:
                    best = home_value if best is None else better(best, home_value)
                    continue
                q: Fraction | float = Fraction(0)
                in_time = Fraction(0)
                for k in range(indptr[row], indptr[row + 1]):
                    weight = float(data[k])
                    if weight == 0:
                        continue
                    p = rational(weight)
                    delay, column = divmod(int(indices[k]), width)
                    q = q + p * value(tau + delay, column)
                    if tau + delay <= last:
                        in_time += p
                if reward is not None and reward[row] != 0 and in_time:
                    q = q + rational(float(reward[row])) * in_time
                best = q if best is None else better(best, q)
            assert best is not None  # every configuration has a choice (see timed.assemble)
            values[tau][config] = best
    pairs = sum(len(layer) for layer in layers)
    return ExactSolution(value(0, mdp.initial), pairs)


def _exact(x: float) -> Fraction | float:
    return x if math.isinf(x) else rational(x)
