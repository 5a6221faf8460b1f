"""The Python API behind the command line: load a model, compile it, answer its properties.

Every entry point (`check`, `check_bounded`, `optimal_policy`, `simulate`, `explicit_mdp`,
and the experiments) starts from one `Job`, made by `prepare`: the checked mission, its time
bound, planning model, memory budget and properties. `check` is prepare, build, then the
answers (`uvcheck.answers`); `check_bounded` answers with the same typed `Answer`, a
certified interval, where the exact model is out of reach; the files a command writes are
`uvcheck.outputs`'. Messages name the
parameters of these functions (`runs=`); the command line spells them as its flags.

>>> from uvcheck.api import check
>>> result = check("models/uv_tiny.uvm", horizon="2min")
>>> round(result.values["max_reward"], 3), result.size.states
(126.878, 886)
"""
from __future__ import annotations

import math
import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from uvcheck.answers import Answer, answers, question
from uvcheck.compiler import model as m
from uvcheck.compiler.build import CompiledModel, build
from uvcheck.compiler.checker import UNIT_SECONDS, check_program, check_property
from uvcheck.compiler.labels import property_reads_levels
from uvcheck.compiler.parser import parse_file, parse_property
from uvcheck.compiler.variants import Variant
from uvcheck.engine.reachability import ModelSize, model_size
from uvcheck.engine.sweep import TimedSolution
from uvcheck.errors import BudgetError, ModelError, UsageError, parameter
from uvcheck.resources import parse_bytes
from uvcheck.vocabulary import and_list, count_word

if TYPE_CHECKING:  # loaded on use: the tour planner (networkx) only when an alpha is given
    from fractions import Fraction

    import numpy as np
    from numpy.random import SeedSequence

    from uvcheck.alpha import AlphaBound
    from uvcheck.compiler.spaces.reachable import SolveNeeds
    from uvcheck.execution.controllers import SearchedPolicy
    from uvcheck.execution.policies import MixedPolicy, Policy

__all__ = ["DEFAULT_PROPERTY", "MAX_HORIZON_STEPS", "MAX_RUNS", "BoundedResult", "CheckResult",
           "Job", "PolicyResult", "SimulationReport", "check", "check_bounded",
           "check_most_runs", "explicit_mdp", "load", "optimal_policy", "parse_horizon",
           "parse_variant", "prepare", "resolve_properties", "simulate"]

DEFAULT_PROPERTY = 'R{"reward"}max=? [ F "end" ]'
MAX_HORIZON_STEPS = 10**6  # each step of the count and of every solve costs 20-70 µs
MAX_RUNS = 10**7  # about 20 GB and an hour of simulating on the tiny maps
_HORIZON = re.compile(r"^\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*(s|min|h)?\s*$")


def parse_horizon(text: str | float) -> float:
    """A time bound in seconds from `600`, `10min`, `1.5 h` (a bare number is seconds).

    >>> parse_horizon("10min")
    600.0
    """
    if isinstance(text, (int, float)):  # a whole number beyond a float's range is inf
        seconds = float(text) if abs(text) < 2**1024 else math.inf
    else:
        match = _HORIZON.match(text)
        if not match:
            raise UsageError(f"horizon {text!r} is not a time: expected a number with an "
                             "optional unit s, min or h (e.g. 10min)")
        seconds = float(match.group(1)) * UNIT_SECONDS[match.group(2) or "s"]
    if not seconds > 0 or seconds == float("inf"):
        raise UsageError(f"horizon {text!r} must be a positive time")
    return seconds


def parse_variant(text: str | None) -> Variant | None:
    """A planning model from its name (`I-AD-FN`), or None for None.

    >>> parse_variant("s-st-tsp").name
    'S-ST-TSP'
    """
    if text is None:
        return None
    try:
        return Variant.parse(text)
    except ValueError as err:
        raise UsageError(str(err)) from None


def load(path: str | Path, max_memory: int | None = None) -> m.Mission:
    """Parse and check a `.uvm` file (raises ModelError with file:line:column; BudgetError
    if its parse would need more than `max_memory` bytes)."""
    return check_program(parse_file(path, max_memory=max_memory), str(path))


def resolve_properties(mission: m.Mission,
                       extra: tuple[str, ...] = ()) -> tuple[m.AnyProperty, ...]:
    """The ad hoc properties if any are given, else the model's own, else the default query."""
    props = [] if extra else list(mission.properties)
    texts = list(extra) or ([] if props else [DEFAULT_PROPERTY])
    for i, text in enumerate(texts):
        name = text.strip() if extra else "max_reward"
        props.append(check_property(mission, parse_property(text, f"<property {i + 1}>"), name))
    return tuple(props)


