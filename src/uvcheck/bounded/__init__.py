"""The bounded engine: a certified interval [lower, upper] on the I-AD-FN optimum where the
exact model is out of reach (docs/bounds.md).

- upper: the one-price Lagrangian bound of the per-location problems
  (`compiler.relaxation` builds them from the mission, `engine.weakly_coupled` solves them),
  valid for every policy of the I-AD-FN semantics;
- lower: the exact value in the I-AD-FN world of real policies (the I-AD-TSP policy, the
  baseline, stopping at once), computed over the states each reaches
  (`execution.forward`), never a simulated mean.

Its answers are the exact engine's `uvcheck.answers.Answer`, with `value` None (the optimum
is not known, only the interval) and `lower`/`upper` saying how each side was obtained.

>>> from uvcheck.api import load
>>> answer = certify(load("models/uv_tiny.uvm"), 12)
>>> round(answer.lower.value, 6), round(answer.upper.value, 3), answer.name
(6.3, 7.5, 'max_reward')
"""
from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable

from uvcheck.answers import Answer, Bound
from uvcheck.compiler import model as m
from uvcheck.compiler.checker import check_property
from uvcheck.compiler.parser import parse_property
from uvcheck.compiler.relaxation import relaxation
from uvcheck.compiler.variants import WORLD, Variant
from uvcheck.engine.weakly_coupled import one_price_bound, time_indexed_bound
from uvcheck.errors import UsageError, parameter
from uvcheck.vocabulary import Direction, PathOperator, QueryKind

__all__ = ["COVERED_QUERY", "answers", "certify", "check_variant", "covered"]

TOUR_POLICY = "I-AD-TSP"
PRICE_BLOCKS = 150  # at most this many time-indexed prices (blocks of ⌈H/150⌉ slots)
PRICE_ROUNDS = 60  # column-generation rounds of the time-indexed prices
COVERED_QUERY = 'R{"reward"}max=? [ F "end" ]'  # the one query the bound answers


def covered(prop: m.AnyProperty) -> str | None:
    """None if the bound answers `prop` (R{"reward"}max=? [ F "end" ]), else why not."""
    if (isinstance(prop, m.Property) and prop.kind is QueryKind.REWARD
            and prop.direction is Direction.MAX and prop.operator is PathOperator.EVENTUALLY
            and isinstance(prop.target, m.End)
            and prop.reward == "reward" and prop.bound is None and prop.threshold is None):
        return None
    return (f"the bounded engine answers {COVERED_QUERY} only (the mission's reward, "
            "maximised, to the end)")


def check_variant(variant: Variant | None) -> None:
    """UsageError unless `variant` is I-AD-FN (or not given): the bound is proved for it."""
    if variant is not None and variant != WORLD:
        raise UsageError(f"the bounded engine bounds the {WORLD} optimum only, not {variant} "
                         "(its proof uses free navigation, incremental steps and the "
                         "re-drawn difficulty)")


def certify(mission: m.Mission, horizon_steps: int, max_memory: int | None = None,
            progress: Callable[[str], None] | None = None,
            prop: m.Property | None = None) -> Answer:
    """The certified interval on the optimal expected reward of I-AD-FN at `horizon_steps`,
    as the answer to `prop` (default: COVERED_QUERY, named max_reward; `covered` says which
    properties it answers)."""
    timings: dict[str, float] = {}
    clock = time.perf_counter()
    lower = _best_policy(mission, horizon_steps, max_memory, progress)
    timings["lower"] = time.perf_counter() - clock
    clock = time.perf_counter()
    upper = _least_bound(mission, horizon_steps, lower.value, progress)
    timings["upper"] = time.perf_counter() - clock
    # both sides are exact up to float rounding, so a tie may come out a hair apart; more
    # than that would be a wrong bound, which must never be printed as one
    if upper.value < lower.value - 1e-9 * max(1.0, abs(lower.value)):
        raise RuntimeError(f"the upper bound {upper.value!r} is below a policy's value "
                           f"{lower.value!r}")
    if upper.value < lower.value:
        upper = Bound(lower.value, upper.how)
    return Answer(prop or _covered_query(mission), lower=lower, upper=upper, timings=timings)


def _covered_query(mission: m.Mission) -> m.AnyProperty:
    """COVERED_QUERY checked against `mission`, named as the API names its default."""
    return check_property(mission, parse_property(COVERED_QUERY, "<bounded engine>"),
                          "max_reward")


