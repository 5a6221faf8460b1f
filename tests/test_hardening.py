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


# ---- policy files of every wrong form: one located line -----------------------------------
def _policy_file(folder, name, edit):
    """Write the optimal policy of ONE as `name` (CSV, or JSON for .json), edit its text
    (str -> str or bytes), return its path."""
    model = folder / "m.uvm"
    model.write_text(ONE)
    out = folder / name
    assert invoke("policy", model, "--out", out).exit_code == 0
    edited = edit(out.read_text())
    if isinstance(edited, bytes):
        out.write_bytes(edited)
    else:
        out.write_text(edited)
    return model, out


def _csv_row(n, new):
    """Replace data row n (1-based) of a policy CSV by `new`."""
    def edit(text):
        lines = text.splitlines()
        header = next(i for i, line in enumerate(lines) if not line.startswith("#"))
        lines[header + n] = new
        return "\n".join(lines) + "\n"
    return edit


def _json_field(key, raw):
    """Set a top-level field of a JSON policy file to the raw JSON text `raw`."""
    def edit(text):
        import json
        data = json.loads(text)
        data[key] = "@@"
        return json.dumps(data).replace('"@@"', raw)
    return edit


BAD_POLICY_FILES = [
    ("p.csv", _csv_row(2, "2,shelf,0,easy"),
     "row 2 does not have the 5 fields of the columns (tau,node,level.shelf,difficulty,action)"),
    ("p.csv", _csv_row(1, "9" * 30 + ",base,0,,move base->shelf"),
     "row 1 does not describe a state of I-AD-FN (tau '" + "9" * 30 + "' is not a whole "
     "number)"),
    ("p.csv", _csv_row(1, "0,base," + "9" * 30 + ",,move base->shelf"),
     "row 1 does not describe a state of I-AD-FN (a number out of range)"),
    ("p.csv", _csv_row(2, "2.5,shelf,0,easy,serve shelf 0->1"),
     "row 2 does not describe a state of I-AD-FN (tau '2.5' is not a whole number)"),
    ("p.csv", lambda t: t.replace("# value: 7.5", "# value: nan"),
     "the policy's value 'nan' is not a finite number"),
    ("p.csv", lambda t: t.replace("# horizon_steps: 6", "# horizon_steps: 1e400"),
     "no valid 'horizon_steps' in the policy file"),
    ("p.json", _json_field("rows", "5"), "not a uvcheck policy file (JSON)"),
    ("p.json", _json_field("columns", "[1, 2]"), "not a uvcheck policy file (JSON)"),
    ("p.json", lambda t: "[" * 100_000 + "]" * 100_000, "not a uvcheck policy file (JSON)"),
    ("p.json", lambda t: "[1, 2]", "not a uvcheck policy file (JSON)"),
    ("p.json", _json_field("horizon_steps", "1e400"),
     "no valid 'horizon_steps' in the policy file"),
    ("p.json", _json_field("horizon_steps", "2.5"), "no valid 'horizon_steps' in the policy file"),
    ("p.json", _json_field("horizon_steps", "-3"), "no valid 'horizon_steps' in the policy file"),
    ("p.json", _json_field("value", "NaN"), "the policy's value nan is not a finite number"),
    ("p.json", _json_field("value", "[]"), "the policy's value [] is not a finite number"),
    ("p.json", lambda t: t.replace('[2, "shelf", 0, "easy"', '[2.5, "shelf", 0, "easy"', 1),
     "row 2: 2.5 is neither a name nor a whole number"),
    ("p.json", lambda t: t.replace('[0, "base", 0, null', f'[0, "base", {10**30}, null', 1),
     f"row 1: {str(10**30)[:40]} is neither a name nor a whole number"),
    ("p.json", lambda t: t.replace('[0, "base", 0, null, "move base->shelf"]', "[0]", 1),
     "row 1 does not have the 5 fields of the columns (tau,node,level.shelf,difficulty,action)"),
    ("p.json", lambda t: t.replace('[0, "base", 0, null, "move base->shelf"]', "7", 1),
     "row 1 does not have the 5 fields of the columns (tau,node,level.shelf,difficulty,action)"),
]


