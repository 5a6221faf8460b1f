"""The words the property language and the solvers share: what a query asks (`QueryKind`),
which optimum (`Direction`), how a state formula compares (`Comparison`) and the path
operator of a property (`PathOperator`).

Like `uvcheck.errors`, this module imports nothing of uvcheck, so every layer may use it:
the parser and the AST spell the language with it, the checker and the labels check and
translate it, the engine's `Query` is asked in it. The enums are `str` enums whose values
are the text of the language, so they print, compare and hash as that text:

>>> QueryKind("R") is QueryKind.REWARD, f"{Direction.MAX}", Comparison("<=").holds(2, 3)
(True, 'max', True)
>>> PathOperator("U") is PathOperator.UNTIL, PathOperator.MULTI == "multi"
(True, True)
"""
from __future__ import annotations

import operator
from enum import StrEnum

__all__ = ["Comparison", "Direction", "PathOperator", "QueryKind", "and_list", "count_word"]


class QueryKind(StrEnum):
    """`R{...}` (expected reward until the target) or `P` (probability of reaching it)."""

    REWARD = "R"
    PROBABILITY = "P"


class Direction(StrEnum):
    """The optimum asked for over the policies."""

    MAX = "max"
    MIN = "min"

    def opposite(self) -> Direction:
        return Direction.MIN if self is Direction.MAX else Direction.MAX


class Comparison(StrEnum):
    """A comparison of a state formula (`level shelf >= 2`, `time < 5 min`); the same text
    in the language and in PRISM's."""

    EQ = "="
    NE = "!="
    LT = "<"
    LE = "<="
    GT = ">"
    GE = ">="

    def holds(self, left, right):
        """`left OP right`, elementwise for arrays."""
        return _COMPARE[self](left, right)


_COMPARE = {Comparison.EQ: operator.eq, Comparison.NE: operator.ne, Comparison.LT: operator.lt,
            Comparison.LE: operator.le, Comparison.GT: operator.gt, Comparison.GE: operator.ge}


class PathOperator(StrEnum):
    """The path formula of a property: `F target` (eventually, perhaps time-bounded),
    `safe U target` (until), `G target` (globally), `C<=T` (the reward earned by time T);
    and `multi(...)`, several objectives at once (a `MultiProperty`, not one path)."""

    EVENTUALLY = "F"
    UNTIL = "U"
    GLOBALLY = "G"
    CUMULATIVE = "C"
    MULTI = "multi"


def count_word(n: int) -> str:
    """`two` for 2, up to ten; the digits beyond."""
    words = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine",
             "ten")
    return words[n] if n < len(words) else str(n)


def and_list(items) -> str:
    """`a and b`, `a, b and c`."""
    items = list(items)
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]
