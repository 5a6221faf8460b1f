"""The `uvcheck` command line: a thin layer over `uvcheck.api`."""
from __future__ import annotations

import importlib
import json
import math
import sys
from pathlib import Path

import click

from uvcheck import __version__
from uvcheck.compiler.errors import ModelError
from uvcheck.files import write_atomic

CHECK_EXAMPLES = """
\b
Examples:
  uvcheck models/uv_tiny.uvm --horizon 10min
  uvcheck models/uv_tiny.uvm --horizon 600 --model I-ST-FN
  uvcheck models/uv_tiny.uvm --horizon 5min -p 'Pmax=? [ F "all_treated" ]'
  uvcheck models/uv_tiny.uvm --horizon 5min --json
  uvcheck models/uv_tiny.uvm --horizon 5min --export-prism /tmp/uv_tiny.prism
  uvcheck models/maps/library_100.uvm --model S-ST-TSP --show-tour
\b
The horizon is a time bound T with a unit (s, min, h; a bare number is seconds); it
becomes H = floor(T / time_step) steps. With -p, only those queries are answered;
without, the model's own properties, or R{"reward"}max=? [ F "end" ] if it has none.
"""

# Subcommand groups, imported only when used so that `uvcheck model.uvm` starts fast.
_LAZY_GROUPS = {
    "uv": ("uvcheck.uv.cli", "uv", "UV domain: distributions from a robot file and AMCL logs"),
    "maps": ("uvcheck.maps.cli", "maps", "Maps: import STRANDS maps, generate, plot"),
    "cleaning": ("uvcheck.cleaning.cli", "cleaning", "Cleaning domain: dirtiness archetypes, models"),
}


class _MainGroup(click.Group):
    """`uvcheck MODEL ...` means `uvcheck check MODEL ...`; other words are subcommands."""

    def parse_args(self, ctx, args):
        if args and args[0] not in self.list_commands(ctx) and not args[0].startswith("-"):
            args = ["check", *args]
        return super().parse_args(ctx, args)

    def list_commands(self, ctx):
        return sorted(set(super().list_commands(ctx)) | set(_LAZY_GROUPS))

    def get_command(self, ctx, name):
        if name in _LAZY_GROUPS:
            module, attribute, _ = _LAZY_GROUPS[name]
            try:
                return getattr(importlib.import_module(module), attribute)
            except (ImportError, AttributeError):
                return None
        return super().get_command(ctx, name)


def _fail(message: str) -> None:
    click.echo(f"uvcheck: error: {message}" if not _located(message) else message, err=True)
    sys.exit(2)


def _located(message: str) -> bool:
    head = message.split(": ", 1)[0]
    return head.count(":") >= 2 or head.endswith(".uvm")


def _format_value(value: float) -> str:
    return "inf" if math.isinf(value) else f"{value:.10g}"


class _Progress:
    """A one-line progress bar on stderr, only on a terminal and only for long work."""

    def __init__(self, enabled: bool):
        self.enabled = enabled and sys.stderr.isatty()
        self.started = None

    def __call__(self, name: str, done: int, total: int) -> None:
        import time
        if not self.enabled:
            return
        now = time.perf_counter()
        if self.started is None or done == 1:
            self.started = now
        if now - self.started < 1.0 and done < total:
            return
        width = 30
        filled = int(width * done / total)
        sys.stderr.write(f"\rsolving {name} [{'#' * filled}{'.' * (width - filled)}] "
                         f"{done}/{total} steps")
        if done == total:
            sys.stderr.write("\n")
        sys.stderr.flush()


@click.group(cls=_MainGroup, context_settings={"help_option_names": ["-h", "--help"]},
             invoke_without_command=False,
             epilog="Run 'uvcheck check --help' for the options of the main job.\n" + CHECK_EXAMPLES)
@click.version_option(__version__, prog_name="uvcheck")
def main():
    """uvcheck: optimal time-bounded robot missions whose service difficulty is random.

    Give a .uvm model and a time bound; get the optimal expected reward and the answers to
    the model's properties, computed exactly on the explicit MDP.
    """


@main.command("check", epilog=CHECK_EXAMPLES)
@click.argument("model", type=click.Path(dir_okay=True, path_type=Path))
@click.option("--horizon", "-T", metavar="T", help="Time bound, e.g. 10min, 90s, 1.5h "
              "(default: the model's 'horizon' setting).")
@click.option("--model", "variant", metavar="VARIANT",
              help="Planning model, e.g. I-AD-FN (default: the model's planner block).")
@click.option("--property", "-p", "properties", multiple=True, metavar="PROP",
              help="A PRISM-style query, e.g. 'Pmax=? [ F \"home\" ]' (repeatable).")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output on stdout.")
