"""The explicit MDP uvcheck solves, for other tools: `--export-explicit FORMAT FILE` and the
optimal schedulers over its states, `--export-scheduler FILE.json` (docs/export.md).

The states are the (time step, configuration) pairs of the compiled model that the horizon
reaches (`engine.explicit.flatten`: the states uvcheck counts), each with its valuation in
the model's names: `node`, the level of each task location (`level_<node>`), `difficulty`,
the family's own factors (`served`, or `stop` and `level` on a tour), `time` (the step),
`done` (the end states) and `home` (the home end state, where a property asks about it).
Every property becomes labels and, for `C<=T`, a reward structure, so that one Storm or
PRISM formula over the flat MDP (`formulas`, written to FILE's `.props`) gives uvcheck's
value: a time bound is part of the labels, since time is part of the state.
"""
from __future__ import annotations

import json
import math
import re
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from uvcheck.compiler import model as m
from uvcheck.engine.explicit import FlatMDP, flatten
from uvcheck.engine.explicit_formats import (
    BLOCK_STATES,
    ExplicitFile,
    drn_text,
    join_columns,
    label_name,
    prism_lab,
    prism_sta,
    prism_tra,
    prism_trew,
    umb_bytes,
)
from uvcheck.engine.query import Query
from uvcheck.errors import BudgetError, NotApplicable, UsageError
from uvcheck.files import Content, outputs, write_atomic, writing
from uvcheck.vocabulary import QueryKind

if TYPE_CHECKING:
    from uvcheck.compiler.build import CompiledModel

__all__ = ["FORMATS", "ExplicitExport", "check_request", "explicit_export", "export_checked",
           "output_paths", "scheduler_json", "write_explicit"]

FORMATS = ("drn", "prism", "umb")
_RESERVED = {"init", "deadlock", "end", "home"}


@dataclass(frozen=True, eq=False)
class ExplicitExport:
    """The explicit model with its labels and valuations (`file`), the Storm/PRISM formula
    of each property it answers (`formulas`, by property name) and their queries."""

    file: ExplicitFile
    formulas: dict[str, str]
    queries: dict[str, Query]
    compiled: CompiledModel

    @property
    def flat(self) -> FlatMDP:
        return self.file.flat


def explicit_export(compiled: CompiledModel, properties: tuple[m.Property, ...]
                    ) -> ExplicitExport:
    """The explicit model of `compiled` with the labels, rewards and formulas of
    `properties` (a multi-objective property, or one the variant cannot answer, has none).

    >>> from uvcheck.api import prepare
    >>> job = prepare("models/uv_tiny.uvm", horizon="1min")
    >>> export = explicit_export(job.build(), job.properties)
    >>> export.flat.n_states, export.formulas["max_reward"]
    (53, 'R{"reward"}max=? [ F "max_reward" ]')
    >>> export.formulas["p_all_treated"]  # no state in 1 min has every shelf treated
    'Pmax=? [ F false ]'
    """
    from uvcheck.compiler.labels import property_uses_home
    queries: dict[str, Query] = {}
    for prop in properties:
        if isinstance(prop, m.MultiProperty):
            continue
        try:
            queries[prop.name] = compiled.query(prop)
        except NotApplicable:
            continue
    horizon = compiled.horizon_steps
    earned_by = {_reward_by(q, p.reward or "reward", horizon): (p.reward or "reward",
                                                                 min(q.upper, horizon))
                 for p in properties if (q := queries.get(p.name)) is not None
                 and q.kind is QueryKind.REWARD and q.upper is not None}
    home = compiled.home_choices() if any(map(property_uses_home, properties)) else None
    flat = flatten(compiled.mdp, None, home, earned_by)
    ends = np.flatnonzero((flat.config < 0) & (flat.time == horizon + 1))
    labels = {"end": np.isin(np.arange(flat.n_states), ends)}
    if len(ends) == 2:
        labels["home"] = np.arange(flat.n_states) == ends[1]
    formulas = {}
    for prop in properties:
        query = queries.get(prop.name)
        if query is None:
            continue
        name = _free_name(label_name(prop.name), labels)
        formulas[prop.name] = _formula(flat, query, name, labels, ends, horizon,
                                       prop.reward or "reward")
    rewards = {label_name(k): v for k, v in flat.rewards.items()}
    valuations, comments = _valuations(compiled, flat, ends)
    return ExplicitExport(ExplicitFile(flat, labels, rewards, valuations, comments),
                          formulas, queries, compiled)


def _reward_by(query: Query, structure: str, horizon: int) -> str:
    return label_name(f"{structure}_by_{min(query.upper or horizon, horizon)}")


