"""The property language beyond `F target`: time bounds, until, globally, cumulative rewards,
thresholds and the built-in label "home" — hand-computed, exact, and against Storm on the
export."""
from __future__ import annotations

import math
from fractions import Fraction

import pytest

from uvcheck.api import check
from uvcheck.outputs import write_curve

# One shelf, 10 s or 20 s away (even odds), served in 10 s for reward 10; 30 s = 6 steps.
ONE_SHELF = """
model "one_shelf" { time_step = 5 s; horizon = 30 s; }
difficulty d { only }
service uv {
  level L1 reward 10;
  duration loglinear (1) { only: {10 s: 1}; }
}
map {
  node base; node shelf;
  start base;
  task shelf uv difficulty {only: 1};
  edge base -- shelf : {10 s: 0.5, 20 s: 0.5};
}
label "served" = level shelf >= 1;
"""

# (property, value worked out by hand)
HAND = [
    # The shelf is served at step 4 (arrival at 2) or 6 (arrival at 4), each with 1/2.
    ('Pmax=? [ F<=15s "served" ]', 0),
    ('Pmax=? [ F<=4 "served" ]', Fraction(1, 2)),  # the bound in steps
    ('Pmax=? [ F<=20s "served" ]', Fraction(1, 2)),
    ('Pmax=? [ F<=30s "served" ]', 1),
    # At steps 5..6: served at 6, or served at 4 and then a move that arrives at 6 (1/2):
    # the end state keeps no level, so stopping at 4 does not count.
    ('Pmax=? [ F[25s,30s] "served" ]', Fraction(3, 4)),
    ('Pmin=? [ G<=20s !"served" ]', Fraction(1, 2)),
    ('Pmax=? [ G<=15s !"served" ]', 1),
    ('Pmax=? [ G !"served" ]', 1),
    ('Pmin=? [ G !"served" ]', 0),
    ('Pmax=? [ level shelf = 0 U<=20s "served" ]', Fraction(1, 2)),
    ('Pmax=? [ at base U "served" ]', 0),  # at the shelf, not yet served: neither holds
    ('R{"reward"}max=? [ C<=20s ]', 5),
    ('R{"reward"}max=? [ C<=30s ]', 10),
    ('R{"reward"}max=? [ C<=3 ]', 0),
    # "home": the mission ended by stopping at the start node.
    ('Pmax=? [ F "home" ]', 1),
    ('Pmin=? [ F "home" ]', 0),
    ('Pmax=? [ F<=0 "home" ]', 1),
    ('Pmin=? [ G !"home" ]', 0),
    ('Rmin=? [ F "home" ]', 0),
    ('Rmax=? [ F "home" ]', math.inf),  # a policy that never stops at base misses it
    # Thresholds hold for every policy: decided by the minimum (>=) or the maximum (<=).
    ('P>=0.5 [ F<=20s "served" ]', 0),
    ('P<=0.5 [ F<=20s "served" ]', Fraction(1, 2)),
    ('R{"reward"}>=5 [ C<=20s ]', 0),
]


@pytest.mark.parametrize("prop, value", HAND, ids=[p for p, _ in HAND])
def test_hand_computed_values_float_and_exact(write_model, prop, value):
    result = check(write_model(ONE_SHELF), properties=(prop,), exact=True)
    assert result.values[prop] == pytest.approx(float(value), abs=1e-12)
    assert result.exact_values is not None
    assert result.exact_values[prop] == value


@pytest.mark.parametrize("prop, holds", [
    ('P>=0.5 [ F<=20s "served" ]', False),
    ('P<=0.5 [ F<=20s "served" ]', True),
    ('P<0.5 [ F<=20s "served" ]', False),
    ('R{"reward"}>=5 [ C<=20s ]', False),
    ('R{"reward"}<=10 [ F "end" ]', True),
])
def test_thresholds_are_verdicts_with_their_deciding_value(write_model, prop, holds):
    result = check(write_model(ONE_SHELF), properties=(prop,))
    assert result.verdicts == {prop: holds}


def test_a_cumulative_reward_is_the_optimum_of_the_shorter_horizon(models):
    """R[C<=T] on horizon H > T is Rmax[F "end"] at horizon T: past T nothing counts."""
    bounded = check(models / "uv_tiny.uvm", horizon="150s",
                    properties=('R{"reward"}max=? [ C<=90s ]',))
    shorter = check(models / "uv_tiny.uvm", horizon="90s", properties=('Rmax=? [ F "end" ]',))
    assert bounded.values['R{"reward"}max=? [ C<=90s ]'] == pytest.approx(
        shorter.values['Rmax=? [ F "end" ]'], rel=1e-12)


def test_a_model_s_own_home_label_keeps_its_meaning(write_model):
    """A declared `label "home" = at base;` is true at the start (Pmin 1); the built-in one
    needs the mission to end by a stop at base, which the robot can avoid (Pmin 0)."""
    prop = 'Pmin=? [ F "home" ]'
    declared = write_model(ONE_SHELF + 'label "home" = at base;\n', name="declared.uvm")
    assert check(declared, properties=(prop,)).values[prop] == 1.0
    assert check(write_model(ONE_SHELF), properties=(prop,)).values[prop] == 0.0


