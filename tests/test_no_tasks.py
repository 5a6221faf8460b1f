"""A mission without tasks: a map alone, or with services but no task, is solved (value 0,
home always reachable) in every layout and variant, and simulated; it is not an internal
error."""
from __future__ import annotations

import pytest
from click.testing import CliRunner

from uvcheck.api import check
from uvcheck.cli import main

MAP_ONLY = """model "m" { time_step = 5 s; horizon = 30 s; }
map { node base; node shelf; start base; edge base -- shelf : 10 s; }
"""
SERVICES_NO_TASK = """model "m" { time_step = 5 s; horizon = 30 s; }
difficulty d { easy, hard }
service uv { level L1 reward 10; duration 0 -> 1 { easy: {10 s: 1}; hard: {20 s: 1}; } }
map { node base; node shelf; start base; edge base -- shelf : 10 s; }
"""


@pytest.mark.parametrize("text", [MAP_ONLY, SERVICES_NO_TASK], ids=["map only", "no task"])
# every layout of each variant (a fixed tour has only the dense one)
@pytest.mark.parametrize("variant, layout", [
    (variant, layout) for variant in ("I-AD-FN", "I-ST-FN", "S-ND-FN")
    for layout in ("auto", "reachable", "dense")] + [("S-ST-TSP", "auto"), ("S-ST-TSP", "dense")])
def test_a_mission_without_tasks_is_worth_nothing(write_model, text, layout, variant):
    result = check(write_model(text), horizon="1min", variant=variant, layout=layout,
                   properties=('R{"reward"}max=? [ F "end" ]', 'Pmax=? [ F "home" ]'),
                   exact=True)
    assert list(result.values.values()) == [0, 1]
    assert list(result.exact_values.values()) == [0, 1]


@pytest.mark.parametrize("text", [MAP_ONLY, SERVICES_NO_TASK], ids=["map only", "no task"])
def test_a_mission_without_tasks_simulates(write_model, text):
    result = CliRunner().invoke(main, ["simulate", str(write_model(text)), "--horizon", "1min",
                                       "--runs", "5"], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    assert "reward      0.00 ± 0.00" in result.output
