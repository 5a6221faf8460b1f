"""The receding-horizon controller with and without its kept search graphs, paired in one
run: per instance and budget N, the same seeded runs (`uvcheck simulate --receding N
--seed S` draws the same) with each, and per controller the wall time per run, the states
expanded per decision, the simulated mean ± its standard error, and the exact value by the
forward pass (the same controller after the runs, as `simulate` computes it) where its
searches fit.

    python benchmarks/receding.py --instances uv_tiny:2min,uv_tiny:5min --states 500,2000 \
        --runs 200 --out benchmarks/results/receding-DATE.jsonl
    python benchmarks/receding.py --report benchmarks/results/receding-DATE.jsonl
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import jsonl_rows  # (this directory's module: the script's folder is on sys.path)
import numpy as np

from uvcheck import api
from uvcheck.bounded import receding_controller
from uvcheck.bounded.search import RecedingSearch
from uvcheck.errors import BudgetError
from uvcheck.execution.evaluate import Executor
from uvcheck.execution.forward import forward_value
from uvcheck.execution.simulator import simulate

REPO = Path(__file__).resolve().parent.parent


def measured(controller: RecedingSearch, runs: int, seed: int, exact_searches: int) -> dict:
    """One controller's runs, then its exact value (None beyond `exact_searches` more
    searches)."""
    clock = time.perf_counter()
    run = simulate(controller.world.arrays, Executor(controller), runs,
                   np.random.default_rng(seed))
    seconds = time.perf_counter() - clock
    summary = run.summary()
    row = {"searches": controller.searches, "reused": controller.reused,
           "expanded_per_decision": controller.expansions / max(controller.searches, 1),
           "mean": float(summary["mean"]), "sem": float(summary["sem"]),
           "seconds_per_run": seconds / runs}
    controller.allow(exact_searches)
    clock = time.perf_counter()
    try:
        row["exact"] = forward_value(controller).reward
    except BudgetError:
        row["exact"] = None
    row["exact_seconds"] = time.perf_counter() - clock
    row["exact_searches"] = controller.searches
    return row


def rows(texts: list[str], budgets: list[int], runs: int, seed: int,
         exact_searches: int) -> list[dict]:
    out = []
    for text in texts:
        name, _, horizon = text.partition(":")
        job = api.prepare(REPO / "models" / f"{name}.uvm", horizon, None, "I-AD-FN")
        clock = time.perf_counter()
        made = receding_controller(job.mission, job.horizon_steps, 1)
        setup = time.perf_counter() - clock
        for states in budgets:
            for reuse in (False, True):
                controller = RecedingSearch(made.upper, made.fallback, states, reuse=reuse)
                row = {"instance": f"{name} {horizon}", "horizon_steps": job.horizon_steps,
                       "states": states, "reuse": reuse, "runs": runs, "seed": seed,
                       "setup_seconds": setup,
                       **measured(controller, runs, seed, exact_searches)}
                print(json.dumps(row), file=sys.stderr, flush=True)
                out.append(row)
    return out


def table(found: list[dict]) -> str:
    lines = ["| instance | H | N | graphs | s per run | expanded per decision | decisions "
             "searched (from a kept graph) | mean ± s.e. | exact | exact s |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in found:
        exact = "–" if r["exact"] is None else f"{r['exact']:.3f}"
        lines.append(f"| {r['instance']} | {r['horizon_steps']} | {r['states']:,} | "
                     f"{'kept' if r['reuse'] else 'fresh'} | {r['seconds_per_run']:.4f} | "
                     f"{r['expanded_per_decision']:.1f} | {r['searches']:,} "
                     f"({r['reused']:,}) | {r['mean']:.2f} ± {r['sem']:.2f} | {exact} | "
                     f"{r['exact_seconds']:.1f} |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", default="uv_tiny:2min,uv_tiny:5min",
                        help="MODEL:HORIZON of shipped models, comma-separated")
    parser.add_argument("--states", default="500,2000", help="the budgets N")
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--exact-searches", type=int, default=5_000,
                        help="searches the exact value may take after the runs")
    jsonl_rows.add_options(parser)
    args = parser.parse_args()
    jsonl_rows.report_or_measure(args, table, lambda: rows(
        [t for t in args.instances.split(",") if t], [int(s) for s in args.states.split(",")],
        args.runs, args.seed, args.exact_searches))


if __name__ == "__main__":
    main()