def _least_bound(mission: m.Mission, horizon_steps: int, floor: float,
                 progress: Callable[[str], None] | None) -> Bound:
    """The least of the one-price bound and the time-indexed bounds tried (each is one)."""
    problems = relaxation(mission, horizon_steps)
    one = one_price_bound(problems.locations, problems.budget, progress)
    first_slot = horizon_steps - problems.budget
    block = max(1, -(-horizon_steps // PRICE_BLOCKS))
    timed = time_indexed_bound(problems.locations, horizon_steps, first_slot, one.price, block,
                               PRICE_ROUNDS, floor=floor, progress=progress)
    where = (f"{len(problems.locations)} per-location problems, {problems.budget} slots any "
             "run can charge")
    if timed.upper < one.upper:
        return Bound(timed.upper, f"time-indexed prices, one per block of {block} slots, by "
                     f"column generation ({timed.prices_tried} price vectors tried, each a "
                     f"bound; one price: {one.upper:.10g}), {where}")
    return Bound(one.upper, f"one price λ = {one.price:.6g} per charged slot "
                 f"({one.prices_tried} prices tried, each a bound; time-indexed prices found "
                 f"none lower), {where}")


def _best_policy(mission: m.Mission, horizon_steps: int, max_memory: int | None,
                 progress: Callable[[str], None] | None) -> Bound:
    """The best exact world value of the tour policy, the baseline and stopping at once."""
    from uvcheck.execution.controllers import Baseline, TranslatedPolicy
    from uvcheck.execution.forward import forward_value
    from uvcheck.execution.policies import optimal_policy
    from uvcheck.execution.world import WorldModel

    world = WorldModel.of(mission, horizon_steps)
    if progress:
        progress(f"solving the {TOUR_POLICY} policy")
    tour = optimal_policy(mission, horizon_steps, Variant.parse(TOUR_POLICY), max_memory)
    candidates = [Bound(0.0, "stop at once")]
    for controller in (TranslatedPolicy(world, tour), Baseline(world)):
        if progress:
            progress(f"exact value of the {controller.description} in the {WORLD} world")
        value = forward_value(controller)
        candidates.append(Bound(value.reward, f"exact value of the {controller.description} "
                                f"in the {WORLD} world (forward over the states it reaches, "
                                f"at most {value.widest_layer:,} per time step)"))
    return max(candidates, key=lambda c: c.value)


# ---- answering a model's properties (the command line's `--engine bounded`) ----------------
def exact_only_options(**given) -> None:
    """UsageError if an option of the exact engine was given with the bounded one."""
    used = [name for name, value in given.items() if value]
    if used:
        raise UsageError(f"{parameter(used[0])} needs the exact engine, not "
                         f"{parameter('engine', 'bounded')}")


def answers(mission: m.Mission, horizon_steps: int, properties: tuple[m.AnyProperty, ...],
            asked: bool, max_memory: int | None = None,
            progress: Callable[[str], None] | None = None) -> dict[str, Answer]:
    """The answer to each property, by name: the certified interval where the bound covers
    it (one computation serves them all), else not applicable with the reason. UsageError
    if a property asked for on the command line (`asked`) is not covered, or none is."""
    refused = {p.name: why for p in properties if (why := covered(p)) is not None}
    if refused and asked or len(refused) == len(properties):
        name, why = next(iter(refused.items()))
        raise UsageError(f"{why}; property {name!r} is not")
    first = next(p for p in properties if p.name not in refused)
    assert isinstance(first, m.Property), "a covered property"
    found = certify(mission, horizon_steps, max_memory, progress, first)
    return {p.name: Answer(p, not_applicable=refused[p.name]) if p.name in refused
            else dataclasses.replace(found, prop=p) for p in properties}


def answers_text(found: dict[str, Answer]) -> str:
    """`max_reward  in [L, U]  gap g %`, with how each side was obtained."""
    width = max(len(name) for name in found)
    lines = []
    for name, a in found.items():
        if a.lower is None or a.upper is None:
            lines.append(f"{name:<{width}}  n/a ({a.not_applicable})")
            continue
        lines += [f"{name:<{width}}  in [{a.lower.value:.10g}, {a.upper.value:.10g}]  gap "
                  f"{100 * (a.gap or 0.0):.2f} %",
                  f"{'':<{width}}  lower: {a.lower.how}",
                  f"{'':<{width}}  upper: {a.upper.how}"]
    return "\n".join(lines)


def answers_json(mission: m.Mission, horizon_seconds: float, horizon_steps: int,
                 found: dict[str, Answer]) -> dict:
    """`--json` of `--engine bounded`: per covered property its interval, each side with how
    it was obtained; the others' reasons; how long each side took."""
    intervals, refused, timings = {}, {}, {}
    for name, a in found.items():
        if a.lower is None or a.upper is None:
            refused[name] = a.not_applicable
            continue
        intervals[name] = {"lower": {"value": a.lower.value, "how": a.lower.how},
                           "upper": {"value": a.upper.value, "how": a.upper.how},
                           "gap": a.gap}
        timings = a.timings
    return {"model": mission.name, "file": mission.source, "engine": "bounded",
            "variant": WORLD.name, "horizon_seconds": horizon_seconds,
            "horizon_steps": horizon_steps, "intervals": intervals,
            "not_applicable": refused, "timings_seconds": timings}