def _free_name(name: str, taken: dict) -> str:
    """`name`, with `_` appended until neither it nor its `_safe` label is taken."""
    while {name, f"{name}_safe"} & (taken.keys() | _RESERVED):
        name += "_"
    return name


def _formula(flat: FlatMDP, query: Query, name: str, labels: dict, ends: np.ndarray,
             horizon: int, structure: str) -> str:
    """Add the labels of `query` to `labels` as `name` (and `name_safe`); its formula.

    Every path ends in an end state (time grows with each choice), so a reachability
    within the steps lower..upper through safe states is `S U T`: S the states before the
    end, up to step upper, where `safe` holds (the initial draw of a difficulty passes),
    T the target's states in the interval and the end states where the target holds. Its
    complement (`G`) is `(S & !T) U (!S & !T)`, as every path leaves S."""
    direction = query.direction.value
    if query.kind is QueryKind.REWARD:
        target = _target_bits(flat, query, ends, 0, horizon)
        if query.upper is not None:  # C<=k: the reward earned by k, to the end
            return f'R{{"{_reward_by(query, structure, horizon)}"}}{direction}=? [ F "end" ]'
        labels[name] = target
        return f'R{{"{label_name(structure)}"}}{direction}=? [ F {_atom(name, target)} ]'
    lower = query.bound.lower if query.bound is not None else 0
    upper = min(query.upper, horizon) if query.upper is not None else horizon
    target = _target_bits(flat, query, ends, lower, upper)
    safe = (flat.config >= 0) & (flat.time <= upper)
    if query.safe is not None:
        safe &= _config_bits(flat, query.safe, 0, upper)
    safe[(flat.config < 0) & (flat.time == 0)] = True  # the initial draw of a difficulty
    if query.complement:
        safe, target = safe & ~target, ~safe & ~target
    elif query.safe is None and query.bound is None:
        labels[name] = target
        return f'P{direction}=? [ F {_atom(name, target)} ]'
    labels[name], labels[f"{name}_safe"] = target, safe
    return f'P{direction}=? [ {_atom(f"{name}_safe", safe)} U {_atom(name, target)} ]'


def _atom(name: str, bits: np.ndarray) -> str:
    """A label in a formula; `false` where it holds nowhere (a DRN file names only the
    labels some state has, so Storm would not know it)."""
    return f'"{name}"' if bits.any() else "false"


def _config_bits(flat: FlatMDP, target, lower: int, upper: int) -> np.ndarray:
    """The states at steps lower..upper whose configuration is in `target`."""
    bits = np.zeros(flat.n_states, bool)
    if target.configs_at is None:
        return bits
    for tau in range(lower, upper + 1):  # one pass per time step, not per state
        first, last = np.searchsorted(flat.time, [tau, tau + 1])
        configs = flat.config[first:last]
        inside = configs >= 0
        bits[first:last][inside] = target.configs_at(tau)[configs[inside]]
    return bits


def _target_bits(flat: FlatMDP, query: Query, ends: np.ndarray, lower: int, upper: int
                 ) -> np.ndarray:
    bits = _config_bits(flat, query.target, lower, upper)
    bits[ends[0]] = query.target.at_end
    if len(ends) == 2:
        bits[ends[1]] = query.target.home
    return bits


def _valuations(compiled: CompiledModel, flat: FlatMDP, ends: np.ndarray
                ) -> tuple[dict[str, np.ndarray], tuple[str, ...]]:
    """Each state's factors in the model's names (-1 where the end state has none; the
    initial draw of a difficulty is at the start with no difficulty yet)."""
    mission, factors = compiled.mission, compiled.mdp.factors
    config = flat.config.copy()
    pseudo = np.flatnonzero((config < 0) & (flat.time == 0))
    if len(pseudo):  # before the draw: the configuration of its first outcome
        first = flat.transitions.indptr[flat.choice_starts[pseudo]]
        config[pseudo] = flat.config[flat.transitions.indices[first]]
    columns: dict[str, np.ndarray] = {}
    for key, values in factors.items():
        if key == "served" and not compiled.variant.single:
            continue
        if values.ndim == 2:
            for k, task in enumerate(mission.tasks):
                columns[f"level_{mission.nodes[task.node].name}"] = values[:, k]
        else:
            columns[key] = values
    valuations = {}
    for key, values in columns.items():
        value = np.where(config >= 0, np.asarray(values, np.int64)[np.maximum(config, 0)], -1)
        valuations[label_name(key)] = value
    if len(pseudo) and "difficulty" in valuations:
        valuations["difficulty"][pseudo] = -1
    valuations["time"] = flat.time.astype(np.int64)
    valuations["done"] = np.isin(np.arange(flat.n_states), ends).astype(np.int64)
    if len(ends) == 2:
        valuations["home"] = (np.arange(flat.n_states) == ends[1]).astype(np.int64)
    comments = (f"uvcheck: {mission.name}, {compiled.variant.name}, "
                f"{compiled.horizon_steps} steps of {mission.time_step:g} s",
                "node: " + " ".join(f"{i}={n.name}" for i, n in enumerate(mission.nodes)),
                "difficulty: -1=none " + " ".join(
                    f"{i}={d}" for i, d in enumerate(mission.difficulty_names)),
                "time: the step; -1: none (the end states, time H+1, where done=1)")
    return valuations, comments