# ---- the job: what every entry point starts from ---------------------------------------
@dataclass(frozen=True)
class Job:
    """A model ready to compile: the checked mission, the time bound in seconds and in steps
    (with the α bound it came from, if any), the planning model, the memory budget in bytes
    (None: the default, 70% of the memory available) and the properties to answer."""

    mission: m.Mission
    horizon_seconds: float
    horizon_steps: int
    alpha: AlphaBound | None
    variant: Variant
    max_memory: int | None
    properties: tuple[m.AnyProperty, ...]
    prepared_in: float = field(default=0.0, compare=False)  # seconds the preparation took

    def build(self, layout: str = "dense", needs: SolveNeeds | None = None) -> CompiledModel:
        """The time-layered MDP of the job (stops at the memory guard first); `layout` and
        `needs` as in `compiler.build.build` (free navigation: dense, reachable or auto)."""
        return build(self.mission, self.horizon_steps, self.variant, self.max_memory, layout,
                     needs)


def prepare(model: str | Path | m.Mission, horizon: str | float | None = None,
            alpha: str | tuple | None = None, variant: str | None = None,
            max_memory: str | int | None = None, properties: tuple[str, ...] = (),
            horizon_steps: int | None = None) -> Job:
    """The one preparation of a job: load the model (unless a checked mission is given),
    resolve the time bound, the planning model, the memory budget and the properties.

    The time bound is `horizon`, or H(`alpha`) (`compiler.alpha`), or `horizon_steps` (a
    policy file's own), or the model's default; at most MAX_HORIZON_STEPS steps. The
    planning model is `variant` or the model's planner block; the properties are
    `properties` (query texts) if given, else the model's own, else DEFAULT_PROPERTY.

    >>> job = prepare("models/uv_tiny.uvm", horizon="1min")
    >>> job.horizon_steps, job.variant.name, [p.name for p in job.properties]
    (12, 'I-AD-FN', ['max_reward', 'p_all_treated', 'shelves_treated'])
    """
    clock = time.perf_counter()
    budget = parse_bytes(max_memory) if isinstance(max_memory, str) else max_memory
    mission = model if isinstance(model, m.Mission) else load(model, budget)
    seconds, bound, steps = _time_bound(mission, horizon, alpha, horizon_steps)
    chosen = parse_variant(variant) or mission.variant
    props = resolve_properties(mission, tuple(properties))
    return Job(mission, seconds, steps, bound, chosen, budget, props,
               time.perf_counter() - clock)


def _time_bound(mission: m.Mission, horizon, alpha, horizon_steps
                ) -> tuple[float, "AlphaBound | None", int]:
    """(seconds, α bound or None, steps); the one guard on the number of steps."""
    if horizon is not None and alpha is not None:
        raise UsageError(f"give either a horizon ({parameter('horizon')}) or alpha "
                         f"({parameter('alpha')}), not both")
    bound, steps = None, None
    if alpha is not None:
        from uvcheck.alpha import alpha_bound
        bound = alpha_bound(mission, alpha)
        if bound.seconds <= 0:
            raise UsageError(f"alpha {alpha!r} gives a time bound of 0 s")
        seconds = bound.seconds
    elif horizon is not None:
        seconds = parse_horizon(horizon)
    elif horizon_steps is not None:
        seconds, steps = horizon_steps * mission.time_step, horizon_steps
    elif mission.default_horizon is not None:
        seconds = mission.default_horizon
    else:
        raise UsageError(f"no horizon: give {parameter('horizon', 'T')}, "
                         f"{parameter('alpha', 'A1,A2,...')} or 'horizon = T;' in the model "
                         "header")
    steps = _steps(mission, seconds) if steps is None else steps
    if steps > MAX_HORIZON_STEPS:  # fits in memory, but hours of sweeping
        raise BudgetError(f"{steps:,} time steps is more than {MAX_HORIZON_STEPS:,}: "
                          "shorten the horizon or take a longer time_step")
    return seconds, bound, steps


def _steps(mission: m.Mission, seconds: float) -> int:
    """H = floor(T / Δ); exactly, where T / Δ overflows a float."""
    if math.isfinite(seconds / mission.time_step):
        return mission.horizon_steps(seconds)
    from fractions import Fraction
    return math.floor(Fraction(seconds) / Fraction(mission.time_step))


