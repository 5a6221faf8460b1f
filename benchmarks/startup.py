"""Start-up: `uvcheck --help` and a 53-state model from text to printed value, as a user
runs them (the installed console script, each run its own process).

Prints the minimum and median wall time of each command over `--runs` runs, and the
median of its CPU time (user + system: on a machine loaded by other work, this moves far
less than the wall time, which then includes waiting for a core), the floor a
Python process pays before uvcheck's own code (importing the libraries a small model
needs: numpy, click and lark; and with scipy.sparse, which a large model adds), and the
heaviest imports of one model run (`python -X importtime`):

    python benchmarks/startup.py --runs 15

With `--against OTHER` (another install's `uvcheck` script, e.g. of the previous commit),
each uvcheck command runs alternately with OTHER's, so that both meet the same load of a
shared machine; it prints both medians and the median of the paired differences:

    python benchmarks/startup.py --runs 40 --against /path/to/other/venv/bin/uvcheck
"""
from __future__ import annotations

import argparse
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
MODELS = [["models/uv_tiny8.uvm", "--horizon", "1min", "-q"],  # 53 states, three properties
          ["models/uv_tiny.uvm", "--horizon", "1min", "-q"]]  # 53 states, three properties
FLOORS = ["import numpy, click, lark", "import numpy, scipy.sparse, click, lark"]


Run = tuple[float, float]  # (wall, CPU) seconds


def _cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _once(argv: list[str]) -> Run:
    cpu, start = _cpu(), time.perf_counter()
    subprocess.run(argv, cwd=REPO, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start, _cpu() - cpu


def wall(argv: list[str], runs: int) -> list[Run]:
    """Wall and CPU times of `runs` runs after one untimed run (which writes the bytecode
    and grammar caches, as an installed package has them)."""
    _once(argv)
    return [_once(argv) for _ in range(runs)]


def paired(first: list[str], second: list[str], runs: int) -> tuple[list[Run], list[Run]]:
    """Wall and CPU times of `runs` runs of each command, alternating (ABBA...) after one
    untimed run of each."""
    _once(first)
    _once(second)
    a, b = [], []
    for i in range(runs):
        if i % 2:
            b.append(_once(second))
            a.append(_once(first))
        else:
            a.append(_once(first))
            b.append(_once(second))
    return a, b


def python_of(script: str) -> str:
    """The interpreter of a console script (its #! line)."""
    lines = Path(script).read_text().splitlines()
    return lines[0][2:] if lines and lines[0].startswith("#!") else sys.executable


def heaviest_imports(uvcheck: str, top: int) -> list[tuple[int, str]]:
    """(cumulative µs, module) of the top-level imports of one model run."""
    err = subprocess.run([python_of(uvcheck), "-X", "importtime", "-c",
                          "import sys; from uvcheck.cli import main; sys.argv[1:] = "
                          f"{MODELS[0]!r}; main()"], cwd=REPO, capture_output=True,
                         text=True).stderr
    rows = []
    for line in err.splitlines():
        match = re.match(r"import time:\s+\d+ \|\s+(\d+) \| ( *)(\S+)", line)
        if match and len(match.group(2)) <= 2:  # the top level and its direct imports
            rows.append((int(match.group(1)), match.group(2) + match.group(3)))
    return sorted(rows, reverse=True)[:top]


def _row(name: str, runs: list[Run]) -> str:
    walls, cpus = [w for w, _ in runs], [c for _, c in runs]
    return (f"{name:58s} min {min(walls):.3f} s   median {statistics.median(walls):.3f} s"
            f"   CPU median {statistics.median(cpus):.3f} s")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=15)
    parser.add_argument("--against", metavar="UVCHECK",
                        help="another install's uvcheck script, run alternately with this one")
    args = parser.parse_args(argv)
    uvcheck = shutil.which("uvcheck") or sys.exit("uvcheck is not installed here")
    python = python_of(uvcheck)
    commands = [("uvcheck --help", ["--help"])] + [("uvcheck " + " ".join(m), m)
                                                   for m in MODELS]
    for name, rest in commands:
        if args.against is None:
            print(_row(name, wall([uvcheck, *rest], args.runs)))
            continue
        ours, theirs = paired([uvcheck, *rest], [args.against, *rest], args.runs)
        print(_row(name, ours))
        print(_row("  against", theirs))
        gains = [[t[i] - o[i] for o, t in zip(ours, theirs)] for i in (0, 1)]
        print(f"  {'paired differences (against - this), median':56s} "
              f"wall {statistics.median(gains[0]):+.3f} s   CPU "
              f"{statistics.median(gains[1]):+.3f} s")
    for code in FLOORS:
        print(_row(f"python -c '{code}'", wall([python, "-c", code], args.runs)))
    print(_row("python -c pass", wall([python, "-c", "pass"], args.runs)))
    print("\nheaviest imports of the model run (cumulative):")
    for micros, module in heaviest_imports(uvcheck, 12):
        print(f"  {micros / 1000:7.1f} ms  {module}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
