"""Writing the generated distributions as `.uvm` text (see docs/language.md)."""

from __future__ import annotations

from decimal import Decimal
from typing import Mapping, Sequence

from .durations import DurationDistribution

_PLACES = Decimal("1e-12")
REWARDS = (("D90", 100), ("D99", 50), ("D99_9", 25))
MULTIPLIERS = (1, 2, 4)


def exact_decimals(counts: Sequence[int]) -> list[str]:
    """Frequencies count/N as decimal strings that add up to exactly 1.

    Each share is rounded to 12 places (exact whenever N has only factors 2 and 5) and the
    last one takes the remainder, so a parser summing them is off by float rounding only.

    >>> exact_decimals([1, 1, 1])
    ['0.333333333333', '0.333333333333', '0.333333333334']
    >>> exact_decimals([193, 1764, 43])
    ['0.0965', '0.882', '0.0215']
    """
    counts = [int(c) for c in counts]  # numpy integers do not convert to Decimal
    total = sum(counts)
    if total <= 0 or any(c < 0 for c in counts):
        raise ValueError("counts must be >= 0 with a positive sum")
    shares = [(Decimal(c) / Decimal(total)).quantize(_PLACES) for c in counts[:-1]]
    shares.append(Decimal(1) - sum(shares, Decimal(0)))
    return [_plain(s) for s in shares]


def _plain(value: Decimal) -> str:
    text = format(value.normalize(), "f")
    return text if text != "-0" else "0"


def categorical(pairs: Mapping[str, int]) -> str:
    """``{outcome: p, ...}`` from outcome text -> count, zero counts left out.

    >>> categorical({"40 s": 3, "45 s": 1, "50 s": 0})
    '{40 s: 0.75, 45 s: 0.25}'
    """
    kept = {k: c for k, c in pairs.items() if c > 0}
    shares = exact_decimals(list(kept.values()))
    return "{" + ", ".join(f"{k}: {p}" for k, p in zip(kept, shares)) + "}"


def difficulty_block(name: str, levels: Sequence[str]) -> str:
    """The `difficulty` declaration.

    >>> difficulty_block("localisation", ["low", "high"])
    'difficulty localisation { low, high }\\n'
    """
    return f"difficulty {name} {{ {', '.join(levels)} }}\n"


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
    <BLANKLINE>
    """
    width = max(len(level) for level in levels) + 1
    lines = [f"service {name} {{"]
    lines += [f"  level {level:<5} reward {reward};" for level, reward in REWARDS]
    lines.append(f"  duration loglinear ({', '.join(map(str, MULTIPLIERS))}) {{")
    for level, dist in zip(levels, durations):
        outcome = categorical({f"{s} s": c for s, c in sorted(dist.counts.items())})
        lines.append(f"    {level + ':':<{width}} {outcome};")
    lines += ["  }", "}"]
    return "\n".join(lines) + "\n"


def location_lines(levels: Sequence[str], counts: Mapping[str, Sequence[int]]) -> str:
    """One ``distribution difficulty_<location> = {...};`` per location.

    >>> location_lines(["low", "high"], {"shelf1": [3, 1]})
    'distribution difficulty_shelf1 = {low: 0.75, high: 0.25};\\n'
    """
    return "".join(f"distribution difficulty_{name} = "
                   f"{categorical(dict(zip(levels, map(int, row))))};\n"
                   for name, row in counts.items())


def comment(lines: Sequence[str]) -> str:
    """Lines as `//` comments.

    >>> comment(["made by hand", ""])
    '// made by hand\\n//\\n'
    """
    return "".join(f"// {line}".rstrip() + "\n" for line in lines)
