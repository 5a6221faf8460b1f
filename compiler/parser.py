"""Text → positioned AST: the Lark parser, its error messages, and `include`."""
from __future__ import annotations

import functools
import gc
import re
import threading
from collections.abc import Mapping
from pathlib import Path

from lark import Lark, Token, Transformer, Tree, UnexpectedCharacters, UnexpectedInput, v_args
from lark.exceptions import UnexpectedEOF, UnexpectedToken, VisitError

from uvcheck.errors import BudgetError, FileAccessError, Location, ModelError
from uvcheck.reading import MB, MODEL_LIMIT, decode, read_bytes, same_file_key, unix_lines
from uvcheck.vocabulary import Comparison, Direction, PathOperator, QueryKind

from . import ast
from .lark_cache import cached_lark

__all__ = ["MAX_NESTING", "parse_file", "parse_property", "parse_text", "read_source"]

# What the user should read for a terminal the parser expected.
_READABLE = {
    "NAME": "a name",
    "STRING": 'a string "..."',
    "NUMBER": "a number",
    "INT": "a whole number",
    "UNIT": "a unit (s, min, h)",
    "VARIANT": "a model variant such as I-AD-FN",
    "SETTING": "time_step or horizon",
    "EDGE_KIND": "'--' or '->'",
    "CMP": "a comparison (= != < <= > >=)",
    "QUANT": "'all' or 'any'",
    "PROP_OP": "'R' or 'P'",
    "MINMAX": "'max' or 'min'",
    "$END": "end of file",
    "$END_OF_PROPERTY": "the end of the property",
}
_MAX_INCLUDE_DEPTH = 32
# Operators nested inside each other in one expression (parentheses do not count: the grammar
# inlines them). Every pass after the parser recurses over expressions; Python's stack holds
# about 1000 frames, the transformer needs two or three per level.
MAX_NESTING = 200


def _grammar() -> str:
    """The text of grammar/uvm.lark, the package data of `uvcheck.grammar`."""
    from importlib import resources  # about 7 ms (it brings zipfile): only to build a parser
    return resources.files("uvcheck.grammar").joinpath("uvm.lark").read_text(encoding="utf-8")


@functools.cache
def _lark() -> Lark:
    # The built LALR tables are kept in the user's cache folder (`lark_cache`).
    return cached_lark(_grammar(), _WHOLE_WORDS, parser="lalr", propagate_positions=True,
                       start=["start", "prop"], maybe_placeholders=False)


def _describe_terminal(name: str) -> str:
    if name in _READABLE:
        return _READABLE[name]
    try:
        return repr(_lark().get_terminal(name).pattern.value)
    except KeyError:
        return name.lower()


def _expected(names) -> str:
    described = sorted({_describe_terminal(n) for n in names})
    if len(described) > 8:
        described = described[:8] + ["..."]
    return ", ".join(described)


def _syntax_error(err: UnexpectedInput, file: str, start: str = "start",
                  text: str = "") -> ModelError:
    pos = ast.Pos(file, err.line if err.line > 0 else 1, err.column if err.column > 0 else 1)
    if isinstance(err, UnexpectedCharacters):
        char = err.char if err.char.isprintable() else f"\\x{ord(err.char):02x}"
        return ModelError(f"unexpected character '{char}'", pos)
    if isinstance(err, UnexpectedEOF) or (isinstance(err, UnexpectedToken)
                                          and err.token.type == "$END"):
        expected = getattr(err, "expected", None) or getattr(err, "accepts", None) or []
        return ModelError(f"unexpected end of file, expected {_expected(expected)}", pos)
    assert isinstance(err, UnexpectedToken)
    # Nothing expected: the parser has a whole property and only its end may follow (lark
    # does not list the end of input there).
    expected = err.accepts or err.expected or {"$END" if start == "start" else
                                               "$END_OF_PROPERTY"}
    label = _unquoted_label(err.token, expected, text)
    if label is not None:
        start_column = pos.column - (err.token.start_pos - label[1])
        return ModelError(f"unexpected {label[0]!r}: a label is written in quotes, "
                          f'"{label[0]}"', ast.Pos(file, pos.line, start_column))
    return ModelError(f"unexpected {err.token.value!r}, expected {_expected(expected)}", pos)


_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def _unquoted_label(token: Token, expected, text: str) -> tuple[str, int] | None:
    """(name, its offset) where a property names a label without its quotes: a bare name
    where a label may stand (a string is expected). None otherwise."""
    if not text or token.start_pos is None or token.type != "NAME" \
            or "STRING" not in expected:
        return None
    return str(token), token.start_pos


