"""Numerical trust: the float engine against an exact rational solve of the same MDP.

`uvcheck.engine.exact` repeats the backward recursion in `fractions.Fraction`. The float
engine must match it within 1e-9 relative on the shipped and documented models, and the
exact values of the hand-computed missions are the fractions written in their tests.
"""
from __future__ import annotations

import doctest
import importlib.util
import math
import re
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp

import uvcheck.engine.exact as exact_module
from uvcheck.api import check, load
from uvcheck.engine.exact import MAX_PAIRS, TooLargeForExact, rational, solve_exact
from uvcheck.engine.query import END, Query, Target
from uvcheck.engine.sweep import solve
from uvcheck.engine.timed import assemble
from uvcheck.errors import BudgetError, ModelError

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO / "models"
REL = 1e-9


def _hand_models():
    """The missions of tests/test_hand_computed.py, so both files use the same text."""
    spec = importlib.util.spec_from_file_location("_hand", REPO / "tests" / "test_hand_computed.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.ONE_SHELF, module.TWO_SHELVES


ONE_SHELF, TWO_SHELVES = _hand_models()


def docs_example() -> str:
    text = (REPO / "docs" / "language.md").read_text(encoding="utf-8")
    return re.search(r"```\n(// uv_mini.*?)```", text, re.S).group(1)


def exact_values(result):
    """prop name -> exact value of every property of a CheckResult."""
    return {p.name: solve_exact(result.compiled.mdp, result.compiled.query(p)).initial_value
            for p in result.properties}


def assert_close(result, exact):
    for name, value in exact.items():
        got = result.values[name]
        if math.isinf(value):
            assert math.isinf(got) and got == value, name
        else:
            assert got == pytest.approx(float(value), rel=REL, abs=1e-300), name


# ---- reading the model's numbers back as rationals ---------------------------------------
@pytest.mark.parametrize("x, expected", [
    (0.1, Fraction(1, 10)),
    (0.15, Fraction(3, 20)),
    (0.1 + 0.2, Fraction(3, 10)),             # float noise of a merged outcome
    (0.7 * 0.5, Fraction(7, 20)),             # a marginal (ND models)
    (0.3 * 0.1, Fraction(3, 100)),
    (1 / 3, Fraction(1, 3)),                  # `1/3` written as an expression
    (2 / 3, Fraction(2, 3)),
    (100 / 4, Fraction(25)),
    (0.123456789012345, Fraction("0.123456789012345")),  # a long decimal, as written
    (1e-12, Fraction(1, 10**12)),
    (1e300, Fraction(10**300)),
    (0.0, Fraction(0)),
    (1.0, Fraction(1)),
])
def test_rational_recovers_what_the_model_meant(x, expected):
    assert rational(x) == expected


def test_rational_falls_back_to_the_binary_value():
    # A 17-digit float close to no simple fraction: its exact binary value.
    x = 0.1234567 + 0.2
    assert rational(x) == Fraction(x)
    with pytest.raises(ValueError):
        rational(math.inf)


def test_module_docstring_examples():
    assert doctest.testmod(exact_module).failed == 0


# ---- the exact engine on hand-built matrices ---------------------------------------------
def worker(horizon: int):
    """tests/test_engine.py's worker: stop; work (1 step, +1); sprint (3 steps +3.5 w.p. .8,
    else 5 steps)."""
    rows = np.zeros(4, dtype=np.int64)
    return assemble(horizon, 1, 0, rows, np.array([0, 1, 2, 2]), np.array([0, 1, 3, 5]),
                    np.array([1, 0, 0, 0]), np.array([1.0, 1.0, 0.8, 0.2]),
                    np.array([0, 1, 2, 2]), ("stop", "work", "sprint"),
                    {"r": np.array([0.0, 1.0, 3.5, 3.5])}, sp.csr_matrix((0, 1)), 0,
                    {"node": np.zeros(1, np.int32)})


def textbook(horizon: int) -> Fraction:
    v = {}
    for left in range(horizon + 1):
        work = 1 + v[left - 1] if left >= 1 else Fraction(0)
        sprint = Fraction(0)
        if left >= 3:
            sprint += Fraction(4, 5) * (Fraction(7, 2) + v[left - 3])
        if left >= 5:
            sprint += Fraction(1, 5) * (Fraction(7, 2) + v[left - 5])
        v[left] = max(Fraction(0), work, sprint)
    return v[horizon]


@pytest.mark.parametrize("horizon", [0, 1, 4, 7, 40])
def test_exact_engine_is_the_textbook_recursion_in_fractions(horizon):
    mdp = worker(horizon)
    query = Query("R", "max", END, mdp.rewards["r"])
    value = solve_exact(mdp, query).initial_value
    assert value == textbook(horizon) and isinstance(value, Fraction)
    assert solve(mdp, query).initial_value == pytest.approx(float(value), rel=1e-12)


def test_exact_engine_probability_min_and_infinite_rewards():
    mdp = worker(4)
    at_three = Target(at_end=False, configs_at=lambda tau: np.array([tau == 3]))
    assert solve_exact(mdp, Query("P", "max", at_three)).initial_value == 1
    assert solve_exact(mdp, Query("P", "min", at_three)).initial_value == 0
    # Rmax to a target that stopping misses is infinite, as in the float engine.
    query = Query("R", "max", at_three, mdp.rewards["r"])
    assert solve_exact(mdp, query).initial_value == math.inf == solve(mdp, query).initial_value


# ---- the hand-computed missions, exactly ------------------------------------------------
@pytest.mark.parametrize("text, horizon, variant, prop, expected", [
    (ONE_SHELF, "30s", None, "max_reward", Fraction(17, 2)),
    (ONE_SHELF, "40s", None, "max_reward", Fraction(12)),
    (ONE_SHELF, "40s", "S-ST-FN", "max_reward", Fraction(12)),
    (TWO_SHELVES, 5, None, "ten_six", Fraction(21, 2)),
    (TWO_SHELVES, 6, None, "ten_six", Fraction(11)),
    (TWO_SHELVES, 2, None, "ten_six", Fraction(1)),
    (TWO_SHELVES, 1, None, "ten_six", Fraction(0)),
])
def test_hand_computed_values_are_exact(write_model, text, horizon, variant, prop, expected):
    result = check(write_model(text), horizon=horizon, variant=variant)
    value = exact_values(result)[prop]
    assert value == expected
    assert result.values[prop] == pytest.approx(float(expected), rel=REL)


def test_hand_computed_probabilities_and_reward_structures_are_exact(write_model):
    path = write_model(TWO_SHELVES + 'label "a_done" = level a >= 1;\n')
    cases = [(4, 'Pmax=? [ F "a_done" ]', Fraction(1)),
             (3, 'Pmax=? [ F "a_done" ]', Fraction(1, 2)),
             (3, 'Pmin=? [ F "a_done" ]', Fraction(0)),
             (2, 'R{"b_only"}max=? [ F "end" ]', Fraction(6))]
    for horizon, prop, expected in cases:
        result = check(path, horizon=horizon, properties=(prop,))
        assert exact_values(result)[prop] == expected
        assert result.values[prop] == pytest.approx(float(expected), rel=REL)


# ---- the float engine against the exact one ---------------------------------------------
EXTRA = ('Pmax=? [ F level shelf1 >= D99 ]', 'Pmin=? [ F "home" ]',
         'Pmax=? [ F all levels >= D90 | time >= 100 s ]', 'Rmax=? [ F "home" ]',
         'Rmax=? [ F at shelf4 ]',  # infinite: stopping never gets there
         'Rmin=? [ F at shelf4 ]', 'R{"treated"}min=? [ F "end" ]')


@pytest.mark.parametrize("horizon", ["1min", "90s", "2min",
                                     pytest.param("3min", marks=pytest.mark.slow)])
def test_float_engine_matches_exact_on_uv_tiny(horizon):
    result = check(MODELS / "uv_tiny.uvm", horizon=horizon)
    assert_close(result, exact_values(result))
    extra = check(MODELS / "uv_tiny.uvm", horizon=horizon, properties=EXTRA)
    assert_close(extra, exact_values(extra))


@pytest.mark.parametrize("variant", [None, "I-ST-FN", "I-ND-FN", "S-ST-FN"])
@pytest.mark.parametrize("horizon", [None, "5min"])
def test_float_engine_matches_exact_on_the_documented_example(write_model, variant, horizon):
    result = check(write_model(docs_example()), horizon=horizon, variant=variant)
    exact = exact_values(result)
    assert exact["best"] > 0 and 0 < exact["p_treat"] <= 1
    assert_close(result, exact)


def test_float_engine_matches_exact_on_cleaning_small():
    result = check(MODELS / "cleaning_small.uvm", horizon="10min")
    exact = exact_values(result)
    assert exact["best"] > 0
    assert_close(result, exact)


def test_the_example_at_two_minutes_is_a_short_fraction(write_model):
    # All its probabilities are one- or two-digit decimals and its rewards integers, so
    # the exact value has a power-of-ten denominator (nothing was rounded into it).
    result = check(write_model(docs_example()))
    value = exact_values(result)["best"]
    assert isinstance(value, Fraction) and 10**12 % value.denominator == 0


def test_too_large_for_exact_is_refused_quickly():
    result = check(MODELS / "uv_tiny.uvm", horizon="10min", count_states=False)
    with pytest.raises(TooLargeForExact, match=f"more than {MAX_PAIRS:,} .configuration, time. "
                                               "pairs are reachable"):
        solve_exact(result.compiled.mdp, result.compiled.query(result.properties[0]))
    assert issubclass(TooLargeForExact, BudgetError)  # one line on the command line, exit 2


def test_check_with_exact_refuses_a_model_too_large_before_the_float_solve(monkeypatch):
    import uvcheck.answers as answers

    def float_solve(*args, **kwargs):
        raise AssertionError("the float solve ran, to be discarded")
    monkeypatch.setattr(answers, "solve", float_solve)
    with pytest.raises(TooLargeForExact, match="more than 200,000"):
        check(MODELS / "uv_tiny.uvm", horizon="10min", exact=True, count_states=False)


def test_check_with_exact_gives_the_exact_value_of_every_answered_property(models):
    result = check(models / "uv_tiny.uvm", horizon="1min", exact=True)
    assert result.exact_values == exact_values(result)
    assert all(float(v) == pytest.approx(result.values[k], rel=1e-12)
               for k, v in result.exact_values.items())


# ---- probabilities that sum to 1 up to rounding ---------------------------------------------
BOUNDARY = """model "b" { time_step = 1 s; horizon = 4 s; }
difficulty d { easy, hard }
service s { level done reward 1; duration 0 -> 1 { easy: {1 s: 1}; hard: {2 s: 1}; } }
map { node base; node a; start base; task a s difficulty {easy: 0.5, hard: HARD};
      edge base -- a : 1 s; }
property "p" = Pmax=? [ F all levels >= 1 ];
"""


@pytest.mark.parametrize("hard", ["0.5", "0.500000000001", "0.499999999999", "0.5000000009",
                                  "0.4999999991"])
def test_probabilities_within_1e_9_of_one_are_accepted(write_model, hard):
    result = check(write_model(BOUNDARY.replace("HARD", hard)))
    exact = exact_values(result)["p"]
    # The exact mode computes with the numbers as written, no renormalisation: the
    # difficulty is drawn on arrival and again after the service (I-AD), so P = total².
    assert exact == (Fraction(1, 2) + Fraction(hard)) ** 2
    assert result.values["p"] == pytest.approx(float(exact), rel=1e-12)


@pytest.mark.parametrize("hard, total", [("0.5000000011", "1.0000000011"),
                                         ("0.4999999989", "0.9999999989"),
                                         ("0.51", "1.01")])
def test_probabilities_off_by_more_than_1e_9_are_errors(write_model, hard, total):
    path = write_model(BOUNDARY.replace("HARD", hard))
    with pytest.raises(ModelError) as caught:
        load(path)
    assert str(caught.value) == (f"{path}:4:58: probabilities sum to {total}, expected 1 "
                                 "(within 1e-9)")
