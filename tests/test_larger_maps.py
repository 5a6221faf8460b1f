"""FN against TSP on larger maps (`uvcheck experiment larger-maps`), at small sizes."""

import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck import larger_maps as lm
from uvcheck.api import load
from uvcheck.cli import main
from uvcheck.sweeps import SHIPPED
from uvcheck.sweeps.spec import load_spec

REPO = Path(__file__).resolve().parent.parent


def test_maps_of_each_size_and_the_strands_library_up_to_its_ten_tasks(tmp_path):
    cases = lm.write_maps(tmp_path / "maps", sizes=(3, 12))
    assert [(c.kind, c.tasks, c.path is not None) for c in cases] == [
        ("library", 3, True), ("strands", 3, True), ("library", 12, True),
        ("strands", 12, False)]
    assert cases[-1].reason == "strands_library.tmap2.yaml has 10 task locations, not 12"
    assert [len(load(c.path).tasks) for c in cases[:3]] == [3, 3, 12]


@pytest.mark.slow
def test_fn_against_tsp_on_three_tasks(tmp_path):
    result = lm.larger_maps(tmp_path / "out", runs=60, seed=2, sizes=(3,))
    assert len(result.cells) == 2 * 3 * len(lm.ROWS)
    for case in result.cases:
        for b in range(3):
            for family in lm.FAMILIES:
                gap, how = result.gap(case, family, b)
                assert how == "exact"
                fn = result.cell(case, f"{family}-FN", b)
                assert fn.configurations > 0  # the policy model's, in its layout
                # I-AD-FN is the world's optimum: no TSP policy does better in the world
                if family == "I-AD":
                    assert gap >= -1e-9 and fn.exact == fn.policy_value
                p = result.ks(case, family, b)
                assert p is not None and 0 <= p <= 1
    text = lm.format_larger_maps(result)
    assert "Out of reach (0):" in text and "library      3  α1 = 1" in text
    csv_path, png_path = lm.write_larger_maps(result, tmp_path / "out")
    assert len(csv_path.read_text().splitlines()) == 1 + len(result.cells)
    assert png_path.read_bytes()[:4] == b"\x89PNG"


def test_beyond_the_budget_a_cell_is_out_of_reach_with_the_guards_estimate(tmp_path):
    result = lm.larger_maps(tmp_path / "out", runs=20, sizes=(3,), kinds=("library",),
                            max_memory=2_000_000, exact=False, bounded=False)
    gone = [c for c in result.cells if c.reason]
    assert gone and {c.row for c in gone} <= {"I-AD-FN", "I-ST-FN", "S-ST-FN"}
    for cell in gone:  # the need written with the digits that show it over the budget
        need, budget = re.search(r"about ([\d.]+) MB, more than the memory budget of "
                                 r"([\d.]+) MB", cell.reason).groups()
        assert float(budget) == 2 and float(need) > float(budget), cell.reason
    assert all(c.summary is not None for c in result.cells if c.row.endswith("TSP"))
    assert f"Out of reach ({len(gone)}):" in lm.format_larger_maps(result)


@pytest.mark.slow
def test_the_command_and_the_shipped_spec(tmp_path):
    out = CliRunner().invoke(main, ["experiment", "larger-maps", "--runs", "20", "--tasks",
                                    "2", "--maps", "strands", "--out-dir", str(tmp_path),
                                    "-q"])
    assert out.exit_code == 0, out.output
    assert "strands      2  α2 = α3 = 0.5" in out.output
    assert (tmp_path / "larger_maps.csv").exists()
    spec = load_spec(SHIPPED["larger_maps"])
    assert len(spec.models) == 10 and spec.simulate.runs == 1000
    assert [m.name for m in spec.models][:2] == ["library_10.uvm", "library_15.uvm"]


def test_other_strands_maps_are_named_by_their_file(tmp_path):
    aaf = REPO / "tests" / "data" / "real_maps" / "aaf_simulation.yaml"
    cases = lm.write_maps(tmp_path / "maps", sizes=(3, 90), kinds=("strands",),
                          strands_maps=(aaf,))
    assert [(c.kind, c.tasks, c.path is not None) for c in cases] == [
        ("aaf_simulation", 3, True), ("aaf_simulation", 90, False)]
    assert cases[1].reason == "aaf_simulation.yaml has 84 task locations, not 90"
    assert cases[0].path.name == "aaf_simulation_3.uvm"
    assert len(load(cases[0].path).tasks) == 3