class _WholeWords:
    """Lark's post-lexer: a word is read whole, as in PRISM. Where no name may stand, the
    contextual lexer matches a keyword at the start of a longer word (`nodebase`, `at_base`,
    `levelshelf`) and then the rest as a second word, so a missing space or a label without
    its quotes would be read as something else. A keyword with a word character right
    after it is passed on as one name, the whole word, which the parser then refuses where
    it stands (and the pieces the lexer made of the rest are dropped). Glued on purpose:
    an operator and its direction (`Pmax`, `Rmin`).

    The post-lexer sees tokens one at a time (the contextual lexer needs each consumed
    before it reads the next), so it reads what follows a keyword in the text itself,
    set per parse (per thread) in `_PARSED.text`."""

    always_accept = ()

    def process(self, stream):
        inside_word_until = -1
        for token in stream:
            if token.start_pos < inside_word_until:
                continue
            if self._glued(token):
                word = _WORD.match(_PARSED.text, token.start_pos).group()
                inside_word_until = token.start_pos + len(word)
                yield Token("NAME", word, token.start_pos, token.line, token.column,
                            token.line, token.column + len(word), inside_word_until)
                continue
            yield token

    @staticmethod
    def _glued(token: Token) -> bool:
        text, end = _PARSED.text, token.end_pos
        if end is None or token.type == "NAME" or _WORD.fullmatch(token) is None \
                or not _word_char_at(text, end):
            return False
        return not (token.type == "PROP_OP" and text[end:end + 3] in ("max", "min")
                    and not _word_char_at(text, end + 3))


def _word_char_at(text: str, offset: int) -> bool:
    return offset < len(text) and (text[offset].isascii() and text[offset].isalnum()
                                   or text[offset] == "_")


_WHOLE_WORDS = _WholeWords()
_PARSED = threading.local()  # the text being parsed, for `_WholeWords`


def _pos_of(file: str, meta) -> ast.Pos:
    return ast.Pos(file, getattr(meta, "line", 1), getattr(meta, "column", 1))


def _unquote(token) -> str:
    return str(token)[1:-1]


# The `_ToAst` callbacks that many rules share, each made for one rule's node.
def _binop(op: str, node=ast.BinOp):
    """A binary operator (`add`, `and_`, ...): node(op, left, right) where it was written."""
    def build(self, meta, children):
        left, right = children
        return node(op, left, right, self._p(meta))
    return build


def _token(node, value=str):
    """A rule of one token (`3`, `N`, `"home"`): node(value(token)) at the token."""
    def build(self, meta, children):
        (token,) = children
        return node(value(token), self._tok(token))
    return build


def _named(node, name=str):
    """A rule that names one thing (`const N = 3;`, `label "home" = ...;`): node(name,
    what it names) at the name."""
    def build(self, meta, children):
        token, value = children
        return node(name(token), value, self._tok(token))
    return build


def _path(operator: PathOperator):
    """`F` or `G` (`operator`), perhaps time-bounded, of a target: the path formula."""
    def build(self, meta, children):
        *bound, target = children
        return (operator, self._p(meta), None, bound[0] if bound else None, target)
    return build


