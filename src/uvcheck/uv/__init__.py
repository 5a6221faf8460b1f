"""The UV disinfection domain: where the UV model's numbers come from.

A physical irradiation model (`radiation`) turns a robot pose in front of a shelf into a
dose rate; a Gaussian mixture over AMCL localisation uncertainty (`difficulty`) defines
the difficulty levels; Algorithm 1 (`durations`) turns both into categorical service
durations; `generate` writes them, on a map, as a complete `.uvm` model (and, if asked, as
an includable library).

Names are imported on first use so that loading the CLI (`uvcheck.uv.cli`) stays quick:
scikit-learn and matplotlib load only when the pipeline runs.
"""

from importlib import import_module

_EXPORTS = {
    "robot": ("Lamp", "Panel", "Shelf", "UVSetup", "load_setup", "source_positions",
              "shelf_cells"),
    "radiation": ("best_distance", "cell_dose_rates", "cell_irradiance", "distance_sweep",
                  "dose_rate", "first_quartile", "point_irradiance"),
    "difficulty": ("AmclSamples", "DifficultyModel", "fit_difficulty", "level_names",
                   "load_amcl_csv", "location_counts"),
    "durations": ("DurationDistribution", "bin_durations", "duration_distributions",
                  "level1_durations", "sample_pose_errors"),
    "uvm": ("location_lines", "service_block"),
    "bag": ("load_amcl_bag", "nearest_nodes"),
    "generate": ("Library", "build_library", "generate"),
    "mission": ("model_text", "read_map"),
}
_HOME = {name: module for module, names in _EXPORTS.items() for name in names}
__all__ = sorted(_HOME)


def __getattr__(name):
    if name not in _HOME:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(f".{_HOME[name]}", __name__), name)
    globals()[name] = value
    return value
