"""Write a ``TopoMap`` as ``.uvm`` text: the ``map { ... }`` block, or a whole model.

The map block references, for every task node, a service and a difficulty distribution by
name, so it combines with a domain library (``include "uv_distributions.uvm";``) that declares
them. ``model_text`` adds the header, includes, extra declarations and the planner.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from .model import TopoMap

SECONDS_DECIMALS = 3  # millisecond precision: far below any time step, and it drops
# float noise such as 10.000000000000002 s that would otherwise add a whole step on ceil.
PROB_DECIMALS = 6
BEST = 'property "best" = Rmax=? [ F "end" ];'


def format_number(x: float, decimals: int = 3) -> str:
    """Shortest fixed-point text of ``x`` with at most ``decimals`` decimals.

    >>> format_number(12.5), format_number(3.0), format_number(-0.0001)
    ('12.5', '3', '0')
    """
    text = f"{x:.{decimals}f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def format_seconds(seconds: float) -> str:
    """A duration in seconds, never below 1 ms (a zero duration is an error in the language).

    >>> format_seconds(10.0000000001), format_seconds(0.0)
    ('10 s', '0.001 s')
    """
    return f"{format_number(max(seconds, 10.0 ** -SECONDS_DECIMALS), SECONDS_DECIMALS)} s"


def rounded_probabilities(probs, decimals: int = PROB_DECIMALS) -> np.ndarray:
    """Probabilities rounded to ``decimals`` whose decimal sum is exactly 1.

    The largest entry absorbs the rounding, so the written numbers sum to 1 (the
    language accepts 1e-9) and no outcome with positive mass is dropped to 0.

    >>> rounded_probabilities([1/3, 1/3, 1/3]).tolist()
    [0.333334, 0.333333, 0.333333]
    """
    p = np.asarray(probs, dtype=float)
    scale = 10 ** decimals
    units = np.maximum(np.rint(p / p.sum() * scale), (p > 0).astype(float))
    units[np.argmax(units)] += scale - units.sum()
    return units / scale


def format_distribution(outcomes, probs, decimals: int = PROB_DECIMALS) -> str:
    """A categorical distribution literal ``{a: 0.5, b: 0.5}``; zero-mass outcomes left out.

    >>> format_distribution(["low", "medium", "high"], [0.5, 0.5, 0.0])
    '{low: 0.5, medium: 0.5}'
    """
    pairs = zip(outcomes, rounded_probabilities(probs, decimals))
    return "{" + ", ".join(f"{o}: {format_number(p, decimals)}" for o, p in pairs if p > 0) + "}"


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
    lines = [f"  node {n.name} at ({format_number(n.x)}, {format_number(n.y)});"
             for n in m.nodes.values()]
    if m.start is not None:
        lines.append(f"  start {m.start};")
    lines += [f"  task {v} {tasks.service} difficulty {tasks.reference(v)};" for v in m.tasks]
    lines += [f"  edge {a} {arrow} {b} : {t};" for a, arrow, b, t in _edge_rows(m)]
    return "map {\n" + "\n".join(lines) + "\n}"


def _edge_rows(m: TopoMap):
    """(a, '--' or '->', b, duration text) for every edge, opposite pairs merged."""
    done: set[tuple[str, str]] = set()
    for (a, b), seconds in m.edges.items():
        if (a, b) in done:
            continue
        text = format_seconds(seconds)
        back = m.edges.get((b, a))
        if back is not None and format_seconds(back) == text:
            done.add((b, a))
            yield a, "--", b, text
        else:
            yield a, "->", b, text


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
    head = [f"// {line}" for line in comments]
    head += [f"//   {new} is {old!r} in the source map"
             for new, old in sorted(m.original_names.items())]
    options = [f"time_step = {time_step};"] + ([f"horizon = {horizon};"] if horizon else [])
    parts = ["\n".join(head + [f'model "{model_name}" {{ {" ".join(options)} }}'])]
    if includes:
        parts.append("\n".join(f'include "{path}";' for path in includes))
    if declarations.strip():
        parts.append(declarations.strip())
    parts.append(map_block(m, tasks))
    parts.append(f"planner {{ model = {planner}; }}")
    if properties:
        parts.append("\n".join(properties))
    return "\n\n".join(parts) + "\n"
