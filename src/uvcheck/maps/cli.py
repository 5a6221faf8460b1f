"""``uvcheck maps``: import STRANDS maps, generate floors, plot maps.

    uvcheck maps import map.yaml --out map.uvm --speed 0.5 --tasks 'WayPoint.*'
    uvcheck maps import site.tmap --out site.uvm
    uvcheck maps generate --kind library --tasks 50 --seed 1 --out library_50.uvm
    uvcheck maps plot library_50.uvm --out library_50.png --tour quick
"""
from __future__ import annotations

import re
from pathlib import Path

import click

from uvcheck.compiler.variants import Variant
from uvcheck.errors import MapError
from uvcheck.files import outputs, writing
from uvcheck.uvm_writer import check_written

from .actions import action_times
from .connect import fully_connected
from .domains import uv_model
from .generate import KINDS, generate_floor
from .library import CLEANING_LIBRARY, UV_LIBRARY, library_include
from .map_text import map_text
from .model import TopoMap
from .strands import DEFAULT_SPEED, import_strands
from .tour import quick_tour

DOMAINS = ("uv", "cleaning", "map")
# Far beyond any map a model is solved on (1,000 tasks take half a minute to generate and
# check); a 30-digit count was an internal error of numpy's instead of a usage error.
MAX_TASKS = 10_000
LIBRARIES = {"uv": UV_LIBRARY, "cleaning": CLEANING_LIBRARY}

maps = click.Group("maps", help="Import, generate and plot topological maps.",
                   epilog="""\b
Examples:
  uvcheck maps generate --kind library --tasks 20 --seed 1 --out library_20.uvm
  uvcheck maps import models/maps/strands_library.tmap2.yaml --out strands.uvm
  uvcheck maps plot models/uv_tiny.uvm --out uv_tiny.png --tour quick
""")

_DURATION = re.compile(r"(\d+(\.\d*)?)\s*(s|min|h)")


def check_planner(ctx, param, value):
    """Click callback: a planning model name such as I-ST-TSP, as the compiler reads it."""
    if value is None:
        return None
    try:
        return Variant.parse(value).name
    except ValueError:
        raise click.BadParameter(f"{value!r} is not a planning model such as I-ST-TSP") from None


def check_duration(ctx, param, value):
    """Click callback: a .uvm duration such as '5 s' or '30min', written as '30 min'."""
    if value is None:
        return None
    hit = _DURATION.fullmatch(value.strip())
    if not hit:
        raise click.BadParameter(f"{value!r} is not a duration such as '5 s' or '30 min'")
    if float(hit.group(1)) == 0:
        raise click.BadParameter(f"{value!r}: a duration must be longer than 0 s")
    return f"{hit.group(1)} {hit.group(3)}"


def _model_options(command):
    """Options shared by ``import`` and ``generate``: what to write around the map."""
    for option in reversed([
        click.option("--out", "out", required=True, type=click.Path(dir_okay=False),
                     help="the .uvm file to write"),
        click.option("--speed", default=DEFAULT_SPEED, show_default=True, type=float,
                     help="robot speed in m/s (edges without their own limit)"),
        click.option("--fully-connected", "fully_connected_map", is_flag=True,
                     help="join every node pair by a straight line instead"),
        click.option("--domain", type=click.Choice(DOMAINS), default="uv", show_default=True,
                     help="uv / cleaning: a complete model; map: the map block only"),
        click.option("--include", "include", default=None,
                     help="library path written in the include line (default: found "
                          "next to the output or one folder up, else the library is "
                          "written whole)"),
        click.option("--seed", default=1, show_default=True, type=click.IntRange(min=0),
                     help="seed of the per-location difficulty distributions"),
        click.option("--planner", default="I-ST-TSP", show_default=True, callback=check_planner,
                     help="planning model, e.g. I-ST-TSP, S-ST-TSP, I-AD-FN"),
        click.option("--time-step", default=None, callback=check_duration,
                     help="e.g. '5 s' (uv, the default), '10 s' (cleaning, the default)"),
        click.option("--horizon", default=None, callback=check_duration,
                     help="default time bound, e.g. '30 min' (default: about alpha1 = 1)"),
        click.option("--plot", "plot_path", default=None, type=click.Path(dir_okay=False),
                     help="also write a PNG of the map"),
    ]):
        command = option(command)
    return command


