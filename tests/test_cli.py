"""The command line as a user meets it: values printed, errors one line with exit code 2."""
from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck.cli import main

ONE = """model "one" { time_step = 5 s; horizon = 30 s; }
difficulty d { easy, hard }
service uv {
  level L1 reward 10;
  level L2 reward 4;
  duration loglinear (1, 2) { easy: {10 s: 1}; hard: {20 s: 0.5, 30 s: 0.5}; }
}
map { node base; node shelf; start base;
      task shelf uv difficulty {easy: 0.5, hard: 0.5}; edge base -- shelf : 10 s; }
"""


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def test_main_job_prints_the_value_and_sizes(write_model):
    result = run(write_model(ONE))
    assert result.exit_code == 0, result.output
    assert "horizon     30 s = 6 steps of 5 s" in result.output
    assert re.search(r"^max_reward +8\.5 +R\{\"reward\"\}max=\? \[ F \"end\" \]$", result.output,
                     re.M)  # hand-computed in test_hand_computed.py


def test_json_and_ad_hoc_properties(write_model):
    path = write_model(ONE + 'label "l2" = level shelf >= L2;\n')
    result = run(path, "--horizon", "40s", "--json", "-p", 'Pmax=? [ F "l2" ]',
                 "-p", 'Rmax=? [ F "end" ]')
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["horizon_steps"] == 8
    assert data["values"]['Rmax=? [ F "end" ]'] == pytest.approx(12.0)
    # P(reach level 2 by τ=8): easy first (2 steps) then easy/hard step: .5·(.5 + .5·.5)
    # + hard first (4 steps, p .5, at τ=6) then easy: .5·.5·.5 → .375 + .125 = .5
    assert data["values"]['Pmax=? [ F "l2" ]'] == pytest.approx(0.5)
    assert set(data["timings_seconds"]) >= {"parse", "build", "solve"}


def test_export_prism_writes_model_and_properties(write_model, tmp_path):
    out = tmp_path / "one.prism"
    result = run(write_model(ONE), "--export-prism", out)
    assert result.exit_code == 0, result.output
    assert out.read_text().startswith("// one: I-AD-FN")
    assert '"max_reward": R{"reward"}max=? [ F done ]' in out.with_suffix(".props").read_text()


