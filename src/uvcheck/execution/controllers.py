"""Policies as controllers of the world model (mission model §5, supplement Sec. II-A).

A *policy* is a planning model's choice for every (τ, configuration) (`Policy`: the compiled
policy model and its `PolicyTable`). To execute it in the world (a free-navigation model,
normally I-AD-FN, see `world.py`) it is *translated*:

- world state → policy state by copying the factors: the node (for TSP: the robot's
  position in the tour, i.e. the stop at its node), the level of every location (for TSP:
  of the current stop), the difficulty observed now (dropped for ND policies, as is for ST
  and AD ones), τ, and for single-service free-navigation policies whether this visit has
  served (the world of an incremental model does not keep that flag: the controller does);
- a single-service action serve(l→l') becomes the world steps serve(l→l+1), ...,
  serve(l'−1→l'), one after the other, each with its own duration draw; in an adaptive world
  the difficulty is re-drawn after each step, and the macro keeps going regardless;
- a TSP `next` becomes the edge moves of the leg's shortest path (`Tour.legs[i].path`),
  one after the other; at the last stop, `next` ends the mission (stop).

A macro in progress is the controller's *memory*: `SERVE(t)` (still raising the level to t),
`TRAVEL(i)` (on leg i of the tour), `IDLE` and, for single-service free-navigation policies,
`IDLE_SERVED` (the visit has served). Memory changes only when the controller decides, so a
controller is a function decide(τ, world state, memory) → (world action, next memory),
shared by the simulator (`Executor`) and the exact evaluation (`exact_value`, the product
chain of `uvcheck.engine.policy.controlled_chain`). A policy of the multi-objective product
(`Policy.memory`) also remembers its flags, one per reachability objective: the memory is
flags · (macro memories) + macro memory, and the flags are set where the policy decides, by
the product's rule (`engine.weighted.settled_flags`). It reads world states by their factors
(`WorldModel.state`), so it also runs in worlds far too large to enumerate.

**Fallback rule** (counted as *fallbacks*): where the policy has no decision for the world's
state, the controller
1. takes the policy's decision for the same configuration at the nearest earlier time (for a
   time beyond the policy's own horizon: its last time step; for a table read from a file,
   the nearest earlier time in the file, else the nearest later, see
   `engine.policy.from_entries`);
2. stops, where the configuration itself has no counterpart in the policy model (a TSP policy
   at a node that is not a stop of its tour) or has no entry at all in a file, or where the
   translated action is not available in the world.

The **baseline** (mission model §5) follows the TSP tour, serves each stop step by step up to
a fixed target level (default: the top level), then moves on, until the tour ends or time
runs out.

Running a controller (in the simulator, and exactly) is `execution.py`; policies as files are
`policy_file.py`.
"""
from __future__ import annotations

import numpy as np

from uvcheck.compiler.spaces import ChoiceKind
from uvcheck.compiler.tour import Tour, plan_tour
from uvcheck.engine import policy as pol
from uvcheck.errors import UsageError

from .policies import Policy
from .world import WorldModel

IDLE, IDLE_SERVED, SERVE_MACRO, TRAVEL_MACRO = 0, 1, 2, 3
# the times whose settled flags a controller with flags keeps (one int64 per configuration
# each): the runs of a simulation are at nearby times, so a few suffice
SETTLED_KEPT = 16


