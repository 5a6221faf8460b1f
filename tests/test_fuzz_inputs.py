"""Hostile input beyond the `.uvm` parser: mutated policy files (CSV and JSON), robot files,
sweep specs, STRANDS maps (legacy YAML, tmap2, .tmap text) and AMCL logs (the sample CSV, a
``rostopic echo -p`` export) always give a result or one error line, never a traceback or a
bug (exit code 70).

Hypothesis mutates a valid file of each format (written by `uvcheck policy`, or shipped):
span deletions and duplications, hostile tokens and numbers inserted or put in place of a
number, deep nesting, raw bytes, other line endings, truncation. Each mutant is read the way
its command reads it — `simulate --policy` through the CLI (in-process), the robot file by
`load_setup` and then the irradiance model, the spec by `load_spec`, a map by `maps import`,
an AMCL log by `uv generate --amcl` (both through the CLI) — within HANG_SECONDS. The outcome
must be a result, or a `UvcheckError` printed as one line (naming the file, but for an AMCL
log whose locations the map lacks).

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
HANG_SECONDS = 120  # a hang, not a slow answer: far above any answer on a loaded machine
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


# ---- STRANDS maps: legacy YAML, tmap2 YAML, .tmap text, through maps import -----------------
# Small maps in each format, shaped as the real ones in tests/data/real_maps are (a few nodes
# keep each example fast).
LEGACY_MAP = """\
- meta: {map: site, node: ChargingPoint, pointset: site}
  node:
    name: ChargingPoint
    map: site
    pose:
      position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    edges:
    - {action: undocking, edge_id: ChargingPoint_WayPoint1, node: WayPoint1, top_vel: 0.5}
    verts: [{x: 0.69, y: 0.287}, {x: -0.69, y: 0.287}]
    xy_goal_tolerance: 0.3