@maps.command("import", epilog="""\b
Examples:
  uvcheck maps import models/maps/strands_library.tmap2.yaml --out strands.uvm
  uvcheck maps import map.tmap2.yaml --robot-type thorvald --action-time typical --out m.uvm
""")
@click.argument("source", type=click.Path(dir_okay=False))
@click.option("--tasks", default=None,
              help="task nodes: comma-separated names (as in the map or as written) or "
                   "regular expressions (default: all but the start)")
@click.option("--tasks-tag", default=None,
              help="task nodes: those tagged TAG (meta.tag or node properties)")
@click.option("--start", default=None,
              help="start node, as in the map or as written (default: ChargingPoint*, "
                   "else dock*/charger*, else first)")
@click.option("--robot-type", default=None,
              help="keep only the nodes and edges this robot type may use (tmap2 "
                   "restrictions_planning robot_TYPE, legacy restrictions)")
@click.option("--action-time", "action_time", multiple=True, metavar="ACTION=DURATION",
              help="time an edge action adds to its travel, e.g. docking=30s (repeatable); "
                   "'typical' for the documented times (docs/maps.md)")
@_model_options
def import_command(source, tasks, tasks_tag, start, robot_type, action_time, **opts):
    """Import a STRANDS topological map (legacy YAML or tmap2) as .uvm."""
    m = import_strands(source, speed=opts["speed"], tasks=tasks, start=start,
                       robot_type=robot_type, tasks_tag=tasks_tag,
                       action_times=action_times(action_time))
    try:
        _write(m, f"imported from {m.source}", **opts)
    except MapError as e:
        raise e.located(source) from None
    _echo_notes(source, m)  # after the output: an error stays one line


@maps.command("generate", epilog="""\b
Examples:
  uvcheck maps generate --kind office --tasks 20 --seed 1 --out office_20.uvm
  uvcheck maps generate --kind library --tasks 100 --planner S-ST-TSP --out library_100.uvm
""")
@click.option("--kind", type=click.Choice(KINDS), default="office", show_default=True)
@click.option("--tasks", "n_tasks", type=click.IntRange(min=1, max=MAX_TASKS), default=20,
              show_default=True,
              help="number of task locations")
@_model_options
def generate_command(kind, n_tasks, **opts):
    """Generate a realistic floor (corridors and rooms, or library aisles) as .uvm."""
    m = generate_floor(kind, n_tasks, opts["seed"], speed=opts["speed"])
    _write(m, m.source, **opts)


@maps.command("plot", epilog="""\b
Examples:
  uvcheck maps plot models/uv_tiny.uvm --out uv_tiny.png --tour quick
  uvcheck maps plot models/maps/strands_library.tmap2.yaml --out strands.png
""")
@click.argument("source", type=click.Path(dir_okay=False))
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False))
@click.option("--tour", default=None,
              help="comma-separated node names to draw as arrows, or 'quick' for the "
                   "TSP planner's order of the tasks along the directed edges")
@click.option("--tasks", default=None, help="task nodes of a STRANDS map (as for import)")
@click.option("--tasks-tag", default=None, help="task nodes of a STRANDS map by tag (as for "
                                                "import)")
@click.option("--robot-type", default=None, help="a STRANDS map as that robot may use it "
                                                 "(as for import)")