@pytest.mark.parametrize("name, edit, message", BAD_POLICY_FILES,
                         ids=[f"{n}-{m[:40]}" for n, _, m in BAD_POLICY_FILES])
def test_a_broken_policy_file_is_one_located_line(tmp_path, name, edit, message):
    model, path = _policy_file(tmp_path, name, edit)
    result = invoke("simulate", model, "--policy", path, "--runs", "5", "--json")
    assert result.exit_code == 2 and result.stdout == "", (result.stdout, result.stderr)
    assert result.stderr == f"uvcheck: error: {path}: {message}\n"


def test_a_policy_file_that_is_not_utf8_is_located_like_every_text_input(tmp_path):
    model, path = _policy_file(tmp_path, "p.csv", lambda t: t.replace(
        "# model: one", "# model: caf\xe9").encode("latin-1"))
    result = invoke("simulate", model, "--policy", path, "--runs", "5", "--json")
    assert result.exit_code == 2 and result.stdout == "", (result.stdout, result.stderr)
    assert result.stderr == f"{path}:3:13: not UTF-8 text (byte 50)\n"


@pytest.mark.parametrize("name", ["p.csv", "p.json"])
def test_an_intact_policy_file_still_runs(tmp_path, name):
    model, path = _policy_file(tmp_path, name, lambda t: t)
    result = invoke("simulate", model, "--policy", path, "--runs", "5", "--json")
    assert result.exit_code == 0 and '"policy_value": 7.5' in result.stdout


# ---- memory budgets and sizes that read well -------------------------------------------------
@pytest.mark.parametrize("budget, message", [
    ("8", "memory budget '8' is 8 bytes, too small a budget (at least 1 MB): give a unit, "
          "e.g. 8GB"),
    ("0.5B", "memory budget '0.5B' is 0.5 bytes, too small a budget (at least 1 MB): give a "
             "unit, e.g. 0.5GB"),
    ("500000", "memory budget '500000' is 500,000 bytes, too small a budget (at least 1 MB): "
               "give a unit, e.g. 8GB"),
    ("1e-10GB", "memory budget '1e-10GB' is 0.1 bytes, too small a budget (at least 1 MB): "
                "give a unit, e.g. 8GB"),
])
def test_a_budget_under_one_megabyte_names_the_unit(write_model, budget, message):
    result = invoke(write_model(ONE), "--horizon", "1min", "--max-memory", budget)
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr == f"uvcheck: error: {message}\n"


@pytest.mark.parametrize("budget", ["1MB", "1000000", "20kB"])
def test_a_budget_with_a_unit_or_of_a_megabyte_is_a_budget(write_model, budget):
    # 20kB names its unit: deliberate (the sweeps' tests make cells N/A with it).
    result = invoke(write_model(ONE), "--horizon", "1min", "--max-memory", budget, "-q")
    assert result.exit_code in (0, 2) and "too small a budget" not in result.stderr


def _locations(count):
    """ONE with `count` task locations of three levels in a line."""
    nodes = "".join(f"  node s{i}; task s{i} uv difficulty {{easy: 0.5, hard: 0.5}};\n"
                    f"  edge {'base' if i == 0 else f's{i - 1}'} -- s{i} : 10 s;\n"
                    for i in range(count))
    return (ONE.replace("level L1 reward 10;", "level L1 reward 10; level L2 reward 5; "
                        "level L3 reward 1;")
            .replace("loglinear (1)", "loglinear (1, 2, 4)")
            .replace("task shelf uv difficulty {easy: 0.5, hard: 0.5};", nodes))


@pytest.mark.parametrize("count, need", [
    (20, r"about \d+\.\d PB"), (40, r"about [\d,]+ EB \(more than any machine holds\)")])
