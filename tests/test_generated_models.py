"""The class, not the instance: whatever a generator is given, it writes a model the checker
accepts or one line and nothing, and the file it writes reads back to the values it was
made from. Hypothesis draws the inputs (derandomised: the same examples every run)."""
from __future__ import annotations

import math
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from uvcheck.cli import main
from uvcheck.compiler.checker import check_program
from uvcheck.compiler.parser import parse_file
from uvcheck.maps import generate_floor, import_strands, read_model_map
from uvcheck.maps.map_text import COORDINATE_DECIMALS, SECONDS_DECIMALS

REPO = Path(__file__).resolve().parent.parent
SETTINGS = settings(max_examples=25, derandomize=True, deadline=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture,
                                           HealthCheck.too_slow])

# Coordinates a hand-edited or broken map may hold: ordinary, far apart (13-digit travel
# times), huge (an overflowing distance), tiny and negative.
COORDINATES = st.one_of(st.floats(-50, 50, allow_nan=False), st.sampled_from(
    [0.0, 1e-9, -3.5, 4e12, -4e12, 1e200, 1e308, 123456.789]))
SPEEDS = st.one_of(st.sampled_from([0.5, 1.0, 1e-6, 1e6, 3.0]), st.floats(0.01, 10))
TIME_STEPS = st.sampled_from([None, "1s", "5s", "0.001s", "10min"])


def _yaml_float(x: float) -> str:
    """A float as YAML reads it back as one ('1e+308' is a string to YAML 1.1)."""
    text = repr(x)
    return text.replace("e", ".0e") if "e" in text and "." not in text else text


def _legacy_map(xs: list[float], ys: list[float]) -> str:
    """A legacy STRANDS map: a chain of nodes n0 - n1 - ... (edges both ways)."""
    entries = []
    for i, (x, y) in enumerate(zip(xs, ys)):
        edges = [f"{{action: move_base, edge_id: n{i}_n{j}, node: n{j}}}"
                 for j in (i - 1, i + 1) if 0 <= j < len(xs)]
        entries.append(f"- meta: {{map: m, node: n{i}, pointset: p}}\n"
                       f"  node:\n    name: n{i}\n"
                       f"    pose: {{position: {{x: {_yaml_float(x)}, y: {_yaml_float(y)}}}}}\n"
                       f"    edges: [{', '.join(edges)}]\n")
    return "".join(entries)


def _run(*args) -> tuple[int, str, str]:
    result = CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)
    return result.exit_code, result.stdout, result.stderr


def _accepted(out: Path) -> None:
    """The written model as `uvcheck` reads it: parsed with its includes, and checked."""
    check_program(parse_file(out), str(out))


def _same_map(written: Path, source_map) -> None:
    """The map read back from the written file is the map it was written from, to the
    writer's precision (millimetres, milliseconds; a travel time at least 1 ms)."""
    read = read_model_map(written).map
    assert list(read.nodes) == list(source_map.nodes)
    for name, node in source_map.nodes.items():
        assert math.isclose(read.nodes[name].x, node.x, rel_tol=1e-12,
                            abs_tol=0.5 * 10.0 ** -COORDINATE_DECIMALS)
        assert math.isclose(read.nodes[name].y, node.y, rel_tol=1e-12,
                            abs_tol=0.5 * 10.0 ** -COORDINATE_DECIMALS)
    assert set(read.edges) == set(source_map.edges)
    for edge, seconds in source_map.edges.items():
        assert math.isclose(read.edges[edge], max(seconds, 10.0 ** -SECONDS_DECIMALS),
                            rel_tol=1e-12, abs_tol=0.5 * 10.0 ** -SECONDS_DECIMALS)
    assert read.start == source_map.start and read.tasks == source_map.tasks


def _refused(code: int, out: str, err: str, written: Path) -> None:
    assert code == 2, (code, out, err)
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert not written.exists()


@SETTINGS
@given(points=st.lists(st.tuples(COORDINATES, COORDINATES), min_size=2, max_size=5),
       speed=SPEEDS, time_step=TIME_STEPS, domain=st.sampled_from(["uv", "map", "cleaning"]))
def test_an_imported_map_is_accepted_and_reads_back_or_nothing_is_written(
        tmp_path_factory, points, speed, time_step, domain):
    folder = tmp_path_factory.mktemp("import")
    source = folder / "site.yaml"
    source.write_text(_legacy_map([p[0] for p in points], [p[1] for p in points]))
    out = folder / "g.uvm"
    args = ["maps", "import", source, "--out", out, "--speed", repr(speed), "--domain", domain,
            "--tasks", "n[1-9]"]
    if time_step is not None:
        args += ["--time-step", time_step]
    code, stdout, stderr = _run(*args)
    if code != 0:
        _refused(code, stdout, stderr, out)
        return
    if domain != "map":
        _accepted(out)
    _same_map(out, import_strands(source, speed=speed, tasks="n[1-9]"))


@SETTINGS
@given(kind=st.sampled_from(["office", "library"]), tasks=st.integers(1, 12),
       seed=st.integers(0, 2**31), domain=st.sampled_from(["uv", "map", "cleaning"]),
       time_step=TIME_STEPS)
def test_a_generated_floor_is_accepted_and_reads_back(tmp_path_factory, kind, tasks, seed,
                                                      domain, time_step):
    folder = tmp_path_factory.mktemp("generate")
    out = folder / "g.uvm"
    args = ["maps", "generate", "--kind", kind, "--tasks", tasks, "--seed", seed, "--domain",
            domain, "--out", out]
    if time_step is not None:
        args += ["--time-step", time_step]
    code, stdout, stderr = _run(*args)
    if code != 0:  # a time step the floor's durations do not fit (10^7 steps of 1 ms)
        _refused(code, stdout, stderr, out)
        return
    if domain != "map":
        _accepted(out)
    _same_map(out, generate_floor(kind, tasks, seed))


