"""Policy files: a policy as text (CSV or JSON, docs/policies.md) and back.

A file holds one row per state reachable from the initial state when following the policy:
`tau`, the state columns of the policy's state space (`StateSpace.policy_columns`), and the
action's name. Reading a file back builds the policy model and maps each row to its
configuration through the same space, so a file and the policy it came from agree by
construction. Writing the text to disk is the caller's (the API writes it atomically).
"""
from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from uvcheck.engine import policy as pol
from uvcheck.errors import FileAccessError, PolicyFileError, UsageError

from . import model as m
from .build import CompiledModel, build
from .policies import Policy
from .spaces import StateSpace
from .variants import Variant

FORMAT = "uvcheck-policy"
VERSION = 1


def _columns(space: StateSpace) -> list[str]:
    return ["tau", *space.policy_columns(), "action"]


def policy_rows(policy: Policy) -> tuple[list[str], list[list]]:
    """(columns, rows): one row per (τ, configuration) reachable from the initial state when
    following the policy, in order of τ then configuration."""
    compiled, table = policy.compiled, policy.table
    mdp = compiled.mdp
    taus, configs = [], []
    for step, reached in pol.reachable_under(mdp, table.choice_at):
        taus.append(np.full(len(reached), step, np.int64))
        configs.append(reached)
    tau = np.concatenate(taus) if taus else np.zeros(0, np.int64)
    conf = np.concatenate(configs) if configs else np.zeros(0, np.int64)
    cols: list = [tau.tolist(), *compiled.space.policy_values(mdp.factors, conf)]
    cols.append([mdp.action_names[a] for a in table.actions(tau, conf)])
    return _columns(compiled.space), [list(row) for row in zip(*cols)]


def _metadata(policy: Policy, rows: int) -> dict:
    compiled = policy.compiled
    mission = compiled.mission
    meta = {"format": FORMAT, "version": VERSION, "model": mission.name,
            "source": Path(mission.source).name, "variant": compiled.variant.name,
            "time_step_seconds": mission.time_step, "horizon_steps": compiled.horizon_steps,
            "value": policy.value, "states": rows}
    if compiled.tour is not None:
        meta["tour"] = " ".join(mission.nodes[n].name for n in compiled.tour.stops)
    return meta


def policy_text(policy: Policy, fmt: str = "csv") -> tuple[str, int]:
    """The policy file's text in `fmt` (csv or json) and its number of rows."""
    columns, rows = policy_rows(policy)
    meta = _metadata(policy, len(rows))
    if fmt == "json":
        return json.dumps({**meta, "columns": columns, "rows": rows}) + "\n", len(rows)
    if fmt != "csv":
        raise UsageError(f"unknown policy format {fmt!r}: expected csv or json")
    out = io.StringIO()
    for key, value in meta.items():
        out.write(f"# {key}: {value}\n")
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    writer.writerows([["" if v is None else v for v in row] for row in rows])
    return out.getvalue(), len(rows)


def format_of(path: str | Path) -> str:
    return "json" if str(path).lower().endswith(".json") else "csv"


@dataclass
class PolicyFile:
    """A policy file as read: its metadata, columns and rows (strings and numbers)."""

    path: str
    meta: dict
    columns: list[str]
    rows: list[list]

    @property
    def variant(self) -> Variant:
        try:
            return Variant.parse(str(self.meta["variant"]))
        except (KeyError, ValueError):
            raise PolicyFileError(f"{self.path}: no valid 'variant' in the policy file") \
                from None

    @property
    def horizon_steps(self) -> int:
        try:
            return int(self.meta["horizon_steps"])
        except (KeyError, ValueError):
            raise PolicyFileError(f"{self.path}: no valid 'horizon_steps' in the policy "
                                  "file") from None

    def bind(self, mission: m.Mission, max_memory: int | None = None,
             layout: str = "dense") -> Policy:
        """The policy as a table over its planning model of `mission` (built here, in
        `layout`, as `build` takes it). States missing from the file get the fallback rule
        of `engine.policy.from_entries`."""
        if self.meta.get("model") not in (None, mission.name):
            raise PolicyFileError(f"{self.path}: the policy is for model "
                                  f"{self.meta['model']!r}, not {mission.name!r}")
        compiled = build(mission, self.horizon_steps, self.variant.normalised()[0], max_memory,
                         layout)
        expected = _columns(compiled.space)
        if self.columns != expected:
            raise PolicyFileError(f"{self.path}: expected the columns {','.join(expected)}, "
                                  f"found {','.join(self.columns)}")
        if not self.rows:
            raise PolicyFileError(f"{self.path}: the policy file has no rows")
        tau, configs = self._states(compiled)
        return Policy(compiled, pol.from_entries(compiled.mdp, tau, configs,
                                                 self._choices(compiled, configs),
                                                 difficulty_neighbours(compiled)),
                      self._value())

    def _states(self, compiled: CompiledModel) -> tuple[np.ndarray, np.ndarray]:
        """(τ, configuration) of every row; PolicyFileError for a row that is not a state."""
        col = {name: i for i, name in enumerate(self.columns)}
        rows = self.rows

        def column(name: str, row: list):
            return row[col[name]]

        try:
            tau = np.array([int(r[col["tau"]]) for r in rows], np.int64)
            configs, ok = compiled.space.configs_from_policy(column, rows)
            ok &= (tau >= 0) & (tau <= compiled.horizon_steps)
        except (KeyError, ValueError, IndexError, TypeError) as err:
            raise PolicyFileError(f"{self.path}: a row does not describe a state of "
                                  f"{compiled.variant} ({err})") from None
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
        value = self.meta.get("value")
        try:
            return None if value in (None, "", "None") else float(value)
        except ValueError:
            return None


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
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise FileAccessError(f"cannot read the policy file {path}: {err.strerror}") from None
    if format_of(path) == "json":
        try:
            data = json.loads(text)
            columns, rows = data.pop("columns"), data.pop("rows")
        except (ValueError, KeyError, AttributeError):
            raise PolicyFileError(f"{path}: not a uvcheck policy file (JSON)") from None
        meta = data
    else:
        meta, body = {}, []
        for line in text.splitlines():
            if line.startswith("#"):
                key, _, value = line[1:].partition(":")
                meta[key.strip()] = value.strip()
            elif line.strip():
                body.append(line)
        table = list(csv.reader(body))
        if not table:
            raise PolicyFileError(f"{path}: not a uvcheck policy file (no header)")
        columns, rows = table[0], table[1:]
    if meta.get("format") != FORMAT:
        raise PolicyFileError(f"{path}: not a uvcheck policy file (format "
                              f"{meta.get('format')!r})")
    return PolicyFile(str(path), meta, list(columns), [list(r) for r in rows])
