"""The complete `.uvm` model: the generated library on the map of ``--map``.

The map is read with the project's checker (``uvcheck.api.load``); its nodes, start, edges,
time step, default horizon and planning model are written back, and each sampled location
becomes a ``task <node> uv difficulty difficulty_<node>;``. Every number is written so that
it reads back as the same float (``repr``; whole numbers without a fraction).
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterable, Sequence

STANDARD_LABELS = ('label "all_treated" = all levels >= D90;',)
STANDARD_PROPERTIES = ('property "max_reward" = R{"reward"}max=? [ F "end" ];',
                       'property "p_all_treated" = Pmax=? [ F "all_treated" ];')


def read_map(path: str | Path):
    """The checked ``Mission`` of a map file; a ValueError (one line) if it does not load.

    >>> read_map("models/uv_tiny.uvm").time_step  # doctest: +SKIP
    5.0
    """
    from uvcheck.api import load
    from uvcheck.compiler.errors import ModelError

    try:
        return load(path)
    except ModelError as error:
        raise ValueError(f"cannot read the map: {' '.join(str(error).split())}") from None


def number(value: float) -> str:
    """A float as text that parses back to exactly the same float.

    >>> number(20.0), number(-6.0), number(0.8), number(1 / 3), number(1e-05)
    ('20', '-6', '0.8', '0.3333333333333333', '1e-05')
    """
    value = float(value)
    if value.is_integer() and abs(value) < 2 ** 53:
        return str(int(value))
    return repr(value)


def travel_text(travel) -> str:
    """A travel-time distribution (``seconds``, ``probs``) in the language's syntax.

    >>> from types import SimpleNamespace as T
    >>> travel_text(T(seconds=(20.0,), probs=(1.0,)))
    '20 s'
    >>> travel_text(T(seconds=(20.0, 30.0), probs=(0.8, 0.2)))
    '{20 s: 0.8, 30 s: 0.2}'
    """
    if len(travel.seconds) == 1 and travel.probs[0] == 1.0:
        return f"{number(travel.seconds[0])} s"
    return "{" + ", ".join(f"{number(s)} s: {number(p)}"
                           for s, p in zip(travel.seconds, travel.probs)) + "}"


def edge_lines(names: Sequence[str], edges: Iterable) -> list[str]:
    """``edge`` lines: a pair of opposite directed edges with equal travel becomes one ``--``.

    >>> from types import SimpleNamespace as E
    >>> t, u = E(seconds=(20.0,), probs=(1.0,)), E(seconds=(25.0,), probs=(1.0,))
    >>> edge_lines(["a", "b"], [E(source=0, target=1, travel=t), E(source=1, target=0, travel=t),
    ...                         E(source=0, target=1, travel=u)])
    ['edge a -- b : 20 s;', 'edge a -> b : 25 s;']
    """
    edges = list(edges)
    used = [False] * len(edges)
    lines = []
    for i, edge in enumerate(edges):
        if used[i]:
            continue
        used[i] = True
        kind = "->"
        for j in range(i + 1, len(edges)):
            other = edges[j]
            if (not used[j] and edge.source != edge.target and other.source == edge.target
                    and other.target == edge.source and _same_travel(other.travel, edge.travel)):
                used[j] = True
                kind = "--"
                break
        lines.append(f"edge {names[edge.source]} {kind} {names[edge.target]} : "
                     f"{travel_text(edge.travel)};")
    return lines


def _same_travel(a, b) -> bool:
    return tuple(a.seconds) == tuple(b.seconds) and tuple(a.probs) == tuple(b.probs)


def model_text(mission, name: str, header: str, library: str, locations: Iterable[str],
               service: str = "uv") -> str:
    """The whole model: header comment, ``model`` block, ``library`` text (the difficulty,
    service and distribution declarations), the map with one task per location, the
    planner, the standard labels and properties."""
    names = [node.name for node in mission.nodes]
    settings = [f"time_step = {number(mission.time_step)} s;"]
    if mission.default_horizon is not None:
        settings.append(f"horizon = {number(mission.default_horizon)} s;")
    nodes = [f"  node {node.name} at ({number(node.xy[0])}, {number(node.xy[1])});"
             if node.xy is not None else f"  node {node.name};" for node in mission.nodes]
    tasks = [f"  task {loc} {service} difficulty difficulty_{loc};" for loc in locations]
    start = names[mission.start]
    body = [
        header,
        f'model "{name}" {{ {" ".join(settings)} }}\n',
        library,
        "map {",
        *nodes,
        f"  start {start};",
        "",
        *tasks,
        "",
        *(f"  {line}" for line in edge_lines(names, mission.edges)),
        "}\n",
        f"planner {{ model = {mission.variant}; }}\n",
        *STANDARD_LABELS,
        f'label "home" = at {start};\n',
        *STANDARD_PROPERTIES,
    ]
    return "\n".join(body) + "\n"
