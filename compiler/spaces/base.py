"""What every planning model's state space offers, and the pieces they share.

A *state space* is one navigation family (free navigation, a fixed tour) for one mission and
variant: it numbers the configurations, builds the time-layered MDP, tells each
configuration's factors, finds the configuration of a state given by its factors, estimates
its memory, names its policy-file columns and writes itself in the PRISM language. Everything
downstream (controllers, policy files, the simulator, the memory guard, the export, the CLI)
asks the space, so the meaning of a planning model lives in its one module.

Choices mean something in the domain: an `Action` (stop, serve l→l' at a task, move along
an edge, next leg of the tour). A space's `ActionTable` lists its actions once, with their
names; the builder files every choice under one of them, so nothing has to read an action's
meaning back from its name.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from enum import IntEnum
from functools import cached_property
from typing import TYPE_CHECKING, Protocol

import numpy as np

from uvcheck.engine.csr import from_coo

from .. import model as m
from ..variants import Variant

if TYPE_CHECKING:  # pragma: no cover
    from uvcheck.engine.csr import Matrix
    from uvcheck.engine.timed import TimedMDP

    from ..tour import Tour


class ChoiceKind(IntEnum):
    STOP = 0  # the mission ends now
    SERVE = 1  # raise the level of the task at the node from `low` to `high`
    MOVE = 2  # travel along mission edge `edge`
    NEXT = 3  # travel tour leg `leg` to the next stop (leg -1: the last stop, ends)


@dataclass(frozen=True)
class Action:
    """What a choice does (fields that do not apply are -1).

    >>> Action(ChoiceKind.SERVE, task=0, low=0, high=2).kind.name
    'SERVE'
    """

    kind: ChoiceKind
    task: int = -1
    low: int = -1
    high: int = -1
    edge: int = -1
    leg: int = -1

    def name(self, mission: m.Mission, tour: "Tour | None" = None) -> str:
        """The action's name in policies, explicit MDPs and traces, e.g. `serve s1 0->2`."""
        nodes = mission.nodes
        if self.kind is ChoiceKind.SERVE:
            return f"serve {nodes[mission.tasks[self.task].node].name} {self.low}->{self.high}"
        if self.kind is ChoiceKind.MOVE:
            edge = mission.edges[self.edge]
            return f"move {nodes[edge.source].name}->{nodes[edge.target].name}"
        if self.kind is ChoiceKind.NEXT:
            assert tour is not None, "a tour action needs its tour"
            stops = tour.stops
            i = len(stops) - 1 if self.leg < 0 else self.leg
            after = "end" if self.leg < 0 else nodes[stops[i + 1]].name
            return f"next {nodes[stops[i]].name}->{after}"
        return "stop"


STOP = Action(ChoiceKind.STOP)


@dataclass(frozen=True, eq=False)
class ActionTable:
    """A space's actions, numbered, with their names and their fields as arrays (one entry
    per action id: `kind`, `task`, `low`, `high`, `edge`, `leg`)."""

    actions: tuple[Action, ...]
    names: tuple[str, ...]
    kind: np.ndarray
    task: np.ndarray
    low: np.ndarray
    high: np.ndarray
    edge: np.ndarray
    leg: np.ndarray

    @classmethod
    def of(cls, actions, mission: m.Mission, tour: "Tour | None" = None) -> "ActionTable":
        actions = tuple(actions)
        fields = np.array([(a.kind, a.task, a.low, a.high, a.edge, a.leg) for a in actions],
                          dtype=np.int64).reshape(len(actions), 6)
        return cls(actions, tuple(a.name(mission, tour) for a in actions), *fields.T)

    @cached_property
    def ids(self) -> dict[Action, int]:
        return {action: i for i, action in enumerate(self.actions)}

    def __len__(self) -> int:
        return len(self.actions)


