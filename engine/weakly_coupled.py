"""The Lagrangian bound of a weakly coupled MDP: locations that share one resource (slots of
time), each a small MDP of its own, the shared budget relaxed to a price.

Each `Location` is the small problem of docs/bounds.md: a counter s of its own (at most
`cap`), levels 0..top, difficulties 0..D−1 drawn from `draw`. Present at (s, l, d) it may end,
leave, or take the step l→l+1: duration δ ~ `steps`/`probs`[l, d]; if s + δ > cap the step
cannot complete (nothing); else it may be annulled (nothing, end) or completed (earn
`reward`[l] − λδ, s += δ, a fresh difficulty). Away it may end or arrive: pay λ·`arrival`,
s += `arrival` (+ `return_delay` after a first visit), a fresh difficulty. `starts_present`:
it begins present at s = 0.

`one_price_bound` gives min over the λ it tries of λ·budget + Σ_v W_v(λ), every term a valid
bound (convex in λ); W_v for all locations and all λ of a round in one backward pass.

>>> one = Location(cap=4, starts_present=True, arrival=1, return_delay=10**6,
...                reward=np.array([10.0]), steps=np.array([[[2]]]), probs=np.array([[[1.0]]]),
...                draw=np.array([1.0]))
>>> round(one_price_bound([one], budget=4).upper, 6)
10.0
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["Location", "PriceBound", "location_values", "one_price_bound"]

GRID = 17  # prices per round of the search
ROUNDS = 3


@dataclass(frozen=True, eq=False)
class Location:
    """One location's small problem (see the module docstring); `steps`/`probs` have shape
    (top, D, J), padded with probability 0."""

    cap: int  # the largest counter value; negative: the location can never be served
    starts_present: bool
    arrival: int  # charged slots of an arrival (≥ 1)
    return_delay: int  # uncharged slots before a later arrival's charge (huge: no return)
    reward: np.ndarray  # (top,) reward of l -> l+1
    steps: np.ndarray  # (top, D, J) durations in slots
    probs: np.ndarray  # (top, D, J)
    draw: np.ndarray  # (D,) the difficulty distribution


@dataclass(frozen=True)
class PriceBound:
    """The least U(λ) = λ·budget + Σ_v W_v(λ) found, its price, and how many prices were tried
    (each one a valid bound)."""

    upper: float
    price: float
    prices_tried: int
    per_location: tuple[float, ...]  # W_v at the best price


def _stacked(locations: Sequence[Location]):
    """The locations' tables padded to common shapes (K, L, D, J); a level a location does
    not have gets probability 0 (never served)."""
    top = max(len(loc.reward) for loc in locations)
    n_diff = max(len(loc.draw) for loc in locations)
    width = max(loc.steps.shape[2] for loc in locations)
    k = len(locations)
    steps = np.ones((k, top, n_diff, width), np.int64)
    probs = np.zeros((k, top, n_diff, width))
    reward = np.zeros((k, top))
    draw = np.zeros((k, n_diff))
    has = np.zeros((k, top), bool)
    for i, loc in enumerate(locations):
        lv, dv, jv = loc.steps.shape
        steps[i, :lv, :dv, :jv] = loc.steps
        probs[i, :lv, :dv, :jv] = loc.probs
        reward[i, :lv] = loc.reward
        draw[i, :len(loc.draw)] = loc.draw
        has[i, :lv] = True
    return steps, probs, reward, draw, has


def location_values(locations: Sequence[Location], prices: np.ndarray) -> np.ndarray:
    """W_v(λ) for every price and location: (len(prices), K), by backward induction over the
    counter s, all prices and locations at once."""
    prices = np.asarray(prices, float)
    steps, probs, reward, draw, has = _stacked(locations)
    k, top, n_diff, _ = steps.shape
    cap = np.array([loc.cap for loc in locations], np.int64)
    arrival = np.array([loc.arrival for loc in locations], np.int64)
    back = arrival + np.array([loc.return_delay for loc in locations], np.int64)
    s_max = max(int(cap.max()), 0)
    # drawn[s, λ, k, l]: present at s with level l, before the difficulty is seen; rows
    # beyond a location's cap stay 0 (nothing can happen there)
    drawn = np.zeros((s_max + 2, len(prices), k, top + 1))
    kk = np.arange(k)[:, None, None, None]
    ll = np.arange(top)[None, :, None, None]
    cost = prices[:, None, None, None, None] * steps[None]  # λ·δ, (λ, K, L, D, J)
    gain = reward[None, :, :, None, None] - cost
    weight = probs * has[:, :, None, None]
    for s in range(s_max, -1, -1):
        after = s + steps  # (K, L, D, J)
        fits = after <= cap[:, None, None, None]
        nxt = drawn[np.minimum(after, s_max + 1), :, kk, ll + 1]  # (K, L, D, J, λ)
        complete = np.maximum(gain + np.moveaxis(nxt, -1, 0), 0.0)
        serve = np.einsum("kldj,pkldj->pkld", weight * fits, complete)
        back_at = s + back
        ok = back_at <= cap
        away = np.where(ok[None, :, None],
                        -prices[:, None, None] * arrival[None, :, None]
                        + drawn[np.minimum(back_at, s_max + 1), :, np.arange(k), :]
                        .transpose(1, 0, 2), 0.0)
        present = np.maximum(np.maximum(away, 0.0)[..., None],
                             np.concatenate([serve, np.zeros((len(prices), k, 1, n_diff))],
                                            axis=2))
        value = np.einsum("pkld,kd->pkl", present, draw)
        drawn[s] = np.where((s <= cap)[None, :, None], value, 0.0)
    first = np.where(arrival <= cap, -prices[:, None] * arrival[None, :]
                     + drawn[np.minimum(arrival, s_max + 1), :, np.arange(k), 0].T, 0.0)
    first = np.maximum(first, 0.0)
    start = np.array([loc.starts_present for loc in locations])
    values = np.where(start[None, :], drawn[0, :, :, 0], first)
    return np.where((cap >= 0)[None, :], values, 0.0)


def one_price_bound(locations: Sequence[Location], budget: int,
                    progress: Callable[[str], None] | None = None) -> PriceBound:
    """min over the prices tried of λ·`budget` + Σ_v W_v(λ): a grid on [0, λ_max], then
    finer grids around the best (U is convex in λ; every price tried is a bound).
    λ_max is the largest reward per slot of any step: above it no step pays and U grows."""
    if not locations:
        return PriceBound(0.0, 0.0, 0, ())
    rates = [loc.reward[:, None, None] / loc.steps
             for loc in locations if loc.cap >= 0 and len(loc.reward)]
    high = max([float(np.max(r)) for r in rates] + [0.0])
    low, tried, best = 0.0, 0, (np.inf, 0.0, np.zeros(len(locations)))
    for round_ in range(ROUNDS):
        grid = np.linspace(low, high, GRID)
        values = location_values(locations, grid)
        totals = grid * max(budget, 0) + values.sum(axis=1)
        tried += len(grid)
        i = int(np.argmin(totals))
        if totals[i] < best[0]:
            best = (float(totals[i]), float(grid[i]), values[i])
        if progress:
            progress(f"one price, round {round_ + 1}/{ROUNDS}: U = {best[0]:.6g} at "
                     f"λ = {best[1]:.6g}")
        step = grid[1] - grid[0]
        low, high = max(grid[i] - step, 0.0), grid[i] + step
    return PriceBound(best[0], best[1], tried, tuple(float(v) for v in best[2]))
