"""Free navigation on a seeded family of generated maps: time and memory against the
reachable states, uvcheck beside Storm.

The family: ring, grid and library floors (`reachable_fn.map_text`, seed 1) with 10, 20, 40
and 100 task locations and the uv_tiny-style service of `models/ring_service.uvm` (time step
1 s). Every free-navigation variant runs at each floor's `shared` horizons; I-AD-FN, the
largest variant, also at its `large` horizons, up to about 1e8 reachable states. Each point
runs as a user runs it, in its own measured subprocess (`compare_storm.run_measured`: wall
time and that child's peak resident memory):

- `uvcheck FILE --horizon T --json -q --layout reachable -p 'R{"reward"}max=? [ F "end" ]'`;
- where Storm can build the model in about ten minutes (`storm_planned`), the same MDP
  exported with `--export-prism` and checked by stormpy (`compare_storm.py --storm-runner`,
  Storm's default settings); its value and state/choice/transition counts must equal ours.

The machine is shared, so the family runs in chunks and the rows accumulate in a JSON-lines
file; the report (a table, and a log-log PNG) is made from that file:

    python benchmarks/fn_family.py --floors ring_10,grid_10 --out rows.jsonl
    python benchmarks/fn_family.py --floors ring_20 --no-storm --out rows.jsonl
    python benchmarks/fn_family.py --floors ring_10 --large --horizons 110s --out rows.jsonl
    python benchmarks/fn_family.py --report rows.jsonl --markdown --png docs/img/fn_family.png

Only the standard library is imported by the measuring process (the models are written by
a child), so the children's peaks are their own (see compare_storm.py).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import compare_storm as cs  # noqa: E402  (the measured subprocesses and the Storm runner)

VARIANTS = ("I-AD-FN", "I-ST-FN", "I-ND-FN", "S-ST-FN", "S-ND-FN")
LARGEST = "I-AD-FN"
PROPERTY = 'R{"reward"}max=? [ F "end" ]'
# (kind, tasks) -> (horizons for every variant, further horizons for I-AD-FN alone), chosen
# so that I-AD-FN spans about 1e4 .. 1e7 reachable states per floor (1e8 on ring_10 at 110 s).
FAMILY: dict[tuple[str, int], tuple[tuple[str, ...], tuple[str, ...]]] = {
    ("ring", 10): (("30s", "50s"), ("70s", "90s", "105s", "110s")),
    ("grid", 10): (("30s", "50s"), ("70s",)),
    ("library", 10): (("40s", "70s"), ("100s",)),
    ("ring", 20): (("30s", "40s"), ("50s", "60s", "70s")),
    ("grid", 20): (("30s", "45s"), ("55s",)),
    ("library", 20): (("40s", "60s"), ("80s", "100s")),
    ("ring", 40): (("30s",), ("40s", "45s")),
    ("grid", 40): (("30s", "40s"), ("50s",)),
    ("library", 40): (("40s", "60s"), ("80s",)),
    ("ring", 100): (("20s", "30s"), ("35s",)),
    ("grid", 100): (("20s", "30s"), ("40s",)),
    ("library", 100): (("40s", "60s"), ("80s",)),
}
# Storm parses and builds a PRISM program with one variable per location: its time grows
# with both the states and the locations (measured: 20 locations 290,000 states in 35 s and
# 1.8 million in 7.5 min, 40 locations 150,000 in 100 s, 100 locations 30,000 in 140 s).
# At the shared horizons it runs up to these sizes; at the large ones only on one point of
# a million states or more per floor size it builds in minutes (the rows say why not).
STORM_STATES = {10: 1_000_000, 20: 500_000, 40: 200_000, 100: 40_000}
STORM_LARGE = {("ring", 10, "70s"), ("ring", 20, "50s"), ("library", 10, "100s")}
# From 20 locations on, Storm runs on the largest and the smallest variant only.
STORM_VARIANTS = {20: (LARGEST, "S-ND-FN"), 40: (LARGEST,), 100: (LARGEST,)}
STORM_TIMEOUT = 600.0


def storm_planned(kind: str, n: int, horizon: str, variant: str, shared: bool,
                  states: int) -> str | None:
    """None if Storm runs on this point, else why not."""
    if not shared:
        return None if (kind, n, horizon) in STORM_LARGE else "not run: over 10 min"
    if states > STORM_STATES[n]:
        return f"not run: over {STORM_STATES[n]:,} states at {n} locations"
    if n >= 20 and variant not in STORM_VARIANTS[n] or n >= 100 and kind != "ring":
        return "not run: minutes per variant (Storm runs on the extremes)"
    return None


def write_models(folder: Path, floors: list[tuple[str, int]]) -> None:
    """The floors' models, one per variant, written by a child (numpy stays out of here)."""
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import reachable_fn as r; "
            "from pathlib import Path\n"
            "for spec in sys.argv[3:]:\n"
            "    kind, n = spec.split(':')\n"
            f"    for v in {VARIANTS!r}:\n"
            "        Path(sys.argv[2], f'{kind}_{n}_{v}.uvm').write_text("
            "r.model_text(kind, int(n), 1, v))\n")
    subprocess.run([sys.executable, "-c", code, str(HERE), str(folder),
                    *(f"{k}:{n}" for k, n in floors)], check=True, cwd=HERE.parent)


