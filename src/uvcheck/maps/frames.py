"""tmap2 frames: the map's ``transformation`` (its ``child`` frame in its ``parent`` frame)
moves node positions into the parent frame, where AMCL reports poses.

>>> to_parent({"rotation": {"w": 0.7071068, "z": 0.7071068},
...            "translation": {"x": 1.0, "y": 0.0}}, [(1.0, 0.0)]).round(6).tolist()
[[1.0, 1.0]]
"""
from __future__ import annotations

import math

import numpy as np


def _number(mapping, key: str, default: float) -> float:
    value = mapping.get(key, default) if isinstance(mapping, dict) else default
    try:  # (a 400-digit integer is too large for a float: OverflowError)
        number = float(value) if isinstance(value, (int, float)) else default
    except OverflowError:
        return default
    return number if math.isfinite(number) else default


def zero_rotation(transformation) -> bool:
    """Whether the transformation's rotation is the zero quaternion, which is no rotation
    at all (taken as the identity, with a note)."""
    rotation = transformation.get("rotation") if isinstance(transformation, dict) else None
    if not isinstance(rotation, dict):
        return False
    return all(_number(rotation, k, 0.0) == 0 for k in ("w", "x", "y", "z"))


def yaw_and_offset(transformation) -> tuple[float, float, float, bool]:
    """(yaw, dx, dy, flat): the rotation about z, the translation, and whether the rotation
    is about z alone (a map tilted out of the floor plane cannot be flattened honestly)."""
    rotation = transformation.get("rotation") or {}
    translation = transformation.get("translation") or {}
    w, x, y, z = (_number(rotation, k, d) for k, d in (("w", 1.0), ("x", 0.0), ("y", 0.0),
                                                         ("z", 0.0)))
    if w == x == y == z == 0:  # the zero quaternion: no rotation defined, taken as none
        w = 1.0
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return (yaw, _number(translation, "x", 0.0), _number(translation, "y", 0.0),
            abs(x) < 1e-9 and abs(y) < 1e-9)


def is_identity(transformation) -> bool:
    """No rotation and no translation (the default the map manager writes)."""
    if not isinstance(transformation, dict):
        return True
    yaw, dx, dy, flat = yaw_and_offset(transformation)
    return flat and abs(yaw) < 1e-12 and dx == 0 and dy == 0


def to_parent(transformation, positions) -> np.ndarray:
    """Positions ``(n, 2)`` in the child frame, as positions in the parent frame."""
    yaw, dx, dy, _ = yaw_and_offset(transformation)
    c, s = math.cos(yaw), math.sin(yaw)
    xy = np.asarray(positions, dtype=float).reshape(-1, 2)
    return xy @ np.array([[c, s], [-s, c]]) + np.array([dx, dy])
