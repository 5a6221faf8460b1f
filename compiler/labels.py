"""State formulas → engine targets: boolean masks over configurations, per time step."""
from __future__ import annotations

import numpy as np

from uvcheck.engine.query import Target

from . import model as m
from .errors import ModelError


def holds_at_end(formula: m.Formula) -> bool:
    """Truth in the end state, where the robot is nowhere: every atom but "end" is false."""
    if isinstance(formula, m.End):
        return True
    if isinstance(formula, m.Const):
        return formula.value
    if isinstance(formula, m.Not):
        return not holds_at_end(formula.operand)
    if isinstance(formula, m.And):
        return holds_at_end(formula.left) and holds_at_end(formula.right)
    if isinstance(formula, m.Or):
        return holds_at_end(formula.left) or holds_at_end(formula.right)
    return False


def _uses_time(formula: m.Formula) -> bool:
    if isinstance(formula, m.TimeAtom):
        return True
    if isinstance(formula, m.Not):
        return _uses_time(formula.operand)
    if isinstance(formula, (m.And, m.Or)):
        return _uses_time(formula.left) or _uses_time(formula.right)
    return False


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
    if isinstance(formula, m.End):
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
            raise ModelError("this planning model does not keep the level of every location; "
                             "a label over all levels needs a free-navigation model")
        hit = compare(column, level)
        if result is None:
            result = hit
        else:
            result = result & hit if atom.quantifier == "all" else result | hit
    if result is None:  # no locations: 'all' is vacuously true, 'any' false
        return np.full(len(factors["node"]), atom.quantifier == "all")
    return result


def target_of(formula: m.Formula, factors, time_step: float, location_levels=None) -> Target:
    """The engine's target for `F formula`."""
    at_end = holds_at_end(formula)
    if isinstance(formula, m.End):
        return Target(at_end=True)
    if _uses_time(formula):
        return Target(at_end, lambda tau: config_mask(formula, factors, tau * time_step,
                                                      location_levels))
    mask = config_mask(formula, factors, 0.0, location_levels)
    if not mask.any():
        return Target(at_end)
    return Target(at_end, lambda tau: mask)
