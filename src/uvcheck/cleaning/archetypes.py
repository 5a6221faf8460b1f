"""Archetypal dirtiness distributions (supplement Fig. 2) and their seeded assignment.

The supplement shows "possible distributions for diff(v) in the cleaning domain" and
assigns one at random to each location, but does not give their numbers. These four
cover the shapes a facilities manager would name (see docs/cleaning.md):

=============  =====  =====  ======  =========================================
archetype      clean  dirty  filthy  a room like
=============  =====  =====  ======  =========================================
mostly_clean   0.7    0.2    0.1     a quiet single office, a store room
uniform        1/3    1/3    1/3     a room we know nothing about
mostly_filthy  0.1    0.2    0.7     a kitchenette, an entrance, toilets
bimodal        0.45   0.1    0.45    a meeting room: unused, or used all day
=============  =====  =====  ======  =========================================
"""
from __future__ import annotations

import numpy as np

from uvcheck.errors import DomainInputError

DIRTINESS = ("clean", "dirty", "filthy")  # the ordered difficulty levels, easiest first

ARCHETYPES: dict[str, np.ndarray] = {
    "mostly_clean": np.array([0.7, 0.2, 0.1]),
    "uniform": np.full(3, 1 / 3),
    "mostly_filthy": np.array([0.1, 0.2, 0.7]),
    "bimodal": np.array([0.45, 0.1, 0.45]),
}


def assign_archetypes(locations: list[str], seed: int,
                      archetypes: tuple[str, ...] = tuple(ARCHETYPES)) -> dict[str, str]:
    """One archetype per location, drawn uniformly and independently; deterministic for ``seed``.

    >>> a = assign_archetypes(["kitchen", "office_1", "office_2"], seed=3)
    >>> sorted(a) == ["kitchen", "office_1", "office_2"], set(a.values()) <= set(ARCHETYPES)
    (True, True)
    """
    unknown = set(archetypes) - set(ARCHETYPES)
    if unknown:
        raise DomainInputError(f"unknown archetypes {sorted(unknown)}")
    picks = np.random.default_rng(seed).integers(len(archetypes), size=len(locations))
    return {v: archetypes[k] for v, k in zip(locations, picks)}


def mean_dirtiness(archetype: str) -> float:
    """The archetype's mean dirtiness index (0 = clean, 2 = filthy).

    >>> round(mean_dirtiness("mostly_clean"), 2)
    0.4
    """
    return float(np.arange(len(DIRTINESS)) @ ARCHETYPES[archetype])
