"""The reachable free-navigation layout: the same model as the dense one, over what a time
bound reaches only (compiler/spaces/reachable.py, compiler/spaces/free_navigation_reachable.py,
engine/prefix.py)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from uvcheck.api import check, load
from uvcheck.cli import main
from uvcheck.compiler.build import build
from uvcheck.compiler.spaces.base import ChoiceKind
from uvcheck.compiler.spaces.free_navigation_reachable import dense_configs
from uvcheck.compiler.spaces.level_keys import KeyCodec
from uvcheck.compiler.spaces.reachable import Explorer, SolveNeeds, explore
from uvcheck.compiler.variants import Variant
from uvcheck.engine.reachability import model_size
from uvcheck.errors import BudgetError

FREE_NAVIGATION = ["I-AD-FN", "I-ST-FN", "I-ND-FN", "S-ST-FN", "S-ND-FN"]

# The generated floors' service, shipped with the models.
SERVICE = (Path(__file__).resolve().parent.parent / "models" / "ring_service.uvm"
           ).read_text(encoding="utf-8")


def ring_model(n: int, seed: int = 1) -> str:
    """A ring of n shelves around a base, spokes to every fourth shelf, edges of 2-4 s
    (some uncertain), a short uv_tiny-style service, time step 1 s."""
    rng = np.random.default_rng(seed)
    lines = ['model "ring" { time_step = 1 s; }', SERVICE, "map {", "  node base;"]
    lines += [f"  node s{i};" for i in range(n)] + ["  start base;"]
    for i in range(n):
        p = rng.dirichlet([2, 2, 2]).round(3)
        lines.append(f"  task s{i} uv difficulty {{low: {p[0]}, medium: {p[1]}, "
                     f"high: {round(1 - p[0] - p[1], 3)}}};")
    for i in range(n):
        a, b = rng.integers(2, 5, size=2)
        travel = f"{{{a} s: 0.7, {a + b} s: 0.3}}" if i % 3 == 0 else f"{a} s"
        lines.append(f"  edge s{i} -- s{(i + 1) % n} : {travel};")
    lines += [f"  edge base -- s{i} : {rng.integers(2, 5)} s;" for i in range(0, n, 4)]
    lines += ["}", 'label "home" = at base;',
              'property "best" = R{"reward"}max=? [ F "end" ];',
              'property "home" = Pmax=? [ F "home" ];']
    return "\n".join(lines) + "\n"


def dense_and_reachable(path, horizon, variant):
    dense = check(path, horizon=horizon, variant=variant, layout="dense")
    reachable = check(path, horizon=horizon, variant=variant, layout="reachable")
    assert dense.compiled.layout == "dense" and reachable.compiled.layout == "reachable"
    return dense, reachable


def assert_same(dense, reachable):
    assert dense.size == reachable.size
    assert dense.values.keys() == reachable.values.keys()
    for name, value in dense.values.items():
        assert reachable.values[name] == pytest.approx(value, rel=1e-12, abs=1e-12), name


MODELS = Path(__file__).resolve().parent.parent / "models"
SHIPPED = [p.relative_to(MODELS).as_posix() for p in sorted(MODELS.glob("*.uvm"))
           + sorted(MODELS.glob("maps/*.uvm")) if "map {" in p.read_text()]  # not includes
DENSE_AT_MOST = 200_000  # configurations: beyond, the dense layout is too slow for a test


@pytest.mark.parametrize("variant", FREE_NAVIGATION)
@pytest.mark.parametrize("model", SHIPPED)
def test_dense_and_reachable_agree_on_every_shipped_model(models, model, variant):
    mission = load(models / model)
    horizons = ["37s", "150s"] if mission.time_step >= 5 else ["40s"]
    for horizon in horizons:
        if dense_configs(mission, Variant.parse(variant)) > DENSE_AT_MOST:
            result = check(models / model, horizon=horizon, variant=variant)
            assert result.compiled.layout == "reachable" and result.values
            continue
        assert_same(*dense_and_reachable(models / model, horizon, variant))


def test_values_and_policy_ties_agree_at_every_pair_after_earliest_arrival(models):
    """At every (c, τ) with τ ≥ e(c) the reachable sweep computes the dense layout's value,
    so the policies (ties: the first optimal choice, same slots) are the same."""
    from uvcheck.compiler.spaces.free_navigation import FreeNavigationSpace
    from uvcheck.execution.policies import optimal_policy
    mission, variant, horizon = load(models / "uv_tiny.uvm"), Variant.parse("S-ST-FN"), 30
    dense, reachable = (build(mission, horizon, variant, layout=layout)
                        for layout in ("dense", "reachable"))
    assert dense.mdp.action_names == reachable.mdp.action_names
    p_dense = optimal_policy(mission, horizon, variant, compiled=dense)
    p_reach = optimal_policy(mission, horizon, variant, compiled=reachable)
    assert p_reach.value == pytest.approx(p_dense.value, rel=1e-12)
    f, layout = reachable.mdp.factors, explore(mission, variant, horizon)
    assert (layout.lookup(f["node"], f["levels"], np.maximum(f["difficulty"], 0), f["served"])
            == np.arange(reachable.mdp.n_configs)).all()
    dl = FreeNavigationSpace.of(mission, variant)
    node = f["node"].astype(np.int64)
    same = dl.config(node, f["levels"].astype(np.int64) @ dl.strides,
                     np.maximum(f["difficulty"], 0), f["served"].astype(np.int64))
    for name in ("node", "difficulty", "served"):
        assert (dense.mdp.factors[name][same] == f[name]).all()
    for tau in range(horizon + 1):
        seen = reachable.mdp.earliest <= tau
        assert (p_reach.table.choice[tau][seen] == p_dense.table.choice[tau][same[seen]]).all()


@pytest.mark.storm
@pytest.mark.parametrize("variant", FREE_NAVIGATION)
@pytest.mark.parametrize("n, horizon", [(10, "25s"), (20, "20s")])
def test_generated_maps_agree_with_storm(write_model, storm_solve, n, horizon, variant):
    path = write_model(ring_model(n))
    result = check(path, horizon=horizon, variant=variant, layout="reachable")
    model_text, props_text = result.compiled.space.export_prism(result.compiled.horizon_steps,
                                                               result.properties)
    values, counts = storm_solve(model_text, props_text, [p.name for p in result.properties])
    for name, ours in result.values.items():
        assert ours == pytest.approx(values[name], rel=1e-9, abs=1e-12), name
    assert (result.size.states, result.size.choices, result.size.transitions) == counts


def test_a_200_task_map_solves_under_free_navigation(write_model):
    path = write_model(ring_model(200))
    result = check(path, horizon="15s", variant="I-AD-FN")
    assert result.compiled.layout == "reachable"
    assert result.compiled.mdp.factors["levels"].shape[1] == 200
    assert result.values["best"] > 0 and result.values["home"] == 1.0
    assert result.size.states > 1000


def test_a_level_vector_wider_than_64_bits(write_model):
    codec = KeyCodec.of([4] * 200, n_nodes=201, n_codes=4)
    assert codec.n_words == 7  # 400 level bits, 32 a word; the header in the last one's rest
    levels = np.random.default_rng(0).integers(0, 4, size=(50, 200))
    keys = codec.encode(np.arange(50), np.arange(50) % 4, np.arange(50) % 2, levels)
    assert (codec.levels(keys) == levels).all()
    node, code, served = codec.header(keys)
    assert (node == np.arange(50)).all() and (code == np.arange(50) % 4).all()
    assert (codec.level(codec.raised(keys, 199, 1), 199)
            == (levels[:, 199] + 1) % 4).all()  # (a level of 3 is never raised)
    # 40 shelves at 2 bits and the header: two words; the dense layout would need 4^40.
    path = write_model(ring_model(40))
    result = check(path, horizon="12s", variant="I-ST-FN")
    assert result.compiled.layout == "reachable" and result.values["best"] > 0
    assert result.compiled.mdp.factors["levels"].shape == (result.compiled.mdp.n_configs, 40)
    assert explore(load(path), Variant.parse("I-ST-FN"), 12).codec.n_words == 2


def test_the_guard_stops_the_exploration_with_the_count_and_a_way_out(models):
    mission = load(models / "uv_tiny.uvm")
    with pytest.raises(BudgetError) as caught:
        build(mission, 120, None, max_memory=60_000_000, layout="reachable",
              needs=SolveNeeds(policy=False))  # (as the check: its properties read levels)
    assert str(caught.value) == (
        "I-AD-FN at 120 steps: the exploration met 59,543 reachable configurations by step "
        "104, which need about 61 MB, more than the memory budget of 60 MB "
        "(--max-memory); a simpler model that fits: I-AD-TSP (under 1 MB), I-ST-TSP (under "
        "1 MB), S-ST-TSP (under 1 MB); or a horizon of at most 103 steps (515 s)")
    result = CliRunner().invoke(main, [str(models / "uv_tiny.uvm"), "--horizon", "10min",
                                       "--max-memory", "60MB"])
    assert result.exit_code == 2
    assert result.stderr == ("uvcheck: error: " + str(caught.value) + "; --engine bounded "
                             "gives a certified interval on the I-AD-FN optimum\n")


@pytest.mark.parametrize("variant", FREE_NAVIGATION)
def test_the_guard_counts_the_choices_and_entries_the_build_makes(write_model, variant):
    # The guard's estimate is made of the exploration's counts: they must be the model's.
    path = write_model(ring_model(10), "ring.uvm")
    mission = load(path)
    explorer = Explorer(mission, Variant.parse(variant), 25)
    explorer.start()
    for tau in range(26):
        explorer.step(tau)
    size, layout = explorer.size(), explorer.layout()
    compiled = build(mission, 25, Variant.parse(variant), layout="reachable")
    mdp = compiled.mdp
    assert (size.configs, size.chance) == (mdp.n_configs, mdp.n_chance) == (
        layout.n_configs, layout.n_chance)
    assert size.choices == mdp.n_choices
    serve = np.flatnonzero(compiled.actions.kind == ChoiceKind.SERVE)
    assert size.serves == np.isin(mdp.choice_actions, serve).sum()
    assert size.entries == mdp.outcomes.nnz
    assert size.draws == mdp.chance.nnz


def test_auto_takes_dense_where_nearly_everything_is_reachable(models):
    long = check(models / "uv_tiny.uvm", horizon="30min", count_states=False)
    short = check(models / "uv_tiny.uvm", horizon="2min", count_states=False)
    assert long.compiled.layout == "dense" and short.compiled.layout == "reachable"


def test_json_says_which_layout_ran(models):
    for layout in ("dense", "reachable"):
        result = CliRunner().invoke(main, [str(models / "uv_tiny.uvm"), "--horizon", "1min",
                                           "--json", "--layout", layout])
        assert json.loads(result.stdout)["layout"] == layout


@pytest.mark.parametrize("variant", ["I-ST-TSP", "S-AD-TSP", "I-AD-TSP"])
def test_tsp_models_have_the_dense_layout_and_say_so(models, variant):
    """A fixed tour numbers every (stop, level, difficulty): auto and dense both give the
    dense layout, --json says so, and forcing the reachable one is a clear error."""
    runs = {}
    for layout in ("auto", "dense"):
        result = CliRunner().invoke(main, [str(models / "uv_tiny.uvm"), "--horizon", "5min",
                                           "--model", variant, "--json", "--layout", layout])
        assert result.exit_code == 0, result.output
        runs[layout] = json.loads(result.stdout)
        assert runs[layout]["layout"] == "dense"
    assert runs["auto"]["values"] == runs["dense"]["values"]
    refused = CliRunner().invoke(main, [str(models / "uv_tiny.uvm"), "--horizon", "5min",
                                        "--model", variant, "--layout", "reachable"])
    assert refused.exit_code == 2
    assert "has only the dense layout" in refused.stderr


def test_unreachable_factors_have_no_configuration(models):
    mission = load(models / "uv_tiny.uvm")
    layout = explore(mission, Variant.parse("I-AD-FN"), 12)
    top = np.full((1, len(mission.tasks)), 3)
    assert layout.lookup([0], top, [0], [0])[0] == -1
    assert layout.lookup([0], np.zeros_like(top), [0], [0])[0] == 0  # the start
    assert layout.lookup([99], np.zeros_like(top), [0], [0])[0] == -1
    assert (model_size(build(mission, 12, layout="reachable").mdp)
            == model_size(build(mission, 12).mdp))


def test_policy_and_simulate_work_where_only_the_reachable_layout_fits(models, tmp_path):
    """library_20 under I-AD-FN has 4^20 dense level combinations: its policy is solved,
    written, read back and executed in the reachable layout, and the exact value of the
    executed policy is the policy's own value."""
    path, out = models / "maps" / "library_20.uvm", tmp_path / "p.csv"
    runner = CliRunner()
    written = runner.invoke(main, ["policy", str(path), "--model", "I-AD-FN", "-T", "3min",
                                   "--out", str(out), "--json"], catch_exceptions=False)
    assert written.exit_code == 0, written.output
    value = json.loads(written.stdout)["value"]  # stderr names the file written
    assert value == pytest.approx(199.8680418594, rel=1e-10)  # what Storm gives on the export
    ran = runner.invoke(main, ["simulate", str(path), "--policy", str(out), "--runs", "50",
                               "--seed", "2", "--json"], catch_exceptions=False)
    assert ran.exit_code == 0, ran.output
    report = json.loads(ran.output)
    assert report["exact"] == pytest.approx(value, rel=1e-12) and report["fallbacks"] == 0