# ---- controllers -------------------------------------------------------------------------
class Controller:
    """Decides world actions from world states given by their factors (`WorldModel.state`):
    decide(τ, state, memory) → (world action ids, next memory, fallback flags). Working on
    factors, not configuration numbers, it runs in worlds far too large to enumerate."""

    world: WorldModel
    n_memory: int = 1
    description: str = ""
    tour: Tour | None = None  # the tour a tour-following controller follows

    def prepare(self, state: dict, memory, local=None):  # pragma: no cover - interface
        """A function of τ giving the decisions for the world states `state` (arrays of
        factors, one entry per state) with controller memory `memory`: everything that does
        not depend on τ is computed here, once. With `local(indices, actions)`, actions are
        returned as whatever it maps them to (the exact evaluation: local choice indices of
        the world MDP) instead of world action ids."""
        raise NotImplementedError

    def decide(self, tau, state: dict, memory):
        """(world action ids, next memory, fallback flags) at times `tau` (scalar or one per
        state)."""
        return self.prepare(state, memory)(tau)

    def forgotten_levels(self, state: dict, memory) -> np.ndarray | None:
        """(states × K) the levels this controller never reads again (None: it may read any):
        a tour-following controller reads only the level of the stop it is idle at, and
        never comes back to a stop it has left (on leg i: stops 0..i; idle at stop j: the
        stops before j). The exact forward value merges states that differ only there."""
        if self.tour is None:
            return None
        memory = np.asarray(memory, np.int64)
        at = self.stop_of_node[state["node"]]
        passed = np.where(self.mem_kind[memory] == TRAVEL_MACRO, self.mem_arg[memory] + 1,
                          np.maximum(at, 0))
        task_stop = self.stop_of_node[self.world.arrays.task_node]
        return task_stop[None, :] < passed[:, None]

    # -- shared pieces --
    def _setup_travel(self, tour: Tour | None):
        """Leg tables for TSP `next` macros; memory codes for legs of more than one edge."""
        mission, world = self.world.mission, self.world
        n_nodes = len(mission.nodes)
        self.tour = tour
        if tour is None:
            return
        edge_of = {(e.source, e.target): k for k, e in enumerate(mission.edges)}
        n_legs = len(tour.legs)
        self.stop_of_node = np.full(n_nodes, -1, dtype=np.int64)
        self.stop_of_node[list(tour.stops)] = np.arange(len(tour.stops))
        self.first_edge = np.zeros(max(n_legs, 1), dtype=np.int64)
        self.leg_target = np.zeros(max(n_legs, 1), dtype=np.int64)
        self.next_edge = np.full((max(n_legs, 1), n_nodes), -1, dtype=np.int64)
        self.travel_code = np.zeros(max(n_legs, 1), dtype=np.int64)
        for i, leg in enumerate(tour.legs):
            hops = [edge_of[pair] for pair in zip(leg.path, leg.path[1:])]
            self.first_edge[i] = hops[0]
            self.leg_target[i] = leg.target
            for node, edge in zip(leg.path[:-1], hops):
                self.next_edge[i, node] = edge
            if len(hops) > 1:
                self.travel_code[i] = self._new_memory(TRAVEL_MACRO, i)
        self.edge_target = world.arrays.edge_target

    def _init_memory(self):
        self.mem_kind, self.mem_arg = [IDLE], [0]

    def _new_memory(self, kind: int, arg: int) -> int:
        self.mem_kind.append(kind)
        self.mem_arg.append(arg)
        return len(self.mem_kind) - 1

    def _finish_memory(self):
        self.mem_kind = np.array(self.mem_kind, dtype=np.int64)
        self.mem_arg = np.array(self.mem_arg, dtype=np.int64)
        self.n_memory = len(self.mem_kind)

    def _serve_id(self, task, low, high):
        """World action id of serve low→high at `task` (-1 where there is none)."""
        table = self.world.actions.serve_id
        k, lmax, hmax = table.shape
        task, low, high = (np.asarray(x, np.int64) for x in (task, low, high))
        ok = (task >= 0) & (task < k) & (low >= 0) & (low < lmax) & (high >= 0) & (high < hmax)
        return np.where(ok, table[np.where(ok, task, 0), np.where(ok, low, 0),
                                  np.where(ok, high, 0)], -1)

    def _travel(self, state, memory):
        """States continuing a TSP leg: (mask, action, next memory)."""
        kind = self.mem_kind[memory]
        n = len(memory)
        if self.tour is None or not (kind == TRAVEL_MACRO).any():
            return np.zeros(n, bool), np.zeros(n, np.int64), np.zeros(n, np.int64)
        leg = np.where(kind == TRAVEL_MACRO, self.mem_arg[memory], 0)
        edge = self.next_edge[leg, state["node"]]
        on = (kind == TRAVEL_MACRO) & (edge >= 0)
        edge = np.maximum(edge, 0)
        arrived = self.edge_target[edge] == self.leg_target[leg]
        return on, self.world.actions.edge_id[edge], np.where(arrived, IDLE, memory)

    def _start_leg(self, leg):
        """(action, next memory) of starting leg `leg` of the tour."""
        edge = self.first_edge[leg]
        return self.world.actions.edge_id[edge], self.travel_code[leg]

    def _checked(self, state, action, nxt, fallback):
        """Unavailable actions (or none, -1) become stop, counted as fallbacks."""
        bad = action < 0
        ok = ~bad
        bad[ok] = ~self.world.valid(subset(state, ok, with_levels=False), action[ok])
        return (np.where(bad, 0, action), np.where(bad, IDLE, nxt), fallback | bad)


