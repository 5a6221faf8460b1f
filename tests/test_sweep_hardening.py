"""Sweeps against a hostile world: a full disk or a file size limit, a read-only folder, two
sweeps into one folder, Ctrl-C to the process group, a sweep started from another folder,
a results file that is not one, a worker memory limit too small, a kill at any moment, and
a query the variant cannot answer. Each ends in a result or one line (exit 2; 130 for
Ctrl-C), with every row written before kept and no row torn or written twice."""
from __future__ import annotations

import errno
import json
import logging
import os
import resource
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uvcheck.cli import main
from uvcheck.errors import FileAccessError, UsageError
from uvcheck.sweeps import store as store_module
from uvcheck.sweeps.cells import expand, run_cell
from uvcheck.sweeps.runner import SweepInterrupted, _quiet_dask, run_sweep
from uvcheck.sweeps.spec import load_spec
from uvcheck.sweeps.store import ResultStore

distributed = pytest.importorskip("distributed")
IOLoop = pytest.importorskip("tornado.ioloop").IOLoop  # Dask's event loop

REPO = Path(__file__).resolve().parent.parent
ONE_SHELF = REPO / "tests" / "data" / "one_shelf.uvm"
TINY = REPO / "models" / "uv_tiny.uvm"
SCRIPT = Path(sys.executable).with_name("uvcheck")
# one check cell and six simulate cells of a model solved in milliseconds
SMALL = f"""
[sweep]
models = ["{ONE_SHELF}"]
variants = ["baseline", "I-AD-FN"]
horizons = ["30s"]
[check]
[simulate]
runs = 20
seeds = [1, 2, 3]
"""
TIMES = ("seconds", "timings")
NOWHERE = "tcp://127.0.0.1:9"  # a scheduler never reached: the sweep must stop before


@pytest.fixture(scope="module")
def cluster():
    """Two worker processes of one thread, shared by the tests of this module."""
    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as local, Client(local):
        yield local.scheduler_address


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """The spec SMALL and its cells' rows run one by one in this process, by cell id."""
    path = tmp_path_factory.mktemp("small") / "spec.toml"
    path.write_text(SMALL)
    spec = load_spec(path)
    return spec, {cell.id: numbers(run_cell(cell)[0]) for cell, _ in expand(spec)}


def numbers(row: dict) -> dict:
    return {k: v for k, v in row.items() if k not in TIMES}


def stored_rows(out: Path) -> list[dict]:
    """Every line of results.jsonl, each a whole row (json.loads fails on a torn one)."""
    data = (out / "results.jsonl").read_bytes()
    assert not data or data.endswith(b"\n"), data[-80:]
    return [json.loads(line) for line in data.splitlines()]


def assert_equals_uninterrupted(out: Path, serial: dict) -> None:
    rows = stored_rows(out)
    ids = [row["cell"] for row in rows]
    assert len(ids) == len(set(ids)), "a cell written twice"
    assert {row["cell"]: numbers(row) for row in rows} == serial


def wait_for_rows(out: Path, count: int, process: subprocess.Popen, bound: float = 120):
    """Until results.jsonl holds `count` lines or the process has ended (at most `bound`
    seconds)."""
    rows = out / "results.jsonl"
    deadline = time.monotonic() + bound
    while time.monotonic() < deadline and process.poll() is None:
        if rows.exists() and rows.read_bytes().count(b"\n") >= count:
            return
        time.sleep(0.02)
    assert process.poll() is not None or time.monotonic() < deadline, "no rows in time"


