"""The planning-model variants, SERVICE-DIFFICULTY-NAVIGATION as in the supplement's Table I.

This is the one place that knows the vocabulary: the three parts and their words, which
combinations exist, which is the same as another (S-AD is S-ST), which service steps a
variant offers, and the order in which simpler variants are suggested when one does not fit.
Everything else asks a `Variant` (`variant.single`, `variant.redraws`, ...) instead of
comparing modes.
"""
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
    >>> Variant.parse("I-AD-FN").serve_pairs(3)
    [(0, 1), (1, 2), (2, 3)]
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

    # ---- what the parts mean ---------------------------------------------------------------
    @property
    def single(self) -> bool:
        """One service action per visit, serve(l -> l') (else serve(l -> l+1) steps)."""
        return self.service is ServiceMode.SINGLE

    @property
    def observes_difficulty(self) -> bool:
        """The difficulty is part of the state (else durations are averaged over it)."""
        return self.difficulty is not DifficultyMode.NONE

    @property
    def redraws(self) -> bool:
        """The difficulty is drawn again after every service step (I-AD only: a single
        service leaves no step after which to re-draw)."""
        return self.difficulty is DifficultyMode.ADAPTIVE and not self.single

    @property
    def free_navigation(self) -> bool:
        return self.navigation is NavigationMode.FREE

    def serve_pairs(self, top_level: int) -> list[tuple[int, int]]:
        """The (from, to) levels of the service actions at a location whose service has
        levels 1..`top_level`: l -> l+1 (incremental), or every l -> l' > l (single)."""
        if self.single:
            return [(low, high) for low in range(top_level)
                    for high in range(low + 1, top_level + 1)]
        return [(low, low + 1) for low in range(top_level)]

    def normalised(self) -> tuple["Variant", tuple[str, ...]]:
        """The variant actually built, and a note when it differs: S-AD is S-ST, since a
        single service leaves no step after which to re-draw (mission model §4)."""
        if self.single and self.difficulty is DifficultyMode.ADAPTIVE:
            same = Variant(self.service, DifficultyMode.STATIC, self.navigation)
            return same, (f"{self} is the same model as {same}: single service has no step "
                          "after which to re-draw the difficulty",)
        return self, ()


WORLD = Variant(ServiceMode.INCREMENTAL, DifficultyMode.ADAPTIVE, NavigationMode.FREE)

# Every variant the compiler builds (S-AD is accepted and normalised to S-ST).
SUPPORTED = frozenset(f"{service}-{difficulty}-{navigation}" for service in "IS"
                      for difficulty in ("AD", "ST", "ND") for navigation in ("FN", "TSP")
                      if not (service == "S" and difficulty == "AD"))

# Suggested, in this order, when a variant does not fit the memory budget.
SIMPLER = ("I-ST-FN", "I-ND-FN", "S-ND-FN", "I-AD-TSP", "I-ST-TSP", "S-ST-TSP")
