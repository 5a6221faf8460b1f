"""The section tour as a controller of the world (docs/bounds.md, "The lower bound").

`engine.section_tour.solve` gives the best policy that visits the mission's sections in
order and navigates freely inside each (`compiler.sections`). Executed in the world it reads
the node, the levels of the current section's members, the difficulty and τ:

- idle at a member: the plan's decision there (serve one level step, move to another
  member along an edge or a path, stop, or leave along the leg the plan names for that
  member and time);
- idle at the start (not a member): the start's leg;
- on a route of more than one edge (a leg, or a move along a path): memory 1 + route, the
  next edge of its path, idle on arriving at the route's target.

From the start its exact value in the world (`forward.forward_value`) is the plan's value:
the plan solves the world's own dynamics for this policy. It can also take over at any state
(the focused search's fallback): idle at a node that is not a member (nor the start at
τ = 0) it moves along a shortest path (each edge at its least step count) to the nearest
member, and a level above the section's cap reads as the cap (not served further). Levels of
the sections it has passed are never read again, so the forward value may merge states that
differ only there.
"""
from __future__ import annotations

import numpy as np

from uvcheck.compiler.sections import SectionTour, section_tour
from uvcheck.engine.section_tour import LEAVE, MOVE_BASE, SERVE, Plan, solve

from .controllers import Controller, moves_towards
from .world import WorldModel