def sweep_process(args, **options) -> subprocess.Popen:
    """`uvcheck sweep ARGS` as a user runs it, with Ctrl-C as it is by default whatever
    pytest's own handling (started in the background, SIGINT ignored)."""
    def child():
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        if "fsize" in options:
            resource.setrlimit(resource.RLIMIT_FSIZE, (options["fsize"],) * 2)
    return subprocess.Popen([str(SCRIPT), "sweep", *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                            preexec_fn=child, start_new_session=True)


# ---- a full disk ------------------------------------------------------------------------
@pytest.mark.slow
def test_a_file_size_limit_stops_at_the_first_row_it_cannot_write(cluster, small, tmp_path):
    """As on a full disk: the row that does not fit is cut off whole, the sweep stops at
    once with one line (exit 2), every row before it is kept, and a resume completes."""
    spec, serial = small
    out = tmp_path / "out"
    process = sweep_process([spec.path, "--out", out, "--scheduler", cluster, "-q"],
                            fsize=2000)  # two or three rows of 600-900 bytes fit
    _, err = process.communicate(timeout=120)
    lines = err.decode().splitlines()
    assert process.returncode == 2, lines
    kept = len(stored_rows(out))
    assert lines == [f"uvcheck: error: cannot write {out}/results.jsonl: File too large; "
                     f"the {kept} rows stored before are kept and the same command resumes"]
    assert 0 < kept < len(serial)
    assert not (out / "results.csv").exists()
    result = run_sweep(spec, out, scheduler=cluster)
    assert result.ran == len(serial) - kept
    assert_equals_uninterrupted(out, serial)


def test_rewards_that_cannot_be_written_stop_the_sweep_before_their_row(cluster, tmp_path):
    path = tmp_path / "spec.toml"
    path.write_text(SMALL.replace("[check]\n", "").replace("runs = 20", "runs = 400\n"
                                                            "keep_rewards = true"))
    out = tmp_path / "out"
    process = sweep_process([path, "--out", out, "--scheduler", cluster, "-q"],
                            fsize=2000)  # a row fits, 400 rewards (3.3 kB) do not
    _, err = process.communicate(timeout=120)
    lines = err.decode().splitlines()
    assert process.returncode == 2 and len(lines) == 1, lines
    assert lines[0].startswith(f"uvcheck: error: cannot write {out}/rewards/")
    assert lines[0].endswith(".npy: File too large")
    assert stored_rows(out) == [] and list((out / "rewards").iterdir()) == []


def test_a_short_write_leaves_no_torn_row(tmp_path, monkeypatch):
    """`os.write` may write part of a row (the disk filling up): the rest is written, or
    the part is cut off and the error says why."""
    real = os.write
    calls = []

    def short_then_full(fd, data):
        if fd != store._fd:  # another file of this process (a worker's start, a log)
            return real(fd, data)
        calls.append(len(data))
        if len(calls) == 1:
            return real(fd, bytes(data[:5]))
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    store = ResultStore(tmp_path)
    with store.writing():
        store.append({"cell": "a", "status": "ok"})
        monkeypatch.setattr(store_module.os, "write", short_then_full)
        with pytest.raises(FileAccessError, match="No space left on device; the 1 rows"):
            store.append({"cell": "b", "status": "ok"})
        monkeypatch.undo()
    assert calls[1] == calls[0] - 5  # the rest of the row was tried, not dropped
    assert (tmp_path / "results.jsonl").read_text() == '{"cell":"a","status":"ok"}\n'


def test_a_read_only_folder_is_refused_before_any_cell_runs(small, tmp_path, monkeypatch):
    """A resume into a folder that takes no new file (the table and the rewards need
    one). As root no permission stops us, so the folder's refusal is what `mkstemp` meets
    there: EACCES, as on a folder without write permission."""
    spec, _ = small
    out = tmp_path / "out"
    store = ResultStore(out)
    with store.writing():
        store.append({"cell": "done before", "status": "ok"})
    real = store_module.tempfile.mkstemp

    def read_only(*args, dir=None, **kwargs):
        if dir is not None and Path(dir) == out:
            raise PermissionError(errno.EACCES, os.strerror(errno.EACCES))
        return real(*args, dir=dir, **kwargs)
    monkeypatch.setattr(store_module.tempfile, "mkstemp", read_only)
    with pytest.raises(FileAccessError) as caught:
        run_sweep(spec, out, scheduler=NOWHERE, on_row=lambda row: pytest.fail("ran"))
    assert str(caught.value) == f"cannot write {out}: Permission denied"


# ---- one sweep per folder -----------------------------------------------------------------
def test_a_second_sweep_into_the_same_folder_is_refused(small, tmp_path):
    spec, _ = small
    out = tmp_path / "out"
    with ResultStore(out).writing():  # the first sweep, running
        result = CliRunner().invoke(main, ["sweep", str(spec.path), "--out", str(out),
                                           "--scheduler", NOWHERE])
    assert result.exit_code == 2
    assert result.output == (f"uvcheck: error: {out}: another sweep is writing its results "
                             f"here (process {os.getpid()}); wait for it to end or choose "
                             "another output folder\n")
    assert (out / "results.jsonl").read_text() == ""
    with ResultStore(out).writing():  # and once it has ended, the folder is free
        pass


# ---- Ctrl-C -----------------------------------------------------------------------------
@pytest.mark.slow
def test_ctrl_c_to_the_process_group_stops_with_one_line_and_keeps_the_rows(tmp_path):
    """SIGINT reaches the sweep and its local workers (one process group): one line, exit
    130, the rows stored kept whole; the same command then completes the sweep."""
    path = tmp_path / "spec.toml"  # cells of a few tenths of a second: Ctrl-C comes first
    path.write_text(SMALL.replace("runs = 20", "runs = 3000").replace(
        "seeds = [1, 2, 3]", f"seeds = {list(range(1, 11))}"))
    spec = load_spec(path)
    serial = {cell.id: numbers(run_cell(cell)[0]) for cell, _ in expand(spec)}
    out = tmp_path / "out"
    args = [spec.path, "--out", out, "--workers", "2", "--memory-per-worker", "1GB", "-q"]
    process = sweep_process(args)
    wait_for_rows(out, 2, process)
    os.killpg(process.pid, signal.SIGINT)
    _, err = process.communicate(timeout=120)
    lines = err.decode().splitlines()
    assert process.returncode == 130, lines
    stored = len(stored_rows(out))
    assert lines == [f"uvcheck: interrupted: {stored} of {len(serial)} cells are stored in "
                     f"{out}/results.jsonl; the same command resumes"]
    again = sweep_process(args)
    assert again.wait(timeout=180) == 0
    assert_equals_uninterrupted(out, serial)


def test_a_callback_failing_on_dask_s_event_loop_is_not_logged_during_a_sweep(caplog):
    """Ctrl-C before a client call has started makes Dask's cancel callback fail on its
    event loop, which tornado logs with a traceback (seen once in the test above): the sweep
    keeps tornado's and Dask's loggers quiet while its cluster runs, and restores them."""
    def cancel():  # as Dask's: its coroutine's future not made yet
        raise NameError("cannot access free variable 'future'")

    loop, before = IOLoop(make_current=False), logging.getLogger("tornado.application").level
    with caplog.at_level(logging.DEBUG), _quiet_dask():
        loop.add_callback(cancel)
        loop.add_callback(loop.stop)
        loop.start()
        logging.getLogger("distributed.nanny").warning("a worker restarted")
    loop.close()
    assert [r.getMessage() for r in caplog.records] == []
    assert logging.getLogger("tornado.application").level == before
    with caplog.at_level(logging.DEBUG):  # outside a sweep they are logged as before
        logging.getLogger("tornado.application").error("after")
    assert [r.getMessage() for r in caplog.records] == ["after"]


class _CtrlCWhileCollected:
    """Ctrl-C arriving while Python runs this object's finalizer, as while a Dask future is
    collected (seen once in the process-group test above, on two test workers): the
    KeyboardInterrupt raised there is printed as "Exception ignored" and lost."""

    def __del__(self):
        signal.raise_signal(signal.SIGINT)
        sum(range(1000))  # the handler runs here, inside the finalizer


def test_ctrl_c_lost_in_a_finalizer_still_stops_the_sweep(cluster, small, tmp_path, capfd):
    """The sweep keeps the Ctrl-C (an event its run checks), stops as for any other, and
    prints no traceback of the interrupt the finalizer swallowed."""
    spec, serial = small
    out, hook = tmp_path / "out", sys.unraisablehook
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)  # as by default
    try:
        with pytest.raises(SweepInterrupted) as stopped:
            run_sweep(spec, out, scheduler=cluster, on_row=lambda row: _CtrlCWhileCollected())
    finally:
        signal.signal(signal.SIGINT, previous)
    assert stopped.value.total == len(serial)
    assert 1 <= stopped.value.stored == len(stored_rows(out)) <= len(serial)
    assert "Exception ignored" not in capfd.readouterr().err
    assert sys.unraisablehook is hook  # restored
    run_sweep(spec, out, scheduler=cluster)  # and the same sweep resumes to the end
    assert_equals_uninterrupted(out, serial)