- meta: {map: site, node: WayPoint1, pointset: site}
  node:
    name: WayPoint1
    pose:
      position: {x: 3.0, y: 4.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    edges:
    - {action: docking, edge_id: WayPoint1_ChargingPoint, node: ChargingPoint}
    - {action: move_base, edge_id: WayPoint1_WayPoint2, node: WayPoint2, top_vel: 1.0}
- meta: {map: site, node: WayPoint2, pointset: site}
  node:
    name: WayPoint2
    pose:
      position: {x: 3.0, y: 0.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    edges:
    - {action: move_base, edge_id: WayPoint2_WayPoint1, node: WayPoint1}
"""
TMAP2_MAP = """\
meta: {last_updated: 2024-01-01_00-00-00}
metric_map: site
name: site_tmap2
pointset: site_tmap2
transformation:
  child: topo_map
  parent: map
  rotation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
  translation: {x: 1.0, y: 0.0, z: 0.0}
nodes:
- meta: {map: site, node: dock, pointset: site_tmap2}
  node:
    name: dock
    parent_frame: topo_map
    pose:
      position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    properties: {xy_goal_tolerance: 0.3, yaw_goal_tolerance: 0.1}
    restrictions_planning: 'True'
    edges:
    - action: row_traversal
      config:
      - {namespace: move_base/DWAPlannerROS, name: max_vel_x, value: 0.2}
      edge_id: dock_r1
      node: r1
      restrictions_planning: robot_short
    - {action: move_base, config: [], edge_id: dock_r2, node: r2}
- meta: {map: site, node: r1, pointset: site_tmap2, tag: [row_1]}
  node:
    name: r1
    parent_frame: topo_map
    pose:
      position: {x: 3.0, y: 4.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    edges:
    - {action: move_base, config: [], edge_id: r1_dock, node: dock}
- meta: {map: site, node: r2, pointset: site_tmap2}
  node:
    name: r2
    parent_frame: map
    pose:
      position: {x: 3.0, y: 0.0, z: 0.0}
      orientation: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}
    edges: []
"""
TMAP_TEXT_MAP = ("node:\n\tChargingPoint\n\twaypoint:\n\t\t0,0,0,0,0,0,1\n\tedges:\n"
                 "\t\tStation, undocking\n\tvertices:\n\t\t1.380000,0.574000\n"
                 "node:\n\tStation\n\twaypoint:\n\t\t2,0.5,0,0,0,-0.05,0.99\n\tedges:\n"
                 "\t\tChargingPoint, docking\n\t\tWayPoint1, move_base\n"
                 "node:\n\tWayPoint1\n\twaypoint:\n\t\t-2.3003,0.120533,-4.88295e-05,0,0,0,1\n"
                 "\tedges:\n\t\tStation, move_base\n")
MAPS = {"legacy.yaml": LEGACY_MAP, "site.tmap2.yaml": TMAP2_MAP, "site.tmap": TMAP_TEXT_MAP}


@pytest.mark.slow
@pytest.mark.slow
@pytest.mark.parametrize("name", list(MAPS))
@FUZZ
@given(data=st.data())
def test_mutated_maps_give_a_model_or_one_line(name, data):
    mutant = data.draw(mutants(MAPS[name].encode()), label="map")
    with tempfile.TemporaryDirectory() as folder:
        path, out = Path(folder) / name, Path(folder) / "m.uvm"
        path.write_bytes(mutant)
        result = _within_time(lambda: CliRunner().invoke(
            main, ["maps", "import", str(path), "--out", str(out), "--action-time", "typical"]))
        written = out.exists()
    assert result.exit_code in (0, 2), (result.exit_code, result.stderr)
    if result.exit_code == 0:
        assert written, result.output
        OUTCOMES[f"map {name}: model"] += 1
    else:
        assert result.stdout == "" and result.stderr.count("\n") == 1, result.stderr
        assert str(path) in result.stderr, result.stderr
        OUTCOMES[f"map {name}: error"] += 1


# ---- AMCL logs: the sample CSV and a rostopic echo -p export, through uv generate --amcl ------
AMCL_MAP = ('model "m" { time_step = 5 s; }\n'
            "map { node base at (0, 0); node shelf1 at (3, 1); node shelf2 at (6, 1); start base;"
            "\n  edge base -- shelf1 : 10 s; edge shelf1 -- shelf2 : 10 s; }\n")
_COVARIANCE = ",".join(f"field.pose.covariance{i}" for i in range(36))


def _shipped_samples() -> str:
    """The header and four rows of two locations of the shipped sample CSV."""
    lines = (MODELS / "amcl_samples.csv").read_text().splitlines()
    return "\n".join(lines[:5] + lines[501:505]) + "\n"


def _export() -> str:
    """`rostopic echo -p /amcl_pose`: eight poses, four near shelf1 and four near shelf2."""
    header = ("%time,field.header.seq,field.header.stamp,field.header.frame_id,"
              + ",".join(f"field.pose.pose.position.{a}" for a in "xyz") + ","
              + ",".join(f"field.pose.pose.orientation.{a}" for a in "xyzw") + "," + _COVARIANCE)
    rows = []
    for seq in range(8):
        x, sigma = (3.0, 0.03 + 0.001 * seq) if seq < 4 else (6.0, 0.12 + 0.002 * seq)
        covariance = ["0.0"] * 36
        covariance[0] = covariance[7] = repr(sigma ** 2)
        covariance[35] = repr((sigma / 2) ** 2)
        stamp = (seq + 1) * 1_000_000_000
        rows.append(",".join([str(stamp + 1000), str(seq), str(stamp), "map", repr(x), "1.02",
                              "0.0", "0.0", "0.0", "0.0", "1.0", *covariance]))
    return "\n".join([header, *rows]) + "\n"


@pytest.mark.slow
@pytest.mark.slow
@pytest.mark.parametrize("kind", ["samples", "export"])
@FUZZ
@given(data=st.data())
def test_mutated_amcl_logs_give_a_model_or_one_line(kind, data):
    seed = _shipped_samples() if kind == "samples" else _export()
    mutant = data.draw(mutants(seed.encode()), label="AMCL log")
    with tempfile.TemporaryDirectory() as folder:
        path, out = Path(folder) / "amcl.csv", Path(folder) / "m.uvm"
        path.write_bytes(mutant)
        (Path(folder) / "map.uvm").write_text(AMCL_MAP)
        args = ["uv", "generate", "--robot", str(MODELS / "robot.toml"), "--amcl", str(path),
                "--map", str(Path(folder) / "map.uvm"), "--out", str(out), "--samples", "20",
                "--max-components", "2"]
        result = _within_time(lambda: CliRunner().invoke(main, args))
        written = out.exists()
    assert result.exit_code in (0, 2), (result.exit_code, result.stderr)
    if result.exit_code == 0:
        assert written, result.output
        OUTCOMES[f"AMCL {kind}: model"] += 1
    else:
        assert result.stdout == "" and result.stderr.count("\n") == 1, result.stderr
        OUTCOMES[f"AMCL {kind}: error"] += 1


def test_report_outcomes():
    """With UVCHECK_FUZZ_REPORT=FILE, write the outcome counts of this file's run as JSON."""
    import json
    report = os.environ.get("UVCHECK_FUZZ_REPORT")
    if report:
        Path(report).write_text(json.dumps(dict(sorted(OUTCOMES.items())), indent=2) + "\n")
