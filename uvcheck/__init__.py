"""uvcheck: probabilistic model checking of time-bounded robot missions.

The package maps the project's top-level folders: `uvcheck.grammar` (the Lark grammar),
`uvcheck.compiler` (text → AST → checked mission → time-layered MDP), `uvcheck.engine`
(solvers, queries), plus the API (`uvcheck.api`) and the command line (`uvcheck.cli`).
"""
__version__ = "0.1.0"
