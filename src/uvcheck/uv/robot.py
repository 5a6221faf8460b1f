"""The irradiation set-up read from a robot TOML file: lamps, panel, shelf, dwell pose.

Frames: the *dwell frame* has its origin at the robot's base when it stands exactly on the
map node, x pointing at the shelf, y to the left, z up. The robot frame is the same frame
moved by the robot's pose error (dx, dy, dtheta). Lengths are metres, angles degrees in
the file and radians in code.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any, NoReturn, TypeVar

import numpy as np

from uvcheck.errors import DomainInputError
from uvcheck.reading import SETTINGS_LIMIT, read_toml

_T = TypeVar("_T")
# The bounds a parameter may declare: `above=0` is value > 0, `at_most=1` value <= 1, ...
_COMPARISONS = {"above": operator.gt, "at_least": operator.ge, "below": operator.lt,
                "at_most": operator.le}


def param(default: _T, **bounds: float) -> _T:
    """A set-up parameter: its default and the range it must lie in, e.g.
    ``param(0.1, above=0, at_most=1)`` for 0 < value <= 1 (unset, None, is always allowed).

    >>> in_range(Lamp(efficiency=1.5), "efficiency")
    False
    """
    assert set(bounds) <= set(_COMPARISONS), bounds
    return field(default=default, metadata={"bounds": bounds})


def in_range(section: Any, key: str) -> bool:
    """Whether `section`'s parameter `key` lies in the range it was declared with (a NaN
    lies in none)."""
    value = getattr(section, key)
    bounds = section.__dataclass_fields__[key].metadata.get("bounds", {})
    return value is None or all(_COMPARISONS[name](value, limit)
                                for name, limit in bounds.items())


@dataclass(frozen=True)
class Lamp:
    """One UVC point source: power P, efficiency eta, emission cone.

    The supplement's "45 degree cone" is read as a 45 degree *half*-angle (90 degree apex);
    docs/uv-domain.md explains why.
    """

    power_w: float = param(8.0, above=0)
    efficiency: float = param(0.1, above=0, at_most=1)
    cone_half_angle_deg: float = param(45.0, above=0, below=90)
    # > 0: a soft cone edge, the irradiance fading linearly over this angular band centred
    # on the half-angle (radiation.cone_weight); 0 is the hard edge. Its range depends on
    # the half-angle (_cone_inside).
    cone_edge_deg: float = 0.0


@dataclass(frozen=True)
class Panel:
    """Vertical strips of point sources, side by side, all facing the panel's normal."""

    strips: int = param(4, at_least=1)
    sources_per_strip: int = param(10, at_least=1)
    source_spacing_m: float = param(0.15, at_least=0)
    strip_spacing_m: float = param(0.2, at_least=0)
    x_m: float = 0.3
    y_m: float = 0.0
    bottom_z_m: float = 0.2
    yaw_deg: float = 0.0


@dataclass(frozen=True)
class Shelf:
    """The treated surface: a vertical plane facing the robot, split into square cells."""

    width_m: float = param(1.0, above=0)
    height_m: float = param(1.8, above=0)
    bottom_z_m: float = 0.0
    cell_m: float = param(0.05, above=0)
    # n > 1: a cell's irradiance is the mean over an n x n grid of points inside it (the
    # cell's area integrated by the midpoint rule) rather than its centre's value
    samples_per_cell: int = param(1, at_least=1)


@dataclass(frozen=True)
class PoseError:
    """How Algorithm 1 draws pose errors beyond their standard deviations.

    ``toward_shelf_share`` unset: dx ~ N(0, sigma_x^2), symmetric. A share s in [0, 1]: the
    same |dx|, pointing towards the shelf with probability s (1: always), for a robot that
    overshoots its dwell pose towards the shelf rather than stopping short of it.
    """

    toward_shelf_share: float | None = param(None, at_least=0, at_most=1)


