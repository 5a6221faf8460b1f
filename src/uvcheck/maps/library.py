"""The domain library a written model needs, reachable from the model's own folder.

A model that says ``include "uv_distributions.uvm";`` solves only where that file lies
beside it (includes are relative to the including file). So a writer either references a
library it can see from the output's folder, or, when there is none, writes the library's
declarations whole into the model: the model then solves wherever it is written or moved.
"""
from __future__ import annotations

import os
from pathlib import Path

from uvcheck.errors import UsageError
from uvcheck.shipped import models_folder

UV_LIBRARY = "uv_distributions.uvm"
CLEANING_LIBRARY = "cleaning_library.uvm"


def library_include(out: str | Path, name: str, include: str | None = None) -> str | None:
    """The include path, relative to ``out``'s folder, of the library the model needs, or
    None when the model must carry the library whole.

    ``include`` (a user's ``--include``) is taken from the output's folder, else from the
    current one (then rewritten relative to the output's folder), else it is an error.
    Without it, ``name`` is looked for beside ``out`` and one folder up
    (``models/maps/x.uvm`` -> ``../uv_distributions.uvm``).

    >>> library_include("/nowhere/m.uvm", UV_LIBRARY) is None
    True
    """
    folder = Path(out).resolve().parent
    if include is not None:
        for candidate in (folder / include, Path(include)):
            if candidate.is_file():
                return _relative(candidate, folder) if candidate != folder / include else include
        raise UsageError(f"--include: no file {include!r} beside {Path(out).name} or in the "
                       "current folder")
    for candidate in (folder / name, folder.parent / name):
        if candidate.is_file():
            return _relative(candidate, folder)
    return None


def _relative(path: Path, folder: Path) -> str:
    return Path(os.path.relpath(path.resolve(), folder)).as_posix()


def shipped_library(name: str) -> str:
    """The text of a library shipped with uvcheck (``models/NAME``), for writing it whole."""
    return (models_folder() / name).read_text(encoding="utf-8")


def whole(name: str, text: str) -> str:
    """A library's declarations as a block of a model, under a line saying what they are.

    >>> print(whole("lib.uvm", "// made by hand\\ndifficulty d { a, b }\\n"))
    // The library lib.uvm, written whole: none lies beside this model.
    // made by hand
    difficulty d { a, b }
    """
    return f"// The library {name}, written whole: none lies beside this model.\n{text.strip()}"
