"""Every file a check writes, read back, holds the values the check computed: the curve
table, the scheduler's values, the JSON answer (Hypothesis, derandomised). The policy files
and the generators' models are read back in tests/test_generated_models.py, the explicit
models by Storm in tests/test_explicit_export.py."""
from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uvcheck.cli import main

TWO_SHELVES = (Path(__file__).parent / "data" / "mini_two_shelves.uvm").read_text().replace(
    "EXTRA", "edge b -- base : 15 s;")
PROPERTIES = ['R{"reward"}max=? [ F "end" ]', 'Pmax=? [ F "home" ]',
              'R{"reward"}min=? [ F "end" ]', 'Pmin=? [ F "home" ]']
SETTINGS = settings(max_examples=8, derandomize=True, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture,
                                           HealthCheck.too_slow])


def run(*args) -> dict:
    result = CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)
    assert result.exit_code == 0, result.stderr
    return json.loads(result.stdout)


def number(text: str) -> float:
    return math.inf if text == "inf" else float(text)


@SETTINGS
@given(steps=st.integers(0, 14), variant=st.sampled_from(["I-AD-FN", "I-ST-FN", "S-ST-TSP"]),
       chosen=st.lists(st.sampled_from(PROPERTIES), min_size=1, max_size=3, unique=True),
       at=st.integers(0, 14))
def test_a_check_s_files_read_back_to_its_values(tmp_path_factory, steps, variant, chosen,
                                                 at):
    folder = tmp_path_factory.mktemp("read_back")
    model = folder / "m.uvm"
    model.write_text(TWO_SHELVES)
    props = [a for p in chosen for a in ("-p", p)]
    horizon = f"{steps * 5}s" if steps else "1s"  # 1 s: no step, as 0 is refused
    answer = run(model, "-T", horizon, "--model", variant, *props, "--json", "--curve",
                 folder / "c.csv", "--export-explicit", "drn", folder / "e.drn",
                 "--export-scheduler", folder / "s.json")
    values = answer["values"]
    # The curve: its last row is the answer; any row h is the answer of a check at h steps.
    with open(folder / "c.csv", newline="") as table:
        rows = list(csv.DictReader(table))
    assert [int(r["horizon_steps"]) for r in rows] == list(range(steps + 1))
    for name, value in values.items():
        assert number(rows[-1][name]) == value
    h = min(at, steps)
    if h:
        shorter = run(model, "-T", f"{h * 5}s", "--model", variant, *props, "--json")
        for name, value in shorter["values"].items():
            assert number(rows[h][name]) == pytest.approx(value, rel=1e-12, abs=1e-12)
    # The scheduler file: each property's value as the check printed it.
    schedulers = json.loads((folder / "s.json").read_text())["schedulers"]
    for name, entry in schedulers.items():
        stored = number(entry["value"]) if isinstance(entry["value"], str) else entry["value"]
        assert stored == values[name]
    assert set(schedulers) <= set(values)