@dataclass(frozen=True)
class UVSetup:
    """Everything the irradiation model needs; ``distance_m`` is the dwell distance d."""

    name: str
    lamp: Lamp
    panel: Panel
    shelf: Shelf
    distance_m: float = 1.0
    pose_error: PoseError = PoseError()

    def at_distance(self, distance_m: float) -> "UVSetup":
        """The same set-up with another dwell distance, e.g. ``setup.at_distance(0.5)``."""
        return replace(self, distance_m=distance_m)


_SECTIONS = {"lamp": Lamp, "panel": Panel, "shelf": Shelf, "pose_error": PoseError}
_TOP_LEVEL = {"name", "dwell", *_SECTIONS}
# Source-cell pairs per pose: 40 sources and 720 cells in the shipped file (28,800). The
# irradiance of a pose is computed for every pair, and a few thousand poses per level.
MAX_PAIRS = 1_000_000

# Where a message about a value points: (section, key); None for the file as a whole.
Place = Callable[[str | None, str | None], object]


def load_setup(path: str | Path) -> UVSetup:
    """Read a robot TOML file; every error is located at the value it is about.

    >>> load_setup("models/robot.toml").panel.strips  # doctest: +SKIP
    3
    """
    toml = read_toml(path, expected="a robot TOML file", limit=SETTINGS_LIMIT,
                     error=DomainInputError)
    return setup_from_dict(toml.data, source=toml.shown, place=toml.place)


def setup_from_dict(data: dict, source: str = "robot file",
                    place: Place | None = None) -> UVSetup:
    """Build a set-up from parsed TOML; unknown keys are errors so typos do not pass silently,
    and each value must be of its field's type (a whole number of strips, finite lengths).
    Messages are located by `place` (section, key), else begin with `source`.

    >>> setup_from_dict({"panel": {"strips": 2}, "dwell": {"distance_m": 0.8}}).distance_m
    0.8
    >>> setup_from_dict({"panel": {"strips": 2.5}})
    Traceback (most recent call last):
    uvcheck.errors.DomainInputError: robot file: [panel] strips must be a whole number, not 2.5
    """
    def fail(message: str, section: str | None = None, key: str | None = None) -> NoReturn:
        raise _error(message, section, key, source, place)

    unknown = sorted(set(data) - _TOP_LEVEL)
    if unknown:
        fail(f"unknown key(s): {', '.join(unknown)} (expected name, [lamp], [panel], [shelf], "
             "[dwell], [pose_error])", None, unknown[0])
    parts = {}
    for section, cls in _SECTIONS.items():
        values = _table(data, section, fail)
        known = {f.name: f for f in fields(cls)}
        unknown = sorted(set(values) - set(known))
        if unknown:
            fail(f"unknown key(s) in [{section}]: {', '.join(unknown)}", section, unknown[0])
        parts[section] = cls(**{key: _value(section, key, value, str(known[key].type), fail)
                                for key, value in values.items()})
    dwell = _table(data, "dwell", fail)
    if set(dwell) - {"distance_m"}:
        fail("[dwell] takes only distance_m", "dwell", sorted(set(dwell) - {"distance_m"})[0])
    distance_m = _value("dwell", "distance_m", dwell.get("distance_m", 1.0), "float", fail)
    name = data.get("name", "robot")
    if not isinstance(name, str):
        fail(f"name must be a string, not {name!r}", None, "name")
    setup = UVSetup(name=name, distance_m=distance_m, **parts)
    validate(setup, source, place)
    return setup


def _table(data: dict, section: str, fail) -> dict:
    values = data.get(section, {})
    if not isinstance(values, dict):
        fail(f"{section} must be a table [{section}], not {values!r}", None, section)
    return values


