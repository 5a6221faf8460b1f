"""The hand-drawn small cleaning floor; larger floors come from ``uvcheck.maps.generate``."""
from __future__ import annotations

from uvcheck.maps.model import TopoMap

SPEED = 0.5  # m/s


def small_floor() -> TopoMap:
    """A dock, a hall and four rooms off it; rooms 1 and 3 share a connecting door.

    >>> m = small_floor(); m.start, m.tasks
    ('base', ['room_1', 'room_2', 'room_3', 'room_4'])
    """
    m = TopoMap("cleaning_small", source="hand-drawn small floor: a hall and four rooms")
    for name, x, y in (("base", 0, 0), ("hall_w", 3, 0), ("hall_e", 8, 0),
                       ("room_1", 3, 3.5), ("room_2", 3, -3.5),
                       ("room_3", 8, 3.5), ("room_4", 8, -3.5)):
        m.add_node(name, x, y)
    for a, b in (("base", "hall_w"), ("hall_w", "hall_e"), ("hall_w", "room_1"),
                 ("hall_w", "room_2"), ("hall_e", "room_3"), ("hall_e", "room_4"),
                 ("room_1", "room_3")):
        m.add_edge(a, b, m.distance(a, b) / SPEED, both_ways=True)
    m.start, m.tasks = "base", ["room_1", "room_2", "room_3", "room_4"]
    return m