def test_an_interrupt_in_the_middle_of_a_row_stores_it_whole(tmp_path, monkeypatch):
    """Ctrl-C between two writes of one row takes effect after the row."""
    real = os.write

    def interrupted(fd, data):
        if fd == store._fd and len(data) > 5:
            written = real(fd, bytes(data[:5]))
            signal.raise_signal(signal.SIGINT)
            return written
        return real(fd, data)
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        store = ResultStore(tmp_path)
        with store.writing():
            monkeypatch.setattr(store_module.os, "write", interrupted)
            with pytest.raises(KeyboardInterrupt):
                store.append({"cell": "a", "status": "ok"})
            monkeypatch.undo()
    finally:
        signal.signal(signal.SIGINT, previous)
    assert (tmp_path / "results.jsonl").read_text() == '{"cell":"a","status":"ok"}\n'


# ---- paths --------------------------------------------------------------------------------
def study(tmp_path) -> Path:
    """A study folder whose spec names its model relative to itself."""
    folder = tmp_path / "study"
    (folder / "maps").mkdir(parents=True)
    (folder / "maps" / "one.uvm").write_text(ONE_SHELF.read_text())
    spec = folder / "spec.toml"
    spec.write_text(textwrap.dedent("""
        [sweep]
        models = ["maps/*.uvm"]
        horizons = ["30s"]
        [check]
        [simulate]
        runs = 10
        """))
    return spec