def subset(state: dict, index, with_levels: bool = True) -> dict:
    """The states `index` of `state`; without their levels (states × tasks, most of the
    bytes on a large map) where only the node, task, level and flags are read."""
    return {key: value[index] for key, value in state.items()
            if with_levels or key != "levels"}


class TranslatedPolicy(Controller):
    """A planning model's policy executed in the world through the translation of §5."""

    def __init__(self, world: WorldModel, policy: Policy):
        self.world, self.policy = world, policy
        mission = world.mission
        pv, wv = policy.variant, world.variant
        if pv.observes_difficulty and not wv.observes_difficulty:
            raise UsageError(f"a {pv} policy needs the difficulty, which the {wv} world "
                             "does not observe")
        self.w_single = wv.single
        if self.w_single and not pv.single:
            raise UsageError(f"an incremental policy ({pv}) cannot run in a single-service "
                             f"world ({wv}): it would serve twice in one visit")
        self.space = policy.compiled.space
        macro = pv.single and not self.w_single
        self.track_served = macro and self.space.tour is None
        self.description = f"{pv} policy"
        self._init_memory()
        if self.track_served:
            self._new_memory(IDLE_SERVED, 0)
        self.done_code = IDLE_SERVED if self.track_served else IDLE
        top = max([mission.services[t.service].max_level for t in mission.tasks] + [1])
        self.serve_code = np.zeros(top + 1, dtype=np.int64)
        if macro:
            for t in range(2, top + 1):
                self.serve_code[t] = self._new_memory(SERVE_MACRO, t)
        self._setup_travel(self.space.tour)
        self._finish_memory()
        self._policy_actions()
        # a policy of the multi-objective product also remembers its flags: memory
        # flags · n_macro + macro memory
        self.flags = policy.memory
        self.n_macro = self.n_memory
        if self.flags is not None:
            self.n_memory *= len(self.flags.tables)
            self.description = f"{pv} policy with memory of {len(self.flags.reaches)} flags"
        self._settled: dict[int, np.ndarray] = {}

    def forgotten_levels(self, state: dict, memory) -> np.ndarray | None:
        if self.flags is not None:  # a flag's objective may read any level
            return None
        return super().forgotten_levels(state, memory)

    def _flags_after(self, flags: np.ndarray, tau: np.ndarray, pc: np.ndarray) -> np.ndarray:
        """The flags after being at the policy configurations `pc` at times `tau`: those
        before, and those the product sets there (`engine.weighted.settled_flags`)."""
        assert self.flags is not None
        after = flags.copy()
        for step in np.unique(tau):
            step = int(step)
            if step not in self._settled:
                if len(self._settled) >= SETTLED_KEPT:  # the oldest time first: runs move on
                    del self._settled[next(iter(self._settled))]
                self._settled[step] = self.flags.settled_at(step)
            at = tau == step
            after[at] |= self._settled[step][pc[at]]
        return after

    def _policy_config(self, state: dict, served_memory: np.ndarray) -> np.ndarray:
        """The policy model's configuration of each world state (-1 where it has none);
        `served_memory`: the controller's own served-on-this-visit flag (a single-service
        policy in an incremental world, which does not keep the flag)."""
        if not self.w_single:
            state = {**state, "served": served_memory}
        return self.space.configs_of(state)

    def _policy_actions(self):
        """Per policy action id: what the controller does (`ChoiceKind`; the last stop's
        next ends the mission, like stop) and its argument (the level to reach, the world's
        move action, the tour leg)."""
        table = self.policy.compiled.actions
        kind, edge = table.kind, np.maximum(table.edge, 0)
        edge_id = self.world.actions.edge_id
        moves = edge_id[edge] if len(edge_id) else np.zeros_like(edge)
        ends = (kind == ChoiceKind.NEXT) & (table.leg < 0)
        self.p_kind = np.where(ends, ChoiceKind.STOP, kind)
        self.p_arg = np.select([kind == ChoiceKind.SERVE, kind == ChoiceKind.MOVE,
                                self.p_kind == ChoiceKind.NEXT],
                               [table.high, moves, table.leg], 0)

    def prepare(self, state, memory, local=None):
        flags, memory = np.divmod(np.asarray(memory, np.int64), self.n_macro)
        n = len(memory)
        task, level = state["task"], state["level"]
        kind_m, arg_m = self.mem_kind[memory], self.mem_arg[memory]
        action = np.zeros(n, np.int64)
        nxt = np.zeros(n, np.int64)
        fallback = np.zeros(n, bool)

        serving = (kind_m == SERVE_MACRO) & (task >= 0) & (level < arg_m)
        action[serving] = self._serve_id(task[serving], level[serving], level[serving] + 1)
        nxt[serving] = np.where(level[serving] + 1 < arg_m[serving], memory[serving],
                                self.done_code)
        traveling, t_action, t_next = self._travel(state, memory)
        traveling &= ~serving
        action[traveling], nxt[traveling] = t_action[traveling], t_next[traveling]
        idle = ((kind_m == IDLE) | (kind_m == IDLE_SERVED)) & ~traveling
        # a macro memory that does not fit the state (never reached: a macro's last step
        # leaves it) stops, so that the exact product chain stays small
        fallback[~(serving | traveling | idle)] = True
        action, nxt, fallback = self._checked(state, action, nxt, fallback)

        # idle: the policy decides; translate each of the policy's choices there once
        rows = np.flatnonzero(idle)
        here = subset(state, rows)
        pc = self._policy_config(here, kind_m[rows] == IDLE_SERVED)
        missing = pc < 0
        pc = np.maximum(pc, 0)
        mdp = self.policy.compiled.mdp
        first = mdp.choice_starts[pc]
        count = mdp.choice_starts[pc + 1] - first
        width = int(count.max()) if len(rows) else 1
        k = np.minimum(np.arange(width)[None, :], count[:, None] - 1)
        pa = mdp.choice_actions[first[:, None] + k].reshape(-1)
        flat = np.repeat(np.arange(len(rows)), width)
        a, x, bad = self._translate(subset(here, flat, with_levels=False), pa)
        a, x, bad = (v.reshape(len(rows), width) for v in (a, x, bad))
        a[missing], x[missing], bad[missing] = 0, IDLE, True
        if local is not None:
            action = local(np.arange(n), action)
            a = local(rows[:, None], a)
        a, x, bad = a.reshape(-1), x.reshape(-1), bad.reshape(-1)
        table, horizon = self.policy.table, self.policy.table.horizon_steps
        line = np.arange(len(rows)) * width

        def at(tau):
            out_a, out_x, out_f = action.copy(), nxt + self.n_macro * flags, fallback.copy()
            if not len(rows):
                return out_a, out_x, out_f
            if self.flags is not None:
                return flagged(tau, out_a, out_x, out_f)
            if np.ndim(tau) == 0:  # one time for all (the exact evaluation)
                tp = min(int(tau), horizon)
                pick = line + table.choice[tp][pc]
                late = int(tau) > horizon
                fb = table.source[tp][pc] != pol.OWN if table.source is not None else False
            else:
                t = np.broadcast_to(np.asarray(tau, np.int64), (n,))[rows]
                tp = np.minimum(t, horizon)
                pick = line + table.choice[tp, pc]
                late = t > horizon
                fb = table.is_fallback(tp, pc)
            out_a[rows] = a[pick]
            out_x[rows] = x[pick]
            out_f[rows] = bad[pick] | late | fb
            return out_a, out_x, out_f

        def flagged(tau, out_a, out_x, out_f):
            """`at` for a policy with flags: the flags updated where the policy decides,
            then the choice of the table of those flags."""
            assert self.flags is not None
            t = np.broadcast_to(np.asarray(tau, np.int64), (n,))[rows]
            tp = np.minimum(t, horizon)
            held = flags[rows]
            after = np.where(missing, held, self._flags_after(held, tp, pc))
            pick = np.zeros(len(rows), np.int64)
            fb = np.zeros(len(rows), bool)
            for code in np.unique(after):
                sel = after == code
                own = self.flags.tables[code]
                pick[sel] = line[sel] + own.choice[tp[sel], pc[sel]]
                fb[sel] = own.is_fallback(tp[sel], pc[sel])
            out_a[rows] = a[pick]
            out_x[rows] = x[pick] + self.n_macro * after
            out_f[rows] = bad[pick] | (t > horizon) | fb
            return out_a, out_x, out_f

        return at

    def _translate(self, state, pa):
        """(world action, next memory, not available) of policy actions `pa` taken in the
        world states `state` when the controller is idle."""
        task, level = state["task"], state["level"]
        kind, arg = self.p_kind[pa], self.p_arg[pa]
        a = np.zeros(len(pa), np.int64)
        x = np.full(len(pa), IDLE, np.int64)
        s = kind == ChoiceKind.SERVE
        if self.w_single:
            a[s] = self._serve_id(task[s], level[s], arg[s])
        else:
            a[s] = self._serve_id(task[s], level[s], level[s] + 1)
            x[s] = np.where(arg[s] > level[s] + 1,
                            self.serve_code[np.minimum(arg[s], len(self.serve_code) - 1)],
                            self.done_code)
        mv = kind == ChoiceKind.MOVE
        a[mv] = arg[mv]
        nx = kind == ChoiceKind.NEXT
        if nx.any():
            a[nx], x[nx] = self._start_leg(arg[nx])
        return self._checked(state, a, x, np.zeros(len(pa), bool))


