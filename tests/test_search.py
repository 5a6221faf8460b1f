"""The focused search of the bounded engine (docs/bounds.md, "The focused search"): its
interval holds the exact optimum at every budget and closes on it with an unlimited one; the
bound from any state holds the optimum from there; the searched policy's exact value is the
search's lower bound, the product chain's value on the world's layout, and its simulated
mean within sampling error."""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from uvcheck import api
from uvcheck.bounded import certify, search_budget
from uvcheck.bounded.search import PRICE_SCALES, focused_search, state_upper
from uvcheck.cli import main
from uvcheck.compiler.relaxation import relaxation
from uvcheck.compiler.variants import Variant
from uvcheck.engine.weakly_coupled import one_price_bound, time_indexed_bound
from uvcheck.errors import UsageError
from uvcheck.execution.controllers import TranslatedPolicy
from uvcheck.execution.evaluate import Executor, layout_value
from uvcheck.execution.forward import forward_value, values_from
from uvcheck.execution.policies import optimal_policy
from uvcheck.execution.simulator import simulate
from uvcheck.execution.world import WorldModel

QUERY = 'R{"reward"}max=? [ F "end" ]'
TINY = "models/uv_tiny.uvm"
UNLIMITED = 10**9

# the two shelves of tests/test_bounds.py with a random first edge
TWO_SHELVES = (Path(__file__).parent / "data" / "two_shelves.uvm").read_text().replace(
    "edge base -- a : 10 s;", "edge base -- a : {10 s: 0.6, 20 s: 0.4};")


def _written(tmp_path: Path, text: str) -> str:
    path = tmp_path / "m.uvm"
    path.write_text(text)
    return str(path)


def _optimum(path: str, horizon=None) -> float:
    result = api.check(path, horizon=horizon, variant="I-AD-FN", properties=(QUERY,),
                       count_states=False)
    return next(iter(result.values.values()))


def _tour(mission, steps: int) -> TranslatedPolicy:
    world = WorldModel.of(mission, steps)
    return TranslatedPolicy(world, optimal_policy(mission, steps, Variant.parse("I-AD-TSP")))


def _bound(mission, steps: int, scales=PRICE_SCALES):
    problems = relaxation(mission, steps)
    one = one_price_bound(problems.locations, problems.budget)
    timed = time_indexed_bound(problems.locations, steps, steps - problems.budget, one.price,
                               1, 10)
    return timed, state_upper(mission, steps, problems, timed.slot_prices, scales)


def _contains(low: float, high: float, optimum: float) -> None:
    assert low <= optimum + 1e-9 * max(1.0, optimum) <= high + 2e-9 * max(1.0, optimum)


# ---- the bound from any state ------------------------------------------------------------
def test_the_bound_at_the_start_is_the_time_indexed_bound(tmp_path):
    """At the fitted prices alone; scaled ones may only lower it."""
    mission = api.load(_written(tmp_path, TWO_SHELVES))
    timed, bound = _bound(mission, 12, scales=(1.0,))
    start = np.array([0]), np.array([mission.start]), np.zeros((1, 2), int), np.array([0])
    assert bound(*start)[0] == pytest.approx(timed.upper, rel=1e-12)
    assert bound(np.array([12]), np.array([1]), np.zeros((1, 2), int), np.array([1]))[0] == 0
    assert _bound(mission, 12)[1](*start)[0] <= timed.upper * (1 + 1e-12)


def test_the_bound_from_a_state_is_the_least_over_the_scaled_prices():
    """At random states of uv_tiny's world at 3 min: the bound with all scales is the least
    of the bounds at each scale alone, and some state is held tighter by a scale other than
    1 than by the fitted prices."""
    job = api.prepare(TINY, "3min", None, "I-AD-FN")
    mission, steps = job.mission, job.horizon_steps
    rng = np.random.default_rng(7)
    n = 2000
    tops = np.array([mission.services[t.service].max_level for t in mission.tasks])
    n_diff = len(mission.tasks[0].difficulty)
    rows = (rng.integers(0, steps + 1, n), rng.integers(0, len(mission.nodes), n),
            rng.integers(0, tops + 1, (n, len(tops))), rng.integers(0, n_diff, n))
    least = _bound(mission, steps)[1](*rows)
    each = np.array([_bound(mission, steps, scales=(f,))[1](*rows) for f in PRICE_SCALES])
    np.testing.assert_allclose(least, each.min(axis=0), rtol=1e-12)
    fitted = each[list(PRICE_SCALES).index(1.0)]
    assert (least < fitted - 1e-6).any()


