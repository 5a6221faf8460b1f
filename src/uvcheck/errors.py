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

from dataclasses import dataclass


@dataclass(frozen=True)
class Location:
    """A place in a file; line and column are 1-based and optional."""

    path: str
    line: int | None = None
    column: int | None = None

    def __str__(self) -> str:
        return ":".join(str(p) for p in (self.path, self.line, self.column) if p is not None)


class UvcheckError(Exception):
    """A failure caused by the input or the options, reported as one line.

    `pos` is any object that prints as a place (`Location`, the parser's `Pos`), or None.
    """

    exit_code = 2

    def __init__(self, message: str, pos: object | None = None):
        super().__init__(message)
        self.message = message
        self.pos = pos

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
    """A job larger than the memory or time budget: stopped before the work, with a hint."""


class PolicyFileError(UvcheckError):
    """A policy file that is not one, or does not fit the model it is run with."""


class MapError(UvcheckError):
    """A topological map (STRANDS YAML, tmap2) that cannot be read or used."""


class DomainInputError(UvcheckError):
    """A domain input (robot file, AMCL log, archetypes) that cannot be read or used."""


class FileAccessError(UvcheckError):
    """A file that cannot be read or written (missing, not a file, no permission, disk full)."""
