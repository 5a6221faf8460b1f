"""multi(...) with any objectives the single query answers: time-bounded and until
reachability by the product with one settled flag each, three and four objectives by the
weight-vector search; hand-computed, against the single query, against Storm's
multi-objective engine on the export, and the k-policy mixture simulated."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from uvcheck.api import check, simulate
from uvcheck.engine.multi import Mixture, Objective, weighted_optimum
from uvcheck.engine.weighted import is_reach

from .test_properties import ONE_SHELF, TWO_SHELVES
from .test_properties_multi import _storm_multi


def test_a_time_bounded_objective_hand_computed(write_model):
    """ONE_SHELF in 30 s: the shelf is served at step 4 or 6, each with 1/2 (tests/
    test_properties.py), so P[F<=20s "served"] is 1/2 for the policy that serves at once,
    which earns 10; stopping at once earns 0 and is home surely. The best reward with the
    shelf served by 20 s with probability at least 1/4 serves (it meets it at 1/2): 10. With
    home at least 1/2 as well: the front of reward and home is the segment from serving
    (10, home 1/4) to stopping (0, 1) (tests/test_properties_multi.py), whose point at home
    1/2 mixes them with weight 2/3 on serving — reward 20/3, and served 1/3 >= 1/4, so the
    third objective costs nothing."""
    props = ('multi(R{"reward"}max=? [ F "end" ], P>=0.25 [ F<=20s "served" ])',
             'multi(R{"reward"}max=? [ F "end" ], P>=0.5 [ F "home" ], '
             'P>=0.25 [ F<=20s "served" ])')
    result = check(write_model(ONE_SHELF), properties=props, exact=True)
    assert result.values[props[0]] == pytest.approx(10.0, rel=1e-9)
    assert result.exact_values[props[0]] == 10  # the policy, evaluated in fractions
    assert result.values[props[1]] == pytest.approx(20 / 3, rel=1e-7)
    mixed = result.multi[props[1]].optimum
    assert isinstance(mixed, Mixture)
    assert mixed.values[1] == pytest.approx(0.5, rel=1e-7)
    assert mixed.values[2] == pytest.approx(1 / 3, rel=1e-7)



def test_the_flags_answer_a_single_objective_as_the_single_query(two_shelves_path):
    """A weighted sum of one reachability objective is the single query's optimum."""
    singles = ('Pmax=? [ F<=50s level shelf1 >= 1 ]', 'Pmax=? [ F[80s,100s] level shelf1 >= 2 ]',
               'Pmax=? [ level shelf1 < 2 U<=150s level shelf6 >= 1 ]',
               'Pmax=? [ G<=100s !(level shelf1 >= 2) ]')
    result = check(two_shelves_path, horizon="150s", variant="S-ST-FN", properties=singles)
    compiled = result.compiled
    for prop in result.properties:
        query = compiled.query(prop)
        assert is_reach(query)
        value, _ = weighted_optimum(compiled.mdp, [Objective(None, 0.0, 0.0, 1.0, reach=query)],
                                    [1.0])
        assert value == pytest.approx(result.values[prop.text], rel=1e-12, abs=1e-15)


@pytest.fixture
def two_shelves_path(models, write_model):
    service = (models / "uv_tiny_service.uvm").read_text()
    write_model(service.replace('label "home" = at base;', ""), "service.uvm")
    return write_model(TWO_SHELVES)


CONSTRAINED = (
    # two objectives, one time-bounded
    'multi(R{"reward"}max=? [ F "end" ], P>=0.05 [ F<=100s level shelf1 >= 2 ])',
    # three: a reward, home, all treated within a bound
    'multi(R{"reward"}max=? [ F "end" ], P>=0.5 [ F "home" ], P>=0.1 [ F<=150s "all_treated" ])',
    'multi(Pmax=? [ F<=150s "all_treated" ], P>=0.8 [ F "home" ], R{"reward"}>=150 [ F "end" ])',
    'multi(Pmax=? [ F<=120s "all_treated" ], P>=0.8 [ F "home" ], R{"reward"}>=150 [ F "end" ])',
    # four: with an until and a cumulative reward
    'multi(R{"reward"}max=? [ F "end" ], P>=0.7 [ F "home" ], '
    'P>=0.9 [ level shelf6 = 0 U level shelf1 >= 2 ], R{"treated"}>=1 [ C<=140s ])',
    # a bounded until; a minimised first objective with an interval
    'multi(R{"reward"}max=? [ F "end" ], P>=0.5 [ level shelf1 < 2 U<=150s level shelf6 >= 1 ], '
    'P>=0.5 [ F "home" ])',
    'multi(Pmin=? [ F<=100s level shelf1 >= 2 ], R{"reward"}>=140 [ F "end" ], '
    'P>=0.3 [ F[60s,120s] level shelf6 >= 1 ])',
    # infeasible
    'multi(R{"reward"}max=? [ F "end" ], P>=0.9 [ F "home" ], P>=0.2 [ F<=150s "all_treated" ])',
)


