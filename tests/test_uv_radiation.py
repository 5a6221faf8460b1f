"""The irradiation model against hand computations."""

import math
from pathlib import Path

import numpy as np
import pytest

from uvcheck.errors import DomainInputError
from uvcheck.uv import (
    Lamp,
    Panel,
    Shelf,
    UVSetup,
    cell_irradiance,
    dose_rate,
    load_setup,
    point_irradiance,
    shelf_cells,
    source_positions,
)
from uvcheck.uv.radiation import posed_sources
from uvcheck.uv.robot import setup_from_dict

ROBOT = Path(__file__).resolve().parents[1] / "models" / "robot.toml"
FORWARD = np.array([[1.0, 0.0, 0.0]])


def one_source_setup(distance=1.3, **shelf):
    """One source 0.3 m ahead of the base at 0.9 m height, facing the shelf."""
    panel = Panel(strips=1, sources_per_strip=1, x_m=0.3, bottom_z_m=0.9)
    return UVSetup("one", Lamp(), panel, Shelf(**shelf), distance_m=distance)


def test_point_source_at_one_metre_matches_eta_p_over_4_pi_r2():
    # 0.1 * 8 W / (4 * pi * 1 m^2) = 0.8 / 12.566370614 = 0.0636619772 W/m^2
    assert point_irradiance(Lamp(), 1.0) == pytest.approx(0.0636619772, rel=1e-9)


def test_cell_at_an_angle_inside_the_cone():
    # Cell at (1, 0.5, 0): r^2 = 1.25, angle atan(0.5) = 26.6 deg < 45 deg;
    # 0.8 / (4 * pi * 1.25) = 0.0509295818 W/m^2.
    cells = np.array([[1.0, 0.5, 0.0]])
    value = cell_irradiance(Lamp(), np.zeros((1, 3)), FORWARD, cells)
    assert value[0] == pytest.approx(0.0509295818, rel=1e-9)


def test_cell_outside_the_cone_gets_nothing():
    # atan(1.1) = 47.7 deg > 45 deg; a cell behind the source is outside too.
    cells = np.array([[1.0, 1.1, 0.0], [-1.0, 0.0, 0.0], [1.0, 0.0, 1.1]])
    assert cell_irradiance(Lamp(), np.zeros((1, 3)), FORWARD, cells).tolist() == [0, 0, 0]


def test_narrower_cone_from_the_file_cuts_the_same_cell():
    cells = np.array([[1.0, 0.5, 0.0]])  # 26.6 deg off axis
    narrow = Lamp(cone_half_angle_deg=22.5)
    assert cell_irradiance(narrow, np.zeros((1, 3)), FORWARD, cells)[0] == 0


def test_cells_sum_over_sources():
    # Two sources at y = +-0.5, cell straight ahead at 1 m: r^2 = 1.25 each.
    sources = np.array([[0.0, 0.5, 0.0], [0.0, -0.5, 0.0]])
    axes = np.repeat(FORWARD, 2, axis=0)
    value = cell_irradiance(Lamp(), sources, axes, np.array([[1.0, 0.0, 0.0]]))
    assert value[0] == pytest.approx(2 * 0.0509295818, rel=1e-9)


def test_shelf_dose_rate_is_the_first_quartile_of_hand_computed_cells():
    # A 1-row shelf of four 0.25 m cells at height 0.9 m, 1 m from the source:
    # cell centres y = 0.375, 0.125, -0.125, -0.375 (all inside the 45 deg cone).
    setup = one_source_setup(width_m=1.0, height_m=0.25, bottom_z_m=0.775, cell_m=0.25)
    by_hand = [0.8 / (4 * math.pi * (1 + y * y)) for y in (0.375, 0.125, -0.125, -0.375)]
    assert dose_rate(setup)[0] == pytest.approx(np.percentile(by_hand, 25), rel=1e-12)
    # linear interpolation: sorted v0 <= v1, Q1 = v0 + 0.75 (v1 - v0)
    low, high = sorted(by_hand)[:2]
    assert dose_rate(setup)[0] == pytest.approx(low + 0.75 * (high - low), rel=1e-12)


def test_shelf_grid_tiles_the_shelf():
    cells, (rows, cols) = shelf_cells(Shelf(width_m=1.0, height_m=1.8, cell_m=0.05), 1.0)
    assert (rows, cols) == (36, 20)
    assert cells[:, 0].tolist() == [1.0] * 720
    assert cells[:, 1].min() == pytest.approx(-0.475) and cells[:, 2].max() == pytest.approx(1.775)


def test_rotation_moves_an_off_centre_panel():
    # A source 0.3 m ahead of the base; robot turned 30 deg left:
    # (0.3 cos 30, 0.3 sin 30) = (0.259808, 0.15), axis (cos 30, sin 30).
    setup = one_source_setup()
    sources, axes = posed_sources(setup, [(0.0, 0.0, math.radians(30))])
    assert sources[0, 0].tolist() == pytest.approx([0.2598076, 0.15, 0.9], abs=1e-6)
    assert axes[0, 0].tolist() == pytest.approx([0.8660254, 0.5, 0.0], abs=1e-6)


