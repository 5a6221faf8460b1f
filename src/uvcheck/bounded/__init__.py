"""The bounded engine: a certified interval [lower, upper] on the I-AD-FN optimum where the
exact model is out of reach (docs/bounds.md).

- upper: the least of the Lagrangian bounds (one price, time-indexed prices) of the
  per-location problems of two accountings, the plain one and the exit variant
  (`compiler.relaxation` builds them from the mission, `engine.weakly_coupled` solves them),
  and of the exit variant with each dead-end aisle's locations solved as one problem
  (`engine.groups`), each valid for every policy of the I-AD-FN semantics;
- lower: the exact value in the I-AD-FN world of real policies (the I-AD-TSP policy, the
  baseline, stopping at once, and the focused search's policy, `search.py`), computed over
  the states each reaches (`execution.forward`), never a simulated mean.

It answers with the typed `uvcheck.answers.Answer`: no value, the interval in `lower` and
`upper` (each with how it was obtained), and in `certified` the horizon, the seconds each
side took and the focused search with its policy.

>>> from uvcheck.api import load
>>> answer = certify(load("models/uv_tiny.uvm"), 12, max_states=0)
>>> round(answer.lower.value, 6), round(answer.upper.value, 3), answer.value
(6.3, 7.5, None)
>>> answer = certify(load("models/uv_tiny.uvm"), 12)  # the search closes it
>>> round(answer.lower.value, 6), round(answer.upper.value, 6), answer.certified.states_expanded
(6.3, 6.3, 4)
"""
from __future__ import annotations

import re
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

from uvcheck.answers import Answer, Bound, Certification, FocusedSearch
from uvcheck.compiler import model as m
from uvcheck.compiler.checker import UNIT_SECONDS
from uvcheck.compiler.relaxation import Relaxation, relaxation
from uvcheck.compiler.variants import WORLD, Variant
from uvcheck.engine.groups import GroupProblems
from uvcheck.engine.weakly_coupled import PriceBound, one_price_bound, time_indexed_bound
from uvcheck.errors import UsageError, parameter
from uvcheck.vocabulary import Direction, PathOperator, QueryKind

from .search import SearchResult

__all__ = ["REWARD_QUERY", "SearchBudget", "answers", "certify", "check_variant", "covered",
           "interval_json", "receding_controller", "search_budget", "searched_policy"]

TOUR_POLICY = "I-AD-TSP"
PRICE_BLOCKS = 150  # at most this many time-indexed prices (blocks of ⌈H/150⌉ slots)
PRICE_ROUNDS = 40  # column-generation rounds of the time-indexed prices (three bounds each)
# more rounds with the groups solved jointly (three bounds each), at most GROUP_ROUNDS and
# as many as fit GROUP_WORK cell-slots of the groups' tables (members × combinations × H)
GROUP_ROUNDS, GROUP_WORK = 12, 10**8
SEARCH_STATES = 5_000  # states the focused search expands at most, unless told otherwise
REWARD_QUERY = 'R{"reward"}max=? [ F "end" ]'  # the one query the bound answers (`covered`)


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
            progress: Callable[[str], None] | None = None, max_states: int = SEARCH_STATES,
            gap: float = 0.0, time_limit: float | None = None) -> Answer:
    """The answer to REWARD_QUERY (named max_reward) with the certified interval on the
    optimal expected reward of I-AD-FN at `horizon_steps`: the known policies and the
    Lagrangian bound, then the focused search from the start (at most `max_states` states
    expanded, until the relative gap is at most `gap` or `time_limit` seconds have passed),
    which may raise L and lower U."""
    timings: dict[str, float] = {}
    clock = time.perf_counter()
    (lower, lower_how), tour, sections = _best_policy(mission, horizon_steps, max_memory,
                                                      progress)
    timings["lower"] = time.perf_counter() - clock
    clock = time.perf_counter()
    prices = _prices(mission, horizon_steps, lower, progress)
    timings["upper"] = time.perf_counter() - clock
    upper, upper_how = prices.upper()
    searched = None
    plain = prices.plain
    if plain.timed.slot_prices is not None:  # (a mission with a task and a step of time)
        clock = time.perf_counter()
        # the bound from every state is the plain accounting's (docs/bounds.md), at the
        # slot prices fitted to it
        searched, value = _search(mission, horizon_steps, plain.problems,
                                  plain.timed.slot_prices, tour, max_states, gap,
                                  time_limit, progress, (lower, upper))
        timings["search"] = time.perf_counter() - clock
    if searched is not None and searched.expanded:
        if value > lower:
            lower, lower_how = value, (
                f"exact value of the {searched.policy.description} in the {WORLD} world "
                f"(forward over the states it reaches)")
        if searched.upper < upper:
            upper, upper_how = searched.upper, (
                f"the bound from every state, backed up over the {searched.expanded:,} "
                f"states searched; at the start alone: {upper:.10g} ({upper_how})")
    # both sides are exact up to float rounding, so a tie may come out a hair apart; more
    # than that would be a wrong bound, which must never be printed as one
    if upper < lower - 1e-9 * max(1.0, abs(lower)):
        raise RuntimeError(f"the upper bound {upper!r} is below a policy's value {lower!r}")
    return _certified(Bound(lower, lower_how), Bound(max(upper, lower), upper_how),
                      Certification(horizon_steps, timings, _focused(searched, sections)))