@pytest.mark.parametrize("node, tau", [("a", 0), ("a", 3), ("a", 7), ("b", 2), ("b", 5),
                                       ("base", 4)])
def test_the_bound_from_a_state_holds_the_optimum_from_there(tmp_path, node, tau):
    """From (τ, n, levels 0, d) the world is the mission started at n with H − τ steps left
    (its start draws d as an arrival does): the bound averaged over d must hold its V*."""
    mission = api.load(_written(tmp_path, TWO_SHELVES))
    _, bound = _bound(mission, 12)
    index = [n.name for n in mission.nodes].index(node)
    task = [t.node for t in mission.tasks].index(index) if node != "base" else None
    draw = np.array(mission.tasks[task].difficulty, float) if task is not None else None
    diffs = np.arange(2) if task is not None else np.array([0])
    weights = draw / draw.sum() if draw is not None else np.ones(1)
    upper = bound(np.full(len(diffs), tau), np.full(len(diffs), index),
                  np.zeros((len(diffs), 2), int), diffs) @ weights
    moved = TWO_SHELVES.replace("start base;", f"start {node};").replace(
        "horizon = 60 s", f"horizon = {5 * (12 - tau)} s")
    (tmp_path / "moved").mkdir()
    optimum = _optimum(_written(tmp_path / "moved", moved))
    assert optimum <= upper + 1e-9


# ---- the search ----------------------------------------------------------------------------
@pytest.mark.parametrize("start", ["base", "a", "b"])
@pytest.mark.parametrize("seconds", [20, 30, 45, 60])
def test_unlimited_search_is_the_exact_optimum_on_two_shelves(tmp_path, seconds, start):
    """From the base, and from a start that carries a task (its difficulty drawn there)."""
    path = _written(tmp_path, TWO_SHELVES.replace("start base;", f"start {start};"))
    job = api.prepare(path, f"{seconds}s", None, "I-AD-FN")
    answer = certify(job.mission, job.horizon_steps, max_states=UNLIMITED)
    optimum = _optimum(path, f"{seconds}s")
    assert answer.lower.value == pytest.approx(optimum, rel=1e-9, abs=1e-12)
    assert answer.upper.value == pytest.approx(optimum, rel=1e-9, abs=1e-12)


def test_unlimited_search_is_the_exact_optimum_on_uv_tiny_at_2_min():
    job = api.prepare(TINY, "2min", None, "I-AD-FN")
    answer = certify(job.mission, job.horizon_steps, max_states=UNLIMITED)
    optimum = _optimum(TINY, "2min")
    assert answer.gap < 1e-8
    assert answer.lower.value == pytest.approx(optimum, rel=1e-9)
    search = answer.certified.search
    assert search is not None and search.stopped.endswith("closed")


@pytest.mark.slow
def test_unlimited_search_is_the_exact_optimum_on_uv_tiny_at_5_min():
    job = api.prepare(TINY, "5min", None, "I-AD-FN")
    answer = certify(job.mission, job.horizon_steps, max_states=UNLIMITED)
    assert answer.lower.value == pytest.approx(_optimum(TINY, "5min"), rel=1e-9)
    assert answer.upper.value == pytest.approx(answer.lower.value, rel=1e-8)