def test_cell_ids_do_not_depend_on_the_folder_the_sweep_starts_from(tmp_path, monkeypatch):
    spec = study(tmp_path)
    seen = []
    for cwd, named in ((spec.parent, "spec.toml"), (tmp_path, "study/spec.toml"),
                       (REPO, str(spec)), (spec.parent / "maps", "../spec.toml")):
        monkeypatch.chdir(cwd)
        cells = [cell for cell, _ in expand(load_spec(named))]
        seen.append([(cell.id, cell.model) for cell in cells])
        assert all(Path(cell.path) == spec.parent / "maps" / "one.uvm" for cell in cells)
    assert all(ids == seen[0] for ids in seen)
    assert {model for _, model in seen[0]} == {"maps/one.uvm"}


def test_a_resume_from_another_folder_runs_nothing_again(cluster, tmp_path, monkeypatch):
    """The workers were started in another folder than the sweep: they open the model by
    its absolute path."""
    spec = study(tmp_path)
    out = tmp_path / "out"
    monkeypatch.chdir(spec.parent)
    first = run_sweep(load_spec("spec.toml"), out, scheduler=cluster)
    assert first.ran == 2 and not first.failed, first.failed
    monkeypatch.chdir(tmp_path)
    again = run_sweep(load_spec(spec), out, scheduler=cluster)
    assert again.ran == 0 and again.rows == first.rows


# ---- a results file that is not one -----------------------------------------------------
@pytest.mark.parametrize("content, message", [
    (b"{}\n", "results.jsonl:1: not a row of a sweep"),
    (b"[]\n", "results.jsonl:1: not a row of a sweep"),
    (b"5\n", "results.jsonl:1: not a row of a sweep"),
    (b"5", "results.jsonl:1: not a row of a sweep"),
    (b'{"cell":"a","status":"ok"}\n{"cell": 5, "status": "ok"}\n',
     "results.jsonl:2: not a row of a sweep"),
    (b'{"cell":"a","status":"ok"}\n\xff\xfe\n', "results.jsonl:2: not a row of a sweep"),
    (b'{"cell":"a","status":"ok"}\n{"cell":"b"', None),  # torn by a crash: cut off
    (b"{" + b" " * (2 * 10**6) + b"}\n",
     "results.jsonl:1: a line longer than any row of a sweep"),
])
def test_a_results_file_that_holds_no_rows_is_one_line(small, tmp_path, content, message):
    spec, _ = small
    out = tmp_path / "out"
    out.mkdir()
    (out / "results.jsonl").write_bytes(content)
    if message is None:
        with ResultStore(out).writing() as finished:
            assert list(finished) == ["a"]
        assert (out / "results.jsonl").read_bytes() == b'{"cell":"a","status":"ok"}\n'
        return
    with pytest.raises(FileAccessError) as caught:
        run_sweep(spec, out, scheduler=NOWHERE)
    assert str(caught.value) == (f"{out}/{message} (one JSON object a line, with its cell "
                                 "and status): remove the file or choose another output "
                                 "folder")
    assert (out / "results.jsonl").read_bytes() == content  # never cut what is not ours


@pytest.mark.parametrize("kind", ["directory", "fifo", "dev_zero"])
def test_a_results_file_that_is_no_file_is_one_line_without_waiting(small, tmp_path, kind):
    """Through the command, in a process of its own: a FIFO must not block the open, nor
    /dev/zero be read without end."""
    spec, _ = small
    out = tmp_path / "out"
    out.mkdir()
    rows = out / "results.jsonl"
    if kind == "directory":
        rows.mkdir()
    elif kind == "fifo":
        os.mkfifo(rows)
    else:
        rows.symlink_to("/dev/zero")
    process = sweep_process([spec.path, "--out", out, "--scheduler", NOWHERE])
    _, err = process.communicate(timeout=60)
    what = {"directory": "a directory", "fifo": "a named pipe (FIFO)",
            "dev_zero": "a character device"}[kind]
    assert process.returncode == 2
    assert err.decode() == f"{rows}: is {what}, expected the rows of a sweep " \
        "(results.jsonl)\n"


