"""The one writer: the outputs of a command are published together or not at all, figures are
written atomically, no temporary file is left after an error, and an error names the output
the user asked for (`uvcheck.files.outputs`)."""
from __future__ import annotations

import os
from pathlib import Path

import pytest
from click.testing import CliRunner

import uvcheck.files as files
from uvcheck.cli import main
from uvcheck.errors import FileAccessError
from uvcheck.files import outputs, write_atomic

MODELS = Path(__file__).resolve().parent.parent / "models"
FULL = 28, "No space left on device"


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def stray(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.rglob("*") if p.name.endswith(".tmp"))


def fail_replace_onto(monkeypatch, suffix, error=FULL):
    """os.replace raises (a full disk) when it would put a file ending in `suffix` in place."""
    real = os.replace

    def replace(src, dst):
        if str(dst).endswith(suffix):
            raise OSError(*error)
        return real(src, dst)
    monkeypatch.setattr(files.os, "replace", replace)


# ---- the set itself ---------------------------------------------------------------------------
@pytest.mark.parametrize("failing", [0, 1, 2])
@pytest.mark.parametrize("old", [False, True])
def test_a_set_is_published_whole_or_not_at_all(tmp_path, monkeypatch, failing, old):
    names = ["a.uvm", "b.props", "c.png"]
    if old:
        for name in names:
            (tmp_path / name).write_text(f"old {name}\n")
    fail_replace_onto(monkeypatch, names[failing])
    with pytest.raises(OSError) as caught, outputs():
        for name in names:
            write_atomic(tmp_path / name, f"new {name}\n")
    assert caught.value.filename == str(tmp_path / names[failing])  # the output, not a temp
    for name in names:
        path = tmp_path / name
        assert (path.read_text() == f"old {name}\n") if old else not path.exists()
    assert stray(tmp_path) == []


def test_an_error_inside_the_block_publishes_nothing(tmp_path):
    (tmp_path / "a.uvm").write_text("old\n")
    with pytest.raises(ValueError), outputs():
        write_atomic(tmp_path / "a.uvm", "new\n")
        write_atomic(tmp_path / "b.uvm", "new\n")
        raise ValueError("the command failed after writing")
    assert (tmp_path / "a.uvm").read_text() == "old\n" and not (tmp_path / "b.uvm").exists()
    assert stray(tmp_path) == []


def test_an_interrupt_between_the_renames_puts_the_old_files_back(tmp_path, monkeypatch,
                                                                  default_sigint):
    import signal
    for name in ("m.prism", "m.props"):
        (tmp_path / name).write_text("old\n")
    real = os.replace

    def replace(src, dst):
        real(src, dst)
        if str(dst).endswith(".prism"):  # Ctrl-C right after the first rename
            os.kill(os.getpid(), signal.SIGINT)
    monkeypatch.setattr(files.os, "replace", replace)
    with pytest.raises(KeyboardInterrupt), outputs():
        write_atomic(tmp_path / "m.prism", "new\n")
        write_atomic(tmp_path / "m.props", "new\n")
    assert [(tmp_path / n).read_text() for n in ("m.prism", "m.props")] == ["old\n", "old\n"]
    assert stray(tmp_path) == []
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_an_ignored_signal_stays_ignored_while_outputs_are_published(tmp_path, monkeypatch):
    """A run shielded from Ctrl-C (started in the background: SIGINT ignored) or from SIGHUP
    (nohup) is not stopped by one that arrives between the renames: every file is new."""
    import signal
    for name in ("m.prism", "m.props"):
        (tmp_path / name).write_text("old\n")
    real = os.replace

    def replace(src, dst):
        real(src, dst)
        if str(dst).endswith(".prism"):
            os.kill(os.getpid(), signal.SIGINT)
            os.kill(os.getpid(), signal.SIGHUP)
    monkeypatch.setattr(files.os, "replace", replace)
    shielded = (signal.SIGINT, signal.SIGHUP)
    previous = {s: signal.signal(s, signal.SIG_IGN) for s in shielded}
    try:
        with outputs():
            write_atomic(tmp_path / "m.prism", "new\n")
            write_atomic(tmp_path / "m.props", "new\n")
        assert all(signal.getsignal(s) == signal.SIG_IGN for s in shielded)
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
    assert [(tmp_path / n).read_text() for n in ("m.prism", "m.props")] == ["new\n", "new\n"]
    assert stray(tmp_path) == []


