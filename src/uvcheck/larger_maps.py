"""The experiment the supplement could not run: free navigation (FN) against the fixed tour
(TSP) on larger maps (`uvcheck experiment larger-maps`; docs/experiments.md).

Maps: seeded library floors (`uvcheck.maps.generate_floor`) and the imported STRANDS library
(`models/maps/strands_library.tmap2.yaml`), each with the UV service of
`models/uv_distributions.uvm` and `uvcheck maps generate`'s seeded per-location difficulty;
a map with fewer task locations than asked is left out, with the reason. Per map, number of
tasks and Table I bound H(α) (each map its own), the optimal policies of I-AD, I-ST and S-ST
with each navigation are executed `runs` times in the I-AD-FN world (`uvcheck.api.simulate`,
the reachable layout where the policy model is the world), with the exact expected reward of
each executed policy where the world, on its reachable layout, fits the budget, and the
two-sided Kolmogorov-Smirnov test between the FN and TSP samples. A policy model beyond the
memory budget is out of reach: its row keeps the guard's message (reachable configurations
met and memory needed). Where I-AD-FN is out of reach, the bounded engine
(`uvcheck.bounded.certify`) gives its certified interval [L, U] on the I-AD-FN optimum
instead (an `uvcheck.answers.Answer` whose bounds say how each was obtained), L the exact
world value of the tour policy or better, so that FN − TSP lies in [L − TSP, U − TSP].
Maps of more than ALL_BOUNDS_UP_TO task locations (the 100-location floor) are run at the
shortest bound, α1 = 1, only.
Cell streams: `numpy.random.SeedSequence([seed, map, bound, row])`.
"""
from __future__ import annotations

import csv
import io
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from uvcheck.errors import BudgetError, ModelError
from uvcheck.files import outputs, write_atomic, writing

if TYPE_CHECKING:
    from uvcheck.answers import Answer

SIZES = (10, 15, 20, 30, 40)
# below the sizes asked for: where free navigation still fits, so that the gap has points
SMALL_SIZES = (5, 8)
# beyond them, for the bounded engine: the longer bounds would add hours for the same answer
WIDE_SIZES = (100,)
ALL_BOUNDS_UP_TO = 40  # larger maps are run at the shortest bound (α1 = 1) only
BOUNDED_ROW = "I-AD-FN"  # the one planning model the bounded engine certifies
FAMILIES = ("I-AD", "I-ST", "S-ST")
ROWS = tuple(f"{family}-{nav}" for family in FAMILIES for nav in ("FN", "TSP"))
FLOOR_SEED = 1
STRANDS = "strands_library.tmap2.yaml"


@dataclass
class MapCase:
    """One map with `tasks` task locations; `path` None when it is not available."""

    kind: str  # "library" (generated) or "strands" (imported)
    tasks: int
    path: Path | None
    reason: str | None = None


@dataclass
class Cell:
    case: MapCase
    row: str
    bound: int
    horizon_seconds: float | None = None
    horizon_steps: int | None = None
    summary: dict | None = None
    rewards: np.ndarray | None = field(default=None, repr=False)
    exact: float | None = None
    policy_value: float | None = None
    configurations: int | None = None  # of the policy model, in its layout
    reason: str | None = None  # why the cell is out of reach
    interval: Answer | None = field(default=None, repr=False)  # the bounded [L, U]
    seconds: float = 0.0


