"""`uvcheck uv generate`: the written model and library, their errors, and that the core
solves them."""

from functools import cache
from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck.cli import main
from uvcheck.uv import build_library, load_amcl_csv, load_setup

MODELS = Path(__file__).resolve().parents[1] / "models"
SHELVES = [f"shelf{i}" for i in range(1, 7)]
NODES = "".join(f"  node {name} at ({i}, 1.5);\n" for i, name in enumerate(SHELVES, start=1))
# A map as shipped maps are: its own header, include and tasks (replaced by the generated
# ones), undirected, one-way and probabilistic edges, a node without samples (dock).
MAP = ('model "map" { time_step = 5 s; horizon = 10 min; }\n'
       'include "map_service.uvm";\n'
       "map {\n  node base at (0, 0);\n  node dock at (-2.25, 0.1);\n" + NODES +
       "  start base;\n  task shelf1 uv difficulty hand_shelf1;\n"
       "  edge base -- shelf1 : {20 s: 0.8, 30 s: 0.2};\n"
       "  edge base -- dock : 12.5 s;\n"
       "  edge dock -> shelf4 : 1 min;\n"
       "  edge shelf4 -> dock : 45 s;\n" +
       "".join(f"  edge {a} -- {b} : 15 s;\n" for a, b in zip(SHELVES, SHELVES[1:])) +
       "  edge shelf6 -> base : {25 s: 0.7, 35 s: 0.3};\n"
       "}\nplanner { model = S-ST-TSP; }\n")
SERVICE = """difficulty localisation { low, medium, high }
service uv {
  level D90 reward 100;
  duration loglinear (1) { low: 60 s; medium: 60 s; high: 60 s; }
}
distribution hand_shelf1 = {low: 1};
"""


def run(*args):
    # through the main command, whose one handler prints every error as one line, exit 2
    return CliRunner().invoke(main, ["uv", "generate", *map(str, args)])


def generate_args(folder, out, samples=200, amcl=MODELS / "amcl_samples.csv"):
    # K <= 4 keeps the run short; the true K = 3 is still inside the range.
    return ("--robot", MODELS / "robot.toml", "--amcl", amcl, "--map", folder / "map.uvm",
            "--out", out, "--seed", 1, "--samples", samples, "--max-components", 4)


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    path = tmp_path_factory.mktemp("uv")
    (path / "map.uvm").write_text(MAP)
    (path / "map_service.uvm").write_text(SERVICE)
    return path


@pytest.fixture(scope="module")
def generated(folder):
    result = run(*generate_args(folder, folder / "uv_model.uvm"),
                 "--library-out", folder / "uv_distributions.uvm")
    assert result.exit_code == 0, result.output
    return folder / "uv_model.uvm", folder / "uv_distributions.uvm", result.output


@pytest.fixture(scope="module")
def model(generated):
    return generated[0]


@pytest.fixture(scope="module")
def library(generated):
    return generated[1]


@pytest.fixture(scope="module")
def rebuilt():
    """The same run through the Python API."""
    return build_library(load_setup(MODELS / "robot.toml"),
                         load_amcl_csv(MODELS / "amcl_samples.csv"), seed=1, n_samples=200,
                         k_max=4)


def body(text):
    return text.split("\n", 2)[2]  # below the regeneration command, which names the out file


def test_library_declares_levels_service_and_every_location(library):
    text = library.read_text()
    assert "difficulty localisation { low, medium, high }" in text
    assert "service uv {" in text and "duration loglinear (1, 2, 4) {" in text
    for name in SHELVES:
        assert f"distribution difficulty_{name} = {{" in text
    assert "K = 3:" in text and "<- chosen" in text


def test_library_names_no_machine_path(library, model, folder):
    assert str(folder) not in library.read_text()
    assert str(folder) not in model.read_text()


def test_header_names_the_exact_command(library, model, folder):
    for path in (library, model):
        command = path.read_text().splitlines()[1]
        assert command.startswith("//   uvcheck uv generate --robot ")
        assert command.endswith("--map map.uvm --out uv_model.uvm "
                                "--library-out uv_distributions.uvm --seed 1 --samples 200")


def test_model_is_complete_and_solves_at_15min(model):
    api = pytest.importorskip("uvcheck.api", reason="uvcheck.api is not there yet")
    result = api.check(model, horizon="15min")
    mission = result.mission
    assert mission.name == "uv_model"
    assert [mission.nodes[t.node].name for t in mission.tasks] == SHELVES  # not dock
    # S-ST-TSP keeps no per-location levels, so "all_treated" is not answerable there
    assert set(result.values) == {"max_reward"}
    assert set(result.not_applicable) == {"p_all_treated"}
    assert 0 < result.values["max_reward"] <= 6 * 175


