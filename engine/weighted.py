"""A weighted sum of objectives that are not all linear in the run, by one backward sweep
over a product with one *settled* flag per reachability objective.

The probability of `F L` (or `S U L`, `F<=T L`, `F[T1,T2] L`) is not a sum over the run's
steps when L can hold, stop holding and hold again: a weighted sum must count it once. So
each such objective i gets a flag, set when the run reaches L_i within its window (it
scores 1) or, for `S U L`, leaves S_i first (it scores 0); either way objective i is
settled and counts no more. The product's states are (configuration, τ, flags); its value
layers are one set per flag combination (2^K of them for K such objectives), swept
together: a combination's layer τ reads its own later layers, and where a configuration
settles objectives, it takes the value of the combination with those flags set (already
computed at τ: a superset is swept first) plus their weights. Past an objective's window
its flag no longer matters, so the combinations without it copy those with it. This is
the memory product of Storm's multi-objective engine, with the time layers of the sweep:
the time bounds need no further unfolding.

Rewards (`R [ F "end" ]`, `C<=T`) and the probability of an end state where a formula of
"end" and "home" holds are linear in the run and take no flag: the choices' gains and the
end states' values, the same in every combination.

A policy of the product chooses per (flags, τ, configuration): `policy[f, τ, c]`.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from uvcheck.vocabulary import Direction, QueryKind

from .layers import value_layers
from .query import Query
from .sweep import _Decision, _masses, _prefixes
from .timed import TimedMDP

__all__ = ["Reach", "WeightedSum", "is_reach", "memoryless", "product_policy_shape",
           "settled_flags", "sweep_weighted"]


@dataclass(frozen=True, eq=False)
class Reach:
    """A reachability objective the product tracks by a flag: `query` (kind P) without its
    complement, scored `coefficient` when reached within its window."""

    query: Query
    coefficient: float


@dataclass(frozen=True, eq=False)
class WeightedSum:
    """Σ coefficients · objectives: per-choice rewards paid for the choices that finish by
    a step (`gains`: (upper step, reward per choice)), the two end states' values (`end`,
    `home`), the flagged objectives (`reaches`), and a constant (`constant`: a `G`
    objective's 1 in 1 − P[F !φ])."""

    gains: tuple[tuple[int, np.ndarray], ...]
    end: float
    home: float
    reaches: tuple[Reach, ...]
    constant: float = 0.0


def product_policy_shape(mdp: TimedMDP, reaches: int) -> tuple[int, int, int]:
    return (2 ** reaches, mdp.horizon_steps + 1, mdp.n_configs)


def sweep_weighted(mdp: TimedMDP, weighted: WeightedSum, home_choices: np.ndarray | None,
                   policy: np.ndarray | None = None, keep_policy: bool = False
                   ) -> tuple[float, np.ndarray | None]:
    """The optimal value of `weighted` at the initial state and (with `keep_policy`) its
    product policy; with `policy` given, that policy's value instead (the induced chain)."""
    reaches = weighted.reaches
    combos = 2 ** len(reaches)
    full = combos - 1
    horizon = mdp.horizon_steps
    uppers = [horizon if r.query.upper is None else min(horizon, r.query.upper)
              for r in reaches]
    lowers = [0 if r.query.bound is None else r.query.bound.lower for r in reaches]

    def terminal(flags: int, home: bool) -> float:
        base = weighted.home if home else weighted.end
        for i, r in enumerate(reaches):
            holds = r.query.target.home if home else r.query.target.at_end
            if not flags >> i & 1 and holds:
                base += r.coefficient
        return base

    end_values = [terminal(f, False) for f in range(combos)]
    home_values = [terminal(f, True) for f in range(combos)]
    layers = [value_layers(mdp, end_values[f]) for f in range(combos)]
    prefix = _prefixes(mdp)  # (the search's sweeps share them, and the masses)
    masses = []
    for upper, reward in weighted.gains:
        earning = np.flatnonzero(reward)
        if len(earning):
            masses.append((upper, earning, _masses(mdp, earning).gains(earning, reward)))
    home = None if home_choices is None else np.sort(np.asarray(home_choices, np.int64))
    decision = _Decision(mdp, Direction.MAX) if policy is None else None
    chosen = None
    if keep_policy or policy is not None:
        dtype = np.int8 if np.diff(mdp.choice_starts).max() < 127 else np.int32
        chosen = (np.zeros(product_policy_shape(mdp, len(reaches)), dtype) if policy is None
                  else policy)
    firsts = mdp.choice_starts[:-1]
    c, a = mdp.n_configs, mdp.n_chance
    for tau in range(horizon, -1, -1):
        n, rows = int(prefix.configs[tau]), int(prefix.choices[tau])
        expired = sum(1 << i for i, upper in enumerate(uppers) if tau > upper)
        gains = np.zeros(rows)
        for upper, earning, earned in masses:
            if tau <= upper:
                earned.add(gains, int(np.searchsorted(earning, rows)), upper - tau)
        settles = _settling(reaches, tau, n, lowers, uppers)
        outcomes = prefix.outcomes(rows)
        for flags in range(full, -1, -1):
            layer = layers[flags].layer(tau)
            if flags | expired != flags:  # past a window: as if that objective were settled
                layer[:] = layers[flags | expired].layer(tau)
                if chosen is not None and policy is None:
                    chosen[flags, tau] = chosen[flags | expired, tau]
                continue
            layer[mdp.end_column] = end_values[flags]
            q = layers[flags].successor_values(outcomes, tau)
            q += gains
            if home is not None:
                q[home[:int(np.searchsorted(home, rows))]] = home_values[flags]
            if decision is None:
                assert chosen is not None
                best = q[firsts[:n] + chosen[flags, tau, :n]]
            else:
                best, local = decision.decide(q, n)
                if chosen is not None:
                    chosen[flags, tau, :n] = local
            for settled, bonus, where in settles:
                if settled & ~flags == 0:
                    continue
                target = flags | settled
                best[where] = layers[target].layer(tau)[where] + _bonus(bonus, flags)
                if chosen is not None and policy is None:
                    chosen[flags, tau, where] = chosen[target, tau, where]
            layer[:n] = best
            if a:
                drawn = int(prefix.chance[tau])
                layer[c:c + drawn] = prefix.chance_rows(drawn) @ layer[:c]
    value = float(layers[0].layer(0)[mdp.initial]) + weighted.constant
    return value, chosen if policy is None else None


def _bonus(bonus: dict[int, float], flags: int) -> float:
    """The coefficients of the objectives a settling reaches, of those not yet settled."""
    return sum(v for i, v in bonus.items() if not flags >> i & 1)


def _settling(reaches: Sequence[Reach], tau: int, n: int, lowers, uppers
              ) -> list[tuple[int, dict[int, float], np.ndarray]]:
    """The configurations (of the first n) that settle objectives at τ, grouped by what
    they settle: (the flags they set, the coefficients of those reached, where)."""
    if not reaches:
        return []
    settled = np.zeros(n, np.int64)
    reached = np.zeros(n, np.int64)
    for i, r in enumerate(reaches):
        if tau > uppers[i]:
            continue
        query = r.query
        hit = np.zeros(n, bool)
        if query.target.configs_at is not None and tau >= lowers[i]:
            hit = query.target.configs_at(tau)[:n]
        if query.safe is not None:
            safe = (np.zeros(n, bool) if query.safe.configs_at is None
                    else query.safe.configs_at(tau)[:n])
            settled |= np.where(~safe | hit, 1 << i, 0)
        else:
            settled |= np.where(hit, 1 << i, 0)
        reached |= np.where(hit, 1 << i, 0)
    groups = []
    for code in np.unique(settled[settled != 0]):
        where = np.flatnonzero(settled == code)
        hits = np.unique(reached[where])
        for hit_code in hits:  # the same flags set, reached or failed: apart
            part = where[reached[where] == hit_code]
            bonus = {i: r.coefficient for i, r in enumerate(reaches) if hit_code >> i & 1}
            groups.append((int(code), bonus, part))
    return groups


def is_reach(query: Query) -> bool:
    """Whether a query is a probability the product tracks by a flag (not an end state's)."""
    q = query.dual() if query.complement else query
    return q.kind is QueryKind.PROBABILITY and (
        q.target.configs_at is not None or q.bound is not None or q.safe is not None)


def settled_flags(mdp: TimedMDP, reaches: Sequence[Reach], tau: int) -> np.ndarray:
    """Per configuration, the flags the product sets on being there at τ: the objectives
    it reaches (or, for `S U L`, fails) and those whose window has passed. A run's flags
    after a state are its flags before, or these: what a policy of the product chooses by.

    The same rule as the sweep's, so a runtime that keeps the flags along a run (a policy
    file with memory, `uvcheck.execution`) decides as the product policy does."""
    horizon = mdp.horizon_steps
    uppers = [horizon if r.query.upper is None else min(horizon, r.query.upper)
              for r in reaches]
    lowers = [0 if r.query.bound is None else r.query.bound.lower for r in reaches]
    codes = np.zeros(mdp.n_configs, np.int64)
    for settled, _bonus, where in _settling(reaches, tau, mdp.n_configs, lowers, uppers):
        codes[where] = settled
    return codes | sum(1 << i for i, upper in enumerate(uppers) if tau > upper)


def memoryless(mdp: TimedMDP, reaches: Sequence[Reach], policy: np.ndarray
               ) -> np.ndarray | None:
    """The product policy `policy[flags, τ, c]` as one over (τ, c) where it needs no memory:
    where every (τ, c) it reaches, it reaches with flags that choose alike (e.g. every
    target that, once reached, holds until the end); None where it does not. A pair it does
    not reach keeps the choice of no flags set."""
    from .policy import _reached
    flat = policy[0].copy()
    mixed = False

    def prepare(configs: np.ndarray, memory: np.ndarray):
        def decide(tau: int) -> tuple[np.ndarray, np.ndarray]:
            nonlocal mixed
            flags = memory | settled_flags(mdp, reaches, tau)[configs]
            local = policy[flags, tau, configs].astype(np.int64)
            if len(configs):
                order = np.lexsort((local, configs))
                same = configs[order][1:] == configs[order][:-1]
                if (same & (local[order][1:] != local[order][:-1])).any():
                    mixed = True
                flat[tau, configs] = local
            return local, flags
        return decide

    for _ in _reached(mdp, prepare):
        if mixed:
            return None
    return flat
