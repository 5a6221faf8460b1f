"""State formulas → engine targets: boolean masks over configurations, per time step; and
properties → engine queries."""
from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from uvcheck.engine.query import Query, StepBound, Target
from uvcheck.vocabulary import Comparison, Direction, PathOperator, QueryKind

from . import model as m
from .errors import NotApplicable

if TYPE_CHECKING:  # the multi-objective engine is imported by a multi(...) query only
    from uvcheck.engine.multi import Objective


def holds_at_end(formula: m.Formula, home: bool = False) -> bool:
    """Truth in an end state, where the robot is nowhere: every atom but "end" (and, in the
    end state of a mission that stopped at its start node, `home`) is false."""
    return m.evaluate(formula, lambda atom: isinstance(atom, m.End)
                      or (home and isinstance(atom, m.Home))
                      or (isinstance(atom, m.Const) and atom.value))


def uses_home(formula: m.Formula | None) -> bool:
    """Whether `formula` mentions the built-in label "home"."""
    return formula is not None and any(isinstance(a, m.Home) for a in m.atoms(formula))


def formulas_of(prop: m.AnyProperty) -> list[m.Formula]:
    """The state formulas `prop` asks about: its target and safe side, or each objective's."""
    singles = prop.objectives if isinstance(prop, m.MultiProperty) else (prop,)
    return [f for p in singles for f in (p.target, p.safe) if f is not None]


def property_reads_levels(prop: m.AnyProperty) -> bool:
    """Whether `prop` asks about a task location's level (its labels included)."""
    return any(isinstance(a, m.LevelAtom) for f in formulas_of(prop) for a in m.atoms(f))


def property_uses_home(prop: m.AnyProperty) -> bool:
    return any(uses_home(f) for f in formulas_of(prop))


def with_home_end(size, properties):
    """`size` (an engine ModelSize) with the home end state when a property asks about
    "home": a second end state (and its self-loop) that the stops at the start node lead to
    instead of the end, as the PRISM export writes it; without "home" the two end states
    are one."""
    if not any(property_uses_home(p) for p in properties):
        return size
    return type(size)(size.states + 1, size.choices + 1, size.transitions + 1)


def _uses_time(formula: m.Formula) -> bool:
    return any(isinstance(a, m.TimeAtom) for a in m.atoms(formula))


def config_mask(formula: m.Formula, factors: dict[str, np.ndarray], seconds: float,
                location_levels=None) -> np.ndarray:
    """Where `formula` holds among the configurations at elapsed time `seconds`.

    `factors` are the layout's per-configuration arrays: `node`, `difficulty` and `levels`
    (one column per task location; a layout that keeps fewer levels maps them with
    `location_levels(k)`, returning the level column of location k or None if unknown).
    """
    n = len(factors["node"])
    if isinstance(formula, m.Const):
        return np.full(n, formula.value)
    if isinstance(formula, (m.End, m.Home)):
        return np.zeros(n, dtype=bool)
    if isinstance(formula, m.AtNode):
        return factors["node"] == formula.node
    if isinstance(formula, m.DifficultyAtom):
        difficulty = factors["difficulty"]
        return (difficulty >= 0) & formula.op.holds(difficulty, formula.difficulty)
    if isinstance(formula, m.TimeAtom):
        return np.full(n, bool(formula.op.holds(seconds, formula.seconds)))
    if isinstance(formula, m.LevelAtom):
        return _level_mask(formula, factors, location_levels)
    if isinstance(formula, m.Not):
        return ~config_mask(formula.operand, factors, seconds, location_levels)
    left = config_mask(formula.left, factors, seconds, location_levels)
    right = config_mask(formula.right, factors, seconds, location_levels)
    return left & right if isinstance(formula, m.And) else left | right


def _level_mask(atom: m.LevelAtom, factors, location_levels) -> np.ndarray:
    compare = atom.op.holds
    result = None
    for location, level in zip(atom.locations, atom.levels):
        column = (location_levels(location) if location_levels
                  else factors["levels"][:, location])
        if column is None:
            raise NotApplicable("this planning model does not keep the level of every location; "
                             "a label over all levels needs a free-navigation model")
        hit = compare(column, level)
        if result is None:
            result = hit
        else:
            result = result & hit if atom.quantifier == "all" else result | hit
    if result is None:  # no locations: 'all' is vacuously true, 'any' false
        return np.full(len(factors["node"]), atom.quantifier == "all")
    return result


