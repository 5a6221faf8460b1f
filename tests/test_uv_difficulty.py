"""Difficulty levels: BIC, ordering, per-location shares, the CSV reader."""

from pathlib import Path

import numpy as np
import pytest

from uvcheck.errors import DomainInputError
from uvcheck.uv import AmclSamples, fit_difficulty, level_names, load_amcl_csv, location_counts

MODELS = Path(__file__).resolve().parents[1] / "models"

# A known mixture of (sigma_x, sigma_y, sigma_theta): three well separated regimes,
# listed here out of difficulty order on purpose.
TRUE_MEANS = np.array([[0.15, 0.12, 0.09], [0.03, 0.03, 0.02], [0.07, 0.06, 0.05]])
TRUE_SPREAD = 0.1 * TRUE_MEANS


def known_mixture(n_per_component=400, seed=3):
    rng = np.random.default_rng(seed)
    parts = [rng.normal(mean, spread, size=(n_per_component, 3))
             for mean, spread in zip(TRUE_MEANS, TRUE_SPREAD)]
    return np.vstack(parts), np.repeat(np.arange(3), n_per_component)


@pytest.fixture(scope="module")
def fitted():
    sigmas, truth = known_mixture()
    return fit_difficulty(sigmas, k_max=5, seed=0), sigmas, truth


def test_bic_picks_the_true_number_of_components(fitted):
    model, _, _ = fitted
    assert min(model.bic, key=model.bic.get) == 3
    assert sorted(model.bic) == [1, 2, 3, 4, 5]
    assert model.names == ("low", "medium", "high")


def test_components_are_ordered_by_the_norm_of_their_mean(fitted):
    model, _, _ = fitted
    expected = TRUE_MEANS[np.argsort(np.linalg.norm(TRUE_MEANS, axis=1))]
    assert model.means == pytest.approx(expected, abs=0.005)


def test_samples_are_assigned_to_their_true_level(fitted):
    model, sigmas, truth = fitted
    true_level = np.array([2, 0, 1])[truth]  # the order of TRUE_MEANS by norm
    assert np.mean(model.assign(sigmas) == true_level) > 0.99


def test_location_distribution_is_the_share_of_its_samples(fitted):
    model, sigmas, truth = fitted
    # "aisle": 300 easy + 100 hard samples; "corner": 200 medium samples.
    easy, medium, hard = (sigmas[truth == k] for k in (1, 2, 0))
    rows = np.vstack([easy[:300], hard[:100], medium[:200]])
    names = np.array(["aisle"] * 400 + ["corner"] * 200)
    counts = location_counts(model, AmclSamples(names, rows))
    assert counts["aisle"].tolist() == [300, 0, 100]
    assert counts["corner"].tolist() == [0, 200, 0]


def test_level_names():
    assert level_names(1) == ("d0",)
    assert level_names(2) == ("low", "high")
    assert level_names(5)[-1] == "d4"


def test_the_shipped_synthetic_log_has_three_levels():
    samples = load_amcl_csv(MODELS / "amcl_samples.csv")
    model = fit_difficulty(samples.sigmas, k_max=4, seed=1)
    assert len(samples.sigmas) == 3000
    assert samples.location_names() == [f"shelf{i}" for i in range(1, 7)]
    assert min(model.bic, key=model.bic.get) == 3


def test_csv_with_extra_columns_is_read(tmp_path):
    path = tmp_path / "log.csv"
    path.write_text("stamp,location,sigma_x,sigma_y,sigma_theta\n"
                    "1.0,shelf1,0.03,0.02,0.01\n2.0, shelf2 ,0.1,0.1,0.05\n")
    samples = load_amcl_csv(path)
    assert samples.locations.tolist() == ["shelf1", "shelf2"]
    assert samples.sigmas[1].tolist() == [0.1, 0.1, 0.05]


@pytest.mark.parametrize("text, message", [
    ("location,sigma_x,sigma_y\nshelf1,0.1,0.1\n", "missing column.*sigma_theta"),
    ("location,sigma_x,sigma_y,sigma_theta\n", "no samples"),
    ("location,sigma_x,sigma_y,sigma_theta\nshelf1,0.1,abc,0.1\n", "abc"),
    ("location,sigma_x,sigma_y,sigma_theta\nshelf1,0.1,-0.1,0.1\n", ">= 0"),
], ids=["missing-column", "empty", "not-a-number", "negative"])
def test_bad_csv_is_a_clear_error(tmp_path, text, message):
    path = tmp_path / "log.csv"
    path.write_text(text)
    with pytest.raises(DomainInputError, match=message):
        load_amcl_csv(path)
