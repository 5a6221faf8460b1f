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

from uvcheck.vocabulary import Direction, QueryKind

from .csr import as_scipy
from .query import END, Query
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


# ---- reachability under a policy, and controllers with memory ------------------------------
Prepare = Callable[[np.ndarray, np.ndarray], Callable[[int], tuple[np.ndarray, np.ndarray]]]
"""prepare(configs, memory) -> decide(τ) -> (local world choice, next memory) of each pair
(configs[i], memory[i]); `prepare` may precompute everything that does not depend on τ."""


def reachable_under(mdp: TimedMDP, choice_at: Callable[[int], np.ndarray]
                    ) -> Iterator[tuple[int, np.ndarray]]:
    """Yield (τ, configurations reachable at τ) for τ = 0..H when every configuration takes
    the local choice `choice_at(τ)[c]` (outcomes with probability 0 do not count)."""
    def prepare(configs, _memory):
        return lambda tau: (choice_at(tau)[configs], np.zeros(len(configs), np.int64))

    for tau, keys, _local, _next in _reached(mdp, prepare):
        yield tau, keys


def _reached(world: TimedMDP, prepare: Prepare
             ) -> Iterator[tuple[int, np.ndarray, np.ndarray, np.ndarray]]:
    """The forward sweep under a controller: yield (τ, keys, local, next memory) for τ = 0..H,
    where `keys` (sorted) are the (configuration c, memory m) pairs reached at τ as m·C + c and
    (`local`, `next memory`) the controller's decision for each. Reached pairs are kept as
    sorted keys, not as marks over every pair: a controller reaches few of them."""
    depth, h = world.max_delay + 1, world.horizon_steps
    c, a, width = world.n_configs, world.n_chance, world.width
    draws = as_scipy(world.chance)
    arrivals: list[list[np.ndarray]] = [[] for _ in range(depth)]  # keys, by τ mod depth
    drawn: list[list[np.ndarray]] = [[] for _ in range(depth)]  # chance keys m·A + k

    def draw(chance_keys: np.ndarray) -> np.ndarray:
        """The pairs a draw at these chance nodes can give (the draw keeps the memory)."""
        memory, node = np.divmod(chance_keys, a)
        sub = draws[node]
        counts = np.diff(sub.indptr)
        keys = np.repeat(memory, counts) * c + sub.indices
        return keys[sub.data > 0]

    start = np.array([world.initial if world.initial < c else world.initial - c], np.int64)
    (arrivals if world.initial < c else drawn)[0].append(start)
    for tau in range(h + 1):
        slot = tau % depth
        if drawn[slot]:
            arrivals[slot].append(draw(np.unique(np.concatenate(drawn[slot]))))
        keys = (np.unique(np.concatenate(arrivals[slot])) if arrivals[slot]
                else np.zeros(0, np.int64))
        arrivals[slot], drawn[slot] = [], []
        memory, configs = np.divmod(keys, c)
        local, nxt = (np.asarray(x, np.int64) for x in prepare(configs, memory)(tau))
        yield tau, keys, local, nxt
        if len(keys) == 0:
            continue
        sub = world.outcomes[world.choice_starts[configs] + local]
        delay, target = np.divmod(sub.indices.astype(np.int64), width)
        entry_memory = np.repeat(nxt, np.diff(sub.indptr))
        keep = (sub.data > 0) & (delay >= 1) & (tau + delay <= h) & (target < c + a)
        delay, target, entry_memory = delay[keep], target[keep], entry_memory[keep]
        direct = target < c
        for d in np.unique(delay):
            at = delay == d
            here, there = at & direct, at & ~direct
            arrivals[(tau + d) % depth].append(entry_memory[here] * c + target[here])
            drawn[(tau + d) % depth].append(entry_memory[there] * a + target[there] - c)