# ---- check: the answers to the properties -----------------------------------------------
@dataclass
class CheckResult:
    """Everything `uvcheck model.uvm` prints, as data: the answer to each property
    (`uvcheck.answers.Answer`, by name), and views of them by what they hold."""

    mission: m.Mission
    compiled: CompiledModel
    horizon_seconds: float
    size: ModelSize | None
    properties: tuple[m.AnyProperty, ...]
    answers: dict[str, Answer]
    timings: dict[str, float] = field(default_factory=dict)
    alpha: AlphaBound | None = None  # when the bound came from an alpha
    exact: bool = False  # whether the values were solved in rational arithmetic too

    @property
    def horizon_steps(self) -> int:
        return self.compiled.horizon_steps

    @property
    def values(self) -> dict[str, float]:
        """The value of each answered property (NaN for a Pareto front)."""
        return {name: a.value for name, a in self.answers.items() if a.value is not None}

    @property
    def solutions(self) -> dict[str, TimedSolution]:
        return {name: a.solution for name, a in self.answers.items()
                if a.solution is not None}

    @property
    def not_applicable(self) -> dict[str, str]:
        """The properties this variant's state cannot answer, with the reason."""
        return {name: a.not_applicable for name, a in self.answers.items()
                if a.not_applicable is not None}

    @property
    def multi(self) -> dict[str, Answer]:
        """The answers to the multi(...) properties."""
        return {name: a for name, a in self.answers.items()
                if a.is_multi and a.not_applicable is None}

    @property
    def verdicts(self) -> dict[str, bool]:
        """The threshold properties (`P>=0.9 [ ... ]`): whether each holds (the one-objective
        ones first, decided by their optimum in `Property.direction`; then the multi ones)."""
        ordered = sorted(self.answers.values(), key=lambda a: a.is_multi)
        return {a.name: a.verdict for a in ordered if a.verdict is not None}

    @property
    def exact_values(self) -> dict[str, Fraction | float] | None:
        """With exact=True: each answered property's value in rational arithmetic (a
        constrained multi-objective optimum from its policies' exact values; a front has
        none); None otherwise."""
        if not self.exact:
            return None
        return {name: a.exact for name, a in self.answers.items() if a.exact is not None}

    @property
    def curves(self) -> dict[str, np.ndarray]:
        """Per answered property solved for a curve: its optimal value for every horizon
        h = 0..H (a numpy array), from the one sweep (`engine.sweep.TimedSolution.curve`)."""
        return {name: solution.curve() for name, solution in self.solutions.items()
                if solution.initial_by_layer is not None}

    def tour(self):
        """The fixed tour of a TSP model; for a free-navigation model, the one a TSP model
        of the same mission would follow (`compiler.tour`)."""
        if self.compiled.tour is not None:
            return self.compiled.tour
        from uvcheck.compiler.tour import plan_tour
        return plan_tour(self.mission)


def check(model: str | Path | Job, horizon: str | float | None = None,
          properties: tuple[str, ...] = (), variant: str | None = None,
          count_states: bool = True, keep_policy: bool = False,
          max_memory: str | int | None = None,
          progress: Callable[[str, int, int], None] | None = None,
          alpha: str | tuple | None = None, exact: bool = False,
          layout: str = "auto", curves: bool = False,
          multi_precision: float | None = None, workers: int | None = None) -> CheckResult:
    """Load, compile and solve a model: the answer to each of its properties at the initial
    state (`uvcheck.answers`). `model` is a file, or a job `prepare` made (then the time
    bound, planning model, budget and properties are the job's). The time bound is
    `horizon`, or H(`alpha`) (`uvcheck.alpha`), or the model's default. `layout`: "dense",
    "reachable" or "auto" (free navigation; the values are the same). With `exact`, each
    answered property is solved again in rational arithmetic (`engine.exact`, small models
    only; `CheckResult.exact_values`). With `curves`, each property's optimal value for
    every horizon 0..H comes from the same sweep (`CheckResult.curves`). A property this
    planning model cannot answer is not applicable (`Answer.not_applicable`), never a
    failure of the others. `progress(what, done, total)` follows the count and the solves.
    `multi_precision`: that of the multi-objective searches (`answers.answers`). A
    multi(...) query sweeps in `workers` processes (None: two where two cores and the
    model's size make it pay, `engine.multi.default_workers`), as many of them as fit in
    the memory budget (fewer with a note in `Answer.notes`); the answer is the same for any
    number."""
    check_workers(workers)
    job = model if isinstance(model, Job) else prepare(model, horizon, alpha, variant,
                                                       max_memory, properties)
    timings = {"parse": job.prepared_in}
    clock = time.perf_counter()
    # (a multi-objective property decides its choices in every layer, as a policy does)
    keeps = keep_policy or any(isinstance(p, m.MultiProperty) for p in job.properties)
    levels = any(property_reads_levels(p) for p in job.properties)
    from uvcheck.compiler.spaces.reachable import SolveNeeds
    compiled = job.build(layout, SolveNeeds(policy=keeps, levels=levels))
    timings["build"] = time.perf_counter() - clock
    total = compiled.horizon_steps + 1
    size = None
    if count_states:
        clock = time.perf_counter()
        from uvcheck.compiler.labels import with_home_end
        counting = (lambda done: progress("count", done, total)) if progress else None
        size = with_home_end(model_size(compiled.mdp, counting), job.properties)
        timings["count"] = time.perf_counter() - clock
    clock = time.perf_counter()
    solving = (lambda name, done: progress(name, done, total)) if progress else None
    found = answers(compiled, job.properties, exact=exact, keep_policy=keep_policy,
                    curve=curves, progress=solving, multi_precision=multi_precision,
                    workers=workers, max_memory=job.max_memory)
    timings["solve"] = time.perf_counter() - clock
    return CheckResult(job.mission, compiled, job.horizon_seconds, size, job.properties,
                       found, timings, job.alpha, exact)


