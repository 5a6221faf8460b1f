"""Time an edge's action adds to its travel: docking, undocking, door passing, row change.

The straight-line time at the robot speed is what ``move_base``-like actions take; the
actions below also spend time standing or creeping (aligning with a charger, waiting for
a door, turning into the next row). ``--action-time ACTION=DURATION`` adds that time to
every edge of the action; ``--action-time typical`` adds the documented ``TYPICAL``
times. Without it no time is added, so a model's values stay the straight-line ones.
Action names are compared without case, ``_`` or ``-`` (``row_change`` = ``RowChange``),
and the short forms ``dock``/``undock``/``door_pass`` name the same families.
"""
from __future__ import annotations

import re

from uvcheck.errors import UsageError

# Seconds per family: a SCITOS docking run (reverse onto the charger, about 30 s), leaving
# the charger (10 s), a door that opens on request (15 s), a turn into the next
# polytunnel row (20 s). Typical values, not measurements of your robot: measure yours.
TYPICAL = {"docking": 30.0, "undocking": 10.0, "door_passing": 15.0, "row_change": 20.0}
_FAMILY = {"docking": "docking", "dock": "docking", "undocking": "undocking",
           "undock": "undocking", "doorpassing": "door_passing", "doorpass": "door_passing",
           "rowchange": "row_change"}
_UNIT = {"s": 1.0, "min": 60.0, "h": 3600.0}
_SPEC = re.compile(r"([^=\s]+)\s*=\s*(\d+(?:\.\d*)?)\s*(s|min|h)?")


def family(action: str | None) -> str | None:
    """The action's family name, or None for plain travel.

    >>> family("doorPassing"), family("undock"), family("move_base")
    ('door_passing', 'undocking', None)
    """
    if not action:
        return None
    return _FAMILY.get(re.sub(r"[_\-\s]", "", str(action)).lower())


def action_times(specs: tuple[str, ...] | list[str] | None) -> dict[str, float]:
    """Seconds per action family (or per exact action name) from ``--action-time`` values.

    >>> action_times(["typical", "docking=45s"])["docking"], action_times(["row_change=1min"])
    (45.0, {'row_change': 60.0})
    """
    times: dict[str, float] = {}
    for spec in specs or ():
        if spec.strip() == "typical":
            times.update(TYPICAL)
            continue
        hit = _SPEC.fullmatch(spec.strip())
        if not hit:
            raise UsageError(f"--action-time {spec!r}: expected ACTION=DURATION such as "
                             "'docking=30s', or 'typical'")
        name, amount, unit = hit.groups()
        times[family(name) or name] = float(amount) * _UNIT[unit or "s"]
    return times


def extra_seconds(action: str | None, times: dict[str, float]) -> float:
    """What ``action`` adds to an edge's travel time (0 for plain travel).

    >>> extra_seconds("docking", TYPICAL), extra_seconds("move_base", TYPICAL)
    (30.0, 0.0)
    """
    if not action or not times:
        return 0.0
    return times.get(family(action) or str(action), times.get(str(action), 0.0))
