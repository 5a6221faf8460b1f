"""Sweeps on Dask: a sweep equals its cells run one by one, survives a killed worker and
an interruption, refuses a bad spec with its place, and Table I as a sweep gives the
numbers of `uvcheck experiment table1`."""
from __future__ import annotations

import json
import os
import signal
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from uvcheck.errors import UsageError
from uvcheck.sweeps.cells import expand, run_cell
from uvcheck.sweeps.runner import run_sweep
from uvcheck.sweeps.spec import SpecError, load_spec

distributed = pytest.importorskip("distributed")

REPO = Path(__file__).resolve().parent.parent
ONE_SHELF = REPO / "tests" / "data" / "one_shelf.uvm"
TINY = REPO / "models" / "uv_tiny.uvm"
# 2 models x 2 horizons x (check I-AD-FN; simulate baseline, I-AD-FN) = 12 cells
GRID = f"""
[sweep]
models = ["{ONE_SHELF}", "{TINY}"]
variants = ["baseline", "I-AD-FN"]
horizons = ["30s", "1min"]

[check]

[simulate]
runs = 40
seeds = [7]
"""
TIMES = ("seconds", "timings")


@pytest.fixture(scope="module")
def cluster():
    """Two worker processes of one thread, shared by the tests of this module."""
    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as local, Client(local) as client:
        yield local, client


def write_spec(tmp_path, text, name="spec.toml") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def numbers(row: dict) -> dict:
    """A row without its timings: what must not depend on the worker or the order."""
    return {k: v for k, v in row.items() if k not in TIMES}


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    """The 12 cells run one after another in this process."""
    spec = load_spec(write_spec(tmp_path_factory.mktemp("serial"), GRID))
    return {cell.id: numbers(run_cell(cell)[0]) for cell, _ in expand(spec)}


def test_a_sweep_on_two_workers_equals_the_serial_results(cluster, serial, tmp_path):
    local, _ = cluster
    spec = load_spec(write_spec(tmp_path, GRID))
    result = run_sweep(spec, tmp_path / "out", scheduler=local.scheduler_address)
    assert len(result.rows) == 12 and result.ran == 12 and not result.failed
    assert {row["cell"]: numbers(row) for row in result.rows} == serial
    kinds = [row["kind"] for row in result.rows]
    assert kinds.count("check") == 4 and kinds.count("simulate") == 8
    check = next(row for row in result.rows if row["kind"] == "check")
    assert check["states"] > 0 and "max_reward" in check["values"]
    table = result.table.read_text().splitlines()
    assert table[0].startswith("cell,kind,model,model_sha256,variant,bound,")
    assert len(table) == 13
    # again: every cell is finished, nothing runs
    again = run_sweep(spec, tmp_path / "out", scheduler=local.scheduler_address)
    assert again.ran == 0 and again.rows == result.rows


@pytest.mark.slow
def test_a_killed_worker_loses_no_cell_and_duplicates_no_row(cluster, serial, tmp_path):
    local, client = cluster
    spec = load_spec(write_spec(tmp_path, GRID))
    killed, stored = [], []

    def kill_one_of(workers) -> None:
        if workers:
            pid = client.run(os.getpid, workers=workers[:1])[workers[0]]
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    def replaced() -> None:
        """Wait until the nanny's new worker has joined and the dead one is gone."""
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            pids = client.run(os.getpid).values() if killed else ()
            if len(pids) == 2 and not set(killed) & set(pids):
                return
            time.sleep(0.2)

    def on_row(row):
        stored.append(row)
        if len(stored) == 1:  # a worker in the middle of a cell
            kill_one_of([addr for addr, keys in client.processing().items() if keys])
        elif len(stored) == 4:  # one that holds finished cells whose rows are not stored yet
            replaced()
            kill_one_of([addr for addr, keys in client.has_what().items() if keys]
                        or [addr for addr, keys in client.processing().items() if keys])

    out = tmp_path / "out"
    result = run_sweep(spec, out, scheduler=local.scheduler_address, on_row=on_row)
    assert killed
    lines = (out / "results.jsonl").read_text().splitlines()
    ids = [json.loads(line)["cell"] for line in lines]
    assert len(ids) == len(set(ids)) == 12
    for row in result.rows:
        expected = serial[row["cell"]]
        assert numbers(row) == expected, {k: (v, expected.get(k)) for k, v in row.items()
                                          if k not in TIMES and v != expected.get(k)}
    replaced()  # for the next tests


