#!/usr/bin/env python3
"""What one worker of a multi-objective search allocates, against the memory guard's formula.

The Pareto front's sweeps run in forked worker processes (`engine.multi`): each inherits the
model's matrices and what the sweeps share, and allocates its own scratch
(`engine.sweep.scratch_bytes`: value layers, the decision table, each sweep's policy and
its copy handed back). The memory guard (`compiler.guard.guard_workers`) counts that
scratch once per worker. For `uv_tiny` at a few horizons this script forks one worker the
way the search does (after the shared parts are made) and measures, in the worker,

- *traced*: the peak of the worker's own allocations (tracemalloc, which numpy reports to)
  over the two extreme vertices and one probe of the front (sweeps, evaluations and the
  pickled vertices handed back);
- *private*: the worker's private memory once they are done (Private_Dirty of
  /proc/self/smaps_rollup less its value just after the fork: pages it wrote, its own
  buffers and the copies of the parent's pages it touched),

beside the formula. The formula is meant to be at least *traced*.

    python benchmarks/worker_memory.py                  # 3, 5, 7, 10 min
    python benchmarks/worker_memory.py --horizons 10min --markdown
"""
from __future__ import annotations

import argparse
import multiprocessing
import sys
import tracemalloc
from pathlib import Path

MODEL = "models/uv_tiny.uvm"
QUERY = 'multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ])'


def _private_dirty() -> int:
    for line in Path("/proc/self/smaps_rollup").read_text().splitlines():
        if line.startswith("Private_Dirty:"):
            return int(line.split()[1]) * 1024
    return 0


def _worker(search, connection) -> None:
    """One worker's sweeps: the two extremes and the probe between them, as the search
    hands them out; (traced peak, private growth) sent back."""
    import pickle

    import numpy as np

    from uvcheck.engine.multi import TIE_WEIGHT, Vertex

    def handed_back(vertex: Vertex) -> Vertex:
        """As the worker hands it back: pickled, then its policy dropped (the searching
        process keeps it, not the worker)."""
        pickle.dumps(vertex)
        return Vertex(vertex.values, np.empty(0), vertex.weights)

    start = _private_dirty()
    tracemalloc.start()
    first = handed_back(search.vertex((1.0, TIE_WEIGHT)))
    second = handed_back(search.vertex((TIE_WEIGHT, 1.0)))
    segment = search._segment(first, second)
    if segment is not None:
        ua, normal = segment
        pickle.dumps(search.probe((float(normal[0]), float(normal[1])), float(normal @ ua),
                                  normal, None, 0.0))
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    connection.send((peak, _private_dirty() - start))


def measure(horizon: str) -> list[str]:
    from uvcheck import api
    from uvcheck.answers import question
    from uvcheck.engine import multi
    from uvcheck.engine.sweep import scratch_bytes, shared_sweeps
    job = api.prepare(MODEL, horizon=horizon, properties=(QUERY,))
    compiled = job.build("auto")
    mdp = compiled.mdp
    asked = question(compiled, job.properties[0])
    search = multi._Search(mdp, asked.objectives, asked.home, 1e-9, multi.MAX_SWEEPS)
    with shared_sweeps(mdp):
        search.share()  # what the parent makes before it forks the workers
        receive, send = multiprocessing.get_context("fork").Pipe(duplex=False)
        child = multiprocessing.get_context("fork").Process(target=_worker,
                                                            args=(search, send))
        child.start()
        peak, private = receive.recv()
        child.join()
    formula = scratch_bytes(mdp)
    mb = 2**20
    return [horizon, f"{mdp.n_configs + mdp.n_chance:,}", f"{mdp.n_choices:,}",
            f"{peak / mb:.1f}", f"{private / mb:.1f}", f"{formula / mb:.1f}",
            f"{formula / peak:.2f}"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--horizons", default="3min,5min,7min,10min")
    parser.add_argument("--markdown", action="store_true")
    args = parser.parse_args(argv)
    header = ["horizon", "columns", "choices", "traced MB", "private MB", "formula MB",
              "formula / traced"]
    rows = [measure(h.strip()) for h in args.horizons.split(",") if h.strip()]
    if args.markdown:
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for row in rows:
            print("| " + " | ".join(row) + " |")
    else:
        widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
        for row in [header, *rows]:
            print("  ".join(cell.rjust(w) for cell, w in zip(row, widths)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