# ---- --export-prism: the model and its properties ----------------------------------------------
@pytest.mark.parametrize("old", [False, True])
def test_export_prism_on_a_full_disk_leaves_neither_file(tmp_path, monkeypatch, old):
    model, out = tmp_path / "m.uvm", tmp_path / "m.prism"
    model.write_text((MODELS / "cleaning_small.uvm").read_text())
    (tmp_path / "cleaning_library.uvm").write_text((MODELS / "cleaning_library.uvm").read_text())
    if old:
        out.write_text("old model\n")
        out.with_suffix(".props").write_text("old props\n")
    fail_replace_onto(monkeypatch, ".props")
    result = invoke(model, "-q", "--export-prism", out)
    assert result.exit_code == 2
    assert result.stderr == (f"uvcheck: error: cannot write {out.with_suffix('.props')}: No "
                             "space left on device\n")
    if old:
        assert out.read_text() == "old model\n"
        assert out.with_suffix(".props").read_text() == "old props\n"
    else:
        assert not out.exists() and not out.with_suffix(".props").exists()
    assert stray(tmp_path) == []


# ---- uv generate: the model, the library and the figures ----------------------------------------
def _uv_args(tmp_path, out, *more):
    return ("uv", "generate", "--robot", MODELS / "robot.toml", "--amcl",
            MODELS / "amcl_samples.csv", "--map", MODELS / "uv_tiny.uvm", "--out", out,
            "--samples", "30", "--max-components", "1", *more)


@pytest.fixture(scope="module")
def uv_maps(tmp_path_factory):
    folder = tmp_path_factory.mktemp("uvmap")
    for name in ("uv_tiny.uvm", "uv_tiny_service.uvm"):
        (folder / name).write_text((MODELS / name).read_text())
    return folder


@pytest.mark.parametrize("failing", ["library.uvm", "out.uvm", "uv_durations.png"])
def test_uv_generate_writes_every_file_or_none(tmp_path, monkeypatch, failing):
    out, library, plots = tmp_path / "out.uvm", tmp_path / "library.uvm", tmp_path / "img"
    fail_replace_onto(monkeypatch, failing)
    result = invoke(*_uv_args(tmp_path, out, "--library-out", library, "--plots", plots))
    assert result.exit_code == 2, result.output
    failed = next(p for p in (out, library, plots / failing) if p.name == failing)
    assert result.stderr == f"uvcheck: error: cannot write {failed}: No space left on device\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # the new --plots folder too


def test_uv_generate_keeps_the_old_figures_when_a_figure_is_interrupted(tmp_path, monkeypatch):
    """A figure is rendered in memory and renamed into place: an interrupted savefig leaves
    the old picture, not a truncated one (figures used a plain savefig onto the target)."""
    from matplotlib.figure import Figure
    out, plots = tmp_path / "out.uvm", tmp_path / "img"
    plots.mkdir()
    for name in ("uv_heatmap.png", "uv_durations.png"):
        (plots / name).write_bytes(b"\x89PNG old picture")
    real = Figure.savefig
    calls = []

    def half(self, fname, *args, **kwargs):  # the third figure stops half-way (Ctrl-C)
        import io
        calls.append(fname)
        if len(calls) < 3:
            return real(self, fname, *args, **kwargs)
        buffer = io.BytesIO()
        real(self, buffer, *args, **{**kwargs, "format": "png"})
        if isinstance(fname, str | Path):
            Path(fname).write_bytes(buffer.getvalue()[:100])
        else:
            fname.write(buffer.getvalue()[:100])
        raise KeyboardInterrupt
    monkeypatch.setattr(Figure, "savefig", half)
    result = CliRunner().invoke(main, [str(a) for a in _uv_args(tmp_path, out, "--plots",
                                                               plots)])
    assert result.exit_code != 0
    for name in ("uv_heatmap.png", "uv_durations.png"):
        assert (plots / name).read_bytes() == b"\x89PNG old picture"
    assert not out.exists() and stray(tmp_path) == []


# ---- maps: the model and its plot --------------------------------------------------------------
def test_maps_generate_with_a_plot_that_cannot_be_written_leaves_no_model(tmp_path):
    (tmp_path / "afile").write_text("x")
    out, plot = tmp_path / "floor.uvm", tmp_path / "afile" / "floor.png"
    result = invoke("maps", "generate", "--kind", "office", "--tasks", "3", "--out", out,
                    "--plot", plot)
    assert result.exit_code == 2  # after a note that the library is not there yet
    assert result.stderr.splitlines()[-1] == (f"uvcheck: error: cannot write {plot.parent}: "
                                              "Not a directory")
    assert not out.exists() and stray(tmp_path) == []