def test_an_interrupted_sweep_resumes_and_ends_with_the_same_table(cluster, serial,
                                                                    tmp_path):
    local, _ = cluster
    spec = load_spec(write_spec(tmp_path, GRID))
    out = tmp_path / "out"
    stored = []

    def interrupt_after_five(row):
        stored.append(row)
        if len(stored) == 5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(spec, out, scheduler=local.scheduler_address, on_row=interrupt_after_five)
    rows_file = out / "results.jsonl"
    assert len(rows_file.read_text().splitlines()) == 5
    with open(rows_file, "a") as f:  # and a line torn by the crash
        f.write('{"cell": "0123')
    result = run_sweep(spec, out, scheduler=local.scheduler_address)
    assert result.ran == 7
    lines = rows_file.read_text().splitlines()
    assert len(lines) == 12 and len({json.loads(line)["cell"] for line in lines}) == 12
    assert {row["cell"]: numbers(row) for row in result.rows} == serial
    csv_lines = result.table.read_text().splitlines()
    assert [line.split(",")[0] for line in csv_lines[1:]] == [c.id for c, _ in expand(spec)]


def test_a_cell_beyond_the_memory_budget_is_refused_with_the_guards_message(cluster,
                                                                           tmp_path):
    local, _ = cluster
    spec = load_spec(write_spec(tmp_path, f"""
        [sweep]
        models = ["{TINY}"]
        variants = ["baseline", "I-AD-FN", "I-AD-TSP"]
        horizons = ["1min"]
        max_memory = "20kB"
        [simulate]
        runs = 10
        """))
    result = run_sweep(spec, tmp_path / "out", scheduler=local.scheduler_address)
    baseline, explored, toured = result.rows
    assert baseline["status"] == "ok"  # no planning model to build: runs
    # free navigation runs in the API, whose exploration stops at the budget with its count
    assert explored["status"] == "error" and explored["seconds"] > 0.0
    assert "I-AD-FN at 12 steps: the exploration met 19 reachable configurations by step " \
        "11" in explored["error"]
    # a fixed tour has the dense layout only: refused up front by the guard's estimate
    assert toured["status"] == "error" and toured["seconds"] == 0.0  # never submitted
    assert "I-AD-TSP at 12 steps needs" in toured["error"]
    assert all("more than the memory budget" in row["error"] for row in (explored, toured))


@pytest.mark.parametrize("text, place, words", [
    ("[sweep]\nmodels = [\"{m}\"\nvariants = 1\n", (3, 1), "Unclosed array"),
    ("[sweep]\nmodels = [\"{m}\"]\nhorizon = [\"1min\"]\n[simulate]\n", (3, 11),
     "unknown key 'horizon' in [sweep]"),
    ("[sweep]\nmodels = [\"{m}\"]\nvariants = [\"I-XX-FN\"]\n[simulate]\n", (3, 12),
     "unknown model variant 'I-XX-FN'"),
    ("[sweep]\nmodels = [\"nowhere/*.uvm\"]\n[simulate]\n", (2, 10), "no file matches"),
    ("[sweep]\nmodels = [\"{m}\"]\nhorizons = [\"soon\"]\n[check]\n", (3, 12),
     "horizon 'soon' is not a time"),
    ("[sweep]\nmodels = [\"{m}\"]\nvariants = [\"baseline\"]\n[check]\n", (3, 12),
     "'baseline' is a controller to simulate"),
    ("[sweep]\nmodels = [\"{m}\"]\n\n[simulate]\nruns = 0\n", (5, 8), "runs must be"),
    ("[sweep]\nmodels = [\"{m}\"]\n", (1, 1), "nothing to do"),
])
def test_a_bad_spec_is_refused_with_its_place(tmp_path, text, place, words):
    path = write_spec(tmp_path, text.replace("{m}", str(ONE_SHELF)))
    with pytest.raises(SpecError) as caught:
        load_spec(path)
    err = caught.value
    assert isinstance(err, UsageError) and words in err.message
    assert (err.pos.path, err.pos.line, err.pos.column) == (str(path), *place)


