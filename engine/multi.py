"""Two objectives at once: Pareto fronts and constrained optima by weighted sums on the sweep.

Each objective here is linear in the run: the reward it earns (per choice, paid when the
choice finishes within the horizon, as in `sweep`) plus the value of the end state the run
stops in (`end`, or `home` after a home choice). So a weighted sum of two objectives is one
query of the same backward sweep (`Query.terminal`), and its optimal deterministic policy is
a *vertex* of the set of value pairs that policies achieve. That set is convex (a policy that
tosses a coin at the start between two policies achieves the mix of their values), so its
upper-right boundary — the Pareto front — is the polyline through the vertices. They are
found by the dichotomic method: between two known vertices, the weights normal to the
segment joining them either give a vertex beyond the segment, or prove that it lies on the
front. Each vertex costs one sweep and one evaluation (a segment shown to be on the front,
one sweep), so this scales with the sweep (no linear program over the states). A front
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

Values are kept in the user's units; `sense` (+1 to maximise, -1 to minimise) orients them
so that the front is the upper-right one.
"""
from __future__ import annotations

import functools
import multiprocessing
import os
import sys
import threading
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Executor, Future, ProcessPoolExecutor, wait
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Concatenate, ParamSpec, TypeVar

import numpy as np

from uvcheck.errors import BudgetError
from uvcheck.vocabulary import Direction, QueryKind

from .query import END, Query
from .sweep import TimedSolution, evaluate, share_before_forking, shared_sweeps, solve
from .timed import TimedMDP

__all__ = ["Mixture", "Objective", "Vertex", "constrained_optimum", "default_workers",
           "objective_query", "objective_value", "pareto_front"]

# The other objective's weight when one is optimised: it only breaks ties among the optima.
TIE_WEIGHT = 1e-9
MAX_SWEEPS = 1000  # weighted sweeps of one query (a front has at most about as many vertices)
# A Pareto front's precision (`pareto_front`): relative to each objective's magnitude, or
# Storm's default precision (absolute; Storm measures it in the plane) where that is larger.
PARETO_PRECISION = 1e-6
STORM_PRECISION = 1e-4


@dataclass(frozen=True, eq=False)
class Objective:
    """An objective linear in the run: `reward` per choice (None: none), plus `end` or
    `home` for the end state it stops in; `sense` +1 (maximise) or -1 (minimise)."""

    reward: np.ndarray | None
    end: float
    home: float
    sense: float = 1.0


@dataclass(frozen=True, eq=False)
class Vertex:
    """A deterministic policy (`policy[τ, c]`, local choices) and its two values."""

    values: tuple[float, float]
    policy: np.ndarray
    weights: tuple[float, float]


@dataclass(frozen=True, eq=False)
class Mixture:
    """Follow `first` with probability `weight`, else `second` (one draw, at the start):
    its values are the mix of theirs."""

    first: Vertex
    second: Vertex
    weight: float

    @property
    def values(self) -> tuple[float, float]:
        w = self.weight
        a, b = self.first.values, self.second.values
        return (w * a[0] + (1 - w) * b[0], w * a[1] + (1 - w) * b[1])


def _query(objectives, weights, home_choices) -> Query:
    """max Σ w_i · sense_i · objective_i as one sweep query."""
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


def objective_query(objective: Objective, home_choices=None) -> Query:
    """One objective as a sweep query (to evaluate a policy's value of it)."""
    return _query((objective,), (objective.sense,), home_choices)  # sense² = 1


