"""Read the map of a ``.uvm`` file back through the compiler's parser, for plots and checks.

The file and its includes are parsed by ``uvcheck.compiler.parser``; nodes, start, tasks,
edge times, the declared difficulty orders and each task's difficulty distribution are
then read from the syntax tree, so a file that is only a map (``--domain map``: no model
header, no services) reads as well as a complete model. An included file that does not
exist (yet) is noted in ``missing_includes`` and left out; what it declares is unknown.
An edge whose travel time is a distribution weighs its expected time.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from uvcheck.compiler import ast
from uvcheck.compiler.checker import UNIT_SECONDS
from uvcheck.compiler.parser import parse_file, parse_text, read_source
from uvcheck.errors import Location, MapError, ModelError
from uvcheck.reading import MODEL_LIMIT, read_text

from .model import TopoMap

_KNOWN_ORDERS = (("low", "medium", "high"), ("clean", "dirty", "filthy"))


@dataclass
class ModelMap:
    """The map of a model, its difficulty orders and the task distributions it names."""

    map: TopoMap
    levels: list[tuple[str, ...]] = field(default_factory=list)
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


def read_model_map(path: str | Path) -> ModelMap:
    """The map of a ``.uvm`` file and what its includes declare about the tasks.

    >>> read = read_model_map("models/cleaning_small.uvm")
    >>> read.map.start, len(read.map.tasks), read.task_difficulty["room_1"]
    ('base', 4, {'clean': 0.333334, 'dirty': 0.333333, 'filthy': 0.333333})
    """
    path = Path(path)
    # the reader's message for a file that cannot be read (not the parser's, which says
    # it is no model), before the parse
    read_text(path, expected="a .uvm file", limit=MODEL_LIMIT)
    declarations, missing = _declarations(path)
    reader = _TreeReader(declarations)
    maps = [d for d in declarations if isinstance(d, ast.MapDecl)]
    if not maps:
        raise MapError("no map { ... } block found", Location(str(path)))
    read = ModelMap(TopoMap(path.stem), reader.levels, missing_includes=missing)
    for item in (item for block in maps for item in block.items):
        reader.add(item, read)
    return read


def _declarations(path: Path) -> tuple[list, list[str]]:
    """The declarations of ``path`` and of the includes that exist (theirs first), and the
    names of the includes that do not."""
    try:
        return list(parse_file(path).declarations), []
    except ModelError as error:
        if not error.message.startswith("cannot include"):
            raise
    text = read_source(path, str(path))
    included: list = []
    missing: list[str] = []
    while True:  # the parser points at each include in turn; read it, then blank it out
        try:
            own = parse_text(text, str(path)).declarations
            return included + list(own), missing
        except ModelError as error:
            if error.message != "include needs a file on disk":
                raise
            assert isinstance(error.pos, ast.Pos)  # the parser points at the include
            text, name = _cut_statement(text, error.pos)
        if (path.parent / name).is_file():
            decls, inner_missing = _declarations(path.parent / name)
            included += decls
            missing += inner_missing
        else:
            missing.append(name)


def _cut_statement(text: str, pos: ast.Pos) -> tuple[str, str]:
    """``text`` with the statement at ``pos`` (up to its ``;``) blanked, and the quoted name
    in it; line and column numbers of the rest stay as they were."""
    lines = text.split("\n")
    start = sum(len(line) + 1 for line in lines[:pos.line - 1]) + pos.column - 1
    end = text.index(";", start) + 1
    statement = text[start:end]
    name = statement.split('"')[1]
    blank = "".join(c if c == "\n" else " " for c in statement)
    return text[:start] + blank + text[end:], name


class _TreeReader:
    """Constants, difficulty orders and named distributions of a program, and its map items."""

    def __init__(self, declarations):
        self.constants: dict[str, float] = {}
        self.dists: dict[str, ast.Dist] = {}
        self.levels: list[tuple[str, ...]] = []
        for decl in declarations:
            if isinstance(decl, ast.ConstDecl):
                self.constants[decl.name] = self.number(decl.value)
            elif isinstance(decl, ast.DistributionDecl):
                self.dists[decl.name] = decl.dist
            elif isinstance(decl, ast.DifficultyDecl):
                self.levels.append(tuple(name for name, _ in decl.levels))

    def number(self, expr) -> float:
        """A constant expression (numbers, constants declared before, + - * /)."""
        if isinstance(expr, ast.Number):
            return float(expr.value)
        if isinstance(expr, ast.ConstRef):
            return self.constants.get(expr.name, float("nan"))
        if isinstance(expr, ast.Neg):
            return -self.number(expr.operand)
        left, right = self.number(expr.left), self.number(expr.right)
        if expr.op == "/":
            return left / right if right else float("nan")
        return {"+": left + right, "-": left - right, "*": left * right}[expr.op]

    def resolve(self, dist, seen=()) -> ast.Dist | None:
        while isinstance(dist, ast.DistRef) and dist.name not in seen:
            dist, seen = self.dists.get(dist.name), (*seen, dist.name)
        return None if isinstance(dist, ast.DistRef) else dist

    def seconds(self, duration: ast.Duration) -> float:
        return self.number(duration.amount) * UNIT_SECONDS[duration.unit]

    def travel_seconds(self, dist) -> float:
        """A travel time in seconds; the expectation of a distribution."""
        dist = self.resolve(dist)
        if isinstance(dist, ast.PointDist):
            return self.seconds(dist.duration)
        if isinstance(dist, ast.Categorical):
            return sum(self.seconds(o.value) * self.number(o.probability)
                       for o in dist.outcomes if isinstance(o.value, ast.Duration))
        return float("nan")

    def difficulty(self, dist) -> dict[str, float] | None:
        dist = self.resolve(dist)
        if not isinstance(dist, ast.Categorical):
            return None
        return {o.value: self.number(o.probability) for o in dist.outcomes
                if isinstance(o.value, str)}

    def add(self, item, read: ModelMap) -> None:
        m = read.map
        if isinstance(item, ast.NodeDecl):
            x, y = (self.number(e) for e in item.at) if item.at else (float("nan"),) * 2
            m.add_node(item.name, x, y)
        elif isinstance(item, ast.StartDecl):
            m.start = item.node
        elif isinstance(item, ast.TaskDecl):
            m.tasks.append(item.node)
            dist = self.difficulty(item.difficulty)
            if dist:
                read.task_difficulty[item.node] = dist
        elif isinstance(item, ast.EdgeDecl):
            m.add_edge(item.source, item.target, self.travel_seconds(item.travel),
                       both_ways=not item.directed)
