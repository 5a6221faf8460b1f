"""The memory guard: estimate what building and solving will take before doing it.

A model too large for the machine should stop with a message that says so, and which
simpler planning model would fit, instead of being killed by the operating system.
"""
from __future__ import annotations

import numpy as np

from uvcheck.engine.csr import CodedCsr, CodedVector
from uvcheck.engine.multi import default_workers
from uvcheck.engine.sweep import scratch_bytes
from uvcheck.engine.timed import TimedMDP
from uvcheck.errors import BudgetError, parameter
from uvcheck.resources import default_budget, over_budget_texts, size_text

from . import model as m
from .spaces import estimate_bytes
from .variants import SIMPLER, SUPPORTED, Variant


def guard(mission: m.Mission, variant: Variant, horizon_steps: int, budget: int) -> None:
    """Raise BudgetError if `variant` would not fit in `budget` bytes."""
    need = estimate_bytes(mission, variant, horizon_steps)
    if need <= budget:
        return
    fits = []
    for name in SIMPLER:
        other = Variant.parse(name)
        if name != variant.name and name in SUPPORTED:
            other_need = estimate_bytes(mission, other, horizon_steps)
            if other_need <= budget:
                fits.append(f"{name} ({size_text(other_need)})")
    hint = (f"; a simpler model that fits: {', '.join(fits[:3])}" if fits
            else "; no simpler model fits either: shorten the horizon or split the map")
    need_text, budget_given = over_budget_texts(need, budget)
    raise BudgetError(f"{variant} at {horizon_steps} steps needs {need_text}, more than the "
                     f"memory budget of {budget_given} (--max-memory){hint}",
                     build=variant.name)


def guard_workers(mdp: TimedMDP, workers: int | None, budget: int | None,
                  objectives=()) -> tuple[int, str | None]:
    """The worker processes a multi-objective query of `mdp` may sweep in within `budget`
    bytes (None: `default_budget`), at most `workers` (None: `default_workers`), and a note
    when that is fewer: each one allocates its own scratch (`engine.sweep.scratch_bytes`)
    besides the model, which they share (forked), times two for each of the `objectives`
    that the product tracks with a flag. A BudgetError, with the need and the budget, if
    even one does not fit.

    The note rather than an error for too many: the answer is the same for any number of
    workers (only slower), and the count asked for is what a user would set on any
    machine; the budget is what this one has."""
    workers = default_workers(mdp) if workers is None else workers
    budget = budget or default_budget()
    # a reachability objective's flag doubles what a sweep of the product keeps per
    # configuration (`engine.weighted`): counted for the whole scratch, an upper bound
    flags = sum(1 for o in objectives if getattr(o, "reach", None) is not None)
    model, scratch = model_bytes(mdp), scratch_bytes(mdp) * 2 ** flags
    fits = min(workers, (budget - model) // scratch if budget > model else 0)
    if fits >= 1 and fits == workers:
        return workers, None
    shown = workers if fits >= 1 else 1  # the count that does not fit
    need_text, budget_given = over_budget_texts(model + shown * scratch, budget)
    if fits < 1:
        raise BudgetError(f"the multi-objective query's sweeps need {need_text} with the "
                          f"model in one process, more than the memory budget of "
                          f"{budget_given} ({parameter('max_memory')}): shorten the horizon "
                          f"or give a larger budget")
    return int(fits), (f"{workers} worker processes of the multi-objective query need "
                       f"{need_text} with the model, more than the memory budget of "
                       f"{budget_given}: it runs in {fits} instead (the same answer)")


def model_bytes(mdp: TimedMDP) -> int:
    """The bytes of the model's arrays (its matrices, choices, rewards and factors)."""
    arrays = [mdp.choice_starts, mdp.choice_actions, *mdp.factors.values(), mdp.earliest,
              mdp.chance_earliest]
    for reward in mdp.rewards.values():
        arrays += [reward.codes, reward.table] if isinstance(reward, CodedVector) else [reward]
    for matrix in (mdp.outcomes, mdp.chance):
        values = [matrix.codes, matrix.table] if isinstance(matrix, CodedCsr) else [matrix.data]
        arrays += [*values, matrix.indices, matrix.indptr]
    return sum(int(a.nbytes) for a in arrays if isinstance(a, np.ndarray))
