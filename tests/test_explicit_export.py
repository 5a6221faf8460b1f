"""--export-explicit: Storm loads the DRN, PRISM-explicit and UMB files of the MDP uvcheck
solves, with the same state, choice and transition counts, and its own model checker gives
uvcheck's values for every property (bounded and unbounded, reachability and reward) from
the exported labels and formulas; the exported scheduler, applied in Storm, attains them."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from uvcheck.api import check
from uvcheck.cli import main

stormpy = pytest.importorskip("stormpy")

# The shipped properties of uv_tiny and bounded ones: time-bounded reachability through
# the time in the states, the reward earned by a time, an until and a globally.
BOUNDED = ('Pmax=? [ F<=50 s level shelf1 >= D90 ]', 'R{"reward"}max=? [ C<=60 s ]',
           'Pmax=? [ F[30 s, 55 s] at shelf4 ]', 'Pmax=? [ !at shelf1 U<=45 s at shelf2 ]',
           'Pmin=? [ G<=50 s !(level shelf4 >= D90) ]', 'Pmax=? [ F<=40 s "end" ]')
TOUR_PROPERTIES = ('R{"reward"}max=? [ F "end" ]', 'R{"reward"}max=? [ C<=90 s ]',
                   'Pmax=? [ F<=60 s at shelf2 ]', 'Pmax=? [ F<=60 s "home" ]')


def _storm_values(model, formulas: dict[str, str]) -> dict[str, float]:
    values = {}
    for name, text in formulas.items():
        formula = stormpy.parse_properties(text)[0]
        outcome = stormpy.model_checking(model, formula, only_initial_states=True)
        values[name] = outcome.get_value(model.initial_states[0])
    return values


def _formulas(props_path) -> dict[str, str]:
    lines = props_path.read_text().splitlines()
    return {lines[i][3:]: lines[i + 1] for i in range(0, len(lines), 2)}


def _export(tmp_path, model, horizon, fmt, name, props=(), variant=None):
    args = [str(model), "--horizon", horizon, "--json", "--export-explicit", fmt,
            str(tmp_path / name), "--export-scheduler", str(tmp_path / "sched.json")]
    for p in props:
        args += ["-p", p]
    if variant:
        args += ["--model", variant]
    run = CliRunner().invoke(main, args)
    assert run.exit_code == 0, run.output
    return json.loads(run.stdout), run.stderr


def _load(tmp_path, fmt, name):
    path = tmp_path / name
    if fmt == "drn":
        options = stormpy.io.DirectEncodingParserOptions()
        options.build_choice_labeling = True
        return stormpy.build_model_from_drn(str(path), options=options)
    if fmt == "umb":
        return stormpy.build_model_from_umb(str(path))
    return None


def _check_against_storm(tmp_path, model, result, formulas):
    assert (model.nr_states, model.nr_choices, model.nr_transitions) == \
        (result["states"], result["choices"], result["transitions"])
    storm = _storm_values(model, formulas)
    for name, value in result["values"].items():
        if name in formulas:
            assert storm[name] == pytest.approx(value, rel=1e-9, abs=1e-12), name
    return storm


CASES = [("uv_tiny.uvm", "1min", None, ()), ("uv_tiny.uvm", "2min", None, BOUNDED),
         ("uv_tiny.uvm", "3min", None, ()),
         ("uv_tiny.uvm", "3min", "I-AD-TSP", TOUR_PROPERTIES),
         ("uv_tiny_fc.uvm", "2min", "S-ST-TSP", TOUR_PROPERTIES)]


@pytest.mark.parametrize("fmt", ["drn", "umb"])
@pytest.mark.parametrize("case, horizon, variant, props", CASES)
def test_storm_loads_the_export_with_uvchecks_counts_and_values(tmp_path, models, fmt, case,
                                                                horizon, variant, props):
    result, stderr = _export(tmp_path, models / case, horizon, fmt, f"m.{fmt}", props, variant)
    assert f"wrote {tmp_path / f'm.{fmt}'}" in stderr
    formulas = _formulas(tmp_path / "m.props")
    assert set(formulas) == set(result["values"]) - set(result["not_applicable"])
    model = _load(tmp_path, fmt, f"m.{fmt}")
    _check_against_storm(tmp_path, model, result, formulas)
    if fmt == "umb":  # Storm reads the valuations back: the DRN's comment line, state 1
        drn = tmp_path / "m.drn"
        _export(tmp_path, models / case, horizon, "drn", "m.drn", props, variant)
        comment = drn.read_text().split("\nstate 1", 1)[1].splitlines()[1]
        assert model.state_valuations.to_string(1).replace("\t", " ") == comment[2:]
    if fmt == "drn":  # the choices carry the model's action names
        assert model.choice_labeling.get_labels_of_choice(0) <= {"stop", "observe"} or \
            next(iter(model.choice_labeling.get_labels_of_choice(0))).startswith("move_")


@pytest.mark.parametrize("case, horizon, variant, props", CASES[:2] + CASES[3:4])
def test_the_scheduler_applied_in_storm_attains_the_optimum(tmp_path, models, case, horizon,
                                                            variant, props):
    result, _ = _export(tmp_path, models / case, horizon, "drn", "m.drn", props, variant)
    model = _load(tmp_path, "drn", "m.drn")
    schedulers = json.loads((tmp_path / "sched.json").read_text())["schedulers"]
    for name, scheduler in schedulers.items():
        chosen = np.array([entry["c"][0]["index"] for entry in scheduler["choices"]])
        assert len(chosen) == model.nr_states
        actions = stormpy.datastructures.BitVector(model.nr_choices, chosen.tolist())
        states = stormpy.datastructures.BitVector(model.nr_states, True)
        induced = stormpy.transformations.build_submodel(model, states, actions).model
        assert induced.nr_choices == induced.nr_states  # one choice per state: a chain
        value = _storm_values(induced, {name: scheduler["formula"]})[name]
        assert value == pytest.approx(result["values"][name], rel=1e-9, abs=1e-12), name
        assert scheduler["value"] == pytest.approx(result["values"][name], rel=1e-12)


# a mission whose start carries a task (the first state draws its difficulty)
START_AT_TASK = (Path(__file__).parent / "data" / "start_at_task.uvm").read_text() + """\
property "r" = Rmax=? [ F "end" ];
property "home" = Pmax=? [ F<=60 s "home" ];
property "bad_a" = Pmax=? [ F<=50 s at a & difficulty = bad ];
property "stay" = Pmin=? [ G<=40 s !(level dock >= D99) ];
"""


@pytest.mark.parametrize("fmt", ["drn", "umb"])
def test_a_start_that_draws_its_difficulty_and_a_home_end_state(tmp_path, write_model, fmt):
    """The first state draws the start's difficulty (`observe`, no difficulty yet); the
    home end state is the last, with its own label and valuation."""
    result, _ = _export(tmp_path, write_model(START_AT_TASK), "100s", fmt, f"m.{fmt}")
    model = _load(tmp_path, fmt, f"m.{fmt}")
    _check_against_storm(tmp_path, model, result, _formulas(tmp_path / "m.props"))
    if fmt == "umb":
        text = model.state_valuations.to_string(0).replace("\t", " ")
        assert "node=0 & difficulty=-1 &" in text and "time=0" in text
        last = model.state_valuations.to_string(model.nr_states - 1).replace("\t", " ")
        assert "done=1 & home=1" in last
        assert {"end", "home"} <= set(model.labeling.get_labels_of_state(model.nr_states - 1))


def test_prism_explicit_files_load_in_storm_with_the_same_values(tmp_path, models):
    result, stderr = _export(tmp_path, models / "uv_tiny.uvm", "2min", "prism", "m", BOUNDED)
    written = [line.split(" ", 1)[1] for line in stderr.splitlines() if line.startswith("wrote")]
    assert [p.rsplit("/", 1)[1] for p in written] == \
        ["m.tra", "m.sta", "m.lab", "m.reward.trew", "m.treated.trew", "m.reward_by_12.trew",
         "m.props", "sched.json"]
    formulas = _formulas(tmp_path / "m.props")
    _storm_dialect(tmp_path, ["m.tra", "m.reward.trew", "m.treated.trew", "m.reward_by_12.trew"],
                   "m.lab")
    for reward in ("reward", "treated", "reward_by_12"):
        model = stormpy.build_model_from_explicit(
            str(tmp_path / "storm.m.tra"), str(tmp_path / "storm.m.lab"),
            transition_rewards=str(tmp_path / f"storm.m.{reward}.trew"))
        uses = {n.split(" (rewards: ")[0]: f for n, f in formulas.items()
                if not f.startswith("R") or n.endswith(f"m.{reward}.trew)")}
        _check_against_storm(tmp_path, model, result, uses)
    sta = (tmp_path / "m.sta").read_text().splitlines()
    assert sta[0] == "(node,difficulty,level_shelf1,level_shelf2,level_shelf3,level_shelf4," \
        "level_shelf5,level_shelf6,time,done)"
    assert len(sta) == result["states"] + 1


def _storm_dialect(folder, tables, labels) -> None:
    """Storm's explicit input is PRISM's with another head: the model type instead of the
    counts, and labels declared between #DECLARATION and #END (no quotes, no numbers)."""
    for name in tables:
        rows = (folder / name).read_text().splitlines()[1:]
        (folder / f"storm.{name}").write_text("mdp\n" + "\n".join(rows) + "\n")
    head, *rows = (folder / labels).read_text().splitlines()
    names = {pair.split("=")[0]: pair.split("=")[1].strip('"') for pair in head.split()}
    lines = ["#DECLARATION", " ".join(names.values()), "#END"]
    lines += [f"{row.split(':')[0]} " + " ".join(names[i] for i in row.split(":")[1].split())
              for row in rows]
    (folder / f"storm.{labels}").write_text("\n".join(lines) + "\n")


