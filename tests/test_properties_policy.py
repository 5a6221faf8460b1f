"""Policies of every query kind, the randomised policy of a constrained query, their files,
and `simulate` executing them: the simulated frequency of "home" against its exact value."""
from __future__ import annotations

import json

import pytest

from uvcheck.api import check, optimal_policy, simulate
from uvcheck.execution.policies import MixedPolicy
from uvcheck.execution.policy_file import load_policy
from uvcheck.outputs import write_policy

from .test_properties import ONE_SHELF, TWO_SHELVES

CONSTRAINED = 'multi(R{"reward"}max=? [ F "end" ], P>=0.95 [ F "home" ])'


@pytest.fixture
def two_shelves(models, write_model):
    service = (models / "uv_tiny_service.uvm").read_text()
    write_model(service.replace('label "home" = at base;', ""), "service.uvm")
    return write_model(TWO_SHELVES)


@pytest.mark.parametrize("prop", [
    'Pmax=? [ F<=150s level shelf1 >= 2 ]',
    'Pmin=? [ G<=100s !(level shelf1 >= 2) ]',
    'Pmax=? [ level shelf1 < 2 U<=150s level shelf6 >= 1 ]',
    'R{"reward"}max=? [ C<=100s ]',
    'P>=0.5 [ F<=150s level shelf1 >= 1 ]',
    'Rmin=? [ F "home" ]',
])
def test_the_policy_of_each_query_kind_attains_its_value(two_shelves, tmp_path, prop):
    """Written, read back and evaluated exactly on its own model: the property's value."""
    out = tmp_path / "p.csv"
    result = optimal_policy(two_shelves, horizon="3min", prop=prop)
    write_policy(out, result.policy)
    checked = check(two_shelves, horizon="3min", properties=(prop,))
    assert result.policy.value == pytest.approx(checked.values[prop], abs=1e-12)
    assert load_policy(out).meta["property"] == prop
    bound = load_policy(out).bind(result.mission)
    compiled = bound.compiled
    from uvcheck.engine.sweep import evaluate
    query = compiled.query(checked.properties[0])
    again = evaluate(compiled.mdp, query, bound.table.choice_at).initial_value
    assert again == pytest.approx(checked.values[prop], abs=1e-9)


@pytest.mark.parametrize("suffix", [".csv", ".json"])
def test_a_constrained_query_s_randomised_policy_runs_in_simulate(two_shelves, tmp_path,
                                                                  suffix):
    out = tmp_path / f"mixed{suffix}"
    result = optimal_policy(two_shelves, horizon="3min", prop=CONSTRAINED)
    write_policy(out, result.policy)
    policy = result.policy
    assert isinstance(policy, MixedPolicy) and 0 < policy.weights[0] < 1
    optimum = check(two_shelves, horizon="3min", properties=(CONSTRAINED,))
    assert policy.value == pytest.approx(optimum.values[CONSTRAINED], rel=1e-12)
    loaded = load_policy(out).bind(result.mission)
    assert isinstance(loaded, MixedPolicy)
    assert loaded.weights == pytest.approx(policy.weights, rel=1e-12)
    report = simulate(two_shelves, policy_file=out, runs=20000, seed=3, home=True)
    home = report.home
    assert home is not None
    # The mixture meets the constraint exactly, and its reward is the constrained optimum.
    assert home["exact"] == pytest.approx(0.95, abs=1e-9)
    assert report.exact == pytest.approx(optimum.values[CONSTRAINED], rel=1e-9)
    assert abs(home["frequency"] - home["exact"]) <= 4 * home["standard_error"]
    assert abs(report.summary["mean"] - report.exact) <= 4 * report.summary["sem"]
    assert "mixture of two I-AD-FN policies" in report.controller


def test_home_frequency_of_a_deterministic_policy_matches_its_exact_value(two_shelves,
                                                                         tmp_path):
    out = tmp_path / "p.json"
    write_policy(out, optimal_policy(two_shelves, horizon="3min",
                                     prop='Pmax=? [ F<=150s level shelf1 >= 2 ]').policy)
    report = simulate(two_shelves, policy_file=out, runs=4000, seed=5, home=True)
    home = report.home
    assert home is not None and 0 < home["exact"] < 1
    assert abs(home["frequency"] - home["exact"]) <= 4 * home["standard_error"]
    assert json.loads(json.dumps(report.as_dict()))["home"]["exact"] == home["exact"]


def test_without_home_the_report_is_as_before(write_model):
    report = simulate(write_model(ONE_SHELF), runs=50, seed=1)
    assert report.home is None and "home" not in report.as_dict()


def test_a_hand_computed_mixture(write_model, tmp_path):
    """ONE_SHELF (see test_properties): reward 20/3 with home 1/2, mixing 'serve, then try
    to get back' (10, 1/4) with weight 2/3 and 'stop at once' (0, 1)."""
    out = tmp_path / "m.csv"
    prop = 'multi(R{"reward"}max=? [ F "end" ], P>=0.5 [ F "home" ])'
    policy = optimal_policy(write_model(ONE_SHELF), prop=prop).policy
    assert write_policy(out, policy) > 0
    assert isinstance(policy, MixedPolicy)
    assert policy.weights == pytest.approx((2 / 3, 1 / 3))
    assert [p.value for p in policy.policies] == pytest.approx((10.0, 0.0))


def test_policy_json_names_the_property_and_the_mixture(two_shelves, tmp_path):
    from click.testing import CliRunner

    from uvcheck.cli import main
    run = CliRunner().invoke(main, ["policy", str(two_shelves), "-T", "3min", "-p", CONSTRAINED,
                                    "--out", str(tmp_path / "m.csv"), "--json"],
                             catch_exceptions=False)
    data = json.loads(run.stdout)  # stderr names the file written
    assert data["property"] == CONSTRAINED
    assert sum(data["mixture"]) == pytest.approx(1.0)
    assert len(data["component_values"]) == 2