def test_a_huge_estimate_reads_as_a_size(write_model, count, need):
    import re
    result = invoke(write_model(_locations(count)), "--horizon", "1min", "--layout", "dense")
    assert result.exit_code == 2
    assert re.match(rf"uvcheck: error: I-AD-FN at 12 steps needs {need}, more than the memory "
                    r"budget of [\d.]+ GB \(--max-memory\)", result.stderr), result.stderr


# ---- the parser: what it expects, and where, whatever the line endings ----------------------
def test_something_after_a_whole_property_says_what_was_expected(write_model):
    result = invoke(write_model(ONE), "--horizon", "1min", "-p", 'Pmax=? [ F "end" ] ;')
    assert result.exit_code == 2
    assert result.stderr == ("<property 1>:1:20: unexpected ';', expected the end of the "
                             "property\n")


@pytest.mark.parametrize("newline", ["\n", "\r\n", "\r"])
def test_errors_are_located_on_their_line_whatever_the_line_endings(tmp_path, newline):
    path = tmp_path / "m.uvm"
    lines = ONE.splitlines()
    lines.insert(2, "const A = ;")
    path.write_bytes(newline.join(lines).encode())
    result = invoke(path, "--horizon", "1min")
    assert result.exit_code == 2
    assert result.stderr == f"{path}:3:11: unexpected ';', expected '(', '-', a name, a number\n"
    path.write_bytes(newline.join(lines).replace("= ;", "= \xe9;").encode("latin-1"))
    assert invoke(path, "--horizon", "1min").stderr.startswith(f"{path}:3:11: not UTF-8 text")


@pytest.mark.parametrize("newline", ["\r\n", "\r"])
def test_a_model_with_other_line_endings_gives_the_same_values(tmp_path, newline):
    path = tmp_path / "m.uvm"
    path.write_bytes(ONE.replace("\n", newline).encode())
    import json
    other = json.loads(invoke(path, "--horizon", "1min", "--json").stdout)
    path.write_text(ONE)
    unix = json.loads(invoke(path, "--horizon", "1min", "--json").stdout)
    assert other["values"] == unix["values"] and other["states"] == unix["states"]


# ---- the one reader: what is not a regular file, loops, sizes, diamonds ----------------------
@pytest.fixture
def no_hang():
    """Fail a test that blocks (a FIFO opened for reading waits for a writer forever); the
    bound is a hang's, far above any answer's time on a loaded machine."""
    import signal

    def stop(signum, frame):
        raise TimeoutError("blocked")
    previous = signal.signal(signal.SIGALRM, stop)
    signal.alarm(120)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


def test_a_symlink_loop_as_the_model_or_an_include_is_one_line(tmp_path):
    (tmp_path / "loop.uvm").symlink_to("loop.uvm")
    result = invoke(tmp_path / "loop.uvm", "--horizon", "1min")
    assert (result.exit_code, result.stderr) == (
        2, f"{tmp_path}/loop.uvm: cannot read: Too many levels of symbolic links\n")
    model = tmp_path / "m.uvm"
    model.write_text('include "loop.uvm";\n' + ONE)
    result = invoke(model, "--horizon", "1min")
    assert (result.exit_code, result.stderr) == (
        2, f"{model}:1:1: cannot include 'loop.uvm': cannot read: Too many levels of symbolic "
           "links\n")


@pytest.mark.parametrize("include", [False, True])
def test_a_fifo_as_the_model_or_an_include_does_not_block(tmp_path, no_hang, include):
    import os
    os.mkfifo(tmp_path / "pipe.uvm")
    model = tmp_path / "m.uvm"
    model.write_text('include "pipe.uvm";\n' + ONE)
    result = invoke(model if include else tmp_path / "pipe.uvm", "--horizon", "1min")
    expected = (f"{model}:1:1: cannot include 'pipe.uvm': " if include
                else f"{tmp_path}/pipe.uvm: ")
    assert (result.exit_code, result.stderr) == (
        2, expected + "is a named pipe (FIFO), expected a .uvm file\n")


