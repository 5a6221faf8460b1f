"""The whole UV pipeline: robot file + AMCL samples + map -> a complete `.uvm` model and,
optionally, the includable library of its difficulty, service and distribution declarations."""

from __future__ import annotations

import math
import shutil
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from uvcheck import uvm_writer as uvm
from uvcheck.errors import DomainInputError, FileAccessError, UsageError
from uvcheck.files import outputs, write_atomic, writing
from uvcheck.progress import Report, report

from .amcl_csv import export_from_rows, is_rostopic_export
from .bag import is_bag, load_amcl_bag, locate
from .difficulty import (
    AmclSamples,
    DifficultyModel,
    fit_difficulty,
    location_counts,
    read_csv,
    samples_from_rows,
)
from .durations import DurationDistribution, duration_distributions
from .mission import model_text, read_map
from .radiation import best_distance, distance_sweep
from .robot import UVSetup, load_setup
from .uvm import location_lines, service_block

DIFFICULTY_NAME = "localisation"


@dataclass(frozen=True)
class Library:
    """What one run produced; ``text`` is the includable library's `.uvm` source (its header
    comment, then ``declarations``), ``model`` the complete model when a map was given."""

    setup: UVSetup
    difficulty: DifficultyModel
    durations: list[DurationDistribution]
    counts: dict[str, np.ndarray]
    text: str
    declarations: str = ""
    header: str = ""
    model: str | None = None


def sweep_distances(setup: UVSetup, stop: float = 2.0, step: float = 0.01) -> np.ndarray:
    """Dwell distances worth trying: from just ahead of the panel to ``stop`` metres.

    >>> sweep_distances(load_setup("models/robot.toml"))[[0, -1]]  # doctest: +SKIP
    array([0.31, 2.  ])
    """
    start = setup.panel.x_m + step
    return np.round(np.arange(start, stop + step / 2, step), 6)


def load_samples(amcl: str | Path, nodes: Mapping, topic: str = "/amcl_pose",
                 max_node_distance: float | None = None,
                 window: tuple[float | None, float | None] = (None, None),
                 max_sigma: float | None = None) -> AmclSamples:
    """AMCL samples from a ROS bag, a ``rostopic echo -p`` CSV export (both located at the
    nearest map node) or a sample CSV; ``window`` (seconds from the first pose) and
    ``max_sigma`` (metres, sigma_x and sigma_y) drop AMCL's start-up transient.

    >>> load_samples("models/amcl_samples.csv", {}).location_names()[0]  # doctest: +SKIP
    'shelf1'
    """
    if is_bag(amcl):
        return load_amcl_bag(amcl, nodes, topic, max_node_distance, window, max_sigma)
    rows = read_csv(amcl)
    if is_rostopic_export(rows):
        log = export_from_rows(rows, Path(amcl))
        return locate(log.settled(window, max_sigma), nodes, max_node_distance)
    samples = samples_from_rows(rows, Path(amcl))
    if window != (None, None):
        raise UsageError("--time-window needs a log with times (a bag or a rostopic echo -p "
                         "export)")
    if max_sigma is None:
        return samples
    keep = np.all(samples.sigmas[:, :2] <= max_sigma, axis=1)
    if not keep.any():
        raise DomainInputError(f"no AMCL pose left after the filters (--max-sigma {max_sigma:g})")
    return AmclSamples(samples.locations[keep], samples.sigmas[keep])


def check_locations(samples: AmclSamples, nodes: Mapping, map_name: str) -> None:
    """Every sampled location must be a node of the map the library is meant for.

    >>> check_locations(AmclSamples(np.array(["shelf9"]), np.zeros((1, 3))), {"base": None},
    ...                 "map.uvm")
    Traceback (most recent call last):
    uvcheck.errors.DomainInputError: location(s) not in map.uvm: shelf9
    """
    unknown = [v for v in samples.location_names() if v not in nodes]
    if unknown:
        raise DomainInputError(f"location(s) not in {map_name}: {', '.join(unknown)}")


