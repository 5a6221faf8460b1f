"""The positioned syntax tree of a `.uvm` file: what was written, where, nothing resolved.

Every node carries a `Pos` so that later passes can point at the text they reject.
"""
from __future__ import annotations

from dataclasses import dataclass

from uvcheck.engine.query import Comparison, Direction, QueryKind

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
    value: float
    pos: Pos


@dataclass(frozen=True)
class ConstRef:
    name: str
    pos: Pos


@dataclass(frozen=True)
class BinOp:
    op: str  # one of + - * /
    left: "Expr"
    right: "Expr"
    pos: Pos


@dataclass(frozen=True)
class Neg:
    operand: "Expr"
    pos: Pos


Expr = Number | ConstRef | BinOp | Neg


@dataclass(frozen=True)
class Duration:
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
    outcomes: tuple[Outcome, ...]
    pos: Pos


@dataclass(frozen=True)
class PointDist:
    duration: Duration
    pos: Pos


@dataclass(frozen=True)
class DistRef:
    name: str
    pos: Pos


Dist = Categorical | PointDist | DistRef


# ---- declarations ---------------------------------------------------------------------
@dataclass(frozen=True)
class ModelDecl:
    name: str
    settings: tuple[tuple[str, Duration, Pos], ...]
    pos: Pos


@dataclass(frozen=True)
class ConstDecl:
    name: str
    value: Expr
    pos: Pos


@dataclass(frozen=True)
class DifficultyDecl:
    name: str
    levels: tuple[tuple[str, Pos], ...]
    pos: Pos


@dataclass(frozen=True)
class PerDifficulty:
    difficulty: str
    dist: Dist
    pos: Pos


@dataclass(frozen=True)
class LevelDecl:
    name: str
    reward: Expr
    pos: Pos


@dataclass(frozen=True)
class LogLinearDurations:
    multipliers: tuple[Expr, ...]
    per_difficulty: tuple[PerDifficulty, ...]
    pos: Pos


@dataclass(frozen=True)
class TransitionDurations:
    from_level: int
    to_level: int
    per_difficulty: tuple[PerDifficulty, ...]
    pos: Pos


@dataclass(frozen=True)
class ServiceDecl:
    name: str
    levels: tuple[LevelDecl, ...]
    durations: tuple[LogLinearDurations | TransitionDurations, ...]
    pos: Pos


@dataclass(frozen=True)
class DistributionDecl:
    name: str
    dist: Dist
    pos: Pos


@dataclass(frozen=True)
class NodeDecl:
    name: str
    at: tuple[Expr, Expr] | None
    pos: Pos


@dataclass(frozen=True)
class StartDecl:
    node: str
    pos: Pos


@dataclass(frozen=True)
class TaskDecl:
    node: str
    service: str
    difficulty: Dist
    pos: Pos


@dataclass(frozen=True)
class EdgeDecl:
    source: str
    target: str
    directed: bool
    travel: Dist
    pos: Pos


@dataclass(frozen=True)
class MapDecl:
    items: tuple[NodeDecl | StartDecl | TaskDecl | EdgeDecl, ...]
    pos: Pos


@dataclass(frozen=True)
class PlannerDecl:
    variant: str
    pos: Pos


@dataclass(frozen=True)
class RewardItem:
    service: str
    level: str
    value: Expr
    pos: Pos


@dataclass(frozen=True)
class RewardsDecl:
    name: str
    items: tuple[RewardItem, ...]
    pos: Pos


# ---- boolean expressions over states ----------------------------------------------------
@dataclass(frozen=True)
class BoolConst:
    value: bool
    pos: Pos


@dataclass(frozen=True)
class LabelRef:
    name: str
    pos: Pos


@dataclass(frozen=True)
class AtNode:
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
    op: Comparison
    difficulty: str
    pos: Pos


@dataclass(frozen=True)
class TimeCmp:
    op: Comparison
    duration: Duration
    pos: Pos


@dataclass(frozen=True)
class Not:
    operand: "BoolExpr"
    pos: Pos


@dataclass(frozen=True)
class BoolOp:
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

    `direction` is None for a threshold form; `operator` is F, G, U or C."""

    kind: QueryKind
    reward: str | None
    direction: Direction | None
    target: BoolExpr | None
    text: str
    pos: Pos
    operator: str = "F"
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
