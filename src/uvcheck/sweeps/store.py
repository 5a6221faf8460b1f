"""The results of a sweep in its output folder: `results.jsonl`, one row per finished cell,
appended as each cell ends; `results.csv`, the table of the spec's cells; `rewards/`, the
total rewards of cells that keep them.

Only the process that runs the sweep writes here (workers return their rows to it), so a
row is appended once per cell even when a worker dies and its cell runs again elsewhere.
An append is one `write` of one whole line, flushed to disk; a line torn by a crash is
ignored when reading and cut off before the next append. Rewards are written (atomically)
before their row, so a row never names rewards that are not there.
"""
from __future__ import annotations

import csv
import io
import json
import math
import os
from pathlib import Path

from uvcheck.errors import FileAccessError
from uvcheck.files import write_atomic

ROWS_FILE = "results.jsonl"
TABLE_FILE = "results.csv"
HEAD = ("cell", "kind", "model", "model_sha256", "variant", "bound", "horizon_seconds",
        "horizon_steps", "seed", "runs", "status", "error")
SIZES = ("states", "choices", "transitions")
SAMPLE = ("mean", "std", "sem", "min", "max", "exact", "policy_value", "fallbacks",
          "fallback_runs")


def json_safe(value):
    """`value` with its non-finite numbers written as `uvcheck --json` writes them ("inf",
    "-inf"; NaN, an undefined number such as one run's standard deviation, as null), so
    that every line is valid JSON.

    >>> json_safe({"std": float("nan"), "values": [float("inf"), 1.5]})
    {'std': None, 'values': ['inf', 1.5]}
    """
    if isinstance(value, float) and not math.isfinite(value):
        return None if math.isnan(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, dict):
        return {key: json_safe(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(item) for item in value]
    return value


class ResultStore:
    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        self.rows_path = self.folder / ROWS_FILE
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise FileAccessError(f"{self.folder}: cannot create: {err.strerror}") from None

    def finished(self) -> dict[str, dict]:
        """The last row of each cell written so far, by cell id."""
        rows: dict[str, dict] = {}
        if not self.rows_path.exists():
            return rows
        with open(self.rows_path, "rb") as f:
            for line in f:
                try:
                    row = json.loads(line)
                except ValueError:  # a line torn by a crash: its cell runs again
                    continue
                rows[row["cell"]] = row
        return rows

    def append(self, row: dict, rewards=None) -> None:
        if rewards is not None:
            path = self.rewards_path(row["cell"])
            path.parent.mkdir(exist_ok=True)  # inside the output folder asked for
            write_atomic(path, _npy(rewards))
        line = (json.dumps(json_safe(row), separators=(",", ":"), allow_nan=False)
                + "\n").encode()
        self._cut_torn_tail()
        fd = os.open(self.rows_path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o666)
        try:
            os.write(fd, line)
            os.fsync(fd)
        finally:
            os.close(fd)

    def _cut_torn_tail(self) -> None:
        if not self.rows_path.exists():
            return
        with open(self.rows_path, "rb+") as f:
            data = f.read()
            if data and not data.endswith(b"\n"):
                f.truncate(data.rfind(b"\n") + 1)

    def rewards_path(self, cell_id: str) -> Path:
        return self.folder / "rewards" / f"{cell_id}.npy"

    def rewards(self, cell_id: str):
        import numpy as np
        return np.load(self.rewards_path(cell_id))

    def write_table(self, rows: list[dict]) -> Path:
        return write_atomic(self.folder / TABLE_FILE, table_csv(rows))


def _npy(array) -> bytes:
    import numpy as np
    buffer = io.BytesIO()
    np.save(buffer, np.asarray(array))
    return buffer.getvalue()


def table_csv(rows: list[dict]) -> str:
    """One line per row: the cell, each property's value, sizes, the simulated sample,
    each phase's time, the version. Numbers are written exactly (shortest round trip)."""
    names = _union(row.get("values") or {} for row in rows)
    phases = _union(row.get("timings") or {} for row in rows)
    columns = [*HEAD, *(f"value:{n}" for n in names), *SIZES, *SAMPLE,
               *(f"time_{p}_s" for p in phases), "seconds", "uvcheck_version"]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        values, timings = row.get("values") or {}, row.get("timings") or {}
        cells = [row.get(c) for c in HEAD] + [values.get(n) for n in names] \
            + [row.get(c) for c in (*SIZES, *SAMPLE)] + [timings.get(p) for p in phases] \
            + [row.get("seconds"), row.get("uvcheck_version")]
        writer.writerow(["" if v is None else v for v in cells])
    return out.getvalue()


def _union(dicts) -> list[str]:
    seen: dict[str, None] = {}
    for d in dicts:
        seen.update(dict.fromkeys(d))
    return list(seen)
