"""The rows a benchmark script measures, kept as JSON lines: `--out FILE` writes them (atomically)
beside the printed table, `--report FILE` prints the table of earlier rows without measuring."""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from uvcheck.files import write_atomic


def add_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, help="also write the rows (JSON lines)")
    parser.add_argument("--report", type=Path, help="print the table of earlier rows and stop")


def read(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines() if line]


def write(path: Path | None, rows: list[dict]) -> None:
    if path is not None:
        write_atomic(path, "".join(json.dumps(r) + "\n" for r in rows))


def report_or_measure(args: argparse.Namespace, table, measure) -> None:
    """`--report`: print the table of earlier rows; else measure (`measure()` gives the
    rows), write them to `--out` and print their table."""
    if args.report:
        print(table(read(args.report)))
        return
    found = measure()
    write(args.out, found)
    print(table(found))