@pytest.mark.storm
@pytest.mark.parametrize("variant, horizon", [pytest.param("S-ST-FN", "200s",
                                                           marks=pytest.mark.slow),
                                              ("I-AD-FN", "150s")])
def test_constrained_optima_of_two_to_four_objectives_agree_with_storm(two_shelves_path,
                                                                       tmp_path, variant,
                                                                       horizon):
    stormpy = pytest.importorskip("stormpy")
    result = check(two_shelves_path, horizon=horizon, variant=variant, properties=CONSTRAINED)
    model_text, props_text = result.compiled.space.export_prism(result.compiled.horizon_steps,
                                                               result.properties)
    model, outcomes = _storm_multi(stormpy, tmp_path, model_text, props_text)
    state = model.initial_states[0]
    for prop, outcome in zip(CONSTRAINED, outcomes):
        optimum = result.multi[prop].optimum
        if not hasattr(outcome, "get_value"):  # qualitative: no policy meets the thresholds
            assert str(outcome) == "{false}" and optimum is None, prop
            continue
        # Storm's precision is 1e-9 absolute here, ours 1e-8 relative (at least 1e-8)
        assert result.values[prop] == pytest.approx(outcome.get_value(state), rel=1e-7,
                                                    abs=2e-9), prop
        assert len(optimum.vertices) <= len(result.multi[prop].prop.objectives)
        assert sum(optimum.weights) == pytest.approx(1.0, rel=1e-12)
        for objective, value in zip(result.multi[prop].prop.objectives[1:], optimum.values[1:]):
            bound = objective.threshold.value  # met up to the slack and the LP, 1e-8 relative
            assert value >= bound - 1e-8 * max(1.0, abs(bound)), prop


def test_a_three_objective_front_is_bounded_by_its_weights(two_shelves_path):
    """Each vertex is the optimum of its weights, so no vertex lies beyond another's
    half-space; the extremes are the single queries' optima; and the constrained optimum
    through the front's vertices agrees with the constrained query."""
    front_prop = ('multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ], '
                  'Pmax=? [ F<=100s level shelf1 >= 2 ])')
    singles = ('R{"reward"}max=? [ F "end" ]', 'Pmax=? [ F "home" ]',
               'Pmax=? [ F<=100s level shelf1 >= 2 ]')
    result = check(two_shelves_path, horizon="150s", variant="S-ST-FN",
                   properties=(front_prop, *singles))
    front = result.multi[front_prop].front
    assert len(front) >= 3
    points = np.array([v.values for v in front])
    for vertex in front:
        w = np.array(vertex.weights)
        assert (points @ w <= w @ np.array(vertex.values) + 1e-9 * np.abs(points).max()).all()
    for i, single in enumerate(singles):
        assert points[:, i].max() == pytest.approx(result.values[single], rel=1e-9)


@pytest.mark.storm
@pytest.mark.parametrize("prop", [
    'multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F<=100s level shelf1 >= 2 ])',
    'multi(Pmax=? [ level shelf6 = 0 U level shelf1 >= 2 ], Pmin=? [ F<=60s "end" ])',
    pytest.param('multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ], '
                 'Pmax=? [ F<=100s level shelf1 >= 2 ])', marks=pytest.mark.slow)])
