"""A ``TopoMap`` as ``.uvm`` text: the ``map { ... }`` block, or a whole model around it.

The map block references, for every task node, a service and a difficulty distribution by
name, so it combines with a domain library (``include "uv_distributions.uvm";``) that declares
them. ``model_text`` adds the header, includes, extra declarations and the planner. The
spelling of every piece is ``uvcheck.uvm_writer``'s.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from uvcheck import uvm_writer as uvm

from .model import TopoMap

SECONDS_DECIMALS = 3  # millisecond precision: far below any time step, and it drops
# float noise such as 10.000000000000002 s that would otherwise add a whole step on ceil.
COORDINATE_DECIMALS = 3  # millimetres
BEST = 'property "best" = Rmax=? [ F "end" ];'


def format_seconds(seconds: float) -> str:
    """A travel time in seconds, never below 1 ms (a zero duration is an error in the language).

    >>> format_seconds(10.0000000001), format_seconds(0.0)
    ('10 s', '0.001 s')
    """
    return uvm.duration(max(seconds, 10.0 ** -SECONDS_DECIMALS), SECONDS_DECIMALS)


@dataclass
class Tasks:
    """How the map's task nodes are served: one service, a difficulty reference per node.

    ``difficulty`` maps a task node to a distribution name or literal; by default a task
    ``v`` refers to ``difficulty_v``, the naming of the generated domain libraries.
    """

    service: str = "uv"
    difficulty: Mapping[str, str] = field(default_factory=dict)

    def reference(self, node: str) -> str:
        return self.difficulty.get(node, f"difficulty_{node}")


def map_block(m: TopoMap, tasks: Tasks | None = None) -> str:
    """The ``map { ... }`` block: nodes with coordinates, start, tasks and edges.

    Two opposite edges with equal (written) times become one ``--`` edge.

    >>> m = TopoMap("m"); m.add_node("base", 0, 0); m.add_node("s1", 3, 4)
    >>> m.add_edge("base", "s1", 10.0, both_ways=True); m.start = "base"; m.tasks = ["s1"]
    >>> print(map_block(m))
    map {
      node base at (0, 0);
      node s1 at (3, 4);
      start base;
      task s1 uv difficulty difficulty_s1;
      edge base -- s1 : 10 s;
    }
    """
    tasks = tasks or Tasks()
    return uvm.map_block(
        ((n.name, (n.x, n.y)) for n in m.nodes.values()), m.start,
        ((v, tasks.service, tasks.reference(v)) for v in m.tasks),
        ((a, b, format_seconds(seconds)) for (a, b), seconds in m.edges.items()),
        decimals=COORDINATE_DECIMALS)


def header(m: TopoMap, comments: tuple[str, ...]) -> str:
    """The file's opening comment, naming the nodes renamed from the source map."""
    return uvm.comment([*comments, *(f"  {new} is {old!r} in the source map"
                                     for new, old in sorted(m.original_names.items()))])


def model_text(m: TopoMap, *, model_name: str, time_step: str = "5 s",
               horizon: str | None = None, includes: tuple[str, ...] = (),
               declarations: str = "", tasks: Tasks | None = None,
               planner: str = "I-ST-TSP", properties: tuple[str, ...] = (BEST,),
               comments: tuple[str, ...] = ()) -> str:
    """A complete model: header, includes, declarations, map, planner and properties.

    >>> m = TopoMap("m"); m.add_node("base", 0, 0); m.start = "base"
    >>> print(model_text(m, model_name="m", includes=("uv_distributions.uvm",)).splitlines()[2])
    include "uv_distributions.uvm";
    """
    head = "\n".join(filter(None, [header(m, comments),
                                   uvm.model_line(model_name, time_step, horizon)]))
    return uvm.document(head, "\n".join(map(uvm.include_line, includes)),
                        declarations.strip(), map_block(m, tasks), uvm.planner_line(planner),
                        "\n".join(properties))


def map_text(m: TopoMap, include: str | None, comments: tuple[str, ...]) -> str:
    """The map block alone under its comments, and the include line (then a blank line) if any."""
    head = uvm.comment(comments)
    if not include:
        return uvm.document("\n".join([head, map_block(m, Tasks())]))
    return uvm.document(f"{head}\n{uvm.include_line(include)}", map_block(m, Tasks()))