# ---- writing ----------------------------------------------------------------------------
def check_request(explicit: tuple[str, str | Path] | None,
                  scheduler: str | Path | None) -> None:
    """UsageError, before any work, for an export that cannot be made: a scheduler without
    the model its choices are numbered in, or not to a .json file."""
    if not explicit:
        raise UsageError("--export-scheduler needs --export-explicit: its choices are "
                         "numbered over the exported states")
    if scheduler is not None and Path(scheduler).suffix.lower() != ".json":
        raise UsageError(f"--export-scheduler writes a .json file, not {str(scheduler)!r}")


def export_checked(result, fmt: str, path: str | Path, scheduler: str | Path | None = None,
                   max_memory: str | int | None = None) -> list[Path]:
    """`--export-explicit FORMAT FILE` (and `--export-scheduler FILE.json`) after a check:
    the explicit model of the checked `result` (an `api.CheckResult`) and, if asked, the
    optimal scheduler of each property over its states; all files or none. BudgetError
    first if the explicit model would not fit in `max_memory` (default: 70% of the memory
    available). Returns the paths written. Like every output, none replaces an input of the
    command (the model, an include: `files.write_atomic` refuses it)."""
    check_request((fmt, path), scheduler)
    _guard(result, max_memory)
    export = explicit_export(result.compiled, result.properties)
    with outputs():
        written = write_explicit(export, fmt, path)
        if scheduler is not None:
            with writing(scheduler):
                written.append(write_atomic(scheduler, scheduler_json(export)))
    return written


BYTES_PER_TRANSITION = 48  # the flat MDP at its assembly's peak: 45 B measured at 11 million
BYTES_PER_STATE = 200  # valuations, labels, time and configuration


def _guard(result, max_memory: str | int | None) -> None:
    """BudgetError if the explicit model of `result` needs more than the budget: it holds
    every transition of every time step, which the solve never does."""
    from uvcheck.engine.reachability import model_size
    from uvcheck.resources import default_budget, over_budget_texts, parse_bytes
    size = result.size or model_size(result.compiled.mdp)
    need = BYTES_PER_TRANSITION * size.transitions + BYTES_PER_STATE * size.states
    budget = (parse_bytes(max_memory) if isinstance(max_memory, str) else max_memory) \
        or default_budget()
    if need > budget:
        need_text, budget_given = over_budget_texts(need, budget)
        raise BudgetError(f"the explicit export of {size.states:,} states and "
                          f"{size.transitions:,} transitions needs {need_text}, more "
                          f"than the memory budget of {budget_given} (--max-memory): "
                          "shorten the horizon, or export the PRISM language "
                          "(--export-prism), which needs no build")


def write_explicit(export: ExplicitExport, fmt: str, path: str | Path) -> list[Path]:
    """Write `export` in `fmt` (`FORMATS`) at `path` and its formulas at `path` with the
    suffix .props, all or none (`files.outputs`). The paths written, in order: drn and umb
    `path`; prism `path`.tra, .sta, .lab, one `path`.<structure>.trew per reward structure;
    then the .props file."""
    path = Path(path)
    model = export.file
    if fmt == "drn":
        files: list[tuple[Path, Content]] = [(path, drn_text(model))]
    elif fmt == "umb":
        files = [(path, umb_bytes(model))]
    elif fmt == "prism":
        files = [(_with(path, ".tra"), prism_tra(model)), (_with(path, ".sta"), prism_sta(model)),
                 (_with(path, ".lab"), prism_lab(model))]
        files += [(_with(path, f".{r}.trew"), prism_trew(model, r)) for r in model.rewards]
    else:
        raise UsageError(f"--export-explicit format {fmt!r} is not one of {', '.join(FORMATS)}")
    # A list, not a dict: a .props file named like the model is refused, not merged into it.
    files.append((path.with_suffix(".props"),
                  _props_text(export.formulas, path if fmt == "prism" else None)))
    with writing(path), outputs():
        for target, data in files:
            write_atomic(target, data)
    return [target for target, _ in files]


