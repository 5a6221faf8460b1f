"""The node names (and coordinates, where given) of a `.uvm` map file."""

from __future__ import annotations

import re
from pathlib import Path

_COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_NODE = re.compile(rf"\bnode\s+([A-Za-z_]\w*)(?:\s+at\s*\(\s*({_NUMBER})\s*,\s*({_NUMBER})\s*\))?")


def map_nodes(path: str | Path) -> dict[str, tuple[float, float] | None]:
    """Node name -> (x, y) or None, from the project's parser when it can read the file.

    A map that includes a library not yet generated cannot be parsed; then, and when the
    parser is unavailable, a plain text scan of ``node NAME [at (X, Y)]`` stands in, which
    is all this check needs.

    >>> map_nodes("models/maps/uv_tiny.uvm")  # doctest: +SKIP
    {'base': (0.0, 0.0), 'shelf1': (3.0, 1.0), ...}
    """
    path = Path(path)
    try:
        return _parsed_nodes(path)
    except Exception:  # noqa: BLE001 - any parser trouble: fall back to the text scan
        return _scanned_nodes(path)


def _scanned_nodes(path: Path) -> dict[str, tuple[float, float] | None]:
    text = _COMMENTS.sub(" ", path.read_text(encoding="utf-8"))
    return {m[1]: (float(m[2]), float(m[3])) if m[2] else None for m in _NODE.finditer(text)}


def _parsed_nodes(path: Path) -> dict[str, tuple[float, float] | None]:
    from uvcheck.compiler import ast
    from uvcheck.compiler.parser import parse_file

    program = parse_file(path)
    constants: dict[str, float] = {}
    nodes: dict[str, tuple[float, float] | None] = {}
    for decl in program.declarations:
        if isinstance(decl, ast.ConstDecl):
            constants[decl.name] = _evaluate(decl.value, constants)
        elif isinstance(decl, ast.MapDecl):
            for item in decl.items:
                if isinstance(item, ast.NodeDecl):
                    nodes[item.name] = (tuple(_evaluate(e, constants) for e in item.at)
                                        if item.at else None)
    return nodes


def _evaluate(expr, constants: dict[str, float]) -> float:
    """A constant expression of the language (numbers, earlier constants, + - * /)."""
    from uvcheck.compiler import ast

    if isinstance(expr, ast.Number):
        return float(expr.value)
    if isinstance(expr, ast.ConstRef):
        return constants[expr.name]
    if isinstance(expr, ast.Neg):
        return -_evaluate(expr.operand, constants)
    left, right = _evaluate(expr.left, constants), _evaluate(expr.right, constants)
    return {"+": left + right, "-": left - right, "*": left * right, "/": left / right}[expr.op]
