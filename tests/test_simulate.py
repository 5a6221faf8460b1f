"""The discrete-event simulator, the policy translation and the exact value of an executed
policy: simulated means against exact values, translated actions against the §5 rules,
fallbacks and seeds."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from uvcheck import api
from uvcheck.api import load
from uvcheck.compiler.spaces.free_navigation import FreeNavigationSpace
from uvcheck.compiler.variants import Variant
from uvcheck.execution.controllers import Baseline, TranslatedPolicy
from uvcheck.execution.evaluate import Executor, exact_value
from uvcheck.execution.policies import optimal_policy
from uvcheck.execution.policy_file import load_policy
from uvcheck.execution.simulator import simulate
from uvcheck.execution.world import WorldModel
from uvcheck.outputs import write_policy

ONE_SHELF = (Path(__file__).parent / "data" / "one_shelf.uvm").read_text()  # hand-computed

HALL = """
model "hall" { time_step = 1 s; }
difficulty d { only }
service s {
  level L1 reward 10;
  level L2 reward 4;
  duration loglinear (1, 2) { only: {1 s: 1}; }
}
map {
  node base; node hall; node a;
  start base;
  task a s difficulty {only: 1};
  edge base -- hall : 1 s;
  edge hall -- a : {1 s: 0.5, 2 s: 0.5};
}
"""


def run(controller, runs, seed, trace=False):
    return simulate(controller.world.arrays, Executor(controller), runs,
                    np.random.default_rng(seed), trace=trace)


@pytest.fixture(scope="module")
def tiny():
    from pathlib import Path
    mission = load(Path(__file__).resolve().parent.parent / "models" / "uv_tiny.uvm")
    horizon = 40  # 200 s: two or three shelves, so that the policies differ
    optimal = optimal_policy(mission, horizon, Variant.parse("I-AD-FN"))
    return mission, horizon, optimal


@pytest.mark.parametrize("policy_model, world_model", [
    ("I-AD-FN", "I-AD-FN"), ("I-ST-FN", "I-AD-FN"), ("S-ST-FN", "I-AD-FN"),
    ("S-ST-TSP", "I-AD-FN"), ("I-ND-TSP", "I-AD-FN"), ("S-ST-TSP", "I-ST-FN"),
    ("S-ST-TSP", "S-ST-FN")])
def test_simulated_mean_within_four_standard_errors_of_the_exact_value(
        tiny, policy_model, world_model):
    mission, horizon, optimal = tiny
    variant = Variant.parse(policy_model)
    world_variant = Variant.parse(world_model)
    policy = optimal if variant.name == "I-AD-FN" else \
        optimal_policy(mission, horizon, variant)
    world = WorldModel.of(mission, horizon, world_variant,
                          compiled=optimal.compiled if world_model == "I-AD-FN" else None)
    controller = TranslatedPolicy(world, policy)
    exact = exact_value(controller)
    sim = run(controller, 4000, seed=11)
    s = sim.summary()
    assert abs(s["mean"] - exact) <= 4 * s["sem"], (s, exact)
    assert sim.fallbacks.sum() == 0
    if policy_model == world_model == "I-AD-FN":
        # the world's own optimal policy, evaluated as a controller: its optimal value
        assert exact == pytest.approx(optimal.value, rel=1e-12)
    else:
        assert exact <= optimal.value + 1e-9  # nothing beats the world's optimum


def test_baseline_in_the_tiny_world(tiny):
    mission, horizon, optimal = tiny
    world = WorldModel.of(mission, horizon, compiled=optimal.compiled)
    baseline = Baseline(world)
    exact = exact_value(baseline)
    s = run(baseline, 4000, seed=5).summary()
    assert abs(s["mean"] - exact) <= 4 * s["sem"], (s, exact)
    assert exact < optimal.value


def test_the_same_seed_repeats_and_another_differs(tiny):
    mission, horizon, optimal = tiny
    world = WorldModel.of(mission, horizon, compiled=optimal.compiled)
    controller = TranslatedPolicy(world, optimal)
    a, b, c = (run(controller, 300, seed) for seed in (1, 1, 2))
    assert np.array_equal(a.rewards, b.rewards) and np.array_equal(a.final_tau, b.final_tau)
    assert not np.array_equal(a.rewards, c.rewards)
    one = api.simulate(mission.source, horizon=horizon * 5, runs=200, seed=4, exact=False)
    two = api.simulate(mission.source, horizon=horizon * 5, runs=200, seed=4, exact=False)
    assert np.array_equal(one.rewards, two.rewards)


def test_single_service_becomes_incremental_steps(write_model):
    # S-ST-FN at H = 8 (40 s) serves 0→2 when easy (2·10 s = 4 steps, 10 + 4 = 14) and 0→1
    # when hard (test_hand_computed). In the I-AD world, 0→2 is serve 0→1 then serve 1→2,
    # each with its own draw, the difficulty re-drawn in between, and the macro goes on.
    mission = load(write_model(ONE_SHELF))
    policy = optimal_policy(mission, 8, Variant.parse("S-ST-FN"))
    layout = FreeNavigationSpace.of(mission, policy.variant)
    shelf = mission.node_index("shelf")
    names = policy.compiled.mdp.action_names
    assert names[policy.table.actions(2, layout.config(shelf, 0, 0))] == "serve shelf 0->2"
    assert names[policy.table.actions(2, layout.config(shelf, 0, 1))] == "serve shelf 0->1"
    world = WorldModel.of(mission, 8)
    controller = TranslatedPolicy(world, policy)
    sim = run(controller, 400, seed=3, trace=True)
    redrawn_hard = 0
    for events in sim.trace:
        assert (events[0].kind, events[0].steps) == ("move", 2)
        first = events[1]
        assert (first.kind, first.arg, first.tau) == ("serve", 1, 2)
        if first.difficulty == 0:  # easy on arrival: the macro serve 0→2
            second = events[2]
            assert (second.kind, second.arg, second.tau) == ("serve", 2, 4)
            redrawn_hard += second.difficulty == 1
            tail = events[3:]
        else:
            tail = events[2:]
        assert [e.kind for e in tail] in ([], ["stop"])  # served this visit: stop
    assert redrawn_hard > 0
    # Exact value of the translation in the I-AD world, by hand: easy on arrival (p .5):
    # step 0→1 ends at 4 (+10); re-drawn easy: 1→2 ends at 6 (+4); hard: 4 or 6 steps,
    # ends at 8 (p .5, +4) or too late → 10 + .5·4 + .25·4 = 13. Hard on arrival: 0→1 ends
    # at 6 or 8 (+10) → 10. Value = .5·13 + .5·10 = 11.5 (the S model itself promised 12).
    assert exact_value(controller) == pytest.approx(11.5, abs=1e-12)
    assert policy.value == pytest.approx(12.0, abs=1e-12)
    assert abs(sim.summary()["mean"] - 11.5) <= 4 * sim.summary()["sem"]


def test_tsp_next_becomes_the_edge_moves_of_its_leg(write_model):
    # The leg base -> a is base -> hall -> a; the TSP policy's one `next` becomes two moves.
    # H = 4: arrive at 2 (p .5: L1 at 3, L2 at 4: 14) or 3 (L1 at 4: 10) → 12.
    mission = load(write_model(HALL))
    policy = optimal_policy(mission, 4, Variant.parse("I-ST-TSP"))
    assert policy.compiled.tour.legs[0].path == tuple(
        mission.node_index(n) for n in ("base", "hall", "a"))
    controller = TranslatedPolicy(WorldModel.of(mission, 4), policy)
    assert controller.n_memory == 2
    sim = run(controller, 300, seed=8, trace=True)
    names = [n.name for n in mission.nodes]
    for events in sim.trace:
        moves = [f"{names[mission.edges[e.arg].source]}->{names[mission.edges[e.arg].target]}"
                 for e in events if e.kind == "move"]
        assert moves == ["base->hall", "hall->a"]
    assert exact_value(controller) == pytest.approx(12.0, abs=1e-12)
    assert policy.value == pytest.approx(12.0, abs=1e-12)


def _policy_file(tmp_path, mission, variant, horizon, drop):
    """Write the optimal policy, without the rows for which drop(row) holds."""
    policy = optimal_policy(mission, horizon, Variant.parse(variant))
    path = tmp_path / "policy.csv"
    write_policy(path, policy)
    lines = path.read_text().splitlines()
    header = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    columns = lines[header].split(",")
    kept = [line for line in lines[header + 1:]
            if not drop(dict(zip(columns, line.split(","))))]
    path.write_text("\n".join(lines[:header + 1] + kept) + "\n")
    return path, policy, len(lines) - header - 1 - len(kept)


def test_fallback_nearest_later_time_fires_and_is_counted(write_model, tmp_path):
    # I-AD-FN at H = 6 (hand value 8.5). Drop the row "τ=4 at shelf, level 1, easy: serve
    # 1->2". The same configuration has a row at τ=6 (stop): the nearest later time. So after
    # easy, easy the robot now stops at τ=4 instead of earning 4:
    # value = .5·(10 + .5·0 + .5·0) + .5·(.5·10) = 5 + 2.5 = 7.5.
    mission = load(write_model(ONE_SHELF))
    path, _, dropped = _policy_file(
        tmp_path, mission, "I-AD-FN", 6,
        lambda r: (r["tau"], r["level.shelf"], r["difficulty"]) == ("4", "1", "easy"))
    assert dropped == 1
    policy = load_policy(path).bind(mission)
    controller = TranslatedPolicy(WorldModel.of(mission, 6), policy)
    assert exact_value(controller) == pytest.approx(7.5, abs=1e-12)
    sim = run(controller, 1000, seed=2, trace=True)
    hits = sum(1 for events in sim.trace for e in events
               if (e.tau, e.difficulty, e.kind) == (4, 0, "stop"))
    assert hits > 0 and sim.fallbacks.sum() == hits  # every such decision is counted


def test_fallback_nearest_difficulty_and_beyond_the_policy_horizon(write_model, tmp_path):
    # Drop "τ=2 at shelf, level 0, easy": that configuration has no row left, so the rule
    # takes the same state with the nearest difficulty (hard: serve 0->1), the same action
    # as the dropped row. Rewards are those of the full policy; fallbacks = easy arrivals.
    mission = load(write_model(ONE_SHELF))
    path, full, _ = _policy_file(
        tmp_path, mission, "I-AD-FN", 6,
        lambda r: (r["tau"], r["level.shelf"], r["difficulty"]) == ("2", "0", "easy"))
    world = WorldModel.of(mission, 6)
    loaded = TranslatedPolicy(world, load_policy(path).bind(mission))
    sim = run(loaded, 1000, seed=6, trace=True)
    easy = sum(events[1].difficulty == 0 for events in sim.trace)
    assert 0 < easy == sim.fallbacks.sum()
    reference = run(TranslatedPolicy(world, full), 1000, seed=6)
    assert np.array_equal(sim.rewards, reference.rewards)
    # A world bound beyond the policy's (8 > 6 steps): decisions after τ = 6 take the
    # policy's last time step, and are counted.
    report = api.simulate(mission.source, horizon=40, policy_file=path, runs=500, seed=1)
    assert report.horizon_steps == 8 and report.fallbacks > 0
    s = report.summary
    assert abs(s["mean"] - report.exact) <= 4 * s["sem"]


MINI = (Path(__file__).resolve().parent / "data" / "mini_two_shelves.uvm").read_text()


def test_table1_on_two_small_maps(write_model, tmp_path):
    from uvcheck import experiments
    partial = write_model(MINI.replace("EXTRA", ""), "p.uvm")
    full = write_model(MINI.replace("EXTRA", "edge base -- b : 15 s;"), "f.uvm")
    result = experiments.table1(runs=200, seed=3, partial=partial, full=full)
    assert len(result.cells) == 2 * 3 * len(experiments.ROWS)
    for cell in result.cells.values():
        s = cell.summary
        assert cell.reason is None and cell.fallbacks == 0
        assert abs(s["mean"] - cell.exact) <= 4 * s["sem"] + 1e-9, cell
    # the same bound on both maps (the partial map's H(α)), and I-AD-FN is the world's
    # optimum: no executed policy has a larger exact value
    for b in range(3):
        assert result.bounds[("P", b)].seconds == result.bounds[("F", b)].seconds
        for conn in "PF":
            best = result.cells[("I-AD-FN", conn, b)].exact
            assert all(result.cells[(row, conn, b)].exact <= best + 1e-9
                       for row in experiments.ROWS)
    assert all(p is None or 0 <= p <= 1 for p in result.ks.values())
    text = experiments.format_table1(result)
    assert "Baseline  P" in text and "Kolmogorov-Smirnov" in text
    csv_path, png_path = experiments.write_table1(result, tmp_path)
    assert csv_path.read_text().startswith("model,conn,bound,alpha,")
    assert len(csv_path.read_text().splitlines()) == 1 + len(result.cells)
    assert png_path.read_bytes()[:4] == b"\x89PNG"
    # a model beyond the memory budget is N/A, with the reason
    tight = experiments.table1(runs=20, seed=3, partial=partial, full=full, exact=False,
                               max_memory=20_000)
    na = [c for c in tight.cells.values() if c.reason]
    assert na and all("memory budget" in c.reason for c in na)
    assert "N/A" in experiments.format_table1(tight)


def test_the_spread_of_the_simulated_rewards_is_labelled_and_one_run_has_none(tmp_path):
    from click.testing import CliRunner

    from uvcheck.cli import main

    from .test_properties import ONE_SHELF
    model = tmp_path / "m.uvm"
    model.write_text(ONE_SHELF)
    many = CliRunner().invoke(main, ["simulate", str(model), "--runs", "50", "--home"],
                              catch_exceptions=False).stdout
    assert "(mean ± std)   standard error" in many
    assert "± standard error) of the runs ended at home" in many
    assert "standard errors away" in many
    one = CliRunner().invoke(main, ["simulate", str(model), "--runs", "1", "--home"],
                             catch_exceptions=False).stdout
    assert "reward      10.00 (one run has no spread)   min 10   max 10" in one
    assert "±" not in one and "standard errors away" not in one
    assert "one run has no spread to measure the simulated mean against" in one