@pytest.mark.parametrize("args, message", [
    (["{model}", "--horizon", "0"], "horizon '0' must be a positive time"),
    (["{model}", "--horizon", "-5min"], "horizon '-5min' is not a time"),
    (["{model}", "--horizon", "ten"], "horizon 'ten' is not a time"),
    (["{model}", "--horizon", "5 parsecs"], "horizon '5 parsecs' is not a time"),
    (["{model}", "--model", "X-Y-Z"], "unknown model variant 'X-Y-Z'"),
    (["{model}", "-p", "Pmax=? [ F \"nope\" ]"], "unknown label 'nope'"),
    (["{missing}"], "no such file"),
    (["{folder}"], "is a directory"),
    (["{binary}"], "is a binary file"),
    (["{broken}"], "broken.uvm:1:7: unexpected '{', expected"),
])
def test_bad_input_is_one_line_exit_2_no_traceback(write_model, tmp_path, args, message):
    paths = {"model": write_model(ONE), "missing": tmp_path / "missing.uvm",
             "folder": tmp_path, "binary": write_model("x\x00y", "bin.uvm"),
             "broken": write_model("model { }", "broken.uvm")}
    paths["binary"].write_bytes(b"\x00\x01\x02")
    argv = [a.format(**paths) for a in args]
    # The installed console script, as a user runs it (not the source folder).
    script = Path(sys.executable).with_name("uvcheck")
    proc = subprocess.run([str(script), *argv], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert message in lines[0]


def test_help_teaches_by_example():
    result = run("check", "--help")
    assert result.exit_code == 0
    assert "uvcheck models/uv_tiny.uvm --horizon 10min" in result.output


def test_memory_guard_stops_before_building_and_names_a_model_that_fits(models):
    result = run(models / "uv_tiny.uvm", "--horizon", "10min", "--max-memory", "60MB")
    assert result.exit_code == 2
    assert ("the exploration met 59,543 reachable configurations by step 104, which need "
            "about 61 MB, more than the memory budget of 60 MB") in result.output
    assert "a simpler model that fits: I-AD-TSP" in result.output
    assert "or a horizon of at most 103 steps (515 s)" in result.output
    dense = run(models / "uv_tiny.uvm", "--horizon", "10min", "--max-memory", "100MB",
                "--layout", "dense")
    assert "needs about 0.27 GB, more than the memory budget of 0.10 GB" in dense.output
    assert "a simpler model that fits: I-ND-FN" in dense.output


def test_tsp_variant_shows_its_tour_and_marks_what_it_cannot_answer(models):
    result = run(models / "uv_tiny.uvm", "--horizon", "10min", "--model", "I-AD-TSP",
                 "--show-tour")
    assert result.exit_code == 0, result.output
    assert "tour        base -> shelf1 -> shelf2 -> shelf3 -> shelf6 -> shelf5 -> shelf4" \
        in result.output
    assert re.search(r"^p_all_treated +n/a ", result.output, re.M)
    assert re.search(r"^max_reward +763\.24155", result.output, re.M)  # Storm: test_fixed_tour


def test_python_dash_m_is_the_command(write_model):
    proc = subprocess.run([sys.executable, "-m", "uvcheck", str(write_model(ONE))],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert re.search(r"^max_reward +8\.5 ", proc.stdout, re.M)
    missing = subprocess.run([sys.executable, "-m", "uvcheck", "missing.uvm"],
                             capture_output=True, text=True)
    assert (missing.returncode, missing.stderr) == (2, "missing.uvm: no such file\n")


def test_help_imports_neither_the_solvers_nor_the_domains():
    code = ("import sys; from click.testing import CliRunner; from uvcheck.cli import main; "
            "r = CliRunner().invoke(main, ['--help']); assert r.exit_code == 0, r.output; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in "
            "('numpy', 'scipy', 'lark', 'networkx', 'matplotlib') or m.startswith('uvcheck.')))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "['uvcheck.cli', 'uvcheck.errors']"


def test_help_lists_the_lazy_groups_with_their_own_help():
    import importlib

    from uvcheck.cli import _LAZY_GROUPS
    for module, attribute, short_help in _LAZY_GROUPS.values():
        group = getattr(importlib.import_module(module), attribute)
        assert group.get_short_help_str(1000) == short_help


@pytest.mark.parametrize("width", [60, 80, 120])
def test_the_lazy_groups_short_help_is_what_click_makes_of_the_groups_own(width):
    """The command list shortens each lazy group's help as click shortens the imported
    group's own (at a narrow width too, where it is cut), and no deprecated click helper is
    called for it."""
    import importlib
    import warnings

    import click

    from uvcheck.cli import _LAZY_GROUPS
    ctx = click.Context(main, info_name="uvcheck")
    formatter = click.HelpFormatter(width=width)
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        main.format_commands(ctx, formatter)
    rows = dict(line.split(None, 1) for line in formatter.getvalue().splitlines()[1:])
    limit = width - 6 - max(len(name) for name in main.list_commands(ctx))
    for name, (module, attribute, _) in _LAZY_GROUPS.items():
        group = getattr(importlib.import_module(module), attribute)
        assert rows[name].strip() == group.get_short_help_str(limit)


def test_every_command_fails_the_same_way(write_model, tmp_path):
    path = write_model(ONE)
    for args in (["check", path, "--horizon", "ten"], ["policy", path, "--horizon", "ten",
                                                        "--out", tmp_path / "p.csv"],
                 ["simulate", path, "--horizon", "ten"], ["experiment", "table1", "--runs", "1"]):
        result = CliRunner().invoke(main, [str(a) for a in args])
        assert result.exit_code == 2 and result.stdout == "", result.output
        assert result.stderr.startswith("uvcheck: error: ") and result.stderr.count("\n") == 1


def test_the_api_exports_a_job_and_solves_exactly(write_model, tmp_path):
    from fractions import Fraction

    from uvcheck import api, outputs
    path = write_model(ONE)
    result = api.check(path, exact=True)
    assert result.exact_values == {"max_reward": Fraction(17, 2)}
    from_result = outputs.write_prism(result, tmp_path / "a.prism")
    from_job = outputs.write_prism(api.prepare(path), tmp_path / "b.prism")
    assert [p.name for p in from_result] == ["a.prism", "a.props"]
    assert [p.read_text() for p in from_result] == [p.read_text() for p in from_job]


def test_export_prism_needs_no_build(tmp_path):
    """The export is text: written before the build, so a model too large to build (here:
    the dense layout beyond a small budget) is still exported, then stops at the guard."""
    models = Path(__file__).resolve().parent.parent / "models"
    out = tmp_path / "big.prism"
    result = CliRunner().invoke(main, [str(models / "uv_tiny.uvm"), "-T", "10min", "-q",
                                       "--layout", "dense", "--max-memory", "10MB",
                                       "--export-prism", str(out)])
    assert result.exit_code == 2 and "more than the memory budget" in result.stderr
    assert "const int H = 120;" in out.read_text()
    assert 'R{"reward"}max=? [ F done ]' in out.with_suffix(".props").read_text()


# ---- what a new user meets in the first hour -------------------------------------------------
def test_a_horizon_shorter_than_one_step_warns_and_still_answers(write_model):
    """3 s at a 5 s step is 0 steps: the values (nothing can happen: 0 reward) come with a
    warning on stderr instead of a row of zeros without a word."""
    result = CliRunner().invoke(main, [str(write_model(ONE)), "--horizon", "3s", "-q"])
    assert result.exit_code == 0, result.output
    assert result.stderr == ("uvcheck: warning: a horizon of 3 s is shorter than one time step "
                             "(5 s): 0 steps, so nothing can happen and every value is the one "
                             "at the start\n")
    assert "horizon     3 s = 0 steps of 5 s" in result.stdout
    assert re.search(r"^max_reward +0 ", result.stdout, re.M)
    one_step = CliRunner().invoke(main, [str(write_model(ONE)), "--horizon", "5s", "-q"])
    assert one_step.exit_code == 0 and one_step.stderr == ""


@pytest.mark.parametrize("verb", [("policy", "--out", "p.csv"), ("simulate", "--runs", "3")],
                         ids=lambda verb: verb[0])
def test_policy_and_simulate_warn_of_a_horizon_shorter_than_one_step(write_model, tmp_path,
                                                                     verb):
    model = str(write_model(ONE))
    command, option, value = verb
    args = [command, model, "--horizon", "3s", option, str(tmp_path / value) if
            command == "policy" else value]
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    assert "uvcheck: warning: a horizon of 3 s is shorter than one time step" in result.stderr


def test_too_few_alpha_fractions_name_the_levels(write_model):
    result = CliRunner().invoke(main, [str(write_model(ONE)), "--alpha", "1"])
    assert (result.exit_code, result.stdout) == (2, "")
    assert result.stderr == ("uvcheck: error: alpha 1 gives 1 fraction but the service uv has "
                             "2 levels (L1, L2): give one fraction per level, e.g. 1,0\n")
    assert CliRunner().invoke(main, [str(write_model(ONE)), "--alpha", "1,0", "-q"]
                              ).exit_code == 0


@pytest.mark.parametrize("budget", [1e6, 2e6, 7.3e7, 1e8, 4e9, 1.2e12])
@pytest.mark.parametrize("over", [1.0000001, 1.0004, 1.004, 1.04, 1.4, 3.0])
def test_a_need_over_the_budget_reads_larger_than_it(budget, over):
    """`needs about 1 MB, more than the memory budget of 1 MB` read as nonsense: the two
    sizes are written with enough digits that the need reads larger."""
    from uvcheck.resources import over_budget_texts
    need_text, budget_given = over_budget_texts(budget * over, budget)
    units = {"MB": 1e6, "GB": 1e9, "TB": 1e12}

    def size(text: str) -> float:
        number, unit = text.removeprefix("about ").split()
        return float(number.replace(",", "")) * units[unit]
    assert need_text.startswith("about ") and size(need_text) > size(budget_given), \
        (need_text, budget_given)


def test_a_need_just_over_a_small_budget_on_the_command_line(write_model):
    """The guard's message at a budget of 1 MB: not `about 1 MB, more than ... 1 MB` (130,000
    steps of the one-shelf model are estimated at about 1.2 MB)."""
    result = CliRunner().invoke(main, [str(write_model(ONE)), "--horizon", "650000s",
                                       "--max-memory", "1MB", "--layout", "dense"])
    assert result.exit_code == 2, result.output
    need, budget = re.search(r"needs about ([\d.]+) MB, more than the memory budget of "
                             r"([\d.]+) MB", result.stderr).groups()
    assert float(need) > float(budget), result.stderr


def _commands(command=None, path=("uvcheck",), parent=None):
    """(path, command, its --help text) for every command and group of uvcheck."""
    import click
    command = command or main
    ctx = click.Context(command, info_name=path[-1], parent=parent)
    yield path, command, command.get_help(ctx)
    if isinstance(command, click.Group):
        for name in command.list_commands(ctx):
            yield from _commands(command.get_command(ctx, name), (*path, name), ctx)


def _examples(help_text: str) -> list[list[str]]:
    """The example command lines of a --help text (continuation lines joined), as argv."""
    import shlex
    lines, examples = help_text.splitlines(), []
    for k, line in enumerate(lines):
        if line.strip().startswith("uvcheck "):
            indent = len(line) - len(line.lstrip())
            text = line
            for more in lines[k + 1:]:
                if len(more) - len(more.lstrip()) <= indent or not more.strip():
                    break
                text += " " + more.strip()
            examples.append(shlex.split(text, comments=True)[1:])
    return examples


OUTPUT_OPTIONS = {"--out", "--out-dir", "--library-out", "--plots", "--plot", "--export-prism",
                  "--curve", "--pareto", "--histogram", "--policy-out"}


@pytest.mark.parametrize("path", [" ".join(p) for p, _, _ in _commands()])
def test_every_help_has_examples_that_parse_and_write_no_shipped_file(path, monkeypatch):
    """Every --help shows at least one example; each is a command line the command accepts
    (its options exist, its input files are shipped), and none writes into models/."""
    import click
    monkeypatch.chdir(Path(__file__).resolve().parent.parent)  # the examples' paths
    help_text = next(text for p, _, text in _commands() if " ".join(p) == path)
    examples = _examples(help_text)
    assert examples, f"{path} --help has no example"
    for argv in examples:
        for option, value in zip(argv, argv[1:]):
            if option in OUTPUT_OPTIONS:
                assert not value.startswith("models/"), (path, argv)
        command, ctx, rest = main, click.Context(main, info_name="uvcheck"), list(argv)
        if rest[0] not in main.list_commands(ctx):
            rest.insert(0, "check")  # `uvcheck MODEL ...` is check
        while isinstance(command, click.Group):
            name, command, rest = command.resolve_command(ctx, rest)
            if isinstance(command, click.Group):
                ctx = click.Context(command, info_name=name, parent=ctx)
        command.make_context(name, list(rest), parent=ctx)  # a usage error raises
