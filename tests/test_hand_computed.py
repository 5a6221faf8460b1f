"""Optimal values of 1- and 2-location missions, computed by hand in each test."""
from __future__ import annotations

from pathlib import Path

import pytest

from uvcheck.api import check

ONE_SHELF = (Path(__file__).parent / "data" / "one_shelf.uvm").read_text()  # hand-computed


def test_one_location_single_level_fits_only_when_easy_or_lucky(write_model):
    # H = 6 steps. Arrive at τ=2 and observe d. Level 1: easy ends at 4 (+10); hard ends at
    # 6 (p .5, +10) or 8 (too late). Level 2 after level 1 at τ=4 (easy only): the redrawn
    # difficulty is easy (p .5, 2 steps, ends at 6, +4) or hard (ends at 8 or 10, too late),
    # so continuing is worth .5·4 = 2 > 0.
    # Value = .5·(10 + 2) + .5·(.5·10) = 6 + 2.5 = 8.5.
    result = check(write_model(ONE_SHELF), horizon="30s")
    assert result.horizon_steps == 6
    assert result.values["max_reward"] == pytest.approx(8.5, abs=1e-12)


def test_one_location_longer_horizon(write_model):
    # H = 8. Level 1 always fits: easy ends at 4, hard at 6 or 8.
    # After level 1, level 2 (redrawn d: easy 2 steps, hard 4/6 steps):
    #   at τ=4: easy ends 6 ✓, hard ends 8 ✓ or 10 ✗ → .5·4 + .5·.5·4 = 3
    #   at τ=6: easy ends 8 ✓, hard ✗ → .5·4 = 2
    #   at τ=8: nothing fits → 0
    # easy (p .5): 10 + 3; hard (p .5): .5·(10 + 2) + .5·(10 + 0) = 11.
    # Value = .5·13 + .5·11 = 12.
    result = check(write_model(ONE_SHELF), horizon="40s")
    assert result.values["max_reward"] == pytest.approx(12.0, abs=1e-12)


TWO_SHELVES = """
model "two" { time_step = 1 s; }
difficulty d { only }
service s {
  level done reward 1;
  duration 0 -> 1 { only: {1 s: 1}; }
}
service big {
  level done reward 10;
  duration 0 -> 1 { only: {2 s: 0.5, 3 s: 0.5}; }
}
map {
  node base; node a; node b;
  start base;
  task a big difficulty {only: 1};
  task b s difficulty {only: 1};
  edge base -- a : 1 s;
  edge base -- b : 1 s;
  edge a -- b : 1 s;
}
rewards "b_only" { s.done : 6; }
property "ten_six" = R{"reward"}max=? [ F "end" ];
"""


@pytest.mark.parametrize("horizon, expected", [
    # H=5: a first: arrive 1, serve ends 3 (p .5) or 4; from 3 go to b (4), serve b ends 5
    # (+1). From 4, b would end at 6: too late. b first: b ends 2 (+1), a at 3, a ends 5
    # (p .5, +10) or 6. a first = 10 + .5·1 = 10.5; b first = 1 + 5 = 6.
    (5, 10.5),
    # H=6: a first: ends 3 or 4, then b ends 5 or 6: 11. b first: 1 + a at 3 ends 5 or 6: 11.
    (6, 11.0),
    # H=2: a cannot finish (1 + 2 = 3); b ends at 2: 1.
    (2, 1.0),
    # H=1: only travel fits.
    (1, 0.0),
])
def test_two_locations_order_and_adaptivity(write_model, horizon, expected):
    result = check(write_model(TWO_SHELVES), horizon=horizon)
    assert result.values["ten_six"] == pytest.approx(expected, abs=1e-12)


def test_two_locations_custom_reward_structure(write_model):
    # Only b counts (6 per visit). H=2: go b (1), serve (2): 6.
    result = check(write_model(TWO_SHELVES), horizon=2,
                   properties=('R{"b_only"}max=? [ F "end" ]',))
    assert result.values['R{"b_only"}max=? [ F "end" ]'] == pytest.approx(6.0)


def test_probability_of_reaching_a_label(write_model):
    # P(a served within 4 s): go a (1), serve ends at 3 or 4: always. Within 3 s: 0.5.
    text = TWO_SHELVES + 'label "a_done" = level a >= 1;\n'
    path = write_model(text)
    prop = 'Pmax=? [ F "a_done" ]'
    assert check(path, horizon=4, properties=(prop,)).values[prop] == pytest.approx(1.0)
    assert check(path, horizon=3, properties=(prop,)).values[prop] == pytest.approx(0.5)
    assert check(path, horizon=3, properties=('Pmin=? [ F "a_done" ]',)).values[
        'Pmin=? [ F "a_done" ]'] == pytest.approx(0.0)


def test_single_service_one_action_per_visit(write_model):
    # S-ST-FN, H = 8, d drawn at τ=2 and kept. easy: 0→2 takes 2·10 s = 4 steps, ends at 6:
    # 10 + 4 = 14 (no second action at this visit). hard: 0→1 ends at 6 or 8: 10; 0→2 takes
    # 8 or 12 steps: too late. Value = .5·14 + .5·10 = 12.
    result = check(write_model(ONE_SHELF), horizon="40s", variant="S-ST-FN")
    assert result.values["max_reward"] == pytest.approx(12.0, abs=1e-12)
    # S-AD is the same model as S-ST (and says so).
    same = check(write_model(ONE_SHELF), horizon="40s", variant="S-AD-FN")
    assert same.compiled.variant.name == "S-ST-FN" and same.compiled.notes
    assert same.values["max_reward"] == result.values["max_reward"]
