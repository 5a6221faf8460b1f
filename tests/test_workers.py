"""The worker processes of a multi-objective query: `--workers N`, and the memory guard's
count of each worker's scratch (`compiler.guard.guard_workers`)."""
from __future__ import annotations

import json
import pickle
import tracemalloc

import numpy as np
import pytest
from click.testing import CliRunner

from uvcheck import api
from uvcheck.answers import question
from uvcheck.cli import main
from uvcheck.compiler.guard import guard_workers, model_bytes
from uvcheck.engine import multi
from uvcheck.engine.sweep import scratch_bytes, shared_sweeps
from uvcheck.errors import BudgetError, UsageError

PARETO = 'multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ])'
CONSTRAINED = 'multi(R{"reward"}max=? [ F "end" ], P>=0.95 [ F "home" ])'


def run(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture(scope="module")
def tiny_3min():
    """uv_tiny at 3 min: its compiled model, its Pareto query, and the front as
    `check --json` prints it, in one worker."""
    job = api.prepare("models/uv_tiny.uvm", horizon="3min", properties=(PARETO,))
    compiled = job.build("auto")
    code, out, err = run("models/uv_tiny.uvm", "-T", "3min", "-q", "--json", "-p", PARETO,
                         "--workers", "1")
    assert code == 0, err
    return compiled, job.properties[0], json.loads(out)["multi"][PARETO]


@pytest.mark.parametrize("value", ["0", "-2"])
def test_a_worker_count_below_one_is_a_one_line_error(value):
    for verb in (("check",), ("policy", "--out", "p.csv")):
        code, out, err = run(*verb, "models/uv_tiny.uvm", "-T", "1min", "-p", CONSTRAINED,
                             "--workers", value)
        assert (code, out) == (2, "")
        assert err == f"uvcheck: error: --workers must be a whole number, at least 1, not " \
                      f"{value}\n"


def test_the_api_names_its_parameter_and_refuses_what_is_not_a_count():
    for workers in (0, 1.5, True):
        with pytest.raises(UsageError, match=r"^workers= must be a whole number, at least 1"):
            api.check("models/uv_tiny.uvm", horizon="1min", properties=(PARETO,),
                      workers=workers)


def test_a_worker_count_that_is_not_a_number_is_a_usage_error():
    code, _, err = run("models/uv_tiny.uvm", "-T", "1min", "--workers", "two")
    assert code == 2 and "'two' is not a valid integer" in err and "Traceback" not in err


def test_any_worker_count_gives_the_same_front(tiny_3min):
    """Two and three forked workers (more than the model's size would take by default)
    give the one worker's front, to the last digit printed."""
    _, _, alone = tiny_3min
    for workers in ("2", "3"):
        code, out, err = run("models/uv_tiny.uvm", "-T", "3min", "-q", "--json", "-p", PARETO,
                             "--workers", workers)
        assert (code, err) == (0, "")
        assert json.loads(out)["multi"][PARETO] == alone


def test_a_budget_for_one_worker_but_not_two_runs_one_with_a_note(tiny_3min):
    """uv_tiny at 3 min: the model 0.19 MB, a worker's scratch 0.90 MB, so 1.5 MB holds
    one worker and not two; the front is the same."""
    compiled, _, alone = tiny_3min
    model, scratch = model_bytes(compiled.mdp), scratch_bytes(compiled.mdp)
    assert model + scratch < 1.5e6 < model + 2 * scratch
    code, out, err = run("models/uv_tiny.uvm", "-T", "3min", "-q", "--json", "-p", PARETO,
                         "--workers", "2", "--max-memory", "1.5MB")
    assert code == 0
    assert err == ("2 worker processes of the multi-objective query need about 2.0 MB with "
                   "the model, more than the memory budget of 1.5 MB: it runs in 1 instead "
                   "(the same answer)\n")
    assert json.loads(out)["multi"][PARETO] == alone


def test_the_guard_keeps_the_count_that_fits_and_refuses_when_none_does(tiny_3min):
    compiled, _, _ = tiny_3min
    mdp = compiled.mdp
    model, scratch = model_bytes(mdp), scratch_bytes(mdp)
    assert guard_workers(mdp, 3, model + 3 * scratch) == (3, None)
    count, note = guard_workers(mdp, 3, model + 3 * scratch - 1)
    assert count == 2 and note is not None and note.startswith("3 worker processes")
    assert guard_workers(mdp, 3, model + scratch)[0] == 1
    with pytest.raises(BudgetError, match=r"sweeps need about 1\.1\d* MB with the model in "
                                          r"one process, more than the memory budget of 1\.1"):
        guard_workers(mdp, 1, model + scratch - 1)


def test_policy_takes_workers_and_writes_the_same_policy(tmp_path):
    written = []
    for workers in ("1", "2"):
        out = tmp_path / f"p{workers}.csv"
        code, _, err = run("policy", "models/uv_tiny.uvm", "-T", "3min", "-p", CONSTRAINED,
                           "--out", out, "--workers", workers)
        assert code == 0, err
        written.append(out.read_bytes())
    assert written[0] == written[1]


def test_the_scratch_formula_bounds_what_a_worker_allocates(tiny_3min):
    """What one worker allocates for the two extreme vertices and a probe (tracemalloc, which
    numpy reports to; each vertex pickled as it is handed back, then dropped) is within
    `scratch_bytes`, and not far below it (benchmarks/worker_memory.py: 1.0-1.2 times)."""
    compiled, prop, _ = tiny_3min
    mdp = compiled.mdp
    asked = question(compiled, prop)
    search = multi._Search(mdp, asked.objectives, asked.home, 1e-9, multi.MAX_SWEEPS)
    with shared_sweeps(mdp):
        search.share()
        tracemalloc.start()
        try:
            ends = []
            for weights in ((1.0, multi.TIE_WEIGHT), (multi.TIE_WEIGHT, 1.0)):
                vertex = search.vertex(weights)
                pickle.dumps(vertex)
                ends.append(multi.Vertex(vertex.values, np.empty(0), vertex.weights))
                del vertex
            segment = search._segment(*ends)
            assert segment is not None
            ua, normal = segment
            pickle.dumps(search.probe(tuple(normal), float(normal @ ua), normal, None, 0.0))
            _, peak = tracemalloc.get_traced_memory()
        finally:
            tracemalloc.stop()
    assert peak <= scratch_bytes(mdp) <= 2 * peak


def test_report_takes_workers(tmp_path, models):
    """`uvcheck report` answers a model's multi(...) property with the workers asked for;
    a bad count is one line, and nothing is written."""
    text = (models / "uv_tiny.uvm").read_text() + f'\nproperty "front" = {PARETO};\n'
    (tmp_path / "uv_tiny_service.uvm").write_text(
        (models / "uv_tiny_service.uvm").read_text())
    model = tmp_path / "front.uvm"
    model.write_text(text)
    code, out, err = run("report", model, "-T", "1min", "--runs", "0", "--workers", "0",
                         "--out", tmp_path / "r.html")
    assert (code, out) == (2, "")
    assert err == "uvcheck: error: --workers must be a whole number, at least 1, not 0\n"
    assert not (tmp_path / "r.html").exists()
    code, _, err = run("report", model, "-T", "1min", "--runs", "0", "--workers", "2", "-q",
                       "--out", tmp_path / "r.html")
    assert code == 0, err
    assert (tmp_path / "r.html").exists()


def test_the_entry_codes_of_prefix_layers_are_made_before_the_fork(monkeypatch):
    """Where the sweeps keep layers by their prefixes (forced here on a small model), the
    searching process makes their entry codes before it forks, so the workers share them;
    the front is the one of one worker."""
    from uvcheck.engine import layers
    monkeypatch.setattr(layers, "PREFIX_BYTES", 0)
    job = api.prepare("models/uv_tiny.uvm", horizon="2min", properties=(PARETO,))
    compiled = job.build("auto")
    mdp = compiled.mdp
    assert layers._layers_class(mdp) is layers.PrefixLayers and mdp not in layers._CODES
    asked = question(compiled, job.properties[0])
    forked = multi.pareto_front(mdp, asked.objectives, asked.home, workers=2)
    assert mdp in layers._CODES  # (made in this process: the workers' own would not be)
    fronts = [forked, multi.pareto_front(mdp, asked.objectives, asked.home, workers=1)]
    assert [v.values for v in fronts[0]] == [v.values for v in fronts[1]]
    assert all((a.policy == b.policy).all() for a, b in zip(*fronts))
