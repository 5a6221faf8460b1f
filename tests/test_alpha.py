"""Time bounds from α (mission model §6), computed by hand in each test."""
from __future__ import annotations

import pytest
from click.testing import CliRunner

from uvcheck.alpha import alpha_bound, parse_alpha
from uvcheck.api import check, load
from uvcheck.cli import main
from uvcheck.compiler.errors import ModelError

TWO = """
model "two" { time_step = 5 s; }
difficulty d { easy, hard }
service uv {
  level L1 reward 10;
  level L2 reward 4;
  duration loglinear (1, 2) {
    easy: {10 s: 1};
    hard: {20 s: 0.5, 30 s: 0.5};
  }
}
service wipe {
  level W1 reward 3;
  duration 0 -> 1 { easy: {12 s: 1}; hard: {18 s: 1}; }
}
map {
  node base; node a; node b;
  start base;
  task a uv difficulty {easy: 0.5, hard: 0.5};
  task b wipe difficulty {easy: 0.25, hard: 0.75};
  edge base -- a : 10 s;
  edge a -- b : {20 s: 0.5, 40 s: 0.5};
  edge base -- b : 50 s;
}
"""


def test_alpha_bound_by_hand(write_model):
    mission = load(write_model(TWO))
    # Tour: base -> a (10 s) -> b (mean .5·20 + .5·40 = 30 s) = 40 s; base -> b -> a costs
    # 40 (via a) + 30 = 70 s.
    # E[dur_a(0→1)] = .5·10 + .5·(.5·20 + .5·30) = 5 + 12.5 = 17.5 s; E[dur_a(0→2)] = 35 s.
    # E[dur_b(0→1)] = .25·12 + .75·18 = 16.5 s; b has one level, so it adds nothing to α2.
    full = alpha_bound(mission, "1,0")
    # 40 + 17.5 + 16.5 = 74 s exactly → 74 s → floor(74 / 5) = 14 steps
    assert (full.tour_seconds, full.service_seconds) == pytest.approx((40.0, 34.0))
    assert (full.seconds, full.steps) == (74.0, 14)
    half = alpha_bound(mission, (0.5, 0.5))
    # 40 + .5·17.5 + .5·35 + .5·16.5 = 40 + 8.75 + 17.5 + 8.25 = 74.5 → ceil 75 s → 15 steps
    assert half.service_seconds == pytest.approx(34.5)
    assert (half.seconds, half.steps) == (75.0, 15)
    # α2 = 1 only: 40 + 35 = 75 s; a fraction for a third level is refused, a zero accepted
    assert alpha_bound(mission, "0,1,0").seconds == 75.0
    with pytest.raises(ModelError, match="level 3"):
        alpha_bound(mission, "0,0,1")


def test_alpha_bound_of_the_shipped_tiny_map(models):
    mission = load(models / "uv_tiny.uvm")
    # The tour base shelf1 shelf2 shelf3 shelf6 shelf5 shelf4: 22 + 20 + 20 + 28 + 20 + 20
    # = 130 s (base-shelf1 is .8·20 + .2·30, shelf3-shelf6 .7·25 + .3·35).
    # Level-1 means: low .1·45 + .6·50 + .3·55 = 51, medium .2·40 + .3·45 + .3·50 + .2·55 =
    # 47.5, high .15·30 + .2·35 + .25·45 + .2·55 + .2·65 = 46.75 seconds; weighted by each
    # shelf's P(d): 49.875 + 49.1 + 47.975 + 49.525 + 48.325 + 47.4 = 292.2 s.
    bound = alpha_bound(mission, "1,0,0")
    assert bound.tour_seconds == pytest.approx(130.0)
    assert bound.service_seconds == pytest.approx(292.2)
    assert (bound.seconds, bound.steps) == (423.0, 84)  # ceil(422.2) = 423 s, 84 steps of 5 s


@pytest.mark.parametrize("text, message", [
    ("1,x", "not a list"), ("1.5", "between 0 and 1"), ("0.7,0.5", "more than 1"),
    ("", "not a list")])
def test_bad_alpha(text, message):
    with pytest.raises(ModelError, match=message):
        parse_alpha(text)


def test_check_with_alpha_and_its_errors(write_model):
    path = write_model(TWO)
    result = check(path, alpha="1,0")
    assert result.horizon_steps == 14 and result.alpha.seconds == 74.0
    assert check(path, horizon=70).values["max_reward"] == result.values["max_reward"]
    runner = CliRunner()
    out = runner.invoke(main, [str(path), "--alpha", "1,0"])
    assert out.exit_code == 0, out.output
    assert "horizon     74 s = 14 steps of 5 s  (alpha 1,0: ceil(tour 40.0 s + service " \
           "34.0 s))" in out.output
    both = runner.invoke(main, [str(path), "--alpha", "1,0", "--horizon", "1min"])
    assert both.exit_code == 2 and "not both" in both.output
    neither = runner.invoke(main, [str(path)])
    assert neither.exit_code == 2 and "--alpha" in neither.output