@dataclass
class LargerMaps:
    runs: int
    seed: int
    max_memory: str | int | None
    cases: list[MapCase]
    cells: list[Cell]
    seconds: float = 0.0

    def cell(self, case: MapCase, row: str, bound: int) -> Cell:
        return next(c for c in self.cells if c.case is case and c.row == row
                    and c.bound == bound)

    def bounds_of(self, case: MapCase) -> list[int]:
        """The bounds (indices into BOUNDS) `case` was run at."""
        return sorted({c.bound for c in self.cells if c.case is case})

    def best_tour(self, case: MapCase, bound: int) -> Cell | None:
        """The TSP cell of the highest exact world value (None if none has one)."""
        tours = [c for c in (self.cell(case, f"{family}-TSP", bound) for family in FAMILIES)
                 if c.exact is not None]
        return max(tours, key=lambda c: c.exact or 0.0, default=None)

    def interval_gap(self, case: MapCase, bound: int) -> tuple[float, float] | None:
        """Where I-AD-FN is out of reach: the best FN policy's advantage over the best fixed
        tour lies in [L − T, U − T], [L, U] the certified interval on the I-AD-FN optimum
        and T the best exact world value of the three TSP policies; None without both."""
        fn, tour = self.cell(case, BOUNDED_ROW, bound), self.best_tour(case, bound)
        if fn.interval is None or tour is None or tour.exact is None:
            return None
        low, high = _sides(fn)
        return low - tour.exact, high - tour.exact

    def gap(self, case: MapCase, family: str, bound: int) -> tuple[float | None, str]:
        """FN − TSP: of the exact values where both have one, else of the simulated means
        ("sim"); None when either side is out of reach."""
        fn, tsp = (self.cell(case, f"{family}-{nav}", bound) for nav in ("FN", "TSP"))
        if fn.summary is None or tsp.summary is None:
            return None, ""
        if fn.exact is not None and tsp.exact is not None:
            return fn.exact - tsp.exact, "exact"
        return fn.summary["mean"] - tsp.summary["mean"], "sim"

    def ks(self, case: MapCase, family: str, bound: int) -> float | None:
        """The two-sided KS p-value between the FN and TSP rewards."""
        from scipy.stats import ks_2samp
        fn, tsp = (self.cell(case, f"{family}-{nav}", bound) for nav in ("FN", "TSP"))
        if fn.rewards is None or tsp.rewards is None:
            return None
        with warnings.catch_warnings():  # scipy may switch from exact to asymptotic
            warnings.simplefilter("ignore", RuntimeWarning)
            return float(ks_2samp(fn.rewards, tsp.rewards).pvalue)


def write_maps(out_dir: str | Path, sizes=SIZES, floor_seed: int = FLOOR_SEED,
               kinds=("library", "strands"), include: str | None = None,
               strands_maps=()) -> list[MapCase]:
    """The models of the experiment in `out_dir`; they include the UV library `include`
    (default: a copy of models/uv_distributions.uvm beside them). The shipped
    models/maps/larger/ are `write_maps("models/maps/larger", SMALL_SIZES + SIZES,
    include="../../uv_distributions.uvm")`. With "strands" in `kinds`, the STRANDS maps are
    `strands_maps` (paths; default the shipped library), each named by its file's stem but
    the shipped one, named "strands"."""
    from uvcheck.maps.domains import uv_model
    from uvcheck.maps.generate import generate_floor
    from uvcheck.maps.strands import import_strands
    from uvcheck.shipped import shipped_model
    out_dir = Path(out_dir)
    with writing(out_dir):
        out_dir.mkdir(exist_ok=True)  # the folder asked for (not its parents)
    library = include or "uv_distributions.uvm"
    cases: list[MapCase] = []
    imported = []
    if "strands" in kinds:
        for source in strands_maps or (shipped_model(f"maps/{STRANDS}"),):
            source = Path(source)
            shipped = source.name == STRANDS
            name = "strands" if shipped else source.name.split(".")[0]
            stem = "strands_library" if shipped else name
            topo = import_strands(source)
            imported.append((name, stem, source.name, topo, list(topo.tasks)))
    with writing(out_dir), outputs():  # the models and their library, as one set
        if include is None:
            write_atomic(out_dir / "uv_distributions.uvm",
                         shipped_model("uv_distributions.uvm").read_bytes())
        for n in sizes:
            if "library" in kinds:
                floor = generate_floor("library", n, seed=floor_seed)
                path = out_dir / f"library_{n}.uvm"
                write_atomic(path, uv_model(floor, seed=floor_seed, include=library, comments=(
                    f"Library floor of {n} task locations, seed {floor_seed} "
                    "(uvcheck experiment larger-maps).",)))
                cases.append(MapCase("library", n, path))
            for name, stem, file_name, topo, all_tasks in imported:
                if n > len(all_tasks):
                    cases.append(MapCase(name, n, None, f"{file_name} has "
                                         f"{len(all_tasks)} task locations, not {n}"))
                    continue
                topo.tasks = all_tasks[:n]
                path = out_dir / f"{stem}_{n}.uvm"
                write_atomic(path, uv_model(topo, seed=floor_seed, include=library, comments=(
                    f"{file_name}, the first {n} task locations (uvcheck experiment "
                    "larger-maps).",)))
                cases.append(MapCase(name, n, path))
    return cases