def _certified(lower: Bound, upper: Bound, certification: Certification) -> Answer:
    """The answer to REWARD_QUERY: the interval, no value (unknown within it)."""
    prop = m.Property("max_reward", QueryKind.REWARD, Direction.MAX, m.End(), "reward",
                      REWARD_QUERY)
    return Answer(prop, lower=lower, upper=upper, certified=certification)


def _focused(searched: SearchResult | None, sections) -> FocusedSearch | None:
    """What the answer keeps of the focused search: its policy and what it spent (its own
    interval at the start is in the answer's bounds wherever it is the better one). Where
    the better section tour is worth more than the searched policy, the policy kept is that
    section tour from the start (a searched policy of no rows of its own)."""
    from uvcheck.execution.controllers import SearchedPolicy

    if searched is None:
        return None
    policy = searched.policy
    section_tour, value = sections if sections is not None else (None, -1.0)
    if section_tour is not None and (policy.value is None or value > policy.value):
        policy = SearchedPolicy(section_tour.world, [], [], [], [], [], section_tour,
                                f"{section_tour.description}, from the start", value)
    return FocusedSearch(policy, searched.expanded, searched.known, searched.rounds,
                         searched.stopped)


@dataclass(frozen=True)
class _Accounting:
    """One accounting's per-location problems and its bounds: the one-price bound, the
    time-indexed one (with its best slot prices) and, where it has groups, the bound with
    them solved jointly at prices fitted to them."""

    exits: bool  # the exit variant
    problems: Relaxation
    one_price: PriceBound
    timed: PriceBound
    grouped: PriceBound | None = None

    @property
    def charges(self) -> str:
        """What the accounting charges, as the upper line names it."""
        if self.exits:
            charged = ("entries, services and the exits of dead-end regions"
                       f" ({self.problems.owed} slots owed at most)")
        else:
            charged = "entries and services"
        gateway = sum(loc.gateway for loc in self.problems.locations)
        if gateway:
            charged += f" plus {gateway:.4g} slots of first entries into gateways"
        return charged

    @property
    def least(self) -> PriceBound:
        """The lowest of its bounds (the first on a tie)."""
        found = (self.one_price, self.timed) + ((self.grouped,) if self.grouped else ())
        return min(found, key=lambda b: b.upper)

    def groups_text(self) -> str:
        """The groups, as the upper line names them."""
        sizes = [len(members) for members in self.problems.grouped]
        aisles = "1 dead-end aisle" if len(sizes) == 1 else f"{len(sizes)} dead-end aisles"
        each = (f"{sizes[0]} locations" if len(sizes) == 1 else f"{min(sizes)} each"
                if min(sizes) == max(sizes) else f"{min(sizes)} to {max(sizes)} each")
        return f"the locations of {aisles} solved jointly ({each})"


