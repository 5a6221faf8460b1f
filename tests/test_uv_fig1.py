"""Pose errors towards the shelf, and the robot whose durations follow the supplement's Fig. 1
(models/robot_fig1.toml): worse localisation, shorter and wider durations."""

from pathlib import Path

import numpy as np
import pytest

from uvcheck.errors import DomainInputError
from uvcheck.uv import load_setup, sample_pose_errors
from uvcheck.uv.distance import sensitivity, spreads
from uvcheck.uv.robot import setup_from_dict

MODELS = Path(__file__).resolve().parents[1] / "models"
# the fitted levels of models/amcl_samples.csv (docs/uv-domain.md section 4), rounded
SIGMAS = np.array([[0.0301, 0.0250, 0.0201], [0.0693, 0.0596, 0.0447],
                   [0.1398, 0.1204, 0.0795]])


def test_unset_share_draws_the_symmetric_errors_of_today():
    plain = np.random.default_rng(3).normal(0.0, [0.1, 0.1, 0.05], size=(20, 3))
    assert np.array_equal(sample_pose_errors((0.1, 0.1, 0.05), 20, np.random.default_rng(3)),
                          plain)
    assert load_setup(MODELS / "robot.toml").pose_error.toward_shelf_share is None


def test_a_share_keeps_the_sizes_and_turns_the_signs():
    plain = np.random.default_rng(3).normal(0.0, [0.1, 0.1, 0.05], size=(2000, 3))
    drawn = sample_pose_errors((0.1, 0.1, 0.05), 2000, np.random.default_rng(3), 0.75)
    assert np.array_equal(np.abs(drawn), np.abs(plain))
    assert np.array_equal(drawn[:, 1:], plain[:, 1:])
    assert np.mean(drawn[:, 0] > 0) == pytest.approx(0.75, abs=0.03)
    always = sample_pose_errors((0.1, 0.1, 0.05), 50, np.random.default_rng(3), 1.0)
    assert (always[:, 0] >= 0).all()


def test_a_share_outside_zero_to_one_is_refused():
    with pytest.raises(DomainInputError, match=r"toward_shelf_share must be in \[0, 1\]"):
        setup_from_dict({"pose_error": {"toward_shelf_share": 1.5}})
    with pytest.raises(DomainInputError, match=r"toward_shelf_share must be in \[0, 1\]"):
        sample_pose_errors((0.1, 0.1, 0.05), 4, np.random.default_rng(0), 1.5)


def test_the_fig1_robot_gains_closer_and_hardly_loses_sideways():
    changes = [round(c, 3) for _, c in sensitivity(load_setup(MODELS / "robot_fig1.toml"))]
    assert changes == [0.220, -0.173, -0.009, -0.001]


@pytest.mark.slow
def test_fig1_robot_durations_fall_and_widen_with_difficulty():
    # as `uvcheck uv distance --robot models/robot_fig1.toml --amcl ... --at 0.9` prints
    from uvcheck.uv import fit_difficulty, load_amcl_csv
    model = fit_difficulty(load_amcl_csv(MODELS / "amcl_samples.csv").sigmas, seed=1)
    setup = load_setup(MODELS / "robot_fig1.toml")
    rows = spreads(setup, model.names, model.means, [0.9], 2000, seed=1)
    means = [round(r.durations.mean(), 1) for r in rows]
    stds = [round(r.std, 2) for r in rows]
    ranges = [(min(r.durations.counts), max(r.durations.counts)) for r in rows]
    assert means == [62.1, 58.9, 54.0]
    assert stds == [2.80, 4.76, 8.48]
    assert ranges == [(55, 65), (40, 65), (25, 75)]
    assert [r.durations.unlit for r in rows] == [0, 0, 0]