def test_maps_generate_with_a_plot_draws_the_new_model(tmp_path):
    out, plot = tmp_path / "floor.uvm", tmp_path / "floor.png"
    out.write_text("// an old model\n")
    result = invoke("maps", "generate", "--kind", "office", "--tasks", "3", "--out", out,
                    "--plot", plot)
    assert result.exit_code == 0, result.output
    assert out.read_text().count("\n  task ") == 3 and plot.read_bytes()[:4] == b"\x89PNG"
    assert stray(tmp_path) == [] and ".tmp" not in result.stderr  # notes name the model
    assert result.stderr.splitlines()[-1] == f"wrote {plot}"


def test_cleaning_model_with_a_plot_that_cannot_be_written_leaves_no_model(tmp_path):
    (tmp_path / "afile").write_text("x")
    out, plot = tmp_path / "c.uvm", tmp_path / "afile" / "c.png"
    result = invoke("cleaning", "model", "--floor", "small", "--out", out, "--plot", plot)
    assert result.exit_code == 2
    assert result.stderr == f"uvcheck: error: cannot write {plot.parent}: Not a directory\n"
    assert not out.exists() and stray(tmp_path) == []


# ---- fault injection: every call of the writer fails once -------------------------------------
FAULTS = ("mkstemp", "write", "fsync", "chmod", "link", "replace", "unlink")
KILLS = {"count": 0}


class _Faults:
    """Patch the system calls of the writer to count them, and to make call number `fail`
    of `name` raise `error` (None: count only)."""

    def __init__(self, monkeypatch, name=None, fail=0, error=None):
        self.calls = dict.fromkeys(FAULTS, 0)
        self.name, self.fail, self.error = name, fail, error
        for call in ("fsync", "chmod", "link", "replace", "unlink"):
            monkeypatch.setattr(files.os, call, self._wrap(call, getattr(os, call)))
        monkeypatch.setattr(files.tempfile, "mkstemp",
                            self._wrap("mkstemp", files.tempfile.mkstemp))
        real_fdopen = os.fdopen
        monkeypatch.setattr(files.os, "fdopen", lambda *a, **k: self._File(self,
                                                                           real_fdopen(*a, **k)))

    def hit(self, call):
        self.calls[call] += 1
        if call == self.name and self.calls[call] == self.fail:
            KILLS["count"] += 1
            raise self.error

    def _wrap(self, call, real):
        def wrapped(*args, **kwargs):
            self.hit(call)
            return real(*args, **kwargs)
        return wrapped

    class _File:
        def __init__(self, faults, real):
            self.faults, self.real = faults, real

        def write(self, data):  # half the data, then the fault (a full disk, Ctrl-C)
            half = len(data) // 2
            if self.faults.name == "write" and self.faults.calls["write"] + 1 == self.faults.fail:
                self.real.write(data[:half])
            self.faults.hit("write")
            return self.real.write(data)

        def __getattr__(self, name):
            return getattr(self.real, name)

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.real.close()
            return False


def _write_set(folder, names, version):
    with outputs():
        for name in names:
            write_atomic(folder / name, f"{version} {name}\n" * 1000)


SCENARIOS = {"one file": ["out.uvm"], "a set of three": ["m.uvm", "m.props", "m.png"]}


@pytest.mark.parametrize("scenario", sorted(SCENARIOS))
@pytest.mark.parametrize("old", [False, True])
@pytest.mark.parametrize("error", [OSError(28, "No space left on device"), KeyboardInterrupt()],
                         ids=["disk full", "interrupt"])
def test_every_call_of_the_writer_failing_leaves_old_or_new_never_mixed(tmp_path, monkeypatch,
                                                                       scenario, old, error):
    names = SCENARIOS[scenario]

    def prepare(folder):
        folder.mkdir()
        if old:
            _write_set(folder, names, "old")
    with pytest.MonkeyPatch.context() as count:
        prepare(tmp_path / "count")
        counter = _Faults(count)
        _write_set(tmp_path / "count", names, "new")
    tried = 0
    for name, calls in counter.calls.items():
        for k in range(1, calls + 1):
            folder = tmp_path / f"{name}{k}"
            prepare(folder)
            with pytest.MonkeyPatch.context() as patch:
                _Faults(patch, name, k, error)
                try:
                    _write_set(folder, names, "new")
                except (OSError, KeyboardInterrupt):
                    pass
            versions = {(folder / n).read_text().split(" ")[0] if (folder / n).exists()
                        else None for n in names}
            assert versions in ({"old" if old else None}, {"new"}), (name, k, versions)
            # no temporary file is left, but the one whose removal was the call that failed
            assert len(stray(folder)) == (name == "unlink" and len(stray(folder))), (name, k)
            assert len(stray(folder)) <= 1
            tried += 1
    assert tried == sum(counter.calls.values()) >= 5