def check_workers(workers: int | None) -> None:
    """A UsageError unless `workers` (worker processes) is None or a whole number ≥ 1."""
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise UsageError(f"{parameter('workers')} must be a whole number, at least 1, not "
                         f"{workers!r}")


# ---- check --engine bounded: certified intervals ------------------------------------------
@dataclass
class BoundedResult:
    """Everything `uvcheck model.uvm --engine bounded` prints, as data: the answer to each
    property (`uvcheck.answers.Answer`, by name), a certified interval on the I-AD-FN
    optimum (`lower`, `upper`, `gap`, `certified`) or why the bound does not answer it."""

    mission: m.Mission
    horizon_seconds: float
    horizon_steps: int
    properties: tuple[m.AnyProperty, ...]
    answers: dict[str, Answer]
    alpha: AlphaBound | None = None  # when the bound came from an alpha

    @property
    def intervals(self) -> dict[str, tuple[float, float]]:
        """(lower, upper) of each answered property."""
        return {name: (a.lower.value, a.upper.value) for name, a in self.answers.items()
                if a.lower is not None and a.upper is not None}

    @property
    def not_applicable(self) -> dict[str, str]:
        """The properties the bound does not answer, with the reason."""
        return {name: a.not_applicable for name, a in self.answers.items()
                if a.not_applicable is not None}


def check_bounded(model: str | Path | m.Mission, horizon: str | float | None = None,
                  properties: tuple[str, ...] = (), variant: str | None = None,
                  max_memory: str | int | None = None,
                  progress: Callable[[str], None] | None = None,
                  alpha: str | tuple | None = None, states: int | None = None,
                  gap: str | float | None = None,
                  time_limit: str | float | None = None) -> BoundedResult:
    """The bounded engine (docs/bounds.md): per property, a certified interval [L, U] on
    the I-AD-FN optimum at any map size, L a real policy's exact value and U a bound on
    every policy, as the same `Answer` `check` gives (no value; `lower`, `upper` with how
    each was obtained, `gap`; `certified`: the focused search, its policy, the timings).
    The arguments are `check`'s; `variant` may only be I-AD-FN (or None). The focused
    search expands at most `states` states (default 5000; 0: none), until the gap is at
    most `gap` (0.01 or "1%") or `time_limit` ("5min") has passed. It answers
    R{"reward"}max=? [ F "end" ] only: others are not applicable, or a UsageError when
    asked for in `properties`. `progress(line)` follows the steps.

    >>> result = check_bounded("models/uv_tiny.uvm", horizon="1min")
    >>> found = result.answers["max_reward"]
    >>> round(found.lower.value, 6), round(found.upper.value, 6), found.gap
    (6.3, 6.3, 0.0)
    >>> found.certified.search.stopped, sorted(result.not_applicable)
    ("the start's interval is closed", ['p_all_treated', 'shelves_treated'])
    """
    from uvcheck import bounded
    budget = bounded.search_budget(states, gap, time_limit)
    bounded.check_variant(parse_variant(variant))
    job = prepare(model, horizon, alpha, bounded.WORLD.name, max_memory, tuple(properties))
    found = bounded.answers(job.mission, job.horizon_steps, job.properties, bool(properties),
                            job.max_memory, progress, budget)
    return BoundedResult(job.mission, job.horizon_seconds, job.horizon_steps, job.properties,
                         found, job.alpha)


# ---- policies and simulation (mission model §5) -------------------------------------------
@dataclass
class PolicyResult:
    """An optimal policy (`uvcheck.outputs.write_policy` writes it to a file), and the notes
    to show beside it."""

    mission: m.Mission
    policy: Policy | MixedPolicy
    horizon_seconds: float
    alpha: AlphaBound | None
    timings: dict[str, float] = field(default_factory=dict)
    notes: tuple[str, ...] = ()

    @property
    def horizon_steps(self) -> int:
        return self.policy.compiled.horizon_steps


