"""Sweeps: a study's grid of cells (maps × planning models × bounds × seeds), each a Dask
task that runs the same API as `uvcheck check` / `uvcheck simulate`, with results stored as
each cell ends and resumed after a crash (docs/sweeps.md).

>>> from uvcheck.sweeps import SHIPPED
>>> sorted(SHIPPED)
['larger_maps', 'table1']
"""
from pathlib import Path

# specs shipped with the package, by the name `uvcheck sweep NAME` accepts
SHIPPED = {name: Path(__file__).resolve().parent / f"{name}.toml"
           for name in ("table1", "larger_maps")}