@v_args(meta=True)  # every callback takes (meta, children): the AST keeps positions
class _ToAst(Transformer):
    """Parse tree → AST dataclasses; every node keeps its source position."""

    def __init__(self, file: str, text: str):
        super().__init__()
        self.file = file
        self.text = text

    def _p(self, meta) -> ast.Pos:
        return _pos_of(self.file, meta)

    def _tok(self, token: Token) -> ast.Pos:
        # Tokens of a parse tree come from the lexer, which always sets their position.
        assert token.line is not None and token.column is not None
        return ast.Pos(self.file, token.line, token.column)

    # ---- expressions
    number, const_ref = _token(ast.Number, float), _token(ast.ConstRef)
    add, sub, mul, div = _binop("+"), _binop("-"), _binop("*"), _binop("/")

    def neg(self, meta, children):
        return ast.Neg(children[0], self._p(meta))

    def duration(self, meta, children):
        amount, unit = children
        return ast.Duration(amount, str(unit), self._p(meta))

    # ---- distributions
    def duration_outcome(self, meta, children):
        value, prob = children
        return ast.Outcome(value, prob, self._p(meta))

    def name_outcome(self, meta, children):
        name, prob = children
        return ast.Outcome(str(name), prob, self._p(meta))

    def categorical(self, meta, children):
        return ast.Categorical(tuple(children), self._p(meta))

    def point_dist(self, meta, children):
        return ast.PointDist(children[0], self._p(meta))

    dist_ref = _token(ast.DistRef)

    # ---- declarations
    def model_setting(self, meta, children):
        key, value = children
        return (str(key), value, self._tok(key))

    def model_decl(self, meta, children):
        name, *settings = children
        return ast.ModelDecl(_unquote(name), tuple(settings), self._p(meta))

    def include_decl(self, meta, children):
        return ("include", _unquote(children[0]), self._p(meta))

    const_decl = _named(ast.ConstDecl)

    def difficulty_decl(self, meta, children):
        name, *levels = children
        return ast.DifficultyDecl(str(name), tuple((str(t), self._tok(t)) for t in levels),
                                  self._p(meta))

    per_difficulty, level_decl = _named(ast.PerDifficulty), _named(ast.LevelDecl)

    def loglinear_decl(self, meta, children):
        multipliers = tuple(c for c in children if not isinstance(c, ast.PerDifficulty))
        per = tuple(c for c in children if isinstance(c, ast.PerDifficulty))
        return ast.LogLinearDurations(multipliers, per, self._p(meta))

    def transition_decl(self, meta, children):
        low, high, *per = children
        return ast.TransitionDurations(int(low), int(high), tuple(per), self._p(meta))

    def service_decl(self, meta, children):
        name, *items = children
        levels = tuple(i for i in items if isinstance(i, ast.LevelDecl))
        durations = tuple(i for i in items if not isinstance(i, ast.LevelDecl))
        return ast.ServiceDecl(str(name), levels, durations, self._tok(name))

    distribution_decl = _named(ast.DistributionDecl)

    def node_decl(self, meta, children):
        name, *coords = children
        return ast.NodeDecl(str(name), tuple(coords) if coords else None, self._tok(name))

    start_decl = _token(ast.StartDecl)

    def task_decl(self, meta, children):
        node, service, dist = children
        return ast.TaskDecl(str(node), str(service), dist, self._tok(node))

    def edge_decl(self, meta, children):
        source, kind, target, travel = children
        return ast.EdgeDecl(str(source), str(target), str(kind) == "->", travel,
                            self._tok(source))

    def map_decl(self, meta, children):
        return ast.MapDecl(tuple(children), self._p(meta))

    planner_decl = _token(ast.PlannerDecl)

    def reward_item(self, meta, children):
        service, level, value = children
        return ast.RewardItem(str(service), str(level), value, self._tok(service))

    def rewards_decl(self, meta, children):
        name, *items = children
        return ast.RewardsDecl(_unquote(name), tuple(items), self._tok(name))

    label_decl = _named(ast.LabelDecl, _unquote)
    property_decl = _named(ast.PropertyDecl, _unquote)

    def prop(self, meta, children):
        (objective,) = children
        return objective

    def multi(self, meta, children):
        return ast.MultiAst(tuple(children), self.text[meta.start_pos:meta.end_pos],
                            self._p(meta))

    def objective(self, meta, children):
        kind, *rest = children
        reward = _unquote(rest.pop(0)) if isinstance(rest[0], Token) else None
        bound, (operator, operator_pos, safe, time_bound, target) = rest
        text = self.text[meta.start_pos:meta.end_pos]
        direction = bound if isinstance(bound, Direction) else None
        threshold = bound if isinstance(bound, ast.Threshold) else None
        return ast.PropertyAst(QueryKind(kind), reward, direction, target, text, self._p(meta),
                               operator, safe, time_bound, threshold, operator_pos)

    def optimum(self, meta, children):
        return Direction(children[0])

    def threshold(self, meta, children):
        op, value = children
        return ast.Threshold(Comparison(op), float(value), self._tok(op))

    # a path formula: (operator, its position, safe, time bound, target)
    eventually = _path(PathOperator.EVENTUALLY)
    globally = _path(PathOperator.GLOBALLY)

    def until(self, meta, children):
        safe, *bound, target = children
        return (PathOperator.UNTIL, self._p(meta), safe, bound[0] if bound else None, target)

    def cumulative(self, meta, children):
        return (PathOperator.CUMULATIVE, self._p(meta), None, children[0], None)

    def upper_bound(self, meta, children):
        op, upper = children
        return ast.TimeBound(None, upper, self._tok(op), str(op))

    def interval_bound(self, meta, children):
        lower, upper = children
        return ast.TimeBound(lower, upper, self._p(meta))

    step_count = _token(ast.Steps, int)

    def whole_duration(self, meta, children):
        amount, unit = children
        return ast.Duration(ast.Number(float(amount), self._tok(amount)), str(unit),
                            self._tok(amount))

    def nested_objective(self, meta, children):
        return ast.NestedObjective(self._p(meta))

    # ---- boolean expressions
    def true_(self, meta, children):
        return ast.BoolConst(True, self._p(meta))

    def false_(self, meta, children):
        return ast.BoolConst(False, self._p(meta))

    label_ref, at_node = _token(ast.LabelRef, _unquote), _token(ast.AtNode)

    def level_number(self, meta, children):
        return int(children[0])

    def level_name(self, meta, children):
        return str(children[0])

    def level_cmp(self, meta, children):
        node, op, level = children
        return ast.LevelCmp(str(node), None, Comparison(op), level, self._p(meta))

    def levels_cmp(self, meta, children):
        quantifier, op, level = children
        return ast.LevelCmp(None, str(quantifier), Comparison(op), level, self._p(meta))

    def difficulty_cmp(self, meta, children):
        op, name = children
        return ast.DifficultyCmp(Comparison(op), str(name), self._p(meta))

    def time_cmp(self, meta, children):
        op, duration = children
        return ast.TimeCmp(Comparison(op), duration, self._p(meta))

    def not_(self, meta, children):
        return ast.Not(children[0], self._p(meta))

    and_, or_ = _binop("&", ast.BoolOp), _binop("|", ast.BoolOp)


