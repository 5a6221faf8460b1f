"""Memoryless policies of a time-layered MDP, and controllers with memory run on one.

- `PolicyTable`: a choice for every (τ, configuration) of a `TimedMDP`, e.g. the optimal
  policy of `sweep.solve(..., keep_policy=True)`, or a table read back from a file whose gaps
  were filled by the fallback rule (`from_entries`).
- `reachable_under`: the (τ, configuration) pairs reached from the initial state when every
  decision follows a given policy (a forward sweep over τ, like `reachability`).
- `controlled_chain` / `evaluate_controller`: the exact expected value of a controller with
  finite memory (say, the macro action in progress of a translated policy) in a world MDP.
  The product of the world's configurations with the controller's memory values is itself a
  `TimedMDP`; its choices at a product configuration are the (world choice, next memory)
  pairs the controller ever picks there, and the controller's decision at τ selects one. So
  `sweep.evaluate` on the product is the value of the induced Markov chain, exactly.
"""
from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .csr import as_scipy
from .query import END, Direction, Query, QueryKind
from .sweep import evaluate
from .timed import TimedMDP

# Where a table entry came from (PolicyTable.source)
OWN, EARLIER, LATER, NEIGHBOUR, STOPPED = 0, 1, 2, 3, 4
SOURCE_NAMES = {OWN: "own", EARLIER: "nearest earlier time", LATER: "nearest later time",
                NEIGHBOUR: "nearest difficulty", STOPPED: "stop"}


@dataclass(frozen=True, eq=False)
class PolicyTable:
    """`choice[τ, c]`: the local index of the choice taken in configuration c at time τ.

    `source[τ, c]` (None: all `OWN`) tells where an entry came from: the policy's own
    decision, or the fallback rule of `from_entries` (`EARLIER`, `LATER`, `STOPPED`).
    """

    mdp: TimedMDP
    choice: np.ndarray
    source: np.ndarray | None = None

    @property
    def horizon_steps(self) -> int:
        return self.choice.shape[0] - 1

    def choice_at(self, tau: int) -> np.ndarray:
        return self.choice[tau].astype(np.int64)

    def actions(self, tau, configs) -> np.ndarray:
        """The action ids (into `mdp.action_names`) chosen at (τ, configs)."""
        local = self.choice[tau, configs].astype(np.int64)
        return self.mdp.choice_actions[self.mdp.choice_starts[configs] + local]

    def is_fallback(self, tau, configs) -> np.ndarray:
        if self.source is None:
            return np.zeros(np.broadcast(np.asarray(tau), np.asarray(configs)).shape, bool)
        return self.source[tau, configs] != OWN


def local_choices(mdp: TimedMDP) -> np.ndarray:
    """(n_configs, n_actions): the local index of each action among a configuration's
    choices, -1 where the configuration does not have it (the first, if it has it twice)."""
    owner = mdp.choice_config()
    local = np.arange(mdp.n_choices) - mdp.choice_starts[owner]
    table = np.full((mdp.n_configs, len(mdp.action_names)), -1,
                    dtype=np.int16 if len(mdp.action_names) < 32000 else np.int32)
    table[owner[::-1], mdp.choice_actions[::-1]] = local[::-1]
    return table


def from_entries(mdp: TimedMDP, taus: np.ndarray, configs: np.ndarray, local: np.ndarray,
                 difficulty_of: np.ndarray | None = None) -> PolicyTable:
    """A full table from some (τ, configuration, local choice) entries.

    Fallback rule for a (τ, c) without an entry:
    1. the decision of the same configuration at the nearest earlier time that has one;
    2. if there is none, at the nearest later time;
    3. if the configuration has no entry at all: the decision (by 1–2, at the same time) of
       the configuration that differs only in the difficulty, the nearest difficulty first
       (ties: the lower index), among those with entries, if its action is available here.
       `difficulty_of[c, d]` is the configuration equal to c but with difficulty d (-1 where
       there is none); without it, this step is skipped;
    4. otherwise stop (local choice 0, which is stop in every mission model).
    """
    h = mdp.horizon_steps
    choice = np.full((h + 1, mdp.n_configs), -1, dtype=np.int32)
    choice[np.asarray(taus, np.int64), np.asarray(configs, np.int64)] = local
    known = choice >= 0
    times = np.arange(h + 1, dtype=np.int32)[:, None]
    earlier = np.maximum.accumulate(np.where(known, times, -1), axis=0)
    later = np.minimum.accumulate(np.where(known, times, h + 1)[::-1], axis=0)[::-1]
    source = np.full(choice.shape, STOPPED, dtype=np.int8)
    source[later <= h] = LATER
    source[earlier >= 0] = EARLIER
    source[known] = OWN
    pick = np.where(earlier >= 0, earlier, np.where(later <= h, later, 0))
    filled = np.take_along_axis(choice, pick, axis=0)
    filled[source == STOPPED] = 0
    del earlier, later, pick
    has = np.asarray(known.any(axis=0))  # one flag per configuration
    if difficulty_of is not None and not has.all():
        _borrow(mdp, filled, source, has, np.asarray(difficulty_of, np.int64))
    return PolicyTable(mdp, filled.astype(np.int16), source)