def load_average() -> float:
    return os.getloadavg()[0]


def run_point(uvcheck: str, folder: Path, kind: str, n: int, horizon: str, variant: str,
              shared: bool, storm: bool, timeout: float) -> dict:
    path = folder / f"{kind}_{n}_{variant}.uvm"
    row: dict = {"kind": kind, "n": n, "horizon": horizon, "variant": variant,
                 "started": time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime()),
                 "load_before": load_average()}
    run = cs.run_measured([uvcheck, str(path), "--horizon", horizon, "--json", "-q",
                           "--layout", "reachable", "-p", PROPERTY], timeout=timeout)
    if not run.ok:
        row["uv_error"] = run.failure()
        return row
    data = json.loads(run.stdout)
    row.update(states=data["states"], choices=data["choices"],
               transitions=data["transitions"], value=data["values"][PROPERTY],
               uv_wall_s=run.wall_s, uv_rss_kib=run.maxrss_kib,
               uv_timings=data["timings_seconds"])
    why_not = (storm_planned(kind, n, horizon, variant, shared, data["states"])
               if storm else "not run")
    if why_not:
        row["storm_note"] = why_not
        return row
    row.update(run_storm(uvcheck, path, horizon))
    row["load_after"] = load_average()
    return row


def run_storm(uvcheck: str, path: Path, horizon: str) -> dict:
    prism = path.with_suffix(".prism")
    export = cs.run_measured([uvcheck, str(path), "--horizon", horizon, "-q", "--no-count",
                              "-p", PROPERTY, "--export-prism", str(prism)])
    if not export.ok:
        return {"storm_note": f"export failed: {export.failure()}"}
    formula = cs.property_formula(prism.with_suffix(".props").read_text(), PROPERTY)
    run = cs.run_measured([sys.executable, str(HERE / "compare_storm.py"), "--storm-runner",
                           str(prism), formula], timeout=STORM_TIMEOUT,
                          memory_limit_kib=cs.default_memory_limit_kib())
    if not run.ok:
        return {"storm_note": run.failure()}
    return {"storm": json.loads(run.stdout), "storm_wall_s": run.wall_s,
            "storm_rss_kib": run.maxrss_kib}


def agreement(row: dict) -> str:
    storm = row.get("storm")
    if not storm or "states" not in row:
        return "-"
    problems = []
    ours, theirs = cs._number(row["value"]), cs._number(storm["value"])
    if abs(ours - theirs) > max(cs.RELATIVE * abs(theirs), cs.ABSOLUTE):
        problems.append(f"value {ours!r} vs {theirs!r}")
    problems += [f"{k} {row[k]} vs {storm[k]}" for k in ("states", "choices", "transitions")
                 if row[k] != storm[k]]
    return "; ".join(problems) or "yes"


# ---------------------------------------------------------------- the report

