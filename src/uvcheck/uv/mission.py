"""The complete `.uvm` model: the generated library on the map of ``--map``.

The map is read with the compiler (parser and checker); its nodes, start, edges, time step,
default horizon and planning model are written back, and each sampled location becomes a
``task <node> uv difficulty difficulty_<node>;``. Every number is written so that it reads
back as the same float (``uvcheck.uvm_writer.number``).
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from uvcheck import uvm_writer as uvm
from uvcheck.errors import DomainInputError, ModelError

STANDARD_LABELS = ('label "all_treated" = all levels >= D90;',)
STANDARD_PROPERTIES = ('property "max_reward" = R{"reward"}max=? [ F "end" ];',
                       'property "p_all_treated" = Pmax=? [ F "all_treated" ];')


def read_map(path: str | Path):
    """The checked ``Mission`` of a map file; a DomainInputError (one line) if it does not load.

    >>> read_map("models/uv_tiny.uvm").time_step
    5.0
    """
    from uvcheck.compiler.checker import check_program
    from uvcheck.compiler.parser import parse_file

    try:
        return check_program(parse_file(path), str(path))
    except ModelError as error:
        raise DomainInputError(f"cannot read the map: {' '.join(str(error).split())}") from None


def travel_text(travel) -> str:
    """A travel-time distribution (``seconds``, ``probs``) in the language's syntax.

    >>> from types import SimpleNamespace as T
    >>> travel_text(T(seconds=(20.0,), probs=(1.0,)))
    '20 s'
    >>> travel_text(T(seconds=(20.0, 30.0), probs=(0.8, 0.2)))
    '{20 s: 0.8, 30 s: 0.2}'
    """
    if len(travel.seconds) == 1 and travel.probs[0] == 1.0:
        return uvm.duration(travel.seconds[0])
    return uvm.literal((uvm.duration(s), uvm.number(p))
                       for s, p in zip(travel.seconds, travel.probs))


def model_text(mission, name: str, header: str, library: str, locations: Iterable[str],
               service: str = "uv") -> str:
    """The whole model: header comment, ``model`` block, ``library`` text (the difficulty,
    service and distribution declarations), the map with one task per location, the
    planner, the standard labels and properties."""
    names = [node.name for node in mission.nodes]
    horizon = mission.default_horizon
    start = names[mission.start]
    block = uvm.map_block(
        ((node.name, node.xy) for node in mission.nodes), start,
        ((loc, service, f"difficulty_{loc}") for loc in locations),
        ((names[e.source], names[e.target], travel_text(e.travel)) for e in mission.edges),
        spaced=True)
    return uvm.document(
        header,
        uvm.model_line(name, uvm.duration(mission.time_step),
                       None if horizon is None else uvm.duration(horizon)),
        library, block, uvm.planner_line(mission.variant),
        "\n".join(STANDARD_LABELS),
        "\n".join(STANDARD_PROPERTIES))