def _check_nesting(tree: Tree, file: str) -> None:
    """Refuse expressions nested deeper than MAX_NESTING, before any recursive pass."""
    stack = [(tree, 0)]
    while stack:
        node, depth = stack.pop()
        if depth > MAX_NESTING:
            raise ModelError(f"nested too deeply: more than {MAX_NESTING} operators inside "
                             "each other", _pos_of(file, node.meta))
        stack.extend((child, depth + 1) for child in node.children if isinstance(child, Tree))


def _parse_text(text: str, file: str, start: str = "start"):
    text = unix_lines(text)
    enabled = gc.isenabled()
    # A parse makes millions of small objects (tokens, trees, AST nodes) and no cycles:
    # Python's cycle collector would scan them again and again for nothing (a third of the
    # time of a large model).
    gc.disable()
    try:
        return _parse_unix_text(text, file, start)
    finally:
        if enabled:
            gc.enable()


def _parse_unix_text(text: str, file: str, start: str):
    _PARSED.text = text
    try:
        tree = _lark().parse(text, start=start)
    except UnexpectedInput as err:
        raise _syntax_error(err, file, start, text) from None
    _check_nesting(tree, file)
    try:
        return _ToAst(file, text).transform(tree)
    except VisitError as err:  # a whole number beyond Python's int() limit of 4300 digits
        meta = getattr(err.obj, "meta", None)
        message = ("whole number too long" if isinstance(err.orig_exc, ValueError)
                   else str(err.orig_exc))
        raise ModelError(message, _pos_of(file, meta) if meta is not None
                         else ast.Pos(file, 1, 1)) from None


def read_source(path: Path, shown_as: str) -> str:
    """The text of a model file, with \\n line endings; FileAccessError if it cannot be read
    (see `reading`), ModelError if it is not UTF-8 text. Both name the file (`shown_as`)."""
    data = read_bytes(path, shown_as, expected="a .uvm file", limit=MODEL_LIMIT)
    if b"\x00" in data:
        raise ModelError("is a binary file, expected .uvm text", Location(shown_as))
    try:
        return decode(data, shown_as)
    except FileAccessError as err:  # not UTF-8: a model's text, wrongly encoded
        raise ModelError(err.message, err.pos) from None


def parse_text(text: str, file: str = "<string>") -> ast.Program:
    """Parse model text that has no includes.

    >>> parse_text('const N = 3;').declarations[0].name
    'N'
    """
    tree = _parse_text(text, file)
    decls = tuple(c for c in tree.children)
    for decl in decls:
        if isinstance(decl, tuple):
            raise ModelError("include needs a file on disk", decl[2])
    return ast.Program(decls)


def parse_file(path: str | Path, shown_as: str | None = None,
               replacing: Mapping[str, Path] | None = None,
               max_memory: int | None = None) -> ast.Program:
    """Parse a `.uvm` file and the files it includes, in order.

    Positions name each file as it was given (includes relative to their includer; the
    file itself as `shown_as`, default `path`). A file included several times is read and
    parsed once; its declarations come each time. `replacing` maps the real path of a file
    to the file read in its place: a generator checks the model it has staged beside its
    target, whose includes are staged too, before any of them is published. A file whose
    parse would need more than `max_memory` bytes (default: 70% of what is available) is
    a BudgetError before it is parsed.
    """
    shown = str(path) if shown_as is None else shown_as
    return ast.Program(tuple(_Includes(replacing, max_memory).declarations(Path(path), shown,
                                                                           ())))


