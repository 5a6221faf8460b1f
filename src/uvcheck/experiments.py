"""The supplement's Table I: policies of the planning models executed in the world model.

For each of the two tiny maps (P: models/uv_tiny.uvm, partially connected; F:
models/uv_tiny_fc.uvm, fully connected) and each of three time bounds H(α) (α1 = 1;
α1 = α2 = 0.5; α2 = α3 = 0.5; `compiler.alpha`), the baseline and the optimal policies of six
planning models are executed `runs` times in the I-AD-FN world of the same map
(`compiler.controllers`, `compiler.simulator`). Reported per cell: mean ± standard deviation of
the total reward, the exact expected reward of the executed (translated) policy in the world,
the policy model's own optimal value, fallbacks; and per model and bound the two-sided
Kolmogorov–Smirnov p-value between the P and F reward samples (`scipy.stats.ks_2samp`).

A model that does not fit the memory budget (`compiler.guard`) is N/A, with the reason.
Every cell has its own random stream: `numpy.random.SeedSequence([seed, map, bound, row])`,
so cells are independent samples and each is reproducible on its own.
"""
from __future__ import annotations

import csv
import io
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from uvcheck.compiler.variants import WORLD, Variant
from uvcheck.errors import BudgetError, ModelError, UsageError, parameter
from uvcheck.figures import png_bytes
from uvcheck.files import outputs, write_atomic, writing
from uvcheck.shipped import shipped_model

if TYPE_CHECKING:
    from uvcheck.alpha import AlphaBound

__all__ = ["BOUNDS", "MAPS", "ROWS", "SUPPLEMENT", "Cell", "Table1", "format_table1",
           "table1", "table1_csv", "table1_png", "write_table1"]

ROWS = ("Baseline", "I-AD-FN", "I-ST-FN", "S-ST-FN", "I-AD-TSP", "I-ST-TSP", "S-ST-TSP")
BOUNDS = (("α1 = 1", (1.0, 0.0, 0.0)), ("α1 = α2 = 0.5", (0.5, 0.5, 0.0)),
          ("α2 = α3 = 0.5", (0.0, 0.5, 0.5)))
MAPS = (("P", "uv_tiny.uvm"), ("F", "uv_tiny_fc.uvm"))
# the supplement's Table I (mean, std), for the comparison in docs/experiments.md
SUPPLEMENT = {
    ("Baseline", "P"): ((68, 79), (315, 61), (424, 32)),
    ("Baseline", "F"): ((69, 75), (317, 62), (424, 32)),
    ("I-AD-FN", "P"): ((516, 29), (722, 27), (962, 13)),
    ("I-AD-FN", "F"): ((522, 29), (722, 27), None),
    ("I-ST-FN", "P"): ((506, 23), (711, 23), (956, 11)),
    ("I-ST-FN", "F"): ((518, 28), (712, 23), (956, 11)),
    ("S-ST-FN", "P"): ((505, 22), (705, 23), (952, 12)),
    ("S-ST-FN", "F"): ((513, 25), (703, 25), (953, 12)),
    ("I-AD-TSP", "P"): ((513, 31), (720, 25), (960, 13)),
    ("I-AD-TSP", "F"): ((513, 31), (719, 25), (961, 13)),
    ("I-ST-TSP", "P"): ((506, 22), (708, 23), (954, 12)),
    ("I-ST-TSP", "F"): ((505, 20), (707, 22), (955, 11)),
    ("S-ST-TSP", "P"): ((506, 22), (703, 24), (952, 12)),
    ("S-ST-TSP", "F"): ((505, 20), (702, 24), (952, 12)),
}


@dataclass
class Cell:
    """One model on one map at one bound."""

    row: str
    conn: str
    bound: int
    horizon_seconds: float
    horizon_steps: int
    summary: dict | None = None
    rewards: np.ndarray | None = field(default=None, repr=False)
    exact: float | None = None
    policy_value: float | None = None
    fallbacks: int = 0
    reason: str | None = None  # why the cell is N/A
    seconds: float = 0.0


