"""A fixed-tour (TSP) space in the PRISM language.

The same state space as `fixed_tour.py`: variables `i` (position in the tour), `l` (level of
the current stop), `d` (its observed difficulty), `t` (elapsed steps) and `done` for the end
state. Every update that would pass the horizon goes to the single end state (all other
variables reset to 0), as in the free-navigation export, so the state, choice and transition
counts equal ours. Chance nodes are not states: a drawn difficulty is written as branches of
the update (probability × P(d)); only a start stop with a task draws its difficulty in an
extra initial state (`d` = the number of difficulties) with one `observe` command, as in the
free-navigation export. A service's reward is r · P(the step ends within the horizon). Serve
commands are labelled `serve_<node>_<level reached>` as in the free-navigation export; single
service needs no served flag, since a stop is visited once and `l` > 0 already means served.

Labels over levels cannot be written: the state keeps only the current stop's level. Such
labels are left out of the model file, and the properties over them out of the properties
file; a comment in the model file names each. The rest is exported as usual.
"""
from __future__ import annotations

from .. import model as m
from ..labels import formulas_of
from ..prism_text import CMP, ExportBase, property_name
from ..prism_text import number as _num
from .base import level_rewards, service_steps


class _OverLevels(ValueError):
    """A formula over locations' levels, which a TSP state does not keep."""


