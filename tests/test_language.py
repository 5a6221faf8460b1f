"""The language: valid models parse and check; each kind of bad input gives its located error."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from uvcheck.api import load
from uvcheck.errors import ModelError

DOCS = Path(__file__).resolve().parent.parent / "docs"

ONE_LEVEL_SHELF = (Path(__file__).parent / "data" / "one_level_shelf.uvm").read_text()
BASE = ONE_LEVEL_SHELF


def test_shipped_models_and_the_documented_example_check(models, write_model):
    for name, tasks in [("uv_tiny.uvm", 6), ("uv_tiny_fc.uvm", 6), ("uv_tiny8.uvm", 8)]:
        mission = load(models / name)
        assert len(mission.tasks) == tasks and mission.variant.name == "I-AD-FN"
    example = re.search(r"```\n(// uv_mini.*?)```", (DOCS / "language.md").read_text(), re.S)
    mission = load(write_model(example.group(1)))
    assert mission.services["uv"].durations[(0, 3)][0].seconds == (160.0, 180.0)
    assert [p.name for p in mission.properties] == ["best", "p_treat"]


def test_units_and_rounding_up_to_steps(write_model):
    mission = load(write_model(BASE.replace("10 s;\n}", "0.25 min;\n}")))
    # 15 s at 5 s steps is 3 steps; 16 s would be 4 (rounded up).
    assert mission.edges[0].travel.steps(mission.time_step)[0].tolist() == [3]
    assert mission.edges[0].travel.scaled(16 / 15).steps(5.0)[0].tolist() == [4]


def test_undirected_edges_go_both_ways_and_directed_one(write_model):
    text = BASE.replace("edge base -- shelf : 10 s;", "edge base -> shelf : 10 s;")
    assert [(e.source, e.target) for e in load(write_model(text)).edges] == [(0, 1)]
    assert [(e.source, e.target) for e in load(write_model(BASE)).edges] == [(0, 1), (1, 0)]


def test_include_and_constants(write_model):
    write_model('const R = 7;\ndistribution dd = {easy: 0.25, hard: 0.75};\n', "lib.uvm")
    text = ('include "lib.uvm";\n' + BASE.replace("reward 10", "reward R * 2")
            .replace("{easy: 0.5, hard: 0.5}", "dd"))
    mission = load(write_model(text))
    assert mission.services["uv"].level_rewards == (14.0,)
    assert mission.tasks[0].difficulty == (0.25, 0.75)


def test_unreachable_task_is_a_warning(write_model):
    text = BASE.replace("node shelf;", "node shelf; node far;").replace(
        "edge base", "task far uv difficulty {easy: 1};\n  edge base")
    mission = load(write_model(text))
    assert len(mission.warnings) == 1
    assert re.match(r".*m\.uvm:\d+:\d+: warning: task node 'far' is not reachable",
                    mission.warnings[0])


# (replace this, with that, expected message, line, column) — the error must be exactly here.
BAD = [
    ("node base;", "node base; node base;", "duplicate node 'base'", 8, 19),
    ("start base;", "start dock;", "unknown node 'dock'", 9, 9),
    ("{easy: 0.5, hard: 0.5};\n  edge", "{easy: 0.5, hard: 0.4};\n  edge",
     "probabilities sum to 0.9, expected 1 (within 1e-9)", 10, 28),
    ("{20 s: 0.5, 30 s: 0.5}", "{20 s: 0.5, 30 s: 0.6}", "probabilities sum to 1.1", 5, 51),
    ("10 s;\n}", "2 s;\n}", None, None, None),  # rounds up to 1 step: fine
    ("10 s;\n}", "0 s;\n}", "a duration must be positive", 11, 24),
    ("reward 10", "reward -10", "negative reward -10", 4, 19),
    ("  start base;\n", "", "no start node", 7, 1),
    ("edge base -- shelf", "edge base -- shelf2", "unknown node 'shelf2'", 11, 8),
    ("task shelf uv", "task shelf uvc", "unknown service 'uvc'", 10, 8),
    ("{easy: 0.5, hard: 0.5};\n  edge", "{easy: 0.5, tough: 0.5};\n  edge",
     "unknown difficulty 'tough' (known: easy, hard)", 10, 40),
    ("hard: {20 s: 0.5, 30 s: 0.5}; ", "", "no duration for difficulty hard", 5, 3),
    ("level L1 reward 10;", "level L1 reward 10; level L1 reward 5;",
     "duplicate level 'L1'", 4, 29),
    ("time_step = 5 s;", "time_step = 5 parsecs;", "unexpected 'parsecs', expected", 1, 27),
    ("time_step = 5 s;", "time_step = 5 s", "unexpected '}', expected ';'", 1, 29),
    ("node shelf;", "node shelf", "unexpected 'start', expected", 9, 3),
    ("node shelf;", "node shelf; §", "unexpected character '§'", 8, 26),
    ("reward 10", "reward N", "unknown constant 'N'", 4, 19),
    ("loglinear (1)", "loglinear (1, 2)", "expected 1 multipliers (one per level), found 2", 5, 3),
    ('model "m" { time_step = 5 s; }', 'model "m" { }', "the model header needs 'time_step", 1, 1),
]


@pytest.mark.parametrize("old, new, message, line, column", BAD,
                         ids=[b[2] or "fine" for b in BAD])
def test_bad_input_gives_one_located_error(write_model, old, new, message, line, column):
    assert old in BASE
    path = write_model(BASE.replace(old, new, 1))
    if message is None:
        load(path)
        return
    with pytest.raises(ModelError) as caught:
        load(path)
    text = str(caught.value)
    assert "\n" not in text
    assert text.startswith(f"{path}:{line}:{column}: "), text
    assert message in text


def test_end_of_file_error(write_model):
    path = write_model(BASE + "label \"x\" = at")
    with pytest.raises(ModelError, match=r"m\.uvm:13:13: unexpected end of file, expected a name"):
        load(path)


def test_include_errors_are_located(write_model):
    path = write_model('include "missing.uvm";\n' + BASE)
    with pytest.raises(ModelError, match=r"m\.uvm:1:1: cannot include 'missing.uvm'"):
        load(path)
    write_model('include "self.uvm";\n', "self.uvm")
    with pytest.raises(ModelError, match="include cycle"):
        load(path.parent / "self.uvm")


def test_errors_inside_an_included_file_name_that_file(write_model):
    write_model("const X = ;\n", "lib.uvm")
    with pytest.raises(ModelError, match=r"lib\.uvm:1:11: unexpected ';'"):
        load(write_model('include "lib.uvm";\n' + BASE))


def test_a_utf8_byte_order_mark_is_accepted_and_positions_stay_right(write_model):
    path = write_model(BASE)
    path.write_bytes(b"\xef\xbb\xbf" + BASE.encode())
    assert len(load(path).tasks) == 1
    path.write_bytes(b"\xef\xbb\xbf" + BASE.replace("start base;", "start dock;").encode())
    with pytest.raises(ModelError, match=r"m\.uvm:9:9: unknown node 'dock'"):
        load(path)


def test_queries_and_comparisons_are_enums_that_print_as_written(write_model):
    from uvcheck.api import resolve_properties
    from uvcheck.compiler import model as m
    from uvcheck.vocabulary import Comparison, Direction, QueryKind
    mission = load(write_model(BASE))
    (prop,) = resolve_properties(mission, ('Pmin=? [ F level shelf >= 1 & time < 20 s ]',))
    assert (prop.kind, prop.direction) == (QueryKind.PROBABILITY, Direction.MIN)
    assert f"{prop.kind}{prop.direction}" == "Pmin"
    level, time = prop.target.left, prop.target.right
    assert isinstance(level, m.LevelAtom) and level.op is Comparison.GE
    assert isinstance(time, m.TimeAtom) and time.op is Comparison.LT


@pytest.mark.parametrize("declarations, expected", [
    ("nodeshelf;", "unexpected 'nodeshelf', expected"),
    ("node shelf; startbase;", "unexpected 'startbase', expected"),
])
def test_a_keyword_glued_to_a_name_is_one_word(write_model, declarations, expected):
    """`nodeshelf` is a name, not `node shelf` (it was read as the declaration, exit 0)."""
    with pytest.raises(ModelError, match=expected):
        load(write_model(ONE_LEVEL_SHELF.replace("node shelf;", declarations, 1)))


@pytest.mark.parametrize("formula", ["atbase", "at_base", "levelshelf >= 1", "Ftrue"])
def test_a_formula_keyword_glued_to_a_name_is_refused(formula, write_model):
    """`at_base` was `at _base` ("unknown node '_base'"), `atbase` the node `base` (exit 0)."""
    from uvcheck import api
    path = write_model(ONE_LEVEL_SHELF)
    path_formula = formula if formula.startswith("F") else f"F {formula}"
    with pytest.raises(ModelError, match="a label is written in quotes"):
        api.check(path, "1min", properties=(f"Pmax=? [ {path_formula} ]",))


@pytest.mark.parametrize("prop, value", [("Pmax=? [ F at base ]", 1.0),
                                         ("Rmin=? [ F \"end\" ]", 0.0),
                                         ("Pmax=? [ F<=10s true ]", 1.0)])
def test_operators_and_units_stay_glued(prop, value, write_model):
    from uvcheck import api
    result = api.check(write_model(ONE_LEVEL_SHELF), "1min", properties=(prop,))
    assert [a.value for a in result.answers.values()] == [pytest.approx(value)]