@dataclass
class Table1:
    runs: int
    seed: int
    maps: dict[str, str]
    bounds: dict[tuple[str, int], AlphaBound]  # (conn, bound) -> the horizon used
    cells: dict[tuple[str, str, int], Cell]
    ks: dict[tuple[str, int], float | None]
    seconds: float = 0.0
    own_bounds: dict = field(default_factory=dict)  # (conn, bound) -> each map's own H(α)
    per_map_bounds: bool = False
    rounded_tour: bool = False  # H(α) from the tour's edges rounded up to whole steps
    # (conn, bound) -> reading name -> total rewards of the baseline's runs under it
    baseline_readings: dict = field(default_factory=dict)
    baseline_timeouts: dict = field(default_factory=dict)  # (conn, bound) -> share timed out

    def as_dict(self) -> dict:
        out: dict[str, Any]  # JSON-ready: lists of rows under "cells" and "ks_p_values"
        out = {"runs": self.runs, "seed": self.seed, "maps": self.maps,
               "bounds": [label for label, _ in BOUNDS], "seconds": self.seconds,
               "horizons": {f"{conn} {BOUNDS[b][0]}": {"seconds": v.seconds, "steps": v.steps}
                            for (conn, b), v in self.bounds.items()},
               "cells": [], "ks_p_values": []}
        for cell in self.cells.values():
            s = cell.summary or {}
            out["cells"].append({"model": cell.row, "conn": cell.conn,
                                 "bound": BOUNDS[cell.bound][0],
                                 "horizon_seconds": cell.horizon_seconds,
                                 "horizon_steps": cell.horizon_steps,
                                 "mean": s.get("mean"), "std": s.get("std"),
                                 "min": s.get("min"), "max": s.get("max"),
                                 "exact": cell.exact, "policy_value": cell.policy_value,
                                 "fallbacks": cell.fallbacks, "na": cell.reason})
        for (row, b), p in self.ks.items():
            out["ks_p_values"].append({"model": row, "bound": BOUNDS[b][0], "p": p})
        return out


# A planning model that cannot be built (over the memory budget, or not meaningful for the
# map) makes its cell N/A instead of stopping the table.
_NOT_AVAILABLE = (BudgetError, ModelError)


def rounded_mission(mission):
    """The mission with every travel time rounded up to whole time steps, as the models
    travel (`DurationDist.steps`): its tour's expected seconds are the tour the robot drives.

    >>> from uvcheck.api import load
    >>> fc = load("models/uv_tiny_fc.uvm")
    >>> sorted({s for e in rounded_mission(fc).edges for s in e.travel.seconds})[:3]
    [20.0, 25.0, 30.0]
    """
    from dataclasses import replace

    from uvcheck.compiler.model import DurationDist, seconds_to_steps
    step = mission.time_step
    return replace(mission, edges=tuple(
        replace(e, travel=DurationDist(tuple(seconds_to_steps(s, step) * step
                                             for s in e.travel.seconds), e.travel.probs))
        for e in mission.edges))


# Readings of the baseline's total reward (the supplement does not define its baseline).
BASELINE_READINGS = (
    ("kept", "keeps what it earned before the bound (today's Baseline row)"),
    ("nothing on time-out", "earns nothing in a run the bound cuts off before its tour ends"),
)


def baseline_readings(rewards: np.ndarray, final_tau: np.ndarray, steps: int) -> dict:
    """The baseline's total rewards under each reading of `BASELINE_READINGS`: a run whose
    last action overran the bound (`final_tau` > `steps`) timed out.

    >>> baseline_readings(np.array([300.0, 250.0]), np.array([80, 85]), 84)
    {'kept': array([300., 250.]), 'nothing on time-out': array([300.,   0.])}
    """
    return {"kept": rewards, "nothing on time-out": np.where(final_tau > steps, 0.0, rewards)}


