"""Complete UV-disinfection models for any map, combined with the UV domain library.

The library (``models/uv_distributions.uvm``) declares ``difficulty localisation {low, medium,
high}`` and ``service uv``; for a map whose nodes it does not know, this module writes
one seeded ``distribution d_<node>`` per task (see ``difficulty.py``).
"""
from __future__ import annotations

from uvcheck import uvm_writer as uvm

from .difficulty import LOCALISATION, localisation_difficulty, task_depth
from .library import UV_LIBRARY, shipped_library, whole
from .map_text import Tasks, model_text
from .model import TopoMap
from .tour import alpha1_horizon

UV_LEVEL1_SECONDS = 70.0  # about the UV library's mean level-1 (D90) time; sizes the horizon


def uv_distributions(m: TopoMap, seed: int) -> dict[str, str]:
    """``distribution`` declarations (name -> text) for every task node of ``m``."""
    probs = localisation_difficulty(m.tasks, seed, depth=task_depth(m))
    return {f"d_{v}": uvm.distribution_decl(f"d_{v}", uvm.distribution(LOCALISATION, p, 3))
            for v, p in probs.items()}


def uv_model(m: TopoMap, *, seed: int, include: str | None = UV_LIBRARY,
             planner: str = "I-ST-TSP", time_step: str = "5 s",
             horizon: str | None = None, comments: tuple[str, ...] = ()) -> str:
    """A complete ``.uvm`` model of UV disinfection on ``m``; with ``include=None`` the
    shipped UV library is written whole into it instead of included.

    >>> from uvcheck.maps.generate import generate_floor
    >>> text = uv_model(generate_floor("library", 20, seed=1), seed=1)
    >>> 'include "uv_distributions.uvm";' in text, "planner { model = I-ST-TSP; }" in text
    (True, True)
    """
    dists = uv_distributions(m, seed)
    horizon = horizon or alpha1_horizon(m, {v: UV_LEVEL1_SECONDS for v in m.tasks})
    notes = comments + (f"Per-location localisation difficulty: seeded draws (seed {seed}),",
                        "harder deeper into aisles; see docs/maps.md.")
    library = () if include else (whole(UV_LIBRARY, shipped_library(UV_LIBRARY)),)
    return model_text(m, model_name=m.name, time_step=time_step, horizon=horizon,
                      includes=(include,) if include else (),
                      declarations="\n\n".join([*library, "\n".join(dists.values())]),
                      tasks=Tasks("uv", {v: f"d_{v}" for v in m.tasks}), planner=planner,
                      comments=notes)