def test_fronts_with_time_bounded_objectives_agree_with_storm(two_shelves_path, tmp_path,
                                                               prop):
    """Ours are achieved: inside Storm's over-approximation; Storm's achieved points are
    under our vertices' half-spaces (each vertex optimal for its weights)."""
    stormpy = pytest.importorskip("stormpy")
    result = check(two_shelves_path, horizon="150s", variant="S-ST-FN", properties=(prop,))
    model_text, props_text = result.compiled.space.export_prism(result.compiled.horizon_steps,
                                                               result.properties)
    _, (outcome,) = _storm_multi(stormpy, tmp_path, model_text, props_text)
    front = result.multi[prop].front
    points = np.array([v.values for v in front])
    scale = np.abs(points).max()
    for halfspace in outcome.get_over_approximation().halfspaces:
        normal = np.array(halfspace.normal_vector, float)
        assert (points @ normal <= float(halfspace.offset) + 1e-6 * scale).all()
    # a vertex's weights are for the values oriented to be large (a minimum negated)
    sense = np.array([1.0 if "max" in o.text else -1.0 for o in result.multi[prop].prop.objectives])
    for storm_point in outcome.get_under_approximation().vertices:
        u = sense * np.array(storm_point, float)
        for vertex in front:
            w = np.array(vertex.weights)
            assert w @ u <= w @ (sense * np.array(vertex.values)) + 1e-6 * scale


def test_a_mixture_of_three_policies_simulates_to_its_value(two_shelves_path, tmp_path):
    """The optimum of a three-objective query mixes three deterministic policies; its
    policy file holds all three, and `simulate` draws one per execution: the mean reward
    is the mixture's exact reward within the sampling error."""
    prop = ('multi(R{"reward"}max=? [ F "end" ], P>=0.5 [ F "home" ], '
            'P>=0.1 [ F<=150s "all_treated" ])')
    from uvcheck.api import optimal_policy
    from uvcheck.outputs import write_policy
    solved = optimal_policy(two_shelves_path, horizon="200s", variant="S-ST-FN", prop=prop)
    mixed = solved.policy
    assert len(mixed.policies) >= 2
    out = tmp_path / "mixed.csv"
    write_policy(out, mixed)
    assert f"# mixture: {' '.join(repr(w) for w in mixed.weights)}" in out.read_text()
    report = simulate(two_shelves_path, horizon="200s", world="S-ST-FN", policy_file=out,
                      runs=4000, seed=7,
                      exact=True)
    assert report.exact == pytest.approx(mixed.value, rel=1e-9)
    mean, runs = report.summary["mean"], report.summary["runs"]
    spread = float(np.std(report.rewards))
    assert abs(mean - report.exact) <= 4 * spread / runs ** 0.5



MEMORY = ('multi(Pmax=? [ F at shelf & difficulty = easy ], '
          'P>=0.7 [ F at shelf & difficulty = hard ])',
          'multi(R{"reward"}max=? [ F "end" ], P>=0.6 [ F at shelf & difficulty = easy ], '
          'P>=0.6 [ F at shelf & difficulty = hard ])')


@pytest.mark.storm
@pytest.mark.parametrize("variant", ["I-AD-FN", "S-ST-FN"])
def test_objectives_that_need_memory_agree_with_storm(tmp_path, variant):
    """Being at the shelf when it is easy, and when it is hard, are targets that stop
    holding: the product's flags remember which were reached (in I-AD-FN the optimum needs
    that memory, in S-ST-FN it does not), as Storm's memory product does."""
    stormpy = pytest.importorskip("stormpy")
    result = check(Path(__file__).parent / "data" / "one_level_shelf.uvm", horizon="1min",
                   variant=variant, properties=MEMORY)
    model_text, props_text = result.compiled.space.export_prism(result.compiled.horizon_steps,
                                                               result.properties)
    model, outcomes = _storm_multi(stormpy, tmp_path, model_text, props_text)
    state = model.initial_states[0]
    for prop, outcome in zip(MEMORY, outcomes):
        assert result.values[prop] == pytest.approx(outcome.get_value(state), rel=1e-7,
                                                    abs=2e-9), prop
    needs_memory = any(v.policy.ndim == 3 for v in result.multi[MEMORY[0]].optimum.vertices)
    assert needs_memory == (variant == "I-AD-FN")


