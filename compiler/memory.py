"""The memory guard: estimate what building and solving will take before doing it.

A model too large for the machine should stop with a message that says so, and which
simpler planning model would fit, instead of being killed by the operating system.
"""
from __future__ import annotations

import math

from uvcheck.errors import BudgetError, UsageError

from . import model as m
from .spaces import estimate_bytes
from .variants import SIMPLER, SUPPORTED, Variant


def available_bytes() -> int:
    """MemAvailable from /proc/meminfo (or a conservative 4 GiB where it is unknown)."""
    try:
        with open("/proc/meminfo") as meminfo:
            for line in meminfo:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 4 << 30


def default_budget() -> int:
    """A safe share of the memory available now: 70%."""
    return int(available_bytes() * 0.7)


def parse_bytes(text: str) -> int:
    """`4GB`, `512 MB`, `2.5GiB`, or a number of bytes.

    >>> parse_bytes("1.5 GB")
    1500000000
    """
    units = {"": 1, "b": 1, "kb": 10**3, "mb": 10**6, "gb": 10**9, "tb": 10**12,
             "kib": 1 << 10, "mib": 1 << 20, "gib": 1 << 30, "tib": 1 << 40}
    cleaned = text.strip().lower().replace(" ", "")
    number = cleaned.rstrip("kmgtib")
    unit = cleaned[len(number):]
    try:
        value = float(number) * units[unit]
        if not math.isfinite(value):
            raise ValueError(text)
    except (ValueError, KeyError):
        raise UsageError(f"memory budget {text!r} is not a size: expected e.g. 4GB, 512MB") \
            from None
    if value <= 0:
        raise UsageError(f"memory budget {text!r} must be positive")
    if value < 1 or (unit in ("", "b") and value < MIN_BUDGET):  # a unit forgotten: 8 is 8 B
        example = f"{number}GB" if unit in ("", "b") and float(number) < 1000 else "8GB"
        raise UsageError(f"memory budget {text!r} is {value:,.10g} bytes, too small a budget "
                         f"(at least 1 MB): give a unit, e.g. {example}")
    return int(value)


MIN_BUDGET = 10**6  # a budget in bytes (no unit) below this is a unit forgotten


def _gb(n: float) -> str:
    """`about 0.27 GB`, `about 83 MB`, or `under 1 MB`; beyond 1,000 GB in TB and PB, and
    beyond 1,000 PB, what it means.

    >>> _gb(2.7e8), _gb(8.3e7), _gb(4.8e15), _gb(4.76e21)
    ('about 0.27 GB', 'about 83 MB', 'about 4.8 PB', 'about 4,760 EB (more than any machine holds)')
    """
    if n < 1e6:
        return "under 1 MB"
    if n >= 1e18:
        return f"about {n / 1e18:,.0f} EB (more than any machine holds)"
    if n >= 1e15:
        return f"about {n / 1e15:.1f} PB"
    if n >= 1e12:
        return f"about {n / 1e12:.1f} TB"
    return f"about {n / 1e9:.2f} GB" if n >= 1e8 else f"about {n / 1e6:.0f} MB"


def out_of_memory() -> BudgetError:
    """What a MemoryError means to the user: the job outgrew the memory the guard allowed
    for (its estimates are estimates), so the same hint as the guard's."""
    return BudgetError("out of memory: the job needs more memory than the machine gave it; "
                       "give a smaller --max-memory to stop at an estimate first, or try a "
                       "shorter horizon or a simpler planning model (e.g. I-ST-TSP)")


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
                fits.append(f"{name} ({_gb(other_need)})")
    hint = (f"; a simpler model that fits: {', '.join(fits[:3])}" if fits
            else "; no simpler model fits either: shorten the horizon or split the map")
    budget_text = _gb(budget).removeprefix("about ")  # the budget is exact, not estimated
    raise BudgetError(f"{variant} at {horizon_steps} steps needs {_gb(need)}, more than the "
                     f"memory budget of {budget_text} (--max-memory){hint}")
