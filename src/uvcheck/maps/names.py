"""Turn arbitrary map node names into ``.uvm`` names (letters, digits, ``_``)."""
from __future__ import annotations

import re

# Words of the .uvm language (docs/language.md) that must not be used as node names.
RESERVED = frozenset("""
    model time_step horizon include const difficulty service level reward duration
    loglinear distribution map node at start task edge planner rewards label property
    all levels any time true false end s ms min h R P F Rmax Rmin Pmax Pmin
""".split())


def uvm_name(raw: str) -> str:
    """A valid ``.uvm`` name for ``raw``: other characters become ``_``.

    >>> uvm_name("small-t0-r4.5"), uvm_name("3rd floor"), uvm_name("start")
    ('small_t0_r4_5', 'n_3rd_floor', 'start_n')
    """
    name = re.sub(r"[^A-Za-z0-9_]", "_", raw.strip()) or "n"
    if name[0].isdigit():
        name = "n_" + name
    return name + "_n" if name in RESERVED else name


def uvm_names(raws: list[str]) -> dict[str, str]:
    """Map every raw name to a distinct ``.uvm`` name.

    Names that are already valid keep theirs; a renamed one that clashes gets ``_2``, ...

    >>> uvm_names(["a-b", "a_b", "c"])
    {'a-b': 'a_b_2', 'a_b': 'a_b', 'c': 'c'}
    """
    out: dict[str, str] = {}
    taken = {uvm_name(r) for r in raws if uvm_name(r) == r}  # valid names keep theirs
    for raw in raws:
        name = uvm_name(raw)
        if name != raw or name in out.values():
            base, k = name, 2
            while name in taken or name in out.values():
                name, k = f"{base}_{k}", k + 1
        out[raw] = name
        taken.add(name)
    return out
