"""Which nodes and edges a robot type may use: tmap2 ``restrictions_planning`` and legacy
``restrictions``.

A restriction is a boolean expression over atoms (``robot_short | robot_tall``, ``True``,
``~robot_tall``, ``robot_short & robot_tall``), as the ``topological_navigation``
restrictions manager reads it; at planning time only the robot atoms ``robot_<type>`` have
a value (true for the robot's own type). Other atoms (``obstacleFree_1``) are runtime
conditions and count as satisfied. A legacy entry may instead carry ``restrictions:
{robot_type: [short, tall]}`` (the types allowed).
"""
from __future__ import annotations

import ast
import re

from uvcheck.errors import MapError

_ATOM = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_ROBOT = re.compile(r"robot_(\w+)")


def robot_types(restriction) -> set[str]:
    """The robot types a restriction names.

    >>> sorted(robot_types("robot_short | robot_tall")), robot_types("True")
    (['short', 'tall'], set())
    >>> robot_types({"robot_type": ["tall"]})
    {'tall'}
    """
    if isinstance(restriction, dict):
        return set(_allowed(restriction))
    return set(_ROBOT.findall(str(restriction or "")))


def allows(restriction, robot: str | None) -> bool:
    """Whether a robot of type ``robot`` (``short`` or ``robot_short``) may use the node or
    edge; no restriction, or no robot type given, allows everything.

    >>> allows("robot_short | robot_tall", "short"), allows("robot_tall", "robot_short")
    (True, False)
    >>> allows("~robot_tall & obstacleFree_1", "short"), allows({"robot_type": "tall"}, "tall")
    (True, True)
    """
    if robot is None or restriction is None or restriction == "":
        return True
    robot = robot.removeprefix("robot_")
    if isinstance(restriction, dict):
        allowed = _allowed(restriction)
        return not allowed or robot in allowed
    return _evaluate(str(restriction), robot)


def _allowed(restriction: dict) -> list[str]:
    """The robot types a legacy ``restrictions`` mapping allows; empty (``robot_type: ''``,
    as the early tmap2 files write it) allows every type.

    >>> _allowed({"robot_type": ""}), _allowed({"robot_type": "short, robot_tall"})
    ([], ['short', 'tall'])
    """
    value = restriction.get("robot_type")
    items = value if isinstance(value, list) else [value]
    words = [w for v in items if v is not None for w in re.split(r"[\s,|]+", str(v)) if w]
    return [w.removeprefix("robot_") for w in words]


def _evaluate(text: str, robot: str) -> bool:
    """``text`` with each atom replaced by its truth value, read as Python's ``or/and/not``."""
    def value(atom: re.Match) -> str:
        word = atom.group(0)
        if word.lower() in ("true", "false"):
            return word.capitalize()
        hit = _ROBOT.fullmatch(word)
        return str(hit is None or hit.group(1) == robot)  # runtime atoms: satisfied

    python = _ATOM.sub(value, text).replace("|", " or ").replace("&", " and ")
    python = python.replace("~", " not ").replace("!", " not ")
    try:
        tree = ast.parse(python.strip(), mode="eval")
    except SyntaxError:
        raise MapError(f"restriction {text!r} is not a boolean expression such as "
                       "'robot_short | robot_tall'") from None
    return _truth(tree.body, text)


def _truth(node, text: str) -> bool:
    if isinstance(node, ast.Constant) and isinstance(node.value, bool):
        return node.value
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
        return not _truth(node.operand, text)
    if isinstance(node, ast.BoolOp):
        values = [_truth(v, text) for v in node.values]
        return any(values) if isinstance(node.op, ast.Or) else all(values)
    raise MapError(f"restriction {text!r} is not a boolean expression such as "
                   "'robot_short | robot_tall'")
