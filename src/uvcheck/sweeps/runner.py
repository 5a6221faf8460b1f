"""Running a sweep's cells as Dask tasks, on a LocalCluster started here or on an existing
cluster, with resume, the dense memory guard up front (fixed-tour models) and progress on
stderr.

Dask loads only here, when a sweep runs: `uvcheck model.uvm` does not pay for it.
"""
from __future__ import annotations

import logging
import os
import signal
import sys
import threading
import time
import uuid
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from uvcheck.errors import BudgetError, UsageError, UvcheckError

from .cells import Cell, base_row, expand, run_cell
from .spec import BASELINE, SweepSpec
from .store import ResultStore

WORKER_SHARE = 0.7  # of a worker's memory limit given to a cell, like --max-memory's default
# A local worker at rest (Python, Dask, numpy, scipy and uvcheck) uses about 70 MB; below
# this limit its nanny restarts it before or during its first cell, over and over.
MIN_WORKER_MEMORY = 250 * 10**6
WORKER_SETUP = "uvcheck.sweeps.worker"  # the preload of each local worker
POLL_SECONDS = 0.1  # between looks for a finished task (and for a Ctrl-C kept)
# The local cluster's workers run cells, they hold no data: nothing to spill, and a worker
# paused for its memory (above 80% of its limit) would wait forever for memory it keeps.
# Above 95% its nanny still restarts it, and a cell whose worker died so 3 times fails.
LOCAL_CONFIG = {"distributed.worker.memory.target": False,
                "distributed.worker.memory.spill": False,
                "distributed.worker.memory.pause": False}


@dataclass
class SweepResult:
    cells: list[Cell]
    rows: list[dict]  # one per cell, in the spec's order
    ran: int  # cells run by this call (the others were finished before)
    table: Path
    store: ResultStore

    @property
    def failed(self) -> list[dict]:
        return [row for row in self.rows if row["status"] != "ok"]


