"""The memory guard: estimate what building and solving will take before doing it.

A model too large for the machine should stop with a message that says so, and which
simpler planning model would fit, instead of being killed by the operating system.
"""
from __future__ import annotations

from uvcheck.errors import BudgetError
from uvcheck.resources import over_budget_texts, size_text

from . import model as m
from .spaces import estimate_bytes
from .variants import SIMPLER, SUPPORTED, Variant


def guard(mission: m.Mission, variant: Variant, horizon_steps: int, budget: int) -> None:
    """Raise BudgetError if `variant` would not fit in `budget` bytes."""
    need = estimate_bytes(mission, variant, horizon_steps)
    if need <= budget:
        return
    fits = []
    for name in SIMPLER:
        other = Variant.parse(name)
        if name != variant.name and name in SUPPORTED:
            other_need = estimate_bytes(mission, other, horizon_steps)
            if other_need <= budget:
                fits.append(f"{name} ({size_text(other_need)})")
    hint = (f"; a simpler model that fits: {', '.join(fits[:3])}" if fits
            else "; no simpler model fits either: shorten the horizon or split the map")
    need_text, budget_given = over_budget_texts(need, budget)
    raise BudgetError(f"{variant} at {horizon_steps} steps needs {need_text}, more than the "
                     f"memory budget of {budget_given} (--max-memory){hint}",
                     build=variant.name)
