"""AMCL samples straight from a ROS 1 or ROS 2 bag (needs the optional ``rosbags`` package).

Messages of type ``geometry_msgs/PoseWithCovarianceStamped`` (what AMCL publishes on
``/amcl_pose``) give sigma_x, sigma_y, sigma_theta as square roots of the covariance
diagonal entries x, y and yaw; each sample's location is the nearest map node, so the map
and the bag must share a frame (AMCL's ``map`` frame).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from uvcheck.errors import DomainInputError, UsageError, UvcheckError
from uvcheck.reading import BAG_LIMIT, SETTINGS_LIMIT, check_regular

from .difficulty import AmclSamples

POSE_TYPES = {"geometry_msgs/msg/PoseWithCovarianceStamped",
              "geometry_msgs/PoseWithCovarianceStamped"}
# Row-major 6x6 covariance over (x, y, z, roll, pitch, yaw).
VARIANCE_INDEX = (0, 7, 35)


@dataclass(frozen=True)
class PoseLog:
    """AMCL poses in log order: positions (n, 2) in metres, sigma_x, sigma_y, sigma_theta
    (n, 3), and the time of each in seconds (None when the log has no times)."""

    positions: np.ndarray
    sigmas: np.ndarray
    times: np.ndarray | None = None

    def settled(self, window: tuple[float | None, float | None] = (None, None),
                max_sigma: float | None = None) -> "PoseLog":
        """The poses within ``window`` (seconds from the first pose: AMCL's start-up
        transient lies before it) whose sigma_x and sigma_y are at most ``max_sigma`` m.

        >>> log = PoseLog(np.zeros((3, 2)), np.array([[.5, .5, .1], [.03, .03, .01],
        ...               [.04, .03, .01]]), np.array([100.0, 130.0, 200.0]))
        >>> len(log.settled((20, None)).sigmas), len(log.settled(max_sigma=0.2).sigmas)
        (2, 2)
        """
        keep = np.ones(len(self.sigmas), dtype=bool)
        start, end = window
        if start is not None or end is not None:
            if self.times is None:
                raise UsageError("--time-window needs a log with times (a bag or a "
                                 "rostopic echo -p export)")
            since = self.times - self.times.min()
            keep &= (since >= (start or 0.0)) & (since <= (np.inf if end is None else end))
        if max_sigma is not None:
            keep &= np.all(self.sigmas[:, :2] <= max_sigma, axis=1)
        if not keep.any():
            raise DomainInputError("no AMCL pose left after the filters "
                                   f"({_filters(window, max_sigma)})")
        return PoseLog(self.positions[keep], self.sigmas[keep],
                       None if self.times is None else self.times[keep])


def _filters(window, max_sigma) -> str:
    parts = []
    if window != (None, None):
        parts.append(f"--time-window {'' if window[0] is None else f'{window[0]:g}'}:"
                     f"{'' if window[1] is None else f'{window[1]:g}'}")
    if max_sigma is not None:
        parts.append(f"--max-sigma {max_sigma:g}")
    return ", ".join(parts)


def _any_reader():
    try:
        from rosbags.highlevel import AnyReader
    except ImportError:
        raise DomainInputError("reading ROS bags needs the 'rosbags' package "
                             "(pip install rosbags), or convert the log to CSV") from None
    return AnyReader


def is_bag(path: str | Path) -> bool:
    """A ROS 1 ``.bag`` file, a ROS 2 bag directory (``metadata.yaml`` inside) or a ROS 2
    bag's storage file (``.db3``, ``.mcap``) beside its ``metadata.yaml``.

    >>> is_bag("run1.bag"), is_bag("amcl_samples.csv")
    (True, False)
    """
    path = Path(path)
    return path.suffix == ".bag" or (_bag_folder(path) / "metadata.yaml").exists()


def _bag_folder(path: Path) -> Path:
    """A ROS 2 bag is read from its folder, also when its storage file is named."""
    return path.parent if path.suffix in (".db3", ".mcap") else path


def read_poses(path: str | Path, topic: str = "/amcl_pose") -> PoseLog:
    """Positions, pose standard deviations and header times of every AMCL message on
    ``topic``.

    >>> read_poses("run1.bag").sigmas.shape  # doctest: +SKIP
    (400, 3)
    """
    path = Path(path) if Path(path).suffix == ".bag" else _bag_folder(Path(path))
    _check_bag(path)
    any_reader = _any_reader()
    try:
        positions, covariances, times = _messages(any_reader, path, topic)
    except UvcheckError:
        raise
    except Exception as err:  # noqa: BLE001 - the bag library's many ways to fail on bad bytes
        reason = " ".join(str(err).split())[:200] or type(err).__name__
        raise DomainInputError(f"{path.name}: not a readable ROS bag (truncated or not a bag: "
                               f"{reason})") from None
    if not times:
        raise DomainInputError(f"{Path(path).name}: no messages on {topic}")
    return _finite_poses(path.name, topic, np.array(positions, dtype=float),
                         np.array(covariances, dtype=float), np.array(times, dtype=float))


def _messages(any_reader, path: Path, topic: str) -> tuple[list, list, list]:
    """(x, y), the covariance's x, y and yaw variances, and the time of each message."""
    positions, covariances, times = [], [], []
    with any_reader([path]) as reader:
        connections = [c for c in reader.connections if c.topic == topic]
        if not connections:
            raise DomainInputError(f"{Path(path).name}: no topic {topic}")
        if any(c.msgtype not in POSE_TYPES for c in connections):
            raise DomainInputError(f"{topic} is not geometry_msgs/PoseWithCovarianceStamped")
        for connection, stamp, raw in reader.messages(connections=connections):
            message = reader.deserialize(raw, connection.msgtype)
            pose = message.pose
            positions.append((pose.pose.position.x, pose.pose.position.y))
            covariances.append(np.asarray(pose.covariance, dtype=float)[list(VARIANCE_INDEX)])
            times.append(_header_seconds(message, stamp))
    return positions, covariances, times


