"""AMCL poses as ROS users export them: ``rostopic echo -p /amcl_pose > amcl.csv``.

The export has one row per ``geometry_msgs/PoseWithCovarianceStamped`` message, columns
``%time`` (receive time, nanoseconds), ``field.header.stamp`` (nanoseconds),
``field.pose.pose.position.x``/``.y`` and ``field.pose.covariance0`` ... ``covariance35``
(the row-major 6x6 covariance over x, y, z, roll, pitch, yaw). Like a bag, it gives
positions, not locations: each pose is located at the nearest map node
(``bag.nearest_nodes``).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from uvcheck.errors import DomainInputError, Location

from .bag import VARIANCE_INDEX, PoseLog
from .difficulty import read_csv

_X, _Y = "field.pose.pose.position.x", "field.pose.pose.position.y"
_COVARIANCE = tuple(f"field.pose.covariance{i}" for i in VARIANCE_INDEX)
_TIMES = ("field.header.stamp", "%time")


def is_rostopic_export(lines: list[tuple[int, list[str]]]) -> bool:
    """Whether the rows of a CSV (see `difficulty.read_csv`) start with the export's header:
    one with its covariance columns.

    >>> is_rostopic_export([(1, ["location", "sigma_x"])])
    False
    """
    return bool(lines) and _COVARIANCE[0] in lines[0][1]


def read_export(path: str | Path) -> PoseLog:
    """Times (s), positions and sigmas of every row of a ``rostopic echo -p`` export.

    >>> read_export("amcl.csv").sigmas.shape  # doctest: +SKIP
    (1200, 3)
    """
    return export_from_rows(read_csv(path), Path(path))


def export_from_rows(lines: list[tuple[int, list[str]]], path: Path) -> PoseLog:
    """The poses of the rows of a ``rostopic echo -p`` export (see `difficulty.read_csv`)."""
    header, body = (lines[0][1], lines[1:]) if lines else ([], [])
    missing = [c for c in (_X, _Y, *_COVARIANCE) if c not in header]
    if missing:
        raise DomainInputError(f"missing column(s) {', '.join(missing)}", Location(str(path), 1))
    time_column = next((c for c in _TIMES if c in header), None)
    columns = [header.index(c) for c in (_X, _Y, *_COVARIANCE)]
    values, times = [], []
    for line, row in body:  # the line a row ends on, as csv counts them
        if not row:
            continue
        if len(row) != len(header):
            raise DomainInputError(f"expected {len(header)} fields as in the header, got "
                                   f"{len(row)}", Location(str(path), line))
        try:
            values.append([float(row[i]) for i in columns])
            if time_column is not None:
                times.append(float(row[header.index(time_column)]) / 1e9)
        except ValueError as error:
            raise DomainInputError(str(error), Location(str(path), line)) from None
    if not values:
        raise DomainInputError("no samples", Location(str(path)))
    array = np.array(values)
    variances = array[:, 2:]
    if not np.all(np.isfinite(array)) or np.any(variances < 0):
        raise DomainInputError("positions must be finite and variances >= 0",
                               Location(str(path)))
    return PoseLog(array[:, :2], np.sqrt(variances),
                   np.array(times) if time_column is not None else None)
