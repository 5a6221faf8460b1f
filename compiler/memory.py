"""The memory guard: estimate what building and solving will take before doing it.

A model too large for the machine should stop with a message that says so, and which
simpler planning model would fit, instead of being killed by the operating system.
"""
from __future__ import annotations

import math

import numpy as np

from . import model as m
from .errors import ModelError
from .free_navigation import FreeNavigationLayout
from .variants import NavigationMode, ServiceMode, Variant

# Bytes per outcome entry while building: COO arrays (row, slot, delay, target, prob, key,
# inverse) plus the CSR result; measured peaks on the shipped models are below this.
BYTES_PER_ENTRY = 80
BYTES_PER_VALUE = 8
SIMPLER = ("I-ST-FN", "I-ND-FN", "S-ND-FN", "I-AD-TSP", "I-ST-TSP", "S-ST-TSP")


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


def estimate_bytes(mission: m.Mission, variant: Variant, horizon_steps: int) -> int:
    """Peak bytes of building and solving `variant` (an upper-side estimate)."""
    if variant.navigation is NavigationMode.TSP:
        stops = len(mission.tasks) + 1
        top = max((s.max_level for s in mission.services.values()), default=1) + 1
        configs = stops * top * max(len(mission.difficulty_names), 1) * 2
        return configs * 64 * 20 + configs * BYTES_PER_VALUE * (horizon_steps + 1) // 8
    # Python integers: from 32 locations of 4 levels on, the product overflows int64.
    n_levels = math.prod(mission.services[t.service].max_level + 1 for t in mission.tasks)
    if n_levels > 2**40:  # more level combinations than any machine holds
        return min(n_levels, 2**62) * len(mission.nodes) * BYTES_PER_VALUE
    layout = FreeNavigationLayout.of(mission, variant)
    per_node = layout.n_levels * layout.difficulties * layout.visit_flags
    out_degree = np.zeros(len(mission.nodes))
    for edge in mission.edges:
        out_degree[edge.source] += len(edge.travel.seconds)
    service_support = max((len(d.seconds) for s in mission.services.values()
                           for dists in s.durations.values() for d in dists), default=1)
    serves = (max((s.max_level for s in mission.services.values()), default=1)
              if variant.service is ServiceMode.SINGLE else 1)
    entries = float(np.sum(per_node * (1 + out_degree + serves * service_support)))
    longest = max([1] + [max(d.seconds) for s in mission.services.values()
                         for dists in s.durations.values() for d in dists]
                  + [max(e.travel.seconds) for e in mission.edges]) / mission.time_step
    depth = int(longest) + 2
    window = max(4 * depth, 256) * (layout.n_configs + layout.n_chance + 1) * BYTES_PER_VALUE
    policy = (horizon_steps + 1) * layout.n_configs  # int8 choices, when kept
    return int(entries * BYTES_PER_ENTRY + window + policy)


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
        raise ModelError(f"memory budget {text!r} is not a size: expected e.g. 4GB, 512MB") \
            from None
    if value <= 0:
        raise ModelError(f"memory budget {text!r} must be positive")
    return int(value)


def _gb(n: float) -> str:
    """`about 0.27 GB`, `about 83 MB`, or `under 1 MB`."""
    if n < 1e6:
        return "under 1 MB"
    return f"about {n / 1e9:.2f} GB" if n >= 1e8 else f"about {n / 1e6:.0f} MB"


def guard(mission: m.Mission, variant: Variant, horizon_steps: int, budget: int,
          supported) -> None:
    """Raise ModelError if `variant` would not fit in `budget` bytes."""
    need = estimate_bytes(mission, variant, horizon_steps)
    if need <= budget:
        return
    fits = []
    for name in SIMPLER:
        other = Variant.parse(name)
        if name != variant.name and name in supported:
            other_need = estimate_bytes(mission, other, horizon_steps)
            if other_need <= budget:
                fits.append(f"{name} ({_gb(other_need)})")
    hint = (f"; a simpler model that fits: {', '.join(fits[:3])}" if fits
            else "; no simpler model fits either: shorten the horizon or split the map")
    budget_text = _gb(budget).removeprefix("about ")  # the budget is exact, not estimated
    raise ModelError(f"{variant} at {horizon_steps} steps needs {_gb(need)}, more than the "
                     f"memory budget of {budget_text} (--max-memory){hint}")
