"""Load YAML keeping each mapping's and list's position, for error messages."""
from __future__ import annotations

import sys

import yaml

from uvcheck.errors import Location, MapError


class MarkedDict(dict):
    """A dict that remembers where it starts in the YAML text (``line``/``column``, 1-based)."""

    line: int | None = None
    column: int | None = None


class MarkedList(list):
    """A list that remembers where it starts in the YAML text."""

    line: int | None = None
    column: int | None = None


class _MarkedLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """Safe loader whose mappings and sequences carry their start mark: libyaml's parser
    when PyYAML has it (several times faster on large maps), else PyYAML's own."""


class _PlainMarkedLoader(yaml.SafeLoader):
    """PyYAML's own parser, for the wording of syntax errors (libyaml words them apart)."""


def _mark(obj, node):
    obj.line, obj.column = node.start_mark.line + 1, node.start_mark.column + 1
    return obj


def _mapping(loader, node):
    return _mark(MarkedDict(loader.construct_mapping(node, deep=True)), node)


def _sequence(loader, node):
    return _mark(MarkedList(loader.construct_sequence(node, deep=True)), node)


def _integer(loader, node):
    """An integer, or a located error for one longer than Python converts (``ValueError``)."""
    try:
        return loader.construct_yaml_int(node)
    except ValueError:
        digits = sys.get_int_max_str_digits()
        raise yaml.constructor.ConstructorError(
            None, None, f"an integer of more than {digits} digits", node.start_mark) from None


for _loader in (_MarkedLoader, _PlainMarkedLoader):
    _loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)
    _loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _sequence)
    _loader.add_constructor("tag:yaml.org,2002:int", _integer)


MAX_DEPTH = 200  # nesting levels; a topological map needs about eight


def load_marked(text: str, path: str):
    """Parse YAML text; syntax errors become a ``MapError`` with the line and column, and so
    does nesting too deep to build (the loaders recurse per level).

    >>> load_marked("a: [1, 2]", "m.yaml")["a"].line
    1
    >>> load_marked("a: [1, 2", "m.yaml")
    Traceback (most recent call last):
    ...
    uvcheck.errors.MapError: m.yaml:1:9: YAML syntax: expected ',' or ']', but got '<stream end>'
    """
    try:
        return yaml.load(text, Loader=_MarkedLoader)  # noqa: S506 - a safe loader subclass
    except yaml.YAMLError:
        pass  # read again by PyYAML's parser, whose messages the error catalogue spells
    except RecursionError:
        raise _too_deep(text, path) from None
    try:
        return yaml.load(text, Loader=_PlainMarkedLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        problem = e.problem or e.context or "malformed YAML"
        line, col = (mark.line + 1, mark.column + 1) if mark else (None, None)
        raise MapError(f"YAML syntax: {problem}", Location(path, line, col)) from None
    except yaml.reader.ReaderError as e:
        raise _unreadable(e, text, path) from None
    except yaml.YAMLError as e:
        raise MapError(f"YAML: {e}", Location(path)) from None
    except RecursionError:
        raise _too_deep(text, path) from None


def _unreadable(error: yaml.reader.ReaderError, text: str, path: str) -> MapError:
    """A character YAML does not allow, at its line and column (PyYAML's own message spans
    two lines and counts characters from the start of the file).

    >>> str(_unreadable(yaml.reader.ReaderError("", 3, 0, "unicode", "special characters "
    ...     "are not allowed"), "a: " + chr(0), "m.yaml"))
    'm.yaml:1:4: YAML: unacceptable character #x0000: special characters are not allowed'
    """
    before = text[:error.position]
    line = before.count("\n") + 1
    column = error.position - (before.rfind("\n") + 1) + 1
    return MapError(f"YAML: unacceptable character #x{error.character:04x}: {error.reason}",
                    Location(path, line, column))


def _too_deep(text: str, path: str) -> MapError:
    """The error for YAML nested deeper than ``MAX_DEPTH``, at the first level beyond it:
    the parser's events come from a loop, not a recursion, so they can be counted.

    >>> str(_too_deep("a: " + "[" * 300, "m.yaml"))
    'm.yaml:1:203: YAML nested deeper than 200 levels'
    """
    depth = 0
    try:
        for event in yaml.parse(text, Loader=yaml.SafeLoader):
            if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
                depth += 1
                if depth > MAX_DEPTH:
                    mark = event.start_mark
                    return MapError(f"YAML nested deeper than {MAX_DEPTH} levels",
                                    Location(path, mark.line + 1, mark.column + 1))
            elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
                depth -= 1
    except yaml.YAMLError:
        pass  # nested too deeply before the syntax error: say the first
    return MapError(f"YAML nested deeper than {MAX_DEPTH} levels", Location(path))


def where(obj) -> tuple[int | None, int | None]:
    """The (line, column) a loaded mapping or list started at, or (None, None)."""
    return getattr(obj, "line", None), getattr(obj, "column", None)


def place(path: str, obj) -> Location:
    """Where in ``path`` a loaded mapping or list started (just the file if unknown).

    >>> str(place("m.yaml", load_marked("a: [1, 2]", "m.yaml")["a"]))
    'm.yaml:1:4'
    """
    return Location(path, *where(obj))