def test_moving_towards_the_shelf_equals_a_shorter_dwell_distance():
    setup = load_setup(ROBOT)
    assert dose_rate(setup, (0.1, 0, 0))[0] == pytest.approx(dose_rate(setup.at_distance(0.9))[0])


def test_poses_are_vectorised_and_independent():
    setup = load_setup(ROBOT)
    poses = [(0.0, 0.0, 0.0), (0.05, -0.1, 0.03), (-0.2, 0.1, -0.05)]
    together = dose_rate(setup, poses)
    assert together.tolist() == pytest.approx([dose_rate(setup, p)[0] for p in poses])


def test_shipped_robot_file_describes_a_4_by_10_panel():
    setup = load_setup(ROBOT)
    assert source_positions(setup.panel).shape == (40, 3)
    assert (setup.lamp.power_w, setup.lamp.efficiency, setup.distance_m) == (8.0, 0.1, 1.0)


def test_unknown_key_in_robot_file_is_an_error():
    with pytest.raises(DomainInputError, match="unknown key.*powr_w"):
        setup_from_dict({"lamp": {"powr_w": 8}})


def test_panel_behind_the_shelf_is_an_error():
    with pytest.raises(DomainInputError, match="in front of the panel"):
        setup_from_dict({"panel": {"x_m": 0.5}, "dwell": {"distance_m": 0.4}})


# ---- the robot file's schema: every wrong value one located line ---------------------------
ROBOT_TEXT = ROBOT.read_text()


LAMP_BLOCK = ROBOT_TEXT[ROBOT_TEXT.index("[lamp]"):ROBOT_TEXT.index("[panel]")]


@pytest.mark.parametrize("old, new, at, message", [
    (LAMP_BLOCK, "lamp = 5\n", "5\n", "lamp must be a table [lamp], not 5"),
    ("strips = 4", 'strips = "four"', '"four"',
     "[panel] strips must be a whole number, not 'four'"),
    ("strips = 4", "strips = 2.5", "2.5", "[panel] strips must be a whole number, not 2.5"),
    ("strips = 4", "strips = true", "true", "[panel] strips must be a whole number, not True"),
    ("power_w = 8.0", "power_w = inf", "inf", "[lamp] power_w must be a finite number, not inf"),
    ("power_w = 8.0", "power_w = nan", "nan", "[lamp] power_w must be a finite number, not nan"),
    ("power_w = 8.0", 'power_w = "8"', '"8"', "[lamp] power_w must be a finite number, not '8'"),
    ("power_w = 8.0", "power_w = 0", "0 ", "need power_w > 0 and 0 < efficiency <= 1"),
    ("cell_m = 0.05", "cell_m = 1e-6", "1e-6",
     "40 sources and 1,800,000 x 1,000,000 shelf cells are 72,000,000,000,000 source-cell pairs, "
     "more than 1,000,000: use larger cells (cell_m) or fewer sources"),
    ("cell_m = 0.05", "cell_m = 1e-300", "1e-300",
     "40 sources and 1,000,000,000,000,000,000 x 1,000,000,000,000,000,000 shelf cells are "
     + f"{40 * 10**36:,} source-cell pairs, more than 1,000,000: use larger cells (cell_m) or "
       "fewer sources"),
    ("strips = 4\nsources_per_strip = 10", "strips = 100000\nsources_per_strip = 100000",
     "100000", "10,000,000,000 sources and 36 x 20 shelf cells are 7,200,000,000,000 "
             "source-cell pairs, more than 1,000,000: use larger cells (cell_m) or fewer "
             "sources"),
    ('name = "SCITOS', 'nmae = "SCITOS', '"SCITOS',
     "unknown key(s): nmae (expected name, [lamp], [panel], [shelf], [dwell], [pose_error])"),
    ("distance_m = 1.0", "distance_m = 0.1", "0.1",
     "the shelf must be in front of the panel (distance_m > panel x_m)"),
    ("strips = 4", "strips = ", "\nsources_per", "Invalid value"),
])
def test_a_bad_robot_file_is_one_line_at_its_value(tmp_path, old, new, at, message):
    from uvcheck.uv.robot import load_setup
    path = tmp_path / "robot.toml"
    assert old in ROBOT_TEXT
    text = ROBOT_TEXT.replace(old, new, 1)
    path.write_text(text)
    with pytest.raises(DomainInputError) as caught:
        load_setup(path)
    offset = text.index(at, text.index(new) if new in text else 0)
    line = text.count("\n", 0, offset) + 1
    column = offset - (text.rfind("\n", 0, offset) + 1) + 1
    assert str(caught.value) == f"{path}:{line}:{column}: {message}"


def test_a_robot_file_that_is_not_text_is_one_line(tmp_path):
    from uvcheck.errors import FileAccessError
    from uvcheck.uv.robot import load_setup
    path = tmp_path / "robot.toml"
    path.write_bytes(ROBOT_TEXT.replace("SCITOS", "SC\xceTOS").encode("latin-1"))
    with pytest.raises(FileAccessError, match=r"robot\.toml:8:11: not UTF-8 text"):
        load_setup(path)
