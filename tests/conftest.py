"""Shared helpers: write small models into a temporary folder; find the shipped models."""
from __future__ import annotations

import signal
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


@pytest.fixture
def storm_solve(tmp_path):
    """storm_solve(model_text, props_text, names) -> (values by name, (states, choices,
    transitions)): Storm builds and checks an exported PRISM model."""
    stormpy = pytest.importorskip("stormpy")

    def solve(model_text: str, props_text: str, names) -> tuple[dict, tuple[int, int, int]]:
        path = tmp_path / "exported.prism"
        path.write_text(model_text)
        program = stormpy.parse_prism_program(str(path))
        parsed = stormpy.parse_properties(";".join(props_text.strip().splitlines()), program)
        model = stormpy.build_model(program, parsed)
        values = {}
        for formula, name in zip(parsed, names):
            outcome = stormpy.model_checking(model, formula, only_initial_states=True)
            values[name] = outcome.get_value(model.initial_states[0])
        return values, (model.nr_states, model.nr_choices, model.nr_transitions)
    return solve


# ---- signals: the tests that interrupt a run set Ctrl-C's handling themselves ----------------
@pytest.fixture
def default_sigint():
    """Ctrl-C raises KeyboardInterrupt in this test, and the processes it starts begin with
    SIGINT at its default, whatever pytest was started with: a suite started in the
    background (CI harnesses, `nohup`, `cmd &` in a script) runs with SIGINT ignored, and
    child processes inherit an ignored signal (a handled one is reset to the default)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)