def table1(runs: int = 1000, seed: int = 1, partial: str | Path | None = None,
           full: str | Path | None = None, max_memory: str | int | None = None,
           exact: bool = True, progress: Callable[[str], None] | None = None,
           per_map_bounds: bool = False, rounded_tour: bool = False,
           readings: bool = False) -> Table1:
    """Run the Table I experiment (see the module docstring). The time bounds are H(α) of
    the partially connected map, used on both maps so that they differ only in their
    connectivity; with `per_map_bounds`, each map gets its own H(α) (the fully connected
    map's tour is shorter, so its bounds are too). With `rounded_tour`, H(α) takes the tour
    of the mission with its travel times rounded up to whole steps (`rounded_mission`), the
    tour the models drive; with `readings`, the baseline's runs are also scored under each
    of `BASELINE_READINGS`."""
    from scipy.stats import ks_2samp

    from uvcheck.alpha import AlphaBound
    from uvcheck.api import check_most_runs, load, prepare
    from uvcheck.execution.controllers import Baseline, Controller, TranslatedPolicy
    from uvcheck.execution.evaluate import Executor, exact_value
    from uvcheck.execution.policies import optimal_policy
    from uvcheck.execution.simulator import simulate
    from uvcheck.execution.world import WorldModel

    if runs < 2:
        raise UsageError(f"{parameter('runs')} must be at least 2 (a standard deviation "
                         "needs two)")
    check_most_runs(runs)
    started = time.perf_counter()
    paths = {"P": Path(partial) if partial else shipped_model(MAPS[0][1]),
             "F": Path(full) if full else shipped_model(MAPS[1][1])}
    cells: dict[tuple[str, str, int], Cell] = {}
    missions = {conn: load(paths[conn]) for conn, _ in MAPS}
    own = {(conn, b): _own_bound(missions[conn], alpha, max_memory, rounded_tour)
           for conn, _ in MAPS for b, (_, alpha) in enumerate(BOUNDS)}
    jobs = {}
    bounds: dict[tuple[str, int], AlphaBound] = {}
    for (conn, b) in own:
        used = own[(conn, b)] if per_map_bounds else own[("P", b)]
        jobs[(conn, b)] = prepare(missions[conn], horizon=used.seconds,
                                  max_memory=max_memory)
        bounds[(conn, b)] = AlphaBound(used.alpha, used.tour_seconds, used.service_seconds,
                                       used.seconds, jobs[(conn, b)].horizon_steps)
    scored: dict[tuple[str, int], dict] = {}
    timeouts: dict[tuple[str, int], float] = {}
    for conn_index, (conn, _) in enumerate(MAPS):
        mission = missions[conn]
        for b, (label, _) in enumerate(BOUNDS):
            bound, job = bounds[(conn, b)], jobs[(conn, b)]
            steps, budget = job.horizon_steps, job.max_memory
            if progress:
                progress(f"{conn} {label}: {bound.seconds:g} s = {steps} steps (this map's "
                         f"own H(alpha): {own[(conn, b)].seconds:g} s)")
            # the I-AD-FN model is the world and a planning model: build it once
            world_error: BudgetError | ModelError | None = None
            world_policy = None
            try:
                world_policy = optimal_policy(mission, steps, WORLD, budget)
                world = WorldModel.of(mission, steps, WORLD, budget, world_policy.compiled)
            except _NOT_AVAILABLE as err:
                world_error = err
                world = WorldModel.of(mission, steps, WORLD, budget)
            for r, row in enumerate(ROWS):
                clock = time.perf_counter()
                cell = Cell(row, conn, b, bound.seconds, steps)
                cells[(row, conn, b)] = cell
                controller: Controller
                try:
                    if row == "Baseline":
                        controller = Baseline(world)
                    else:
                        variant = Variant.parse(row)
                        if variant == WORLD:
                            if world_policy is None:
                                assert world_error is not None  # the world failed to build
                                raise world_error
                            policy = world_policy
                        else:
                            policy = optimal_policy(mission, steps, variant, budget)
                        cell.policy_value = policy.value
                        controller = TranslatedPolicy(world, policy)
                except _NOT_AVAILABLE as err:
                    cell.reason = err.message
                    if progress:
                        progress(f"  {row:<9} N/A: {cell.reason}")
                    continue
                rng = np.random.default_rng(np.random.SeedSequence([seed, conn_index, b, r]))
                sim = simulate(world.arrays, Executor(controller), runs, rng)
                cell.rewards = sim.rewards
                cell.summary = sim.summary()
                if readings and row == "Baseline":
                    scored[(conn, b)] = baseline_readings(sim.rewards, sim.final_tau, steps)
                    timeouts[(conn, b)] = float(np.mean(sim.final_tau > steps))
                cell.fallbacks = int(sim.fallbacks.sum())
                if exact and world_error is None:
                    cell.exact = exact_value(controller)
                cell.seconds = time.perf_counter() - clock
                if progress:
                    s = cell.summary
                    extra = f"  exact {cell.exact:.2f}" if cell.exact is not None else ""
                    progress(f"  {row:<9} {s['mean']:7.2f} ± {s['std']:6.2f}{extra}  "
                             f"({cell.seconds:.1f} s)")
    ks: dict[tuple[str, int], float | None] = {}
    for row in ROWS:
        for b in range(len(BOUNDS)):
            p, f = cells[(row, "P", b)], cells[(row, "F", b)]
            if p.rewards is None or f.rewards is None:
                ks[(row, b)] = None
            else:
                with warnings.catch_warnings():  # scipy may switch from exact to asymp
                    warnings.simplefilter("ignore", RuntimeWarning)
                    ks[(row, b)] = float(ks_2samp(p.rewards, f.rewards).pvalue)
    return Table1(runs, seed, {k: str(v) for k, v in paths.items()}, bounds, cells, ks,
                  time.perf_counter() - started, own, per_map_bounds, rounded_tour, scored,
                  timeouts)


