"""Small pieces of PRISM-language text shared by the free-navigation and the tour exports."""
from __future__ import annotations

import hashlib
import re

from uvcheck.vocabulary import Comparison, PathOperator, QueryKind

from . import model as m
from .labels import property_uses_home, uses_home

CMP = {op: op.value for op in Comparison}  # PRISM writes each comparison as the language does


def number(x: float) -> str:
    """A float exactly as Python reads it back (17 significant digits where needed)."""
    return repr(float(x))


def property_name(name: str) -> str:
    """A name PRISM accepts inside quotes (ad hoc properties are named by their text)."""
    return re.sub(r"[^A-Za-z0-9_]+", "_", name).strip("_") or "property"


def identifier(name: str) -> str:
    """A label's or reward structure's name as PRISM reads it: an identifier. A name that is
    one stays as it is; another ("all treated", "énergie", "1st") becomes its letters,
    digits and underscores with 8 hex digits of its hash, so two names never meet.

    >>> identifier("all_treated"), identifier("all treated"), identifier("1st")
    ('all_treated', 'all_treated_de04f619', '_1st_efc920c5')
    """
    if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name):
        return name
    base = re.sub(r"[^A-Za-z0-9_]+", "_", name).strip("_")
    if not base or base[0].isdigit():
        base = "_" + base
    return f"{base}_{hashlib.sha1(name.encode('utf-8')).hexdigest()[:8]}"


def property_line(prop: m.AnyProperty, formula, horizon_steps: int,
                  undrawn: str | None = None) -> str:
    """`"name": R{"reward"}max=? [ F expr ]`, with `formula` turning a Formula into text.

    Each PRISM step of the export is one action, so a time bound is written through the
    step counter t (`F<=k phi` is `(!done & t<=k) U (phi & (done | t<=k))`: a state within
    the bound, or an end state the mission entered by a decision within it), and `C<=k`
    as the reward structure of the choices that finish by step k (`cumulative_structure`).
    `undrawn`: the export's state before the start's difficulty is drawn (None: it has
    none), which the mission model does not have: U, G and bounded F pass over it.
    """
    return (f'"{property_name(prop.name)}": '
            f'{objective_text(prop, formula, horizon_steps, undrawn)}')


def objective_text(prop: m.AnyProperty, formula, horizon_steps: int,
                   undrawn: str | None = None) -> str:
    """The property without its name: `Pmax=? [ ... ]`, `P>=0.9 [ ... ]`, `multi(..., ...)`."""
    if isinstance(prop, m.MultiProperty):
        return "multi(" + ", ".join(objective_text(o, formula, horizon_steps, undrawn)
                                    for o in prop.objectives) + ")"
    reward = ""
    if prop.kind is QueryKind.REWARD:
        structure = cumulative_structure(prop, horizon_steps) or prop.reward
        assert structure is not None, "a checked reward property names its structure"
        reward = f'{{"{identifier(structure)}"}}'
    if prop.threshold is not None:
        bound = f"{prop.threshold.op.value}{number(prop.threshold.value)}"
    else:
        bound = f"{prop.direction}=?"
    return f"{prop.kind}{reward}{bound} [ {path(prop, formula, undrawn)} ]"


def path(prop: m.Property, formula, undrawn: str | None = None) -> str:
    """The path formula of `prop` in PRISM's language (see `property_line`)."""
    operator = prop.operator
    if operator is PathOperator.CUMULATIVE:
        return "F done"
    target = formula(prop.target)
    # the undrawn state satisfies no target and every safe side
    reached = target if undrawn is None else f"({target} & !{undrawn})"
    if operator is PathOperator.EVENTUALLY and prop.bound is None:
        return f"F {reached}"
    if operator is PathOperator.GLOBALLY:
        failed = f"!{target}" if undrawn is None else f"(!{target} & !{undrawn})"
    bound = prop.bound
    if bound is None:
        if operator is PathOperator.UNTIL:
            safe = formula(prop.safe) if undrawn is None else \
                f"({formula(prop.safe)} | {undrawn})"
            return f"{safe} U {reached}"
        return f"G {target}" if undrawn is None else f"G ({target} | {undrawn})"
    k = bound.upper
    within = f"(done | t<={k})"
    if operator is PathOperator.UNTIL:
        safe = formula(prop.safe) if undrawn is None else f"({formula(prop.safe)} | {undrawn})"
        return f"({safe} & !done & t<={k}) U ({reached} & {within})"
    if operator is PathOperator.GLOBALLY:  # not (F<=k not phi)
        return f"!((!done & t<={k}) U ({failed} & {within}))"
    if bound.lower > 0:
        reached = (f"(({reached} & !done & t>={bound.lower} & t<={k}) | "
                   f"(done & {target}))")
    else:
        reached = f"({reached} & {within})"
    return f"(!done & t<={k}) U {reached}"


