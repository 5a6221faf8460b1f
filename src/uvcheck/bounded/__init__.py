"""The bounded engine: a certified interval [lower, upper] on the I-AD-FN optimum where the
exact model is out of reach (docs/bounds.md).

- upper: the least of the Lagrangian bounds (one price, time-indexed prices) of the
  per-location problems of two accountings, the plain one and the exit variant
  (`compiler.relaxation` builds them from the mission, `engine.weakly_coupled` solves them),
  each valid for every policy of the I-AD-FN semantics;
- lower: the exact value in the I-AD-FN world of real policies (the I-AD-TSP policy, the
  baseline, stopping at once), computed over the states each reaches
  (`execution.forward`), never a simulated mean.

>>> from uvcheck.api import load
>>> answer = certify(load("models/uv_tiny.uvm"), 12)
>>> round(answer.lower, 6), round(answer.upper, 3)
(6.3, 7.5)
"""
from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from uvcheck.compiler import model as m
from uvcheck.compiler.relaxation import relaxation
from uvcheck.compiler.variants import WORLD, Variant
from uvcheck.engine.weakly_coupled import one_price_bound, time_indexed_bound
from uvcheck.errors import UsageError, parameter
from uvcheck.vocabulary import Direction, PathOperator, QueryKind

__all__ = ["Certificate", "certify", "covered", "check_variant"]

TOUR_POLICY = "I-AD-TSP"
PRICE_BLOCKS = 150  # at most this many time-indexed prices (blocks of ⌈H/150⌉ slots)
PRICE_ROUNDS = 40  # column-generation rounds of the time-indexed prices (three bounds each)


@dataclass(frozen=True)
class Certificate:
    """V* of I-AD-FN lies in [lower, upper]; `lower_how`/`upper_how` say how each was made."""

    lower: float
    upper: float
    lower_how: str
    upper_how: str
    horizon_steps: int
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def gap(self) -> float:
        """(upper − lower) / upper (0 when upper is 0)."""
        return (self.upper - self.lower) / self.upper if self.upper > 0 else 0.0

    def as_dict(self) -> dict:
        return {"lower": self.lower, "upper": self.upper, "gap": self.gap,
                "lower_how": self.lower_how, "upper_how": self.upper_how,
                "horizon_steps": self.horizon_steps, "timings_seconds": self.timings}


def covered(prop: m.AnyProperty) -> str | None:
    """None if the bound answers `prop` (R{"reward"}max=? [ F "end" ]), else why not."""
    if (isinstance(prop, m.Property) and prop.kind is QueryKind.REWARD
            and prop.direction is Direction.MAX and prop.operator is PathOperator.EVENTUALLY
            and isinstance(prop.target, m.End)
            and prop.reward == "reward" and prop.bound is None and prop.threshold is None):
        return None
    return ('the bounded engine answers R{"reward"}max=? [ F "end" ] only (the mission\'s '
            "reward, maximised, to the end)")


def check_variant(variant: Variant | None) -> None:
    """UsageError unless `variant` is I-AD-FN (or not given): the bound is proved for it."""
    if variant is not None and variant != WORLD:
        raise UsageError(f"the bounded engine bounds the {WORLD} optimum only, not {variant} "
                         "(its proof uses free navigation, incremental steps and the "
                         "re-drawn difficulty)")


