"""The examples in the docstrings of the domain tools (maps, cleaning, uv, the .uvm writer)
and of the tour planner and H(alpha) run and give what they say."""
from __future__ import annotations

import doctest
import importlib
import pkgutil
from pathlib import Path

import pytest

import uvcheck.cleaning
import uvcheck.maps
import uvcheck.uv

REPO = Path(__file__).resolve().parent.parent
MODULES = sorted(
    f"{pkg.__name__}.{info.name}"
    for pkg in (uvcheck.maps, uvcheck.cleaning, uvcheck.uv)
    for info in pkgutil.iter_modules(pkg.__path__)) + [
    "uvcheck.maps", "uvcheck.cleaning", "uvcheck.uv", "uvcheck.uvm_writer",
    "uvcheck.compiler.tour", "uvcheck.alpha"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name, monkeypatch):
    monkeypatch.chdir(REPO)  # examples name shipped files relative to the repository root
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0