def cumulative_structure(prop: m.Property, horizon_steps: int) -> str | None:
    """The reward structure the export writes for `R{"r"}=? [ C<=k ]`: r of the choices that
    finish by step min(k, H) (None for other properties)."""
    if prop.operator is not PathOperator.CUMULATIVE or prop.bound is None:
        return None
    return f"{prop.reward}_by_{min(prop.bound.upper, horizon_steps)}"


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
        home = any(property_uses_home(p) for p in properties) or any(
            uses_home(f) for f in mission.labels.values())
        lines = [f"// {mission.name}: {self.variant}, horizon {self.horizon_steps} steps of "
                 f"{mission.time_step:g} s, exported by uvcheck", *self.header_comments(),
                 "mdp", "", f"const int H = {self.horizon_steps};", "", "module mission"]
        lines += self.variables() + (
            ["  home : bool init false;  // ended by stopping at the start node"] if home
            else [])
        commands = self.commands()
        lines += [""] + (self._home_stops(commands) if home else commands) + ["endmodule", ""]
        lines.append('label "end" = done;')
        if home:
            lines.append('label "home" = home;')
        lines += [self.label_line(name, formula) for name, formula in mission.labels.items()]
        for structure in mission.reward_structures:
            items = self.reward_items(structure) or ["  true : 0;"]
            lines += ["", f'rewards "{identifier(structure)}"'] + items + ["endrewards"]
        lines += self._cumulative_structures(properties)
        undrawn = f"(d={self.n_difficulties})" if self.start_draws else None
        props = "\n".join(property_line(p, self.formula, self.horizon_steps, undrawn)
                          for p in properties) + "\n"
        return "\n".join(lines) + "\n", props

    def _home_stops(self, commands: list[str]) -> list[str]:
        """The stop command split in two: at the start node it ends in the home end state
        (a second end state, present only when a property asks about "home")."""
        at_start = self.atom(m.AtNode(self.mission.start))
        result = []
        for line in commands:
            if line.startswith("  [stop] "):
                guard, update = line.removeprefix("  [stop] ").removesuffix(";").split(" -> ")
                result += [f"  [stop] {guard} & {at_start} -> {update}&(home'=true);",
                           f"  [stop] {guard} & !{at_start} -> {update};"]
            else:
                result.append(line)
        return result

    def _cumulative_structures(self, properties) -> list[str]:
        """A reward structure per `C<=k` property: the items of its structure with the
        horizon gate `t+δ<=H` of each outcome at step k instead."""
        lines, written = [], set()
        singles = [o for p in properties
                   for o in (p.objectives if isinstance(p, m.MultiProperty) else (p,))]
        for prop in singles:
            name = cumulative_structure(prop, self.horizon_steps)
            if name is None or name in written:
                continue
            written.add(name)
            assert prop.bound is not None and prop.reward is not None
            gate = f"<={min(prop.bound.upper, self.horizon_steps)} ?"
            items = [item.replace("<=H ?", gate) for item in self.reward_items(prop.reward)]
            lines += ["", f'rewards "{identifier(name)}"'] + (items or ["  true : 0;"]) + \
                ["endrewards"]
        return lines

    def header_comments(self) -> list[str]:
        return []

    def label_line(self, name: str, formula: m.Formula) -> str:
        return f'label "{identifier(name)}" = {self.formula(formula)};'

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
        if isinstance(f, m.Home):
            return "home"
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
