"""The Python API behind the command line: load a model, compile it, answer its properties.

>>> from uvcheck.api import check
>>> result = check("models/uv_tiny.uvm", horizon="2min")   # doctest: +SKIP
>>> round(result.values["max_reward"], 3)                   # doctest: +SKIP
"""
from __future__ import annotations

import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from uvcheck.compiler import model as m
from uvcheck.compiler.build import LAYOUTS, CompiledModel, build
from uvcheck.compiler.checker import UNIT_SECONDS, check_program, check_property
from uvcheck.compiler.errors import ModelError
from uvcheck.compiler.memory import parse_bytes
from uvcheck.compiler.parser import parse_file, parse_property
from uvcheck.compiler.variants import Variant
from uvcheck.engine.reachability import ModelSize, model_size
from uvcheck.engine.sweep import TimedSolution, solve
from uvcheck.errors import UsageError

if TYPE_CHECKING:  # the tour planner (networkx) loads only when --alpha is used
    from uvcheck.compiler.alpha import AlphaBound

DEFAULT_PROPERTY = 'R{"reward"}max=? [ F "end" ]'
MAX_HORIZON_STEPS = 10**9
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
            raise ModelError(f"horizon {text!r} is not a time: expected a number with an "
                             "optional unit s, min or h (e.g. 10min)")
        seconds = float(match.group(1)) * UNIT_SECONDS[match.group(2) or "s"]
    if not seconds > 0 or seconds == float("inf"):
        raise ModelError(f"horizon {text!r} must be a positive time")
    return seconds


def load(path: str | Path) -> m.Mission:
    """Parse and check a `.uvm` file (raises ModelError with file:line:column)."""
    return check_program(parse_file(path), str(path))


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
    exact_values: dict | None = None  # --exact: each value as a Fraction

    @property
    def horizon_steps(self) -> int:
        return self.compiled.horizon_steps


def resolve_properties(mission: m.Mission, extra: tuple[str, ...] = ()) -> tuple[m.Property, ...]:
    """The ad hoc properties if any are given, else the model's own, else the default query."""
    props = [] if extra else list(mission.properties)
    texts = list(extra) or ([] if props else [DEFAULT_PROPERTY])
    for i, text in enumerate(texts):
        name = text.strip() if extra else "max_reward"
        props.append(check_property(mission, parse_property(text, f"<property {i + 1}>"), name))
    return tuple(props)


def resolve_horizon(mission: m.Mission, horizon: str | float | None = None,
                    alpha: str | tuple | None = None) -> tuple[float, "AlphaBound | None"]:
    seconds, bound = _resolve_horizon(mission, horizon, alpha)
    if not seconds / mission.time_step <= MAX_HORIZON_STEPS:
        raise ModelError(f"horizon of {seconds:g} s is more than {MAX_HORIZON_STEPS:.0e} time "
                         f"steps of {mission.time_step:g} s")
    return seconds, bound


def _resolve_horizon(mission: m.Mission, horizon: str | float | None = None,
                     alpha: str | tuple | None = None) -> tuple[float, "AlphaBound | None"]:
    """The time bound in seconds from `horizon`, or from `alpha` (H(α), mission model §6),
    or the model's default; both given, or neither without a default, is a ModelError."""
    if horizon is not None and alpha is not None:
        raise ModelError("give either a horizon (--horizon) or alpha (--alpha), not both")
    if alpha is not None:
        from uvcheck.compiler.alpha import alpha_bound
        bound = alpha_bound(mission, alpha)
        if bound.seconds <= 0:
            raise ModelError(f"alpha {alpha!r} gives a time bound of 0 s")
        return bound.seconds, bound
    if horizon is None:
        if mission.default_horizon is None:
            raise ModelError("no horizon: give --horizon T, --alpha A1,A2,... or "
                             "'horizon = T;' in the model header")
        return mission.default_horizon, None
    return parse_horizon(horizon), None


def parse_variant(text: str | None) -> Variant | None:
    if text is None:
        return None
    try:
        return Variant.parse(text)
    except ValueError as err:
        raise ModelError(str(err)) from None


def _budget(max_memory: str | int | None) -> int | None:
    return parse_bytes(max_memory) if isinstance(max_memory, str) else max_memory


