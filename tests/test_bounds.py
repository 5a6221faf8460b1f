"""The bounded engine: the certified interval [L, U] on the I-AD-FN optimum (docs/bounds.md).

U must hold for every policy, so it is checked against the exact optimum V* of the exact
engine wherever that fits (hand-computed cases, uv_tiny, the shipped floors, random small
maps); L is a real policy's exact value, checked against the product chain on the world's
layout and the simulator."""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from hypothesis import given, settings
from hypothesis import strategies as st

from uvcheck import api
from uvcheck.bounded import certify
from uvcheck.cli import main
from uvcheck.compiler.relaxation import GROUP_CELLS, regions, relaxation
from uvcheck.compiler.sections import CUTS, MAX_MEMBERS, TABLE_CELLS, section_tour
from uvcheck.compiler.variants import Variant
from uvcheck.engine.groups import GroupProblems, group_policies, group_values, grouped_bound
from uvcheck.engine.section_tour import ceiling
from uvcheck.engine.weakly_coupled import (
    location_values,
    one_price_bound,
    time_indexed_bound,
    timed_values,
)
from uvcheck.execution.controllers import Baseline, TranslatedPolicy
from uvcheck.execution.evaluate import exact_value, exact_with_home, layout_home, layout_value
from uvcheck.execution.forward import forward_value
from uvcheck.execution.policies import optimal_policy
from uvcheck.execution.section_tour import SectionTourPolicy
from uvcheck.execution.world import WorldModel

QUERY = 'R{"reward"}max=? [ F "end" ]'
TINY = "models/uv_tiny.uvm"
FLOORS = "models/maps/larger"

ONE_LEVEL_SHELF = (Path(__file__).parent / "data" / "one_level_shelf.uvm").read_text()
ONE_SHELF = ONE_LEVEL_SHELF.replace(
    '"m" { time_step = 5 s; }', '"one" { time_step = 5 s; horizon = 30 s; }')

TWO_SHELVES = (Path(__file__).parent / "data" / "two_shelves.uvm").read_text()


def _written(tmp_path, text: str, name: str = "m.uvm") -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def _optimum(path: str, horizon=None, alpha=None) -> float:
    result = api.check(path, horizon=horizon, alpha=alpha, variant="I-AD-FN",
                       properties=(QUERY,), count_states=False)
    return next(iter(result.values.values()))


def _certified(path: str, horizon=None, alpha=None):
    job = api.prepare(path, horizon, alpha, "I-AD-FN")
    return certify(job.mission, job.horizon_steps)


def _contains(answer, optimum: float) -> None:
    assert answer.lower.value <= optimum + 1e-9 * max(1.0, optimum)
    assert optimum <= answer.upper.value + 1e-9 * max(1.0, optimum)


# ---- hand-computed cases -------------------------------------------------------------------
def test_one_shelf_with_fixed_travel_the_bound_is_the_optimum(tmp_path):
    """H = 6 steps, travel 2: easy (p ½) serves in 2 → 10; hard serves in 4 (p ½) or 6 (too
    late) → 5; coming back to re-draw costs 4 and leaves no time. V* = ½·10 + ½·5 = 7.5, and
    with one location and fixed travel v's own problem is the real one: U = V*."""
    path = _written(tmp_path, ONE_SHELF)
    answer = _certified(path)
    assert _optimum(path) == pytest.approx(7.5)
    assert answer.upper.value == pytest.approx(7.5, abs=1e-12)
    assert answer.lower.value == pytest.approx(7.5, abs=1e-12)


def test_two_shelves_the_accounting_by_hand(tmp_path):
    """e_in, τ0, g, the caps and the budget of docs/bounds.md, on a line base - a - b
    (2 and 3 steps) at H = 12: a: e_in 2, τ0 0, round trip min(2+2, 3+3) = 4 so g 2, cap 12;
    b: e_in 3, d 5 so τ0 2, round trip 6 so g 3, cap 10; budget 12 − min τ0 = 12."""
    mission = api.load(_written(tmp_path, TWO_SHELVES))
    problems = relaxation(mission, 12)
    a, b = problems.locations
    assert (a.arrival, a.return_delay, a.cap, a.starts_present) == (2, 2, 12, False)
    assert (b.arrival, b.return_delay, b.cap) == (3, 3, 10)
    assert problems.budget == 12
    assert problems.earliest.tolist() == [0, 2]
    # the service steps exactly as the compiler rounds them: 10 s → 2; 15/25 s → 3/5;
    # level 2 (multiplier 2 − 1) the same
    assert a.steps[0, 0, :1].tolist() == [2] and a.steps[0, 1].tolist() == [3, 5]
    assert a.probs[0, 1].tolist() == [0.5, 0.5]
    assert a.reward.tolist() == [10.0, 5.0]


def test_two_shelves_the_interval_holds_the_optimum(tmp_path):
    path = _written(tmp_path, TWO_SHELVES)
    for seconds in (20, 40, 60, 90):
        _contains(_certified(path, f"{seconds}s"), _optimum(path, f"{seconds}s"))


def test_every_price_is_a_bound_and_the_bound_is_convex():
    """U(λ) = λ(H − O) + Σ W_v(λ) ≥ V* at every λ (not only the best), convex in λ."""
    job = api.prepare(TINY, "5min", None, "I-AD-FN")
    problems = relaxation(job.mission, job.horizon_steps)
    prices = np.linspace(0.0, 30.0, 31)
    totals = prices * problems.budget + location_values(problems.locations, prices).sum(axis=1)
    optimum = _optimum(TINY, "5min")
    assert (totals >= optimum - 1e-9).all()
    assert (np.diff(totals, 2) >= -1e-9).all()


def test_a_step_cut_off_by_the_horizon_is_annulled_not_charged(tmp_path):
    """A per-location value never falls below 0 (stopping is always possible) and never
    rises above the reward it could earn alone."""
    job = api.prepare(_written(tmp_path, TWO_SHELVES), "60s", None, "I-AD-FN")
    problems = relaxation(job.mission, job.horizon_steps)
    values = location_values(problems.locations, np.array([0.0, 1.0, 100.0]))
    assert (values >= 0).all()
    assert (values <= 15.0 + 1e-12).all()
    assert values[2].tolist() == [0.0, 0.0]  # at 100 per slot no step pays