def test_every_budget_holds_the_optimum_and_more_budget_narrows_it():
    job = api.prepare(TINY, "3min", None, "I-AD-FN")
    optimum = _optimum(TINY, "3min")
    gaps = []
    for states in (0, 20, UNLIMITED):
        answer = certify(job.mission, job.horizon_steps, max_states=states)
        _contains(answer.lower.value, answer.upper.value, optimum)
        gaps.append(answer.upper.value - answer.lower.value)
    assert gaps[0] > 1.0  # the tour and the Lagrangian bound alone leave a gap here
    assert gaps[-1] < 1e-6 * optimum and gaps[-1] <= min(gaps)
    assert gaps[1] < gaps[0]


REPO = Path(__file__).resolve().parent.parent
# the shipped models (a `model` header), not the libraries they include
SHIPPED = sorted(f"models/{p.name}" for p in (REPO / "models").glob("*.uvm")
                 if re.search(r'^model "', p.read_text(), re.MULTILINE))


@pytest.mark.parametrize("path", SHIPPED)
@pytest.mark.parametrize("horizon", ["2min", pytest.param("5min", marks=pytest.mark.slow)])
def test_every_shipped_model_the_search_closes_on_the_optimum(path, horizon):
    """Every shipped model (not the libraries they include): the interval holds V*, and the
    default budget closes it there."""
    job = api.prepare(path, horizon, None, "I-AD-FN")
    answer = certify(job.mission, job.horizon_steps)
    optimum = _optimum(path, horizon)
    _contains(answer.lower.value, answer.upper.value, optimum)
    assert answer.lower.value == pytest.approx(optimum, rel=1e-9, abs=1e-9)
    assert answer.upper.value == pytest.approx(optimum, rel=1e-8, abs=1e-9)


@pytest.fixture(scope="module")
def partial_search():
    """A search of uv_tiny at 2 min stopped early, so that the policy hands over at many
    frontier states and still follows its table at others."""
    mission = api.load(TINY)
    steps = 24
    tour = _tour(mission, steps)
    _, bound = _bound(mission, steps)
    return focused_search(tour.world, bound, tour, max_states=12), tour


def test_the_searched_policy_is_worth_its_lower_bound_exactly(partial_search):
    found, tour = partial_search
    assert found.expanded == 12 and found.stopped.startswith("the state budget")
    value = forward_value(found.policy).reward
    assert value == pytest.approx(found.lower, rel=1e-12)
    assert value >= forward_value(tour).reward - 1e-9  # it hands over where the tour is better
    assert found.lower <= found.upper


def test_the_searched_policy_on_the_world_layout(partial_search):
    """The product chain of the policy and the world's compiled MDP (an independent exact
    evaluation) gives the forward pass's value."""
    found, _ = partial_search
    assert layout_value(found.policy) == pytest.approx(forward_value(found.policy).reward,
                                                       rel=1e-10)


def test_the_searched_policy_simulated_mean_is_its_exact_value(partial_search):
    found, _ = partial_search
    run = simulate(found.policy.world.arrays, Executor(found.policy), 4000,
                   np.random.default_rng(11))
    summary = run.summary()
    assert abs(summary["mean"] - found.lower) < 4 * summary["sem"]


def test_values_from_the_start_is_the_forward_value():
    mission = api.load(TINY)
    tour = _tour(mission, 60)
    start = values_from(tour, [0], [mission.start], [[0] * len(mission.tasks)], [0])
    assert start[0] == pytest.approx(forward_value(tour).reward, rel=1e-12)


# ---- the command line ----------------------------------------------------------------------
def test_cli_search_closes_uv_tiny_at_3_min_and_says_so():
    out = CliRunner().invoke(main, [TINY, "-T", "3min", "--engine", "bounded", "-p", QUERY,
                                    "--quiet", "--json"])
    assert out.exit_code == 0, out.output
    interval = next(iter(json.loads(out.output)["intervals"].values()))
    assert interval["lower"] == pytest.approx(_optimum(TINY, "3min"), rel=1e-9)
    assert interval["states_expanded"] > 0 and interval["gap"] < 1e-8


