"""Table I as a sweep on 1 and 2 local workers: the speed-up, and the scheduling overhead
per cell (docs/sweeps.md).

    python benchmarks/sweep_scaling.py                  # map P, 3 bounds, 7 rows: 21 cells
    python benchmarks/sweep_scaling.py --maps PF --runs 1000   # the whole Table I

Each run gets a fresh LocalCluster whose workers have imported uvcheck before the clock
starts, and a fresh output folder, so every cell runs. The overhead per cell is what the
sweep's wall time on one worker adds to the cells' own time (measured inside each cell):
scheduling, moving the cell and its row, storing the row, progress.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def spec_for(maps: str, runs: int):
    from uvcheck.sweeps.table1 import table1_spec
    partial, full = REPO / "models" / "uv_tiny.uvm", REPO / "models" / "uv_tiny_fc.uvm"
    spec = table1_spec(partial, full, runs, seed=1)
    if maps == "PF":
        return spec
    return replace(spec, models=spec.models[:1], model_names=spec.model_names[:1])


def timed_sweep(spec, workers: int) -> tuple[float, float, int]:
    """Wall seconds of the sweep, the sum of its cells' own seconds, and its cell count."""
    from dask.distributed import Client, LocalCluster

    from uvcheck.sweeps.runner import run_sweep
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        client.run(lambda: __import__("uvcheck.api") and __import__("uvcheck.sweeps.cells"))
        with tempfile.TemporaryDirectory() as out:
            started = time.perf_counter()
            result = run_sweep(spec, out, scheduler=cluster.scheduler_address)
            wall = time.perf_counter() - started
    if result.failed:
        sys.exit(f"{len(result.failed)} cells failed: {result.failed[0]['error']}")
    return wall, sum(row["seconds"] for row in result.rows), len(result.rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maps", choices=("P", "PF"), default="P")
    parser.add_argument("--runs", type=int, default=100, help="executions per cell")
    parser.add_argument("--workers", default="1,2", help="worker counts, e.g. 1,2,4")
    args = parser.parse_args()
    spec = spec_for(args.maps, args.runs)
    print(f"Table I sweep, maps {args.maps}, {args.runs} runs per cell; {os.cpu_count()} "
          f"cores; load average {os.getloadavg()[0]:.1f}")
    print(f"{'workers':>7} {'cells':>5} {'wall s':>8} {'cells s':>8} {'speed-up':>8} "
          f"{'overhead/cell':>14}")
    first = None
    for workers in (int(w) for w in args.workers.split(",")):
        wall, own, cells = timed_sweep(spec, workers)
        first = first or wall
        overhead = (wall * workers - own) / cells  # worker time not spent inside a cell
        print(f"{workers:>7} {cells:>5} {wall:>8.1f} {own:>8.1f} {first / wall:>7.2f}x "
              f"{overhead * 1000:>11.0f} ms", flush=True)


if __name__ == "__main__":
    main()