def _value(section: str, key: str, value, kind: str, fail):
    """`value` as its field's type: int (a whole number, not a bool or 2.5) or float
    (an int or a float, finite)."""
    if kind == "int":
        if not isinstance(value, int) or isinstance(value, bool):
            fail(f"[{section}] {key} must be a whole number, not {value!r}", section, key)
        return value
    if not isinstance(value, int | float) or isinstance(value, bool) or not _finite(value):
        fail(f"[{section}] {key} must be a finite number, not {value!r:.40}", section, key)
    if abs(value) > MAX_MAGNITUDE:  # metres, watts, degrees: all far below
        fail(f"[{section}] {key} = {float(value):g} is more than {MAX_MAGNITUDE:g} in size: "
             "the irradiation model's squares and sums would overflow", section, key)
    return float(value)


def _finite(value: int | float) -> bool:
    """A finite number that a float holds (a 400-digit integer does not)."""
    try:
        return math.isfinite(float(value))
    except OverflowError:
        return False


MAX_MAGNITUDE = 1e6


def validate(setup: UVSetup, source: str = "robot file", place: Place | None = None) -> None:
    """Reject set-ups the physics cannot handle (no sources, panel behind the shelf, more
    source-cell pairs than the irradiance model computes in reasonable time and memory).

    >>> validate(UVSetup("r", Lamp(), Panel(), Shelf(), distance_m=0.2))
    Traceback (most recent call last):
    uvcheck.errors.DomainInputError: robot file: the shelf must be in front of the panel (distance_m > panel x_m)
    """  # noqa: E501 - a doctest's expected message is one line
    for message, section, key in _broken_rules(setup):
        raise _error(message, section, key, source, place)


def _error(message: str, section: str | None, key: str | None, source: str,
           place: Place | None) -> DomainInputError:
    """The error about (section, key): located by `place`, else prefixed by `source`."""
    if place is None:
        return DomainInputError(f"{source}: {message}")
    return DomainInputError(message, place(section, key))


def _cone_inside(setup: UVSetup) -> bool:
    """A soft edge keeps the whole cone, half-angle +- edge/2, inside 0..90 degrees."""
    half, edge = setup.lamp.cone_half_angle_deg, setup.lamp.cone_edge_deg
    return edge >= 0 and half - edge / 2 >= 0 and half + edge / 2 <= 90


# What a set-up must keep, in the order it is checked: (message, section, the keys it is
# about, a test of the whole set-up). Without a test, each key must lie in the range its
# field declares, and the first key out of range is the one reported.
_RULES: tuple[tuple[str, str, tuple[str, ...], Callable[[UVSetup], bool] | None], ...] = (
    ("the panel needs at least one source", "panel", ("strips", "sources_per_strip"), None),
    ("spacings must be >= 0", "panel", ("source_spacing_m", "strip_spacing_m"), None),
    ("need power_w > 0 and 0 < efficiency <= 1", "lamp", ("power_w", "efficiency"), None),
    ("cone_half_angle_deg must be in (0, 90)", "lamp", ("cone_half_angle_deg",), None),
    ("shelf sizes must be > 0", "shelf", ("width_m", "height_m", "cell_m"), None),
    ("the shelf must be in front of the panel (distance_m > panel x_m)", "dwell",
     ("distance_m",), lambda setup: setup.distance_m > setup.panel.x_m),
    ("cone_edge_deg must be >= 0 and keep the cone inside 0..90 degrees (half-angle +- "
     "edge/2)", "lamp", ("cone_edge_deg",), _cone_inside),
    ("samples_per_cell must be a whole number >= 1", "shelf", ("samples_per_cell",), None),
    ("[pose_error] toward_shelf_share must be in [0, 1]", "pose_error",
     ("toward_shelf_share",), None),
)


def _broken_rules(setup: UVSetup) -> Iterator[tuple[str, str, str]]:
    """The rules `setup` breaks, in the order they are checked: (message, section, key)."""
    for message, section, keys, test in _RULES:
        if test is not None:
            broken = [] if test(setup) else list(keys)
        else:
            broken = [key for key in keys if not in_range(getattr(setup, section), key)]
        if broken:
            yield message, section, broken[0]
    ok, message, (section, key) = _size_check(setup)
    if not ok:
        yield message, section, key