def test_cli_search_stops_at_the_gap():
    out = CliRunner().invoke(main, [TINY, "-T", "5min", "--engine", "bounded", "-p", QUERY,
                                    "--quiet", "--gap", "3.7%"])
    assert out.exit_code == 0, out.output
    gap = float(out.output.splitlines()[0].split("gap ")[1].rstrip(" %"))
    assert gap <= 3.7
    assert "stopped: the gap is at most 3.7 %" in out.output


def test_cli_search_not_started_where_the_bounds_already_meet_the_gap():
    """At 5 min the policies' values and the bounds at the start are within 10 % before any
    search ([394.93, 407.72], 3.1 %): the search expands nothing."""
    out = CliRunner().invoke(main, [TINY, "-T", "5min", "--engine", "bounded", "-p", QUERY,
                                    "--quiet", "--gap", "10%"])
    assert out.exit_code == 0, out.output
    assert "search: 0 states expanded" in out.output
    assert "stopped: the gap is at most 10 %" in out.output


@pytest.mark.parametrize("words, message", [
    ({"gap": "1x"}, "gap=1x is not a number"), ({"gap": "120%"}, "at most 100 %"),
    ({"time_limit": "soon"}, "time_limit=soon is not"), ({"states": -1}, "at least 0")])
def test_search_budget_refuses_what_is_not_one(words, message):
    with pytest.raises(UsageError, match=message):
        search_budget(**words)


def test_search_budget_reads_percent_fraction_and_time():
    assert search_budget(gap="0.5%").gap == pytest.approx(0.005)
    assert search_budget(gap="0.02").gap == pytest.approx(0.02)
    assert search_budget(time_limit="1.5min").time_limit == 90.0
    assert search_budget(time_limit=30).time_limit == 30.0


def test_policy_file_of_the_search_round_trips_through_simulate(tmp_path):
    """`policy --engine bounded` writes the searched policy (its rows and the fallback it
    hands over to); `simulate --policy` runs it: the exact value there is the file's value,
    and the simulated mean agrees within sampling error."""
    out = tmp_path / "searched.csv"
    written = CliRunner().invoke(main, ["policy", TINY, "-T", "2min", "--engine", "bounded",
                                        "--states", "30", "--out", str(out), "--json"])
    assert written.exit_code == 0, written.output
    data = json.loads(written.stdout)
    text = out.read_text()
    assert re.search("^# fallback: (I-AD-TSP|section tour by (stops|aisles))$", text, re.M)
    assert data["rows"] > 0
    assert text.count("\n") > data["rows"]  # a header line per metadata key and the columns
    report = api.simulate(TINY, policy_file=out, runs=4000, seed=5)
    assert report.controller.startswith("searched policy in searched.csv")
    assert report.exact == pytest.approx(data["value"], rel=1e-12)
    assert data["interval"]["lower"] <= data["value"] + 1e-9
    assert abs(report.summary["mean"] - report.exact) < 4 * report.summary["sem"]
    again = tmp_path / "again.json"
    CliRunner().invoke(main, ["simulate", TINY, "--policy", str(out), "--runs", "10",
                              "--policy-out", str(again)], catch_exceptions=False)
    assert len(json.loads(again.read_text())["rows"]) == data["rows"]  # written back


def test_the_bounded_policy_is_the_section_tour_where_that_is_better(tmp_path):
    """At 5 min on uv_tiny the section tour is the exact optimum (394.9267296) and beats the
    searched policy of 30 states, so the bounded policy is the section tour from the start:
    a file of no rows that names it; `simulate --policy` solves it again and its exact value
    there is the file's, V*."""
    out = tmp_path / "searched.csv"
    written = CliRunner().invoke(main, ["policy", TINY, "-T", "5min", "--engine", "bounded",
                                        "--states", "30", "--out", str(out), "--json"])
    assert written.exit_code == 0, written.output
    data = json.loads(written.stdout)
    assert "# fallback: section tour by stops\n" in out.read_text() and data["rows"] == 0
    assert data["value"] == pytest.approx(394.9267296, abs=1e-7)
    report = api.simulate(TINY, horizon="5min", policy_file=out, runs=10, seed=5)
    assert report.controller.endswith("the section tour by stops (1 section of at most 6 "
                                      "locations, in the tour's order) taken over elsewhere)")
    assert report.exact == pytest.approx(data["value"], rel=1e-12)


