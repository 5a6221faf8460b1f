"""`uvcheck uv ...`: regenerate the UV domain's distributions from a robot and its logs."""

from __future__ import annotations

import math

import click

from uvcheck.errors import UsageError

# Pose samples per difficulty level: 50 times the default; each is a dose-rate map of the
# shelf, and a 30-digit count was numpy's internal error instead of a usage error.
MAX_SAMPLES = 100_000


class FiniteFloat(click.FloatRange):
    """click's FloatRange without NaN and inf: NaN passes every range (each comparison with
    it is false), and then a filter with it would keep every sample."""

    def convert(self, value, param, ctx):
        number = super().convert(value, param, ctx)
        if not math.isfinite(number):
            self.fail(f"{value} is not a finite number.", param, ctx)
        return number


def parse_window(value: str | None) -> tuple[float | None, float | None]:
    """``--time-window START:END`` in seconds after the first pose; either side may be empty.

    >>> parse_window("30:"), parse_window(":600"), parse_window(None)
    ((30.0, None), (None, 600.0), (None, None))
    """
    if value is None:
        return None, None
    start, colon, end = value.partition(":")
    try:
        window = tuple(float(v) if v.strip() else None for v in (start, end))
    except ValueError:
        window = ()
    if not colon or len(window) != 2 or any(v is not None and not 0 <= v < float("inf")
                                               for v in window):
        raise click.BadParameter(f"{value!r} is not START:END in seconds, such as 30: or 30:600")
    return window[0], window[1]


uv = click.Group(name="uv", help="UV disinfection domain: irradiation model and distributions.",
                 epilog="""\b
Examples:
  uvcheck uv distance --robot models/robot.toml
  uvcheck uv generate --robot models/robot.toml --amcl models/amcl_samples.csv
      --map models/uv_tiny.uvm --out my_library.uvm
""")


@uv.command("generate")
@click.option("--robot", required=True, type=click.Path(exists=True, dir_okay=False),
              help="Robot TOML file (lamps, panel, shelf, dwell distance).")
@click.option("--amcl", required=True, type=click.Path(exists=True),
              help="AMCL samples: CSV (location,sigma_x,sigma_y,sigma_theta), a `rostopic "
                   "echo -p /amcl_pose` CSV export, or a ROS 1 / ROS 2 bag.")
@click.option("--map", "map_path", required=True, type=click.Path(exists=True, dir_okay=False),
              help="The .uvm map whose nodes the locations must be.")
@click.option("--out", required=True, type=click.Path(dir_okay=False, writable=True),
              help="The complete .uvm model to write (the map with the generated UV tasks).")
@click.option("--library-out", type=click.Path(dir_okay=False, writable=True),
              help="Also write the includable library (difficulty, service, distributions).")
@click.option("--seed", default=1, show_default=True, type=click.IntRange(min=0),
              help="Seed of every random choice.")
@click.option("--samples", default=2000, show_default=True,
              type=click.IntRange(min=1, max=MAX_SAMPLES),
              help="Pose samples per difficulty level (Algorithm 1).")
@click.option("--plots", "plots_dir", type=click.Path(file_okay=False),
              help="Also write the PNG figures into this directory.")
@click.option("--topic", default="/amcl_pose", show_default=True,
              help="Bag topic with geometry_msgs/PoseWithCovarianceStamped.")
@click.option("--max-components", "k_max", default=6, show_default=True,
              type=click.IntRange(min=1, max=20),
              help="Largest mixture size tried by BIC (each size is a fit).")
@click.option("--max-node-distance", type=FiniteFloat(min=0),
              help="Bags and exports: drop samples farther than this (m) from every node.")
@click.option("--time-window", "time_window", default=None, metavar="START:END",
              callback=lambda ctx, param, value: parse_window(value),
              help="Bags and exports: keep the poses from START to END seconds after the "
                   "first (either may be left out, e.g. 30: skips AMCL's start-up).")
@click.option("--max-sigma", type=FiniteFloat(min=0, min_open=True), default=None,
              help="Drop poses whose sigma_x or sigma_y exceeds this (m), e.g. 0.5.")
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
def generate(robot, amcl, map_path, out, library_out, seed, samples, plots_dir, topic, k_max,
             max_node_distance, time_window, max_sigma, quiet):
    """Write a complete model: difficulty levels, the uv service, per-location difficulty
    distributions and the map with a uv task at each sampled location.

    \b
    Examples (writing into the current folder, not over the shipped models):
      uvcheck uv generate --robot models/robot.toml --amcl models/amcl_samples.csv
          --map models/uv_tiny.uvm --out my_library.uvm --library-out my_distributions.uvm
      uvcheck uv generate --robot models/robot.toml --amcl models/amcl_samples.csv
          --map models/uv_tiny.uvm --out seed2.uvm --seed 2 --plots figures/
    """
    # Imported here: the pipeline pulls in scikit-learn and matplotlib, which every other
    # uvcheck command would otherwise pay for at start-up.
    from .generate import generate as run_generate

    library = run_generate(robot, amcl, map_path, out, seed=seed, samples=samples,
                           plots_dir=plots_dir, topic=topic, k_max=k_max,
                           max_node_distance=max_node_distance, library_out=library_out,
                           window=time_window, max_sigma=max_sigma,
                           progress=_progress(quiet))
    _report(library, out, library_out)


