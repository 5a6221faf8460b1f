"""Draw a map as a PNG: edges, nodes, task locations coloured by mean difficulty, a tour.

Uses matplotlib's Agg canvas directly (no pyplot, no display, no global backend state).
Nodes at the same place (the two sides of a row, a dock and its approach) are drawn a
little apart on a small ring around it, with a line to the true place, so none hides
another; labels near the right or top edge are written towards the inside.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle
from mpl_toolkits.axes_grid1 import make_axes_locatable

from uvcheck.errors import MapError
from uvcheck.figures import png_bytes
from uvcheck.files import write_atomic

from .model import TopoMap

CMAP = "RdYlGn_r"        # green = easy, red = hard, readable for most colour vision
LABEL_LIMIT = 60         # name nodes only on maps small enough to stay legible,
WAYPOINT_LABEL_LIMIT = 15  # and plain waypoints only on very small ones;
TASK_LABEL_LIMIT = 20    # the stops of a few tasks are named on a map of any size
ZOOM_SHARE = 0.25        # a tour within a quarter of the map's span gets a panel of its own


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
    fig = map_figure(m, difficulty=difficulty, levels=levels, tour=tour, title=title)
    return write_atomic(out, png_bytes(fig, bbox_inches="tight", pad_inches=0.15))


def map_figure(m: TopoMap, *, difficulty: dict[str, float] | None = None,
               levels: tuple[str, ...] = ("low", "medium", "high"),
               tour: list[str] | None = None, title: str | None = None) -> Figure:
    """The figure ``plot_map`` writes."""
    unplaced = [n.name for n in m.nodes.values() if not np.isfinite([n.x, n.y]).all()]
    if unplaced:
        raise MapError("cannot draw nodes without coordinates (node NAME at (X, Y);): "
                       + ", ".join(unplaced))
    drawn = _spread(m)
    region = _tour_region(drawn, tour) if tour else None
    width, height = _figsize(m)
    fig = Figure(figsize=(width + (height if region else 0), height), dpi=110)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 2, 1) if region else fig.add_subplot()
    _draw_edges(ax, drawn)
    _draw_nodes(ax, fig, drawn, difficulty or {}, levels, named=region is None)
    _draw_leaders(ax, m, drawn)
    if tour:
        _draw_tour(ax, drawn, tour, numbered=region is None)
    _frame(ax, title or m.name)
    _legend(ax)
    if region:  # the tour is lost in a large map: its stops, named and numbered, beside it
        zoom = fig.add_subplot(1, 2, 2)
        _draw_edges(zoom, drawn)
        _draw_nodes(zoom, fig, drawn, difficulty or {}, levels, named=True, bar=False)
        _draw_tour(zoom, drawn, tour or [], numbered=True)
        _frame(zoom, "the tour, enlarged")
        zoom.set_xlim(region[0], region[1])
        zoom.set_ylim(region[2], region[3])
        ax.add_patch(Rectangle((region[0], region[2]), region[1] - region[0],
                               region[3] - region[2], fill=False, ec="navy", lw=0.8,
                               ls="--", zorder=8))
    return fig


def _frame(ax, title: str) -> None:
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, pad=26, parse_math=False)
    ax.margins(x=0.1, y=0.08)


def _as_text(label: str) -> str:
    """A legend label drawn as written: a `$` would start matplotlib's mathematics (and a
    name such as `a$\\frac{$` fail to parse); legends take no parse_math."""
    return label.replace("$", r"\$")


def _tour_region(m: TopoMap, tour: list[str]) -> tuple[float, float, float, float] | None:
    """(x0, x1, y0, y1) around the tour's stops, square, if the tour spans less than
    `ZOOM_SHARE` of the map (its arrows and numbers would overlap at the map's scale);
    None otherwise."""
    stops = m.coordinates([name for name in tour if name in m.nodes])
    everything = m.coordinates()
    if len(stops) < 2:
        return None
    span = float(np.ptp(stops, axis=0).max())
    whole = float(np.ptp(everything, axis=0).max())
    if whole <= 0 or span >= ZOOM_SHARE * whole:
        return None
    centre = (stops.min(axis=0) + stops.max(axis=0)) / 2
    half = 0.75 * span + 0.02 * whole  # the stops' names fit inside
    return centre[0] - half, centre[0] + half, centre[1] - half, centre[1] + half


def coincident_groups(m: TopoMap, tolerance: float) -> list[list[str]]:
    """Groups of two or more nodes at one place: their coordinates round to the same point
    of a ``tolerance``-metre grid.

    >>> m = TopoMap("m"); m.add_node("a", 0, 0); m.add_node("b", 0, 0.001)
    >>> m.add_node("c", 5, 0); coincident_groups(m, 0.01)
    [['a', 'b']]
    """
    names = list(m.nodes)
    if not names:
        return []
    xy = m.coordinates(names)
    grid = np.round(xy / max(tolerance, 1e-12)).astype(np.int64)
    _, first, label = np.unique(grid, axis=0, return_index=True, return_inverse=True)
    groups: dict[int, list[str]] = {}
    for name, group in zip(names, label.ravel()):
        groups.setdefault(int(group), []).append(name)
    return [g for _, g in sorted(groups.items(), key=lambda kv: first[kv[0]]) if len(g) > 1]


def _spread(m: TopoMap) -> TopoMap:
    """A copy of ``m`` whose coincident nodes sit on a ring around their place (radius
    1.5 % of the map's span), in map order from the top, clockwise."""
    span = float(np.ptp(m.coordinates(), axis=0).max()) if len(m.nodes) > 1 else 1.0
    radius = 0.015 * (span or 1.0)
    groups = coincident_groups(m, radius / 3)
    if not groups:
        return m
    moved = {}
    for group in groups:
        centre = m.nodes[group[0]]
        for k, name in enumerate(group):
            angle = np.pi / 2 - 2 * np.pi * k / len(group)
            moved[name] = (centre.x + radius * np.cos(angle), centre.y + radius * np.sin(angle))
    drawn = TopoMap(m.name, edges=m.edges, start=m.start, tasks=m.tasks)
    for node in m.nodes.values():
        drawn.add_node(node.name, *moved.get(node.name, (node.x, node.y)))
    return drawn


def _draw_leaders(ax, m: TopoMap, drawn: TopoMap) -> None:
    """A hairline from each moved node to where it really is."""
    for name, node in m.nodes.items():
        at = drawn.nodes[name]
        if (at.x, at.y) != (node.x, node.y):
            ax.plot([node.x, at.x], [node.y, at.y], color="0.3", lw=0.5, zorder=2.5)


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


def _draw_nodes(ax, fig, m: TopoMap, difficulty, levels, named: bool = True,
                bar: bool = True) -> None:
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
        if bar:  # a bar as tall as the (equal-aspect) axes, not as the figure
            cax = make_axes_locatable(ax).append_axes("right", size=0.18, pad=0.15)
            colours = fig.colorbar(sc, cax=cax, ticks=range(len(levels)))
            colours.ax.set_yticklabels(levels)
            colours.set_label("mean difficulty")
    if unknown:
        xy = m.coordinates(unknown)
        ax.scatter(xy[:, 0], xy[:, 1], s=70, color="white", edgecolors="black", zorder=3,
                   label="task location" if not known else "task (difficulty unknown)")
    if m.start in m.nodes:
        s = m.nodes[m.start]
        ax.scatter([s.x], [s.y], marker="*", s=260, color="royalblue", edgecolors="black",
                   zorder=4, label=_as_text(f"start ({m.start})"))
    stops = tasks + ([m.start] if m.start is not None else [])
    names = [] if not named else (
        list(m.nodes) if len(m.nodes) <= WAYPOINT_LABEL_LIMIT
        else stops if len(m.nodes) <= LABEL_LIMIT or len(tasks) <= TASK_LABEL_LIMIT else [])
    xy = m.coordinates()
    low, high = xy.min(axis=0), xy.max(axis=0)
    for name in names:
        n = m.nodes[name]
        right, top = _near_edge(n.x, low[0], high[0]), _near_edge(n.y, low[1], high[1])
        ax.annotate(n.name, (n.x, n.y), xytext=(-5 if right else 5, -5 if top else 5),
                    textcoords="offset points", ha="right" if right else "left",
                    va="top" if top else "bottom", fontsize=7, color="0.15", zorder=5,
                    annotation_clip=False, parse_math=False)


def _near_edge(value: float, low: float, high: float) -> bool:
    """In the last sixth of the range: a label there is written towards the inside."""
    return high > low and value > high - (high - low) / 6


def _legend(ax) -> None:
    """One legend row above the map, clear of the axis labels."""
    ax.legend(loc="lower left", bbox_to_anchor=(0, 1.0), ncol=5, fontsize=8, frameon=False,
              borderaxespad=0.2, markerscale=0.6)


def _draw_tour(ax, m: TopoMap, tour: list[str], numbered: bool = True) -> None:
    """Straight arrows from stop to stop, numbered, slightly curved to keep them apart."""
    for k, (a, b) in enumerate(zip(tour, tour[1:]), start=1):
        na, nb = m.nodes[a], m.nodes[b]
        ax.annotate("", xy=(nb.x, nb.y), xytext=(na.x, na.y), zorder=6,
                    arrowprops=dict(arrowstyle="-|>", color="navy", lw=1.4, alpha=0.85,
                                    shrinkA=6, shrinkB=6, mutation_scale=13,
                                    connectionstyle="arc3,rad=0.15"))
        if numbered and len(tour) <= LABEL_LIMIT:
            mid_x, mid_y = (na.x + nb.x) / 2, (na.y + nb.y) / 2
            ax.text(mid_x, mid_y, str(k), fontsize=7, color="navy", zorder=7,
                    ha="center", va="center",
                    bbox=dict(boxstyle="circle,pad=0.15", fc="white", ec="navy", lw=0.5))
    ax.plot([], [], color="navy", lw=1.4, label="tour")

