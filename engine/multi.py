"""Several objectives at once: Pareto fronts and constrained optima by weighted sums on the
sweep.

An objective linear in the run — the reward it earns (per choice, paid when the choice
finishes within the horizon, as in `sweep`) plus the value of the end state the run stops in
(`end`, or `home` after a home choice) — adds up with others into one query of the same
backward sweep (`Query.terminal`); a reachability objective (`F`, `U`, time-bounded) needs
the product with a flag per such objective (`engine.weighted`), one sweep of it. Either way
a weighted sum's optimal deterministic policy is a *vertex* of the set of values that
policies achieve. That set is convex (a policy that tosses a coin at the start between two
policies achieves the mix of their values); of two objectives, its upper-right boundary —
the Pareto front — is the polyline through the vertices. They are found by the dichotomic
method: between two known vertices, the weights normal to the segment joining them either
give a vertex beyond the segment, or prove that it lies on the front. Each vertex costs one
sweep and one evaluation (a segment shown to be on the front, one sweep), so this scales
with the sweep (no linear program over the states). A front
stops being refined where it is within a stated precision (`pareto_front`: relative to each
objective's magnitude, and no finer than Storm's default): the exact front of a long mission
has hundreds of vertices a fraction of a unit apart. A vertex's weights also bound the
front (no policy does better for them), so the front between two vertices lies in the
triangle under their two bounding lines; where that triangle is within the precision, the
segment is settled without a sweep.

Once a segment's two vertices are known, its search depends on nothing else, so the segments'
sweeps run in a few worker processes at once (`default_workers`; forked, so they share the
model's matrices, each sweeping in its own scratch; threads would serialise on the
interpreter's lock between the sweep's numpy calls). Which segments need a sweep, and the
count of sweeps against the budget, are decided here as the results come; the vertices are
put in order at the end, so the front, its numbers and the sweeps it takes are the same
whatever the number of workers and their timing.

A constrained optimum — the best first objective with the second at least (or at most) a
bound — lies on the front: at a vertex, or on a segment, where it mixes the segment's two
deterministic policies with a weight (`Mixture`).

Three or more objectives are searched by weight vectors and linear programs (`_Polytope`):
the vertices found bound the achievable set from below, their weights' half-spaces from
above, until the two are within the precision; an optimum mixes at most one vertex per
objective.

Values are kept in the user's units; `sense` (+1 to maximise, -1 to minimise) orients them
so that the front is the upper-right one.
"""
from __future__ import annotations

import functools
import multiprocessing
import os
import sys
import threading
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Executor, Future, ProcessPoolExecutor, wait
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Concatenate, ParamSpec, TypeVar

import numpy as np

from uvcheck.errors import BudgetError
from uvcheck.vocabulary import Direction, QueryKind

from .query import END, Query, StepBound
from .sweep import evaluate, share_before_forking, shared_sweeps, solve
from .timed import TimedMDP
from .weighted import Reach, WeightedSum, memoryless, sweep_weighted

__all__ = ["Mixture", "Objective", "Vertex", "constrained_optimum", "default_workers",
           "flagged", "objective_query", "objective_value", "pareto_front", "weighted_optimum",
           "without_memory"]

# The other objective's weight when one is optimised: it only breaks ties among the optima.
TIE_WEIGHT = 1e-9
MAX_SWEEPS = 1000  # weighted sweeps of one query (a front has at most about as many vertices)
# A Pareto front's precision (`pareto_front`): relative to each objective's magnitude, or
# Storm's default precision (absolute; Storm measures it in the plane) where that is larger.
PARETO_PRECISION = 1e-6
STORM_PRECISION = 1e-4


@dataclass(frozen=True, eq=False)
class Objective:
    """One objective: `reward` per choice (None: none) paid for the choices that finish by
    step `upper` (None: the horizon), plus `end` or `home` for the end state the run stops
    in — linear in the run — or, with `reach`, the probability of a reachability query
    (kind P: `F`, `U`, time-bounded, or a `G` as its complement), which the weighted sweep
    tracks with a flag (`engine.weighted`); `sense` +1 (maximise) or -1 (minimise)."""

    reward: np.ndarray | None
    end: float
    home: float
    sense: float = 1.0
    upper: int | None = None
    reach: Query | None = None

    @property
    def linear(self) -> bool:
        """Whether a weighted sum with it is one query of the plain sweep (`Query.terminal`)."""
        return self.reach is None and self.upper is None


