"""The bounded engine's interval [L, U] on the I-AD-FN optimum, beside the exact V* where it
fits: per instance the gap, the time and the peak memory (the peak resident size of a fresh
child process that computes only the interval).

Instances: uv_tiny at 5/10/15 min, the shipped 5- and 8-location floors and the library
floors of 10-40 locations (models/maps/larger, made by `uvcheck experiment larger-maps`) at
the three Table I bounds H(α). V* is solved only for floors of at most --exact-tasks task
locations (uv_tiny always), within the memory budget. `--floors DIR` reads the floors from
another folder (floors the project does not ship, as `uvcheck.larger_maps.write_maps` writes
them with another seed); their rows are labelled with the folder's name.

    python benchmarks/bounds.py --out benchmarks/results/bounds-DATE.jsonl
    python benchmarks/bounds.py --maps library_8 --alphas "0,0.5,0.5" --exact-tasks 0
    python benchmarks/bounds.py --maps library_40 --floors seed2 --alphas "1,0,0"
    python benchmarks/bounds.py --report benchmarks/results/bounds-DATE.jsonl
"""
from __future__ import annotations

import argparse
import multiprocessing
import resource
import sys
import time
from pathlib import Path

import jsonl_rows  # (this directory's module: the script's folder is on sys.path)

from uvcheck import api
from uvcheck.bounded import certify
from uvcheck.errors import BudgetError

REPO = Path(__file__).resolve().parent.parent
FLOORS = REPO / "models" / "maps" / "larger"
ALPHAS = ("1,0,0", "0.5,0.5,0", "0,0.5,0.5")
QUERY = 'R{"reward"}max=? [ F "end" ]'


def instances(names: list[str], alphas: tuple[str, ...] = ALPHAS, floors: Path = FLOORS):
    """(label, model path, horizon, alpha) of every instance (the floors at `alphas`, read
    from `floors`; a floor of another folder than the shipped one is labelled with it)."""
    where = "" if floors.resolve() == FLOORS.resolve() else f"{floors.name}/"
    for name in names:
        if name == "uv_tiny":
            for minutes in (5, 10, 15):
                yield (f"uv_tiny {minutes} min", REPO / "models" / "uv_tiny.uvm",
                       f"{minutes}min", None)
        else:
            for alpha in alphas:
                yield f"{where}{name} α={alpha}", floors / f"{name}.uvm", None, alpha


def tasks_of(path: Path) -> int:
    return len(api.load(path).tasks)


def measure(label, path, horizon, alpha, exact: bool, budget: str) -> dict:
    job = api.prepare(path, horizon, alpha, "I-AD-FN", budget)
    row = {"instance": label, "tasks": len(job.mission.tasks),
           "horizon_steps": job.horizon_steps}
    with multiprocessing.get_context("fork").Pool(1) as child:
        row.update(child.apply(_interval, (job.mission, job.horizon_steps, job.max_memory)))
    row["exact"] = None
    if exact:
        try:
            result = api.check(path, horizon=horizon, alpha=alpha, variant="I-AD-FN",
                               properties=(QUERY,), count_states=False, max_memory=budget)
            row["exact"] = next(iter(result.values.values()))
        except BudgetError as err:
            row["exact_note"] = err.message
    return row


def _interval(mission, horizon_steps, budget) -> dict:
    """The interval, its time and this process's peak resident size (run in a child)."""
    clock = time.perf_counter()
    answer = certify(mission, horizon_steps, budget)
    return {"lower": answer.lower.value, "upper": answer.upper.value, "gap": answer.gap,
            "seconds": time.perf_counter() - clock,
            "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
            "lower_how": answer.lower.how, "upper_how": answer.upper.how}


def table(rows: list[dict]) -> str:
    head = ("| instance | tasks | H | V* | L | U | U above V* | gap (U−L)/U | time s | peak MB "
            "|\n|---|---|---|---|---|---|---|---|---|---|")
    lines = [head]
    for r in rows:
        exact = r.get("exact")
        above = f"{100 * (r['upper'] - exact) / exact:.2f} %" if exact else "–"
        cells = [r["instance"], r["tasks"], r["horizon_steps"],
                 f"{exact:.2f}" if exact else "–", f"{r['lower']:.2f}", f"{r['upper']:.2f}",
                 above, f"{100 * r['gap']:.2f} %", f"{r['seconds']:.1f}", f"{r['peak_mb']:.0f}"]
        lines.append("| " + " | ".join(str(c) for c in cells) + " |")
    return "\n".join(lines)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maps", default="uv_tiny,library_5,strands_library_5,library_8,"
                        "strands_library_8,library_10,library_20,library_40")
    parser.add_argument("--exact-tasks", type=int, default=6,
                        help="solve V* exactly for floors of at most this many tasks")
    parser.add_argument("--max-memory", default="3GB")
    parser.add_argument("--alphas", default=";".join(ALPHAS),
                        help="the floors' bounds H(alpha), separated by ';'")
    parser.add_argument("--floors", type=Path, default=FLOORS,
                        help="the folder of the floors (default: the shipped ones)")
    jsonl_rows.add_options(parser)
    args = parser.parse_args(argv)
    if args.report:
        print(table(jsonl_rows.read(args.report)))
        return
    rows = []
    for label, path, horizon, alpha in instances(args.maps.split(","),
                                                 tuple(args.alphas.split(";")), args.floors):
        exact = label.startswith("uv_tiny") or tasks_of(path) <= args.exact_tasks
        print(f"{label} ...", file=sys.stderr, flush=True)
        rows.append(measure(label, path, horizon, alpha, exact, args.max_memory))
        jsonl_rows.write(args.out, rows)
    print(table(rows))


if __name__ == "__main__":
    main()
