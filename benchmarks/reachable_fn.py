"""Free navigation on generated maps: the reachable layout against the dense one and Storm.

A seeded family of maps (a ring of shelves around a base with a spoke to every fourth
shelf, a grid of shelves, a generated library floor), each with a short uv_tiny-style
service (time step 1 s), for every free-navigation variant and a few horizons. Every case
runs as a user runs it, each in its own measured subprocess (`compare_storm.run_measured`:
wall time and that child's peak memory):

- `uvcheck FILE --horizon T --model V --json -q --layout reachable`,
- the same with `--layout dense` (skipped or refused where the dense layout does not fit),
- Storm on the same MDP exported to the PRISM language (`compare_storm.py --storm-runner`:
  stormpy parse, build and check, Storm's default settings).

Values must agree within 1e-6 relative and the state/choice/transition counts exactly; a
row that does not is marked. Examples:

    python benchmarks/reachable_fn.py                      # the default set (a few minutes)
    python benchmarks/reachable_fn.py --kinds ring --sizes 20 --horizons 40s --variants I-AD-FN
    python benchmarks/reachable_fn.py --no-storm --no-dense --sizes 100 --horizons 20s
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import compare_storm as cs  # noqa: E402  (the measured subprocesses and the Storm runner)

FREE_NAVIGATION = ("I-AD-FN", "I-ST-FN", "I-ND-FN", "S-ST-FN", "S-ND-FN")
PROPERTY = 'R{"reward"}max=? [ F "end" ]'
# The generated floors' service, shipped with the models.
SERVICE = (Path(__file__).resolve().parent.parent / "models" / "ring_service.uvm"
           ).read_text(encoding="utf-8")
# (kind, locations, horizon): from about 1e4 to a few 1e6 explicit states under I-AD-FN.
DEFAULT_CASES = [("ring", 10, "30s"), ("ring", 20, "30s"), ("ring", 20, "40s"),
                 ("grid", 20, "30s"), ("library", 20, "40s"), ("ring", 40, "30s"),
                 ("ring", 100, "20s"), ("grid", 100, "20s")]


def _difficulty(rng) -> str:
    p = rng.dirichlet([2, 2, 2]).round(3)
    return f"{{low: {p[0]}, medium: {p[1]}, high: {round(1 - p[0] - p[1], 3)}}}"


def _travel(rng, uncertain: bool) -> str:
    a = int(rng.integers(2, 5))
    return f"{{{a} s: 0.7, {a + int(rng.integers(1, 3))} s: 0.3}}" if uncertain else f"{a} s"


def map_text(kind: str, n: int, seed: int) -> str:
    """The map block of a generated map with n task locations."""
    rng = np.random.default_rng(seed)
    shelves = [f"s{i}" for i in range(n)]
    if kind == "library":
        from uvcheck.maps.generate import generate_floor
        floor = generate_floor("library", n, seed)
        nodes, shelves = list(floor.nodes), list(floor.tasks)
        edges = [(a, b, f"{math.ceil(t)} s") for (a, b), t in floor.edges.items() if a < b]
    elif kind == "ring":
        nodes = ["base"] + shelves
        edges = [(shelves[i], shelves[(i + 1) % n], _travel(rng, i % 3 == 0)) for i in range(n)]
        edges += [("base", shelves[i], _travel(rng, False)) for i in range(0, n, 4)]
    elif kind == "grid":
        side = math.ceil(math.sqrt(n))
        nodes = ["base"] + shelves
        edges = [("base", shelves[0], _travel(rng, False))]
        for i in range(n):
            for j in (i + 1, i + side):
                if j < n and (j == i + side or j % side):
                    edges.append((shelves[i], shelves[j], _travel(rng, (i + j) % 4 == 0)))
    else:
        raise SystemExit(f"unknown map kind {kind!r}: ring, grid or library")
    lines = [f"  node {v};" for v in nodes] + ["  start base;"]
    lines += [f"  task {v} uv difficulty {_difficulty(rng)};" for v in shelves]
    lines += [f"  edge {a} -- {b} : {t};" for a, b, t in edges]
    return "map {\n" + "\n".join(lines) + "\n}"


def model_text(kind: str, n: int, seed: int, variant: str) -> str:
    return (f'model "{kind}_{n}" {{ time_step = 1 s; }}\n\n{SERVICE}\n\n'
            f"{map_text(kind, n, seed)}\n\nplanner {{ model = {variant}; }}\n")


@dataclass
class Result:
    wall_s: float | None = None
    rss_kib: int | None = None
    data: dict | None = None
    error: str | None = None


def run_uvcheck(uvcheck: str, path: Path, horizon: str, layout: str, timeout: float) -> Result:
    run = cs.run_measured([uvcheck, str(path), "--horizon", horizon, "--json", "-q",
                           "-p", PROPERTY, "--layout", layout], timeout=timeout)
    if not run.ok:
        return Result(error=run.failure())
    return Result(run.wall_s, run.maxrss_kib, json.loads(run.stdout))


def run_storm(uvcheck: str, path: Path, horizon: str, timeout: float) -> Result:
    prism = path.with_suffix(".prism")
    export = cs.run_measured([uvcheck, str(path), "--horizon", horizon, "-q", "--no-count",
                              "-p", PROPERTY, "--export-prism", str(prism)], timeout=timeout)
    if not export.ok:
        return Result(error=f"export: {export.failure()}")
    formula = cs.property_formula(prism.with_suffix(".props").read_text(), PROPERTY)
    run = cs.run_measured([sys.executable, str(Path(cs.__file__).resolve()), "--storm-runner",
                           str(prism), formula], timeout=timeout,
                          memory_limit_kib=cs.default_memory_limit_kib())
    if not run.ok:
        return Result(error=run.failure())
    return Result(run.wall_s, run.maxrss_kib, json.loads(run.stdout))


def agreement(reachable: Result, *others: Result) -> str:
    if reachable.data is None:
        return "-"
    ours = reachable.data
    value = cs._number(ours["values"][PROPERTY])
    problems = []
    for other in others:
        if other.data is None:
            continue
        theirs = other.data
        their_value = cs._number(theirs["values"][PROPERTY] if "values" in theirs
                                 else theirs["value"])
        if abs(value - their_value) > max(cs.RELATIVE * abs(their_value), cs.ABSOLUTE):
            problems.append(f"value {value!r} vs {their_value!r}")
        for key in ("states", "choices", "transitions"):
            if theirs.get(key) is not None and theirs[key] != ours[key]:
                problems.append(f"{key} {ours[key]} vs {theirs[key]}")
    return "; ".join(problems) or "yes"


def _cell(result: Result) -> list[str]:
    if result.error:
        return ["refused" if "memory budget" in result.error else result.error[:28], ""]
    if result.wall_s is None:
        return ["-", "-"]
    return [f"{result.wall_s:.2f}", f"{result.rss_kib / 1024:.0f}"]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--kinds", help="comma-separated map kinds (ring, grid, library)")
    parser.add_argument("--sizes", help="comma-separated numbers of task locations")
    parser.add_argument("--horizons", help="comma-separated horizons, e.g. 30s,40s")
    parser.add_argument("--variants", default=",".join(FREE_NAVIGATION))
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--no-storm", action="store_true")
    parser.add_argument("--no-dense", action="store_true")
    parser.add_argument("--timeout", type=float, default=120.0, help="seconds per run")
    args = parser.parse_args(argv)
    cases = DEFAULT_CASES
    if args.kinds or args.sizes or args.horizons:
        cases = [(k, int(n), h) for k in (args.kinds or "ring").split(",")
                 for n in (args.sizes or "20").split(",")
                 for h in (args.horizons or "30s").split(",")]
    uvcheck = cs.find_uvcheck()
    header = ["map", "n", "T", "variant", "states", "reach s", "MB", "dense s", "MB",
              "Storm s", "MB", "Storm/reach", "agree"]
    body = []
    with tempfile.TemporaryDirectory(prefix="reachable_fn_") as tmp:
        for kind, n, horizon in cases:
            for variant in args.variants.split(","):
                path = Path(tmp) / f"{kind}_{n}_{variant}.uvm"
                path.write_text(model_text(kind, n, args.seed, variant))
                reachable = run_uvcheck(uvcheck, path, horizon, "reachable", args.timeout)
                dense = Result() if args.no_dense else run_uvcheck(uvcheck, path, horizon,
                                                                  "dense", args.timeout)
                storm = Result() if args.no_storm else run_storm(uvcheck, path, horizon,
                                                                args.timeout)
                ratio = (f"{storm.wall_s / reachable.wall_s:.1f}"
                         if storm.wall_s and reachable.wall_s else "-")
                states = f"{reachable.data['states']:,}" if reachable.data else "-"
                body.append([kind, str(n), horizon, variant, states, *_cell(reachable),
                             *_cell(dense), *_cell(storm), ratio,
                             agreement(reachable, dense, storm)])
                print(" | ".join(body[-1]), file=sys.stderr, flush=True)
    print(cs.render(header, body, markdown=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
