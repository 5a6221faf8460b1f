"""What a mission report shows, gathered through the public API: each planning model's
answer (`api.check`, with the value against the bound from the same sweep), its simulated
executions (`api.simulate`), and, for the first model, the plan over time of its optimal
policy (`report.forward`)."""
from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from uvcheck import api
from uvcheck.compiler.labels import curve_obstacle
from uvcheck.errors import UsageError
from uvcheck.execution.policies import Policy, optimal_policy

from .forward import PlanOverTime, plan_over_time

__all__ = ["ModelRun", "Report", "gather"]

Progress = Callable[[str], None]


@dataclass(eq=False)
class ModelRun:
    """One planning model's answer and executions."""

    check: api.CheckResult
    simulation: api.SimulationReport | None
    curves: dict[str, np.ndarray]  # property name -> optimum for every bound 0..H
    no_curve: dict[str, str]  # property name -> why the sweep gives it no curve

    @property
    def variant(self) -> str:
        return self.check.compiled.variant.name


@dataclass(eq=False)
class Report:
    """Everything one report page shows; `runs[0]` is the model whose plan is drawn."""

    source: Path
    runs: list[ModelRun]
    plan: PlanOverTime
    plan_value: float
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def main(self) -> ModelRun:
        return self.runs[0]


def gather(model: str | Path, horizon: str | None = None, alpha: str | None = None,
           variants: tuple[str, ...] = (), runs: int = 1000, seed: int = 1,
           max_memory: str | None = None, exact: bool = True,
           progress: Progress | None = None, workers: int | None = None) -> Report:
    """Check, simulate and plan `model` for each of `variants` (none: the model's own
    planning model). With `runs` = 0 nothing is simulated; with `exact` off, the executed
    policy's exact value in the world is not computed (on a large map the world's
    free-navigation model is far larger than a TSP model). A multi(...) property's sweeps
    run in `workers` processes (as in `api.check`).

    >>> report = gather("models/uv_tiny.uvm", horizon="1min", runs=100)
    >>> report.main.variant, report.plan.at_node.shape
    ('I-AD-FN', (13, 7))
    """
    say = progress or (lambda text: None)
    if runs < 0:
        raise UsageError("--runs must be at least 0")
    if runs > api.MAX_RUNS:
        raise UsageError(f"--runs {runs:,} is more than {api.MAX_RUNS:,}")
    if len(set(variants)) != len(variants):
        raise UsageError("a planning model is given twice (--model)")
    api.check_workers(workers)
    for variant in variants or (None,):  # every option checked before any work
        api.prepare(model, horizon, alpha, variant, max_memory)
    timings: dict[str, float] = {}
    results = []
    for variant in variants or (None,):
        clock = time.perf_counter()
        name = variant or "the model's planning model"
        say(f"checking {name}")
        results.append(_model_run(model, horizon, alpha, variant, max_memory, workers))
        if runs:
            say(f"simulating {results[-1].variant}: {runs:,} executions")
            results[-1].simulation = api.simulate(model, horizon=horizon, alpha=alpha,
                                                  variant=variant, runs=runs, seed=seed,
                                                  max_memory=max_memory, exact=exact)
        timings[results[-1].variant] = time.perf_counter() - clock
    clock = time.perf_counter()
    main = results[0].check
    say(f"planning over time: {main.horizon_steps + 1:,} steps of {main.compiled.variant.name}")
    policy = _executed_policy(results[0]) or optimal_policy(
        main.mission, main.horizon_steps, main.compiled.variant, compiled=main.compiled)
    plan = plan_over_time(main.compiled, policy.table.choice)
    timings["plan"] = time.perf_counter() - clock
    assert policy.value is not None  # an optimal policy knows its value
    return Report(Path(model), results, plan, policy.value, timings)


def _executed_policy(run: ModelRun) -> Policy | None:
    """The optimal policy the simulation executed (solved once, not again)."""
    executed = run.simulation.policy if run.simulation is not None else None
    return executed if isinstance(executed, Policy) and executed.prop is None else None


def _model_run(model, horizon, alpha, variant, max_memory, workers) -> ModelRun:
    """`api.check` with the value against the bound of every property that has one, from
    the same sweep; the others (whose targets are not one sweep's) are named with why."""
    job = api.prepare(model, horizon, alpha, variant, max_memory)
    no_curve = {p.name: reason for p in job.properties
                if (reason := curve_obstacle(p)) is not None}
    result = api.check(job, curves=True, workers=workers)
    curves = {name: curve for name, curve in result.curves.items() if name not in no_curve}
    return ModelRun(result, None, curves, no_curve)
