"""The one error the maps package raises for bad input, with a position when known."""
from __future__ import annotations


class MapError(Exception):
    """Bad map input: reads as ``file:line:column: message`` (line/column 1-based).

    >>> str(MapError("expected a list", path="m.yaml", line=3, column=5))
    'm.yaml:3:5: expected a list'
    """

    def __init__(self, message: str, path: str | None = None,
                 line: int | None = None, column: int | None = None):
        super().__init__(message)
        self.message, self.path, self.line, self.column = message, path, line, column

    def __str__(self) -> str:
        where = [str(p) for p in (self.path, self.line, self.column) if p is not None]
        return ":".join(where + [" " + self.message]) if where else self.message

    def located(self, path: str) -> "MapError":
        """The same error, naming ``path`` if it named no file yet."""
        if self.path is None:
            self.path = path
        return self