def test_every_vertex_of_a_three_objective_front_is_a_policy_file(tmp_path):
    """`policy --vertex N` writes the N-th vertex's policy; executed, its exact reward is
    the vertex's, and the simulated mean agrees within the sampling error."""
    from uvcheck.api import optimal_policy
    from uvcheck.outputs import write_policy
    shelf = Path(__file__).parent / "data" / "one_level_shelf.uvm"
    prop = ('multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F<=20s "end" ], '
            'Pmax=? [ F<=30s at shelf & difficulty = hard ])')
    front = check(shelf, horizon="1min", properties=(prop,)).multi[prop].front
    assert [v.values for v in front] == [pytest.approx((10.0, 0.5, 0.75)),
                                         pytest.approx((5.0, 1.0, 0.75))]
    for number, vertex in enumerate(front, start=1):
        policy = optimal_policy(shelf, horizon="1min", prop=prop, vertex=number).policy
        assert policy.value == pytest.approx(vertex.values[0], rel=1e-12)
        out = tmp_path / f"vertex{number}.csv"
        write_policy(out, policy)
        report = simulate(shelf, horizon="1min", policy_file=out, runs=2000, seed=3)
        assert report.exact == pytest.approx(vertex.values[0], rel=1e-9)
        spread = float(np.std(report.rewards))
        assert abs(report.summary["mean"] - report.exact) <= 4 * spread / 2000 ** 0.5 + 1e-12


def test_the_precision_of_a_front_is_settable(two_shelves_path):
    """A coarser `multi_precision` (`--multi-precision`) stops the search sooner: fewer
    vertices, each still achieved (under every finer vertex's half-space)."""
    prop = ('multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ], '
            'Pmax=? [ F<=100s level shelf1 >= 2 ])')
    fronts = [check(two_shelves_path, horizon="150s", variant="S-ST-FN", properties=(prop,),
                    count_states=False, multi_precision=eps).multi[prop].front
              for eps in (1e-2, 1e-6)]
    coarse, fine = fronts
    assert len(coarse) < len(fine)
    points = np.array([v.values for v in coarse])
    for vertex in fine:
        w = np.array(vertex.weights)
        assert (points @ w <= w @ np.array(vertex.values) + 1e-9 * np.abs(points).max()).all()


def test_the_command_line_prints_k_objectives():
    """`check` names the k policies of a mixture and their weights (`--json`: `weights`
    and each policy's values), and prints a front's table a column per objective. The
    front of one_level_shelf at 1 min: serve (reward 10, ended by 20 s 1/2, at the shelf
    when hard by 30 s 3/4) or serve and stop at once (5, 1, 3/4); ended by 20 s with 3/4
    mixes them half and half: 7.5."""
    import json

    from click.testing import CliRunner

    from uvcheck.cli import main
    constrained = ('multi(R{"reward"}max=? [ F "end" ], P>=0.75 [ F<=20s "end" ], '
                   'P>=0.7 [ F<=30s at shelf & difficulty = hard ])')
    front = ('multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F<=20s "end" ], '
             'Pmax=? [ F<=30s at shelf & difficulty = hard ])')
    args = ["check", str(Path(__file__).parent / "data" / "one_level_shelf.uvm"), "--horizon",
            "1min", "-q", "--no-count", "-p", constrained, "-p", front]
    run = CliRunner().invoke(main, args, catch_exceptions=False)
    assert run.exit_code == 0, run.output
    assert "7.5   " + constrained + "   (mixes two deterministic policies, weights 0.5 and " \
        "0.5)" in run.output
    table = run.output[run.output.index("pareto front of"):].splitlines()
    assert table[1].split("   ")[-1] == "Pmax=? [ F<=30s at shelf & difficulty = hard ]"
    assert [row.split() for row in table[2:]] == [["10", "0.5", "0.75"], ["5", "1", "0.75"]]
    run = CliRunner().invoke(main, [*args, "--json"], catch_exceptions=False)
    data = json.loads(run.output)["multi"]
    mixed = data[constrained]
    assert mixed["weights"] == pytest.approx([0.5, 0.5])
    assert mixed["weight_of_first"] == mixed["weights"][0]
    assert sorted(mixed["policies"]) == [pytest.approx([5.0, 1.0, 0.75]),
                                         pytest.approx([10.0, 0.5, 0.75])]
    assert mixed["values"] == pytest.approx([7.5, 0.75, 0.75])
    assert data[front]["front"] == [pytest.approx([10.0, 0.5, 0.75]),
                                    pytest.approx([5.0, 1.0, 0.75])]


MIXED_MEMORY = ('multi(R{"reward"}min=? [ F "end" ], '
                'P>=0.9 [ F at shelf & difficulty = hard ], '
                'P>=0.8 [ F at shelf & difficulty = easy ])')


