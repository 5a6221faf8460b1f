"""The typed, checked mission: every name resolved, every number a float, every duration
in seconds, and in whole time steps once (`Mission.in_steps`). Built by
`checker.check_program`; consumed by the state-space builders."""
from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from functools import cached_property
from typing import ClassVar

import numpy as np

from uvcheck.vocabulary import Comparison, Direction, PathOperator, QueryKind

from .variants import Variant

__all__ = ["DurationDist", "seconds_to_steps", "Service", "Node", "Task", "Edge", "Const",
           "End", "AtNode", "LevelAtom", "DifficultyAtom", "TimeAtom", "Not", "And", "Or",
           "Formula", "Property", "MultiProperty", "AnyProperty", "Mission", "Discretised",
           "StepDist"]


@dataclass(frozen=True)
class DurationDist:
    """A categorical distribution over durations in seconds."""

    seconds: tuple[float, ...]
    probs: tuple[float, ...]

    def scaled(self, factor: float) -> "DurationDist":
        return DurationDist(tuple(s * factor for s in self.seconds), self.probs)

    def steps(self, time_step: float) -> tuple[np.ndarray, np.ndarray]:
        """(steps, probs): each duration rounded up to whole steps, equal steps merged."""
        steps = np.array([seconds_to_steps(s, time_step) for s in self.seconds], dtype=np.int64)
        unique, inverse = np.unique(steps, return_inverse=True)
        probs = np.zeros(len(unique))
        np.add.at(probs, inverse, np.asarray(self.probs, dtype=float))
        return unique, probs

    def mean_seconds(self) -> float:
        return float(np.dot(self.seconds, self.probs))


def seconds_to_steps(seconds: float, time_step: float) -> int:
    """ceil(seconds / Δ), robust to float noise such as 0.1 + 0.2 (mission model §2)."""
    ratio = seconds / time_step
    nearest = round(ratio)
    if math.isclose(ratio, nearest, rel_tol=1e-12, abs_tol=1e-12):
        return int(nearest)
    return int(math.ceil(ratio))


@dataclass(frozen=True)
class Service:
    """A service type: levels 1..L with rewards, and how long each level transition takes."""

    name: str
    level_names: tuple[str, ...]
    level_rewards: tuple[float, ...]
    # (from_level, to_level) -> one distribution per difficulty index
    durations: dict[tuple[int, int], tuple[DurationDist, ...]]
    # the log-linear multipliers m_1..m_L when durations were given that way
    multipliers: tuple[float, ...] | None = None
    pos: object = field(default=None, compare=False)  # where it was declared, for errors

    @property
    def max_level(self) -> int:
        return len(self.level_names)

    def duration(self, from_level: int, to_level: int, difficulty: int) -> DurationDist:
        return self.durations[(from_level, to_level)][difficulty]

    def level_index(self, name: str) -> int | None:
        return self.level_names.index(name) + 1 if name in self.level_names else None


@dataclass(frozen=True)
class Node:
    name: str
    xy: tuple[float, float] | None


@dataclass(frozen=True)
class Task:
    """A node that carries a service; `difficulty` is P_v(d) over the difficulty levels."""

    node: int
    service: str
    difficulty: tuple[float, ...]
    pos: object = field(default=None, compare=False)  # where it was declared, for errors


@dataclass(frozen=True)
class Edge:
    """A directed travel option; an undirected edge of the file becomes two of these."""

    source: int
    target: int
    travel: DurationDist


# ---- state formulas (labels and property targets), names resolved to indices ------------
@dataclass(frozen=True)
class Const:
    value: bool


@dataclass(frozen=True)
class End:
    """Holds in the end state only (the built-in label "end")."""


@dataclass(frozen=True)
class Home:
    """Holds only in the end state of a mission that ended because the robot stopped at its
    start node within the bound (the built-in label "home")."""


@dataclass(frozen=True)
class AtNode:
    node: int


@dataclass(frozen=True)
class LevelAtom:
    """Levels of `locations` (task indices) compared with per-location `levels`."""

    locations: tuple[int, ...]
    levels: tuple[int, ...]
    op: Comparison
    quantifier: str  # all | any


@dataclass(frozen=True)
class DifficultyAtom:
    op: Comparison
    difficulty: int


@dataclass(frozen=True)
class TimeAtom:
    op: Comparison
    seconds: float


@dataclass(frozen=True)
class Not:
    operand: "Formula"


