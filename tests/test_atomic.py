"""Atomic outputs: an interrupted run leaves the old file or none, never a partial one.

`uvcheck.files.write_atomic` writes into a temporary file beside the target and renames it
over the target. Interrupting it anywhere — in the middle of writing the temporary file,
just before the rename, between the two files of `--export-prism` — must leave each output
either as it was before (or absent) or complete, and no temporary file behind.

Three ways in: in-process (a write that raises KeyboardInterrupt half-way), a real SIGINT
that the process sends itself at a chosen point of the write, and SIGINT from outside at
moments of a real run that the test sees (the invariant must hold for all). The processes
interrupted set Ctrl-C's handling themselves, so the tests pass however pytest was started
(in the background SIGINT is ignored).
"""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

import uvcheck.files as files
from uvcheck.cli import main
from uvcheck.files import write_atomic

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO / "models"
SCRIPT = Path(sys.executable).with_name("uvcheck")
OLD_MODEL, OLD_PROPS = "// the previous export\n", "// the previous properties\n"


def docs_example() -> str:
    text = (REPO / "docs" / "language.md").read_text(encoding="utf-8")
    return re.search(r"```\n(// uv_mini.*?)```", text, re.S).group(1)


def stray(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


class _HalfWriter:
    """A file whose write stops half-way with KeyboardInterrupt (Ctrl-C in mid-write)."""

    def __init__(self, real):
        self.real = real

    def write(self, data):
        self.real.write(data[:len(data) // 2])
        self.real.flush()
        raise KeyboardInterrupt

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.real.close()
        return False


# ---- write_atomic itself --------------------------------------------------------------------
@pytest.mark.parametrize("data", ["text é\n" * 10_000, b"\x00bytes\xff" * 10_000])
@pytest.mark.parametrize("old", [None, "old content\n"])
def test_interrupted_in_mid_write_leaves_the_old_file_or_none(tmp_path, monkeypatch, data, old):
    target = tmp_path / "out.prism"
    if old is not None:
        target.write_text(old)
    real_fdopen = os.fdopen
    monkeypatch.setattr(files.os, "fdopen", lambda *a, **k: _HalfWriter(real_fdopen(*a, **k)))
    with pytest.raises(KeyboardInterrupt):
        write_atomic(target, data)
    assert (target.read_text() == old) if old is not None else not target.exists()
    assert stray(tmp_path) == []


@pytest.mark.parametrize("old", [None, "old content\n"])
def test_interrupted_before_the_rename_leaves_the_old_file_or_none(tmp_path, monkeypatch, old):
    target = tmp_path / "out.prism"
    if old is not None:
        target.write_text(old)

    def interrupted(*args):
        raise KeyboardInterrupt

    monkeypatch.setattr(files.os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_atomic(target, "new content\n" * 1000)
    assert (target.read_text() == old) if old is not None else not target.exists()
    assert stray(tmp_path) == []


def test_a_write_that_fails_leaves_no_temporary_file(tmp_path, monkeypatch):
    def full(*args):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(files.os, "replace", full)
    with pytest.raises(OSError):
        write_atomic(tmp_path / "out.uvm", "x")
    assert list(tmp_path.iterdir()) == []


def test_complete_write_keeps_the_permissions_of_the_file_it_replaces(tmp_path):
    target = tmp_path / "out.uvm"
    target.write_text("old")
    target.chmod(0o640)
    write_atomic(target, "new")
    assert target.read_text() == "new" and (target.stat().st_mode & 0o777) == 0o640
    assert stray(tmp_path) == []


# ---- through the command line, in-process -----------------------------------------------------
@pytest.mark.parametrize("point", ["model mid-write", "model rename", "props mid-write",
                                   "props rename"])
@pytest.mark.parametrize("old", [False, True])
def test_interrupted_export_prism_in_process(tmp_path, monkeypatch, point, old):
    model = tmp_path / "m.uvm"
    model.write_text(docs_example())
    out = tmp_path / "m.prism"
    if old:
        out.write_text(OLD_MODEL)
        out.with_suffix(".props").write_text(OLD_PROPS)
    complete = CliRunner().invoke(main, [str(model), "-q", "--export-prism",
                                         str(tmp_path / "full.prism")], catch_exceptions=False)
    assert complete.exit_code == 0
    full = (tmp_path / "full.prism").read_text(), (tmp_path / "full.props").read_text()
    which, how = point.split(" ")
    calls = {"n": 0}
    real_fdopen, real_replace = os.fdopen, os.replace

    def fdopen(*args, **kwargs):
        calls["n"] += 1
        handle = real_fdopen(*args, **kwargs)
        hit = how == "mid-write" and calls["n"] == (1 if which == "model" else 2)
        return _HalfWriter(handle) if hit else handle

    def replace(src, dst):
        if how == "rename" and Path(dst).suffix == (".prism" if which == "model" else ".props"):
            raise KeyboardInterrupt
        return real_replace(src, dst)

    monkeypatch.setattr(files.os, "fdopen", fdopen)
    monkeypatch.setattr(files.os, "replace", replace)
    result = CliRunner().invoke(main, [str(model), "-q", "--export-prism", str(out)])
    assert result.exit_code != 0
    assert_old_or_complete(tmp_path, out, full, old)


def assert_old_or_complete(folder: Path, out: Path, full: tuple[str, str], old: bool) -> None:
    """Each file of the export is as before (or absent) or complete; no temporary file."""
    for path, complete, previous in ((out, full[0], OLD_MODEL),
                                     (out.with_suffix(".props"), full[1], OLD_PROPS)):
        if path.exists():
            assert path.read_text() in ((complete, previous) if old else (complete,)), path
        else:
            assert not old, f"{path} was deleted"
    assert stray(folder) == []


# ---- a real SIGINT ----------------------------------------------------------------------------
# Each process that is interrupted sets Ctrl-C's handling itself: a suite started in the
# background runs with SIGINT ignored, and its children would inherit that.
SELF_INTERRUPT = r"""
import os, signal, sys
import uvcheck.files as files
from uvcheck.cli import main

signal.signal(signal.SIGINT, signal.default_int_handler)  # as in an interactive shell
point = sys.argv.pop(1)
which, how = point.split(" ")
real_fdopen, real_replace = os.fdopen, os.replace
opened = []

class Half:
    def __init__(self, real): self.real = real
    def __getattr__(self, name): return getattr(self.real, name)
    def write(self, data):
        self.real.write(data[:len(data) // 2]); self.real.flush()
        os.kill(os.getpid(), signal.SIGINT)   # Ctrl-C now, half of the file written
        self.real.write(data[len(data) // 2:])  # reached only if the interrupt was lost
    def __enter__(self): return self
    def __exit__(self, *exc): self.real.close(); return False

def fdopen(*args, **kwargs):
    opened.append(1)
    handle = real_fdopen(*args, **kwargs)
    hit = how == "mid-write" and len(opened) == (1 if which == "model" else 2)
    return Half(handle) if hit else handle

def replace(src, dst):
    if how == "rename" and str(dst).endswith(".prism" if which == "model" else ".props"):
        os.kill(os.getpid(), signal.SIGINT)   # Ctrl-C just before the rename
    return real_replace(src, dst)

files.os.fdopen = fdopen
files.os.replace = replace
sys.argv[0] = "uvcheck"
main()
"""


@pytest.fixture(scope="module")
def export_case(tmp_path_factory):
    """(folder, model, the complete export) of the documented example."""
    folder = tmp_path_factory.mktemp("sigint")
    model = folder / "m.uvm"
    model.write_text(docs_example())
    subprocess.run([str(SCRIPT), str(model), "-q", "--export-prism", str(folder / "full.prism")],
                   check=True, capture_output=True, timeout=120)
    full = (folder / "full.prism").read_text(), (folder / "full.props").read_text()
    return folder, model, full


@pytest.mark.parametrize("point", ["model mid-write", "model rename", "props mid-write"])
def test_sigint_at_a_chosen_point_of_the_write(export_case, tmp_path, point):
    folder, model, full = export_case
    out = tmp_path / "m.prism"
    out.write_text(OLD_MODEL)
    out.with_suffix(".props").write_text(OLD_PROPS)
    # -P: not the source folder on sys.path, the installed package
    proc = subprocess.run([sys.executable, "-P", "-c", SELF_INTERRUPT, point, str(model), "-q",
                           "--export-prism", str(out)], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode != 0 and "Aborted" in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr
    assert_old_or_complete(tmp_path, out, full, old=True)
    if point.startswith("model"):
        assert out.read_text() == OLD_MODEL
        assert out.with_suffix(".props").read_text() == OLD_PROPS


def _wait_for(condition, proc: subprocess.Popen, bound: float = 300) -> None:
    """Return once `condition()` holds or the process has ended (at most `bound` s)."""
    deadline = time.monotonic() + bound
    while not condition() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.001)


@pytest.mark.slow
def test_sigint_at_many_moments_of_a_real_run(tmp_path, default_sigint):
    """SIGINT from outside, at moments of a run of the console script that the test sees
    (its start, each temporary file of the export appearing, its end), not at guessed
    times, which a loaded machine would shift."""
    for name in ("uv_tiny.uvm", "uv_tiny_service.uvm"):
        (tmp_path / name).write_text((MODELS / name).read_text())
    args = [str(SCRIPT), str(tmp_path / "uv_tiny.uvm"), "--horizon", "4min", "-q", "--no-count",
            "--export-prism"]
    subprocess.run(args + [str(tmp_path / "full.prism")], check=True, capture_output=True,
                   timeout=300)
    full = (tmp_path / "full.prism").read_text(), (tmp_path / "full.props").read_text()

    def staged(run: Path, name: str):
        return lambda: any(p.name.startswith(f".{name}.") for p in run.iterdir())
    moments = {
        "at its start": lambda run: lambda: True,
        "as the model is written": lambda run: staged(run, "tiny.prism"),
        "as the properties are written": lambda run: staged(run, "tiny.props"),
        "after its end": lambda run: lambda: False,
    }
    outcomes = {}
    for k, (moment, condition) in enumerate(moments.items()):
        run = tmp_path / f"run{k}"
        run.mkdir()
        out = run / "tiny.prism"
        old = k % 2 == 0
        if old:
            out.write_text(OLD_MODEL)
            out.with_suffix(".props").write_text(OLD_PROPS)
        proc = subprocess.Popen(args + [str(out)], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        _wait_for(condition(run), proc)
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=300)
        outcomes[moment] = proc.returncode
        if proc.returncode == 0:
            assert out.read_text() == full[0] and out.with_suffix(".props").read_text() == full[1]
        else:
            assert "Aborted" in stderr or proc.returncode == -signal.SIGINT, (moment, stderr)
        assert_old_or_complete(run, out, full, old)
    assert outcomes["at its start"] != 0, "the run at its start was not interrupted"
    assert outcomes["after its end"] == 0, outcomes


# ---- outputs that cannot be written -------------------------------------------------------------
@pytest.mark.parametrize("where", ["under a file", "in /proc"])
def test_an_export_that_cannot_be_written_is_one_line(tmp_path, where):
    model = tmp_path / "m.uvm"
    model.write_text(docs_example())
    if where == "under a file":
        (tmp_path / "afile").write_text("x")
        out = tmp_path / "afile" / "m.prism"
    else:
        out = Path("/proc/uvcheck-test/m.prism")
    result = CliRunner().invoke(main, [str(model), "-q", "--export-prism", str(out)],
                                catch_exceptions=False)
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr.startswith("uvcheck: error: cannot write ") and \
        result.stderr.count("\n") == 1, result.stderr
    assert stray(tmp_path) == []


def test_no_folder_is_made_on_the_way_to_an_output(tmp_path):
    """An output in a folder that does not exist is refused with one line naming the folder;
    nothing is created (it used to make the missing folders, even at the filesystem root)."""
    from click.testing import CliRunner

    from uvcheck.cli import main
    model = tmp_path / "m.uvm"
    model.write_text(docs_example())
    missing = tmp_path / "no" / "such"
    result = CliRunner().invoke(main, [str(model), "-q", "--export-prism",
                                       str(missing / "m.prism")])
    assert result.exit_code == 2
    assert result.stderr == f"uvcheck: error: cannot write {missing}: No such file or directory\n"
    assert not (tmp_path / "no").exists()


def test_the_new_content_is_on_disk_before_the_rename(tmp_path, monkeypatch):
    events = []
    monkeypatch.setattr(files.os, "fsync", lambda fd: events.append("fsync"))
    real_replace = files.os.replace
    monkeypatch.setattr(files.os, "replace",
                        lambda a, b: (events.append("replace"), real_replace(a, b)))
    files.write_atomic(tmp_path / "out.txt", "text\n")
    assert events == ["fsync", "replace"] and (tmp_path / "out.txt").read_text() == "text\n"
