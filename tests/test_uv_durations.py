"""Algorithm 1: level-1 service durations per difficulty, 5 s bins, exact probabilities."""

import math
from decimal import Decimal
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from uvcheck.errors import DomainInputError
from uvcheck.uv import (
    Lamp,
    Panel,
    Shelf,
    UVSetup,
    bin_durations,
    duration_distributions,
    level1_durations,
    load_setup,
)
from uvcheck.uv.uvm import service_block
from uvcheck.uvm_writer import exact_decimals

ROBOT = Path(__file__).resolve().parents[1] / "models" / "robot.toml"
CALM = (0.01, 0.01, 0.005)


@pytest.fixture(scope="module")
def setup():
    return load_setup(ROBOT)


def spread(dist):
    probs = dist.probabilities()
    mean = dist.mean()
    return math.sqrt(sum(p * (s - mean) ** 2 for s, p in probs.items()))


def test_durations_are_rounded_up_to_5_s_bins():
    assert bin_durations([40.0, 40.0001, 44.99, 45.0, 3.0]) == {5: 1, 40: 1, 45: 3}


def test_one_source_one_cell_by_hand():
    # One source 1 m from a single cell: 0.8 / (4 pi) = 0.0636619772 W/m^2;
    # 100 J/m^2 / 0.0636619772 W/m^2 = 1570.80 s, rounded up to 1575 s.
    panel = Panel(strips=1, sources_per_strip=1, x_m=0.3, bottom_z_m=0.9)
    shelf = Shelf(width_m=0.01, height_m=0.01, bottom_z_m=0.895, cell_m=0.01)
    setup = UVSetup("one", Lamp(), panel, shelf, distance_m=1.3)
    dist = level1_durations(setup, (0, 0, 0), 10, np.random.default_rng(0))
    assert dist.counts == {1575: 10}


def test_distributions_sum_to_one_and_use_5_s_bins(setup):
    dists = duration_distributions(setup, [CALM, (0.1, 0.1, 0.06)], samples=400, seed=2)
    for dist in dists:
        assert dist.total == 400
        assert all(s % 5 == 0 and s > 0 for s in dist.counts)
        assert sum(Fraction(p) for p in exact_decimals(list(dist.counts.values()))) == 1


def test_written_probabilities_sum_to_one_for_awkward_sample_counts():
    counts = list(np.random.default_rng(4).integers(1, 50, size=40))
    shares = exact_decimals(counts)
    assert sum(Decimal(s) for s in shares) == 1
    assert abs(sum(float(s) for s in shares) - 1) < 1e-12
    assert [float(s) for s in shares] == pytest.approx([c / sum(counts) for c in counts], abs=1e-11)


def test_a_closer_dwell_pose_gives_shorter_durations(setup):
    # The shipped robot's best distance lies below 1 m (docs/uv-domain.md), so moving
    # from 1.0 m to 0.8 m raises the dose rate: 1/r^2 wins over the coverage loss.
    rng = np.random.default_rng
    far = level1_durations(setup, CALM, 300, rng(1))
    near = level1_durations(setup.at_distance(0.8), CALM, 300, rng(1))
    assert near.mean() < far.mean()
    assert max(near.counts) <= min(far.counts)


def test_a_larger_sigma_spreads_the_distribution(setup):
    calm, shaky = duration_distributions(setup, [CALM, (0.15, 0.15, 0.08)], samples=400, seed=5)
    assert spread(shaky) > 3 * spread(calm)
    assert len(shaky.counts) > len(calm.counts)


def test_levels_are_seeded_and_independent(setup):
    first = duration_distributions(setup, [CALM, (0.1, 0.1, 0.05)], samples=200, seed=7)
    again = duration_distributions(setup, [(0.2, 0.2, 0.1), (0.1, 0.1, 0.05)], samples=200, seed=7)
    other = duration_distributions(setup, [CALM, (0.1, 0.1, 0.05)], samples=200, seed=8)
    assert first[1].counts == again[1].counts  # level 1 unaffected by level 0's sigma
    assert first[1].counts != other[1].counts


def test_a_dwell_pose_that_cannot_treat_the_shelf_is_an_error(setup):
    with pytest.raises(DomainInputError, match="unlit"):
        level1_durations(setup, (0.05, 0.05, math.pi), 200, np.random.default_rng(0))


def test_service_block_is_log_linear(setup):
    dists = duration_distributions(setup, [CALM], samples=100, seed=1)
    text = service_block(["d0"], dists)
    assert "duration loglinear (1, 2, 4) {" in text
    assert "level D90   reward 100;" in text and "level D99_9 reward 25;" in text