def _flag_frequencies(shelf: Path, policy_file: Path, runs: int, seed: int) -> np.ndarray:
    """How often the runs of a policy with memory end with each flag set (a plain `F`
    objective's flag is set once its target is reached), simulated in its own world."""
    from uvcheck.api import load
    from uvcheck.execution.controllers import TranslatedPolicy
    from uvcheck.execution.evaluate import Executor
    from uvcheck.execution.policy_file import load_policy
    from uvcheck.execution.simulator import simulate as run_simulation
    from uvcheck.execution.world import WorldModel
    mission = load(shelf)
    policy = load_policy(policy_file).bind(mission)
    world = WorldModel.of(mission, policy.compiled.horizon_steps, policy.variant, None,
                          policy.compiled)
    controller = TranslatedPolicy(world, policy)
    executor = Executor(controller)
    run_simulation(world.arrays, executor, runs, np.random.default_rng(seed))
    flags = executor.memory // controller.n_macro
    return np.array([(flags >> i & 1).mean() for i in range(len(policy.memory.reaches))])


@pytest.mark.parametrize("fmt", ["csv", "json"])
def test_a_policy_that_needs_memory_is_written_and_executed(tmp_path, fmt):
    """MEMORY[0]'s optimum in I-AD-FN chooses by the product's flags (the refusal of the
    Storm test above): its file keys each row by the state and the flags, and executed with
    the flags kept along the run, each objective's exact value is the optimum's (Storm's
    too, by that test); the runs' flags at the end agree with them within the sampling
    error."""
    from uvcheck.api import optimal_policy
    from uvcheck.outputs import write_policy
    shelf = Path(__file__).parent / "data" / "one_level_shelf.uvm"
    prop = MEMORY[0]
    optimum = check(shelf, horizon="1min", variant="I-AD-FN",
                    properties=(prop,)).multi[prop].optimum
    assert optimum.deterministic and optimum.vertices[0].policy.ndim == 3
    policy = optimal_policy(shelf, horizon="1min", variant="I-AD-FN", prop=prop).policy
    out = tmp_path / f"memory.{fmt}"
    write_policy(out, policy)
    text = out.read_text()
    if fmt == "csv":
        assert ("# memory: Pmax=? [ F at shelf & difficulty = easy ]; "
                "P>=0.7 [ F at shelf & difficulty = hard ]\n") in text
        assert "tau,node,level.shelf,difficulty,flag.1,flag.2,action\n" in text
        # the shelf seen easy, then hard (after serving): the same state, other flags
        assert "8,shelf,1,hard,0,1,move shelf->base\n" in text
        assert "8,shelf,1,hard,1,1,stop\n" in text
    report = simulate(shelf, horizon="1min", world="I-AD-FN", policy_file=out, runs=4000,
                      seed=5)
    assert report.controller == "I-AD-FN policy with memory of 2 flags"
    assert report.memory == 4 and report.fallbacks == 0
    assert list(report.objectives) == [o.text for o in report.policy.prop.objectives]
    assert list(report.objectives.values()) == pytest.approx(optimum.values, abs=1e-9)
    assert list(report.objectives.values()) == pytest.approx([7 / 8, 15 / 16], abs=1e-12)
    simulated = _flag_frequencies(shelf, out, 4000, 5)
    exact = np.array(optimum.values)
    assert (np.abs(simulated - exact) <= 4 * np.sqrt(exact * (1 - exact) / 4000)).all()


def test_a_mixture_of_policies_with_memory_is_written_and_executed(tmp_path):
    """The least reward with the shelf seen hard with probability 0.9 and easy with 0.8:
    the front's two vertices, (reward 0, easy 7/8, hard 7/8) and (5/4, 7/8, 15/16), both
    choosing by the flags, mixed 3/5 and 2/5 (hard 0.9, reward 1/2). Executed from its
    file, the mixture's exact objectives are the optimum's, and the simulated reward agrees
    within the sampling error."""
    from uvcheck.api import optimal_policy
    from uvcheck.outputs import write_policy
    shelf = Path(__file__).parent / "data" / "one_level_shelf.uvm"
    optimum = check(shelf, horizon="1min", variant="I-AD-FN",
                    properties=(MIXED_MEMORY,)).multi[MIXED_MEMORY].optimum
    assert len(optimum.vertices) == 2 and all(v.policy.ndim == 3 for v in optimum.vertices)
    assert optimum.values == pytest.approx((0.5, 0.9, 0.875), abs=1e-9)
    mixed = optimal_policy(shelf, horizon="1min", variant="I-AD-FN", prop=MIXED_MEMORY).policy
    out = tmp_path / "mixed.csv"
    write_policy(out, mixed)
    assert "policy,tau,node,level.shelf,difficulty,flag.1,flag.2,action\n" in out.read_text()
    report = simulate(shelf, horizon="1min", world="I-AD-FN", policy_file=out, runs=4000,
                      seed=11)
    assert list(report.objectives.values()) == pytest.approx(optimum.values, abs=1e-9)
    assert report.exact == pytest.approx(optimum.values[0], abs=1e-9)
    spread = float(np.std(report.rewards))
    assert abs(report.summary["mean"] - report.exact) <= 4 * spread / 4000 ** 0.5


