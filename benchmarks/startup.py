"""Start-up: `uvcheck --help` and a 53-state model from text to printed value, as a user
runs them (the installed console script, each run its own process).

Prints the minimum and median wall time of each command over `--runs` runs, the floor a
Python process pays before uvcheck's own code (importing numpy, scipy.sparse, click and
lark alone), and the heaviest imports of one model run (`python -X importtime`):

    python benchmarks/startup.py --runs 15
"""
from __future__ import annotations

import argparse
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
MODEL = ["models/uv_tiny.uvm", "--horizon", "1min", "-q"]  # 53 states, three properties


def wall(argv: list[str], runs: int) -> list[float]:
    """Wall times of `runs` runs after one untimed run (which writes the bytecode caches,
    as an installed package has them)."""
    subprocess.run(argv, cwd=REPO, check=True, stdout=subprocess.DEVNULL)
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(argv, cwd=REPO, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    return times


def heaviest_imports(uvcheck: str, top: int) -> list[tuple[int, str]]:
    """(cumulative µs, module) of the top-level imports of one model run."""
    script = Path(uvcheck).read_text().splitlines()
    python = script[0][2:] if script and script[0].startswith("#!") else sys.executable
    err = subprocess.run([python, "-X", "importtime", "-c",
                          "import sys; from uvcheck.cli import main; sys.argv[1:] = "
                          f"{MODEL!r}; main()"], cwd=REPO, capture_output=True,
                         text=True).stderr
    rows = []
    for line in err.splitlines():
        match = re.match(r"import time:\s+\d+ \|\s+(\d+) \| ( *)(\S+)", line)
        if match and len(match.group(2)) <= 2:  # the top level and its direct imports
            rows.append((int(match.group(1)), match.group(2) + match.group(3)))
    return sorted(rows, reverse=True)[:top]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=15)
    args = parser.parse_args(argv)
    uvcheck = shutil.which("uvcheck") or sys.exit("uvcheck is not installed here")
    script = Path(uvcheck).read_text().splitlines()
    python = script[0][2:] if script and script[0].startswith("#!") else sys.executable
    cases = [("uvcheck --help", [uvcheck, "--help"]),
             ("uvcheck models/uv_tiny.uvm --horizon 1min -q", [uvcheck, *MODEL]),
             ("python -c 'import numpy, scipy.sparse, click, lark'",
              [python, "-c", "import numpy, scipy.sparse, click, lark"]),
             ("python -c pass", [python, "-c", "pass"])]
    for name, command in cases:
        times = wall(command, args.runs)
        print(f"{name:55s} min {min(times):.3f} s   median {statistics.median(times):.3f} s")
    print("\nheaviest imports of the model run (cumulative):")
    for micros, module in heaviest_imports(uvcheck, 12):
        print(f"  {micros / 1000:7.1f} ms  {module}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