# `uvcheck experiment table1 --generated`: the maps whose tasks `uv generate` regenerates
GENERATED_MAPS = (("P", "uv_tiny.uvm"), ("F", "uv_tiny_shortcuts.uvm"))


def in_process_only(workers: int | None, scheduler: str | None) -> None:
    """The generated table runs here: its bounds (of the rounded tour) and readings are
    not the shipped sweep's."""
    if workers is not None or scheduler is not None:
        raise UsageError("--generated runs in this process: leave out --workers and "
                         "--scheduler")


def generate_maps(out_dir: str | Path, robot: str | Path | None = None,
                  amcl: str | Path | None = None, partial: str | Path | None = None,
                  full: str | Path | None = None, seed: int = 1, samples: int = 2000,
                  progress: Callable[[str], None] | None = None) -> dict[str, Path]:
    """Algorithm 1 for both tiny maps: `uv generate` with `robot` and `amcl` (default the
    shipped robot.toml and amcl_samples.csv) on P (uv_tiny.uvm) and F (uv_tiny_shortcuts.uvm),
    writing `out_dir`/table1_P.uvm and table1_F.uvm; returns their paths by map."""
    from uvcheck.uv.generate import generate
    out_dir = Path(out_dir)
    with writing(out_dir):
        out_dir.mkdir(exist_ok=True)  # the folder asked for (not its parents)
    given = {"P": partial, "F": full}
    paths, notes = {}, []
    with writing(out_dir), outputs():  # both maps, or neither
        for conn, name in GENERATED_MAPS:
            chosen = given[conn]
            source = Path(chosen) if chosen else shipped_model(name)
            paths[conn] = out_dir / f"table1_{conn}.uvm"
            library = generate(robot or shipped_model("robot.toml"),
                               amcl or shipped_model("amcl_samples.csv"), source, paths[conn],
                               seed=seed, samples=samples)
            means = ", ".join(f"{name} {d.mean():.1f} s" for name, d in
                              zip(library.difficulty.names, library.durations))
            notes.append(f"{conn}: {source} -> {paths[conn]} (mean level-1 durations {means})")
    for note in notes:  # once the maps are written
        if progress:
            progress(note)
    return paths


def _own_bound(mission, alpha, max_memory, rounded_tour: bool):
    """The map's own H(α): of its tour in seconds, or of its tour rounded to steps."""
    from uvcheck.alpha import alpha_bound
    from uvcheck.api import prepare
    if rounded_tour:
        return alpha_bound(rounded_mission(mission), alpha)
    bound = prepare(mission, alpha=alpha, max_memory=max_memory).alpha
    assert bound is not None  # prepared with an alpha
    return bound


# ---- output ------------------------------------------------------------------------------
def _pvalue(p: float | None) -> str:
    if p is None:
        return "N/A"
    return f"{p:.2g}" if p >= 1e-3 else f"{p:.1e}"


