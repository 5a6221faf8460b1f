"""The time-layered MDP: transitions over configurations, each taking whole time steps.

A state of a mission model is (configuration, τ) with τ in 0..H, plus one end state. Every
action takes δ ≥ 1 steps, so instead of the flat matrix over all (configuration, τ) we store
one sparse matrix whose columns are (δ, target) pairs. Row-major over (δ, target), the targets
of a choice taken at time τ are the contiguous slice of the value buffer for layers τ..τ+Δmax,
so one backward sweep over τ computes the exact values with one sparse product per layer.

Columns of one layer (its `width`): the configurations, then *chance nodes* (an arrival whose
difficulty is not drawn yet: a distribution over configurations, see `chance`), then one
column for the end state. Outcomes past the horizon end the mission, and so does a choice
whose only entry is the end column (stop).
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, cast

import numpy as np

from .csr import SMALL_WORK, CodedCsr, CodedVector, as_scipy, distinct, from_arrays, is_small

if TYPE_CHECKING:
    from .csr import Matrix


@dataclass(frozen=True, eq=False)
class TimedMDP:
    """A mission MDP in time-layered form (see the module docstring).

    - `choice_starts[c]:choice_starts[c+1]` are the choices (rows) of configuration c;
      every configuration has at least one.
    - `outcomes`: shape (n_choices, (max_delay + 1) * width); column δ·width + j holds the
      probability that the choice takes δ steps and leads to column j.
    - `chance`: shape (n_chance, n_configs), each row a distribution over configurations.
      Both are CSR matrices: numpy-only for a small model, scipy's otherwise (`engine.csr`).
    - `rewards[name]`: per choice, earned when the choice ends within the horizon.
    - `initial`: the column of layer τ = 0 the mission starts in (a configuration or a chance
      node).
    - `factors`: per configuration, the value of each state factor (for labels and display;
      a layout may decode them when first read).
    - `earliest`, `chance_earliest` (optional): the earliest step at which each configuration
      and chance node can occur, non-decreasing; layer τ then needs only the prefix of
      configurations with earliest ≤ τ (`engine.prefix`). None: every layer needs them all.
    """

    horizon_steps: int
    n_configs: int
    n_chance: int
    max_delay: int
    choice_starts: np.ndarray
    choice_actions: np.ndarray
    action_names: tuple[str, ...]
    outcomes: Matrix
    chance: Matrix
    rewards: dict[str, np.ndarray]
    initial: int
    factors: Mapping[str, np.ndarray] = field(default_factory=dict)
    earliest: np.ndarray | None = None
    chance_earliest: np.ndarray | None = None

    @property
    def width(self) -> int:
        return self.n_configs + self.n_chance + 1

    @property
    def end_column(self) -> int:
        return self.n_configs + self.n_chance

    @property
    def n_choices(self) -> int:
        return int(self.choice_starts[-1])

    def choice_config(self) -> np.ndarray:
        """The configuration each choice belongs to."""
        return np.repeat(np.arange(self.n_configs), np.diff(self.choice_starts))

    def delays_and_targets(self) -> tuple[np.ndarray, np.ndarray]:
        """Per stored outcome entry (CSR order): its delay δ and its target column j."""
        return np.divmod(self.outcomes.indices, self.width)


@dataclass(frozen=True, eq=False)
class ChoiceBlock:
    """Choices that share their number of outcomes m: `configs[i]` gets a choice in slot
    `slots[i]` whose outcome j takes `delays[i, j]` steps to `targets[i, j]` with
    `probs[i, j]`. `targets` is (g, m); `slots`, `action` and the `rewards` values are one
    per choice or one for all, `delays` and `probs` (g, m) or one row (m,) for all."""

    configs: np.ndarray
    slots: np.ndarray | int
    delays: np.ndarray
    targets: np.ndarray
    probs: np.ndarray
    action: np.ndarray | int
    rewards: dict[str, np.ndarray | float]

    @property
    def n_outcomes(self) -> int:
        return int(self.targets.shape[1])


def assemble(horizon_steps: int, n_configs: int, n_chance: int, rows: np.ndarray,
             slots: np.ndarray, delays: np.ndarray, targets: np.ndarray, probs: np.ndarray,
             actions: np.ndarray, action_names: tuple[str, ...],
             rewards: dict[str, np.ndarray], chance: Matrix, initial: int,
             factors: Mapping[str, np.ndarray]) -> TimedMDP:
    """Build a TimedMDP from outcome entries, without a loop over states.

    Each entry belongs to choice (`rows[i]` = configuration, `slots[i]` = the choice's slot
    within the configuration), takes `delays[i]` steps to `targets[i]` with `probs[i]`.
    `actions` and the `rewards` values are given per entry and must agree within a choice.
    Choices are ordered by configuration, then by slot.
    """
    column = lambda a: np.asarray(a)[:, None]  # noqa: E731 - each entry a block row of one
    block = ChoiceBlock(np.asarray(rows), np.asarray(slots), column(delays), column(targets),
                        column(probs), np.asarray(actions),
                        {name: np.asarray(v) for name, v in rewards.items()})
    return assemble_blocks(horizon_steps, n_configs, n_chance, [block], action_names,
                           tuple(rewards), chance, initial, factors)


def assemble_blocks(horizon_steps: int, n_configs: int, n_chance: int,
                    blocks: list[ChoiceBlock], action_names: tuple[str, ...],
                    reward_names: tuple[str, ...], chance: Matrix, initial: int,
                    factors: Mapping[str, np.ndarray],
                    keep_codes: Callable[[int], bool] | None = None) -> TimedMDP:
    """Build a TimedMDP from blocks of choices (`ChoiceBlock`), without a loop over states.

    Choices are ordered by configuration, then by slot; blocks that give the same
    (configuration, slot) make one choice of all their outcomes (their action and rewards
    must agree). Each choice's entries are in block order, then outcome order, before the
    columns are sorted and duplicates summed. The outcome matrix is written in place from
    the blocks, which are taken off `blocks` as they are used (no entry-sized copies of
    them, no triplet form: the entries are the build's peak). `keep_codes(max_delay)`: whether
    a large model's outcomes are to be a `CodedCsr` (its sweeps decode them by pieces); they
    are then made without the float64 values where no row repeats a column.
    """
    blocks[:] = [_within(b, horizon_steps) for b in blocks if len(b.configs) and b.n_outcomes]
    sizes = np.array([len(b.configs) for b in blocks], np.int64)
    max_slot = max([int(np.max(b.slots)) for b in blocks], default=0) + 1
    max_delay = max([int(np.max(b.delays)) for b in blocks], default=0)
    width = n_configs + n_chance + 1
    key_type = _index_type(n_configs * max_slot)
    keys = np.empty(int(sizes.sum()), key_type)  # (configuration, slot) of each block row
    part = keys[:0]  # (each block's part of the keys, a view)
    for b, start in zip(blocks, np.cumsum(sizes) - sizes):
        part = keys[start:start + len(b.configs)]
        np.multiply(b.configs, max_slot, out=part, casting="unsafe")
        part += b.slots
    choice_keys, block_choice = _number_choices(keys, n_configs * max_slot)
    del keys, part  # (the last part is a view of the keys: it would keep them)
    n_choices = len(choice_keys)
    # (the configuration of each choice in place of its key, and the changes between them
    # as flags: arrays of 8 bytes a choice were the build's peak, ring of 40 shelves 70
    # bytes a configuration)
    choice_rows = choice_keys
    choice_rows //= max_slot
    changes = np.count_nonzero(choice_rows[1:] != choice_rows[:-1])
    distinct = changes + 1 if len(choice_rows) else 0
    if distinct != n_configs:  # (choice_rows is sorted)
        raise ValueError("every configuration needs at least one choice (stop)")
    choice_starts = np.searchsorted(choice_rows, np.arange(n_configs + 1)).astype(np.int64)
    del choice_keys, choice_rows
    # (outcomes a block row: few, so int32; the sum in int64)
    outcomes_per_row = np.repeat(np.array([b.n_outcomes for b in blocks], np.int32), sizes)
    nnz = int(outcomes_per_row.sum(dtype=np.int64))
    column_type = _index_type(max((max_delay + 1) * width, nnz + 1))
    starts, indptr = _first_entries(block_choice, outcomes_per_row, n_choices, column_type)
    del outcomes_per_row
    indices = np.empty(nnz, column_type)
    # The probabilities are written as codes into the table of the blocks' distinct ones
    # (by their bits), decoded once the blocks are gone: a byte an entry instead of eight
    # at the build's peak (ring of 40 shelves: 56 bytes a configuration), the same values.
    table = _distinct_bits([b.probs for b in blocks])
    codes: np.ndarray = np.empty(nnz, _code_type(len(table)))
    choice_actions = np.zeros(n_choices, np.int16 if len(action_names) < 2**15 else np.int32)
    # A large model swept by prefix layers keeps its rewards as a code per choice into the
    # table of the blocks' distinct ones (`CodedVector`: ring of 20 shelves, 34 bytes a
    # configuration to 4), written as codes here.
    small = nnz * (horizon_steps + 1) <= SMALL_WORK
    by_codes = not small and keep_codes is not None and keep_codes(max_delay)
    reward_table = _distinct_bits([0.0] + [v for b in blocks for v in b.rewards.values()])
    choice_rewards = {name: np.zeros(n_choices, _code_type(len(reward_table))) if by_codes
                      else np.zeros(n_choices) for name in reward_names}
    zero = _codes_of(0.0, reward_table)
    if by_codes and zero:
        for codes_of_reward in choice_rewards.values():
            codes_of_reward.fill(zero)
    at = 0
    while blocks:
        b = blocks.pop(0)
        g, m = len(b.configs), b.n_outcomes
        ids = block_choice[at:at + g]
        first = indptr[ids] if starts is None else starts[at:at + g]
        where = first[:, None] + np.arange(m, dtype=column_type)
        cells = np.broadcast_to(np.asarray(b.delays), (g, m)).astype(column_type)
        cells *= column_type(width)
        cells += b.targets
        indices[where] = cells
        del cells
        codes[where] = np.broadcast_to(_codes_of(b.probs, table), (g, m))
        choice_actions[ids] = b.action
        for name in reward_names:
            earned = b.rewards.get(name, 0.0)
            choice_rewards[name][ids] = _codes_of(earned, reward_table) if by_codes else earned
        at += g
        del b, where, ids, first
    del starts, block_choice
    rewards = choice_rewards
    if by_codes:  # (read as the float64 arrays they stand for: typed as those)
        rewards = {name: cast(np.ndarray, CodedVector(codes_of_reward,
                                                      reward_table.view(np.float64)))
                   for name, codes_of_reward in choice_rewards.items()}
    # A small model's matrices stay in numpy (`engine.csr`); a large one's are scipy's.
    shape = (n_choices, (max_delay + 1) * width)
    if by_codes and _canonical_rows(indices, indptr):  # (as scipy's: nothing to sort or sum)
        outcomes: Matrix = CodedCsr(codes, table.view(np.float64), indices, indptr, shape)
    else:
        data = table.view(np.float64)[codes]
        del codes
        outcomes = from_arrays(data, indices, indptr, shape, small)
        outcomes.sum_duplicates()
    if is_small(chance) and not small:
        chance = as_scipy(chance)
    return TimedMDP(horizon_steps, n_configs, n_chance, max_delay, choice_starts,
                    choice_actions, action_names, outcomes, chance, rewards, initial, factors)


def _code_type(distinct: int) -> type[np.unsignedinteger]:
    """The narrowest code of a table of `distinct` values."""
    return np.uint8 if distinct <= 2**8 else np.uint16 if distinct <= 2**16 else np.uint32


def _canonical_rows(indices: np.ndarray, indptr: np.ndarray, chunk: int = 1 << 20) -> bool:
    """Whether every row's columns increase (none repeated), a chunk of entries at a time."""
    for low in range(0, len(indices) - 1, chunk):
        high = min(low + chunk + 1, len(indices))
        rising = indices[low + 1:high] > indices[low:high - 1]
        # (a row's first entry may be below the last one's of the row before)
        firsts = indptr[np.searchsorted(indptr, low + 1):np.searchsorted(indptr, high)]
        rising[firsts[(firsts > low) & (firsts < high)] - low - 1] = True
        if not rising.all():
            return False
    return True


def _distinct_bits(probs: list) -> np.ndarray:
    """The distinct float64 values among `probs` (arrays), as sorted uint64 bits."""
    return distinct(np.sort(np.concatenate(
        [np.zeros(0, np.uint64)] + [np.asarray(p, float).ravel().view(np.uint64) for p in probs])))


def _codes_of(probs, table: np.ndarray) -> np.ndarray:
    """Each value's position in `table` (`_distinct_bits`, which holds it)."""
    return np.searchsorted(table, np.asarray(probs, float).view(np.uint64))


def _within(block: ChoiceBlock, horizon_steps: int) -> ChoiceBlock:
    """The block with every delay past the horizon as H + 1: from any τ ≥ 0 such an
    outcome lands past the horizon, where every layer has the same value, so its exact
    delay needs no columns (one outcome of 10^6 s in a 12-step model made 200,000 layers
    of columns and minutes of solving)."""
    beyond = horizon_steps + 1
    if int(np.max(block.delays)) <= beyond:
        return block
    return replace(block, delays=np.minimum(block.delays, beyond))


# Block rows are counted into their choices this many at a time (`_first_entries`).
ROW_PIECE = 1 << 20


def _first_entries(block_choice: np.ndarray, outcomes: np.ndarray, n_choices: int,
                   index_type: type[np.signedinteger]
                   ) -> tuple[np.ndarray | None, np.ndarray]:
    """(the first entry of each block row, the row pointer of the choices), in `index_type`:
    a choice's entries are those of its block rows one after another, in block order. The
    first entries are None where every block row is a choice of its own: its first entry is
    then its choice's, read from the row pointer (ring of 20 shelves: 17 bytes a
    configuration less at the build's peak)."""
    # Counted in whole numbers a piece of rows at a time: a bincount with weights would
    # make float64 copies of the rows and their counts (ring of 20 shelves: 100 bytes a
    # configuration at the build's peak).
    indptr = np.zeros(n_choices + 1, np.int64)
    for at in range(0, len(block_choice), ROW_PIECE):
        np.add.at(indptr[1:], block_choice[at:at + ROW_PIECE], outcomes[at:at + ROW_PIECE])
    np.cumsum(indptr, out=indptr)
    indptr = indptr.astype(index_type)
    if n_choices == len(block_choice):
        return None, indptr
    starts = indptr[:-1][block_choice]
    if n_choices < len(block_choice):  # rows merged into one choice: each after the earlier
        order = np.argsort(block_choice, kind="stable")
        before = np.cumsum(outcomes[order], dtype=np.int64) - outcomes[order]
        ordered = block_choice[order]
        new = np.ones(len(order), bool)
        new[1:] = ordered[1:] != ordered[:-1]
        group_start = np.maximum.accumulate(np.where(new, np.arange(len(order)), 0))
        starts[order] += before - before[group_start]
    return starts.astype(index_type, copy=False), indptr


def _index_type(size: int) -> type[np.signedinteger]:
    """The narrowest of int32 and int64 that holds every index below `size`."""
    return np.int32 if size < 2**31 else np.int64


def _number_choices(keys: np.ndarray, space: int) -> tuple[np.ndarray, np.ndarray]:
    """np.unique(keys, return_inverse=True) for keys in 0..space-1: by marking the keys used
    and counting them (no sort) where the key space is not much larger than the entries.
    The inverse is int32 where it fits (there are fewer choices than keys)."""
    rank_type = _index_type(min(space, len(keys)))
    if space > 4 * len(keys) + 4096:  # a sort (numpy's hash-based unique is slower)
        order = np.argsort(keys)
        ordered = keys[order]
        new = np.empty(len(keys), bool)
        new[:1] = True
        np.not_equal(ordered[1:], ordered[:-1], out=new[1:])
        inverse = np.empty(len(keys), rank_type)
        inverse[order] = np.cumsum(new) - 1
        return ordered[new], inverse
    used = np.zeros(space, dtype=bool)
    used[keys] = True
    # (in place: numpy's cumsum of the marks in another type first casts them all, and the
    # rank less one was a third array over the key space; on the ring of 40 shelves these
    # were the build's peak, 112 bytes a configuration instead of 56)
    rank = used.astype(rank_type)
    np.cumsum(rank, out=rank)
    rank -= 1
    inverse = rank[keys]
    del rank  # (before the keys used are listed: the two were the peak next, 35 bytes more)
    return np.flatnonzero(used), inverse
