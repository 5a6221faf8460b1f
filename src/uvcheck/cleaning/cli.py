"""``uvcheck cleaning``: write the cleaning library and cleaning models.

    uvcheck cleaning library --out models/cleaning_library.uvm
    uvcheck cleaning figure --out docs/img/cleaning_domain.png
    uvcheck cleaning model --floor small --planner I-AD-FN --out models/cleaning_small.uvm
    uvcheck cleaning model --floor office --rooms 20 --seed 1 --out models/cleaning_office.uvm
"""
from __future__ import annotations

from pathlib import Path

import click

from uvcheck.files import outputs, write_atomic, write_output, writing
from uvcheck.maps.cli import MAX_TASKS, check_duration, check_planner
from uvcheck.maps.generate import generate_floor
from uvcheck.maps.library import library_include
from uvcheck.uvm_writer import check_written

from .archetypes import assign_archetypes
from .floors import SPEED, small_floor
from .writer import LIBRARY_FILE, cleaning_model, library_text

cleaning = click.Group("cleaning", help="The cleaning domain: library and models.",
                       epilog="""\b
Examples:
  uvcheck cleaning model --floor small --planner I-AD-FN --out cleaning_small.uvm
  uvcheck cleaning library --out cleaning_library.uvm
  uvcheck cleaning figure --out cleaning_domain.png
""")


@cleaning.command("library", epilog="""\b
Example:
  uvcheck cleaning library --out cleaning_library.uvm
""")
@click.option("--out", required=True, type=click.Path(dir_okay=False))
def library_command(out):
    """Write the cleaning domain library (difficulty, service, archetypes)."""
    write_output(out, library_text())
    click.echo(f"wrote {out}")


@cleaning.command("figure", epilog="""\b
Example:
  uvcheck cleaning figure --out cleaning_domain.png
""")
@click.option("--out", required=True, type=click.Path(dir_okay=False))
def figure_command(out):
    """Draw the archetypes and the step-duration distributions as a PNG."""
    from .plot import plot_domain
    with writing(out):
        plot_domain(out)
    click.echo(f"wrote {out}")


@cleaning.command("model", epilog="""\b
Examples:
  uvcheck cleaning model --floor small --planner I-AD-FN --out cleaning_small.uvm
  uvcheck cleaning model --floor office --rooms 20 --seed 1 --out office20.uvm --plot office20.png
""")
@click.option("--floor", type=click.Choice(["small", "office", "library"]), default="office",
              show_default=True, help="small: the hand-drawn four-room floor")
@click.option("--rooms", type=click.IntRange(min=1, max=MAX_TASKS), default=20, show_default=True,
              help="task rooms of a generated floor")
@click.option("--seed", type=click.IntRange(min=0), default=1, show_default=True,
              help="seed of the floor layout and of the archetype assignment")
@click.option("--planner", default="I-ST-TSP", show_default=True, callback=check_planner)
@click.option("--horizon", default=None, callback=check_duration,
              help="default time bound (default: about alpha1 = 1)")
@click.option("--include", default=None,
              help="library path written in the include line (default: found next to the "
                   "output or one folder up, else the library is written whole)")
@click.option("--out", required=True, type=click.Path(dir_okay=False))
@click.option("--plot", "plot_path", default=None, type=click.Path(dir_okay=False))
def model_command(floor, rooms, seed, planner, horizon, include, out, plot_path):
    """Write a complete cleaning model: a floor, one archetype per room, a planner."""
    m = small_floor() if floor == "small" else generate_floor(floor, rooms, seed, SPEED)
    m.name = Path(out).stem  # the model is named after its file
    assignment = assign_archetypes(m.tasks, seed)
    include = library_include(out, LIBRARY_FILE, include)
    text = cleaning_model(m, assignment, planner=planner, include=include,
                          horizon=horizon, comments=_comments(m, seed))
    with writing(out), outputs() as staged:  # the model and its plot, or neither
        write_atomic(out, text)
        check_written(staged, out)
        if plot_path:
            from uvcheck.maps.plot import plot_map

            from .archetypes import mean_dirtiness
            plot_map(m, plot_path,
                     difficulty={v: mean_dirtiness(a) for v, a in assignment.items()},
                     levels=("clean", "dirty", "filthy"))
    click.echo(f"wrote {out}: {len(m.nodes)} nodes, {len(m.tasks)} rooms")
    if plot_path:
        click.echo(f"wrote {plot_path}", err=True)


def _comments(m, seed) -> tuple[str, ...]:
    return (f"{m.name}: cleaning on a {m.source}.",
            f"Dirtiness archetypes assigned at random per room (seed {seed}); "
            "see docs/cleaning.md.",
            "Written by `uvcheck cleaning model`.")
