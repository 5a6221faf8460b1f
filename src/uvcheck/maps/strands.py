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
``properties`` ``max_speed``/``top_vel`` or a ``config`` entry named ``max_vel_x``/``top_vel``.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import networkx as nx

from uvcheck.errors import FileAccessError, Location, MapError

from .model import TopoMap
from .names import uvm_names
from .tasks import ALL_BUT_START, choose_start, select_tasks
from .tmap_text import is_tmap_text, read_tmap_text
from .yaml_marks import load_marked, place, where

DEFAULT_SPEED = 0.5  # m/s, a typical indoor service robot's cruise speed
_SPEED_KEYS = ("max_vel_x", "top_vel", "max_speed")
NO_GO = re.compile(r"no[_-]?go", re.IGNORECASE)  # names of places the robot must not enter


def import_strands(path: str | Path, speed: float = DEFAULT_SPEED,
                   tasks: str | list[str] | None = None,
                   start: str | None = None) -> TopoMap:
    """Read a STRANDS topological map file into a ``TopoMap``.

    ``tasks`` and ``start`` use the node names of the file or the names they are written
    as (see ``select_tasks``): names that are not valid ``.uvm`` names are renamed
    (``original_names`` keeps them).
    The default tasks (all but the start) leave out nodes the robot cannot reach from the
    start and ``no_go`` nodes; ``notes`` names them.

    >>> m = import_strands("models/maps/strands_library.yaml", tasks="WayPoint.*")
    >>> m.start, len(m.tasks)
    ('ChargingPoint', 6)
    """
    path = str(path)
    if not speed > 0:
        raise MapError(f"robot speed must be > 0 m/s, got {speed}", Location(path))
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise FileAccessError(f"cannot read: {e}", Location(path)) from None
    try:
        return _build(*_read(text, path), path, speed, tasks, start)
    except MapError as e:
        raise e.located(path) from None


def _read(text: str, path: str) -> tuple[list, str, str]:
    """The raw nodes (see ``_parse_entry``), the map name and the format name of a file."""
    if is_tmap_text(text):
        return read_tmap_text(text, path), Path(path).stem, ".tmap text"
    entries, name, fmt = _entries(load_marked(text, path), path)
    return [_parse_entry(e, path) for e in entries], name, fmt


def _build(raw, name, fmt, path, speed, tasks, start) -> TopoMap:
    names = [r[0] for r in raw]
    _check_unique(raw, path)
    rename = uvm_names(names)
    m = TopoMap(name, source=f"{Path(path).name} (STRANDS {fmt} format)")
    m.original_names = {rename[n]: n for n in names if rename[n] != n}
    for node_name, x, y, _, _ in raw:
        m.add_node(rename[node_name], x, y)
    for node_name, _, _, edges, _ in raw:
        for target, edge_speed, mark in edges:
            if target not in rename:
                raise MapError(f"edge from {node_name!r} to unknown node {target!r}",
                               Location(path, *mark))
            if target == node_name:
                continue  # a self-loop moves nowhere; the language needs time to pass
            cruise = speed if edge_speed is None else min(speed, edge_speed)
            seconds = m.distance(rename[node_name], rename[target]) / cruise
            m.add_edge(rename[node_name], rename[target], seconds)
    first = choose_start(names, start, rename)
    m.start = rename[first]
    m.tasks = [rename[n] for n in select_tasks(names, tasks, first, rename)]
    if tasks is None or tasks == ALL_BUT_START:
        _leave_out_unservable(m, {rename[n] for n in names if NO_GO.search(n)})
    return m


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
        meta = doc[0].get("meta", {}) if doc and isinstance(doc[0], dict) else {}
        name = str(meta.get("pointset") or meta.get("map") or Path(path).stem)
        return doc, name, "legacy"
    if isinstance(doc, dict) and "nodes" in doc:
        if not isinstance(doc["nodes"], list):
            raise MapError("'nodes' must be a list of node entries", place(path, doc["nodes"]))
        return doc["nodes"], str(doc.get("name") or doc.get("pointset") or Path(path).stem), "tmap2"
    raise MapError("not a STRANDS topological map: expected a list of node entries "
                   "(legacy format) or a mapping with 'nodes' (tmap2)", place(path, doc))


def _parse_entry(entry, path):
    """(name, x, y, [(target, speed or None, mark)], mark) of one ``{meta, node}`` entry."""
    node = _field(entry, "node", dict, path, "node entry")
    name = str(_field(node, "name", (str, int), path, "node"))
    position = _field(_field(node, "pose", dict, path, f"node {name!r}"), "position", dict,
                      path, f"pose of {name!r}")
    x, y = (_number(position, k, path, f"position of {name!r}") for k in ("x", "y"))
    edges = node.get("edges") or []
    if not isinstance(edges, list):
        raise MapError(f"edges of {name!r} must be a list", place(path, node))
    return name, x, y, [_parse_edge(e, name, path) for e in edges], where(entry)


def _parse_edge(edge, source, path):
    target = str(_field(edge, "node", (str, int), path, f"an edge of {source!r}"))
    return target, _edge_speed(edge), where(edge)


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
    if not math.isfinite(value):
        raise MapError(f"{what}: field '{key}' is not a finite number", place(path, obj))
    return float(value)


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _check_unique(raw, path) -> None:
    seen: set[str] = set()
    for name, *_, mark in raw:
        if name in seen:
            raise MapError(f"duplicate node name {name!r}", Location(path, *mark))
        seen.add(name)
