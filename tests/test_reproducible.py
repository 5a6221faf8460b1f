"""Reproducibility: the same command prints (and writes) the same bytes, timings aside.

Each command runs twice as a user runs it (the installed console script, in a fresh
process), with different hash seeds so that no set or dict order can leak into the output.
The `time` line of the text output and the `timings_seconds` field of `--json` are the only
parts allowed to differ. The generators (`uvcheck uv generate`, `uvcheck maps generate`)
write identical files for the same seed and different ones for another seed.
(`uvcheck simulate` does not exist yet; its test comes with it.)
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO / "models"
SCRIPT = Path(sys.executable).with_name("uvcheck")
HASH_SEEDS = ("0", "4242")


def docs_example() -> str:
    text = (REPO / "docs" / "language.md").read_text(encoding="utf-8")
    return re.search(r"```\n(// uv_mini.*?)```", text, re.S).group(1)


def run(args, cwd: Path, hash_seed: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONHASHSEED": hash_seed}
    proc = subprocess.run([str(SCRIPT), *map(str, args)], cwd=cwd, env=env,
                          capture_output=True, timeout=300)
    assert proc.returncode == 0, proc.stderr.decode()
    return proc


def without_timings(stdout: bytes, as_json: bool) -> bytes:
    if as_json:
        data = json.loads(stdout)
        assert isinstance(data.pop("timings_seconds"), dict)
        # The rest of the text byte for byte: cut the timings block out of the raw output.
        cut = re.sub(rb',?\n  "timings_seconds": \{[^}]*\}', b"", stdout)
        assert json.loads(cut) == data
        return cut
    lines = stdout.split(b"\n")
    timing = [line for line in lines if line.startswith(b"time ")]
    assert len(timing) == 1
    return b"\n".join(line for line in lines if not line.startswith(b"time "))


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    path = tmp_path_factory.mktemp("repro")
    for name in ("uv_tiny.uvm", "uv_tiny_service.uvm", "cleaning_small.uvm",
                 "cleaning_library.uvm"):
        shutil.copy(MODELS / name, path / name)
    (path / "uv_mini.uvm").write_text(docs_example(), encoding="utf-8")
    return path


CHECKS = [
    ("uv_tiny.uvm", "--horizon", "2min"),
    ("uv_tiny.uvm", "--horizon", "2min", "--json", "-p", 'Pmax=? [ F level shelf1 >= D99 ]',
     "-p", 'R{"treated"}max=? [ F "end" ]'),
    ("uv_tiny.uvm", "--horizon", "2min", "--model", "I-ST-TSP", "--show-tour"),
    ("uv_mini.uvm", "--model", "S-ST-FN"),
    ("uv_mini.uvm", "--json"),
    ("cleaning_small.uvm", "--horizon", "10min", "--json"),
]


@pytest.mark.parametrize("args", CHECKS, ids=[" ".join(a) for a in CHECKS])
def test_check_prints_the_same_bytes_except_timings(folder, args):
    as_json = "--json" in args
    first, second = (run(["check", *args, "-q"], folder, seed) for seed in HASH_SEEDS)
    assert without_timings(first.stdout, as_json) == without_timings(second.stdout, as_json)
    assert first.stderr == second.stderr


def test_export_prism_writes_the_same_bytes(folder, tmp_path):
    outputs = []
    for seed in HASH_SEEDS:
        out = tmp_path / seed / "tiny.prism"
        out.parent.mkdir()  # outputs go into folders that exist: none is made on the way
        run(["uv_tiny.uvm", "--horizon", "1min", "-q", "--export-prism", out], folder, seed)
        outputs.append((out.read_bytes(), out.with_suffix(".props").read_bytes()))
    assert outputs[0] == outputs[1] and outputs[0][0]


# ---- the generators: same seed, same bytes -------------------------------------------------
SHELF_MAP = 'model "map" { time_step = 5 s; }\nmap {\n  node base at (0, 0);\n' + "".join(
    f"  node shelf{i} at ({i}, 1);\n  edge base -- shelf{i} : 20 s;\n"
    for i in range(1, 7)) + "  start base;\n}\n"


def _uv_folder(root: Path, name: str) -> Path:
    path = root / name
    path.mkdir()
    shutil.copy(MODELS / "robot.toml", path / "robot.toml")
    shutil.copy(MODELS / "amcl_samples.csv", path / "amcl_samples.csv")
    (path / "map.uvm").write_text(SHELF_MAP)
    return path


def uv_generate(folder: Path, seed: int, hash_seed: str) -> bytes:
    # Relative paths: the regeneration command in the file's header is then the same too.
    run(["uv", "generate", "--robot", "robot.toml", "--amcl", "amcl_samples.csv", "--map",
         "map.uvm", "--out", "lib.uvm", "--seed", seed, "--samples", 50, "--max-components", 3],
        folder, hash_seed)
    return (folder / "lib.uvm").read_bytes()


@pytest.mark.slow
def test_uv_generate_same_seed_same_bytes_other_seed_other_bytes(tmp_path):
    first = uv_generate(_uv_folder(tmp_path, "a"), 1, HASH_SEEDS[0])
    second = uv_generate(_uv_folder(tmp_path, "b"), 1, HASH_SEEDS[1])
    other = uv_generate(_uv_folder(tmp_path, "c"), 2, HASH_SEEDS[0])
    assert first == second
    assert b"distribution" in first
    # Another seed: other draws. Only the seed in the header line would otherwise differ.
    assert other.replace(b"--seed 2", b"--seed 1") != first


def maps_generate(folder: Path, seed: int, hash_seed: str) -> bytes:
    folder.mkdir(exist_ok=True)
    run(["maps", "generate", "--kind", "library", "--tasks", 12, "--seed", seed, "--out",
         "floor.uvm"], folder, hash_seed)
    return (folder / "floor.uvm").read_bytes()


@pytest.mark.slow
def test_maps_generate_same_seed_same_bytes_other_seed_other_bytes(tmp_path):
    first = maps_generate(tmp_path / "a", 1, HASH_SEEDS[0])
    second = maps_generate(tmp_path / "b", 1, HASH_SEEDS[1])
    other = maps_generate(tmp_path / "c", 2, HASH_SEEDS[0])
    assert first == second and b"task " in first
    assert other.replace(b"seed 2", b"seed 1") != first


@pytest.mark.slow
def test_the_generated_floor_solves_the_same_twice(tmp_path):
    """A generated model, checked twice in fresh processes: the same numbers."""
    shutil.copy(MODELS / "uv_distributions.uvm", tmp_path / "uv_distributions.uvm")  # its include
    maps_generate(tmp_path, 3, HASH_SEEDS[0])
    first, second = (run(["floor.uvm", "--horizon", "2min", "--model", "I-ST-TSP", "-q",
                          "--json"], tmp_path, seed) for seed in HASH_SEEDS)
    assert without_timings(first.stdout, True) == without_timings(second.stdout, True)