def optimal_policy(path: str | Path, horizon: str | float | None = None,
                   alpha: str | tuple | None = None, variant: str | None = None,
                   max_memory: str | int | None = None, layout: str = "auto",
                   prop: str | None = None, vertex: int | None = None,
                   workers: int | None = None) -> PolicyResult:
    """The optimal policy of `prop` (a property's text; default R{"reward"}max=? [ F "end" ]),
    solved in `layout` (as in `check`); for a Pareto query (`multi` of `=?` objectives),
    the policy of its front's `vertex`-th vertex (from 1, in the front's order); a
    multi(...) query's sweeps in `workers` processes (as in `check`)."""
    from uvcheck.execution.policies import optimal_policy as solve_policy
    check_workers(workers)
    clock = time.perf_counter()
    job = prepare(path, horizon, alpha, variant, max_memory,
                  properties=(prop,) if prop is not None else ())
    asked = job.properties[0] if prop is not None else None
    pareto = isinstance(asked, m.MultiProperty) and all(
        o.threshold is None for o in asked.objectives)
    if vertex is not None and not pareto:
        raise UsageError(f"{parameter('vertex')} picks a vertex of a Pareto front: it goes "
                         "with -p 'multi(...)' of =? objectives")
    policy: Policy | MixedPolicy
    notes: tuple[str, ...] = ()
    if isinstance(asked, m.MultiProperty):
        policy, notes = _multi_policy(job.build(layout), asked, vertex, workers,
                                      job.max_memory)
    else:
        policy = solve_policy(job.mission, job.horizon_steps, job.variant, job.max_memory,
                              compiled=job.build(layout), prop=asked)
    result = PolicyResult(job.mission, policy, job.horizon_seconds, job.alpha, notes=notes)
    result.timings["solve"] = time.perf_counter() - clock
    return result


def _multi_policy(compiled: CompiledModel, prop: m.MultiProperty, vertex: int | None,
                  workers: int | None, budget: int | None
                  ) -> tuple[Policy | MixedPolicy, tuple[str, ...]]:
    """The (possibly mixed) optimal policy of a constrained `multi` query, or the policy of
    a Pareto front's vertex, and the notes about its workers
    (`compiler.guard.guard_workers`)."""
    from uvcheck.compiler.guard import guard_workers
    from uvcheck.execution.policies import constrained_policy, vertex_policy
    objectives, _ = compiled.objectives(prop)
    count, note = guard_workers(compiled.mdp, workers, budget, objectives)
    notes = () if note is None else (note,)
    if prop.objectives[1].threshold is None:
        if vertex is None:
            raise UsageError(f"{prop.text} asks for a Pareto front, a policy per vertex: give "
                             f"{parameter('vertex')} N for the policy of its N-th vertex, or "
                             "the objectives after the first thresholds (P>=p) for the one "
                             "policy that meets them best")
        return vertex_policy(compiled, prop, vertex, workers=count), notes
    policy = constrained_policy(compiled, prop, workers=count)
    if policy is None:
        raise UsageError(f"no policy meets {prop.constraints_text}, so {prop.text} has no "
                         "policy")
    return policy, notes


@dataclass
class SimulationReport:
    """Everything `uvcheck simulate` prints, as data."""

    mission: m.Mission
    world: str  # the world model's variant
    controller: str  # what was executed, e.g. "S-ST-TSP policy" or "baseline (target level 3)"
    policy_variant: str | None
    horizon_seconds: float
    horizon_steps: int
    alpha: AlphaBound | None
    seed: int | SeedSequence
    rewards: object  # numpy array, one total reward per execution
    summary: dict[str, float]
    exact: float | None  # the executed controller's expected reward in the world
    policy_value: float | None  # the policy model's own optimal value
    fallbacks: int  # decisions that used the fallback rule
    fallback_runs: int  # executions with at least one
    memory: int  # controller memory values (1: memoryless)
    notes: tuple[str, ...] = ()
    timings: dict[str, float] = field(default_factory=dict)
    policy: Policy | MixedPolicy | SearchedPolicy | None = None  # when a policy was executed
    # with home=True: frequency of ending at home, its standard error, the exact probability
    home: dict | None = None
    # a policy of a multi(...) property: the exact value of each objective in the world
    objectives: dict[str, float] | None = None

    def as_dict(self) -> dict:
        data = {"model": self.mission.name, "file": self.mission.source, "world": self.world,
                "controller": self.controller, "policy_model": self.policy_variant,
                "time_step_seconds": self.mission.time_step,
                "horizon_seconds": self.horizon_seconds, "horizon_steps": self.horizon_steps,
                "alpha": list(self.alpha.alpha) if self.alpha else None,
                "runs": self.summary["runs"], "seed": self.seed,
                "mean": self.summary["mean"], "std": self.summary["std"],
                "standard_error": self.summary["sem"], "min": self.summary["min"],
                "max": self.summary["max"], "exact": self.exact,
                "policy_value": self.policy_value, "fallbacks": self.fallbacks,
                "fallback_runs": self.fallback_runs, "controller_memory": self.memory,
                "notes": list(self.notes), "timings_seconds": self.timings}
        if self.home is not None:
            data["home"] = self.home
        if self.objectives is not None:
            data["objectives"] = self.objectives
        return data