def test_the_command_refuses_a_bad_spec_before_any_work(tmp_path):
    from click.testing import CliRunner

    from uvcheck.cli import main
    path = write_spec(tmp_path, f'[sweep]\nmodels = ["{ONE_SHELF}"]\nalphas = ["2,0"]\n'
                                '[simulate]\n')
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["sweep", str(path), "--out", str(out)])
    assert result.exit_code == 2
    assert result.output.strip().startswith(f"{path}:3:10: alpha")
    assert not out.exists()


@pytest.mark.slow
def test_the_command_runs_a_local_cluster_and_reports_progress(tmp_path):
    from click.testing import CliRunner

    from uvcheck.cli import main
    path = write_spec(tmp_path, f"""
        [sweep]
        models = ["{ONE_SHELF}"]
        variants = ["I-AD-FN", "S-ST-FN"]
        horizons = ["30s"]
        [simulate]
        runs = 20
        """)
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["sweep", str(path), "--out", str(out),
                                       "--workers", "1", "--memory-per-worker", "1GB"])
    assert result.exit_code == 0, result.output
    assert "[2/2] simulate" in result.output and "left" in result.output
    assert "1 workers; dashboard:" in result.output
    assert "2 cells (2 run now, 0 failed)" in result.output
    assert len((out / "results.csv").read_text().splitlines()) == 3


MINI = (REPO / "tests" / "data" / "mini_two_shelves.uvm").read_text()


@pytest.mark.slow
@pytest.mark.parametrize("per_map_bounds", [False, True])
def test_table1_as_a_sweep_gives_the_numbers_of_the_experiment(cluster, tmp_path,
                                                               per_map_bounds):
    from uvcheck import experiments
    from uvcheck.sweeps.table1 import table1
    local, _ = cluster
    partial = write_spec(tmp_path, MINI.replace("EXTRA", ""), "p.uvm")
    full = write_spec(tmp_path, MINI.replace("EXTRA", "edge base -- b : 15 s;"), "f.uvm")
    options = dict(runs=30, seed=3, partial=partial, full=full, per_map_bounds=per_map_bounds)
    today = experiments.table1(**options)
    swept = table1(**options, scheduler=local.scheduler_address, out=tmp_path / "sweep")
    assert list(swept.cells) == list(today.cells)
    for key, cell in today.cells.items():
        other = swept.cells[key]
        assert (other.summary, other.exact, other.policy_value, other.fallbacks,
                other.reason, other.horizon_seconds, other.horizon_steps) == \
            (cell.summary, cell.exact, cell.policy_value, cell.fallbacks, cell.reason,
             cell.horizon_seconds, cell.horizon_steps), key
        assert np.array_equal(other.rewards, cell.rewards)
    assert swept.ks == today.ks
    assert swept.bounds == today.bounds and swept.own_bounds == today.own_bounds
    assert experiments.table1_csv(swept) == experiments.table1_csv(today)


def test_the_shipped_table1_spec_is_the_experiment():
    from uvcheck import experiments
    from uvcheck.sweeps import SHIPPED
    spec = load_spec(SHIPPED["table1"])
    assert [v.upper() for v in spec.variants] == [r.upper() for r in experiments.ROWS]
    assert [b.alpha for b in spec.bounds] == [alpha for _, alpha in experiments.BOUNDS]
    assert [p.name for p in spec.models] == [name for _, name in experiments.MAPS]
    assert spec.alpha_from == spec.models[0]
    assert spec.simulate.streams == "independent" and spec.simulate.keep_rewards
    assert (spec.simulate.runs, spec.simulate.seeds) == (1000, (1,))


