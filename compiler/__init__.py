"""The compiler: `.uvm` text → positioned AST → checked `Mission` → a planning model's state
space and its time-layered MDP. It knows the language and the planning models; it knows
nothing of the command line or the domain tools.

The public face, loaded on first use (`from uvcheck.compiler import build`):

- `parse_file`, `parse_text`, `parse_property`: text → AST (`parser.py`, the Lark grammar);
- `check_program`, `check_property`: AST → checked `Mission` / `Property` (`checker.py`);
- `Variant`, `WORLD`: the planning models' vocabulary (`variants.py`);
- `space_for`: a planning model's state space (`spaces/`);
- `CompiledModel`: mission + variant + horizon → compiled model (`build.build`; the
  function shares its module's name, so import it from `uvcheck.compiler.build`);
- `plan_tour`: the fixed tour a TSP variant compiles (`tour.py`).

Executing a policy (`uvcheck.execution`), H(α) (`uvcheck.alpha`) and policy files are the
runtime's, above the compiler.
"""
from __future__ import annotations

import importlib

_PUBLIC = {
    "parse_file": "parser", "parse_text": "parser", "parse_property": "parser",
    "check_program": "checker", "check_property": "checker",
    "Variant": "variants", "WORLD": "variants",
    "space_for": "spaces",
    "CompiledModel": "build",
    "plan_tour": "tour",
}
__all__ = sorted(_PUBLIC)


def __getattr__(name: str):
    """Load a public name's module on first use (keeps `import uvcheck.compiler` cheap)."""
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
