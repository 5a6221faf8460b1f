"""The machine's memory as the budget sees it, and sizes in bytes as users write and read them.

A leaf like `uvcheck.errors`: every layer may import it (the compiler's guard, the sweep's
workers, the API), and it imports nothing of the project but the errors.
"""
from __future__ import annotations

import math
import resource
from pathlib import Path

from uvcheck.errors import BudgetError, UsageError

_PROC = Path("/proc")
_CGROUP = Path("/sys/fs/cgroup")
_UNLIMITED = 1 << 60  # cgroup v1 writes "no limit" as 2**63 rounded down to a page


def available_bytes() -> int:
    """What this process may still allocate: the least of the machine's MemAvailable, the
    room under its address-space limit (`ulimit -v`) and the room under its cgroup's memory
    limit (v2 or v1, the tightest of its ancestors: a container's or a job's), or a
    conservative 4 GiB where none is known."""
    known = [room for room in (_mem_available(), _address_space_room(), _cgroup_room())
             if room is not None]
    return max(0, min(known)) if known else 4 << 30


def _mem_available() -> int | None:
    """MemAvailable from /proc/meminfo."""
    for line in _lines(_PROC / "meminfo"):
        if line.startswith("MemAvailable:"):
            return int(line.split()[1]) * 1024
    return None


def _address_space_room() -> int | None:
    """RLIMIT_AS (soft) less the address space in use (VmSize): an allocation beyond it
    fails however much memory the machine has."""
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft == resource.RLIM_INFINITY:
        return None
    used = next((int(line.split()[1]) * 1024 for line in _lines(_PROC / "self" / "status")
                 if line.startswith("VmSize:")), 0)
    return soft - used


def _cgroup_room() -> int | None:
    """The least room (limit - usage + reclaimable page cache) of this process's memory
    cgroup and its ancestors, in the v2 (unified) or the v1 hierarchy."""
    rooms = []
    for line in _lines(_PROC / "self" / "cgroup"):
        number, controllers, path = (line.rstrip("\n").split(":", 2) + ["", ""])[:3]
        if number == "0" and controllers == "":
            rooms += _rooms(_CGROUP, path, "memory.max", "memory.current", "inactive_file")
        elif "memory" in controllers.split(","):
            rooms += _rooms(_CGROUP / "memory", path, "memory.limit_in_bytes",
                            "memory.usage_in_bytes", "total_inactive_file")
    return min(rooms) if rooms else None


def _rooms(mount: Path, path: str, limit_file: str, usage_file: str, cache_key: str):
    """The room under each limit from the cgroup's folder up to the mount (inside a
    container the cgroup's own path may not exist: its files are then at the mount)."""
    folder = mount / path.lstrip("/")
    if not folder.is_dir():
        folder = mount
    while True:
        limit, usage = _number(folder / limit_file), _number(folder / usage_file)
        if limit is not None and limit < _UNLIMITED and usage is not None:
            cache = next((int(line.split()[1]) for line in _lines(folder / "memory.stat")
                          if line.startswith(cache_key + " ")), 0)
            yield limit - usage + cache
        if folder == mount or mount not in folder.parents:
            return
        folder = folder.parent


def _number(path: Path) -> int | None:
    """The integer a cgroup file holds, or None ("max", missing, unreadable)."""
    text = "".join(_lines(path)).strip()
    return int(text) if text.isdigit() else None


def _lines(path: Path) -> list[str]:
    try:
        with open(path, encoding="ascii", errors="replace") as handle:
            return handle.readlines()
    except OSError:
        return []


def default_budget() -> int:
    """A safe share of the memory available now: 70%."""
    return int(available_bytes() * 0.7)


