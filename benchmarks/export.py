#!/usr/bin/env python3
"""Storm loading uvcheck's explicit export against Storm building the PRISM-language export,
in the same run: wall time, peak memory, agreement.

For every case (a .uvm model and a horizon) this script

1. runs `uvcheck MODEL --horizon T --json -q -p PROP --export-explicit drn FILE.drn
   --export-prism FILE.prism` once more with `--export-explicit umb FILE.umb`, measured
   as a user runs it (wall time around the subprocess, peak RSS from os.wait4 on that
   child: `compare_storm.run_measured`): the cost of solving and writing the files;
2. runs Storm (stormpy, default settings) in a child of this script (`--storm-runner KIND
   FILE FORMULA`) three ways: reading the DRN file, reading the UMB archive, and parsing
   and building the PRISM program, each timing its load (read or parse + build) and its
   check, measured the same way;
3. checks that the three give uvcheck's value (relative 1e-6) and its state, choice and
   transition counts; a row that does not is marked FAIL.

    python benchmarks/export.py                        # the default cases
    python benchmarks/export.py --cases uv_tiny@5min --markdown

Only the standard library is imported here (see compare_storm.py: small parent, children's
own peaks).
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from compare_storm import (  # noqa: E402  (this directory's script, not a package)
    environment,
    find_uvcheck,
    load_line,
    property_formula,
    render,
    run_measured,
)

PROPERTY = 'R{"reward"}max=? [ F "end" ]'
RELATIVE = 1e-6
DEFAULT_CASES = ["uv_tiny@3min", "uv_tiny@5min", "uv_tiny@7.5min", "uv_tiny_fc@5min"]
KINDS = ("drn", "umb", "prism")


def storm_runner(kind: str, path: str, formula: str) -> None:
    """Load one model file with Storm and check one formula; print JSON on stdout."""
    clock = time.perf_counter()
    import stormpy
    imported = time.perf_counter() - clock
    clock = time.perf_counter()
    if kind == "drn":
        model = stormpy.build_model_from_drn(path)
        properties = stormpy.parse_properties(formula)
    elif kind == "umb":
        model = stormpy.build_model_from_umb(path)
        properties = stormpy.parse_properties(formula)
    else:
        program = stormpy.parse_prism_program(path)
        properties = stormpy.parse_properties(formula, program)
        model = stormpy.build_model(program, properties)
    loaded = time.perf_counter() - clock
    clock = time.perf_counter()
    result = stormpy.model_checking(model, properties[0], only_initial_states=True)
    value = result.get_value(model.initial_states[0])
    print(json.dumps({"value": "inf" if math.isinf(value) else value,
                      "states": model.nr_states, "choices": model.nr_choices,
                      "transitions": model.nr_transitions, "import_s": imported,
                      "load_s": loaded, "check_s": time.perf_counter() - clock}))


def run_case(case: str, uvcheck: str, timeout: float) -> dict:
    name, horizon = case.split("@")
    model = f"models/{name}.uvm"
    row: dict = {"case": case, "problems": []}
    with tempfile.TemporaryDirectory(prefix="export_bench_") as tmp:
        files = {kind: Path(tmp) / f"{kind}.{kind}" for kind in KINDS}  # own .props each
        base = [uvcheck, model, "--horizon", horizon, "--json", "-q", "-p", PROPERTY]
        run = run_measured([*base, "--export-explicit", "drn", str(files["drn"]),
                            "--export-prism", str(files["prism"])], timeout)
        if not run.ok:
            row["problems"].append(f"uvcheck: {run.failure()}")
            return row
        umb = run_measured([*base, "--export-explicit", "umb", str(files["umb"])], timeout)
        if not umb.ok:
            row["problems"].append(f"uvcheck umb: {umb.failure()}")
            return row
        answer = json.loads(run.stdout)
        row["uvcheck"] = {"wall_s": run.wall_s, "maxrss_kib": run.maxrss_kib,
                          "states": answer["states"], "choices": answer["choices"],
                          "transitions": answer["transitions"],
                          "value": answer["values"][PROPERTY],
                          "drn_bytes": files["drn"].stat().st_size,
                          "umb_bytes": files["umb"].stat().st_size}
        ours = files["drn"].with_suffix(".props").read_text().splitlines()[1]
        formulas = {"drn": ours, "umb": ours,
                    "prism": property_formula(files["prism"].with_suffix(".props").read_text(),
                                              PROPERTY)}
        for kind in KINDS:
            storm = run_measured([sys.executable, __file__, "--storm-runner", kind,
                                  str(files[kind]), formulas[kind]], timeout)
            if not storm.ok:
                row["problems"].append(f"Storm {kind}: {storm.failure()}")
                continue
            data = json.loads(storm.stdout.strip().splitlines()[-1])
            data.update(wall_s=storm.wall_s, maxrss_kib=storm.maxrss_kib)
            row[kind] = data
            _agree(row, kind)
    return row


def _agree(row: dict, kind: str) -> None:
    ours, theirs = row["uvcheck"], row[kind]
    counts = [ours[k] == theirs[k] for k in ("states", "choices", "transitions")]
    if not all(counts):
        row["problems"].append(f"{kind}: counts differ")
    value = float(theirs["value"]) if theirs["value"] != "inf" else math.inf
    if not math.isclose(value, ours["value"], rel_tol=RELATIVE, abs_tol=1e-9):
        row["problems"].append(f"{kind}: value {value} against {ours['value']}")


def table(rows: list[dict]) -> tuple[list[str], list[list[str]]]:
    header = ["case", "states", "uvcheck + files s", "MB", "DRN MB on disk",
              "Storm DRN load s", "check s", "peak MB", "Storm UMB load s", "peak MB",
              "Storm PRISM build s", "peak MB", "build / DRN load", "agree"]
    body = []
    for r in rows:
        def cell(kind, key, r=r):
            data = r.get(kind)
            if data is None:
                return "—"
            if key == "maxrss_kib":
                return f"{data[key] / 1024:.0f}"
            return f"{data[key]:.2f}"
        ours = r.get("uvcheck")
        ratio = (f"{r['prism']['load_s'] / r['drn']['load_s']:.1f}×"
                 if r.get("prism") and r.get("drn") else "—")
        body.append([r["case"], f"{ours['states']:,}" if ours else "—",
                     cell("uvcheck", "wall_s"), cell("uvcheck", "maxrss_kib"),
                     f"{ours['drn_bytes'] / 2**20:.0f}" if ours else "—",
                     cell("drn", "load_s"), cell("drn", "check_s"), cell("drn", "maxrss_kib"),
                     cell("umb", "load_s"), cell("umb", "maxrss_kib"),
                     cell("prism", "load_s"), cell("prism", "maxrss_kib"), ratio,
                     "FAIL: " + "; ".join(r["problems"]) if r["problems"] else "yes"])
    return header, body


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["--storm-runner"]:
        storm_runner(*argv[1:4])
        return 0
    parser = argparse.ArgumentParser(description="Storm on uvcheck's explicit export (DRN, "
                                     "UMB) against the PRISM-language export.")
    parser.add_argument("--cases", default=",".join(DEFAULT_CASES),
                        help="comma-separated MODEL@HORIZON (default: %(default)s)")
    parser.add_argument("--timeout", type=float, default=900.0,
                        help="seconds allowed per run (default 900)")
    parser.add_argument("--markdown", action="store_true", help="print a Markdown table")
    args = parser.parse_args(argv)
    uvcheck = find_uvcheck()
    head = [("command", " ".join(["python benchmarks/export.py", *argv])), *environment(),
            ("property", PROPERTY),
            ("measured", "one run each, wall time and peak RSS of each process (MB = 2^20 "
                         "bytes); load = Storm reading the file, or parsing and building "
                         "the PRISM program")]
    print("\n".join(f"{k + ':':<12} {v}" for k, v in head), flush=True)
    load_before = os.getloadavg()[0]
    rows = []
    for case in (c.strip() for c in args.cases.split(",") if c.strip()):
        print(f"running {case} ...", file=sys.stderr, flush=True)
        rows.append(run_case(case, uvcheck, args.timeout))
    print("\n".join(f"{k + ':':<12} {v}" for k, v in [load_line(load_before)]))
    print()
    print(render(*table(rows), args.markdown))
    return 1 if any(r["problems"] for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