def format_table1(result: Table1) -> str:
    """The table in the supplement's layout, the KS p-values and the exact values."""
    labels = [label for label, _ in BOUNDS]
    width = 16
    head = f"{'Model':<10}{'Conn':<6}" + "".join(f"{label:<{width}}" for label in labels)
    which = ("each map's own H(alpha)" if result.per_map_bounds
             else "H(alpha) of map P on both maps")
    if result.rounded_tour:
        which += " (tour with travel times rounded up to whole steps)"
    lines = [f"Total reward over {result.runs} executions in the I-AD-FN world of each map "
             f"(mean ± std), seed {result.seed}; bounds: {which}", "", head, "-" * len(head)]
    for conn, _ in MAPS:
        horizons = [result.bounds[(conn, b)] for b in range(len(BOUNDS))]
        lines.append(f"{'horizon' if conn == 'P' else '':<10}{conn:<6}" + "".join(
            f"{f'{h.seconds:g} s ({h.steps})':<{width}}" for h in horizons))
    notes = []
    for row in ROWS:
        for conn, _ in MAPS:
            parts = []
            for b in range(len(BOUNDS)):
                cell = result.cells[(row, conn, b)]
                if cell.summary is None:
                    notes.append(f"N/A {row} {conn} {labels[b]}: {cell.reason}")
                    parts.append(f"{'N/A':<{width}}")
                else:
                    text = f"{cell.summary['mean']:.0f} ± {cell.summary['std']:.0f}"
                    parts.append(f"{text:<{width}}")
            lines.append(f"{row if conn == 'P' else '':<10}{conn:<6}" + "".join(parts))
    lines += ["", "Two-sided Kolmogorov-Smirnov p-value, P vs F",
              f"{'Model':<16}" + "".join(f"{label:<{width}}" for label in labels)]
    for row in ROWS:
        lines.append(f"{row:<16}" + "".join(f"{_pvalue(result.ks[(row, b)]):<{width}}"
                                             for b in range(len(BOUNDS))))
    lines += ["", "Exact expected reward of the executed policy in the world "
              "/ the policy model's own optimal value",
              f"{'Model':<10}{'Conn':<6}" + "".join(f"{label:<{width + 4}}" for label in labels)]
    for row in ROWS:
        for conn, _ in MAPS:
            parts = []
            for b in range(len(BOUNDS)):
                cell = result.cells[(row, conn, b)]
                exact = "N/A" if cell.exact is None else f"{cell.exact:.1f}"
                own = "" if cell.policy_value is None else f" / {cell.policy_value:.1f}"
                parts.append(f"{exact + own:<{width + 4}}")
            lines.append(f"{row if conn == 'P' else '':<10}{conn:<6}" + "".join(parts))
    lines += _readings_lines(result, labels, width)
    fallbacks = sum(c.fallbacks for c in result.cells.values())
    lines += ["", f"fallbacks: {fallbacks} decisions in all cells; "
              f"time: {result.seconds:.0f} s"]
    lines += notes
    return "\n".join(lines)


def _readings_lines(result: Table1, labels, width: int) -> list[str]:
    """The baseline's runs under each reading, side by side (none unless asked for)."""
    if not result.baseline_readings:
        return []
    lines = ["", "Baseline readings (the same runs, scored two ways; mean ± std, and the "
             "share of runs that timed out)",
             f"{'Reading':<22}{'Conn':<6}" + "".join(f"{label:<{width + 6}}" for label in labels)]
    for name, _ in BASELINE_READINGS:
        for conn, _ in MAPS:
            parts = []
            for b in range(len(BOUNDS)):
                scored = result.baseline_readings.get((conn, b))
                if scored is None:
                    parts.append(f"{'N/A':<{width + 6}}")
                    continue
                r = scored[name]
                text = f"{r.mean():.0f} ± {r.std(ddof=1):.0f}"
                if name != "kept":
                    text += f" ({result.baseline_timeouts[(conn, b)]:.0%})"
                parts.append(f"{text:<{width + 6}}")
            lines.append(f"{name if conn == 'P' else '':<22}{conn:<6}" + "".join(parts))
    lines += [f"  {name}: {meaning}" for name, meaning in BASELINE_READINGS]
    return lines


