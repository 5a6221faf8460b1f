"""The examples in the maps and cleaning docstrings run and give what they say."""
from __future__ import annotations

import doctest
import importlib
import pkgutil
from pathlib import Path

import pytest

import uvcheck.cleaning
import uvcheck.maps

REPO = Path(__file__).resolve().parent.parent
MODULES = sorted(
    f"{pkg.__name__}.{info.name}"
    for pkg in (uvcheck.maps, uvcheck.cleaning)
    for info in pkgutil.iter_modules(pkg.__path__)) + ["uvcheck.maps", "uvcheck.cleaning"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name, monkeypatch):
    monkeypatch.chdir(REPO)  # examples name shipped files relative to the repository root
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0
