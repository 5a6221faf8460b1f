"""Shared helpers: write small models into a temporary folder; find the shipped models."""
from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO / "models"


@pytest.fixture
def write_model(tmp_path):
    """write_model(text, name="m.uvm") -> path of a model file in a temporary folder."""
    def write(text: str, name: str = "m.uvm") -> Path:
        path = tmp_path / name
        path.write_text(textwrap.dedent(text))
        return path
    return write


@pytest.fixture
def models() -> Path:
    """The folder of shipped models."""
    return MODELS