def test_valuations_name_the_state_as_the_model_does(tmp_path, models):
    """The export's valuations are the (time, configuration) of each state: the initial
    state is at base at time 0; every state's time is the step it was reached at."""
    from uvcheck.api import prepare
    from uvcheck.explicit_export import explicit_export
    job = prepare(models / "uv_tiny.uvm", horizon="1min")
    export = explicit_export(job.build(), job.properties)
    values, flat = export.file.valuations, export.flat
    assert values["node"][flat.initial] == 0 and values["time"][flat.initial] == 0
    running = flat.config >= 0
    assert (values["time"][running] == flat.time[running]).all()
    ends = values["done"] == 1
    assert ends.sum() == 1 and (values["node"][ends] == -1).all()
    # Arriving at shelf1 from base at 20 s or 30 s: the state says so.
    at_shelf1 = values["node"] == 1
    assert set(values["time"][at_shelf1 & (values["level_shelf1"] == 0)]) >= {4, 6}


def test_bad_requests_fail_in_one_line_and_write_nothing(tmp_path, models):
    runner = CliRunner()
    model = str(models / "uv_tiny.uvm")
    cases = [
        (["--export-scheduler", str(tmp_path / "s.json")], "needs --export-explicit"),
        (["--export-explicit", "drn", str(tmp_path / "m.drn"), "--export-scheduler",
          str(tmp_path / "s.csv")], "writes a .json file"),
        (["--export-explicit", "drn", model], f"it is the input {model}"),
        (["--export-explicit", "drn", str(models / "uv_tiny_service.uvm")],
         "it is the input"),  # a file the model includes
        (["--export-explicit", "drn", str(tmp_path / "no" / "m.drn")], "cannot write"),
    ]
    for extra, message in cases:
        run = runner.invoke(main, [model, "--horizon", "1min", *extra])
        assert run.exit_code == 2, run.output
        assert message in run.stderr and len(run.stderr.strip().splitlines()) == 1
    run = runner.invoke(main, [model, "--horizon", "1min", "--export-explicit", "xml", "m"])
    assert run.exit_code == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_export_is_the_same_for_the_api(models, tmp_path):
    """The files depend on nothing but the checked result (one way to make them)."""
    from uvcheck.explicit_export import export_checked
    result = check(models / "uv_tiny.uvm", horizon="1min")
    first = export_checked(result, "drn", tmp_path / "a.drn")
    again = export_checked(result, "drn", tmp_path / "b.drn")
    assert first[0].read_text() == again[0].read_text()


