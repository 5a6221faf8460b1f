r"""Read the tab-indented STRANDS ``.tmap`` text format (``topological_utils``).

The format ``tmap_from_waypoints.py`` writes and ``insert_map.py`` loads: one block per
node, each section keyword on its own line and its values on the lines below, indented
by tabs (``\t``)::

    node:
    \tChargingPoint
    \twaypoint:
    \t\t-2.3003,0.120533,-4.88295e-05,0,0,-0.0530802,0.99859
    \tedges:
    \t\tWayPoint1, move_base
    \tvertices:
    \t\t1.380000,0.574000

The waypoint is ``x,y,z`` and an orientation quaternion; an edge is ``target, action``
(no speed limit: the robot speed applies; the action may add time, see ``actions``); the
vertices (the influence zone) are ignored.
"""
from __future__ import annotations

import math

from uvcheck.errors import Location, MapError

_SECTIONS = ("node:", "waypoint:", "edges:", "vertices:")


def is_tmap_text(text: str) -> bool:
    """Whether ``text`` is in the ``.tmap`` text format: it opens with a ``node:`` line.

    >>> is_tmap_text("node:\\n\\tA\\n"), is_tmap_text("- meta: {node: A}\\n")
    (True, False)
    """
    first = next((line.strip() for line in text.splitlines() if line.strip()), "")
    return first == "node:"


def read_tmap_text(text: str, path: str) -> list[tuple]:
    """(name, x, y, [(target, None, mark, action)], mark) per node, as the YAML formats
    give them (an edge's speed limit is None: the format has none).

    >>> read_tmap_text("node:\\n\\tA\\n\\twaypoint:\\n\\t\\t1,2,0,0,0,0,1\\n"
    ...                "\\tedges:\\n\\t\\tB, move_base\\n", "m.tmap")
    [('A', 1.0, 2.0, [('B', None, (6, 3), 'move_base')], (1, 1))]
    """
    nodes: list[list] = []
    section = None
    for number, line in enumerate(text.splitlines(), start=1):
        value = line.strip()
        if not value:
            continue
        column = len(line) - len(line.lstrip()) + 1
        if value in _SECTIONS:
            section = value
            if value == "node:":
                nodes.append([None, None, None, [], (number, column)])
            elif not nodes:
                raise MapError(f"'{value}' before the first 'node:'",
                               Location(path, number, column))
            continue
        if section is None:
            raise MapError("not a .tmap file: expected 'node:'", Location(path, number, column))
        node = nodes[-1]
        where = Location(path, number, column)
        if section == "node:":
            if node[0] is not None:
                raise MapError(f"node {node[0]!r}: a second name {value!r}", where)
            node[0] = value
        elif section == "waypoint:":
            node[1], node[2] = _position(value, node[0], where)
        elif section == "edges:":
            target, _, action = (part.strip() for part in value.partition(","))
            if not target:
                raise MapError(f"node {node[0]!r}: an edge without a target", where)
            node[3].append((target, None, (number, column), action or None))
    return [_complete(node, path) for node in nodes]


def _position(value: str, name, where: Location) -> tuple[float, float]:
    try:
        x, y = (float(part) for part in value.split(",")[:2])
    except ValueError:
        raise MapError(f"waypoint of {name!r}: expected 'x,y,z,qx,qy,qz,qw', got {value!r}",
                       where) from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise MapError(f"waypoint of {name!r}: not a finite position", where)
    return x, y


def _complete(node: list, path: str) -> tuple:
    name, x, y, edges, mark = node
    if name is None:
        raise MapError("a node without a name", Location(path, *mark))
    if x is None:
        raise MapError(f"node {name!r}: missing 'waypoint:'", Location(path, *mark))
    return name, x, y, edges, mark
