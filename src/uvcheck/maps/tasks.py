"""Choose the start node and the task nodes of an imported map."""
from __future__ import annotations

import re

from uvcheck.errors import MapError

ALL_BUT_START = "all-but-start"


def choose_start(names: list[str], start: str | None = None) -> str:
    """The given start, else the first ``ChargingPoint*`` node (the STRANDS dock), else the first.

    >>> choose_start(["WayPoint1", "ChargingPoint"])
    'ChargingPoint'
    """
    if start is not None:
        if start not in names:
            raise MapError(f"start node {start!r} is not in the map")
        return start
    docks = [n for n in names if n.startswith("ChargingPoint")]
    if not names:
        raise MapError("the map has no nodes")
    return docks[0] if docks else names[0]


def select_tasks(names: list[str], spec: str | list[str] | None, start: str) -> list[str]:
    """Task nodes, in map order, from a spec.

    ``spec`` is ``None`` or ``"all-but-start"`` (every node except the start), or
    comma-separated patterns (a string) or a list of patterns; each pattern is a regular
    expression that must match a whole node name, so a plain name selects itself.

    >>> select_tasks(["Dock", "WayPoint1", "WayPoint2", "Door"], "WayPoint.*", "Dock")
    ['WayPoint1', 'WayPoint2']
    >>> select_tasks(["Dock", "A", "B"], None, "Dock")
    ['A', 'B']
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
        hits = {n for n in names if rx.fullmatch(n)}
        if not hits:
            raise MapError(f"tasks: {pattern!r} matches no node")
        chosen |= hits
    return [n for n in names if n in chosen]