class SectionTourPolicy(Controller):
    """The section tour's plan, executed (see the module).

    >>> from uvcheck.api import load
    >>> from uvcheck.execution.forward import forward_value
    >>> world = WorldModel.of(load("models/uv_tiny.uvm"), 24)
    >>> policy = SectionTourPolicy.solved(world)
    >>> round(policy.plan.value, 9) == round(forward_value(policy).reward, 9)
    True
    """

    def __init__(self, world: WorldModel, tour: SectionTour, plan: Plan, cut: str):
        self.world, self.sections, self.plan, self.cut = world, tour, plan, cut
        self.start_leg = -1 if plan.start_leg is None else plan.start_leg  # -1: stop
        mission = world.mission
        n_nodes = len(mission.nodes)
        self.n_memory = 1 + len(tour.routes)
        sizes = [len(nodes) for nodes in tour.members]
        count = f"{len(sizes)} section" + ("s" if len(sizes) != 1 else "")
        self.description = (f"section tour by {cut} ({count} of at most "
                            f"{max(sizes, default=0)} locations, in the tour's order)")
        self.section_of = np.full(n_nodes, -1, np.int64)
        self.member_of = np.full(n_nodes, -1, np.int64)
        for g, nodes in enumerate(tour.members):
            self.section_of[list(nodes)] = g
            self.member_of[list(nodes)] = np.arange(len(nodes))
        task_section = np.full(len(mission.tasks), len(sizes), np.int64)
        for g, section in enumerate(tour.problem.sections):
            task_section[section.tasks] = g
        self.task_section = task_section
        problem = tour.problem
        targets = [(leg.target, tour.members[leg.target][leg.target_member])
                   for leg in problem.legs]
        for g, section in enumerate(problem.sections):
            targets += [(g, tour.members[g][mv.target]) for mv in section.moves
                        if mv.label >= 0]
        self.route_section = np.array([g for g, _ in targets] + [0], np.int64)
        self.route_target = np.array([v for _, v in targets] + [-1], np.int64)
        self.next_edge = np.full((max(len(tour.routes), 1), n_nodes), -1, np.int64)
        for index, path in enumerate(tour.routes):
            for edge in path:
                self.next_edge[index, mission.edges[edge].source] = edge
        self.first_edge = np.array([path[0] for path in tour.routes] + [0], np.int64)
        self.edge_target = np.array([e.target for e in mission.edges], np.int64)
        self._towards_members()

    def _towards_members(self) -> None:
        """Per node: the nearest member's section and the world action of the first move
        towards it (-1: a member already, or none is reachable)."""
        members = np.flatnonzero(self.section_of >= 0)
        self.next_move, nearest = moves_towards(self.world, members)
        self.nearest_section = self.section_of[nearest] if len(members) else \
            np.zeros(len(self.section_of), np.int64)

    @classmethod
    def solved(cls, world: WorldModel, cut: str = "stops") -> SectionTourPolicy:
        """The optimal section tour of `world`'s mission at its horizon, its sections cut
        by `cut` (`compiler.sections.CUTS`)."""
        tour = section_tour(world.mission, world.horizon_steps, cut)
        return cls(world, tour, solve(tour.problem, world.horizon_steps), cut)

    def forgotten_levels(self, state: dict, memory) -> np.ndarray | None:
        memory = np.asarray(memory, np.int64)
        here = self.section_of[state["node"]]
        on_leg = memory > 0
        current = np.where(on_leg, self.route_section[np.maximum(memory - 1, 0)],
                           np.where(here >= 0, here, self.nearest_section[state["node"]]))
        return self.task_section[None, :] < current[:, None]

    def prepare(self, state, memory, local=None):
        memory = np.asarray(memory, np.int64)
        node, n = state["node"], len(memory)
        on_leg = memory > 0
        leg = np.maximum(memory - 1, 0)
        leg_edge = self.next_edge[np.minimum(leg, len(self.next_edge) - 1), node]
        section, member = self.section_of[node], self.member_of[node]
        idle_member = ~on_leg & (section >= 0)
        elsewhere = ~on_leg & (section < 0)
        starting = elsewhere & (node == self.world.mission.start)
        groups = [(g, np.flatnonzero(idle_member & (section == g)))
                  for g in range(len(self.plan.decisions))]
        groups = [(g, rows) for g, rows in groups if len(rows)]
        combos = {g: self._combination(g, state["levels"][rows]) for g, rows in groups}

        def at(tau):
            tau = np.broadcast_to(np.asarray(tau, np.int64), (n,))
            action = np.zeros(n, np.int64)
            edge = np.where(on_leg, leg_edge, -1)
            nxt = np.where(on_leg & (edge >= 0)
                           & (self.edge_target[np.maximum(edge, 0)] != self.route_target[leg]),
                           memory, 0)
            fallback = on_leg & (edge < 0)
            at_start = starting & (tau == 0)
            if at_start.any() and self.start_leg >= 0:
                edge, nxt = self._start_route(edge, nxt, at_start, self.start_leg)
            walking = elsewhere & ~at_start
            edge = np.where(walking, -1, edge)
            action[walking] = np.maximum(self.next_move[node[walking]], 0)  # 0: stop
            for g, rows in groups:
                code = self.plan.decisions[g][tau[rows], member[rows], combos[g],
                                              state["difficulty"][rows]]
                serve = rows[code == SERVE]
                level = state["level"][serve]
                action[serve] = self._serve_id(state["task"][serve], level, level + 1)
                moves = self.sections.problem.sections[g].moves
                labels = np.array([mv.label for mv in moves] + [0], np.int64)
                label = labels[np.maximum(code.astype(np.int64) - MOVE_BASE, 0)]
                by_edge = code >= MOVE_BASE
                by_edge[by_edge] = label[by_edge] < 0  # label −1 − e: along edge e
                edge[rows[by_edge]] = -1 - label[by_edge]
                routes = np.where(code == LEAVE, self.plan.leaving[g][member[rows], tau[rows]],
                                  np.where((code >= MOVE_BASE) & ~by_edge, label, -1))
                for route in np.unique(routes[routes >= 0]):
                    chosen = np.zeros(n, bool)
                    chosen[rows[routes == route]] = True
                    edge, nxt = self._start_route(edge, nxt, chosen, int(route))
            moving = edge >= 0
            action[moving] = self.world.actions.edge_id[edge[moving]]
            action, nxt, fallback = self._checked(state, action, nxt, fallback)
            if local is not None:
                action = local(np.arange(n), action)
            return action, nxt, fallback

        return at

    def _combination(self, g: int, levels: np.ndarray) -> np.ndarray:
        """Section g's level-combination index of world levels (states × K), each level
        read as at most the section's cap."""
        section = self.sections.problem.sections[g]
        return Plan.combination(section, np.minimum(levels[:, section.tasks], section.cap))

    def _start_route(self, edge, nxt, rows, route: int):
        """Start route `route` (a leg or a move's path) in `rows`: its first edge; memory
        1 + route unless the route is that one edge."""
        first = self.first_edge[route]
        edge = np.where(rows, first, edge)
        one_edge = self.edge_target[first] == self.route_target[route]
        return edge, np.where(rows, 0 if one_edge else 1 + route, nxt)
