"""The planning-model variants: SERVICE-DIFFICULTY-NAVIGATION, as in the supplement's Table I."""
from __future__ import annotations

from dataclasses import dataclass
from enum import Enum


class ServiceMode(Enum):
    INCREMENTAL = "I"  # serve(l -> l+1), one level per action
    SINGLE = "S"  # serve(l -> l') for any l' > l, once per visit


class DifficultyMode(Enum):
    ADAPTIVE = "AD"  # re-drawn after every service step
    STATIC = "ST"  # drawn on arrival, fixed for the visit
    NONE = "ND"  # marginalised out of the durations and the state


class NavigationMode(Enum):
    FREE = "FN"  # any edge; every location's level is in the state
    TSP = "TSP"  # a fixed tour; only the current stop's level is in the state


@dataclass(frozen=True)
class Variant:
    """One planning model, e.g. `Variant.parse("I-AD-FN")`.

    >>> Variant.parse("S-ST-TSP").navigation is NavigationMode.TSP
    True
    """

    service: ServiceMode
    difficulty: DifficultyMode
    navigation: NavigationMode

    @property
    def name(self) -> str:
        return f"{self.service.value}-{self.difficulty.value}-{self.navigation.value}"

    def __str__(self) -> str:
        return self.name

    @classmethod
    def parse(cls, text: str) -> "Variant":
        """Read `I-AD-FN` and friends; raises ValueError with the accepted words."""
        parts = text.strip().upper().split("-")
        try:
            service, difficulty, navigation = parts
            return cls(ServiceMode(service), DifficultyMode(difficulty), NavigationMode(navigation))
        except ValueError:
            raise ValueError(
                f"unknown model variant {text!r}: expected SERVICE-DIFFICULTY-NAVIGATION with "
                "SERVICE in I, S; DIFFICULTY in AD, ST, ND; NAVIGATION in FN, TSP "
                "(e.g. I-AD-FN)") from None


WORLD = Variant(ServiceMode.INCREMENTAL, DifficultyMode.ADAPTIVE, NavigationMode.FREE)