def _progress(quiet: bool):
    from uvcheck.progress import ProgressBar
    return ProgressBar(not quiet, "done")


def _report(library, out, library_out=None) -> None:
    model = library.difficulty
    best_k = min(model.bic, key=model.bic.get)
    click.echo("K  BIC")
    for k, bic in model.bic.items():
        click.echo(f"{k}  {bic:.1f}{'  *' if k == best_k else ''}")
    for name, mean, dist in zip(model.names, model.means, library.durations):
        click.echo(f"{name}: sigma = ({mean[0]:.3f} m, {mean[1]:.3f} m, "
                   f"{math.degrees(mean[2]):.2f} deg), mean level-1 duration {dist.mean():.1f} s")
    click.echo(f"wrote {out}: a model with uv tasks at {', '.join(library.counts)}")
    if library_out is not None:
        click.echo(f"wrote {library_out}: difficulty distributions for "
                   f"{', '.join(library.counts)}")


@uv.command("distance")
@click.option("--robot", required=True, type=click.Path(exists=True, dir_okay=False),
              help="Robot TOML file (lamps, panel, shelf, dwell distance).")
@click.option("--to", "stop", default=2.0, show_default=True, type=click.FloatRange(min=0),
              help="Last dwell distance (m); the first is 1 cm ahead of the panel.")
@click.option("--step", default=0.01, show_default=True, type=click.FloatRange(min=0.001),
              help="Distance step (m).")
@click.option("--every", default=0.05, show_default=True, type=click.FloatRange(min=0.001),
              help="Print the rate every this many metres.")
@click.option("--amcl", type=click.Path(exists=True, dir_okay=False),
              help="AMCL samples (CSV): also run Algorithm 1 at the --at distances.")
@click.option("--at", "at", default="", help="Comma-separated dwell distances (m) for "
              "Algorithm 1 (default: the best distance and the robot file's).")
@click.option("--seed", default=1, show_default=True, type=click.IntRange(min=0),
              help="Seed of every random choice.")
@click.option("--samples", default=2000, show_default=True,
              type=click.IntRange(min=1, max=MAX_SAMPLES),
              help="Pose samples per difficulty level (Algorithm 1).")
@click.option("--plot", type=click.Path(dir_okay=False), help="Also write the sweep as a PNG.")
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
def distance(robot, stop, step, every, amcl, at, seed, samples, plot, quiet):
    """Dose rate against dwell distance: the best distance, the distances near it, how jagged
    the curve is; with --amcl, the duration distributions of Algorithm 1 at chosen distances.

    \b
    Examples:
      uvcheck uv distance --robot models/robot.toml
      uvcheck uv distance --robot models/robot_smooth.toml --amcl models/amcl_samples.csv
          --at 0.5,1.0 --plot sweep.png
    """
    from . import distance as dwell
    from .robot import load_setup

    setup = load_setup(robot)
    _check_distances(setup.panel.x_m + step, stop, step, every)
    progress = _progress(quiet)
    result = dwell.sweep(setup, setup.panel.x_m + step, stop, step, progress)
    for line in [*dwell.format_sweep(result, every), *dwell.format_sensitivity(setup)]:
        click.echo(line)
    if plot:
        from .plots import distance_sweep_plot
        distance_sweep_plot(result.distances, result.rates, setup.distance_m, plot)
    if amcl:
        from .difficulty import fit_difficulty, load_amcl_csv
        distances = ([float(d) for d in at.split(",")] if at.strip()
                     else [result.best[0], setup.distance_m])
        model = fit_difficulty(load_amcl_csv(amcl).sigmas, seed=seed)
        rows = dwell.spreads(setup, model.names, model.means, distances, samples, seed,
                             progress)
        click.echo("")
        for line in dwell.format_spreads(rows):
            click.echo(line)


MAX_DISTANCES = 100_000  # of a sweep: 1 mm steps over 100 m; each is a dose-rate evaluation


def _check_distances(first: float, stop: float, step: float, every: float) -> None:
    """The sweep's range as numbers it can walk (inf or nan ended as an internal error, a
    million metres in millimetres asked for 15.6 GB)."""
    for name, value in (("--to", stop), ("--step", step), ("--every", every)):
        if not math.isfinite(value):
            raise UsageError(f"{name} {value} is not a finite number of metres")
    if stop < first:  # an empty sweep has no best distance
        raise UsageError(f"--to {stop:g} m is nearer than the first distance, {first:g} m "
                         "(one --step ahead of the panel)")
    count = (stop - first) / step + 1
    if count > MAX_DISTANCES:
        raise UsageError(f"--to {stop:g} in steps of {step:g} m is {count:,.0f} distances, more "
                         f"than {MAX_DISTANCES:,}: take a larger --step or a shorter --to")
