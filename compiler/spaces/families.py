"""The navigation families: what the rest of the program asks of a family before it has a
space (which layouts it offers and which a request gives, its memory estimate, its space's
constructor, what its state keeps).

A family is one frozen dataclass that satisfies `NavigationFamily`. Its methods import the
module that holds its space only when called: the tour planner needs networkx, which
`uvcheck --help` should not load.

>>> FIXED_TOUR.layouts, FREE_NAVIGATION.explores("auto"), FIXED_TOUR.explores("auto")
(('dense',), True, False)
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

from ..variants import NavigationMode

if TYPE_CHECKING:  # pragma: no cover
    from .. import model as m
    from ..variants import Variant
    from .base import StateSpace
    from .reachable import SolveNeeds

DENSE, REACHABLE, AUTO = "dense", "reachable", "auto"
LAYOUTS = (DENSE, REACHABLE, AUTO)  # what a build may ask for; auto lets the family choose


class NavigationFamily(Protocol):
    """One navigation family (see the module docstring)."""

    @property
    def name(self) -> str:
        """The family in words, e.g. `fixed tour`."""
        ...

    @property
    def mode(self) -> NavigationMode:
        """Its word in a variant's name (FN, TSP)."""
        ...

    @property
    def layouts(self) -> tuple[str, ...]:
        """The numberings of configurations its spaces offer ("dense", "reachable")."""
        ...

    @property
    def keeps_every_level(self) -> bool:
        """Whether its state keeps every location's level, which labels over all levels
        (`all levels >= 1`) need."""
        ...

    def space(self, mission: m.Mission, variant: Variant) -> StateSpace:
        """The space on the dense layout (every configuration; no horizon needed)."""
        ...

    def estimate_bytes(self, mission: m.Mission, variant: Variant, horizon_steps: int) -> int:
        """Peak bytes of building and solving the dense layout (an upper-side estimate),
        without building anything."""
        ...

    def explores(self, layout: str = AUTO) -> bool:
        """Whether `layout`, as asked (the default: auto), numbers what the horizon reaches,
        found by an exploration that watches the memory budget itself; otherwise the dense
        layout, which the guard's estimate admits or refuses up front."""
        ...

    def explored_space(self, mission: m.Mission, variant: Variant, horizon_steps: int,
                       budget: int, layout: str, needs: SolveNeeds | None = None
                       ) -> StateSpace | None:
        """The space over what `horizon_steps` reaches (when `explores(layout)`); None where
        auto found nearly every configuration reachable (the dense layout is then faster).
        BudgetError as soon as the exploration passes `budget` (counting what the runs after
        it ask, `needs`)."""
        ...


@dataclass(frozen=True)
class FreeNavigation:
    """Any edge at any time; the state keeps every location's level (`free_navigation.py`,
    and `free_navigation_reachable.py` for the reachable layout)."""

    name: str = "free navigation"
    mode: NavigationMode = NavigationMode.FREE
    layouts: tuple[str, ...] = (DENSE, REACHABLE)
    keeps_every_level: bool = True

    def space(self, mission: m.Mission, variant: Variant) -> StateSpace:
        from .free_navigation import FreeNavigationSpace
        return FreeNavigationSpace.of(mission, variant)

    def estimate_bytes(self, mission: m.Mission, variant: Variant, horizon_steps: int) -> int:
        from .free_navigation import estimate_bytes
        return estimate_bytes(mission, variant, horizon_steps)

    def explores(self, layout: str = AUTO) -> bool:
        # the dense estimate of a large map is far above what a horizon reaches
        return layout != DENSE

    def explored_space(self, mission: m.Mission, variant: Variant, horizon_steps: int,
                       budget: int, layout: str, needs: SolveNeeds | None = None
                       ) -> StateSpace | None:
        from .free_navigation_reachable import reachable_space
        return reachable_space(mission, variant, horizon_steps, budget, auto=layout == AUTO,
                               needs=needs)


@dataclass(frozen=True)
class FixedTour:
    """The mission's tour, stop after stop; the state keeps the current stop's level only
    (`fixed_tour.py`). Every (stop, level, difficulty) is small enough to number densely."""

    name: str = "fixed tour"
    mode: NavigationMode = NavigationMode.TSP
    layouts: tuple[str, ...] = (DENSE,)
    keeps_every_level: bool = False

    def space(self, mission: m.Mission, variant: Variant) -> StateSpace:
        from .fixed_tour import FixedTourSpace
        return FixedTourSpace.of(mission, variant)

    def estimate_bytes(self, mission: m.Mission, variant: Variant, horizon_steps: int) -> int:
        from .fixed_tour import estimate_bytes
        return estimate_bytes(mission, variant, horizon_steps)

    def explores(self, layout: str = AUTO) -> bool:
        return False

    def explored_space(self, mission: m.Mission, variant: Variant, horizon_steps: int,
                       budget: int, layout: str, needs: SolveNeeds | None = None
                       ) -> StateSpace | None:
        return None


# typed as the protocol, so that mypy checks each family against it
FREE_NAVIGATION: NavigationFamily = FreeNavigation()
FIXED_TOUR: NavigationFamily = FixedTour()