def larger_maps(out_dir: str | Path, runs: int = 1000, seed: int = 1,
                sizes=SIZES, max_memory: str | int | None = "4GB", exact: bool = True,
                kinds=("library", "strands"), strands_maps=(), bounded: bool = True,
                bounds: tuple[int, ...] = (0, 1, 2),
                progress: Callable[[str], None] | None = None) -> LargerMaps:
    """Run the experiment (module docstring); the models are written to `out_dir`, the
    STRANDS maps are `strands_maps` (default the shipped library; `write_maps`). With
    `bounded`, the certified interval wherever I-AD-FN is out of reach. `bounds` are the
    Table I bounds to run (indices into `experiments.BOUNDS`; default all three)."""
    from uvcheck import api
    from uvcheck.experiments import BOUNDS
    started = time.perf_counter()
    cases = write_maps(out_dir, sizes, kinds=kinds, strands_maps=strands_maps)
    cells = []
    for m, case in enumerate(cases):
        if case.path is None:
            if progress:
                progress(f"{case.kind} {case.tasks}: not available: {case.reason}")
            continue
        for b, (label, alpha) in enumerate(BOUNDS):
            if b not in bounds or case.tasks > ALL_BOUNDS_UP_TO and b > 0:
                continue
            for r, row in enumerate(ROWS):
                cell = Cell(case, row, b)
                cells.append(cell)
                clock = time.perf_counter()
                rng = np.random.SeedSequence([seed, m, b, r])
                try:
                    report = api.simulate(case.path, alpha=alpha, variant=row,
                                          world="I-AD-FN", runs=runs, seed=rng, exact=exact,
                                          max_memory=max_memory)
                except (BudgetError, ModelError) as err:
                    cell.reason = err.message
                    if bounded and row == BOUNDED_ROW and isinstance(err, BudgetError):
                        _certified(cell, label, alpha, max_memory, progress)
                else:
                    cell.horizon_seconds = report.horizon_seconds
                    cell.horizon_steps = report.horizon_steps
                    cell.summary = report.summary
                    cell.rewards = np.asarray(report.rewards)
                    cell.exact, cell.policy_value = report.exact, report.policy_value
                    compiled = getattr(report.policy, "compiled", None)
                    cell.configurations = compiled.mdp.n_configs if compiled else None
                cell.seconds = time.perf_counter() - clock
                if progress:
                    progress(f"{case.kind} {case.tasks} {label} {row}: {_said(cell)}")
    return LargerMaps(runs, seed, max_memory, cases, cells, time.perf_counter() - started)


def _certified(cell: Cell, label: str, alpha, max_memory, progress) -> None:
    """The bounded engine's interval for an I-AD-FN cell out of exact reach (none if even
    the bounded engine's tour policy is beyond the budget: the cell's reason says so)."""
    from uvcheck import api
    from uvcheck.bounded import certify
    assert cell.case.path is not None, "a cell of a built map"
    job = api.prepare(cell.case.path, alpha=alpha, variant=BOUNDED_ROW, max_memory=max_memory)
    cell.horizon_seconds, cell.horizon_steps = job.horizon_seconds, job.horizon_steps
    if progress:
        progress(f"{cell.case.kind} {cell.case.tasks} {label} {BOUNDED_ROW} out of exact "
                 f"reach: the bounded engine at {job.horizon_steps} steps")
    try:
        cell.interval = certify(job.mission, job.horizon_steps, job.max_memory)
    except BudgetError as err:
        cell.reason = f"{cell.reason}; the bounded engine: {err.message}"


def _said(cell: Cell) -> str:
    """A cell's progress line after its name."""
    if cell.interval is not None:
        low, high = _sides(cell)
        return (f"out of exact reach; certified in [{low:.1f}, {high:.1f}], gap "
                f"{100 * (cell.interval.gap or 0.0):.2f} % ({cell.seconds:.1f} s)")
    if cell.summary is None:
        return f"out of reach: {cell.reason}"
    exact = f", exact {cell.exact:.1f}" if cell.exact is not None else ""
    configs = f", {cell.configurations:,} configurations" if cell.configurations else ""
    return (f"{cell.summary['mean']:.1f} ± {cell.summary['std']:.1f}{exact} "
            f"({cell.seconds:.1f} s{configs})")


