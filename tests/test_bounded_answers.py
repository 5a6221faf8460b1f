"""The bounded engine's answers are `uvcheck.answers.Answer`s, and the exact engine's memory
guard points at it from what it stopped (`BudgetError.build`), not from its message's text."""
from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck import api, bounded
from uvcheck.answers import Answer
from uvcheck.cli import main
from uvcheck.compiler.guard import guard
from uvcheck.compiler.variants import Variant
from uvcheck.errors import BudgetError, UsageError

TINY = "models/uv_tiny.uvm"
HINT = "; --engine bounded gives a certified interval on the I-AD-FN optimum"
ONE_SHELF = (Path(__file__).parent / "data" / "one_level_shelf.uvm").read_text().replace(
    '"m" { time_step = 5 s; }', '"one" { time_step = 5 s; horizon = 30 s; }')


def test_the_interval_is_an_answer_with_how_each_side_was_obtained(tmp_path):
    """The one-shelf mission of tests/test_bounds.py: V* = 7.5 by hand, and the bound is
    tight there, so both sides are 7.5 and the gap 0."""
    path = tmp_path / "one.uvm"
    path.write_text(ONE_SHELF)
    job = api.prepare(path, variant="I-AD-FN")
    found = bounded.certify(job.mission, job.horizon_steps)
    assert isinstance(found, Answer) and found.name == "max_reward"
    assert found.value is None  # only the interval is known
    assert found.lower.value == pytest.approx(7.5, abs=1e-12)
    assert found.upper.value == pytest.approx(7.5, abs=1e-12)
    assert found.gap == pytest.approx(0.0, abs=1e-12)
    assert found.lower.how.startswith("exact value of the")
    assert set(found.timings) == {"lower", "upper"}


def test_one_computation_answers_every_covered_property_and_refuses_the_others():
    job = api.prepare(TINY, "1min", variant="I-AD-FN",
                      properties=(bounded.COVERED_QUERY, 'Pmax=? [ F "all_treated" ]'))
    with pytest.raises(UsageError, match="property 'Pmax=.*' is not"):
        bounded.answers(job.mission, job.horizon_steps, job.properties, asked=True)
    found = bounded.answers(job.mission, job.horizon_steps, job.properties, asked=False)
    covered, refused = found.values()
    assert covered.prop is job.properties[0] and refused.prop is job.properties[1]
    assert (covered.lower.value, round(covered.upper.value, 3)) == pytest.approx((6.3, 7.5))
    assert refused.lower is None and refused.gap is None
    assert "answers R{\"reward\"}max=? [ F \"end\" ] only" in refused.not_applicable


def test_the_printed_line_and_the_json_come_from_the_same_answer():
    text = CliRunner().invoke(main, [TINY, "-T", "2min", "--engine", "bounded", "-q"])
    data = json.loads(CliRunner().invoke(main, [TINY, "-T", "2min", "--engine", "bounded",
                                                "--json"]).output)
    assert text.exit_code == 0, text.output
    interval = data["intervals"]["max_reward"]
    low, high, gap = (interval["lower"]["value"], interval["upper"]["value"],
                      interval["gap"])
    assert text.output.splitlines()[0] == (f"max_reward       in [{low:.10g}, {high:.10g}]  "
                                           f"gap {100 * gap:.2f} %")
    assert f"lower: {interval['lower']['how']}" in text.output
    assert f"upper: {interval['upper']['how']}" in text.output
    assert low <= high and gap == pytest.approx((high - low) / high)
    assert data["horizon_steps"] == 24 and set(data["timings_seconds"]) == {"lower", "upper"}
    assert set(data["not_applicable"]) == {"p_all_treated", "shelves_treated"}


def test_the_guard_names_the_build_it_stopped():
    mission = api.load(TINY)
    with pytest.raises(BudgetError) as caught:
        guard(mission, Variant.parse("I-ST-FN"), 120, 1_000_000)
    assert caught.value.build == "I-ST-FN"
    assert BudgetError("parsing needs more (--max-memory)").build is None


@pytest.mark.parametrize("args, hinted", [
    (["--layout", "dense"], True),  # the guard's estimate of free navigation
    ([], True),  # the reachable layout's exploration
    (["--model", "I-ST-FN", "--layout", "dense"], True),
    # the bound covers none of the properties asked
    (["-p", 'Pmax=? [ F "all_treated" ]'], False),
    # a fixed tour over the budget: the bounded engine needs that tour for its lower side
    (["-T", "10h", "--model", "I-AD-TSP"], False),
])
def test_the_hint_at_the_bounded_engine_follows_what_was_stopped(args, hinted):
    out = CliRunner().invoke(main, [TINY, "-T", "10min", "--max-memory", "1MB", *args])
    assert out.exit_code == 2
    line = out.stderr.strip()
    assert len(line.splitlines()) == 1 and "(--max-memory)" in line
    assert line.endswith(HINT) is hinted, line
    assert re.match(r"uvcheck: error: I-(AD|ST)-(FN|TSP) at \d+ steps", line)