class Baseline(Controller):
    """Follow the TSP tour; serve each stop step by step up to `target_level` (capped at the
    stop's top level); then next; stop at the end of the tour."""

    def __init__(self, world: WorldModel, target_level: int | None = None,
                 tour: Tour | None = None):
        self.world = world
        mission = world.mission
        top = max([mission.services[t.service].max_level for t in mission.tasks] + [1])
        if target_level is not None and not 1 <= target_level <= top:
            raise UsageError(f"the target level must be between 1 and {top}, not "
                             f"{target_level}")
        self.target_level = top if target_level is None else target_level
        self.goal = np.array([min(self.target_level, mission.services[t.service].max_level)
                              for t in mission.tasks] + [0], dtype=np.int64)  # [-1] → 0
        self.description = f"baseline (target level {self.target_level})"
        self._init_memory()
        self._setup_travel(tour or plan_tour(mission))
        self._finish_memory()

    def prepare(self, state, memory, local=None):
        memory = np.asarray(memory, np.int64)
        n = len(memory)
        action = np.zeros(n, np.int64)
        nxt = np.zeros(n, np.int64)
        fallback = np.zeros(n, bool)
        traveling, t_action, t_next = self._travel(state, memory)
        action[traveling], nxt[traveling] = t_action[traveling], t_next[traveling]
        idle = (self.mem_kind[memory] == IDLE) & ~traveling
        fallback[~(idle | traveling)] = True  # a leg memory off its leg: never reached
        task, level = state["task"][idle], state["level"][idle]
        stop = self.stop_of_node[state["node"][idle]]
        goal = self.goal[task]
        serve = (stop >= 0) & (task >= 0) & (level < goal) & ~state["served"][idle]
        last = stop == len(self.tour.stops) - 1
        go = (stop >= 0) & ~serve & ~last
        a = np.zeros(len(task), np.int64)
        x = np.full(len(task), IDLE, np.int64)
        high = goal[serve] if self.world.arrays.single else level[serve] + 1
        a[serve] = self._serve_id(task[serve], level[serve], high)
        if go.any():
            a[go], x[go] = self._start_leg(stop[go])
        action[idle], nxt[idle], fallback[idle] = a, x, stop < 0
        action, nxt, fallback = self._checked(state, action, nxt, fallback)
        if local is not None:
            action = local(np.arange(n), action)
        return lambda tau: (action, nxt, fallback)  # the baseline does not look at the time



