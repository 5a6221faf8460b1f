"""Policy files: a policy as text (CSV or JSON, docs/policies.md) and back.

A file holds one row per state reachable from the initial state when following the policy:
`tau`, the state columns of the policy's state space (`StateSpace.policy_columns`), and the
action's name. A policy of the multi-objective product that needs its flags (`Policy.memory`)
has a row per reachable (τ, state, flags), a `flag.i` column per flag and a `memory` line
naming the flags' objectives. Reading a file back builds the policy model and maps each row to its
configuration through the same space, so a file and the policy it came from agree by
construction. Writing the text to disk is the caller's (the API writes it atomically).
"""
from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from uvcheck.compiler import model as m
from uvcheck.compiler.build import CompiledModel, build
from uvcheck.compiler.spaces import StateSpace
from uvcheck.compiler.spaces.base import difficulties_from_policy
from uvcheck.compiler.variants import Variant
from uvcheck.engine import policy as pol
from uvcheck.engine.weighted import settled_flags
from uvcheck.errors import FileAccessError, PolicyFileError, UsageError
from uvcheck.reading import POLICY_LIMIT, decode, read_bytes

from .controllers import Controller, SearchedPolicy, state_keys
from .policies import FlagMemory, MixedPolicy, Policy, product_flags
from .world import WorldModel

FORMAT = "uvcheck-policy"
VERSION = 1
SECTION_TOUR = "section tour by "  # + how its sections are cut
_SECTIONS = ("at the first state without a row, the section tour (solved again for the model "
             "and bound) is taken over for the rest of the run (away from its sections: by a "
             "shortest path to the nearest of their locations first)")
# the policies a searched policy may hand over to (the bounded engine's fallbacks), by the
# name its file gives, with the rule the file states
FALLBACKS = {
    "I-AD-TSP": "at the first state without a row, the fallback policy is taken over, idle, "
                "for the rest of the run (off its tour: by a shortest path to the nearest stop "
                "first)",
    SECTION_TOUR + "stops": _SECTIONS,
    SECTION_TOUR + "aisles": _SECTIONS,
    SECTION_TOUR + "aisles at every level": _SECTIONS,
}


def _columns(space: StateSpace, flags: int = 0) -> list[str]:
    return ["tau", *space.policy_columns(), *_flag_columns(flags), "action"]


def _flag_columns(flags: int) -> list[str]:
    return [f"flag.{i + 1}" for i in range(flags)]


def policy_rows(policy: Policy) -> tuple[list[str], list[list]]:
    """(columns, rows): one row per (τ, configuration) reachable from the initial state when
    following the policy, in order of τ then configuration; a policy with memory: one per
    (τ, configuration, flags), the flags after those the state itself sets."""
    compiled = policy.compiled
    mdp = compiled.mdp
    if policy.memory is not None:
        tau, conf, flags = _flagged_states(policy)
        actions = np.zeros(len(tau), np.int64)
        for code in np.unique(flags):
            at = flags == code
            actions[at] = policy.memory.tables[code].actions(tau[at], conf[at])
    else:
        tau, conf = _states_under(policy)
        flags, actions = np.zeros(0, np.int64), policy.table.actions(tau, conf)
    count = 0 if policy.memory is None else len(policy.memory.reaches)
    cols: list = [tau.tolist(), *compiled.space.policy_values(mdp.factors, conf)]
    cols += [((flags >> i) & 1).tolist() for i in range(count)]
    cols.append([mdp.action_names[a] for a in actions])
    return _columns(compiled.space, count), [list(row) for row in zip(*cols)]


def _states_under(policy: Policy) -> tuple[np.ndarray, np.ndarray]:
    """(τ, configuration) of every pair reachable under a policy without memory."""
    taus, configs = [], []
    for step, reached in pol.reachable_under(policy.compiled.mdp, policy.table.choice_at):
        taus.append(np.full(len(reached), step, np.int64))
        configs.append(reached)
    if not taus:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    return np.concatenate(taus), np.concatenate(configs)


