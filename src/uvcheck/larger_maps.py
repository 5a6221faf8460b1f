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
met and memory needed).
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

import numpy as np

from uvcheck.errors import BudgetError, ModelError
from uvcheck.files import outputs, write_atomic, writing

SIZES = (10, 15, 20, 30, 40)
# below the sizes asked for: where free navigation still fits, so that the gap has points
SMALL_SIZES = (5, 8)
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
                kinds=("library", "strands"), strands_maps=(),
                progress: Callable[[str], None] | None = None) -> LargerMaps:
    """Run the experiment (module docstring); the models are written to `out_dir`, the
    STRANDS maps are `strands_maps` (default the shipped library; `write_maps`)."""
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


def _said(cell: Cell) -> str:
    """A cell's progress line after its name."""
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
    """The FN − TSP table per map, tasks, bound and family, then what was out of reach."""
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
        for b, (label, _) in enumerate(BOUNDS):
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
              "the world is beyond the budget)", "", f"Out of reach ({len(out_of_reach)}):"]
    lines += [f"  {line}" for line in out_of_reach] or ["  none"]
    lines.append(f"time: {result.seconds:.0f} s")
    return "\n".join(lines)


def larger_maps_csv(result: LargerMaps) -> str:
    from uvcheck.experiments import BOUNDS
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["map", "tasks", "model", "bound", "horizon_seconds", "horizon_steps",
                     "runs", "mean", "std", "exact", "policy_value", "policy_configurations",
                     "out_of_reach"])
    fmt = lambda v: "" if v is None else f"{v:.6g}" if isinstance(v, float) else v  # noqa
    for c in result.cells:
        s = c.summary or {}
        writer.writerow([c.case.kind, c.case.tasks, c.row, BOUNDS[c.bound][0],
                         fmt(c.horizon_seconds), fmt(c.horizon_steps), s.get("runs", ""),
                         fmt(s.get("mean")), fmt(s.get("std")), fmt(c.exact),
                         fmt(c.policy_value), fmt(c.configurations), c.reason or ""])
    return out.getvalue()


def larger_maps_png(result: LargerMaps) -> bytes:
    """FN − TSP against the number of tasks: one panel per bound, a line per family and map."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from uvcheck.experiments import BOUNDS, _png
    fig, axes = plt.subplots(1, len(BOUNDS), figsize=(15, 4.2), sharey=True)
    colours = {"I-AD": "#4878a8", "I-ST": "#e0913a", "S-ST": "#5a9e5a"}
    for b, ax in enumerate(axes):
        kinds = list(dict.fromkeys(case.kind for case in result.cases))
        for k, kind in enumerate(kinds):
            marker, style = "osD^v"[k % 5], ("-", "--", ":", "-.")[k % 4]
            for family in FAMILIES:
                points = [(case.tasks, result.gap(case, family, b)[0]) for case in result.cases
                          if case.kind == kind and case.path is not None]
                points = [(n, g) for n, g in points if g is not None]
                if points:
                    xs, ys = zip(*points)
                    ax.plot(xs, ys, marker=marker, linestyle=style, color=colours[family],
                            label=f"{family}, {kind}")
        built = [case for case in result.cases if case.path is not None]
        gone = sorted({case.tasks for case in built} - {
            case.tasks for case in built for family in FAMILIES
            if result.gap(case, family, b)[0] is not None})
        if gone:  # along the top, in no value's place: at y = 0 it read as "no difference"
            ax.plot(gone, [0.95] * len(gone), "x", color="#c03030", markersize=9,
                    transform=ax.get_xaxis_transform(), clip_on=False,
                    label="FN out of reach (no value)")
        sizes = sorted({case.tasks for case in result.cases})
        ax.set_xticks(sizes)
        ax.axhline(0, color="black", lw=0.8)
        ax.set_title(BOUNDS[b][0], fontsize=10)
        ax.set_xlabel("task locations")
        ax.grid(alpha=0.3)
        if b == 0:
            ax.set_ylabel("FN − TSP expected reward")
            ax.legend(fontsize=8)
    fig.suptitle("Free navigation against the fixed tour on larger maps (cells within the "
                 "memory budget)", fontsize=11)
    return _png(fig)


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
