"""The positioned syntax tree of a `.uvm` file: what was written, where, nothing resolved.

Every node carries a `Pos` so that later passes can point at the text they reject.
"""
from __future__ import annotations

from dataclasses import dataclass

from uvcheck.vocabulary import Comparison, Direction, PathOperator, QueryKind

__all__ = ["Pos", "Number", "ConstRef", "BinOp", "Neg", "Expr", "Duration", "Outcome",
           "Categorical", "PointDist", "DistRef", "Dist", "ModelDecl", "ConstDecl",
           "DifficultyDecl", "PerDifficulty", "LevelDecl", "LogLinearDurations",
           "TransitionDurations", "ServiceDecl", "DistributionDecl", "NodeDecl", "StartDecl",
           "TaskDecl", "EdgeDecl", "MapDecl", "PlannerDecl", "RewardItem", "RewardsDecl",
           "BoolConst", "LabelRef", "AtNode", "LevelCmp", "DifficultyCmp", "TimeCmp", "Not",
           "BoolOp", "BoolExpr", "LabelDecl", "PropertyAst", "PropertyDecl", "Declaration",
           "Program"]


@dataclass(frozen=True)
class Pos:
    """A place in a source file (1-based line and column)."""

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


# ---- numeric expressions --------------------------------------------------------------
@dataclass(frozen=True)
class Number:
    """A number literal: `2.5`, `1e-3`."""

    value: float
    pos: Pos


@dataclass(frozen=True)
class ConstRef:
    """A constant's name where a number is expected: `base_reward`."""

    name: str
    pos: Pos


@dataclass(frozen=True)
class BinOp:
    """`left op right` for one of `+ - * /`."""

    op: str  # one of + - * /
    left: "Expr"
    right: "Expr"
    pos: Pos


@dataclass(frozen=True)
class Neg:
    """`-operand`."""

    operand: "Expr"
    pos: Pos


Expr = Number | ConstRef | BinOp | Neg


@dataclass(frozen=True)
class Duration:
    """`amount unit`, e.g. `12 s`, `1.5 min`, `(2 * t) h`."""

    amount: Expr
    unit: str  # s, min or h
    pos: Pos


# ---- distributions --------------------------------------------------------------------
@dataclass(frozen=True)
class Outcome:
    """One `value: probability` pair; `value` is a Duration or an outcome name."""

    value: Duration | str
    probability: Expr
    pos: Pos


@dataclass(frozen=True)
class Categorical:
    """`{ 10 s: 0.7, 20 s: 0.3 }` (durations) or `{ good: 0.8, bad: 0.2 }` (names)."""

    outcomes: tuple[Outcome, ...]  # in the order written; probabilities unchecked
    pos: Pos


@dataclass(frozen=True)
class PointDist:
    """A single duration where a distribution is expected: always takes it."""

    duration: Duration
    pos: Pos


@dataclass(frozen=True)
class DistRef:
    """A declared distribution's name where a distribution is expected."""

    name: str
    pos: Pos


Dist = Categorical | PointDist | DistRef


# ---- declarations ---------------------------------------------------------------------
@dataclass(frozen=True)
class ModelDecl:
    """`model "name" { time_step = 5 s; horizon = 10 min; }` (settings in order)."""

    name: str
    settings: tuple[tuple[str, Duration, Pos], ...]
    pos: Pos


@dataclass(frozen=True)
class ConstDecl:
    """`const name = expr;`"""

    name: str
    value: Expr
    pos: Pos


@dataclass(frozen=True)
class DifficultyDecl:
    """`difficulty name { good, bad }`: the levels in order, each with its place."""

    name: str
    levels: tuple[tuple[str, Pos], ...]
    pos: Pos


@dataclass(frozen=True)
class PerDifficulty:
    """`good: dist;` inside a duration block: the duration for that difficulty."""

    difficulty: str
    dist: Dist
    pos: Pos


@dataclass(frozen=True)
class LevelDecl:
    """`level name reward expr;` inside a service: one service level."""

    name: str
    reward: Expr
    pos: Pos


@dataclass(frozen=True)
class LogLinearDurations:
    """`duration loglinear(m1, m2, ...) { good: dist; ... }`: one multiplier
    per level step, the base duration per difficulty."""

    multipliers: tuple[Expr, ...]
    per_difficulty: tuple[PerDifficulty, ...]
    pos: Pos


@dataclass(frozen=True)
class TransitionDurations:
    """`duration 0 -> 2 { good: dist; ... }`: one from-level → to-level pair."""

    from_level: int  # service levels as numbers
    to_level: int
    per_difficulty: tuple[PerDifficulty, ...]  # from -> to for each difficulty
    pos: Pos


@dataclass(frozen=True)
class ServiceDecl:
    """`service name { level ...; duration ...; }`: a kind of task."""

    name: str
    levels: tuple[LevelDecl, ...]  # levels 1..L in order (0 is "not served")
    durations: tuple[LogLinearDurations | TransitionDurations, ...]
    pos: Pos


@dataclass(frozen=True)
class DistributionDecl:
    """`distribution name = dist;`"""

    name: str
    dist: Dist
    pos: Pos


@dataclass(frozen=True)
class NodeDecl:
    """`node name;` or `node name at (x, y);` inside a map."""

    name: str
    at: tuple[Expr, Expr] | None
    pos: Pos


