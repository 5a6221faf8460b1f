"""The lower side's policies against the optimum: per instance the exact world values of the
fixed tour (I-AD-TSP) and of the two section tours (by stops, by aisles; docs/bounds.md),
each by the forward pass, beside V* where it is known, and the section tours' own time.

    python benchmarks/section_tours.py --instances "uv_tiny:5min,library_5:1,0,0" \
        --exact-from benchmarks/results/search-tenth-2026-12-24.jsonl

Instances are written as for benchmarks/search.py (MODEL:HORIZON or FLOOR:ALPHA). V* is read
from earlier rows of that script (`--exact-from`, their `exact`), not solved here. Every
section tour's plan value is checked against its forward value (they must agree).
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import jsonl_rows  # (this directory's module: the script's folder is on sys.path)
from search import instance, instance_list

from uvcheck import api
from uvcheck.compiler.sections import CUTS
from uvcheck.compiler.variants import Variant
from uvcheck.execution.controllers import TranslatedPolicy
from uvcheck.execution.forward import forward_value
from uvcheck.execution.policies import optimal_policy
from uvcheck.execution.section_tour import SectionTourPolicy
from uvcheck.execution.world import WorldModel


def rows(texts: list[str], known: dict[str, float]) -> list[dict]:
    out = []
    for text in texts:
        label, path, horizon, alpha = instance(text)
        job = api.prepare(path, horizon, alpha, "I-AD-FN")
        world = WorldModel.of(job.mission, job.horizon_steps)
        tour = optimal_policy(job.mission, job.horizon_steps, Variant.parse("I-AD-TSP"))
        row = {"instance": label, "horizon_steps": job.horizon_steps,
               "exact": known.get(label), "tour": forward_value(TranslatedPolicy(world,
                                                                               tour)).reward}
        for cut in CUTS:
            clock = time.perf_counter()
            policy = SectionTourPolicy.solved(world, cut)
            value = forward_value(policy).reward
            if abs(value - policy.plan.value) > 1e-9 * max(1.0, abs(value)):
                raise SystemExit(f"{label}: the {cut} plan's value {policy.plan.value!r} is not "
                                 f"its forward value {value!r}")
            row[cut], row[f"{cut}_seconds"] = value, time.perf_counter() - clock
        print(json.dumps(row), file=sys.stderr, flush=True)
        out.append(row)
    return out


def table(found: list[dict]) -> str:
    """One column per cut (and its seconds); "–" where a row predates the cut."""
    def cell(r: dict, key: str, spec: str) -> str:
        return "–" if r.get(key) is None else format(r[key], spec)

    lines = ["| instance | H | V* | I-AD-TSP | " + " | ".join(f"by {cut}" for cut in CUTS)
             + " | best below V* | seconds (" + ", ".join(CUTS) + ") |",
             "|---|---|---|---|" + "---|" * len(CUTS) + "---|---|"]
    for r in found:
        best = max([r["tour"]] + [r[cut] for cut in CUTS if r.get(cut) is not None])
        below = ("–" if r["exact"] is None
                 else f"{100 * (r['exact'] - best) / r['exact']:.4f} %")
        lines.append(f"| {r['instance']} | {r['horizon_steps']} | {cell(r, 'exact', '.4f')} | "
                     f"{r['tour']:.4f} | "
                     + " | ".join(cell(r, cut, ".4f") for cut in CUTS)
                     + f" | {below} | "
                     + ", ".join(cell(r, f"{cut}_seconds", ".1f") for cut in CUTS) + " |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", default="uv_tiny:5min,uv_tiny:10min")
    parser.add_argument("--exact-from", type=Path, action="append", default=[],
                        help="rows of benchmarks/search.py whose `exact` is V*")
    jsonl_rows.add_options(parser)
    args = parser.parse_args()
    jsonl_rows.report_or_measure(args, table, lambda: rows(instance_list(args.instances), {
        r["instance"]: r["exact"] for path in args.exact_from
        for r in jsonl_rows.read(path) if r.get("exact") is not None}))


if __name__ == "__main__":
    main()