def curve_obstacle(prop: m.AnyProperty) -> str | None:
    """Why the values of `prop` for shorter horizons are not those of one sweep at later
    starts (None: they are). They are where nothing depends on the absolute time."""
    if isinstance(prop, m.MultiProperty):
        return "a multi-objective query has a front, not one value"
    if prop.operator is PathOperator.CUMULATIVE:
        return "C<=T counts to a fixed time"
    if prop.bound is not None:
        return "its time bound counts from the start"
    if _uses_time(prop.target) or (prop.safe is not None and _uses_time(prop.safe)):
        return "its labels ask about the time"
    return None


def target_of(formula: m.Formula, factors, time_step: float, location_levels=None) -> Target:
    """The engine's target for `F formula`."""
    at_end, at_home = holds_at_end(formula), holds_at_end(formula, home=True)
    home = None if at_home == at_end else at_home
    if isinstance(formula, m.End):
        return Target(at_end=True)
    if _uses_time(formula):
        return Target(at_end, lambda tau: config_mask(formula, factors, tau * time_step,
                                                      location_levels), home)
    mask = config_mask(formula, factors, 0.0, location_levels)
    if not mask.any():
        return Target(at_end, None, home)
    return Target(at_end, lambda tau: mask, home)


def objectives_of(prop: m.MultiProperty, rewards: dict[str, np.ndarray],
                  query: Callable[[m.Property], Query]) -> list[Objective]:
    """The objectives of a `multi` property for `engine.multi`: a reward (to the end, or by
    step T for `C<=T`), the probability of an end state (a target false at every
    configuration, unbounded: linear in the run), or another probability, whose engine
    query `query` gives (the weighted sweep tracks it by a flag). A threshold orients its
    objective: `>=` is to be large, `<=` small."""
    from uvcheck.engine.multi import Objective
    from uvcheck.engine.weighted import is_reach
    result = []
    for objective in prop.objectives:
        if objective.threshold is not None:
            large = objective.threshold.op in (Comparison.GE, Comparison.GT)
        else:
            large = objective.direction is Direction.MAX
        sense = 1.0 if large else -1.0
        if objective.kind is QueryKind.REWARD:
            assert objective.reward is not None
            upper = (objective.bound.upper if objective.operator is PathOperator.CUMULATIVE
                     and objective.bound is not None else None)
            result.append(Objective(rewards[objective.reward], 0.0, 0.0, sense, upper))
            continue
        asked = query(objective)
        if is_reach(asked):
            result.append(Objective(None, 0.0, 0.0, sense, reach=asked))
        else:
            result.append(Objective(None, float(asked.target.at_end),
                                    float(asked.target.home), sense))
    return result


def query_of(prop: m.Property, factors, time_step: float, location_levels,
             rewards: dict[str, np.ndarray], home_choices=None) -> Query:
    """The engine query of `prop`; `home_choices()` gives the choices that end the mission
    at home (asked only when the property mentions "home").

    G phi is the complement of F !phi (`Query.complement`); C<=T the reward earned by the
    end of step T, which is that of the choices that finish by then."""
    globally = prop.operator is PathOperator.GLOBALLY
    target_formula = m.Not(prop.target) if globally else prop.target
    target = target_of(target_formula, factors, time_step, location_levels)
    safe = (None if prop.safe is None
            else target_of(prop.safe, factors, time_step, location_levels))
    bound = None if prop.bound is None else StepBound(prop.bound.lower, prop.bound.upper)
    reward = (rewards[prop.reward]
              if prop.kind is QueryKind.REWARD and prop.reward is not None else None)
    home = home_choices() if home_choices is not None and property_uses_home(prop) else None
    return Query(prop.kind, prop.direction, target, reward, bound, safe,
                 complement=globally, home_choices=home)
