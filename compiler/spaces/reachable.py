"""The free-navigation configurations a time bound reaches, with the earliest step of each.

e(c), the earliest step at which configuration c can occur, is a shortest path over
configurations where every choice costs its *minimum* delay. The exploration runs rounds
τ = 0, 1, ..., H of a bucket queue: the configurations first met at τ are expanded all at
once (every move from their node, every service step of the task there) and their
successors land in the buckets τ + δ_min. Keys are packed level words (`level_keys`), so
the cost follows the reachable configurations, never the levels^N of the dense layout.

`ReachableLayout` numbers the configurations in order of e(c) (so the configurations of
layer τ are a prefix, see `engine.prefix`), and the chance nodes (an arrival whose
difficulty is not drawn yet) likewise; its lookups turn factors into indices.
"""
from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from uvcheck.engine.csr import SMALL_WORK, from_coo
from uvcheck.engine.layers import PIECE_ROWS, PREFIX_BYTES, PrefixLayers
from uvcheck.errors import BudgetError

from .. import model as m
from ..variants import Variant
from .base import highest_level, service_steps
from .free_navigation import BYTES_PER_VALUE
from .level_keys import KeyCodec, SortedRuns, sorted_unique

if TYPE_CHECKING:
    from uvcheck.engine.csr import Matrix