def _size_check(setup: UVSetup) -> tuple[bool, str, tuple[str, str]]:
    """At most MAX_PAIRS source-cell pairs, counted before anything is allocated."""
    p, s = setup.panel, setup.shelf
    sources = p.strips * p.sources_per_strip
    if s.cell_m <= 0 or sources < 1:
        return True, "", ("shelf", "cell_m")  # refused above
    # as shelf_cells counts them; a quotient beyond 1e18 (or infinite) is too many anyway
    rows, cols = (max(1, round(min(size / s.cell_m, 1e18))) for size in (s.height_m, s.width_m))
    pairs = sources * rows * cols * max(1, s.samples_per_cell) ** 2  # points per cell
    return (pairs <= MAX_PAIRS,
            f"{sources:,} sources and {rows:,} x {cols:,} shelf cells are {pairs:,} "
            f"source-cell pairs, more than {MAX_PAIRS:,}: use larger cells (cell_m) or fewer "
            "sources", ("panel", "strips") if sources > rows * cols else ("shelf", "cell_m"))


def source_positions(panel: Panel) -> np.ndarray:
    """Source centres in the robot frame, shape (strips * sources_per_strip, 3).

    Strips are centred on the panel's (x_m, y_m) and spread across the panel, sideways
    to its facing direction; sources climb each strip from ``bottom_z_m``.

    >>> source_positions(Panel(strips=2, sources_per_strip=1, strip_spacing_m=0.2)).tolist()
    [[0.3, -0.1, 0.2], [0.3, 0.1, 0.2]]
    """
    yaw = math.radians(panel.yaw_deg)
    across = (np.arange(panel.strips) - (panel.strips - 1) / 2) * panel.strip_spacing_m
    heights = panel.bottom_z_m + np.arange(panel.sources_per_strip) * panel.source_spacing_m
    lateral, z = np.meshgrid(across, heights, indexing="ij")
    x = panel.x_m - np.sin(yaw) * lateral
    y = panel.y_m + np.cos(yaw) * lateral
    return np.column_stack([x.ravel(), y.ravel(), z.ravel()])


def source_axis(panel: Panel) -> np.ndarray:
    """The unit vector every source's cone is centred on, in the robot frame.

    >>> source_axis(Panel(yaw_deg=90)).round(6).tolist()
    [0.0, 1.0, 0.0]
    """
    yaw = math.radians(panel.yaw_deg)
    return np.array([math.cos(yaw), math.sin(yaw), 0.0])


def shelf_cells(shelf: Shelf, distance_m: float) -> tuple[np.ndarray, tuple[int, int]]:
    """Cell centres on the plane x = distance_m of the dwell frame, and the grid shape.

    Rows run bottom to top (z), columns left to right as seen from the robot (y falling).
    Cells are resized slightly where needed so the grid tiles the shelf exactly.

    >>> cells, shape = shelf_cells(Shelf(width_m=1.0, height_m=1.8, cell_m=0.05), 1.0)
    >>> shape, cells[0].round(3).tolist()
    ((36, 20), [1.0, 0.475, 0.025])
    """
    rows = max(1, round(shelf.height_m / shelf.cell_m))
    cols = max(1, round(shelf.width_m / shelf.cell_m))
    z = shelf.bottom_z_m + (np.arange(rows) + 0.5) * shelf.height_m / rows
    y = shelf.width_m / 2 - (np.arange(cols) + 0.5) * shelf.width_m / cols
    zz, yy = np.meshgrid(z, y, indexing="ij")
    xx = np.full_like(zz, distance_m)
    return np.column_stack([xx.ravel(), yy.ravel(), zz.ravel()]), (rows, cols)