def test_a_file_written_in_pieces_is_whole_or_absent(tmp_path):
    """The writers stream their blocks to the temporary file: a failure half-way leaves
    neither the target nor the temporary file; an old target stays as it was."""
    from uvcheck.files import write_atomic

    def pieces():
        yield b"state 0 init\n"
        raise ValueError("stopped half-way")
    target = tmp_path / "m.drn"
    with pytest.raises(ValueError):
        write_atomic(target, pieces())
    assert list(tmp_path.iterdir()) == []
    target.write_text("old\n")
    with pytest.raises(ValueError):
        write_atomic(target, pieces())
    assert [p.name for p in tmp_path.iterdir()] == ["m.drn"] and target.read_text() == "old\n"
    write_atomic(target, iter([b"state 0", " init\n"]))
    assert target.read_text() == "state 0 init\n"


def test_properties_whose_names_meet_get_labels_of_their_own(write_model, tmp_path):
    from uvcheck.api import prepare
    from uvcheck.explicit_export import explicit_export
    text = START_AT_TASK + ('property "a b" = Pmax=? [ F<=30 s at a ];\n'
                            'property "a-b" = Pmax=? [ F at a ];\n'
                            'property "end" = Pmax=? [ F at dock ];\n')
    job = prepare(write_model(text), horizon="100s")
    export = explicit_export(job.build(), job.properties)
    assert export.formulas["a b"] == 'Pmax=? [ "a_b_safe" U "a_b" ]'
    assert export.formulas["a-b"] == 'Pmax=? [ F "a_b_" ]'
    assert export.formulas["end"] == 'Pmax=? [ F "end_" ]'
    assert export.file.labels["end"].sum() == 2  # the built-in one: both end states