def test_a_bounded_policy_file_may_hand_over_to_every_cut_of_section_tour(tmp_path):
    """Each cut of compiler.sections.CUTS is a fallback a file may name; `simulate --policy`
    solves that section tour again, and its exact value there is the tour's plan value."""
    from uvcheck.compiler.sections import CUTS
    from uvcheck.execution.policy_file import FALLBACKS, SECTION_TOUR
    from uvcheck.execution.section_tour import SectionTourPolicy
    from uvcheck.execution.world import WorldModel

    assert {SECTION_TOUR + cut for cut in CUTS} <= set(FALLBACKS)
    out = tmp_path / "searched.csv"
    written = CliRunner().invoke(main, ["policy", TINY, "-T", "2min", "--engine", "bounded",
                                        "--states", "0", "--out", str(out)])
    assert written.exit_code == 0, written.output
    text = re.sub("(?m)^# fallback: .*$", "# fallback: section tour by aisles at every level",
                  out.read_text())
    edited = tmp_path / "edited.csv"
    edited.write_text(text)
    report = api.simulate(TINY, horizon="2min", policy_file=edited, runs=5, seed=5)
    assert "the section tour by aisles at every level (" in report.controller
    job = api.prepare(TINY, "2min", None, "I-AD-FN")
    plan = SectionTourPolicy.solved(WorldModel.of(job.mission, job.horizon_steps),
                                    "aisles at every level").plan
    assert report.exact == pytest.approx(plan.value, rel=1e-12)


# ---- the receding-horizon search -------------------------------------------------------------
def test_receding_search_simulated_mean_is_its_exact_value():
    """Re-planning at every decision is a controller of the state like any other: at a
    short horizon its exact value (searching from every state it reaches) exists, and the
    simulated mean agrees with it; it is never worse than what it hands over to at once."""
    from uvcheck.bounded import receding_controller
    mission = api.load(TINY)
    controller = receding_controller(mission, 28, 4)
    exact = forward_value(controller).reward
    run = simulate(controller.world.arrays, Executor(controller), 400,
                   np.random.default_rng(2))
    summary = run.summary()
    assert abs(summary["mean"] - exact) < 4 * summary["sem"] + 1e-9
    assert exact >= forward_value(controller.fallback).reward - 1e-9
    assert exact <= certify(mission, 28, max_states=0).upper.value + 1e-9


def test_cli_simulate_receding_marks_its_value_as_searched():
    out = CliRunner().invoke(main, ["simulate", TINY, "-T", "1min", "--receding", "5",
                                    "--runs", "50", "--no-exact"])
    assert out.exit_code == 0, out.output
    assert "executed    receding-horizon search (at most 5 states per decision" in out.output
    assert "\nexact " not in out.stdout  # the simulation alone
    assert "re-plans at every decision" in out.stderr


def test_receding_search_beyond_its_exact_budget_is_simulated_only(monkeypatch):
    monkeypatch.setattr(api, "RECEDING_EXACT_SEARCHES", 1)
    report = api.simulate(TINY, "1min", runs=20, seed=1, receding=3)
    assert report.exact is None
    assert any("out of reach: its value here is the simulated mean" in note
               for note in report.notes)
    monkeypatch.undo()
    within = api.simulate(TINY, "1min", runs=20, seed=1, receding=3)
    assert within.exact is not None  # a few searches: the exact value is in reach
    assert within.summary == report.summary  # seeded: the same runs


def _receding(steps: int, states: int, reuse: bool = True):
    from uvcheck.bounded import receding_controller
    from uvcheck.bounded.search import RecedingSearch
    made = receding_controller(api.load(TINY), steps, states)
    return RecedingSearch(made.upper, made.fallback, states, reuse=reuse)


def _action(graph, best: int) -> int:
    return int(graph.act_id[best]) if best >= 0 else -1