# ---- output ------------------------------------------------------------------------------
def _num(value: float | None, digits: int = 1) -> str:
    return "N/A" if value is None else f"{value:.{digits}f}"


def _p(p: float | None) -> str:
    return "N/A" if p is None else f"{p:.2g}" if p >= 1e-3 else f"{p:.1e}"


def format_larger_maps(result: LargerMaps) -> str:
    """The FN − TSP table per map, tasks, bound and family; the certified intervals where
    FN is out of exact reach; then what was out of reach."""
    from uvcheck.experiments import BOUNDS
    w = max([9] + [len(case.kind) + 1 for case in result.cases])
    lines = [f"FN against TSP in the I-AD-FN world: {result.runs} executions per cell, seed "
             f"{result.seed}, memory budget {result.max_memory}; each map its own H(alpha)",
             "", f"{'map':<{w}}{'tasks':>5}  {'bound':<15}{'H':>7}  {'family':<6}"
             f"{'FN mean ± std':>16}{'exact':>8}{'TSP mean ± std':>17}{'exact':>8}"
             f"{'FN - TSP':>10}{'KS p':>9}"]
    out_of_reach = []
    for case in result.cases:
        if case.path is None:
            out_of_reach.append(f"{case.kind} {case.tasks}: {case.reason}")
            continue
        for b in result.bounds_of(case):
            label = BOUNDS[b][0]
            for family in FAMILIES:
                fn, tsp = (result.cell(case, f"{family}-{nav}", b) for nav in ("FN", "TSP"))
                steps = next((c.horizon_steps for c in (fn, tsp) if c.horizon_steps), None)
                horizon = next((c.horizon_seconds for c in (fn, tsp) if c.horizon_seconds),
                               None)
                h = f"{horizon:g} s" if horizon is not None else "N/A"
                parts = []
                for c in (fn, tsp):
                    s = c.summary
                    parts.append(f"{s['mean']:.1f} ± {s['std']:.1f}" if s else "N/A")
                    parts.append(_num(c.exact))
                    if c.reason:
                        out_of_reach.append(f"{case.kind} {case.tasks} {label} {c.row} "
                                            f"({steps or '?'} steps): {c.reason}")
                gap, how = result.gap(case, family, b)
                gap_text = "N/A" if gap is None else f"{gap:+.1f}" + ("*" if how == "sim"
                                                                      else "")
                lines.append(f"{case.kind:<{w}}{case.tasks:>5}  {label:<15}{h:>7}  {family:<6}"
                             f"{parts[0]:>16}{parts[1]:>8}{parts[2]:>17}{parts[3]:>8}"
                             f"{gap_text:>10}{_p(result.ks(case, family, b)):>9}")
    lines += ["", "FN - TSP: of the exact values; * of the simulated means (no exact value: "
              "the world is beyond the budget)"]
    lines += _intervals_table(result, w)
    lines += ["", f"Out of reach ({len(out_of_reach)}):"]
    lines += [f"  {line}" for line in out_of_reach] or ["  none"]
    lines.append(f"time: {result.seconds:.0f} s")
    return "\n".join(lines)


def _intervals_table(result: LargerMaps, w: int) -> list[str]:
    """Where I-AD-FN is out of exact reach: its certified interval beside the TSP values."""
    from uvcheck.experiments import BOUNDS
    rows = [c for c in result.cells if c.interval is not None]
    if not rows:
        return []
    lines = ["", "I-AD-FN out of exact reach: the certified interval [L, U] on its optimum "
             "(the bounded engine) beside the exact world values of the TSP policies",
             "", f"{'map':<{w}}{'tasks':>5}  {'bound':<15}{'H':>6}  {'I-AD-FN in [L, U]':>21}"
             f"{'gap':>8}" + "".join(f"{family + '-TSP':>10}" for family in FAMILIES)
             + f"{'FN - best TSP in':>22}"]
    for cell in rows:
        low, high = _sides(cell)
        assert cell.interval is not None, "a certified cell"
        tours = [_num(result.cell(cell.case, f"{family}-TSP", cell.bound).exact)
                 for family in FAMILIES]
        gap = result.interval_gap(cell.case, cell.bound)
        gap_text = "N/A" if gap is None else f"[{gap[0]:+.1f}, {gap[1]:+.1f}]"
        lines.append(f"{cell.case.kind:<{w}}{cell.case.tasks:>5}  {BOUNDS[cell.bound][0]:<15}"
                     f"{cell.horizon_steps:>6}  {f'[{low:.1f}, {high:.1f}]':>21}"
                     f"{100 * (cell.interval.gap or 0.0):>6.2f} %"
                     + "".join(f"{t:>10}" for t in tours) + f"{gap_text:>22}")
    lines += ["", "H in steps; gap (U - L)/U; L is the best exact world value of the I-AD-TSP "
              "policy, the baseline and stopping at once; FN - best TSP is [L, U] minus the "
              "best TSP value"]
    return lines


