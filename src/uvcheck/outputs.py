"""Every file a check or a simulation writes: the PRISM export, the value-against-horizon
curve (CSV or PNG), the Pareto fronts (PNG), the histogram of simulated rewards (PNG) and
policy files. Each is written atomically (`uvcheck.files`), never half; the command line
names each file it wrote.

The checks of an output's name come before any work (`check_curve`, `check_pareto`), so a
wrong name stops the command at once, not after the solve.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

from uvcheck.compiler import model as m
from uvcheck.errors import ModelError, UsageError, parameter
from uvcheck.figures import png_bytes
from uvcheck.files import outputs, write_atomic, write_output, writing

if TYPE_CHECKING:
    import numpy as np

    from uvcheck.api import CheckResult, Job, SimulationReport

__all__ = ["CURVE_FORMATS", "check_curve", "check_pareto", "csv_field", "curve_png",
           "histogram_png", "pareto_png", "prism_paths", "reward_bins", "write_curve",
           "write_histogram", "write_pareto", "write_policy", "write_prism"]

CURVE_FORMATS = (".csv", ".png")
MAX_HISTOGRAM_BARS = 1000  # one bar per reward value up to this many, else 60 bins


def csv_field(text: str) -> str:
    """A CSV field: quoted (its quotes doubled) where it holds a comma, a quote or a newline.

    >>> csv_field('R{"reward"}max=? [ F "end" ]')
    '"R{""reward""}max=? [ F ""end"" ]"'
    """
    return '"' + text.replace('"', '""') + '"' if any(c in text for c in ',"\n') else text


# ---- the PRISM export --------------------------------------------------------------------
def write_prism(source: CheckResult | Job, path: str | Path) -> tuple[Path, Path]:
    """Write the MDP of a checked result (or of a job, compiled for this) in the PRISM
    language to `path` and its properties to `path` with the suffix .props (`m.prism` and
    `m.props`), both or neither; returns the two paths."""
    from uvcheck.api import Job
    if isinstance(source, Job):  # the export is text: it needs the space, not the build
        from uvcheck.compiler.build import planning_space
        space, steps = planning_space(source.mission, source.variant)[0], source.horizon_steps
    else:
        space, steps = source.compiled.space, source.compiled.horizon_steps
    model_text, props_text = space.export_prism(steps, source.properties)
    model_path, props_path = prism_paths(path)
    with writing(model_path), outputs():
        return write_atomic(model_path, model_text), write_atomic(props_path, props_text)


def prism_paths(path: str | Path) -> tuple[Path, Path]:
    """The model and the properties file `write_prism` writes for `path`.

    >>> [str(p) for p in prism_paths("out/m.prism")]
    ['out/m.prism', 'out/m.props']
    """
    path = Path(path)
    return path, path.with_suffix(".props")


# ---- the value against the time bound ------------------------------------------------------
def check_curve(path: str | Path, properties: tuple[m.AnyProperty, ...]) -> None:
    """Before any work: a curve file that can be written, for properties that have one."""
    from uvcheck.compiler.labels import curve_obstacle
    if Path(path).suffix.lower() not in CURVE_FORMATS:
        raise UsageError(f"{parameter('curve')} writes a .csv table or a .png picture, not "
                         f"{str(path)!r}")
    for prop in properties:
        reason = curve_obstacle(prop)
        if reason is not None:
            raise ModelError(f"{parameter('curve')}: the sweep gives no value against the "
                             f"horizon for {prop.text!r}: {reason}; check it with "
                             f"{parameter('horizon')} at each bound instead", prop.pos)


def write_curve(path: str | Path, result: CheckResult) -> Path:
    """Each answered property's optimal value for every horizon 0..H (`CheckResult.curves`)
    as a CSV table (`horizon_steps,horizon_seconds,<property>...`) or a PNG picture."""
    curves = result.curves
    steps = range(result.horizon_steps + 1)
    seconds = [h * result.mission.time_step for h in steps]
    path = Path(path)
    if path.suffix.lower() == ".png":
        units = {name: unit_of(prop) for name in curves
                 if isinstance(prop := result.answers[name].prop, m.Property)}
        return write_output(path, curve_png(seconds, curves, units, result.mission.name))
    header = ",".join(["horizon_steps", "horizon_seconds", *map(csv_field, curves)])
    rows = [",".join([str(h), repr(float(seconds[h])),
                      *("inf" if math.isinf(v[h]) else repr(float(v[h]))
                        for v in curves.values())]) for h in steps]
    return write_output(path, "\n".join([header, *rows]) + "\n")


def unit_of(prop: m.Property) -> str:
    """What a property's value measures: a probability, or a reward structure's reward."""
    from uvcheck.vocabulary import QueryKind
    return "probability" if prop.kind is QueryKind.PROBABILITY else f'reward "{prop.reward}"'


def curve_png(seconds, curves: dict[str, np.ndarray], units: dict[str, str],
              title: str) -> bytes:
    """Value against the time bound, one panel per unit (a probability and a reward never
    share an axis), one line per property; infinite values are left out."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    panels = list(dict.fromkeys(units[name] for name in curves)) or ["value"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 3 + 1.6 * len(panels)),
                             sharex=True, squeeze=False)
    for ax, unit in zip(axes[:, 0], panels):
        for name, values in curves.items():
            if units[name] == unit:
                ax.step(seconds, np.where(np.isinf(values), np.nan, values), where="post",
                        label=name)
        ax.set_ylabel(f"optimal {unit}" if unit != "value" else "optimal value")
        if unit == "probability":
            ax.set_ylim(-0.02, 1.02)
        ax.legend(fontsize=8)
    axes[-1, 0].set_xlabel("time bound (s)")
    axes[0, 0].set_title(f"{title}: value against the time bound", fontsize=10)
    return png_bytes(fig, dpi=110, bbox_inches="tight")