def _tiny_problems(horizon: str = "5min"):
    job = api.prepare(TINY, horizon, None, "I-AD-FN")
    return job.horizon_steps, relaxation(job.mission, job.horizon_steps)


def test_any_slot_prices_are_a_bound():
    """Σ_t λ_t + Σ_v W_v(λ) ≥ V* for any λ ≥ 0, not only the ones the search picks."""
    horizon, problems = _tiny_problems()
    optimum = _optimum(TINY, "5min")
    rng = np.random.default_rng(5)
    for scale in (0.0, 2.0, 8.0, 30.0):
        prices = rng.random(horizon) * scale
        found = timed_values(problems.locations, horizon, prices)
        assert prices.sum() + found.values.sum() >= optimum - 1e-9


def test_timed_policy_accounting():
    """The priced policy's value is its reward less its priced charged slots; a location
    is charged at most one slot at a time; nothing is charged before its earliest start."""
    horizon, problems = _tiny_problems()
    prices = np.linspace(8.0, 2.0, horizon)
    found = timed_values(problems.locations, horizon, prices)
    assert np.allclose(found.values, found.rewards - found.charge @ prices, atol=1e-9)
    assert (found.charge >= -1e-12).all() and (found.charge <= 1 + 1e-12).all()
    for v, earliest in enumerate(problems.earliest):
        assert np.abs(found.charge[v, :int(earliest)]).max(initial=0.0) < 1e-12


def test_time_indexed_prices_start_below_the_one_price_bound():
    """The real clock is a refinement of the own counter: at the one-price λ (0 before the
    first chargeable slot) the time-indexed bound is already at most the one-price bound,
    and the search only keeps lower ones; both stay above V*."""
    horizon, problems = _tiny_problems()
    one = one_price_bound(problems.locations, problems.budget)
    first = horizon - problems.budget
    prices = np.where(np.arange(horizon) >= first, one.price, 0.0)
    at_one = prices.sum() + timed_values(problems.locations, horizon, prices).values.sum()
    assert at_one <= one.upper + 1e-9
    timed = time_indexed_bound(problems.locations, horizon, first, one.price, 1, iterations=5)
    assert _optimum(TINY, "5min") <= timed.upper <= at_one + 1e-9


def test_one_shelf_time_indexed_is_the_optimum(tmp_path):
    mission = api.load(_written(tmp_path, ONE_SHELF))
    problems = relaxation(mission, 6)
    timed = time_indexed_bound(problems.locations, 6, 6 - problems.budget, 0.0, 1,
                               iterations=5)
    assert timed.upper == pytest.approx(7.5, abs=1e-12)


