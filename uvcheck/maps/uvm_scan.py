"""Read the map of a ``.uvm`` file (and its includes) back, for plotting.

This is a tolerant scanner of the simple statement forms the writers emit (``node ... at``,
``start``, ``task``, ``edge``, ``difficulty``, ``distribution``), not a parser: the compiler
is the authority on what a model means. Edge durations that are not a plain number and a
unit (for example a distribution) come back as NaN.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from .errors import MapError
from .model import TopoMap

_UNITS = {"ms": 0.001, "s": 1.0, "min": 60.0, "h": 3600.0}
_KNOWN_ORDERS = (("low", "medium", "high"), ("clean", "dirty", "filthy"))
_NUM = r"-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?"


@dataclass
class ScannedModel:
    """The map of a model, its difficulty orders, named distributions and task distributions."""

    map: TopoMap
    levels: list[tuple[str, ...]] = field(default_factory=list)
    distributions: dict[str, dict[str, float]] = field(default_factory=dict)
    task_difficulty: dict[str, dict[str, float]] = field(default_factory=dict)
    missing_includes: list[str] = field(default_factory=list)

    def mean_difficulty(self) -> dict[str, float]:
        """Mean difficulty index per task whose distribution and level order are known."""
        out = {}
        for task, dist in self.task_difficulty.items():
            order = self.order_of(dist)
            if order is not None:
                out[task] = sum(order.index(k) * p for k, p in dist.items())
        return out

    def order_of(self, dist: dict[str, float]) -> tuple[str, ...] | None:
        """The declared (or, failing that, a well-known) level order containing ``dist``."""
        for order in (*self.levels, *_KNOWN_ORDERS):
            if set(dist) <= set(order):
                return tuple(order)
        return None


def scan_uvm(path: str | Path) -> ScannedModel:
    """Scan a ``.uvm`` file and, recursively, the files it includes.

    >>> s = scan_uvm("models/cleaning_small.uvm")
    >>> s.map.start, len(s.map.tasks)
    ('base', 4)
    """
    path = Path(path)
    try:
        text = _strip_comments(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as e:
        raise MapError(f"cannot read: {e}", str(path)) from None
    scanned = ScannedModel(TopoMap(path.stem))
    _scan_includes(text, path, scanned)
    _scan_declarations(text, scanned)
    block = _map_block(text)
    if block is None:
        raise MapError("no map { ... } block found", str(path))
    for statement in block.split(";"):
        _scan_map_statement(" ".join(statement.split()), scanned)
    return scanned


def _strip_comments(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def _scan_includes(text: str, path: Path, scanned: ScannedModel) -> None:
    for name in re.findall(r'\binclude\s+"([^"]+)"\s*;', text):
        target = path.parent / name
        if not target.exists():
            scanned.missing_includes.append(name)
            continue
        inner = scan_uvm_declarations(target)
        scanned.levels += inner.levels
        scanned.distributions.update(inner.distributions)
        scanned.missing_includes += inner.missing_includes


def scan_uvm_declarations(path: Path) -> ScannedModel:
    """Difficulty orders and named distributions of a library file (no map needed)."""
    scanned = ScannedModel(TopoMap(path.stem))
    text = _strip_comments(path.read_text(encoding="utf-8"))
    _scan_includes(text, path, scanned)
    _scan_declarations(text, scanned)
    return scanned


def _scan_declarations(text: str, scanned: ScannedModel) -> None:
    for body in re.findall(r"\bdifficulty\s+\w+\s*\{([^}]*)\}", text):
        scanned.levels.append(tuple(w.strip() for w in body.split(",") if w.strip()))
    for name, body in re.findall(r"\bdistribution\s+(\w+)\s*=\s*\{([^}]*)\}", text):
        scanned.distributions[name] = _parse_distribution(body)


def _parse_distribution(body: str) -> dict[str, float]:
    return {k: float(v) for k, v in re.findall(rf"(\w+)\s*:\s*({_NUM})", body)}


def _map_block(text: str) -> str | None:
    start = re.search(r"\bmap\s*\{", text)
    if start is None:
        return None
    depth, i = 1, start.end()
    while i < len(text) and depth:
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        i += 1
    return text[start.end():i - 1]


def _scan_map_statement(s: str, scanned: ScannedModel) -> None:
    m = scanned.map
    if hit := re.fullmatch(rf"node (\w+)(?: at \(\s*({_NUM})\s*,\s*({_NUM})\s*\))?", s):
        name, x, y = hit.groups()
        m.add_node(name, float(x or "nan"), float(y or "nan"))
    elif hit := re.fullmatch(r"start (\w+)", s):
        m.start = hit.group(1)
    elif hit := re.fullmatch(r"task (\w+) \w+ difficulty (\w+|\{.*\})", s):
        node, ref = hit.groups()
        m.tasks.append(node)
        dist = _parse_distribution(ref) if ref.startswith("{") else scanned.distributions.get(ref)
        if dist:
            scanned.task_difficulty[node] = dist
    elif hit := re.fullmatch(r"edge (\w+) (--|->) (\w+) : (.*)", s):
        a, arrow, b, duration = hit.groups()
        m.add_edge(a, b, _seconds(duration), both_ways=arrow == "--")


def _seconds(duration: str) -> float:
    hit = re.fullmatch(rf"({_NUM}) ?(ms|s|min|h)", duration.strip())
    return float(hit.group(1)) * _UNITS[hit.group(2)] if hit else float("nan")
