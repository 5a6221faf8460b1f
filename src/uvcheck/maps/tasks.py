"""Choose the start node and the task nodes of an imported map."""
from __future__ import annotations

import re

from uvcheck.errors import MapError

ALL_BUT_START = "all-but-start"


def choose_start(names: list[str], start: str | None = None,
                 written: dict[str, str] | None = None) -> str:
    """The given start, else the first ``ChargingPoint*`` node (the STRANDS dock), else the first.

    ``start`` may be a name of the map or the name it is written as (``written``: map name
    -> ``.uvm`` name, e.g. ``dock-0`` -> ``dock_0``).

    >>> choose_start(["WayPoint1", "ChargingPoint"])
    'ChargingPoint'
    >>> choose_start(["dock-0", "a"], "dock_0", {"dock-0": "dock_0", "a": "a"})
    'dock-0'
    """
    if start is not None:
        if start in names:
            return start
        hits = [n for n in names if (written or {}).get(n) == start]
        if not hits:
            raise MapError(f"start node {start!r} is not in the map")
        return hits[0]
    docks = [n for n in names if n.startswith("ChargingPoint")]
    if not names:
        raise MapError("the map has no nodes")
    return docks[0] if docks else names[0]


def select_tasks(names: list[str], spec: str | list[str] | None, start: str,
                 written: dict[str, str] | None = None) -> list[str]:
    """Task nodes, in map order, from a spec.

    ``spec`` is ``None`` or ``"all-but-start"`` (every node except the start), or
    comma-separated patterns (a string) or a list of patterns; each pattern is a regular
    expression that must match a whole node name, so a plain name selects itself. A node
    is matched by its name in the map or by the name it is written as (``written``).

    >>> select_tasks(["Dock", "WayPoint1", "WayPoint2", "Door"], "WayPoint.*", "Dock")
    ['WayPoint1', 'WayPoint2']
    >>> select_tasks(["Dock", "A", "B"], None, "Dock")
    ['A', 'B']
    >>> select_tasks(["dock-0", "r1.5-ca"], "r1_5_ca", "dock-0", {"r1.5-ca": "r1_5_ca"})
    ['r1.5-ca']
    """
    if spec is None or spec == ALL_BUT_START:
        return [n for n in names if n != start]
    patterns = [p.strip() for p in spec.split(",")] if isinstance(spec, str) else list(spec)
    chosen: set[str] = set()
    for pattern in filter(None, patterns):
        try:
            rx = re.compile(pattern)
        except re.error as e:
            raise MapError(f"tasks: bad pattern {pattern!r}: {e}") from None
        hits = {n for n in names if rx.fullmatch(n) or rx.fullmatch((written or {}).get(n, n))}
        if not hits:
            raise MapError(f"tasks: {pattern!r} matches no node")
        chosen |= hits
    return [n for n in names if n in chosen]
