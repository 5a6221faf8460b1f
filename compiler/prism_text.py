"""Small pieces of PRISM-language text shared by the free-navigation and the tour exports."""
from __future__ import annotations

import re

from . import model as m

CMP = {"=": "=", "!=": "!=", "<": "<", "<=": "<=", ">": ">", ">=": ">="}


def number(x: float) -> str:
    """A float exactly as Python reads it back (17 significant digits where needed)."""
    return repr(float(x))


def property_name(name: str) -> str:
    """A name PRISM accepts inside quotes (ad hoc properties are named by their text)."""
    return re.sub(r"[^A-Za-z0-9_]+", "_", name).strip("_") or "property"


def property_line(prop: m.Property, formula) -> str:
    """`"name": R{"reward"}max=? [ F expr ]`, with `formula` turning a Formula into text."""
    reward = f'{{"{prop.reward}"}}' if prop.kind == "R" else ""
    return (f'"{property_name(prop.name)}": {prop.kind}{reward}{prop.direction}=? '
            f'[ F {formula(prop.target)} ]')