def test_model_keeps_the_map(model, folder):
    api = pytest.importorskip("uvcheck.api", reason="uvcheck.api is not there yet")
    original, written = api.load(folder / "map.uvm"), api.load(model)

    def edges(mission):
        names = [n.name for n in mission.nodes]
        return {(names[e.source], names[e.target], e.travel.seconds, e.travel.probs)
                for e in mission.edges}

    assert len(written.edges) == len(original.edges) == 17
    assert edges(written) == edges(original)
    assert written.nodes == original.nodes and written.start == original.start
    assert (written.time_step, written.default_horizon) == (5.0, 600.0)
    assert str(written.variant) == "S-ST-TSP"
    text = model.read_text()
    assert "edge base -- shelf1 : {20 s: 0.8, 30 s: 0.2};" in text
    assert "edge dock -> shelf4 : 60 s;" in text and "edge shelf4 -> dock : 45 s;" in text
    assert "edge base -- dock : 12.5 s;" in text and "node dock at (-2.25, 0.1);" in text
    assert "include" not in text and "hand_shelf1" not in text
    # "home" is the built-in label (the mission ended by a stop at the start node).
    assert 'label "home"' not in text


def test_model_and_library_share_the_declarations(model, library):
    declarations = library.read_text().split("\n\n", 1)[1]  # below the header comment
    assert declarations.startswith("difficulty localisation") and declarations in model.read_text()


def test_map_that_does_not_load_is_one_line_exit_2(tmp_path):
    (tmp_path / "map.uvm").write_text("map {\n  node base;\n  start base;\n}\n")
    result = run(*generate_args(tmp_path, tmp_path / "out.uvm"))
    assert result.exit_code == 2
    assert result.output.count("\n") == 1
    assert result.output.startswith("uvcheck: error: cannot read the map: ")
    assert "map.uvm:1:1: no model header" in result.output
    assert not (tmp_path / "out.uvm").exists()


def test_same_seed_same_library(library, rebuilt):
    assert body(rebuilt.text) == body(library.read_text())


def test_cli_prints_the_bic_table(generated):
    lines = generated[2].splitlines()
    assert lines[0] == "K  BIC"
    assert [line.split()[0] for line in lines[1:5]] == ["1", "2", "3", "4"]
    assert lines[3].endswith("*") and lines[4][-1].isdigit()


def test_unknown_location_is_one_line_exit_2_and_keeps_the_old_file(folder, tmp_path):
    csv = tmp_path / "log.csv"
    csv.write_text("location,sigma_x,sigma_y,sigma_theta\n" +
                   "".join(f"nowhere,0.0{i % 9 + 1},0.02,0.01\n" for i in range(20)))
    out = tmp_path / "lib.uvm"
    out.write_text("// old\n")
    result = run(*generate_args(folder, out, amcl=csv))
    assert result.exit_code == 2
    assert result.output.strip() == "uvcheck: error: location(s) not in map.uvm: nowhere"
    assert out.read_text() == "// old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lib.uvm", "log.csv"]


@pytest.mark.parametrize("library_out", [False, True])
def test_missing_output_folder_is_exit_2_before_any_work(folder, tmp_path, library_out):
    if library_out:
        result = run(*generate_args(folder, tmp_path / "model.uvm"),
                     "--library-out", tmp_path / "no" / "lib.uvm")
    else:
        result = run(*generate_args(folder, tmp_path / "no" / "lib.uvm"))
    assert result.exit_code == 2
    assert result.output.strip().endswith("lib.uvm: its folder does not exist")
    assert list(tmp_path.iterdir()) == []


def test_bad_robot_file_is_exit_2(folder, tmp_path):
    robot = tmp_path / "robot.toml"
    robot.write_text("[lamp]\npower = 8\n")
    args = list(generate_args(folder, tmp_path / "lib.uvm"))
    args[1] = robot
    result = run(*args)
    assert result.exit_code == 2
    assert "unknown key(s) in [lamp]: power" in result.output
    assert "Traceback" not in result.output


@pytest.mark.slow
def test_plots_are_written(folder, tmp_path):
    args = generate_args(folder, tmp_path / "lib.uvm", samples=30)[:-2]
    result = run(*args, "--max-components", 1, "--plots", tmp_path / "img")
    assert result.exit_code == 0, result.output
    names = sorted(p.name for p in (tmp_path / "img").iterdir())
    assert names == ["uv_difficulty.png", "uv_distance_sweep.png", "uv_durations.png",
                     "uv_heatmap.png"]
    assert all((tmp_path / "img" / n).read_bytes()[:4] == b"\x89PNG" for n in names)


def test_shipped_library_parses():
    parser = pytest.importorskip("uvcheck.compiler.parser", reason="the parser is not there yet")
    program = parser.parse_file(MODELS / "uv_distributions.uvm")
    kinds = [type(d).__name__ for d in program.declarations]
    assert kinds == ["DifficultyDecl", "ServiceDecl"] + ["DistributionDecl"] * 6


def test_shipped_model_solves_at_15min():
    api = pytest.importorskip("uvcheck.api", reason="uvcheck.api is not there yet")
    result = api.check(MODELS / "uv_library.uvm", horizon="15min", count_states=False)
    assert len(result.mission.tasks) == 6
    assert result.values["max_reward"] == pytest.approx(842.565231, abs=1e-6)