@dataclass(frozen=True)
class _Prices:
    """The bounds of both accountings, the plain one and the exit variant, each priced with
    one price and with time-indexed prices (one per block of `block` slots)."""

    accountings: tuple[_Accounting, ...]  # the plain accounting first
    block: int

    @property
    def plain(self) -> _Accounting:
        return self.accountings[0]

    def upper(self) -> tuple[float, str]:
        """The least bound of all, and the upper line's sentence: its prices, its
        accounting and the other accounting's least bound."""
        best = min(self.accountings, key=lambda a: a.least.upper)
        least, problems = best.least, best.problems
        if least is best.grouped:
            how = (f"{best.groups_text()} at the best of {least.prices_tried} price "
                   f"vectors, each a bound (the per-location problems' best time-indexed "
                   f"prices, one per block of {self.block} slots, the one price and "
                   f"{least.prices_tried - 2} fitted to the groups by column generation; the "
                   f"per-location problems alone: {best.timed.upper:.10g} at theirs, "
                   f"{best.one_price.upper:.10g} at one price)")
        elif least is best.timed:
            how = (f"time-indexed prices, one per block of {self.block} slots, by column "
                   f"generation ({least.prices_tried} price vectors tried, each a bound; one "
                   f"price: {best.one_price.upper:.10g})")
        else:
            how = (f"one price λ = {least.price:.6g} per charged slot ({least.prices_tried} "
                   f"prices tried, each a bound; time-indexed prices found none lower)")
        how += (f", {len(problems.locations)} per-location problems charged {best.charges}, "
                f"{problems.budget} slots any run can charge")
        for other in self.accountings:
            if other is not best:
                jointly = (f", with {other.groups_text()}" if other.least is other.grouped
                           else "")
                how += (f"; charging {other.charges} instead{jointly}: "
                        f"{other.least.upper:.10g} at best")
        return least.upper, how