def test_home_adds_its_end_state_to_the_counts(write_model):
    path = write_model(ONE_SHELF)
    plain = check(path, properties=('Pmax=? [ F "served" ]',)).size
    home = check(path, properties=('Pmax=? [ F "home" ]',)).size
    assert plain is not None and home is not None
    assert (home.states, home.choices, home.transitions) == \
        (plain.states + 1, plain.choices + 1, plain.transitions + 1)


# ---- against Storm on the export ------------------------------------------------------------
TWO_SHELVES = """
model "two_shelves" { time_step = 5 s; }
include "service.uvm";
map {
  node base; node shelf1; node shelf6;
  start base;
  task shelf1 uv difficulty difficulty_shelf1;
  task shelf6 uv difficulty difficulty_shelf6;
  edge base -- shelf1 : {20 s: 0.8, 30 s: 0.2};
  edge shelf1 -- shelf6 : 40 s;
  edge shelf6 -> base : 50 s;
}
label "docked" = at base;
"""

STORM_PROPERTIES = (
    'Pmax=? [ F<=50s level shelf1 >= 1 ]',
    'Pmin=? [ F[60s,100s] level shelf1 >= 1 ]',
    'Pmax=? [ F[80s,100s] level shelf1 >= 2 ]',
    'Pmax=? [ F<=20 "end" ]',
    'Pmax=? [ level shelf1 < 2 U<=150s level shelf6 >= 1 ]',
    'Pmax=? [ level shelf6 = 0 U level shelf1 >= 3 ]',
    'Pmax=? [ G<=100s !(level shelf1 >= 2) ]',
    'Pmin=? [ G<=100s !(level shelf1 >= 2) ]',
    'Pmin=? [ G level shelf1 <= 1 | "end" ]',
    'R{"reward"}max=? [ C<=100s ]',
    'R{"reward"}min=? [ C<=2min ]',
    'Rmax=? [ F "home" ]',
    'Rmin=? [ F "home" ]',
    'Pmax=? [ F<=150s "home" ]',
    'Pmin=? [ G<=150s !"home" ]',
    'Pmax=? [ !"home" U<=150s level shelf6 >= 1 ]',
    'Pmax=? [ level shelf1 >= 1 | "docked" U "home" ]',
    'P>=0.5 [ F<=150s level shelf1 >= 1 ]',
    'R{"reward"}<=150 [ F "end" ]',
)
TOUR_PROPERTIES = (
    'Pmax=? [ F<=50s at shelf1 & difficulty = medium ]',
    'R{"reward"}max=? [ C<=100s ]',
    'Rmax=? [ F "home" ]',
    'Pmax=? [ "docked" U<=150s "home" ]',
    'Pmin=? [ G<=100s !"end" ]',
    'P<=0.5 [ F<=150s "home" ]',
)


def _storm(stormpy, tmp_path, model_text, props_text):
    path = tmp_path / "exported.prism"
    path.write_text(model_text)
    program = stormpy.parse_prism_program(str(path))
    parsed = stormpy.parse_properties(";".join(props_text.strip().splitlines()), program)
    model = stormpy.build_model(program, parsed)
    values = [_initial(stormpy.model_checking(model, f, only_initial_states=True),
                       model.initial_states[0]) for f in parsed]
    return values, (model.nr_states, model.nr_choices, model.nr_transitions)


def _initial(outcome, state):
    """A quantitative result's value, or a threshold's verdict, at the initial state."""
    if hasattr(outcome, "get_value"):
        return outcome.get_value(state)
    return bool(outcome[state])


@pytest.mark.storm
@pytest.mark.parametrize("variant, horizon, properties", [
    ("I-AD-FN", "3min", STORM_PROPERTIES),
    ("I-ST-FN", "150s", STORM_PROPERTIES),
    ("S-ND-FN", "3min", STORM_PROPERTIES),
    ("I-AD-TSP", "3min", TOUR_PROPERTIES),
    ("S-ST-TSP", "150s", TOUR_PROPERTIES),
])
def test_operators_agree_with_storm(models, write_model, tmp_path, variant, horizon,
                                    properties):
    stormpy = pytest.importorskip("stormpy")
    service = (models / "uv_tiny_service.uvm").read_text()
    write_model(service.replace('label "home" = at base;', ""), "service.uvm")
    result = check(write_model(TWO_SHELVES), horizon=horizon, variant=variant,
                   properties=properties)
    model_text, props_text = result.compiled.space.export_prism(result.compiled.horizon_steps,
                                                               result.properties)
    values, counts = _storm(stormpy, tmp_path, model_text, props_text)
    for prop, theirs in zip(result.properties, values):
        ours = result.values[prop.name]
        if prop.threshold is not None:
            assert result.verdicts[prop.name] is theirs, prop.text
        elif math.isinf(theirs):
            assert math.isinf(ours), prop.text
        else:
            assert ours == pytest.approx(theirs, rel=1e-6, abs=1e-9), prop.text
    size = result.size
    assert size is not None and (size.states, size.choices, size.transitions) == counts


