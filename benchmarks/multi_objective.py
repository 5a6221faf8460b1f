#!/usr/bin/env python3
"""uvcheck against Storm on multi-objective queries: wall time, peak memory, agreement.

For `uv_tiny` at a ladder of horizons and three queries,

- the constrained optimum `multi(R{"reward"}max=? [ F "end" ], P>=0.95 [ F "home" ])`,
- the Pareto front `multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ])` and
- a constrained optimum of three objectives, one time-bounded (the flag product and the
  weight-vector search): `multi(R{"reward"}max=? [ F "end" ], P>=0.9 [ F "home" ],
  P>=0.02 [ F<=100s level shelf1 >= D99 ])`,

this script runs, for every (horizon, query),

1. uvcheck as a user does, `uvcheck MODEL --horizon T --json -q -p QUERY`, in a subprocess
   (wall time around it, peak RSS from os.wait4 on that child: `compare_storm.run_measured`);
2. Storm (stormpy's multi-objective engine, default settings) on the `--export-prism` output
   of the same MDP, in another subprocess (this script with `--storm-runner`), which times
   parsing + building and checking itself; the subprocess's wall time and peak RSS are
   measured the same way, and it is stopped after `--timeout` seconds;
3. agreement: the constrained optima within 1e-6 relative of Storm's; every vertex of our
   front inside Storm's over-approximation of the achievable set (1e-6 of the largest reward).

The ratio is Storm's build + check over uvcheck's whole run (start-up included), as in
compare_storm.py. With `--runs N` each tool runs N times per row (uvcheck's runs half before
Storm's and half after, so that a change of the machine's load falls on both); the table
gives the min and the median of each, and the ratio of the medians and of the minima; the
30× target is judged on the medians. Only the standard library is imported here, so the
children's peaks are their own.

    python benchmarks/multi_objective.py                       # 2, 3, 5, 7, 10 min
    python benchmarks/multi_objective.py --horizons 2min,5min --timeout 120 --markdown
    python benchmarks/multi_objective.py --horizons 10min --queries pareto --runs 3 \
        --storm-runs 2 --timeout 6000 --markdown --json-out benchmarks/results/FILE.json
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from compare_storm import (  # noqa: E402  (this directory's script, not a package)
    Measured,
    PeerRow,
    both_answered,
    environment,
    export_prism,
    find_uvcheck,
    load_line,
    property_formula,
    ran_as_storm_runner,
    render,
    run_measured,
    storm_build,
)

MODEL = "models/uv_tiny.uvm"
QUERIES = {
    "constrained": 'multi(R{"reward"}max=? [ F "end" ], P>=0.95 [ F "home" ])',
    "pareto": 'multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ])',
    "constrained3": 'multi(R{"reward"}max=? [ F "end" ], P>=0.9 [ F "home" ], '
                    'P>=0.02 [ F<=100s level shelf1 >= D99 ])',
}
HORIZONS = ["2min", "3min", "5min", "7min", "10min"]
RELATIVE = 1e-6
TIME_TARGET = 30.0


# ---------------------------------------------------------------- the Storm runner (child)

def storm_runner(prism_file: str, formula: str) -> None:
    """Build the MDP and check one multi-objective formula; print JSON on stdout."""
    stormpy, model, properties, times = storm_build(prism_file, formula)
    import stormpy.developer as developer
    clock = time.perf_counter()
    env = developer.Environment()  # default multi-objective settings
    result = developer.perform_multi_objective_model_checking(
        env, model, properties[0].get_raw_formula())
    checked = time.perf_counter() - clock
    answer = {"states": model.nr_states, "transitions": model.nr_transitions,
              "import_s": times["import_s"], "build_s": times["build_s"], "check_s": checked,
              "precision": float(env.modelchecker().multi().precision),
              "storm_version": stormpy.info.storm_version()}
    if hasattr(result, "get_value"):
        answer["value"] = result.get_value(model.initial_states[0])
    else:  # a Pareto query: the under- and over-approximations of the achievable set
        answer["under"] = [[float(x) for x in v]
                           for v in result.get_under_approximation().vertices]
        answer["over"] = [[[float(x) for x in h.normal_vector], float(h.offset)]
                          for h in result.get_over_approximation().halfspaces]
    print(json.dumps(answer))


# ---------------------------------------------------------------- one row

@dataclass
class Row(PeerRow):
    horizon: str
    query: str                 # a key of QUERIES
    uv_runs: list[Measured] = field(default_factory=list)      # the successful ones
    storm_runs: list[Measured] = field(default_factory=list)   # every one started
    storm_answers: list[dict] = field(default_factory=list)    # the Storm runner's JSON

    @property
    def uv_run(self) -> Measured | None:
        """The median run of uvcheck (by wall time; the lower of the two middle ones)."""
        ordered = sorted(self.uv_runs, key=lambda run: run.wall_s)
        return ordered[(len(ordered) - 1) // 2] if ordered else None

    @property
    def storm_run(self) -> Measured | None:
        return self.storm_runs[-1] if self.storm_runs else None

    def uv_seconds(self) -> list[float]:
        return [run.wall_s for run in self.uv_runs]

    def storm_seconds(self) -> list[float]:
        return [answer["build_s"] + answer["check_s"] for answer in self.storm_answers]

    @property
    def ratio(self) -> float | None:
        """Storm's median build + check over uvcheck's median whole run."""
        if self.storm_answers and self.uv_runs:
            return statistics.median(self.storm_seconds()) / statistics.median(
                self.uv_seconds())
        return None

    @property
    def ratio_of_minima(self) -> float | None:
        if self.storm_answers and self.uv_runs:
            return min(self.storm_seconds()) / min(self.uv_seconds())
        return None

    def answer(self) -> dict:
        assert self.uv is not None, "uvcheck did not answer"
        return self.uv["multi"][QUERIES[self.query]]


def uvcheck_command(uvcheck: str, horizon: str, query: str, *extra: str) -> list[str]:
    return [uvcheck, MODEL, "--horizon", horizon, "--json", "-q", "-p", QUERIES[query],
            *extra]


def run_row(horizon: str, query: str, uvcheck: str, timeout: float, runs: int = 1,
            storm_runs: int = 1) -> Row:
    """`runs` runs of uvcheck (the first half before Storm's, the rest after) and
    `storm_runs` of Storm; a failed run of either stops its runs."""
    row = Row(horizon, query)

    def run_uvcheck(count: int) -> None:
        for _ in range(count):
            if row.uv_error:
                return
            run = run_measured(uvcheck_command(uvcheck, horizon, query), timeout=timeout)
            if not run.ok:
                row.uv_error = run.failure()
                return
            answer = json.loads(run.stdout)
            if row.uv is not None and answer.get("multi") != row.uv.get("multi"):
                row.problems.append("uvcheck's answer differs between runs")
            row.uv = answer
            row.uv_runs.append(run)

    run_uvcheck((runs + 1) // 2)
    with tempfile.TemporaryDirectory(prefix="multi_objective_") as tmp:
        prism = Path(tmp) / "model.prism"
        row.storm_error = export_prism(uvcheck_command(uvcheck, horizon, query), prism)
        if not row.storm_error:
            formula = property_formula(prism.with_suffix(".props").read_text(),
                                       QUERIES[query])
            for _ in range(storm_runs):
                storm = run_measured([sys.executable, str(Path(__file__).resolve()),
                                      "--storm-runner", str(prism), formula], timeout=timeout)
                row.storm_runs.append(storm)
                if not storm.ok:
                    row.storm_error = (f"> {timeout:g} s" if storm.reason
                                       and "timeout" in storm.reason else storm.failure())
                    break
                row.storm_answers.append(json.loads(storm.stdout))
                row.storm = row.storm_answers[-1]
    run_uvcheck(runs - (runs + 1) // 2)
    return finish(row)


def finish(row: Row) -> Row:
    """Agreement of the constrained optimum, or of our front with Storm's approximations."""
    if not both_answered(row):
        return row
    if row.uv["states"] != row.storm["states"]:
        row.problems.append(f"states {row.uv['states']} vs Storm {row.storm['states']}")
    if row.query != "pareto":
        ours, theirs = row.uv["values"][QUERIES[row.query]], row.storm["value"]
        if abs(ours - theirs) > RELATIVE * max(abs(theirs), 1.0):
            row.problems.append(f"value {ours!r} vs Storm {theirs!r}")
        return row
    front = row.answer()["front"]
    scale = max(abs(a) for a, _ in front)
    outside = sum(1 for normal, offset in row.storm["over"] for a, b in front
                  if normal[0] * a + normal[1] * b > offset + RELATIVE * scale)
    if outside:
        row.problems.append(f"{outside} (vertex, half-space) pairs outside Storm's "
                            f"over-approximation")
    return row


# ---------------------------------------------------------------- the report

def _s(x: float | None) -> str:
    return "—" if x is None else (f"{x:.2f}" if x < 100 else f"{x:.0f}")


def _mb(run: Measured | None) -> str:
    return "—" if run is None else f"{run.maxrss_kib / 1024:.0f}"


def result_cell(row: Row) -> str:
    if not row.uv:
        return "—"
    if row.query != "pareto":
        return f"{row.uv['values'][QUERIES[row.query]]:.6f}"
    return f"{len(row.answer()['front'])} vertices"


def _spread(values: list[float]) -> str:
    """One value, or the min and the median of several."""
    if len(values) <= 1:
        return _s(values[0] if values else None)
    return f"{_s(min(values))} / {_s(statistics.median(values))}"


def table(rows: list[Row]) -> tuple[list[str], list[list[str]]]:
    several = any(len(r.uv_runs) > 1 or len(r.storm_answers) > 1 for r in rows)
    spread = " (min / median)" if several else ""
    header = ["horizon (steps)", "states", "query", "uvcheck result", f"uvcheck s{spread}",
              "uvcheck MB", f"Storm build s{spread}", f"Storm check s{spread}", "Storm MB",
              "ratio" + (" of medians" if several else ""),
              *(["ratio of minima"] if several else []), "values", "30× target"]
    body = []
    for r in rows:
        steps = f" ({r.uv['horizon_steps']})" if r.uv else ""
        states = f"{r.uv['states']:,}" if r.uv else "—"
        if r.storm_answers:
            storm = [_spread([a["build_s"] for a in r.storm_answers]),
                     _spread([a["check_s"] for a in r.storm_answers]), _mb(r.storm_run)]
        else:
            storm = [f"— ({r.storm_error})", "—", _mb(r.storm_run) if r.storm_run else "—"]
        ratio = r.ratio
        minima = r.ratio_of_minima
        if r.problems:
            values = "FAIL: " + "; ".join(r.problems)
        else:
            values = "agree" if r.uv and r.storm else "—"
            if values == "agree" and r.query == "pareto" and r.storm:
                values += f" (Storm: {len(r.storm['under'])} vertices)"
        if ratio is not None:
            target = "met" if ratio >= TIME_TARGET else "not met"
        elif r.storm_error and r.storm_error.startswith(">") and r.uv_run:
            target = f"Storm not finished (> {float(r.storm_error[2:-2]) / r.uv_run.wall_s:.0f}×)"
        else:
            target = "—"
        body.append([f"{r.horizon}{steps}", states, r.query, result_cell(r),
                     _spread(r.uv_seconds()), _mb(r.uv_run), *storm,
                     "—" if ratio is None else f"{ratio:.1f}×",
                     *([("—" if minima is None else f"{minima:.1f}×")] if several else []),
                     values, target])
    return header, body


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if ran_as_storm_runner(argv, storm_runner, "multi_objective.py"):
        return 0
    parser = argparse.ArgumentParser(description="uvcheck against Storm on multi-objective "
                                                 "queries of uv_tiny (time, memory, values).")
    parser.add_argument("--horizons", default=",".join(HORIZONS),
                        help="comma-separated horizons (default: %(default)s)")
    parser.add_argument("--queries", default=",".join(QUERIES),
                        help="comma-separated: constrained, pareto (default: both)")
    parser.add_argument("--timeout", type=float, default=600.0,
                        help="seconds allowed per run, uvcheck or Storm (default 600)")
    parser.add_argument("--runs", type=int, default=1,
                        help="runs of uvcheck per row (default 1; min and median shown)")
    parser.add_argument("--storm-runs", type=int, default=1,
                        help="runs of Storm per row (default 1)")
    parser.add_argument("--markdown", action="store_true", help="print a Markdown table")
    parser.add_argument("--json-out", type=Path, metavar="FILE", help="also save raw results")
    args = parser.parse_args(argv)
    queries = [q.strip() for q in args.queries.split(",") if q.strip()]
    unknown = [q for q in queries if q not in QUERIES]
    if unknown:
        parser.error(f"unknown queries {unknown} (known: {', '.join(QUERIES)})")
    if args.runs < 1 or args.storm_runs < 1:
        parser.error("--runs and --storm-runs must be at least 1")
    uvcheck = find_uvcheck()
    head = [("command", " ".join(["python benchmarks/multi_objective.py", *argv])),
            *environment(), ("model", MODEL),
            *((name, text) for name, text in QUERIES.items() if name in queries),
            ("measured", f"{args.runs} run(s) of uvcheck, {args.storm_runs} of Storm per "
                         f"row; Storm stopped after {args.timeout:g} s; peak = max RSS of the "
                         f"process (uvcheck's median run); MB = 2^20 bytes; ratio = Storm "
                         f"build + check over uvcheck's whole run (medians)")]
    print("\n".join(f"{k + ':':<12} {v}" for k, v in head), flush=True)
    load_before = os.getloadavg()[0]
    rows = []
    for horizon in (h.strip() for h in args.horizons.split(",") if h.strip()):
        for query in queries:
            print(f"running {query} at {horizon} ...", file=sys.stderr, flush=True)
            row = run_row(horizon, query, uvcheck, args.timeout, args.runs, args.storm_runs)
            rows.append(row)
            print(f"  uvcheck {_s(row.uv_run.wall_s if row.uv_run else None)} s, Storm "
                  + (_s(row.storm["build_s"] + row.storm["check_s"]) + " s" if row.storm
                     else str(row.storm_error))
                  + (f"  FAIL: {'; '.join(row.problems)}" if row.problems else ""),
                  file=sys.stderr, flush=True)
    precision = next((r.storm["precision"] for r in rows if r.storm), None)
    storm_version = next((r.storm["storm_version"] for r in rows if r.storm), None)
    tail = [load_line(load_before)]
    if storm_version:
        tail.append(("storm", f"Storm {storm_version} via stormpy, multi-objective engine, "
                              f"default settings (precision {precision:.3g})"))
    print("\n".join(f"{k + ':':<12} {v}" for k, v in tail))
    print()
    print(render(*table(rows), args.markdown))
    if args.json_out:
        args.json_out.write_text(json.dumps({"header": dict(head + tail), "rows": [{
            "horizon": r.horizon, "query": r.query,
            "uvcheck": {k: v for k, v in (r.uv or {}).items() if k != "file"} or None,
            "uvcheck_wall_s": r.uv_seconds(),
            "uvcheck_cpu_s": [run.cpu_s for run in r.uv_runs],
            "uvcheck_maxrss_kib": [run.maxrss_kib for run in r.uv_runs],
            "uvcheck_error": r.uv_error, "storm": r.storm_answers,
            "storm_wall_s": [run.wall_s for run in r.storm_runs],
            "storm_cpu_s": [run.cpu_s for run in r.storm_runs],
            "storm_maxrss_kib": [run.maxrss_kib for run in r.storm_runs],
            "storm_error": r.storm_error, "ratio_of_medians": r.ratio,
            "ratio_of_minima": r.ratio_of_minima, "problems": r.problems} for r in rows]},
            indent=2, default=str) + "\n")
    return 1 if any(r.problems for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
