"""Import STRANDS ``topological_navigation`` maps (legacy YAML list, ``tmap2``, ``.tmap``).

Legacy (``strands_navigation``): a YAML list, one entry per node::

    - meta: {map: lg, node: WayPoint1, pointset: lg}
      node:
        name: WayPoint1
        pose: {position: {x: 1.0, y: 2.0, z: 0.0}, orientation: {w: 1, x: 0, y: 0, z: 0}}
        edges:
        - {edge_id: WayPoint1_WayPoint2, node: WayPoint2, action: move_base, top_vel: 0.55}

``tmap2`` (``topological_navigation``, ROS noetic and later): a mapping with ``meta``,
``name``, ``metric_map``, ``pointset`` and ``nodes``, a list of the same ``{meta, node}``
entries whose edges carry ``config`` (a list of ``{namespace, name, value}`` reconfigure
entries) instead of ``top_vel``.

The older tab-indented ``.tmap`` text format is read as well (see ``tmap_text``).

Travel time of an edge = its straight length / speed, where the speed is the robot speed
capped by the edge's own limit when it has one (> 0): legacy ``top_vel``, tmap2
``properties`` ``max_speed``/``top_vel`` or a ``config`` entry named ``max_vel_x``/``top_vel``;
plus the time its action takes when ``action_times`` gives one (see ``actions``).

``robot_type`` keeps only the nodes and edges that robot may use (see ``restrictions``);
``tasks_tag`` selects the task nodes by ``meta.tag`` or node ``properties``; a tmap2
``transformation`` that is not the identity moves the positions into its parent frame.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace
from pathlib import Path

import networkx as nx

from uvcheck.errors import Location, MapError
from uvcheck.reading import SETTINGS_LIMIT, read_text

from . import frames
from .actions import extra_seconds, family
from .model import TopoMap
from .names import uvm_names
from .restrictions import allows, robot_types
from .tasks import ALL_BUT_START, choose_start, select_tasks, tagged
from .tmap_text import is_tmap_text, read_tmap_text
from .yaml_marks import load_marked, place, where

DEFAULT_SPEED = 0.5  # m/s, a typical indoor service robot's cruise speed
_SPEED_KEYS = ("max_vel_x", "top_vel", "max_speed")
NO_GO = re.compile(r"no[_-]?go", re.IGNORECASE)  # names of places the robot must not enter


@dataclass
class RawEdge:
    """An edge as the file gives it: target, own speed limit (m/s), where, action, restriction."""

    target: str
    speed: float | None
    mark: tuple
    action: str | None = None
    restriction: object = None


@dataclass
class RawNode:
    """A node as the file gives it (before renaming and filtering)."""

    name: str
    x: float
    y: float
    edges: list[RawEdge]
    mark: tuple
    tags: tuple[str, ...] = ()
    restriction: object = None
    properties: dict = field(default_factory=dict)
    frame: str | None = None  # tmap2 parent_frame: the frame the pose is given in


@dataclass
class RawMap:
    """What a file holds: its nodes, name, format and frame transformation (or None)."""

    nodes: list[RawNode]
    name: str
    fmt: str
    transformation: dict | None = None


def import_strands(path: str | Path, speed: float = DEFAULT_SPEED,
                   tasks: str | list[str] | None = None,
                   start: str | None = None, *, robot_type: str | None = None,
                   tasks_tag: str | None = None,
                   action_times: dict[str, float] | None = None) -> TopoMap:
    """Read a STRANDS topological map file into a ``TopoMap``.

    ``tasks`` and ``start`` use the node names of the file or the names they are written
    as (see ``select_tasks``): names that are not valid ``.uvm`` names are renamed
    (``original_names`` keeps them).
    The default tasks (all but the start) leave out nodes the robot cannot reach from the
    start and ``no_go`` nodes; ``notes`` names them, and what else the import decided
    (the start it chose, the restrictions and the frame it applied).

    >>> m = import_strands("models/maps/strands_library.yaml", tasks="WayPoint.*")
    >>> m.start, len(m.tasks)
    ('ChargingPoint', 6)
    """
    path = str(path)
    if not speed > 0:
        raise MapError(f"robot speed must be > 0 m/s, got {speed}", Location(path))
    text = read_text(path, expected="a STRANDS map (YAML or .tmap)", limit=SETTINGS_LIMIT)
    try:
        raw = _read(text, path)
        return _build(raw, path, speed, tasks, start, robot_type, tasks_tag, action_times or {})
    except MapError as e:
        raise e.located(path) from None


def _read(text: str, path: str) -> RawMap:
    """The raw nodes (see ``_parse_entry``), name, format and frame of a file."""
    if is_tmap_text(text):
        nodes = [RawNode(name, x, y, [RawEdge(*e) for e in edges], mark)
                 for name, x, y, edges, mark in read_tmap_text(text, path)]
        return RawMap(nodes, Path(path).stem, ".tmap text")
    doc = load_marked(text, path)
    entries, name, fmt = _entries(doc, path)
    transformation = doc.get("transformation") if isinstance(doc, dict) else None
    return RawMap([_parse_entry(e, path) for e in entries], name, fmt,
                  transformation if isinstance(transformation, dict) else None)


def _build(raw: RawMap, path, speed, tasks, start, robot_type, tasks_tag,
           action_times) -> TopoMap:
    _check_unique(raw.nodes, path)
    names = [r.name for r in raw.nodes]
    known = set(names)
    for node in raw.nodes:
        for edge in node.edges:
            if edge.target not in known:
                raise MapError(f"edge from {node.name!r} to unknown node {edge.target!r}",
                               Location(path, *edge.mark))
    m = TopoMap(raw.name, source=f"{Path(path).name} (STRANDS {raw.fmt} format)")
    nodes = _restricted(raw.nodes, robot_type, m.notes)
    names = [r.name for r in nodes]
    rename = uvm_names(names)
    m.original_names = {rename[n]: n for n in names if rename[n] != n}
    positions = _positions(raw, nodes, m.notes)
    for node, (x, y) in zip(nodes, positions):
        m.add_node(rename[node.name], x, y)
    for node in nodes:
        for edge in node.edges:
            if edge.target == node.name:
                continue  # a self-loop moves nowhere; the language needs time to pass
            cruise = speed if edge.speed is None else min(speed, edge.speed)
            seconds = (m.distance(rename[node.name], rename[edge.target]) / cruise
                       + extra_seconds(edge.action, action_times))
            m.add_edge(rename[node.name], rename[edge.target], seconds)
    _note_untimed_actions(nodes, action_times, m.notes)
    first = choose_start(names, start, rename, m.notes)
    m.start = rename[first]
    if tasks_tag is not None:
        if tasks is not None:
            raise MapError("give --tasks or --tasks-tag, not both")
        chosen = tagged(nodes, tasks_tag)
        m.tasks = [rename[n] for n in chosen if n != first]
    else:
        m.tasks = [rename[n] for n in select_tasks(names, tasks, first, rename)]
    if tasks is None or tasks == ALL_BUT_START:
        _leave_out_unservable(m, {rename[n] for n in names if NO_GO.search(n)})
    return m


def _restricted(nodes: list[RawNode], robot_type: str | None, notes: list[str]) -> list[RawNode]:
    """The nodes (with their edges) a robot of ``robot_type`` may use; without a type, all,
    with a note when the map names robot types."""
    named = set().union(*(robot_types(n.restriction) for n in nodes),
                        *(robot_types(e.restriction) for n in nodes for e in n.edges))
    if robot_type is None:
        if named:
            notes.append(f"the map restricts nodes or edges to robot types "
                         f"{', '.join(sorted(named))}; all kept (--robot-type to choose)")
        return nodes
    if named and robot_type.removeprefix("robot_") not in named:
        raise MapError(f"--robot-type {robot_type!r}: the map's robot types are "
                       f"{', '.join(sorted(named))}")
    names = {n.name for n in nodes if allows(n.restriction, robot_type)}
    kept = [replace(n, edges=[e for e in n.edges if e.target in names
                              and allows(e.restriction, robot_type)])
            for n in nodes if n.name in names]
    dropped_nodes = len(nodes) - len(kept)
    dropped_edges = sum(len(n.edges) for n in nodes) - sum(len(n.edges) for n in kept)
    notes.append(f"robot type {robot_type.removeprefix('robot_')}: left out {dropped_nodes} "
                 f"node(s) and {dropped_edges} edge(s) its restrictions bar")
    return kept


def _positions(raw: RawMap, nodes: list[RawNode], notes: list[str]) -> list[tuple[float, float]]:
    """Node positions in the map's parent frame (AMCL's ``map``).

    A tmap2 node's pose is given in its ``parent_frame``; the map's ``transformation``
    places its ``child`` frame (``topo_map``) in its ``parent`` frame (``map``). So nodes in
    the child frame are moved by it, nodes in the parent frame (what the map manager writes)
    or in none stay; a transformation that is not the identity is always noted, and so are
    nodes in any other frame (kept as written).
    """
    xy = [(n.x, n.y) for n in nodes]
    t = raw.transformation
    frames_given = {n.frame for n in nodes if n.frame}
    if frames.zero_rotation(t):
        notes.append("the map's transformation has the zero quaternion as its rotation (w, x, "
                     "y, z all 0), which is no rotation; taken as the identity rotation")
    if t is None or frames.is_identity(t):
        if len(frames_given) > 1:
            notes.append(f"nodes are given in frames {', '.join(sorted(frames_given))}; "
                         "positions kept as written")
        return xy
    parent, child = str(t.get("parent", "map")), str(t.get("child", "topo_map"))
    yaw, dx, dy, flat = frames.yaw_and_offset(t)
    moving = [i for i, n in enumerate(nodes) if n.frame == child]
    other = sorted(frames_given - {parent, child})
    if other:
        notes.append(f"nodes in frame(s) {', '.join(other)}, neither {parent!r} nor {child!r}: "
                     "positions kept as written")
    if not moving:
        notes.append(f"the map's transformation ({child!r} in {parent!r}) is not the identity; "
                     f"no node is given in {child!r}, so positions are kept as written")
        return xy
    if not flat:
        notes.append(f"the map's transformation ({child!r} in {parent!r}) tilts out of the "
                     f"floor plane; the {len(moving)} node(s) in {child!r} are kept as written")
        return xy
    moved = frames.to_parent(t, [xy[i] for i in moving])
    for i, (a, b) in zip(moving, moved):
        xy[i] = (float(a), float(b))
    notes.append(f"positions of {len(moving)} node(s) moved from frame {child!r} into "
                 f"{parent!r} by the map's transformation (yaw {math.degrees(yaw):g} deg, "
                 f"offset {dx:g}, {dy:g} m)")
    return xy


def _note_untimed_actions(nodes: list[RawNode], action_times: dict, notes: list[str]) -> None:
    untimed = sorted({str(e.action) for n in nodes for e in n.edges
                      if family(e.action) and not extra_seconds(e.action, action_times)})
    if untimed:
        notes.append(f"edges with actions {', '.join(untimed)} are timed as straight-line "
                     "travel (--action-time ACTION=DURATION, or typical, adds their time)")


def _leave_out_unservable(m: TopoMap, no_go: set[str]) -> None:
    """Drop from the default tasks the nodes the robot cannot reach from the start (an
    isolated node, a second dock that only undocks) and ``no_go`` nodes, noting them."""
    reach = nx.descendants(m.graph(), m.start) | {m.start}
    unreachable = [t for t in m.tasks if t not in reach]
    barred = [t for t in m.tasks if t in no_go and t in reach]
    m.tasks = [t for t in m.tasks if t in reach and t not in no_go]
    if unreachable:
        m.notes.append(f"left out of the tasks, unreachable from {m.start}: "
                       f"{', '.join(unreachable)}")
    if barred:
        m.notes.append(f"left out of the tasks, no_go nodes: {', '.join(barred)}")


def _entries(doc, path):
    """The node entries, the map name and the format name of a loaded document."""
    if isinstance(doc, list):
        meta = doc[0].get("meta") if doc and isinstance(doc[0], dict) else None
        meta = meta if isinstance(meta, dict) else {}  # `meta:` alone is None
        name = str(meta.get("pointset") or meta.get("map") or Path(path).stem)
        return doc, name, "legacy"
    if isinstance(doc, dict) and "nodes" in doc:
        if not isinstance(doc["nodes"], list):
            raise MapError("'nodes' must be a list of node entries", place(path, doc["nodes"]))
        return doc["nodes"], str(doc.get("name") or doc.get("pointset") or Path(path).stem), "tmap2"
    raise MapError("not a STRANDS topological map: expected a list of node entries "
                   "(legacy format) or a mapping with 'nodes' (tmap2)", place(path, doc))


def _parse_entry(entry, path) -> RawNode:
    """The ``RawNode`` of one ``{meta, node}`` entry."""
    node = _field(entry, "node", dict, path, "node entry")
    name = str(_field(node, "name", (str, int), path, "node"))
    position = _field(_field(node, "pose", dict, path, f"node {name!r}"), "position", dict,
                      path, f"pose of {name!r}")
    x, y = (_number(position, k, path, f"position of {name!r}") for k in ("x", "y"))
    edges = node.get("edges") or []
    if not isinstance(edges, list):
        raise MapError(f"edges of {name!r} must be a list", place(path, node))
    meta = entry.get("meta") if isinstance(entry.get("meta"), dict) else {}
    tags = meta.get("tag") or []
    props = node.get("properties") if isinstance(node.get("properties"), dict) else {}
    frame = node.get("parent_frame")
    return RawNode(name, x, y, [_parse_edge(e, name, path) for e in edges], where(entry),
                   tuple(str(t) for t in (tags if isinstance(tags, list) else [tags])),
                   _restriction(node), props, str(frame) if frame else None)


def _parse_edge(edge, source, path) -> RawEdge:
    target = str(_field(edge, "node", (str, int), path, f"an edge of {source!r}"))
    action = edge.get("action")
    return RawEdge(target, _edge_speed(edge), where(edge),
                   None if action is None else str(action), _restriction(edge))


def _restriction(obj):
    """tmap2 ``restrictions_planning`` or legacy ``restrictions`` (an expression or a
    mapping with ``robot_type``), or None."""
    value = obj.get("restrictions_planning", obj.get("restrictions"))
    if isinstance(value, bool):  # an unquoted True / False
        return str(value)
    return value if isinstance(value, (str, dict)) else None


def _edge_speed(edge) -> float | None:
    """The edge's own speed limit in m/s (the lowest it gives), or None if it has none.

    The limit is ``top_vel`` (legacy), tmap2 ``properties`` ``max_speed``/``top_vel``, or
    a ``config`` entry named ``max_vel_x``/``top_vel``: a list of reconfigure entries
    ``{namespace, name, value}``, or (early tmap2) a mapping of names to values.

    >>> _edge_speed({"config": {"top_vel": 0.55, "max_vel_x": 0.4}})
    0.4
    """
    candidates = [edge.get("top_vel")]
    props = edge.get("properties")
    if isinstance(props, dict):
        candidates += [props.get(k) for k in _SPEED_KEYS]
    config = edge.get("config") or []
    if isinstance(config, dict):
        candidates += [config.get(k) for k in _SPEED_KEYS]
    else:
        candidates += [entry.get("value") for entry in config
                       if isinstance(entry, dict) and entry.get("name") in _SPEED_KEYS]
    limits = [float(v) for v in candidates if _is_number(v) and v > 0]
    return min(limits) if limits else None


def _field(obj, key, kind, path, what):
    if not isinstance(obj, dict):
        raise MapError(f"{what}: expected a mapping", place(path, obj))
    if key not in obj or obj[key] is None:
        raise MapError(f"{what}: missing field '{key}'", place(path, obj))
    value = obj[key]
    if not isinstance(value, kind) or isinstance(value, bool):
        raise MapError(f"{what}: field '{key}' has the wrong type", place(path, obj))
    return value


def _number(obj, key, path, what) -> float:
    value = _field(obj, key, (int, float), path, what)
    if not _is_number(value):
        raise MapError(f"{what}: field '{key}' is not a finite number", place(path, obj))
    return float(value)


def _is_number(value) -> bool:
    """A finite int or float (a 400-digit integer is not: no float holds it)."""
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        return False
    try:
        return math.isfinite(float(value))
    except OverflowError:
        return False


def _check_unique(nodes: list[RawNode], path) -> None:
    seen: set[str] = set()
    for node in nodes:
        if node.name in seen:
            raise MapError(f"duplicate node name {node.name!r}", Location(path, *node.mark))
        seen.add(node.name)
