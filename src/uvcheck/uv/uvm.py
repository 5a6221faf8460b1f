"""The UV domain's declarations as `.uvm` text: its service and the per-location
difficulty distributions (spelled by ``uvcheck.uvm_writer``)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

from uvcheck import uvm_writer as uvm

from .durations import DurationDistribution

REWARDS = (("D90", 100), ("D99", 50), ("D99_9", 25))
MULTIPLIERS = (1, 2, 4)


def service_block(levels: Sequence[str], durations: Sequence[DurationDistribution],
                  name: str = "uv") -> str:
    """The `service uv { ... }` block with the log-linear level-1 distributions.

    >>> print(service_block(["d0"], [DurationDistribution({60: 1})]))
    service uv {
      level D90   reward 100;
      level D99   reward 50;
      level D99_9 reward 25;
      duration loglinear (1, 2, 4) {
        d0: {60 s: 1};
      }
    }
    """
    rows = [(level, uvm.count_distribution({f"{s} s": c for s, c in sorted(dist.counts.items())}))
            for level, dist in zip(levels, durations)]
    return uvm.service_block(name, [
        *(f"  level {level:<5} reward {reward};" for level, reward in REWARDS),
        uvm.duration_block(f"loglinear ({', '.join(map(str, MULTIPLIERS))})", rows)])


def location_lines(levels: Sequence[str], counts: Mapping[str, Iterable[int]]) -> str:
    """One ``distribution difficulty_<location> = {...};`` per location.

    >>> location_lines(["low", "high"], {"shelf1": [3, 1]})
    'distribution difficulty_shelf1 = {low: 0.75, high: 0.25};'
    """
    return "\n".join(
        uvm.distribution_decl(f"difficulty_{name}",
                              uvm.count_distribution(dict(zip(levels, map(int, row)))))
        for name, row in counts.items())
