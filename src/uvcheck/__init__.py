"""uvcheck: probabilistic model checking of time-bounded robot missions.

The package maps the project's top-level folders: `uvcheck.grammar` (the Lark grammar),
`uvcheck.compiler` (text → AST → checked mission → time-layered MDP), `uvcheck.engine`
(solvers, queries), plus the API (`uvcheck.api`), the command line (`uvcheck.cli`, also
`python -m uvcheck`) and the one error tree (`uvcheck.errors`).
"""
__version__ = "0.1.0"
