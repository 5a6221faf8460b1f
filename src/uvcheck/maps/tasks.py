"""Choose the start node and the task nodes of an imported map."""
from __future__ import annotations

import re

from uvcheck.errors import MapError

ALL_BUT_START = "all-but-start"
# Dock names, most specific first: the STRANDS charging point, then docks and chargers.
DOCKS = (re.compile(r"ChargingPoint.*"), re.compile(r"(?i)(dock|charg(er|ing)).*"))


def choose_start(names: list[str], start: str | None = None,
                 written: dict[str, str] | None = None,
                 notes: list[str] | None = None) -> str:
    """The given start, else the first dock: a ``ChargingPoint*`` node (the STRANDS dock),
    else a ``dock*``/``charger*``/``charging*`` node (``dock_0``), else the first node; the
    choice is added to ``notes``.

    ``start`` may be a name of the map or the name it is written as (``written``: map name
    -> ``.uvm`` name, e.g. ``dock-0`` -> ``dock_0``).

    >>> choose_start(["WayPoint1", "ChargingPoint"]), choose_start(["r0", "dock_1", "dock_0"])
    ('ChargingPoint', 'dock_1')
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
    if not names:
        raise MapError("the map has no nodes")
    for pattern in DOCKS:
        docks = [n for n in names if pattern.fullmatch(n)]
        if docks:
            _note(notes, f"start {docks[0]}: the first dock (--start to choose another)")
            return docks[0]
    _note(notes, f"start {names[0]}: the first node, no ChargingPoint*, dock* or charger* "
                 "node (--start to choose another)")
    return names[0]


def _note(notes: list[str] | None, text: str) -> None:
    if notes is not None:
        notes.append(text)


def tagged(nodes, tag: str) -> list[str]:
    """Names of the nodes tagged ``tag``: in ``meta.tag``, or a node ``properties`` entry
    ``tag``/``tags`` naming it, or a true ``properties`` flag of that name.

    >>> from types import SimpleNamespace as N
    >>> tagged([N(name="a", tags=("row_1",), properties={}),
    ...         N(name="b", tags=(), properties={"tags": ["row_1"]}),
    ...         N(name="c", tags=(), properties={"row_1": False})], "row_1")
    ['a', 'b']
    """
    def has(node) -> bool:
        props = node.properties
        listed = props.get("tags", props.get("tag", []))
        listed = listed if isinstance(listed, list) else [listed]
        return tag in node.tags or tag in map(str, listed) or props.get(tag) is True

    hits = [n.name for n in nodes if has(n)]
    if not hits:
        raise MapError(f"--tasks-tag {tag!r}: no node has this tag (meta.tag or properties)")
    return hits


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
        except (re.error, RecursionError, OverflowError) as e:
            raise MapError(f"tasks: bad pattern {pattern!r:.80}: {e}") from None
        if _backtracks(pattern):
            raise MapError(f"tasks: pattern {pattern!r:.80} repeats a part that itself "
                           "repeats or has alternatives (such as '(a+)+'): matching it can "
                           "take exponential time; write it without the nested repetition")
        hits = {n for n in names if rx.fullmatch(n) or rx.fullmatch((written or {}).get(n, n))}
        if not hits:
            raise MapError(f"tasks: {pattern!r} matches no node")
        chosen |= hits
    return [n for n in names if n in chosen]


def _backtracks(pattern: str) -> bool:
    """Whether the pattern repeats (without bound, or 4 times or more) a part that can
    itself match in several ways (a variable repetition or an alternation inside): the shape
    whose backtracking takes exponential time on a name that almost matches ('(a+)+$' on
    'aaaa...b', '(a?){30}a{30}'). Python's re has no time limit, so such a pattern is
    refused before it is matched.

    >>> _backtracks("WayPoint.*"), _backtracks("(WayPoint|Station)[0-9]+"), _backtracks("(a+)+")
    (False, False, True)
    >>> _backtracks("(x|xy)*z"), _backtracks("(ab){2}"), _backtracks("(a?){30}a{30}")
    (True, False, True)
    """
    from re import _constants as c
    from re import _parser as parser
    repeats = (c.MAX_REPEAT, c.MIN_REPEAT, getattr(c, "POSSESSIVE_REPEAT", None))

    def ambiguous(items) -> bool:
        for op, arg in items:
            if op in repeats and arg[0] != arg[1] or op is c.BRANCH:
                return True
            if _children(op, arg, c) and any(ambiguous(child) for child in _children(op, arg, c)):
                return True
        return False

    def nested(items) -> bool:
        for op, arg in items:
            many = arg[1] is c.MAXREPEAT or arg[1] >= 4 if op in repeats else False
            if many and ambiguous(arg[2]):
                return True
            if any(nested(child) for child in _children(op, arg, c)):
                return True
        return False

    return nested(parser.parse(pattern))


def _children(op, arg, c) -> list:
    """The sub-patterns of one parsed item (a group, a repetition, an alternation)."""
    if op in (c.MAX_REPEAT, c.MIN_REPEAT) or op == getattr(c, "POSSESSIVE_REPEAT", None):
        return [arg[2]]
    if op is c.SUBPATTERN:
        return [arg[3]]
    if op is c.BRANCH:
        return list(arg[1])
    if op in (c.ASSERT, c.ASSERT_NOT):
        return [arg[1]]
    if op is getattr(c, "ATOMIC_GROUP", None):
        return [arg]
    return []