def _prices(mission: m.Mission, horizon_steps: int, floor: float = 0.0,
            progress: Callable[[str], None] | None = None,
            exits: tuple[bool, ...] = (False, True)) -> _Prices:
    """The one-price and the time-indexed bounds of each accounting in `exits` (False: the
    plain one, True: the exit variant); every bound of either is valid, so the answer is
    the least of them all. Neither accounting's bound is always the lower one
    (docs/bounds.md), so both are priced in full."""
    block = max(1, -(-horizon_steps // PRICE_BLOCKS))
    accountings = []
    for charges_exits in exits:
        problems = relaxation(mission, horizon_steps, charges_exits)
        one = one_price_bound(problems.locations, problems.budget + problems.owed, progress)
        if progress:
            progress("time-indexed prices of the "
                     + ("exit variant" if charges_exits else "plain accounting"))
        timed = time_indexed_bound(problems.locations, horizon_steps,
                                   horizon_steps - problems.budget, one.price, block,
                                   PRICE_ROUNDS, floor=floor, owed=problems.owed,
                                   progress=progress, **_joint(problems, horizon_steps))
        accountings.append(_Accounting(charges_exits, problems, one, timed, timed.jointly))
    return _Prices(tuple(accountings), block)


def _joint(problems: Relaxation, horizon_steps: int) -> dict:
    """The groups as the time-indexed bound's joint problems (docs/bounds.md, "Aisles solved
    jointly"), their prices fitted in up to `GROUP_ROUNDS` more rounds (fewer where the
    groups' tables are large: `GROUP_WORK`); none without groups."""
    if not problems.groups:
        return {}
    work = 3 * horizon_steps * sum(len(g.tops) * g.combinations for g in problems.groups)
    return dict(joint=GroupProblems.of(problems.groups, problems.grouped,
                                       len(problems.locations), horizon_steps),
                joint_rounds=min(GROUP_ROUNDS, GROUP_WORK // work))


def receding_controller(mission: m.Mission, horizon_steps: int, states: int,
                        max_memory: int | None = None):
    """The receding-horizon controller (`search.RecedingSearch`) of `mission`'s I-AD-FN
    world: the bounds' tables made once (the time-indexed prices, the tour's policy), then a
    focused search of at most `states` states from each state it decides in."""
    from uvcheck.execution.controllers import TourFromAnywhere, TranslatedPolicy
    from uvcheck.execution.policies import optimal_policy
    from uvcheck.execution.world import WorldModel

    from .search import RecedingSearch, state_upper

    plain = _prices(mission, horizon_steps, exits=(False,)).plain
    problems, timed = plain.problems, plain.timed
    if timed.slot_prices is None:
        raise UsageError("the receding-horizon search has nothing to plan here: no task can "
                         "be served within the bound")
    world = WorldModel.of(mission, horizon_steps)
    tour = optimal_policy(mission, horizon_steps, Variant.parse(TOUR_POLICY), max_memory)
    return RecedingSearch(state_upper(mission, horizon_steps, problems, timed.slot_prices),
                          TourFromAnywhere(TranslatedPolicy(world, tour)), states)


def searched_policy(answer: Answer):
    """The focused search's policy of a bounded answer (`execution.controllers.
    SearchedPolicy`, its exact value in `value`), for a policy file."""
    search = None if answer.certified is None else answer.certified.search
    if search is None:
        raise UsageError("the bounded engine has no policy to write here: no task can be "
                         "served within the bound")
    return search.policy


def _search(mission: m.Mission, horizon_steps: int, problems, slot_prices, tour,
            max_states: int, gap: float, time_limit: float | None,
            progress: Callable[[str], None] | None, known: tuple[float, float]):
    """The focused search from the start, handing over to the tour's controller at its
    frontier (`TourFromAnywhere`), and its policy's exact value by the forward pass (never
    the search's own backed-up estimate); `known`: the interval before it, which the gap
    is measured with too."""
    from uvcheck.execution.controllers import TourFromAnywhere
    from uvcheck.execution.forward import forward_value

    from .search import focused_search, state_upper

    if progress:
        progress("focused search from the start")
    bound = state_upper(mission, horizon_steps, problems, slot_prices)
    found = focused_search(tour.world, bound, TourFromAnywhere(tour), max_states, gap,
                           time_limit, progress, known=known)
    value = forward_value(found.policy).reward
    if abs(value - found.lower) > 1e-7 * max(1.0, abs(value)):
        raise RuntimeError(f"the searched policy's exact value {value!r} is not the search's "
                           f"lower bound {found.lower!r}")
    return found, value


def _best_policy(mission: m.Mission, horizon_steps: int, max_memory: int | None,
                 progress: Callable[[str], None] | None):
    """The best exact world value of the tour policy, the section tours, the baseline and
    stopping at once (with how it was made), the tour policy's controller (the focused
    search's fallback) and the best section tour with its value (None if none was solved)."""
    from uvcheck.execution.controllers import Baseline, TranslatedPolicy
    from uvcheck.execution.policies import optimal_policy
    from uvcheck.execution.world import WorldModel

    world = WorldModel.of(mission, horizon_steps)
    if progress:
        progress(f"solving the {TOUR_POLICY} policy")
    tour = TranslatedPolicy(world, optimal_policy(mission, horizon_steps,
                                                  Variant.parse(TOUR_POLICY), max_memory))
    candidates = [(0.0, "stop at once", None)]
    for controller in (tour, Baseline(world)):
        candidates.append(_valued(controller, progress))
    sections = None
    for controller in _section_tours(world, candidates[1][0], progress):
        candidates.append(_valued(controller, progress))
        if sections is None or candidates[-1][0] > sections[1]:
            sections = (controller, candidates[-1][0])
    value, how, _ = max(candidates, key=lambda c: c[0])
    return (value, how), tour, sections


def _valued(controller, progress):
    """(exact world value, how it was made, controller) by the forward pass."""
    from uvcheck.execution.forward import forward_value

    if progress:
        progress(f"exact value of the {controller.description} in the {WORLD} world")
    value = forward_value(controller)
    return (value.reward, f"exact value of the {controller.description} in the {WORLD} world "
            f"(forward over the states it reaches, at most {value.widest_layer:,} per time "
            "step)", controller)


def _section_tours(world, tour_value: float, progress):
    """The section tours of every cut, solved, except those whose levels within their caps
    are worth no more than the tour's value in all (they cannot beat it; this skips the
    long bounds, where a section's table affords too few levels)."""
    from uvcheck.compiler.sections import CUTS, section_tour
    from uvcheck.engine.section_tour import ceiling, solve
    from uvcheck.execution.section_tour import SectionTourPolicy

    seen = []
    for cut in CUTS:
        problem = section_tour(world.mission, world.horizon_steps, cut)
        if problem.members in seen or ceiling(problem.problem) <= tour_value:
            continue  # (the same sections as another cut's, or no better than the tour)
        seen.append(problem.members)
        if progress:
            progress(f"solving the section tour by {cut}")
        yield SectionTourPolicy(world, problem, solve(problem.problem, world.horizon_steps),
                                cut)


# ---- answering a model's properties (the command line's `--engine bounded`) ----------------
_AMOUNT = re.compile(r"^\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*(%|s|min|h)?\s*$")


@dataclass(frozen=True)
class SearchBudget:
    """How far the focused search may go: expanded states, target gap, time limit (s)."""

    states: int = SEARCH_STATES
    gap: float = 0.0
    time_limit: float | None = None


def search_budget(states: int | None = None, gap: str | float | None = None,
                  time_limit: str | float | None = None) -> SearchBudget:
    """The search's budget from the command line's words: `gap` a fraction (0.01) or a
    percentage (1%) of U, `time_limit` a time (90s, 5min; a bare number is seconds).

    >>> search_budget(gap="1%", time_limit="2min")
    SearchBudget(states=5000, gap=0.01, time_limit=120.0)
    """
    if states is not None and states < 0:
        raise UsageError(f"{parameter('states', states)} must be at least 0")
    fraction = None if gap is None else _amount(gap, "gap", {"%": 0.01, None: 1.0})
    if fraction is not None and fraction > 1:
        raise UsageError(f"{parameter('gap', gap)} must be at most 100 %")
    seconds = None if time_limit is None else _amount(time_limit, "time_limit",
                                                      {**UNIT_SECONDS, None: 1.0})
    return SearchBudget(SEARCH_STATES if states is None else states, fraction or 0.0, seconds)


def _amount(text: str | float, name: str, units: dict) -> float:
    """A non-negative number with one of `units` (None: none written), in the first unit."""
    match = _AMOUNT.match(str(text))
    if not match or match.group(2) not in units:
        written = ", ".join(u for u in units if u is not None)
        raise UsageError(f"{parameter(name, text)} is not a number with an optional unit "
                         f"{written}")
    return float(match.group(1)) * units[match.group(2)]


def exact_only_options(**given) -> None:
    """UsageError if an option of the exact engine was given with the bounded one."""
    used = [name for name, value in given.items() if value]
    if used:
        raise UsageError(f"{parameter(used[0])} needs the exact engine, not "
                         f"{parameter('engine', 'bounded')}")


def answers(mission: m.Mission, horizon_steps: int, properties: tuple[m.AnyProperty, ...],
            asked: bool, max_memory: int | None = None,
            progress: Callable[[str], None] | None = None,
            budget: SearchBudget = SearchBudget()) -> dict[str, Answer]:
    """The answer to each property, by name: the certified interval where the bound covers
    it (one computation serves them all), else not applicable with the reason; UsageError
    if a property asked for on the command line (`asked`) is not covered, or none is."""
    refused = {p.name: why for p in properties if (why := covered(p)) is not None}
    if refused and asked or len(refused) == len(properties):
        name, why = next(iter(refused.items()))
        raise UsageError(f"{why}; property {name!r} is not")
    certified = certify(mission, horizon_steps, max_memory, progress, budget.states,
                        budget.gap, budget.time_limit)
    return {p.name: Answer(p, not_applicable=refused[p.name]) if p.name in refused
            else replace(certified, prop=p) for p in properties}


def interval_json(answer: Answer) -> dict:
    """A certified answer's interval as `--json` gives it."""
    assert answer.lower is not None and answer.upper is not None, "a certified answer"
    assert answer.certified is not None, "a certified answer"
    return {"lower": answer.lower.value, "upper": answer.upper.value, "gap": answer.gap,
            "lower_how": answer.lower.how, "upper_how": answer.upper.how,
            "horizon_steps": answer.certified.horizon_steps,
            "states_expanded": answer.certified.states_expanded,
            "timings_seconds": answer.certified.timings}


def answers_text(found: dict[str, Answer]) -> str:
    """`max_reward  in [L, U]  gap g %`, with how each side was obtained; then the
    properties the bound does not answer."""
    width = max(len(name) for name in found)
    lines = []
    for name, a in found.items():
        if a.not_applicable is not None:
            continue
        assert a.lower is not None and a.upper is not None and a.certified is not None
        lines += [f"{name:<{width}}  in [{a.lower.value:.10g}, {a.upper.value:.10g}]  gap "
                  f"{100 * (a.gap or 0.0):.2f} %",
                  f"{'':<{width}}  lower: {a.lower.how}",
                  f"{'':<{width}}  upper: {a.upper.how}"]
        if (search := a.certified.search) is not None:
            lines.append(f"{'':<{width}}  search: {search.expanded:,} states expanded "
                         f"({search.known:,} met) in {search.rounds} rounds; stopped: "
                         f"{search.stopped}")
    lines += [f"{name:<{width}}  n/a ({a.not_applicable})" for name, a in found.items()
              if a.not_applicable is not None]
    return "\n".join(lines)


def answers_json(mission: m.Mission, horizon_seconds: float, horizon_steps: int,
                 found: dict[str, Answer]) -> dict:
    """`--json` of `--engine bounded`."""
    return {"model": mission.name, "file": mission.source, "engine": "bounded",
            "variant": WORLD.name, "horizon_seconds": horizon_seconds,
            "horizon_steps": horizon_steps,
            "intervals": {name: interval_json(a) for name, a in found.items()
                          if a.not_applicable is None},
            "not_applicable": {name: a.not_applicable for name, a in found.items()
                               if a.not_applicable is not None}}
