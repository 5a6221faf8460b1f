"""Map, model-map, AMCL log and bag inputs go through the one reader: a FIFO, a device or a
directory is one line with exit code 2, at once (not a wait for a writer, nor a read of
`/dev/zero` until memory runs out)."""
from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck.cli import main

MODELS = Path(__file__).resolve().parent.parent / "models"
ROBOT = MODELS / "robot.toml"


HANG_SECONDS = 120


class _Blocked(Exception):
    pass


def _unblocked(call, *args, **kwargs):
    """`call(*args, **kwargs)`, or a test failure if it blocks (a FIFO read waits for a
    writer forever); the bound is a hang's, far above an answer's time under load."""
    def blocked(*_):
        raise _Blocked
    previous = signal.signal(signal.SIGALRM, blocked)
    signal.alarm(HANG_SECONDS)
    try:
        return call(*args, **kwargs)
    except _Blocked:
        pytest.fail(f"{call.__name__}{args} waited for {HANG_SECONDS} s")
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def _invoke(args: list[str]):
    return _unblocked(CliRunner().invoke, main, args, catch_exceptions=False)


def _special(tmp_path: Path, kind: str, name: str) -> tuple[str, str]:
    """A path of `kind` named like `name`, and what the reader calls it."""
    if kind == "fifo":
        path = tmp_path / name
        os.mkfifo(path)
        return str(path), "a named pipe (FIFO)"
    if kind == "zero":
        path = tmp_path / name
        path.symlink_to("/dev/zero")
        return str(path), "a character device"
    path = tmp_path / name
    path.mkdir()
    return str(path), "a directory"


KINDS = ["fifo", "zero", "directory"]
FILE_KINDS = ["fifo", "zero"]  # a directory: click's own check (dir_okay=False) refuses it


@pytest.mark.parametrize("kind", FILE_KINDS)
def test_maps_import_reads_only_regular_files(tmp_path, kind):
    path, called = _special(tmp_path, kind, "site.yaml")
    result = _invoke(["maps", "import", path, "--out", str(tmp_path / "m.uvm")])
    assert result.exit_code == 2 and not (tmp_path / "m.uvm").exists()
    assert result.stderr == f"{path}: is {called}, expected a STRANDS map (YAML or .tmap)\n"


@pytest.mark.parametrize("kind", FILE_KINDS)
def test_maps_plot_reads_only_regular_files(tmp_path, kind):
    path, called = _special(tmp_path, kind, "m.uvm")
    result = _invoke(["maps", "plot", path, "--out", str(tmp_path / "p.png")])
    assert result.exit_code == 2 and not (tmp_path / "p.png").exists()
    assert result.stderr == f"{path}: is {called}, expected a .uvm file\n"


@pytest.mark.parametrize("kind", KINDS)
def test_uv_generate_reads_only_regular_amcl_logs(tmp_path, kind):
    path, called = _special(tmp_path, kind, "amcl.csv")
    out = tmp_path / "u.uvm"
    result = _invoke(["uv", "generate", "--robot", str(ROBOT), "--amcl", path,
                      "--map", str(MODELS / "uv_tiny.uvm"), "--out", str(out)])
    assert result.exit_code == 2 and not out.exists()
    assert result.stderr == f"{path}: is {called}, expected an AMCL CSV (or a ROS bag)\n"


@pytest.mark.slow
def test_uv_distance_reads_only_regular_amcl_logs(tmp_path):
    path, called = _special(tmp_path, "fifo", "amcl.csv")
    result = _invoke(["uv", "distance", "--robot", str(MODELS / "robot_smooth.toml"),
                      "--amcl", path, "--at", "0.5"])
    assert result.exit_code == 2
    assert result.stderr == f"{path}: is {called}, expected an AMCL CSV (or a ROS bag)\n"


@pytest.mark.parametrize("layout, shown, expected", [
    ("run.bag", "run.bag", "a ROS bag"),
    ("bag/metadata.yaml", "bag/metadata.yaml", "a ROS 2 bag's metadata"),
    ("bag/run_0.db3", "bag/run_0.db3", "a ROS 2 bag's storage file"),
])
def test_bag_files_are_checked_before_the_bag_library_opens_them(tmp_path, layout, shown,
                                                                 expected):
    (tmp_path / "bag").mkdir()
    if layout != "bag/metadata.yaml":
        (tmp_path / "bag" / "metadata.yaml").write_text("rosbag2_bagfile_information: {}\n")
    os.mkfifo(tmp_path / layout)
    given = tmp_path / ("run.bag" if layout == "run.bag" else "bag")
    out = tmp_path / "u.uvm"
    result = _invoke(["uv", "generate", "--robot", str(ROBOT), "--amcl", str(given),
                      "--map", str(MODELS / "uv_tiny.uvm"), "--out", str(out)])
    assert result.exit_code == 2 and not out.exists()
    assert result.stderr == f"{tmp_path / shown}: is a named pipe (FIFO), expected {expected}\n"


def test_an_empty_amcl_csv_is_a_missing_header(tmp_path):
    path = tmp_path / "amcl.csv"
    path.write_text("")
    result = _invoke(["uv", "generate", "--robot", str(ROBOT), "--amcl", str(path),
                      "--map", str(MODELS / "uv_tiny.uvm"), "--out", str(tmp_path / "u.uvm")])
    assert result.exit_code == 2
    assert "missing column(s) location, sigma_x, sigma_y, sigma_theta" in result.stderr


def test_the_sweep_model_hash_reads_through_the_reader(tmp_path):
    from uvcheck.errors import FileAccessError
    from uvcheck.sweeps.cells import model_sha256
    path, _ = _special(tmp_path, "fifo", "m.uvm")
    with pytest.raises(FileAccessError, match=r"is a named pipe \(FIFO\), expected a .uvm"):
        _unblocked(model_sha256, Path(path), None)


@pytest.mark.parametrize("row, message", [
    ("shelf1,abc,0.1,0.1", "3: could not convert string to float: 'abc'"),
    ("shelf1,-1,0.1,0.1", "3: standard deviations must be finite and >= 0"),
    ("shelf1,0.1,nan,0.1", "3: standard deviations must be finite and >= 0"),
])
def test_a_bad_amcl_sample_names_its_line(tmp_path, row, message):
    path = tmp_path / "amcl.csv"
    path.write_text(f"location,sigma_x,sigma_y,sigma_theta\nshelf1,0.1,0.1,0.1\n{row}\n")
    result = _invoke(["uv", "generate", "--robot", str(ROBOT), "--amcl", str(path),
                      "--map", str(MODELS / "uv_tiny.uvm"), "--out", str(tmp_path / "u.uvm")])
    assert result.exit_code == 2
    assert result.stderr == f"{path}:{message}\n"
