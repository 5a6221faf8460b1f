"""Hostile input beyond the `.uvm` parser: mutated policy files (CSV and JSON), robot files
and sweep specs always give a result or one error line, never a traceback or a bug (exit
code 70).

Hypothesis mutates a valid file of each format (written by `uvcheck policy`, or shipped):
span deletions and duplications, hostile tokens and numbers inserted or put in place of a
number, deep nesting, raw bytes, other line endings, truncation. Each mutant is read the way
its command reads it — `simulate --policy` through the CLI (in-process), the robot file by
`load_setup` and then the irradiance model, the spec by `load_spec` — within HANG_SECONDS.
The outcome must be a result, or a `UvcheckError` printed as one line naming the file.

`FUZZ_EXAMPLES` examples per format by default (the same ones every run);
`UVCHECK_FUZZ_EXAMPLES=2000 pytest tests/test_fuzz_inputs.py` is the long mode, with new
examples each run (docs/robustness.md records the last one).
"""
from __future__ import annotations

import math
import os
import re
import signal
import tempfile
from collections import Counter
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uvcheck.cli import INTERNAL_ERROR_EXIT, main
from uvcheck.errors import UvcheckError

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO / "models"
LONG = "UVCHECK_FUZZ_EXAMPLES" in os.environ
FUZZ_EXAMPLES = int(os.environ.get("UVCHECK_FUZZ_EXAMPLES", "40"))
HANG_SECONDS = 30
OUTCOMES: Counter = Counter()

ONE = """model "one" { time_step = 5 s; horizon = 30 s; }
difficulty d { easy, hard }
service uv {
  level L1 reward 10;
  duration loglinear (1) { easy: {10 s: 1}; hard: {20 s: 0.5, 30 s: 0.5}; }
}
map { node base; node shelf; start base;
      task shelf uv difficulty {easy: 0.5, hard: 0.5}; edge base -- shelf : 10 s; }
"""
HOSTILE = ["0", "-1", "1e308", "1e309", "1e400", "-1e400", "nan", "inf", "-inf", "NaN",
           "1e-320", "2.5", "9" * 30, "9" * 5000, "0x10", "1_000", "١٢٣", "true", "null",
           '""', '"x"', "[]", "{}", "[[", "]]", "{", "}", "=", ",", ":", '"', "'", "#", "\\",
           "\n", "\r", "\t", " ", "é", "\U0001f600", "\x00", "[lamp]", "[sweep]", "[panel]",
           "strips", "models", "tau", "node", "move base->shelf", "stop"]
RAW = [b"\x00", b"\xff", b"\xe9", b"\xef\xbb\xbf", b"\xc3", b"\r", b"\r\n"]
NUMBER = re.compile(rb"-?[0-9]+(?:\.[0-9]+)?(?:[eE][-+]?[0-9]+)?")


@st.composite
def mutants(draw, original: bytes) -> bytes:
    """`original` with one to three mutations."""
    data = original
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["delete", "duplicate", "insert", "number", "nest", "raw",
                                     "newlines", "truncate"]))
        at = draw(st.integers(0, len(data)))
        if kind == "delete":
            data = data[:at] + data[at + draw(st.integers(1, 40)):]
        elif kind == "duplicate":
            data = data[:at] + data[at:at + draw(st.integers(1, 80))] + data[at:]
        elif kind == "insert":
            token = draw(st.sampled_from(HOSTILE) | st.text(min_size=1, max_size=5))
            data = data[:at] + token.encode("utf-8", "surrogatepass") + data[at:]
        elif kind == "number":
            numbers = list(NUMBER.finditer(data))
            if numbers:
                match = draw(st.sampled_from(numbers))
                data = (data[:match.start()] + draw(st.sampled_from(HOSTILE)).encode()
                        + data[match.end():])
        elif kind == "nest":
            depth = draw(st.sampled_from([2, 50, 1000, 100_000]))
            opener = draw(st.sampled_from([b"[", b"{", b"[{"]))
            data = data[:at] + opener * depth + data[at:]
        elif kind == "raw":
            data = data[:at] + draw(st.sampled_from(RAW)) + data[at:]
        elif kind == "newlines":
            data = data.replace(b"\n", draw(st.sampled_from([b"\r\n", b"\r"])))
        else:
            data = data[:at]
    return data