def test_every_call_of_export_prism_failing_leaves_old_or_new(tmp_path, monkeypatch):
    model = tmp_path / "m.uvm"
    model.write_text((MODELS / "cleaning_small.uvm").read_text())
    (tmp_path / "cleaning_library.uvm").write_text((MODELS / "cleaning_library.uvm").read_text())
    out = tmp_path / "m.prism"
    assert invoke(model, "-q", "--export-prism", tmp_path / "full.prism").exit_code == 0
    full = [(tmp_path / "full.prism").read_text(), (tmp_path / "full.props").read_text()]
    with pytest.MonkeyPatch.context() as count:
        out.write_text("old\n")
        out.with_suffix(".props").write_text("old\n")
        counter = _Faults(count)
        assert invoke(model, "-q", "--export-prism", out).exit_code == 0
    for name, calls in counter.calls.items():
        for k in range(1, calls + 1):
            out.write_text("old\n")
            out.with_suffix(".props").write_text("old\n")
            with pytest.MonkeyPatch.context() as patch:
                _Faults(patch, name, k, OSError(28, "No space left on device"))
                result = CliRunner().invoke(main, [str(model), "-q", "--export-prism",
                                                   str(out)])
            now = [out.read_text(), out.with_suffix(".props").read_text()]
            assert now in (["old\n", "old\n"], full), (name, k)
            assert result.exit_code == (0 if now == full else 2), (name, k, result.output)
            assert len(stray(tmp_path)) <= (name == "unlink"), (name, k)
            for left in stray(tmp_path):
                (tmp_path / left).unlink()


def test_report_kills():
    """With UVCHECK_FAULT_REPORT=FILE, write how many injected faults
    the writer survived in this run."""
    report = os.environ.get("UVCHECK_FAULT_REPORT")
    if report:
        Path(report).write_text(f"{KILLS['count']}\n")


