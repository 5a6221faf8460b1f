"""Policies: the table of the fallback rule, controllers with memory on a hand-built MDP,
policy files (rows enumerated by hand, round trips), the `uvcheck policy` command."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from uvcheck.api import load
from uvcheck.cli import main
from uvcheck.compiler.variants import Variant
from uvcheck.engine import policy as pol
from uvcheck.engine.timed import assemble
from uvcheck.errors import PolicyFileError
from uvcheck.execution.controllers import TranslatedPolicy
from uvcheck.execution.evaluate import Executor, exact_value
from uvcheck.execution.policies import optimal_policy
from uvcheck.execution.policy_file import load_policy, policy_rows
from uvcheck.execution.simulator import simulate
from uvcheck.execution.world import WorldModel
from uvcheck.outputs import write_policy


def worker(horizon: int):
    """The worker MDP of test_engine: one configuration, choices stop; work (1 step,
    reward 1); sprint (3 steps, reward 3.5, with p .8, else 5 steps)."""
    import scipy.sparse as sp
    return assemble(horizon, 1, 0, np.zeros(4, dtype=np.int64), np.array([0, 1, 2, 2]),
                    np.array([0, 1, 3, 5]), np.array([1, 0, 0, 0]),
                    np.array([1.0, 1.0, 0.8, 0.2]), np.array([0, 1, 2, 2]),
                    ("stop", "work", "sprint"), {"r": np.array([0.0, 1.0, 3.5, 3.5])},
                    sp.csr_matrix((0, 1)), 0, {"node": np.zeros(1, np.int32)})

ONE_SHELF = (Path(__file__).parent / "data" / "one_shelf.uvm").read_text()  # hand-computed


def test_fallback_table_earlier_then_later_then_stop():
    # The worker MDP of test_engine (one configuration: stop, work, sprint), H = 7, with
    # entries only at τ = 2 (sprint) and τ = 5 (work).
    mdp = worker(7)
    table = pol.from_entries(mdp, np.array([2, 5]), np.array([0, 0]), np.array([2, 1]))
    # τ 0, 1: nothing earlier → nearest later (τ 2); τ 3, 4: nearest earlier (τ 2);
    # τ 6, 7: nearest earlier (τ 5).
    assert table.choice[:, 0].tolist() == [2, 2, 2, 2, 2, 1, 1, 1]
    assert table.source[:, 0].tolist() == [pol.LATER, pol.LATER, pol.OWN, pol.EARLIER,
                                           pol.EARLIER, pol.OWN, pol.EARLIER, pol.EARLIER]
    empty = pol.from_entries(mdp, np.zeros(0, np.int64), np.zeros(0, np.int64),
                             np.zeros(0, np.int64))
    assert (empty.choice == 0).all() and (empty.source == pol.STOPPED).all()


def test_a_controller_with_memory_on_a_hand_built_mdp():
    # worker(4): a controller that alternates work (choice 1) and sprint (choice 2), its
    # memory the next one to take. τ0 work (+1) → τ1 sprint: 3 steps to τ4 (p .8, +3.5) or
    # 5 steps (too late); τ4 work: too late. Value = 1 + .8·3.5 = 3.8.
    mdp = worker(4)

    def prepare(configs, memory):
        return lambda tau: (np.where(memory == 0, 1, 2), 1 - memory)

    assert pol.evaluate_controller(mdp, "r", 2, prepare) == pytest.approx(3.8, abs=1e-12)
    product, policy_at = pol.controlled_chain(mdp, 2, prepare)
    assert product.n_configs == 2 and product.n_choices == 2  # one choice per memory value


@pytest.mark.parametrize("horizon, value, reached", [(6, 4.8, 4), (4, 2.0, 3)])
def test_a_controllers_product_holds_only_the_pairs_it_reaches(horizon, value, reached):
    # worker(H) with a memory that counts: work at memory 0 and 1, sprint at 2 (memory 3
    # after it), stop at 3; memory 4 is never used. H = 6: τ0 work, τ1 work, τ2 sprint: 3
    # steps to τ5 (p .8, +3.5) or 5 steps (too late); τ5 stop. Value 2 + .8·3.5 = 4.8, and
    # the pairs of memory 0..3 reached, one choice each. H = 4: the sprint ends after the
    # bound either way (value 2): memory 3 is reached only past the horizon, so it is not in
    # the product (the sprint's outcomes read the end value there).
    mdp = worker(horizon)

    def prepare(configs, memory):
        return lambda tau: (np.where(memory < 2, 1, np.where(memory == 2, 2, 0)),
                            np.minimum(memory + 1, 3))

    assert pol.evaluate_controller(mdp, "r", 5, prepare) == pytest.approx(value, abs=1e-12)
    product, policy_at = pol.controlled_chain(mdp, 5, prepare)
    assert product.n_configs == reached and product.n_choices == reached
    assert product.factors["memory"].tolist() == list(range(reached))


def rows_of(text: str) -> list[list[str]]:
    lines = [line for line in text.splitlines() if not line.startswith("#")]
    return [line.split(",") for line in lines]


def test_policy_file_rows_by_hand(write_model, tmp_path):
    # I-AD-FN at H = 6 (value 8.5, test_hand_computed). Following the optimal policy:
    # τ0 base → move; τ2 shelf level 0, easy or hard → serve 0->1; easy ends at 4, the
    # difficulty re-drawn: easy → serve 1->2 (ends at 6), hard → stop (4 or 6 steps: late);
    # hard ends at 6 (p .5) with either difficulty; at τ6 every action is too late → stop.
    mission = load(write_model(ONE_SHELF))
    policy = optimal_policy(mission, 6, Variant.parse("I-AD-FN"))
    path = tmp_path / "p.csv"
    assert write_policy(path, policy) == 9
    table = rows_of(path.read_text())
    assert table[0] == ["tau", "node", "level.shelf", "difficulty", "action"]
    assert table[1:] == [
        ["0", "base", "0", "", "move base->shelf"],
        ["2", "shelf", "0", "easy", "serve shelf 0->1"],
        ["2", "shelf", "0", "hard", "serve shelf 0->1"],
        ["4", "shelf", "1", "easy", "serve shelf 1->2"],
        ["4", "shelf", "1", "hard", "stop"],
        ["6", "shelf", "1", "easy", "stop"],
        ["6", "shelf", "1", "hard", "stop"],
        ["6", "shelf", "2", "easy", "stop"],
        ["6", "shelf", "2", "hard", "stop"],
    ]
    meta = load_policy(path).meta
    assert (meta["variant"], meta["horizon_steps"], float(meta["value"])) == ("I-AD-FN", "6", 8.5)


def test_tsp_and_single_service_columns(write_model):
    mission = load(write_model(ONE_SHELF))
    tsp = optimal_policy(mission, 8, Variant.parse("S-ST-TSP"))
    columns, rows = policy_rows(tsp)
    assert columns == ["tau", "stop", "node", "level", "difficulty", "action"]
    assert rows[0] == [0, 0, "base", 0, None, "next base->shelf"]
    # easy: 0→2 (4 steps, ends at 6: 14); hard: 0→1 (test_hand_computed)
    assert [2, 1, "shelf", 0, "easy", "serve shelf 0->2"] in rows
    assert [2, 1, "shelf", 0, "hard", "serve shelf 0->1"] in rows
    fn = optimal_policy(mission, 8, Variant.parse("S-ST-FN"))
    columns, rows = policy_rows(fn)
    assert columns[-2:] == ["served", "action"]
    assert [6, "shelf", 2, "easy", 1, "stop"] in rows


@pytest.mark.parametrize("suffix", [".csv", ".json"])
def test_round_trip_through_a_file(models, tmp_path, suffix):
    mission = load(models / "uv_tiny.uvm")
    policy = optimal_policy(mission, 40, Variant.parse("I-AD-FN"))
    path = tmp_path / f"policy{suffix}"
    rows = write_policy(path, policy)
    if suffix == ".json":
        assert len(json.loads(path.read_text())["rows"]) == rows
    loaded = load_policy(path).bind(mission)
    assert loaded.value == pytest.approx(policy.value)
    # every row reads back as the same decision
    for tau, configs in pol.reachable_under(policy.compiled.mdp, policy.table.choice_at):
        assert (loaded.table.choice[tau, configs] == policy.table.choice[tau, configs]).all()
        assert (loaded.table.source[tau, configs] == pol.OWN).all()
    # in its own world the file policy meets only states it has: the same executions
    world = WorldModel.of(mission, 40, compiled=policy.compiled)
    a = simulate(world.arrays, Executor(TranslatedPolicy(world, policy)), 2000,
                 np.random.default_rng(9))
    b = simulate(world.arrays, Executor(TranslatedPolicy(world, loaded)), 2000,
                 np.random.default_rng(9))
    assert np.array_equal(a.rewards, b.rewards) and b.fallbacks.sum() == 0
    assert exact_value(TranslatedPolicy(world, loaded)) == pytest.approx(
        policy.value, rel=1e-12)


def test_bad_policy_files(write_model, tmp_path):
    mission = load(write_model(ONE_SHELF))
    policy = optimal_policy(mission, 6, Variant.parse("I-AD-FN"))
    path = tmp_path / "p.csv"
    write_policy(path, policy)
    text = path.read_text()
    other = load(write_model(ONE_SHELF.replace('"one"', '"other"'), "other.uvm"))
    with pytest.raises(PolicyFileError, match="for model 'one'"):
        load_policy(path).bind(other)
    (tmp_path / "bad.csv").write_text(text.replace("serve shelf 1->2", "serve shelf 0->1"))
    with pytest.raises(PolicyFileError, match="not available"):
        load_policy(tmp_path / "bad.csv").bind(mission)
    (tmp_path / "junk.csv").write_text("tau,node\n0,base\n")
    with pytest.raises(PolicyFileError, match="not a uvcheck policy file"):
        load_policy(tmp_path / "junk.csv")


def test_policy_command(write_model, tmp_path):
    model = write_model(ONE_SHELF)
    out = tmp_path / "policy.csv"
    result = CliRunner().invoke(main, ["policy", str(model), "--horizon", "30s", "--out",
                                       str(out)])
    assert result.exit_code == 0, result.output
    assert "value       8.5" in result.output and "9 states" in result.output
    assert len(rows_of(out.read_text())) == 10
    sim = CliRunner().invoke(main, ["simulate", str(model), "--policy", str(out), "--runs",
                                    "300", "--json"])
    assert sim.exit_code == 0, sim.output
    data = json.loads(sim.output)
    assert data["policy_model"] == "I-AD-FN" and data["horizon_steps"] == 6
    assert data["exact"] == pytest.approx(8.5) and data["fallbacks"] == 0
    both = CliRunner().invoke(main, ["policy", str(model), "--horizon", "30s", "--alpha",
                                     "1,0", "--out", str(out)])
    assert both.exit_code == 2 and "not both" in both.output


def test_simulate_command_text_histogram_and_policy_out(write_model, tmp_path):
    model = write_model(ONE_SHELF)
    png, csv = tmp_path / "h.png", tmp_path / "p.csv"
    result = CliRunner().invoke(main, ["simulate", str(model), "--horizon", "40s", "--model",
                                       "S-ST-TSP", "--runs", "500", "--seed", "3",
                                       "--histogram", str(png), "--policy-out", str(csv)])
    assert result.exit_code == 0, result.output
    assert "executed    S-ST-TSP policy, translated into I-AD-FN" in result.output
    assert "exact       11.5000" in result.output  # as by hand in test_simulate.py
    assert "policy      12.0000" in result.output
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert rows_of(csv.read_text())[0][0:2] == ["tau", "stop"]
    bad = CliRunner().invoke(main, ["simulate", str(model), "--horizon", "40s", "--world",
                                    "I-AD-TSP"])
    assert bad.exit_code == 2 and "free-navigation" in bad.output


def test_a_policy_run_at_another_horizon_says_so(write_model, tmp_path):
    """A policy file's own value is for its horizon: run at another bound, `simulate` says
    so and reports no policy value (only the exact value of what it executed)."""
    path, out = write_model(ONE_SHELF), tmp_path / "p.csv"
    runner = CliRunner()
    assert runner.invoke(main, ["policy", str(path), "-T", "30s", "--out", str(out)],
                         catch_exceptions=False).exit_code == 0
    same = runner.invoke(main, ["simulate", str(path), "--policy", str(out), "--runs", "20",
                                "--json"], catch_exceptions=False)
    other = runner.invoke(main, ["simulate", str(path), "--policy", str(out), "-T", "20s",
                                 "--runs", "20", "--json"], catch_exceptions=False)
    assert json.loads(same.stdout)["policy_value"] is not None
    report = json.loads(other.stdout)
    assert report["policy_value"] is None and report["horizon_steps"] == 4
    assert "computed for 6 steps and runs here for 4" in other.stderr
