"""Cells: one combination of a sweep's grid, and running one through the API.

A cell is plain data (it travels to a Dask worker) that holds everything its numbers depend
on: the model's path and content hash, variant, bound, seed and options. `run_cell` calls
`uvcheck.api.check` or `uvcheck.api.simulate` exactly as `uvcheck check` / `uvcheck
simulate` would, so a cell's row is what those commands print for the same arguments.
"""
from __future__ import annotations

import hashlib
import json
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path

from uvcheck import __version__
from uvcheck.errors import UvcheckError
from uvcheck.reading import MODEL_LIMIT, read_bytes

from .spec import BASELINE, SpecError, SweepSpec


@dataclass(frozen=True)
class Cell:
    kind: str  # "check" or "simulate"
    model: str  # as the spec names it (relative to its folder): in the id and the row
    model_sha256: str
    variant: str | None  # None: the model's planner block; "baseline"
    bound: str  # the bound's label
    horizon: float | None  # seconds given to the API as horizon=
    alpha: tuple[float, ...] | None  # given to the API as alpha= (each model its own H(α))
    horizon_seconds: float  # the bound the API resolves (rows only)
    horizon_steps: int
    index: tuple[int, int, int]  # positions of model, bound, variant in the spec
    seed: int | None = None
    stream: tuple[int, ...] | None = None  # SeedSequence entropy ("independent" streams)
    runs: int | None = None
    world: str | None = None
    exact: bool = True
    keep_rewards: bool = False
    properties: tuple[str, ...] = ()
    count_states: bool = True
    max_memory: int | None = None  # the spec's budget (None: the worker's)
    path: str = ""  # the model file's absolute path, which the worker opens


    @property
    def id(self) -> str:
        """A name for the cell from everything its numbers depend on: not the budget, nor
        its place in the grid unless its stream is drawn from it."""
        key = {k: v for k, v in asdict(self).items()
               if k not in ("max_memory", "horizon_seconds", "horizon_steps", "index", "path")}
        text = json.dumps(key, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def describe(self) -> str:
        seed = f" seed {self.seed}" if self.seed is not None else ""
        return f"{self.kind} {self.model} {self.variant or 'planner'} {self.bound}{seed}"


def model_sha256(path: Path, mission) -> str:
    """The content hash of a model: its file and the checked model it reads as, so that
    an edit of a file it includes changes the hash too (and a resume runs its cells)."""
    digest = hashlib.sha256(read_bytes(path, expected="a .uvm file", limit=MODEL_LIMIT))
    digest.update(repr(mission).encode())
    return digest.hexdigest()


def expand(spec: SweepSpec) -> list[tuple[Cell, object]]:
    """Every cell of the grid in the spec's order (model, bound, variant, then seeds), each
    with its mission (for the memory estimate). Loads every model: a model or bound that
    cannot be used stops here, before any work."""
    from uvcheck.alpha import alpha_bound
    from uvcheck.api import load, prepare
    reference = load(spec.alpha_from) if spec.alpha_from else None
    cells: list[tuple[Cell, object]] = []
    for i, (path, name) in enumerate(zip(spec.models, spec.model_names)):
        mission = load(path)
        digest = model_sha256(path, mission)
        for b, bound in enumerate(spec.bounds):
            seconds, alpha = bound.seconds, bound.alpha
            try:
                if reference is not None:  # one H(α) for all, given to each as a horizon
                    seconds, alpha = alpha_bound(reference, bound.alpha).seconds, None
                job = prepare(mission, seconds, alpha)
            except UvcheckError as err:
                raise SpecError(f"{name}, {bound.label}: {err.message}", bound.pos) from None
            base = Cell("check", name, digest, None, bound.label, seconds, alpha,
                        job.horizon_seconds, job.horizon_steps, (i, b, 0),
                        max_memory=spec.max_memory, path=str(path))
            for r, variant in enumerate(spec.variants):
                index = (i, b, r)
                if spec.check is not None and variant != BASELINE:
                    cells.append((replace(base, variant=variant, index=index,
                                          properties=spec.check.properties,
                                          count_states=spec.check.count_states), mission))
                sim = spec.simulate
                if sim is None:
                    continue
                for seed in sim.seeds:
                    stream = (seed, i, b, r) if sim.streams == "independent" else None
                    cells.append((replace(base, kind="simulate", variant=variant, index=index,
                                          seed=seed, stream=stream, runs=sim.runs,
                                          world=sim.world, exact=sim.exact,
                                          keep_rewards=sim.keep_rewards), mission))
    ids = [cell.id for cell, _ in cells]
    if len(set(ids)) != len(ids):
        raise SpecError("the grid holds the same cell twice (a model, variant or bound is "
                        "listed twice)", spec.path)
    return cells


def run_cell(cell: Cell, budget: int | None = None) -> tuple[dict, object]:
    """Run one cell (on a worker) within `budget` bytes (default: the spec's max_memory, else
    the API's default): its row, and its total rewards if the cell keeps them.
    A failure the user can cause (UvcheckError) is the row's error; the rest go on."""
    from uvcheck import api
    started = time.perf_counter()
    row = base_row(cell)
    rewards = None
    memory = budget if budget is not None else cell.max_memory
    try:
        if cell.kind == "check":
            row.update(_check(cell, memory))
        else:
            import numpy as np
            assert cell.seed is not None, "a simulate cell has its seed"
            seed = np.random.SeedSequence(cell.stream) if cell.stream else cell.seed
            baseline = cell.variant == BASELINE
            assert cell.runs is not None, "a simulate cell has its number of runs"
            report = api.simulate(cell.path, horizon=cell.horizon, alpha=cell.alpha,
                                  variant=None if baseline else cell.variant,
                                  world=cell.world, runs=cell.runs, seed=seed,
                                  baseline=baseline, exact=cell.exact, max_memory=memory)
            s = report.summary
            row.update(runs=s["runs"], mean=s["mean"], std=s["std"], sem=s["sem"],
                       min=s["min"], max=s["max"], exact=report.exact,
                       policy_value=report.policy_value, fallbacks=report.fallbacks,
                       fallback_runs=report.fallback_runs, world=report.world,
                       notes=list(report.notes), timings=report.timings)
            if cell.keep_rewards:
                rewards = report.rewards
    except UvcheckError as err:
        row.update(status="error", error=str(err))
    row["seconds"] = time.perf_counter() - started
    return row, rewards


def _check(cell: Cell, memory: int | None) -> dict:
    """The check cell's part of its row. A property the variant cannot answer is n/a with
    its reason, as `uvcheck check` prints it, not a failure of the cell (the API answers it
    so, whether the model or the spec names it)."""
    from uvcheck import api

    result = api.check(cell.path, horizon=cell.horizon, alpha=cell.alpha,
                       properties=cell.properties, variant=cell.variant,
                       count_states=cell.count_states, max_memory=memory)
    values, not_applicable = dict(result.values), dict(result.not_applicable)
    size, timings = result.size, dict(result.timings)
    return dict(values=values, not_applicable=not_applicable,
                states=size.states if size else None,
                choices=size.choices if size else None,
                transitions=size.transitions if size else None, timings=timings)


def base_row(cell: Cell) -> dict:
    return {"cell": cell.id, "kind": cell.kind, "model": cell.model,
            "model_sha256": cell.model_sha256, "variant": cell.variant or "",
            "bound": cell.bound, "horizon_seconds": cell.horizon_seconds,
            "horizon_steps": cell.horizon_steps,
            "seed": cell.seed, "status": "ok", "error": None, "uvcheck_version": __version__}
