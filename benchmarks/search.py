"""The focused search's interval [L, U] by budget: per instance and state budget, the states
expanded, L, U, the gap and the search's own time (the prices before it are not counted),
beside the exact V* where it is given or fits.

    python benchmarks/search.py --instances "uv_tiny:5min,uv_tiny:10min,library_5:1,0,0" \
        --states 0,1000,5000,20000 --out benchmarks/results/search-DATE.jsonl
    python benchmarks/search.py --report benchmarks/results/search-DATE.jsonl

An instance is MODEL:HORIZON for a shipped model (uv_tiny:5min) or FLOOR:ALPHA for a floor
of models/maps/larger (library_5:1,0,0). A budget `tenth` is a tenth of the states of the
exact engine's model of that instance (where V* is solved), and `--gap` stops a search
once its interval is that narrow (relative to U), as `--gap` on the command line does:

    python benchmarks/search.py --instances "uv_tiny:10min,library_5:1,0,0" --states tenth \
        --gap 0.01 --exact-tasks 5 --max-memory 8GB
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import jsonl_rows  # (this directory's module: the script's folder is on sys.path)

from uvcheck import api
from uvcheck.bounded import certify
from uvcheck.errors import BudgetError

REPO = Path(__file__).resolve().parent.parent
FLOORS = REPO / "models" / "maps" / "larger"
QUERY = 'R{"reward"}max=? [ F "end" ]'


def instance(text: str) -> tuple[str, Path, str | None, str | None]:
    """(label, model path, horizon, alpha) of MODEL:HORIZON or FLOOR:ALPHA."""
    name, _, rest = text.partition(":")
    shipped = REPO / "models" / f"{name}.uvm"
    if shipped.exists():
        return f"{name} {rest}", shipped, rest, None
    return f"{name} α={rest}", FLOORS / f"{name}.uvm", None, rest


def instance_list(text: str) -> list[str]:
    """The instances of a comma-separated list (a floor's alpha has commas of its own:
    FLOOR:a,b,c is joined back)."""
    joined: list[str] = []
    for part in (t for t in text.split(",") if t):
        if joined and ":" not in part:
            joined[-1] += "," + part
        else:
            joined.append(part)
    return joined


TENTH = "tenth"  # a budget of a tenth of the exact model's states


def rows(texts: list[str], budgets: list[str], exact_tasks: int, memory: str,
         gap: float = 0.0) -> list[dict]:
    out = []
    for text in texts:
        label, path, horizon, alpha = instance(text)
        job = api.prepare(path, horizon, alpha, "I-AD-FN", memory)
        optimum, exact_states = None, None
        if len(job.mission.tasks) <= exact_tasks:
            try:
                result = api.check(path, horizon=horizon, alpha=alpha, variant="I-AD-FN",
                                   properties=(QUERY,), count_states=TENTH in budgets,
                                   max_memory=memory)
                optimum = next(iter(result.values.values()))
                exact_states = result.size.states if result.size else None
            except BudgetError:
                pass
        for budget in budgets:
            if budget == TENTH and exact_states is None:
                continue  # no exact model to take a tenth of
            states = exact_states // 10 if budget == TENTH else int(budget)
            clock = time.perf_counter()
            answer = certify(job.mission, job.horizon_steps, job.max_memory,
                             max_states=states, gap=gap)
            how = answer.certified
            row = {"instance": label, "horizon_steps": job.horizon_steps, "states": states,
                   "exact_states": exact_states, "gap_asked": gap,
                   "expanded": how.states_expanded, "lower": answer.lower.value,
                   "upper": answer.upper.value, "gap": answer.gap, "exact": optimum,
                   "search_seconds": how.timings.get("search", 0.0),
                   "total_seconds": time.perf_counter() - clock,
                   "stopped": how.search.stopped if how.search else None}
            print(json.dumps(row), file=sys.stderr, flush=True)
            out.append(row)
    return out


def table(found: list[dict]) -> str:
    lines = ["| instance | H | exact states | budget | expanded | V* | L | U | "
             "gap (U−L)/U | search s | total s |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in found:
        exact = "–" if r["exact"] is None else f"{r['exact']:.2f}"
        size = "–" if r.get("exact_states") is None else f"{r['exact_states']:,}"
        lines.append(f"| {r['instance']} | {r['horizon_steps']} | {size} | {r['states']:,} | "
                     f"{r['expanded']:,} | {exact} | {r['lower']:.2f} | {r['upper']:.2f} | "
                     f"{100 * r['gap']:.2f} % | {r['search_seconds']:.1f} | "
                     f"{r['total_seconds']:.1f} |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", default="uv_tiny:5min,uv_tiny:10min")
    parser.add_argument("--states", default="0,1000,5000",
                        help=f"the budgets: numbers of states, or {TENTH!r}")
    parser.add_argument("--gap", type=float, default=0.0,
                        help="stop a search at this relative gap (0: use the whole budget)")
    parser.add_argument("--exact-tasks", type=int, default=6,
                        help="solve V* for instances of at most this many task locations")
    parser.add_argument("--max-memory", default="2GB")
    jsonl_rows.add_options(parser)
    args = parser.parse_args()
    jsonl_rows.report_or_measure(args, table, lambda: rows(
        instance_list(args.instances), args.states.split(","), args.exact_tasks,
        args.max_memory, args.gap))


if __name__ == "__main__":
    main()
