"""AST → checked `Mission`: resolve names, evaluate constants, convert units, and reject
whatever the mission model cannot mean, each time with the place it was written."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from uvcheck.errors import ModelError
from uvcheck.vocabulary import Comparison, Direction, PathOperator, QueryKind

from . import ast
from . import model as m
from .variants import WORLD, Variant

__all__ = ["DEFAULT_REWARD", "MAX_FORMULA_DEPTH", "MAX_FORMULA_SIZE", "MAX_REWARD_TOTAL",
           "PROBABILITY_TOLERANCE", "UNIT_SECONDS", "check_program", "check_property",
           "resolve_property"]

UNIT_SECONDS = {"s": 1.0, "min": 60.0, "h": 3600.0}
PROBABILITY_TOLERANCE = 1e-9
MAX_REWARD_TOTAL = 1e300
DEFAULT_REWARD = "reward"


@dataclass
class _Scope:
    """Names declared so far, with where each was declared (for duplicate errors)."""

    consts: dict[str, float] = field(default_factory=dict)
    dists: dict[str, ast.DistributionDecl] = field(default_factory=dict)
    seen: dict[tuple[str, str], ast.Pos] = field(default_factory=dict)

    def declare(self, kind: str, name: str, pos: ast.Pos) -> None:
        if (kind, name) in self.seen:
            raise ModelError(f"duplicate {kind} {name!r} "
                             f"(first declared at {self.seen[kind, name]})", pos)
        self.seen[kind, name] = pos


def check_program(program: ast.Program, source: str) -> m.Mission:
    """Check a parsed program and build its typed mission (raises ModelError)."""
    return _Checker(program, source).mission()


class _Checker:
    def __init__(self, program: ast.Program, source: str):
        self.program = program
        self.source = source
        self.scope = _Scope()
        self.warnings: list[str] = []
        self.difficulty_names: tuple[str, ...] = ()
        self._time_step: float | None = None

    @property
    def time_step(self) -> float:
        """Δ in seconds, once the model header (or a checked mission) has set it."""
        assert self._time_step is not None, "the model header is read first"
        return self._time_step

    @time_step.setter
    def time_step(self, seconds: float) -> None:
        self._time_step = seconds

    def _all(self, kind):
        return [d for d in self.program.declarations if isinstance(d, kind)]

    # ---- top level -------------------------------------------------------------------
    def mission(self) -> m.Mission:
        header = self._header()
        for decl in self.program.declarations:  # constants and distributions in file order
            if isinstance(decl, ast.ConstDecl):
                self.scope.declare("constant", decl.name, decl.pos)
                self.scope.consts[decl.name] = self.number(decl.value)
            elif isinstance(decl, ast.DistributionDecl):
                self.scope.declare("distribution", decl.name, decl.pos)
                self.scope.dists[decl.name] = decl
        self.difficulty_names = self._difficulties()
        services = self._services()
        nodes, start, tasks, edges = self._map(services)
        variant, variant_pos = self._variant()
        rewards = self._reward_structures(services)
        self._check_reward_totals(rewards, services, tasks)
        labels = self._labels(nodes, tasks, services)
        properties = self._properties(labels, rewards, nodes, tasks, services)
        self._warn_unreachable(nodes, start, tasks, edges)
        return m.Mission(
            name=header.name, source=self.source, time_step=self.time_step,
            default_horizon=self._default_horizon(header), difficulty_names=self.difficulty_names,
            services=services, nodes=nodes, start=start, tasks=tasks, edges=edges,
            variant=variant, variant_pos=variant_pos, reward_structures=rewards, labels=labels,
            properties=properties, constants=dict(self.scope.consts),
            warnings=tuple(self.warnings))

    def _header(self) -> ast.ModelDecl:
        headers = self._all(ast.ModelDecl)
        if not headers:
            raise ModelError("no model header: expected 'model \"NAME\" { time_step = 5 s; }'",
                             ast.Pos(self.source, 1, 1))
        if len(headers) > 1:
            raise ModelError(f"second model header (the first is at {headers[0].pos})",
                             headers[1].pos)
        header = headers[0]
        settings: dict[str, ast.Duration] = {}
        for key, value, pos in header.settings:
            if key in settings:
                raise ModelError(f"duplicate setting {key!r}", pos)
            settings[key] = value
        if "time_step" not in settings:
            raise ModelError("the model header needs 'time_step = DURATION;'", header.pos)
        step = settings["time_step"]
        self.time_step = self.seconds(step)
        if self.time_step <= 0:
            raise ModelError("time_step must be a positive duration", step.pos)
        return header

    def _default_horizon(self, header: ast.ModelDecl) -> float | None:
        for key, value, _ in header.settings:
            if key == "horizon":
                seconds = self.seconds(value)
                if seconds <= 0:
                    raise ModelError("horizon must be a positive duration", value.pos)
                return seconds
        return None

    # ---- numbers, durations, distributions ---------------------------------------------
    def number(self, expr: ast.Expr) -> float:
        if isinstance(expr, ast.Number):
            value = expr.value
        elif isinstance(expr, ast.ConstRef):
            if expr.name not in self.scope.consts:
                raise ModelError(f"unknown constant {expr.name!r}", expr.pos)
            value = self.scope.consts[expr.name]
        elif isinstance(expr, ast.Neg):
            value = -self.number(expr.operand)
        else:
            left, right = self.number(expr.left), self.number(expr.right)
            if expr.op == "/" and right == 0:
                raise ModelError("division by zero", expr.pos)
            by_op = {"+": left + right, "-": left - right, "*": left * right}
            value = by_op[expr.op] if expr.op in by_op else left / right
        if not math.isfinite(value):
            raise ModelError("number out of range", expr.pos)
        return value

    def seconds(self, duration: ast.Duration) -> float:
        value = self.number(duration.amount) * UNIT_SECONDS[duration.unit]
        if not math.isfinite(value):
            raise ModelError("duration out of range", duration.pos)
        return value

    def step_duration(self, duration: ast.Duration) -> float:
        """Seconds of a duration that must last at least one time step."""
        seconds = self.seconds(duration)
        if seconds <= 0:
            raise ModelError("a duration must be positive", duration.pos)
        if not seconds / self.time_step <= 10_000_000 or \
                m.seconds_to_steps(seconds, self.time_step) > 10_000_000:
            raise ModelError("duration too long: more than 10^7 time steps", duration.pos)
        if m.seconds_to_steps(seconds, self.time_step) < 1:
            # Within rounding noise of 0 steps: an action of no time would make the MDP cyclic
            # (the sweep's order and the PRISM export's t'=t+0 rest on every action's step).
            raise ModelError(f"duration {seconds:g} s rounds to 0 time steps of "
                             f"{self.time_step:g} s: every action takes at least one step",
                             duration.pos)
        return seconds

    def _resolve(self, dist: ast.Dist, seen=()) -> ast.Categorical | ast.PointDist:
        if not isinstance(dist, ast.DistRef):
            return dist
        if dist.name not in self.scope.dists:
            raise ModelError(f"unknown distribution {dist.name!r}", dist.pos)
        if dist.name in seen:
            raise ModelError(f"distribution {dist.name!r} refers to itself", dist.pos)
        return self._resolve(self.scope.dists[dist.name].dist, seen + (dist.name,))

    def _probabilities(self, dist: ast.Categorical) -> list[float]:
        probs = []
        for outcome in dist.outcomes:
            p = self.number(outcome.probability)
            if not 0 <= p <= 1:
                raise ModelError(f"probability {p:g} is not in [0, 1]", outcome.probability.pos)
            probs.append(p)
        total = math.fsum(probs)
        if abs(total - 1) > PROBABILITY_TOLERANCE:
            raise ModelError(f"probabilities sum to {total:.12g}, expected 1 (within 1e-9)",
                             dist.pos)
        return probs

    def duration_dist(self, dist: ast.Dist) -> m.DurationDist:
        """A distribution over durations (a single duration is deterministic)."""
        dist = self._resolve(dist)
        if isinstance(dist, ast.PointDist):
            return m.DurationDist((self.step_duration(dist.duration),), (1.0,))
        durations = []
        for outcome in dist.outcomes:
            if not isinstance(outcome.value, ast.Duration):
                raise ModelError(f"expected a duration such as '40 s', found {outcome.value!r}",
                                 outcome.pos)
            durations.append(outcome.value)
        probs = self._probabilities(dist)
        seconds = tuple(self.step_duration(d) for d in durations)
        kept = [(s, p) for s, p in zip(seconds, probs) if p > 0]
        return m.DurationDist(tuple(s for s, _ in kept), tuple(p for _, p in kept))

    def difficulty_dist(self, dist: ast.Dist) -> tuple[float, ...]:
        """P(d) over the declared difficulty levels, in their order."""
        dist = self._resolve(dist)
        if not isinstance(dist, ast.Categorical):
            raise ModelError("expected a distribution over difficulty levels, e.g. "
                             "{low: 0.7, high: 0.3}", dist.pos)
        probs = self._probabilities(dist)
        result = [0.0] * len(self.difficulty_names)
        seen = set()
        for outcome, p in zip(dist.outcomes, probs):
            name = outcome.value
            if not isinstance(name, str):
                raise ModelError("expected a difficulty name, found a duration", outcome.pos)
            index = self.difficulty(name, outcome.pos)
            if name in seen:
                raise ModelError(f"difficulty {name!r} appears twice", outcome.pos)
            seen.add(name)
            result[index] = p
        return tuple(result)

    def difficulty(self, name: str, pos: ast.Pos) -> int:
        if name not in self.difficulty_names:
            known = ", ".join(self.difficulty_names) or "none declared"
            raise ModelError(f"unknown difficulty {name!r} (known: {known})", pos)
        return self.difficulty_names.index(name)

    # ---- difficulty and services --------------------------------------------------------
    def _difficulties(self) -> tuple[str, ...]:
        decls = self._all(ast.DifficultyDecl)
        if len(decls) > 1:
            raise ModelError(f"second difficulty declaration (the first is at {decls[0].pos})",
                             decls[1].pos)
        if not decls:
            return ()
        names: list[str] = []
        for name, pos in decls[0].levels:
            if name in names:
                raise ModelError(f"duplicate difficulty level {name!r}", pos)
            names.append(name)
        return tuple(names)

    def _services(self) -> dict[str, m.Service]:
        services = {}
        for decl in self._all(ast.ServiceDecl):
            self.scope.declare("service", decl.name, decl.pos)
            services[decl.name] = self._service(decl)
        return services

    def _service(self, decl: ast.ServiceDecl) -> m.Service:
        if not decl.levels:
            raise ModelError(f"service {decl.name!r} has no levels", decl.pos)
        names, rewards = [], []
        for level in decl.levels:
            if level.name in names:
                raise ModelError(f"duplicate level {level.name!r} in service {decl.name!r}",
                                 level.pos)
            reward = self.number(level.reward)
            if reward < 0:
                raise ModelError(f"negative reward {reward:g}", level.reward.pos)
            names.append(level.name)
            rewards.append(reward)
        if not self.difficulty_names:
            raise ModelError("a service needs difficulty levels: declare "
                             "'difficulty NAME { d1, d2 }'", decl.pos)
        durations, multipliers = self._service_durations(decl, len(names))
        return m.Service(decl.name, tuple(names), tuple(rewards), durations, multipliers,
                         pos=decl.pos)

    def _per_difficulty(self, items, where: ast.Pos) -> tuple[m.DurationDist, ...]:
        found: dict[int, m.DurationDist] = {}
        for item in items:
            index = self.difficulty(item.difficulty, item.pos)
            if index in found:
                raise ModelError(f"difficulty {item.difficulty!r} given twice", item.pos)
            found[index] = self.duration_dist(item.dist)
        missing = [d for i, d in enumerate(self.difficulty_names) if i not in found]
        if missing:
            raise ModelError(f"no duration for difficulty {', '.join(missing)}", where)
        return tuple(found[i] for i in range(len(self.difficulty_names)))

    def _service_durations(self, decl: ast.ServiceDecl, max_level: int):
        if not decl.durations:
            raise ModelError(f"service {decl.name!r} has no durations", decl.pos)
        loglinear = [d for d in decl.durations if isinstance(d, ast.LogLinearDurations)]
        if loglinear and len(decl.durations) > 1:
            raise ModelError("a service has either one 'duration loglinear' block or "
                             "'duration L -> L'' blocks, not both", decl.durations[1].pos)
        if loglinear:
            return self._loglinear(loglinear[0], max_level)
        durations = {}
        transitions = [d for d in decl.durations if isinstance(d, ast.TransitionDurations)]
        for block in transitions:  # all of decl.durations: there is no loglinear block
            key = (block.from_level, block.to_level)
            if not 0 <= block.from_level < block.to_level <= max_level:
                raise ModelError(f"level transition {key[0]} -> {key[1]} is not within "
                                 f"0..{max_level} going up", block.pos)
            if key in durations:
                raise ModelError(f"duplicate durations for {key[0]} -> {key[1]}", block.pos)
            durations[key] = self._per_difficulty(block.per_difficulty, block.pos)
        return durations, None

    def _loglinear(self, block: ast.LogLinearDurations, max_level: int):
        multipliers = tuple(self.number(x) for x in block.multipliers)
        if len(multipliers) != max_level:
            raise ModelError(f"expected {max_level} multipliers (one per level), found "
                             f"{len(multipliers)}", block.pos)
        steps = (0.0,) + multipliers
        if any(b <= a for a, b in zip(steps, steps[1:])):
            raise ModelError("log-linear multipliers must be positive and increasing", block.pos)
        base = self._per_difficulty(block.per_difficulty, block.pos)
        durations = {}
        for low in range(max_level):
            for high in range(low + 1, max_level + 1):
                factor = steps[high] - steps[low]
                scaled = tuple(d.scaled(factor) for d in base)
                for d in scaled:
                    if not max(d.seconds) / self.time_step <= 10_000_000:
                        raise ModelError(f"duration for {low} -> {high} too long: more than "
                                         "10^7 time steps", block.pos)
                    if min(d.seconds) * 1 <= 0 or m.seconds_to_steps(min(d.seconds),
                                                                     self.time_step) < 1:
                        raise ModelError(f"duration for {low} -> {high} rounds to 0 steps",
                                         block.pos)
                durations[(low, high)] = scaled
        return durations, multipliers

    # ---- the map ------------------------------------------------------------------------
    def _map(self, services):
        maps = self._all(ast.MapDecl)
        if not maps:
            raise ModelError("no map: expected 'map { node ...; start ...; }'",
                             ast.Pos(self.source, 1, 1))
        items = [item for decl in maps for item in decl.items]
        nodes, index = [], {}
        for item in items:
            if isinstance(item, ast.NodeDecl):
                self.scope.declare("node", item.name, item.pos)
                xy = tuple(self.number(c) for c in item.at) if item.at else None
                index[item.name] = len(nodes)
                nodes.append(m.Node(item.name, xy))

        def node(name: str, pos: ast.Pos) -> int:
            if name not in index:
                raise ModelError(f"unknown node {name!r}", pos)
            return index[name]

        starts = [i for i in items if isinstance(i, ast.StartDecl)]
        if not starts:
            raise ModelError("no start node: expected 'start NODE;' in the map", maps[0].pos)
        if len(starts) > 1:
            raise ModelError(f"second start node (the first is at {starts[0].pos})", starts[1].pos)
        start = node(starts[0].node, starts[0].pos)
        tasks, task_nodes = [], set()
        for item in items:
            if isinstance(item, ast.TaskDecl):
                where = node(item.node, item.pos)
                if where in task_nodes:
                    raise ModelError(f"node {item.node!r} already has a task", item.pos)
                if item.service not in services:
                    raise ModelError(f"unknown service {item.service!r}", item.pos)
                task_nodes.add(where)
                tasks.append(m.Task(where, item.service, self.difficulty_dist(item.difficulty),
                                    pos=item.pos))
        edges, seen_pairs = [], set()
        for item in items:
            if isinstance(item, ast.EdgeDecl):
                source, target = node(item.source, item.pos), node(item.target, item.pos)
                if source == target:
                    raise ModelError(f"edge from {item.source!r} to itself", item.pos)
                pairs = [(source, target)] + ([] if item.directed else [(target, source)])
                for pair in pairs:
                    if pair in seen_pairs:  # located at the second edge of the pair
                        raise ModelError(f"more than one edge from {nodes[pair[0]].name!r} to "
                                         f"{nodes[pair[1]].name!r}", item.pos)
                    seen_pairs.add(pair)
                travel = self.duration_dist(item.travel)
                edges.extend(m.Edge(a, b, travel) for a, b in pairs)
        return tuple(nodes), start, tuple(tasks), tuple(edges)

    def _warn_unreachable(self, nodes, start, tasks, edges) -> None:
        successors: dict[int, list[int]] = {}
        for edge in edges:
            successors.setdefault(edge.source, []).append(edge.target)
        reachable, frontier = {start}, [start]  # over map nodes (few), not states
        while frontier:
            node = frontier.pop()
            for nxt in successors.get(node, ()):
                if nxt not in reachable:
                    reachable.add(nxt)
                    frontier.append(nxt)
        task_decls = {}
        for decl in self._all(ast.MapDecl):
            for item in decl.items:
                if isinstance(item, ast.TaskDecl):
                    task_decls[item.node] = item.pos
        for task in tasks:
            if task.node not in reachable:
                name = nodes[task.node].name
                self.warnings.append(f"{task_decls[name]}: warning: task node {name!r} is not "
                                     "reachable from the start node")

    # ---- planner and rewards --------------------------------------------------------------
    def _variant(self) -> tuple[Variant, ast.Pos | None]:
        planners = self._all(ast.PlannerDecl)
        if len(planners) > 1:
            raise ModelError(f"second planner block (the first is at {planners[0].pos})",
                             planners[1].pos)
        if not planners:
            return WORLD, None
        try:
            return Variant.parse(planners[0].variant), planners[0].pos
        except ValueError as err:
            raise ModelError(str(err), planners[0].pos) from None

    def _reward_structures(self, services) -> dict[str, dict[tuple[str, int], float]]:
        structures = {DEFAULT_REWARD: {(s.name, level + 1): r for s in services.values()
                                       for level, r in enumerate(s.level_rewards)}}
        for decl in self._all(ast.RewardsDecl):
            if decl.name in structures:
                raise ModelError(f"duplicate reward structure {decl.name!r}", decl.pos)
            table = {}
            for item in decl.items:
                if item.service not in services:
                    raise ModelError(f"unknown service {item.service!r}", item.pos)
                level = services[item.service].level_index(item.level)
                if level is None:
                    raise ModelError(f"service {item.service!r} has no level {item.level!r}",
                                     item.pos)
                value = self.number(item.value)
                if value < 0:
                    raise ModelError(f"negative reward {value:g}", item.value.pos)
                table[(item.service, level)] = value
            structures[decl.name] = table
        return structures

    def _check_reward_totals(self, rewards, services, tasks) -> None:
        """Every reward the mission can earn, added up, must stay a float with room to spare
        (an inf reward turns into NaN where the sweep multiplies it by a zero mass)."""
        per_service = {name: sum(1 for t in tasks if t.service == name) for name in services}
        declared = {d.name: d.pos for d in self._all(ast.RewardsDecl)}
        for name, table in rewards.items():
            total = sum(value * per_service[service] for (service, _), value in table.items())
            if not total <= MAX_REWARD_TOTAL:
                where = declared.get(name) or next(
                    (services[s].pos for (s, _), v in table.items() if v), None)
                raise ModelError(f"the rewards of {name!r} add up to {total:g} over all tasks, "
                                 f"more than {MAX_REWARD_TOTAL:g}", where)

    # ---- labels and properties -------------------------------------------------------------
    def _labels(self, nodes, tasks, services) -> dict[str, m.Formula]:
        decls: dict[str, ast.LabelDecl] = {}
        for decl in self._all(ast.LabelDecl):
            if decl.name == "end" or decl.name in decls:
                raise ModelError(f"duplicate label {decl.name!r}", decl.pos)
            decls[decl.name] = decl
        resolver = _FormulaResolver(self, decls, nodes, tasks, services)
        return {name: resolver.label(name, decl.pos) for name, decl in decls.items()}

    def _properties(self, labels, rewards, nodes, tasks, services
                    ) -> tuple[m.AnyProperty, ...]:
        resolver = _FormulaResolver(self, {}, nodes, tasks, services, labels)
        properties, names = [], set()
        for decl in self._all(ast.PropertyDecl):
            if decl.name in names:
                raise ModelError(f"duplicate property {decl.name!r}", decl.pos)
            names.add(decl.name)
            properties.append(resolve_property(decl.prop, decl.name, resolver, rewards))
        return tuple(properties)


def check_property(mission: m.Mission, prop: ast.PropertyAst | ast.MultiAst, name: str
                   ) -> m.AnyProperty:
    """Resolve an ad hoc property (e.g. from `--property`) against a checked mission."""
    checker = _Checker(ast.Program(()), mission.source)
    checker.scope.consts = dict(mission.constants)
    checker.difficulty_names = mission.difficulty_names
    checker.time_step = mission.time_step
    resolver = _FormulaResolver(checker, {}, mission.nodes, mission.tasks, mission.services,
                                mission.labels)
    return resolve_property(prop, name, resolver, mission.reward_structures)


def resolve_property(prop: ast.PropertyAst | ast.MultiAst, name: str,
                     resolver: "_FormulaResolver", rewards) -> m.AnyProperty:
    if isinstance(prop, ast.MultiAst):
        return _multi(prop, name, resolver, rewards)
    return _single(prop, name, resolver, rewards)


def _single(prop: ast.PropertyAst, name: str, resolver: "_FormulaResolver", rewards
            ) -> m.Property:
    reward = None
    if prop.kind is QueryKind.REWARD:
        reward = prop.reward or DEFAULT_REWARD
        if reward not in rewards:
            raise ModelError(f"unknown reward structure {reward!r} (known: "
                             f"{', '.join(sorted(rewards))})", prop.pos)
    elif prop.reward is not None:
        raise ModelError("a reward structure name goes with R, not P", prop.pos)
    _check_operator(prop)
    bound = _step_interval(prop.bound, resolver.checker) if prop.bound is not None else None
    threshold, direction = None, prop.direction
    if prop.threshold is not None:
        _check_threshold(prop.kind, prop.threshold)
        threshold = m.Threshold(prop.threshold.op, prop.threshold.value)
        direction = _deciding_direction(prop.threshold)
    assert direction is not None  # the grammar gives an optimum or a threshold
    target = m.End() if prop.target is None else resolver.formula(prop.target)
    safe = None if prop.safe is None else resolver.formula(prop.safe)
    return m.Property(name, prop.kind, direction, target, reward, prop.text, prop.operator,
                      safe, bound, threshold, prop.pos)


def _multi(prop: ast.MultiAst, name: str, resolver: "_FormulaResolver", rewards
           ) -> m.MultiProperty:
    """`multi(A, B, ...)`: every objective `=?` (a Pareto front), the first `=?` and the
    others thresholds (the constrained optimum), or all thresholds (achievable at once?).
    Each objective is a property the single query answers: a reward to the end or by a
    time (`C<=T`), or a probability of `F`, `U`, `G`, time-bounded or not."""
    objectives = tuple(_single(o, f"{name}[{i}]", resolver, rewards)
                       for i, o in enumerate(prop.objectives))
    for written, objective in zip(prop.objectives, objectives):
        if objective.kind is QueryKind.REWARD and not (
                objective.operator is PathOperator.CUMULATIVE
                or isinstance(objective.target, m.End)):
            raise ModelError(f"{objective.text} cannot be an objective of multi: a reward "
                             f"objective is earned until the end (F \"end\") or by a time "
                             f"(C<=T)", written.pos)
    optimised = [o.threshold is None for o in objectives]
    if any(optimised[1:]) and not all(optimised):
        if not optimised[0] or sum(optimised) == 1:
            raise ModelError("in multi, the objective to optimise (=?) comes first, the "
                             "thresholds after it", prop.pos)
        raise ModelError("in multi, a Pareto front (several =?) takes no thresholds: ask "
                         "for the front of all objectives, or optimise one under thresholds "
                         "on the others", prop.pos)
    return m.MultiProperty(name, objectives, prop.text, prop.pos)


_REWARD_PATHS = (PathOperator.EVENTUALLY, PathOperator.CUMULATIVE)  # R's paths, as in PRISM


def _check_operator(prop: ast.PropertyAst) -> None:
    """The combinations of operator, kind and bound that PRISM allows and uvcheck answers."""
    where = prop.operator_pos or prop.pos
    if prop.kind is QueryKind.REWARD and prop.operator not in _REWARD_PATHS:
        raise ModelError(f"R takes F target or C<=T (the reward earned by time T), not "
                         f"{prop.operator}: {prop.operator} goes with P", where)
    if prop.kind is QueryKind.PROBABILITY and prop.operator is PathOperator.CUMULATIVE:
        raise ModelError("C<=T is a reward: write R{\"reward\"}max=? [ C<=T ]", where)
    if (prop.kind is QueryKind.REWARD and prop.operator is PathOperator.EVENTUALLY
            and prop.bound is not None):
        raise ModelError("a reward to a target takes no time bound (as in PRISM): for the "
                         "reward earned by time T write R{\"reward\"}max=? [ C<=T ]",
                         prop.bound.pos)
    if prop.bound is None:
        return
    if prop.bound.op != "<=":
        raise ModelError(f"a time bound is written <=T or [T1,T2], not {prop.bound.op}T",
                         prop.bound.pos)
    if prop.bound.lower is not None and prop.operator is not PathOperator.EVENTUALLY:
        raise ModelError(f"an interval [T1,T2] goes with F only; {prop.operator} takes <=T",
                         prop.bound.pos)


def _step_interval(bound: ast.TimeBound, checker: "_Checker") -> m.StepInterval:
    """Steps of a time bound: a state at step τ is at time τ·Δ, so `<=T` keeps the steps up
    to floor(T/Δ) and `[T1,...` starts at ceil(T1/Δ)."""
    upper = _bound_steps(bound.upper, checker, round_up=False)
    lower = 0 if bound.lower is None else _bound_steps(bound.lower, checker, round_up=True)
    if lower > upper:
        raise ModelError(f"empty time interval: no step lies in it (steps {lower} to {upper})",
                         bound.pos)
    return m.StepInterval(lower, upper)


def _bound_steps(value: ast.Duration | ast.Steps, checker: "_Checker", round_up: bool) -> int:
    if isinstance(value, ast.Steps):
        return value.steps
    seconds = checker.seconds(value)
    if seconds < 0:
        raise ModelError("a time bound must not be negative", value.pos)
    ratio = seconds / checker.time_step
    if not ratio <= 10_000_000:
        raise ModelError("time bound too long: more than 10^7 time steps", value.pos)
    nearest = round(ratio)
    if math.isclose(ratio, nearest, rel_tol=1e-12, abs_tol=1e-12):
        return int(nearest)
    return int(math.ceil(ratio) if round_up else math.floor(ratio))


def _check_threshold(kind: QueryKind, threshold: ast.Threshold) -> None:
    """A threshold the query's value can be compared with: a probability's in [0, 1] (as
    PRISM asks; P>=1.5 would answer `false` as if the model had been checked), a reward's
    finite (1e309 reads as inf)."""
    value = threshold.value
    if not math.isfinite(value):
        raise ModelError(f"a threshold is a finite number, not {value:g}", threshold.pos)
    if kind is QueryKind.PROBABILITY and not 0 <= value <= 1:
        raise ModelError(f"a probability threshold is between 0 and 1, not {value:g}",
                         threshold.pos)


def _deciding_direction(threshold: ast.Threshold) -> Direction:
    """As in PRISM, a threshold holds for every policy: `>= p` iff the minimum is, `<= p`
    iff the maximum is."""
    if threshold.op in (Comparison.GE, Comparison.GT):
        return Direction.MIN
    if threshold.op in (Comparison.LE, Comparison.LT):
        return Direction.MAX
    raise ModelError(f"a threshold compares with <, <=, > or >=, not {threshold.op}",
                     threshold.pos)


MAX_FORMULA_DEPTH = 200  # operators and label uses inside each other, labels written out
MAX_FORMULA_SIZE = 10_000  # atoms and operators of a formula, labels written out


class _FormulaResolver:
    """Boolean AST → `model.Formula` with nodes, levels and difficulties as indices.

    Formulas share the formulas of the labels they use, so a formula is a DAG; written out
    (as every recursive pass over it sees it), it is limited to MAX_FORMULA_DEPTH levels
    and MAX_FORMULA_SIZE nodes."""

    def __init__(self, checker: _Checker, decls, nodes, tasks, services, resolved=None):
        self.checker = checker
        self.decls = decls
        self.nodes = {n.name: i for i, n in enumerate(nodes)}
        self.tasks = tasks
        self.services = services
        self.resolved: dict[str, m.Formula] = dict(resolved or {})
        self.in_progress: set[str] = set()
        self.active = 0  # formula() calls on the stack
        self.shape: dict[int, tuple[int, int]] = {}  # id(formula) -> (depth, size) written out

    def _measure(self, formula: m.Formula) -> tuple[int, int]:
        """(depth, size) of `formula` written out, memoised by identity, without recursion."""
        stack = [formula]
        while stack:
            top = stack[-1]
            if id(top) in self.shape:
                stack.pop()
                continue
            todo = [p for p in m.operands(top) if id(p) not in self.shape]
            if todo:
                stack.extend(todo)
                continue
            stack.pop()
            shapes = [self.shape[id(p)] for p in m.operands(top)]
            self.shape[id(top)] = (1 + max((d for d, _ in shapes), default=0),
                                   1 + sum(n for _, n in shapes))
        return self.shape[id(formula)]

    def label(self, name: str, pos: ast.Pos) -> m.Formula:
        if name == "end":
            return m.End()
        if name == "home" and name not in self.decls and name not in self.resolved:
            return m.Home()  # built in, unless the model declares its own "home"
        if name in self.resolved:
            return self.resolved[name]
        if name not in self.decls:
            raise ModelError(f"unknown label {name!r}", pos)
        if name in self.in_progress:
            raise ModelError(f"label {name!r} is defined in terms of itself", pos)
        self.in_progress.add(name)
        self.resolved[name] = self.formula(self.decls[name].expr)
        self.in_progress.discard(name)
        return self.resolved[name]

    def formula(self, expr: ast.BoolExpr) -> m.Formula:
        self.active += 1
        try:
            if self.active > MAX_FORMULA_DEPTH:
                raise ModelError(f"formula nested too deeply: more than {MAX_FORMULA_DEPTH} "
                                 "operators and labels inside each other", expr.pos)
            result = self._formula(expr)
        finally:
            self.active -= 1
        depth, size = self._measure(result)
        if depth > MAX_FORMULA_DEPTH:
            raise ModelError(f"formula nested too deeply: more than {MAX_FORMULA_DEPTH} "
                             "operators and labels inside each other", expr.pos)
        if size > MAX_FORMULA_SIZE:
            raise ModelError(f"formula too large: {size:,} operators and atoms once the labels "
                             f"it uses are written out (at most {MAX_FORMULA_SIZE:,})", expr.pos)
        return result

    def _formula(self, expr: ast.BoolExpr) -> m.Formula:
        if isinstance(expr, ast.NestedObjective):
            raise ModelError("a P or R operator inside a formula is not supported: a property "
                             "is one P or R operator over a path formula (F, G, U, C) of state "
                             "formulas, or multi(...) of two such properties", expr.pos)
        if isinstance(expr, ast.BoolConst):
            return m.Const(expr.value)
        if isinstance(expr, ast.LabelRef):
            return self.label(expr.name, expr.pos)
        if isinstance(expr, ast.AtNode):
            if expr.node not in self.nodes:
                raise ModelError(f"unknown node {expr.node!r}", expr.pos)
            return m.AtNode(self.nodes[expr.node])
        if isinstance(expr, ast.LevelCmp):
            return self._levels(expr)
        if isinstance(expr, ast.DifficultyCmp):
            return m.DifficultyAtom(expr.op, self.checker.difficulty(expr.difficulty, expr.pos))
        if isinstance(expr, ast.TimeCmp):
            return m.TimeAtom(expr.op, self.checker.seconds(expr.duration))
        if isinstance(expr, ast.Not):
            return m.Not(self.formula(expr.operand))
        left, right = self.formula(expr.left), self.formula(expr.right)
        return m.And(left, right) if expr.op == "&" else m.Or(left, right)

    def _levels(self, expr: ast.LevelCmp) -> m.LevelAtom:
        if expr.node is not None:
            if expr.node not in self.nodes:
                raise ModelError(f"unknown node {expr.node!r}", expr.pos)
            node = self.nodes[expr.node]
            locations = [k for k, t in enumerate(self.tasks) if t.node == node]
            if not locations:
                raise ModelError(f"node {expr.node!r} has no task, so no level", expr.pos)
        else:
            locations = list(range(len(self.tasks)))
        levels = []
        for k in locations:
            service = self.services[self.tasks[k].service]
            if isinstance(expr.level, int):
                level = expr.level
                if level > service.max_level:
                    raise ModelError(f"level {level} is above the top level {service.max_level} "
                                     f"of service {service.name!r}", expr.pos)
            else:
                level = service.level_index(expr.level)
                if level is None:
                    raise ModelError(f"service {service.name!r} has no level {expr.level!r}",
                                     expr.pos)
            levels.append(level)
        return m.LevelAtom(tuple(locations), tuple(levels), expr.op,
                           expr.quantifier or "all")