def check(path: str | Path, horizon: str | float | None = None, properties: tuple[str, ...] = (),
          variant: str | None = None, count_states: bool = True, keep_policy: bool = False,
          max_memory: str | int | None = None,
          progress: Callable[[str, int, int], None] | None = None,
          alpha: str | tuple | None = None, layout: str = "auto") -> CheckResult:
    """Load, compile and solve a model: the values of its properties at the initial state.
    The time bound is `horizon`, or H(`alpha`) (`compiler.alpha`), or the model's default.
    `layout`: "dense", "reachable" or "auto" (`compiler.build.build`; same values)."""
    if layout not in LAYOUTS:
        raise UsageError(f"layout {layout!r} is not one of {', '.join(LAYOUTS)}")
    clock = time.perf_counter()
    mission = load(path)
    horizon_seconds, bound = resolve_horizon(mission, horizon, alpha)
    chosen = parse_variant(variant)
    props = resolve_properties(mission, properties)
    timings = {"parse": time.perf_counter() - clock}
    clock = time.perf_counter()
    budget = parse_bytes(max_memory) if isinstance(max_memory, str) else max_memory
    compiled = build(mission, mission.horizon_steps(horizon_seconds), chosen, budget, layout)
    timings["build"] = time.perf_counter() - clock
    size = None
    if count_states:
        clock = time.perf_counter()
        counting = (lambda done: progress("count", done, compiled.horizon_steps + 1)) \
            if progress else None
        size = model_size(compiled.mdp, counting)
        timings["count"] = time.perf_counter() - clock
    clock = time.perf_counter()
    values, solutions, not_applicable = {}, {}, {}
    for prop in props:
        try:
            query = compiled.query(prop)
        except ModelError as err:
            if properties:  # asked for on the command line: an error
                raise
            not_applicable[prop.name] = err.message
            continue
        report = (lambda done, name=prop.name: progress(name, done, compiled.horizon_steps + 1)) \
            if progress else None
        solution = solve(compiled.mdp, query, keep_policy=keep_policy, progress=report)
        values[prop.name] = solution.initial_value
        solutions[prop.name] = solution
    timings["solve"] = time.perf_counter() - clock
    return CheckResult(mission, compiled, horizon_seconds, size, values, props, solutions,
                       timings, not_applicable, bound)


# ---- policies and simulation (mission model §5) -------------------------------------------
@dataclass
class PolicyResult:
    """An optimal policy, and where it was written."""

    mission: m.Mission
    policy: object  # compiler.controllers.Policy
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
                   max_memory: str | int | None = None, out: str | Path | None = None
                   ) -> PolicyResult:
    """The optimal policy of R{"reward"}max=? [ F "end" ] (written to `out` if given: CSV,
    or JSON for a .json name; docs/policies.md)."""
    from uvcheck.compiler.controllers import optimal_policy as solve_policy, write_policy
    clock = time.perf_counter()
    mission = load(path)
    seconds, bound = resolve_horizon(mission, horizon, alpha)
    chosen = parse_variant(variant) or mission.variant
    policy = solve_policy(mission, mission.horizon_steps(seconds), chosen, _budget(max_memory))
    result = PolicyResult(mission, policy, seconds, bound)
    result.timings["solve"] = time.perf_counter() - clock
    if out is not None:
        clock = time.perf_counter()
        result.rows = write_policy(out, policy)
        result.path = Path(out)
        result.timings["write"] = time.perf_counter() - clock
    return result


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
    seed: int
    rewards: object  # numpy array, one total reward per execution
    summary: dict[str, float]
    exact: float | None  # the executed controller's expected reward in the world
    policy_value: float | None  # the policy model's own optimal value
    fallbacks: int  # decisions that used the fallback rule
    fallback_runs: int  # executions with at least one
    memory: int  # controller memory values (1: memoryless)
    notes: tuple[str, ...] = ()
    timings: dict[str, float] = field(default_factory=dict)
    policy: object = None  # compiler.controllers.Policy, when a policy was executed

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
        return data


