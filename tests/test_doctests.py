"""The examples in the docstrings of the package run and give what they say.

Every module of `uvcheck` (found by walking the package and the folders mapped into it,
compiler/, engine/, grammar/ and models/, so a new module is included by itself) except
the maps and cleaning domains, whose examples tests/test_maps_doctests.py runs, and
`uvcheck.__main__`, which runs the command line when imported. A module that fails to
import fails its test: none is skipped.
"""
from __future__ import annotations

import doctest
import importlib
import pkgutil
from pathlib import Path

import pytest

import uvcheck
import uvcheck.compiler
import uvcheck.engine
import uvcheck.grammar
import uvcheck.models

REPO = Path(__file__).resolve().parent.parent
ELSEWHERE = ("uvcheck.maps", "uvcheck.cleaning")  # tests/test_maps_doctests.py
NOT_IMPORTED = {"uvcheck.__main__"}
# the folders mapped into the package, walked themselves: an editable install's walk of
# uvcheck does not find them; an installed one's does (hence a set)
MAPPED = (uvcheck.compiler, uvcheck.engine, uvcheck.grammar, uvcheck.models)
MODULES = sorted({package.__name__ for package in MAPPED} | {
    info.name for package in (uvcheck, *MAPPED)
    for info in pkgutil.walk_packages(package.__path__, package.__name__ + ".")
    if info.name not in NOT_IMPORTED
    and not any(info.name == pkg or info.name.startswith(pkg + ".") for pkg in ELSEWHERE)})


def test_the_walk_finds_the_modules_with_examples():
    assert {"uvcheck.errors", "uvcheck.api", "uvcheck.files", "uvcheck.compiler.parser",
            "uvcheck.compiler.variants", "uvcheck.vocabulary", "uvcheck.engine.exact",
            "uvcheck.engine.iterative"} <= set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name, monkeypatch):
    monkeypatch.chdir(REPO)  # examples name shipped files relative to the repository root
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0