def _sides(cell: Cell) -> tuple[float, float]:
    """(L, U) of a certified cell."""
    interval = cell.interval
    assert interval is not None and interval.lower is not None \
        and interval.upper is not None, "a certified cell"
    return interval.lower.value, interval.upper.value


CSV_COLUMNS = ["map", "tasks", "model", "bound", "horizon_seconds", "horizon_steps", "runs",
               "mean", "std", "exact", "policy_value", "policy_configurations", "out_of_reach",
               "certified_lower", "certified_upper", "certified_gap", "lower_how", "upper_how"]


def larger_maps_csv(result: LargerMaps) -> str:
    """One row per cell; the I-AD-FN cells out of exact reach carry the certified interval
    (`certified_lower`, `_upper`, `_gap`, how each side was obtained)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    fmt = lambda v: "" if v is None else f"{v:.6g}" if isinstance(v, float) else v  # noqa
    for row in _rows(result):
        writer.writerow([fmt(row[k]) if k not in ("lower_how", "upper_how") else row[k] or ""
                         for k in CSV_COLUMNS])
    return out.getvalue()


def _rows(result: LargerMaps) -> list[dict]:
    """The cells as the CSV and JSON give them."""
    from uvcheck.experiments import BOUNDS
    rows = []
    for c in result.cells:
        s, a = c.summary or {}, c.interval
        rows.append({
            "map": c.case.kind, "tasks": c.case.tasks, "model": c.row,
            "bound": BOUNDS[c.bound][0], "horizon_seconds": c.horizon_seconds,
            "horizon_steps": c.horizon_steps, "runs": s.get("runs"), "mean": s.get("mean"),
            "std": s.get("std"), "exact": c.exact, "policy_value": c.policy_value,
            "policy_configurations": c.configurations, "out_of_reach": c.reason,
            "certified_lower": a.lower.value if a and a.lower else None,
            "certified_upper": a.upper.value if a and a.upper else None,
            "certified_gap": a.gap if a else None,
            "lower_how": a.lower.how if a and a.lower else None,
            "upper_how": a.upper.how if a and a.upper else None})
    return rows


def larger_maps_json(result: LargerMaps) -> dict:
    """`experiment larger-maps --json`: the cells (as the CSV), the maps left out, and per
    map and bound where I-AD-FN is out of exact reach, FN − best TSP's certified range."""
    from uvcheck.experiments import BOUNDS
    ranges = []
    for case in result.cases:
        for b in result.bounds_of(case) if case.path is not None else []:
            gap = result.interval_gap(case, b)
            if gap is not None:
                tour = result.best_tour(case, b)
                ranges.append({"map": case.kind, "tasks": case.tasks, "bound": BOUNDS[b][0],
                               "best_tsp": tour.row if tour else None,
                               "fn_minus_best_tsp": list(gap)})
    return {"runs": result.runs, "seed": result.seed, "max_memory": result.max_memory,
            "seconds": result.seconds, "cells": _rows(result),
            "not_available": [{"map": c.kind, "tasks": c.tasks, "reason": c.reason}
                              for c in result.cases if c.path is None],
            "certified_ranges": ranges}