@pytest.mark.parametrize("kind", ["model", "policy"])
def test_dev_zero_is_not_read(tmp_path, no_hang, kind):
    (tmp_path / "zero").symlink_to("/dev/zero")
    model = tmp_path / "m.uvm"
    model.write_text(ONE)
    if kind == "model":
        result = invoke(tmp_path / "zero", "--horizon", "1min")
        assert result.stderr == f"{tmp_path}/zero: is a character device, expected a .uvm file\n"
    else:
        result = invoke("simulate", model, "--policy", tmp_path / "zero", "--runs", "5")
        assert result.stderr == (f"uvcheck: error: cannot read the policy file {tmp_path}/zero: "
                                 "is a character device, expected a policy file\n")
    assert result.exit_code == 2


def test_a_directory_named_as_an_include_is_reported_as_a_directory(tmp_path):
    (tmp_path / "lib").mkdir()
    model = tmp_path / "m.uvm"
    model.write_text('include "lib";\n' + ONE)
    result = invoke(model, "--horizon", "1min")
    assert result.stderr == (f"{model}:1:1: cannot include 'lib': is a directory, expected a "
                             ".uvm file\n")


def test_a_model_over_the_size_limit_is_refused_before_it_is_read(tmp_path):
    path = tmp_path / "m.uvm"
    with open(path, "wb") as f:  # 50 MB, sparse: the limit is checked before reading
        f.truncate(50_000_000)
    result = invoke(path, "--horizon", "1min")
    assert result.stderr == f"{path}: is larger than 10 MB, the limit for a .uvm file\n"


def _diamond(folder, depth, declare=True):
    """b0.uvm includes b1.uvm twice, ... b{depth-1}.uvm includes b{depth}.uvm twice."""
    for k in range(depth):
        own = f"const X{k} = 1;\n" if declare else ""
        (folder / f"b{k}.uvm").write_text(f'include "b{k + 1}.uvm";\n' * 2 + own)
    (folder / f"b{depth}.uvm").write_text("// the bottom of the diamond\n")
    model = folder / "m.uvm"
    model.write_text('include "b0.uvm";\n' + ONE)
    return model


def test_an_include_diamond_30_deep_is_parsed_once_per_file(tmp_path, no_hang):
    model = _diamond(tmp_path, 30)  # parsed once per include, 2**30 parses: a hang
    result = invoke(model, "--horizon", "1min")
    assert result.exit_code == 2 and result.stderr == (
        f"{tmp_path}/b13.uvm:2:1: the includes make more than 10 MB of model text, the limit "
        "for a .uvm file (a file included many times over?)\n")


def test_a_diamond_that_fits_gives_todays_declarations_and_errors(tmp_path):
    from uvcheck.compiler.parser import parse_file
    model = _diamond(tmp_path, 10, declare=False)
    program = parse_file(model)
    assert len(program.declarations) == len(parse_file(tmp_path / "m.uvm").declarations)
    (tmp_path / "b10.uvm").write_text("const Z = 1;\n")
    assert len(parse_file(model).declarations) == 2**10 + len(program.declarations)
    result = invoke(model, "--horizon", "1min")  # each copy of Z is declared again
    assert result.stderr == (f"{tmp_path}/b10.uvm:1:7: duplicate constant 'Z' (first declared "
                             f"at {tmp_path}/b10.uvm:1:7)\n")


def test_a_parse_runs_without_the_cycle_collector_and_restores_it(monkeypatch):
    """Millions of tokens and nodes: the collector would rescan them for nothing (a 10 MB
    model parsed in 41 s of CPU with it, 26 s without)."""
    import gc

    from uvcheck.compiler import parser
    seen = []
    real = parser._lark()

    class Spy:
        def parse(self, text, start):
            seen.append(gc.isenabled())
            return real.parse(text, start=start)
    monkeypatch.setattr(parser, "_lark", lambda: Spy())
    assert gc.isenabled()
    parser.parse_text("const A = 1;")
    with pytest.raises(parser.ModelError):
        parser.parse_text("const A = " + "-" * 300 + "1;")  # nested too deeply
    assert seen == [False, False] and gc.isenabled()