def _flagged_states(policy: Policy) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(τ, configuration, flags) of every triple reachable under a policy with memory, the
    flags as the state leaves them (those it arrived with and those it sets), in order of
    τ, configuration, flags: the product's forward sweep, the flags as its memory."""
    memory = policy.memory
    assert memory is not None, "a policy of the product"
    mdp = policy.compiled.mdp
    choices = np.stack([table.choice for table in memory.tables])

    def prepare(configs: np.ndarray, arrived: np.ndarray):
        def decide(tau: int):
            flags = arrived | memory.settled_at(tau)[configs]
            return choices[flags, tau, configs].astype(np.int64), flags
        return decide

    found = [(np.full(len(keys), tau, np.int64), keys % mdp.n_configs, flags)
             for tau, keys, _local, flags in pol._reached(mdp, prepare)]
    if not found:
        return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, np.int64)
    tau, conf, flags = (np.concatenate(part) for part in zip(*found))
    unique = np.unique(np.stack([tau, conf, flags]), axis=1)
    return unique[0], unique[1], unique[2]


def _metadata(policy: Policy, rows: int) -> dict:
    compiled = policy.compiled
    mission = compiled.mission
    meta = {"format": FORMAT, "version": VERSION, "model": mission.name,
            "source": Path(mission.source).name, "variant": compiled.variant.name,
            "time_step_seconds": mission.time_step, "horizon_steps": compiled.horizon_steps,
            "value": policy.value, "states": rows}
    if policy.prop is not None:  # optimal for another property than the reward's
        meta["property"] = policy.prop.text
    if compiled.tour is not None:
        meta["tour"] = " ".join(mission.nodes[n].name for n in compiled.tour.stops)
    if policy.memory is not None:
        meta["memory"] = list(policy.memory.objectives)
    return meta


def _mixture_rows(mixed: MixedPolicy) -> tuple[list[str], list[list]]:
    """A mixed policy's rows: each component's, after a `policy` column (1, 2, ...)."""
    columns: list[str] = []
    rows: list[list] = []
    for number, (component, _) in enumerate(mixed.components, start=1):
        columns, own = policy_rows(component)
        rows += [[number, *row] for row in own]
    return ["policy", *columns], rows


def policy_text(policy: Policy | MixedPolicy, fmt: str = "csv") -> tuple[str, int]:
    """The policy file's text in `fmt` (csv or json) and its number of rows."""
    if isinstance(policy, MixedPolicy):
        policy = policy.with_one_memory()
        columns, rows = _mixture_rows(policy)
        meta = _metadata(policy.policies[0], len(rows))
        meta["value"] = policy.value
        meta["mixture"] = (" ".join(repr(w) for w in policy.weights) if fmt == "csv"
                           else list(policy.weights))
    else:
        columns, rows = policy_rows(policy)
        meta = _metadata(policy, len(rows))
    return _text(meta, columns, rows, fmt), len(rows)


def searched_policy_text(policy: SearchedPolicy, fmt: str = "csv") -> tuple[str, int]:
    """A searched policy's file (docs/policies.md): a row per state of its own table, in the
    world's state columns, and the `fallback` it hands over to everywhere else."""
    world = policy.world
    mission = world.mission
    space = world.space
    names = world.actions.names
    from .section_tour import SectionTourPolicy  # (networkx: only when writing one)

    fallback = (SECTION_TOUR + policy.fallback.cut
                if isinstance(policy.fallback, SectionTourPolicy) else "I-AD-TSP")
    factors = {"node": policy.node, "levels": policy.levels, "difficulty": policy.difficulty,
               "served": np.zeros(len(policy.node), bool)}
    order = np.lexsort((np.arange(len(policy.node)), policy.tau))
    cols: list = [policy.tau[order].tolist(), *space.policy_values(factors, order),
                  [names[a] for a in policy.action[order]]]
    rows = [list(row) for row in zip(*cols)]
    meta = {"format": FORMAT, "version": VERSION, "model": mission.name,
            "source": Path(mission.source).name, "variant": world.variant.name,
            "time_step_seconds": mission.time_step, "horizon_steps": world.horizon_steps,
            "value": policy.value, "states": len(rows), "fallback": fallback,
            "fallback_rule": FALLBACKS[fallback]}
    return _text(meta, _columns(space), rows, fmt), len(rows)


