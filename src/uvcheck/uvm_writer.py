"""Writing `.uvm` text (docs/language.md): the one place that spells numbers, durations,
distributions, declarations and the map block for the domain tools.

`uvcheck.uv`, `uvcheck.maps` and `uvcheck.cleaning` build their models from these pieces;
the compiler never writes models (its PRISM exporter has its own number format).

>>> print(document(comment(["made by hand"]), model_line("m", "5 s"), planner_line("I-ST-TSP")))
// made by hand
<BLANKLINE>
model "m" { time_step = 5 s; }
<BLANKLINE>
planner { model = I-ST-TSP; }
<BLANKLINE>
"""
from __future__ import annotations

import os
import re
from collections.abc import Iterable, Mapping, Sequence
from decimal import Decimal
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from uvcheck.errors import DomainInputError, UvcheckError

if TYPE_CHECKING:
    from uvcheck.files import OutputSet

__all__ = ["check_written", "comment", "count_distribution", "difficulty_decl", "distribution",
           "distribution_decl", "document", "duration", "duration_block", "edge_lines",
           "exact_decimals", "include_line", "literal", "map_block", "model_line", "number",
           "per_difficulty_lines", "planner_line", "rounded_probabilities", "service_block"]

PROB_DECIMALS = 6  # probabilities of float tables (archetypes, seeded draws)
_SHARE_PLACES = Decimal("1e-12")  # frequencies count/N (exact whenever N = 2^a 5^b)


# ---- numbers and durations -----------------------------------------------------------------
def number(value: float, decimals: int | None = None) -> str:
    """A number as the language reads it.

    Without ``decimals``: text that parses back to exactly the same float (whole numbers
    without a fraction). With ``decimals``: the shortest fixed-point text with at most that
    many decimals (``-0`` written as ``0``).

    >>> number(20.0), number(-6.0), number(0.8), number(1 / 3), number(1e-05)
    ('20', '-6', '0.8', '0.3333333333333333', '1e-05')
    >>> number(12.5, 3), number(3.0, 3), number(-0.0001, 3), number(10.0000000001, 3)
    ('12.5', '3', '0', '10')
    """
    value = float(value)
    if decimals is None:
        if value.is_integer() and abs(value) < 2 ** 53:
            return str(int(value))
        return repr(value)
    text = f"{value:.{decimals}f}"
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def duration(seconds: float, decimals: int | None = None, *, whole_minutes: bool = False) -> str:
    """A duration literal in seconds (``number`` with ``decimals``), or in minutes when
    ``whole_minutes`` and it is a whole number of them.

    >>> duration(20.0), duration(180, whole_minutes=True), duration(150, 3, whole_minutes=True)
    ('20 s', '3 min', '150 s')
    """
    if whole_minutes and seconds % 60 == 0:
        return f"{int(seconds) // 60} min"
    return f"{number(seconds, decimals)} s"


# ---- probabilities and distributions ---------------------------------------------------------
def exact_decimals(counts: Sequence[int]) -> list[str]:
    """Frequencies count/N as decimal strings that add up to exactly 1.

    Each share is rounded to 12 places (exact whenever N has only factors 2 and 5) and the
    last one takes the remainder, so a parser summing them is off by float rounding only.

    >>> exact_decimals([1, 1, 1])
    ['0.333333333333', '0.333333333333', '0.333333333334']
    >>> exact_decimals([193, 1764, 43])
    ['0.0965', '0.882', '0.0215']
    """
    counts = [int(c) for c in counts]  # numpy integers do not convert to Decimal
    total = sum(counts)
    if total <= 0 or any(c < 0 for c in counts):
        raise ValueError("counts must be >= 0 with a positive sum")
    shares = [(Decimal(c) / Decimal(total)).quantize(_SHARE_PLACES) for c in counts[:-1]]
    shares.append(Decimal(1) - sum(shares, Decimal(0)))
    # a 12-place decimal survives the trip through a float: 12 places are far above its noise
    return [number(float(s), 12) for s in shares]


