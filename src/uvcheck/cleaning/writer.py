"""Write the cleaning domain as ``.uvm``: the library and complete models for a map.

The library declares ``difficulty dirtiness``, ``service cleaning`` with explicit
``duration l -> l'`` blocks and the archetypes as named distributions; a model includes
it and says, per room, which archetype applies (``task room_a01 cleaning difficulty
bimodal;``).
"""
from __future__ import annotations

import numpy as np

from uvcheck import uvm_writer as uvm
from uvcheck.errors import DomainInputError
from uvcheck.maps.library import CLEANING_LIBRARY as LIBRARY_FILE
from uvcheck.maps.library import whole
from uvcheck.maps.map_text import Tasks, model_text
from uvcheck.maps.model import TopoMap
from uvcheck.maps.tour import alpha1_horizon

from .archetypes import ARCHETYPES, DIRTINESS
from .durations import LEVELS, transition_distribution, transitions

TIME_STEP = "10 s"  # cleaning steps last minutes; 10 s keeps corridor hops (~8 s) honest


def duration_block(level: int, target: int) -> str:
    """The ``duration l -> l' { clean: ...; dirty: ...; filthy: ...; }`` block; whole
    minutes are written in minutes.

    >>> print(duration_block(0, 1).splitlines()[1])
        clean:  {3 min: 0.6, 4 min: 0.4};
    """
    rows = []
    for d in DIRTINESS:
        seconds, probs = transition_distribution(level, target, d)
        outcomes = [uvm.duration(s, 3, whole_minutes=True) for s in seconds]
        rows.append((d, uvm.distribution(outcomes, probs)))
    return uvm.duration_block(f"{level} -> {target}", rows)


def library_text() -> str:
    """The cleaning domain library, ``models/cleaning_library.uvm``."""
    levels = [f"  level {name:9} reward {reward};   // level {k}"
              for k, (name, reward) in enumerate(LEVELS, start=1)]
    blocks = [duration_block(l, t) for l, t in transitions()]
    archetypes = [uvm.distribution_decl(name, uvm.distribution(DIRTINESS, p))
                  for name, p in ARCHETYPES.items()]
    return uvm.document(
        uvm.comment(["cleaning_library.uvm: the cleaning domain (docs/cleaning.md).",
                     "Include it from a model; it declares no model, map or planner.",
                     "Written by `uvcheck cleaning library`; edit the Python tables, not "
                     "this file."]),
        uvm.difficulty_decl("dirtiness", DIRTINESS) + "   // ordered: clean is easiest",
        uvm.service_block("cleaning", [
            *levels,
            "  // l -> l+1 is one step (vacuum, mop, sanitise); l -> l' (single service) is the",
            "  // sum of its independent steps, so both service models agree in distribution.",
            *blocks]),
        "\n".join([uvm.comment(["Archetypal dirtiness distributions (supplement Fig. 2), "
                                 "one per room at random."]), *archetypes]))


def expected_vacuum_seconds(archetype: str) -> float:
    """E[duration 0 -> 1] of a room of ``archetype``, marginalised over dirtiness."""
    means = [float(np.dot(*transition_distribution(0, 1, d))) for d in DIRTINESS]
    return float(np.dot(ARCHETYPES[archetype], means))


def cleaning_model(m: TopoMap, assignment: dict[str, str], *, planner: str,
                   include: str | None = LIBRARY_FILE, horizon: str | None = None,
                   time_step: str = TIME_STEP, comments: tuple[str, ...] = (),
                   properties: tuple[str, ...] | None = None) -> str:
    """A complete cleaning model of ``m``, each task room using its assigned archetype;
    with ``include=None`` the library is written whole into it instead of included.

    >>> from uvcheck.cleaning.floors import small_floor
    >>> from uvcheck.cleaning.archetypes import assign_archetypes
    >>> m = small_floor(); a = assign_archetypes(m.tasks, seed=1)
    >>> "task room_1 cleaning difficulty" in cleaning_model(m, a, planner="I-AD-FN")
    True
    """
    missing = [t for t in m.tasks if t not in assignment]
    if missing:
        raise DomainInputError(f"no archetype for {missing}")
    horizon = horizon or alpha1_horizon(
        m, {t: expected_vacuum_seconds(assignment[t]) for t in m.tasks})
    if properties is None:
        properties = ('property "best" = Rmax=? [ F "end" ];',)
        if _keeps_every_level(planner):  # whole-map labels need every level in the state
            properties = ('label "all_vacuumed" = all levels >= 1;',
                          *properties,
                          'property "p_all_vacuumed" = Pmax=? [ F "all_vacuumed" ];')
    return model_text(m, model_name=m.name, time_step=time_step, horizon=horizon,
                      includes=(include,) if include else (),
                      declarations="" if include else whole(LIBRARY_FILE, library_text()),
                      tasks=Tasks("cleaning", assignment),
                      planner=planner, properties=properties, comments=comments)


def _keeps_every_level(planner: str) -> bool:
    """Whether the planning model's state keeps every room's level (its navigation family)."""
    from uvcheck.compiler.spaces import family_of
    from uvcheck.compiler.variants import Variant
    try:
        return family_of(Variant.parse(planner)).keeps_every_level
    except ValueError as err:  # not a planning model's name
        raise DomainInputError(str(err)) from None
