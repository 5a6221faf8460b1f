"""The one error tree of uvcheck: every failure a user can cause is a `UvcheckError`.

Each subclass names what went wrong; all print the same way, `place: message` where the
place is known (`file:line:column`, or just `file`) and `message` otherwise, and every
command turns them into that one line on stderr and exit code 2 (`uvcheck.cli`). This module
imports nothing of uvcheck, so every layer (engine, compiler, domains, CLI) may raise them.

>>> str(ModelError("unknown node 'dock'", Location("m.uvm", 3, 7)))
"m.uvm:3:7: unknown node 'dock'"
>>> isinstance(BudgetError("too big"), UvcheckError)
True
"""
from __future__ import annotations

import contextvars
import re
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass


@dataclass(frozen=True)
class Location:
    """A place in a file; line and column are 1-based and optional."""

    path: str
    line: int | None = None
    column: int | None = None

    def __str__(self) -> str:
        return ":".join(str(p) for p in (self.path, self.line, self.column) if p is not None)


# ---- parameters named in messages ------------------------------------------------------
# A message names a parameter of the API (`runs`, `target_level`) by a marker that
# `parameter` makes; each front end spells it its own way when the message is read: the
# Python API `target_level=`, the command line its flag (`--target-level`, `spelling`).
_PARAMETER = re.compile("\x02([A-Za-z_]+)\x1f([^\x03]*)\x03")
Spelling = Callable[[str, str], str]  # (parameter, value or "") -> its text in a message


def python_spelling(name: str, value: str) -> str:
    """How the Python API names a parameter: `runs=`, `horizon=T`."""
    return f"{name}={value}"


_SPELLING: contextvars.ContextVar[Spelling] = contextvars.ContextVar(
    "parameter_spelling", default=python_spelling)


def parameter(name: str, value: object = "") -> str:
    """A parameter of the API (and the value it is given, if the message shows one), to be
    spelt by the front end that reads the message.

    >>> str(UsageError(f"{parameter('runs')} must be at least 1"))
    'runs= must be at least 1'
    >>> with spelling(lambda name, value: f"--{name} {value}".strip()):
    ...     str(UsageError(f"{parameter('runs', 0)} is too few"))
    '--runs 0 is too few'
    """
    return f"\x02{name}\x1f{value}\x03"


@contextmanager
def spelling(spell: Spelling) -> Iterator[None]:
    """Within the block, messages spell the parameters they name with `spell`."""
    token = _SPELLING.set(spell)
    try:
        yield
    finally:
        _SPELLING.reset(token)


def _spelt(text: str) -> str:
    spell = _SPELLING.get()
    return _PARAMETER.sub(lambda match: spell(match.group(1), match.group(2)), text)


class UvcheckError(Exception):
    """A failure caused by the input or the options, reported as one line.

    `pos` is any object that prints as a place (`Location`, the parser's `Pos`), or None.
    The message may name parameters (`parameter`); `message` spells them for the reader.
    """

    exit_code = 2

    def __init__(self, message: str, pos: object | None = None):
        super().__init__(message)
        self.template = message
        self.pos = pos

    @property
    def message(self) -> str:
        return _spelt(self.template)

    def __str__(self) -> str:
        return f"{self.pos}: {self.message}" if self.pos is not None else self.message

    def located(self, path: str) -> "UvcheckError":
        """The same error, naming `path` if it named no place yet."""
        if self.pos is None:
            self.pos = Location(str(path))
        return self


class ModelError(UvcheckError):
    """A problem in a `.uvm` model or a property: what the language or its checker refuses."""


class NotApplicable(ModelError):
    """A property this planning model cannot answer (its state does not keep what the
    property asks about). Among several properties it is `n/a` with this reason, never a
    failure of the others; callers catch it by name, never as any `ModelError`."""


class UsageError(UvcheckError):
    """Options that do not fit together or a value of the wrong form on the command line."""


class BudgetError(UvcheckError):
    """A job larger than the memory or time budget: stopped before the work, with a hint.

    `build` names the planning model (e.g. "I-AD-FN") whose exact build the memory guard
    stopped, so that a front end can say what still answers without reading the message;
    None for every other budget (a parse, a horizon, a simulation's runs, an export).

    >>> BudgetError("too big", build="I-AD-FN").build
    'I-AD-FN'
    """

    def __init__(self, message: str, pos: object | None = None, build: str | None = None):
        super().__init__(message, pos)
        self.build = build


class PolicyFileError(UvcheckError):
    """A policy file that is not one, or does not fit the model it is run with."""


class MapError(UvcheckError):
    """A topological map (STRANDS YAML, tmap2) that cannot be read or used."""


class DomainInputError(UvcheckError):
    """A domain input (robot file, AMCL log, archetypes) that cannot be read or used."""


class FileAccessError(UvcheckError):
    """A file that cannot be read or written (missing, not a file, no permission, disk full)."""