def simulate(path: str | Path, horizon: str | float | None = None,
             alpha: str | tuple | None = None, variant: str | None = None,
             world: str | None = None, runs: int = 1000, seed: int | SeedSequence = 1,
             baseline: bool = False, target_level: int | None = None,
             policy_file: str | Path | None = None, exact: bool = True,
             max_memory: str | int | None = None, layout: str = "auto",
             home: bool = False, receding: int | None = None) -> SimulationReport:
    """Execute a policy (the optimal one of `variant`, the one in `policy_file`, or the
    baseline) `runs` times in the world model (default I-AD-FN) of the same mission, and
    compute its exact expected value there (mission model §5). The executed policy is
    `SimulationReport.policy` (`uvcheck.outputs` writes it and a histogram of the rewards).
    An optimal policy is solved in `layout` (as in `check`); the same policy either way.
    With `home`, also how often the executions ended at home (stopped at the start node)
    and, unless `exact` is off, the exact probability of that (`SimulationReport.home`).
    With `receding` (a number of states), the controller is the bounded engine's
    receding-horizon search instead (docs/bounds.md): it re-plans at every decision with a
    focused search of at most that many states, in the I-AD-FN world."""
    import numpy as np

    from uvcheck.execution.controllers import Baseline, TranslatedPolicy
    from uvcheck.execution.evaluate import Executor, exact_value, exact_with_home
    from uvcheck.execution.policies import optimal_policy as solve_policy
    from uvcheck.execution.policy_file import load_policy
    from uvcheck.execution.simulator import simulate as run_simulation
    from uvcheck.execution.world import WorldModel

    _check_simulation_options(runs, seed, baseline, variant, policy_file, target_level)
    if receding is not None:
        _check_receding(receding, baseline, variant, policy_file, world)
    timings: dict[str, float] = {}
    clock = time.perf_counter()
    mission = load(path)
    loaded = load_policy(policy_file) if policy_file is not None else None
    own_steps = loaded.horizon_steps if loaded is not None and horizon is None \
        and alpha is None else None
    job = prepare(mission, horizon, alpha, variant, max_memory, horizon_steps=own_steps)
    steps, budget = job.horizon_steps, job.max_memory
    world_variant = parse_variant(world)
    notes: list[str] = []
    policy = None
    searched = replanning = None
    if receding is not None:
        from uvcheck.bounded import receding_controller
        replanning = receding_controller(mission, steps, receding, budget)
        notes.append("the receding-horizon search re-plans at every decision: its exact "
                     f"value searches from every state it reaches (at most "
                     f"{RECEDING_EXACT_SEARCHES:,} more searches, else the simulated mean "
                     "alone)")
    elif loaded is not None and loaded.fallback is not None:  # a searched policy: no model
        world_model = WorldModel.of(mission, steps, world_variant, budget)
        searched = loaded.searched(world_model, _fallback(loaded.fallback, world_model, budget))
        if loaded.horizon_steps != steps:
            notes.append(f"the policy in {policy_file} was searched for "
                         f"{loaded.horizon_steps} steps and runs here for {steps}: its "
                         "value there is not this run's (the exact line is)")
            searched.value = None
    elif loaded is not None:
        policy = loaded.bind(mission, budget,
                             _policy_layout(layout, loaded.variant, world_variant))
        if loaded.horizon_steps != steps:  # its own value is for another bound
            notes.append(f"the policy in {policy_file} was computed for "
                         f"{loaded.horizon_steps} steps and runs here for {steps}: its "
                         "value there is not this run's (the exact line is)")
            policy.value = None
    elif not baseline:
        chosen = _policy_layout(layout, job.variant, world_variant)
        policy = solve_policy(mission, steps, job.variant, budget, compiled=job.build(chosen))
        notes += list(policy.compiled.notes)
    given = searched or replanning
    model = given.world if given is not None else \
        WorldModel.of(mission, steps, world_variant, budget)
    if policy is not None and policy.compiled.variant == model.variant \
            and policy.compiled.horizon_steps == steps:  # the policy model is the world
        model = WorldModel.of(mission, steps, model.variant, budget, policy.compiled)
    notes += list(model.notes)
    _guard_simulation(model.arrays, runs, budget)
    # (controller, probability): one, or the components of a mixed policy
    parts = ([(given, 1.0)] if given is not None
             else [(Baseline(model, target_level), 1.0)] if policy is None
             else [(TranslatedPolicy(model, p), w) for p, w in _components(policy)])
    timings["policy"] = time.perf_counter() - clock
    clock = time.perf_counter()
    rng = np.random.default_rng(seed)
    sims, homes = [], []
    for (controller, _), count in zip(parts, _split_runs(runs, [w for _, w in parts], rng)):
        if count:
            executor = Executor(controller)
            sims.append(run_simulation(model.arrays, executor, count, rng))
            homes.append(executor.home)
    sim = _merged(sims)
    timings["simulate"] = time.perf_counter() - clock
    value, home_exact, objectives = None, None, None
    if exact:
        clock = time.perf_counter()
        if replanning is not None:
            replanning.allow(RECEDING_EXACT_SEARCHES)
        try:
            if home:  # one forward pass gives both
                outcomes = [(w, exact_with_home(c)) for c, w in parts]
                value = sum(w * reward for w, (reward, _) in outcomes)
                home_exact = sum(w * at_home for w, (_, at_home) in outcomes)
            else:
                value = sum(w * exact_value(c) for c, w in parts)
            timings["exact"] = time.perf_counter() - clock
        except (BudgetError, ModelError) as err:  # too large: the simulation still stands
            notes.append(f"no exact evaluation: {err.message}")
        if value is not None and policy is not None and isinstance(policy.prop,
                                                                   m.MultiProperty):
            try:  # on the world's compiled model: it must fit, and answer the objectives
                objectives = _exact_objectives(policy.prop, parts)
                timings["exact"] = time.perf_counter() - clock
            except (BudgetError, ModelError) as err:
                notes.append(f"no exact value of the objectives: {err.message}")
    description = parts[0][0].description
    if len(parts) > 1:
        assert policy is not None  # only a mixed policy has several parts
        description = (f"mixture of {count_word(len(parts))} {policy.variant} policies "
                       f"(weights {and_list(f'{w:.6g}' for _, w in parts)}, drawn at the "
                       "start)")
    report = SimulationReport(
        mission, model.variant.name, description,
        policy.variant.name if policy is not None else None, job.horizon_seconds, steps,
        job.alpha, seed, sim.rewards, sim.summary(), value,
        policy.value if policy is not None else None, int(sim.fallbacks.sum()),
        int((sim.fallbacks > 0).sum()), max(c.n_memory for c, _ in parts), tuple(notes),
        timings, policy if searched is None else searched)
    if home:
        report.home = _home_summary(np.concatenate(homes), home_exact)
    report.objectives = objectives
    return report