def output_paths(fmt: str, path: str | Path) -> list[Path]:
    """The files `write_explicit` makes of `path` in `fmt`, but the .trew files (named by
    the model's reward structures): to check, before any work, that they are other files
    than the command's other outputs.

    >>> [str(p) for p in output_paths("prism", "out/m")]
    ['out/m.tra', 'out/m.sta', 'out/m.lab', 'out/m.props']
    """
    path = Path(path)
    models = [_with(path, s) for s in (".tra", ".sta", ".lab")] if fmt == "prism" else [path]
    return [*models, path.with_suffix(".props")]


def _props_text(formulas: dict[str, str], prism: Path | None) -> str:
    """One `// name` line and one formula per property. For PRISM's explicit files
    (`prism`: their common name), which give one reward structure per imported .trew file
    and so no names, a reward formula is `R..` and its comment names the file to import."""
    lines = []
    for name, text in formulas.items():
        match = re.match(r'R\{"(\w+)"\}', text)
        if prism is not None and match:
            name = f"{name} (rewards: {_with(prism, f'.{match.group(1)}.trew').name})"
            text = "R" + text[match.end():]
        lines += [f"// {name}", text]
    return "\n".join(lines) + "\n"


def _with(path: Path, suffix: str) -> Path:
    return path.with_name(path.name + suffix)


def scheduler_json(export: ExplicitExport) -> Iterator[bytes]:
    """The optimal scheduler of each property over the explicit states (one choice per
    state; time is in the state, so this memoryless scheduler is the time-indexed optimum
    of a step-bounded property), in the form of Storm's own scheduler export:
    `{"s": valuation, "c": [{"index": global choice, "labels": [action], "prob": 1}]}` per
    state, plus `"state"`, the state's number. Node and difficulty in their model names.
    Made one property after the other, block by block of states (`BLOCK_STATES`)."""
    from uvcheck.engine.sweep import solve
    compiled, flat = export.compiled, export.flat
    mission = compiled.mission
    meta = {"model": mission.name, "variant": compiled.variant.name,
            "horizon_steps": compiled.horizon_steps, "time_step_seconds": mission.time_step,
            "states": flat.n_states, "choices": int(flat.transitions.shape[0])}
    yield (json.dumps(meta)[:-1] + ', "schedulers": {').encode()
    running = flat.config >= 0
    for i, (prop_name, query) in enumerate(export.queries.items()):
        solution = solve(compiled.mdp, query, keep_policy=True)
        assert solution.policy is not None
        local = np.zeros(flat.n_states, np.int64)
        local[running] = solution.policy[flat.time[running], flat.config[running]]
        value = solution.initial_value
        del solution
        yield (f'{"," if i else ""}\n  {json.dumps(prop_name)}: {{"formula": '
               f'{json.dumps(export.formulas[prop_name])}, "value": '
               f'{json.dumps(value if math.isfinite(value) else "inf")}, "choices": [\n'
               ).encode()
        for a in range(0, flat.n_states, BLOCK_STATES):
            b = min(a + BLOCK_STATES, flat.n_states)
            rows = _scheduler_rows(export, a, b, flat.choice_starts[a:b] + local[a:b])
            yield b",\n".join(rows.tolist()) + (b",\n" if b < flat.n_states else b"\n")
        yield b"  ]}"
    yield b"\n}}\n"


def _scheduler_rows(export: ExplicitExport, a: int, b: int, choice: np.ndarray) -> np.ndarray:
    """The scheduler's JSON entries of states a..b-1, taking `choice` (global indices)."""
    mission = export.compiled.mission
    named = {"node": [n.name for n in mission.nodes] + ["none"],
             "difficulty": list(mission.difficulty_names) + ["none"]}
    columns: list = ['    {"state": ', np.arange(a, b), ', "s": {']
    for i, (key, values) in enumerate(export.file.valuations.items()):
        columns.append(f'{", " if i else ""}"{key}": ')
        columns.append(_json_strings(named[key])[values[a:b]] if key in named else values[a:b])
    actions = _json_strings(export.file.action_labels())
    return join_columns(*columns, '}, "c": [{"index": ', choice, ', "labels": [',
                        actions[export.flat.choice_actions[choice]], '], "prob": 1.0}]}')


def _json_strings(texts: list[str]) -> np.ndarray:
    return np.array([json.dumps(t).encode() for t in texts], object)
