"""Every navigation family keeps its contract, in the manner of scikit-learn's
`check_estimator`: each check runs on every family × supported variant × layout it offers,
over small shipped models at short horizons.

What a family promises the rest of the program (`compiler/spaces/families.py`, the
`StateSpace` protocol of `compiler/spaces/base.py`): its configurations round-trip through
`configs_of` and through the policy-file columns; every choice of its MDP is filed under one
of its actions, at a configuration where that action makes sense; its memory estimate is a
positive finite number; its layouts are what it says; its PRISM export parses in Storm, and
Storm's values and counts on the export are ours.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import pytest

from uvcheck.api import load
from uvcheck.compiler import model as m
from uvcheck.compiler.build import CompiledModel, build
from uvcheck.compiler.checker import check_property
from uvcheck.compiler.labels import with_home_end
from uvcheck.compiler.parser import parse_property
from uvcheck.compiler.spaces import FAMILIES, ChoiceKind, NavigationFamily, family_of
from uvcheck.compiler.variants import SUPPORTED, Variant
from uvcheck.engine.csr import as_scipy
from uvcheck.engine.reachability import model_size
from uvcheck.engine.sweep import solve

from .conftest import MODELS

# short horizons keep the suite fast; the second model has more edges (a fully connected map)
SMALL_MODELS = (("uv_tiny.uvm", "1min"), ("uv_tiny_fc.uvm", "1min"))
VARIANTS = sorted(SUPPORTED)  # every planning model the compiler builds (S-AD is S-ST)
# A fixed memory budget, not the default share of the memory available at the moment: the
# guard's estimate (an upper side, 0.6 GB for S-ST-FN) must not fail a build on a busy machine.
BUDGET = 4 * 10**9


@dataclass(frozen=True)
class Case:
    """One family, variant, layout and model: the unit every check runs on."""

    family: NavigationFamily
    variant: str
    layout: str
    model: str
    horizon: str

    @property
    def id(self) -> str:
        return (f"{self.family.name.replace(' ', '_')}-{self.variant}-{self.layout}-"
                f"{self.model.removesuffix('.uvm')}-{self.horizon}")


CASES = [Case(family, variant, layout, model, horizon)
         for family in FAMILIES.values()
         for variant in VARIANTS if Variant.parse(variant).navigation is family.mode
         for layout in family.layouts
         for model, horizon in SMALL_MODELS]


@functools.cache
def mission(model: str) -> m.Mission:
    return load(MODELS / model)


@functools.cache
def compiled(case: Case) -> CompiledModel:
    """The case's model, built once for every check (building is most of the time)."""
    mission_ = mission(case.model)
    steps = mission_.horizon_steps(float(case.horizon.removesuffix("min")) * 60)
    return build(mission_, steps, Variant.parse(case.variant), BUDGET, layout=case.layout)


def each_case(check):
    return pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])(check)


def test_every_family_has_cases_on_every_layout():
    assert {(c.family.name, c.layout) for c in CASES} == {
        (f.name, layout) for f in FAMILIES.values() for layout in f.layouts}
    assert {c.variant for c in CASES} == set(VARIANTS)


# ---- the family as the rest of the program asks it --------------------------------------------
@each_case
def test_the_family_is_the_variants_and_builds_the_layout_asked(case):
    model = compiled(case)
    assert family_of(model.variant) is case.family
    assert model.layout == case.layout
    assert case.family.explores(case.layout) == (case.layout != "dense")
    dense = case.family.space(mission(case.model), model.variant)
    assert dense.layout == "dense" and dense.variant == model.variant


@each_case
def test_the_memory_estimate_is_positive_and_finite(case):
    model = compiled(case)
    need = case.family.estimate_bytes(mission(case.model), model.variant, model.horizon_steps)
    assert isinstance(need, int) and 0 < need < math.inf


@each_case
def test_the_state_keeps_every_level_as_the_family_says(case):
    model = compiled(case)
    factors = model.space.factors()
    for location in range(len(model.mission.tasks)):
        levels = model.space.location_levels(factors, location)
        assert (levels is not None) == case.family.keeps_every_level
        if levels is not None:
            assert len(levels) == model.space.n_configs


