"""PNG figures of the UV pipeline: shelf heatmap, dwell-distance sweep, durations, difficulty."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, never a window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import numpy.typing as npt  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

from uvcheck.figures import png_bytes  # noqa: E402
from uvcheck.files import write_atomic  # noqa: E402

from .durations import LEVEL1_DOSE, DurationDistribution  # noqa: E402
from .radiation import cell_dose_rates, first_quartile  # noqa: E402
from .robot import UVSetup, shelf_cells, source_positions  # noqa: E402


def _save(fig, path: Path) -> Path:
    """Write the figure as a PNG atomically (never a half-written picture in place of the
    old one), with the other outputs of the command if they are written together."""
    return write_atomic(path, png_bytes(fig, dpi=110))


def _shelf_panel(ax, setup: UVSetup, norm: float):
    """One front view of the shelf: normalised cell dose, sources, cone footprints."""
    cells, (rows, cols) = shelf_cells(setup.shelf, setup.distance_m)
    rates = cell_dose_rates(setup)[0]
    shelf, panel = setup.shelf, setup.panel
    # Seen from the robot, "right" is -y in the dwell frame.
    top = shelf.bottom_z_m + shelf.height_m
    extent = (-shelf.width_m / 2, shelf.width_m / 2, shelf.bottom_z_m, top)
    image = ax.imshow((rates / norm).reshape(rows, cols), origin="lower", extent=extent,
                      cmap="viridis", vmin=0, vmax=1, interpolation="nearest")
    ax.add_patch(Rectangle((extent[0], extent[2]), shelf.width_m, shelf.height_m,
                           fill=False, edgecolor="red", linewidth=2))
    sources = source_positions(panel)
    ax.plot(-sources[:, 1], sources[:, 2], "x", color="white", markersize=5, label="UVC sources")
    if panel.yaw_deg == 0:  # the cone meets the shelf plane in a circle only head-on
        strip = sources[: panel.sources_per_strip]
        for x, y, z in strip:
            radius = (setup.distance_m - x) * math.tan(math.radians(setup.lamp.cone_half_angle_deg))
            ax.add_patch(Circle((-y, z), radius, fill=False, color="black", linewidth=0.6,
                                alpha=0.6))
    q1 = float(first_quartile(rates))
    ax.set_title(f"d = {setup.distance_m:.2f} m: Q1 {q1:.2f} W/m², "
                 f"{LEVEL1_DOSE / q1:.0f} s to {LEVEL1_DOSE:.0f} J/m²" if q1 > 0 else
                 f"d = {setup.distance_m:.2f} m: Q1 = 0 W/m²", fontsize=9)
    ax.set_xlabel("across the shelf, as seen from the robot (m)")
    ax.set_ylabel("height (m)")
    pad = 0.6
    ax.set_xlim(extent[0] - pad, extent[1] + pad)
    ax.set_ylim(min(extent[2], sources[:, 2].min()) - 0.2, extent[3] + 0.2)
    ax.set_aspect("equal")
    return image


def heatmap(setup: UVSetup, path: Path, other_distance: float | None = None) -> Path:
    """Fig. 4 of the supplement: normalised per-cell dose at the dwell pose (and another d).

    Each panel is normalised by its own brightest cell; the circles are the first strip's
    cone footprints on the shelf plane.

    >>> heatmap(setup, Path("uv_heatmap.png"), other_distance=0.5)  # doctest: +SKIP
    """
    setups = [setup] + ([setup.at_distance(other_distance)] if other_distance else [])
    fig, axes = plt.subplots(1, len(setups), figsize=(5.0 * len(setups) + 1, 5.4), squeeze=False,
                             layout="constrained")
    for ax, each in zip(axes[0], setups):
        image = _shelf_panel(ax, each, float(cell_dose_rates(each)[0].max()))
    fig.colorbar(image, ax=axes[0].tolist(), label="dose rate / brightest cell", shrink=0.8)
    fig.suptitle(f"{setup.name}: normalised dose on the shelf (red outline), no pose error\n"
                 f"crosses: UVC sources; circles: where one strip's cones "
                 f"(half-angle {setup.lamp.cone_half_angle_deg:g}°) meet the shelf plane",
                 fontsize=10)
    return _save(fig, path)


def distance_sweep_plot(distances, rates, chosen: float, path: Path) -> Path:
    """First-quartile dose rate against dwell distance, best and chosen distances marked.

    >>> distance_sweep_plot(ds, distance_sweep(setup, ds), 1.0, Path("sweep.png"))  # doctest: +SKIP
    """
    distances, rates = np.asarray(distances), np.asarray(rates)
    best = int(np.argmax(rates))
    chosen_rate = float(np.interp(chosen, distances, rates))
    fig, ax = plt.subplots(figsize=(7, 4.2), layout="constrained")
    ax.plot(distances, rates, color="tab:blue")
    ax.axvline(distances[best], color="tab:green", linestyle="--",
               label=f"best d = {distances[best]:.2f} m ({rates[best]:.2f} W/m², "
                     f"{LEVEL1_DOSE / rates[best]:.0f} s for D90)")
    ax.axvline(chosen, color="tab:red", linestyle=":",
               label=f"dwell d = {chosen:.2f} m ({chosen_rate:.2f} W/m², "
                     f"{LEVEL1_DOSE / chosen_rate:.0f} s for D90)")
    ax.set_xlabel("dwell distance d, robot base to shelf (m)")
    ax.set_ylabel("first-quartile dose rate (W/m²)")
    ax.set_title("Shelf dose rate against dwell distance (no pose error)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    return _save(fig, path)


def durations_plot(names: Sequence[str], durations: Sequence[DurationDistribution],
                   sigmas, path: Path) -> Path:
    """Fig. 1 of the supplement: the level-1 duration distribution per difficulty level.

    >>> durations_plot(model.names, dists, model.means, Path("durations.png"))  # doctest: +SKIP
    """
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 1.9 * len(names) + 0.8),
                             sharex=True, squeeze=False, layout="constrained")
    for ax, name, dist, sigma in zip(axes[:, 0], names, durations, np.asarray(sigmas)):
        probs = dist.probabilities()
        ax.bar(list(probs), list(probs.values()), width=4, color="tab:purple")
        ax.set_ylabel("probability")
        ax.set_title(f"{name}: σ = ({sigma[0] * 100:.1f} cm, {sigma[1] * 100:.1f} cm, "
                     f"{math.degrees(sigma[2]):.1f}°), mean {dist.mean():.1f} s", fontsize=9)
        ax.set_ylim(0, 1)
        ax.grid(axis="y", alpha=0.3)
    axes[-1, 0].set_xlabel(f"time to {LEVEL1_DOSE:.0f} J/m² (level 1, D90), 5 s bins (s)")
    fig.suptitle("Service duration 0→1 per localisation difficulty (Algorithm 1)")
    return _save(fig, path)


def difficulty_plot(names: Sequence[str], counts: Mapping[str, npt.ArrayLike], path: Path) -> Path:
    """Stacked bars: each location's difficulty distribution P_v(d).

    >>> difficulty_plot(("low", "high"), {"shelf1": [3, 1]}, Path("d.png"))  # doctest: +SKIP
    """
    locations = list(counts)
    shares = np.array([np.asarray(counts[v], float) / np.sum(counts[v]) for v in locations])
    fig, ax = plt.subplots(figsize=(7, 3.8), layout="constrained")
    bottom = np.zeros(len(locations))
    colours = plt.get_cmap("RdYlGn_r")(np.linspace(0.1, 0.9, len(names)))
    for level, (name, colour) in enumerate(zip(names, colours)):
        ax.bar(locations, shares[:, level], bottom=bottom, label=name, color=colour)
        bottom += shares[:, level]
    ax.set_ylabel("P(difficulty)")
    ax.set_xlabel("location")
    ax.set_title("Difficulty distribution per location (share of AMCL samples)")
    ax.legend(title="difficulty", bbox_to_anchor=(1.01, 1), loc="upper left")
    return _save(fig, path)