def _borrow(mdp: TimedMDP, filled: np.ndarray, source: np.ndarray, has: np.ndarray,
            difficulty_of: np.ndarray) -> None:
    """Step 3 of `from_entries`, in place."""
    n_diff = difficulty_of.shape[1]
    configs = np.arange(mdp.n_configs)
    own = np.argmax(difficulty_of == configs[:, None], axis=1)  # each config's difficulty
    lacking = np.flatnonzero(~has)
    donor = np.full(len(lacking), -1, np.int64)
    for distance in range(1, n_diff):
        for other in (own[lacking] - distance, own[lacking] + distance):
            free = donor < 0
            inside = free & (other >= 0) & (other < n_diff)
            candidate = np.full(len(lacking), -1, np.int64)
            candidate[inside] = difficulty_of[lacking[inside], other[inside]]
            good = inside & (candidate >= 0)
            good[good] = has[candidate[good]]
            donor[good] = candidate[good]
    found = donor >= 0
    if not found.any():
        return
    target, donor = lacking[found], donor[found]
    actions = mdp.choice_actions[mdp.choice_starts[donor][None, :] + filled[:, donor]]
    table = local_choices(mdp)
    mapped = table[target[None, :], actions].astype(np.int32)
    filled[:, target] = np.where(mapped >= 0, mapped, 0)
    source[:, target] = np.where(mapped >= 0, NEIGHBOUR, STOPPED)


def reachable_under(mdp: TimedMDP, choice_at: Callable[[int], np.ndarray]
                    ) -> Iterator[tuple[int, np.ndarray]]:
    """Yield (τ, configurations reachable at τ) for τ = 0..H when every configuration takes
    the local choice `choice_at(τ)[c]` (outcomes with probability 0 do not count)."""
    depth = mdp.max_delay + 1
    h, c, a, width = mdp.horizon_steps, mdp.n_configs, mdp.n_chance, mdp.width
    pattern = as_scipy(mdp.chance).copy()
    pattern.data = (pattern.data > 0).astype(float)
    future = np.zeros((depth, c), dtype=bool)
    if mdp.initial < c:
        future[0, mdp.initial] = True
    else:
        future[0] = pattern[mdp.initial - c].toarray()[0] > 0
    for tau in range(h + 1):
        here = future[tau % depth].copy()
        future[tau % depth] = False
        configs = np.flatnonzero(here)
        yield tau, configs
        if len(configs) == 0:
            continue
        rows = mdp.choice_starts[configs] + choice_at(tau)[configs]
        sub = mdp.outcomes[rows]
        delay, target = np.divmod(sub.indices, width)
        keep = (sub.data > 0) & (delay >= 1) & (tau + delay <= h) & (target < c + a)
        delay, target = delay[keep], target[keep]
        direct = target < c
        future[(tau + delay[direct]) % depth, target[direct]] = True
        if a and (~direct).any():
            hits = sp.csr_matrix((np.ones(int((~direct).sum())),
                                  (delay[~direct], target[~direct] - c)), shape=(depth, a))
            reached = (hits @ pattern).toarray() > 0  # (delay, config)
            for d in np.flatnonzero(reached.any(axis=1)):
                future[(tau + d) % depth] |= reached[d]


# ---- controllers with memory ------------------------------------------------------------
Prepare = Callable[[np.ndarray, np.ndarray], Callable[[int], tuple[np.ndarray, np.ndarray]]]
"""prepare(configs, memory) -> decide(τ) -> (local world choice, next memory) of each pair
(configs[i], memory[i]); `prepare` may precompute everything that does not depend on τ."""