@click.option("--export-prism", type=click.Path(dir_okay=False, path_type=Path),
              metavar="FILE", help="Also write the MDP in the PRISM language to FILE and its "
              "properties to FILE with suffix .props.")
@click.option("--no-count", is_flag=True, help="Skip counting the explicit states "
              "(saves a forward sweep on very large models).")
@click.option("--max-memory", metavar="SIZE", help="Memory budget, e.g. 8GB (default: 70% of "
              "the memory available); a larger model stops with an estimate and a hint.")
@click.option("--show-tour", is_flag=True, help="Print the fixed tour (order, leg times, "
              "total) that the TSP models follow.")
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
def check_command(model, horizon, variant, properties, as_json, export_prism, no_count,
                  max_memory, show_tour, quiet):
    """Solve MODEL: the optimal value of each property at the initial state."""
    from uvcheck import api
    try:
        result = api.check(model, horizon=horizon, properties=tuple(properties),
                           variant=variant, count_states=not no_count, max_memory=max_memory,
                           progress=_Progress(not quiet and not as_json))
        if export_prism:
            from uvcheck.compiler.prism import export_prism as to_prism
            model_text, props_text = to_prism(result.compiled, result.properties)
            write_atomic(export_prism, model_text)
            write_atomic(export_prism.with_suffix(".props"), props_text)
    except ModelError as err:
        _fail(str(err))
    for warning in result.mission.warnings + result.compiled.notes:
        click.echo(warning, err=True)
    if show_tour and not as_json:
        click.echo(_tour_text(result) + "\n")
    click.echo(_as_json(result) if as_json else _as_text(result))


def _tour_text(result) -> str:
    from uvcheck.compiler.tour import format_tour, plan_tour
    tour = result.compiled.tour or plan_tour(result.mission)
    return format_tour(result.mission, tour)


def _as_json(result) -> str:
    size = result.size
    data = {
        "model": result.mission.name,
        "file": result.mission.source,
        "variant": result.compiled.variant.name,
        "time_step_seconds": result.mission.time_step,
        "horizon_seconds": result.horizon_seconds,
        "horizon_steps": result.horizon_steps,
        "states": size.states if size else None,
        "choices": size.choices if size else None,
        "transitions": size.transitions if size else None,
        "properties": {p.name: p.text for p in result.properties},
        "values": {p.name: _json_value(result.values.get(p.name)) for p in result.properties},
        "not_applicable": result.not_applicable,
        "timings_seconds": result.timings,
    }
    if result.compiled.tour is not None:
        data["tour"] = [result.mission.nodes[n].name for n in result.compiled.tour.stops]
    return json.dumps(data, indent=2)


def _json_value(value):
    if value is None:
        return None
    return "inf" if math.isinf(value) else value


def _as_text(result) -> str:
    mission, compiled, size = result.mission, result.compiled, result.size
    lines = [
        f"model       {mission.name}  ({mission.source})",
        f"variant     {compiled.variant.name}  (state: {_state_factors(result)})",
        f"horizon     {result.horizon_seconds:g} s = {result.horizon_steps} steps of "
        f"{mission.time_step:g} s",
    ]
    if size:
        lines.append(f"states      {size.states:,}   choices {size.choices:,}   "
                     f"transitions {size.transitions:,}")
    t = result.timings
    lines.append(f"time        parse {t['parse']:.3f} s   build {t['build']:.3f} s   "
                 + (f"count {t['count']:.3f} s   " if "count" in t else "")
                 + f"solve {t['solve']:.3f} s")
    width = max(len(p.name) for p in result.properties)
    for prop in result.properties:
        if prop.name in result.not_applicable:
            lines.append(f"{prop.name:<{width}}  {'n/a':>16}   {prop.text}   "
                         f"({result.not_applicable[prop.name]})")
            continue
        lines.append(f"{prop.name:<{width}}  {_format_value(result.values[prop.name]):>16}"
                     f"   {prop.text}")
    return "\n".join(lines)


def _state_factors(result) -> str:
    mission, variant = result.mission, result.compiled.variant
    if variant.navigation.value == "TSP":
        factors = [f"position in the tour of {len(result.compiled.tour.stops)} stops",
                   "level of the current stop"]
    else:
        factors = ["node", f"level of {len(mission.tasks)} locations"]
        if variant.service.value == "S":
            factors.append("served on this visit")
    if variant.difficulty.value != "ND":
        factors.append("difficulty")
    return ", ".join(factors + ["time"])


if __name__ == "__main__":  # pragma: no cover
    main()