# Lark's parse tree and its transform take about 130 bytes per byte of text outside comments
# (a 9.9 MB model of const lines: 1.3 GB at the peak; comments and blanks are dropped by the
# lexer); below PARSE_CHECKED bytes of text no file is worth the look at the budget.
PARSE_BYTES_PER_BYTE = 130
PARSE_CHECKED = MB
_COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/|\s+", re.DOTALL)  # the grammar's COMMENT and WS


def _check_parse_memory(text: str, shown_as: str, max_memory: int | None) -> None:
    if len(text) < PARSE_CHECKED and max_memory is None:
        return
    from uvcheck.resources import default_budget, over_budget_texts
    budget = max_memory or default_budget()
    size = len(text) if len(text) * PARSE_BYTES_PER_BYTE <= budget else \
        len(_COMMENTS.sub(" ", text))
    need = size * PARSE_BYTES_PER_BYTE
    if need > budget:
        need_text, budget_given = over_budget_texts(need, budget)
        raise BudgetError(f"parsing {size / MB:.1f} MB of model text (outside comments) needs "
                          f"{need_text}, more than the memory budget of {budget_given} "
                          "(--max-memory)", Location(shown_as))


class _Includes:
    """The declarations of a file and its includes. Each file is read and parsed once, and
    what it expands to is kept: a diamond of includes 30 deep is 31 parses, not 2**30. The
    whole may be at most MODEL_LIMIT bytes of text, each file counted as often as it is
    included."""

    def __init__(self, replacing: Mapping[str, Path] | None = None,
                 max_memory: int | None = None) -> None:
        # (real path, name shown) -> (declarations with includes expanded, bytes, depth)
        self.expanded: dict[tuple[str, str], tuple[tuple, int, int]] = {}
        self.replacing = dict(replacing or {})
        self.max_memory = max_memory

    def declarations(self, path: Path, shown_as: str, stack: tuple[str, ...]) -> tuple:
        return self._expand(path, shown_as, stack)[0]

    def _expand(self, path: Path, shown_as: str, stack: tuple[str, ...]):
        real = same_file_key(path)
        text = read_source(path, shown_as)
        size = len(text)
        _check_parse_memory(text, shown_as, self.max_memory)
        out: list = []
        depth = 0
        for decl in _parse_text(text, shown_as).children:
            if not isinstance(decl, tuple):
                out.append(decl)
                continue
            _, target, pos = decl
            child_decls, child_size, child_depth = self._include(path, shown_as, target, pos,
                                                                 stack + (real,))
            out.extend(child_decls)
            size += child_size
            depth = max(depth, child_depth + 1)
            if size > MODEL_LIMIT:
                raise ModelError(f"the includes make more than {MODEL_LIMIT // MB} MB of model "
                                 "text, the limit for a .uvm file (a file included many times "
                                 "over?)", pos)
        self.expanded[real, shown_as] = result = (tuple(out), size, depth)
        return result

    def _include(self, path: Path, shown_as: str, target: str, pos: ast.Pos,
                 stack: tuple[str, ...]):
        child = path.parent / target
        child_real = same_file_key(child)
        if child_real in stack:
            raise ModelError(f"include cycle: {target!r} includes itself", pos)
        if len(stack) > _MAX_INCLUDE_DEPTH:
            raise ModelError("includes nested too deeply", pos)
        child_shown = str(Path(shown_as).parent / target)
        done = self.expanded.get((child_real, child_shown))
        if done is not None and len(stack) + done[2] <= _MAX_INCLUDE_DEPTH:
            return done  # deeper here than where it was expanded: expand it again, to fail
        try:
            return self._expand(self.replacing.get(child_real, child), child_shown, stack)
        except FileAccessError as err:
            raise ModelError(f"cannot include {target!r}: {err.message}", pos) from None


def parse_property(text: str, file: str = "<property>") -> ast.PropertyAst:
    """Parse one PRISM-style property, e.g. for `--property` on the command line.

    >>> parse_property('Pmax=? [ F "home" ]').kind
    <QueryKind.PROBABILITY: 'P'>
    """
    return _parse_text(text, file, start="prop")