@dataclass(frozen=True)
class StartDecl:
    """`start node;`: where the robot starts (and its home)."""

    node: str
    pos: Pos


@dataclass(frozen=True)
class TaskDecl:
    """`task node service difficulty dist;`: a location to serve."""

    node: str
    service: str
    difficulty: Dist
    pos: Pos


@dataclass(frozen=True)
class EdgeDecl:
    """`edge a -- b: dist;` (both ways, `directed` False) or `edge a -> b: dist;`."""

    source: str
    target: str
    directed: bool
    travel: Dist
    pos: Pos


@dataclass(frozen=True)
class MapDecl:
    """`map { node ...; start ...; task ...; edge ...; }`, items in order."""

    items: tuple[NodeDecl | StartDecl | TaskDecl | EdgeDecl, ...]
    pos: Pos


@dataclass(frozen=True)
class PlannerDecl:
    """`planner { model = I-AD-FN; }`: the planning model's variant."""

    variant: str
    pos: Pos


@dataclass(frozen=True)
class RewardItem:
    """`service.level: expr;` inside a rewards block."""

    service: str
    level: str
    value: Expr
    pos: Pos


@dataclass(frozen=True)
class RewardsDecl:
    """`rewards "name" { service.level: expr; ... }`: a reward structure."""

    name: str
    items: tuple[RewardItem, ...]
    pos: Pos


# ---- boolean expressions over states ----------------------------------------------------
@dataclass(frozen=True)
class BoolConst:
    """`true` or `false`."""

    value: bool
    pos: Pos


@dataclass(frozen=True)
class LabelRef:
    """`"name"`: a label (declared or built in) inside a formula."""

    name: str
    pos: Pos


@dataclass(frozen=True)
class AtNode:
    """`at node`: the robot is at that node."""

    node: str
    pos: Pos


@dataclass(frozen=True)
class LevelCmp:
    """`level NODE CMP v` (node set) or `all|any levels CMP v` (quantifier set)."""

    node: str | None
    quantifier: str | None
    op: Comparison
    level: int | str
    pos: Pos


@dataclass(frozen=True)
class DifficultyCmp:
    """`difficulty op name`: the difficulty of the task where the robot is."""

    op: Comparison
    difficulty: str
    pos: Pos


@dataclass(frozen=True)
class TimeCmp:
    """`time op duration`: the time elapsed since the start."""

    op: Comparison
    duration: Duration
    pos: Pos


@dataclass(frozen=True)
class Not:
    """`!operand`."""

    operand: "BoolExpr"
    pos: Pos


@dataclass(frozen=True)
class BoolOp:
    """`left op right` for `&` or `|`."""

    op: str  # & or |
    left: "BoolExpr"
    right: "BoolExpr"
    pos: Pos


@dataclass(frozen=True)
class NestedObjective:
    """A P or R operator written inside a formula (refused by the checker)."""

    pos: Pos


BoolExpr = (BoolConst | LabelRef | AtNode | LevelCmp | DifficultyCmp | TimeCmp | Not | BoolOp
            | NestedObjective)


@dataclass(frozen=True)
class LabelDecl:
    """`label "name" = formula;`"""

    name: str
    expr: BoolExpr
    pos: Pos


@dataclass(frozen=True)
class Steps:
    """A time bound written as a number of steps (`F<=12`)."""

    steps: int
    pos: Pos


@dataclass(frozen=True)
class TimeBound:
    """`<= T` (lower None) or `[T1, T2]`; each a Duration or Steps. `op` is the comparison
    written before T (only `<=` is a time bound; the checker says so)."""

    lower: "Duration | Steps | None"
    upper: "Duration | Steps"
    pos: Pos
    op: str = "<="


@dataclass(frozen=True)
class Threshold:
    """`>= 0.9` of `P>=0.9 [ ... ]`."""

    op: Comparison
    value: float
    pos: Pos


@dataclass(frozen=True)
class PropertyAst:
    """`R{"s"}max=? [ F target ]`, `Pmin=? [ F<=5 min target ]`, `P>=0.9 [ safe U target ]`,
    `Pmax=? [ G target ]`, `R{"s"}max=? [ C<=T ]` (target None).

    `direction` is None for a threshold form; `operator` is F, G, U or C (a `multi(...)` is
    a `MultiAst`)."""

    kind: QueryKind
    reward: str | None
    direction: Direction | None
    target: BoolExpr | None
    text: str
    pos: Pos
    operator: PathOperator = PathOperator.EVENTUALLY
    safe: BoolExpr | None = None
    bound: TimeBound | None = None
    threshold: Threshold | None = None
    operator_pos: Pos | None = None


@dataclass(frozen=True)
class MultiAst:
    """`multi(objective, objective, ...)`."""

    objectives: tuple[PropertyAst, ...]
    text: str
    pos: Pos


@dataclass(frozen=True)
class PropertyDecl:
    """`property "name" = property;`"""

    name: str
    prop: PropertyAst | MultiAst
    pos: Pos


Declaration = (
    ModelDecl | ConstDecl | DifficultyDecl | ServiceDecl | DistributionDecl | MapDecl
    | PlannerDecl | RewardsDecl | LabelDecl | PropertyDecl
)


@dataclass(frozen=True)
class Program:
    """All declarations of a file, with its includes spliced in where they stood."""

    declarations: tuple[Declaration, ...]
