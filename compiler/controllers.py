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
chain of `uvcheck.engine.policy.controlled_chain`). It reads world states by their factors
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

Policy files (`write_policy`, `load_policy`; the format is docs/policies.md) hold one row per
state reachable from the initial state when following the policy.
"""
from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from uvcheck.engine import policy as pol
from uvcheck.engine.query import END, Query
from uvcheck.engine.simulate import Decision
from uvcheck.engine.sweep import solve

from . import model as m
from .build import CompiledModel, build, normalise
from .errors import ModelError
from .fixed_tour import FixedTourLayout
from .free_navigation import FreeNavigationLayout
from .tour import Tour, plan_tour
from .variants import DifficultyMode, NavigationMode, ServiceMode, Variant
from .world import WorldModel

IDLE, IDLE_SERVED, SERVE_MACRO, TRAVEL_MACRO = 0, 1, 2, 3
P_STOP, P_SERVE, P_MOVE, P_NEXT = 0, 1, 2, 3
FORMAT = "uvcheck-policy"
VERSION = 1


# ---- policies ----------------------------------------------------------------------------
@dataclass(eq=False)
class Policy:
    """A planning model's policy: the compiled model, its table, and its optimal value at
    the initial state (None when unknown)."""

    compiled: CompiledModel
    table: pol.PolicyTable
    value: float | None = None

    @property
    def variant(self) -> Variant:
        return self.compiled.variant


def reward_query(compiled: CompiledModel) -> Query:
    return Query("R", "max", END, compiled.mdp.rewards["reward"])


def optimal_policy(mission: m.Mission, horizon_steps: int, variant: Variant,
                   max_memory: int | None = None, compiled: CompiledModel | None = None
                   ) -> Policy:
    """The optimal policy of R{"reward"}max=? [ F "end" ] in `variant` (ties: first choice)."""
    compiled = compiled or build(mission, horizon_steps, variant, max_memory)
    solution = solve(compiled.mdp, reward_query(compiled), keep_policy=True)
    return Policy(compiled, pol.PolicyTable(compiled.mdp, solution.policy),
                  solution.initial_value)


# ---- controllers -------------------------------------------------------------------------
class Controller:
    """Decides world actions from world states given by their factors (`WorldModel.state`):
    decide(τ, state, memory) → (world action ids, next memory, fallback flags). Working on
    factors, not configuration numbers, it runs in worlds far too large to enumerate."""

    world: WorldModel
    n_memory: int = 1
    description: str = ""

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
        bad[ok] = ~self.world.valid(_subset(state, ok), action[ok])
        return (np.where(bad, 0, action), np.where(bad, IDLE, nxt), fallback | bad)


def _subset(state: dict, index) -> dict:
    return {key: value[index] for key, value in state.items()}


class TranslatedPolicy(Controller):
    """A planning model's policy executed in the world through the translation of §5."""

    def __init__(self, world: WorldModel, policy: Policy):
        self.world, self.policy = world, policy
        mission = world.mission
        pv, wv = policy.variant, world.variant
        if pv.difficulty is not DifficultyMode.NONE and wv.difficulty is DifficultyMode.NONE:
            raise ModelError(f"a {pv} policy needs the difficulty, which the {wv} world "
                             "does not observe")
        p_single = pv.service is ServiceMode.SINGLE
        self.w_single = wv.service is ServiceMode.SINGLE
        if self.w_single and not p_single:
            raise ModelError(f"an incremental policy ({pv}) cannot run in a single-service "
                             f"world ({wv}): it would serve twice in one visit")
        self.tsp = pv.navigation is NavigationMode.TSP
        macro = p_single and not self.w_single
        self.track_served = macro and not self.tsp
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
        self._setup_travel(policy.compiled.tour if self.tsp else None)
        self._finish_memory()
        self.layout = (FixedTourLayout.of(mission, pv, policy.compiled.tour) if self.tsp
                       else FreeNavigationLayout.of(mission, pv))
        self._policy_actions()

    def _policy_config(self, state: dict, served_memory: np.ndarray) -> np.ndarray:
        """The policy model's configuration of each world state (-1 where it has none);
        `served_memory`: the controller's own served-on-this-visit flag."""
        node, d, layout = state["node"], state["difficulty"], self.layout
        if self.tsp:
            stop = self.stop_of_node[node]
            here = np.maximum(stop, 0)
            pd = np.where(layout.difficulties[here] > 1, d, 0)
            return np.where(stop >= 0, layout.config(here, state["level"], pd), -1)
        lam = (state["levels"] @ layout.strides if len(layout.strides)
               else np.zeros(len(node), np.int64))
        pd = np.where(layout.difficulties[node] > 1, d, 0)
        served = state["served"] if self.w_single else served_memory
        flag = np.where(layout.visit_flags[node] > 1, served.astype(np.int64), 0)
        return layout.config(node, lam, pd, flag).astype(np.int64)

    def _policy_actions(self):
        """Per policy action id: kind (P_*), argument (target level, world action, leg)."""
        mission, compiled = self.world.mission, self.policy.compiled
        names = compiled.mdp.action_names
        meaning = {"stop": (P_STOP, 0)}
        world_ids = {name: i for i, name in enumerate(self.world.actions.names)}
        for task in mission.tasks:
            top = mission.services[task.service].max_level
            for low in range(top):
                for high in range(low + 1, top + 1):
                    meaning[f"serve {mission.nodes[task.node].name} {low}->{high}"] = \
                        (P_SERVE, high)
        for edge in mission.edges:
            name = f"move {mission.nodes[edge.source].name}->{mission.nodes[edge.target].name}"
            meaning[name] = (P_MOVE, world_ids[name])
        if self.tsp:
            stops = compiled.tour.stops
            for i, node in enumerate(stops):
                here = mission.nodes[node].name
                if i + 1 == len(stops):
                    meaning[f"next {here}->end"] = (P_STOP, 0)
                else:
                    meaning[f"next {here}->{mission.nodes[stops[i + 1]].name}"] = (P_NEXT, i)
        missing = [n for n in names if n not in meaning]
        if missing:
            raise ModelError(f"cannot translate the policy's action {missing[0]!r}")
        self.p_kind = np.array([meaning[n][0] for n in names], dtype=np.int64)
        self.p_arg = np.array([meaning[n][1] for n in names], dtype=np.int64)

    def prepare(self, state, memory, local=None):
        memory = np.asarray(memory, np.int64)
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
        here = _subset(state, rows)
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
        a, x, bad = self._translate(_subset(here, flat), pa)
        a, x, bad = (v.reshape(len(rows), width) for v in (a, x, bad))
        a[missing], x[missing], bad[missing] = 0, IDLE, True
        if local is not None:
            action = local(np.arange(n), action)
            a = local(rows[:, None], a)
        a, x, bad = a.reshape(-1), x.reshape(-1), bad.reshape(-1)
        table, horizon = self.policy.table, self.policy.table.horizon_steps
        line = np.arange(len(rows)) * width

        def at(tau):
            out_a, out_x, out_f = action.copy(), nxt.copy(), fallback.copy()
            if not len(rows):
                return out_a, out_x, out_f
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

        return at

    def _translate(self, state, pa):
        """(world action, next memory, not available) of policy actions `pa` taken in the
        world states `state` when the controller is idle."""
        task, level = state["task"], state["level"]
        kind, arg = self.p_kind[pa], self.p_arg[pa]
        a = np.zeros(len(pa), np.int64)
        x = np.full(len(pa), IDLE, np.int64)
        s = kind == P_SERVE
        if self.w_single:
            a[s] = self._serve_id(task[s], level[s], arg[s])
        else:
            a[s] = self._serve_id(task[s], level[s], level[s] + 1)
            x[s] = np.where(arg[s] > level[s] + 1,
                            self.serve_code[np.minimum(arg[s], len(self.serve_code) - 1)],
                            self.done_code)
        mv = kind == P_MOVE
        a[mv] = arg[mv]
        nx = kind == P_NEXT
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
            raise ModelError(f"the target level must be between 1 and {top}, not "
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


# ---- running a controller ------------------------------------------------------------------
class Executor:
    """A controller as the simulator's `Controller`: keeps each execution's memory."""

    def __init__(self, controller: Controller):
        self.controller = controller
        self.world = controller.world
        self.memory = np.zeros(0, np.int64)

    def start(self, runs: int) -> None:
        self.memory = np.zeros(runs, np.int64)

    def act(self, runs, tau, node, levels, difficulty, served) -> Decision:
        state = self.world.state(node, levels, difficulty, served)
        action, nxt, fallback = self.controller.decide(tau, state, self.memory[runs])
        self.memory[runs] = nxt
        acts = self.world.actions
        return Decision(acts.kind[action], acts.arg[action], fallback)


def exact_value(controller: Controller) -> float:
    """The controller's exact expected total reward in its world (the induced Markov chain
    of the world MDP and the controller's memory, `engine.policy.evaluate_controller`)."""
    world = controller.world
    mdp = world.compiled().mdp
    table = world.local_choice
    factors = world.factors

    def prepare(configs, memory):
        def local(index, action):
            choice = table[configs[index], action].astype(np.int64)
            if (choice < 0).any():
                raise ValueError("a controller chose an action the world MDP does not have")
            return choice

        at = controller.prepare(_subset(factors, configs), memory, local)
        return lambda tau: at(tau)[:2]

    return pol.evaluate_controller(mdp, "reward", controller.n_memory, prepare)


# ---- policy files ------------------------------------------------------------------------
def _state_columns(compiled: CompiledModel) -> list[str]:
    mission, variant = compiled.mission, compiled.variant
    if variant.navigation is NavigationMode.TSP:
        return ["tau", "stop", "node", "level", "difficulty", "action"]
    columns = ["tau", "node"] + [f"level.{mission.nodes[t.node].name}" for t in mission.tasks]
    columns.append("difficulty")
    if variant.service is ServiceMode.SINGLE:
        columns.append("served")
    return columns + ["action"]


def policy_rows(policy: Policy) -> tuple[list[str], list[list]]:
    """(columns, rows): one row per (τ, configuration) reachable from the initial state when
    following the policy, in order of τ then configuration."""
    compiled, table = policy.compiled, policy.table
    mdp, mission = compiled.mdp, compiled.mission
    taus, configs = [], []
    for tau, reached in pol.reachable_under(mdp, table.choice_at):
        taus.append(np.full(len(reached), tau, np.int64))
        configs.append(reached)
    tau = np.concatenate(taus) if taus else np.zeros(0, np.int64)
    conf = np.concatenate(configs) if configs else np.zeros(0, np.int64)
    f = mdp.factors
    names = [n.name for n in mission.nodes]
    diff_names = mission.difficulty_names
    cols: list = [tau.tolist()]
    if compiled.variant.navigation is NavigationMode.TSP:
        cols += [f["stop"][conf].tolist(), [names[n] for n in f["node"][conf]],
                 f["level"][conf].tolist()]
    else:
        cols.append([names[n] for n in f["node"][conf]])
        cols += [f["levels"][conf, k].tolist() for k in range(len(mission.tasks))]
    cols.append([diff_names[d] if d >= 0 else None for d in f["difficulty"][conf]])
    if "served" in _state_columns(compiled):
        cols.append(f["served"][conf].tolist())
    action_names = mdp.action_names
    cols.append([action_names[a] for a in table.actions(tau, conf)])
    return _state_columns(compiled), [list(row) for row in zip(*cols)]


def _metadata(policy: Policy, rows: int) -> dict:
    compiled = policy.compiled
    mission = compiled.mission
    meta = {"format": FORMAT, "version": VERSION, "model": mission.name,
            "source": Path(mission.source).name, "variant": compiled.variant.name,
            "time_step_seconds": mission.time_step, "horizon_steps": compiled.horizon_steps,
            "value": policy.value, "states": rows}
    if compiled.tour is not None:
        meta["tour"] = " ".join(mission.nodes[n].name for n in compiled.tour.stops)
    return meta


def policy_text(policy: Policy, fmt: str = "csv") -> tuple[str, int]:
    """The policy file's text in `fmt` (csv or json) and its number of rows."""
    columns, rows = policy_rows(policy)
    meta = _metadata(policy, len(rows))
    if fmt == "json":
        return json.dumps({**meta, "columns": columns, "rows": rows}) + "\n", len(rows)
    if fmt != "csv":
        raise ModelError(f"unknown policy format {fmt!r}: expected csv or json")
    out = io.StringIO()
    for key, value in meta.items():
        out.write(f"# {key}: {value}\n")
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    writer.writerows([["" if v is None else v for v in row] for row in rows])
    return out.getvalue(), len(rows)


def format_of(path: str | Path) -> str:
    return "json" if str(path).lower().endswith(".json") else "csv"


def write_policy(path: str | Path, policy: Policy) -> int:
    """Write the policy file (CSV, or JSON for a .json name) atomically; returns its rows."""
    from uvcheck.files import write_atomic
    text, rows = policy_text(policy, format_of(path))
    write_atomic(path, text)
    return rows


@dataclass
class PolicyFile:
    """A policy file as read: its metadata, columns and rows (strings and numbers)."""

    path: str
    meta: dict
    columns: list[str]
    rows: list[list]

    @property
    def variant(self) -> Variant:
        try:
            return Variant.parse(str(self.meta["variant"]))
        except (KeyError, ValueError):
            raise ModelError(f"{self.path}: no valid 'variant' in the policy file") from None

    @property
    def horizon_steps(self) -> int:
        try:
            return int(self.meta["horizon_steps"])
        except (KeyError, ValueError):
            raise ModelError(f"{self.path}: no valid 'horizon_steps' in the policy file") \
                from None

    def bind(self, mission: m.Mission, max_memory: int | None = None) -> Policy:
        """The policy as a table over its planning model of `mission` (built here). States
        missing from the file get the fallback rule of `engine.policy.from_entries`."""
        if self.meta.get("model") not in (None, mission.name):
            raise ModelError(f"{self.path}: the policy is for model {self.meta['model']!r}, "
                             f"not {mission.name!r}")
        compiled = build(mission, self.horizon_steps, normalise(self.variant)[0], max_memory)
        expected = _state_columns(compiled)
        if self.columns != expected:
            raise ModelError(f"{self.path}: expected the columns {','.join(expected)}, found "
                             f"{','.join(self.columns)}")
        mdp = compiled.mdp
        col = {name: i for i, name in enumerate(self.columns)}
        rows = self.rows
        if not rows:
            raise ModelError(f"{self.path}: the policy file has no rows")
        nodes = {n.name: i for i, n in enumerate(mission.nodes)}
        diffs = {d: i for i, d in enumerate(mission.difficulty_names)}
        try:
            tau = np.array([int(r[col["tau"]]) for r in rows], np.int64)
            node = np.array([nodes[r[col["node"]]] for r in rows], np.int64)
            diff = np.array([diffs[r[col["difficulty"]]] if r[col["difficulty"]] not in
                             ("", None) else 0 for r in rows], np.int64)
            if compiled.variant.navigation is NavigationMode.TSP:
                layout = FixedTourLayout.of(mission, compiled.variant, compiled.tour)
                stop = np.array([int(r[col["stop"]]) for r in rows], np.int64)
                level = np.array([int(r[col["level"]]) for r in rows], np.int64)
                if ((stop < 0) | (stop >= layout.n_stops)).any() or (
                        np.asarray(compiled.tour.stops)[np.clip(stop, 0, layout.n_stops - 1)]
                        != node).any():
                    raise ValueError("a stop does not match its node")
                ok = (level >= 0) & (level < layout.level_counts[stop]) & (
                    diff < layout.difficulties[stop])
                configs = layout.config(stop, level, diff)
            else:
                layout = FreeNavigationLayout.of(mission, compiled.variant)
                levels = np.array([[int(r[col[f"level.{mission.nodes[t.node].name}"]])
                                    for t in mission.tasks] for r in rows],
                                  np.int64).reshape(len(rows), len(mission.tasks))
                served = (np.array([int(r[col["served"]]) for r in rows], np.int64)
                          if "served" in col else np.zeros(len(rows), np.int64))
                ok = ((levels >= 0) & (levels < layout.level_counts)).all(axis=1) & (
                    diff < layout.difficulties[node]) & (served >= 0) & (
                    served < layout.visit_flags[node])
                lam = levels @ layout.strides if len(layout.strides) else 0
                configs = layout.config(node, lam, diff, served)
            ok &= (tau >= 0) & (tau <= compiled.horizon_steps)
        except (KeyError, ValueError, IndexError, TypeError) as err:
            raise ModelError(f"{self.path}: a row does not describe a state of "
                             f"{compiled.variant} ({err})") from None
        if not ok.all():
            bad = int(np.flatnonzero(~ok)[0])
            raise ModelError(f"{self.path}: row {bad + 1} is not a state of {compiled.variant}")
        local = pol.local_choices(mdp)
        ids = {name: i for i, name in enumerate(mdp.action_names)}
        try:
            action = np.array([ids[r[col["action"]]] for r in rows], np.int64)
        except KeyError as err:
            raise ModelError(f"{self.path}: unknown action {err.args[0]!r}") from None
        choice = local[configs, action]
        if (choice < 0).any():
            bad = int(np.flatnonzero(choice < 0)[0])
            raise ModelError(f"{self.path}: row {bad + 1}: action {rows[bad][col['action']]!r} "
                             "is not available in that state")
        value = self.meta.get("value")
        try:
            value = None if value in (None, "", "None") else float(value)
        except ValueError:
            value = None
        return Policy(compiled, pol.from_entries(mdp, tau, configs, choice,
                                                 difficulty_neighbours(compiled)), value)


def difficulty_neighbours(compiled: CompiledModel) -> np.ndarray:
    """(n_configs, D): the configuration equal to c but with difficulty d, -1 where there is
    none (for the fallback rule of `engine.policy.from_entries`)."""
    mission, variant = compiled.mission, compiled.variant
    f = compiled.mdp.factors
    n_diff = max(len(mission.difficulty_names), 1)
    out = np.full((compiled.mdp.n_configs, n_diff), -1, dtype=np.int64)
    if variant.navigation is NavigationMode.TSP:
        layout = FixedTourLayout.of(mission, variant, compiled.tour)
        stop, level = f["stop"].astype(np.int64), f["level"].astype(np.int64)
        per = layout.difficulties[stop]
        for d in range(n_diff):
            out[:, d] = np.where(d < per, layout.config(stop, level, d), -1)
        return out
    layout = FreeNavigationLayout.of(mission, variant)
    node = f["node"].astype(np.int64)
    lam = (f["levels"].astype(np.int64) @ layout.strides if len(layout.strides)
           else np.zeros(len(node), np.int64))
    served = f["served"].astype(np.int64)
    per = layout.difficulties[node]
    for d in range(n_diff):
        out[:, d] = np.where(d < per, layout.config(node, lam, d, served), -1)
    return out


def load_policy(path: str | Path) -> PolicyFile:
    """Read a policy file written by `write_policy` (CSV, or JSON for a .json name)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise ModelError(f"cannot read the policy file {path}: {err.strerror}") from None
    if format_of(path) == "json":
        try:
            data = json.loads(text)
            columns, rows = data.pop("columns"), data.pop("rows")
        except (ValueError, KeyError, AttributeError):
            raise ModelError(f"{path}: not a uvcheck policy file (JSON)") from None
        meta = data
    else:
        meta, body = {}, []
        for line in text.splitlines():
            if line.startswith("#"):
                key, _, value = line[1:].partition(":")
                meta[key.strip()] = value.strip()
            elif line.strip():
                body.append(line)
        table = list(csv.reader(body))
        if not table:
            raise ModelError(f"{path}: not a uvcheck policy file (no header)")
        columns, rows = table[0], table[1:]
    if meta.get("format") != FORMAT:
        raise ModelError(f"{path}: not a uvcheck policy file (format {meta.get('format')!r})")
    return PolicyFile(str(path), meta, list(columns), [list(r) for r in rows])