# ---- configurations ---------------------------------------------------------------------------
def _state(factors: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The configurations as states, the way controllers describe them (no difficulty
    observed: 0)."""
    return {**factors, "difficulty": np.maximum(factors["difficulty"], 0)}


@each_case
def test_configurations_round_trip_through_configs_of(case):
    space = compiled(case).space
    factors = space.factors()
    assert all(len(column) == space.n_configs for column in factors.values())
    assert {"node", "difficulty"} <= set(factors)
    assert np.array_equal(space.configs_of(_state(factors)), np.arange(space.n_configs))


@each_case
def test_with_difficulty_changes_the_difficulty_only(case):
    space = compiled(case).space
    factors = space.factors()
    for difficulty in range(len(space.mission.difficulty_names)):
        other = space.with_difficulty(factors, difficulty)
        found = other >= 0
        assert (other < space.n_configs).all()
        observed = factors["difficulty"] >= 0
        # a configuration observing a difficulty has a twin for each one it can observe
        assert found[observed & (factors["difficulty"] == difficulty)].all()
        assert np.array_equal(other[observed & (factors["difficulty"] == difficulty)],
                              np.flatnonzero(observed & (factors["difficulty"] == difficulty)))
        for name, column in factors.items():
            if name != "difficulty":
                assert np.array_equal(column[other[found]], column[found]), name
        assert (factors["difficulty"][other[found & observed]] == difficulty).all()


@each_case
def test_configurations_round_trip_through_the_policy_columns(case):
    space = compiled(case).space
    factors = space.factors()
    configs = np.arange(space.n_configs)
    columns = space.policy_columns()
    values = space.policy_values(factors, configs)
    assert len(values) == len(columns) and len(set(columns)) == len(columns)
    assert all(len(v) == space.n_configs for v in values)
    table = dict(zip(columns, values))

    def column(name, row):
        value = table[name][row]
        return "" if value is None else value

    found, valid = space.configs_from_policy(column, configs.tolist())
    assert valid.all()
    assert np.array_equal(found, configs)


# ---- the built MDP ----------------------------------------------------------------------------
@each_case
def test_every_choice_has_an_action_that_makes_sense_where_it_is(case):
    model = compiled(case)
    mdp, actions = model.mdp, model.actions
    factors = model.space.factors()
    assert mdp.n_configs == model.space.n_configs
    assert mdp.action_names == actions.names and len(set(actions.names)) == len(actions)
    assert len(mdp.choice_actions) == mdp.n_choices
    assert ((mdp.choice_actions >= 0) & (mdp.choice_actions < len(actions))).all()
    assert (np.diff(mdp.choice_starts) >= 1).all(), "a configuration without a choice"
    action = mdp.choice_actions
    node = factors["node"][mdp.choice_config()]
    kind = actions.kind[action]
    # every configuration may stop
    stops = np.zeros(mdp.n_configs, bool)
    stops[mdp.choice_config()[kind == ChoiceKind.STOP]] = True
    assert stops.all()
    serve, move = kind == ChoiceKind.SERVE, kind == ChoiceKind.MOVE
    task_nodes = np.array([t.node for t in model.mission.tasks] or [-1])
    assert np.array_equal(task_nodes[actions.task[action[serve]]], node[serve])
    edge_sources = np.array([e.source for e in model.mission.edges] or [-1])
    assert np.array_equal(edge_sources[actions.edge[action[move]]], node[move])
    if "stop" in factors:  # a tour's leg leaves from its own stop
        nexts = kind == ChoiceKind.NEXT
        leg = actions.leg[action[nexts]]
        stop = factors["stop"][mdp.choice_config()[nexts]]
        assert np.array_equal(np.where(leg < 0, len(model.space.tour.stops) - 1, leg), stop)


@each_case
def test_every_choice_and_draw_is_a_distribution(case):
    mdp = compiled(case).mdp
    for matrix in (mdp.outcomes, mdp.chance):
        rows = np.asarray(as_scipy(matrix).sum(axis=1)).ravel()
        assert np.allclose(rows, 1.0, rtol=0, atol=1e-12)


# ---- the PRISM export -------------------------------------------------------------------------
def _properties(model: CompiledModel) -> tuple[m.Property, ...]:
    """Properties every family answers: rewards, a timed label, a difficulty, "home"."""
    texts = {"max_reward": 'R{"reward"}max=? [ F "end" ]',
             "late": "Pmax=? [ F at shelf3 & time >= 30 s ]",
             "hard": "Pmin=? [ F difficulty >= medium & at shelf1 ]",
             "home": 'Pmax=? [ F "home" ]'}
    props = (check_property(model.mission, parse_property(text, name), name)
             for name, text in texts.items())
    return tuple(p for p in props if isinstance(p, m.Property))


@pytest.mark.storm
@each_case
def test_the_prism_export_parses_in_storm(case, tmp_path):
    stormpy = pytest.importorskip("stormpy")
    model = compiled(case)
    model_text, props_text = model.space.export_prism(model.horizon_steps, _properties(model))
    path = tmp_path / "exported.prism"
    path.write_text(model_text)
    program = stormpy.parse_prism_program(str(path))
    parsed = stormpy.parse_properties(";".join(props_text.strip().splitlines()), program)
    assert len(parsed) == len(_properties(model))


# one small case per family, Storm against us (the full cross-check: test_storm_crosscheck.py)
STORM_CASES = [next(c for c in CASES if c.family is family and c.model == "uv_tiny.uvm"
                    and c.layout == family.layouts[0]) for family in FAMILIES.values()]


@pytest.mark.storm
@pytest.mark.parametrize("case", STORM_CASES, ids=[c.id for c in STORM_CASES])
def test_storm_gives_our_values_and_counts_on_the_export(case, storm_solve):
    model = compiled(case)
    props = _properties(model)
    model_text, props_text = model.space.export_prism(model.horizon_steps, props)
    theirs, counts = storm_solve(model_text, props_text, [p.name for p in props])
    for prop in props:
        ours = solve(model.mdp, model.query(prop)).initial_value
        assert ours == pytest.approx(theirs[prop.name], rel=1e-6, abs=1e-9), prop.name
    assert solve(model.mdp, model.query(props[0])).initial_value > 0
    size = with_home_end(model_size(model.mdp), props)
    assert (size.states, size.choices, size.transitions) == counts