# ---- the exit variant (docs/bounds.md) -----------------------------------------------------
def _exit_bounds(mission, horizon: int, rounds: int = 3) -> tuple[float, float]:
    """The exit variant's own one-price and time-indexed bounds (not the least of both
    variants that `certify` answers), each of which must hold alone."""
    problems = relaxation(mission, horizon, exits=True)
    one = one_price_bound(problems.locations, problems.budget + problems.owed)
    timed = time_indexed_bound(problems.locations, horizon, horizon - problems.budget,
                               one.price, max(1, -(-horizon // 150)), iterations=rounds,
                               owed=problems.owed)
    return one.upper, timed.upper


def _exit_bounds_hold(path: str, horizon=None, alpha=None, rounds: int = 3) -> None:
    job = api.prepare(path, horizon, alpha, "I-AD-FN")
    optimum = _optimum(path, horizon, alpha)
    for bound in _exit_bounds(job.mission, job.horizon_steps, rounds):
        assert optimum <= bound + 1e-9 * max(1.0, optimum)
    problems = relaxation(job.mission, job.horizon_steps, exits=True)
    for price in (0.0, 1.0, 3.0):  # the groups' bound, where the map has any
        grouped, alone = _grouped_upper(problems, job.horizon_steps, price)
        assert optimum <= grouped + 1e-9 * max(1.0, optimum)
        assert grouped <= alone + 1e-9 * max(1.0, alone)
    if problems.groups:
        _occupation_prices_its_value(problems.groups, job.horizon_steps)


def _occupation_prices_its_value(groups, horizon: int) -> None:
    """A group's optimal policy, priced: its reward less its charged, owed and gateway
    slots at the prices is W_g, at random prices (the master's column is that policy)."""
    rng = np.random.default_rng(horizon)
    for _ in range(2):
        prices, owed, gateway = rng.uniform(0, 4, horizon), rng.uniform(0, 4), rng.uniform(0, 2)
        found = group_policies(groups, horizon, prices, owed, gateway)
        assert found.values == pytest.approx(group_values(groups, horizon, prices, owed,
                                                          gateway), abs=1e-12)
        priced = found.rewards - found.charge @ prices - owed * found.owed \
            - gateway * found.gateway
        assert priced == pytest.approx(found.values, abs=1e-9)
        assert (found.charge >= -1e-12).all() and (found.charge <= 1 + 1e-12).all()


def test_two_shelves_the_exit_accounting_by_hand(tmp_path):
    """On the line base - a - b (2 and 3 steps): R(a) = {a, b}, R(b) = {b}. a: entered from
    base (e_in 2), left to base (not a task: all 2 slots, x 2), y = 2 − 2 + d(base, a) 2 − 2
    = 0, a detour a → b → a of 6; b: entered from a (e_in 3, outside R(b)), left to a, which
    is inside R(a), so no entry is charged there: x 3, y = 3 − 3 + 3 − 3 = 0, no detour.
    τ0: a 0, b 5 − 3 = 2. Ending at b owes both exits: M = 2 + 3 = 5."""
    mission = api.load(_written(tmp_path, TWO_SHELVES))
    problems = relaxation(mission, 12, exits=True)
    a, b = problems.locations
    assert (a.arrival, a.exit, a.return_delay, a.detour, a.cap) == (2, 2, 0, 6, 12)
    assert (b.arrival, b.exit, b.return_delay, b.cap) == (3, 3, 0, 10)
    assert b.detour >= 1 << 40
    assert problems.owed == 5 and problems.budget == 12
    assert problems.earliest.tolist() == [0, 2]


def test_regions_on_a_loop_are_single_nodes(tmp_path):
    """On the cycle base - a - b - base (2, 3, 1 steps) no task dominates the other: each
    region is its node, every departure is an exit, charged what the target's entry leaves:
    a → base 2 (not a task), a → b 3 − e_in(b) 1 = 2, so x(a) = 2; b → a 3 − e_in(a) 2 = 1,
    b → base 1, so x(b) = 1; no detour stays inside a single node; M = max(2, 1)."""
    looped = TWO_SHELVES.replace("edge a -- b : 15 s;",
                                 "edge a -- b : 15 s;\n  edge b -- base : 5 s;")
    mission = api.load(_written(tmp_path, looped))
    assert regions(mission).sum(axis=1).tolist() == [1, 1]
    problems = relaxation(mission, 12, exits=True)
    a, b = problems.locations
    assert (a.arrival, a.exit, b.arrival, b.exit) == (2, 2, 1, 1)
    assert min(a.detour, b.detour) >= 1 << 40 and problems.owed == 2
    for seconds in (20, 40, 60):
        _exit_bounds_hold(_written(tmp_path, looped.replace("60 s", f"{seconds} s")))


def test_one_shelf_exit_variant_is_the_optimum(tmp_path):
    """One shelf at the end of a 2-step corridor, H = 6 (V* = 7.5): the exit variant's
    bounds are V* too (at λ = 0 nothing is priced)."""
    mission = api.load(_written(tmp_path, ONE_SHELF))
    one, timed = _exit_bounds(mission, 6)
    assert one == pytest.approx(7.5, abs=1e-12) and timed == pytest.approx(7.5, abs=1e-12)


def test_the_owed_exits_are_needed(tmp_path):
    """The trap the owed slots avoid: price the exit of a run that ends on the shelf (μ = 1)
    but give the owed slots no capacity, and the "bound" falls below V* = 7.5. By hand, slot
    prices 0: easy (½) serves by t = 4 and exits by 6: 10; hard (½) serves in 4 steps (½)
    and ends there owing 2·μ: 8, or is cut off (½) owing 2: ½·8 − ½·2 = 3; so W = 6.5, and
    only μ·M = 2 more makes it a bound (8.5)."""
    mission = api.load(_written(tmp_path, ONE_SHELF))
    problems = relaxation(mission, 6, exits=True)
    found = timed_values(problems.locations, 6, np.zeros(6), owed_price=1.0)
    assert found.values.sum() == pytest.approx(6.5, abs=1e-12)
    assert found.values.sum() + 1.0 * problems.owed >= 7.5
    assert found.owed.tolist() == pytest.approx([0.5 * 2])  # every hard draw ends owing 2


def test_exit_variant_timed_accounting():
    """The priced policy's value is its reward less its priced charged and owed slots."""
    horizon, _ = _tiny_problems()
    job = api.prepare(f"{FLOORS}/library_5.uvm", None, "1,0,0", "I-AD-FN")
    problems = relaxation(job.mission, job.horizon_steps, exits=True)
    assert problems.owed > 0
    prices = np.linspace(6.0, 1.0, job.horizon_steps)
    found = timed_values(problems.locations, job.horizon_steps, prices, owed_price=3.0)
    assert np.allclose(found.values, found.rewards - found.charge @ prices - 3.0 * found.owed,
                       atol=1e-9)
    assert (found.charge >= -1e-12).all() and (found.charge <= 1 + 1e-12).all()


def test_two_shelves_the_exit_variant_holds_the_optimum(tmp_path):
    path = _written(tmp_path, TWO_SHELVES)
    for seconds in (20, 40, 60, 90):
        _exit_bounds_hold(path, f"{seconds}s")


@pytest.mark.parametrize("minutes", [5, 10])
def test_uv_tiny_exit_variant_holds_the_optimum(minutes):
    _exit_bounds_hold(TINY, f"{minutes}min")


@pytest.mark.slow
@pytest.mark.parametrize("floor", ["library_5", "strands_library_5"])
@pytest.mark.parametrize("alpha", ["1,0,0", "0.5,0.5,0", "0,0.5,0.5"])
def test_shipped_floors_exit_variant_holds_the_optimum(floor, alpha):
    _exit_bounds_hold(f"{FLOORS}/{floor}.uvm", alpha=alpha, rounds=10)


# ---- gateways (docs/bounds.md) -------------------------------------------------------------
GATEWAY = (Path(__file__).parent / "data" / "gateway.uvm").read_text()


def test_a_gateway_share_by_hand(tmp_path):
    """base - a (1 step), base - hall (2) - b (1), one level of 10 in 2 steps, H = 5. O = τ0(a)
    = 0, and b lies behind hall, a node without a task first entered from base: ê = min(2,
    d(hall) − O = 2) = 2 slots, all b's. Plain, one price: U(λ) = 5λ + (10 − 3λ)⁺ + (10 −
    5λ)⁺, least 14 at λ = 2 (without the share b pays 3 slots: 50/3). Exit variant (x = 1
    for each, M = 1): 6λ + (10 − 4λ)⁺ + (10 − 6λ)⁺, least 40/3 at λ = 5/3 (without: 15).
    V* = 10: a's service ends at 3, and b is 3 more steps away."""
    path = _written(tmp_path, GATEWAY)
    mission = api.load(path)
    plain, exits = relaxation(mission, 5), relaxation(mission, 5, exits=True)
    assert [loc.gateway for loc in plain.locations] == [0.0, 2.0]
    assert [loc.gateway for loc in exits.locations] == [0.0, 2.0]
    assert (plain.budget, exits.owed) == (5, 1)
    at_two = 2 * plain.budget + location_values(plain.locations, np.array([2.0])).sum()
    assert at_two == pytest.approx(14.0, abs=1e-12)
    at_five_thirds = (5 / 3 * (exits.budget + exits.owed)
                      + location_values(exits.locations, np.array([5 / 3])).sum())
    assert at_five_thirds == pytest.approx(40 / 3, abs=1e-12)
    # the grid of prices finds them to within its last step
    assert 14.0 <= one_price_bound(plain.locations, plain.budget).upper < 14.01
    assert 40 / 3 <= one_price_bound(exits.locations, exits.budget + exits.owed).upper < 13.34
    assert _optimum(path) == pytest.approx(10.0)
    answer = _certified(path)
    _contains(answer, 10.0)
    assert answer.upper.value <= 40 / 3 + 1e-9


def test_the_time_indexed_bound_prices_the_gateway_shares(tmp_path):
    """ν on the budget: constant prices at the one-price λ charge the shares as the one-price
    bound does, so the time-indexed bound starts at or below it."""
    mission = api.load(_written(tmp_path, GATEWAY))
    plain = relaxation(mission, 5)
    one = one_price_bound(plain.locations, plain.budget)
    timed = time_indexed_bound(plain.locations, 5, 5 - plain.budget, one.price, 1,
                               iterations=5)
    assert 10.0 - 1e-9 <= timed.upper <= one.upper + 1e-9
    # the search's table from the best slot prices charges no share (a gateway may lie
    # behind the state): at the start it is at least the bound itself
    table = timed_values(plain.locations, 5, timed.slot_prices)
    assert timed.slot_prices.sum() + table.values.sum() >= timed.upper - 1e-9


@pytest.mark.slow
def test_library_8_with_its_gateways_holds_the_optimum():
    """The smallest shipped floor whose hallway guards shelves (2 gateway slots) at α1 = 1:
    U with the shares still lies above the exact optimum (712.60, 4.2 M states)."""
    path = f"{FLOORS}/library_8.uvm"
    job = api.prepare(path, None, "1,0,0", "I-AD-FN")
    assert sum(loc.gateway for loc in relaxation(job.mission, job.horizon_steps).locations) == 2
    _contains(certify(job.mission, job.horizon_steps, max_states=0),
              _optimum(path, alpha="1,0,0"))


# ---- both accountings priced (docs/bounds.md) ----------------------------------------------
# Three shelves off a hallway (s0, s2 in dead ends behind h0, a gateway) at H = 12: the plain
# accounting's one-price bound is the lower one (18.52 against 21.60), but the exit
# variant's time-indexed bound ends lower (16.05 against 16.49)
HALLWAY = """model "hallway" { time_step = 5 s; horizon = 60 s; }
difficulty d { easy, hard }
service uv {
  level L1 reward 10;
  level L2 reward 4;
  duration loglinear (1, 2) { easy: {5 s: 1}; hard: {20 s: 0.5, 25 s: 0.5}; }
}
map {
  node base; node h0; node s0; node s1; node s2;
  start base;
  task s0 uv difficulty {easy: 0.2, hard: 0.8};
  task s1 uv difficulty {easy: 0.2, hard: 0.8};
  task s2 uv difficulty {easy: 0.2, hard: 0.8};
  edge base -- h0 : 20 s;
  edge h0 -- s0 : 5 s;
  edge base -- s1 : 20 s;
  edge h0 -- s2 : 5 s;
}
"""


def _both_accountings(mission, horizon: int, floor: float):
    """Each accounting's one-price and time-indexed bound, priced as `certify` prices them
    (its rounds, its floor), from the engine's own functions."""
    from uvcheck.bounded import PRICE_ROUNDS
    bounds = {}
    for exits in (False, True):
        problems = relaxation(mission, horizon, exits=exits)
        one = one_price_bound(problems.locations, problems.budget + problems.owed)
        timed = time_indexed_bound(problems.locations, horizon, horizon - problems.budget,
                                   one.price, 1, PRICE_ROUNDS, floor=floor, owed=problems.owed)
        bounds[exits] = (one.upper, timed.upper)
    return bounds


def test_both_accountings_are_priced_and_the_least_bound_answers(tmp_path):
    """The accounting whose one-price bound is lower is not the one whose time-indexed bound
    is: U is the least time-indexed bound of the two (not the plain accounting's, which
    pricing only the one-price choice answered), it holds V*, and the upper line names the
    exit variant with the plain accounting's best beside it."""
    path = _written(tmp_path, HALLWAY)
    job = api.prepare(path, None, None, "I-AD-FN")
    answer = certify(job.mission, job.horizon_steps, max_states=0)
    bounds = _both_accountings(job.mission, job.horizon_steps, answer.lower.value)
    (plain_one, plain_timed), (exit_one, exit_timed) = bounds[False], bounds[True]
    assert plain_one < exit_one and exit_timed < plain_timed - 0.4  # the case of the issue
    assert answer.upper.value == pytest.approx(min(plain_timed, exit_timed), abs=1e-9)
    assert answer.upper.value == pytest.approx(16.05232991, abs=1e-7)
    optimum = _optimum(path)
    assert optimum == pytest.approx(12.59648, abs=1e-9) and optimum <= answer.upper.value
    how = answer.upper.how
    assert how.startswith("time-indexed prices") and "charged entries, services and the " \
        "exits of dead-end regions (4 slots owed at most)" in how
    assert how.endswith("; charging entries and services plus 4 slots of first entries into "
                        f"gateways instead: {plain_timed:.10g} at best")


# ---- groups: a dead-end aisle's locations solved jointly (docs/bounds.md) ----------------
AISLE = (Path(__file__).parent / "data" / "aisle.uvm").read_text()


def _grouped_upper(problems, horizon: int, price: float) -> tuple[float, float]:
    """(with the groups, per location alone) at price λ on every chargeable slot and μ = ν
    = λ: both are valid bounds, and the first is never above the second."""
    prices = np.zeros(horizon)
    prices[horizon - problems.budget:] = price
    alone = timed_values(problems.locations, horizon, prices, price, price).values
    grouped = grouped_bound(problems.locations, problems.groups, problems.grouped, horizon,
                            prices, price, price, problems.owed, alone)
    return grouped.upper, float(prices.sum() + price * problems.owed + alone.sum())


def test_an_aisle_group_by_hand(tmp_path):
    """base - a - b, every move 1 step, one level of 10 in 2 steps, H = 5. R(a) = {a, b}
    holds tasks only: one group, entered at a (1 slot), left from a (its exit head x(a) = 1,
    then no delay), owing 1 slot ending at a and 2 at b (x(a) + x(b)). At zero prices it is
    the whole problem: 10 = V* (a's service ends at 3, b's would end at 6), where the
    locations alone give 20. At λ = μ = 1: serve a, paying 1 + 2 slots and 1 owed: 6; the
    bound 5 + 2 + 6 = 13, the locations alone 5 + 2 + 2·(10 − 4) = 19."""
    mission = api.load(_written(tmp_path, AISLE))
    problems = relaxation(mission, 5, exits=True)
    assert problems.grouped == ((0, 1),) and problems.owed == 2
    (aisle,) = problems.groups
    assert (aisle.earliest, aisle.arrival, aisle.owed.tolist()) == (0, 1, [1, 2])
    assert [(ex.member, ex.head, ex.delay) for ex in aisle.exits] == [(0, 1, 0)]
    assert sorted((mv.source, mv.target) for mv in aisle.moves) == [(0, 1), (1, 0)]
    assert group_values(problems.groups, 5, np.zeros(5)).tolist() == [10.0]
    assert _grouped_upper(problems, 5, 0.0) == (10.0, 20.0)
    assert _grouped_upper(problems, 5, 1.0) == pytest.approx((13.0, 19.0), abs=1e-12)
    assert _optimum(_written(tmp_path, AISLE)) == pytest.approx(10.0)
    _contains(_certified(_written(tmp_path, AISLE)), 10.0)


def test_an_aisle_groups_policy_by_hand(tmp_path):
    """The aisle above (H = 5), its group's optimal policy. At λ = 1 on every slot and μ = 1
    it waits (free) until the last entry that still serves a: enters at 2 (slot 2), serves
    a in slots 3 and 4 (10 at 5) and ends at a, owing 1: 10 − 3 − 1 = 6. At zero prices the
    same policy is optimal (waiting is the first of equal choices)."""
    (aisle,) = relaxation(api.load(_written(tmp_path, AISLE)), 5, exits=True).groups
    for price in (0.0, 1.0):
        found = group_policies([aisle], 5, np.full(5, price), price)
        assert found.values.tolist() == [10.0 - 4 * price]
        assert found.rewards.tolist() == [10.0] and found.owed.tolist() == [1.0]
        assert found.charge.tolist() == [[0.0, 0.0, 1.0, 1.0, 1.0]]
        assert found.gateway.tolist() == [0.0]


def test_the_groups_priced_by_column_generation(tmp_path):
    """The time-indexed bound with the groups as joint problems: its best lies at or below
    the groups' bound at the per-location problems' best prices (its first price vector)
    and at the one price, and at or above V*; on library_5 at α1 = 1 it is lower."""
    path = "models/maps/larger/library_5.uvm"
    job = api.prepare(path, None, "1,0,0", "I-AD-FN")
    h = job.horizon_steps
    problems = relaxation(job.mission, h, exits=True)
    one = one_price_bound(problems.locations, problems.budget + problems.owed)
    joint = GroupProblems.of(problems.groups, problems.grouped, len(problems.locations), h)
    timed = time_indexed_bound(problems.locations, h, h - problems.budget, one.price, 1,
                               iterations=5, owed=problems.owed, joint=joint, joint_rounds=3)
    jointly = timed.jointly
    at_timed = grouped_bound(problems.locations, problems.groups, problems.grouped, h,
                             timed.slot_prices, timed.owed_price, timed.gateway_price,
                             problems.owed)
    assert jointly.upper < at_timed.upper - 0.5
    assert jointly.upper <= _grouped_upper(problems, h, one.price)[0]
    again = grouped_bound(problems.locations, problems.groups, problems.grouped, h,
                          jointly.slot_prices, jointly.owed_price, jointly.gateway_price,
                          problems.owed)
    assert again.upper == pytest.approx(jointly.upper, abs=1e-9)
    assert _optimum(path, None, "1,0,0") <= jointly.upper


def test_a_group_entered_later_than_its_actions_reach(tmp_path):
    """base - hall (8 steps) - a - b (1 step each), H = 13: the group {a, b} is entered from
    τ0(a) = 9 − 1 = 8 on, later than any of its actions reaches ahead (2 steps). At zero
    prices it serves a by 11, and b would end at 14: 10 (V* too)."""
    far = AISLE.replace("horizon = 25 s", "horizon = 65 s").replace(
        "node base; node a; node b;", "node base; node hall; node a; node b;").replace(
        "edge base -- a : 5 s;", "edge base -- hall : 40 s;\n  edge hall -- a : 5 s;")
    path = _written(tmp_path, far)
    (aisle,) = relaxation(api.load(path), 13, exits=True).groups
    assert aisle.earliest == 8
    assert group_values([aisle], 13, np.zeros(13)).tolist() == [10.0]
    assert _optimum(path) == pytest.approx(10.0)


def test_no_group_where_an_aisle_has_two_ends_or_a_hallway(tmp_path):
    """A region with a node without a task is not a group (gateway.uvm: b lies behind
    hall), nor is a loop's (no location dominates another)."""
    assert relaxation(api.load(_written(tmp_path, GATEWAY)), 5, exits=True).groups == ()
    looped = AISLE.replace("edge a -- b : 5 s;", "edge a -- b : 5 s;\n  edge b -- base : 5 s;")
    assert relaxation(api.load(_written(tmp_path, looped, "loop.uvm")), 5,
                      exits=True).groups == ()


def test_a_region_too_large_for_one_table_gives_its_largest_regions_inside():
    """The STRANDS 10-location floor is one region of 10 shelves behind its first (4^10
    level combinations): too large a table, so its groups are the largest regions inside it
    that fit, 5 and 2 shelves, each within `GROUP_CELLS`."""
    job = api.prepare(f"{FLOORS}/strands_library_10.uvm", None, "1,0,0", "I-AD-FN")
    problems = relaxation(job.mission, job.horizon_steps, exits=True)
    assert sorted(len(members) for members in problems.grouped) == [2, 5]
    assert all(len(g.tops) * g.combinations <= GROUP_CELLS for g in problems.groups)


def test_library_5_groups_hold_the_optimum():
    """The 5-location floor's aisle is one group; at α1 = 1 its bound at several prices lies
    between V* (441.32, exact engine) and the locations' own bound at the same prices."""
    path = f"{FLOORS}/library_5.uvm"
    job = api.prepare(path, None, "1,0,0", "I-AD-FN")
    problems = relaxation(job.mission, job.horizon_steps, exits=True)
    assert [len(members) for members in problems.grouped] == [5]
    optimum = _optimum(path, alpha="1,0,0")
    for price in (0.5, 2.0, 4.0, 6.0):
        grouped, alone = _grouped_upper(problems, job.horizon_steps, price)
        assert optimum <= grouped <= alone + 1e-9


# ---- shipped models ------------------------------------------------------------------------
@pytest.mark.parametrize("minutes", [5, pytest.param(10, marks=pytest.mark.slow)])
def test_uv_tiny_interval_holds_the_optimum(minutes):
    _contains(_certified(TINY, f"{minutes}min"), _optimum(TINY, f"{minutes}min"))


@pytest.mark.slow
def test_uv_tiny_15_min_interval_holds_the_optimum():
    _contains(_certified(TINY, "15min"), _optimum(TINY, "15min"))


@pytest.mark.slow
@pytest.mark.parametrize("floor", ["library_5", "strands_library_5"])
@pytest.mark.parametrize("alpha", ["1,0,0", "0.5,0.5,0", "0,0.5,0.5"])
def test_shipped_floors_interval_holds_the_optimum(floor, alpha):
    path = f"{FLOORS}/{floor}.uvm"
    _contains(_certified(path, alpha=alpha), _optimum(path, alpha=alpha))


# ---- random small maps ---------------------------------------------------------------------
@st.composite
def small_maps(draw, hallways: bool = False):
    """2-3 shelves on a random connected map (a tree grown from the base), random travel
    (fixed or two outcomes), difficulty weights, durations and horizon; `hallways`: 1-2
    more nodes without a task in the tree (gateways where shelves lie behind them)."""
    n = draw(st.integers(2, 3))
    seconds = st.sampled_from([5, 10, 15, 20])
    edges = []
    order = [f"s{i}" for i in range(n)]
    if hallways:
        order = draw(st.permutations(order + [f"h{i}" for i in range(draw(st.integers(1, 2)))]))
    names = ["base"] + list(order)
    for i in range(len(order)):
        a, b = names[draw(st.integers(0, i))], names[i + 1]
        if draw(st.booleans()):
            edges.append(f"edge {a} -- {b} : {draw(seconds)} s;")
        else:
            edges.append(f"edge {a} -- {b} : {{{draw(seconds)} s: 0.6, {draw(seconds)} s: 0.4}};")
    p = draw(st.sampled_from([0.2, 0.5, 0.9]))
    easy, hard1, hard2 = draw(seconds), draw(seconds), draw(seconds) + 5
    hard = f"{{{hard1} s: 0.5, {hard2} s: 0.5}}"
    tasks = "\n".join(f"  task s{i} uv difficulty {{easy: {p}, hard: {1 - p:.1f}}};"
                      for i in range(n))
    horizon = draw(st.sampled_from([30, 45, 60, 80]))
    return f"""model "r" {{ time_step = 5 s; horizon = {horizon} s; }}
difficulty d {{ easy, hard }}
service uv {{
  level L1 reward 10;
  level L2 reward 4;
  duration loglinear (1, 2) {{ easy: {{{easy} s: 1}}; hard: {hard}; }}
}}
map {{
  {' '.join(f'node {x};' for x in names)}
  start base;
{tasks}
  {chr(10).join(edges)}
}}
"""


@settings(max_examples=12, deadline=None, derandomize=True)
@given(text=small_maps())
def test_random_small_maps_interval_holds_the_optimum(tmp_path_factory, text):
    path = _written(tmp_path_factory.mktemp("random"), text)
    _contains(_certified(path), _optimum(path))
    _exit_bounds_hold(path)  # the random maps are trees: every shelf closes off a region


@settings(max_examples=12, deadline=None, derandomize=True)
@given(text=small_maps(hallways=True))
def test_random_maps_with_hallways_interval_holds_the_optimum(tmp_path_factory, text):
    path = _written(tmp_path_factory.mktemp("hallways"), text)
    _contains(_certified(path), _optimum(path))


# ---- the lower side: the exact forward value ---------------------------------------------
@pytest.fixture(scope="module")
def tiny_world():
    job = api.prepare(TINY, "5min")
    world = WorldModel.of(job.mission, job.horizon_steps)
    return job, world


# ---- the section tour: a real policy, its plan's value its executed value ----------------
def _section_tour(path: str, horizon=None, alpha=None, cut="stops"):
    job = api.prepare(path, horizon, alpha, "I-AD-FN")
    world = WorldModel.of(job.mission, job.horizon_steps)
    return SectionTourPolicy.solved(world, cut)


@pytest.mark.parametrize("cut", sorted(CUTS))
@pytest.mark.parametrize("path, horizon, alpha", [
    (TINY, "2min", None), ("models/uv_library.uvm", "2min", None),
    ("models/cleaning_small.uvm", "2min", None), (f"{FLOORS}/library_5.uvm", None, "1,0,0")])
def test_section_tour_plan_is_its_executed_value_and_at_most_the_optimum(path, horizon, alpha,
                                                                         cut):
    """The backward induction over sections gives the value the forward pass measures in
    the world, and the product chain on the world's layout too (three independent
    computations); as a real policy it never passes V*."""
    policy = _section_tour(path, horizon, alpha, cut)
    executed = forward_value(policy).reward
    assert policy.plan.value == pytest.approx(executed, rel=1e-12, abs=1e-12)
    if horizon == "2min":
        assert layout_value(policy) == pytest.approx(executed, rel=1e-12, abs=1e-12)
    assert executed <= _optimum(path, horizon, alpha) + 1e-9


def test_section_tour_is_the_optimum_where_one_section_holds_the_floor():
    """uv_tiny's six shelves are one section: at 5 min the section tour is the exact
    engine's optimum (394.9267296, docs/bounds.md), where the fixed tour has 390.7471561."""
    policy = _section_tour(TINY, "5min")
    assert len(policy.sections.members) == 1
    assert forward_value(policy).reward == pytest.approx(_optimum(TINY, "5min"), abs=1e-9)
    assert forward_value(policy).reward == pytest.approx(394.9267296, abs=1e-7)


@settings(max_examples=12, deadline=None, derandomize=True)
@given(text=small_maps())
def test_random_small_maps_section_tour_is_a_real_policy(tmp_path_factory, text):
    path = _written(tmp_path_factory.mktemp("sections"), text)
    optimum = _optimum(path)
    for cut in CUTS:
        policy = _section_tour(path, cut=cut)
        executed = forward_value(policy).reward
        assert policy.plan.value == pytest.approx(executed, rel=1e-12, abs=1e-12)
        assert layout_value(policy) == pytest.approx(executed, rel=1e-12, abs=1e-12)
        assert executed <= optimum + 1e-9


@pytest.mark.parametrize("cut", sorted(CUTS))
def test_sections_cover_every_location_once_within_the_table_limit(cut):
    """library_40: sections of at most 6 shelves, each shelf in one; the level cap keeps
    each decision table within its limit; legs only go forward."""
    job = api.prepare(f"{FLOORS}/library_40.uvm", None, "1,0,0", "I-AD-FN")
    tour = section_tour(job.mission, job.horizon_steps, cut)
    tasks = np.concatenate([s.tasks for s in tour.problem.sections])
    assert sorted(tasks.tolist()) == list(range(40))
    for section in tour.problem.sections:
        assert 1 <= len(section.tasks) <= MAX_MEMBERS
        cells = (job.horizon_steps + 1) * len(section.tasks) * section.combinations * 3
        assert cells <= TABLE_CELLS and section.cap >= 2
    assert all(leg.target > leg.source for leg in tour.problem.legs)


def test_the_ceiling_of_a_section_tour_counts_every_level_within_the_caps():
    """At the longest bound of the 40-location floor a section of 6 shelves affords levels up
    to 2 (of 3: 100 + 50 per shelf), a smaller one all 3 (100 + 50 + 25): by stops 6100, by
    aisles 6400 at most, both below the fixed tour's exact 6481.09 there
    (docs/experiments.md), so the engine skips solving them. The aisles at every level are
    cut into runs of at most 4, each with all 3 levels: 7000, every level of every shelf."""
    job = api.prepare(f"{FLOORS}/library_40.uvm", None, "0,0.5,0.5", "I-AD-FN")
    worth = {2: 150.0, 3: 175.0}
    found = {}
    for cut in CUTS:
        problem = section_tour(job.mission, job.horizon_steps, cut).problem
        found[cut] = ceiling(problem)
        assert found[cut] == sum(worth[s.cap] * len(s.tasks) for s in problem.sections)
    assert found == {"stops": 6100.0, "aisles": 6400.0, "aisles at every level": 7000.0}
    every_level = section_tour(job.mission, job.horizon_steps, "aisles at every level").problem
    assert max(len(s.tasks) for s in every_level.sections) == 4


@pytest.mark.parametrize("variant", ["I-AD-TSP", "S-ST-TSP", "baseline", pytest.param(
    "S-ST-FN", marks=pytest.mark.slow)])
def test_forward_value_equals_the_layout_evaluation(tiny_world, variant):
    """The tour policy, the baseline and an FN policy: the forward pass over the states
    each reaches gives the product chain's value on the world's compiled layout."""
    job, world = tiny_world
    if variant == "baseline":
        controller = Baseline(world, 1)
    else:
        policy = optimal_policy(job.mission, job.horizon_steps, Variant.parse(variant))
        controller = TranslatedPolicy(world, policy)
    forward = forward_value(controller)
    assert forward.reward == pytest.approx(layout_value(controller), rel=1e-12)
    assert forward.home == pytest.approx(layout_home(controller), abs=1e-12)


def test_exact_value_without_a_compiled_world_is_the_forward_pass():
    job = api.prepare(TINY, "3min")
    world = WorldModel.of(job.mission, job.horizon_steps)
    policy = optimal_policy(job.mission, job.horizon_steps, Variant.parse("I-AD-TSP"))
    controller = TranslatedPolicy(world, policy)
    assert exact_value(controller) == forward_value(controller).reward
    assert exact_with_home(controller) == (forward_value(controller).reward,
                                           forward_value(controller).home)
    assert not world.is_compiled  # the world's layout was never built


def test_forward_value_is_the_simulated_mean_within_sampling_error():
    report = api.simulate(TINY, "5min", variant="I-AD-TSP", runs=4000, seed=7)
    sem = report.summary["sem"]
    assert abs(report.summary["mean"] - report.exact) < 4 * sem


@pytest.mark.slow
def test_simulate_exact_beyond_the_world_layout():
    """At 40 locations the world's reachable layout is far beyond any budget; the exact
    value of the tour policy still exists (the forward pass meets few states)."""
    report = api.simulate(f"{FLOORS}/library_40.uvm", alpha="1,0,0", variant="I-AD-TSP",
                          runs=200, seed=3, max_memory="500MB")
    assert report.exact is not None
    assert abs(report.summary["mean"] - report.exact) < 5 * report.summary["sem"]


# ---- the typed answer and the API ----------------------------------------------------------
def test_the_bounded_answer_is_the_typed_answer_of_the_exact_engine():
    """api.check_bounded answers each property with the `Answer` check gives: no value, the
    interval with how each side was obtained (holding the exact engine's optimum), the
    search and its policy; an uncovered property is an answer with its reason."""
    from uvcheck.answers import Answer
    from uvcheck.bounded import REWARD_QUERY
    optimum = _optimum(TINY, "3min")
    result = api.check_bounded(TINY, horizon="3min", states=20)
    found = result.answers["max_reward"]
    assert isinstance(found, Answer) and found.value is None and found.verdict is None
    assert found.prop is result.properties[0] and found.prop.text == REWARD_QUERY
    low, high = found.lower, found.upper
    assert low.value <= optimum + 1e-9 <= high.value + 2e-9 and low.value < high.value
    assert found.gap == pytest.approx((high.value - low.value) / high.value)
    assert result.intervals == {"max_reward": (low.value, high.value)}
    assert low.how.startswith("exact value of the ") and "states" in low.how
    assert high.how.startswith("the bound from every state, backed up over the 20 states")
    search = found.certified.search
    assert found.certified.horizon_steps == result.horizon_steps == 36
    assert found.certified.states_expanded == search.expanded == 20
    assert set(found.certified.timings) == {"lower", "upper", "search"}
    assert low.value >= search.policy.value - 1e-9  # L is at least the searched policy's value
    assert forward_value(search.policy).reward == pytest.approx(search.policy.value, rel=1e-12)
    refused = result.answers["p_all_treated"]
    assert refused.not_applicable.startswith("the bounded engine answers")
    assert refused.lower is None and refused.gap is None and refused.certified is None
    assert set(result.not_applicable) == {"p_all_treated", "shelves_treated"}


def test_the_api_and_certify_give_the_same_interval_as_the_command_line():
    found = api.check_bounded(TINY, horizon="5min", properties=(QUERY,), states=0)
    (certified,) = found.answers.values()
    job = api.prepare(TINY, "5min", None, "I-AD-FN")
    direct = certify(job.mission, job.horizon_steps, max_states=0)
    assert (certified.lower, certified.upper) == (direct.lower, direct.upper)
    assert (certified.lower.value, certified.upper.value) == pytest.approx(
        (394.9267296, 407.7233747), abs=1e-7)  # the command line's line, docs/bounds.md
    assert certified.certified.search is not None and certified.certified.states_expanded == 0


@pytest.mark.parametrize("kwargs, words", [
    ({"variant": "I-ST-FN"}, "bounds the I-AD-FN optimum only"),
    ({"properties": ('Pmax=? [ F "all_treated" ]',)}, 'answers R{"reward"}max=? [ F "end" ]'),
    ({"gap": "x"}, "gap=x is not a number with an optional unit %"),
])
def test_the_api_refuses_what_the_bound_does_not_cover(kwargs, words):
    from uvcheck.errors import UsageError
    with pytest.raises(UsageError, match=re.escape(words)):
        api.check_bounded(TINY, horizon="1min", **kwargs)


# ---- the command line ----------------------------------------------------------------------
def test_cli_bounded_prints_the_interval_and_how():
    out = CliRunner().invoke(main, [TINY, "-T", "5min", "--engine", "bounded", "-p", QUERY,
                                    "--quiet", "--states", "0"])
    assert out.exit_code == 0, out.output
    first = out.output.splitlines()[0]
    assert first.endswith("in [394.9267296, 407.7233747]  gap 3.14 %")  # docs/bounds.md
    assert "lower: exact value of the section tour by stops (1 section of at most 6" in out.output
    assert "upper: time-indexed prices" in out.output


def test_cli_bounded_json():
    out = CliRunner().invoke(main, [TINY, "-T", "5min", "--engine", "bounded", "--json",
                                    "--states", "200"])
    data = json.loads(out.output)
    interval = data["intervals"]["max_reward"]
    assert interval["lower"] <= _optimum(TINY, "5min") <= interval["upper"]
    assert set(data["not_applicable"]) == {"p_all_treated", "shelves_treated"}


@pytest.mark.parametrize("args, words", [
    (["--model", "I-ST-FN"], "bounds the I-AD-FN optimum only"),
    (["-p", 'Pmax=? [ F "all_treated" ]'], 'answers R{"reward"}max=? [ F "end" ] only'),
    (["--exact"], "--exact needs the exact engine"),
])
def test_cli_bounded_refuses_what_it_does_not_cover(args, words):
    out = CliRunner().invoke(main, [TINY, "-T", "1min", "--engine", "bounded", *args])
    assert out.exit_code == 2
    assert words in out.output and len(out.output.strip().splitlines()) == 1


def test_out_of_reach_says_that_the_bounded_engine_exists():
    out = CliRunner().invoke(main, [TINY, "-T", "10min", "--max-memory", "1MB"])
    assert out.exit_code == 2
    assert "--engine bounded" in out.output


def test_the_forward_pass_is_the_same_when_every_hash_collides(monkeypatch):
    """A layer's states are grouped by a hash of their bytes and checked; with every hash
    equal (multipliers 0) the check fails and the rows themselves group them: the same
    value, the same widest layer."""
    from uvcheck.execution import forward
    from uvcheck.execution.controllers import Baseline
    world = WorldModel.of(api.load(TINY), 60)
    hashed = forward_value(Baseline(world))
    monkeypatch.setattr(forward, "_multipliers", lambda count: np.zeros(count, np.uint64))
    grouped = forward_value(Baseline(world))
    assert (grouped.reward, grouped.widest_layer) == (hashed.reward, hashed.widest_layer)
    assert hashed.reward == pytest.approx(layout_value(Baseline(world)), rel=1e-12)
