"""The TSP planning models: against Storm, against FN, and by hand."""
from __future__ import annotations

import math

import pytest

from uvcheck.api import check, load, resolve_properties
from uvcheck.compiler import model as m
from uvcheck.compiler.build import CompiledModel, build
from uvcheck.compiler.checker import check_property
from uvcheck.compiler.errors import ModelError
from uvcheck.compiler.labels import with_home_end
from uvcheck.compiler.parser import parse_property
from uvcheck.compiler.spaces.fixed_tour import FixedTourSpace
from uvcheck.compiler.variants import Variant
from uvcheck.engine.reachability import model_size
from uvcheck.engine.sweep import solve

TSP_VARIANTS = ["I-AD-TSP", "I-ST-TSP", "I-ND-TSP", "S-ST-TSP", "S-ND-TSP"]
RELATIVE = 1e-6


def compile_tsp(mission: m.Mission, variant: str, horizon_seconds: float) -> CompiledModel:
    return build(mission, mission.horizon_steps(horizon_seconds), Variant.parse(variant))


def our_values(compiled: CompiledModel, props) -> dict[str, float]:
    return {p.name: solve(compiled.mdp, compiled.query(p)).initial_value for p in props}


def tsp_properties(mission: m.Mission, **extra: str) -> tuple[m.Property, ...]:
    """The model's properties that a TSP state can answer, plus `extra` ones (name=text)."""
    props = [p for p in resolve_properties(mission) if p.name != "p_all_treated"]
    props += [check_property(mission, parse_property(text, name), name)
              for name, text in extra.items()]
    return tuple(props)


def storm_check(compiled: CompiledModel, props, storm_solve):
    """Our values and counts must equal Storm's on the exported PRISM model."""
    model_text, props_text = compiled.space.export_prism(compiled.horizon_steps, props)
    theirs, counts = storm_solve(model_text, props_text, [p.name for p in props])
    ours = our_values(compiled, props)
    for name, value in ours.items():
        if math.isinf(theirs[name]):
            assert math.isinf(value), name
        else:
            assert value == pytest.approx(theirs[name], rel=RELATIVE, abs=1e-9), name
    size = with_home_end(model_size(compiled.mdp), props)
    assert (size.states, size.choices, size.transitions) == counts
    return ours


