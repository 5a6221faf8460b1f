"""Draw a map as a PNG: edges, nodes, task locations coloured by mean difficulty, a tour.

Uses matplotlib's Agg canvas directly (no pyplot, no display, no global backend state).
"""
from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from mpl_toolkits.axes_grid1 import make_axes_locatable

from uvcheck.errors import MapError
from uvcheck.files import write_atomic

from .model import TopoMap

CMAP = "RdYlGn_r"        # green = easy, red = hard, readable for most colour vision
LABEL_LIMIT = 60         # name nodes only on maps small enough to stay legible,
WAYPOINT_LABEL_LIMIT = 15  # and plain waypoints only on very small ones


def plot_map(m: TopoMap, out: str | Path, *, difficulty: dict[str, float] | None = None,
             levels: tuple[str, ...] = ("low", "medium", "high"),
             tour: list[str] | None = None, title: str | None = None) -> Path:
    """Write a PNG of ``m``; ``difficulty`` maps task nodes to mean difficulty index.

    >>> import tempfile
    >>> m = TopoMap("m"); m.add_node("base", 0, 0); m.add_node("s1", 3, 4)
    >>> m.add_edge("base", "s1", 10.0, both_ways=True); m.start = "base"; m.tasks = ["s1"]
    >>> plot_map(m, tempfile.mkdtemp() + "/m.png", difficulty={"s1": 1.2}).suffix
    '.png'
    """
    unplaced = [n.name for n in m.nodes.values() if not np.isfinite([n.x, n.y]).all()]
    if unplaced:
        raise MapError("cannot draw nodes without coordinates (node NAME at (X, Y);): "
                       + ", ".join(unplaced))
    fig = Figure(figsize=_figsize(m), dpi=110)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    _draw_edges(ax, m)
    _draw_nodes(ax, fig, m, difficulty or {}, levels)
    if tour:
        _draw_tour(ax, m, tour)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title or m.name, pad=26)
    ax.margins(x=0.1, y=0.08)
    _legend(ax)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight", pad_inches=0.15)
    return write_atomic(out, buf.getvalue())


def _figsize(m: TopoMap) -> tuple[float, float]:
    xy = m.coordinates()
    span = np.ptp(xy, axis=0) + 4.0 if len(xy) else np.array([10.0, 10.0])
    width = float(np.clip(span[0] / 3.5, 6.5, 15.0)) + 1.5  # room for the colour bar
    height = float(np.clip((width - 1.5) * span[1] / span[0], 3.5, 12.0)) + 1.0
    return width, height


def _draw_edges(ax, m: TopoMap) -> None:
    for (a, b) in m.edges:
        na, nb = m.nodes[a], m.nodes[b]
        if (b, a) in m.edges:
            if a < b:  # draw a two-way edge once
                ax.plot([na.x, nb.x], [na.y, nb.y], color="0.6", lw=1.2, zorder=1)
        else:
            ax.annotate("", xy=(nb.x, nb.y), xytext=(na.x, na.y), zorder=1,
                        arrowprops=dict(arrowstyle="-|>", color="0.35", lw=1.2,
                                        shrinkA=5, shrinkB=5, mutation_scale=12))


def _draw_nodes(ax, fig, m: TopoMap, difficulty, levels) -> None:
    tasks = [t for t in m.tasks if t in m.nodes]
    plain = [n for n in m.nodes if n not in set(tasks) and n != m.start]
    if plain:
        xy = m.coordinates(plain)
        ax.scatter(xy[:, 0], xy[:, 1], s=14, color="0.45", zorder=2, label="waypoint")
    known = [t for t in tasks if t in difficulty]
    unknown = [t for t in tasks if t not in difficulty]
    if known:
        xy = m.coordinates(known)
        norm = Normalize(0, len(levels) - 1)
        sc = ax.scatter(xy[:, 0], xy[:, 1], c=[difficulty[t] for t in known], cmap=CMAP,
                        norm=norm, s=70, edgecolors="black", linewidths=0.6, zorder=3,
                        label="task location")
        # a bar as tall as the (equal-aspect) axes, not as the figure
        cax = make_axes_locatable(ax).append_axes("right", size=0.18, pad=0.15)
        bar = fig.colorbar(sc, cax=cax, ticks=range(len(levels)))
        bar.ax.set_yticklabels(levels)
        bar.set_label("mean difficulty")
    if unknown:
        xy = m.coordinates(unknown)
        ax.scatter(xy[:, 0], xy[:, 1], s=70, color="white", edgecolors="black", zorder=3,
                   label="task location" if not known else "task (difficulty unknown)")
    if m.start in m.nodes:
        s = m.nodes[m.start]
        ax.scatter([s.x], [s.y], marker="*", s=260, color="royalblue", edgecolors="black",
                   zorder=4, label=f"start ({m.start})")
    named = [] if len(m.nodes) > LABEL_LIMIT else (
        list(m.nodes) if len(m.nodes) <= WAYPOINT_LABEL_LIMIT
        else tasks + ([m.start] if m.start is not None else []))
    for name in named:
        n = m.nodes[name]
        ax.annotate(n.name, (n.x, n.y), xytext=(5, 5), textcoords="offset points",
                    fontsize=7, color="0.15", zorder=5)


def _legend(ax) -> None:
    """One legend row above the map, clear of the axis labels."""
    ax.legend(loc="lower left", bbox_to_anchor=(0, 1.0), ncol=5, fontsize=8, frameon=False,
              borderaxespad=0.2, markerscale=0.6)


def _draw_tour(ax, m: TopoMap, tour: list[str]) -> None:
    """Straight arrows from stop to stop, numbered, slightly curved to keep them apart."""
    for k, (a, b) in enumerate(zip(tour, tour[1:]), start=1):
        na, nb = m.nodes[a], m.nodes[b]
        ax.annotate("", xy=(nb.x, nb.y), xytext=(na.x, na.y), zorder=6,
                    arrowprops=dict(arrowstyle="-|>", color="navy", lw=1.4, alpha=0.85,
                                    shrinkA=6, shrinkB=6, mutation_scale=13,
                                    connectionstyle="arc3,rad=0.15"))
        if len(tour) <= LABEL_LIMIT:
            mid_x, mid_y = (na.x + nb.x) / 2, (na.y + nb.y) / 2
            ax.text(mid_x, mid_y, str(k), fontsize=7, color="navy", zorder=7,
                    ha="center", va="center",
                    bbox=dict(boxstyle="circle,pad=0.15", fc="white", ec="navy", lw=0.5))
    ax.plot([], [], color="navy", lw=1.4, label="tour")