class StateSpace(Protocol):
    """One navigation family's state space for a mission and variant (see the module
    docstring). Configurations are numbered 0..n_configs-1; chance nodes (an arrival whose
    difficulty is not drawn yet) follow them in a layer's columns."""

    @property
    def mission(self) -> m.Mission: ...

    @property
    def variant(self) -> Variant: ...

    @property
    def tour(self) -> "Tour | None":
        """The fixed tour, for spaces that follow one."""
        ...

    @property
    def layout(self) -> str:
        """How configurations are numbered: "dense", or "reachable" (what a horizon reaches)."""
        ...

    @property
    def actions(self) -> ActionTable: ...

    @property
    def n_configs(self) -> int: ...

    def build(self, horizon_steps: int) -> "TimedMDP":
        """The time-layered MDP of this space up to `horizon_steps`."""
        ...

    def factors(self) -> Mapping[str, np.ndarray]:
        """Per configuration: `node`, `difficulty` (-1 where none is observed) and the
        family's own factors (levels, served flag, tour position...)."""
        ...

    def location_levels(self, factors: Mapping[str, np.ndarray], location: int
                        ) -> np.ndarray | None:
        """The level of task location `location` per configuration, or None where the
        state does not keep it (labels over levels then cannot be answered)."""
        ...

    def configs_of(self, state: dict[str, np.ndarray]) -> np.ndarray:
        """The configuration of each state given by its factors (`node`, `levels` (n, K),
        `difficulty`, `served`), -1 where this space has none (e.g. a node off the tour)."""
        ...

    def with_difficulty(self, factors: Mapping[str, np.ndarray], difficulty: int) -> np.ndarray:
        """For configurations given by their factors: the configuration that differs only
        in observing `difficulty`, -1 where there is none."""
        ...

    def describe(self) -> str:
        """The state factors in words, e.g. `node, level of 6 locations, difficulty, time`."""
        ...

    def policy_columns(self) -> list[str]:
        """The state columns of a policy file (between `tau` and `action`)."""
        ...

    def policy_values(self, factors: Mapping[str, np.ndarray], configs: np.ndarray) -> list[list]:
        """The state columns' values of `configs`, one list per column."""
        ...

    def configs_from_policy(self, column, rows) -> tuple[np.ndarray, np.ndarray]:
        """(configuration, valid) of policy-file rows, read through `column(name, row)`;
        ValueError/KeyError where a row does not describe a state."""
        ...

    def export_prism(self, horizon_steps: int, properties) -> tuple[str, str]:
        """(model text, properties text) in the PRISM language."""
        ...


# ---- what serving takes and earns, shared by every family -----------------------------------
def service_steps(mission: m.Mission, task: m.Task, low: int, high: int, difficulty: int | None):
    """(steps, probs) of serving `task` from level low to high; difficulty None = marginalised
    over the location's difficulty distribution (the ND models)."""
    return mission.in_steps.service(task, low, high, difficulty)


def level_rewards(mission: m.Mission, service: str, low: int, high: int) -> dict[str, float]:
    """Reward per structure for raising a location of `service` from level low to high."""
    return {name: sum(table.get((service, level), 0.0) for level in range(low + 1, high + 1))
            for name, table in mission.reward_structures.items()}


def top_level(mission: m.Mission, task: m.Task) -> int:
    return mission.services[task.service].max_level


def highest_level(mission: m.Mission) -> int:
    """The top level over the mission's services (0 without services)."""
    return max((s.max_level for s in mission.services.values()), default=0)


def difficulty_count(mission: m.Mission, variant: Variant) -> int:
    """How many difficulties a state can observe (1 when difficulty is not modelled)."""
    return len(mission.difficulty_names) if variant.observes_difficulty else 1


def draw_matrix(rows: list, configs: list, probs: list, n_chance: int, n_configs: int
                ) -> Matrix:
    """The (n_chance, n_configs) matrix of difficulty draws, from per-group index arrays."""
    if not rows:
        return from_coo(np.zeros(0), np.zeros(0, np.int64), np.zeros(0, np.int64),
                        (0, n_configs))
    return from_coo(np.concatenate(probs), np.concatenate(rows), np.concatenate(configs),
                    (n_chance, n_configs))


def difficulty_names_of(mission: m.Mission, difficulty: np.ndarray) -> list:
    """Difficulty names for a policy file (None where no difficulty is observed)."""
    return [mission.difficulty_names[d] if d >= 0 else None for d in difficulty]


def difficulties_from_policy(mission: m.Mission, column, rows) -> np.ndarray:
    """The difficulty index of policy-file rows (an empty cell: none observed, 0)."""
    index = {d: i for i, d in enumerate(mission.difficulty_names)}
    return np.array([index[column("difficulty", r)] if column("difficulty", r) not in
                     ("", None) else 0 for r in rows], np.int64)
