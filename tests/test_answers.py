"""One typed answer per property (`uvcheck.answers`), and what the command line shows of it:
values against hand-computed ones, n/a for a property the planning model cannot answer
(never a failure of the others), a threshold's verdict with the optimum that decides it,
multi-objective fronts and optima, exact values."""
from __future__ import annotations

import json
import math
from fractions import Fraction

import pytest
from click.testing import CliRunner

from uvcheck.answers import SWEEP, answer, answers, question
from uvcheck.api import check, prepare
from uvcheck.cli import main
from uvcheck.errors import ModelError

from .test_properties import ONE_SHELF

# ONE_SHELF: one shelf served for reward 10; the way there takes 10 s or 20 s (1/2 each),
# the service 10 s, the horizon 30 s: serving always finishes in time, stopping at once
# never serves. So Rmax = 10, Pmax(served) = 1 and Pmin(served) = 0, by hand.
MODEL = ONE_SHELF + 'label "all_d90" = all levels >= 1;\n'
REWARD = 'R{"reward"}max=? [ F "end" ]'
ALL_D90 = 'Pmax=? [ F "all_d90" ]'
THRESHOLD = 'P>=0.9 [ F "all_d90" ]'


def job_of(write_model, *properties, variant=None):
    return prepare(write_model(MODEL), properties=properties, variant=variant)


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


# ---- the answer as data ---------------------------------------------------------------------
def test_a_value_with_its_interval_solution_and_exact_value(write_model):
    job = job_of(write_model, REWARD)
    found = answer(job.build(), job.properties[0], exact=True)
    assert found.value == pytest.approx(10.0, abs=1e-12)
    assert found.exact == Fraction(10)
    assert (found.lower.value, found.lower.how) == (found.value, SWEEP)
    assert (found.upper.value, found.upper.how) == (found.value, SWEEP)
    assert found.solution.initial_value == found.value
    assert found.verdict is None and found.decided_by is None
    assert found.not_applicable is None and not found.is_multi
    assert found.gap == 0.0 and found.certified is None  # exact: both ends the same value


def test_a_threshold_keeps_its_verdict_and_the_optimum_that_decides_it(write_model):
    job = job_of(write_model, THRESHOLD, ALL_D90)
    found = answers(job.build(), job.properties)
    threshold, best = found[THRESHOLD], found[ALL_D90]
    assert threshold.verdict is False and threshold.decided_by == "Pmin"
    assert threshold.value == 0.0  # stopping at once serves nothing
    assert best.value == pytest.approx(1.0, abs=1e-12)  # some policy always serves


def test_a_property_the_variant_cannot_answer_is_an_answer_with_its_reason(write_model):
    job = job_of(write_model, ALL_D90, REWARD, variant="I-ST-TSP")
    compiled = job.build()
    asked = question(compiled, job.properties[0])
    assert asked.query is None and "does not keep the level of every location" in \
        asked.not_applicable
    found = answers(compiled, job.properties)
    assert found[ALL_D90].value is None and found[ALL_D90].solution is None
    assert found[ALL_D90].not_applicable == asked.not_applicable
    assert found[REWARD].value == pytest.approx(10.0, abs=1e-12)


def test_only_not_applicable_becomes_an_answer(write_model, monkeypatch):
    """Another model error while deriving the query is an error, not n/a."""
    job = job_of(write_model, REWARD)
    compiled = job.build()

    def broken(prop):
        raise ModelError("something else is wrong")
    monkeypatch.setattr(type(compiled), "query", lambda self, prop: broken(prop))
    with pytest.raises(ModelError, match="something else is wrong"):
        answer(compiled, job.properties[0])


