"""Time bounds from α, the fractions of locations to bring to each level (mission model §6).

    H(α) = ceil( C_tour + Σ_v Σ_l α_l · E[dur_v(0→l)] )   seconds,

where C_tour is the expected travel time of the TSP tour (`tour.plan_tour`, the sum of the
legs' mean edge times in seconds, before rounding to steps) and
E[dur_v(0→l)] = Σ_d P_v(d) · E[δ | 0→l, d] in seconds, from the mission's service durations
(`Service.duration(0, l, d).mean_seconds()`). Where a service gives only incremental
durations (no 0→l block), E[dur_v(0→l)] is the sum of the steps' expectations
Σ_{k<l} Σ_d P_v(d) · E[δ | k→k+1, d]. A location whose service has fewer than l levels
contributes nothing to α_l.

The ceiling is taken in **seconds**; the horizon in steps is then floor(T / Δ) as for every
time bound (`Mission.horizon_steps`). So α1 = 1 is, on average, just enough time to travel
the tour and bring every location to level 1.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from uvcheck.compiler import model as m
from uvcheck.compiler.errors import ModelError


@dataclass(frozen=True)
class AlphaBound:
    """A time bound from α, with its parts (all in seconds)."""

    alpha: tuple[float, ...]
    tour_seconds: float
    service_seconds: float
    seconds: float  # ceil(tour + service)
    steps: int  # floor(seconds / Δ)

    def describe(self) -> str:
        alpha = ",".join(f"{a:g}" for a in self.alpha)
        return (f"alpha {alpha}: tour {self.tour_seconds:.1f} s + service "
                f"{self.service_seconds:.1f} s = {self.seconds:g} s = {self.steps} steps")


def parse_alpha(text: str | tuple | list) -> tuple[float, ...]:
    """`1,0,0` → (1.0, 0.0, 0.0): one fraction per level, each in [0, 1], summing to at
    most 1 (a location is counted at one level).

    >>> parse_alpha("0.5, 0.5")
    (0.5, 0.5)
    """
    if isinstance(text, str):
        parts = [p for p in text.replace(" ", "").split(",")]
        try:
            values = tuple(float(p) for p in parts)
        except ValueError:
            raise ModelError(f"alpha {text!r} is not a list of fractions: expected e.g. "
                             "1,0,0 or 0.5,0.5,0") from None
    else:
        values = tuple(float(v) for v in text)
    if not values or any(not (0.0 <= v <= 1.0) for v in values):
        raise ModelError(f"alpha {text!r}: every fraction must be between 0 and 1")
    if sum(values) > 1.0 + 1e-9:
        raise ModelError(f"alpha {text!r}: the fractions sum to {sum(values):g}, more than 1")
    return values


def expected_service_seconds(mission: m.Mission, task: m.Task, level: int) -> float:
    """E[dur_v(0→level)] = Σ_d P_v(d) · E[δ | 0→level, d] in seconds."""
    service = mission.services[task.service]
    if (0, level) in service.durations:
        return sum(p * service.duration(0, level, d).mean_seconds()
                   for d, p in enumerate(task.difficulty) if p > 0)
    return sum(p * service.duration(k, k + 1, d).mean_seconds()
               for k in range(level) for d, p in enumerate(task.difficulty) if p > 0)


def alpha_bound(mission: m.Mission, alpha) -> AlphaBound:
    """H(α) for `mission` (see the module docstring)."""
    alpha = parse_alpha(alpha) if isinstance(alpha, str) else tuple(float(a) for a in alpha)
    top = max([mission.services[t.service].max_level for t in mission.tasks] + [0])
    if any(share > 0 for share in alpha[top:]):
        raise ModelError(f"alpha gives a fraction for level {len(alpha)} but the services "
                         f"have at most {top} levels")
    if len(alpha) < top:  # a level left out is more likely a slip than a 0 meant
        raise ModelError(_too_few_fractions(mission, alpha, top))
    from uvcheck.compiler.tour import plan_tour  # networkx: loaded only when a bound comes from α
    tour = plan_tour(mission).expected_seconds
    service = 0.0
    for task in mission.tasks:
        levels = mission.services[task.service].max_level
        for level, share in enumerate(alpha, start=1):
            if share > 0 and level <= levels:
                service += share * expected_service_seconds(mission, task, level)
    seconds = bound_seconds(tour, service)
    return AlphaBound(alpha, tour, service, seconds, mission.horizon_steps(seconds))


def _too_few_fractions(mission: m.Mission, alpha: tuple[float, ...], top: int) -> str:
    """The message for fewer fractions than levels, naming the levels of the deepest
    service and the list with the missing ones as zeros."""
    deepest = max((mission.services[t.service] for t in mission.tasks),
                  key=lambda service: service.max_level)
    given = ",".join(f"{a:g}" for a in alpha)
    padded = ",".join([*(f"{a:g}" for a in alpha), *["0"] * (top - len(alpha))])
    return (f"alpha {given} gives {len(alpha)} fraction{'s' * (len(alpha) != 1)} but the "
            f"service {deepest.name} has {top} levels ({', '.join(deepest.level_names)}): "
            f"give one fraction per level, e.g. {padded}")


def bound_seconds(tour_seconds: float, service_seconds: float) -> float:
    """ceil(C_tour + service) in seconds; a total within float noise of a whole second is
    that second (so 0.1 + 0.2 + 59.7 s is 60 s, not 61 s).

    >>> bound_seconds(12.5, 47.5), bound_seconds(0.1 + 0.2, 59.7), bound_seconds(10.2, 0)
    (60.0, 60.0, 11.0)
    """
    total = tour_seconds + service_seconds
    nearest = round(total)
    return float(nearest if math.isclose(total, nearest, rel_tol=1e-12, abs_tol=1e-9)
                 else math.ceil(total))
