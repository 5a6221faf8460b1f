"""Algorithm 1 of the supplement: service-duration distributions per difficulty level.

For each difficulty level c, with sigma_c the component's mean standard deviations,
sample pose errors dx ~ N(0, diag(sigma_c^2)) around the dwell pose, compute the shelf's
dose rate there, the time to deliver the level-1 dose (100 J/m^2), and fit a categorical
distribution over 5 s bins (durations rounded up to the next multiple of the bin).
Higher levels follow from the log-linear rule in the language (``loglinear (1, 2, 4)``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from uvcheck.errors import DomainInputError
from uvcheck.progress import Report, report

from .radiation import dose_rate
from .robot import UVSetup

LEVEL1_DOSE = 100.0  # J/m^2, D90 (supplement Sec. I-B.1)
BIN_S = 5


@dataclass(frozen=True)
class DurationDistribution:
    """A categorical distribution of level-1 service time: bin seconds -> sample count."""

    counts: dict[int, int]
    unlit: int = 0  # poses redrawn because they left over a quarter of the shelf dark

    @property
    def total(self) -> int:
        """The number of sampled poses."""
        return sum(self.counts.values())

    def probabilities(self) -> dict[int, float]:
        """Bin seconds -> frequency.

        >>> DurationDistribution({60: 1, 65: 3}).probabilities()
        {60: 0.25, 65: 0.75}
        """
        return {s: c / self.total for s, c in self.counts.items()}

    def mean(self) -> float:
        """Expected duration in seconds.

        >>> DurationDistribution({60: 1, 65: 3}).mean()
        63.75
        """
        return sum(s * c for s, c in self.counts.items()) / self.total


def sample_pose_errors(sigma, n: int, rng: np.random.Generator,
                       toward_shelf_share: float | None = None) -> np.ndarray:
    """n pose errors (dx, dy, dtheta) with independent normal components of std ``sigma``.

    With ``toward_shelf_share`` s, each dx keeps its size and points towards the shelf
    (dx > 0) with probability s, drawn after the normal errors (unset: no further draws, the
    symmetric errors as they are).

    >>> sample_pose_errors((0.1, 0.1, 0.05), 4, np.random.default_rng(0)).shape
    (4, 3)
    >>> bool((sample_pose_errors((0.1, 0.1, 0.05), 50, np.random.default_rng(0), 1.0)[:, 0]
    ...       >= 0).all())
    True
    """
    errors = rng.normal(0.0, np.asarray(sigma, dtype=float), size=(n, 3))
    if toward_shelf_share is not None:
        if not 0.0 <= toward_shelf_share <= 1.0:
            raise DomainInputError("[pose_error] toward_shelf_share must be in [0, 1]")
        toward = rng.random(n) < toward_shelf_share
        errors[:, 0] = np.where(toward, 1.0, -1.0) * np.abs(errors[:, 0])
    return errors


def bin_durations(seconds, bin_s: int = BIN_S) -> dict[int, int]:
    """Counts per bin, each duration rounded up to a multiple of ``bin_s`` seconds.

    >>> bin_durations([40.0, 40.2, 44.9, 45.0])
    {40: 1, 45: 3}
    """
    bins = np.ceil(np.asarray(seconds, dtype=float) / bin_s).astype(int) * bin_s
    values, counts = np.unique(bins, return_counts=True)
    return {int(v): int(c) for v, c in zip(values, counts)}


def level1_durations(setup: UVSetup, sigma, samples: int, rng: np.random.Generator,
                     dose: float = LEVEL1_DOSE, bin_s: int = BIN_S,
                     max_unlit_share: float = 0.05) -> DurationDistribution:
    """Lines 4-13 of Algorithm 1 for one difficulty level.

    A pose whose first-quartile dose rate is zero can never reach the dose (a real robot
    would re-position), so it is drawn again; the redraws are counted, and more than
    ``max_unlit_share`` of unlit poses is an error because the dwell pose then does not
    treat the shelf under this localisation error. Redrawing keeps the count at
    ``samples``, so the probabilities stay exact decimal fractions.

    >>> rng = np.random.default_rng(1)
    >>> level1_durations(setup, (0.03, 0.03, 0.02), 500, rng).mean()  # doctest: +SKIP
    65.4
    """
    share = setup.pose_error.toward_shelf_share
    rates = dose_rate(setup, sample_pose_errors(sigma, samples, rng, share))
    dark = np.flatnonzero(rates <= 0)
    if len(dark) > max_unlit_share * samples:
        raise DomainInputError(f"{len(dark)} of {samples} sampled poses leave more than a quarter "
                         "of the shelf unlit; move the dwell pose or check the robot file")
    redrawn = 0
    while len(dark):
        redrawn += len(dark)
        rates[dark] = dose_rate(setup, sample_pose_errors(sigma, len(dark), rng, share))
        dark = dark[rates[dark] <= 0]
    return DurationDistribution(bin_durations(dose / rates, bin_s), redrawn)


def duration_distributions(setup: UVSetup, component_sigmas, samples: int, seed: int,
                           names: tuple[str, ...] | None = None,
                           progress: Report | None = None,
                           **options) -> list[DurationDistribution]:
    """Algorithm 1: one level-1 duration distribution per (ordered) difficulty level.

    Each level draws from its own stream ``default_rng([seed, level])`` so adding a level
    or changing one level's sigma leaves the others' samples unchanged. A level whose
    poses leave the shelf unlit is named in the error, with its sigma (``names``: the
    levels' names, default their numbers).

    >>> dists = duration_distributions(setup, model.means, 2000, seed=1)  # doctest: +SKIP
    >>> [round(d.mean(), 1) for d in dists]                                  # doctest: +SKIP
    [65.4, 67.5, 73.6]
    """
    dists = []
    levels = np.asarray(component_sigmas, dtype=float)
    for level, sigma in enumerate(levels):
        try:
            dists.append(level1_durations(setup, sigma, samples,
                                          np.random.default_rng([seed, level]), **options))
            report(progress, "Algorithm 1 by difficulty level", level + 1, len(levels))
        except DomainInputError as error:
            name = names[level] if names else str(level)
            raise DomainInputError(
                f"difficulty level {name} (sigma_x {sigma[0]:.3f} m, sigma_y {sigma[1]:.3f} m, "
                f"sigma_theta {np.degrees(sigma[2]):.2f} deg): {error.message}") from None
    return dists