class _Hang(Exception):
    pass


def _within_time(run):
    def alarm(signum, frame):
        raise _Hang(f"no answer within {HANG_SECONDS} s")
    previous = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(HANG_SECONDS)
    try:
        return run()
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def one_line_naming(message: str, path: Path) -> bool:
    return "\n" not in message.strip() and str(path) in message


FUZZ = settings(max_examples=FUZZ_EXAMPLES, deadline=None, derandomize=not LONG,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.function_scoped_fixture])


# ---- policy files: CSV and JSON, through simulate --policy ------------------------------------
@pytest.fixture(scope="module")
def policies(tmp_path_factory):
    folder = tmp_path_factory.mktemp("policies")
    model = folder / "m.uvm"
    model.write_text(ONE)
    written = {}
    for name in ("p.csv", "p.json"):
        result = CliRunner().invoke(main, ["policy", str(model), "--out", str(folder / name)])
        assert result.exit_code == 0, result.output
        written[name] = (folder / name).read_bytes()
    return model, written


@pytest.mark.parametrize("name", ["p.csv", "p.json"])
@FUZZ
@given(data=st.data())
def test_mutated_policy_files_give_a_result_or_one_line(policies, name, data):
    model, written = policies
    mutant = data.draw(mutants(written[name]), label="policy file")
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / name
        path.write_bytes(mutant)
        result = _within_time(lambda: CliRunner().invoke(
            main, ["simulate", str(model), "--policy", str(path), "--runs", "5", "--json"]))
    assert result.exit_code in (0, 2), (result.exit_code, result.stderr)
    assert result.exit_code != INTERNAL_ERROR_EXIT
    if result.exit_code == 0:
        assert "NaN" not in result.stdout and '"runs": 5' in result.stdout
        OUTCOMES[f"policy {name}: result"] += 1
    else:
        assert result.stdout == "" and result.stderr.count("\n") == 1, result.stderr
        assert str(path) in result.stderr, result.stderr
        OUTCOMES[f"policy {name}: error"] += 1


# ---- robot files: load_setup, then the irradiance model ---------------------------------------
@FUZZ
@given(data=st.data())
def test_mutated_robot_files_give_a_set_up_or_one_line(data):
    from uvcheck.uv.radiation import cell_dose_rates
    from uvcheck.uv.robot import load_setup
    mutant = data.draw(mutants((MODELS / "robot.toml").read_bytes()), label="robot file")
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "robot.toml"
        path.write_bytes(mutant)
        try:
            setup = _within_time(lambda: load_setup(path))
        except UvcheckError as err:
            assert one_line_naming(str(err), path), str(err)
            OUTCOMES["robot: error"] += 1
            return
    rates = _within_time(lambda: cell_dose_rates(setup))
    assert all(math.isfinite(r) for r in rates.ravel())
    OUTCOMES["robot: set-up"] += 1


# ---- sweep specs: load_spec ------------------------------------------------------------------
@FUZZ
@given(data=st.data())
def test_mutated_sweep_specs_give_a_spec_or_one_line(data):
    from uvcheck.sweeps.spec import load_spec
    shipped = REPO / "src" / "uvcheck" / "sweeps" / "table1.toml"
    mutant = data.draw(mutants(shipped.read_bytes()), label="sweep spec")
    with tempfile.TemporaryDirectory() as folder:
        for name in ("uv_tiny.uvm", "uv_tiny_fc.uvm", "uv_tiny_service.uvm"):
            (Path(folder) / "models").mkdir(exist_ok=True)
            (Path(folder) / "models" / name).write_text((MODELS / name).read_text())
        path = Path(folder) / "spec.toml"
        path.write_bytes(mutant)
        try:
            _within_time(lambda: load_spec(path))
        except UvcheckError as err:
            assert one_line_naming(str(err), path), str(err)
            OUTCOMES["spec: error"] += 1
            return
    OUTCOMES["spec: spec"] += 1


def test_report_outcomes():
    """With UVCHECK_FUZZ_REPORT=FILE, write the outcome counts of this file's run as JSON."""
    import json
    report = os.environ.get("UVCHECK_FUZZ_REPORT")
    if report:
        Path(report).write_text(json.dumps(dict(sorted(OUTCOMES.items())), indent=2) + "\n")
