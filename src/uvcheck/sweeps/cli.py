"""`uvcheck sweep SPEC --out DIR`: every cell of a study's grid as a Dask task."""
from __future__ import annotations

from pathlib import Path

import click

INTERRUPTED_EXIT = 130  # 128 + SIGINT, as a shell reports a command stopped by Ctrl-C
SWEEP_EXAMPLES = """
\b
Examples:
  uvcheck sweep study.toml --out results/
  uvcheck sweep study.toml --out results/ --workers 2 --memory-per-worker 4GB
  uvcheck sweep study.toml --out results/ --scheduler tcp://head-node:8786
  uvcheck sweep table1 --out table1/        # the shipped Table I spec
\b
Finished cells are in DIR/results.jsonl (one row each, appended as each ends) and the
table in DIR/results.csv; running the same command again skips them (docs/sweeps.md).
"""


@click.command("sweep", epilog=SWEEP_EXAMPLES)
@click.argument("spec", metavar="SPEC")
@click.option("--out", "-o", required=True, type=click.Path(file_okay=False, path_type=Path),
              metavar="DIR", help="Folder of the results (created; reused to resume).")
@click.option("--scheduler", metavar="ADDRESS", help="A running Dask scheduler, e.g. "
              "tcp://host:8786 (default: a local cluster started for this sweep).")
@click.option("--workers", type=click.IntRange(min=1), metavar="N", help="Local worker "
              "processes (default: one per core); with --scheduler, wait for N workers.")
@click.option("--memory-per-worker", metavar="SIZE", help="Memory limit of each local "
              "worker, e.g. 4GB (default: the memory available, shared equally).")
@click.option("--retry-failed", is_flag=True, help="Run the cells that failed before again.")
@click.option("--quiet", "-q", is_flag=True, help="No progress lines on stderr.")
def sweep(spec, out, scheduler, workers, memory_per_worker, retry_failed, quiet):
    """Run every cell of the sweep SPEC (a .toml file, or the name of a shipped spec)."""
    from uvcheck.sweeps import SHIPPED
    from uvcheck.sweeps.runner import SweepInterrupted, run_sweep
    from uvcheck.sweeps.spec import load_spec
    path = SHIPPED[spec] if spec in SHIPPED and not Path(spec).exists() else Path(spec)
    say = None if quiet else (lambda text: click.echo(text, err=True))
    try:
        result = run_sweep(load_spec(path), out, scheduler=scheduler, workers=workers,
                           memory_per_worker=memory_per_worker, retry_failed=retry_failed,
                           progress=say)
    except SweepInterrupted as stop:  # one line, and the exit code of Ctrl-C
        click.echo(f"uvcheck: interrupted: {stop}", err=True)
        raise SystemExit(INTERRUPTED_EXIT) from None
    failed = result.failed
    click.echo(f"{len(result.rows)} cells ({result.ran} run now, {len(failed)} failed) -> "
               f"{result.table}")
    for row in failed:
        click.echo(f"failed: {row['kind']} {row['model']} {row['variant'] or 'planner'} "
                   f"{row['bound']}: {row['error']}", err=True)
    if failed:
        raise SystemExit(1)