# ---- memory -------------------------------------------------------------------------------
def test_a_worker_memory_limit_below_what_a_worker_needs_is_refused_up_front(small,
                                                                             tmp_path):
    spec, _ = small
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["sweep", str(spec.path), "--out", str(out),
                                       "--workers", "1", "--memory-per-worker", "50MB"])
    assert result.exit_code == 2
    assert result.output == ("uvcheck: error: --memory-per-worker 50MB is below the 250 MB "
                             "a worker needs (Python, Dask and uvcheck take about 70 MB "
                             "before a cell starts); give each worker more, or use fewer "
                             "workers\n")
    assert not out.exists()


def test_the_memory_available_shared_too_thin_is_refused_up_front(small, tmp_path,
                                                                  monkeypatch):
    import uvcheck.resources
    spec, _ = small
    monkeypatch.setattr(uvcheck.resources, "available_bytes", lambda: 16 * 10**8)
    with pytest.raises(UsageError) as caught:
        run_sweep(spec, tmp_path / "out", workers=8)
    assert str(caught.value).startswith("the memory available shared by 8 workers (about "
                                        "0.20 GB each) is below the 250 MB a worker needs")
    assert not (tmp_path / "out").exists()


def test_the_local_workers_never_pause_for_memory_and_ignore_ctrl_c():
    """A paused worker waits for memory it keeps (a cell's arrays stay with the process):
    the sweep would never end; above 95% it is restarted instead. Ctrl-C is for the
    sweep's process, which stops them."""
    from uvcheck.sweeps.runner import _client

    def worker_settings():  # local: sent to the worker by value
        import dask
        return (dask.config.get("distributed.worker.memory.pause"),
                signal.getsignal(signal.SIGINT) == signal.SIG_IGN)
    with _client(None, 1, 1, 300 * 10**6, lambda text: None) as client:
        assert list(client.run(worker_settings).values()) == [(False, True)]
        (worker,) = client.scheduler_info()["workers"].values()
        assert worker["memory_limit"] == 300 * 10**6


# ---- a kill at any moment -----------------------------------------------------------------
class _Crash(BaseException):
    """Something the sweep does not handle (as MemoryError or SystemExit)."""