def larger_maps_png(result: LargerMaps) -> bytes:
    """FN − TSP against the number of tasks, in % of the tour's exact value: one panel per
    bound, a line per family and map where both are exact (or simulated), and where I-AD-FN
    is out of exact reach a bar over its certified range against the best tour."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from uvcheck.experiments import BOUNDS, _png
    run = sorted({c.bound for c in result.cells}) or [0]
    fig, axes = plt.subplots(1, len(run), figsize=(5 * len(run), 4.4), sharey=True,
                             squeeze=False)
    colours = {"I-AD": "#4878a8", "I-ST": "#e0913a", "S-ST": "#5a9e5a"}
    built = [case for case in result.cases if case.path is not None]
    kinds = list(dict.fromkeys(case.kind for case in result.cases))
    for b, ax in zip(run, axes[0]):
        here = [case for case in built if b in result.bounds_of(case)]
        for k, kind in enumerate(kinds):
            marker, style = "osD^v"[k % 5], ("-", "--", ":", "-.")[k % 4]
            for family in FAMILIES:
                points = [(case.tasks, _percent(result, case, family, b)) for case in here
                          if case.kind == kind]
                points = [(n, g) for n, g in points if g is not None]
                if points:
                    xs, ys = zip(*points)
                    ax.plot(xs, ys, marker=marker, linestyle=style, color=colours[family],
                            label=f"{family}, {kind}")
            bars = [(case.tasks, _percent_range(result, case, b)) for case in here
                    if case.kind == kind]
            bars = [(n, r) for n, r in bars if r is not None]
            if bars:  # slightly apart per map, so that two maps' bars at one size both show
                at = [n * (1.0 + 0.04 * k) for n, _ in bars]
                lows, highs = zip(*(r for _, r in bars))
                ax.vlines(at, lows, highs, color=colours["I-AD"], lw=5, alpha=0.55,
                          label=f"I-AD-FN certified, {kind}")
                ax.plot(at, lows, marker, color=colours["I-AD"], markersize=4)
        gone = sorted({case.tasks for case in here} - {
            case.tasks for case in here
            if any(result.gap(case, f, b)[0] is not None for f in FAMILIES)
            or result.interval_gap(case, b) is not None})
        if gone:  # along the top, in no value's place: at y = 0 it read as "no difference"
            ax.plot(gone, [0.95] * len(gone), "x", color="#c03030", markersize=9,
                    transform=ax.get_xaxis_transform(), clip_on=False,
                    label="FN out of reach (no value)")
        sizes = sorted({case.tasks for case in here})
        ax.set_xscale("log")
        ax.set_xticks(sizes, [str(n) for n in sizes])
        ax.minorticks_off()
        ax.axhline(0, color="black", lw=0.8)
        ax.set_title(BOUNDS[b][0], fontsize=10)
        ax.set_xlabel("task locations")
        ax.grid(alpha=0.3)
        if ax is axes[0][0]:
            ax.set_ylabel("FN − TSP, % of the tour's value")
            ax.legend(fontsize=7)
    fig.suptitle("Free navigation against the fixed tour on larger maps: exact where FN fits "
                 "the memory budget, a certified range (bar) where it does not", fontsize=11)
    return _png(fig)


def _percent(result: LargerMaps, case: MapCase, family: str, bound: int) -> float | None:
    """FN − TSP of `family` in % of the tour's value (exact, else its simulated mean)."""
    gap, _ = result.gap(case, family, bound)
    tsp = result.cell(case, f"{family}-TSP", bound)
    base = tsp.exact if tsp.exact is not None else (tsp.summary or {}).get("mean")
    return None if gap is None or not base else 100 * gap / base


def _percent_range(result: LargerMaps, case: MapCase, bound: int
                   ) -> tuple[float, float] | None:
    gap, tour = result.interval_gap(case, bound), result.best_tour(case, bound)
    if gap is None or tour is None or not tour.exact:
        return None
    return 100 * gap[0] / tour.exact, 100 * gap[1] / tour.exact


def write_larger_maps(result: LargerMaps, out_dir: str | Path) -> tuple[Path, Path]:
    """larger_maps.csv and larger_maps.png in `out_dir`, published together (both new, or
    both as they were)."""
    out_dir = Path(out_dir)
    with writing(out_dir):
        out_dir.mkdir(exist_ok=True)
    csv_text, png = larger_maps_csv(result), larger_maps_png(result)
    with writing(out_dir), outputs():
        return (write_atomic(out_dir / "larger_maps.csv", csv_text),
                write_atomic(out_dir / "larger_maps.png", png))