def test_the_graph_reachable_from_a_state_is_a_graph_to_search_from_there():
    """The sub-graph kept for a state holds exactly the states reachable from it (a plain
    walk of the graph's outcomes), the same backed-up bounds there, and searching it on
    closes on what a fresh unlimited search from that state finds."""
    from uvcheck.bounded.search import _backup, _bound_new, _Graph, _search, _start_states
    controller = _receding(24, 1)
    world, upper, tour = controller.world, controller.upper, controller.fallback
    graph = _Graph(world.arrays.n_tasks)
    starts, start_prob = _start_states(world)
    root, _ = graph.ids(starts)
    _bound_new(graph, root, upper, tour)
    _search(graph, root, start_prob, world, upper, tour, 200, 0.0, None, None)
    later = np.flatnonzero(graph.expanded & (graph.rows[:, 0] > 0))
    state = int(later[np.argmin(graph.rows[later, 0])])  # expanded, with a subtree
    children: dict[int, list[int]] = {}
    for a, c in zip(graph.act_parent[graph.out_act], graph.out_child):
        children.setdefault(int(a), []).append(int(c))
    walked, todo = set(), [state]
    while todo:
        s = todo.pop()
        if s not in walked:
            walked.add(s)
            todo += children.get(s, [])
    key = graph.keys[graph.key_id == state]
    sub = graph.reachable_from(np.array([state]))
    assert sorted(map(tuple, sub.rows)) == sorted(map(tuple, graph.rows[sorted(walked)]))
    assert 1 < len(sub.rows) < len(graph.rows) and sub.expanded.sum() > 1
    here = int(sub.find(key)[0])
    full, part = _backup(graph), _backup(sub)
    assert part[0][here] == full[0][state] and part[1][here] == full[1][state]
    for kind in (2, 3):  # the best actions of L and U (−1: hand over, stop)
        assert _action(sub, part[kind][here]) == _action(graph, full[kind][state])
    continued = _search(sub, np.array([here]), np.ones(1), world, upper, tour, UNLIMITED,
                        0.0, None, None)
    fresh = focused_search(world, upper, tour, UNLIMITED, start=graph.rows[state])
    assert continued.lower == pytest.approx(fresh.lower, rel=1e-12)
    assert continued.upper == pytest.approx(fresh.lower, rel=1e-9)


def test_receding_search_with_no_binding_budget_is_optimal_and_reuses_its_graphs():
    """With a budget that lets every search close, the controller is an optimal policy
    whether it keeps its graphs or not (its exact value is V*), and keeping them leaves
    fewer states to expand."""
    optimum = _optimum(TINY, "2min")
    kept, fresh = _receding(24, UNLIMITED), _receding(24, UNLIMITED, reuse=False)
    assert forward_value(kept).reward == pytest.approx(optimum, rel=1e-9)
    assert forward_value(fresh).reward == pytest.approx(optimum, rel=1e-9)
    assert kept.searches == fresh.searches and kept.reused > 0 and fresh.reused == 0
    assert kept.expansions < fresh.expansions


def test_receding_search_forgets_the_oldest_kept_graphs_beyond_its_limit(monkeypatch):
    """Beyond KEPT_STATES the oldest kept graphs go (their states are searched afresh):
    the decisions stay those of searches of the states, the value and the runs seeded."""
    import uvcheck.bounded.search as search
    monkeypatch.setattr(search, "KEPT_STATES", 0)
    controller = _receding(24, UNLIMITED)
    run = simulate(controller.world.arrays, Executor(controller), 50, np.random.default_rng(3))
    assert len(controller.graphs) <= 1 and controller.reused > 0
    assert forward_value(controller).reward == pytest.approx(_optimum(TINY, "2min"), rel=1e-9)
    again = _receding(24, UNLIMITED)
    rerun = simulate(again.world.arrays, Executor(again), 50, np.random.default_rng(3))
    assert np.array_equal(run.rewards, rerun.rewards)