def table1_csv(result: Table1) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["model", "conn", "bound", "alpha", "horizon_seconds", "horizon_steps",
                     "runs", "mean", "std", "sem", "min", "max", "exact", "policy_value",
                     "fallbacks", "ks_p_value_P_vs_F", "na_reason"])
    for (row, conn, b), cell in result.cells.items():
        s = cell.summary or {}
        fmt = lambda v: "" if v is None else f"{v:.6g}" if isinstance(v, float) else v  # noqa
        writer.writerow([row, conn, BOUNDS[b][0], ",".join(f"{a:g}" for a in BOUNDS[b][1]),
                         f"{cell.horizon_seconds:g}", cell.horizon_steps, s.get("runs", ""),
                         fmt(s.get("mean")), fmt(s.get("std")), fmt(s.get("sem")),
                         fmt(s.get("min")), fmt(s.get("max")), fmt(cell.exact),
                         fmt(cell.policy_value), cell.fallbacks,
                         fmt(result.ks[(row, b)]), cell.reason or ""])
    return out.getvalue()


def _png(figure) -> bytes:
    """The experiments' figures: 120 dpi, cropped to what is drawn."""
    return png_bytes(figure, dpi=120, bbox_inches="tight")


def table1_png(result: Table1) -> bytes:
    """Grouped bars: one panel per bound, the models on the x axis, P and F side by side,
    error bars one standard deviation. Each panel's axis starts just below its lowest bar,
    not at 0: from 0 the models' differences, a few percent, were invisible."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(BOUNDS), figsize=(15, 4.6), sharey=False)
    x = np.arange(len(ROWS))
    for b, ax in enumerate(axes):
        for k, (conn, color) in enumerate((("P", "#4878a8"), ("F", "#e0913a"))):
            cells = [result.cells[(row, conn, b)] for row in ROWS]
            means = [c.summary["mean"] if c.summary else np.nan for c in cells]
            stds = [c.summary["std"] if c.summary else 0.0 for c in cells]
            ax.bar(x + (k - 0.5) * 0.38, means, 0.38, yerr=stds, capsize=3, color=color,
                   label=conn)
            for i, c in enumerate(cells):
                if c.summary is None:
                    ax.text(x[i] + (k - 0.5) * 0.38, 0.02, "N/A", rotation=90,
                            ha="center", va="bottom", fontsize=8,
                            transform=ax.get_xaxis_transform())
        ax.set_ylim(*_reward_range(result, b))
        bound = result.bounds[("P", b)]
        ax.set_title(f"{BOUNDS[b][0]}  (P: {bound.seconds:g} s, "
                     f"F: {result.bounds[('F', b)].seconds:g} s)", fontsize=10)
        ax.set_xticks(x, ROWS, rotation=35, ha="right", fontsize=9)
        ax.grid(axis="y", alpha=0.3)
        if b == 0:
            ax.set_ylabel("total reward (mean ± std; the axis not from 0)")
            ax.legend(title="map", fontsize=8)
    fig.suptitle(f"Table I: {result.runs} executions per bar in the I-AD-FN world", fontsize=11)
    return _png(fig)


def _reward_range(result: Table1, b: int) -> tuple[float, float]:
    """The y range of bound `b`'s panel: its bars' mean ± std, with a margin of a tenth."""
    summaries = [c.summary for (_, _, bound), c in result.cells.items()
                 if bound == b and c.summary]
    if not summaries:
        return 0.0, 1.0
    low = min(s["mean"] - s["std"] for s in summaries)
    high = max(s["mean"] + s["std"] for s in summaries)
    margin = 0.1 * (high - low) or 1.0
    return max(0.0, low - margin), high + margin


def write_table1(result: Table1, out_dir: str | Path) -> tuple[Path, Path]:
    """table1.csv and table1.png in `out_dir`, published together (both new, or both as
    they were)."""
    out_dir = Path(out_dir)
    with writing(out_dir):
        out_dir.mkdir(exist_ok=True)  # the folder asked for (not its parents)
    csv_text, png = table1_csv(result), table1_png(result)
    with writing(out_dir), outputs():
        csv_path = write_atomic(out_dir / "table1.csv", csv_text)
        png_path = write_atomic(out_dir / "table1.png", png)
    return csv_path, png_path
