"""The Python API behind the command line: load a model, compile it, answer its properties.

Every entry point (`check`, `optimal_policy`, `simulate`, `explicit_mdp`, `export_prism`,
and the experiments) starts from one `Job`, made by `prepare`: the checked mission, its
time bound, planning model, memory budget and properties.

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

from uvcheck.compiler import model as m
from uvcheck.compiler.build import CompiledModel, build
from uvcheck.compiler.checker import UNIT_SECONDS, check_program, check_property
from uvcheck.compiler.parser import parse_file, parse_property
from uvcheck.compiler.variants import Variant
from uvcheck.engine.reachability import ModelSize, model_size
from uvcheck.engine.sweep import TimedSolution, solve
from uvcheck.errors import BudgetError, ModelError, NotApplicable, UsageError
from uvcheck.figures import png_bytes
from uvcheck.files import outputs, write_atomic, write_output, writing
from uvcheck.resources import parse_bytes

if TYPE_CHECKING:  # loaded on use: the tour planner (networkx) only when --alpha is used
    from fractions import Fraction

    import numpy as np
    from numpy.random import SeedSequence

    from uvcheck.alpha import AlphaBound
    from uvcheck.engine.multi import Mixture, Vertex
    from uvcheck.execution.policies import MixedPolicy, Policy

__all__ = ["DEFAULT_PROPERTY", "MAX_HORIZON_STEPS", "MAX_RUNS", "CheckResult", "Job",
           "PolicyResult", "SimulationReport", "check", "explicit_mdp", "export_prism", "load",
           "optimal_policy", "parse_horizon", "parse_variant", "prepare", "resolve_properties",
           "simulate", "write_policy"]

DEFAULT_PROPERTY = 'R{"reward"}max=? [ F "end" ]'
MAX_HORIZON_STEPS = 10**6  # each step of the count and of every solve costs 20-70 µs
MAX_RUNS = 10**7  # about 20 GB and an hour of simulating on the tiny maps
_HORIZON = re.compile(r"^\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*(s|min|h)?\s*$")


def parse_horizon(text: str | float) -> float:
    """A time bound in seconds from `600`, `10min`, `1.5 h` (a bare number is seconds).

    >>> parse_horizon("10min")
    600.0
    """
    if isinstance(text, (int, float)):
        seconds = float(text)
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


def resolve_properties(mission: m.Mission, extra: tuple[str, ...] = ()) -> tuple[m.Property, ...]:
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
    properties: tuple[m.Property, ...]

    def build(self, layout: str = "dense") -> CompiledModel:
        """The time-layered MDP of the job (stops at the memory guard first); `layout` as
        in `compiler.build.build` (free navigation: dense, reachable or auto)."""
        return build(self.mission, self.horizon_steps, self.variant, self.max_memory, layout)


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
    budget = parse_bytes(max_memory) if isinstance(max_memory, str) else max_memory
    mission = model if isinstance(model, m.Mission) else load(model, budget)
    seconds, bound, steps = _time_bound(mission, horizon, alpha, horizon_steps)
    chosen = parse_variant(variant) or mission.variant
    props = resolve_properties(mission, tuple(properties))
    return Job(mission, seconds, steps, bound, chosen, budget, props)


def _time_bound(mission: m.Mission, horizon, alpha, horizon_steps
                ) -> tuple[float, "AlphaBound | None", int]:
    """(seconds, α bound or None, steps); the one guard on the number of steps."""
    if horizon is not None and alpha is not None:
        raise UsageError("give either a horizon (--horizon) or alpha (--alpha), not both")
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
        raise UsageError("no horizon: give --horizon T, --alpha A1,A2,... or "
                         "'horizon = T;' in the model header")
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


# ---- check: the values of the properties ------------------------------------------------
@dataclass
class CheckResult:
    """Everything `uvcheck model.uvm` prints, as data."""

    mission: m.Mission
    compiled: CompiledModel
    horizon_seconds: float
    size: ModelSize | None
    values: dict[str, float]
    properties: tuple[m.Property, ...]
    solutions: dict[str, TimedSolution]
    timings: dict[str, float] = field(default_factory=dict)
    # the model's own properties this variant's state cannot answer, with the reason
    not_applicable: dict[str, str] = field(default_factory=dict)
    alpha: AlphaBound | None = None  # when the bound came from --alpha
    exact_values: dict[str, Fraction | float] | None = None  # exact=True: rational values
    multi: dict[str, MultiAnswer] = field(default_factory=dict)  # the multi(...) properties

    @property
    def horizon_steps(self) -> int:
        return self.compiled.horizon_steps

    @property
    def curves(self) -> dict[str, np.ndarray]:
        """Per answered property solved for a curve: its optimal value for every horizon
        h = 0..H (a numpy array), from the one sweep (`engine.sweep.TimedSolution.curve`)."""
        return {name: solution.curve() for name, solution in self.solutions.items()
                if solution.initial_by_layer is not None}

    @property
    def verdicts(self) -> dict[str, bool]:
        """The answered threshold properties (`P>=0.9 [ ... ]`): whether each holds, as
        decided by its value (the optimum in `Property.direction`)."""
        verdicts = {p.name: p.threshold.holds(self.values[p.name]) for p in self.properties
                    if p.threshold is not None and p.name in self.values}
        verdicts.update({name: answer.verdict for name, answer in self.multi.items()
                         if answer.verdict is not None})
        return verdicts

    def tour(self):
        """The fixed tour of a TSP model; for a free-navigation model, the one a TSP model
        of the same mission would follow (`compiler.tour`)."""
        if self.compiled.tour is not None:
            return self.compiled.tour
        from uvcheck.compiler.tour import plan_tour
        return plan_tour(self.mission)


def check(path: str | Path, horizon: str | float | None = None, properties: tuple[str, ...] = (),
          variant: str | None = None, count_states: bool = True, keep_policy: bool = False,
          max_memory: str | int | None = None,
          progress: Callable[[str, int, int], None] | None = None,
          alpha: str | tuple | None = None, exact: bool = False,
          layout: str = "auto", export: str | Path | None = None,
          curve: str | Path | None = None, pareto: str | Path | None = None) -> CheckResult:
    """Load, compile and solve a model: the values of its properties at the initial state.
    The time bound is `horizon`, or H(`alpha`) (`compiler.alpha`), or the model's default.
    `layout`: "dense", "reachable" or "auto" (free navigation; the values are the same).
    With `exact`, each answered property is solved again in rational arithmetic
    (`engine.exact`, small models only) into `exact_values`. With `export`, the model is
    first written in the PRISM language there (`export_prism`: text, so before any build,
    and whatever the model's size). With `curve` (a .csv or .png name), each property's
    optimal value for every horizon 0..H, from the same sweep, is written there
    (`write_curve`; `CheckResult.curves`). With `pareto` (a .png name), the Pareto fronts
    of the multi-objective properties are drawn there (`pareto_png`)."""
    clock = time.perf_counter()
    job = prepare(path, horizon, alpha, variant, max_memory, properties)
    if curve is not None:
        _check_curve(curve, job.properties)
    if pareto is not None:
        _check_pareto(pareto, job.properties)
    if export is not None:
        export_prism(job, export)
    timings = {"parse": time.perf_counter() - clock}
    clock = time.perf_counter()
    compiled = job.build(layout)
    timings["build"] = time.perf_counter() - clock
    size = None
    if count_states:
        clock = time.perf_counter()
        counting = (lambda done: progress("count", done, compiled.horizon_steps + 1)) \
            if progress else None
        from uvcheck.compiler.labels import with_home_end
        size = with_home_end(model_size(compiled.mdp, counting), job.properties)
        timings["count"] = time.perf_counter() - clock
    if exact:  # the exact mode's size limit before the float solve, not after it
        _check_exact_fits(compiled, job.properties)
    clock = time.perf_counter()
    values, solutions, not_applicable = {}, {}, {}
    multi: dict[str, MultiAnswer] = {}
    for prop in job.properties:
        if prop.operator == "multi":
            multi[prop.name] = _solve_multi(compiled, prop)
            values[prop.name] = multi[prop.name].value
            continue
        try:
            query = compiled.query(prop)
        except NotApplicable as err:
            if properties:  # asked for on the command line: an error
                raise
            not_applicable[prop.name] = err.message
            continue
        report = (lambda done, name=prop.name: progress(name, done, compiled.horizon_steps + 1)) \
            if progress else None
        solution = solve(compiled.mdp, query, keep_policy=keep_policy, progress=report,
                         initial_by_layer=curve is not None)
        values[prop.name] = solution.initial_value
        solutions[prop.name] = solution
    timings["solve"] = time.perf_counter() - clock
    result = CheckResult(job.mission, compiled, job.horizon_seconds, size, values,
                         job.properties, solutions, timings, not_applicable, job.alpha,
                         multi=multi)
    if exact:
        result.exact_values = _exact_values(compiled, job.properties, values, multi)
    if curve is not None:
        write_curve(curve, result)
    if pareto is not None:
        write_output(pareto, pareto_png(result))
    return result


def _check_pareto(path: str | Path, properties) -> None:
    if Path(path).suffix.lower() != ".png":
        raise UsageError(f"--pareto draws a .png picture, not {str(path)!r}")
    if not any(p.operator == "multi" and all(o.threshold is None for o in p.objectives)
               for p in properties):
        raise UsageError("--pareto draws the front of a multi(...) query with two =? "
                         "objectives, and there is none")


def pareto_png(result: CheckResult) -> bytes:
    """The Pareto fronts of `result`'s multi-objective properties, one panel each: the
    vertices (deterministic policies) and the segments between them (their mixtures)."""

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fronts = [answer for answer in result.multi.values() if answer.pareto]
    fig, axes = plt.subplots(1, len(fronts), figsize=(6 * len(fronts), 4.5), squeeze=False)
    for ax, answer in zip(axes[0], fronts):
        xs = [v.values[0] for v in answer.front]
        ys = [v.values[1] for v in answer.front]
        ax.plot(xs, ys, "-o", color="#4878a8", ms=4)
        ax.set_xlabel(answer.prop.objectives[0].text)
        ax.set_ylabel(answer.prop.objectives[1].text)
        ax.set_title(f"{result.mission.name}: Pareto front, {len(xs)} vertices", fontsize=10)
        ax.grid(alpha=0.3)
    return png_bytes(fig, dpi=110, bbox_inches="tight")


_CURVE_FORMATS = (".csv", ".png")


def _check_curve(path: str | Path, properties) -> None:
    """Before any work: a curve file the command can write, for properties that have one."""
    from uvcheck.compiler.labels import curve_obstacle
    if Path(path).suffix.lower() not in _CURVE_FORMATS:
        raise UsageError(f"--curve writes a .csv table or a .png picture, not {str(path)!r}")
    for prop in properties:
        reason = curve_obstacle(prop)
        if reason is not None:
            raise ModelError(f"--curve: the sweep gives no value against the horizon for "
                             f"{prop.text!r}: {reason}; check it with --horizon at each bound "
                             "instead", prop.pos)


def write_curve(path: str | Path, result: CheckResult) -> Path:
    """Each answered property's optimal value for every horizon 0..H (`CheckResult.curves`)
    as a CSV table (`horizon_steps,horizon_seconds,<property>...`) or a PNG picture."""
    curves = result.curves
    steps = range(result.horizon_steps + 1)
    seconds = [h * result.mission.time_step for h in steps]
    path = Path(path)
    with writing(path):
        if path.suffix.lower() == ".png":
            return write_atomic(path, _curve_png(seconds, curves, result.mission.name))
        header = ",".join(["horizon_steps", "horizon_seconds",
                           *(_csv_field(name) for name in curves)])
        rows = [",".join([str(h), repr(float(seconds[h])),
                          *("inf" if math.isinf(v[h]) else repr(float(v[h]))
                            for v in curves.values())]) for h in steps]
        return write_atomic(path, "\n".join([header, *rows]) + "\n")


def _curve_png(seconds, curves: dict, title: str) -> bytes:
    """Value against the time bound, one line per property (infinite values left out)."""

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, ax = plt.subplots(figsize=(7, 4))
    for name, values in curves.items():
        shown = np.where(np.isinf(values), np.nan, values)
        ax.step(seconds, shown, where="post", label=name)
    ax.set_xlabel("time bound (s)")
    ax.set_ylabel("optimal value")
    ax.set_title(f"{title}: value against the time bound", fontsize=10)
    ax.legend(fontsize=8)
    return png_bytes(fig, dpi=110, bbox_inches="tight")


def _csv_field(text: str) -> str:
    return '"' + text.replace('"', '""') + '"' if any(c in text for c in ',"\n') else text


@dataclass
class MultiAnswer:
    """The answer to a `multi(A, B)` property (`engine.multi`).

    - both objectives `=?`: `front`, the Pareto front's vertices (deterministic policies),
      from the best A to the best B; `value` is NaN;
    - A `=?`, B a threshold: `optimum`, the best A among the policies that meet B — one
      deterministic policy or the mixture of two (None: no policy meets B, `value` NaN);
    - both thresholds: `verdict`, whether one policy meets both (`value`: the best A among
      those that meet B).
    """

    prop: m.Property
    front: list[Vertex] = field(default_factory=list)
    optimum: Mixture | None = None
    verdict: bool | None = None

    @property
    def pareto(self) -> bool:
        return all(o.threshold is None for o in self.prop.objectives)

    @property
    def value(self) -> float:
        if self.optimum is None:
            return math.nan
        return self.optimum.values[0]


def _solve_multi(compiled: CompiledModel, prop: m.Property) -> MultiAnswer:
    from uvcheck.compiler.labels import objectives_of, property_uses_home
    from uvcheck.engine.multi import constrained_optimum, pareto_front
    objectives = objectives_of(prop, compiled.mdp.rewards)
    home = compiled.home_choices() if property_uses_home(prop) else None
    first, second = prop.objectives
    answer = MultiAnswer(prop)
    if second.threshold is None:
        answer.front = pareto_front(compiled.mdp, objectives, home)
        return answer
    answer.optimum = constrained_optimum(compiled.mdp, objectives, second.threshold.value,
                                         home)
    if first.threshold is not None:
        answer.verdict = answer.optimum is not None and first.threshold.holds(answer.value)
    return answer


def _check_exact_fits(compiled: CompiledModel, properties) -> None:
    """TooLargeForExact now if a property's exact solve would refuse the model (see
    `engine.exact.check_fits`); a property that does not apply is left to the solve."""
    from uvcheck.engine.exact import check_fits
    for prop in properties:
        if prop.operator == "multi":  # its exact optimum needs the float search's policies
            continue
        try:
            query = compiled.query(prop)
        except NotApplicable:
            continue
        check_fits(compiled.mdp, query)


def _exact_values(compiled: CompiledModel, properties, answered, multi=None) -> dict:
    """Each answered property again, in exact rational arithmetic (TooLargeForExact, a
    BudgetError, beyond the exact mode's size); a constrained multi-objective query's
    optimum from the exact values of its policies (`_exact_optimum`; a front has none)."""
    from uvcheck.engine.exact import solve_exact
    exact = {}
    for prop in properties:
        if prop.name not in answered:
            continue
        if prop.operator != "multi":
            exact[prop.name] = solve_exact(compiled.mdp, compiled.query(prop)).initial_value
        elif multi and multi[prop.name].optimum is not None:
            exact[prop.name] = _exact_optimum(compiled, prop, multi[prop.name].optimum)
    return exact


def _exact_optimum(compiled: CompiledModel, prop: m.Property, optimum):
    """The optimum of a constrained query in rational arithmetic: the policies the float
    search found, evaluated exactly, mixed with the weight that meets the bound exactly."""
    from uvcheck.compiler.labels import objectives_of, property_uses_home
    from uvcheck.engine.exact import rational, solve_exact
    from uvcheck.engine.multi import objective_query
    home = compiled.home_choices() if property_uses_home(prop) else None
    objectives = objectives_of(prop, compiled.mdp.rewards)

    def values(vertex):
        return [solve_exact(compiled.mdp, objective_query(o, home), policy=vertex.policy)
                .initial_value for o in objectives]

    low = values(optimum.first)
    if optimum.first is optimum.second or optimum.weight >= 1.0:
        return low[0]
    high = values(optimum.second)
    threshold = prop.objectives[1].threshold
    assert threshold is not None
    bound = rational(threshold.value)
    weight = (high[1] - bound) / (high[1] - low[1])
    return weight * low[0] + (1 - weight) * high[0]


def export_prism(source: CheckResult | Job, path: str | Path) -> tuple[Path, Path]:
    """Write the MDP of a checked result (or of a job, compiled for this) in the PRISM
    language to `path` and its properties to `path` with the suffix .props, atomically;
    returns the two paths."""
    if isinstance(source, Job):  # the export is text: it needs the space, not the build
        from uvcheck.compiler.build import planning_space
        space, steps = planning_space(source.mission, source.variant)[0], source.horizon_steps
    else:
        space, steps = source.compiled.space, source.compiled.horizon_steps
    model_text, props_text = space.export_prism(steps, source.properties)
    path = Path(path)
    with writing(path), outputs():  # both files, or neither
        return (write_atomic(path, model_text),
                write_atomic(path.with_suffix(".props"), props_text))


# ---- policies and simulation (mission model §5) -------------------------------------------
@dataclass
class PolicyResult:
    """An optimal policy, and where it was written."""

    mission: m.Mission
    policy: Policy | MixedPolicy
    horizon_seconds: float
    alpha: AlphaBound | None
    rows: int | None = None
    path: Path | None = None
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def horizon_steps(self) -> int:
        return self.policy.compiled.horizon_steps


def optimal_policy(path: str | Path, horizon: str | float | None = None,
                   alpha: str | tuple | None = None, variant: str | None = None,
                   max_memory: str | int | None = None, out: str | Path | None = None,
                   layout: str = "auto", prop: str | None = None) -> PolicyResult:
    """The optimal policy of `prop` (a property's text; default R{"reward"}max=? [ F "end" ])
    (written to `out` if given: CSV, or JSON for a .json name; docs/policies.md), solved in
    `layout` (as in `check`)."""
    from uvcheck.execution.policies import optimal_policy as solve_policy
    clock = time.perf_counter()
    job = prepare(path, horizon, alpha, variant, max_memory,
                  properties=(prop,) if prop is not None else ())
    asked = job.properties[0] if prop is not None else None
    policy: Policy | MixedPolicy
    if asked is not None and asked.operator == "multi":
        policy = _constrained_policy(job.build(layout), asked)
    else:
        policy = solve_policy(job.mission, job.horizon_steps, job.variant, job.max_memory,
                              compiled=job.build(layout), prop=asked)
    result = PolicyResult(job.mission, policy, job.horizon_seconds, job.alpha)
    result.timings["solve"] = time.perf_counter() - clock
    if out is not None:
        clock = time.perf_counter()
        result.rows = write_policy(out, policy)
        result.path = Path(out)
        result.timings["write"] = time.perf_counter() - clock
    return result


def _constrained_policy(compiled: CompiledModel, prop: m.Property):
    """The (possibly mixed) optimal policy of a constrained `multi` query."""
    from uvcheck.execution.policies import constrained_policy
    if prop.objectives[1].threshold is None:
        raise UsageError(f"{prop.text} asks for a Pareto front, a policy per vertex: give "
                         "the second objective a threshold (P>=p) for the one policy that "
                         "meets it best")
    policy = constrained_policy(compiled, prop)
    if policy is None:
        raise UsageError(f"no policy meets {prop.objectives[1].text}, so {prop.text} has no "
                         "policy")
    return policy


def write_policy(path: str | Path, policy) -> int:
    """Write a policy file (CSV, or JSON for a .json name) atomically; returns its rows."""
    from uvcheck.execution.policy_file import format_of, policy_text
    text, rows = policy_text(policy, format_of(path))
    write_output(path, text)
    return rows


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
    policy: Policy | MixedPolicy | None = None  # when a policy was executed
    # with home=True: frequency of ending at home, its standard error, the exact probability
    home: dict | None = None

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
        return data


def simulate(path: str | Path, horizon: str | float | None = None,
             alpha: str | tuple | None = None, variant: str | None = None,
             world: str | None = None, runs: int = 1000, seed: int | SeedSequence = 1,
             baseline: bool = False, target_level: int | None = None,
             policy_file: str | Path | None = None, exact: bool = True,
             max_memory: str | int | None = None, policy_out: str | Path | None = None,
             histogram: str | Path | None = None, layout: str = "auto",
             home: bool = False) -> SimulationReport:
    """Execute a policy (the optimal one of `variant`, the one in `policy_file`, or the
    baseline) `runs` times in the world model (default I-AD-FN) of the same mission, and
    compute its exact expected value there (mission model §5). The executed policy is
    written to `policy_out` and a histogram of the rewards (PNG) to `histogram`, if given.
    An optimal policy is solved in `layout` (as in `check`); the same policy either way.
    With `home`, also how often the executions ended at home (stopped at the start node)
    and, unless `exact` is off, the exact probability of that (`SimulationReport.home`)."""
    import numpy as np

    from uvcheck.execution.controllers import Baseline, TranslatedPolicy
    from uvcheck.execution.evaluate import Executor, exact_home, exact_value
    from uvcheck.execution.policies import optimal_policy as solve_policy
    from uvcheck.execution.policy_file import load_policy
    from uvcheck.execution.simulator import simulate as run_simulation
    from uvcheck.execution.world import WorldModel

    _check_simulation_options(runs, seed, baseline, variant, policy_file, target_level,
                              policy_out)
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
    if loaded is not None:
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
    model = WorldModel.of(mission, steps, world_variant, budget)
    if policy is not None and policy.compiled.variant == model.variant \
            and policy.compiled.horizon_steps == steps:  # the policy model is the world
        model = WorldModel.of(mission, steps, model.variant, budget, policy.compiled)
    notes += list(model.notes)
    _guard_simulation(model.arrays, runs, budget)
    # (controller, probability): one, or the two components of a mixed policy
    parts = ([(Baseline(model, target_level), 1.0)] if policy is None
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
    value, home_exact = None, None
    if exact:
        clock = time.perf_counter()
        try:
            value = sum(w * exact_value(c) for c, w in parts)
            home_exact = sum(w * exact_home(c) for c, w in parts) if home else None
            timings["exact"] = time.perf_counter() - clock
        except (BudgetError, ModelError) as err:  # too large: the simulation still stands
            notes.append(f"no exact evaluation: {err.message}")
    description = parts[0][0].description
    if len(parts) == 2:
        assert policy is not None  # only a mixed policy has two parts
        description = (f"mixture of two {policy.variant} policies (weights "
                       f"{parts[0][1]:.6g} and {parts[1][1]:.6g}, drawn at the start)")
    report = SimulationReport(
        mission, model.variant.name, description,
        policy.variant.name if policy is not None else None, job.horizon_seconds, steps,
        job.alpha, seed, sim.rewards, sim.summary(), value,
        policy.value if policy is not None else None, int(sim.fallbacks.sum()),
        int((sim.fallbacks > 0).sum()), max(c.n_memory for c, _ in parts), tuple(notes),
        timings, policy)
    if home:
        report.home = _home_summary(np.concatenate(homes), home_exact)
    if policy_out is not None:
        write_policy(policy_out, policy)
    if histogram is not None:
        write_output(histogram, _histogram_png(report))
    return report


def _components(policy) -> list:
    """(policy, probability) of each deterministic policy a policy mixes."""
    from uvcheck.execution.policies import MixedPolicy
    return list(policy.components) if isinstance(policy, MixedPolicy) else [(policy, 1.0)]


def _split_runs(runs: int, weights: list[float], rng) -> list[int]:
    """How many executions follow each component: all of them for one (no draw, so a seed
    gives the same numbers as ever), a binomial draw for two."""
    if len(weights) == 1:
        return [runs]
    first = int(rng.binomial(runs, weights[0]))
    return [first, runs - first]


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


def _check_simulation_options(runs, seed, baseline, variant, policy_file, target_level,
                              policy_out) -> None:
    """Options of `simulate` that do not fit together or are out of range (UsageError),
    before any work."""
    if target_level is not None and not baseline:
        raise UsageError("--target-level is the baseline's: add --baseline")
    if runs < 1:
        raise UsageError("--runs must be at least 1")
    if runs > MAX_RUNS:
        raise UsageError(f"--runs {runs:,} is more than {MAX_RUNS:,}: run the simulation "
                         "several times with different seeds instead")
    if isinstance(seed, int) and seed < 0:
        raise UsageError(f"--seed must be a non-negative integer, not {seed}")
    if baseline and (variant is not None or policy_file is not None):
        raise UsageError("--baseline runs the rule-based baseline: it takes no --model or "
                         "--policy")
    if policy_file is not None and variant is not None:
        raise UsageError("--policy gives the policy (and its model): drop --model")
    if baseline and policy_out is not None:
        raise UsageError("--policy-out needs a policy; the baseline has none")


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
    from uvcheck.resources import budget_text, default_budget, size_text
    need, budget = simulation_bytes(world, runs), budget or default_budget()
    if need > budget:
        raise BudgetError(f"{runs:,} runs need {size_text(need)}, more than the memory budget "
                          f"of {budget_text(budget)} (--max-memory): "
                          "give fewer --runs and repeat with other seeds")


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
    targets = {}
    for prop in job.properties:
        if prop.operator == "multi":
            continue  # two objectives, no one target
        try:
            targets[prop.name] = compiled.query(prop).target
        except NotApplicable:
            continue  # not answerable in this variant's state
    # The home end state where a property asks about "home", as `check` counts it.
    home = compiled.home_choices() if any(map(property_uses_home, job.properties)) else None
    return flatten(compiled.mdp, targets, home)


def _histogram_png(report: SimulationReport) -> bytes:
    """A histogram of the total rewards of a `SimulationReport` (with mean and exact)."""
    import matplotlib
    import numpy as np
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rewards = np.asarray(report.rewards, dtype=float)
    fig, ax = plt.subplots(figsize=(7, 4))
    distinct = np.unique(rewards)
    step = float(np.min(np.diff(distinct))) if distinct.size > 1 else 1.0
    span = float(distinct[-1] - distinct[0])
    if span / step <= 80:  # rewards on a grid (sums of level rewards): one bar per value
        edges = np.arange(distinct[0] - step / 2, distinct[-1] + step, step)
        ax.hist(rewards, bins=edges.tolist(), color="#4878a8", rwidth=0.85)
    else:
        ax.hist(rewards, bins=60, color="#4878a8", edgecolor="white")
    s = report.summary
    ax.axvline(s["mean"], color="black", lw=1.2, label=f"mean {s['mean']:.1f}")
    if report.exact is not None:
        ax.axvline(report.exact, color="#c03030", lw=1.2, ls="--",
                   label=f"exact {report.exact:.1f}")
    ax.set_xlabel("total reward")
    ax.set_ylabel("executions")
    ax.set_title(f"{report.mission.name}: {report.controller} in {report.world}, "
                 f"{report.horizon_seconds:g} s, {s['runs']} runs", fontsize=10)
    ax.legend(fontsize=8)
    return png_bytes(fig, dpi=120, bbox_inches="tight")