@click.option("--title", default=None)
def plot_command(source, out, tour, tasks, tasks_tag, robot_type, title):
    """Plot a .uvm model's map or a STRANDS map as a PNG."""
    if Path(source).suffix == ".uvm":
        m = _plot_file(source, out, tour, title)
    else:
        from .plot import plot_map  # matplotlib only when plotting
        m = import_strands(source, tasks=tasks, tasks_tag=tasks_tag, robot_type=robot_type)
        try:
            drawn = _tour(m, tour)
        except MapError as e:
            raise e.located(source) from None
        with writing(out):
            plot_map(m, out, tour=drawn, title=title)
        _echo_notes(source, m)
    click.echo(f"wrote {out}: {len(m.nodes)} nodes, {len(m.tasks)} tasks")


def _echo_notes(source: str, m: TopoMap) -> None:
    for note in m.notes:
        click.echo(f"note: {source}: {note}", err=True)


def _plot_file(source, out, tour: str | None = None, title: str | None = None,
               shown_as: str | None = None) -> TopoMap:
    """Plot the map of a .uvm file, tasks coloured by their distributions' mean; `shown_as`
    is the model's name for the user (the file being written, for a temporary file)."""
    from .model_map import read_model_map  # the parser only when reading a model
    from .plot import plot_map
    read = read_model_map(source)
    if shown_as is not None:
        read.map.name = Path(shown_as).stem
    source = shown_as or source
    for name in read.missing_includes:
        click.echo(f"note: {source}: included {name} not found; tasks it describes are "
                   "drawn without colour", err=True)
    levels = next((read.order_of(d) for d in read.task_difficulty.values()),
                  None) or ("low", "medium", "high")
    with writing(out):
        plot_map(read.map, out, difficulty=read.mean_difficulty(), levels=levels,
                 tour=_tour(read.map, tour), title=title)
    return read.map


def _tour(m: TopoMap, spec: str | None) -> list[str] | None:
    if not spec:
        return None
    if spec == "quick":
        return quick_tour(m)
    names = [s.strip() for s in spec.split(",") if s.strip()]
    missing = [n for n in names if n not in m.nodes]
    if missing:
        raise MapError(f"--tour: unknown nodes {', '.join(missing)}")
    return names


def _write(m: TopoMap, origin: str, *, out, speed, fully_connected_map: bool, domain, include,
           seed, planner, time_step, horizon, plot_path) -> None:
    if fully_connected_map:
        m = fully_connected(m, speed)
    m.name = Path(out).stem  # the model is named after its file
    if m.unreachable_tasks():
        raise MapError(f"tasks unreachable from {m.start}: {', '.join(m.unreachable_tasks())}")
    if domain in LIBRARIES:
        include = library_include(out, LIBRARIES[domain], include)
    text = _model(m, origin, domain, include, seed, planner, time_step, horizon)
    with writing(out), outputs() as staged:  # the model and its plot, or neither
        model = staged.add(out, text)
        check_written(staged, out, whole_model=domain in LIBRARIES)
        if plot_path:  # drawn from the new model, not yet in place
            _plot_file(model, plot_path, shown_as=out)
    click.echo(f"wrote {out}: {len(m.nodes)} nodes, {len(m.edges)} directed edges, "
               f"{len(m.tasks)} tasks")
    if plot_path:
        click.echo(f"wrote {plot_path}", err=True)


def _model(m, origin, domain, include, seed, planner, time_step, horizon) -> str:
    comments = (f"{m.name}: {origin}.", "Written by `uvcheck maps`; see docs/maps.md.")
    if domain == "uv":
        return uv_model(m, seed=seed, include=include, planner=planner,
                        time_step=time_step or "5 s", horizon=horizon, comments=comments)
    if domain == "cleaning":
        from uvcheck.cleaning.archetypes import assign_archetypes
        from uvcheck.cleaning.writer import TIME_STEP, cleaning_model
        return cleaning_model(m, assign_archetypes(m.tasks, seed), planner=planner,
                              include=include, horizon=horizon,
                              time_step=time_step or TIME_STEP, comments=comments)
    return map_text(m, include, comments)
