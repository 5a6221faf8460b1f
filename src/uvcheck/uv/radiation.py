"""The irradiation model: UVC point sources on a panel lighting a shelf plane.

A source of power P and efficiency eta gives irradiance I = eta * P / (4 pi r^2) (W/m^2)
at distance r, and only inside its emission cone (half-angle ``cone_half_angle_deg``
around the panel normal). A shelf cell sums the irradiance of every source whose cone
contains the cell centre; the shelf's dose rate is the first quartile over its cells
(numpy's default, linearly interpolated percentile), a conservative single number.

Two options of the robot file smooth the model (both off by default, which is the model
above exactly): ``[lamp] cone_edge_deg`` fades each cone out linearly over an angular band
around its half-angle instead of cutting it off, and ``[shelf] samples_per_cell`` averages
each cell over an n x n grid of points inside it instead of taking its centre. With hard
edges and cell centres, a cell is lit or dark as a whole, so the first quartile jumps as
cone footprints sweep over cell centres with the dwell distance (docs/uv-domain.md).
"""

from __future__ import annotations

import math

import numpy as np

from uvcheck.progress import Report, report

from .robot import Lamp, Shelf, UVSetup, shelf_cells, source_axis, source_positions, validate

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
    if lamp.cone_edge_deg > 0:
        weight = cone_weight(lamp, along / np.sqrt(np.maximum(r2, 1e-300)))
        return (weight * (_strength(lamp) / np.maximum(r2, 1e-300))).sum(axis=-2)
    cos_half = math.cos(math.radians(lamp.cone_half_angle_deg))
    # along >= r cos(half) <=> the angle to the axis is at most the half-angle.
    inside = (along > 0) & (along * along >= r2 * cos_half**2)
    return np.where(inside, _strength(lamp) / np.where(inside, r2, 1.0), 0.0).sum(axis=-2)


def cone_weight(lamp: Lamp, cos_angle) -> np.ndarray:
    """The share of a source's irradiance at an angle to its axis (given as its cosine):
    1 up to ``half - edge/2``, 0 from ``half + edge/2``, linear in the angle between.

    >>> cone_weight(Lamp(cone_edge_deg=10.0), np.cos(np.radians([30, 42.5, 45, 50]))).round(3)
    array([1.  , 0.75, 0.5 , 0.  ])
    """
    angle = np.degrees(np.arccos(np.clip(cos_angle, -1.0, 1.0)))
    edge = lamp.cone_edge_deg
    return np.clip((lamp.cone_half_angle_deg + edge / 2 - angle) / edge, 0.0, 1.0)


def check_smoothing(setup: UVSetup, source: str = "robot file") -> None:
    """The smoothing options must make sense: a soft edge inside (0, 90) degrees, at least one
    point per cell.

    >>> from .robot import Panel
    >>> check_smoothing(UVSetup("r", Lamp(cone_edge_deg=100.0), Panel(), Shelf()))
    Traceback (most recent call last):
    uvcheck.errors.DomainInputError: robot file: cone_edge_deg must be >= 0 and keep the cone inside 0..90 degrees (half-angle +- edge/2)
    """  # noqa: E501 - a doctest's expected message is one line
    validate(setup, source)


def cell_points(shelf: Shelf, distance_m: float) -> np.ndarray:
    """The points whose irradiance is averaged per cell, shape (C, n*n, 3): the cell centre
    for ``samples_per_cell`` n = 1, else an n x n midpoint grid inside the cell.

    >>> cell_points(Shelf(width_m=0.1, height_m=0.1, cell_m=0.1, samples_per_cell=2),
    ...             1.0)[0, :, 1:].round(3).tolist()
    [[-0.025, 0.025], [-0.025, 0.075], [0.025, 0.025], [0.025, 0.075]]
    """
    cells, (rows, cols) = shelf_cells(shelf, distance_m)
    n = shelf.samples_per_cell
    if n == 1:
        return cells[:, None, :]
    offsets = (np.arange(n) + 0.5) / n - 0.5
    dy, dz = np.meshgrid(offsets * shelf.width_m / cols, offsets * shelf.height_m / rows,
                         indexing="ij")
    shift = np.column_stack([np.zeros(n * n), dy.ravel(), dz.ravel()])
    return cells[:, None, :] + shift[None, :, :]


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
    check_smoothing(setup)
    poses = np.atleast_2d(np.asarray(poses, dtype=float))
    points = cell_points(setup.shelf, setup.distance_m)  # (C, n*n, 3)
    n_cells, per_cell = points.shape[:2]
    flat = points.reshape(-1, 3)
    n_sources = setup.panel.strips * setup.panel.sources_per_strip
    chunk = max(1, _PAIRS_PER_CHUNK // (n_sources * len(flat)))
    out = np.empty((len(poses), n_cells))
    for start in range(0, len(poses), chunk):
        sources, axes = posed_sources(setup, poses[start:start + chunk])
        values = cell_irradiance(setup.lamp, sources, axes, flat)
        out[start:start + chunk] = (values if per_cell == 1 else
                                    values.reshape(len(values), n_cells, per_cell).mean(axis=2))
    return out


def dose_rate(setup: UVSetup, poses=(0.0, 0.0, 0.0)) -> np.ndarray:
    """The shelf's dose rate (W/m^2 = J/(m^2 s)) for each robot pose error, shape (P,).

    >>> dose_rate(setup, [(0, 0, 0), (0.1, 0, 0)]).round(2)  # doctest: +SKIP
    array([1.59, 1.64])
    """
    return first_quartile(cell_dose_rates(setup, poses), axis=1)


def distance_sweep(setup: UVSetup, distances, progress: Report | None = None) -> np.ndarray:
    """Dose rate at the exact dwell pose for each dwell distance (one pose per distance);
    `progress` hears of each distance done.

    >>> distance_sweep(setup, [0.5, 1.0]).round(2)  # doctest: +SKIP
    array([2.03, 1.59])
    """
    rates = []
    for k, d in enumerate(distances, start=1):
        rates.append(dose_rate(setup.at_distance(d))[0])
        report(progress, "dose rate by distance", k, len(distances))
    return np.array(rates)


def best_distance(setup: UVSetup, distances) -> tuple[float, float]:
    """The dwell distance with the highest first-quartile dose rate, and that rate.

    >>> best_distance(setup, np.arange(0.31, 2.0, 0.01))  # doctest: +SKIP
    (0.5, 2.03)
    """
    distances = np.asarray(distances, dtype=float)
    rates = distance_sweep(setup, distances)
    best = int(np.argmax(rates))
    return float(distances[best]), float(rates[best])