def rounded_probabilities(probs, decimals: int = PROB_DECIMALS) -> np.ndarray:
    """Probabilities rounded to ``decimals`` whose decimal sum is exactly 1.

    The largest entry absorbs the rounding, so the written numbers sum to 1 (the
    language accepts 1e-9) and no outcome with positive mass is dropped to 0.

    >>> rounded_probabilities([1/3, 1/3, 1/3]).tolist()
    [0.333334, 0.333333, 0.333333]
    """
    p = np.asarray(probs, dtype=float)
    scale = 10 ** decimals
    units = np.maximum(np.rint(p / p.sum() * scale), (p > 0).astype(float))
    units[np.argmax(units)] += scale - units.sum()
    return units / scale


def literal(pairs: Iterable[tuple[str, str]]) -> str:
    """A categorical distribution literal from (outcome text, probability text) pairs.

    >>> literal([("20 s", "0.8"), ("30 s", "0.2")])
    '{20 s: 0.8, 30 s: 0.2}'
    """
    return "{" + ", ".join(f"{outcome}: {p}" for outcome, p in pairs) + "}"


def distribution(outcomes: Sequence[str], probs, decimals: int = PROB_DECIMALS) -> str:
    """``{a: 0.5, b: 0.5}`` from float probabilities (``rounded_probabilities``); outcomes
    without mass are left out.

    >>> distribution(["low", "medium", "high"], [0.5, 0.5, 0.0])
    '{low: 0.5, medium: 0.5}'
    """
    shares = rounded_probabilities(probs, decimals)
    return literal((o, number(p, decimals)) for o, p in zip(outcomes, shares) if p > 0)


def count_distribution(counts: Mapping[str, int]) -> str:
    """``{outcome: p, ...}`` from outcome text -> count (``exact_decimals``); zero counts left out.

    >>> count_distribution({"40 s": 3, "45 s": 1, "50 s": 0})
    '{40 s: 0.75, 45 s: 0.25}'
    """
    kept = {k: c for k, c in counts.items() if c > 0}
    return literal(zip(kept, exact_decimals(list(kept.values()))))


# ---- declarations --------------------------------------------------------------------------
def comment(lines: Sequence[str]) -> str:
    """Lines as ``//`` comments (an empty line becomes a bare ``//``). A line break or other
    control character inside a line (from a robot's name, a file name, the command line) is
    written as its escape: a comment never ends early, so no input text becomes model text.

    >>> comment(["made by hand", ""])
    '// made by hand\\n//'
    >>> print(comment(['robot "a\\nconst X = 1;"']))
    // robot "a\\nconst X = 1;"
    """
    return "\n".join(f"// {_LINE_BREAKING.sub(_escape, line)}".rstrip() for line in lines)


# Control characters but the tab, and Unicode's own line breaks.
_LINE_BREAKING = re.compile("[\x00-\x08\x0a-\x1f\x7f\x85\u2028\u2029]")


def _escape(match: re.Match) -> str:
    return match.group().encode("unicode_escape").decode("ascii")


def model_line(name: str, time_step: str, horizon: str | None = None) -> str:
    """The model header, from duration literals.

    >>> model_line("m", "5 s", "30 min")
    'model "m" { time_step = 5 s; horizon = 30 min; }'
    """
    settings = [f"time_step = {time_step};"] + ([f"horizon = {horizon};"] if horizon else [])
    return f'model "{name}" {{ {" ".join(settings)} }}'


def include_line(path: str) -> str:
    """``include "path";``"""
    return f'include "{path}";'


def difficulty_decl(name: str, levels: Sequence[str]) -> str:
    """The ``difficulty`` declaration, easiest level first.

    >>> difficulty_decl("localisation", ["low", "high"])
    'difficulty localisation { low, high }'
    """
    return f"difficulty {name} {{ {', '.join(levels)} }}"


def distribution_decl(name: str, dist: str) -> str:
    """``distribution name = {...};`` from a literal."""
    return f"distribution {name} = {dist};"


def per_difficulty_lines(rows: Sequence[tuple[str, str]]) -> list[str]:
    """``difficulty: distribution;`` rows of a duration block, the distributions aligned.

    >>> per_difficulty_lines([("low", "{60 s: 1}"), ("high", "70 s")])
    ['    low:  {60 s: 1};', '    high: 70 s;']
    """
    width = max(len(d) for d, _ in rows) + 1
    return [f"    {d + ':':<{width}} {dist};" for d, dist in rows]