def _exact_objectives(prop: m.MultiProperty, parts) -> dict[str, float]:
    """Each objective's exact value under the executed (mixture of) controllers."""
    import numpy as np

    from uvcheck.execution.evaluate import exact_objectives
    total = np.zeros(len(prop.objectives))
    for controller, weight in parts:
        total += weight * np.asarray(exact_objectives(controller, prop))
    return {o.text: float(v) for o, v in zip(prop.objectives, total)}


def _components(policy) -> list:
    """(policy, probability) of each deterministic policy a policy mixes."""
    from uvcheck.execution.policies import MixedPolicy
    return list(policy.components) if isinstance(policy, MixedPolicy) else [(policy, 1.0)]


def _split_runs(runs: int, weights: list[float], rng) -> list[int]:
    """How many executions follow each component: all of them for one (no draw, so a seed
    gives the same numbers as ever), a binomial draw for two (as ever), a multinomial one
    for more."""
    if len(weights) == 1:
        return [runs]
    if len(weights) == 2:
        first = int(rng.binomial(runs, weights[0]))
        return [first, runs - first]
    return [int(n) for n in rng.multinomial(runs, weights)]


def _merged(sims):
    """The executions of the components as one simulation."""
    if len(sims) == 1:
        return sims[0]
    import numpy as np

    from uvcheck.execution.simulator import Simulation
    return Simulation(*(np.concatenate([getattr(s, f) for s in sims])
                        for f in ("rewards", "final_tau", "actions", "fallbacks")))


def _home_summary(ended_home, exact: float | None) -> dict:
    """How often the executions ended at home, its standard error, and the exact value."""
    import numpy as np
    n = len(ended_home)
    frequency = float(np.mean(ended_home))
    return {"frequency": frequency,
            "standard_error": math.sqrt(frequency * (1 - frequency) / n), "exact": exact}


def check_most_runs(runs: int) -> None:
    """UsageError, before any work, for more executions than one simulation makes
    (`MAX_RUNS`): of `simulate` and `experiment table1`.

    >>> check_most_runs(1000)
    """
    if runs > MAX_RUNS:
        raise UsageError(f"{parameter('runs', f'{runs:,}')} is more than {MAX_RUNS:,}: run "
                         "the simulation several times with different seeds instead")


