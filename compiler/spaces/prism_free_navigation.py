"""A free-navigation space in the PRISM language, so that PRISM or Storm can check it.

The PRISM model encodes the same state space as our explicit MDP: variables for the node,
each location's level, the observed difficulty and the elapsed steps, plus `done` for the
end state. Every update that would pass the horizon goes to the single end state (all other
variables reset to 0), so state counts agree with ours. A service's reward is written as the
expected reward of the choice: r · P(the step ends within the horizon), like ours.
"""
from __future__ import annotations

from .. import model as m
from ..prism_text import CMP as _CMP
from ..prism_text import ExportBase
from ..prism_text import number as _num
from .base import level_rewards, service_steps, top_level


class FreeNavigationExport(ExportBase):
    def __init__(self, space, horizon_steps: int):
        super().__init__(space, horizon_steps)
        self.task_nodes = {t.node: k for k, t in enumerate(self.mission.tasks)}
        self.start_draws = self.observed and self.mission.start in self.task_nodes
        self.single = self.variant.single  # s: served on this visit

    # ---- updates
    def _update(self, delay: int, node: int, levels: dict[int, int] | None, difficulty,
                served: bool = False) -> str:
        """Assignments for an outcome of `delay` steps; past the horizon: the end state."""
        over = f"t+{delay}>H"
        parts = [f"(done'={over})", f"(n'=({over} ? 0 : {node}))"]
        for k in range(len(self.mission.tasks)):
            value = (levels or {}).get(k, f"l{k}")
            parts.append(f"(l{k}'=({over} ? 0 : {value}))")
        parts.append(f"(d'=({over} ? 0 : {difficulty}))")
        parts.append(f"(t'=({over} ? 0 : t+{delay}))")
        if self.single:
            parts.append(f"(s'=({over} ? false : {'true' if served else 'false'}))")
        return "&".join(parts)

    def _arrival_branches(self, prob: str, delay: int, node: int, levels=None) -> list[str]:
        drawn = node in self.task_nodes and self.observed
        q = self.mission.tasks[self.task_nodes[node]].difficulty if drawn else None
        return self._draw_branches(prob, q, lambda d: self._update(delay, node, levels, d))

    # ---- commands
    def commands(self) -> list[str]:
        lines = []
        reset = "&".join(["(done'=true)", "(n'=0)"] + [f"(l{k}'=0)" for k in
                                                      range(len(self.mission.tasks))]
                         + ["(d'=0)", "(t'=0)"] + (["(s'=false)"] if self.single else []))
        lines.append(f"  [stop] {self._guard()} -> {reset};")
        lines.append("  [] done -> true;")
        if self.start_draws:
            q = self.mission.tasks[self.task_nodes[self.mission.start]].difficulty
            branches = " + ".join(f"{_num(p)} : (d'={d})" for d, p in enumerate(q) if p > 0)
            lines.append(f"  [observe] !done & d={self.n_difficulties} -> {branches};")
        for edge, (steps, probs) in zip(self.mission.edges, self.mission.in_steps.edges):
            arrivals: list[str] = []
            for delay, p in zip(steps, probs):
                arrivals += self._arrival_branches(_num(p), int(delay), edge.target)
            src, dst = self.mission.nodes[edge.source].name, self.mission.nodes[edge.target].name
            lines.append(f"  [move_{src}_{dst}] {self._guard(f'n={edge.source}')} -> "
                         + " + ".join(arrivals) + ";")
        for k, task in enumerate(self.mission.tasks):
            lines += self._serve_commands(k, task)
        return lines

    def _service_cases(self, k: int, task: m.Task):
        """(low, high, difficulty, steps, probs) of every serve command at location k."""
        for low, high in self.variant.serve_pairs(top_level(self.mission, task)):
            for d in range(self.n_difficulties):
                steps, probs = service_steps(self.mission, task, low, high,
                                             d if self.observed else None)
                yield low, high, d, steps, probs

    def _serve_guard(self, k: int, task: m.Task, low: int, d: int) -> str:
        return self._guard(f"n={task.node}", f"l{k}={low}", f"d={d}", *(["!s"] if self.single
                                                                        else []))

    def _serve_commands(self, k: int, task: m.Task) -> list[str]:
        lines = []
        name = self.mission.nodes[task.node].name
        adaptive = self.variant.redraws
        for low, high, d, steps, probs in self._service_cases(k, task):
            branches = []
            for delay, p in zip(steps, probs):
                if adaptive:
                    branches += self._arrival_branches(_num(p), int(delay), task.node,
                                                       {k: high})
                else:
                    update = self._update(int(delay), task.node, {k: high}, d, self.single)
                    branches.append(f"{_num(p)} : {update}")
            lines.append(f"  [serve_{name}_{high}] {self._serve_guard(k, task, low, d)} -> "
                         + " + ".join(branches) + ";")
        return lines

    def reward_items(self, structure: str) -> list[str]:
        items = []
        for k, task in enumerate(self.mission.tasks):
            name = self.mission.nodes[task.node].name
            for low, high, d, steps, probs in self._service_cases(k, task):
                reward = level_rewards(self.mission, task.service, low, high)[structure]
                if reward == 0:
                    continue
                in_time = " + ".join(f"(t+{int(s)}<=H ? {_num(p)} : 0)"
                                     for s, p in zip(steps, probs))
                items.append(f"  [serve_{name}_{high}] {self._serve_guard(k, task, low, d)} : "
                             f"{_num(reward)} * ({in_time});")
        return items

    def variables(self) -> list[str]:
        mission = self.mission
        d_max = self.n_difficulties if self.start_draws else max(self.n_difficulties - 1, 0)
        d_init = self.n_difficulties if self.start_draws else 0
        lines = ["  done : bool init false;",
                 f"  n : [0..{len(mission.nodes) - 1}] init {mission.start};"]
        for k, task in enumerate(mission.tasks):
            lines.append(f"  l{k} : [0..{mission.services[task.service].max_level}] init 0;"
                         f"  // level of {mission.nodes[task.node].name}")
        lines.append(f"  d : [0..{d_max}] init {d_init};")
        lines.append("  t : [0..H] init 0;")
        if self.single:
            lines.append("  s : bool init false;  // served on this visit")
        return lines

    # ---- formulas
    def atom(self, f: m.Formula) -> str:
        if isinstance(f, m.AtNode):
            return f"(!done & n={f.node})"
        if isinstance(f, m.LevelAtom):
            joiner = " & " if f.quantifier == "all" else " | "
            atoms = [f"l{k}{_CMP[f.op]}{v}" for k, v in zip(f.locations, f.levels)]
            if not atoms:
                return "(!done)" if f.quantifier == "all" else "false"
            return f"(!done & ({joiner.join(atoms)}))"
        if isinstance(f, m.DifficultyAtom):
            if not self.observed:
                return "false"
            nodes = " | ".join(f"n={n}" for n in self.task_nodes)
            drawn = f" & d<{self.n_difficulties}" if self.start_draws else ""
            return f"(!done & ({nodes}){drawn} & d{_CMP[f.op]}{f.difficulty})"
        raise ValueError(f"not an atom: {f!r}")