@dataclass(frozen=True, eq=False)
class Vertex:
    """A deterministic policy and its values, one per objective: `policy[τ, c]` (local
    choices), or `policy[flags, τ, c]` where some objective needs the product's flags
    (`engine.weighted`)."""

    values: tuple[float, ...]
    policy: np.ndarray
    weights: tuple[float, ...]


@dataclass(frozen=True, eq=False)
class Mixture:
    """Follow `vertices[i]` with probability `weights[i]` (one draw, at the start; the
    weights sum to 1): its values are the mix of theirs. At most one vertex per objective."""

    vertices: tuple[Vertex, ...]
    weights: tuple[float, ...]

    @property
    def values(self) -> tuple[float, ...]:
        mixed = np.zeros(len(self.vertices[0].values))
        for vertex, weight in zip(self.vertices, self.weights):
            mixed += weight * np.asarray(vertex.values)
        return tuple(float(v) for v in mixed)

    @property
    def deterministic(self) -> bool:
        return len(self.vertices) == 1


def _two(first: Vertex, second: Vertex, weight: float) -> Mixture:
    """`first` with probability `weight`, else `second` (one vertex where that is all)."""
    if first is second or weight >= 1.0:
        return Mixture((first,), (1.0,))
    if weight <= 0.0:
        return Mixture((second,), (1.0,))
    return Mixture((first, second), (weight, 1.0 - weight))


def _query(objectives, weights, home_choices) -> Query:
    """max Σ w_i · sense_i · objective_i as one sweep query (linear objectives only)."""
    reward = None
    end = home = 0.0
    for objective, weight in zip(objectives, weights):
        factor = weight * objective.sense
        if objective.reward is not None and factor:
            reward = factor * objective.reward if reward is None else \
                reward + factor * objective.reward
        end += factor * objective.end
        home += factor * objective.home
    return Query(QueryKind.REWARD, Direction.MAX, END, reward, terminal=(end, home),
                 home_choices=home_choices)


def _weighted(objectives, weights, horizon: int) -> WeightedSum:
    """max Σ w_i · sense_i · objective_i for the product sweep: every reachability
    objective keeps its flag, even at weight 0 (a policy of the product has them all)."""
    gains: dict[int, np.ndarray] = {}
    end = home = constant = 0.0
    reaches = []
    for objective, weight in zip(objectives, weights):
        factor = weight * objective.sense
        if objective.reach is not None:
            query = objective.reach
            if query.complement:  # G: 1 - P[F !phi]
                reaches.append(Reach(query.dual(), -factor))
                constant += factor
            else:
                reaches.append(Reach(query, factor))
            continue
        if objective.reward is not None and factor:
            upper = horizon if objective.upper is None else min(horizon, objective.upper)
            gains[upper] = gains.get(upper, 0.0) + factor * objective.reward
        end += factor * objective.end
        home += factor * objective.home
    return WeightedSum(tuple(gains.items()), end, home, tuple(reaches), constant)


def weighted_optimum(mdp: TimedMDP, objectives, weights, home_choices=None
                     ) -> tuple[float, np.ndarray]:
    """The optimum of Σ w_i · sense_i · objective_i and its deterministic policy: one query
    of the plain sweep where every objective is linear, else one sweep of the product."""
    if all(o.linear for o in objectives):
        solution = solve(mdp, _query(objectives, weights, home_choices), keep_policy=True)
        assert solution.policy is not None
        return solution.initial_value, solution.policy
    value, policy = sweep_weighted(mdp, _weighted(objectives, weights, mdp.horizon_steps),
                                   home_choices, keep_policy=True)
    assert policy is not None
    return value, policy


def objective_query(objective: Objective, home_choices=None) -> Query:
    """One objective as a query of the plain sweep (to evaluate a policy over (τ,
    configuration) of it): its reachability query, its reward by step `upper`, or the
    linear objective's own."""
    if objective.reach is not None:
        return objective.reach
    if objective.upper is not None:
        return Query(QueryKind.REWARD, Direction.MAX, END, objective.reward,
                     StepBound(0, objective.upper), home_choices=home_choices)
    return _query((objective,), (objective.sense,), home_choices)  # sense² = 1


