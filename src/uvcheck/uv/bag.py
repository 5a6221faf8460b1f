"""AMCL samples straight from a ROS 1 or ROS 2 bag (needs the optional ``rosbags`` package).

Messages of type ``geometry_msgs/PoseWithCovarianceStamped`` (what AMCL publishes on
``/amcl_pose``) give sigma_x, sigma_y, sigma_theta as square roots of the covariance
diagonal entries x, y and yaw; each sample's location is the nearest map node, so the map
and the bag must share a frame (AMCL's ``map`` frame).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from uvcheck.errors import DomainInputError

from .difficulty import AmclSamples

POSE_TYPES = {"geometry_msgs/msg/PoseWithCovarianceStamped",
              "geometry_msgs/PoseWithCovarianceStamped"}
# Row-major 6x6 covariance over (x, y, z, roll, pitch, yaw).
_VARIANCE_INDEX = (0, 7, 35)


def _any_reader():
    try:
        from rosbags.highlevel import AnyReader
    except ImportError:
        raise DomainInputError("reading ROS bags needs the 'rosbags' package "
                             "(pip install rosbags), or convert the log to CSV") from None
    return AnyReader


def is_bag(path: str | Path) -> bool:
    """A ROS 1 ``.bag`` file or a ROS 2 bag directory (``metadata.yaml`` inside).

    >>> is_bag("run1.bag"), is_bag("amcl_samples.csv")
    (True, False)
    """
    path = Path(path)
    return path.suffix == ".bag" or (path / "metadata.yaml").is_file()


def read_poses(path: str | Path, topic: str = "/amcl_pose") -> tuple[np.ndarray, np.ndarray]:
    """Positions (n, 2) and pose standard deviations (n, 3) of every AMCL message on ``topic``.

    >>> positions, sigmas = read_poses("run1.bag")  # doctest: +SKIP
    """
    any_reader = _any_reader()
    positions, sigmas = [], []
    with any_reader([Path(path)]) as reader:
        connections = [c for c in reader.connections if c.topic == topic]
        if not connections:
            raise DomainInputError(f"{Path(path).name}: no topic {topic}")
        if any(c.msgtype not in POSE_TYPES for c in connections):
            raise DomainInputError(f"{topic} is not geometry_msgs/PoseWithCovarianceStamped")
        for connection, _, raw in reader.messages(connections=connections):
            pose = reader.deserialize(raw, connection.msgtype).pose
            positions.append((pose.pose.position.x, pose.pose.position.y))
            covariance = np.asarray(pose.covariance, dtype=float)
            sigmas.append(np.sqrt(np.maximum(covariance[list(_VARIANCE_INDEX)], 0.0)))
    if not sigmas:
        raise DomainInputError(f"{Path(path).name}: no messages on {topic}")
    return np.array(positions), np.array(sigmas)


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
                  topic: str = "/amcl_pose", max_distance: float | None = None) -> AmclSamples:
    """AMCL samples from a bag, located at the nearest map node.

    Samples farther than ``max_distance`` from every node (the robot between nodes) are
    left out.

    >>> load_amcl_bag("run1.bag", {"shelf1": (3.0, 1.0)}, max_distance=0.5)  # doctest: +SKIP
    """
    positions, sigmas = read_poses(path, topic)
    locations = nearest_nodes(positions, nodes, max_distance)
    kept = locations != ""
    if not kept.any():
        raise DomainInputError(f"no AMCL sample within {max_distance} m of a map node")
    return AmclSamples(locations[kept], sigmas[kept])