def parse_bytes(text: str) -> int:
    """`4GB`, `512 MB`, `2.5GiB`, or a number of bytes.

    >>> parse_bytes("1.5 GB")
    1500000000
    """
    units = {"": 1, "b": 1, "kb": 10**3, "mb": 10**6, "gb": 10**9, "tb": 10**12,
             "kib": 1 << 10, "mib": 1 << 20, "gib": 1 << 30, "tib": 1 << 40}
    cleaned = text.strip().lower().replace(" ", "")
    number = cleaned.rstrip("kmgtib")
    unit = cleaned[len(number):]
    try:
        value = float(number) * units[unit]
        if not math.isfinite(value):
            raise ValueError(text)
    except (ValueError, KeyError):
        raise UsageError(f"memory budget {text!r} is not a size: expected e.g. 4GB, 512MB") \
            from None
    if value <= 0:
        raise UsageError(f"memory budget {text!r} must be positive")
    if value < 1 or (unit in ("", "b") and value < MIN_BUDGET):  # a unit forgotten: 8 is 8 B
        example = f"{number}GB" if unit in ("", "b") and float(number) < 1000 else "8GB"
        raise UsageError(f"memory budget {text!r} is {value:,.10g} bytes, too small a budget "
                         f"(at least 1 MB): give a unit, e.g. {example}")
    return int(value)


MIN_BUDGET = 10**6  # a budget in bytes (no unit) below this is a unit forgotten


def size_text(n: float) -> str:
    """`about 0.27 GB`, `about 83 MB`, or `under 1 MB`; beyond 1,000 GB in TB and PB, and
    beyond 1,000 PB, what it means.

    >>> size_text(2.7e8), size_text(8.3e7), size_text(4.8e15), size_text(4.76e21)
    ('about 0.27 GB', 'about 83 MB', 'about 4.8 PB', 'about 4,760 EB (more than any machine holds)')
    """
    if n < 1e6:
        return "under 1 MB"
    if n >= 1e18:
        return f"about {n / 1e18:,.0f} EB (more than any machine holds)"
    if n >= 1e15:
        return f"about {n / 1e15:.1f} PB"
    if n >= 1e12:
        return f"about {n / 1e12:.1f} TB"
    return f"about {n / 1e9:.2f} GB" if n >= 1e8 else f"about {n / 1e6:.0f} MB"


def budget_text(budget: float) -> str:
    """A memory budget as the messages name it: `1.00 GB`, without `about` (a budget is exact,
    not estimated)."""
    return size_text(budget).removeprefix("about ")


def over_budget_texts(need: float, budget: float) -> tuple[str, str]:
    """(need, budget) as a message that the need is over the budget names them: as
    `size_text` and `budget_text` where those read differently, else in the budget's unit
    with as many more digits as it takes for the need to read larger (never `about 1 MB,
    more than the memory budget of 1 MB`).

    >>> over_budget_texts(2.7e8, 1e8), over_budget_texts(1.3e6, 1e6)
    (('about 0.27 GB', '0.10 GB'), ('about 1.3 MB', '1.0 MB'))
    >>> over_budget_texts(1.0004e8, 1e8)
    ('about 0.10004 GB', '0.10000 GB')
    """
    need_text, budget_given = size_text(need), budget_text(budget)
    if need <= budget or need_text.removeprefix("about ") != budget_given:
        return need_text, budget_given
    scale, unit, digits = _unit_of(budget)
    for more in range(digits, digits + 10):
        if round(need / scale, more) > round(budget / scale, more):
            break
    return f"about {need / scale:,.{more}f} {unit}", f"{budget / scale:,.{more}f} {unit}"


def _unit_of(n: float) -> tuple[float, str, int]:
    """(scale, unit, decimals) that `size_text` writes `n` with; kB below 1 MB, which
    `size_text` calls "under 1 MB" (only the Python API takes budgets that small)."""
    for scale, unit, digits in ((1e18, "EB", 0), (1e15, "PB", 1), (1e12, "TB", 1),
                                (1e9, "GB", 2)):
        if n >= scale or (unit == "GB" and n >= 1e8):
            return scale, unit, digits
    return (1e6, "MB", 0) if n >= 1e6 else (1e3, "kB", 0)


def out_of_memory() -> BudgetError:
    """What a MemoryError means to the user: the job outgrew the memory the guard allowed
    for (its estimates are estimates), so the same hint as the guard's."""
    return BudgetError("out of memory: the job needs more memory than the machine gave it; "
                       "give a smaller --max-memory to stop at an estimate first, or try a "
                       "shorter horizon or a simpler planning model (e.g. I-ST-TSP)")