def duration_block(head: str, rows: Sequence[tuple[str, str]]) -> str:
    """``duration HEAD { d: dist; ... }`` inside a service (HEAD: ``0 -> 1`` or
    ``loglinear (...)``)."""
    return f"  duration {head} {{\n" + "\n".join(per_difficulty_lines(rows)) + "\n  }"


def service_block(name: str, body: Sequence[str]) -> str:
    """``service name { ... }`` around its (indented) level lines and duration blocks."""
    return "\n".join([f"service {name} {{", *body, "}"])


def planner_line(variant: str) -> str:
    """``planner { model = I-ST-TSP; }``"""
    return f"planner {{ model = {variant}; }}"


# ---- the map ---------------------------------------------------------------------------------
def edge_lines(edges: Iterable[tuple[str, str, str]]) -> list[str]:
    """``edge`` lines from (source, target, travel text): a pair of opposite directed edges
    with the same text becomes one ``--`` edge, written where the first of them was.

    >>> edge_lines([("a", "b", "20 s"), ("b", "a", "20 s"), ("a", "b", "25 s")])
    ['edge a -- b : 20 s;', 'edge a -> b : 25 s;']
    """
    edges = list(edges)
    used = [False] * len(edges)
    lines = []
    for i, (a, b, travel) in enumerate(edges):
        if used[i]:
            continue
        arrow = "->"
        back = next((j for j in range(i + 1, len(edges)) if not used[j] and a != b
                     and edges[j] == (b, a, travel)), None)
        if back is not None:
            used[back] = True
            arrow = "--"
        lines.append(f"edge {a} {arrow} {b} : {travel};")
    return lines


def map_block(nodes: Iterable[tuple[str, tuple[float, float] | None]], start: str | None,
              tasks: Iterable[tuple[str, str, str]], edges: Iterable[tuple[str, str, str]], *,
              decimals: int | None = None, spaced: bool = False) -> str:
    """The ``map { ... }`` block: nodes (name, (x, y) or None; coordinates by ``number`` with
    ``decimals``), the start, tasks (node, service, difficulty reference) and edges (see
    ``edge_lines``); ``spaced`` puts a blank line before the tasks and before the edges.

    >>> print(map_block([("base", (0, 0)), ("s1", (3, 4))], "base",
    ...                 [("s1", "uv", "difficulty_s1")], [("base", "s1", "10 s")]))
    map {
      node base at (0, 0);
      node s1 at (3, 4);
      start base;
      task s1 uv difficulty difficulty_s1;
      edge base -> s1 : 10 s;
    }
    """
    lines = [f"  node {name} at ({number(xy[0], decimals)}, {number(xy[1], decimals)});"
             if xy is not None else f"  node {name};" for name, xy in nodes]
    if start is not None:
        lines.append(f"  start {start};")
    gap = [""] if spaced else []
    lines += gap + [f"  task {node} {service} difficulty {ref};" for node, service, ref in tasks]
    lines += gap + [f"  {line}" for line in edge_lines(edges)]
    return "map {\n" + "\n".join(lines) + "\n}"


def document(*blocks: str) -> str:
    """A file from its blocks: one blank line between them, empty blocks left out."""
    return "\n\n".join(block for block in blocks if block) + "\n"


# ---- the written model, through the compiler ---------------------------------------------
def check_written(staged: OutputSet, out: str | Path, *, whole_model: bool = True) -> None:
    """Read the model staged for `out` (its includes as staged beside it, or as on disk)
    through the compiler, as `uvcheck` would: a generator never publishes a model the
    checker refuses. A `whole_model` is parsed and checked; a map alone (included by a
    model of its own) is parsed. The refusal is a DomainInputError naming what the checker
    found, and nothing is written.
    """
    from uvcheck.compiler.checker import check_program
    from uvcheck.compiler.parser import parse_file
    replacing = staged.replacements()
    staged_file = replacing[os.path.realpath(out)]
    try:
        program = parse_file(staged_file, str(out), replacing)
        if whole_model:
            check_program(program, str(out))
    except UvcheckError as err:
        raise DomainInputError(f"{out}: not written: uvcheck would refuse the model made from "
                               f"these inputs ({err})") from None
