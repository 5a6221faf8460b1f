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

from uvcheck.compiler import model as m
from uvcheck.compiler.build import CompiledModel, build
from uvcheck.compiler.checker import UNIT_SECONDS, check_program, check_property
from uvcheck.compiler.errors import ModelError
from uvcheck.compiler.memory import parse_bytes
from uvcheck.compiler.parser import parse_file, parse_property
from uvcheck.compiler.variants import Variant
from uvcheck.engine.reachability import ModelSize, model_size
from uvcheck.engine.sweep import TimedSolution, solve

DEFAULT_PROPERTY = 'R{"reward"}max=? [ F "end" ]'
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


def check(path: str | Path, horizon: str | float | None = None, properties: tuple[str, ...] = (),
          variant: str | None = None, count_states: bool = True, keep_policy: bool = False,
          max_memory: str | int | None = None,
          progress: Callable[[str, int, int], None] | None = None) -> CheckResult:
    """Load, compile and solve a model: the values of its properties at the initial state."""
    clock = time.perf_counter()
    mission = load(path)
    if horizon is None:
        if mission.default_horizon is None:
            raise ModelError("no horizon: give --horizon T or 'horizon = T;' in the model header")
        horizon_seconds = mission.default_horizon
    else:
        horizon_seconds = parse_horizon(horizon)
    chosen = None
    if variant is not None:
        try:
            chosen = Variant.parse(variant)
        except ValueError as err:
            raise ModelError(str(err)) from None
    props = resolve_properties(mission, properties)
    timings = {"parse": time.perf_counter() - clock}
    clock = time.perf_counter()
    budget = parse_bytes(max_memory) if isinstance(max_memory, str) else max_memory
    compiled = build(mission, mission.horizon_steps(horizon_seconds), chosen, budget)
    timings["build"] = time.perf_counter() - clock
    size = None
    if count_states:
        clock = time.perf_counter()
        size = model_size(compiled.mdp)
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
                       timings, not_applicable)