@pytest.mark.parametrize("module", ["uvcheck.sweeps", "uvcheck.sweeps.runner"])
def test_doctests(module):
    import doctest
    import importlib
    assert doctest.testmod(importlib.import_module(module)).failed == 0


def test_a_bound_a_model_cannot_have_is_refused_at_the_bound(tmp_path):
    path = write_spec(tmp_path, f'[sweep]\nmodels = ["{ONE_SHELF}"]\n'
                                'alphas = ["0,0,1"]\n[simulate]\n')
    with pytest.raises(SpecError) as caught:
        expand(load_spec(path))
    assert str(caught.value).startswith(f"{path}:3:10: {ONE_SHELF}, alpha 0,0,1: alpha gives")


def test_a_failing_cell_is_a_row_with_its_error_and_the_rest_go_on(cluster, tmp_path):
    local, _ = cluster
    spec = load_spec(write_spec(tmp_path, f"""
        [sweep]
        models = ["{ONE_SHELF}"]
        variants = ["I-AD-FN"]
        horizons = ["30s"]
        [check]
        properties = ['Pmax=? [ F "nowhere" ]']
        [simulate]
        runs = 10
        """))
    result = run_sweep(spec, tmp_path / "out", scheduler=local.scheduler_address)
    checked, simulated = result.rows
    assert checked["status"] == "error" and "nowhere" in checked["error"]
    assert simulated["status"] == "ok" and result.failed == [checked]
    assert ",error," in result.table.read_text().splitlines()[1]


@pytest.mark.slow
def test_the_experiment_command_runs_table1_as_a_sweep(tmp_path):
    """`uvcheck experiment table1 --workers 2` runs the shipped spec on Dask and writes the
    table the in-process command writes, number for number."""
    from click.testing import CliRunner

    from uvcheck.cli import main
    partial = write_spec(tmp_path, MINI.replace("EXTRA", ""), "p.uvm")
    full = write_spec(tmp_path, MINI.replace("EXTRA", "edge base -- b : 15 s;"), "f.uvm")
    args = ["experiment", "table1", "--runs", "3", "--seed", "4", "--partial", str(partial),
            "--full", str(full), "--no-exact", "-q"]
    for out, more in (("serial", []), ("swept", ["--workers", "2"])):
        result = CliRunner().invoke(main, [*args, "--out-dir", str(tmp_path / out), *more],
                                    catch_exceptions=False)
        assert result.exit_code == 0, result.output
    csv = [(tmp_path / out / "table1.csv").read_text() for out in ("serial", "swept")]
    assert csv[0] == csv[1] and "I-AD-FN" in csv[0]


def test_an_edited_include_changes_the_cells(tmp_path):
    """The model's hash covers what it includes: a resume after editing an included file
    runs the cells again instead of keeping the old rows."""
    (tmp_path / "lib.uvm").write_text(ONE_SHELF.read_text())
    (tmp_path / "m.uvm").write_text('include "lib.uvm";\n')
    spec_path = write_spec(tmp_path, """
[sweep]
models = ["m.uvm"]
horizons = ["30s"]
[check]
""")
    before = {cell.id for cell, _ in expand(load_spec(spec_path))}
    (tmp_path / "lib.uvm").write_text(ONE_SHELF.read_text().replace("reward 10", "reward 11"))
    after = {cell.id for cell, _ in expand(load_spec(spec_path))}
    assert before and before.isdisjoint(after)


def test_every_row_is_valid_json_even_with_undefined_numbers(tmp_path):
    """One run has no standard deviation (NaN): the row still reads as strict JSON."""
    from uvcheck.sweeps.store import ResultStore
    store = ResultStore(tmp_path / "out")
    with store.writing():
        store.append({"cell": "c1", "status": "ok", "std": float("nan"),
                      "values": {"r": float("inf")}})
    line = (tmp_path / "out" / "results.jsonl").read_text().strip()
    row = json.loads(line, parse_constant=lambda name: pytest.fail(f"{name} in {line}"))
    assert row["std"] is None and row["values"] == {"r": "inf"}