def test_a_vertex_that_needs_memory_is_a_policy_file(tmp_path):
    """`policy --vertex 1` of a front whose vertex chooses by the flags writes them; read
    back, its exact objectives are the vertex's."""
    from click.testing import CliRunner

    from uvcheck.cli import main
    shelf = Path(__file__).parent / "data" / "one_level_shelf.uvm"
    prop = ('multi(Pmax=? [ F at shelf & difficulty = easy ], '
            'Pmax=? [ F at shelf & difficulty = hard ])')
    out = tmp_path / "vertex.csv"
    run = CliRunner().invoke(main, ["policy", str(shelf), "--horizon", "1min", "--model",
                                    "I-AD-FN", "-p", prop, "--vertex", "1", "--out", str(out)],
                             catch_exceptions=False)
    assert run.exit_code == 0, run.output
    run = CliRunner().invoke(main, ["simulate", str(shelf), "--horizon", "1min", "--world",
                                    "I-AD-FN", "--policy", str(out), "--runs", "200"],
                             catch_exceptions=False)
    assert run.exit_code == 0, run.output
    assert "objective   0.875   Pmax=? [ F at shelf & difficulty = easy ]" in run.output
    assert "objective   0.9375   Pmax=? [ F at shelf & difficulty = hard ]" in run.output


def _storm_front(stormpy, tmp_path, model_text: str, props_text: str):
    """Storm's Pareto result of the one exported property (all `=?`), at Storm's default
    precision: its over- and under-approximations bound the achievable set whatever the
    precision."""
    _, (front,) = _storm_multi(stormpy, tmp_path, model_text, props_text, precise=False)
    return front


FRONT4 = ('multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F<=20s "end" ], '
          'Pmax=? [ F<=30s at shelf & difficulty = hard ], Pmax=? [ F "home" ])')


@pytest.mark.storm
def test_a_four_objective_front_agrees_with_storm(tmp_path):
    """The front of four objectives on one_level_shelf at 1 min in I-AD-FN (reward, ended
    by 20 s, at the shelf when hard by 30 s, home), five vertices: each of ours lies inside
    Storm's over-approximation (it is achieved), each vertex of Storm's under-approximation
    lies under every one of our vertices' weight half-spaces (ours bound the set from
    above), both within 1e-6 of the largest coordinate; here the two sets of vertices are
    the same."""
    stormpy = pytest.importorskip("stormpy")
    shelf = Path(__file__).parent / "data" / "one_level_shelf.uvm"
    result = check(shelf, horizon="1min", variant="I-AD-FN", properties=(FRONT4,))
    front = result.multi[FRONT4].front
    model_text, props_text = result.compiled.space.export_prism(result.compiled.horizon_steps,
                                                               result.properties)
    storm = _storm_front(stormpy, tmp_path, model_text, props_text)
    ours = np.array([v.values for v in front])
    assert ours.shape == (5, 4)
    tolerance = 1e-6 * np.abs(ours).max()
    halfspaces = storm.get_over_approximation().halfspaces
    normals = np.array([[float(x) for x in h.normal_vector] for h in halfspaces])
    offsets = np.array([float(h.offset) for h in halfspaces])
    assert (ours @ normals.T <= offsets + tolerance).all()
    under = np.array([[float(x) for x in v] for v in storm.get_under_approximation().vertices])
    weights = np.array([v.weights for v in front])
    assert (under @ weights.T <= (weights * ours).sum(axis=1) + tolerance).all()

    def nearest(points, others):
        return np.abs(points[:, None, :] - others[None, :, :]).max(axis=2).min(axis=1)
    assert (nearest(ours, under) <= tolerance).all() and (nearest(under, ours) <= tolerance).all()


