"""Planning a fixed tour on a chain of task locations: the model the memory budget missed.

A chain base - s0 - s1 - ... of N task locations (10 s edges) has shortest paths as long as
the map, so keeping every pair's path took O(N^3) memory (2.9 GB at N = 1000, under
`--max-memory 200MB`). Each size runs `uvcheck FILE -T 1h --model I-AD-TSP --max-memory
200MB` in its own measured subprocess (`compare_storm.run_measured`: wall time and that
child's peak memory) and prints a table.

    python benchmarks/tour_chain.py [--sizes 250,500,1000]
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from compare_storm import run_measured  # noqa: E402


def chain_model(size: int) -> str:
    nodes = "".join(f"  node s{i};\n" for i in range(size))
    tasks = "".join(f"  task s{i} uv difficulty {{easy: 0.5, hard: 0.5}};\n" for i in range(size))
    edges = "".join(f"  edge {'base' if i == 0 else f's{i - 1}'} -- s{i} : 10 s;\n"
                    for i in range(size))
    return ('model "chain" { time_step = 5 s; }\ndifficulty d { easy, hard }\n'
            "service uv {\n  level L1 reward 10;\n"
            "  duration loglinear (1) { easy: {10 s: 1}; hard: {20 s: 0.5, 30 s: 0.5}; }\n}\n"
            f"map {{\n  node base;\n{nodes}  start base;\n{tasks}{edges}}}\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="250,500,1000")
    sizes = [int(s) for s in parser.parse_args().sizes.split(",")]
    print(f"{'locations':>9}  {'exit':>4}  {'wall s':>7}  {'peak MB':>8}")
    with tempfile.TemporaryDirectory() as folder:
        for size in sizes:
            path = Path(folder) / f"chain_{size}.uvm"
            path.write_text(chain_model(size))
            run = run_measured([sys.executable, "-m", "uvcheck.cli", str(path), "-T", "1h",
                                "--model", "I-AD-TSP", "--max-memory", "200MB", "-q"])
            print(f"{size:>9}  {run.exit_code:>4}  {run.wall_s:>7.1f}  "
                  f"{run.maxrss_kib / 1024:>8.0f}")


if __name__ == "__main__":
    main()