def _text(meta: dict, columns: list[str], rows: list[list], fmt: str) -> str:
    """A policy file's text: metadata, columns and rows, as JSON or CSV."""
    if fmt == "json":
        return json.dumps({**meta, "columns": columns, "rows": rows}) + "\n"
    if fmt != "csv":
        raise UsageError(f"unknown policy format {fmt!r}: expected csv or json")
    out = io.StringIO()
    for key, value in meta.items():
        if key == "memory":  # the flags' objectives: texts without a semicolon
            value = "; ".join(value)
        out.write(f"# {key}: {value}\n")
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    writer.writerows([["" if v is None else v for v in row] for row in rows])
    return out.getvalue()


def format_of(path: str | Path) -> str:
    return "json" if str(path).lower().endswith(".json") else "csv"


@dataclass
class PolicyFile:
    """A policy file as read: its metadata, columns and rows (strings and numbers)."""

    path: str
    meta: dict
    columns: list[str]
    rows: list[list]
    # a CSV file's rows: each one's line and the column each field starts at (None: JSON)
    places: list[tuple[int, list[int]]] | None = None

    @property
    def variant(self) -> Variant:
        try:
            return Variant.parse(str(self.meta["variant"]))
        except (KeyError, ValueError):
            raise PolicyFileError(f"{self.path}: no valid 'variant' in the policy file") \
                from None

    @property
    def horizon_steps(self) -> int:
        steps = _whole_number(self.meta.get("horizon_steps"))
        if steps is None or steps < 0:
            raise PolicyFileError(f"{self.path}: no valid 'horizon_steps' in the policy "
                                  "file")
        return steps

    @property
    def fallback(self) -> str | None:
        """The policy a searched policy hands over to (None: a planning model's policy)."""
        fallback = self.meta.get("fallback")
        if fallback is not None and fallback not in FALLBACKS:
            raise PolicyFileError(f"{self.path}: a searched policy hands over to the "
                                  f"I-AD-TSP policy or a section tour, not {fallback!r}")
        return fallback

    def searched(self, world: WorldModel, fallback: Controller) -> SearchedPolicy:
        """The searched policy of the file in `world`, handing over to `fallback`: checked
        as a planning model's file is (its model, time step, columns, rows, one action per
        state), each row's state and action against the world."""
        mission = world.mission
        self._check_model(mission)
        self._check_columns(world.space)
        self._check_rows()
        col = {name: i for i, name in enumerate(self.columns)}
        at = col["action"]
        top = world.arrays.max_level

        def column(name: str, row: list):
            return row[col[name]]

        nodes = {n.name: i for i, n in enumerate(mission.nodes)}
        ids = {name: i for i, name in enumerate(world.actions.names)}
        try:
            tau = np.array([_tau(column("tau", r)) for r in self.rows], np.int64)
            node = np.array([nodes[column("node", r)] for r in self.rows], np.int64)
            levels = np.array([[_level(column(f"level.{mission.nodes[t.node].name}", r))
                                for t in mission.tasks] for r in self.rows], np.int64)
            difficulty = difficulties_from_policy(mission, column, self.rows)
            action = np.array([ids[r[at]] for r in self.rows], np.int64)
            levels = levels.reshape(len(node), len(mission.tasks))
            outside = (tau > self.horizon_steps) | (levels > top).any(axis=1)
            if outside.any():
                raise ValueError(f"row {int(np.flatnonzero(outside)[0]) + 1}: a time after "
                                 "the file's bound or a level above the top")
        except _NOT_A_STATE as err:
            raise PolicyFileError(f"{self.path}: a row does not describe a state and an "
                                  f"action of the {world.variant} world ({err})") from None
        state = world.state(node, levels, difficulty, np.zeros(len(node), bool))
        keys = np.unique(state_keys(tau, node, levels, difficulty), return_inverse=True)[1]
        self._check_one_action_per_state(tau, keys.ravel(), action)
        ok = world.valid(state, action)
        if not ok.all():
            bad = int(np.flatnonzero(~ok)[0])
            raise PolicyFileError(f"{self.path}: row {bad + 1}: action "
                                  f"{self.rows[bad][at]!r} is not available in that state")
        return SearchedPolicy(world, tau, node, levels, difficulty, action, fallback,
                              f"searched policy in {Path(self.path).name} ({len(node):,} "
                              f"states of its own, the {fallback.description} taken over "
                              "elsewhere)", self._value())

    def bind(self, mission: m.Mission, max_memory: int | None = None,
             layout: str = "dense") -> Policy | MixedPolicy:
        """The policy as a table over its planning model of `mission` (built here, in
        `layout`, as `build` takes it). States missing from the file get the fallback rule
        of `engine.policy.from_entries`. A file with a `policy` column and `mixture` weights
        is a mixed policy: each component's rows bind as a policy of their own."""
        if self.columns[:1] == ["policy"]:
            return self._bind_mixture(mission, max_memory, layout)
        self._check_model(mission)
        compiled = build(mission, self.horizon_steps, self.variant.normalised()[0], max_memory,
                         layout)
        flagged = self._flagged(mission, compiled)
        self._check_columns(compiled.space, 0 if flagged is None else len(flagged[1][1]))
        if not self.rows:
            raise PolicyFileError(f"{self.path}: the policy file has no rows")
        self._check_rows()
        tau, configs = self._states(compiled)
        choices = self._choices(compiled, configs)
        neighbours = difficulty_neighbours(compiled)
        if flagged is None:
            self._check_one_action_per_state(tau, configs, choices)
            return Policy(compiled, pol.from_entries(compiled.mdp, tau, configs, choices,
                                                     neighbours), self._value(),
                          self._parsed_multi(mission))
        prop, (texts, reaches) = flagged
        flags = self._flags(compiled, len(reaches), tau, configs, reaches)
        self._check_one_action_per_state(tau, configs << len(reaches) | flags, choices)
        tables = [pol.from_entries(compiled.mdp, tau[flags == code], configs[flags == code],
                                   choices[flags == code], neighbours)
                  for code in range(2 ** len(reaches))]
        memory = FlagMemory(texts, reaches, tuple(tables))
        return Policy(compiled, tables[0], self._value(), prop, memory)

    def _flagged(self, mission: m.Mission, compiled: CompiledModel):
        """(the multi property, its flags' texts and `Reach`es) of a file with `memory`
        (None without): the memory must name the property's reachability objectives, in
        their order."""
        named = self.meta.get("memory")
        if named is None:
            return None
        if isinstance(named, str):
            named = [text.strip() for text in named.split(";")]
        if not (isinstance(named, list) and named
                and all(isinstance(t, str) and t for t in named)):
            raise PolicyFileError(f"{self.path}: 'memory' names no objectives (expected "
                                  "'memory: OBJECTIVE; OBJECTIVE; ...', the reachability "
                                  "objectives of the 'property')")
        prop = self._multi_property(mission)
        texts, reaches = product_flags(compiled, prop)
        if list(texts) != named:
            expected = "; ".join(texts) if texts else "none"
            raise PolicyFileError(f"{self.path}: the memory names {'; '.join(named)!r:.200}, "
                                  f"but the flags of {prop.text} are its reachability "
                                  f"objectives: {expected}")
        return prop, (texts, reaches)

    def _multi_property(self, mission: m.Mission) -> m.MultiProperty:
        """The `property` a file with memory was written for: a multi-objective one."""
        prop = self._parsed_multi(mission)
        if prop is None:
            raise PolicyFileError(f"{self.path}: a policy with 'memory' needs the 'property' "
                                  "it is for, a multi(...) property of the model")
        return prop

    def _parsed_multi(self, mission: m.Mission) -> m.MultiProperty | None:
        """The file's `property` where it is a multi(...) property of `mission` (then
        `simulate` also evaluates each objective), else None."""
        from uvcheck.compiler.checker import check_property
        from uvcheck.compiler.parser import parse_property
        from uvcheck.errors import UvcheckError
        text = self.meta.get("property")
        if not isinstance(text, str) or not text.startswith("multi"):
            return None
        try:
            prop = check_property(mission, parse_property(text, "<property>"), "")
        except UvcheckError:
            return None
        return prop if isinstance(prop, m.MultiProperty) else None

    def _flags(self, compiled: CompiledModel, count: int, tau: np.ndarray,
               configs: np.ndarray, reaches) -> np.ndarray:
        """Each row's flags from its `flag.i` columns (0 or 1); a row whose state sets a
        flag (reaches, or settles, that objective there) must have it set."""
        start = self.columns.index("flag.1")
        flags = np.zeros(len(self.rows), np.int64)
        for i in range(count):
            for r, row in enumerate(self.rows):
                bit = _whole_number(row[start + i])
                if bit not in (0, 1):
                    raise PolicyFileError(f"{self._place(r, start + i)}: flag.{i + 1} is "
                                          f"{row[start + i]!r:.40}, not 0 or 1")
                flags[r] |= bit << i
        settled = np.zeros(len(self.rows), np.int64)
        for step in np.unique(tau):
            at = tau == step
            settled[at] = settled_flags(compiled.mdp, reaches, int(step))[configs[at]]
        unset = settled & ~flags
        if unset.any():
            r = int(np.flatnonzero(unset)[0])
            i = int(np.flatnonzero([(int(unset[r]) >> k) & 1 for k in range(count)])[0])
            raise PolicyFileError(f"{self._place(r, start + i)}: flag.{i + 1} is 0, but the "
                                  "row's state settles that objective (reaches its target, "
                                  "leaves its 'U' region or is past its window), which sets "
                                  "the flag")
        return flags

    def _place(self, row: int, column: int) -> str:
        """Where a row's field is: file:line:column in a CSV file; in JSON, its row."""
        if self.places is None or row >= len(self.places):
            return f"{self.path}: row {row + 1}"
        line, starts = self.places[row]
        return f"{self.path}:{line}:{starts[column] if column < len(starts) else 1}"

    def _bind_mixture(self, mission: m.Mission, max_memory: int | None,
                      layout: str) -> MixedPolicy:
        weights = self.meta.get("mixture")
        if isinstance(weights, str):
            weights = weights.split()
        try:
            shares = [float(w) for w in weights]  # type: ignore[union-attr]
        except (TypeError, ValueError):
            shares = []
        groups: list[list] = [[] for _ in shares]
        places: list[list] = [[] for _ in shares]
        for r, row in enumerate(self.rows):
            number = _whole_number(row[0]) if isinstance(row, list) and row else None
            if number is None or not 1 <= number <= len(shares):
                shares = []
                break
            groups[number - 1].append(row[1:])
            if self.places is not None:
                line, starts = self.places[r]
                places[number - 1].append((line, starts[1:]))
        if not (len(shares) >= 2 and all(0 < w < 1 for w in shares)
                and abs(sum(shares) - 1) <= 1e-9 and all(groups)):
            raise PolicyFileError(f"{self.path}: a mixed policy needs 'mixture: W1 W2 ...' "
                                  "(two or more weights in (0, 1) that add up to 1) and rows "
                                  "of each policy 1, 2, ...")
        meta = {k: v for k, v in self.meta.items() if k != "mixture"}
        bound = [PolicyFile(self.path, meta, self.columns[1:], rows,
                            where if self.places is not None else None
                            ).bind(mission, max_memory, layout)
                 for rows, where in zip(groups, places)]
        assert all(isinstance(b, Policy) for b in bound)
        prop = bound[0].prop if isinstance(bound[0].prop, m.MultiProperty) else None
        return MixedPolicy(tuple(bound), tuple(shares), self._value(),  # type: ignore[arg-type]
                           prop)

    def _check_model(self, mission: m.Mission) -> None:
        """The file is for `mission`: its model's name and time step."""
        if self.meta.get("model") not in (None, mission.name):
            raise PolicyFileError(f"{self.path}: the policy is for model "
                                  f"{self.meta['model']!r}, not {mission.name!r}")
        self._check_time_step(mission)

    def _check_columns(self, space: StateSpace, flags: int = 0) -> None:
        expected = _columns(space, flags)
        if self.columns != expected:
            raise PolicyFileError(f"{self.path}: expected the columns {','.join(expected)}, "
                                  f"found {','.join(self.columns)}")

    def _check_time_step(self, mission: m.Mission) -> None:
        """A policy's rows count τ in its model's time steps: on a model of another time
        step each row would stand for another time. A file without the field (hand-written)
        is taken as it is."""
        if "time_step_seconds" not in self.meta:
            return
        recorded = self.meta["time_step_seconds"]
        try:
            seconds = float(recorded) if not isinstance(recorded, bool) else math.nan
        except (TypeError, ValueError):
            seconds = math.nan
        if not math.isclose(seconds, mission.time_step, rel_tol=1e-9):
            shown = f"{seconds:g}" if math.isfinite(seconds) else f"{recorded!r:.40}"
            raise PolicyFileError(f"{self.path}: the policy is for a time step of {shown} s, "
                                  f"the model's is {mission.time_step:g} s")

    def _check_one_action_per_state(self, tau: np.ndarray, configs: np.ndarray,
                                    choices: np.ndarray) -> None:
        """Two rows for one state must not disagree: neither could be said to win."""
        order = np.lexsort((configs, tau))
        same = (tau[order][1:] == tau[order][:-1]) & (configs[order][1:] == configs[order][:-1])
        clash = same & (choices[order][1:] != choices[order][:-1])
        if clash.any():
            at = int(np.flatnonzero(clash)[0])
            first, second = sorted((int(order[at]) + 1, int(order[at + 1]) + 1))
            raise PolicyFileError(f"{self.path}: rows {first} and {second} give one state "
                                  "two different actions")

    def _check_rows(self) -> None:
        """Every row a list of one name (or nothing) or whole number per column."""
        for i, row in enumerate(self.rows):
            if not isinstance(row, list) or len(row) != len(self.columns):
                raise PolicyFileError(f"{self.path}: row {i + 1} does not have the "
                                      f"{len(self.columns)} fields of the columns "
                                      f"({','.join(self.columns)})")
            cell = next((c for c in row if not _is_cell(c)), None)
            if cell is not None:
                raise PolicyFileError(f"{self.path}: row {i + 1}: {cell!r:.40} is neither a "
                                      "name nor a whole number")

    def _states(self, compiled: CompiledModel) -> tuple[np.ndarray, np.ndarray]:
        """(τ, configuration) of every row; PolicyFileError for a row that is not a state."""
        col = {name: i for i, name in enumerate(self.columns)}
        rows = self.rows

        def column(name: str, row: list):
            return row[col[name]]

        def states(rows: list[list]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            tau = np.array([_tau(r[col["tau"]]) for r in rows], np.int64)
            return (tau, *compiled.space.configs_from_policy(column, rows))

        try:
            tau, configs, ok = states(rows)
        except _NOT_A_STATE as whole:  # again row by row, to say which (on this path only)
            bad, err = next(((i, err) for i, err in
                             ((i, _failure(states, [row])) for i, row in enumerate(rows))
                             if err is not None), (None, whole))
            where = "a row" if bad is None else f"row {bad + 1}"
            reason = "a number out of range" if isinstance(err, OverflowError) else err
            raise PolicyFileError(f"{self.path}: {where} does not describe a state of "
                                  f"{compiled.variant} ({reason})") from None
        ok &= (tau >= 0) & (tau <= compiled.horizon_steps)
        if not ok.all():
            bad = int(np.flatnonzero(~ok)[0])
            raise PolicyFileError(f"{self.path}: row {bad + 1} is not a state of "
                                  f"{compiled.variant}")
        return tau, configs

    def _choices(self, compiled: CompiledModel, configs: np.ndarray) -> np.ndarray:
        """The local choice of every row's action; PolicyFileError where it is unknown or
        not available in the row's state."""
        at = self.columns.index("action")
        ids = {name: i for i, name in enumerate(compiled.actions.names)}
        try:
            action = np.array([ids[r[at]] for r in self.rows], np.int64)
        except KeyError as err:
            raise PolicyFileError(f"{self.path}: unknown action {err.args[0]!r}") from None
        choice = pol.local_choices(compiled.mdp)[configs, action]
        if (choice < 0).any():
            bad = int(np.flatnonzero(choice < 0)[0])
            raise PolicyFileError(f"{self.path}: row {bad + 1}: action "
                                  f"{self.rows[bad][at]!r} is not available in that state")
        return choice

    def _value(self) -> float | None:
        """The policy's own optimal value, if the file gives one: a finite number."""
        value = self.meta.get("value")
        if value is None or value in ("", "None"):
            return None
        try:
            number = float(value) if not isinstance(value, bool) else math.nan
        except (TypeError, ValueError):
            number = math.nan
        if not math.isfinite(number):
            raise PolicyFileError(f"{self.path}: the policy's value {value!r} is not a finite "
                                  "number")
        return number


_NOT_A_STATE = (KeyError, ValueError, IndexError, TypeError, OverflowError)
_LARGEST = 10**18  # a whole number of a policy file fits in int64 with room to spare


def _failure(parse, rows) -> Exception | None:
    try:
        parse(rows)
    except _NOT_A_STATE as err:
        return err
    return None


def _whole_number(value) -> int | None:
    """A whole number from a file's int, integral float or digits, or None.

    >>> _whole_number("6"), _whole_number(6.0), _whole_number(2.5), _whole_number(1e400)
    (6, 6, None, None)
    """
    if isinstance(value, bool):
        return None
    if isinstance(value, float):
        return int(value) if value.is_integer() and abs(value) <= _LARGEST else None
    if isinstance(value, str):
        value = value.strip()
        if not value.lstrip("+-").isdigit() or len(value) > 19:
            return None
    try:
        number = int(value)
    except (TypeError, ValueError):
        return None
    return number if abs(number) <= _LARGEST else None


def _tau(value) -> int:
    """A row's τ: a whole number (ValueError otherwise; 1.5 is not 1)."""
    tau = _whole_number(value) if not isinstance(value, float) else None
    if tau is None:
        raise ValueError(f"tau {value!r} is not a whole number")
    return tau


def _level(value) -> int:
    """A row's level: a whole number at least 0 (ValueError otherwise)."""
    level = _whole_number(value) if not isinstance(value, float) else None
    if level is None or level < 0:
        raise ValueError(f"level {value!r} is not a whole number at least 0")
    return level


def difficulty_neighbours(compiled: CompiledModel) -> np.ndarray:
    """(n_configs, D): the configuration equal to c but with difficulty d, -1 where there is
    none (for the fallback rule of `engine.policy.from_entries`)."""
    n_diff = max(len(compiled.mission.difficulty_names), 1)
    factors = compiled.mdp.factors
    return np.stack([compiled.space.with_difficulty(factors, d) for d in range(n_diff)],
                    axis=1).astype(np.int64)


def load_policy(path: str | Path) -> PolicyFile:
    """Read a policy file written from `policy_text` (CSV, or JSON for a .json name)."""
    path = Path(path)
    try:
        data = read_bytes(path, expected="a policy file", limit=POLICY_LIMIT)
    except FileAccessError as err:  # the system's reason as it says it, else the reader's
        reason = err.__cause__.strerror if isinstance(err.__cause__, OSError) else err.message
        raise FileAccessError(f"cannot read the policy file {path}: {reason}") from None
    text = decode(data, str(path))  # as every text input: a byte-order mark is dropped
    if format_of(path) == "json":
        parts = _json_parts(text, path)
        if parts is None:
            raise PolicyFileError(f"{path}: not a uvcheck policy file (JSON)")
        meta, columns, rows = parts
        places = None
    else:
        meta, body, numbers = {}, [], []
        for number, line in enumerate(text.splitlines(), start=1):
            if line.startswith("#"):
                key, _, value = line[1:].partition(":")
                if key.strip() in meta:
                    raise _twice(path, key.strip())
                meta[key.strip()] = value.strip()
            elif line.strip():
                body.append(line)
                numbers.append(number)
        try:
            table = list(csv.reader(body))
        except csv.Error as err:  # a field longer than the csv module reads, ...
            raise PolicyFileError(f"{path}: not a uvcheck policy file (CSV: {err})") from None
        if not table:
            raise PolicyFileError(f"{path}: not a uvcheck policy file (no header)")
        columns, rows = table[0], table[1:]
        places = _places(body[1:], numbers[1:]) if len(table) == len(body) else None
    if meta.get("format") != FORMAT:
        raise PolicyFileError(f"{path}: not a uvcheck policy file (format "
                              f"{meta.get('format')!r})")
    return PolicyFile(str(path), meta, list(columns), rows, places)


def _places(lines: list[str], numbers: list[int]) -> list[tuple[int, list[int]]]:
    """Each CSV row's line number and the column (from 1) each of its fields starts at; a
    line with quotes (where a comma may be inside a field) is placed at its first column.

    >>> _places(["0,base,,stop"], [12])
    [(12, [1, 3, 8, 9])]
    """
    places = []
    for line, number in zip(lines, numbers):
        starts = [1]
        if '"' not in line:
            for field in line.split(",")[:-1]:
                starts.append(starts[-1] + len(field) + 1)
        places.append((number, starts))
    return places


def _twice(path: Path, key: str) -> PolicyFileError:
    """A key given twice: which one the file means is not known (a reader keeps the last)."""
    return PolicyFileError(f"{path}: the key {key!r} is given twice")


def _json_parts(text: str, path: Path) -> tuple[dict, list[str], list] | None:
    """(metadata, columns, rows) of a JSON policy file, or None if it is not of that shape
    (not JSON, nested too deeply for the parser, not an object with lists of these); a
    PolicyFileError for an object that gives a key twice."""
    def one_value_per_key(pairs: list[tuple[str, object]]) -> dict:
        data: dict = {}
        for key, value in pairs:
            if key in data:
                raise _twice(path, key)
            data[key] = value
        return data
    try:
        data = json.loads(text, object_pairs_hook=one_value_per_key)
    except (ValueError, RecursionError):
        return None
    if not (isinstance(data, dict) and isinstance(data.get("columns"), list)
            and all(isinstance(c, str) for c in data["columns"])
            and isinstance(data.get("rows"), list)):
        return None
    columns, rows = data.pop("columns"), data.pop("rows")
    return data, columns, rows


def _is_cell(value) -> bool:
    """A policy row holds names (or nothing) and whole numbers of int64's size."""
    if value is None or isinstance(value, str):
        return True
    return isinstance(value, int) and not isinstance(value, bool) and abs(value) <= _LARGEST