@settings(max_examples=4, derandomize=True, database=None, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(rows_before=st.integers(0, 6), torn_bytes=st.integers(0, 200),
       how=st.sampled_from(["full disk", "error", "power cut"]))
def test_a_sweep_stopped_at_any_row_resumes_to_the_uninterrupted_results(
        cluster, small, tmp_path_factory, rows_before, torn_bytes, how):
    """The store fails at the row after `rows_before`, `torn_bytes` into it: a full disk
    (an OSError), any other error, a power cut (the torn bytes stay on disk). The resumed
    sweep's rows equal the serial run's, cell for cell, each cell once."""
    spec, serial = small
    out = tmp_path_factory.mktemp("stopped")
    real = store_module._write_all
    written = []

    def failing(fd, data):
        if len(written) < rows_before:
            written.append(data)
            return real(fd, data)
        os.write(fd, bytes(data[:min(torn_bytes, len(data) - 1)]))
        if how == "full disk":
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        raise _Crash()
    store_module._write_all = failing
    try:
        with pytest.raises((FileAccessError, _Crash)):
            run_sweep(spec, out, scheduler=cluster)
    finally:
        store_module._write_all = real
    if how == "power cut":  # the cut never happened: the torn bytes are on disk
        with open(out / "results.jsonl", "ab") as f:
            f.write(json.dumps({"cell": "torn"}).encode()[:max(1, torn_bytes % 12)])
    result = run_sweep(spec, out, scheduler=cluster)
    assert result.ran == len(serial) - rows_before
    assert_equals_uninterrupted(out, serial)


@pytest.mark.slow
@settings(max_examples=3, derandomize=True, database=None, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(rows_before=st.integers(0, 6))
def test_a_sweep_killed_after_any_row_resumes_to_the_uninterrupted_results(
        cluster, small, tmp_path_factory, rows_before):
    """SIGKILL to the sweep's process once `rows_before` rows are stored (whatever it was
    doing then), then the same sweep again: the rows equal the serial run's."""
    spec, serial = small
    out = tmp_path_factory.mktemp("killed")
    process = sweep_process([spec.path, "--out", out, "--scheduler", cluster, "-q"])
    wait_for_rows(out, rows_before, process)
    process.kill()
    process.wait(timeout=60)
    run_sweep(spec, out, scheduler=cluster)
    assert_equals_uninterrupted(out, serial)


@pytest.mark.slow
@settings(max_examples=4, derandomize=True, database=None, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(delay=st.floats(0.0, 6.0),
       signum=st.sampled_from([signal.SIGKILL, signal.SIGTERM, signal.SIGINT]))
def test_a_sweep_stopped_at_a_random_moment_resumes_to_the_uninterrupted_results(
        cluster, small, tmp_path_factory, delay, signum):
    """A signal `delay` seconds after the sweep starts, wherever it then is (importing,
    reading the spec, running cells, appending a row, writing the table; or done): the same
    sweep again gives the serial run's rows, each cell once. A SIGTERM or Ctrl-C leaves no
    temporary file (a SIGKILL may, beside the outputs)."""
    spec, serial = small
    out = tmp_path_factory.mktemp("stopped_at_random")
    process = sweep_process([spec.path, "--out", out, "--scheduler", cluster, "-q"])
    try:
        process.wait(timeout=delay)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signum)  # the whole group, as a terminal's Ctrl-C does
    process.wait(timeout=120)
    if signum != signal.SIGKILL and out.exists():
        assert not [p.name for p in out.rglob(".*.tmp")]
    run_sweep(spec, out, scheduler=cluster)
    assert_equals_uninterrupted(out, serial)


# ---- a query the variant cannot answer ----------------------------------------------------
def test_a_query_the_variant_cannot_answer_is_na_in_the_cell(tmp_path):
    """A fixed tour keeps no level per location: `Pmax=? [ F "all_treated" ]` is n/a there
    with the reason `uvcheck check` gives; the other query keeps the value it has alone."""
    from uvcheck import api
    from uvcheck.sweeps.store import table_csv
    path = tmp_path / "spec.toml"
    queries = ['Pmax=? [ F "all_treated" ]', 'R{"reward"}max=? [ F "end" ]']
    path.write_text(textwrap.dedent(f"""
        [sweep]
        models = ["{TINY}"]
        variants = ["I-AD-TSP"]
        horizons = ["1min"]
        [check]
        properties = {json.dumps(queries)}
        """))
    (cell, _), = expand(load_spec(path))
    row, _ = run_cell(cell)
    alone = api.check(TINY, horizon=60, properties=queries[1:], variant="I-AD-TSP")
    assert row["status"] == "ok", row["error"]
    assert row["values"] == {queries[1]: alone.values[queries[1]]} == {queries[1]: 6.3}
    assert row["not_applicable"] == {queries[0]: "this planning model does not keep the "
                                     "level of every location; a label over all levels "
                                     "needs a free-navigation model"}
    assert row["states"] == alone.size.states
    header, line = table_csv([row]).splitlines()
    values = dict(zip(header.split(","), line.split(",")))
    assert values["status"] == "ok" and values["error"] == ""
    assert 'n/a' in line and "6.3" in line


def test_an_interrupted_sweep_says_how_many_rows_it_kept():
    stop = SweepInterrupted(3, 14, Path("out/results.jsonl"))
    assert isinstance(stop, KeyboardInterrupt)
    assert str(stop) == "3 of 14 cells are stored in out/results.jsonl; the same command " \
        "resumes"


def test_a_cluster_address_with_a_worker_memory_limit_is_a_usage_error(small, tmp_path):
    spec, _ = small
    with pytest.raises(UsageError, match="--memory-per-worker is for the local cluster"):
        run_sweep(spec, tmp_path / "out", scheduler=NOWHERE, memory_per_worker="1GB")


def test_a_model_glob_over_proc_ends(tmp_path):
    """A glob that runs through /proc: glob.glob followed /proc/self/root round and round;
    links to folders are not followed, so it ends (nothing there is a model)."""
    spec = tmp_path / "spec.toml"
    spec.write_text(SMALL.replace(f'"{ONE_SHELF}"', '"/proc/**/*.uvm"'))
    done = subprocess.run([sys.executable, "-c", "import sys; from uvcheck.sweeps.spec import "
                           "load_spec; load_spec(sys.argv[1])", str(spec)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 1 and "models: no file matches '/proc/**/*.uvm'" in done.stderr

