"""The exact engine's memory guard points at the bounded engine from what it stopped
(`BudgetError.build`), not from its message's text."""
from __future__ import annotations

import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck import api
from uvcheck.cli import main
from uvcheck.compiler.guard import guard
from uvcheck.compiler.variants import Variant
from uvcheck.errors import BudgetError

TINY = "models/uv_tiny.uvm"
HINT = "; --engine bounded gives a certified interval on the I-AD-FN optimum"
ONE_SHELF = (Path(__file__).parent / "data" / "one_level_shelf.uvm").read_text().replace(
    '"m" { time_step = 5 s; }', '"one" { time_step = 5 s; horizon = 30 s; }')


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