def test_sigterm_while_outputs_are_written_removes_the_temporary_files(tmp_path):
    """SIGTERM kills without clean-up by default; while outputs are written it raises, the
    temporary files go, and then the process dies of SIGTERM as it would have."""
    import signal
    import subprocess
    import sys
    script = ("import os, signal, sys\n"
              "from pathlib import Path\n"
              "from uvcheck.files import outputs, write_atomic\n"
              "folder = Path(sys.argv[1])\n"
              "with outputs():\n"
              "    write_atomic(folder / 'a.uvm', 'new\\n')\n"
              "    os.kill(os.getpid(), signal.SIGTERM)\n"
              "    write_atomic(folder / 'b.uvm', 'new\\n')\n")
    (tmp_path / "a.uvm").write_text("old\n")
    proc = subprocess.run([sys.executable, "-P", "-c", script, str(tmp_path)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == -signal.SIGTERM, proc.stderr
    assert (tmp_path / "a.uvm").read_text() == "old\n" and not (tmp_path / "b.uvm").exists()
    assert stray(tmp_path) == []


# ---- experiments: the table and its figure, the generated maps  ----------------------------------
@pytest.mark.parametrize("old", [False, True])
@pytest.mark.parametrize("write, names", [
    ("table1", ("table1.csv", "table1.png")),
    ("larger_maps", ("larger_maps.csv", "larger_maps.png")),
])
def test_an_experiment_writes_its_table_and_figure_together(tmp_path, monkeypatch, old, write,
                                                            names):
    from uvcheck import experiments, larger_maps
    module = experiments if write == "table1" else larger_maps
    monkeypatch.setattr(module, f"{write}_csv", lambda result: "new table\n")
    monkeypatch.setattr(module, f"{write}_png", lambda result: b"new figure")
    if old:
        for name in names:
            (tmp_path / name).write_text(f"old {name}\n")
    fail_replace_onto(monkeypatch, ".png")
    with pytest.raises(FileAccessError, match=r"table1.png|larger_maps.png"):
        getattr(module, f"write_{write}")(None, tmp_path)
    for name in names:
        path = tmp_path / name
        assert (path.read_text() == f"old {name}\n") if old else not path.exists()
    assert stray(tmp_path) == []


def test_larger_maps_writes_its_models_and_library_as_one_set(tmp_path, monkeypatch):
    from uvcheck.larger_maps import write_maps
    fail_replace_onto(monkeypatch, "library_5.uvm")
    with pytest.raises(FileAccessError, match="library_5.uvm"):
        write_maps(tmp_path, sizes=(3, 5), kinds=("library",))
    assert sorted(p.name for p in tmp_path.iterdir()) == []


@pytest.mark.slow
def test_table1_generates_both_maps_or_neither(tmp_path, monkeypatch):
    from uvcheck.experiments import generate_maps
    fail_replace_onto(monkeypatch, "table1_F.uvm")
    with pytest.raises(FileAccessError, match="table1_F.uvm"):
        generate_maps(tmp_path, samples=100)
    assert sorted(p.name for p in tmp_path.iterdir()) == []



# ---- what each command writes, and says it wrote (uvcheck.outputs) ------------------------------
def test_every_file_a_check_or_simulation_writes_is_named_on_stderr(tmp_path):
    from .test_properties import ONE_SHELF
    model = tmp_path / "m.uvm"
    model.write_text(ONE_SHELF)
    prism, curve, front = tmp_path / "m.prism", tmp_path / "c.csv", tmp_path / "f.png"
    result = invoke(model, "-q", "--json", "--export-prism", prism, "--curve", curve)
    assert result.exit_code == 0, result.output
    wrote = [prism, prism.with_suffix(".props"), curve]
    assert result.stderr.splitlines() == [f"wrote {path}" for path in wrote]
    assert all(path.exists() for path in wrote)
    assert result.stdout.startswith("{")  # stdout stays the JSON alone
    result = invoke(model, "-q", "-p", 'multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ])',
                    "--pareto", front)
    assert result.exit_code == 0, result.output
    assert result.stderr == f"wrote {front}\n" and front.exists()
    histogram, policy = tmp_path / "h.png", tmp_path / "p.csv"
    result = invoke("simulate", model, "--runs", "20", "--histogram", histogram,
                    "--policy-out", policy)
    assert result.exit_code == 0, result.output
    assert result.stderr.splitlines() == [f"wrote {policy}", f"wrote {histogram}"]
    assert histogram.read_bytes().startswith(b"\x89PNG") and policy.stat().st_size > 0
    result = invoke("policy", model, "--out", tmp_path / "q.json", "--json")
    assert result.exit_code == 0, result.output
    assert result.stderr == f"wrote {tmp_path / 'q.json'}\n" and result.stdout.startswith("{")


def test_the_props_file_is_the_export_with_the_suffix_props(tmp_path):
    """README: FILE and FILE with the suffix .props (m.prism and m.props)."""
    from .test_properties import ONE_SHELF
    model = tmp_path / "m.uvm"
    model.write_text(ONE_SHELF)
    assert invoke(model, "-q", "--export-prism", tmp_path / "out.prism").exit_code == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.uvm", "out.prism", "out.props"]
    readme = (MODELS.parent / "README.md").read_text(encoding="utf-8")
    assert "FILE with the suffix .props" in readme


def test_the_curve_picture_has_one_panel_per_unit(monkeypatch, tmp_path):
    """A probability (0-1) and a reward never share an axis."""
    import uvcheck.outputs as out
    from uvcheck.api import check
    drawn = []
    monkeypatch.setattr(out, "png_bytes", lambda figure, **kw: drawn.append(figure) or b"png")
    result = check(MODELS / "uv_tiny.uvm", horizon="1min", curves=True)
    out.write_curve(tmp_path / "c.png", result)
    labels = [ax.get_ylabel() for ax in drawn[0].axes]
    assert labels == ['optimal reward "reward"', "optimal probability",
                      'optimal reward "treated"']
    lines = {ax.get_ylabel(): [line.get_label() for line in ax.get_lines()]
             for ax in drawn[0].axes}
    assert lines["optimal probability"] == ["p_all_treated"]
    assert (tmp_path / "c.png").read_bytes() == b"png"


def test_histogram_bins_never_merge_two_rewards():
    """Rewards on a grid of 30 over a wide span: one bin per grid value (60 bins over a
    span of 3600 would put two values in each)."""
    import numpy as np

    from uvcheck.outputs import reward_bins
    rng = np.random.default_rng(1)
    rewards = 30.0 * rng.integers(0, 121, size=5000)
    edges = reward_bins(rewards)
    assert isinstance(edges, list) and len(edges) == 122
    counts, _ = np.histogram(rewards, bins=edges)
    distinct, per_value = np.unique(rewards, return_counts=True)
    assert sorted(counts[counts > 0]) == sorted(per_value)
    centres = (np.array(edges[:-1]) + np.array(edges[1:])) / 2
    assert set(distinct) <= set(centres[counts > 0])
    assert reward_bins([0.0, 0.1, 1.0 / 3]) == 60  # not on a grid: bins of equal width
    assert reward_bins([42.0, 42.0]) == [41.5, 42.5]
