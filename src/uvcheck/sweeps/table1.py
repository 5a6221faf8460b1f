"""Table I as a sweep: the shipped spec `table1.toml` run on Dask, gathered into the
`uvcheck.experiments.Table1` that `uvcheck experiment table1` prints and writes.

Each cell is `uvcheck simulate MAP --horizon H --model ROW --world I-AD-FN --runs N` with the
stream `SeedSequence([seed, map, bound, row])`, which is the cell of
`uvcheck.experiments.table1` at the same seed: the same rewards, exact values, policy
values and fallbacks, and so the same Kolmogorov-Smirnov p-values.
"""
from __future__ import annotations

import tempfile
import time
import warnings
from dataclasses import replace
from pathlib import Path

from uvcheck.errors import UsageError
from uvcheck.shipped import shipped_model

from . import SHIPPED
from .runner import SweepResult, run_sweep
from .spec import load_spec


def table1(runs: int = 1000, seed: int = 1, partial: str | Path | None = None,
           full: str | Path | None = None, max_memory: str | int | None = None,
           exact: bool = True, per_map_bounds: bool = False, out: str | Path | None = None,
           scheduler: str | None = None, workers: int | None = None,
           memory_per_worker: str | None = None, progress=None):
    """`uvcheck.experiments.table1(runs, seed, partial, full, max_memory, exact,
    per_map_bounds)` as a sweep; its cells are stored in `out` (resumable; default a
    temporary folder) and run on `scheduler` or a LocalCluster of `workers`."""
    from uvcheck import experiments
    if runs < 2:
        raise UsageError("--runs must be at least 2 (a standard deviation needs two)")
    from uvcheck.api import check_most_runs
    check_most_runs(runs)
    started = time.perf_counter()
    paths = {"P": Path(partial) if partial else shipped_model(experiments.MAPS[0][1]),
             "F": Path(full) if full else shipped_model(experiments.MAPS[1][1])}
    spec = table1_spec(paths["P"], paths["F"], runs, seed, max_memory, exact, per_map_bounds)
    with tempfile.TemporaryDirectory(prefix="table1-") as scratch:
        result = run_sweep(spec, out or scratch, scheduler, workers, memory_per_worker,
                           progress=progress)
        return gather(result, paths, runs, seed, per_map_bounds,
                      time.perf_counter() - started)


def table1_spec(partial: Path, full: Path, runs: int, seed: int, max_memory=None,
                exact: bool = True, per_map_bounds: bool = False):
    """The shipped spec on these two maps, with these options."""
    from uvcheck.resources import parse_bytes
    spec = load_spec(SHIPPED["table1"]).with_models(
        (partial, full), alpha_from=None if per_map_bounds else partial)
    budget = parse_bytes(max_memory) if isinstance(max_memory, str) else max_memory
    assert spec.simulate is not None, "the shipped Table I spec simulates"
    return replace(spec, max_memory=budget,
                   simulate=replace(spec.simulate, runs=runs, seeds=(seed,), exact=exact))


def gather(result: SweepResult, paths: dict, runs: int, seed: int, per_map_bounds: bool,
           seconds: float):
    """The rows of the Table I sweep as `experiments.Table1` (cells, bounds, KS p-values)."""
    from uvcheck import experiments
    from uvcheck.alpha import AlphaBound, alpha_bound
    from uvcheck.api import load
    conns = [conn for conn, _ in experiments.MAPS]
    missions = {conn: load(paths[conn]) for conn in conns}
    own = {(conn, b): alpha_bound(missions[conn], alpha) for conn in conns
           for b, (_, alpha) in enumerate(experiments.BOUNDS)}
    bounds = {}
    for (conn, b), bound in own.items():
        used = bound if per_map_bounds else own[("P", b)]
        bounds[(conn, b)] = AlphaBound(used.alpha, used.tour_seconds, used.service_seconds,
                                       used.seconds, missions[conn].horizon_steps(used.seconds))
    cells = {}
    for cell, row in zip(result.cells, result.rows):
        m, b, r = cell.index
        conn, name = conns[m], experiments.ROWS[r]
        entry = experiments.Cell(name, conn, b, row["horizon_seconds"], row["horizon_steps"],
                                 seconds=row["seconds"] or 0.0)
        if row["status"] == "ok":
            entry.summary = {k: row[k] for k in ("runs", "mean", "std", "sem", "min", "max")}
            entry.rewards = result.store.rewards(cell.id)
            entry.exact, entry.policy_value = row["exact"], row["policy_value"]
            entry.fallbacks = row["fallbacks"]
        else:
            entry.reason = row["error"]
        cells[(name, conn, b)] = entry
    for (_, conn, b), entry in cells.items():  # no world policy: no exact values
        if cells[("I-AD-FN", conn, b)].reason is not None:
            entry.exact = None
    ks = {(name, b): _ks(cells[(name, "P", b)], cells[(name, "F", b)])
          for name in experiments.ROWS for b in range(len(experiments.BOUNDS))}
    order = {(name, conn, b): cells[(name, conn, b)] for conn in conns
             for b in range(len(experiments.BOUNDS)) for name in experiments.ROWS}
    return experiments.Table1(runs, seed, {k: str(v) for k, v in paths.items()}, bounds,
                              order, ks, seconds, own, per_map_bounds)


def _ks(p, f) -> float | None:
    from scipy.stats import ks_2samp
    if p.rewards is None or f.rewards is None:
        return None
    with warnings.catch_warnings():  # scipy may switch from exact to asymp
        warnings.simplefilter("ignore", RuntimeWarning)
        return float(ks_2samp(p.rewards, f.rewards).pvalue)
