"""Every input and every output as trustworthy as the .uvm parser: what reaches the command
line that is not the user's fault (a bug) is one line and exit code 70, never a traceback;
options and policy files of the wrong form are one located error line, exit code 2."""
from __future__ import annotations

import pytest
from click.testing import CliRunner

from uvcheck import api
from uvcheck.cli import INTERNAL_ERROR_EXIT, main

ONE = """model "one" { time_step = 5 s; horizon = 30 s; }
difficulty d { easy, hard }
service uv {
  level L1 reward 10;
  duration loglinear (1) { easy: {10 s: 1}; hard: {20 s: 0.5, 30 s: 0.5}; }
}
map { node base; node shelf; start base;
      task shelf uv difficulty {easy: 0.5, hard: 0.5}; edge base -- shelf : 10 s; }
"""


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


# ---- the last resort: a bug is one line, exit 70 -------------------------------------------
def _failing(error):
    def check(*args, **kwargs):
        raise error
    return check


@pytest.mark.parametrize("error", [TypeError("unsupported operand\ntype(s)"),
                                   IndexError("index 7 is out of bounds"),
                                   OverflowError("int too large"),
                                   RecursionError("maximum recursion depth exceeded")])
def test_an_internal_error_is_one_line_and_exit_70(write_model, monkeypatch, error):
    monkeypatch.setattr(api, "check", _failing(error))
    result = invoke(write_model(ONE), "--horizon", "1min")
    assert result.exit_code == INTERNAL_ERROR_EXIT == 70 and result.stdout == ""
    message = " ".join(str(error).split())
    assert result.stderr == (f"uvcheck: internal error: {type(error).__name__}: {message} "
                             "(please report it; --debug shows the traceback)\n")


def test_debug_shows_the_traceback_of_an_internal_error(write_model, monkeypatch):
    monkeypatch.setattr(api, "check", _failing(TypeError("a bug")))
    with pytest.raises(TypeError, match="a bug"):
        invoke("--debug", write_model(ONE), "--horizon", "1min")
    with pytest.raises(TypeError, match="a bug"):
        invoke("--debug", "check", write_model(ONE), "--horizon", "1min")


def test_debug_leaves_a_working_job_alone(write_model):
    result = invoke("--debug", write_model(ONE), "--horizon", "1min", "-q")
    assert result.exit_code == 0 and "max_reward" in result.stdout


def test_running_out_of_memory_is_the_memory_guards_kind_of_line(write_model, monkeypatch):
    monkeypatch.setattr(api, "check", _failing(MemoryError()))
    result = invoke(write_model(ONE), "--horizon", "1min")
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr.startswith("uvcheck: error: out of memory: ")
    assert "--max-memory" in result.stderr and "shorter horizon" in result.stderr
    assert result.stderr.count("\n") == 1


def test_clicks_usage_errors_stay_as_they_are(write_model):
    result = invoke(write_model(ONE), "--no-such-option")
    assert result.exit_code == 2 and "Error: No such option '--no-such-option'" in result.stderr


# ---- simulate: seeds and runs in range, a simulation that fits ---------------------------
def test_a_negative_seed_is_a_usage_error(write_model):
    result = invoke("simulate", write_model(ONE), "--seed", "-1", "--runs", "5")
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr == "uvcheck: error: --seed must be a non-negative integer, not -1\n"


def test_runs_beyond_ten_million_are_a_usage_error(write_model):
    result = invoke("simulate", write_model(ONE), "--runs", "10000000000")
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr == ("uvcheck: error: --runs 10,000,000,000 is more than 10,000,000: "
                             "run the simulation several times with different seeds instead\n")


def test_runs_beyond_the_memory_budget_stop_with_the_estimate(write_model):
    result = invoke("simulate", write_model(ONE), "--runs", "1000000", "--max-memory", "1GB")
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr == ("uvcheck: error: 1,000,000 runs need about 1.60 GB, more than the "
                             "memory budget of 1.00 GB (--max-memory): give fewer --runs and "
                             "repeat with other seeds\n")


def test_runs_within_the_budget_give_todays_numbers(write_model):
    report = api.simulate(write_model(ONE), runs=200, seed=5, max_memory="1GB")
    again = api.simulate(write_model(ONE), runs=200, seed=5)
    assert report.summary == again.summary and report.summary["runs"] == 200