def report(rows: list[dict], markdown: bool) -> str:
    header = ["floor", "T", "variant", "states", "transitions", "uvcheck s", "MB",
              "Storm build+check s", "Storm s", "MB", "time ×", "memory ×", "agree"]
    body = []
    for r in sorted(rows, key=lambda r: (r.get("states") or 0)):
        storm = r.get("storm")
        cells = [f"{r['kind']} {r['n']}", r["horizon"], r["variant"]]
        if "states" not in r:
            body.append(cells + ["-", "-", r.get("uv_error", "-"), *["-"] * 7])
            continue
        cells += [f"{r['states']:,}", f"{r['transitions']:,}", f"{r['uv_wall_s']:.2f}",
                  f"{r['uv_rss_kib'] / 1024:.0f}"]
        if storm:
            work = storm["build_s"] + storm["check_s"]
            cells += [f"{work:.1f}", f"{r['storm_wall_s']:.1f}",
                      f"{r['storm_rss_kib'] / 1024:.0f}", f"{work / r['uv_wall_s']:.1f}",
                      f"{r['storm_rss_kib'] / r['uv_rss_kib']:.1f}", agreement(r)]
        else:
            cells += [r.get("storm_note", "-"), "-", "-", "-", "-", "-"]
        body.append(cells)
    return cs.render(header, body, markdown)


def plot(rows: list[dict], png: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if "states" in r]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for axis, ours, theirs, label in ((left, "uv_wall_s", "storm_wall_s", "wall time (s)"),
                                      (right, "uv_rss_kib", "storm_rss_kib",
                                       "peak memory (MB)")):
        scale = 1 / 1024 if ours.endswith("kib") else 1
        for kind, marker in (("ring", "o"), ("grid", "s"), ("library", "^")):
            mine = [r for r in done if r["kind"] == kind]
            axis.scatter([r["states"] for r in mine], [r[ours] * scale for r in mine],
                         marker=marker, color="tab:blue", s=18, alpha=0.8,
                         label=f"uvcheck, {kind}")
            storm = [r for r in mine if r.get("storm")]
            axis.scatter([r["states"] for r in storm], [r[theirs] * scale for r in storm],
                         marker=marker, color="tab:red", s=18, alpha=0.8,
                         label=f"Storm, {kind}")
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("reachable states")
        axis.set_ylabel(label)
        axis.grid(True, which="major", alpha=0.3)
    left.legend(fontsize=7, loc="upper left")
    fig.suptitle("Free navigation on generated floors (10-100 locations, every FN variant)")
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--floors", help="comma-separated KIND_N (default: the whole family)")
    parser.add_argument("--variants", default=",".join(VARIANTS))
    parser.add_argument("--large", action="store_true",
                        help="only the large I-AD-FN horizons (run them once, separately)")
    parser.add_argument("--shared-only", action="store_true", help="skip the large horizons")
    parser.add_argument("--horizons", help="with --large: only these of the large horizons")
    parser.add_argument("--no-storm", action="store_true")
    parser.add_argument("--timeout", type=float, default=600.0, help="seconds per uvcheck run")
    parser.add_argument("--out", type=Path, help="append each row to this JSON-lines file")
    parser.add_argument("--report", type=Path, help="print the table of a JSON-lines file")
    parser.add_argument("--markdown", action="store_true")
    parser.add_argument("--png", type=Path, help="with --report: the log-log plot")
    args = parser.parse_args(argv)
    if args.report:
        rows = [json.loads(line) for line in args.report.read_text().splitlines() if line]
        print(report(rows, args.markdown))
        if args.png:
            plot(rows, args.png)
        return 0
    floors = list(FAMILY) if not args.floors else [
        (spec.rsplit("_", 1)[0], int(spec.rsplit("_", 1)[1])) for spec in args.floors.split(",")]
    uvcheck = cs.find_uvcheck()
    with tempfile.TemporaryDirectory(prefix="fn_family_") as tmp:
        folder = Path(tmp)
        write_models(folder, floors)
        for kind, n in floors:
            shared, large = FAMILY[(kind, n)]
            points = [] if args.large else [(h, v, True) for h in shared
                                            for v in args.variants.split(",")]
            if not args.shared_only:
                points += [(h, LARGEST, False) for h in large
                           if not args.horizons or h in args.horizons.split(",")]
            for horizon, variant, is_shared in points:
                row = run_point(uvcheck, folder, kind, n, horizon, variant, is_shared,
                                not args.no_storm, args.timeout)
                line = json.dumps(row)
                if args.out:
                    with args.out.open("a") as out:
                        out.write(line + "\n")
                print(f"{kind}_{n} {horizon} {variant}: {row.get('states', '-')} states, "
                      f"uvcheck {row.get('uv_wall_s', 0):.2f} s, "
                      f"{row.get('uv_rss_kib', 0) / 1024:.0f} MB; Storm "
                      f"{row.get('storm_wall_s', 0):.1f} s {row.get('storm_note', '')}",
                      file=sys.stderr, flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
