"""Write the synthetic AMCL localisation log `amcl_samples.csv` (see README-data.md).

Three true regimes of localisation quality (good, fair, poor) give per-sample pose
standard deviations (sigma_x, sigma_y in metres, sigma_theta in radians); six shelves see
the regimes in different proportions, from a well-featured aisle (shelf1) to a feature-poor
corner (shelf6). Re-running with the same seed writes the same file:

    python models/make_amcl_samples.py --seed 7 --rows-per-location 500
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

# Mean (sigma_x, sigma_y, sigma_theta) of each regime: centimetres to about a decimetre,
# one to five degrees; AMCL on a SCITOS-class robot in a library reports values like these.
REGIMES = {
    "good": (0.030, 0.025, 0.020),
    "fair": (0.070, 0.060, 0.045),
    "poor": (0.140, 0.120, 0.080),
}
# Relative spread inside a regime; x and y share part of it because both come from the
# width of the same particle cloud.
SPREAD = 0.15
SHARED = 0.6

# Share of time each shelf spends in each regime (good, fair, poor).
LOCATION_MIX = {
    "shelf1": (0.80, 0.15, 0.05),
    "shelf2": (0.60, 0.30, 0.10),
    "shelf3": (0.40, 0.40, 0.20),
    "shelf4": (0.25, 0.50, 0.25),
    "shelf5": (0.15, 0.35, 0.50),
    "shelf6": (0.05, 0.25, 0.70),
}


def regime_samples(mean, n, rng):
    """n positive (sigma_x, sigma_y, sigma_theta) rows around one regime's mean."""
    mean = np.asarray(mean)
    shared = rng.standard_normal((n, 1))
    own = rng.standard_normal((n, 3))
    noise = np.sqrt(SHARED) * shared + np.sqrt(1 - SHARED) * own
    noise[:, 2] = own[:, 2]  # heading error is estimated separately from position
    return np.maximum(mean * (1 + SPREAD * noise), 0.2 * mean)


def location_rows(name, mix, n, rng):
    """n rows for one shelf, its regimes drawn from ``mix``."""
    regimes = rng.choice(len(REGIMES), size=n, p=mix)
    sigmas = np.empty((n, 3))
    for index, mean in enumerate(REGIMES.values()):
        chosen = regimes == index
        sigmas[chosen] = regime_samples(mean, int(chosen.sum()), rng)
    return [(name, *row) for row in sigmas]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--rows-per-location", type=int, default=500)
    parser.add_argument("--out", type=Path, default=Path(__file__).with_name("amcl_samples.csv"))
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    with args.out.open("w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["location", "sigma_x", "sigma_y", "sigma_theta"])
        for name, mix in LOCATION_MIX.items():
            for row in location_rows(name, mix, args.rows_per_location, rng):
                writer.writerow([row[0], *(f"{v:.5f}" for v in row[1:])])


if __name__ == "__main__":
    main()