def build_library(setup: UVSetup, samples: AmclSamples, seed: int = 1, n_samples: int = 2000,
                  k_max: int = 6, sources: Mapping[str, str] | None = None,
                  progress: Report | None = None) -> Library:
    """Fit the difficulty mixture, run Algorithm 1, render the `.uvm` text.

    >>> lib = build_library(load_setup("models/robot.toml"),
    ...                     load_amcl_csv("models/amcl_samples.csv"), seed=1)  # doctest: +SKIP
    >>> lib.difficulty.names                                                   # doctest: +SKIP
    ('low', 'medium', 'high')
    """
    model = fit_difficulty(samples.sigmas, k_max=k_max, seed=seed, progress=progress)
    durations = duration_distributions(setup, model.means, n_samples, seed, model.names,
                                       progress=progress)
    counts = location_counts(model, samples)
    header = uvm.comment(provenance(setup, model, durations, seed, n_samples, sources or {}))
    declarations = "\n\n".join([
        uvm.difficulty_decl(DIFFICULTY_NAME, model.names),
        service_block(model.names, durations),
        location_lines(model.names, counts),
    ])
    return Library(setup, model, durations, counts, uvm.document(header, declarations),
                   declarations, header)


def provenance(setup: UVSetup, model: DifficultyModel, durations, seed: int, n_samples: int,
               sources: Mapping[str, str]) -> list[str]:
    """The header comment: how to regenerate the file and what the fit found.

    >>> provenance(setup, model, durations, 1, 2000, {"robot": "robot.toml"})[1]  # doctest: +SKIP
    '  uvcheck uv generate --robot robot.toml --seed 1 --samples 2000'
    """
    inputs = " ".join(f"--{k} {v}" for k, v in sources.items())
    best_k = min(model.bic, key=model.bic.__getitem__)
    lines = [
        "Generated by `uvcheck uv generate`; do not edit, regenerate instead:",
        f"  uvcheck uv generate {inputs} --seed {seed} --samples {n_samples}".rstrip(),
        f"Robot: {setup.name}; dwell distance {setup.distance_m:g} m; level-1 dose 100 J/m^2.",
        *_options(setup),
        "BIC per number of mixture components (lower is better):",
        *(f"  K = {k}: {bic:.1f}{'  <- chosen' if k == best_k else ''}"
          for k, bic in model.bic.items()),
        "Difficulty levels (component mean sigma_x, sigma_y [m], sigma_theta [deg]; "
        "mean level-1 duration):",
    ]
    for name, mean, dist in zip(model.names, model.means, durations):
        dropped = f", {dist.unlit} unlit pose(s) redrawn" if dist.unlit else ""
        lines.append(f"  {name}: {mean[0]:.4f}, {mean[1]:.4f}, {math.degrees(mean[2]):.2f}; "
                     f"{dist.mean():.1f} s over {dist.total} samples{dropped}")
    return lines


def _options(setup: UVSetup) -> list[str]:
    """A header line for each option of the robot file away from its default (none for the
    shipped robot, whose generated files stay as they are)."""
    lines = []
    if setup.lamp.cone_edge_deg > 0:
        lines.append(f"Soft cone edge: {setup.lamp.cone_edge_deg:g} degrees.")
    if setup.shelf.samples_per_cell > 1:
        n = setup.shelf.samples_per_cell
        lines.append(f"Each shelf cell integrated over {n} x {n} points.")
    if setup.pose_error.toward_shelf_share is not None:
        lines.append("Pose errors along x point towards the shelf with probability "
                     f"{setup.pose_error.toward_shelf_share:g}.")
    return lines


