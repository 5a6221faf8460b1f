"""The planning models' state spaces, one module per navigation family, and their registry.

>>> from uvcheck.compiler.variants import Variant
>>> family_of(Variant.parse("S-ST-TSP")).name
'fixed tour'

A family's space is built by `space_for(mission, variant)`; its memory is estimated without
building it (`estimate_bytes`). To add a navigation family: a `NavigationMode` word in
`compiler/variants.py`, a module here with its space (the `StateSpace` protocol of `base.py`)
and one with its PRISM export, and an entry in `FAMILIES`.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass
from types import ModuleType

from .. import model as m
from ..variants import NavigationMode, Variant
from .base import STOP, Action, ActionTable, ChoiceKind, StateSpace


@dataclass(frozen=True)
class Family:
    """One navigation family and the module that holds it. The module defines
    `space(mission, variant)` and `estimate_bytes(mission, variant, horizon_steps)`; it is
    imported on first use (the tour planner needs networkx, which `--help` should not load)."""

    name: str
    module: str

    def load(self) -> ModuleType:
        return importlib.import_module(self.module, __name__)


FAMILIES: dict[NavigationMode, Family] = {
    NavigationMode.FREE: Family("free navigation", ".free_navigation"),
    NavigationMode.TSP: Family("fixed tour", ".fixed_tour"),
}


def family_of(variant: Variant) -> Family:
    return FAMILIES[variant.navigation]


def space_for(mission: m.Mission, variant: Variant) -> StateSpace:
    """The state space of `variant` for `mission`."""
    return family_of(variant).load().space(mission, variant)


def estimate_bytes(mission: m.Mission, variant: Variant, horizon_steps: int) -> int:
    """Peak bytes of building and solving `variant` (an upper-side estimate), without
    building anything."""
    return family_of(variant).load().estimate_bytes(mission, variant, horizon_steps)


__all__ = ["FAMILIES", "STOP", "Action", "ActionTable", "ChoiceKind", "Family", "StateSpace",
           "estimate_bytes", "family_of", "space_for"]
