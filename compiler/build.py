"""Mission + variant + horizon → the compiled model (its state space and TimedMDP), and
properties → engine queries."""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from uvcheck.engine.query import Query
from uvcheck.engine.timed import TimedMDP
from uvcheck.errors import BudgetError, UsageError
from uvcheck.resources import default_budget

from . import model as m
from .errors import ModelError
from .guard import guard
from .labels import objectives_of, property_uses_home, query_of
from .spaces import LAYOUTS, ActionTable, ChoiceKind, StateSpace, family_of, space_for
from .spaces.families import AUTO, REACHABLE
from .variants import SUPPORTED, Variant

if TYPE_CHECKING:  # the tour needs networkx: imported only when a TSP model is built
    from uvcheck.engine.multi import Objective

    from .spaces.reachable import SolveNeeds
    from .tour import Tour

@dataclass(frozen=True, eq=False)
class CompiledModel:
    """A mission compiled for one variant and horizon: its state space, the space's
    actions (what each choice means) and the time-layered MDP."""

    space: StateSpace
    horizon_steps: int
    mdp: TimedMDP
    notes: tuple[str, ...] = ()

    @property
    def mission(self) -> m.Mission:
        return self.space.mission

    @property
    def variant(self) -> Variant:
        return self.space.variant

    @property
    def tour(self) -> "Tour | None":
        """The fixed tour of a TSP variant (None for free navigation)."""
        return self.space.tour

    @property
    def actions(self) -> ActionTable:
        return self.space.actions

    @property
    def layout(self) -> str:
        """How the configurations are numbered: "dense" or "reachable"."""
        return self.space.layout

    def query(self, prop: m.Property) -> Query:
        """The engine query of `prop`; NotApplicable if this variant's state cannot answer it."""
        factors = self.mdp.factors
        return query_of(prop, factors, self.mission.time_step,
                        lambda k: self.space.location_levels(factors, k), self.mdp.rewards,
                        self.home_choices)

    def objectives(self, prop: m.MultiProperty) -> tuple[list[Objective], np.ndarray | None]:
        """The objectives of a `multi` property for `engine.multi`, and the choices that end
        the mission at home where the property asks about "home" (else None); NotApplicable
        if this variant's state cannot answer one of them."""
        home = self.home_choices() if property_uses_home(prop) else None
        return objectives_of(prop, self.mdp.rewards, self.query), home

    def home_choices(self) -> np.ndarray:
        """The choices that end the mission at home: stop at the start node."""
        stop = np.flatnonzero(self.actions.kind == ChoiceKind.STOP)
        owner = self.mdp.choice_config()
        at_start = self.mdp.factors["node"][owner] == self.mission.start
        return np.flatnonzero(at_start & np.isin(self.mdp.choice_actions, stop))


def check_variant(mission: m.Mission, variant: Variant) -> None:
    if variant.name not in SUPPORTED:
        raise ModelError(f"model variant {variant} is not yet supported (supported: "
                         f"{', '.join(sorted(SUPPORTED))})", mission.variant_pos)
    for service in mission.services.values():
        missing = [f"{a} -> {b}" for a, b in variant.serve_pairs(service.max_level)
                   if (a, b) not in service.durations]
        if missing:
            raise ModelError(f"service {service.name!r} has no durations for "
                             f"{', '.join(missing)}, which {variant} needs", service.pos)


def planning_variant(mission: m.Mission, variant: Variant | None = None
                     ) -> tuple[Variant, tuple[str, ...]]:
    """The variant to build (default: the model's planner block; S-AD is S-ST), checked
    against the mission's services, and the notes to show about it."""
    variant, notes = (variant or mission.variant).normalised()
    check_variant(mission, variant)
    return variant, notes


def planning_space(mission: m.Mission, variant: Variant | None = None
                   ) -> tuple[StateSpace, tuple[str, ...]]:
    """The state space of `variant` for `mission`, without building its MDP (the PRISM
    export needs no more), and the notes to show about the variant."""
    variant, notes = planning_variant(mission, variant)
    return space_for(mission, variant), notes


def build(mission: m.Mission, horizon_steps: int, variant: Variant | None = None,
          max_memory: int | None = None, layout: str = "dense",
          needs: SolveNeeds | None = None) -> CompiledModel:
    """Compile `mission` for `variant` (default: the model's planner block), refusing with
    a BudgetError when the estimate exceeds `max_memory` bytes (default: 70% of available).
    The number of steps is the caller's to bound (`uvcheck.api.prepare` does).

    `layout` (free navigation): "dense" numbers every level combination, "reachable" only
    the configurations the horizon reaches (the guard then watches the exploration), "auto"
    the reachable one unless nearly everything is reachable. The values are the same. The
    fixed-tour (TSP) models have only the dense layout ("auto" gives it); the family
    decides (`spaces.families`). `needs`: what the runs after the build ask of it (an
    optimal policy kept, the levels read: the reachable layout's guard counts them only
    then; the default, everything)."""
    if layout not in LAYOUTS:
        raise UsageError(f"layout {layout!r} is not one of {', '.join(LAYOUTS)}")
    variant, notes = planning_variant(mission, variant)
    family = family_of(variant)
    if layout not in (*family.layouts, AUTO):  # only the fixed tour lacks a layout
        raise UsageError(f"layout 'reachable' is for free-navigation models; {variant} follows "
                         "a fixed tour and has only the dense layout")
    budget = max_memory or default_budget()
    explores = family.explores(layout)
    if not explores:
        guard(mission, variant, horizon_steps, budget)
    if horizon_steps < 0:
        raise ModelError("the horizon must not be negative")
    space: StateSpace | None = None
    if explores:
        space = family.explored_space(mission, variant, horizon_steps, budget, layout, needs)
        if space is None:  # auto: nearly everything is reachable, the dense layout is faster
            try:
                guard(mission, variant, horizon_steps, budget)
            except BudgetError:  # unless it does not fit where the reachable one does
                space = family.explored_space(mission, variant, horizon_steps, budget,
                                              REACHABLE, needs)
    if space is None:
        space = family.space(mission, variant)
    return CompiledModel(space, horizon_steps, space.build(horizon_steps), notes)