def objective_value(mdp: TimedMDP, objective: Objective, policy: np.ndarray,
                    home_choices=None) -> float:
    """The value of one objective under a deterministic policy (the induced chain)."""
    query = objective_query(objective, home_choices)
    return evaluate(mdp, query, lambda tau: policy[tau]).initial_value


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
    """The dichotomic search over one MDP and two objectives (counts the sweeps)."""

    def __init__(self, mdp: TimedMDP, objectives, home_choices, tolerance: float,
                 max_sweeps: int):
        assert len(objectives) == 2, "two objectives"
        self.mdp, self.objectives, self.home = mdp, tuple(objectives), home_choices
        self.tolerance, self.max_sweeps = tolerance, max_sweeps
        self.solved = 0

    def share(self) -> None:
        """Make what the sweeps of every worker read (`share_before_forking`): the
        weighted sums' and each objective's alone."""
        queries = [_query(self.objectives, (1.0, 1.0), self.home)]
        queries += [objective_query(o, self.home) for o in self.objectives]
        share_before_forking(self.mdp, queries)

    def _count(self, weights) -> None:
        """One more weighted sweep (of `weights`), within the budget or a BudgetError: in
        the process that runs the search, before the sweep is handed to a worker."""
        self.solved += 1
        if self.solved > self.max_sweeps:
            raise BudgetError(f"multi-objective query: the front needs more than "
                              f"{self.max_sweeps:,} weighted sweeps")

    def _solve(self, weights) -> TimedSolution:
        """The optimum of the weighted sum, with its policy (counted by `_count`)."""
        solution = solve(self.mdp, _query(self.objectives, weights, self.home),
                         keep_policy=True)
        assert solution.policy is not None
        return solution

    def _vertex(self, weights, solution: TimedSolution) -> Vertex:
        """The weighted optimum's policy and its two values: the one of smaller weight
        evaluated, the other from the weighted optimum (divided by a weight of at least
        half the total, so no precision is lost) — one sweep fewer than evaluating both."""
        policy = solution.policy
        assert policy is not None
        small = 0 if weights[0] < weights[1] else 1
        large = 1 - small
        values = [0.0, 0.0]
        values[small] = objective_value(self.mdp, self.objectives[small], policy, self.home)
        rest = (solution.initial_value
                - weights[small] * self.objectives[small].sense * values[small])
        values[large] = rest / (weights[large] * self.objectives[large].sense)
        return Vertex((values[0], values[1]), policy, weights)

    def vertex(self, weights) -> Vertex:
        return self._vertex(weights, self._solve(weights))

    def extremes(self, workers: _Workers) -> tuple[Vertex, Vertex]:
        """The best vertex for the first objective, and for the second (at once)."""
        ends = []
        for weights in ((1.0, TIE_WEIGHT), (TIE_WEIGHT, 1.0)):
            self._count(weights)
            ends.append(workers.submit("vertex", weights))
        return ends[0].result(), ends[1].result()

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
        solution = self._solve(weights)  # its policy is evaluated only if it is a vertex
        if self._settled(solution.initial_value - base, base, normal, scale, precision):
            return None
        return self._vertex(weights, solution)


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
    """The vertices of the Pareto front, from the best in the first objective to the best
    in the second (see the module docstring), up to `precision`: every point of the front
    is within max(`precision` · m_i, STORM_PRECISION) of the polyline through them in each
    objective i, where m_i is the largest magnitude of objective i at the two extreme
    vertices (or 1 if smaller), like a relative precision; and within STORM_PRECISION of it
    in the plane of the two values, the measure of Storm's default precision (so the front
    is at least as precise as Storm's: its stopping test bounds that distance between its
    over- and its under-approximation). The sweeps run in `workers` processes (None:
    `default_workers`); the front is the same for any number."""
    search = _Search(mdp, objectives, home_choices, tolerance, max_sweeps)
    with _workers(search, workers) as pool:
        first, second = search.extremes(pool)
        if np.allclose(first.values, second.values, rtol=1e-12, atol=1e-12):
            return [first]
        scale = np.maximum(1.0, np.maximum(np.abs(first.values), np.abs(second.values)))
        return [first, *_between(search, pool, first, second, scale, precision), second]


@_sharing_sweeps
def constrained_optimum(mdp: TimedMDP, objectives, bound: float, home_choices=None,
                        tolerance: float = 1e-9, max_sweeps: int = MAX_SWEEPS,
                        workers: int | None = None) -> Mixture | None:
    """The best first objective among the policies whose second objective is at least
    `bound` (oriented by its sense: at most, for a minimised one): a vertex (weight 1) or the
    mix of two; None if no policy meets the bound. The two extreme vertices are found at
    once by `workers` processes (as in `pareto_front`); the search between them is one
    segment after another."""
    search = _Search(mdp, objectives, home_choices, tolerance, max_sweeps)
    with _workers(search, workers) as pool:
        return _constrained(search, bound, pool)


def _constrained(search: _Search, bound: float, pool: _Workers) -> Mixture | None:
    oriented_bound = search.objectives[1].sense * bound
    tolerance = search.tolerance
    first, second = search.extremes(pool)

    def second_value(v: Vertex) -> float:
        return float(_oriented(search.objectives, v)[1])

    slack = tolerance * max(1.0, abs(oriented_bound))
    if second_value(first) >= oriented_bound - slack:
        return Mixture(first, first, 1.0)
    if second_value(second) < oriented_bound - slack:
        return None
    low, high = first, second  # low misses the bound, high meets it
    while (probe := search.beyond(low, high, pool)) is not None and \
            (c := probe.result()) is not None:
        if abs(second_value(c) - oriented_bound) <= slack:
            return Mixture(c, c, 1.0)
        if second_value(c) > oriented_bound:
            high = c
        else:
            low = c
    gap = second_value(high) - second_value(low)
    weight = (second_value(high) - oriented_bound) / gap  # on `low`
    return Mixture(low, high, float(min(max(weight, 0.0), 1.0)))