def test_a_policy_is_evaluated_exactly_in_the_reachable_world_as_in_the_dense_one():
    # the world is built on the reachable layout (every configuration the horizon reaches
    # under any choice), so a fixed tour's exact value no longer needs the dense world
    from uvcheck.compiler.build import build
    from uvcheck.compiler.variants import WORLD, Variant
    from uvcheck.execution.controllers import Baseline, TranslatedPolicy
    from uvcheck.execution.evaluate import exact_value
    from uvcheck.execution.policies import optimal_policy
    from uvcheck.execution.world import WorldModel
    mission, steps = load(REPO / "models" / "uv_tiny.uvm"), 36
    reachable = WorldModel.of(mission, steps)
    dense = WorldModel.of(mission, steps, compiled=build(mission, steps, WORLD))
    assert reachable.compiled().layout == "reachable" and dense.compiled().layout == "dense"
    assert reachable.compiled().mdp.n_configs < dense.compiled().mdp.n_configs
    for name in ("I-AD-TSP", "S-ST-TSP", "I-ST-FN"):
        policy = optimal_policy(mission, steps, Variant.parse(name))
        values = [exact_value(TranslatedPolicy(w, policy)) for w in (reachable, dense)]
        assert values[0] == pytest.approx(values[1], rel=1e-12, abs=1e-12), name
    values = [exact_value(Baseline(w)) for w in (reachable, dense)]
    assert values[0] == pytest.approx(values[1], rel=1e-12, abs=1e-12)


@pytest.mark.slow
def test_out_of_exact_reach_the_certified_interval_holds_the_optimum(tmp_path):
    """Five task locations at α1 = 1 under a 1 MB budget: I-AD-FN is out of reach, so the
    bounded engine answers; its interval holds the exact engine's optimum (solved here
    with room), and its L is at least the tour's exact world value."""
    import json

    from uvcheck.api import check
    result = lm.larger_maps(tmp_path / "out", runs=20, sizes=(5,), kinds=("library",),
                            max_memory=1_000_000, bounds=(0,))
    (case,) = result.cases
    fn, tour = result.cell(case, "I-AD-FN", 0), result.cell(case, "I-AD-TSP", 0)
    assert fn.summary is None and fn.reason.startswith("I-AD-FN at 74 steps")
    low, high = fn.interval.lower.value, fn.interval.upper.value
    optimum = check(case.path, alpha="1,0,0", variant="I-AD-FN", count_states=False,
                    properties=('R{"reward"}max=? [ F "end" ]',)).values
    (optimum,) = optimum.values()
    assert low <= optimum + 1e-9 <= high + 2e-9
    assert low >= tour.exact - 1e-9 * tour.exact
    best = max(result.cell(case, f"{f}-TSP", 0).exact for f in lm.FAMILIES)
    assert result.interval_gap(case, 0) == pytest.approx((low - best, high - best))
    text = lm.format_larger_maps(result)
    assert f"[{low:.1f}, {high:.1f}]" in text and f"{100 * fn.interval.gap:.2f} %" in text
    csv_path, png_path = lm.write_larger_maps(result, tmp_path / "out")
    rows = {r["model"]: r for r in __import__("csv").DictReader(csv_path.open())}
    assert float(rows["I-AD-FN"]["certified_lower"]) == pytest.approx(low, rel=1e-5)
    assert rows["I-AD-FN"]["upper_how"] == fn.interval.upper.how
    assert rows["I-AD-TSP"]["certified_lower"] == ""
    data = json.loads(json.dumps(lm.larger_maps_json(result)))
    assert data["certified_ranges"][0]["fn_minus_best_tsp"] == pytest.approx(
        [low - best, high - best])
    assert png_path.read_bytes()[:4] == b"\x89PNG"


def test_maps_beyond_all_bounds_up_to_run_at_the_shortest_bound_only(tmp_path, monkeypatch):
    monkeypatch.setattr(lm, "ALL_BOUNDS_UP_TO", 2)
    result = lm.larger_maps(tmp_path / "out", runs=5, sizes=(2, 3), kinds=("library",),
                            exact=False, bounded=False)
    small, large = result.cases
    assert result.bounds_of(small) == [0, 1, 2] and result.bounds_of(large) == [0]
    assert len(result.cells) == 4 * len(lm.ROWS)
    text = lm.format_larger_maps(result)
    assert "library      3  α1 = 1" in text and "library      3  α1 = α2" not in text
    assert lm.larger_maps_png(result)[:4] == b"\x89PNG"


def test_the_command_writes_json(tmp_path):
    import json
    out = CliRunner().invoke(main, ["experiment", "larger-maps", "--runs", "5", "--tasks", "2",
                                    "--maps", "library", "--no-exact", "--json", "-q",
                                    "--out-dir", str(tmp_path)])
    assert out.exit_code == 0, out.output
    data = json.loads(out.stdout)
    assert len(data["cells"]) == 3 * len(lm.ROWS) and data["certified_ranges"] == []
    assert {"certified_lower", "certified_upper", "lower_how"} <= set(data["cells"][0])
    assert f"wrote {tmp_path / 'larger_maps.csv'}" in out.stderr
