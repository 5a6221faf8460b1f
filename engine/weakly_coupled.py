"""The Lagrangian bound of a weakly coupled MDP: locations that share one resource (slots of
time), each a small MDP of its own, the shared budget relaxed to a price.

Each `Location` is the small problem of docs/bounds.md: a counter s of its own (at most
`cap`), levels 0..top, difficulties 0..D−1 drawn from `draw`. Present at (s, l, d) it may end,
leave, or take the step l→l+1: duration δ ~ `steps`/`probs`[l, d]; if s + δ > cap the step
cannot complete (nothing); else it may be annulled (nothing, end) or completed (earn
`reward`[l] − λδ, s += δ, a fresh difficulty). Away it may end or arrive: pay
λ·(`arrival` + `exit`), s += `arrival` (+ `exit` + `return_delay` after a first visit), a
fresh difficulty; or, present, detour: free, s += `detour`, a fresh difficulty. `exit` and
`detour` belong to the exit variant (the exit a visit owes, charged with its arrival here;
0 and never otherwise). `starts_present`: it begins present at s = 0. `gateway`: the
location's share of the gateway slots, charged at the slot price when the step from level 0
starts (docs/bounds.md, "Gateways"; 0 where no gateway lies before it).

`one_price_bound` gives min over the λ it tries of λ·budget + Σ_v W_v(λ), every term a valid
bound (convex in λ); W_v for all locations and all λ of a round in one backward pass.
`time_indexed_bound` prices every slot (one price per block), the exits owed at the end and,
where there are gateway shares, the whole budget once more (ν), and solves each location in
real time (`timed_values`, with the optimal policy's occupation); its prices come from column
generation on the per-location occupation LP with a box-stabilised master, and every price
vector tried is a bound. Given `JointProblems` (several locations solved as one problem each,
as `engine.groups` does), it goes on pricing the bound with them in their locations' place.

>>> one = Location(cap=4, starts_present=True, arrival=1, return_delay=10**6,
...                reward=np.array([10.0]), steps=np.array([[[2]]]), probs=np.array([[[1.0]]]),
...                draw=np.array([1.0]))
>>> round(one_price_bound([one], budget=4).upper, 6)
10.0
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

__all__ = ["JointProblems", "Location", "Policies", "PriceBound", "TimedPolicies",
           "location_values", "one_price_bound", "stacked", "time_indexed_bound",
           "timed_values"]

GRID = 17  # prices per round of the search
NO_DETOUR = 1 << 40  # a detour no cap reaches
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
    # the exit variant: charged slots of leaving the location's region (owed at the end if
    # it never leaves; `return_delay` then counts from the end of that charge) and the least
    # free round trip inside the region (a re-draw no other location pays for)
    exit: int = 0
    detour: int = NO_DETOUR
    # its share of the gateway entries (slots no location is charged for, which a run must
    # spend before it can serve here): charged once, when the step from level 0 starts
    gateway: float = 0.0


class JointProblems(Protocol):
    """Problems that each stand for several locations in the bound (their row of `covers`,
    G × K), solved at slot prices λ, the owed price μ and the gateway price ν: W of each
    (`values`), or W with an optimal policy's occupation (`policies`, the master's column)."""

    covers: np.ndarray

    def values(self, slot_prices: np.ndarray, owed_price: float,
               gateway_price: float) -> np.ndarray: ...

    def policies(self, slot_prices: np.ndarray, owed_price: float,
                 gateway_price: float) -> Policies: ...


@dataclass(frozen=True)
class PriceBound:
    """The least bound found, its price (time-indexed: the mean of its block prices), how
    many prices (or price vectors) were tried, each one a valid bound, and W_v there."""

    upper: float
    price: float
    prices_tried: int
    per_location: tuple[float, ...]  # W_v at the best price
    slot_prices: np.ndarray | None = None  # time-indexed: the best price of every slot
    owed_price: float = 0.0  # time-indexed: μ, the best price of an owed exit slot
    gateway_price: float = 0.0  # time-indexed: ν, the best price of a gateway slot
    jointly: PriceBound | None = None  # time-indexed with joint problems: their best bound


def stacked(locations: Sequence[Location]):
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
    steps, probs, reward, draw, has = stacked(locations)
    k, top, n_diff, _ = steps.shape
    cap = np.array([loc.cap for loc in locations], np.int64)
    arrival = np.array([loc.arrival for loc in locations], np.int64)
    exit_ = np.array([loc.exit for loc in locations], np.int64)
    charged = arrival + exit_  # a visit's entry and the exit it will owe
    back = charged + np.array([loc.return_delay for loc in locations], np.int64)
    detour = np.array([loc.detour for loc in locations], np.int64)
    first_step = np.zeros((len(prices), k, top))  # λ·gateway on the step from level 0
    if top:
        first_step[:, :, 0] = prices[:, None] * np.array([loc.gateway for loc in locations])
    s_max = max(int(cap.max()), 0)
    # drawn[s, λ, k, l]: present at s with level l, before the difficulty is seen; rows
    # beyond a location's cap stay 0 (nothing can happen there)
    drawn = np.zeros((s_max + 2, len(prices), k, top + 1))
    kk = np.arange(k)[:, None, None, None]
    ll = np.arange(top)[None, :, None, None]
    ks = np.arange(k)
    cost = prices[:, None, None, None, None] * steps[None]  # λ·δ, (λ, K, L, D, J)
    gain = reward[None, :, :, None, None] - cost
    weight = probs * has[:, :, None, None]
    for s in range(s_max, -1, -1):
        after = s + steps  # (K, L, D, J)
        fits = after <= cap[:, None, None, None]
        nxt = drawn[np.minimum(after, s_max + 1), :, kk, ll + 1]  # (K, L, D, J, λ)
        complete = np.maximum(gain + np.moveaxis(nxt, -1, 0), 0.0)
        serve = (np.einsum("kldj,pkldj->pkld", weight * fits, complete)
                 - first_step[..., None])
        back_at, round_at = s + back, s + detour
        away = np.where((back_at <= cap)[None, :, None],
                        -prices[:, None, None] * charged[None, :, None]
                        + drawn[np.minimum(back_at, s_max + 1), :, ks, :].transpose(1, 0, 2),
                        0.0)
        around = np.where((round_at <= cap)[None, :, None],
                          drawn[np.minimum(round_at, s_max + 1), :, ks, :].transpose(1, 0, 2),
                          0.0)
        leave = np.maximum(np.maximum(away, around), 0.0)
        present = np.maximum(leave[..., None],
                             np.concatenate([serve, np.zeros((len(prices), k, 1, n_diff))],
                                            axis=2))
        value = np.einsum("pkld,kd->pkl", present, draw)
        drawn[s] = np.where((s <= cap)[None, :, None], value, 0.0)
    first = np.where(arrival <= cap, -prices[:, None] * charged[None, :]
                     + drawn[np.minimum(arrival, s_max + 1), :, ks, 0].T, 0.0)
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


# ---- time-indexed prices ---------------------------------------------------------------------
# In global time a location's problem knows the real clock t. Present at (t, l, d) it may end,
# leave (become inside) or take the step l→l+1 (it completes iff t + δ ≤ H and is charged
# the prices of slots t..t+δ−1). Inside (left, still in its region) it may end, wait one
# slot, come back free at t + detour, or exit: charged the `exit` slots from t, outside at
# t + exit + return_delay. Outside it may end, wait, or arrive, charged the `arrival` slots
# ending at the arrival. Ending while present or inside (a step cut off by H included) owes
# the exit at the owed price. It is outside at its earliest start H − cap at first (present
# at 0 if it starts present). With prices λ_t, μ ≥ 0: V* ≤ Σ_t λ_t + μ·M + Σ_v W_v(λ, μ).
# the choices; ACT: serve (present), exit (inside), arrive (outside)
END, LEAVE_OR_WAIT, ACT, RETURN = 0, 1, 2, 3
SEED_FACTORS = (0.0, 0.5, 0.9, 1.1, 1.5, 2.0)
# the stabilised master's box: its half-width per price, as a share of the one-price λ,
# grown after its duals found a better bound
BOX, BOX_GROW = 0.25, 1.5


@dataclass(frozen=True, eq=False)
class Policies:
    """W of each problem at slot prices λ, the owed price μ and the gateway price ν, and an
    optimal policy's expected reward, charged slots (× H), owed slots and gateway slots:
    the column the occupation LP prices."""

    values: np.ndarray  # (K,)
    rewards: np.ndarray  # (K,)
    charge: np.ndarray  # (K, H)
    owed: np.ndarray  # (K,)
    gateway: np.ndarray  # (K,) expected gateway slots (its share, times P(level 0 served))


@dataclass(frozen=True, eq=False)
class TimedPolicies(Policies):
    """The per-location problems' `Policies` and their value tables (the bound from any
    state reads them)."""

    present: np.ndarray  # (H + 1, K, L + 1, D): W_v from present at (t, level, difficulty)
    away: np.ndarray  # (H + 2, K, L + 1): W_v from outside v's region at level l, charged
    # from t at the earliest (the plain accounting: from away)


@dataclass(frozen=True)
class _Tables:
    """The stacked tables and per-location constants of the real-time problems."""

    steps: np.ndarray
    probs: np.ndarray
    reward: np.ndarray
    draw: np.ndarray
    has: np.ndarray
    cap: np.ndarray
    arrival: np.ndarray
    exit: np.ndarray
    delay: np.ndarray
    detour: np.ndarray
    start: np.ndarray
    gateway: np.ndarray

    @classmethod
    def of(cls, locations: Sequence[Location]) -> _Tables:
        def column(name: str) -> np.ndarray:
            return np.array([getattr(loc, name) for loc in locations], np.int64)
        exit_, delay = column("exit"), column("return_delay")
        if (exit_ + delay < 1).any():  # the passes below rely on an exit taking time
            raise ValueError("an exit and its return delay must last at least one slot")
        steps, probs, reward, draw, has = stacked(locations)
        return cls(steps, probs, reward, draw, has, column("cap"), column("arrival"), exit_,
                   delay, column("detour"), np.array([loc.starts_present for loc in locations]),
                   np.array([loc.gateway for loc in locations], float))


def timed_values(locations: Sequence[Location], horizon: int, slot_prices: np.ndarray,
                 owed_price: float = 0.0, gateway_price: float = 0.0) -> TimedPolicies:
    """Backward induction in global time for all locations at once, then a forward pass
    under the optimal choices for their expected reward, charged slots, owed slots and
    gateway slots (charged at `gateway_price` each when the step from level 0 starts)."""
    tab = _Tables.of(locations)
    steps, probs, reward, draw, has = tab.steps, tab.probs, tab.reward, tab.draw, tab.has
    k, top, n_diff, _ = steps.shape
    h = horizon
    cum = np.concatenate([[0.0], np.cumsum(slot_prices)])  # price of slots before t
    ks = np.arange(k)
    owes = -owed_price * tab.exit  # (K,) the value of ending inside the region
    entry = h - tab.cap  # earliest start of a charged part (τ0)
    weight = probs * has[:, :, None, None]
    drawn = np.zeros((h + 2, k, top + 1))
    outside = np.zeros((h + 2, k, top + 1))
    inside = np.zeros((h + 2, k, top + 1))
    inside[h + 1] = owes[:, None]
    present = np.zeros((h + 1, k, top + 1, n_diff))
    present_choice = np.zeros((h + 1, k, top + 1, n_diff), np.int8)
    inside_choice = np.zeros((h + 1, k, top + 1), np.int8)
    outside_choice = np.zeros((h + 1, k, top + 1), np.int8)
    kk = np.arange(k)[:, None, None, None]
    ll = np.arange(top)[None, :, None, None]
    never = np.full((k, top + 1), -np.inf)

    def priced(until: np.ndarray, t: int) -> np.ndarray:
        return cum[np.minimum(until, h)] - cum[t]

    for t in range(h, -1, -1):
        end = t + tab.arrival
        arrive = np.where((end <= h)[:, None],
                          -priced(end, t)[:, None] + drawn[np.minimum(end, h + 1), ks], -np.inf)
        options = np.stack([np.zeros((k, top + 1)), outside[t + 1], arrive])
        outside_choice[t] = np.argmax(options, axis=0)
        outside[t] = options.max(axis=0)
        out_at, back_at = t + tab.exit + tab.delay, t + tab.detour
        leave = np.where((t + tab.exit <= h)[:, None],
                         -priced(t + tab.exit, t)[:, None]
                         + outside[np.minimum(out_at, h + 1), ks], -np.inf)
        back = np.where((back_at <= h)[:, None], drawn[np.minimum(back_at, h + 1), ks], never)
        options = np.stack([np.broadcast_to(owes[:, None], (k, top + 1)), inside[t + 1],
                            leave, back])
        inside_choice[t] = np.argmax(options, axis=0)
        inside[t] = options.max(axis=0)
        after = t + steps
        fits = after <= h
        gain = (reward[:, :, None, None] - (cum[np.minimum(after, h)] - cum[t])
                + drawn[np.minimum(after, h + 1), kk, ll + 1])
        serve = np.einsum("kldj,kldj->kld", weight, np.where(fits, gain, owes[:, None, None, None]))
        if top:
            serve[:, 0] -= gateway_price * tab.gateway[:, None]
        serve = np.where(has[:, :, None], serve, -np.inf)
        serve = np.concatenate([serve, np.full((k, 1, n_diff), -np.inf)], axis=1)
        options_p = np.stack([np.broadcast_to(owes[:, None, None], serve.shape),
                              np.broadcast_to(inside[t][:, :, None], serve.shape), serve])
        present_choice[t] = np.argmax(options_p, axis=0)
        present[t] = options_p.max(axis=0)
        drawn[t] = np.einsum("kld,kd->kl", present[t], draw)
    values = np.where(tab.start, drawn[0, :, 0], outside[np.minimum(entry, h + 1), ks, 0])
    values = np.where((tab.cap >= 0) & (entry <= h), values, 0.0)
    rewards, charge, owed, first = _occupation(tab, h, present_choice, inside_choice,
                                               outside_choice)
    return TimedPolicies(values, rewards, charge, owed, first * tab.gateway, present, outside)


def _occupation(tab: _Tables, h: int, present_choice, inside_choice, outside_choice):
    """Expected reward, charged slots, owed slots and P(the step from level 0 starts) per
    location under the stored choices, by pushing each location's probability mass forward
    in time (present before inside before outside within a slot: leaving takes no time,
    everything else does)."""
    steps, probs, reward, draw, has = tab.steps, tab.probs, tab.reward, tab.draw, tab.has
    k, top, n_diff, width = steps.shape
    entry = h - tab.cap
    present = np.zeros((h + 2, k, top + 1, n_diff))
    inside = np.zeros((h + 2, k, top + 1))
    outside = np.zeros((h + 2, k, top + 1))
    begins = np.zeros((k, h + 2))  # charged mass starting at t, minus mass ending at t
    rewards, ending = np.zeros(k), np.zeros(k)  # ending: mass that ends owing the exit
    first = np.zeros(k)  # mass that starts the step from level 0
    ks = np.arange(k)
    live = (tab.cap >= 0) & (entry <= h)
    present[0, tab.start & live, 0, :] = draw[tab.start & live]
    outside[np.minimum(entry, h + 1)[~tab.start & live], ks[~tab.start & live], 0] = 1.0
    kj = np.broadcast_to(ks[:, None, None, None], steps.shape)
    lj = np.broadcast_to(np.arange(top)[None, :, None, None], steps.shape)

    def charge(mass: np.ndarray, t: int, until: np.ndarray) -> None:
        begins[:, t] += mass
        np.add.at(begins, (ks, np.minimum(until, h + 1)), -mass)

    for t in range(h + 1):
        mass, choice = present[t], present_choice[t]
        ending += np.where(choice == END, mass, 0.0).sum(axis=(1, 2))
        inside[t] += np.where(choice == LEAVE_OR_WAIT, mass, 0.0).sum(axis=2)
        serving = np.where(choice == ACT, mass, 0.0)[:, :top, :]  # (K, L, D)
        if serving.any():
            after = t + steps
            started = serving[..., None] * probs * has[:, :, None, None]
            first += started[:, 0].sum(axis=(1, 2))
            done = started * (after <= h)
            ending += (started - done).sum(axis=(1, 2, 3))
            rewards += np.einsum("kldj,kl->k", done, reward)
            begins[:, t] += done.sum(axis=(1, 2, 3))
            ends = np.minimum(after, h + 1)
            np.add.at(begins, (kj, ends), -done)
            np.add.at(present, (ends, kj, lj + 1),
                      done[..., None] * draw[:, None, None, None, :])
        mass, choice = inside[t], inside_choice[t]
        ending += np.where(choice == END, mass, 0.0).sum(axis=1)
        inside[t + 1] += np.where(choice == LEAVE_OR_WAIT, mass, 0.0)
        leaving = np.where(choice == ACT, mass, 0.0)
        if leaving.any():
            charge(leaving.sum(axis=1), t, t + tab.exit)
            np.add.at(outside, (np.minimum(t + tab.exit + tab.delay, h + 1), ks), leaving)
        coming = np.where(choice == RETURN, mass, 0.0)
        if coming.any():
            np.add.at(present, (np.minimum(t + tab.detour, h + 1), ks),
                      coming[:, :, None] * draw[:, None, :])
        mass, choice = outside[t], outside_choice[t]
        outside[t + 1] += np.where(choice == LEAVE_OR_WAIT, mass, 0.0)
        coming = np.where(choice == ACT, mass, 0.0)  # (K, L+1)
        if coming.any():
            charge(coming.sum(axis=1), t, t + tab.arrival)
            np.add.at(present, (np.minimum(t + tab.arrival, h + 1), ks),
                      coming[:, :, None] * draw[:, None, :])
    ending += inside[h + 1].sum(axis=1)
    return rewards, np.cumsum(begins, axis=1)[:, :h], ending * tab.exit, first


def time_indexed_bound(locations: Sequence[Location], horizon: int, first_slot: int,
                       one_price: float, block: int, iterations: int = 40,
                       tolerance: float = 1e-4, floor: float = 0.0,
                       progress: Callable[[str], None] | None = None, owed: int = 0,
                       joint: JointProblems | None = None, joint_rounds: int = 0
                       ) -> PriceBound:
    """min over the prices tried of Σ_t λ_t + μ·`owed` + Σ_v W_v(λ, μ), one price per block
    of `block` slots (0 before `first_slot`, where nothing can be charged) and one, μ, on
    the exit slots a run can owe at its end (at most `owed` of them), the prices from
    column generation on the per-location occupation LP (HiGHS): the master mixes the
    policies found so far under the blocks' capacities; its duals (smoothed towards the best
    so far), the duals of the same master kept in a box around the best prices and a Polyak
    step are the next prices. It starts at the one-price λ, so it is never above the
    one-price bound's own-clock value at that λ's real-time counterpart; any prices are a
    bound, so stopping early still is one.

    `joint` holds problems that each replace the locations of its row of `covers` in the
    sum; where given, the bound with them is priced from the best prices above and the
    constant one-price λ, then in `joint_rounds` more rounds (their policies the master's
    columns, in place of those locations' own), and the result carries its best as
    `jointly`."""
    h = horizon
    blocks = np.minimum(np.arange(h) // block, (h - 1) // block)
    n_blocks = int(blocks[-1]) + 1 if h else 0
    k = len(locations)
    if not k or not h:
        return PriceBound(0.0, 0.0, 0, ())
    # the prices: one per block, μ on the owed slots, and, where a location has a gateway
    # share, ν on the whole budget (every chargeable slot and every gateway slot: the
    # gateways' slots are real slots, but no location knows when they are spent)
    gateways = any(loc.gateway > 0 for loc in locations)
    chargeable = np.bincount(blocks[first_slot:], minlength=n_blocks)  # none before O
    size = np.append(chargeable.astype(float), float(owed))
    if gateways:
        size = np.append(size, float(h - first_slot))
    n_prices = len(size)

    def slot(prices: np.ndarray) -> np.ndarray:
        per = prices[blocks].copy()
        if gateways:
            per += prices[-1]
        per[:first_slot] = 0.0
        return per

    def constant(value: float) -> np.ndarray:
        """The prices that charge every chargeable slot, owed slot and gateway slot `value`."""
        prices = np.full(n_prices, value)
        if gateways:
            prices[:n_blocks] = 0.0
        return prices

    def per_block(found: Policies) -> np.ndarray:
        """The policies' expected use of each price's slots: their master columns."""
        used = np.zeros((len(found.rewards), n_prices))
        np.add.at(used.T, blocks, found.charge.T)
        used[:, n_blocks] = found.owed
        if gateways:
            used[:, -1] = found.charge[:, first_slot:].sum(axis=1) + found.gateway
        return used

    covered = np.zeros((0, k), bool) if joint is None else np.asarray(joint.covers, bool)
    alone = ~covered.any(axis=0)
    master = _Columns(k, size, len(covered))

    def price(prices: np.ndarray, jointly: bool) -> tuple[float, np.ndarray, np.ndarray]:
        """U at `prices` (a bound), its slope and W of each problem in the sum; their
        policies become the master's columns."""
        per = slot(prices)
        mu, nu = float(prices[n_blocks]), float(prices[-1]) if gateways else 0.0
        found = timed_values(locations, h, per, mu, nu)
        used = per_block(found)
        master.add(found.rewards, used, np.arange(k))
        values = found.values
        if jointly and joint is not None and joint_rounds:  # their policies are columns
            solved = joint.policies(per, mu, nu)
            together = per_block(solved)
            master.add(solved.rewards, together, k + np.arange(len(covered)))
            values = np.concatenate([found.values[alone], solved.values])
            used = np.concatenate([used[alone], together])
        elif jointly and joint is not None:  # no round to come: their values alone
            values = np.concatenate([found.values[alone], joint.values(per, mu, nu)])
        total = float(per.sum() + mu * owed + values.sum())
        return total, size - used.sum(axis=0), values

    best = _Descent(price, constant(one_price), np.arange(k), False, tolerance, floor)
    best.price(best.prices)
    for factor in SEED_FACTORS:  # the master starts from the constant prices around λ*
        best.price(constant(one_price * factor))
    best.descend(master, iterations, BOX * max(one_price, 1e-9), progress,
                 "time-indexed prices")
    nu = float(best.prices[-1]) if gateways else 0.0
    jointly = None
    if joint is not None:
        problems = np.concatenate([np.flatnonzero(alone), k + np.arange(len(covered))])
        together = _Descent(price, best.prices, problems, True, tolerance, floor)
        together.price(best.prices)
        together.price(constant(one_price))
        together.descend(master, joint_rounds, BOX * max(one_price, 1e-9), progress,
                         "prices with the locations solved jointly")
        joint_nu = float(together.prices[-1]) if gateways else 0.0
        jointly = PriceBound(together.best, float(together.prices[:n_blocks].mean()) + joint_nu,
                             together.tried, tuple(float(v) for v in together.values),
                             slot(together.prices), float(together.prices[n_blocks]),
                             joint_nu)
    return PriceBound(best.best, float(best.prices[:n_blocks].mean()) + nu, best.tried,
                      tuple(float(v) for v in best.values), slot(best.prices),
                      float(best.prices[n_blocks]), nu, jointly)


class _Columns:
    """The master's columns: each a policy's expected reward and use of each price's slots,
    and its problem (0..K−1: a location's; K + g: joint problem g's)."""

    def __init__(self, k: int, size: np.ndarray, joint: int):
        self.size = size
        self.rewards: list[np.ndarray] = [np.zeros(k + joint)]  # the "never serve" columns
        self.charges: list[np.ndarray] = [np.zeros((k + joint, len(size)))]
        self.owners: list[np.ndarray] = [np.arange(k + joint)]

    def add(self, rewards: np.ndarray, charges: np.ndarray, owners: np.ndarray) -> None:
        self.rewards.append(rewards)
        self.charges.append(charges)
        self.owners.append(owners)

    def solve(self, problems: np.ndarray, box: tuple[np.ndarray, np.ndarray] | None = None
              ) -> tuple[float, np.ndarray] | None:
        """The master over the columns of `problems` (each mixed to weight 1)."""
        owners = np.concatenate(self.owners)
        used = np.isin(owners, problems)
        row = np.searchsorted(problems, owners[used])
        return _master(np.concatenate(self.rewards)[used], np.concatenate(self.charges)[used],
                       row, len(problems), self.size, box)


class _Descent:
    """The best prices found so far and the steps from them (a Polyak step, the master's
    duals smoothed towards them, the duals of the master kept in a box around them)."""

    def __init__(self, price, start: np.ndarray, problems: np.ndarray, jointly: bool,
                 tolerance: float, floor: float):
        """`price(prices, jointly)`: the bound, its slope and W of each problem in it;
        `problems`: the master's (locations 0..K−1, joint problems K + g)."""
        self._price, self.problems, self.jointly = price, problems, jointly
        self.tolerance, self.floor = tolerance, floor
        self.best, self.prices, self.tried = np.inf, start.copy(), 0
        self.values, self.slope = np.zeros(0), np.zeros(len(start))

    def price(self, prices: np.ndarray) -> None:
        total, slope, values = self._price(prices, self.jointly)
        self.tried += 1
        if total < self.best:  # its slope: the capacities less the expected charged slots
            self.best, self.prices, self.values, self.slope = total, prices.copy(), values, slope

    def descend(self, master: _Columns, rounds: int, width: float,
                progress: Callable[[str], None] | None, label: str) -> None:
        step, widths = 1.0, np.full(len(self.prices), width)
        for round_ in range(rounds):
            solved = master.solve(self.problems)
            if solved is None:
                break
            lp_value, duals = solved  # the LP value: at most the least bound of all prices
            low, high = np.maximum(self.prices - widths, 0.0), self.prices + widths
            boxed = master.solve(self.problems, (low, high))
            if progress:
                progress(f"{label}, round {round_ + 1}/{rounds}: U = {self.best:.6g}, "
                         f"the master LP {lp_value:.6g}")
            if self.best - lp_value <= self.tolerance * max(abs(self.best), 1.0):
                break
            # a Polyak step from the best prices towards a value no bound can pass (the
            # master's, or `floor`: a policy's value), shortened after a failure; the duals
            # smoothed towards the best prices; and the duals of the master kept in a box
            # around the best prices (the box grows after they found a better bound): three
            # more bounds and three more columns each round
            target = max(lp_value, self.floor)
            norm = float(self.slope @ self.slope)
            before = self.best
            if norm > 0:
                self.price(np.maximum(self.prices - step * (self.best - target) / norm
                                      * self.slope, 0.0))
            step = step if self.best < before else step / 2
            self.price(0.5 * self.prices + 0.5 * duals)
            if boxed is not None:
                before = self.best
                self.price(boxed[1])
                if self.best < before:
                    widths = widths * BOX_GROW


def _master(rewards: np.ndarray, charges: np.ndarray, owner: np.ndarray, k: int,
            size: np.ndarray, box: tuple[np.ndarray, np.ndarray] | None = None
            ) -> tuple[float, np.ndarray] | None:
    """The occupation LP's value and capacity duals (None if every HiGHS method fails). With a
    box (low, high), capacity may also be bought at `high` and sold at `low`, which keeps the
    duals inside the box (a stabilised master: near prices known to be good)."""
    from scipy.optimize import linprog

    extra = 0 if box is None else 2 * len(size)
    equal = np.zeros((k, len(owner) + extra))
    equal[owner, np.arange(len(owner))] = 1.0
    cost, rows = -rewards, charges.T
    if box is not None:
        eye = np.eye(len(size))
        cost = np.concatenate([cost, box[1], -box[0]])
        rows = np.hstack([rows, -eye, eye])
    for method in ("highs", "highs-ipm", "highs-ds"):  # another method where one gives up
        master = linprog(cost, A_ub=rows, b_ub=size, A_eq=equal, b_eq=np.ones(k),
                         bounds=(0, None), method=method)
        if master.status == 0:
            break
    else:
        return None
    duals = np.maximum(-master.ineqlin.marginals, 0.0)
    if box is not None:
        duals = np.clip(duals, box[0], box[1])
    return -master.fun, duals