@dataclass(frozen=True)
class And:
    left: "Formula"
    right: "Formula"


@dataclass(frozen=True)
class Or:
    left: "Formula"
    right: "Formula"


Formula = Const | End | Home | AtNode | LevelAtom | DifficultyAtom | TimeAtom | Not | And | Or


def operands(formula: Formula) -> tuple[Formula, ...]:
    """The formulas `formula` is made of: one for Not, two for And and Or, none for an atom."""
    if isinstance(formula, Not):
        return (formula.operand,)
    if isinstance(formula, (And, Or)):
        return (formula.left, formula.right)
    return ()


def atoms(formula: Formula) -> Iterator[Formula]:
    """The atoms of `formula`, left to right (a label used twice gives its atoms twice).

    >>> [type(a).__name__ for a in atoms(Or(Not(End()), And(Home(), Const(True))))]
    ['End', 'Home', 'Const']
    """
    todo = [formula]
    while todo:
        part = todo.pop()
        inner = operands(part)
        if inner:
            todo.extend(reversed(inner))
        else:
            yield part


def evaluate(formula: Formula, truth: Callable[[Formula], bool]) -> bool:
    """The truth of `formula` when each atom `a` has truth `truth(a)`.

    >>> evaluate(Or(Not(End()), Home()), lambda atom: isinstance(atom, End))
    False
    """
    if isinstance(formula, Not):
        return not evaluate(formula.operand, truth)
    if isinstance(formula, And):
        return evaluate(formula.left, truth) and evaluate(formula.right, truth)
    if isinstance(formula, Or):
        return evaluate(formula.left, truth) or evaluate(formula.right, truth)
    return truth(formula)


@dataclass(frozen=True)
class StepInterval:
    """Steps lower..upper of a time-bounded operator (`F<=T`: lower 0)."""

    lower: int
    upper: int


@dataclass(frozen=True)
class Threshold:
    """`P>=0.9 [ ... ]`: the value of `direction` (the optimum that decides) compared."""

    op: Comparison
    value: float

    def holds(self, value: float) -> bool:
        return bool(self.op.holds(value, self.value))


@dataclass(frozen=True)
class Property:
    """A query at the initial state: R or P, max or min, of one path formula.

    `operator` F: reach `target` (`bound`: within steps lower..upper); U: reach `target`
    through `safe` states only; G: `target` holds all along (within `bound`); C: the reward
    earned by step `bound.upper` (`target` is End). With a `threshold`, `direction` is the
    optimum that decides it (for all policies, as in PRISM: `P>=p` holds iff Pmin >= p).
    """

    name: str
    kind: QueryKind
    direction: Direction
    target: Formula
    reward: str | None  # reward structure for R
    text: str
    operator: PathOperator = PathOperator.EVENTUALLY
    safe: Formula | None = None
    bound: StepInterval | None = None
    threshold: Threshold | None = None
    pos: object = None  # where it was written (for errors that concern the whole property)

    def __post_init__(self):
        object.__setattr__(self, "kind", QueryKind(self.kind))
        object.__setattr__(self, "direction", Direction(self.direction))
        object.__setattr__(self, "operator", PathOperator(self.operator))
        if self.operator is PathOperator.MULTI:
            raise ValueError("a multi(...) property is a MultiProperty")


@dataclass(frozen=True)
class MultiProperty:
    """`multi(A, B, ...)`: several objectives at once, each a single `Property` (a reward to
    the end or by a time, or a probability). All `=?` ask for a Pareto front; the first `=?`
    and the others thresholds for the first optimised with the others met; all thresholds
    for whether one policy meets them all.

    `operator` (always MULTI) and `threshold` (always None: the verdict is the answer's, not
    one comparison) let code that walks every property read them alike.
    """

    name: str
    objectives: tuple[Property, ...]
    text: str
    pos: object = None

    operator: ClassVar[PathOperator] = PathOperator.MULTI
    threshold: ClassVar[None] = None

    @property
    def constraints_text(self) -> str:
        """The objectives after the first, as written: `P>=0.9 [ F "home" ] and ...`."""
        return " and ".join(o.text for o in self.objectives[1:])


# Every checked property: one path formula, or several objectives at once.
AnyProperty = Property | MultiProperty