def controlled_chain(world: TimedMDP, n_memory: int, prepare: Prepare
                     ) -> tuple[TimedMDP, Callable[[int], np.ndarray]]:
    """The product of `world` with a controller of `n_memory` memory values, and the
    controller's decision as a policy of the product (see the module docstring).

    Product configuration m·C + c is (world configuration c, memory m); product chance node
    m·A + k is world chance node k reached with memory m (the draw keeps the memory). A
    product choice is a world choice together with the memory it leaves behind; its outcomes
    are the world choice's, with targets moved to the next memory's copy.
    """
    c, a, m = world.n_configs, world.n_chance, n_memory
    p = m * c
    configs = np.tile(np.arange(c, dtype=np.int64), m)
    memory = np.repeat(np.arange(m, dtype=np.int64), c)
    decide = prepare(configs, memory)
    n_codes = int(np.diff(world.choice_starts).max()) * m
    seen = np.zeros((p, n_codes), dtype=bool)
    rows = np.arange(p)

    def codes(tau: int) -> np.ndarray:
        local, nxt = decide(tau)
        return np.asarray(local, np.int64) * m + np.asarray(nxt, np.int64)

    for tau in range(world.horizon_steps + 1):
        seen[rows, codes(tau)] = True
    owner, code = np.nonzero(seen)  # row-major: by product configuration, then code
    world_rows = world.choice_starts[configs[owner]] + code // m
    next_memory = code % m
    sub = world.outcomes[world_rows]
    delay, target = np.divmod(sub.indices.astype(np.int64), world.width)
    entry_memory = np.repeat(next_memory, np.diff(sub.indptr))
    width = m * (c + a) + 1
    column = np.where(target < c, entry_memory * c + target,
                      np.where(target < c + a, m * c + entry_memory * a + (target - c),
                               m * (c + a)))
    outcomes = sp.csr_matrix((sub.data, delay * width + column, sub.indptr),
                             shape=(len(world_rows), (world.max_delay + 1) * width))
    choice_starts = np.searchsorted(owner, np.arange(p + 1)).astype(np.int64)
    chance = sp.kron(sp.identity(m, format="csr"), as_scipy(world.chance), format="csr")
    initial = world.initial if world.initial < c else m * c + (world.initial - c)
    product = TimedMDP(world.horizon_steps, p, m * a, world.max_delay, choice_starts,
                       world.choice_actions[world_rows], world.action_names, outcomes, chance,
                       {name: values[world_rows] for name, values in world.rewards.items()},
                       int(initial), {"config": configs, "memory": memory})
    rank = (np.cumsum(seen, axis=1) - 1).astype(np.int16 if n_codes < 32000 else np.int32)
    del seen

    def policy_at(tau: int) -> np.ndarray:
        return rank[rows, codes(tau)].astype(np.int64)

    return product, policy_at


def controller_value(world: TimedMDP, n_memory: int, prepare: Prepare,
                     query_for: Callable[[TimedMDP, np.ndarray], Query]) -> float:
    """The exact value, from the initial state with memory 0, of the query
    `query_for(mdp, world_config)` under the controller: `mdp` is `world` itself (a
    controller without memory is a policy of the world, `sweep.evaluate`) or its product with
    the memory (`controlled_chain`), and `world_config[c]` the world configuration of each of
    its configurations."""
    if n_memory == 1:
        every = np.arange(world.n_configs, dtype=np.int64)
        decide = prepare(every, np.zeros(world.n_configs, dtype=np.int64))
        return evaluate(world, query_for(world, every),
                        lambda tau: np.asarray(decide(tau)[0], np.int64)).initial_value
    product, policy_at = controlled_chain(world, n_memory, prepare)
    return evaluate(product, query_for(product, product.factors["config"]),
                    policy_at).initial_value


def evaluate_controller(world: TimedMDP, reward: str, n_memory: int, prepare: Prepare) -> float:
    """The exact expected total `reward` of the controller in `world` (`controller_value`)."""
    return controller_value(world, n_memory, prepare, lambda mdp, _: Query(
        QueryKind.REWARD, Direction.MAX, END, mdp.rewards[reward]))
