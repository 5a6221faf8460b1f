"""Pictures of the cleaning domain: the archetypes (our Fig. 2) and the step durations."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from uvcheck.figures import png_bytes
from uvcheck.files import write_atomic

from .archetypes import ARCHETYPES, DIRTINESS
from .durations import LEVELS, step_distribution

COLOURS = {"clean": "#1a9850", "dirty": "#fdae61", "filthy": "#d73027"}


def plot_domain(out: str | Path) -> Path:
    """Write a PNG: archetype bar charts on top, step-duration distributions below.

    >>> import tempfile
    >>> plot_domain(tempfile.mkdtemp() + "/c.png").suffix
    '.png'
    """
    fig = Figure(figsize=(11, 6.2), dpi=110)
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(2, max(len(ARCHETYPES), len(LEVELS)), hspace=0.55, wspace=0.3)
    for k, (name, probs) in enumerate(ARCHETYPES.items()):
        ax = fig.add_subplot(grid[0, k])
        ax.bar(DIRTINESS, probs, color=[COLOURS[d] for d in DIRTINESS])
        ax.set_ylim(0, 1)
        ax.set_title(name.replace("_", " "), fontsize=10)
        ax.tick_params(labelsize=8)
        if k == 0:
            ax.set_ylabel("P(dirtiness)")
    for level, (name, reward) in enumerate(LEVELS):
        ax = fig.add_subplot(grid[1, level])
        width = 0.28
        for j, d in enumerate(DIRTINESS):
            seconds, probs = step_distribution(level, d)
            ax.bar(seconds / 60 + (j - 1) * width, probs, width, color=COLOURS[d], label=d)
        ax.set_title(f"{level} → {level + 1}: {name} (reward {reward})", fontsize=10)
        ax.set_xlabel("minutes", fontsize=8)
        ax.set_xticks(np.arange(2, 13, 2))
        ax.set_ylim(0, 0.9)
        ax.tick_params(labelsize=8)
        if level == 0:
            ax.set_ylabel("P(duration)")
    key = fig.add_subplot(grid[1, len(LEVELS):])  # the free cell holds the legend
    key.axis("off")
    key.legend(*ax.get_legend_handles_labels(), title="dirtiness", loc="center", frameon=False)
    fig.suptitle("Cleaning domain: dirtiness archetypes (top), step durations by dirtiness "
                 "(bottom)", fontsize=11)
    return write_atomic(out, png_bytes(fig, bbox_inches="tight", pad_inches=0.15))