def run_sweep(spec: SweepSpec, out: str | Path, scheduler: str | None = None,
              workers: int | None = None, memory_per_worker: str | None = None,
              retry_failed: bool = False, progress: Callable[[str], None] | None = None,
              on_row: Callable[[dict], None] | None = None) -> SweepResult:
    """Run every cell of `spec` not yet finished in `out` and write the table.

    `scheduler`: the address of a running cluster (else a LocalCluster of `workers`
    processes, default one per core, is started and stopped here); `on_row` is called with
    each row as it is stored. Ctrl-C raises `SweepInterrupted` once the cluster has
    stopped, with every row stored before it kept."""
    if scheduler is not None and memory_per_worker is not None:
        raise UsageError("--memory-per-worker is for the local cluster: with --scheduler, "
                         "the workers' own --memory-limit holds")
    count = workers or os.cpu_count() or 1
    limit = _worker_memory(memory_per_worker, count) if scheduler is None else None
    say = progress or (lambda text: None)
    expanded = expand(spec)
    cells = [cell for cell, _ in expanded]
    store = ResultStore(out)
    try:
        with store.writing() as finished:
            todo = [(cell, mission) for cell, mission in expanded
                    if cell.id not in finished
                    or (retry_failed and finished[cell.id]["status"] != "ok")]
            if len(todo) < len(cells):
                say(f"{len(cells) - len(todo)} of {len(cells)} cells finished before: "
                    "skipped")
            if todo:
                with _ctrl_c_kept() as interrupted, _quiet_dask(), \
                        _client(scheduler, workers, count, limit, say) as client:
                    _run(client, todo, store, len(cells) - len(todo), len(cells), say,
                         on_row, interrupted)
                if interrupted.is_set():  # (lost in a finalizer as the cluster stopped)
                    raise KeyboardInterrupt
            finished = store.finished()
            rows = [finished[cell.id] for cell in cells]
            return SweepResult(cells, rows, len(todo), store.write_table(rows), store)
    except KeyboardInterrupt:
        stored = sum(cell.id in store.finished() for cell in cells)
        raise SweepInterrupted(stored, len(cells), store.rows_path) from None


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C during a sweep, once its cluster has stopped: the rows stored are kept."""

    def __init__(self, stored: int, total: int, rows_path: Path):
        super().__init__(f"{stored} of {total} cells are stored in {rows_path}; the same "
                         "command resumes")
        self.stored, self.total, self.rows_path = stored, total, rows_path


# ---- the cluster --------------------------------------------------------------------------
@contextmanager
def _client(scheduler, workers, count, limit, say):
    import dask
    from dask.distributed import Client
    if scheduler is not None:
        with Client(scheduler) as client:
            if workers:
                say(f"waiting for {workers} workers at {scheduler}")
                client.wait_for_workers(workers)
            _announce(client, say)
            yield client
        return
    from dask.distributed import LocalCluster
    with dask.config.set(LOCAL_CONFIG), \
            LocalCluster(n_workers=count, threads_per_worker=1, processes=True,
                         memory_limit=limit, resources={"MEMORY": limit},
                         dashboard_address=":0", preload=[WORKER_SETUP]) as cluster, \
            Client(cluster) as client:
        _announce(client, say)
        yield client


def _worker_memory(text: str | None, count: int) -> int:
    """The memory limit of each local worker: `text`, else the memory available shared
    equally; UsageError below what a worker needs before it runs a cell."""
    from uvcheck.resources import available_bytes, parse_bytes, size_text
    limit = parse_bytes(text) if text is not None else available_bytes() // count
    if limit < MIN_WORKER_MEMORY:
        given = (f"--memory-per-worker {text}" if text is not None else
                 f"the memory available shared by {count} workers ({size_text(limit)} "
                 "each)")
        raise UsageError(f"{given} is below the {MIN_WORKER_MEMORY // 10**6} MB a worker "
                         "needs (Python, Dask and uvcheck take about 70 MB before a cell "
                         "starts); give each worker more, or use fewer workers")
    return limit


# Dask's loggers, and tornado's where its event loop reports a failed callback: Ctrl-C
# before a client call has started makes Dask's cancel callback fail on its loop (a
# traceback logged there, nothing lost)
QUIET_LOGGERS = ("distributed", "tornado.application")


@contextmanager
def _quiet_dask():
    """Dask's log lines (a worker restarted, a task cancelled as the sweep stops) and
    tornado's about Dask's loop are not for the sweep's user: each cell's outcome is in its
    row and its progress line."""
    loggers = [logging.getLogger(name) for name in QUIET_LOGGERS]
    levels = [logger.level for logger in loggers]
    for logger in loggers:
        logger.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        for logger, level in zip(loggers, levels):
            logger.setLevel(level)


@contextmanager
def _ctrl_c_kept() -> Iterator[threading.Event]:
    """An event set by Ctrl-C while the cluster runs, besides the KeyboardInterrupt as
    before. Python runs the handler wherever the main thread is, and there an interrupt
    raised inside a finalizer (a Dask future collected at that moment) is printed as
    "Exception ignored" and lost: the run checks the event, and that traceback is not
    printed. Nothing changes where Ctrl-C is ignored or outside the main thread."""
    interrupted = threading.Event()
    previous = (signal.getsignal(signal.SIGINT)
                if threading.current_thread() is threading.main_thread() else None)
    if not callable(previous):
        yield interrupted
        return

    def handler(signum, frame):
        interrupted.set()
        previous(signum, frame)

    def unraisable(info) -> None:
        if not (info.exc_type and issubclass(info.exc_type, KeyboardInterrupt)):
            hook(info)

    hook, sys.unraisablehook = sys.unraisablehook, unraisable
    signal.signal(signal.SIGINT, handler)
    try:
        yield interrupted
    finally:
        signal.signal(signal.SIGINT, previous)
        sys.unraisablehook = hook


def _has_dashboard() -> bool:
    try:
        import bokeh  # noqa: F401  (the dashboard needs it)
    except ImportError:
        return False
    return True


def _announce(client, say) -> None:
    workers = client.scheduler_info()["workers"]
    dashboard = client.dashboard_link if _has_dashboard() else "none (pip install bokeh)"
    say(f"cluster: {client.scheduler.address}, {len(workers)} workers; dashboard: "
        f"{dashboard}")


# ---- running ------------------------------------------------------------------------------
def _run(client, todo, store, done, total, say, on_row, interrupted) -> None:
    """Every cell of `todo` as a task, each row stored as its task ends, until all have
    or `interrupted` is set (KeyboardInterrupt; the tasks left are cancelled)."""
    from dask.distributed import as_completed
    workers = client.scheduler_info()["workers"].values()
    limits = [w.get("memory_limit") or 0 for w in workers]
    budget = int(min(limits) * WORKER_SHARE) if limits and min(limits) > 0 else None
    room = [w.get("resources", {}).get("MEMORY") for w in workers]
    largest = max(room) if room and None not in room else None  # None: no MEMORY resource
    clock = _Clock(done, total, say)
    run = uuid.uuid4().hex[:8]  # keys of this run only: a cancelled run leaves none behind
    futures = {}
    for cell, mission in todo:
        cell_budget = min(filter(None, (cell.max_memory, budget)), default=None)
        need, refusal = _memory_need(cell, mission, cell_budget)
        if refusal is not None:  # refused up front: the guard's message, no task
            row = base_row(cell) | {"status": "error", "error": refusal, "seconds": 0.0}
            _store(store, row, None, clock, cell, on_row)
            continue
        resources = {"MEMORY": min(need, largest)} if largest and need else None
        future = client.submit(run_cell, cell, cell_budget, key=f"cell-{cell.id}-{run}",
                               pure=False, resources=resources)
        futures[future] = cell
    pending = as_completed(list(futures))
    try:
        while futures:
            for future in pending.next_batch(block=False):
                cell = futures.pop(future)
                row, rewards = _outcome(future, cell)
                _store(store, row, rewards, clock, cell, on_row)
            if interrupted.is_set() or (futures and interrupted.wait(POLL_SECONDS)):
                raise KeyboardInterrupt
    finally:
        client.cancel(list(futures))


def _outcome(future, cell: Cell) -> tuple[dict, object]:
    """The cell's row. A result lost with its worker since the task ended is computed
    again (`result` waits for it); a task that failed (a bug, or `KilledWorker` when its
    worker died too often) is a failed cell; anything else (the scheduler gone) stops the
    sweep, and the cell runs on resume."""
    try:
        return future.result()
    except Exception as error:
        if future.status != "error":
            raise
        return base_row(cell) | {"status": "error", "seconds": None,
                                 "error": f"{type(error).__name__}: {error}"}, None


def _store(store, row, rewards, clock, cell, on_row) -> None:
    store.append(row, rewards)
    clock.tick(cell, row)
    if on_row:
        on_row(row)


def _memory_need(cell: Cell, mission, budget: int | None) -> tuple[int, str | None]:
    """Bytes to reserve for the cell, and the guard's message if it is refused up front.

    Only a fixed-tour (TSP) planning model, which has the dense layout alone, is refused
    here, by the guard's estimate. A free-navigation one goes to the API, which explores
    its reachable configurations and stops at the budget with the count so far (the dense
    estimate of a large map is far above what the horizon reaches); the world of an exact
    evaluation likewise (`WorldModel.compiled`). Such a cell reserves the whole budget."""
    from uvcheck.api import parse_variant
    from uvcheck.compiler.guard import guard
    from uvcheck.compiler.spaces import estimate_bytes, family_of
    from uvcheck.compiler.variants import WORLD
    planning = None if cell.variant == BASELINE else (parse_variant(cell.variant)
                                                      or mission.variant)
    world = parse_variant(cell.world) or WORLD if cell.kind == "simulate" and cell.exact \
        else None
    # the API builds on the default layout: its family says whether that explores
    dense = planning if planning is not None and not family_of(planning).explores() else None
    explored = any(v is not None and family_of(v).explores() for v in (planning, world))
    try:
        need = estimate_bytes(mission, dense, cell.horizon_steps) if dense else 0
        if explored:  # an exploration stops at the budget
            need += budget or 0
        if dense is not None and budget is not None:
            guard(mission, dense, cell.horizon_steps, budget)
    except BudgetError as err:
        return need, str(err)
    except UvcheckError:
        return 0, None  # not estimable here: the cell reports why
    return need, None


class _Clock:
    """`[12/42] ... ok (2.3 s); about 1 min 20 s left` on stderr as each cell ends."""

    def __init__(self, done: int, total: int, say):
        self.done, self.total, self.say = done, total, say
        self.first, self.started, self.failed = done, time.perf_counter(), 0

    def tick(self, cell: Cell, row: dict) -> None:
        self.done += 1
        ok = row["status"] == "ok"
        self.failed += not ok
        ran = self.done - self.first
        left = (time.perf_counter() - self.started) / ran * (self.total - self.done)
        what = f"ok ({row['seconds']:.1f} s)" if ok else f"error: {row['error']}"
        failed = f", {self.failed} failed" if self.failed else ""
        self.say(f"[{self.done}/{self.total}{failed}] {cell.describe()}: {what}; "
                 f"{_duration(left)} left")


def _duration(seconds: float) -> str:
    """A time left, as the progress lines show it.

    >>> _duration(42.4), _duration(125), _duration(7300)
    ('about 42 s', 'about 2 min 5 s', 'about 2 h 1 min')
    """
    if seconds < 60:
        return f"about {seconds:.0f} s"
    if seconds < 3600:
        return f"about {seconds // 60:.0f} min {seconds % 60:.0f} s"
    return f"about {seconds // 3600:.0f} h {seconds % 3600 // 60:.0f} min"
