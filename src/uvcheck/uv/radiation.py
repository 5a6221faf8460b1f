"""The irradiation model: UVC point sources on a panel lighting a shelf plane.

A source of power P and efficiency eta gives irradiance I = eta * P / (4 pi r^2) (W/m^2)
at distance r, and only inside its emission cone (half-angle ``cone_half_angle_deg``
around the panel normal). A shelf cell sums the irradiance of every source whose cone
contains the cell centre; the shelf's dose rate is the first quartile over its cells
(numpy's default, linearly interpolated percentile), a conservative single number.
"""

from __future__ import annotations

import math

import numpy as np

from .robot import Lamp, UVSetup, shelf_cells, source_axis, source_positions

# Bounds the (poses x sources x cells) temporaries to a few tens of MB.
_PAIRS_PER_CHUNK = 1_000_000


def point_irradiance(lamp: Lamp, distance_m):
    """Irradiance (W/m^2) of one source at ``distance_m``, ignoring the cone.

    >>> round(float(point_irradiance(Lamp(), 1.0)), 6)
    0.063662
    """
    return _strength(lamp) / np.square(distance_m)


def _strength(lamp: Lamp) -> float:
    """eta * P / (4 pi): irradiance times squared distance, W."""
    return lamp.efficiency * lamp.power_w / (4.0 * math.pi)


def cell_irradiance(lamp: Lamp, sources, axes, cells) -> np.ndarray:
    """Irradiance of every cell, summed over the sources whose cone contains it.

    ``sources`` (..., S, 3) and ``axes`` (..., S, 3, unit vectors) share leading pose
    dimensions; ``cells`` is (C, 3). Returns (..., C). Surface orientation does not
    enter, as in the supplement's model (no cosine of incidence).

    >>> cell_irradiance(Lamp(), np.zeros((1, 3)), np.array([[1., 0, 0]]),
    ...                 np.array([[2., 0, 0], [0, 2., 0]])).round(5)
    array([0.01592, 0.     ])
    """
    # Per coordinate rather than one (..., S, C, 3) array: about three times faster.
    d = [cells[:, k] - sources[..., :, k, None] for k in range(3)]  # each (..., S, C)
    r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
    along = sum(d[k] * axes[..., :, k, None] for k in range(3))
    cos_half = math.cos(math.radians(lamp.cone_half_angle_deg))
    # along >= r cos(half) <=> the angle to the axis is at most the half-angle.
    inside = (along > 0) & (along * along >= r2 * cos_half**2)
    return np.where(inside, _strength(lamp) / np.where(inside, r2, 1.0), 0.0).sum(axis=-2)


def first_quartile(values, axis=-1):
    """The shelf's dose rate from its cells: the 25th percentile (linear interpolation).

    >>> float(first_quartile([1.0, 2.0, 3.0, 4.0, 5.0]))
    2.0
    """
    return np.percentile(values, 25, axis=axis)


def posed_sources(setup: UVSetup, poses) -> tuple[np.ndarray, np.ndarray]:
    """Sources and cone axes in the dwell frame for robot pose errors (dx, dy, dtheta).

    Moving the robot by the pose error is the same as moving the shelf by its inverse,
    and cheaper: there are far fewer sources than cells. Returns (P, S, 3) twice.

    >>> sources, axes = posed_sources(setup, [(0.1, 0.0, 0.0)])  # doctest: +SKIP
    """
    poses = np.atleast_2d(np.asarray(poses, dtype=float))
    local = source_positions(setup.panel)
    axis = source_axis(setup.panel)
    cos, sin = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    x = poses[:, :1] + cos * local[:, 0] - sin * local[:, 1]
    y = poses[:, 1:2] + sin * local[:, 0] + cos * local[:, 1]
    z = np.broadcast_to(local[:, 2], x.shape)
    sources = np.stack([x, y, z], axis=-1)
    axes = np.stack([cos * axis[0] - sin * axis[1], sin * axis[0] + cos * axis[1],
                     np.zeros_like(cos)], axis=-1)
    return sources, np.broadcast_to(axes, sources.shape)


def cell_dose_rates(setup: UVSetup, poses=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Per-cell irradiance (W/m^2) for each pose error, shape (P, C); P chunked for memory.

    >>> from .robot import Panel, Shelf
    >>> cell_dose_rates(UVSetup("r", Lamp(), Panel(), Shelf())).shape
    (1, 720)
    """
    poses = np.atleast_2d(np.asarray(poses, dtype=float))
    cells, _ = shelf_cells(setup.shelf, setup.distance_m)
    n_sources = setup.panel.strips * setup.panel.sources_per_strip
    chunk = max(1, _PAIRS_PER_CHUNK // (n_sources * len(cells)))
    out = np.empty((len(poses), len(cells)))
    for start in range(0, len(poses), chunk):
        sources, axes = posed_sources(setup, poses[start:start + chunk])
        out[start:start + chunk] = cell_irradiance(setup.lamp, sources, axes, cells)
    return out


def dose_rate(setup: UVSetup, poses=(0.0, 0.0, 0.0)) -> np.ndarray:
    """The shelf's dose rate (W/m^2 = J/(m^2 s)) for each robot pose error, shape (P,).

    >>> dose_rate(setup, [(0, 0, 0), (0.1, 0, 0)]).round(2)  # doctest: +SKIP
    array([1.59, 1.64])
    """
    return first_quartile(cell_dose_rates(setup, poses), axis=1)


def distance_sweep(setup: UVSetup, distances) -> np.ndarray:
    """Dose rate at the exact dwell pose for each dwell distance (one pose per distance).

    >>> distance_sweep(setup, [0.5, 1.0]).round(2)  # doctest: +SKIP
    array([2.03, 1.59])
    """
    return np.array([dose_rate(setup.at_distance(d))[0] for d in distances])


def best_distance(setup: UVSetup, distances) -> tuple[float, float]:
    """The dwell distance with the highest first-quartile dose rate, and that rate.

    >>> best_distance(setup, np.arange(0.31, 2.0, 0.01))  # doctest: +SKIP
    (0.5, 2.03)
    """
    distances = np.asarray(distances, dtype=float)
    rates = distance_sweep(setup, distances)
    best = int(np.argmax(rates))
    return float(distances[best]), float(rates[best])
