"""`uvcheck report`: the mission report as one HTML page."""
from __future__ import annotations

from pathlib import Path

import click

REPORT_EXAMPLES = """
\b
Examples:
  uvcheck report models/uv_tiny.uvm -T 10min --out report.html
  uvcheck report models/uv_tiny.uvm --alpha 1,0,0 --runs 1000 --seed 1 --out report.html
  uvcheck report models/uv_tiny.uvm -T 5min --model I-AD-FN --model S-ST-TSP --out cmp.html
  uvcheck report models/maps/library_100.uvm --model S-ST-TSP --no-exact --out library.html
\b
The page is self-contained (it opens from a file, offline, in any current browser): the
map, the service levels and the time bound; every property's value; the optimal policy's
exact distribution over time on the map, with a time slider; each property's value against
the bound; the simulated rewards with the exact mean. With several --model, the first is
drawn over time and all are compared.
"""


@click.command("report", epilog=REPORT_EXAMPLES)
@click.argument("model", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--horizon", "-T", metavar="T", help="Time bound, e.g. 10min (default: the "
              "model's 'horizon' setting).")
@click.option("--alpha", metavar="A1,A2,...", help="Time bound from the fractions of "
              "locations to bring to each level, e.g. 1,0,0.")
@click.option("--model", "variants", multiple=True, metavar="VARIANT",
              help="Planning model (repeatable: the first is drawn over time, all are "
              "compared; default: the model's planner block).")
@click.option("--runs", "-n", type=int, default=1000, show_default=True,
              help="Simulated executions per planning model (0: none).")
@click.option("--seed", type=int, default=1, show_default=True, help="Random seed.")
@click.option("--no-exact", is_flag=True, help="Skip the exact value of the executed policy "
              "in the world (its free-navigation model is large on a large map).")
@click.option("--max-memory", metavar="SIZE", help="Memory budget, e.g. 8GB.")
@click.option("--out", "-o", required=True, type=click.Path(dir_okay=False, path_type=Path),
              metavar="FILE.html", help="The HTML page to write.")
@click.option("--workers", type=int, metavar="N", help="Worker processes the sweeps of a "
              "multi(...) property run in (as uvcheck check --workers).")
@click.option("--quiet", "-q", is_flag=True, help="No progress lines on stderr.")
def report(model, horizon, alpha, variants, runs, seed, no_exact, max_memory, workers, out,
           quiet):
    """Write a mission report: map, answer, plan over time, executions (one HTML file)."""
    from uvcheck.errors import UsageError

    from .build import gather
    from .page import check_output, write_report
    check_output(out, model)
    if seed < 0:
        raise UsageError(f"--seed must be a non-negative integer, not {seed}")
    if workers is not None and workers < 1:  # (a lazy group: spelt as the flag here)
        raise UsageError(f"--workers must be a whole number, at least 1, not {workers}")
    progress = None if quiet else (lambda text: click.echo(f"report: {text}", err=True))
    data = gather(model, horizon=horizon, alpha=alpha, variants=tuple(variants), runs=runs,
                  seed=seed, max_memory=max_memory, exact=not no_exact, progress=progress,
                  workers=workers)
    for note in (note for run in data.runs for a in run.check.answers.values()
                 for note in a.notes):
        click.echo(note, err=True)
    if progress:
        progress("writing the page")
    path = write_report(data, out)
    click.echo(f"wrote {path}", err=True)