def test_multi_objective_front_and_optimum(write_model):
    """A Pareto front (hand: serve-then-try-home (10, 1/4), stop at once (0, 1)) and the
    constrained optimum 20/3, mixing them with weight 2/3 (test_properties_multi)."""
    pareto = 'multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ])'
    constrained = 'multi(R{"reward"}max=? [ F "end" ], P>=0.5 [ F "home" ])'
    job = job_of(write_model, pareto, constrained)
    found = answers(job.build(), job.properties, exact=True)
    front = found[pareto]
    assert front.pareto and math.isnan(front.value) and front.exact is None
    assert [pytest.approx(v.values) for v in front.front] == [(10.0, 0.25), (0.0, 1.0)]
    optimum = found[constrained]
    assert not optimum.pareto and optimum.optimum.weights[0] == pytest.approx(2 / 3)
    assert optimum.value == pytest.approx(20 / 3) and optimum.exact == Fraction(20, 3)


def test_check_holds_the_answers_and_its_views(write_model):
    result = check(write_model(MODEL), properties=(ALL_D90, REWARD), variant="I-ST-TSP")
    assert list(result.answers) == [ALL_D90, REWARD]
    assert result.not_applicable == {ALL_D90: result.answers[ALL_D90].not_applicable}
    assert list(result.values) == [REWARD] and list(result.solutions) == [REWARD]
    assert result.exact_values is None


# ---- what the command line shows ------------------------------------------------------------
def test_an_unanswerable_ad_hoc_query_is_n_a_and_the_next_is_answered(write_model):
    path = write_model(MODEL)
    result = run(path, "-q", "--model", "I-ST-TSP", "-p", ALL_D90, "-p", REWARD)
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert any(line.split()[:1] == ["n/a"] and ALL_D90 in line
               and "does not keep the level of every location" in line for line in lines)
    assert any(line.split()[:1] == ["10"] and line.endswith(REWARD) for line in lines)
    data = json.loads(run(path, "-q", "--json", "--model", "I-ST-TSP", "-p", ALL_D90, "-p",
                          REWARD).stdout)
    assert data["values"] == {ALL_D90: None, REWARD: 10.0}
    assert list(data["not_applicable"]) == [ALL_D90]


def test_an_ad_hoc_query_is_printed_once(write_model):
    multi = 'multi(R{"reward"}max=? [ F "end" ], P>=0.5 [ F "home" ])'
    result = run(write_model(MODEL), "-q", "-p", REWARD, "-p", multi)
    assert result.exit_code == 0, result.output
    for text in (REWARD, multi):
        line = next(line for line in result.stdout.splitlines() if text in line)
        assert line.count(text) == 1, line
    model_own = run(write_model(MODEL.replace('label "all', f'property "best" = {REWARD};\n'
                                                           'label "all')), "-q")
    assert any(line.startswith("best ") and line.endswith(REWARD)
               for line in model_own.stdout.splitlines()), model_own.stdout


def test_a_false_threshold_names_its_deciding_optimum_and_the_other_query(write_model):
    result = run(write_model(MODEL), "-q", "-p", THRESHOLD)
    assert result.exit_code == 0, result.output
    line = next(line for line in result.stdout.splitlines() if THRESHOLD in line)
    assert line.split()[0] == "false"
    assert line.endswith(f'{THRESHOLD}   (Pmin = 0: not every policy meets it; ask '
                         f'{ALL_D90} whether some policy does)'), line
    held = run(write_model(MODEL), "-q", "-p", 'P<=1 [ F "all_d90" ]')
    assert held.stdout.rstrip().endswith('P<=1 [ F "all_d90" ]   (Pmax = 1)'), held.stdout


def test_a_sweep_cell_with_an_unanswerable_query_records_n_a(write_model):
    from uvcheck.sweeps.cells import Cell, run_cell
    model = str(write_model(MODEL))
    cell = Cell(kind="check", model=model, path=model, model_sha256="-",
                variant="I-ST-TSP", bound="30 s", horizon=30.0, alpha=None,
                horizon_seconds=30.0, horizon_steps=6, index=(0, 0, 0),
                properties=(ALL_D90, REWARD))
    row, _ = run_cell(cell)
    assert row["status"] == "ok" and row["error"] is None
    assert list(row["not_applicable"]) == [ALL_D90]
    assert row["values"] == {REWARD: pytest.approx(10.0, abs=1e-12)}
