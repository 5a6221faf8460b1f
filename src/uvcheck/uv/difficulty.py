"""Difficulty levels from localisation uncertainty (supplement Sec. I-B.3).

A Gaussian mixture over AMCL pose standard deviations (sigma_x, sigma_y, sigma_theta);
the number of components K is chosen by BIC, components are ordered by the norm of
their mean (lowest uncertainty = easiest level), and a location's difficulty
distribution is the share of its samples assigned to each component by maximum
likelihood.

Input CSV: a header row with at least ``location,sigma_x,sigma_y,sigma_theta``
(metres, metres, radians), one row per AMCL sample; extra columns are ignored.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from sklearn.mixture import GaussianMixture

from uvcheck.errors import DomainInputError, Location
from uvcheck.progress import Report, report
from uvcheck.reading import LOG_LIMIT, read_text

COLUMNS = ("location", "sigma_x", "sigma_y", "sigma_theta")
AMCL_EXPECTED = "an AMCL CSV (or a ROS bag)"
_NAMED_LEVELS = {2: ("low", "high"), 3: ("low", "medium", "high")}


@dataclass(frozen=True)
class AmclSamples:
    """Pose standard deviations, one row per sample, with the location each was taken at."""

    locations: np.ndarray  # (n,) str
    sigmas: np.ndarray  # (n, 3): sigma_x [m], sigma_y [m], sigma_theta [rad]

    def location_names(self) -> list[str]:
        """Locations in order of first appearance."""
        return list(dict.fromkeys(self.locations.tolist()))


@dataclass(frozen=True)
class DifficultyModel:
    """A fitted mixture with its components put in difficulty order."""

    mixture: GaussianMixture
    order: np.ndarray  # order[level] = mixture component index
    names: tuple[str, ...]
    bic: dict[int, float]

    @property
    def means(self) -> np.ndarray:
        """Component means in difficulty order, shape (K, 3)."""
        return self.mixture.means_[self.order]

    def assign(self, sigmas) -> np.ndarray:
        """The difficulty level (0 = easiest) of each sample, by maximum likelihood."""
        rank = np.empty_like(self.order)
        rank[self.order] = np.arange(len(self.order))
        return rank[self.mixture.predict(np.asarray(sigmas, dtype=float))]


MAX_SIGMA = 1e6  # m (or rad): far beyond any localisation; squares stay far from overflow


def level_names(k: int) -> tuple[str, ...]:
    """Names of K ordered levels: ``low, medium, high`` for 3, ``d0, d1, ...`` beyond.

    >>> level_names(3), level_names(4)
    (('low', 'medium', 'high'), ('d0', 'd1', 'd2', 'd3'))
    """
    return _NAMED_LEVELS.get(k, tuple(f"d{i}" for i in range(k)))


def read_csv(path: str | Path) -> list[tuple[int, list[str]]]:
    """The rows of a CSV pose log, each with its line number, read by the one reader (a
    regular file of at most `LOG_LIMIT`, UTF-8); a row `csv` cannot read names its line."""
    text = read_text(path, expected=AMCL_EXPECTED, limit=LOG_LIMIT)
    reader = csv.reader(io.StringIO(text))
    rows = []
    try:
        for row in reader:
            rows.append((reader.line_num, row))
    except csv.Error as error:
        raise DomainInputError(str(error), Location(str(path), reader.line_num)) from None
    return rows


def load_amcl_csv(path: str | Path) -> AmclSamples:
    """Read the AMCL sample CSV described in the module docstring; a row with more or
    fewer fields than the header is an error that names its line.

    >>> load_amcl_csv("models/amcl_samples.csv").sigmas.shape  # doctest: +SKIP
    (3000, 3)
    """
    return samples_from_rows(read_csv(path), Path(path))


def samples_from_rows(lines: list[tuple[int, list[str]]], path: Path) -> AmclSamples:
    """The samples of the rows of an AMCL sample CSV (see `read_csv`)."""
    header = lines[0][1] if lines else []
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise DomainInputError(f"{path.name}: missing column(s) {', '.join(missing)}")
    rows = [(line, row) for line, row in lines[1:] if row]
    if not rows:
        raise DomainInputError(f"{path.name}: no samples")
    for line, row in rows:
        if len(row) != len(header):
            raise DomainInputError(f"expected {len(header)} fields ({', '.join(header)}), got "
                                   f"{len(row)}: {','.join(row)!r}", Location(str(path), line))
    index = [header.index(c) for c in COLUMNS]
    values = []
    for line, row in rows:
        try:
            values.append([float(row[i]) for i in index[1:]])
        except ValueError as error:
            raise DomainInputError(str(error), Location(str(path), line)) from None
    sigmas = np.array(values)
    bad = np.flatnonzero(~np.all(np.isfinite(sigmas) & (sigmas >= 0), axis=1))
    if len(bad):
        raise DomainInputError("standard deviations must be finite and >= 0",
                               Location(str(path), rows[bad[0]][0]))
    return AmclSamples(np.array([row[index[0]].strip() for _, row in rows]), sigmas)


def fit_mixture(sigmas, k: int, seed: int) -> GaussianMixture:
    """One full-covariance mixture with K components (seeded, a few restarts).

    >>> fit_mixture(np.random.default_rng(0).normal(size=(50, 3)), 1, seed=0).n_components
    1
    """
    return GaussianMixture(n_components=k, covariance_type="full", n_init=3,
                           random_state=seed).fit(sigmas)


def fit_difficulty(sigmas, k_max: int = 6, seed: int = 0,
                   progress: Report | None = None) -> DifficultyModel:
    """Fit K = 1..k_max, keep the lowest BIC, order components by the norm of their mean.

    >>> model = fit_difficulty(samples.sigmas, k_max=5, seed=1)  # doctest: +SKIP
    >>> model.names, min(model.bic, key=model.bic.get)            # doctest: +SKIP
    (('low', 'medium', 'high'), 3)
    """
    sigmas = np.asarray(sigmas, dtype=float)
    if len(sigmas) < 2:  # a mixture's covariance needs two samples
        raise DomainInputError(f"{len(sigmas)} pose sample{'s' if len(sigmas) != 1 else ''}: "
                               "the difficulty mixture needs at least two")
    # No more components than distinct samples: more cannot be told apart (scikit-learn
    # fits them with a ConvergenceWarning each).
    k_max = min(k_max, len(np.unique(sigmas, axis=0)))
    if k_max < 1:
        raise DomainInputError("need at least one sample and k_max >= 1")
    if len(sigmas) and float(sigmas.max()) > MAX_SIGMA:  # every reader's samples pass here
        raise DomainInputError(f"a standard deviation of {float(sigmas.max()):g} is more than "
                               f"{MAX_SIGMA:g}: not a localisation (its square overflows the "
                               "mixture fit)")
    try:
        fits = {}
        for k in range(1, k_max + 1):
            fits[k] = fit_mixture(sigmas, k, seed)
            report(progress, "fitting the difficulty mixtures", k, k_max)
    except ValueError as error:  # e.g. samples too alike for a covariance matrix
        raise DomainInputError(str(error)) from None
    bic = {k: float(m.bic(sigmas)) for k, m in fits.items()}
    best = fits[min(bic, key=bic.__getitem__)]
    order = np.argsort(np.linalg.norm(best.means_, axis=1), kind="stable")
    return DifficultyModel(best, order, level_names(best.n_components), bic)


def location_counts(model: DifficultyModel, samples: AmclSamples) -> dict[str, np.ndarray]:
    """How many of each location's samples fall in each difficulty level.

    The difficulty distribution of a location is its row divided by its sum.

    >>> location_counts(model, samples)["shelf1"]  # doctest: +SKIP
    array([396,  83,  21])
    """
    levels = model.assign(samples.sigmas)
    k = len(model.names)
    return {name: np.bincount(levels[samples.locations == name], minlength=k)
            for name in samples.location_names()}