def simulate(path: str | Path, horizon: str | float | None = None,
             alpha: str | tuple | None = None, variant: str | None = None,
             world: str | None = None, runs: int = 1000, seed: int = 1,
             baseline: bool = False, target_level: int | None = None,
             policy_file: str | Path | None = None, exact: bool = True,
             max_memory: str | int | None = None) -> SimulationReport:
    """Execute a policy (the optimal one of `variant`, the one in `policy_file`, or the
    baseline) `runs` times in the world model (default I-AD-FN) of the same mission, and
    compute its exact expected value there (mission model §5)."""
    import numpy as np

    from uvcheck.compiler import controllers as ctl
    from uvcheck.compiler.world import WorldModel
    from uvcheck.engine.simulate import simulate as run_simulation

    if runs < 1:
        raise ModelError("--runs must be at least 1")
    if baseline and (variant is not None or policy_file is not None):
        raise ModelError("--baseline runs the rule-based baseline: it takes no --model or "
                         "--policy")
    if policy_file is not None and variant is not None:
        raise ModelError("--policy gives the policy (and its model): drop --model")
    timings: dict[str, float] = {}
    clock = time.perf_counter()
    mission = load(path)
    budget = _budget(max_memory)
    loaded = ctl.load_policy(policy_file) if policy_file is not None else None
    if loaded is not None and horizon is None and alpha is None:
        steps, bound = loaded.horizon_steps, None
        seconds = steps * mission.time_step
    else:
        seconds, bound = resolve_horizon(mission, horizon, alpha)
        steps = mission.horizon_steps(seconds)
    world_variant = parse_variant(world)
    chosen = None if baseline or loaded else (parse_variant(variant) or mission.variant)
    notes: list[str] = []
    policy = None
    if loaded is not None:
        policy = loaded.bind(mission, budget)
    elif chosen is not None:
        policy = ctl.optimal_policy(mission, steps, chosen, budget)
        notes += list(policy.compiled.notes)
    model = WorldModel.of(mission, steps, world_variant, budget)
    if policy is not None and policy.compiled.variant == model.variant \
            and policy.compiled.horizon_steps == steps:  # the policy model is the world
        model = WorldModel.of(mission, steps, model.variant, budget, policy.compiled)
    notes += list(model.notes)
    controller = (ctl.Baseline(model, target_level) if policy is None
                  else ctl.TranslatedPolicy(model, policy))
    timings["policy"] = time.perf_counter() - clock
    clock = time.perf_counter()
    sim = run_simulation(model.arrays, ctl.Executor(controller), runs,
                         np.random.default_rng(seed))
    timings["simulate"] = time.perf_counter() - clock
    value = None
    if exact:
        clock = time.perf_counter()
        try:
            value = ctl.exact_value(controller)
            timings["exact"] = time.perf_counter() - clock
        except ModelError as err:  # too large to enumerate: the simulation still stands
            notes.append(f"no exact evaluation: {err.message}")
    return SimulationReport(
        mission, model.variant.name, controller.description,
        policy.variant.name if policy is not None else None, seconds, steps, bound, seed,
        sim.rewards, sim.summary(), value, policy.value if policy is not None else None,
        int(sim.fallbacks.sum()), int((sim.fallbacks > 0).sum()), controller.n_memory,
        tuple(notes), timings, policy)


def explicit_mdp(path: str | Path, horizon: str | float | None = None,
                 variant: str | None = None, layout: str = "auto"):
    """The flat explicit MDP of a model (what PRISM or Storm would build), with a label
    bit-vector per property target: for inspection and other tools; small models only.
    `layout` as in `check` (the states are the same; their order follows the layout).

    >>> flat = explicit_mdp("models/uv_tiny.uvm", horizon="1min")   # doctest: +SKIP
    >>> flat.n_states, flat.transitions.nnz                          # doctest: +SKIP
    """
    from uvcheck.engine.explicit import flatten
    mission = load(path)
    seconds, _ = resolve_horizon(mission, horizon)
    compiled = build(mission, mission.horizon_steps(seconds), parse_variant(variant),
                     layout=layout)
    targets = {}
    for prop in resolve_properties(mission):
        try:
            targets[prop.name] = compiled.query(prop).target
        except ModelError:
            continue  # not answerable in this variant's state
    return flatten(compiled.mdp, targets)