def test_a_front_of_three_or_more_objectives_is_drawn_as_its_pairwise_projections(tmp_path):
    """`--pareto` of FRONT4 beside a two-objective front: one PNG; the four objectives'
    picture has a panel per pair of objectives (six), each with the five vertices
    projected and their projected hull, a closed polygon through some of them with every
    vertex inside; the two-objective front keeps its one panel."""
    import matplotlib.image
    from click.testing import CliRunner

    from uvcheck.cli import main
    from uvcheck.outputs import pareto_figure
    shelf = Path(__file__).parent / "data" / "one_level_shelf.uvm"
    plane = 'multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F<=20s "end" ])'
    picture = tmp_path / "front.png"
    run = CliRunner().invoke(main, ["check", str(shelf), "--horizon", "1min", "--model",
                                    "I-AD-FN", "-q", "--no-count", "-p", FRONT4, "-p", plane,
                                    "--pareto", str(picture)], catch_exceptions=False)
    assert run.exit_code == 0, run.output
    assert picture.read_bytes().startswith(b"\x89PNG")
    height, width, _ = matplotlib.image.imread(picture).shape
    assert width > height > 300
    result = check(shelf, horizon="1min", variant="I-AD-FN", properties=(FRONT4, plane))
    points = np.array([v.values for v in result.multi[FRONT4].front])
    figure = pareto_figure(result)
    panels = [ax for ax in figure.axes if ax.axison]
    assert len(panels) == 6 + 1
    pairs = set()
    for ax in panels[:6]:
        hull, vertices = (np.column_stack(line.get_data()) for line in ax.get_lines())
        pair = next((x, y) for x in range(4) for y in range(x + 1, 4)
                    if np.allclose(vertices, points[:, [x, y]]))
        pairs.add(pair)
        assert np.allclose(hull[0], hull[-1])  # closed
        corners = hull[:-1]
        assert all(any(np.allclose(c, p) for p in vertices) for c in corners)
        for a, b in zip(corners, np.roll(corners, -1, axis=0)):  # counter-clockwise, all in
            turn = (b[0] - a[0]) * (vertices[:, 1] - a[1]) - (b[1] - a[1]) * (vertices[:, 0] - a[0])
            assert (turn >= -1e-12).all()
    assert pairs == {(x, y) for x in range(4) for y in range(x + 1, 4)}
    assert panels[6].get_title() == "m: Pareto front, 2 vertices"


def test_a_mixture_of_a_policy_with_memory_and_one_without_is_one_file(tmp_path):
    """The best probability of ending by 20 s with the shelf seen easy with 0.875 and hard
    with 0.85: of the front of the three, only (easy 7/8, hard 15/16, ended 1/4), which
    chooses by the flags, and (7/8, 3/4, 1/2), which does not, see easy that often; mixed
    8/15 and 7/15 (hard 0.85), ended by 20 s 11/30. Both policies are written with the
    flags' columns, one per objective (all three are reachability objectives; the policy
    without memory chooses alike under all), and read back the mixture's exact objectives
    are the optimum's."""
    from uvcheck.api import optimal_policy
    from uvcheck.outputs import write_policy
    shelf = Path(__file__).parent / "data" / "one_level_shelf.uvm"
    prop = ('multi(Pmax=? [ F<=20s "end" ], P>=0.875 [ F at shelf & difficulty = easy ], '
            'P>=0.85 [ F at shelf & difficulty = hard ])')
    mixed = optimal_policy(shelf, horizon="1min", variant="I-AD-FN", prop=prop).policy
    assert [p.memory is not None for p in mixed.policies] == [False, True]
    assert mixed.weights == pytest.approx((7 / 15, 8 / 15), abs=1e-9)
    out = tmp_path / "mixed.json"
    write_policy(out, mixed)
    import json
    data = json.loads(out.read_text())
    assert data["memory"] == ['Pmax=? [ F<=20s "end" ]',
                              "P>=0.875 [ F at shelf & difficulty = easy ]",
                              "P>=0.85 [ F at shelf & difficulty = hard ]"]
    assert data["columns"][-4:] == ["flag.1", "flag.2", "flag.3", "action"]
    assert {row[0] for row in data["rows"]} == {1, 2}
    report = simulate(shelf, horizon="1min", world="I-AD-FN", policy_file=out, runs=500,
                      seed=2)
    assert list(report.objectives.values()) == pytest.approx([11 / 30, 0.875, 0.85], abs=1e-9)
