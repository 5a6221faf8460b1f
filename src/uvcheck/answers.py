"""One typed answer per property: what a compiled model says about a checked property.

`answer(compiled, prop)` derives the property's engine query (or, for `multi(...)`, its two
objectives) once, solves it and returns an `Answer`: the optimal value at the initial state
with the interval it is known to lie in, the engine's solution, a threshold's verdict, a
multi-objective front or optimum, the exact rational value when asked for, or the reason
this planning model cannot answer the property (`uvcheck.errors.NotApplicable`).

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

__all__ = ["SWEEP", "Answer", "Bound", "Question", "answer", "answers", "question"]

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
      the optimum that decides it); for `multi(A, B)` the best A among the policies that
      meet B (NaN for a Pareto front, or when no policy meets B); None when not applicable,
      or when only an interval is known (the bounded engine, `uvcheck.bounded`).
    - `lower`, `upper`: the interval the optimum lies in, each with how it was obtained
      (both the value, `SWEEP`, from the exact engine; two sides from the bounded one).
    - `solution`: the engine's solution of a one-objective property.
    - `verdict`: whether a threshold property holds (as in PRISM: for every policy).
    - `front` (both objectives `=?`): the Pareto front's vertices, from the best A to the best
      B; `optimum` (B a threshold): one deterministic policy or the mixture of two.
    - `exact`: the value in rational arithmetic, when asked for.
    - `not_applicable`: why this planning model cannot answer the property.
    - `timings`: the seconds each side of a bounded engine's interval took.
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
    timings: dict[str, float] = field(default_factory=dict, compare=False)

    @property
    def name(self) -> str:
        return self.prop.name

    @property
    def gap(self) -> float | None:
        """(upper − lower) / upper, the interval's width relative to its top (0 when the top
        is 0); None without an interval."""
        if self.lower is None or self.upper is None:
            return None
        width = self.upper.value - self.lower.value
        return width / self.upper.value if self.upper.value > 0 else 0.0

    @property
    def is_multi(self) -> bool:
        return isinstance(self.prop, m.MultiProperty)

    @property
    def pareto(self) -> bool:
        """A multi-objective property with two `=?` objectives: its answer is a front."""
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
           progress: Progress | None = None) -> Answer:
    """The answer to `prop` on `compiled`. With `exact`, the value again in rational
    arithmetic (`engine.exact`: small models only); with `keep_policy`, the solution keeps
    its optimal choices; with `curve`, the value for every horizon 0..H
    (`TimedSolution.curve`)."""
    return _answered(compiled, question(compiled, prop), exact, keep_policy, curve, progress)


def answers(compiled: CompiledModel, properties: tuple[m.AnyProperty, ...], *,
            exact: bool = False, keep_policy: bool = False, curve: bool = False,
            progress: Callable[[str, int], None] | None = None) -> dict[str, Answer]:
    """The answer to each property, by name. With `exact`, the exact mode's size limit is
    checked for every property before any solve (TooLargeForExact at once, not after the
    float solves); `progress(name, steps done)`."""
    questions = [question(compiled, prop) for prop in properties]
    if exact:
        from uvcheck.engine.exact import check_fits
        for asked in questions:
            if asked.query is not None:  # a multi optimum is exact from the float policies
                check_fits(compiled.mdp, asked.query)
    return {asked.prop.name: _answered(compiled, asked, exact, keep_policy, curve,
                                       _named(progress, asked.prop.name))
            for asked in questions}


def _named(progress, name: str) -> Progress | None:
    return None if progress is None else (lambda done: progress(name, done))


def _answered(compiled: CompiledModel, asked: Question, exact: bool, keep_policy: bool,
              curve: bool, progress: Progress | None) -> Answer:
    prop = asked.prop
    if asked.not_applicable is not None:
        return Answer(prop, not_applicable=asked.not_applicable)
    if asked.query is None:
        return _multi_answer(compiled, asked, exact)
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


def _multi_answer(compiled: CompiledModel, asked: Question, exact: bool) -> Answer:
    """`multi(A, B)`: the front (both `=?`), else the best A among the policies that meet B
    and, with A a threshold too, whether one policy meets both."""
    from uvcheck.engine.multi import constrained_optimum, pareto_front
    prop, objectives = asked.prop, list(asked.objectives)
    assert isinstance(prop, m.MultiProperty), "a multi-objective question"
    first, second = prop.objectives
    if second.threshold is None:
        return Answer(prop, math.nan,
                      front=tuple(pareto_front(compiled.mdp, objectives, asked.home)))
    optimum = constrained_optimum(compiled.mdp, objectives, second.threshold.value, asked.home)
    value = math.nan if optimum is None else optimum.values[0]
    verdict = None
    if first.threshold is not None:
        verdict = optimum is not None and first.threshold.holds(value)
    rational = None
    if exact and optimum is not None:
        rational = _exact_optimum(compiled, asked, optimum)
    return Answer(prop, value, verdict=verdict, optimum=optimum, exact=rational)


def _exact_optimum(compiled: CompiledModel, asked: Question, optimum: Mixture):
    """The optimum of a constrained query in rational arithmetic: the policies the float
    search found, evaluated exactly, mixed with the weight that meets the bound exactly."""
    from uvcheck.engine.exact import rational, solve_exact
    from uvcheck.engine.multi import objective_query

    def values(vertex):
        return [solve_exact(compiled.mdp, objective_query(o, asked.home), policy=vertex.policy)
                .initial_value for o in asked.objectives]

    low = values(optimum.first)
    if optimum.first is optimum.second or optimum.weight >= 1.0:
        return low[0]
    high = values(optimum.second)
    assert isinstance(asked.prop, m.MultiProperty), "a multi-objective question"
    threshold = asked.prop.objectives[1].threshold
    assert threshold is not None, "a constrained query"
    bound = rational(threshold.value)
    weight = (high[1] - bound) / (high[1] - low[1])
    return weight * low[0] + (1 - weight) * high[0]
