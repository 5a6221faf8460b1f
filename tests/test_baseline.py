"""The rule-based baseline (mission model §5): exact values computed by hand."""
from __future__ import annotations

import numpy as np
import pytest
from click.testing import CliRunner

from uvcheck.api import load
from uvcheck.cli import main
from uvcheck.errors import UsageError
from uvcheck.execution.controllers import Baseline
from uvcheck.execution.evaluate import Executor, exact_value
from uvcheck.execution.simulator import simulate
from uvcheck.execution.world import WorldModel

LINE = """
model "line" { time_step = 1 s; }
difficulty d { easy, hard }
service s {
  level L1 reward 10;
  level L2 reward 4;
  duration 0 -> 1 { easy: {1 s: 1}; hard: {2 s: 1}; }
  duration 1 -> 2 { easy: {1 s: 1}; hard: {3 s: 1}; }
}
map {
  node base; node a; node b;
  start base;
  task a s difficulty {easy: 0.5, hard: 0.5};
  task b s difficulty {easy: 1, hard: 0};
  edge base -- a : 1 s;
  edge a -- b : {1 s: 0.5, 2 s: 0.5};
}
"""

HALL = """
model "hall" { time_step = 1 s; }
difficulty d { only }
service s {
  level L1 reward 10;
  level L2 reward 4;
  duration 0 -> 1 { only: {1 s: 1}; }
  duration 1 -> 2 { only: {1 s: 1}; }
}
map {
  node base; node hall; node a;
  start base;
  task a s difficulty {only: 1};
  edge base -- hall : 1 s;
  edge hall -- a : {1 s: 0.5, 2 s: 0.5};
}
"""


def within_sampling_error(controller, value, runs=20000, seed=7):
    sim = simulate(controller.world.arrays, Executor(controller), runs,
                   np.random.default_rng(seed))
    s = sim.summary()
    assert abs(s["mean"] - value) <= 4 * s["sem"] + 1e-9, (s, value)
    return sim


def test_baseline_to_the_top_level_by_hand(write_model):
    # Tour base -> a -> b (2.5 s; base -> b -> a costs 4 s). H = 6, the AD world.
    # d_a easy (p .5): L1 ends at 2 (+10), d re-drawn.
    #   easy: L2 ends 3 (+4); move to b arrives 4 or 5 (p .5 each); b is always easy:
    #         from 4: L1 at 5 (+10), L2 at 6 (+4) = 14; from 5: L1 at 6 (+10), L2 too late = 10
    #         → 4 + .5·14 + .5·10 = 16
    #   hard: L2 ends 5 (+4); b at 6 (p .5, L1 too late) or 7 (too late) → 4
    #   → 10 + .5·16 + .5·4 = 20
    # d_a hard (p .5): L1 ends 3 (+10), d re-drawn.
    #   easy: L2 ends 4 (+4); b at 5 (L1 at 6, +10) or 6 (nothing) → 4 + .5·10 = 9
    #   hard: L2 ends 6 (+4); no time for b → 4
    #   → 10 + .5·9 + .5·4 = 16.5
    # Value = .5·20 + .5·16.5 = 18.25.
    mission = load(write_model(LINE))
    world = WorldModel.of(mission, 6)
    baseline = Baseline(world)
    assert baseline.n_memory == 1  # every leg is one edge: no macro memory
    assert exact_value(baseline) == pytest.approx(18.25, abs=1e-12)
    within_sampling_error(baseline, 18.25)


def test_baseline_target_level_one_by_hand(write_model):
    # Target level 1, H = 6: a's L1 ends at 2 or 3 (+10), the move to b takes 1 or 2, and
    # b's L1 (1 step) then ends at 4..6: always in time. Value = 10 + 10 = 20 (more than the
    # 18.25 of target level 2: the baseline's fixed rule can be the wrong one).
    mission = load(write_model(LINE))
    baseline = Baseline(WorldModel.of(mission, 6), target_level=1)
    assert exact_value(baseline) == pytest.approx(20.0, abs=1e-12)
    sim = within_sampling_error(baseline, 20.0, runs=500)
    assert (sim.rewards == 20).all()
    with pytest.raises(UsageError, match="between 1 and 2"):
        Baseline(WorldModel.of(mission, 6), target_level=3)


def test_baseline_walks_a_leg_of_two_edges(write_model):
    # The tour's only leg base -> a goes through hall: move base->hall (1 s), then
    # hall->a (1 or 2 s), arriving at 2 or 3. H = 4: from 2, L1 at 3 (+10) and L2 at 4 (+4)
    # = 14; from 3, L1 at 4 (+10) = 10. Value = .5·14 + .5·10 = 12.
    mission = load(write_model(HALL))
    world = WorldModel.of(mission, 4)
    baseline = Baseline(world)
    assert baseline.n_memory == 2  # idle, and "on leg 0"
    assert exact_value(baseline) == pytest.approx(12.0, abs=1e-12)
    sim = simulate(world.arrays, Executor(baseline), 200, np.random.default_rng(3), trace=True)
    names = [n.name for n in mission.nodes]
    for events in sim.trace:
        moves = [(names[mission.edges[e.arg].source], names[mission.edges[e.arg].target])
                 for e in events if e.kind == "move"]
        assert moves == [("base", "hall"), ("hall", "a")]
        assert [e.kind for e in events][2:] in (["serve", "serve", "stop"], ["serve", "serve"])
    assert sim.fallbacks.sum() == 0
    within_sampling_error(baseline, 12.0)


def test_simulate_command_with_the_baseline(write_model):
    path = write_model(LINE)
    out = CliRunner().invoke(main, ["simulate", str(path), "--horizon", "6", "--baseline",
                                    "--runs", "400", "--seed", "2", "--json"])
    assert out.exit_code == 0, out.output
    import json
    data = json.loads(out.output)
    assert data["controller"] == "baseline (target level 2)"
    assert data["exact"] == pytest.approx(18.25)
    assert data["policy_value"] is None and data["fallbacks"] == 0
    clash = CliRunner().invoke(main, ["simulate", str(path), "--horizon", "6", "--baseline",
                                      "--model", "I-ST-FN"])
    assert clash.exit_code == 2 and "baseline" in clash.output