def _finite_poses(name: str, topic: str, positions: np.ndarray, variances: np.ndarray,
                  times: np.ndarray) -> PoseLog:
    """The log, if every position, variance and time is a finite number (a NaN position
    would be nearest to no node, and argmin would put it at the first); negative variances
    count as 0, as AMCL's rounding can give them."""
    bad = np.flatnonzero(~(np.isfinite(positions).all(axis=1)
                           & np.isfinite(variances).all(axis=1) & np.isfinite(times)))
    if len(bad):
        raise DomainInputError(f"{name}: message {bad[0] + 1} on {topic} has a position, "
                               "covariance or time that is not a finite number")
    return PoseLog(positions, np.sqrt(np.maximum(variances, 0.0)), times)


def _check_bag(path: Path) -> None:
    """The regular-file and size checks of the one reader for the files of a bag (a ROS 1
    ``.bag``, or a ROS 2 folder's ``metadata.yaml`` and storage files), before the bag
    library opens them: a FIFO would block it, a device would never end."""
    if path.suffix == ".bag":
        check_regular(path, expected="a ROS bag", limit=BAG_LIMIT)
        return
    check_regular(path / "metadata.yaml", expected="a ROS 2 bag's metadata",
                  limit=SETTINGS_LIMIT)
    # Every file of the folder, whatever its name: metadata.yaml may name any storage file.
    for storage in sorted(p for p in path.iterdir() if p.name != "metadata.yaml"):
        check_regular(storage, expected="a ROS 2 bag's storage file", limit=BAG_LIMIT)


def _header_seconds(message, recorded_ns: int) -> float:
    """The message's header stamp in seconds (ROS 1 ``secs``/``nsecs``, ROS 2
    ``sec``/``nanosec``), else the time the bag recorded it."""
    stamp = getattr(getattr(message, "header", None), "stamp", None)
    sec = getattr(stamp, "sec", getattr(stamp, "secs", None))
    nsec = getattr(stamp, "nanosec", getattr(stamp, "nsecs", 0))
    return float(sec) + float(nsec) / 1e9 if sec is not None else recorded_ns / 1e9


def nearest_nodes(positions, nodes: Mapping[str, tuple[float, float] | None],
                  max_distance: float | None = None) -> np.ndarray:
    """The nearest node's name per position; '' beyond ``max_distance`` (metres).

    >>> nearest_nodes([(0.1, 0), (2.9, 1)], {"base": (0, 0), "shelf1": (3, 1)})
    array(['base', 'shelf1'], dtype='<U6')
    """
    placed = {name: xy for name, xy in nodes.items() if xy is not None}
    if not placed:
        raise DomainInputError("the map gives no node coordinates (node NAME at (X, Y);)")
    names = np.array(list(placed))
    xy = np.array(list(placed.values()), dtype=float)
    gaps = np.linalg.norm(np.asarray(positions, float)[:, None, :] - xy[None], axis=-1)
    nearest = names[np.argmin(gaps, axis=1)]
    if max_distance is not None:
        nearest = np.where(gaps.min(axis=1) <= max_distance, nearest, "")
    return nearest


def load_amcl_bag(path: str | Path, nodes: Mapping[str, tuple[float, float] | None],
                  topic: str = "/amcl_pose", max_distance: float | None = None,
                  window: tuple[float | None, float | None] = (None, None),
                  max_sigma: float | None = None) -> AmclSamples:
    """AMCL samples from a bag, filtered (``PoseLog.settled``), located at the nearest map
    node.

    Samples farther than ``max_distance`` from every node (the robot between nodes) are
    left out.

    >>> load_amcl_bag("run1.bag", {"shelf1": (3.0, 1.0)}, max_distance=0.5)  # doctest: +SKIP
    """
    return locate(read_poses(path, topic).settled(window, max_sigma), nodes, max_distance)


def locate(log: PoseLog, nodes: Mapping[str, tuple[float, float] | None],
           max_distance: float | None = None) -> AmclSamples:
    """The poses of ``log`` as samples at their nearest node (within ``max_distance``)."""
    locations = nearest_nodes(log.positions, nodes, max_distance)
    kept = locations != ""
    if not kept.any():
        raise DomainInputError(f"no AMCL sample within {max_distance} m of a map node")
    return AmclSamples(locations[kept], log.sigmas[kept])