@SETTINGS
@given(floor=st.sampled_from(["small", "office", "library"]), rooms=st.integers(1, 10),
       seed=st.integers(0, 2**31))
def test_a_cleaning_model_is_accepted(tmp_path_factory, floor, rooms, seed):
    out = tmp_path_factory.mktemp("cleaning") / "c.uvm"
    code, stdout, stderr = _run("cleaning", "model", "--floor", floor, "--rooms", rooms,
                                "--seed", seed, "--out", out)
    assert code == 0, stderr
    _accepted(out)


@pytest.mark.slow  # a mixture fit and Algorithm 1 per level: about 7 s of CPU per example
@settings(max_examples=4, derandomize=True, deadline=None, database=None,
          phases=[Phase.explicit, Phase.generate],  # a failure is shown, not shrunk for minutes
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(robot=st.sampled_from(["robot.toml", "robot_smooth.toml", "robot_fig1.toml"]),
       seed=st.integers(0, 2**31), samples=st.integers(20, 200),
       components=st.integers(1, 4))
def test_a_uv_model_is_accepted_with_its_library(tmp_path_factory, robot, seed, samples,
                                                 components):
    """`uv generate` (the model and `--library-out`): the checker accepts the model, which
    includes the library, and its tasks are the logged locations, each on the map."""
    folder = tmp_path_factory.mktemp("uv")
    out, library = folder / "u.uvm", folder / "u_library.uvm"
    code, stdout, stderr = _run(
        "uv", "generate", "--robot", REPO / "models" / robot, "--amcl",
        REPO / "models" / "amcl_samples.csv", "--map", REPO / "models" / "uv_tiny.uvm",
        "--out", out, "--library-out", library, "--seed", seed, "--samples", samples,
        "--max-components", components, "-q")
    assert code == 0, stderr
    mission = check_program(parse_file(out), str(out))
    logged = {line.split(",")[0] for line in
              (REPO / "models" / "amcl_samples.csv").read_text().splitlines()[1:]}
    assert {mission.nodes[t.node].name for t in mission.tasks} == logged
    # The library is the model's own declarations: the model with them replaced by an
    # include of the library reads back to the same tasks and distributions.
    declarations = "\n".join(line for line in library.read_text().splitlines()
                             if line and not line.startswith("//"))
    body = "\n".join(line for line in out.read_text().splitlines()
                     if line and not line.startswith("//"))
    assert declarations in body
    stitched = folder / "stitched.uvm"
    stitched.write_text(body.replace(declarations, f'include "{library.name}";'))
    again = check_program(parse_file(stitched), str(stitched))
    assert [(t.node, t.difficulty) for t in again.tasks] == \
        [(t.node, t.difficulty) for t in mission.tasks]


def test_a_map_whose_travel_times_the_checker_refuses_is_not_written(tmp_path):
    # 4e12 m at 0.5 m/s: a 13-digit travel time, more than 10^7 steps of 5 s.
    source = tmp_path / "site.yaml"
    source.write_text(_legacy_map([0.0, 4e12], [0.0, 0.0]))
    out = tmp_path / "g.uvm"
    code, stdout, stderr = _run("maps", "import", source, "--out", out, "--tasks", "n1")
    _refused(code, stdout, stderr, out)
    assert stderr == (f"uvcheck: error: {out}: not written: uvcheck would refuse the model "
                      f"made from these inputs ({out}:50:19: duration too long: more than "
                      "10^7 time steps)\n")


TWO_SHELVES = """model "two" { time_step = 5 s; }
difficulty d { easy, hard }
service uv {
  level L1 reward 10;
  level L2 reward 5;
  duration loglinear (1, 2) { easy: {10 s: 1}; hard: {20 s: 0.5, 30 s: 0.5}; }
}
map {
  node base; node a; node b;
  start base;
  task a uv difficulty {easy: 0.5, hard: 0.5};
  task b uv difficulty {easy: 0.2, hard: 0.8};
  edge base -- a : 10 s; edge a -- b : {5 s: 0.5, 15 s: 0.5}; edge b -- base : 20 s;
}
"""


@settings(max_examples=20, derandomize=True, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(variant=st.sampled_from(["I-AD-FN", "I-ST-FN", "I-ND-FN", "S-AD-FN", "I-AD-TSP",
                                "I-ST-TSP"]),
       steps=st.integers(0, 16), suffix=st.sampled_from([".csv", ".json"]))
def test_a_written_policy_file_reads_back_to_the_same_decisions(tmp_path_factory, variant,
                                                                steps, suffix):
    from uvcheck.api import load
    from uvcheck.compiler.variants import Variant
    from uvcheck.engine import policy as pol
    from uvcheck.execution.policies import optimal_policy
    from uvcheck.execution.policy_file import load_policy
    from uvcheck.outputs import write_policy
    folder = tmp_path_factory.mktemp("policy")
    (folder / "m.uvm").write_text(TWO_SHELVES)
    mission = load(folder / "m.uvm")
    policy = optimal_policy(mission, steps, Variant.parse(variant))
    path = folder / f"p{suffix}"
    write_policy(path, policy)
    loaded = load_policy(path).bind(mission)
    assert loaded.value == policy.value  # the value's text reads back to the same float
    for tau, configs in pol.reachable_under(policy.compiled.mdp, policy.table.choice_at):
        assert (loaded.table.choice[tau, configs] == policy.table.choice[tau, configs]).all()