def objective_value(mdp: TimedMDP, objective: Objective, policy: np.ndarray,
                    home_choices=None, objectives=None) -> float:
    """The value of one objective under a deterministic policy (the induced chain): by the
    plain sweep for a policy over (τ, configuration), else by the product's with the flags
    of `objectives` (all of the query's, `objective` among them)."""
    if policy.ndim == 2:
        query = objective_query(objective, home_choices)
        return evaluate(mdp, query, lambda tau: policy[tau]).initial_value
    assert objectives is not None, "a product policy is evaluated with its flags"
    weights = [o.sense if o is objective else 0.0 for o in objectives]  # sense² = 1
    value, _ = sweep_weighted(mdp, _weighted(objectives, weights, mdp.horizon_steps),
                              home_choices, policy=policy)
    return value


def flagged(objectives, horizon: int) -> tuple[Reach, ...]:
    """The reachability objectives the product keeps a flag for, in the order of the flags
    (bit i of a product policy's `flags`): those of `objectives` with a `reach`."""
    return _weighted(objectives, [1.0] * len(objectives), horizon).reaches


def without_memory(mdp: TimedMDP, objectives, policy: np.ndarray) -> np.ndarray:
    """`policy` over (τ, configuration): as it is, or a product policy that needs no
    memory on the states it reaches (`engine.weighted.memoryless`); else the product
    policy, unchanged."""
    if policy.ndim == 2:
        return policy
    flat = memoryless(mdp, flagged(objectives, mdp.horizon_steps), policy)
    return policy if flat is None else flat


def _oriented(objectives, vertex: Vertex) -> np.ndarray:
    return np.array([o.sense * v for o, v in zip(objectives, vertex.values)])


# Where a weighted sweep is less work than this (outcome entries × layers), the query stays
# in one process: forking the workers and handing back the policies cost about what the
# second core gains (measured on uv_tiny's Pareto query, idle cores: at 3 min, 0.24 M,
# 0.16 s either way; at 5 min, 3.9 M, 0.96 s with two workers, 1.57 s with one).
PARALLEL_WORK = 2**18


def default_workers(mdp: TimedMDP | None = None) -> int:
    """The worker processes a query's sweeps run in: two where the process may use two
    cores and forks safely (more would share the memory bandwidth that a sweep mostly waits
    on), one for a small model (`PARALLEL_WORK`). Only Linux forks here: on macOS a forked
    child can crash in system libraries that started threads (Python's own warning), and
    Windows cannot fork."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") \
        else os.cpu_count() or 1
    if not _can_fork():
        return 1
    if mdp is not None and mdp.outcomes.nnz * (mdp.horizon_steps + 1) < PARALLEL_WORK:
        return 1
    return min(2, cores)


def _can_fork() -> bool:
    return sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods()


class _InPlace(Executor):
    """One worker: each task runs when submitted, in the caller's process."""

    def submit(self, fn, /, *args, **kwargs) -> Future:
        future: Future = Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as failure:  # handed on by future.result(), as a worker would
            future.set_exception(failure)
        return future


# The search the forked workers run their sweeps of (set before they fork; one query's
# workers at a time).
_FORKED: _Search | None = None
_FORKING = threading.Lock()


def _in_worker(method: str, *args):
    """`method` of the search the worker was forked with."""
    assert _FORKED is not None, "a worker forked without its search"
    return getattr(_FORKED, method)(*args)


class _Workers:
    """Where the search's sweeps run: in place (one worker), or in forked processes that
    inherit the model and the search (`submit(method, *args)` calls `search.method`)."""

    def __init__(self, search: _Search, pool: Executor | None):
        self.search, self.pool = search, pool

    def submit(self, method: str, *args) -> Future:
        if self.pool is None:
            return _InPlace().submit(getattr(self.search, method), *args)
        return self.pool.submit(_in_worker, method, *args)


@contextmanager
def _workers(search: _Search, workers: int | None) -> Iterator[_Workers]:
    """The search's workers (None: `default_workers`); on leaving, the sweeps not started
    are dropped and the running ones finished."""
    global _FORKED
    count = default_workers(search.mdp) if workers is None else workers
    if count <= 1 or not _can_fork():
        yield _Workers(search, None)
        return
    with _FORKING:
        search.share()
        _FORKED = search
        pool = ProcessPoolExecutor(count, multiprocessing.get_context("fork"))
        try:
            yield _Workers(search, pool)
        finally:
            pool.shutdown(wait=True, cancel_futures=True)
            _FORKED = None


