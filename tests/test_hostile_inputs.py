"""Hostile inputs that used to give a wrong answer with exit code 0, lose an input, or
hang: each is now one line on stderr with exit code 2 (or, where the input is fine, the
right number)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import warnings
from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck.cli import main

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO / "models"
SCRIPT = Path(sys.executable).with_name("uvcheck")

ONE_LEVEL_SHELF = (Path(__file__).parent / "data" / "one_level_shelf.uvm").read_text()
ONE_SHELF = ONE_LEVEL_SHELF.replace(
    "time_step = 5 s; }", "time_step = 5 s; horizon = 30 s; }").replace(
    "shelf : 10 s;", "shelf : TRAVEL;") + 'property "r" = Rmax=? [ F "end" ];\n'


def run(*args: str | Path):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def one_line_error(result, text: str) -> None:
    assert result.exit_code == 2, (result.exit_code, result.stdout, result.stderr)
    assert result.stdout == ""
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and text in lines[0], result.stderr


# ---- durations below a step ----------------------------------------------------------------
def test_a_travel_time_within_rounding_noise_of_zero_steps_is_refused_at_its_place(tmp_path):
    # 1e-12 s used to be 0 steps: max_reward 0, and t'=t+0 in the PRISM export.
    path = tmp_path / "m.uvm"
    path.write_text(ONE_SHELF.replace("TRAVEL", "1e-12 s"))
    result = run(path, "--horizon", "1min", "--export-prism", tmp_path / "m.prism")
    one_line_error(result, f"{path}:11:24: duration 1e-12 s rounds to 0 time steps of 5 s: "
                           "every action takes at least one step")
    assert not (tmp_path / "m.prism").exists()


def test_a_travel_time_below_one_step_rounds_up_to_one_step(tmp_path):
    # ceil(1 s / 5 s) = 1 step: travel 5 s each way, serve (10 s easy; 20 or 30 s hard):
    # within 60 s the shelf is always served and the robot back, so the value is 10.
    path = tmp_path / "m.uvm"
    path.write_text(ONE_SHELF.replace("TRAVEL", "1 s"))
    result = run(path, "--horizon", "1min", "--json")
    assert result.exit_code == 0, result.stderr
    assert json.loads(result.stdout)["values"]["r"] == 10


def test_no_exported_step_adds_zero(tmp_path):
    path = tmp_path / "m.uvm"
    path.write_text(ONE_SHELF.replace("TRAVEL", "1 s"))
    assert run(path, "--horizon", "1min", "--export-prism", tmp_path / "m.prism").exit_code == 0
    assert "t+0)" not in (tmp_path / "m.prism").read_text()


# ---- outputs that would replace an input, or a device ----------------------------------------
def _model(tmp_path: Path) -> Path:
    path = tmp_path / "m.uvm"
    path.write_text(ONE_SHELF.replace("TRAVEL", "10 s"))
    return path


def test_an_export_named_like_the_model_is_refused_and_the_model_kept(tmp_path):
    path = _model(tmp_path)
    before = path.read_bytes()
    result = run(path, "--horizon", "1min", "--export-prism", path)
    one_line_error(result, f"cannot write {path}: it is the input {path}; give the output "
                           "another name")
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.uvm"]


@pytest.mark.parametrize("how", ["symlink", "hardlink", "dotted"])
def test_an_output_that_is_the_model_by_another_name_is_refused(tmp_path, how):
    path = _model(tmp_path)
    before = path.read_bytes()
    other = tmp_path / "other.uvm"
    if how == "symlink":
        other.symlink_to(path)
    elif how == "hardlink":
        os.link(path, other)
    else:
        other = tmp_path / "." / "sub" / ".." / "m.uvm"
        (tmp_path / "sub").mkdir()
    result = run(path, "--horizon", "1min", "--export-prism", other)
    one_line_error(result, "it is the input")
    assert path.read_bytes() == before


def test_an_output_named_like_an_include_is_refused(tmp_path):
    (tmp_path / "lib.uvm").write_text("const X = 1;\n")
    path = tmp_path / "m.uvm"
    path.write_text('include "lib.uvm";\n' + ONE_SHELF.replace("TRAVEL", "10 s"))
    result = run(path, "--horizon", "1min", "--export-prism", tmp_path / "lib.uvm")
    one_line_error(result, f"it is the input {tmp_path / 'lib.uvm'}")
    assert (tmp_path / "lib.uvm").read_text() == "const X = 1;\n"


def test_a_policy_output_named_like_the_policy_read_is_refused(tmp_path):
    path = _model(tmp_path)
    policy = tmp_path / "p.csv"
    assert run("policy", path, "--horizon", "1min", "--out", policy).exit_code == 0
    before = policy.read_bytes()
    result = run("simulate", path, "--horizon", "1min", "--policy", policy, "-n", "5",
                 "--policy-out", policy)
    one_line_error(result, f"cannot write {policy}: it is the input {policy}")
    assert policy.read_bytes() == before


def test_the_same_process_may_write_what_an_earlier_command_read(tmp_path):
    # The inputs are those of the command running: a later command may replace them.
    path = _model(tmp_path)
    assert run(path, "--horizon", "1min", "-q").exit_code == 0
    out = tmp_path / "m.prism"
    assert run(path, "--horizon", "1min", "--export-prism", out).exit_code == 0
    copy = tmp_path / "copy.uvm"
    copy.write_text(path.read_text())
    assert run(copy, "--horizon", "1min", "--export-prism", out).exit_code == 0


def test_an_output_that_is_a_device_is_refused_not_replaced(tmp_path):
    path = _model(tmp_path)
    device = tmp_path / "null"
    device.symlink_to("/dev/null")
    result = run(path, "--horizon", "1min", "--export-prism", device)
    one_line_error(result, f"cannot write {device}: it is a character device, not a regular "
                           "file")
    assert device.is_symlink() and Path(os.readlink(device)) == Path("/dev/null")


def test_an_output_that_is_a_fifo_is_refused(tmp_path):
    path = _model(tmp_path)
    fifo = tmp_path / "out.prism"
    os.mkfifo(fifo)
    result = run(path, "--horizon", "1min", "--export-prism", fifo)
    one_line_error(result, "it is a named pipe (FIFO), not a regular file")


# ---- policy files ----------------------------------------------------------------------------
@pytest.fixture
def tiny_policy(tmp_path):
    """(model, policy file) of uv_tiny8 at one minute, beside its include."""
    model = tmp_path / "uv_tiny8.uvm"
    model.write_text((MODELS / "uv_tiny8.uvm").read_text())
    for include in ("uv_tiny_service.uvm",):
        (tmp_path / include).write_text((MODELS / include).read_text())
    policy = tmp_path / "p.csv"
    assert run("policy", model, "--horizon", "1min", "--out", policy).exit_code == 0
    return model, policy


def test_two_rows_for_one_state_with_different_actions_are_refused(tiny_policy, tmp_path):
    model, policy = tiny_policy
    lines = policy.read_text().splitlines()
    header = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    at = next(i for i in range(header + 1, len(lines)) if lines[i].endswith("0->1"))
    lines.insert(at + 1, lines[at].rsplit(",", 1)[0] + ",stop")  # stop: always available
    policy.write_text("\n".join(lines) + "\n")
    result = run("simulate", model, "--horizon", "1min", "--policy", policy, "-n", "5")
    one_line_error(result, f"{policy}: rows {at - header} and {at - header + 1} give one "
                           "state two different actions")


def test_a_repeated_row_with_the_same_action_is_harmless(tiny_policy):
    model, policy = tiny_policy
    lines = policy.read_text().splitlines()
    lines.append(lines[-1])
    policy.write_text("\n".join(lines) + "\n")
    result = run("simulate", model, "--horizon", "1min", "--policy", policy, "-n", "5")
    assert result.exit_code == 0, result.stderr


def test_a_policy_for_another_time_step_is_refused(tiny_policy, tmp_path):
    model, policy = tiny_policy
    slower = tmp_path / "slow.uvm"
    slower.write_text(model.read_text().replace("time_step = 5 s", "time_step = 10 s"))
    assert "time_step = 10 s" in slower.read_text()
    result = run("simulate", slower, "--horizon", "2min", "--policy", policy, "-n", "5")
    one_line_error(result, f"{policy}: the policy is for a time step of 5 s, the model's is "
                           "10 s")


# ---- standard output that cannot be written --------------------------------------------------
@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_a_full_standard_output_is_one_line_and_exit_code_2():
    with open("/dev/full", "w") as full:
        proc = subprocess.run([str(SCRIPT), str(MODELS / "uv_tiny.uvm"), "-T", "1min"],
                              stdout=full, stderr=subprocess.PIPE, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.splitlines() == ["uvcheck: error: cannot write the standard output: "
                                        "No space left on device"], proc.stderr


def _closed_stdout():
    os.close(1)  # in the child, before uvcheck starts: its sys.stdout is None


@pytest.mark.parametrize("args", [
    [str(MODELS / "uv_tiny.uvm"), "-T", "1min"],
    ["maps", "generate", "--tasks", "2", "--out", "@g.uvm"],
])
def test_a_closed_standard_output_is_one_line_and_exit_code_2(tmp_path, args):
    # `uvcheck ... >&-` was `internal error: AttributeError: 'NoneType' object has no
    # attribute 'flush'` (exit 70).
    args = [str(tmp_path / a[1:]) if a.startswith("@") else a for a in args]
    proc = subprocess.run([str(SCRIPT), *args], stderr=subprocess.PIPE, text=True,
                          timeout=120, preexec_fn=_closed_stdout)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.splitlines()[-1] == ("uvcheck: error: cannot write the standard "
                                            "output: it is closed"), proc.stderr


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
@pytest.mark.parametrize("args", [["--help"], ["--version"], ["check", "--help"]])
def test_help_and_version_into_a_full_standard_output_are_one_line(args):
    # They are printed while the options are read, before the command's own handling:
    # a 30-line traceback of `OSError: [Errno 28] No space left on device`.
    with open("/dev/full", "w") as full:
        proc = subprocess.run([str(SCRIPT), *args], stdout=full, stderr=subprocess.PIPE,
                              text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.splitlines() == ["uvcheck: error: cannot write the standard output: "
                                        "No space left on device"], proc.stderr


# ---- ROS bags --------------------------------------------------------------------------------
POSE_TYPE = "geometry_msgs/msg/PoseWithCovarianceStamped"
NODES = {"base": (0.0, 0.0), "shelf1": (3.0, 1.0)}


def _write_bag(path: Path, positions) -> None:
    """A ROS 2 bag of AMCL poses at `positions`, written with rosbags' own writer."""
    import numpy as np
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import Stores, get_typestore
    store = get_typestore(Stores.ROS2_HUMBLE)
    types = store.types
    with Writer(path, version=9) as writer:
        amcl = writer.add_connection("/amcl_pose", POSE_TYPE, typestore=store)
        for i, (x, y) in enumerate(positions):
            covariance = np.zeros(36)
            covariance[[0, 7, 35]] = 0.01
            header = types["std_msgs/msg/Header"](
                stamp=types["builtin_interfaces/msg/Time"](sec=i + 1, nanosec=0), frame_id="map")
            pose = types["geometry_msgs/msg/Pose"](
                position=types["geometry_msgs/msg/Point"](x=x, y=y, z=0.0),
                orientation=types["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0))
            message = types[POSE_TYPE](header=header, pose=types[
                "geometry_msgs/msg/PoseWithCovariance"](pose=pose, covariance=covariance))
            writer.write(amcl, (i + 1) * 10**9, store.serialize_cdr(message, POSE_TYPE))


@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_a_bag_pose_that_is_not_finite_is_refused_not_put_at_the_first_node(tmp_path, bad):
    pytest.importorskip("rosbags")
    from uvcheck.errors import DomainInputError
    from uvcheck.uv import load_amcl_bag
    _write_bag(tmp_path / "run", [(3.0, 1.0), (bad, 1.0)])
    with pytest.raises(DomainInputError) as caught:
        load_amcl_bag(tmp_path / "run", NODES)
    assert str(caught.value) == ("run: message 2 on /amcl_pose has a position, covariance or "
                                 "time that is not a finite number")


def test_a_bag_whose_storage_is_a_fifo_is_refused_without_waiting(tmp_path):
    pytest.importorskip("rosbags")
    from uvcheck.errors import FileAccessError
    from uvcheck.uv import load_amcl_bag
    _write_bag(tmp_path / "run", [(3.0, 1.0)])
    storage = next(p for p in (tmp_path / "run").iterdir() if p.name != "metadata.yaml")
    storage.unlink()
    os.mkfifo(storage)
    with pytest.raises(FileAccessError, match="is a named pipe"):
        load_amcl_bag(tmp_path / "run", NODES)


def test_a_bag_storage_named_as_metadata_says_is_checked_too(tmp_path):
    # metadata.yaml may name a storage file of any name: a FIFO without .db3 or .mcap.
    pytest.importorskip("rosbags")
    from uvcheck.errors import FileAccessError
    from uvcheck.uv import load_amcl_bag
    _write_bag(tmp_path / "run", [(3.0, 1.0)])
    folder = tmp_path / "run"
    storage = next(p for p in folder.iterdir() if p.name != "metadata.yaml")
    metadata = folder / "metadata.yaml"
    metadata.write_text(metadata.read_text().replace(storage.name, "storage"))
    storage.unlink()
    os.mkfifo(folder / "storage")
    with pytest.raises(FileAccessError, match="storage: is a named pipe"):
        load_amcl_bag(folder, NODES)


@pytest.mark.parametrize("damage", ["truncated", "garbage"])
def test_a_damaged_bag_is_one_line_not_an_internal_error(tmp_path, damage):
    pytest.importorskip("rosbags")
    from uvcheck.errors import DomainInputError
    from uvcheck.uv import load_amcl_bag
    _write_bag(tmp_path / "run", [(3.0, 1.0)] * 50)
    storage = next(p for p in (tmp_path / "run").iterdir() if p.name != "metadata.yaml")
    data = storage.read_bytes()
    storage.write_bytes(data[:len(data) // 3] if damage == "truncated"
                        else bytes(range(256)) * 64)
    with pytest.raises(DomainInputError, match=r"^run: not a readable ROS bag \(truncated or "
                                               r"not a bag: .+\)$"):
        load_amcl_bag(tmp_path / "run", NODES)


def test_a_ros1_bag_of_garbage_is_one_line(tmp_path):
    pytest.importorskip("rosbags")
    from uvcheck.errors import DomainInputError
    from uvcheck.uv import load_amcl_bag
    bag = tmp_path / "run.bag"
    bag.write_bytes(b"#ROSBAG V2.0\n" + bytes(range(256)) * 8)
    with pytest.raises(DomainInputError, match="not a readable ROS bag"):
        load_amcl_bag(bag, NODES)


# ---- limits: the fixed tour's shortest paths -------------------------------------------------
def test_the_tour_keeps_trees_not_every_pair_s_path_on_a_long_chain():
    # A chain of 400 stops: every pair's path held as a list is 400^3 / 6 nodes (about
    # 85 MB); the predecessor trees are 400 x 400 integers. The paths read back are
    # networkx's own.
    import tracemalloc

    import networkx as nx

    from uvcheck.compiler.tour import stop_costs
    graph = nx.DiGraph()
    for k in range(399):
        graph.add_edge(k, k + 1, weight=10.0)
        graph.add_edge(k + 1, k, weight=10.0)
    stops = list(range(400))
    tracemalloc.start()
    try:
        cost, paths = stop_costs(graph, stops)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 20e6, peak
    assert cost[0, 399] == 3990.0 and cost[399, 0] == 3990.0
    for i, j in [(0, 399), (399, 0), (17, 250), (5, 5)]:
        assert paths[(i, j)] == nx.single_source_dijkstra(graph, i)[1][j]


def test_tour_paths_break_ties_as_networkx_does():
    import random

    import networkx as nx

    from uvcheck.compiler.tour import stop_costs
    rng = random.Random(3)
    for seed in range(10):
        graph = nx.gnm_random_graph(30, 90, seed=seed, directed=True)
        for a, b in graph.edges:
            graph[a][b]["weight"] = rng.choice([1.0, 2.0])  # many equal paths
        stops = list(range(0, 30, 4))
        _, paths = stop_costs(graph, stops)
        for i, source in enumerate(stops):
            expected = nx.single_source_dijkstra(graph, source)[1]
            for j, target in enumerate(stops):
                if target in expected:
                    assert paths[(i, j)] == expected[target]
                else:
                    with pytest.raises(KeyError):
                        paths[(i, j)]


# ---- limits: outcomes past the horizon -------------------------------------------------------
def test_an_outcome_far_past_the_horizon_needs_no_columns(tmp_path):
    # Travel 10 s (2 steps) or 10^6 s, each with 1/2: only the first reaches the shelf within
    # 12 steps; serving it (at most 30 s) and coming back fit, so the value is 1/2 x 10.
    from uvcheck.compiler.build import build
    from uvcheck.compiler.checker import check_program
    from uvcheck.compiler.parser import parse_file
    from uvcheck.compiler.variants import Variant
    path = tmp_path / "m.uvm"
    path.write_text(ONE_SHELF.replace("TRAVEL", "{10 s: 0.5, 1000000 s: 0.5}"))
    result = run(path, "--horizon", "1min", "--json")
    assert result.exit_code == 0, result.stderr
    assert json.loads(result.stdout)["values"]["r"] == 5
    mission = check_program(parse_file(path), str(path))
    compiled = build(mission, 12, Variant.parse("I-AD-FN"))
    assert compiled.mdp.max_delay == 13  # H + 1, not 200,000
    # The same as an outcome just past the horizon (65 s: 13 steps), counts included.
    near = tmp_path / "near.uvm"
    near.write_text(ONE_SHELF.replace("TRAVEL", "{10 s: 0.5, 65 s: 0.5}"))
    far, close = (json.loads(run(p, "--horizon", "1min", "--json").stdout) for p in (path, near))
    assert [far[k] for k in ("values", "states", "choices", "transitions")] == \
        [close[k] for k in ("values", "states", "choices", "transitions")]


# ---- a --tasks pattern that backtracks -------------------------------------------------------
def test_a_task_pattern_with_nested_repetition_is_refused_before_it_is_matched(tmp_path):
    # '(a+)+$' against a 40-letter name that almost matches: 2^40 ways to try.
    name = "a" * 40 + "b"
    source = tmp_path / "site.yaml"
    source.write_text(f"- meta: {{map: m, node: base, pointset: p}}\n  node:\n    name: base\n"
                      f"    pose: {{position: {{x: 0, y: 0}}}}\n"
                      f"    edges: [{{action: move_base, edge_id: e1, node: {name}}}]\n"
                      f"- meta: {{map: m, node: {name}, pointset: p}}\n  node:\n    name: {name}\n"
                      f"    pose: {{position: {{x: 1, y: 0}}}}\n"
                      f"    edges: [{{action: move_base, edge_id: e2, node: base}}]\n")
    out = tmp_path / "g.uvm"
    result = run("maps", "import", source, "--tasks", "(a+)+$", "--start", "base", "--out", out)
    one_line_error(result, "tasks: pattern '(a+)+$' repeats a part that itself repeats or has "
                           "alternatives (such as '(a+)+'): matching it can take exponential "
                           "time; write it without the nested repetition")
    assert not out.exists()
    result = run("maps", "import", source, "--tasks", "a+b", "--start", "base", "--out", out)
    assert result.exit_code == 0, result.stderr


# ---- options out of range --------------------------------------------------------------------
@pytest.mark.parametrize("command", [
    ["maps", "generate", "--out", "@g.uvm"],
    ["cleaning", "model", "--out", "@c.uvm"],
    ["experiment", "table1", "--runs", "2", "--out-dir", "@."],
    ["uv", "distance", "--robot", str(MODELS / "robot.toml")],
])
def test_a_negative_seed_is_a_usage_error_not_an_internal_one(tmp_path, command):
    args = [str(tmp_path / a[1:]) if a.startswith("@") else a for a in command]
    result = run(*args, "--seed", "-1")
    assert result.exit_code == 2, result.stderr
    assert result.stderr.splitlines()[-1] == ("Error: Invalid value for '--seed': -1 is not in "
                                              "the range x>=0.")
    assert sorted(p.name for p in tmp_path.iterdir()) == []


@pytest.mark.parametrize("args, message", [
    (["--to", "inf"], "--to inf is not a finite number of metres"),
    (["--step", "nan"], "--step nan is not a finite number of metres"),
    (["--to", "1e6", "--step", "0.001"], "--to 1e+06 in steps of 0.001 m is 999,999,700 "
     "distances, more than 100,000: take a larger --step or a shorter --to"),
])
def test_a_distance_sweep_that_cannot_end_is_refused(args, message):
    result = run("uv", "distance", "--robot", MODELS / "robot.toml", *args)
    one_line_error(result, "uvcheck: error: " + message)


# ---- names PRISM cannot read -----------------------------------------------------------------
def test_labels_and_reward_names_that_are_not_identifiers_export_as_storm_reads_them(
        tmp_path, storm_solve):
    path = tmp_path / "m.uvm"
    path.write_text(ONE_SHELF.replace("TRAVEL", "10 s").replace(
        'property "r"', 'rewards "énergie used" { uv.L1 : 3; }\n'
        'label "shelf done" = all levels >= 1;\nlabel "1st" = at shelf;\nproperty "r"')
        + 'property "e" = R{"énergie used"}max=? [ F "end" ];\n'
        + 'property "p" = Pmax=? [ F "shelf done" ];\n')
    result = run(path, "--horizon", "1min", "--json", "--export-prism", tmp_path / "m.prism")
    assert result.exit_code == 0, result.stderr
    ours = json.loads(result.stdout)["values"]
    model = (tmp_path / "m.prism").read_text()
    assert 'rewards "nergie_used_' in model and 'label "shelf_done_' in model
    assert 'label "_1st_' in model
    storm, _ = storm_solve(model, (tmp_path / "m.props").read_text(), ["r", "e", "p"])
    assert ours == {"r": 10.0, "e": 3.0, "p": 1.0}
    assert storm == pytest.approx(ours, rel=1e-9)


# ---- the exploration's hint ------------------------------------------------------------------
def test_the_horizon_the_exploration_names_fits_and_one_step_more_does_not():
    # The hint is counted with the named horizon's own layers, not the hour's (counted with
    # the hour's, it once named a horizon shorter than one that fits).
    import re
    result = run(MODELS / "uv_tiny.uvm", "--horizon", "1h", "--max-memory", "60MB")
    assert result.exit_code == 2
    stop = int(re.search(r"by step (\d+)", result.stderr).group(1))
    fits = int(re.search(r"a horizon of at most (\d+) steps", result.stderr).group(1))
    assert fits >= stop - 1
    assert run(MODELS / "uv_tiny.uvm", "--horizon", f"{fits * 5}s", "--max-memory", "60MB",
               "-q").exit_code == 0
    assert run(MODELS / "uv_tiny.uvm", "--horizon", f"{(fits + 1) * 5}s", "--max-memory",
               "60MB", "-q").exit_code == 2


def test_an_overflowing_travel_time_is_named_not_called_unreachable(tmp_path):
    source = tmp_path / "site.yaml"
    source.write_text("".join(
        f"- meta: {{map: m, node: n{i}, pointset: p}}\n  node:\n    name: n{i}\n"
        f"    pose: {{position: {{x: {x}, y: 0.0}}}}\n"
        f"    edges: [{{action: move_base, edge_id: e{i}, node: n{1 - i}}}]\n"
        for i, x in enumerate(["1.0e+308", "-1.0e+308"])))
    out = tmp_path / "g.uvm"
    result = run("maps", "import", source, "--tasks", "n1", "--out", out)
    one_line_error(result, f"{source}: the travel time from n0 to n1 is inf s, more than 1e+15 "
                           "s: the nodes are too far apart for the speed")
    assert not out.exists()


# ---- numbers no float holds, and numbers whose squares overflow -----------------------------
def _tmap2(rotation: str, x: str = "3.0") -> str:
    return ("meta: {last_updated: x}\nmetric_map: site\nname: site\npointset: site\n"
            "transformation:\n  child: topo_map\n  parent: map\n"
            f"  rotation: {rotation}\n  translation: {{x: 1.0, y: 0.0, z: 0.0}}\nnodes:\n"
            + "".join(f"- meta: {{map: site, node: {n}, pointset: site}}\n  node:\n"
                      f"    name: {n}\n    parent_frame: topo_map\n"
                      f"    pose: {{position: {{x: {px}, y: 0.0, z: 0.0}}}}\n"
                      f"    edges: [{{action: move_base, config: [], edge_id: {n}_{o}, "
                      f"node: {o}}}]\n"
                      for n, o, px in (("dock", "r1", "0.0"), ("r1", "dock", x))))


def test_a_400_digit_coordinate_in_a_map_is_one_located_line(tmp_path):
    source = tmp_path / "site.tmap2.yaml"
    source.write_text(_tmap2("{w: 1.0, x: 0.0, y: 0.0, z: 0.0}", x="9" * 400))
    result = run("maps", "import", source, "--out", tmp_path / "g.uvm")
    one_line_error(result, f"{source}:")
    assert "field 'x' is not a finite number" in result.stderr


def test_a_zero_quaternion_is_taken_as_no_rotation_with_a_note(tmp_path):
    source = tmp_path / "site.tmap2.yaml"
    source.write_text(_tmap2("{w: 0.0, x: 0.0, y: 0.0, z: 0.0}"))
    out = tmp_path / "g.uvm"
    result = run("maps", "import", source, "--out", out)
    assert result.exit_code == 0, result.stderr
    assert "the map's transformation has the zero quaternion as its rotation" in result.stderr
    assert "node r1 at (4, 0);" in out.read_text()  # moved by the translation alone


def test_a_standard_deviation_whose_square_overflows_is_one_line(tmp_path):
    (tmp_path / "map.uvm").write_text(
        'model "m" { time_step = 5 s; }\nmap { node base at (0, 0); node shelf1 at (3, 1); '
        "start base;\n  edge base -- shelf1 : 10 s; }\n")
    (tmp_path / "a.csv").write_text("location,sigma_x,sigma_y,sigma_theta\nshelf1,0.03,0.02,0.01\n"
                                    "shelf1,1e200,0.02,0.01\nshelf1,0.05,0.04,0.02\n")
    result = run("uv", "generate", "--robot", MODELS / "robot.toml", "--amcl", tmp_path / "a.csv",
                 "--map", tmp_path / "map.uvm", "--out", tmp_path / "o.uvm", "--samples", "20")
    one_line_error(result, "uvcheck: error: a standard deviation of 1e+200 is more than 1e+06: "
                           "not a localisation (its square overflows the mixture fit)")


def test_a_robot_value_whose_square_overflows_is_one_located_line(tmp_path):
    robot = tmp_path / "robot.toml"
    robot.write_text((MODELS / "robot.toml").read_text().replace("distance_m = 1.0 ",
                                                                 "distance_m = 1e308 "))
    result = run("uv", "distance", "--robot", robot)
    one_line_error(result, f"{robot}:32:14: [dwell] distance_m = 1e+308 is more than 1e+06 in "
                           "size: the irradiation model's squares and sums would overflow")


def test_the_mixture_sizes_tried_are_bounded():
    result = run("uv", "generate", "--robot", MODELS / "robot.toml", "--amcl",
                 MODELS / "amcl_samples.csv", "--map", MODELS / "uv_tiny.uvm", "--out",
                 "never.uvm", "--max-components", "100000")
    assert result.exit_code == 2
    assert result.stderr.splitlines()[-1] == ("Error: Invalid value for '--max-components': "
                                              "100000 is not in the range 1<=x<=20.")


# ---- a model too large to parse within the budget --------------------------------------------
def test_a_model_whose_parse_would_not_fit_stops_before_the_parse(tmp_path):
    path = tmp_path / "m.uvm"
    body = ONE_SHELF.replace("TRAVEL", "10 s")
    path.write_text(body + "".join(f"const C{i} = {i};\n" for i in range(70000)))
    result = run(path, "--horizon", "1min", "--max-memory", "100MB")
    one_line_error(result, f"{path}: parsing 1.5 MB of model text (outside comments) needs "
                           "about 0.20 GB, more than the memory budget of 0.10 GB "
                           "(--max-memory)")
    # Comments and blank lines are not parse tree: 2 MB of them parse within 100 MB.
    path.write_text(body + "// padding padding padding\n" * 80000)
    assert run(path, "--horizon", "1min", "--max-memory", "100MB", "-q").exit_code == 0


def test_a_400_digit_number_in_a_robot_file_is_one_located_line(tmp_path):
    robot = tmp_path / "robot.toml"
    robot.write_text((MODELS / "robot.toml").read_text().replace("power_w = 8.0 ",
                                                                 f"power_w = {'9' * 400} "))
    result = run("uv", "distance", "--robot", robot)
    one_line_error(result, f"{robot}:11:11: [lamp] power_w must be a finite number, not "
                           + "9" * 40)


# ---- two outputs of one command at one file --------------------------------------------------
@pytest.mark.parametrize("outputs", [
    ["--export-prism", "m.props"],  # the model and its properties at one name
    ["--export-prism", "a.csv", "--curve", "a.csv"],
    ["--export-prism", "s.prism", "--export-explicit", "drn", "s.drn"],  # s.props twice
    ["--export-explicit", "drn", "e.props"],
    ["--export-explicit", "drn", "e.json", "--export-scheduler", "./e.json"],
    ["--curve", "c.csv", "--export-explicit", "drn", "c.csv"],
])
def test_two_outputs_of_a_check_at_one_file_are_refused_before_any_is_written(
        tmp_path, monkeypatch, outputs):
    # Each used to write both, the second over the first, and exit 0.
    path = _model(tmp_path)
    monkeypatch.chdir(tmp_path)
    result = run(path, "--horizon", "1min", *outputs)
    one_line_error(result, "another output of the command goes there too")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.uvm"]


def test_a_histogram_and_a_policy_at_one_file_are_refused(tmp_path):
    path = _model(tmp_path)
    (tmp_path / "sub").mkdir()
    other = tmp_path / "sub" / ".." / "h.png"
    result = run("simulate", path, "--horizon", "1min", "-n", "5", "--histogram",
                 tmp_path / "h.png", "--policy-out", other)
    one_line_error(result, f"cannot write {tmp_path / 'h.png'}: another output of the command "
                           f"goes there too ({other}); give each output its own name")
    assert not (tmp_path / "h.png").exists()


@pytest.mark.parametrize("command", [
    ["maps", "generate", "--tasks", "2", "--domain", "map"],
    ["cleaning", "model"],
])
def test_a_model_and_its_plot_at_one_file_are_refused(tmp_path, command):
    # The plot used to replace the model it was drawn from, exit 0.
    out = tmp_path / "g.png"
    result = run(*command, "--out", out, "--plot", out)
    one_line_error(result, f"cannot write {out}: another output of the command goes there "
                           f"too ({out}); give each output its own name")
    assert not out.exists()


# ---- counts without an upper bound, ranges that are empty or not numbers ---------------------
@pytest.mark.parametrize("command, option, most", [
    (["maps", "generate", "--out", "@g.uvm"], "--tasks", 10_000),
    (["cleaning", "model", "--floor", "office", "--out", "@c.uvm"], "--rooms", 10_000),
    (["uv", "distance", "--robot", str(MODELS / "robot.toml")], "--samples", 100_000),
    (["uv", "generate", "--robot", str(MODELS / "robot.toml"), "--amcl",
      str(MODELS / "amcl_samples.csv"), "--map", str(MODELS / "uv_tiny.uvm"), "--out",
      "@u.uvm"], "--samples", 100_000),
])
def test_a_count_of_thirty_digits_is_a_usage_error_not_an_internal_one(tmp_path, command,
                                                                        option, most):
    # Each was `internal error: ValueError: Maximum allowed size exceeded` (exit 70).
    args = [str(tmp_path / a[1:]) if a.startswith("@") else a for a in command]
    result = run(*args, option, "9" * 30)
    assert result.exit_code == 2, result.stderr
    assert result.stderr.splitlines()[-1] == (f"Error: Invalid value for '{option}': {'9' * 30} "
                                              f"is not in the range 1<=x<={most}.")
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_a_distance_sweep_that_ends_before_it_starts_is_refused():
    # `--to 0` (before the first distance, 1 cm ahead of the panel) was an internal error.
    result = run("uv", "distance", "--robot", MODELS / "robot.toml", "--to", "0")
    one_line_error(result, "uvcheck: error: --to 0 m is nearer than the first distance, 0.31 m "
                           "(one --step ahead of the panel)")


@pytest.mark.parametrize("option", ["--max-node-distance", "--max-sigma"])
def test_a_sample_filter_that_is_not_a_number_is_refused(tmp_path, option):
    # NaN passed click's range (every comparison with it is false) and filtered nothing.
    result = run("uv", "generate", "--robot", MODELS / "robot.toml", "--amcl",
                 MODELS / "amcl_samples.csv", "--map", MODELS / "uv_tiny.uvm", "--out",
                 tmp_path / "u.uvm", option, "nan")
    assert result.exit_code == 2, result.stderr
    assert result.stderr.splitlines()[-1] == (f"Error: Invalid value for '{option}': nan is "
                                              "not a finite number.")
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_a_sweep_horizon_of_400_digits_is_one_located_line(tmp_path):
    # An integer beyond a float's range was `internal error: OverflowError` (exit 70).
    (tmp_path / "m.uvm").write_text(ONE_SHELF.replace("TRAVEL", "10 s"))
    spec = tmp_path / "s.toml"
    spec.write_text(f'[sweep]\nmodels = ["m.uvm"]\nhorizons = [{"9" * 400}]\n[check]\n')
    result = run("sweep", spec, "--out", tmp_path / "out", "--workers", "1", "-q")
    one_line_error(result, f"{spec}:3:12: horizon {'9' * 400} must be a positive time")
    assert not (tmp_path / "out").exists()


# ---- policy files: a byte-order mark, a key given twice --------------------------------------
def test_a_policy_csv_with_a_byte_order_mark_is_read_like_one_without(tiny_policy):
    # Spreadsheets save CSV with one; it was "not a uvcheck policy file (format None)".
    model, policy = tiny_policy
    plain = run("simulate", model, "--horizon", "1min", "--policy", policy, "-n", "5", "--json")
    policy.write_bytes(b"\xef\xbb\xbf" + policy.read_bytes())
    marked = run("simulate", model, "--horizon", "1min", "--policy", policy, "-n", "5", "--json")
    assert marked.exit_code == 0, marked.stderr
    values = [{k: v for k, v in json.loads(r.stdout).items() if k != "timings_seconds"}
              for r in (plain, marked)]
    assert values[0] == values[1]


@pytest.mark.parametrize("fmt", ["csv", "json"])
def test_a_policy_file_that_gives_a_key_twice_is_refused(tmp_path, fmt):
    # The last one won: a header saying 10 s and then 5 s was read as a policy for 5 s steps.
    model = _model(tmp_path)
    policy = tmp_path / f"p.{fmt}"
    assert run("policy", model, "--horizon", "1min", "--out", policy).exit_code == 0
    text = policy.read_text()
    if fmt == "csv":
        policy.write_text("# time_step_seconds: 10\n" + text)
    else:
        policy.write_text(text.replace("{", '{"time_step_seconds": 10, ', 1))
    result = run("simulate", model, "--horizon", "1min", "--policy", policy, "-n", "5")
    one_line_error(result, f"{policy}: the key 'time_step_seconds' is given twice")


# ---- thresholds no value can meet --------------------------------------------------------------
@pytest.mark.parametrize("prop, column, message", [
    ('P>=1.5 [ F "end" ]', 2, "a probability threshold is between 0 and 1, not 1.5"),
    ('P<1e308 [ F "end" ]', 2, "a probability threshold is between 0 and 1, not 1e+308"),
    ('R{"reward"}>=1e309 [ F "end" ]', 12, "a threshold is a finite number, not inf"),
    ('multi(R{"reward"}max=? [ F "end" ], P>=1.5 [ F "home" ])', 38,
     "a probability threshold is between 0 and 1, not 1.5"),
])
def test_a_threshold_outside_what_the_query_can_give_is_refused_at_its_place(tmp_path, prop,
                                                                             column, message):
    # Each answered `false` (or `infeasible`) with exit 0, as if the model had been checked.
    path = _model(tmp_path)
    result = run(path, "--horizon", "1min", "-p", prop)
    one_line_error(result, f"<property 1>:1:{column}: {message}")


def test_a_probability_threshold_of_0_or_1_is_still_a_question(tmp_path):
    path = _model(tmp_path)
    result = run(path, "--horizon", "1min", "-p", 'P>=1 [ F "end" ]', "-p", 'P>0 [ F "end" ]')
    assert result.exit_code == 0, result.stderr


def test_runs_of_thirty_digits_are_refused_as_simulate_refuses_them(tmp_path):
    # `experiment table1` was `internal error: ValueError: Maximum allowed dimension exceeded`.
    result = run("experiment", "table1", "--no-exact", "-q", "--out-dir", tmp_path, "--runs",
                 "9" * 30)
    one_line_error(result, f"uvcheck: error: --runs {int('9' * 30):,} is more than 10,000,000: "
                           "run the simulation several times with different seeds instead")
    assert sorted(p.name for p in tmp_path.iterdir()) == []


@pytest.mark.parametrize("option, value, message", [
    ("--tasks", "x", "'x' is not a comma-separated list of task counts from 1 to 10,000"),
    ("--tasks", "9" * 30, f"'{'9' * 30}' is not a comma-separated list of task counts from 1 "
                          "to 10,000"),
    ("--tasks", "5,,10", "'5,,10' is not a comma-separated list of task counts from 1 to "
                         "10,000"),
    ("--maps", "nope", "'nope' names no map family: give library, strands or library,strands"),
])
def test_larger_maps_options_out_of_range_are_usage_errors(tmp_path, option, value, message):
    # --tasks x was an internal error, 30 digits never ended, --maps nope wrote an empty table.
    result = run("experiment", "larger-maps", "-q", "--out-dir", tmp_path, option, value)
    assert result.exit_code == 2, result.stderr
    assert result.stderr.splitlines()[-1] == f"Error: Invalid value for '{option}': {message}"
    assert sorted(p.name for p in tmp_path.iterdir()) == []


# ---- names that matplotlib would read as mathematics -----------------------------------------
@pytest.mark.parametrize("title", [None, "$\\frac{$", "cost: $5 and $6"])
def test_a_map_plot_draws_dollar_signs_as_text(tmp_path, title):
    # A title or a node name with `$...$` went to matplotlib's mathtext parser:
    # `internal error: ValueError: \frac{ ^ ParseSyntaxException`.
    source = tmp_path / "site.tmap2.yaml"
    source.write_text((MODELS / "maps" / "strands_library.tmap2.yaml").read_text()
                      .replace("ChargingPoint", "Charging$\\frac{Point"))
    out = tmp_path / "site.png"
    result = run("maps", "plot", source, "--out", out, *(["--title", title] if title else []))
    assert result.exit_code == 0, result.stderr
    assert out.read_bytes().startswith(b"\x89PNG")


# ---- AMCL logs whose samples cannot carry a mixture --------------------------------------------
def _uv_generate(tmp_path, rows: list[str]):
    log = tmp_path / "amcl.csv"
    log.write_text("location,sigma_x,sigma_y,sigma_theta\n" + "\n".join(rows) + "\n")
    return run("uv", "generate", "--robot", MODELS / "robot.toml", "--amcl", log, "--map",
               MODELS / "uv_tiny.uvm", "--samples", "20", "-q", "--out", tmp_path / "u.uvm")


def test_identical_samples_fit_one_level_without_warnings(tmp_path):
    # Mixtures of 2..6 components were fitted to one distinct point: scikit-learn's
    # ConvergenceWarning, a dozen lines with its source paths, on stderr.
    from sklearn.exceptions import ConvergenceWarning
    rows = [f"shelf{i},0.03,0.03,0.02" for i in (1, 2, 3) for _ in range(40)]
    with warnings.catch_warnings():
        warnings.simplefilter("error", ConvergenceWarning)
        result = _uv_generate(tmp_path, rows)
    assert result.exit_code == 0, result.stderr
    assert (tmp_path / "u.uvm").exists()


def test_a_single_sample_is_one_line_in_uvcheck_s_words(tmp_path):
    # It was scikit-learn's "Found array with 1 sample(s) (shape=(1, 3)) while a minimum
    # of 2 is required by GaussianMixture."
    result = _uv_generate(tmp_path, ["shelf1,0.03,0.03,0.02"])
    one_line_error(result, "uvcheck: error: 1 pose sample: the difficulty mixture needs at "
                           "least two")
    assert not (tmp_path / "u.uvm").exists()


# ---- input text that would end a comment of a generated model -----------------------------------
def test_a_newline_in_a_robot_name_stays_inside_the_generated_comment(tmp_path):
    # The name is written into the model's opening comment; its newline ended the comment,
    # and the rest became model text: here a declaration the model never had.
    robot = tmp_path / "robot.toml"
    robot.write_text((MODELS / "robot.toml").read_text().replace(
        'name = "SCITOS-class robot, 4 x 10 UVC panel"',
        'name = "evil\\nlabel \\"injected\\" = true;\\n// "'))
    out = tmp_path / "u.uvm"
    result = run("uv", "generate", "--robot", robot, "--amcl", MODELS / "amcl_samples.csv",
                 "--map", MODELS / "uv_tiny.uvm", "--samples", "20", "--max-components", "1",
                 "-q", "--out", out)
    assert result.exit_code == 0, result.stderr
    text = out.read_text()
    assert '\nlabel "injected"' not in text
    assert '// Robot: evil\\nlabel "injected" = true;\\n// ; dwell distance' in text
