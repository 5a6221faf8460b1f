"""Topological maps for uvcheck: STRANDS import, generated floors, ``.uvm`` output, plots.

>>> from uvcheck.maps import generate_floor, map_block
>>> "map {" in map_block(generate_floor("office", 5, seed=2))
True
"""
from uvcheck.errors import MapError

from .connect import fully_connected
from .generate import generate_floor
from .map_text import Tasks, map_block, model_text
from .model import Node, TopoMap
from .strands import import_strands
from .tour import alpha1_horizon, quick_tour

__all__ = ["MapError", "ModelMap", "Node", "Tasks", "TopoMap", "alpha1_horizon",
           "fully_connected", "generate_floor", "import_strands", "map_block", "model_text",
           "plot_map", "quick_tour", "read_model_map"]


def __getattr__(name):
    # matplotlib (plots) and the parser (reading models) are imported only when asked for:
    # they would slow every CLI start
    if name == "plot_map":
        from .plot import plot_map
        return plot_map
    if name in ("ModelMap", "read_model_map"):
        from . import model_map
        return getattr(model_map, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