# ---- the memory budget: the machine's, the process's and the cgroup's limits ---------------
def _fake_system(root, meminfo_kb=64 << 20, cgroup="0::/job\n", files=None):
    """A /proc and /sys/fs/cgroup of a machine with `meminfo_kb` available."""
    proc, cgroups = root / "proc", root / "cgroup"
    (proc / "self").mkdir(parents=True)
    (proc / "meminfo").write_text(f"MemTotal: {meminfo_kb * 2} kB\nMemAvailable: "
                                  f"{meminfo_kb} kB\n")
    (proc / "self" / "status").write_text("Name: python\nVmSize:  1048576 kB\n")
    (proc / "self" / "cgroup").write_text(cgroup)
    for name, text in (files or {}).items():
        (cgroups / name).parent.mkdir(parents=True, exist_ok=True)
        (cgroups / name).write_text(text)
    return proc, cgroups


@pytest.mark.parametrize("cgroup, files, room", [
    # v2: the job's limit of 2 GiB, 0.5 GiB used of which 0.25 GiB page cache
    ("0::/job\n", {"job/memory.max": f"{2 << 30}\n", "job/memory.current": f"{1 << 29}\n",
                   "job/memory.stat": f"anon 1\ninactive_file {1 << 28}\n"},
     (2 << 30) - (1 << 29) + (1 << 28)),
    # v2: no limit on the job, 1 GiB on its parent (a container), nothing used
    ("0::/box/job\n", {"box/memory.max": f"{1 << 30}\n", "box/memory.current": "0\n",
                       "box/job/memory.max": "max\n", "box/job/memory.current": "0\n"}, 1 << 30),
    # v1, inside a container: the cgroup's own path is not mounted, its files are at the top
    ("4:memory:/outside/job\n0::/\n", {"memory/memory.limit_in_bytes": f"{3 << 30}\n",
                                       "memory/memory.usage_in_bytes": f"{1 << 30}\n"},
     2 << 30),
    # v1 without a limit: the machine's MemAvailable
    ("4:memory:/\n", {"memory/memory.limit_in_bytes": "9223372036854771712\n",
                      "memory/memory.usage_in_bytes": "5\n"}, 64 << 30),
])
def test_the_budget_is_the_room_under_the_cgroups_limit(tmp_path, monkeypatch, cgroup, files,
                                                         room):
    from uvcheck import resources as memory
    proc, cgroups = _fake_system(tmp_path, cgroup=cgroup, files=files)
    monkeypatch.setattr(memory, "_PROC", proc)
    monkeypatch.setattr(memory, "_CGROUP", cgroups)
    assert memory.available_bytes() == room
    assert memory.default_budget() == int(room * 0.7)


def test_the_budget_is_the_room_under_ulimit_v(tmp_path, monkeypatch):
    import resource

    from uvcheck import resources as memory
    proc, cgroups = _fake_system(tmp_path)
    monkeypatch.setattr(memory, "_PROC", proc)
    monkeypatch.setattr(memory, "_CGROUP", cgroups)
    monkeypatch.setattr(resource, "getrlimit", lambda kind: (
        (4 << 30, resource.RLIM_INFINITY) if kind == resource.RLIMIT_AS else (-1, -1)))
    assert memory.available_bytes() == (4 << 30) - (1 << 30)  # less the 1 GiB VmSize in use


def test_the_guard_stops_a_job_that_the_cgroup_would_kill(tmp_path, monkeypatch, models):
    from uvcheck import resources as memory
    proc, cgroups = _fake_system(tmp_path, files={"job/memory.max": f"{60 << 20}\n",
                                                  "job/memory.current": "0\n"})
    monkeypatch.setattr(memory, "_PROC", proc)
    monkeypatch.setattr(memory, "_CGROUP", cgroups)
    result = invoke(models / "uv_tiny.uvm", "--horizon", "10min")
    assert result.exit_code == 2 and result.stderr.startswith("uvcheck: error: I-AD-FN at ")
    assert "more than the memory budget of 44.0 MB (--max-memory)" in result.stderr