class _Search:
    """The search over one MDP and its objectives (counts the sweeps): the dichotomic one
    of two objectives, the weight vectors of more (`_Polytope`)."""

    def __init__(self, mdp: TimedMDP, objectives, home_choices, tolerance: float,
                 max_sweeps: int):
        self.mdp, self.objectives, self.home = mdp, tuple(objectives), home_choices
        self.tolerance, self.max_sweeps = tolerance, max_sweeps
        self.solved = 0

    def share(self) -> None:
        """Make what the sweeps of every worker read (`share_before_forking`): the
        weighted sums' and each objective's alone, where they are sweeps of the model
        itself (objectives linear in the run; a reachability objective's sweeps are of the
        product, `engine.weighted`)."""
        linear = [o for o in self.objectives if o.linear]
        queries = [objective_query(o, self.home) for o in linear]
        if len(linear) == len(self.objectives):
            queries.append(_query(self.objectives, (1.0,) * len(linear), self.home))
        share_before_forking(self.mdp, queries)

    def _count(self, weights) -> None:
        """One more weighted sweep (of `weights`), within the budget or a BudgetError: in
        the process that runs the search, before the sweep is handed to a worker."""
        self.solved += 1
        if self.solved > self.max_sweeps:
            raise BudgetError(f"multi-objective query: the front needs more than "
                              f"{self.max_sweeps:,} weighted sweeps")

    def _solve(self, weights) -> tuple[float, np.ndarray]:
        """The optimum of the weighted sum, with its policy (counted by `_count`)."""
        return weighted_optimum(self.mdp, self.objectives, weights, self.home)

    def _vertex(self, weights, optimum: tuple[float, np.ndarray]) -> Vertex:
        """The weighted optimum's policy and its values: all but the one of the largest
        weight evaluated, that one from the weighted optimum (divided by a weight of at
        least 1/k of the total, so no precision is lost) — one sweep fewer than evaluating
        them all."""
        value, policy = optimum
        policy = without_memory(self.mdp, self.objectives, policy)
        large = int(np.argmax(weights))
        values = [0.0] * len(weights)
        rest = value
        for i, objective in enumerate(self.objectives):
            if i == large:
                continue
            values[i] = objective_value(self.mdp, objective, policy, self.home,
                                        self.objectives)
            rest -= weights[i] * objective.sense * values[i]
        values[large] = rest / (weights[large] * self.objectives[large].sense)
        return Vertex(tuple(values), policy, tuple(weights))

    def vertex(self, weights) -> Vertex:
        return self._vertex(weights, self._solve(weights))

    def extremes(self, workers: _Workers) -> tuple[Vertex, ...]:
        """The best vertex for each objective (at once)."""
        ends = []
        k = len(self.objectives)
        for i in range(k):
            weights = tuple(1.0 if j == i else TIE_WEIGHT for j in range(k))
            self._count(weights)
            ends.append(workers.submit("vertex", weights))
        return tuple(end.result() for end in ends)

    def _segment(self, a: Vertex, b: Vertex) -> tuple[np.ndarray, np.ndarray] | None:
        """a (oriented) and the normal of the segment a–b, summing to 1; None if it has no
        normal with both weights positive (one point, or parallel to an axis)."""
        ua, ub = _oriented(self.objectives, a), _oriented(self.objectives, b)
        normal = np.array([ub[1] - ua[1], ua[0] - ub[0]])
        if not (normal > 0).all():
            return None
        return ua, normal / normal.sum()

    def _settled(self, lead: float, base: float, normal: np.ndarray,
                 scale: np.ndarray | None, precision: float) -> bool:
        """Whether no vertex `lead` beyond a segment (normal · u = base) is worth a sweep:
        within the tolerance, or (with `scale`) within the precision of `pareto_front`."""
        if lead <= self.tolerance * max(1.0, abs(base)):
            return True
        if scale is None:
            return False
        within = np.maximum(precision * scale, STORM_PRECISION)
        return bool((lead / normal <= within).all()) and \
            lead / float(np.hypot(*normal)) <= STORM_PRECISION

    def apex(self, a: Vertex, b: Vertex) -> np.ndarray | None:
        """Where the lines that bound the achievable values at a and at b meet (oriented):
        every policy's values u have w · u ≤ w · u_v for the weights w that found vertex v,
        so the front between a and b lies in the triangle a, apex, b. None if the lines are
        parallel (the front between them is the segment)."""
        wa, wb = np.array(a.weights), np.array(b.weights)
        ua, ub = _oriented(self.objectives, a), _oriented(self.objectives, b)
        lines = np.array([wa, wb])
        if abs(np.linalg.det(lines)) <= 1e-15 * np.abs(lines).max() ** 2:
            return None
        return np.linalg.solve(lines, np.array([wa @ ua, wb @ ub]))

    def beyond(self, a: Vertex, b: Vertex, workers: _Workers, scale: np.ndarray | None = None,
               precision: float = 0.0) -> Future | None:
        """A vertex beyond the segment a–b (a better in the first objective), or None, as a
        future of `workers`; None where no sweep is needed. With `scale` (each objective's
        magnitude), also None when every vertex beyond it is within `precision` · scale of
        it in each objective. A sweep is made only where the triangle a, apex, b (`apex`)
        leaves room for such a vertex; then the front between a and b also lies between
        the segment and the parallel line through the weighted optimum (`probe`)."""
        segment = self._segment(a, b)
        if segment is None:
            return None
        ua, normal = segment
        base = float(normal @ ua)
        apex = self.apex(a, b)
        if apex is None or self._settled(float(normal @ apex) - base, base, normal, scale,
                                         precision):
            return None
        weights = (float(normal[0]), float(normal[1]))
        self._count(weights)
        return workers.submit("probe", weights, base, normal, scale, precision)

    def probe(self, weights, base: float, normal: np.ndarray, scale: np.ndarray | None,
              precision: float) -> Vertex | None:
        """The weighted optimum of `weights`, normal to a segment (normal · u = base): the
        vertex beyond it, or None where it is settled (`_settled`)."""
        optimum = self._solve(weights)  # its policy is evaluated only if it is a vertex
        if self._settled(optimum[0] - base, base, normal, scale, precision):
            return None
        return self._vertex(weights, optimum)


