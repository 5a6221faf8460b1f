"""How the TSP planning models grow with the number of task locations.

For 10, 25, 50 and 100 shelves on generated library floors (seeded), build and solve
I-ST-TSP and S-ST-TSP at a fixed time bound and at the floor's own bound (about α1 = 1, so
it grows with the floor), and print a table of states and times. A TSP state is (position in
the tour, level of the current stop, difficulty, time): at a fixed bound the states grow
linearly with the number of locations.

    python benchmarks/tsp_scaling.py [--sizes 10,25,50,100] [--fixed-horizon 60min]
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from uvcheck.api import check

REPO = Path(__file__).resolve().parent.parent
VARIANTS = ("I-ST-TSP", "S-ST-TSP")


def generate(size: int, folder: Path) -> Path:
    """A library floor with `size` shelves, written by `uvcheck maps generate`."""
    out = folder / f"library_{size}.uvm"
    library = REPO / "models" / "uv_distributions.uvm"
    subprocess.run([sys.executable, "-m", "uvcheck.cli", "maps", "generate", "--kind", "library",
                    "--tasks", str(size), "--seed", "1", "--include", str(library),
                    "--out", str(out)], check=True, cwd=folder, capture_output=True)
    return out


def measure(path: Path, variant: str, horizon: str | None) -> dict:
    start = time.perf_counter()
    result = check(path, horizon=horizon, variant=variant,
                   properties=('R{"reward"}max=? [ F "end" ]',))
    total = time.perf_counter() - start
    (value,) = result.values.values()
    return {"steps": result.horizon_steps, "states": result.size.states,
            "transitions": result.size.transitions, "value": value, "total": total,
            **result.timings}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="10,25,50,100")
    parser.add_argument("--fixed-horizon", default="60min")
    args = parser.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    header = (f"{'locations':>9} {'variant':>9} {'bound':>7} {'steps':>6} {'states':>11} "
              f"{'states/loc':>10} {'transitions':>12} {'build s':>8} {'count s':>8} "
              f"{'solve s':>8} {'total s':>8} {'value':>12}")
    print(header)
    print("-" * len(header))
    with tempfile.TemporaryDirectory() as tmp:
        for size in sizes:
            path = generate(size, Path(tmp))
            for variant in VARIANTS:
                for bound in (args.fixed_horizon, None):
                    row = measure(path, variant, bound)
                    print(f"{size:>9} {variant:>9} {bound or 'α1≈1':>7} {row['steps']:>6} "
                          f"{row['states']:>11,} {row['states'] / size:>10,.0f} "
                          f"{row['transitions']:>12,} {row['build']:>8.3f} {row['count']:>8.3f} "
                          f"{row['solve']:>8.3f} {row['total']:>8.3f} {row['value']:>12.3f}",
                          flush=True)


if __name__ == "__main__":
    main()