# ---- uv generate: a robot file of the wrong form is one line at its value -------------------
@pytest.mark.parametrize("old, new, message", [
    ("power_w = 8.0", "power_w = inf", ":11:11: [lamp] power_w must be a finite number, not inf"),
    ("strips = 4", 'strips = "four"', ":16:10: [panel] strips must be a whole number, not 'four'"),
])
def test_uv_generate_names_the_robot_files_line(tmp_path, models, old, new, message):
    robot = tmp_path / "robot.toml"
    robot.write_text((models / "robot.toml").read_text().replace(old, new))
    out = tmp_path / "out.uvm"
    result = invoke("uv", "generate", "--robot", robot, "--amcl", models / "amcl_samples.csv",
                    "--map", models / "uv_tiny.uvm", "--out", out, "--samples", "20")
    assert (result.exit_code, result.stdout) == (2, "")
    assert result.stderr == f"{robot}{message}\n"
    assert not out.exists()


# ---- found by tests/test_fuzz_inputs.py -------------------------------------------------------
def test_a_5000_digit_integer_in_a_robot_file_or_a_spec_is_one_line(tmp_path, models):
    from uvcheck.errors import DomainInputError
    from uvcheck.sweeps.spec import SpecError, load_spec
    from uvcheck.uv.robot import load_setup
    robot = tmp_path / "robot.toml"
    robot.write_text((models / "robot.toml").read_text().replace("strips = 4",
                                                                 "strips = " + "9" * 5000))
    with pytest.raises(DomainInputError) as caught:  # tomllib's ValueError, not a decode error
        load_setup(robot)
    assert str(caught.value) == f"{robot}: a whole number of more than 4300 digits"
    spec = tmp_path / "spec.toml"
    spec.write_text('[sweep]\nname = "x"\nmodels = []\nruns = ' + "9" * 5000 + "\n")
    with pytest.raises(SpecError) as caught:
        load_spec(spec)
    assert str(caught.value) == f"{spec}: a whole number of more than 4300 digits"


def test_arrays_nested_too_deeply_in_a_robot_file_or_a_spec_are_one_line(tmp_path, models):
    from uvcheck.errors import DomainInputError
    from uvcheck.sweeps.spec import SpecError, load_spec
    from uvcheck.uv.robot import load_setup
    robot = tmp_path / "robot.toml"
    robot.write_text((models / "robot.toml").read_text().replace("strips = 4",
                                                                 "strips = " + "[" * 5000))
    with pytest.raises(DomainInputError) as caught:  # tomllib's RecursionError
        load_setup(robot)
    assert str(caught.value) == f"{robot}: arrays or tables nested too deeply to read"
    spec = tmp_path / "spec.toml"
    spec.write_text('[sweep]\nname = "x"\nmodels = ' + "[{a = " * 3000 + "\n")
    with pytest.raises(SpecError) as caught:
        load_spec(spec)
    assert str(caught.value) == f"{spec}: arrays or tables nested too deeply to read"


def test_a_model_name_too_long_for_the_system_in_a_spec_is_one_line(tmp_path):
    from uvcheck.sweeps.spec import SpecError, load_spec
    spec = tmp_path / "spec.toml"
    spec.write_text('[sweep]\nname = "x"\nmodels = ["' + "m" * 5000 + '.uvm"]\n[check]\n')
    with pytest.raises(SpecError, match=r"spec\.toml:3:\d+: models: no file matches 'mmm"):
        load_spec(spec)  # was an OSError (File name too long), exit code 70


def test_a_huge_glob_in_a_spec_is_no_match_at_once(tmp_path, no_hang):
    from uvcheck.sweeps.spec import SpecError, load_spec
    spec = tmp_path / "spec.toml"
    spec.write_text('[sweep]\nname = "x"\nmodels = ["' + "[" * 100_000 + '"]\n[check]\n')
    with pytest.raises(SpecError, match=r"models: no file matches '\[\[\["):
        load_spec(spec)  # glob took minutes over such a pattern
