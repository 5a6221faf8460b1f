"""Seeded per-location localisation-difficulty distributions for maps without logs.

The UV domain learns ``P_v(d)`` from AMCL logs (mission model, section 7). A generated or
imported map has no log, so each task location gets a plausible distribution over
``low, medium, high``: a Dirichlet draw around a mean that moves from mostly-low (open,
feature-rich places near corridors) to mostly-high (deep in long, self-similar aisles)
with the location's ``depth`` in [0, 1].
"""
from __future__ import annotations

import numpy as np

LOCALISATION = ("low", "medium", "high")
_OPEN = np.array([0.6, 0.3, 0.1])   # mean at depth 0
_DEEP = np.array([0.2, 0.4, 0.4])   # mean at depth 1
_CONCENTRATION = 20.0               # larger: draws closer to the mean


def localisation_difficulty(locations: list[str], seed: int,
                            depth: dict[str, float] | None = None) -> dict[str, np.ndarray]:
    """One probability vector over ``LOCALISATION`` per location, deterministic for ``seed``.

    Without ``depth`` every location gets a uniformly random depth.

    >>> d = localisation_difficulty(["s1", "s2"], seed=1)
    >>> sorted(d), bool(abs(d["s1"].sum() - 1) < 1e-12)
    (['s1', 's2'], True)
    """
    rng = np.random.default_rng(seed)
    u = (np.array([depth[v] for v in locations]) if depth is not None
         else rng.uniform(size=len(locations)))
    means = np.outer(1 - u, _OPEN) + np.outer(u, _DEEP)
    draws = np.array([rng.dirichlet(_CONCENTRATION * mu) for mu in means])
    return dict(zip(locations, draws))


def mean_index(probs, levels=None) -> float:
    """Mean difficulty index (0 = easiest) of a distribution given as a vector or a dict.

    >>> mean_index({"low": 0.5, "high": 0.5}, ["low", "medium", "high"])
    1.0
    """
    if isinstance(probs, dict):
        levels = list(levels if levels is not None else probs)
        return float(sum(levels.index(k) * p for k, p in probs.items()))
    p = np.asarray(probs, dtype=float)
    return float(np.arange(p.size) @ p)


def task_depth(m) -> dict[str, float]:
    """How far (in metres along the map) each task lies from the nearest non-task node,
    scaled to [0, 1] by the deepest task: 0 at a corridor, 1 at the end of the deepest aisle.
    """
    import networkx as nx

    g: nx.Graph[str] = nx.Graph()
    g.add_nodes_from(m.nodes)
    g.add_weighted_edges_from((a, b, m.distance(a, b)) for a, b in m.edges)
    tasks = set(m.tasks)
    sources = [n for n in m.nodes if n not in tasks]
    dist = nx.multi_source_dijkstra_path_length(g, sources) if sources else {}
    raw = {t: dist.get(t, 0.0) for t in m.tasks}
    deepest = max(raw.values(), default=0.0)
    return {t: (d / deepest if deepest > 0 else 0.0) for t, d in raw.items()}
