"""The one error type of the compiler: a message tied to a place in a model file."""
from __future__ import annotations

from .ast import Pos


class ModelError(Exception):
    """A problem in a `.uvm` file, reported as `file:line:column: message`.

    >>> str(ModelError("unknown node 'dock'", Pos("m.uvm", 3, 7)))
    "m.uvm:3:7: unknown node 'dock'"
    """

    def __init__(self, message: str, pos: Pos | None = None):
        super().__init__(message)
        self.message = message
        self.pos = pos

    def __str__(self) -> str:
        return f"{self.pos}: {self.message}" if self.pos else self.message