# ---- value against the time bound: --curve ---------------------------------------------------
START_AT_TASK = """
model "start_task" { time_step = 5 s; }
difficulty loc { good, bad }
service uv {
  level D90 reward 100;
  level D99 reward 50;
  duration loglinear (1, 2) { good: {20 s: 0.6, 25 s: 0.4}; bad: {15 s: 0.3, 30 s: 0.7}; }
}
map {
  node dock; node a; start dock;
  task dock uv difficulty {good: 0.5, bad: 0.5};
  task a uv difficulty {good: 0.9, bad: 0.1};
  edge dock -- a : {10 s: 0.5, 15 s: 0.5};
}
"""
CURVE_PROPERTIES = ('Rmax=? [ F "end" ]', 'Pmax=? [ F level a >= 1 ]',
                    'Pmin=? [ G !(level a >= 2) ]', 'Pmax=? [ level a = 0 U level a >= 1 ]',
                    'Rmin=? [ F "home" ]')


@pytest.mark.parametrize("model, variant, properties", [
    ("uv_tiny.uvm", "I-AD-FN", ('Rmax=? [ F "end" ]', 'Pmax=? [ F all levels >= 1 ]')),
    ("uv_tiny.uvm", "S-ST-TSP", ('Rmax=? [ F "end" ]', 'Pmin=? [ G !"end" ]')),
    ("start_at_task", "I-AD-FN", CURVE_PROPERTIES),
])
def test_the_curve_of_one_sweep_is_the_value_at_each_horizon(models, write_model, tmp_path,
                                                             model, variant, properties):
    path = models / model if model.endswith(".uvm") else write_model(START_AT_TASK)
    table = tmp_path / "curve.csv"
    result = check(path, horizon="150s", variant=variant, properties=properties, curves=True)
    write_curve(table, result)
    lines = table.read_text().splitlines()
    assert len(lines) == 1 + result.horizon_steps + 1
    for horizon in (0, 13, 24):  # steps of 5 s
        alone = check(path, horizon=f"{5 * horizon}s" if horizon else "1s", variant=variant,
                      properties=properties)
        row = lines[1 + horizon].split(",")
        assert int(row[0]) == horizon
        for prop in properties:
            ours = result.curves[prop][horizon]
            assert ours == pytest.approx(alone.values[prop], rel=1e-12, abs=1e-12), \
                (prop, horizon)
    assert result.curves[properties[0]][-1] == result.values[properties[0]]


def test_the_curve_is_drawn_as_a_picture(models, tmp_path):
    picture = tmp_path / "curve.png"
    write_curve(picture, check(models / "uv_tiny.uvm", horizon="1min", curves=True))
    assert picture.read_bytes().startswith(b"\x89PNG")


START_DRAW_PROPERTIES = (
    'Pmax=? [ difficulty = bad U level a >= 1 ]',
    'Pmin=? [ G !(difficulty = bad) ]',
    'Pmax=? [ G<=30s difficulty = good | !at dock ]',
    'Pmax=? [ F<=30s !(difficulty = good) ]',
    'Pmin=? [ F at dock & !(difficulty = good) ]',
    'Pmax=? [ F[10s,30s] at dock & difficulty = bad ]',
    'Pmax=? [ difficulty = bad U<=40s level a >= 1 ]',
    'Pmax=? [ G<=30s !"home" ]',
    'R{"reward"}max=? [ C<=40s ]',
)


TOUR_START_DRAW_PROPERTIES = tuple(p for p in START_DRAW_PROPERTIES if "level" not in p)


@pytest.mark.storm
@pytest.mark.parametrize("variant, properties", [
    ("I-AD-FN", START_DRAW_PROPERTIES), ("S-ST-FN", START_DRAW_PROPERTIES),
    ("I-AD-TSP", TOUR_START_DRAW_PROPERTIES)])
def test_a_start_that_draws_its_difficulty_agrees_with_storm(write_model, tmp_path, variant,
                                                             properties):
    """The export draws the start's difficulty in an extra first state, which the mission
    model does not have: every path formula passes over it (`prism_text.path`)."""
    stormpy = pytest.importorskip("stormpy")
    result = check(write_model(START_AT_TASK), horizon="2min", variant=variant,
                   properties=properties)
    model_text, props_text = result.compiled.space.export_prism(result.compiled.horizon_steps,
                                                               result.properties)
    values, counts = _storm(stormpy, tmp_path, model_text, props_text)
    for prop, theirs in zip(result.properties, values):
        assert result.values[prop.name] == pytest.approx(theirs, rel=1e-6, abs=1e-9), prop.text
    size = result.size
    assert size is not None and (size.states, size.choices, size.transitions) == counts