@dataclass(eq=False)
class _Segment:
    """A segment a–b of the front's search, and once searched, the vertex found beyond it
    with the two segments it splits into (None: none beyond it)."""

    a: Vertex
    b: Vertex
    beyond: Vertex | None = None
    parts: tuple[_Segment, _Segment] | None = None

    def vertices(self) -> list[Vertex]:
        """The vertices found strictly between a and b, in order."""
        if self.parts is None:
            return []
        low, high = self.parts
        assert self.beyond is not None, "split at the vertex beyond it"
        return [*low.vertices(), self.beyond, *high.vertices()]


def _between(search: _Search, workers: _Workers, first: Vertex, second: Vertex,
             scale: np.ndarray, precision: float) -> list[Vertex]:
    """The vertices between `first` and `second`, in order: where a vertex c lies beyond a
    segment a–b (`_Search.beyond`), the segments a–c and c–b are searched in turn, in the
    workers as they come (a segment's search depends only on its two ends, so the order
    they finish in changes nothing)."""
    root = _Segment(first, second)
    pending: dict[Future, _Segment] = {}

    def search_(segment: _Segment) -> None:
        future = search.beyond(segment.a, segment.b, workers, scale, precision)
        if future is not None:
            pending[future] = segment

    search_(root)
    while pending:
        done, _ = wait(pending, return_when=FIRST_COMPLETED)
        for future in done:
            segment = pending.pop(future)
            segment.beyond = c = future.result()
            if c is not None:
                segment.parts = (_Segment(segment.a, c), _Segment(c, segment.b))
                for part in segment.parts:
                    search_(part)
    return root.vertices()


_Args = ParamSpec("_Args")
_Result = TypeVar("_Result")


def _sharing_sweeps(search: Callable[Concatenate[TimedMDP, _Args], _Result]
                    ) -> Callable[Concatenate[TimedMDP, _Args], _Result]:
    """`search` with every sweep of its model sharing what they can (`shared_sweeps`)."""
    @functools.wraps(search)
    def run(mdp: TimedMDP, *args: _Args.args, **kwargs: _Args.kwargs) -> _Result:
        with shared_sweeps(mdp):
            return search(mdp, *args, **kwargs)
    return run


