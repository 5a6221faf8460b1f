"""Start-up: a command imports only what it needs, a small model's matrices stay in numpy
(with scipy's numbers to the last bit), and the grammar's tables are cached safely."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp

from uvcheck.api import check
from uvcheck.engine import csr

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO / "models"
HEAVY = {"scipy", "networkx", "matplotlib", "sklearn", "dask", "yaml"}


def _imported(code: str, whole: bool = False) -> list[str]:
    """The top-level packages a fresh interpreter has loaded after `code` (with `whole`,
    every module by its whole name)."""
    name = "m" if whole else "m.split('.')[0]"
    script = f"import sys\n{code}\nprint(' '.join({{{name} for m in sys.modules}}))"
    out = subprocess.run([sys.executable, "-c", script], cwd=REPO, capture_output=True,
                         text=True, check=True).stdout
    return out.splitlines()[-1].split()


def test_a_small_check_imports_no_scipy():
    loaded = _imported("from uvcheck.cli import main\n"
                       "main(['models/uv_tiny8.uvm', '--horizon', '1min', '-q'], "
                       "standalone_mode=False)", whole=True)
    assert not HEAVY & {module.split(".")[0] for module in loaded}
    assert "numpy.ma" not in loaded  # (8 ms: np.unique of a plain array imports it)


def test_help_imports_no_numpy():
    loaded = _imported("from uvcheck.cli import main\n"
                       "main(['--help'], standalone_mode=False)")
    assert "numpy" not in loaded and "lark" not in loaded


def _random_coo(rng, n_rows: int, n_cols: int, nnz: int):
    rows = rng.integers(0, n_rows, nnz)
    cols = rng.integers(0, n_cols, nnz)  # with repeated positions
    return rng.random(nnz), rows, cols


@pytest.mark.parametrize("seed", range(5))
def test_small_csr_computes_what_scipy_computes(seed):
    rng = np.random.default_rng(seed)
    shape = (40, 90)
    data, rows, cols = _random_coo(rng, *shape, 300)
    small = csr.from_coo(data, rows, cols, shape, small=True)
    large = sp.csr_matrix((data, (rows, cols)), shape=shape)
    for name in ("data", "indices", "indptr"):
        assert np.array_equal(getattr(small, name), getattr(large, name))
    x, y = rng.random(shape[1]), rng.random(shape[0])
    assert np.array_equal(small @ x, large @ x)  # bit for bit, not approximately
    assert np.array_equal(small.T @ y, large.T @ y)
    picked = rng.integers(0, shape[0], 25)
    assert np.array_equal(small[picked] @ x, large[picked] @ x)
    assert np.array_equal(csr.first_rows(small, 17) @ x, csr.first_rows(large, 17) @ x)
    assert np.array_equal(csr.as_scipy(small).toarray(), large.toarray())


def test_sum_duplicates_sorts_and_adds_each_row():
    matrix = csr.SmallCsr(np.array([1.0, 2.0, 4.0, 8.0]), np.array([3, 1, 3, 0]),
                          np.array([0, 3, 4]), (2, 4))
    matrix.sum_duplicates()
    assert matrix.indptr.tolist() == [0, 2, 3]
    assert matrix.indices.tolist() == [1, 3, 0]
    assert matrix.data.tolist() == [2.0, 5.0, 8.0]


@pytest.mark.parametrize("model, variant", [("uv_tiny.uvm", None), ("uv_tiny.uvm", "S-ST-TSP"),
                                            ("uv_library.uvm", "I-ST-FN")])
def test_numpy_and_scipy_matrices_give_the_same_numbers(monkeypatch, model, variant):
    """The same model with its matrices in numpy and in scipy: equal values, to the bit,
    and equal counts."""
    import uvcheck.engine.timed as timed

    def run(work: int):
        monkeypatch.setattr(timed, "SMALL_WORK", work)
        result = check(MODELS / model, horizon="2min", variant=variant)
        return result, csr.is_small(result.compiled.mdp.outcomes)

    (small, was_small), (large, was_large) = run(2**62), run(0)
    assert was_small and not was_large
    assert small.values == large.values
    assert small.size == large.size


def _parse_in_fresh_process(cache_home) -> None:
    env = {**os.environ, "XDG_CACHE_HOME": str(cache_home)}
    subprocess.run([sys.executable, "-c", "from uvcheck.compiler.parser import parse_text\n"
                    "parse_text('model \"m\" { time_step = 1 s; }\\nmap { node a; start a; }')"],
                   cwd=REPO, check=True, env=env)


def test_the_parse_tables_are_cached_in_the_user_cache(tmp_path):
    _parse_in_fresh_process(tmp_path)
    cached = list((tmp_path / "uvcheck").iterdir())
    assert len(cached) == 1 and cached[0].name.startswith("uvm-grammar-")  # no partial file
    written = cached[0].stat().st_mtime_ns
    _parse_in_fresh_process(tmp_path)  # loaded, not written again
    assert cached[0].stat().st_mtime_ns == written


def test_an_unusable_cache_folder_is_skipped(tmp_path):
    blocked = tmp_path / "file"
    blocked.write_text("not a folder")
    _parse_in_fresh_process(blocked)  # no folder can be made inside a file: no cache
    assert blocked.read_text() == "not a folder"
