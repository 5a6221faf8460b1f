"""Topological maps for uvcheck: STRANDS import, generated floors, ``.uvm`` output, plots.

>>> from uvcheck.maps import generate_floor, map_block
>>> "map {" in map_block(generate_floor("office", 5, seed=2))
True
"""
from .connect import fully_connected
from .errors import MapError
from .generate import generate_floor
from .model import Node, TopoMap
from .strands import import_strands
from .uvm_scan import scan_uvm
from .uvm_writer import Tasks, map_block, model_text

__all__ = ["MapError", "Node", "Tasks", "TopoMap", "fully_connected", "generate_floor",
           "import_strands", "map_block", "model_text", "plot_map", "scan_uvm"]


def __getattr__(name):
    # matplotlib is imported only when a plot is asked for: it would slow every CLI start
    if name == "plot_map":
        from .plot import plot_map
        return plot_map
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