def write_plots(library: Library, directory: str | Path,
                progress: Report | None = None) -> list[Path]:
    """uv_heatmap.png, uv_distance_sweep.png, uv_durations.png, uv_difficulty.png.

    >>> [p.name for p in write_plots(library, "docs/img")][0]  # doctest: +SKIP
    'uv_heatmap.png'
    """
    from . import plots  # matplotlib only when figures are asked for

    directory = Path(directory)
    setup = library.setup
    distances = sweep_distances(setup)
    best, _ = best_distance(setup, distances)
    model = library.difficulty
    figures = [
        lambda: plots.heatmap(setup, directory / "uv_heatmap.png", other_distance=best),
        lambda: plots.distance_sweep_plot(distances, distance_sweep(setup, distances),
                                          setup.distance_m, directory / "uv_distance_sweep.png"),
        lambda: plots.durations_plot(model.names, library.durations, model.means,
                                     directory / "uv_durations.png"),
        lambda: plots.difficulty_plot(model.names, library.counts,
                                      directory / "uv_difficulty.png"),
    ]
    written = []
    for k, draw in enumerate(figures, start=1):
        written.append(draw())
        report(progress, "drawing the figures", k, len(figures))
    return written


def generate(robot: str | Path, amcl: str | Path, map_path: str | Path, out: str | Path,
             seed: int = 1, samples: int = 2000, plots_dir: str | Path | None = None,
             topic: str = "/amcl_pose", k_max: int = 6,
             max_node_distance: float | None = None,
             library_out: str | Path | None = None,
             window: tuple[float | None, float | None] = (None, None),
             max_sigma: float | None = None, progress: Report | None = None) -> Library:
    """Run the pipeline; write the complete model ``out`` and, if asked, the includable
    library ``library_out`` and the figures (each file atomically).

    >>> generate("models/robot.toml", "models/amcl_samples.csv", "models/uv_tiny.uvm",
    ...          "models/uv_library.uvm", seed=1, samples=2000,
    ...          library_out="models/uv_distributions.uvm")  # doctest: +SKIP
    """
    for path in (out, library_out):  # fail before minutes of work, not after
        if path is not None and not Path(path).parent.is_dir():
            raise FileAccessError(f"cannot write {path}: its folder does not exist")
    setup = load_setup(robot)
    mission = read_map(map_path)
    nodes = {node.name: node.xy for node in mission.nodes}
    amcl_samples = load_samples(amcl, nodes, topic, max_node_distance, window, max_sigma)
    check_locations(amcl_samples, nodes, Path(map_path).name)
    sources = {"robot": _shown(robot), "amcl": _shown(amcl), "map": _shown(map_path),
               "out": _shown(out)}
    if library_out is not None:
        sources["library-out"] = _shown(library_out)
    library = build_library(setup, amcl_samples, seed, samples, k_max, sources, progress)
    locations = [name for name in nodes if name in library.counts]  # in the map's order
    header = "\n".join([library.header, uvm.comment([
        "", f"The map of {_shown(map_path)} (nodes, start, edges, time step, horizon and",
        "planning model), with a uv task at each sampled location."])])
    text = model_text(mission, Path(out).stem, header, library.declarations, locations)
    library = replace(library, model=text)
    with writing(out), _plot_folder(plots_dir), outputs() as staged:  # all files, or none
        if library_out is not None:
            write_atomic(library_out, library.text)
        write_atomic(out, text)
        uvm.check_written(staged, out)
        if plots_dir is not None:
            write_plots(library, plots_dir, progress)
    return library


@contextmanager
def _plot_folder(plots_dir: str | Path | None) -> Iterator[None]:
    """Make the --plots folder the user named (not its parents: no folder is made that was
    not asked for) and remove it again, if it was new, when the outputs cannot be written."""
    folder = Path(plots_dir) if plots_dir is not None else None
    made = folder is not None and not folder.exists()
    if folder is not None and made:
        folder.mkdir()
    try:
        yield
    except BaseException:
        if folder is not None and made:
            shutil.rmtree(folder, ignore_errors=True)
        raise


def _shown(path: str | Path) -> str:
    """A path as the user typed it if relative; absolute paths shrink to the file name."""
    path = Path(path)
    return path.as_posix() if not path.is_absolute() else path.name