def test_receding_search_repeats_for_a_seed_and_keeps_its_value():
    """The same command gives the same numbers; its exact value is the simulated mean's
    (within sampling error) with a budget that binds."""
    first = api.simulate(TINY, "2min", runs=300, seed=4, receding=3)
    second = api.simulate(TINY, "2min", runs=300, seed=4, receding=3)
    assert first.summary == second.summary and first.exact == second.exact
    assert first.exact is not None
    assert abs(first.summary["mean"] - first.exact) < 4 * first.summary["sem"]


# ---- the fallback off the tour -------------------------------------------------------------
CORRIDOR = TWO_SHELVES.replace("node base; node a; node b;", "node base; node hall; node a; node b;"
                               ).replace("edge base -- a : {10 s: 0.6, 20 s: 0.4};",
                                         "edge base -- hall : 10 s;\n  edge hall -- a : 5 s;\n"
                                         "  edge hall -- b : 20 s;")


def test_the_tour_taken_over_off_its_tour_walks_to_the_nearest_stop(tmp_path):
    """At a corridor node the tour's own controller stops (worth 0); taken over from
    anywhere it walks to the nearest stop first: worth what the tour is worth from there,
    and the same as the tour from the start (which is a stop)."""
    from uvcheck.execution.controllers import TourFromAnywhere
    mission = api.load(_written(tmp_path, CORRIDOR))
    tour = _tour(mission, 12)
    anywhere = TourFromAnywhere(tour)
    hall = [n.name for n in mission.nodes].index("hall")
    a = [n.name for n in mission.nodes].index("a")
    assert values_from(tour, [0], [hall], [[0, 0]], [0])[0] == 0.0
    from_hall = values_from(anywhere, [0], [hall], [[0, 0]], [0])[0]
    # one step to a, where the tour's policy takes over with the difficulty drawn at a
    draws = np.array(mission.tasks[0].difficulty, float)
    at_a = values_from(tour, [1, 1], [a, a], [[0, 0]] * 2, [0, 1]) @ (draws / draws.sum())
    assert from_hall == pytest.approx(at_a, rel=1e-12) and from_hall > 0
    assert forward_value(anywhere).reward == pytest.approx(forward_value(tour).reward,
                                                           rel=1e-12)
    assert layout_value(anywhere) == pytest.approx(forward_value(anywhere).reward, rel=1e-12)


@pytest.mark.parametrize("seconds", [30, 60])
def test_unlimited_search_is_the_exact_optimum_with_a_corridor(tmp_path, seconds):
    path = _written(tmp_path, CORRIDOR)
    job = api.prepare(path, f"{seconds}s", None, "I-AD-FN")
    answer = certify(job.mission, job.horizon_steps, max_states=UNLIMITED)
    assert answer.lower.value == pytest.approx(_optimum(path, f"{seconds}s"), rel=1e-9,
                                               abs=1e-12)
    assert answer.gap < 1e-9
    policy = answer.certified.search.policy
    assert layout_value(policy) == pytest.approx(answer.lower.value, rel=1e-10, abs=1e-12)


@pytest.mark.parametrize("edit, message", [
    (lambda text: text.replace("# model: uv_tiny", "# model: other"), "is for model 'other'"),
    (lambda text: text + text.splitlines()[-1].rsplit(",", 1)[0] + ",stop\n",
     "give one state two different actions"),
    (lambda text: text + "999,base,0,0,0,0,0,0,low,stop\n", "a time after the file's bound"),
    (lambda text: text.replace("level.shelf1,", "level.shelf9,"), "expected the columns")])
def test_a_searched_policy_file_is_checked_like_any_other(tmp_path, edit, message):
    out = tmp_path / "searched.csv"
    CliRunner().invoke(main, ["policy", TINY, "-T", "2min", "--engine", "bounded", "--states",
                              "30", "--out", str(out)], catch_exceptions=False)
    assert not out.read_text().splitlines()[-1].startswith("tau")  # it has rows
    out.write_text(edit(out.read_text()))
    result = CliRunner().invoke(main, ["simulate", TINY, "--policy", str(out), "--runs", "5"])
    assert result.exit_code == 2 and message in result.output, result.output