HANDOVER = -1  # a searched state's entry: hand over to the fallback controller there


def state_keys(tau, node, levels, difficulty) -> np.ndarray:
    """World states at times as one comparable row each (τ, node, difficulty, levels)."""
    node = np.asarray(node, np.int64)
    levels = np.asarray(levels, np.int64)
    columns = np.column_stack([np.broadcast_to(np.asarray(tau, np.int64), node.shape), node,
                               np.asarray(difficulty, np.int64),
                               levels if levels.ndim == 2 else levels.reshape(len(node), -1)])
    rows = np.ascontiguousarray(columns.astype(np.int32))
    return rows.view(np.dtype((np.void, 4 * rows.shape[1]))).ravel()


class SearchedPolicy(Controller):
    """A table of world actions for the states a search expanded (its rows: τ, node, levels,
    difficulty), and a fallback controller everywhere else. From the start it follows the
    table while the state is in it; at the first state that is not (or whose entry is
    `HANDOVER`) it hands over to the fallback, started idle there, for the rest of the run.
    Memory 0: following the table; 1 + m: the fallback with its memory m.

    >>> from uvcheck.api import load
    >>> from uvcheck.execution.world import WorldModel
    >>> world = WorldModel.of(load("models/uv_tiny.uvm"), 24)
    >>> stop_at_once = SearchedPolicy(world, [0], [0], [[0] * 6], [0], [0], Baseline(world))
    >>> from uvcheck.execution.forward import forward_value
    >>> forward_value(stop_at_once).reward
    0.0
    """

    def __init__(self, world: WorldModel, tau, node, levels, difficulty, action,
                 fallback: Controller, description: str = "searched policy",
                 value: float | None = None):
        self.world, self.fallback = world, fallback
        self.tau, self.node = np.asarray(tau, np.int64), np.asarray(node, np.int64)
        self.levels = np.asarray(levels, np.int64).reshape(len(self.node),
                                                           world.arrays.n_tasks)
        self.difficulty = np.asarray(difficulty, np.int64)
        self.keys = state_keys(self.tau, self.node, self.levels, self.difficulty)
        self.action = np.asarray(action, np.int64)
        self.n_memory = 1 + fallback.n_memory
        self.description = description
        self.value = value  # its exact value in the world, where known

    def entries(self, tau, state: dict) -> np.ndarray:
        """The table's action for each state at its time (`HANDOVER` where it has none)."""
        query = state_keys(tau, state["node"], state["levels"], state["difficulty"])
        if not len(query) or not len(self.keys):
            return np.full(len(query), HANDOVER, np.int64)
        _, inverse = np.unique(np.concatenate([self.keys, query]), return_inverse=True)
        inverse = inverse.ravel()
        row = np.full(int(inverse.max()) + 1, -1, np.int64)
        row[inverse[:len(self.keys)]] = np.arange(len(self.keys))
        found = row[inverse[len(self.keys):]]
        return np.where(found >= 0, self.action[np.maximum(found, 0)], HANDOVER)

    def forgotten_levels(self, state: dict, memory) -> np.ndarray | None:
        """The fallback's forgotten levels while it runs; none while following the table."""
        memory = np.asarray(memory, np.int64)
        own = self.fallback.forgotten_levels(state, np.maximum(memory - 1, 0))
        if own is None:
            return None
        return own & (memory > 0)[:, None]

    def prepare(self, state, memory, local=None):
        memory = np.asarray(memory, np.int64)
        n = len(memory)
        searching = memory == 0
        handed = self.fallback.prepare(state, np.where(searching, 0, memory - 1))

        def at(tau):
            action, nxt, fallback = handed(tau)
            action, nxt = action.copy(), nxt + 1
            rows = np.flatnonzero(searching)
            if len(rows):
                times = np.broadcast_to(np.asarray(tau, np.int64), (n,))[rows]
                entry = self.entries(times, subset(state, rows))
                own = entry != HANDOVER
                action[rows[own]], nxt[rows[own]] = entry[own], 0
                fallback = fallback.copy()
                fallback[rows[own]] = False
            if local is not None:
                action = local(np.arange(n), action)
            return action, nxt, fallback

        return at


