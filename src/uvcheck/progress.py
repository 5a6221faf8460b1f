"""The progress bar of every long command: one line on stderr, redrawn in place.

Work that can take more than a few seconds reports `(name, done, total)` to a callback
(`Report`); `ProgressBar` draws it, on a terminal only (a pipe or a log file gets nothing)
and only once a phase has run for a second, so quick runs print no bar at all.
"""
from __future__ import annotations

import sys
import time
from collections.abc import Callable

__all__ = ["ProgressBar", "Report", "report"]

Report = Callable[[str, int, int], None]  # (what, done, total)


def report(progress: Report | None, name: str, done: int, total: int) -> None:
    """Tell `progress`, if any, that `done` of `total` units of `name` are done."""
    if progress is not None:
        progress(name, done, total)


class ProgressBar:
    """`phase [#####.....] 3/10 unit` on stderr, only on a terminal and only for long work.

    >>> bar = ProgressBar(True, unit="levels")  # stderr is not a terminal here: draws nothing
    >>> bar("sampling poses", 1, 3)
    """

    def __init__(self, enabled: bool, unit: str = "steps",
                 describe: Callable[[str], str] = str):
        self.enabled = enabled and sys.stderr.isatty()
        self.unit = unit
        self.describe = describe
        self.started: float | None = None

    def __call__(self, name: str, done: int, total: int) -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        if self.started is None or done == 1:  # a new phase
            self.started = now
        if now - self.started < 1.0 and done < total:
            return
        width = 30
        filled = int(width * done / total) if total else width
        sys.stderr.write(f"\r{self.describe(name)} [{'#' * filled}{'.' * (width - filled)}] "
                         f"{done}/{total} {self.unit}")
        if done >= total:
            sys.stderr.write("\n")
        sys.stderr.flush()
