"""The smooth irradiation options (soft cone edge, cells integrated over their area) and the
dwell-distance sweep that locates the optimum under them (`uvcheck uv distance`)."""

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from uvcheck.errors import DomainInputError
from uvcheck.uv import Lamp, Panel, Shelf, UVSetup, cell_irradiance, dose_rate, load_setup
from uvcheck.uv.cli import uv
from uvcheck.uv.distance import DistanceSweep, sweep
from uvcheck.uv.radiation import cell_dose_rates, cell_points, check_smoothing, cone_weight

MODELS = Path(__file__).resolve().parents[1] / "models"
ROBOT, SMOOTH = MODELS / "robot.toml", MODELS / "robot_smooth.toml"
FORWARD = np.array([[1.0, 0.0, 0.0]])


def test_the_defaults_are_the_hard_model_of_today():
    setup = load_setup(ROBOT)
    assert setup.lamp.cone_edge_deg == 0 and setup.shelf.samples_per_cell == 1
    rates = [dose_rate(setup.at_distance(d))[0] for d in (0.47, 0.50, 0.51, 1.0)]
    assert np.round(rates, 2).tolist() == [1.41, 2.03, 1.90, 1.59]


def test_soft_edge_weights_by_hand():
    lamp = Lamp(cone_half_angle_deg=45.0, cone_edge_deg=20.0)  # fades from 35 to 55 degrees
    angles = np.radians([0.0, 35.0, 40.0, 45.0, 50.0, 55.0, 60.0])
    assert cone_weight(lamp, np.cos(angles)).round(6).tolist() == [1, 1, 0.75, 0.5, 0.25, 0, 0]


def test_soft_edge_halves_a_cell_on_the_half_angle():
    # cell at 45 degrees, r^2 = 2: the soft edge gives half of 0.8 / (4 pi 2) W/m^2
    cells = np.array([[1.0, 1.0, 0.0]])
    soft = cell_irradiance(Lamp(cone_edge_deg=10.0), np.zeros((1, 3)), FORWARD, cells)[0]
    assert soft == pytest.approx(0.5 * 0.8 / (4 * math.pi * 2), rel=1e-9)


def test_a_cell_integrated_over_its_area_is_the_mean_of_its_points():
    # one 0.2 m cell straight ahead of one source 1 m away; 2 x 2 points at y, z = +-0.05
    panel = Panel(strips=1, sources_per_strip=1, x_m=0.3, bottom_z_m=0.9)
    shelf = Shelf(width_m=0.2, height_m=0.2, bottom_z_m=0.8, cell_m=0.2, samples_per_cell=2)
    setup = UVSetup("one", Lamp(), panel, shelf, distance_m=1.3)
    by_hand = 0.8 / (4 * math.pi * (1 + 0.05**2 + 0.05**2))
    assert cell_points(shelf, 1.3).shape == (1, 4, 3)
    assert cell_dose_rates(setup)[0, 0] == pytest.approx(by_hand, rel=1e-12)


def test_bad_smoothing_options_are_refused():
    base = load_setup(ROBOT)
    with pytest.raises(DomainInputError, match="cone_edge_deg must be >= 0"):
        check_smoothing(replace(base, lamp=replace(base.lamp, cone_edge_deg=-1.0)))
    with pytest.raises(DomainInputError, match="samples_per_cell must be a whole number"):
        check_smoothing(replace(base, shelf=replace(base.shelf, samples_per_cell=0)))


def test_hard_edges_make_a_spike_the_smooth_model_does_not_have():
    hard, smooth = (sweep(load_setup(path), 0.31, 2.0, 0.01) for path in (ROBOT, SMOOTH))
    assert hard.best == (0.5, pytest.approx(2.025, abs=5e-4))
    assert len(hard.near_best()) == 1 and hard.peaks() == 26
    best_d, best_rate = smooth.best
    assert (best_d, round(best_rate, 3)) == (0.48, 1.858)
    near = smooth.near_best()
    assert (len(near), near.min(), near.max()) == (23, 0.47, 0.84)
    assert smooth.peaks() == 5
    # the dwell distance of 1 m is on the falling side either way, at the same rate
    at_one = [float(r.rates[np.isclose(r.distances, 1.0)][0]) for r in (hard, smooth)]
    assert np.round(at_one, 3).tolist() == [1.592, 1.585]


def test_distance_sweep_summary():
    result = DistanceSweep(np.array([0.4, 0.5, 0.6]), np.array([0.0, 2.0, 1.0]))
    assert result.best == (0.5, 2.0) and result.peaks() == 0


def test_uv_distance_prints_the_optimum():
    out = CliRunner().invoke(uv, ["distance", "--robot", str(ROBOT)])
    assert out.exit_code == 0, out.output
    assert "best: d = 0.50 m, 2.025 W/m^2 (49.4 s)" in out.output
    assert "within 5% of the best: 1 of 170 distances, 0.50 to 0.50 m" in out.output
    assert "local maxima once the shelf is lit: 26" in out.output
    assert " 1.00                 1.592                   62.8" in out.output
