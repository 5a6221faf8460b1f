"""AMCL logs as users have them: rostopic echo -p exports, ROS 2 bags, the start-up
transient, rows of the wrong shape, and a duration that cannot be generated."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from uvcheck.cli import main
from uvcheck.errors import DomainInputError, UsageError
from uvcheck.uv import load_amcl_csv, load_setup
from uvcheck.uv.amcl_csv import is_rostopic_export, read_export
from uvcheck.uv.bag import PoseLog, is_bag
from uvcheck.uv.difficulty import read_csv
from uvcheck.uv.durations import duration_distributions
from uvcheck.uv.generate import load_samples

ROBOT = Path(__file__).resolve().parents[1] / "models" / "robot.toml"
NODES = {"base": (0.0, 0.0), "shelf1": (3.0, 1.0), "shelf2": (6.0, 1.0)}
MAP = ('model "m" { time_step = 5 s; }\n'
       "map { node base at (0, 0); node shelf1 at (3, 1); node shelf2 at (6, 1); start base;\n"
       "  edge base -- shelf1 : 10 s; edge shelf1 -- shelf2 : 10 s; }\n")
HEADER = (["%time", "field.header.seq", "field.header.stamp", "field.header.frame_id"]
          + [f"field.pose.pose.position.{a}" for a in "xyz"]
          + [f"field.pose.pose.orientation.{a}" for a in "xyzw"]
          + [f"field.pose.covariance{i}" for i in range(36)])


def export_row(seq, seconds, x, y, sigmas) -> str:
    covariance = np.zeros(36)
    covariance[[0, 7, 35]] = np.square(sigmas)
    stamp = int(seconds * 1e9)
    return ",".join([str(stamp + 1000), str(seq), str(stamp), "map", repr(x), repr(y), "0.0",
                     "0.0", "0.0", "0.0", "1.0", *(repr(float(c)) for c in covariance)])


def write_export(path: Path, poses) -> Path:
    """``rostopic echo -p /amcl_pose``: poses are (seconds, x, y, (sx, sy, stheta))."""
    lines = [",".join(HEADER)] + [export_row(i, *pose) for i, pose in enumerate(poses)]
    path.write_text("\n".join(lines) + "\n")
    return path


def noisy(rng, n, mean, spread, x, y, t0=0.0):
    return [(t0 + i, x, y, tuple(s)) for i, s in enumerate(rng.normal(mean, spread, (n, 3)))]


def test_an_export_reads_as_a_bag_would(tmp_path):
    path = write_export(tmp_path / "amcl.csv", [(100.0, 2.9, 1.1, (0.03, 0.02, 0.01)),
                                               (101.5, 6.2, 0.8, (0.12, 0.10, 0.08))])
    assert is_rostopic_export(read_csv(path)) and not is_rostopic_export(read_csv(ROBOT))
    log = read_export(path)
    assert log.positions.tolist() == [[2.9, 1.1], [6.2, 0.8]]
    assert log.sigmas == pytest.approx(np.array([[0.03, 0.02, 0.01], [0.12, 0.10, 0.08]]))
    assert log.times.tolist() == [100.0, 101.5]
    samples = load_samples(path, NODES)
    assert samples.locations.tolist() == ["shelf1", "shelf2"]


def test_the_start_up_transient_is_filtered_by_time_and_sigma():
    log = PoseLog(np.zeros((4, 2)), np.array([[0.9, 0.8, 0.5], [0.4, 0.3, 0.2],
                                              [0.03, 0.03, 0.01], [0.05, 0.04, 0.02]]),
                  np.array([10.0, 20.0, 45.0, 70.0]))
    assert len(log.settled((30, None)).sigmas) == 2       # 35 s and 60 s after the first
    assert len(log.settled((None, 40)).sigmas) == 3
    assert len(log.settled(max_sigma=0.5).sigmas) == 3
    with pytest.raises(DomainInputError, match=r"no AMCL pose left after the filters "
                       r"\(--time-window 100:, --max-sigma 0.5\)"):
        log.settled((100, None), 0.5)
    with pytest.raises(UsageError, match="--time-window needs a log with times"):
        PoseLog(log.positions, log.sigmas).settled((30, None))


def test_generate_from_an_export_skips_the_transient(tmp_path):
    rng = np.random.default_rng(0)
    start_up = noisy(rng, 20, (0.6, 0.6, 0.3), 0.05, 0.0, 0.0)
    good = noisy(rng, 40, (0.03, 0.03, 0.02), 0.003, 3.0, 1.0, t0=60)
    poor = noisy(rng, 40, (0.12, 0.10, 0.08), 0.01, 6.0, 1.0, t0=120)
    amcl = write_export(tmp_path / "amcl.csv", start_up + good + poor)
    (tmp_path / "map.uvm").write_text(MAP)
    out = tmp_path / "m.uvm"
    args = ["uv", "generate", "--robot", ROBOT, "--amcl", amcl, "--map", tmp_path / "map.uvm",
            "--out", out, "--samples", "50", "--max-components", "2"]
    result = CliRunner().invoke(main, [str(a) for a in args + ["--time-window", "30:"]])
    assert result.exit_code == 0, result.output
    text = out.read_text()
    assert "distribution difficulty_shelf1 = {low: 1};" in text
    assert "distribution difficulty_shelf2 = {high: 1};" in text
    assert "difficulty_base" not in text   # the start-up poses at the base are gone
    again = CliRunner().invoke(main, [str(a) for a in args + ["--max-sigma", "0.3"]])
    assert again.exit_code == 0 and out.read_text() == text
    bad = CliRunner().invoke(main, [str(a) for a in args + ["--time-window", "5"]])
    assert bad.exit_code == 2 and "is not START:END in seconds" in bad.output


def test_a_row_of_the_wrong_shape_is_a_located_error(tmp_path):
    path = tmp_path / "amcl.csv"
    path.write_text("location,sigma_x,sigma_y,sigma_theta\nshelf1,0.03,0.02,0.01\nshelf1,0.03\n")
    with pytest.raises(DomainInputError) as caught:
        load_amcl_csv(path)
    assert str(caught.value) == (f"{path}:3: expected 4 fields (location, sigma_x, sigma_y, "
                                 "sigma_theta), got 2: 'shelf1,0.03'")
    (tmp_path / "map.uvm").write_text(MAP)
    result = CliRunner().invoke(main, ["uv", "generate", "--robot", str(ROBOT), "--amcl",
                                       str(path), "--map", str(tmp_path / "map.uvm"),
                                       "--out", str(tmp_path / "m.uvm")])
    assert result.exit_code == 2 and result.stderr == str(caught.value) + "\n"
    export = write_export(tmp_path / "export.csv", [(1.0, 0, 0, (0.1, 0.1, 0.1))])
    export.write_text(export.read_text() + "5,1,5,map,0.0\n")
    with pytest.raises(DomainInputError, match=r"export.csv:3: expected 47 fields as in the "
                       r"header, got 5"):
        read_export(export)


def test_a_duration_that_cannot_be_generated_names_the_level_and_its_sigma():
    setup = load_setup(ROBOT)
    with pytest.raises(DomainInputError) as caught:
        duration_distributions(setup, [(0.03, 0.03, 0.02), (0.9, 0.9, 0.5)], 500, seed=1,
                               names=("low", "high"))
    message = str(caught.value)
    assert message.startswith("difficulty level high (sigma_x 0.900 m, sigma_y 0.900 m, "
                              "sigma_theta 28.65 deg): ")
    assert message.endswith("of 500 sampled poses leave more than a quarter of the shelf "
                            "unlit; move the dwell pose or check the robot file")


def test_a_ros2_bag_is_named_by_its_folder_or_its_storage_file(tmp_path):
    folder = tmp_path / "run"
    folder.mkdir()
    (folder / "metadata.yaml").write_text("rosbag2_bagfile_information: {}\n")
    (folder / "run_0.db3").write_bytes(b"")
    assert is_bag(folder) and is_bag(folder / "run_0.db3") and is_bag("x.bag")
    assert not is_bag(tmp_path / "amcl.csv")


def test_an_export_row_is_located_at_its_own_line_after_a_quoted_line_break(tmp_path):
    """A quoted field spanning two lines moved every later error a line up."""
    export = write_export(tmp_path / "export.csv", [(1.0, 0, 0, (0.1, 0.1, 0.1))])
    rows = export.read_text().splitlines()
    quoted = rows[1].replace(",map,", ',"map\nframe",')
    export.write_text("\n".join([rows[0], quoted, "5,1,5,map,0.0"]) + "\n")
    with pytest.raises(DomainInputError, match=r"export.csv:4: expected 47 fields"):
        read_export(export)