@dataclass(frozen=True)
class Mission:
    """One checked `.uvm` model."""

    name: str
    source: str
    time_step: float  # seconds
    default_horizon: float | None  # seconds
    difficulty_names: tuple[str, ...]
    services: dict[str, Service]
    nodes: tuple[Node, ...]
    start: int
    tasks: tuple[Task, ...]
    edges: tuple[Edge, ...]
    variant: Variant
    variant_pos: object  # the planner block's position (None when the default was used)
    # reward structure name -> (service, level) -> reward for reaching that level
    reward_structures: dict[str, dict[tuple[str, int], float]]
    labels: dict[str, Formula]
    properties: tuple[AnyProperty, ...]
    constants: dict[str, float]
    warnings: tuple[str, ...] = field(default=())

    def node_index(self, name: str) -> int:
        return [n.name for n in self.nodes].index(name)

    def task_at(self, node: int) -> int | None:
        """The task index at a node, or None."""
        for k, task in enumerate(self.tasks):
            if task.node == node:
                return k
        return None

    @cached_property
    def in_steps(self) -> Discretised:
        """Every duration of the mission in whole time steps, converted once."""
        return Discretised.of(self)

    def horizon_steps(self, horizon_seconds: float) -> int:
        """H = floor(T / Δ) (mission model §2)."""
        ratio = horizon_seconds / self.time_step
        nearest = round(ratio)
        if math.isclose(ratio, nearest, rel_tol=1e-12, abs_tol=1e-12):
            return int(nearest)
        return int(math.floor(ratio))

    def short_horizon_warning(self, horizon_seconds: float) -> str | None:
        """The warning for a bound shorter than one time step (H = 0: nothing can happen,
        every value is the start's, which a row of zeros would hide); None otherwise."""
        if horizon_seconds >= self.time_step or self.horizon_steps(horizon_seconds) > 0:
            return None
        return (f"uvcheck: warning: a horizon of {horizon_seconds:g} s is shorter than one "
                f"time step ({self.time_step:g} s): 0 steps, so nothing can happen and every "
                "value is the one at the start")


StepDist = tuple[np.ndarray, np.ndarray]  # (steps, probabilities), steps ascending


def _frozen(dist: StepDist) -> StepDist:
    """Shared by every consumer, so nobody may change it in place."""
    for array in dist:
        array.flags.writeable = False
    return dist


@dataclass(frozen=True, eq=False)
class Discretised:
    """Step distributions of a mission's edges and services (`Mission.in_steps`).

    Durations are written in seconds; the state spaces, the simulator's world, the PRISM
    export and the memory estimate all work in steps of Δ = `time_step`, each duration
    rounded up (`DurationDist.steps`). This converts once per mission and keeps the
    results, so every consumer reads the same step distributions.

    >>> from uvcheck.compiler.model import DurationDist
    >>> DurationDist((4.0, 5.0, 12.0), (0.5, 0.25, 0.25)).steps(5.0)[0].tolist()
    [1, 3]
    """

    mission: Mission
    edges: tuple[StepDist, ...]
    _services: dict = field(default_factory=dict, repr=False)

    @classmethod
    def of(cls, mission: Mission) -> "Discretised":
        return cls(mission, tuple(_frozen(e.travel.steps(mission.time_step))
                                for e in mission.edges))

    def service(self, task: Task, low: int, high: int, difficulty: int | None) -> StepDist:
        """(steps, probs) of serving `task` from level low to high at `difficulty`; None:
        averaged over the location's difficulty distribution (the ND models)."""
        key = (task, low, high, difficulty)
        if key not in self._services:
            self._services[key] = _frozen(self._service(task, low, high, difficulty))
        return self._services[key]

    def _service(self, task: Task, low: int, high: int, difficulty: int | None) -> StepDist:
        service = self.mission.services[task.service]
        step = self.mission.time_step
        if difficulty is not None:
            return service.duration(low, high, difficulty).steps(step)
        parts = [(service.duration(low, high, d).steps(step), weight)
                 for d, weight in enumerate(task.difficulty) if weight > 0]
        unique, inverse = np.unique(np.concatenate([s for (s, _), _ in parts]),
                                    return_inverse=True)
        merged = np.zeros(len(unique))
        np.add.at(merged, inverse, np.concatenate([p * w for (_, p), w in parts]))
        return unique, merged

    @property
    def longest(self) -> float:
        """The longest duration written in the mission, in (fractional) steps."""
        durations = [d for s in self.mission.services.values() for dists in s.durations.values()
                     for d in dists]
        return max([1] + [max(d.seconds) for d in durations]
                   + [max(e.travel.seconds) for e in self.mission.edges]) / self.mission.time_step
