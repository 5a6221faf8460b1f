"""Our values and state counts against Storm on the same MDP exported to the PRISM language."""
from __future__ import annotations

import math

import pytest

from uvcheck.api import check

pytestmark = pytest.mark.storm

RELATIVE = 1e-6


def assert_agrees(result, storm_solve):
    """Our values and counts equal Storm's on the exported model; returns Storm's values."""
    model_text, props_text = result.compiled.space.export_prism(result.compiled.horizon_steps,
                                                               result.properties)
    values, counts = storm_solve(model_text, props_text, [p.name for p in result.properties])
    for name, ours in result.values.items():
        theirs = values[name]
        if math.isinf(theirs):
            assert math.isinf(ours), name
        else:
            assert ours == pytest.approx(theirs, rel=RELATIVE, abs=1e-9), name
    size = result.size
    assert (size.states, size.choices, size.transitions) == counts
    return values


@pytest.mark.parametrize("model, horizon", [
    ("uv_tiny.uvm", "1min"),
    ("uv_tiny.uvm", "150s"),
    ("uv_tiny_fc.uvm", "90s"),
    ("uv_tiny_fc.uvm", "2min"),
])
def test_shipped_models_agree_with_storm(models, model, horizon, storm_solve):
    result = check(models / model, horizon=horizon)
    values = assert_agrees(result, storm_solve)
    assert values["max_reward"] > 0


FREE_NAVIGATION = ["I-AD-FN", "I-ST-FN", "I-ND-FN", "S-ST-FN", "S-ND-FN"]


@pytest.mark.parametrize("variant", FREE_NAVIGATION)
@pytest.mark.parametrize("horizon", ["80s", "2min"])
@pytest.mark.parametrize("model", ["uv_tiny.uvm", "uv_tiny_fc.uvm"])
def test_variants_agree_with_storm(models, model, horizon, variant, storm_solve):
    result = check(models / model, horizon=horizon, variant=variant)
    assert_agrees(result, storm_solve)


TWO_SHELVES = """
model "two_shelves" { time_step = 5 s; }
include "uv_tiny_service.uvm";
map {
  node base; node shelf1; node shelf2; node shelf3; node shelf4; node shelf5; node shelf6;
  start base;
  task shelf1 uv difficulty difficulty_shelf1;
  task shelf6 uv difficulty difficulty_shelf6;
  edge base -- shelf1 : {20 s: 0.8, 30 s: 0.2};
  edge shelf1 -- shelf6 : 40 s;
}
"""


@pytest.mark.parametrize("variant", FREE_NAVIGATION)
def test_long_enough_horizon_earns_every_reward_and_too_short_earns_nothing(
        models, write_model, variant):
    write_model((models / "uv_tiny_service.uvm").read_text(), "uv_tiny_service.uvm")
    path = write_model(TWO_SHELVES)
    prop = ('Rmax=? [ F "end" ]',)
    # Two shelves at 100 + 50 + 25 each; an hour is far more than 2·(4·65 s) + travel.
    assert check(path, horizon="1h", variant=variant, properties=prop).values[prop[0]] == \
        pytest.approx(350.0, rel=1e-12)
    # The first leg takes at least 20 s and the shortest service 30 s: nothing fits in 45 s.
    assert check(path, horizon="45s", variant=variant, properties=prop).values[prop[0]] == 0.0


START_AT_TASK = """
model "start_task" { time_step = 5 s; }
difficulty loc { good, bad }
service uv {
  level D90 reward 100;
  level D99 reward 50;
  duration loglinear (1, 2) {
    good: {20 s: 0.6, 25 s: 0.4};
    bad:  {15 s: 0.3, 30 s: 0.4, 45 s: 0.3};
  }
}
map {
  node dock at (0, 0); node a at (1, 0); node b at (2, 0);
  start dock;
  task dock uv difficulty {good: 0.5, bad: 0.5};
  task a uv difficulty {good: 0.9, bad: 0.1};
  task b uv difficulty {good: 0.2, bad: 0.8};
  edge dock -- a : {10 s: 0.5, 15 s: 0.5};
  edge a -> b : 10 s;
  edge b -> dock : 20 s;
}
label "a_full" = level a >= D99;
label "late_at_b" = at b & time >= 1 min;
label "bad_here" = difficulty = bad & !at dock;
property "r" = Rmax=? [ F "end" ];
property "rmin" = Rmin=? [ F "end" ];
property "p_a_full" = Pmax=? [ F "a_full" ];
property "p_a_full_min" = Pmin=? [ F "a_full" ];
property "p_late" = Pmax=? [ F "late_at_b" | "bad_here" ];
property "r_to_a_full" = Rmin=? [ F "a_full" ];
"""


@pytest.mark.parametrize("horizon", ["1min", "2min"])
def test_start_at_task_labels_and_all_query_kinds_agree_with_storm(write_model, storm_solve,
                                                                   horizon):
    result = check(write_model(START_AT_TASK), horizon=horizon)
    values = assert_agrees(result, storm_solve)
    assert values["rmin"] == 0  # stopping at once earns nothing
    # As in PRISM: Rmin to a target is infinite exactly where no policy reaches it surely.
    assert math.isinf(values["r_to_a_full"]) == (values["p_a_full"] < 1)