def controlled_chain(world: TimedMDP, n_memory: int, prepare: Prepare
                     ) -> tuple[TimedMDP, Callable[[int], np.ndarray]]:
    """The product of `world` with a controller of `n_memory` memory values, and the
    controller's decision as a policy of the product (see the module docstring).

    Only the (configuration, memory) pairs the controller reaches from the initial state
    (memory 0) within the horizon are in the product (`_reached`), numbered in the order of
    m·C + c; chance nodes likewise, in the order of m·A + k (the draw keeps the memory). A
    product choice is a world choice together with the memory it leaves behind, one for
    each that the controller picks where the pair is reached; its outcomes are the world
    choice's, with targets moved to the next memory's copy. An outcome that reaches no
    product pair (past the horizon, or of probability 0) reads the end column instead: past
    the horizon every column holds the end value, and 0 × a value adds nothing, so the
    values of the reached pairs are those of the whole product.
    """
    c, a, m = world.n_configs, world.n_chance, n_memory
    n_codes = int(np.diff(world.choice_starts).max()) * m
    visits = [(tau, keys, local * m + nxt) for tau, keys, local, nxt
              in _reached(world, prepare)]
    pairs = np.unique(np.concatenate([keys for _, keys, _ in visits]))
    choice_keys = np.unique(np.concatenate([keys * n_codes + codes
                                            for _, keys, codes in visits]))
    owner = np.searchsorted(pairs, choice_keys // n_codes)
    code = choice_keys % n_codes
    configs, memory = pairs % c, pairs // c
    world_rows = world.choice_starts[configs[owner]] + code // m
    sub = world.outcomes[world_rows]
    delay, target = np.divmod(sub.indices.astype(np.int64), world.width)
    entry_memory = np.repeat(code % m, np.diff(sub.indptr))
    direct, drawn = target < c, (target >= c) & (target < c + a)
    chance = np.unique(entry_memory[drawn] * a + target[drawn] - c)
    end = len(pairs) + len(chance)
    column = np.full(len(target), end, np.int64)
    column[direct] = _position(pairs, entry_memory[direct] * c + target[direct], end)
    column[drawn] = len(pairs) + _position(chance, entry_memory[drawn] * a + target[drawn] - c,
                                           end - len(pairs))
    outcomes = sp.csr_matrix((sub.data, delay * (end + 1) + column, sub.indptr),
                             shape=(len(world_rows), (world.max_delay + 1) * (end + 1)))
    choice_starts = np.searchsorted(owner, np.arange(len(pairs) + 1)).astype(np.int64)
    product = TimedMDP(world.horizon_steps, len(pairs), len(chance), world.max_delay,
                       choice_starts, world.choice_actions[world_rows], world.action_names,
                       outcomes, _chance_rows(world, pairs, chance),
                       {name: values[world_rows] for name, values in world.rewards.items()},
                       _initial(world, pairs, chance), {"config": configs, "memory": memory})
    decided = {tau: (np.searchsorted(pairs, keys),
                     np.searchsorted(choice_keys, keys * n_codes + codes))
               for tau, keys, codes in visits if len(keys)}
    del visits

    def policy_at(tau: int) -> np.ndarray:
        """The controller's choice where a pair is reached at τ; elsewhere the first choice
        (never followed from the initial state)."""
        local = np.zeros(len(pairs), np.int64)
        if tau in decided:
            at, choice = decided[tau]
            local[at] = choice - choice_starts[at]
        return local

    return product, policy_at


def _position(sorted_keys: np.ndarray, keys: np.ndarray, missing: int) -> np.ndarray:
    """Each key's index in `sorted_keys`, or `missing` where it is not there."""
    at = np.minimum(np.searchsorted(sorted_keys, keys), max(len(sorted_keys) - 1, 0))
    found = sorted_keys[at] == keys if len(sorted_keys) else np.zeros(len(keys), bool)
    return np.where(found, at, missing)


def _chance_rows(world: TimedMDP, pairs: np.ndarray, chance: np.ndarray) -> sp.csr_matrix:
    """The product's draws: chance node m·A + k draws world k's configurations with memory
    m (draws of probability 0, to pairs never reached, left out)."""
    c, a = world.n_configs, world.n_chance
    memory, node = np.divmod(chance, a) if a else (chance, chance)
    sub = as_scipy(world.chance)[node]
    keys = np.repeat(memory, np.diff(sub.indptr)) * c + sub.indices
    column = _position(pairs, keys, -1)
    keep = column >= 0
    row = np.repeat(np.arange(len(chance)), np.diff(sub.indptr))
    return sp.csr_matrix((sub.data[keep], (row[keep], column[keep])),
                         shape=(len(chance), len(pairs)))


def _initial(world: TimedMDP, pairs: np.ndarray, chance: np.ndarray) -> int:
    """The product's initial column: the world's with memory 0."""
    c = world.n_configs
    if world.initial < c:
        return int(np.searchsorted(pairs, world.initial))
    return len(pairs) + int(np.searchsorted(chance, world.initial - c))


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