@pytest.mark.storm
@pytest.mark.parametrize("variant", TSP_VARIANTS)
@pytest.mark.parametrize("horizon", [120.0, 240.0])
@pytest.mark.parametrize("model", ["uv_tiny.uvm", "uv_tiny_fc.uvm"])
def test_shipped_models_agree_with_storm(models, model, horizon, variant, storm_solve):
    mission = load(models / model)
    props = tsp_properties(mission, late='Pmax=? [ F at shelf3 & time >= 1 min ]',
                           hard='Pmax=? [ F difficulty >= medium & at shelf2 ]',
                           home='Rmin=? [ F "home" ]')
    values = storm_check(compile_tsp(mission, variant, horizon), props, storm_solve)
    assert values["max_reward"] > 0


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
  node dock at (0, 0); node a at (1, 0); node hall at (1.5, 0); node b at (2, 0);
  start dock;
  task dock uv difficulty {good: 0.5, bad: 0.5};
  task a uv difficulty {good: 0.9, bad: 0.1};
  task b uv difficulty {good: 0.2, bad: 0.8};
  edge dock -- a : {10 s: 0.5, 15 s: 0.5};
  edge a -> hall : {5 s: 0.5, 10 s: 0.5};
  edge hall -> b : 10 s;
  edge b -> dock : 20 s;
}
label "late_at_b" = at b & time >= 1 min;
label "bad_here" = difficulty = bad & !at dock;
label "at_hall" = at hall;
property "r" = Rmax=? [ F "end" ];
property "rmin" = Rmin=? [ F "end" ];
property "p_late" = Pmax=? [ F "late_at_b" | "bad_here" ];
property "p_hall" = Pmax=? [ F "at_hall" ];
property "r_to_late" = Rmin=? [ F "late_at_b" ];
"""


@pytest.mark.storm
@pytest.mark.parametrize("variant", TSP_VARIANTS)
def test_start_at_task_and_directed_legs_agree_with_storm(write_model, variant, storm_solve):
    mission = load(write_model(START_AT_TASK))
    compiled = compile_tsp(mission, variant, 100.0)
    layout = FixedTourSpace.of(mission, compiled.variant)
    assert [mission.nodes[s].name for s in layout.tour.stops] == ["dock", "a", "b"]
    assert layout.tour.legs[1].path == tuple(mission.node_index(x) for x in ("a", "hall", "b"))
    values = storm_check(compiled, tsp_properties(mission), storm_solve)
    assert values["r"] > 0 and values["rmin"] == 0
    assert values["p_hall"] == 0  # the robot passes the hall inside a leg, never stops there


@pytest.mark.parametrize("model", ["uv_tiny.uvm", "uv_tiny_fc.uvm"])
@pytest.mark.parametrize("kind", ["I-AD", "I-ST", "I-ND", "S-ST", "S-ND"])
def test_free_navigation_is_at_least_the_tour(models, model, kind):
    # FN may follow the tour, so its optimum cannot be lower
    mission = load(models / model)
    fn = check(models / model, horizon="3min", variant=f"{kind}-FN", count_states=False)
    tsp = compile_tsp(mission, f"{kind}-TSP", 180.0)
    ours = our_values(tsp, tsp_properties(mission))
    assert ours["max_reward"] <= fn.values["max_reward"] + 1e-9
    assert ours["shelves_treated"] <= fn.values["shelves_treated"] + 1e-9
    assert ours["max_reward"] > 0.9 * fn.values["max_reward"]


@pytest.mark.parametrize("variant", TSP_VARIANTS)
def test_long_horizon_reaches_every_reward(models, variant):
    mission = load(models / "uv_tiny.uvm")
    values = our_values(compile_tsp(mission, variant, 3 * 3600.0), tsp_properties(mission))
    assert values["max_reward"] == pytest.approx(6 * (100 + 50 + 25), abs=1e-9)
    assert values["shelves_treated"] == pytest.approx(6, abs=1e-12)


@pytest.mark.parametrize("variant", TSP_VARIANTS)
@pytest.mark.parametrize("horizon", [15.0, 20.0])
def test_horizon_shorter_than_first_leg_and_service_gives_zero(models, variant, horizon):
    # base → shelf1 takes 20 s (4 steps) or 30 s; the shortest service is 30 s
    mission = load(models / "uv_tiny.uvm")
    values = our_values(compile_tsp(mission, variant, horizon), tsp_properties(mission))
    assert values["max_reward"] == 0


TWO_STOPS = """
model "two_stops" { time_step = 1 s; }
difficulty d { easy, hard }
service small { level done reward 12; duration 0 -> 1 { easy: 2 s; hard: 4 s; } }
service big   { level done reward 20; duration 0 -> 1 { easy: 2 s; hard: 4 s; } }
map {
  node base; node a; node b;
  start base;
  task a small difficulty {easy: 0.5, hard: 0.5};
  task b big   difficulty {easy: 0.5, hard: 0.5};
  edge base -- a : 1 s;
  edge a -- b : {1 s: 0.5, 3 s: 0.5};
  edge base -- b : 10 s;
}
"""


@pytest.mark.parametrize("variant, expected", [("I-AD-TSP", 16.0), ("I-ST-TSP", 16.0),
                                               ("I-ND-TSP", 15.0), ("S-ST-TSP", 16.0),
                                               ("S-ND-TSP", 15.0)])
def test_two_stops_by_hand(write_model, variant, expected):
    # H = 6. Tour base → a → b (1 + 2 expected seconds; base → b alone takes 10).
    # At b: arriving at τ=2 both difficulties finish by 6 (20); at τ=4 only easy (.5·20 = 10);
    # at τ=6 nothing. Arrival at a is τ=1.
    # Skipping a: b at τ=2 (p .5) or 4 (p .5): .5·20 + .5·10 = 15.
    # Serving a when easy: done at 3 (+12), then b at 4 or 6: .5·10 = 5 → 17 > 15.
    # Serving a when hard: done at 5 (+12), b at 6 or 8: 0 → 12 < 15, so skip.
    # Observed difficulty (AD = ST with one level): .5·17 + .5·15 = 16.
    # ND: serving a takes 2 or 4 (p .5 each): 12 + .5·5 + .5·0 = 14.5 < 15 → 15.
    # With one level, single service is the same as incremental.
    mission = load(write_model(TWO_STOPS))
    compiled = compile_tsp(mission, variant, 6.0)
    assert compiled.horizon_steps == 6
    assert [mission.nodes[s].name for s in
            FixedTourSpace.of(mission, compiled.variant).tour.stops] == ["base", "a", "b"]
    values = our_values(compiled, resolve_properties(mission))
    assert values["max_reward"] == pytest.approx(expected, abs=1e-12)


def test_actions_and_factors(models):
    mission = load(models / "uv_tiny.uvm")
    compiled = compile_tsp(mission, "I-AD-TSP", 60.0)
    mdp = compiled.mdp
    names = set(mdp.action_names)
    assert {"stop", "serve shelf1 0->1", "serve shelf4 2->3", "next base->shelf1",
            "next shelf3->shelf6", "next shelf4->end"} <= names
    # base (no task) + 6 shelves × 4 levels × 3 difficulties; AD: 6 × 4 chance nodes
    assert mdp.n_configs == 1 + 6 * 4 * 3 and mdp.n_chance == 6 * 4
    factors = mdp.factors
    assert factors["node"][0] == mission.start and factors["difficulty"][0] == -1
    assert set(factors["level"].tolist()) == {0, 1, 2, 3}
    assert set(factors["stop"].tolist()) == set(range(7))
    st = compile_tsp(mission, "I-ST-TSP", 60.0).mdp
    nd = compile_tsp(mission, "I-ND-TSP", 60.0).mdp
    assert st.n_chance == 6 and nd.n_chance == 0 and nd.n_configs == 1 + 6 * 4


def test_labels_over_levels_are_refused_and_left_out_of_the_export(models):
    """A TSP state cannot answer a property over all levels: solving it is an error, the
    export writes the others and lists it in a comment."""
    mission = load(models / "uv_tiny.uvm")
    compiled = compile_tsp(mission, "I-AD-TSP", 60.0)
    every = resolve_properties(mission)
    with pytest.raises(ModelError, match="does not keep the level of every location"):
        compiled.query(next(p for p in every if p.name == "p_all_treated"))
    only_reward = next(p for p in every if p.name == "max_reward")
    model_text, _ = compiled.space.export_prism(compiled.horizon_steps, (only_reward,))
    assert 'label "home"' not in model_text  # the built-in label, exported only when asked
    model_text, props_text = compiled.space.export_prism(compiled.horizon_steps, every)
    assert '// label "all_treated" is over levels' in model_text
    assert ('// property "p_all_treated" is not exported: it is over the levels of all '
            "locations, which a TSP state does not keep") in model_text.splitlines()
    assert [line.split('"')[1] for line in props_text.splitlines()] == ["max_reward",
                                                                      "shelves_treated"]


@pytest.mark.storm
def test_an_export_without_the_properties_over_levels_agrees_with_storm(models, storm_solve):
    mission = load(models / "uv_tiny.uvm")
    compiled = compile_tsp(mission, "I-AD-TSP", 120.0)
    answerable = tsp_properties(mission)
    model_text, props_text = compiled.space.export_prism(compiled.horizon_steps,
                                                         resolve_properties(mission))
    theirs, counts = storm_solve(model_text, props_text, [p.name for p in answerable])
    for name, value in our_values(compiled, answerable).items():
        assert value == pytest.approx(theirs[name], rel=RELATIVE, abs=1e-9), name
    size = model_size(compiled.mdp)
    assert (size.states, size.choices, size.transitions) == counts


def test_single_service_serves_once_per_stop(models):
    mission = load(models / "uv_tiny.uvm")
    mdp = compile_tsp(mission, "S-ST-TSP", 60.0).mdp
    names = set(mdp.action_names)
    assert {"serve shelf1 0->1", "serve shelf1 0->2", "serve shelf1 0->3"} <= names
    assert not any(name.startswith("serve") and not name.split()[-1].startswith("0->")
                   for name in names)
    # S-AD has no step after which to re-draw: it builds the S-ST model
    same = compile_tsp(mission, "S-AD-TSP", 60.0).mdp
    assert (same.n_configs, same.n_chance, same.n_choices) == \
        (mdp.n_configs, mdp.n_chance, mdp.n_choices)