@dataclass(frozen=True, eq=False)
class Distributions:
    """The mission's delays in steps, as the builder and the exploration read them."""

    observed: bool
    adaptive: bool  # re-draw after each service step (I-AD)
    single: bool
    n_difficulties: int  # D: difficulty codes 0..D-1, and D = chance
    node_task: np.ndarray  # task index per node, -1
    level_counts: np.ndarray  # L_k + 1
    support: np.ndarray  # (K, D) bool: P_k(d) > 0
    draws: np.ndarray  # per node: an arrival there draws the difficulty (a chance node)
    edges: list  # (source, target, steps, probs) per edge, in the mission's order
    serves: dict  # (k, low, high, d) -> (steps, probs); d = 0 where none is observed

    @classmethod
    def of(cls, mission: m.Mission, variant: Variant) -> "Distributions":
        # no difficulty declared (a mission without tasks): nothing to observe, and no code
        # of a difficulty may stand for "not drawn yet"
        observed = variant.observes_difficulty and bool(mission.difficulty_names)
        single = variant.single
        n_diff = len(mission.difficulty_names) if observed else 1
        node_task = np.full(len(mission.nodes), -1, np.int64)
        for k, task in enumerate(mission.tasks):
            node_task[task.node] = k
        counts = np.array([mission.services[t.service].max_level + 1 for t in mission.tasks],
                          np.int64)
        support = np.zeros((len(mission.tasks), n_diff), bool)
        serves = {}
        for k, task in enumerate(mission.tasks):
            if observed:
                support[k] = np.asarray(task.difficulty[:n_diff]) > 0
            top = int(counts[k]) - 1
            for low, high in variant.serve_pairs(top):
                for d in range(n_diff):
                    serves[(k, low, high, d)] = service_steps(mission, task, low, high,
                                                              d if observed else None)
        edges = [(e.source, e.target, *steps)
                 for e, steps in zip(mission.edges, mission.in_steps.edges)]
        return cls(observed, variant.redraws, single, n_diff, node_task, counts, support,
                   (node_task >= 0) & observed, edges, serves)

    @property
    def max_step(self) -> int:
        """The most levels one service action raises."""
        return int(self.level_counts.max()) - 1 if self.single and len(self.level_counts) else 1

    @cached_property
    def serve_min(self) -> np.ndarray:
        """(K, Lmax, Lmax + 1, D): the shortest delay of each service action (0: none)."""
        top = int(self.level_counts.max()) if len(self.level_counts) else 1
        table = np.zeros((len(self.level_counts), top, top + 1, self.n_difficulties), np.int64)
        for (k, low, high, d), (steps, _) in self.serves.items():
            table[k, low, high, d] = steps.min()
        return table

    @cached_property
    def moves_by_source(self):
        """(first edge per node + total, edge ids ordered by source, target, shortest delay)."""
        source = np.array([e[0] for e in self.edges], np.int64)
        order = np.argsort(source, kind="stable")
        first = np.searchsorted(source[order], np.arange(len(self.node_task) + 1))
        target = np.array([e[1] for e in self.edges], np.int64)
        shortest = np.array([e[2].min() for e in self.edges], np.int64)
        return first, order, target, shortest

    @cached_property
    def probabilities(self) -> int:
        """How many distinct probabilities the build's outcomes take (at most: the moves'
        and the services', and a stop's 1)."""
        probs = [np.asarray(p, float).ravel() for *_, p in self.edges]
        probs += [np.asarray(p, float).ravel() for _, p in self.serves.values()]
        return len(sorted_unique(np.concatenate(probs + [np.ones(1)]).view(np.uint64)))

    @property
    def reward_values(self) -> int:
        """How many distinct rewards a choice earns at most: one per service action (of
        any structure), and 0."""
        return len(self.serves) + 1

    @property
    def longest_into_configs(self) -> int:
        """The most steps an action that lands in a configuration takes (a move to a node
        that draws no difficulty, a service but one that re-draws where it is drawn; the
        value layers keep a layer's configurations that long, `engine.layers`)."""
        return max([int(s.max()) for _, target, s, _ in self.edges if not self.draws[target]]
                   + [int(s.max()) for (k, _, _, _), (s, _) in self.serves.items()
                      if not (self.adaptive and self.draws[self.node_of_task[k]])] + [0])

    @cached_property
    def node_of_task(self) -> np.ndarray:
        return np.flatnonzero(self.node_task >= 0)[np.argsort(
            self.node_task[self.node_task >= 0])]

    @property
    def longest_delay(self) -> int:
        """The most steps any one action takes (Δmax, at least 1)."""
        return max([int(s.max()) for _, _, s, _ in self.edges]
                   + [int(s.max()) for s, _ in self.serves.values()] + [1])

    def choice_sizes(self, horizon_steps: int
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The choices and outcome entries a configuration gets in the build (for the
        guard): per node, those of stop and the moves from it, (choices, entries); per
        (task, level, difficulty code), those of its service actions from that level. An
        entry per distinct delay, as the build stores them (every delay past the horizon
        as one, `engine.timed`)."""
        def entries(steps: np.ndarray) -> int:
            return len(sorted_unique(np.minimum(steps, horizon_steps + 1).ravel()))

        first, order, _, _ = self.moves_by_source
        per_edge = np.array([entries(e[2]) for e in self.edges], np.int64)[order]
        node_entries = 1 + np.add.reduceat(np.append(per_edge, 0), first[:-1]) * (
            first[1:] > first[:-1])
        node_choices = 1 + np.diff(first)
        top = int(self.level_counts.max()) if len(self.level_counts) else 1
        shape = (len(self.level_counts), top, self.n_difficulties)
        serve_choices, serve_entries = np.zeros(shape, np.int64), np.zeros(shape, np.int64)
        for (k, low, _, d), (steps, _) in self.serves.items():
            serve_choices[k, low, d] += 1
            serve_entries[k, low, d] += entries(steps)
        return node_choices, node_entries, serve_choices, serve_entries


@dataclass(frozen=True, eq=False)
class ReachableLayout:
    """The reachable configurations and chance nodes, each numbered in order of e(c)."""

    mission: m.Mission
    variant: Variant
    horizon_steps: int
    dists: Distributions
    codec: KeyCodec
    keys: np.ndarray  # (C, W) uint64, by e(c)
    earliest: np.ndarray  # e(c), non-decreasing
    chance_keys: np.ndarray  # (A, W), code = chance
    chance_earliest: np.ndarray

    @property
    def n_configs(self) -> int:
        return len(self.keys)

    @property
    def n_chance(self) -> int:
        return len(self.chance_keys)

    @property
    def end_column(self) -> int:
        return self.n_configs + self.n_chance

    @cached_property
    def _index(self):
        """Every column's key sorted, and the column (config, then chance) of each."""
        both = self.codec.sortable(np.concatenate([self.keys, self.chance_keys]))
        order = np.argsort(both, kind="stable")
        return both[order], order.astype(np.int32 if len(order) < 2**31 else np.int64)

    def forget_index(self) -> None:
        """Drop the sorted keys of `column_of` (made again when next asked): the build's
        lookups are their main user, and they take as much as the keys and a column each
        (ring_20 at 50 s: 5.7 MB through the assembly, the count and the solve)."""
        self.__dict__.pop("_index", None)

    def column_of(self, keys: np.ndarray) -> np.ndarray:
        """The column of each key row (a configuration or a chance node), -1 where the key
        is not reachable within the horizon."""
        ordered, column = self._index
        if len(ordered) == 0:
            return np.full(len(keys), -1, np.int64)
        query = self.codec.sortable(keys)
        at = np.minimum(np.searchsorted(ordered, query), len(ordered) - 1)
        return np.where(ordered[at] == query, column[at], -1).astype(np.int64)

    def lookup(self, node, levels, difficulty, served) -> np.ndarray:
        """The configuration of each (node, levels (n × K), difficulty, served), -1 where it
        is not reachable within the horizon (or not a state of this variant)."""
        node = np.asarray(node, np.int64)
        levels = np.asarray(levels, np.int64).reshape(len(node), -1)
        difficulty = np.asarray(difficulty, np.int64)
        served = np.asarray(served, np.int64)
        counts, node_task = self.dists.level_counts, self.dists.node_task
        safe = np.clip(node, 0, len(node_task) - 1)
        task = node_task[safe]
        code = np.where(self.dists.draws[safe], difficulty, 0)
        ok = ((node >= 0) & (node < len(node_task))
              & ((levels >= 0) & (levels < counts)).all(axis=1)
              & (code >= 0) & (code < self.dists.n_difficulties)
              & (served >= 0) & (served <= (self.dists.single & (task >= 0))))
        keys = self.codec.encode(np.where(ok, node, 0), np.where(ok, code, 0),
                                 np.where(ok, served, 0), np.where(ok[:, None], levels, 0))
        column = self.column_of(keys)
        return np.where(ok & (column >= 0) & (column < self.n_configs), column, -1)

    def factors(self) -> LayoutFactors:
        """As the dense layout's: node, difficulty (-1 where none is observed), levels
        (C × K int8), served; each decoded from the keys when first read."""
        return LayoutFactors(self)

    def chance_matrix(self) -> Matrix:
        """Per chance node, its distribution over the configurations of each difficulty."""
        node, _, _ = self.codec.header(self.chance_keys)
        rows, cols, vals = [], [], []
        for d in range(self.dists.n_difficulties):
            p = np.array([self.mission.tasks[k].difficulty[d] if len(
                self.mission.tasks[k].difficulty) > d else 0.0
                for k in range(len(self.mission.tasks))] + [0.0])[self.dists.node_task[node]]
            hit = np.flatnonzero(p > 0)
            target = self.column_of(self.codec.with_header(self.chance_keys[hit], node[hit], d, 0))
            rows.append(hit)
            cols.append(target)
            vals.append(p[hit])
        if not rows or not sum(len(r) for r in rows):
            return from_coo(np.zeros(0), np.zeros(0, np.int64), np.zeros(0, np.int64),
                            (self.n_chance, self.n_configs))
        return from_coo(np.concatenate(vals), np.concatenate(rows), np.concatenate(cols),
                        (self.n_chance, self.n_configs))


class LayoutFactors(Mapping[str, np.ndarray]):
    """A reachable layout's factors (`ReachableLayout.factors`), each decoded from the keys
    the first time it is read and kept from then on: the keys hold them all, and a check
    whose properties name no level never needs the levels, a byte per configuration and
    task (ring of 40 shelves: 40 of the model's 250 bytes per configuration)."""

    NAMES = ("node", "difficulty", "levels", "served")

    def __init__(self, layout: ReachableLayout):
        self._layout = layout
        self._made: dict[str, np.ndarray] = {}

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self.NAMES:
            raise KeyError(name)
        if name not in self._made:
            layout = self._layout
            if name == "levels":
                self._made[name] = layout.codec.levels(layout.keys)
            else:  # (the header's three together: one pass over the keys)
                node, code, served = layout.codec.header(layout.keys)
                self._made["difficulty"] = np.where(layout.dists.draws[node], code,
                                                    -1).astype(np.int8)
                self._made["node"], self._made["served"] = (node.astype(np.int32),
                                                            served.astype(np.int8))
        return self._made[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self.NAMES)

    def __len__(self) -> int:
        return len(self.NAMES)


class Explorer:
    """The rounds of the bucket queue (see the module docstring)."""

    def __init__(self, mission: m.Mission, variant: Variant, horizon_steps: int):
        self.mission, self.variant, self.horizon = mission, variant, horizon_steps
        self.dists = dists = Distributions.of(mission, variant)
        n_codes = dists.n_difficulties + (1 if dists.observed else 0)
        self.codec = KeyCodec.of(dists.level_counts, len(mission.nodes), n_codes)
        self.chance = dists.n_difficulties  # the difficulty code of a chance node
        self.pending: dict[int, list[np.ndarray]] = {}
        self.seen = SortedRuns()
        self.rounds: list[tuple[int, np.ndarray]] = []  # (τ, new keys)
        self.chance_met: list[int] = []  # the chance nodes among each round's keys
        self.n_configs = self.n_chance = 0
        self.n_choices = self.n_serves = self.n_entries = 0  # what the build gives them
        self.n_draws = 0  # the entries of the chance nodes' distributions
        self.choice_sizes = dists.choice_sizes(horizon_steps)

    # ---- arrivals ----------------------------------------------------------------------
    def arrival(self, keys: np.ndarray, node: np.ndarray) -> np.ndarray:
        """Keys landed in on arriving at `node` with the levels of `keys`: the chance node
        where the difficulty is drawn there, else the configuration (served cleared)."""
        code = np.where(self.dists.draws[node], self.chance, 0)
        return self.codec.with_header(keys, node, code, 0)

    def push(self, tau: int, keys: np.ndarray, delays: np.ndarray) -> None:
        """Successor keys met at τ + delay (chance nodes bring their configurations along)."""
        keep = tau + delays <= self.horizon
        keys, delays = keys[keep], delays[keep]
        node, code, _ = self.codec.header(keys)
        drawn = self.dists.observed & (code == self.chance)
        if drawn.any():
            task = self.dists.node_task[node[drawn]]
            parts, part_delays = [keys], [delays]
            for d in range(self.dists.n_difficulties):
                hit = self.dists.support[task, d]
                parts.append(self.codec.with_header(keys[drawn][hit], node[drawn][hit], d, 0))
                part_delays.append(delays[drawn][hit])
            keys, delays = np.concatenate(parts), np.concatenate(part_delays)
        for delay in sorted_unique(delays):
            self.pending.setdefault(tau + int(delay), []).append(keys[delays == delay])

    # ---- one round ---------------------------------------------------------------------
    def step(self, tau: int) -> None:
        """Round τ: settle the keys first met at τ and push their successors."""
        batch = self.pending.pop(tau, None)
        if not batch:
            return
        codec = self.codec
        keys = sorted_unique(codec.sortable(np.concatenate(batch)))
        keys = keys[~self.seen.contains(keys)]
        if not len(keys):
            return
        self.seen.add(keys)
        keys = codec.rows(keys)
        self.rounds.append((tau, keys))
        node, code, served = codec.header(keys)
        configs = ~(self.dists.observed & (code == self.chance))
        self.n_configs += int(configs.sum())
        self.n_chance += int((~configs).sum())
        self.chance_met.append(int((~configs).sum()))
        self.n_draws += int(self.dists.support[self.dists.node_task[node[~configs]]].sum())
        keys, node, code, served = keys[configs], node[configs], code[configs], served[configs]
        self._count_choices(keys, node, code, served)
        self._push_moves(tau, keys, node)
        self._push_serves(tau, keys, node, code, served)

    def _count_choices(self, keys, node, code, served) -> None:
        """Add the choices and entries that the build gives these configurations."""
        node_choices, node_entries, serve_choices, serve_entries = self.choice_sizes
        self.n_choices += int(node_choices[node].sum())
        self.n_entries += int(node_entries[node].sum())
        task = self.dists.node_task[node]
        serving = np.flatnonzero((task >= 0) & (served == 0))
        if len(serving):
            k = task[serving]
            cell = (k, self.codec.level(keys[serving], k), code[serving])
            serves = int(serve_choices[cell].sum())
            self.n_choices += serves
            self.n_serves += serves
            self.n_entries += int(serve_entries[cell].sum())

    def _push_moves(self, tau, keys, node):
        first, order, target, shortest = self.dists.moves_by_source
        degree = first[node + 1] - first[node]
        owner = np.repeat(np.arange(len(keys)), degree)
        rank = np.arange(len(owner)) - np.repeat(np.cumsum(degree) - degree, degree)
        edge = order[first[node[owner]] + rank]
        self.push(tau, self.arrival(keys[owner], target[edge]), shortest[edge])

    def _push_serves(self, tau, keys, node, code, served):
        d = self.dists
        task = d.node_task[node]
        here = np.flatnonzero((task >= 0) & (served == 0))
        if not len(here):
            return
        keys, node, code, task = keys[here], node[here], code[here], task[here]
        low = self.codec.level(keys, task)
        for by in range(1, d.max_step + 1):
            can = low + by < d.level_counts[task]
            if not can.any():
                continue
            k, lo, c, n = task[can], low[can], code[can], node[can]
            raised = self.codec.raised(keys[can], k, by)
            if d.adaptive:
                successor = self.arrival(raised, n)
            else:
                successor = self.codec.with_header(raised, n, c, int(d.single))
            self.push(tau, successor, d.serve_min[k, lo, lo + by, c])

    def size(self) -> LayoutSize:
        """What the guard counts of the exploration so far."""
        first = self.dists.moves_by_source[0]
        slots = 1 + highest_level(self.mission) + int(np.diff(first).max(initial=0))
        return LayoutSize(self.n_configs, self.n_chance, self.n_choices, self.n_serves,
                          self.n_entries,
                          self.n_draws, self.codec.n_words, self.codec.n_tasks,
                          len(self.mission.reward_structures), slots,
                          self.dists.longest_into_configs, self.dists.probabilities,
                          self.dists.reward_values)

    def met_by_step(self) -> np.ndarray:
        """How many configurations and chance nodes were first met at each step so far,
        (steps, 2)."""
        met = np.zeros((self.rounds[-1][0] + 1 if self.rounds else 0, 2), np.int64)
        for (tau, keys), chance in zip(self.rounds, self.chance_met):
            met[tau] = len(keys) - chance, chance
        return met

    # ---- the whole exploration ---------------------------------------------------------
    def start(self) -> None:
        start = np.array([self.mission.start])
        zero = self.codec.encode(start, [0], [0], np.zeros((1, self.codec.n_tasks)))
        self.push(0, self.arrival(zero, start), np.array([0]))

    def layout(self) -> ReachableLayout:
        keys = np.concatenate([k for _, k in self.rounds]) if self.rounds else \
            np.zeros((0, self.codec.n_words), np.uint64)
        earliest = np.repeat([t for t, _ in self.rounds], [len(k) for _, k in self.rounds]
                             ).astype(np.int32)  # (steps: far below 2**31)
        _, code, _ = self.codec.header(keys)
        drawn = self.dists.observed & (code == self.chance)
        return ReachableLayout(self.mission, self.variant, self.horizon, self.dists, self.codec,
                               keys[~drawn], earliest[~drawn], keys[drawn], earliest[drawn])


@dataclass(frozen=True)
class SolveNeeds:
    """What the runs after the build will ask of the model, as the guard counts it:
    whether the solve keeps an optimal policy, and whether a property reads the levels of
    the task locations (their factor, a byte per configuration and task)."""

    policy: bool = True
    levels: bool = True


EVERYTHING = SolveNeeds()


# What the phases make in pieces of a fixed size (the solve's entry codes a million entries
# at a time, the count's rows 65,536 at a time), at most 16 bytes an entry: measured 7-16 MB.
PIECE_BYTES = 16 * 2**20


@dataclass(frozen=True)
class LayoutSize:
    """What an exploration has met so far, as the memory guard counts it: configurations
    and chance nodes, the choices and outcome entries the build gives the configurations,
    the chance nodes' distributions' entries, and the key words and reward structures."""

    configs: int
    chance: int
    choices: int
    serves: int  # of the choices: the services (the choices that may earn a reward)
    entries: int
    draws: int
    words: int
    tasks: int
    rewards: int
    slots: int  # choice slots of a configuration (the build numbers its choices by them)
    into_configs: int | None = None  # the longest delay into a configuration (None: any)
    probabilities: int = 2**32  # distinct outcome probabilities (their codes' table)
    reward_values: int = 2**32  # distinct rewards per choice, 0 among them


def reachable_bytes(size: LayoutSize, horizon_steps: int, max_delay: int,
                    met: np.ndarray | None = None, needs: SolveNeeds = EVERYTHING,
                    phase: str | None = "all") -> int:
    """Peak bytes of building, counting and solving over these configurations (upper side):
    the compiled model, which lives through all three, and the largest of the three phases'
    own arrays (each counted from the arrays the phase makes; checked against the measured
    peaks by benchmarks/layout_bytes.py). `met`: the configurations and chance nodes first
    met at each step so far, a row (configurations, chance nodes) a step (None: all at 0);
    `needs`: whether the solve keeps the optimal choice of every (τ, configuration) and
    whether a property reads the levels. `phase`:
    one phase's peak (build, count or solve), or None for the model alone
    (benchmarks/layout_bytes.py prints them)."""
    c, a, n, e = size.configs, size.chance, size.choices, size.entries
    width = c + a + 1
    index = 4 if max(width * (max_delay + 1), e + 1) < 2**31 else 8
    # A large model swept by prefix layers keeps its probabilities and rewards as codes
    # (`engine.timed.assemble_blocks`), of 1, 2 or 4 bytes by the distinct values. Where a
    # delay reaches past the horizon (those outcomes merged into one column may sum to new
    # probabilities), the build decodes them all to float64 and codes them again.
    coded = e * (horizon_steps + 1) > SMALL_WORK and _by_prefixes(width, horizon_steps,
                                                                   max_delay)
    merged = max_delay > horizon_steps + 1
    value = (4 if merged else _code_bytes(size.probabilities)) if coded else 8
    reward = _code_bytes(size.reward_values) if coded else 8
    layout = ((8 * size.words + 4) * (c + a)  # keys, earliest steps
              + (index + 8) * size.draws + index * a  # the chance nodes' distributions
              + (size.tasks * needs.levels + 6) * c)  # the factors a property reads
    choices = (8 * c + (2 + index + reward * size.rewards) * n  # choice starts, actions,
               + (index + value) * e)  # row pointer, rewards; the outcomes' columns, values
    model = layout + choices
    phases = {"build": _build_bytes(size, index, choices, 8 * e if coded and merged else 0),
              "count": _count_bytes(size, index, max_delay),
              "solve": _solve_bytes(size, index, horizon_steps, max_delay, met, needs.policy)}
    if phase is None:
        return int(model)
    own = max(phases.values()) if phase == "all" else phases[phase]
    return int(model + own + min(PIECE_BYTES, 16 * e))


def _code_bytes(distinct: int) -> int:
    """The bytes of a code into a table of this many distinct values."""
    return 1 if distinct <= 2**8 else 2 if distinct <= 2**16 else 4


def _build_bytes(size: LayoutSize, index: int, choices: int, decoded: int) -> int:
    """The build's own arrays at its peak (`build_reachable`, `assemble_blocks`): the blocks
    of choices (a configuration and a target each) and, before the choices' arrays of the
    model (`choices` bytes) are made, the sorted keys of the lookup with their columns and
    every configuration's header, or the numbering of the choices; then the choice of each
    block row and a block's cells and positions, or (`decoded`) the probabilities in float64
    where they are coded again."""
    c, a, n = size.configs, size.chance, size.choices
    lookup = (8 * size.words + 4) * (c + a) + 24 * c  # (the header decoded in 64 bits)
    blocks = 8 * n
    space = c * size.slots
    numbering = (5 * space + 8 * n) if space <= 4 * n + 4096 else 28 * n
    entries = (4 + 2 * index) * n
    return blocks + max(lookup - choices, numbering - choices, entries, decoded)


def _count_bytes(size: LayoutSize, index: int, max_delay: int) -> int:
    """The forward count's own arrays at its peak (`engine.reachability`): the classes of
    the configurations, then each configuration's successor pattern and its (delay, class)
    pairs with the chance nodes expanded, or their matrix with a flag for every possible
    pair (a class for each configuration and chance node at most)."""
    c, a, e = size.configs, size.chance, size.entries
    classes = 4 * (c + a) + 12 * c  # (and per configuration its far transitions, its
    #                                first entry in time and its choices, in int32)
    pattern = (1 + index) * e + index * c  # every entry a flag and its column
    # the pairs' sources, delays and classes, at most one per entry in time or drawn, and
    # their matrix with each pair's ring cell, a layer's product and flags (measured: 5.4
    # bytes an entry or draw at the peak on the ring of 20 shelves), the ring of layers
    pairs = 12 * (e + size.draws)
    matrix = (7 + index) * (e + size.draws) + (max_delay + 1) * (c + a)
    return classes + max(pattern + pairs, matrix)


def _solve_bytes(size: LayoutSize, index: int, horizon_steps: int, max_delay: int,
                 met: np.ndarray | None, policy: bool) -> int:
    """The solve's own arrays (`engine.sweep`): the value layers, the entries' column codes,
    the earning choices and their distribution, a configuration's flags and a piece's
    choice values (layer 0 handed over as the values at the start, not copied); with
    `policy`, every (τ, configuration)'s choice, the choices' owners and a value per
    choice of the whole layer."""
    c, a, n, e = size.configs, size.chance, size.choices, size.entries
    width = c + a + 1
    into_configs = max_delay if size.into_configs is None else size.into_configs
    layers = _layer_bytes(size, horizon_steps, max_delay, into_configs, met)
    # a value per choice of the whole layer, but for the prefix layers' pieces (no policy)
    by_pieces = not policy and _by_prefixes(width, horizon_steps, max_delay)
    values = 8 * min(n, 2 * PIECE_ROWS) if by_pieces else 8 * n
    earning = 6 * size.serves  # (the rewards are the services')
    # a configuration's flags, and its decided values where a whole layer's are decided at
    # once; the values at the start copied but from the prefix layers (handed over)
    prefixes = _by_prefixes(width, horizon_steps, max_delay)
    decided = 8 * c if by_pieces else 16 * c
    start = 0 if prefixes else 8 * width
    per_choice = e + earning + decided + start + index * min(e, 64 * PIECE_ROWS) + values
    kept = (horizon_steps + 1) * c + 10 * n if policy else 0
    return layers + per_choice + kept


def _by_prefixes(width: int, horizon_steps: int, max_delay: int) -> bool:
    """Whether the sweeps keep prefix layers (as `engine.layers.sweeps_by_prefixes`: two
    windows of full-width layers take more than PREFIX_BYTES)."""
    sliding = min(horizon_steps + max_delay + 1, 2 * (max_delay + 1)) * width * BYTES_PER_VALUE
    return sliding > PREFIX_BYTES


def _layer_bytes(size: LayoutSize, horizon_steps: int, max_delay: int, into_configs: int,
                 met: np.ndarray | None) -> int:
    """The sweep's value layers (`engine.layers.value_layers`): the sliding window where it
    is small, else at most the prefix layers' (the full-width row being written, the cell past
    the horizon, each layer's configurations kept for the longest delay into one, its
    chance nodes and end for the longest delay)."""
    width = size.configs + size.chance + 1
    window = (2 * (max_delay + 1) + 2) * width * BYTES_PER_VALUE
    if window <= PREFIX_BYTES:
        return window
    # the steps not explored yet: all met so far
    configs = np.full(horizon_steps + 1, size.configs)
    chance = np.full(horizon_steps + 1, size.chance + 1)
    if met is not None:
        configs[:len(met)] = np.cumsum(met[:, 0])
        chance[:len(met)] = np.cumsum(met[:, 1]) + 1
    prefixes = ((width + 1) * BYTES_PER_VALUE + PrefixLayers.stored_bytes(configs, into_configs)
                + PrefixLayers.stored_bytes(chance, max_delay))
    return max(PREFIX_BYTES, prefixes)


def explore(mission: m.Mission, variant: Variant, horizon_steps: int,
            budget: int | None = None, give_up_above: int | None = None,
            hint=None, needs: SolveNeeds | None = None) -> ReachableLayout | None:
    """The reachable layout of `variant` within `horizon_steps`; None as soon as more than
    `give_up_above` configurations are met (the dense layout is then the better choice);
    BudgetError as soon as the configurations met so far need more than `budget` bytes
    (`hint(steps that fit)` words the way out; `needs`: what the runs after it ask, by
    default everything)."""
    needs = needs or EVERYTHING
    explorer = Explorer(mission, variant, horizon_steps)
    longest = explorer.dists.longest_delay
    explorer.start()
    fits = -1  # the longest horizon (in steps) whose reachable configurations fit
    for tau in range(horizon_steps + 1):
        explorer.step(tau)
        if give_up_above is not None and explorer.n_configs > give_up_above:
            return None
        if budget is None:
            continue
        need = reachable_bytes(explorer.size(), horizon_steps, longest,
                               explorer.met_by_step(), needs)
        if need > budget:
            message = _stop_message(variant, horizon_steps, tau, explorer, need, budget)
            if hint:
                fits = max(fits, _longest_fitting(explorer, tau, horizon_steps, longest,
                                                  budget, needs))
            raise BudgetError(message + (hint(fits) if hint else ""), build=variant.name)
        fits = tau
    return explorer.layout()


def _longest_fitting(explorer: Explorer, tau: int, horizon_steps: int, longest: int,
                     budget: int, needs: SolveNeeds) -> int:
    """The longest horizon h < horizon_steps whose reachable configurations fit in `budget`
    as a run of horizon h needs them (its policy and value layers are h steps long, not
    `horizon_steps`), found by exploring on from step `tau` while they fit; -1 if not even
    h = tau does. (Counted with the long horizon's layers, uv_tiny's hint named 43 steps
    where 360 fit.)"""
    fits = -1
    for h in range(tau, horizon_steps):
        if h > tau:
            explorer.step(h)
        need = reachable_bytes(explorer.size(), h, longest, explorer.met_by_step(), needs)
        if need > budget:
            break
        fits = h
    return fits


def _stop_message(variant, horizon_steps, tau, explorer, need, budget) -> str:
    from uvcheck.resources import over_budget_texts
    need_text, budget_given = over_budget_texts(need, budget)
    return (f"{variant} at {horizon_steps} steps: the exploration met "
            f"{explorer.n_configs:,} reachable configurations by step {tau}, which need "
            f"{need_text}, more than the memory budget of {budget_given} (--max-memory)")
