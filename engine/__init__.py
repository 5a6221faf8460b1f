"""The engine: generic time-layered MDPs and their exact solution, with no knowledge of
missions, maps or the language (it can be used and tested on hand-built matrices).

The public face, loaded on first use (`from uvcheck.engine import solve`):

- `TimedMDP`, `assemble`: the time-layered MDP (`timed.py`);
- `Query`, `Target`: what to compute (`query.py`);
- `solve`, `evaluate`, `TimedSolution`: the exact backward sweep (`sweep.py`);
- `model_size`, `ModelSize`: the flat explicit MDP's sizes (`reachability.py`);
- `flatten`, `FlatMDP`: the flat explicit MDP itself (`explicit.py`);
- `solve_exact`: the same sweep in rational arithmetic (`exact.py`);
- `value_iteration`, `ExplicitMDP`: value iteration for cyclic MDPs (`iterative.py`);
- `PolicyTable`: a policy over (τ, configuration) (`policy.py`).
"""
from __future__ import annotations

import importlib

_PUBLIC = {
    "TimedMDP": "timed", "assemble": "timed",
    "Query": "query", "Target": "query",
    "solve": "sweep", "evaluate": "sweep", "TimedSolution": "sweep",
    "model_size": "reachability", "ModelSize": "reachability",
    "flatten": "explicit", "FlatMDP": "explicit",
    "solve_exact": "exact",
    "value_iteration": "iterative", "ExplicitMDP": "iterative",
    "PolicyTable": "policy",
}
__all__ = sorted(_PUBLIC)


def __getattr__(name: str):
    """Load a public name's module on first use (keeps `import uvcheck.engine` cheap)."""
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