def _check_simulation_options(runs, seed, baseline, variant, policy_file,
                              target_level) -> None:
    """Options of `simulate` that do not fit together or are out of range (UsageError),
    before any work."""
    if target_level is not None and not baseline:
        raise UsageError(f"{parameter('target_level')} is the baseline's: add "
                         f"{parameter('baseline', True)}")
    if runs < 1:
        raise UsageError(f"{parameter('runs')} must be at least 1")
    check_most_runs(runs)
    if isinstance(seed, int) and seed < 0:
        raise UsageError(f"{parameter('seed')} must be a non-negative integer, not {seed}")
    if baseline and (variant is not None or policy_file is not None):
        raise UsageError(f"{parameter('baseline', True)} runs the rule-based baseline: it "
                         f"takes no {parameter('variant')} or {parameter('policy_file')}")
    if policy_file is not None and variant is not None:
        raise UsageError(f"{parameter('policy_file')} gives the policy (and its model): "
                         f"drop {parameter('variant')}")


RECEDING_EXACT_SEARCHES = 5_000  # searches the receding controller's exact value may take


def _check_receding(receding: int, baseline, variant, policy_file, world) -> None:
    """The receding-horizon search's options (UsageError), before any work."""
    if receding < 1:
        raise UsageError(f"{parameter('receding', receding)} must be at least 1 state")
    given = [name for name, value in (("baseline", baseline), ("variant", variant),
                                      ("policy_file", policy_file), ("world", world)) if value]
    if given:
        raise UsageError(f"{parameter('receding')} runs the bounded engine's search in the "
                         f"I-AD-FN world: it takes no {parameter(given[0])}")


def _fallback(name: str, world, budget: int | None):
    """The controller a searched policy's file hands over to, by its name there: the section
    tour or the tour's policy (reached off its tour by a shortest path), solved again."""
    from uvcheck.execution.controllers import TourFromAnywhere, TranslatedPolicy
    from uvcheck.execution.policies import optimal_policy
    from uvcheck.execution.policy_file import SECTION_TOUR
    from uvcheck.execution.section_tour import SectionTourPolicy

    if name.startswith(SECTION_TOUR):
        return SectionTourPolicy.solved(world, name[len(SECTION_TOUR):])
    tour = optimal_policy(world.mission, world.horizon_steps, Variant.parse(name), budget)
    return TourFromAnywhere(TranslatedPolicy(world, tour))


def _policy_layout(layout: str, policy: Variant, world: Variant | None) -> str:
    """The layout of a policy executed in `world`: "auto" means the same numbers as dense,
    so it takes the reachable layout only where the policy model is the world (its states
    are then all the world meets); a reachable policy elsewhere stops, as a fallback, in
    world states its model does not reach in time."""
    from uvcheck.compiler.variants import WORLD
    if layout == "auto" and policy.normalised()[0] != (world or WORLD).normalised()[0]:
        return "dense"
    return layout


def _guard_simulation(world, runs: int, budget: int | None) -> None:
    """BudgetError if `runs` executions, which advance together, would not fit in the
    memory budget (None: the default)."""
    from uvcheck.execution.simulator import simulation_bytes
    from uvcheck.resources import default_budget, over_budget_texts
    need, budget = simulation_bytes(world, runs), budget or default_budget()
    if need > budget:
        need_text, budget_given = over_budget_texts(need, budget)
        raise BudgetError(f"{runs:,} runs need {need_text}, more than the memory budget of "
                          f"{budget_given} ({parameter('max_memory')}): give fewer "
                          f"{parameter('runs')} and repeat with other seeds")


def explicit_mdp(path: str | Path, horizon: str | float | None = None,
                 variant: str | None = None, alpha: str | tuple | None = None,
                 max_memory: str | int | None = None, layout: str = "auto"):
    """The flat explicit MDP of a model (what PRISM or Storm would build), with a label
    bit-vector per property target: for inspection and other tools. `layout` as in
    `check` (the states are the same; their order follows the layout). Where a property
    asks about "home", the mission ended by a stop at the start node has its own end state
    (the last), as in `check`'s counts and the PRISM export.

    >>> flat = explicit_mdp("models/uv_tiny.uvm", horizon="1min")
    >>> flat.n_states, flat.transitions.nnz
    (53, 323)
    """
    from uvcheck.compiler.labels import property_uses_home
    from uvcheck.engine.explicit import flatten
    job = prepare(path, horizon, alpha, variant, max_memory)
    compiled = job.build(layout)
    # A property answerable in this variant's state with one target (not multi(...)).
    queries = {prop.name: question(compiled, prop).query for prop in job.properties}
    targets = {name: query.target for name, query in queries.items() if query is not None}
    # The home end state where a property asks about "home", as `check` counts it.
    home = compiled.home_choices() if any(map(property_uses_home, job.properties)) else None
    return flatten(compiled.mdp, targets, home)