class FixedTourExport(ExportBase):
    def __init__(self, space, horizon_steps: int):
        super().__init__(space, horizon_steps)
        self.start_draws = self.observed and self.space.tasks[0] is not None
        self.left_out: list[m.AnyProperty] = []  # properties over levels (`document`)

    def document(self, properties) -> tuple[str, str]:
        """(model text, properties text); the properties over levels are not written, the
        model file's header names them (PRISM's and Storm's property parsers take no
        comments)."""
        self.left_out = [p for p in properties
                         if any(self._over_levels(f) for f in formulas_of(p))]
        return super().document([p for p in properties if p not in self.left_out])

    def _over_levels(self, formula: m.Formula) -> bool:
        try:
            self.formula(formula)
        except _OverLevels:
            return True
        return False

    def _name(self, i: int) -> str:
        return self.mission.nodes[self.space.node(i)].name

    def _draws(self, i: int) -> bool:
        return self.observed and self.space.tasks[i] is not None

    # ---- updates
    def _update(self, delay: int, i: int, level: int, difficulty: int) -> str:
        over = f"t+{delay}>H"
        return "&".join([f"(done'={over})", f"(i'=({over} ? 0 : {i}))",
                         f"(l'=({over} ? 0 : {level}))", f"(d'=({over} ? 0 : {difficulty}))",
                         f"(t'=({over} ? 0 : t+{delay}))"])

    def _arrival_branches(self, prob: str, delay: int, i: int, level: int) -> list[str]:
        """Arrive at stop i with `level` and draw the difficulty (if one is observed)."""
        q = self.mission.tasks[self.space.tasks[i]].difficulty if self._draws(i) else None
        return self._draw_branches(prob, q, lambda d: self._update(delay, i, level, d))

    # ---- commands
    def commands(self) -> list[str]:
        reset = "(done'=true)&(i'=0)&(l'=0)&(d'=0)&(t'=0)"
        lines = [f"  [stop] {self._guard()} -> {reset};", "  [] done -> true;"]
        if self.start_draws:
            q = self.mission.tasks[self.space.tasks[0]].difficulty
            branches = " + ".join(f"{_num(p)} : (d'={d})" for d, p in enumerate(q) if p > 0)
            lines.append(f"  [observe] !done & d={self.n_difficulties} -> {branches};")
        for i in range(self.space.n_stops):
            lines += self._serve_commands(i)
            lines.append(self._next_command(i, reset))
        return lines

    def _service_cases(self, i: int):
        """(task, low, high, difficulty, steps, probs) of every serve command at stop i."""
        k = self.space.tasks[i]
        if k is None:
            return
        task = self.mission.tasks[k]
        for low, high in self.space.serve_pairs(i):
            for d in range(int(self.space.difficulties[i])):
                steps, probs = service_steps(self.mission, task, low, high,
                                             d if self.observed else None)
                yield task, low, high, d, steps, probs

    def _serve_commands(self, i: int) -> list[str]:
        lines = []
        for _, low, high, d, steps, probs in self._service_cases(i):
            branches = []
            for delay, p in zip(steps, probs):
                if self.variant.redraws:
                    branches += self._arrival_branches(_num(p), int(delay), i, high)
                else:
                    branches.append(f"{_num(p)} : {self._update(int(delay), i, high, d)}")
            guard = self._guard(f"i={i}", f"l={low}", f"d={d}")
            lines.append(f"  [serve_{self._name(i)}_{high}] {guard} -> "
                         + " + ".join(branches) + ";")
        return lines

    def _next_command(self, i: int, reset: str) -> str:
        if i + 1 == self.space.n_stops:
            return f"  [next_{self._name(i)}_end] {self._guard(f'i={i}')} -> {reset};"
        leg = self.space.tour.legs[i]
        branches = []
        for delay, p in zip(leg.steps, leg.probs):
            branches += self._arrival_branches(_num(p), int(delay), i + 1, 0)
        return (f"  [next_{self._name(i)}_{self._name(i + 1)}] {self._guard(f'i={i}')} -> "
                + " + ".join(branches) + ";")

    def reward_items(self, structure: str) -> list[str]:
        items = []
        for i in range(self.space.n_stops):
            for task, low, high, d, steps, probs in self._service_cases(i):
                reward = level_rewards(self.mission, task.service, low, high)[structure]
                if reward == 0:
                    continue
                in_time = " + ".join(f"(t+{int(s)}<=H ? {_num(p)} : 0)"
                                     for s, p in zip(steps, probs))
                guard = self._guard(f"i={i}", f"l={low}", f"d={d}")
                items.append(f"  [serve_{self._name(i)}_{high}] {guard} : {_num(reward)} * "
                             f"({in_time});")
        return items

    def variables(self) -> list[str]:
        d_max = self.n_difficulties if self.start_draws else self.n_difficulties - 1
        d_init = self.n_difficulties if self.start_draws else 0
        order = ", ".join(f"{i}={self._name(i)}" for i in range(self.space.n_stops))
        return ["  done : bool init false;",
                f"  i : [0..{self.space.n_stops - 1}] init 0;  // tour position: {order}",
                f"  l : [0..{int(self.space.level_counts.max()) - 1}] init 0;"
                "  // level of the current stop",
                f"  d : [0..{d_max}] init {d_init};",
                "  t : [0..H] init 0;"]

    # ---- formulas
    def _stops_where(self, keep) -> str:
        hits = [f"i={i}" for i in range(self.space.n_stops) if keep(i)]
        return " | ".join(hits)

    def atom(self, f: m.Formula) -> str:
        if isinstance(f, m.AtNode):
            stops = self._stops_where(lambda i: self.space.node(i) == f.node)
            return f"(!done & ({stops}))" if stops else "false"
        if isinstance(f, m.LevelAtom):
            if f.locations:
                raise _OverLevels(f)
            return "(!done)" if f.quantifier == "all" else "false"
        if isinstance(f, m.DifficultyAtom):
            stops = self._stops_where(self._draws)
            if not stops:
                return "false"
            drawn = f" & d<{self.n_difficulties}" if self.start_draws else ""
            return f"(!done & ({stops}){drawn} & d{CMP[f.op]}{f.difficulty})"
        raise ValueError(f"not an atom: {f!r}")

    def header_comments(self) -> list[str]:
        stops = " -> ".join(self._name(i) for i in range(self.space.n_stops))
        return [f"// tour: {stops}"] + [
            f'// property "{property_name(p.name)}" is not exported: it is over the levels of '
            "all locations, which a TSP state does not keep" for p in self.left_out]

    def label_line(self, name: str, formula: m.Formula) -> str:
        try:
            return super().label_line(name, formula)
        except _OverLevels:
            return f'// label "{name}" is over levels, which a TSP state does not keep'
