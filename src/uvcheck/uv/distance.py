"""Where to dwell: the shelf's dose rate against the dwell distance, and what Algorithm 1
makes of a distance (`uvcheck uv distance`).

The printed numbers back docs/uv-domain.md §3: the best distance, the distances within a
few per cent of it (a plateau is not a point), how jagged the curve is, and the width of the
duration distributions at chosen distances.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from uvcheck.progress import Report, report

from .durations import LEVEL1_DOSE, DurationDistribution, duration_distributions
from .radiation import distance_sweep, dose_rate
from .robot import UVSetup

NEAR_BEST = 0.05  # "near the best": at least 95 % of the best dose rate


@dataclass(frozen=True)
class DistanceSweep:
    """Dose rate (W/m^2) per dwell distance (m), at the exact dwell pose."""

    distances: np.ndarray
    rates: np.ndarray

    @property
    def best(self) -> tuple[float, float]:
        """The distance with the highest rate, and the rate.

        >>> DistanceSweep(np.array([0.5, 0.6]), np.array([1.0, 2.0])).best
        (0.6, 2.0)
        """
        i = int(np.argmax(self.rates))
        return float(self.distances[i]), float(self.rates[i])

    def near_best(self, share: float = NEAR_BEST) -> np.ndarray:
        """The distances whose rate is within ``share`` of the best.

        >>> DistanceSweep(np.array([0.5, 0.6, 0.7]), np.array([1.95, 2.0, 1.5])).near_best()
        array([0.5, 0.6])
        """
        return self.distances[self.rates >= (1 - share) * self.best[1]]

    def peaks(self) -> int:
        """Interior local maxima of the rate once the shelf is lit: none or one for a curve
        that falls from (or rises to) one optimum, many for a jagged one.

        >>> DistanceSweep(np.arange(6.0), np.array([0.0, 2.0, 1.5, 1.75, 1.0, 0.5])).peaks()
        1
        """
        lit = np.flatnonzero(self.rates > 0)
        r = self.rates[lit[0]:] if len(lit) else self.rates[:0]
        return int(((r[1:-1] > r[:-2]) & (r[1:-1] > r[2:])).sum())


def sweep(setup: UVSetup, start: float, stop: float, step: float,
          progress: Report | None = None) -> DistanceSweep:
    """The dose rate from ``start`` to ``stop`` metres in steps of ``step``."""
    distances = np.round(np.arange(start, stop + step / 2, step), 6)
    return DistanceSweep(distances, distance_sweep(setup, distances, progress))


# One pose error per axis, as docs/uv-domain.md §5 quotes them: (dx, dy, dtheta), m and rad.
SENSITIVITY_POSES = ((0.1, 0.0, 0.0), (-0.1, 0.0, 0.0), (0.0, 0.1, 0.0), (0.0, 0.0, 0.05))


def sensitivity(setup: UVSetup, poses=SENSITIVITY_POSES) -> list[tuple[tuple, float]]:
    """The relative change of the dose rate at the dwell distance for each pose error.

    >>> [round(c, 3) for _, c in sensitivity(setup)]  # doctest: +SKIP
    [0.032, ...]
    """
    rates = dose_rate(setup, [(0.0, 0.0, 0.0), *poses])
    return [(pose, float(rate / rates[0] - 1)) for pose, rate in zip(poses, rates[1:])]


def format_sensitivity(setup: UVSetup) -> list[str]:
    """One line per pose error of `sensitivity`."""
    lines = [f"at d = {setup.distance_m:g} m, dose rate change for a pose error "
             "(dx m, dy m, dtheta rad):"]
    for (dx, dy, dt), change in sensitivity(setup):
        lines.append(f"  ({dx:+g}, {dy:+g}, {dt:+g}): {change:+.1%}")
    return lines


@dataclass(frozen=True)
class Spread:
    """One level's level-1 duration distribution at one dwell distance."""

    distance_m: float
    level: str
    durations: DurationDistribution

    @property
    def std(self) -> float:
        """Standard deviation of the binned durations (s).

        >>> round(Spread(1.0, "low", DurationDistribution({60: 1, 70: 1})).std, 6)
        5.0
        """
        mean = self.durations.mean()
        probs = self.durations.probabilities()
        return float(np.sqrt(sum(p * (s - mean) ** 2 for s, p in probs.items())))


def spreads(setup: UVSetup, names, sigmas, distances, samples: int, seed: int,
            progress: Report | None = None) -> list[Spread]:
    """Algorithm 1 at each distance, reporting rather than refusing poses that leave the shelf
    dark (their redraws are counted in each distribution's ``unlit``)."""
    out = []
    for k, d in enumerate(distances, start=1):
        dists = duration_distributions(setup.at_distance(float(d)), sigmas, samples, seed,
                                       max_unlit_share=1.0)
        out += [Spread(float(d), name, dist) for name, dist in zip(names, dists)]
        report(progress, "Algorithm 1 by distance", k, len(distances))
    return out


def format_sweep(result: DistanceSweep, every: float = 0.05) -> list[str]:
    """The table (every ``every`` metres) and the summary lines."""
    lines = ["d (m)  Q1 dose rate (W/m^2)  time to 100 J/m^2 (s)"]
    picked = np.isclose(np.round(result.distances / every) * every, result.distances)
    for d, r in zip(result.distances[picked], result.rates[picked]):
        lines.append(f"{d:5.2f}  {r:20.3f}  " + (f"{LEVEL1_DOSE / r:21.1f}" if r > 0 else
                                                 f"{'never':>21}"))
    best_d, best_r = result.best
    near = result.near_best()
    lines += [f"best: d = {best_d:.2f} m, {best_r:.3f} W/m^2 ({LEVEL1_DOSE / best_r:.1f} s)",
              f"within {NEAR_BEST:.0%} of the best: {len(near)} of {len(result.distances)} "
              f"distances, {near.min():.2f} to {near.max():.2f} m",
              f"local maxima once the shelf is lit: {result.peaks()}"]
    return lines


def format_spreads(rows: list[Spread]) -> list[str]:
    """One line per distance and level: mean, standard deviation, bins, dark redraws."""
    lines = ["d (m)  level   mean (s)  std (s)  bins (s)  poses redrawn (dark)"]
    for row in rows:
        bins = sorted(row.durations.counts)
        span = f"{bins[0]}-{bins[-1]}"
        lines.append(f"{row.distance_m:5.2f}  {row.level:<7} {row.durations.mean():8.1f}  "
                     f"{row.std:7.2f}  {span:<9} {row.durations.unlit} of "
                     f"{row.durations.total}")
    return lines