@_sharing_sweeps
def pareto_front(mdp: TimedMDP, objectives, home_choices=None, tolerance: float = 1e-9,
                 max_sweeps: int = MAX_SWEEPS, precision: float = PARETO_PRECISION,
                 workers: int | None = None) -> list[Vertex]:
    """The vertices of the Pareto front up to `precision`.

    Two objectives: from the best in the first objective to the best in the second (see
    the module docstring); every point of the front is within max(`precision` · m_i,
    STORM_PRECISION) of the polyline through them in each objective i, where m_i is the
    largest magnitude of objective i at the two extreme vertices (or 1 if smaller), like a
    relative precision; and within STORM_PRECISION of it in the plane of the two values,
    the measure of Storm's default precision (so the front is at least as precise as
    Storm's: its stopping test bounds that distance between its over- and its
    under-approximation). More objectives: the vertices found by the weight vectors
    (`_Polytope.front`), every facet of their hull within max(`precision` · m,
    STORM_PRECISION) of the bound its normal's optimum gives, m the largest magnitude at the
    extreme vertices. The sweeps run in `workers` processes (None: `default_workers`); the
    front is the same for any number."""
    search = _Search(mdp, objectives, home_choices, tolerance, max_sweeps)
    with _workers(search, workers) as pool:
        if len(search.objectives) > 2:
            return _Polytope(search, pool, precision).front()
        first, second = search.extremes(pool)
        if np.allclose(first.values, second.values, rtol=1e-12, atol=1e-12):
            return [first]
        scale = np.maximum(1.0, np.maximum(np.abs(first.values), np.abs(second.values)))
        return [first, *_between(search, pool, first, second, scale, precision), second]


# A constrained optimum of three or more objectives stops where the best mixture of the
# vertices found and the bound of the weights' half-spaces are this close (relative to the
# optimum's magnitude, at least 1): Storm's default precision is 1e-4 absolute.
CONSTRAINED_PRECISION = 1e-8


@_sharing_sweeps
def constrained_optimum(mdp: TimedMDP, objectives, bounds: float | Sequence[float],
                        home_choices=None, tolerance: float = 1e-9,
                        max_sweeps: int = MAX_SWEEPS, workers: int | None = None,
                        precision: float = CONSTRAINED_PRECISION) -> Mixture | None:
    """The best first objective among the policies whose other objectives are each at least
    their bound in `bounds` (oriented by its sense: at most, for a minimised one): one
    vertex or the mix of several (at most one per objective); None if no policy meets the
    bounds. Two objectives: the dichotomic search, exact to `tolerance` (the two extreme
    vertices found at once by `workers` processes, as in `pareto_front`, then one segment
    after another). More: the weight vectors of `_Polytope.constrained`, to `precision`."""
    search = _Search(mdp, objectives, home_choices, tolerance, max_sweeps)
    bounds = [float(b) for b in np.atleast_1d(np.asarray(bounds, float))]
    assert len(bounds) == len(search.objectives) - 1, "a bound per objective but the first"
    with _workers(search, workers) as pool:
        if len(bounds) == 1:
            return _constrained(search, bounds[0], pool)
        return _Polytope(search, pool, precision).constrained(bounds)


def _constrained(search: _Search, bound: float, pool: _Workers) -> Mixture | None:
    oriented_bound = search.objectives[1].sense * bound
    tolerance = search.tolerance
    first, second = search.extremes(pool)

    def second_value(v: Vertex) -> float:
        return float(_oriented(search.objectives, v)[1])

    slack = tolerance * max(1.0, abs(oriented_bound))
    if second_value(first) >= oriented_bound - slack:
        return _two(first, first, 1.0)
    if second_value(second) < oriented_bound - slack:
        return None
    low, high = first, second  # low misses the bound, high meets it
    while (probe := search.beyond(low, high, pool)) is not None and \
            (c := probe.result()) is not None:
        if abs(second_value(c) - oriented_bound) <= slack:
            return _two(c, c, 1.0)
        if second_value(c) > oriented_bound:
            high = c
        else:
            low = c
    gap = second_value(high) - second_value(low)
    weight = (second_value(high) - oriented_bound) / gap  # on `low`
    return _two(low, high, float(min(max(weight, 0.0), 1.0)))