def certify(mission: m.Mission, horizon_steps: int, max_memory: int | None = None,
            progress: Callable[[str], None] | None = None) -> Certificate:
    """The certified interval on the optimal expected reward of I-AD-FN at `horizon_steps`."""
    timings: dict[str, float] = {}
    clock = time.perf_counter()
    lower, lower_how = _best_policy(mission, horizon_steps, max_memory, progress)
    timings["lower"] = time.perf_counter() - clock
    clock = time.perf_counter()
    variants = [relaxation(mission, horizon_steps, exits) for exits in (False, True)]
    one_prices = [one_price_bound(r.locations, r.budget + r.owed, progress) for r in variants]
    # the column generation runs on the variant whose one-price bound is lower; every bound
    # of either variant is valid, so the answer is the least of them all
    chosen = min((0, 1), key=lambda i: one_prices[i].upper)
    problems, one = variants[chosen], one_prices[chosen]
    first_slot = horizon_steps - problems.budget
    block = max(1, -(-horizon_steps // PRICE_BLOCKS))
    timed = time_indexed_bound(problems.locations, horizon_steps, first_slot, one.price, block,
                               PRICE_ROUNDS, floor=lower, owed=problems.owed,
                               progress=progress)
    timings["upper"] = time.perf_counter() - clock
    accounting = ("entries, services and the exits of dead-end regions"
                  f" ({problems.owed} slots owed at most)" if chosen else
                  "entries and services")
    where = (f"{len(problems.locations)} per-location problems charged {accounting}, "
             f"{problems.budget} slots any run can charge")
    least = min(one_prices, key=lambda b: b.upper)
    if timed.upper < least.upper:
        upper, upper_how = timed.upper, (
            f"time-indexed prices, one per block of {block} slots, by column generation "
            f"({timed.prices_tried} price vectors tried, each a bound; one price: "
            f"{least.upper:.10g}), {where}")
    else:
        upper, upper_how = least.upper, (
            f"one price λ = {least.price:.6g} per charged slot ({least.prices_tried} prices "
            f"tried, each a bound; time-indexed prices found none lower), {where}")
    # both sides are exact up to float rounding, so a tie may come out a hair apart; more
    # than that would be a wrong bound, which must never be printed as one
    if upper < lower - 1e-9 * max(1.0, abs(lower)):
        raise RuntimeError(f"the upper bound {upper!r} is below a policy's value {lower!r}")
    return Certificate(lower, max(upper, lower), lower_how, upper_how, horizon_steps, timings)


def _best_policy(mission: m.Mission, horizon_steps: int, max_memory: int | None,
                 progress: Callable[[str], None] | None) -> tuple[float, str]:
    """The best exact world value of the tour policy, the baseline and stopping at once."""
    from uvcheck.execution.controllers import Baseline, TranslatedPolicy
    from uvcheck.execution.forward import forward_value
    from uvcheck.execution.policies import optimal_policy
    from uvcheck.execution.world import WorldModel

    world = WorldModel.of(mission, horizon_steps)
    if progress:
        progress(f"solving the {TOUR_POLICY} policy")
    tour = optimal_policy(mission, horizon_steps, Variant.parse(TOUR_POLICY), max_memory)
    candidates = [(0.0, "stop at once")]
    for controller in (TranslatedPolicy(world, tour), Baseline(world)):
        if progress:
            progress(f"exact value of the {controller.description} in the {WORLD} world")
        value = forward_value(controller)
        candidates.append((value.reward, f"exact value of the {controller.description} in "
                           f"the {WORLD} world (forward over the states it reaches, at most "
                           f"{value.widest_layer:,} per time step)"))
    return max(candidates, key=lambda c: c[0])


# ---- answering a model's properties (the command line's `--engine bounded`) ----------------
def exact_only_options(**given) -> None:
    """UsageError if an option of the exact engine was given with the bounded one."""
    used = [name for name, value in given.items() if value]
    if used:
        raise UsageError(f"{parameter(used[0])} needs the exact engine, not "
                         f"{parameter('engine', 'bounded')}")


def answers(mission: m.Mission, horizon_steps: int, properties: tuple[m.AnyProperty, ...],
            asked: bool, max_memory: int | None = None,
            progress: Callable[[str], None] | None = None
            ) -> tuple[dict[str, Certificate], dict[str, str]]:
    """The certificate of every property the bound covers (one computation serves them all)
    and why each other one is not answered; UsageError if a property asked for on the
    command line (`asked`) is not covered, or none is."""
    refused = {p.name: why for p in properties if (why := covered(p)) is not None}
    if refused and asked or len(refused) == len(properties):
        name, why = next(iter(refused.items()))
        raise UsageError(f"{why}; property {name!r} is not")
    certificate = certify(mission, horizon_steps, max_memory, progress)
    return {p.name: certificate for p in properties if p.name not in refused}, refused


def answers_text(certificates: dict[str, Certificate], refused: dict[str, str]) -> str:
    """`max_reward  in [L, U]  gap g %`, with how each side was obtained."""
    width = max(len(name) for name in [*certificates, *refused])
    lines = []
    for name, c in certificates.items():
        lines += [f"{name:<{width}}  in [{c.lower:.10g}, {c.upper:.10g}]  gap "
                  f"{100 * c.gap:.2f} %",
                  f"{'':<{width}}  lower: {c.lower_how}",
                  f"{'':<{width}}  upper: {c.upper_how}"]
    lines += [f"{name:<{width}}  n/a ({why})" for name, why in refused.items()]
    return "\n".join(lines)


def answers_json(mission: m.Mission, horizon_seconds: float,
                 certificates: dict[str, Certificate], refused: dict[str, str]) -> dict:
    """`--json` of `--engine bounded`."""
    steps = next(iter(certificates.values())).horizon_steps
    return {"model": mission.name, "file": mission.source, "engine": "bounded",
            "variant": WORLD.name, "horizon_seconds": horizon_seconds, "horizon_steps": steps,
            "intervals": {name: c.as_dict() for name, c in certificates.items()},
            "not_applicable": refused}
