"""Mission + variant + horizon → TimedMDP, and properties → engine queries."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from uvcheck.engine.query import Query
from uvcheck.engine.timed import TimedMDP

from . import model as m
from .errors import ModelError
from .free_navigation import build_free_navigation
from .labels import target_of
from .memory import default_budget, guard

if TYPE_CHECKING:  # the tour needs networkx: imported only when a TSP model is built
    from .tour import Tour
from .variants import DifficultyMode, NavigationMode, ServiceMode, Variant

MAX_HORIZON_STEPS = 10**6  # each step of the count and of every solve costs 20-70 µs
SUPPORTED = {f"{service}-{difficulty}-{navigation}" for service in "IS"
             for difficulty in ("AD", "ST", "ND") for navigation in ("FN", "TSP")
             if not (service == "S" and difficulty == "AD")}  # S-AD is S-ST (normalise)


@dataclass(frozen=True, eq=False)
class CompiledModel:
    """A mission compiled for one variant and horizon."""

    mission: m.Mission
    variant: Variant
    horizon_steps: int
    mdp: TimedMDP
    notes: tuple[str, ...] = ()
    tour: "Tour | None" = None  # the fixed tour of a TSP variant
    # location k -> its level per configuration, or None where the state does not keep it
    location_levels: Callable | None = None
    layout: str = "dense"  # how the configurations are numbered: "dense" or "reachable"

    def query(self, prop: m.Property) -> Query:
        """The engine query of `prop`; ModelError if this variant's state cannot answer it."""
        target = target_of(prop.target, self.mdp.factors, self.mission.time_step,
                           self.location_levels)
        reward = self.mdp.rewards[prop.reward] if prop.kind == "R" else None
        return Query(prop.kind, prop.direction, target, reward)


def normalise(variant: Variant) -> tuple[Variant, tuple[str, ...]]:
    """S-AD is S-ST: with one service action per visit there is no step after which the
    difficulty could be re-drawn (mission model §4)."""
    if variant.service is ServiceMode.SINGLE and variant.difficulty is DifficultyMode.ADAPTIVE:
        same = Variant(variant.service, DifficultyMode.STATIC, variant.navigation)
        return same, (f"{variant} is the same model as {same}: single service has no step "
                      "after which to re-draw the difficulty",)
    return variant, ()


def check_variant(mission: m.Mission, variant: Variant) -> None:
    if variant.name not in SUPPORTED:
        raise ModelError(f"model variant {variant} is not yet supported (supported: "
                         f"{', '.join(sorted(SUPPORTED))})", mission.variant_pos)
    for service in mission.services.values():
        top = service.max_level
        if variant.service is ServiceMode.INCREMENTAL:
            needed = [(low, low + 1) for low in range(top)]
        else:
            needed = [(low, high) for low in range(top) for high in range(low + 1, top + 1)]
        missing = [f"{a} -> {b}" for a, b in needed if (a, b) not in service.durations]
        if missing:
            raise ModelError(f"service {service.name!r} has no durations for "
                             f"{', '.join(missing)}, which {variant} needs", service.pos)


LAYOUTS = ("dense", "reachable", "auto")


def build(mission: m.Mission, horizon_steps: int, variant: Variant | None = None,
          max_memory: int | None = None, layout: str = "dense") -> CompiledModel:
    """Compile `mission` for `variant` (default: the model's planner block), refusing with
    a ModelError when the estimate exceeds `max_memory` bytes (default: 70% of available).

    `layout` (free navigation): "dense" numbers every level combination, "reachable" only
    the configurations the horizon reaches (`reachable.py`; the guard then watches the
    exploration and raises BudgetError), "auto" the reachable one unless nearly everything
    is reachable. The values are the same either way."""
    variant, notes = normalise(variant or mission.variant)
    check_variant(mission, variant)
    budget = max_memory or default_budget()
    reachable = layout != "dense" and variant.navigation is NavigationMode.FREE
    if not reachable:
        guard(mission, variant, horizon_steps, budget, SUPPORTED)
    if horizon_steps < 0:
        raise ModelError("the horizon must not be negative")
    if horizon_steps > MAX_HORIZON_STEPS:  # fits in memory, but hours of sweeping
        raise ModelError(f"{horizon_steps:,} time steps is more than {MAX_HORIZON_STEPS:,}: "
                         "shorten the horizon or take a longer time_step")
    if reachable:
        from .reachable_build import build_if_reachable
        mdp = build_if_reachable(mission, variant, horizon_steps, budget, layout == "auto")
        if mdp is not None:
            return CompiledModel(mission, variant, horizon_steps, mdp, notes, layout="reachable")
        guard(mission, variant, horizon_steps, budget, SUPPORTED)  # auto: the dense layout
    if variant.navigation is NavigationMode.FREE:
        mdp = build_free_navigation(mission, variant, horizon_steps)
        return CompiledModel(mission, variant, horizon_steps, mdp, notes)
    from .fixed_tour import FixedTourLayout, build_fixed_tour, tour_location_levels
    from .tour import plan_tour
    tour = plan_tour(mission)
    mdp = build_fixed_tour(mission, variant, horizon_steps, tour)
    levels = tour_location_levels(FixedTourLayout.of(mission, variant, tour))
    return CompiledModel(mission, variant, horizon_steps, mdp, notes, tour, levels)