class _Polytope:
    """The weight-vector search of three or more objectives (Forejt, Kwiatkowska, Parker,
    ATVA 2012): the vertices found (each a weighted optimum, achievable) span the *under*
    approximation, their convex hull closed downwards; each weight vector w with its
    optimum o bounds every policy's values u by w · u ≤ o, and these half-spaces are the
    *over* approximation. A new weight vector is the normal that separates a point of the
    over approximation from the under one, so each sweep either adds a vertex or cuts the
    over approximation; the search stops where the two are within the precision. Values
    are oriented (`_oriented`): larger is better in every objective."""

    def __init__(self, search: _Search, pool: _Workers, precision: float):
        self.search, self.pool, self.precision = search, pool, precision
        self.vertices: list[Vertex] = list(search.extremes(pool))
        self.cuts: list[tuple[np.ndarray, float]] = [
            (np.array(v.weights), float(np.array(v.weights) @ self._u(v)))
            for v in self.vertices]
        self.scale = max(1.0, float(np.abs(self.points()).max()))

    def _u(self, vertex: Vertex) -> np.ndarray:
        return _oriented(self.search.objectives, vertex)

    def points(self) -> np.ndarray:
        return np.array([self._u(v) for v in self.vertices])

    def _probe_all(self, many: list[np.ndarray], floor: float = 0.0) -> bool:
        """Sweep each weight vector of `many` (in the workers at once; each floored at
        `floor` and scaled to sum to 1): its half-space, and its vertex where it lies beyond
        the known ones. Whether a vertex was added."""
        futures = []
        for weights in many:
            w = np.maximum(weights, floor)
            w = tuple(float(x) for x in w / w.sum())
            self.search._count(w)
            futures.append((np.array(w), self.pool.submit("vertex", w)))
        added = False
        for w, future in futures:
            vertex = future.result()
            level = float(w @ self._u(vertex))
            self.cuts.append((w, level))
            known = float((self.points() @ w).max())
            if level > known + self.search.tolerance * max(1.0, abs(known)):
                self.vertices.append(vertex)
                added = True
        return added

    def constrained(self, bounds: list[float]) -> Mixture | None:
        """The best mixture of vertices for the first objective with the others at least
        `bounds` (in the user's senses), within `precision` · max(1, |optimum|) of the
        over approximation's best; None if the over approximation has no point meeting
        them."""
        from scipy.optimize import linprog
        objectives = self.search.objectives
        low_bounds = np.array([o.sense * b for o, b in zip(objectives[1:], bounds)])
        slack = self.search.tolerance * np.maximum(1.0, np.abs(low_bounds))
        k = len(objectives)
        while True:
            points = self.points()
            under = self._best_mixture(points, low_bounds - slack)
            # the over approximation: max x_0 with w · x ≤ o for each cut, x_j ≥ b_j
            weights = np.array([w for w, _ in self.cuts])
            levels = np.array([o for _, o in self.cuts])
            free = [(None, None)] + [(b, None) for b in low_bounds - slack]
            over = linprog(-np.eye(k)[0], A_ub=weights, b_ub=levels, bounds=free,
                           method="highs")
            if over.status == 2:  # no point of the over approximation meets the bounds
                return None
            assert over.status == 0, f"the over approximation's linear program: {over.message}"
            high = -float(over.fun)
            low = -float(under.fun) if under.status == 0 else -np.inf
            if high - low <= self.precision * max(1.0, abs(high)):
                return self._mixture(self._met(points, low_bounds, under).x)
            separation = self._separating(points, over.x)
            if separation is None:
                # the over approximation's best is under the known vertices' hull: only the
                # bounds' slack can part them
                if under.status == 0:
                    return self._mixture(self._met(points, low_bounds, under).x)
                return None
            self._probe_all([separation])  # (unfloored: its cut must cut the point)

    @staticmethod
    def _best_mixture(points: np.ndarray, low_bounds: np.ndarray):
        """The under approximation's best: max Σ λ u_0 with Σ λ u_j ≥ b_j, Σ λ = 1, λ ≥ 0
        (scipy's result)."""
        from scipy.optimize import linprog
        return linprog(-points[:, 0], A_ub=-points[:, 1:].T, b_ub=-low_bounds,
                       A_eq=np.ones((1, len(points))), b_eq=[1.0], bounds=(0, None),
                       method="highs")

    def _met(self, points: np.ndarray, low_bounds: np.ndarray, slack_mixture):
        """The best mixture that meets the bounds themselves where one does (the search
        allows them the tolerance, which a threshold met exactly would otherwise gain the
        first objective on), else the one found with the slack."""
        exact = self._best_mixture(points, low_bounds)
        return exact if exact.status == 0 else slack_mixture

    def _separating(self, points: np.ndarray, x: np.ndarray) -> np.ndarray | None:
        """The weights w (w ≥ 0, Σ w = 1) that most separate x from the vertices: max
        w · x - t with w · u ≤ t for each vertex u; None if x is not beyond them."""
        from scipy.optimize import linprog
        n, k = points.shape
        cost = np.concatenate([-x, [1.0]])
        a_ub = np.hstack([points, -np.ones((n, 1))])
        a_eq = np.concatenate([np.ones(k), [0.0]])[None, :]
        found = linprog(cost, A_ub=a_ub, b_ub=np.zeros(n), A_eq=a_eq, b_eq=[1.0],
                        bounds=[(0, None)] * k + [(None, None)], method="highs")
        assert found.status == 0, f"the separating weights' linear program: {found.message}"
        if -float(found.fun) <= self.search.tolerance * self.scale:
            return None
        return found.x[:k]

    def _mixture(self, shares: np.ndarray) -> Mixture:
        """The vertices with a positive share (at most k of them: a basic solution)."""
        keep = [i for i, share in enumerate(shares) if share > 1e-12]
        total = float(sum(shares[i] for i in keep))
        return Mixture(tuple(self.vertices[i] for i in keep),
                       tuple(float(shares[i]) / total for i in keep))

    def front(self) -> list[Vertex]:
        """The vertices of the Pareto front: until every facet of the hull that faces the
        front (normal ≥ 0) is within the precision of its normal's optimum."""
        tried: set[tuple[float, ...]] = set()
        while True:
            normals = [w for w in self._facet_normals()
                       if tuple(np.round(w, 9)) not in tried]
            if not normals:
                return self._pareto_vertices()
            for w in normals:
                tried.add(tuple(np.round(w, 9)))
            self._probe_all(normals, TIE_WEIGHT)

    def _facet_normals(self) -> list[np.ndarray]:
        """The normals (summing to 1) of the hull's facets that face the front and leave
        room, by the half-spaces, for a vertex beyond the precision."""
        from scipy.spatial import ConvexHull, QhullError
        points = self.points()
        k = points.shape[1]
        corner = points.min(0) - 1.0  # close the hull downwards
        dropped = [np.where(np.eye(k, dtype=bool)[j], corner, p) for p in points
                   for j in range(k)]
        cloud = np.unique(np.vstack([points, dropped, corner]), axis=0)
        try:
            hull = ConvexHull(cloud)
        except (QhullError, ValueError):  # flat: the vertices span fewer dimensions
            return []
        within = max(self.precision * self.scale, STORM_PRECISION)
        normals = []
        for equation in hull.equations:
            normal, offset = equation[:k], -equation[k]
            if (normal < -1e-12).any() or normal.sum() <= 1e-12:
                continue
            w = np.maximum(normal, 0.0) / normal.sum()
            level = offset / normal.sum()
            if self._room(w, level) > within:
                normals.append(w)
        return normals

    def _room(self, w: np.ndarray, level: float) -> float:
        """How far beyond w · u = level the over approximation reaches along w."""
        from scipy.optimize import linprog
        weights = np.array([c for c, _ in self.cuts])
        levels = np.array([o for _, o in self.cuts])
        k = len(w)
        box = [(float(m) - 1.0, None) for m in self.points().min(0)]
        best = linprog(-w, A_ub=weights, b_ub=levels, bounds=box[:k], method="highs")
        if best.status != 0:
            return np.inf
        return -float(best.fun) - level

    def _pareto_vertices(self) -> list[Vertex]:
        """The vertices not dominated by another, each point once (ordered by the first
        objective, best first)."""
        points = self.points()
        close = 1e-12 * max(1.0, float(np.abs(points).max()))
        keep: list[int] = []
        for i, u in enumerate(points):
            dominated = any((v >= u - close).all() and (v > u + close).any() for v in points)
            if not dominated and not any(np.allclose(points[j], u, rtol=0, atol=close)
                                         for j in keep):
                keep.append(i)
        keep.sort(key=lambda i: -points[i, 0])
        return [self.vertices[i] for i in keep]
