"""Small pieces of PRISM-language text shared by the free-navigation and the tour exports."""
from __future__ import annotations

import re

from uvcheck.engine.query import Comparison, QueryKind

from . import model as m

CMP = {op: op.value for op in Comparison}  # PRISM writes each comparison as the language does


def number(x: float) -> str:
    """A float exactly as Python reads it back (17 significant digits where needed)."""
    return repr(float(x))


def property_name(name: str) -> str:
    """A name PRISM accepts inside quotes (ad hoc properties are named by their text)."""
    return re.sub(r"[^A-Za-z0-9_]+", "_", name).strip("_") or "property"


def property_line(prop: m.Property, formula) -> str:
    """`"name": R{"reward"}max=? [ F expr ]`, with `formula` turning a Formula into text."""
    reward = f'{{"{prop.reward}"}}' if prop.kind is QueryKind.REWARD else ""
    return (f'"{property_name(prop.name)}": {prop.kind}{reward}{prop.direction}=? '
            f'[ F {formula(prop.target)} ]')


class ExportBase:
    """What every state space's export shares: the document's frame (header, module,
    labels, rewards, properties), difficulty bookkeeping and guards. A space's export adds
    its `variables`, `commands`, `reward_items` and `atom`.

    Subclasses set `start_draws` (the start stop draws its difficulty in an extra initial
    state, encoded as d = the number of difficulties).
    """

    start_draws = False

    def __init__(self, space, horizon_steps: int):
        self.space = space
        self.horizon_steps = horizon_steps
        self.mission = space.mission
        self.variant = space.variant
        self.observed = self.variant.observes_difficulty
        self.n_difficulties = len(self.mission.difficulty_names) if self.observed else 1

    def document(self, properties) -> tuple[str, str]:
        """(model text, properties text) in the PRISM language."""
        mission = self.mission
        lines = [f"// {mission.name}: {self.variant}, horizon {self.horizon_steps} steps of "
                 f"{mission.time_step:g} s, exported by uvcheck", *self.header_comments(),
                 "mdp", "", f"const int H = {self.horizon_steps};", "", "module mission"]
        lines += self.variables() + [""] + self.commands() + ["endmodule", ""]
        lines.append('label "end" = done;')
        lines += [self.label_line(name, formula) for name, formula in mission.labels.items()]
        for structure in mission.reward_structures:
            items = self.reward_items(structure) or ["  true : 0;"]
            lines += ["", f'rewards "{structure}"'] + items + ["endrewards"]
        props = "\n".join(property_line(p, self.formula) for p in properties) + "\n"
        return "\n".join(lines) + "\n", props

    def header_comments(self) -> list[str]:
        return []

    def label_line(self, name: str, formula: m.Formula) -> str:
        return f'label "{name}" = {self.formula(formula)};'

    def variables(self) -> list[str]:  # pragma: no cover - every export defines it
        raise NotImplementedError

    def commands(self) -> list[str]:  # pragma: no cover - every export defines it
        raise NotImplementedError

    def reward_items(self, structure: str) -> list[str]:  # pragma: no cover - likewise
        raise NotImplementedError

    def _guard(self, *conditions: str) -> str:
        base = ["!done"] + (["d<" + str(self.n_difficulties)] if self.start_draws else [])
        return " & ".join(base + list(conditions))

    @staticmethod
    def _draw_branches(prob: str, difficulty: tuple[float, ...] | None, update) -> list[str]:
        """Branches `prob*P(d) : update(d)` of an arrival that draws the difficulty
        (`difficulty` None: nothing is drawn, d = 0)."""
        if difficulty is None:
            return [f"{prob} : {update(0)}"]
        return [f"{prob}*{number(p)} : {update(d)}" for d, p in enumerate(difficulty) if p > 0]

    def formula(self, f: m.Formula) -> str:
        """A state formula as a PRISM expression; the state-specific atoms (node, levels,
        difficulty) come from the subclass's `atom`."""
        if isinstance(f, m.Const):
            return "true" if f.value else "false"
        if isinstance(f, m.End):
            return "done"
        if isinstance(f, m.TimeAtom):
            return f"(!done & t*{number(self.mission.time_step)}{CMP[f.op]}{number(f.seconds)})"
        if isinstance(f, m.Not):
            return f"!{self.formula(f.operand)}"
        if isinstance(f, (m.And, m.Or)):
            op = "&" if isinstance(f, m.And) else "|"
            return f"({self.formula(f.left)} {op} {self.formula(f.right)})"
        return self.atom(f)

    def atom(self, f: m.Formula) -> str:  # pragma: no cover - every export defines it
        raise NotImplementedError