def test_shipped_model_and_library_are_one_command():
    model = (MODELS / "uv_library.uvm").read_text().splitlines()
    library = (MODELS / "uv_distributions.uvm").read_text().splitlines()
    assert model[:2] == library[:2]
    assert "--out models/uv_library.uvm --library-out models/uv_distributions.uvm" in model[1]


# ---- solving: the core against an independent dynamic programme on one shelf ------------

STEP_S, TRAVEL_STEPS, HORIZON_S = 5, 4, 280  # a bound at which level 3 often misses
REWARDS, INCREMENTS = (100, 50, 25), (1, 1, 2)  # m = (1, 2, 4): steps 0->1, 1->2, 2->3


def one_shelf_model(folder, library):
    path = folder / "one_shelf.uvm"
    path.write_text(f"""
model "one_shelf" {{ time_step = {STEP_S} s; }}
include "{library.name}";
map {{
  node base at (0, 0);
  node shelf1 at (1, 1);
  start base;
  task shelf1 uv difficulty difficulty_shelf1;
  edge base -- shelf1 : {TRAVEL_STEPS * STEP_S} s;
}}
planner {{ model = I-AD-FN; }}
property "best" = Rmax=? [ F "end" ];
""")
    return path


def expected_reward(durations, difficulty, horizon_steps):
    """Rmax of I-AD-FN on base -- shelf1 by backward recursion, written from the mission model."""
    draws = [{s // STEP_S: c / d.total for s, c in d.counts.items()} for d in durations]
    arrive = [c / sum(difficulty) for c in difficulty]

    @cache
    def value(at_shelf, level, diff, tau):
        def fresh(lvl, t):  # a new difficulty is drawn on arrival and after each service
            return sum(p * value(True, lvl, d, t) for d, p in enumerate(arrive) if p)

        options = [0.0]  # stop
        if tau + TRAVEL_STEPS <= horizon_steps:
            after = tau + TRAVEL_STEPS
            options.append(value(False, level, 0, after) if at_shelf else fresh(level, after))
        if at_shelf and level < 3:
            k = INCREMENTS[level]
            options.append(sum(p * (REWARDS[level] + fresh(level + 1, tau + k * steps))
                               for steps, p in draws[diff].items()
                               if tau + k * steps <= horizon_steps))
        return max(options)

    return value(False, 0, 0, 0)


def test_generated_library_solves_to_the_independent_value(folder, library, rebuilt):
    api = pytest.importorskip("uvcheck.api", reason="uvcheck.api is not there yet")
    lib = rebuilt  # the numbers the file was written from
    result = api.check(one_shelf_model(folder, library), horizon=f"{HORIZON_S}s")
    expected = expected_reward(lib.durations, lib.counts["shelf1"], HORIZON_S // STEP_S)
    assert 150 < expected < 175  # levels 1 and 2 fit, level 3 only with luck
    assert result.values["best"] == pytest.approx(expected, rel=1e-9)


# ---- progress: the long steps of generate and distance report as they go ----------------------
def _phases(reports):
    """{phase: [done, ...]} in the order reported."""
    phases: dict[str, list[int]] = {}
    for name, done, total in reports:
        phases.setdefault(name, []).append(done)
        assert 1 <= done <= total
    return phases


def test_generate_reports_its_progress_and_the_same_model(folder, tmp_path):
    from uvcheck.uv.generate import generate
    reports = []
    quiet = generate(MODELS / "robot.toml", MODELS / "amcl_samples.csv", folder / "map.uvm",
                     tmp_path / "a.uvm", seed=1, samples=50, k_max=2)
    heard = generate(MODELS / "robot.toml", MODELS / "amcl_samples.csv", folder / "map.uvm",
                     tmp_path / "b.uvm", seed=1, samples=50, k_max=2,
                     progress=lambda *r: reports.append(r))
    assert heard.declarations == quiet.declarations  # reporting changes no number
    phases = _phases(reports)
    assert phases["fitting the difficulty mixtures"] == [1, 2]
    levels = len(heard.difficulty.names)
    assert phases["Algorithm 1 by difficulty level"] == list(range(1, levels + 1))


def test_distance_reports_each_distance():
    from uvcheck.uv import distance as dwell
    from uvcheck.uv.robot import load_setup
    setup = load_setup(MODELS / "robot.toml")
    reports = []
    result = dwell.sweep(setup, 0.5, 0.6, 0.05, progress=lambda *r: reports.append(r))
    assert _phases(reports) == {"dose rate by distance": [1, 2, 3]}
    assert list(result.rates) == list(dwell.sweep(setup, 0.5, 0.6, 0.05).rates)


def test_the_progress_bar_draws_on_a_terminal_only(monkeypatch):
    import io
    import sys

    from uvcheck.progress import ProgressBar

    class Terminal(io.StringIO):
        def isatty(self):
            return True
    for terminal, drawn in ((Terminal(), "\rfitting [" + "#" * 30 + "] 3/3 done\n"),
                            (io.StringIO(), "")):
        monkeypatch.setattr(sys, "stderr", terminal)
        bar = ProgressBar(True, "done")
        bar("fitting", 1, 3)  # within its first second: not drawn
        bar("fitting", 3, 3)  # the end of a phase: always drawn
        assert terminal.getvalue() == drawn
