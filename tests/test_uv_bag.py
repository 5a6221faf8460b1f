"""AMCL samples from a ROS 2 bag written here with rosbags' own writer."""

from pathlib import Path

import numpy as np
import pytest

from uvcheck.errors import DomainInputError
from uvcheck.uv import load_amcl_bag, nearest_nodes

rosbags = pytest.importorskip("rosbags", reason="the optional 'rosbags' package is not installed")

ROBOT = Path(__file__).resolve().parents[1] / "models" / "robot.toml"
NODES = {"base": (0.0, 0.0), "shelf1": (3.0, 1.0), "shelf2": (6.0, 1.0), "corridor": None}
POSE_TYPE = "geometry_msgs/msg/PoseWithCovarianceStamped"


def amcl_message(types, x, y, sigmas, stamp_ns):
    """One PoseWithCovarianceStamped with the given position and x, y, yaw std deviations."""
    covariance = np.zeros(36)
    covariance[[0, 7, 35]] = np.square(sigmas)
    header = types["std_msgs/msg/Header"](
        stamp=types["builtin_interfaces/msg/Time"](sec=stamp_ns // 10**9, nanosec=stamp_ns % 10**9),
        frame_id="map")
    pose = types["geometry_msgs/msg/Pose"](
        position=types["geometry_msgs/msg/Point"](x=x, y=y, z=0.0),
        orientation=types["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0))
    with_cov = types["geometry_msgs/msg/PoseWithCovariance"](pose=pose, covariance=covariance)
    return types[POSE_TYPE](header=header, pose=with_cov)


@pytest.fixture
def bag(tmp_path):
    """Four AMCL poses, plus a decoy message on another topic."""
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_HUMBLE)
    path = tmp_path / "amcl_run"
    poses = [(2.9, 1.1, (0.03, 0.02, 0.01)), (6.2, 0.8, (0.12, 0.10, 0.08)),
             (4.5, 1.0, (0.05, 0.05, 0.03)), (0.1, -0.1, (0.02, 0.02, 0.02))]
    with Writer(path, version=9) as writer:
        amcl = writer.add_connection("/amcl_pose", POSE_TYPE, typestore=store)
        decoy = writer.add_connection("/other_pose", POSE_TYPE, typestore=store)
        for i, (x, y, sigmas) in enumerate(poses):
            stamp = (i + 1) * 10**9
            raw = store.serialize_cdr(amcl_message(store.types, x, y, sigmas, stamp), POSE_TYPE)
            writer.write(amcl, stamp, raw)
        raw = store.serialize_cdr(amcl_message(store.types, 3, 1, (9, 9, 9), 9 * 10**9), POSE_TYPE)
        writer.write(decoy, 9 * 10**9, raw)
    return path


def test_sigmas_are_square_roots_of_the_covariance_diagonal(bag):
    samples = load_amcl_bag(bag, NODES)
    # nearest nodes: (2.9, 1.1) -> shelf1, (6.2, 0.8) -> shelf2,
    # (4.5, 1.0) is 1.5 m from both shelves, the first listed wins; (0.1, -0.1) -> base
    assert samples.locations.tolist() == ["shelf1", "shelf2", "shelf1", "base"]
    assert samples.sigmas[1].tolist() == pytest.approx([0.12, 0.10, 0.08])


def test_samples_far_from_every_node_are_left_out(bag):
    samples = load_amcl_bag(bag, NODES, max_distance=0.5)
    assert samples.locations.tolist() == ["shelf1", "shelf2", "base"]


def test_a_missing_topic_is_a_clear_error(bag):
    with pytest.raises(DomainInputError, match="no topic /robot_pose"):
        load_amcl_bag(bag, NODES, topic="/robot_pose")


def test_nearest_nodes_needs_coordinates():
    with pytest.raises(DomainInputError, match="no node coordinates"):
        nearest_nodes([(0, 0)], {"base": None})
    assert nearest_nodes([(5.9, 1.0)], NODES).tolist() == ["shelf2"]


def write_bag(path, poses):
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_HUMBLE)
    with Writer(path, version=9) as writer:
        amcl = writer.add_connection("/amcl_pose", POSE_TYPE, typestore=store)
        for i, (x, y, sigmas) in enumerate(poses):
            stamp = (i + 1) * 10**9
            raw = store.serialize_cdr(amcl_message(store.types, x, y, sigmas, stamp), POSE_TYPE)
            writer.write(amcl, stamp, raw)


def test_generate_reads_a_bag(tmp_path):
    from click.testing import CliRunner

    from uvcheck.uv.cli import uv

    rng = np.random.default_rng(0)
    good = [(3.0, 1.0, s) for s in rng.normal((0.03, 0.03, 0.02), 0.003, size=(40, 3))]
    poor = [(6.0, 1.0, s) for s in rng.normal((0.12, 0.10, 0.08), 0.01, size=(40, 3))]
    write_bag(tmp_path / "run", good + poor)
    (tmp_path / "map.uvm").write_text(
        'model "m" { time_step = 5 s; }\n'
        "map { node base at (0, 0); node shelf1 at (3, 1); node shelf2 at (6, 1); start base;\n"
        "  edge base -- shelf1 : 10 s; edge shelf1 -- shelf2 : 10 s; }\n")
    out = tmp_path / "lib.uvm"
    result = CliRunner().invoke(uv, [
        "generate", "--robot", str(ROBOT), "--amcl", str(tmp_path / "run"),
        "--map", str(tmp_path / "map.uvm"), "--out", str(out), "--samples", "50",
        "--max-components", "2"])
    assert result.exit_code == 0, result.output
    text = out.read_text()
    assert "difficulty localisation { low, high }" in text
    assert "distribution difficulty_shelf1 = {low: 1};" in text
    assert "distribution difficulty_shelf2 = {high: 1};" in text
    assert "task shelf1 uv difficulty difficulty_shelf1;" in text


def test_a_bag_named_by_its_storage_file_and_filtered_by_time_and_sigma(bag):
    storage = next(bag.glob("*.db3"), None) or next(bag.glob("*.mcap"))
    assert load_amcl_bag(storage, NODES).locations.tolist() == ["shelf1", "shelf2", "shelf1",
                                                                 "base"]
    # header stamps 1..4 s: the window keeps 2 s..3 s after the first
    assert load_amcl_bag(bag, NODES, window=(1, 2)).locations.tolist() == ["shelf2", "shelf1"]
    assert load_amcl_bag(bag, NODES, max_sigma=0.06).locations.tolist() == ["shelf1", "shelf1",
                                                                            "base"]
