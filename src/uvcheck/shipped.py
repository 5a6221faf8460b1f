"""Where the shipped models are: ``models/`` of a source checkout, installed with the
package as ``uvcheck.models`` (package data), so commands that default to them run from
any folder.

>>> (models_folder() / "uv_tiny.uvm").is_file()
True
"""
from __future__ import annotations

import importlib.util
from pathlib import Path


def models_folder() -> Path:
    """The folder of the shipped models (``uv_tiny.uvm``, ``uv_distributions.uvm``, ...)."""
    spec = importlib.util.find_spec("uvcheck.models")
    assert spec is not None and spec.submodule_search_locations, "uvcheck.models is installed"
    return Path(next(iter(spec.submodule_search_locations)))


def shipped_model(name: str) -> Path:
    """``name`` (e.g. ``uv_tiny.uvm`` or ``maps/library_20.uvm``) in the current folder's
    ``models/`` when it is there (a source checkout's root), else the installed copy."""
    here = Path("models") / name
    return here if here.exists() else models_folder() / name
