"""The planning models' state spaces, one module per navigation family, and their registry.

>>> from uvcheck.compiler.variants import Variant
>>> family_of(Variant.parse("S-ST-TSP")).name
'fixed tour'

Each family is a typed object (`families.NavigationFamily`): its layouts, its memory
estimate, its space's constructor, what its state keeps. A family's space is built by
`space_for(mission, variant)`; its memory is estimated without building it
(`estimate_bytes`). To add a navigation family: a `NavigationMode` word in
`compiler/variants.py`, a module here with its space (the `StateSpace` protocol of `base.py`)
and one with its PRISM export, its family object in `families.py`, and an entry in `FAMILIES`.
"""
from __future__ import annotations

from .. import model as m
from ..variants import NavigationMode, Variant
from .base import STOP, Action, ActionTable, ChoiceKind, StateSpace
from .families import FIXED_TOUR, FREE_NAVIGATION, LAYOUTS, NavigationFamily

FAMILIES: dict[NavigationMode, NavigationFamily] = {
    family.mode: family for family in (FREE_NAVIGATION, FIXED_TOUR)}


def family_of(variant: Variant) -> NavigationFamily:
    return FAMILIES[variant.navigation]


def space_for(mission: m.Mission, variant: Variant) -> StateSpace:
    """The state space of `variant` for `mission` (the dense layout)."""
    return family_of(variant).space(mission, variant)


def estimate_bytes(mission: m.Mission, variant: Variant, horizon_steps: int) -> int:
    """Peak bytes of building and solving `variant` (an upper-side estimate), without
    building anything."""
    return family_of(variant).estimate_bytes(mission, variant, horizon_steps)


__all__ = ["FAMILIES", "LAYOUTS", "STOP", "Action", "ActionTable", "ChoiceKind",
           "NavigationFamily", "StateSpace", "estimate_bytes", "family_of", "space_for"]
