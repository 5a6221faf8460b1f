"""Seeded generators of realistic floors: offices (corridors and rooms) and libraries.

Both lay out a west corridor with the robot's dock (``base``) at its south end, and
parallel east-west corridors off it; all edges are two-way, time = length / speed.

- **office**: double-loaded corridors (rooms on both sides, 3-6 m wide, 4-6 m deep); one
  task node in the middle of every room, reached through a door node on the corridor;
  some corridor ends are joined by an east stair corridor (a loop).
- **library**: bays of shelving aisles (2.5-3 m pitch) north of each corridor; one task
  node per shelf stop every 2 m along an aisle (the robot treats the shelf it faces);
  some aisles run through to the next bay's corridor, the others are dead ends.
"""
from __future__ import annotations

import string

import numpy as np

from uvcheck.errors import UsageError

from .model import TopoMap
from .strands import DEFAULT_SPEED

KINDS = ("office", "library")
CORRIDOR_HALF_WIDTH = 1.0  # m
BASE_OFFSET = 2.0          # the dock sits 2 m west of the first corridor junction


def generate_floor(kind: str, n_tasks: int, seed: int,
                   speed: float = DEFAULT_SPEED) -> TopoMap:
    """A floor of ``kind`` with exactly ``n_tasks`` task nodes, deterministic for ``seed``.

    >>> m = generate_floor("library", 20, seed=1)
    >>> len(m.tasks), m.start, m.unreachable_tasks()
    (20, 'base', [])
    """
    if kind not in KINDS:
        raise UsageError(f"unknown floor kind {kind!r}; expected one of {KINDS}")
    if n_tasks < 1 or not speed > 0:
        raise UsageError("need n_tasks >= 1 and speed > 0")
    rng = np.random.default_rng(seed)
    builder = _Floor(f"{kind}_{n_tasks}", speed)
    (_office if kind == "office" else _library)(builder, n_tasks, rng)
    m = builder.map
    m.source = f"generated {kind} floor, {n_tasks} task locations, seed {seed}, {speed:g} m/s"
    return m


class _Floor:
    """Adds nodes and two-way straight edges, timed at a fixed speed."""

    def __init__(self, name: str, speed: float):
        self.map, self.speed = TopoMap(name), speed

    def node(self, name: str, x: float, y: float, task: bool = False) -> str:
        self.map.add_node(name, round(x, 3), round(y, 3))
        if task:
            self.map.tasks.append(name)
        return name

    def link(self, a: str, b: str) -> None:
        self.map.add_edge(a, b, self.map.distance(a, b) / self.speed, both_ways=True)

    def chain(self, names: list[str]) -> None:
        for a, b in zip(names, names[1:]):
            self.link(a, b)

    def west_corridor(self, ys: list[float]) -> list[str]:
        """Junctions at x = 0 for each corridor, joined north-south, dock at the south end."""
        west = [self.node(f"west_{_letter(c)}", 0.0, y) for c, y in enumerate(ys)]
        self.map.start = self.node("base", -BASE_OFFSET, ys[0])
        self.chain([self.map.start] + west[:1])
        self.chain(west)
        return west


def _letter(i: int) -> str:
    return string.ascii_lowercase[i % 26] * (1 + i // 26)


# --- office -----------------------------------------------------------------------------

ROOM_WIDTHS = np.array([3.0, 3.5, 4.0, 5.0, 6.0])
ROOMS_PER_CORRIDOR = 12


def _office(f: _Floor, n: int, rng: np.random.Generator) -> None:
    counts = [len(a) for a in np.array_split(np.arange(n), max(1, round(n / ROOMS_PER_CORRIDOR)))]
    depth_max = 6.0
    pitch = 2 * depth_max + 2 * CORRIDOR_HALF_WIDTH
    ys = [c * pitch for c in range(len(counts))]
    west = f.west_corridor(ys)
    sides = [_office_rooms(f, c, count, ys[c], rng) for c, count in enumerate(counts)]
    length = max(wall for _, wall in sides) + 1.0  # all corridors end at one east wall
    ends = []
    for c, (doors, _) in enumerate(sides):
        ends.append(f.node(f"east_{_letter(c)}", length, ys[c]))
        f.chain([west[c]] + doors + [ends[-1]])
    for c in range(len(ends) - 1):
        if rng.uniform() < 0.5:  # a stair corridor at the east end: a loop in the graph
            f.link(ends[c], ends[c + 1])


def _office_rooms(f: _Floor, c: int, count: int, y: float, rng) -> tuple[list[str], float]:
    """Rooms on both sides of corridor ``c``; returns its door nodes (west to east), its length."""
    rooms: list[tuple[float, str]] = []
    north = (count + 1) // 2
    east_wall = 1.0
    for k_rooms, sign, first in ((north, 1, 1), (count - north, -1, 2)):
        x = 1.0
        for k in range(k_rooms):
            width = float(rng.choice(ROOM_WIDTHS))
            depth = float(rng.choice([4.0, 4.5, 5.0, 5.5, 6.0]))
            number = 2 * k + first  # odd numbers north, even south, as on real floors
            rooms.append((x + width / 2, f.node(
                f"room_{_letter(c)}{number:02d}", x + width / 2,
                y + sign * (CORRIDOR_HALF_WIDTH + depth / 2), task=True)))
            x += width
        east_wall = max(east_wall, x)
    doors: list[tuple[float, str]] = []
    for cx, room in sorted(rooms):
        if not doors or cx - doors[-1][0] >= 1.0:  # facing doors share one corridor node
            doors.append((cx, f.node(f"door_{_letter(c)}{len(doors) + 1:02d}", cx, y)))
        f.link(doors[-1][1], room)
    return [d for _, d in doors], east_wall


# --- library ----------------------------------------------------------------------------

STOP_SPACING = 2.0   # m between shelf stops along an aisle
FIRST_STOP = 1.5     # m from the corridor to the first stop
MAX_STOPS = 6


def _library(f: _Floor, n: int, rng: np.random.Generator) -> None:
    widest = int(rng.integers(6, 10))  # aisles per bay, at most
    pitch = float(rng.choice([2.5, 2.75, 3.0]))
    stops = _aisle_lengths(n, rng)
    bays = -(-len(stops) // widest)
    columns = -(-len(stops) // bays)  # spread the aisles evenly over the bays
    bay_depth = 2 * FIRST_STOP + STOP_SPACING * (MAX_STOPS - 1)
    ys = [b * bay_depth for b in range(bays)]
    west = f.west_corridor(ys)
    xs = [2.0 + i * pitch for i in range(columns)]
    halls = [[f.node(f"hall_{_letter(b)}{i:02d}", x, ys[b]) for i, x in enumerate(xs)]
             for b in range(bays)]
    for b in range(bays):
        f.chain([west[b]] + halls[b])
    for a, count in enumerate(stops):
        b, i = divmod(a, columns)
        aisle = [f.node(f"shelf_{_letter(b)}{i:02d}_{j}", xs[i],
                        ys[b] + FIRST_STOP + STOP_SPACING * j, task=True) for j in range(count)]
        f.chain([halls[b][i]] + aisle)
        if b + 1 < bays and rng.uniform() < 0.5:  # runs through to the next corridor
            f.link(aisle[-1], halls[b + 1][i])


def _aisle_lengths(n: int, rng) -> list[int]:
    """Stops per aisle (3..MAX_STOPS) adding up to exactly ``n``; the last may be shorter."""
    lengths: list[int] = []
    while sum(lengths) < n:
        lengths.append(int(min(rng.integers(3, MAX_STOPS + 1), n - sum(lengths))))
    return lengths
