"""One typed answer per property: what a compiled model says about a checked property.

`answer(compiled, prop)` derives the property's engine query (or, for `multi(...)`, its two
objectives) once, solves it and returns an `Answer`: the optimal value at the initial state
with the interval it is known to lie in, the engine's solution, a threshold's verdict, a
multi-objective front or optimum, the exact rational value when asked for, or the reason
this planning model cannot answer the property (`uvcheck.errors.NotApplicable`).

The bounded engine (`uvcheck.bounded`) answers with the same `Answer`: no value, the
certified interval [lower, upper] with how each side was obtained, and how it was
certified (`Certification`: the horizon, the seconds each side took, the focused search
and its policy).

>>> from uvcheck.api import prepare
>>> job = prepare("models/uv_tiny.uvm", horizon="1min")
>>> found = answer(job.build(), job.properties[0])
>>> round(found.value, 4), found.lower.how
(6.3, 'sweep')
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from uvcheck.compiler import model as m
from uvcheck.compiler.build import CompiledModel
from uvcheck.engine.query import Query
from uvcheck.engine.sweep import TimedSolution, solve
from uvcheck.errors import NotApplicable

if TYPE_CHECKING:  # the multi-objective and exact engines load only when a query needs them
    from fractions import Fraction

    import numpy as np

    from uvcheck.engine.multi import Mixture, Objective, Vertex
    from uvcheck.execution.controllers import SearchedPolicy

__all__ = ["SWEEP", "Answer", "Bound", "Certification", "FocusedSearch", "Question", "answer",
           "answers", "question"]

# How a bound was obtained. The backward sweep over the time layers is exact up to float
# rounding, so its value is both bounds; a bounded engine gives two different ones.
SWEEP = "sweep"

Progress = Callable[[int], None]  # steps done, for a progress bar


@dataclass(frozen=True)
class Bound:
    """One end of the interval the optimum lies in, and how it was obtained (`SWEEP`, or a
    bounded engine's own word)."""

    value: float
    how: str


@dataclass(frozen=True)
class FocusedSearch:
    """The bounded engine's focused search from the start: its policy (a table over the
    states it expanded, the fixed tour elsewhere; its exact value in `policy.value`) and
    what it spent."""

    policy: SearchedPolicy = field(repr=False)
    expanded: int  # states expanded
    known: int  # states met (expanded and frontier)
    rounds: int
    stopped: str  # why it stopped


@dataclass(frozen=True)
class Certification:
    """How the bounded engine certified an interval: at `horizon_steps`, in the seconds
    `timings` gives per side ("lower", "upper", "search"), with the focused search where it
    ran (None where no task can be served within the bound)."""

    horizon_steps: int
    timings: dict[str, float] = field(default_factory=dict)
    search: FocusedSearch | None = None

    @property
    def states_expanded(self) -> int:
        return 0 if self.search is None else self.search.expanded


@dataclass(frozen=True)
class Question:
    """A property and what the engine needs to answer it, derived once: the query of a
    one-objective property, the objectives (and the home choices) of a `multi(...)` one,
    or the reason this planning model cannot answer it."""

    prop: m.AnyProperty
    query: Query | None = None
    objectives: tuple[Objective, ...] = ()
    home: np.ndarray | None = None
    not_applicable: str | None = None


@dataclass(frozen=True)
class Answer:
    """The answer to one property, with what applies to it.

    - `value`: the optimum at the initial state (in `Property.direction`; for a threshold,
      the optimum that decides it); for `multi(A, B, ...)` the best A among the policies
      that meet the others (NaN for a Pareto front, or when no policy meets them); None
      when not applicable, and from the bounded engine, which knows the interval only.
    - `lower`, `upper`: the interval the optimum lies in, each with how it was obtained
      (the sweep: both the value; the bounded engine: a real policy's exact value, and a
      bound on every policy); `gap` its width relative to the upper end.
    - `solution`: the engine's solution of a one-objective property.
    - `verdict`: whether a threshold property holds (as in PRISM: for every policy).
    - `front` (every objective `=?`): the Pareto front's vertices, from the best A (two
      objectives: to the best B); `optimum` (thresholds): one deterministic policy or the
      mixture of several, at most one per objective.
    - `exact`: the value in rational arithmetic, when asked for.
    - `not_applicable`: why this planning model cannot answer the property.
    - `notes`: what to tell the user beside it (the worker processes of a `multi` query
      cut to fit the memory budget).
    - `certified`: the bounded engine's `Certification` (its horizon, timings and search).
    """

    prop: m.AnyProperty
    value: float | None = None
    lower: Bound | None = None
    upper: Bound | None = None
    solution: TimedSolution | None = None
    verdict: bool | None = None
    front: tuple[Vertex, ...] = field(default=(), repr=False)
    optimum: Mixture | None = field(default=None, repr=False)
    exact: Fraction | float | None = None
    not_applicable: str | None = None
    notes: tuple[str, ...] = ()  # to show beside it (a multi query's workers cut by the budget)
    certified: Certification | None = field(default=None, repr=False)

    @property
    def name(self) -> str:
        return self.prop.name

    @property
    def gap(self) -> float | None:
        """(upper − lower) / upper: 0 for an exact value (and when upper is 0), None without
        an interval."""
        if self.lower is None or self.upper is None:
            return None
        low, high = self.lower.value, self.upper.value
        return 0.0 if low == high or not high > 0 else (high - low) / high

    @property
    def is_multi(self) -> bool:
        return isinstance(self.prop, m.MultiProperty)

    @property
    def pareto(self) -> bool:
        """A multi-objective property whose objectives are all `=?`: its answer is a front."""
        return isinstance(self.prop, m.MultiProperty) and all(
            o.threshold is None for o in self.prop.objectives)

    @property
    def decided_by(self) -> str | None:
        """What decides a one-objective threshold property's verdict, e.g. "Pmin" for
        `P>=0.9 [ ... ]` (it holds for every policy if it holds for the worst)."""
        if self.is_multi or self.prop.threshold is None:
            return None
        return f"{self.prop.kind}{self.prop.direction}"


def question(compiled: CompiledModel, prop: m.AnyProperty) -> Question:
    """What the engine needs to answer `prop` on `compiled`, or why it cannot."""
    try:
        if isinstance(prop, m.MultiProperty):
            objectives, home = compiled.objectives(prop)
            return Question(prop, objectives=tuple(objectives), home=home)
        return Question(prop, query=compiled.query(prop))
    except NotApplicable as err:
        return Question(prop, not_applicable=err.message)


def answer(compiled: CompiledModel, prop: m.AnyProperty, *, exact: bool = False,
           keep_policy: bool = False, curve: bool = False,
           progress: Progress | None = None, multi_precision: float | None = None) -> Answer:
    """The answer to `prop` on `compiled`. With `exact`, the value again in rational
    arithmetic (`engine.exact`: small models only); with `keep_policy`, the solution keeps
    its optimal choices; with `curve`, the value for every horizon 0..H
    (`TimedSolution.curve`); `multi_precision` that of a multi-objective search (a front's,
    `engine.multi.pareto_front`, and an optimum's of three or more objectives,
    `engine.multi.constrained_optimum`; None: their defaults)."""
    return _answered(compiled, question(compiled, prop), exact, keep_policy, curve, progress,
                     multi_precision, None, None)


def answers(compiled: CompiledModel, properties: tuple[m.AnyProperty, ...], *,
            exact: bool = False, keep_policy: bool = False, curve: bool = False,
            progress: Callable[[str, int], None] | None = None,
            multi_precision: float | None = None, workers: int | None = None,
            max_memory: int | None = None) -> dict[str, Answer]:
    """The answer to each property, by name. With `exact`, the exact mode's size limit is
    checked for every property before any solve (TooLargeForExact at once, not after the
    float solves); `progress(name, steps done)`. A `multi` query sweeps in `workers`
    processes (None: `engine.multi.default_workers`), as many as fit in `max_memory`
    (`compiler.guard.guard_workers`)."""
    questions = [question(compiled, prop) for prop in properties]
    if exact:
        from uvcheck.engine.exact import check_fits
        for asked in questions:
            if asked.query is not None:  # a multi optimum is exact from the float policies
                check_fits(compiled.mdp, asked.query)
    return {asked.prop.name: _answered(compiled, asked, exact, keep_policy, curve,
                                       _named(progress, asked.prop.name), multi_precision,
                                       workers, max_memory)
            for asked in questions}


def _named(progress, name: str) -> Progress | None:
    return None if progress is None else (lambda done: progress(name, done))


def _answered(compiled: CompiledModel, asked: Question, exact: bool, keep_policy: bool,
              curve: bool, progress: Progress | None, multi_precision: float | None,
              workers: int | None, max_memory: int | None) -> Answer:
    prop = asked.prop
    if asked.not_applicable is not None:
        return Answer(prop, not_applicable=asked.not_applicable)
    if asked.query is None:
        return _multi_answer(compiled, asked, exact, multi_precision, workers, max_memory)
    solution = solve(compiled.mdp, asked.query, keep_policy=keep_policy, progress=progress,
                     initial_by_layer=curve)
    value = solution.initial_value
    verdict = None if prop.threshold is None else prop.threshold.holds(value)
    rational = None
    if exact:
        from uvcheck.engine.exact import solve_exact
        rational = solve_exact(compiled.mdp, asked.query).initial_value
    return Answer(prop, value, Bound(value, SWEEP), Bound(value, SWEEP), solution, verdict,
                  exact=rational)


def _multi_answer(compiled: CompiledModel, asked: Question, exact: bool,
                  precision: float | None, workers: int | None,
                  max_memory: int | None) -> Answer:
    """`multi(A, B, ...)`: the front (all `=?`), else the best A among the policies that
    meet the others' thresholds and, with A a threshold too, whether one policy meets all.
    The sweeps run in `workers` processes, as many as fit in `max_memory`."""
    from uvcheck.compiler.guard import guard_workers
    from uvcheck.engine.multi import (
        CONSTRAINED_PRECISION,
        PARETO_PRECISION,
        constrained_optimum,
        pareto_front,
    )
    prop, objectives = asked.prop, list(asked.objectives)
    assert isinstance(prop, m.MultiProperty), "a multi-objective question"
    first, *others = prop.objectives
    workers, note = guard_workers(compiled.mdp, workers, max_memory, objectives)
    notes = () if note is None else (note,)
    if all(o.threshold is None for o in prop.objectives):
        front = pareto_front(compiled.mdp, objectives, asked.home, workers=workers,
                             precision=precision or PARETO_PRECISION)
        return Answer(prop, math.nan, front=tuple(front), notes=notes)
    bounds = [o.threshold.value for o in others if o.threshold is not None]
    optimum = constrained_optimum(compiled.mdp, objectives, bounds, asked.home,
                                  workers=workers, precision=precision or CONSTRAINED_PRECISION)
    value = math.nan if optimum is None else optimum.values[0]
    verdict = None
    if first.threshold is not None:
        verdict = optimum is not None and first.threshold.holds(value)
    rational = None
    if exact and optimum is not None:
        rational = _exact_optimum(compiled, asked, optimum)
    return Answer(prop, value, verdict=verdict, optimum=optimum, exact=rational, notes=notes)


def _exact_optimum(compiled: CompiledModel, asked: Question, optimum: Mixture):
    """The optimum of a constrained query in rational arithmetic: the policies the float
    search found, evaluated exactly, mixed with the weights that meet the bounds exactly
    (two policies: the weight of the bound; more: the float search's weights, as
    fractions); None where a policy needs the product's memory (no policy over states)."""
    from fractions import Fraction

    from uvcheck.engine.exact import rational, solve_exact
    from uvcheck.engine.multi import objective_query
    if any(v.policy.ndim != 2 for v in optimum.vertices):
        return None

    def values(vertex):
        return [solve_exact(compiled.mdp, objective_query(o, asked.home), policy=vertex.policy)
                .initial_value for o in asked.objectives]

    if optimum.deterministic:
        return values(optimum.vertices[0])[0]
    evaluated = [values(v) for v in optimum.vertices]
    if len(evaluated) == 2 and len(asked.objectives) == 2:
        low, high = evaluated
        assert isinstance(asked.prop, m.MultiProperty), "a multi-objective question"
        threshold = asked.prop.objectives[1].threshold
        assert threshold is not None, "a constrained query"
        bound = rational(threshold.value)
        weight = (high[1] - bound) / (high[1] - low[1])
        return weight * low[0] + (1 - weight) * high[0]
    return sum(Fraction(w) * v[0] for w, v in zip(optimum.weights, evaluated))