def moves_towards(world: WorldModel, targets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per node: the world action of the first move along a shortest path (each edge at its
    least step count) to the nearest of the nodes `targets` (-1 at a target, or where none is
    reachable), and that nearest target."""
    from uvcheck.compiler.relaxation import least_travel

    arrays = world.arrays
    n_nodes = len(arrays.node_task)
    next_move = np.full(n_nodes, -1, np.int64)
    if not len(targets):
        return next_move, np.zeros(n_nodes, np.int64)
    travel = least_travel(world.mission)
    nearest = targets[np.argmin(travel[:, targets], axis=1)]
    if not len(arrays.edge_source):
        return next_move, nearest
    via = arrays.edge_steps[:, 0] + travel[arrays.edge_target, nearest[arrays.edge_source]]
    order = np.lexsort((via, arrays.edge_source))  # per source, its best edge first
    source, first = np.unique(arrays.edge_source[order], return_index=True)
    best = order[first]
    is_target = np.zeros(n_nodes, bool)
    is_target[targets] = True
    useful = ~is_target[source] & np.isfinite(via[best])
    next_move[source[useful]] = world.actions.edge_id[best[useful]]
    return next_move, nearest


class TourFromAnywhere(Controller):
    """A tour-following controller taken over at any node: at a node that is not a stop of
    its tour it first moves along a shortest path (each edge at its least step count) to the
    nearest stop, then hands over to `inner` there, idle, for the rest of the run; where no
    stop can be reached it stops. Memory 0: on the way; 1 + m: `inner` with its memory m.

    >>> from uvcheck.api import load
    >>> from uvcheck.execution.world import WorldModel
    >>> world = WorldModel.of(load("models/uv_tiny.uvm"), 24)
    >>> TourFromAnywhere(Baseline(world)).n_memory == 1 + Baseline(world).n_memory
    True
    """

    def __init__(self, inner: Controller):
        assert inner.tour is not None, "a tour-following controller"
        self.world, self.inner = inner.world, inner
        self.n_memory = 1 + inner.n_memory
        self.description = f"{inner.description} (reached by a shortest path off its tour)"
        arrays = self.world.arrays
        stops = np.array(inner.tour.stops, np.int64)
        self.on_tour = np.zeros(len(arrays.node_task), bool)
        self.on_tour[stops] = True
        self.next_move, _ = moves_towards(self.world, stops)

    def forgotten_levels(self, state: dict, memory) -> np.ndarray | None:
        memory = np.asarray(memory, np.int64)
        own = self.inner.forgotten_levels(state, np.maximum(memory - 1, 0))
        return None if own is None else own & (memory > 0)[:, None]

    def prepare(self, state, memory, local=None):
        memory = np.asarray(memory, np.int64)
        n = len(memory)
        on_way = (memory == 0) & ~self.on_tour[state["node"]]
        handed = self.inner.prepare(state, np.maximum(memory - 1, 0))

        def at(tau):
            action, nxt, fallback = handed(tau)
            action, nxt = action.copy(), nxt + 1
            move = self.next_move[state["node"][on_way]]
            action[on_way] = np.maximum(move, 0)  # 0: stop
            nxt[on_way] = 0
            if local is not None:
                action = local(np.arange(n), action)
            return action, nxt, fallback

        return at