# ---- Pareto fronts -----------------------------------------------------------------------
def check_pareto(path: str | Path, properties: tuple[m.AnyProperty, ...]) -> None:
    """Before any work: a .png name, and a multi(...) query with a front to draw."""
    if Path(path).suffix.lower() != ".png":
        raise UsageError(f"{parameter('pareto')} draws a .png picture, not {str(path)!r}")
    if not any(_is_front(p) for p in properties):
        raise UsageError(f"{parameter('pareto')} draws the front of a multi(...) query whose "
                         "objectives are all =?, and there is none")


def _is_front(prop: m.AnyProperty) -> bool:
    return isinstance(prop, m.MultiProperty) and all(o.threshold is None
                                                     for o in prop.objectives)


def write_pareto(path: str | Path, result: CheckResult) -> Path:
    return write_output(path, pareto_png(result))


def pareto_png(result: CheckResult) -> bytes:
    return png_bytes(pareto_figure(result), dpi=110, bbox_inches="tight")


FRONT_COLOUR = "#4878a8"


def pareto_figure(result: CheckResult):
    """The Pareto fronts of `result`'s multi-objective properties, side by side. Of two
    objectives: the vertices (deterministic policies) and the segments between them (their
    mixtures). Of k >= 3: the matrix of the k(k-1)/2 pairwise projections (objective i
    against objective j below the diagonal), each with the vertices as points and the edges
    of their projected hull, the projection of the set of mixtures; the objectives' texts
    and units in a key where the upper triangle would be."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fronts = [(answer, len(answer.prop.objectives)) for answer in result.answers.values()
              if answer.pareto and isinstance(answer.prop, m.MultiProperty)]
    widths = [6.0 if k == 2 else 3.2 * (k - 1) for _, k in fronts]
    heights = [4.5 if k == 2 else w for (_, k), w in zip(fronts, widths)]
    fig = plt.figure(figsize=(sum(widths), max(heights)))
    panels = fig.subfigures(1, len(fronts), width_ratios=widths, squeeze=False)[0]
    for panel, (answer, k) in zip(panels, fronts):
        if k == 2:
            _plane_front(panel.subplots(), answer, result.mission.name)
        else:
            _projected_front(panel, answer, result.mission.name)
    return fig


def _plane_front(ax, answer, name: str) -> None:
    xs = [v.values[0] for v in answer.front]
    ys = [v.values[1] for v in answer.front]
    ax.plot(xs, ys, "-o", color=FRONT_COLOUR, ms=4)
    ax.set_xlabel(answer.prop.objectives[0].text)
    ax.set_ylabel(answer.prop.objectives[1].text)
    ax.set_title(f"{name}: Pareto front, {_vertices(len(xs))}", fontsize=10)
    ax.grid(alpha=0.3)


def _projected_front(panel, answer, name: str) -> None:
    """The pairwise projections of a front of three or more objectives (`pareto_figure`)."""
    import numpy as np

    objectives = answer.prop.objectives
    k = len(objectives)
    points = np.array([v.values for v in answer.front], dtype=float)
    axes = panel.subplots(k - 1, k - 1, squeeze=False)
    for row in range(k - 1):
        for col in range(k - 1):
            ax = axes[row, col]
            x, y = col, row + 1
            if x >= y:
                ax.set_axis_off()
                continue
            hull = convex_hull_2d(points[:, [x, y]])
            ax.plot(*np.vstack([hull, hull[:1]]).T, "-", color=FRONT_COLOUR, lw=1.2,
                    alpha=0.8, label="projected hull")
            ax.plot(points[:, x], points[:, y], "o", color="#c44e52", ms=4, label="vertices")
            for axis, i in ((ax.xaxis, x), (ax.yaxis, y)):
                axis.set_label_text(f"{i + 1}: {unit_of(objectives[i])}", fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
            if row < k - 2:
                ax.set_xlabel("")
            if col > 0:
                ax.set_ylabel("")
    key = "\n".join([*(f"{i + 1}: {o.text}" for i, o in enumerate(objectives)), "",
                     "points: the vertices (deterministic policies)",
                     "lines: their projected hull (the mixtures')"])
    axes[0, 1].text(0.05, 1.0, key, ha="left", va="top", fontsize=8,
                    transform=axes[0, 1].transAxes)
    panel.suptitle(f"{name}: Pareto front of {k} objectives, {_vertices(len(points))} "
                   "(pairwise projections)", fontsize=10)


def _vertices(count: int) -> str:
    return f"{count} vertex" if count == 1 else f"{count} vertices"


def convex_hull_2d(points):
    """The convex hull of 2-D points, counter-clockwise from the lowest-leftmost, without
    collinear points (Andrew's monotone chain; one point, or a segment's two ends, where
    the points span no area).

    >>> convex_hull_2d([[0, 0], [1, 1], [2, 0], [1, 0], [1, 0.5]]).tolist()
    [[0.0, 0.0], [2.0, 0.0], [1.0, 1.0]]
    """
    import numpy as np

    unique = np.unique(np.asarray(points, dtype=float), axis=0)  # sorted by x, then y
    if len(unique) <= 2:
        return unique

    def chain(ordered):
        out: list = []
        for p in ordered:
            while len(out) >= 2 and _turn(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(chain(unique) + chain(unique[::-1]))


def _turn(a, b, c) -> float:
    """> 0 where a → b → c turns left (counter-clockwise)."""
    return float((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))


# ---- simulations and policies ------------------------------------------------------------
def reward_bins(rewards) -> list[float] | int:
    """The histogram bins of total rewards: where the rewards lie on a grid (sums of level
    rewards, e.g. multiples of 30), one bin per grid value, so that no bin holds two
    distinct rewards; otherwise (or beyond MAX_HISTOGRAM_BARS values) 60 bins.

    >>> reward_bins([0.0, 30.0, 90.0])
    [-15.0, 15.0, 45.0, 75.0, 105.0]
    """
    import numpy as np
    distinct = np.unique(np.asarray(rewards, dtype=float))
    if distinct.size < 2:
        return [float(distinct[0]) - 0.5, float(distinct[0]) + 0.5] if distinct.size else 1
    step = float(np.min(np.diff(distinct)))
    cells = (distinct - distinct[0]) / step
    on_grid = bool(np.allclose(cells, np.round(cells), rtol=0, atol=1e-6))
    if not on_grid or cells[-1] > MAX_HISTOGRAM_BARS:
        return 60
    count = int(round(cells[-1])) + 1
    return (distinct[0] + step * (np.arange(count + 1) - 0.5)).tolist()


def histogram_png(report: SimulationReport) -> bytes:
    """A histogram of the total rewards of a `SimulationReport` (with mean and exact)."""
    import matplotlib
    import numpy as np
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rewards = np.asarray(report.rewards, dtype=float)
    fig, ax = plt.subplots(figsize=(7, 4))
    bins = reward_bins(rewards)
    if isinstance(bins, list):  # one bar per reward value
        ax.hist(rewards, bins=bins, color="#4878a8", rwidth=0.85)
    else:
        ax.hist(rewards, bins=bins, color="#4878a8", edgecolor="white")
    s = report.summary
    ax.axvline(s["mean"], color="black", lw=1.2, label=f"mean {s['mean']:.1f}")
    if report.exact is not None:
        ax.axvline(report.exact, color="#c03030", lw=1.2, ls="--",
                   label=f"exact {report.exact:.1f}")
    ax.set_xlabel("total reward")
    ax.set_ylabel("executions")
    ax.set_title(f"{report.mission.name}: {report.controller} in {report.world}, "
                 f"{report.horizon_seconds:g} s, {s['runs']} runs", fontsize=10)
    ax.legend(fontsize=8)
    return png_bytes(fig, dpi=120, bbox_inches="tight")


def write_histogram(path: str | Path, report: SimulationReport) -> Path:
    return write_output(path, histogram_png(report))


def write_policy(path: str | Path, policy) -> int:
    """Write a policy file (CSV, or JSON for a .json name) atomically; returns its rows."""
    from uvcheck.execution.controllers import SearchedPolicy
    from uvcheck.execution.policy_file import format_of, policy_text, searched_policy_text
    text, rows = (searched_policy_text if isinstance(policy, SearchedPolicy)
                  else policy_text)(policy, format_of(path))
    write_output(path, text)
    return rows
