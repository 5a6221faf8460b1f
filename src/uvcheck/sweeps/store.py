"""The results of a sweep in its output folder: `results.jsonl`, one row per finished cell,
appended as each cell ends; `results.csv`, the table of the spec's cells; `rewards/`, the
total rewards of cells that keep them.

Only the process that runs the sweep writes here (workers return their rows to it), so a
row is appended once per cell even when a worker dies and its cell runs again elsewhere;
a lock on the folder (`sweep.lock`) keeps a second sweep out while one runs.
An append writes one whole line and flushes it to disk. If it cannot (a full disk, a file
size limit, an interrupt in the middle), the file is cut back to its last whole row and the
sweep stops with one line: a torn row is never left behind and the rows before it stay. A
line torn by a power cut is ignored when reading and cut off before the next append.
Rewards are written (atomically) before their row, so a row never names rewards that are
not there.

>>> import tempfile
>>> store = ResultStore(tempfile.mkdtemp())
>>> with store.writing() as finished:
...     store.append({"cell": "c1", "status": "ok"})
>>> finished, sorted(store.finished())
({}, ['c1'])
"""
from __future__ import annotations

import csv
import errno
import fcntl
import io
import json
import math
import os
import signal
import tempfile
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from uvcheck.errors import FileAccessError, Location
from uvcheck.files import write_atomic
from uvcheck.reading import MB, check_regular

ROWS_FILE = "results.jsonl"
TABLE_FILE = "results.csv"
LOCK_FILE = "sweep.lock"
# A row is a few kB; a line this long was not written by a sweep (and is not read whole).
ROW_LIMIT = 1 * MB
# A million cells of about a kB: far beyond a study, and a bound on what resume reads.
ROWS_LIMIT = 1000 * MB
ROWS_EXPECTED = "the rows of a sweep (results.jsonl)"
# Every row starts so (the cell id first, compact separators): a last line that is a prefix
# of it was torn by a crash; any other last line is not ours.
ROW_START = b'{"cell":'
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
    """The rows of one output folder. `finished()` reads them; appending needs the folder
    held by `writing()`, which locks it for this process and keeps the rows in memory."""

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        self.rows_path = self.folder / ROWS_FILE
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise FileAccessError(f"{self.folder}: cannot create: {err.strerror}") from None
        self._rows: dict[str, dict] | None = None  # while held: every row, by cell id
        self._fd: int | None = None  # while held: results.jsonl, open to append
        self._end = 0  # while held: the bytes of whole rows in results.jsonl

    # ---- holding the folder ---------------------------------------------------------
    @contextmanager
    def writing(self) -> Iterator[dict[str, dict]]:
        """Hold the folder for this sweep: lock it (another sweep there is refused), check
        that it takes new files, read the finished rows (yielded) and cut a torn tail."""
        lock = self._lock()
        try:
            self._fd = self._hold()
            try:
                yield dict(self._rows or {})
            finally:
                os.close(self._fd)
                self._fd = None
        finally:
            os.close(lock)  # releases the lock

    def _hold(self) -> int:
        """results.jsonl open to append, its rows read and a torn last line cut off."""
        try:
            self._probe()
        except OSError as err:
            raise self._cannot_write(err, self.folder) from None
        if os.path.lexists(self.rows_path):
            check_regular(self.rows_path, expected=ROWS_EXPECTED, limit=ROWS_LIMIT)
        try:
            fd = os.open(self.rows_path, os.O_RDWR | os.O_APPEND | os.O_CREAT | os.O_CLOEXEC,
                         0o666)
        except OSError as err:
            raise self._cannot_write(err, self.rows_path) from None
        try:
            self._rows, self._end = self._read(fd)
            if os.fstat(fd).st_size > self._end:  # a line torn by a power cut
                os.ftruncate(fd, self._end)
        except BaseException as err:
            os.close(fd)
            if isinstance(err, OSError):
                raise self._cannot_write(err, self.rows_path) from None
            raise
        return fd

    def _lock(self) -> int:
        path = self.folder / LOCK_FILE
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC | os.O_NOFOLLOW, 0o666)
        except OSError as err:
            raise self._cannot_write(err, path) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as err:
            holder = _read_pid(fd)
            os.close(fd)
            if err.errno not in (errno.EWOULDBLOCK, errno.EACCES):
                raise self._cannot_write(err, path) from None
            by = f" (process {holder})" if holder else ""
            raise FileAccessError(f"{self.folder}: another sweep is writing its results "
                                  f"here{by}; wait for it to end or choose another output "
                                  "folder") from None
        try:  # who holds it, for the message above; a full disk may refuse even this
            os.ftruncate(fd, 0)
            os.write(fd, f"{os.getpid()}\n".encode())
        except OSError:
            pass
        return fd

    def _probe(self) -> None:
        """Make and remove a file, as the table and the rewards will: a folder that takes
        no new file (read-only) is refused before any cell runs, not after them all."""
        fd, name = tempfile.mkstemp(prefix=".probe.", suffix=".tmp", dir=self.folder)
        os.close(fd)
        os.unlink(name)

    # ---- reading --------------------------------------------------------------------
    def finished(self) -> dict[str, dict]:
        """The last row of each cell written so far, by cell id (FileAccessError, naming
        the line, for a file that does not hold the rows of a sweep)."""
        if self._rows is not None:
            return dict(self._rows)
        if not os.path.lexists(self.rows_path):
            return {}
        check_regular(self.rows_path, expected=ROWS_EXPECTED, limit=ROWS_LIMIT)
        try:
            fd = os.open(self.rows_path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
        except OSError as err:
            raise FileAccessError(f"cannot read: {err.strerror}",
                                  Location(str(self.rows_path))) from None
        try:
            return self._read(fd)[0]
        finally:
            os.close(fd)

    def _read(self, fd: int) -> tuple[dict[str, dict], int]:
        """The rows of the open file, and the bytes of its whole rows (a torn last line
        after them). Reads a line at a time, each at most ROW_LIMIT bytes."""
        rows: dict[str, dict] = {}
        end = 0
        with open(os.dup(fd), "rb") as f:
            for number, line in enumerate(iter(lambda: f.readline(ROW_LIMIT + 1), b""), 1):
                if end + len(line) > ROWS_LIMIT:
                    raise FileAccessError(f"is larger than {ROWS_LIMIT // MB} MB, the limit "
                                          f"for {ROWS_EXPECTED}", Location(str(self.rows_path)))
                if not line.endswith(b"\n"):
                    if len(line) > ROW_LIMIT:
                        raise self._not_rows(number, "a line longer than any row")
                    if _torn(line):
                        break  # torn by a crash: its cell runs again
                row = _row(line)
                if row is None:
                    raise self._not_rows(number, "not a row")
                rows[row["cell"]] = row
                end += len(line)
        return rows, end

    def _not_rows(self, line: int, what: str) -> FileAccessError:
        return FileAccessError(f"{what} of a sweep (one JSON object a line, with its cell "
                               "and status): remove the file or choose another output "
                               "folder", Location(str(self.rows_path), line))

    # ---- writing --------------------------------------------------------------------
    def append(self, row: dict, rewards=None) -> None:
        """Store a finished cell: its rewards, then its row as one whole line. Any failure
        (FileAccessError for the system's) leaves the rows before it as they were."""
        if self._fd is None or self._rows is None:
            raise RuntimeError("ResultStore.append outside `with store.writing()`")
        if rewards is not None:
            path = self.rewards_path(row["cell"])
            try:
                path.parent.mkdir(exist_ok=True)  # inside the output folder asked for
                write_atomic(path, _npy(rewards))
            except OSError as err:
                raise self._cannot_write(err, path) from None
        line = (json.dumps(json_safe(row), separators=(",", ":"), allow_nan=False)
                + "\n").encode()
        with _interrupt_held():  # a Ctrl-C meanwhile stops the sweep after the row
            try:
                _write_all(self._fd, line)
                os.fsync(self._fd)
            except BaseException as err:  # a full disk, a file size limit
                self._cut()
                if isinstance(err, OSError):
                    raise self._cannot_write(err, self.rows_path) from None
                raise
            self._end += len(line)
            self._rows[row["cell"]] = row

    def _cut(self) -> None:
        """Back to the last whole row (shortening a file needs no room on the disk)."""
        assert self._fd is not None
        try:
            os.ftruncate(self._fd, self._end)
        except OSError:  # then the torn line is cut off on resume
            pass

    def _cannot_write(self, err: OSError, path: Path) -> FileAccessError:
        kept = len(self._rows or {})
        resume = (f"; the {kept} rows stored before are kept and the same command resumes"
                  if kept else "")
        return FileAccessError(f"cannot write {path}: {err.strerror}{resume}")

    def rewards_path(self, cell_id: str) -> Path:
        return self.folder / "rewards" / f"{cell_id}.npy"

    def rewards(self, cell_id: str):
        import numpy as np
        return np.load(self.rewards_path(cell_id))

    def write_table(self, rows: list[dict]) -> Path:
        path = self.folder / TABLE_FILE
        try:
            return write_atomic(path, table_csv(rows))
        except OSError as err:
            raise self._cannot_write(err, path) from None


@contextmanager
def _interrupt_held() -> Iterator[None]:
    """Ctrl-C during an append takes effect after it: the row is stored whole, then the
    sweep stops. Signals are handled in the main thread only; elsewhere nothing changes."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: caught.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if caught and callable(previous):
            previous(signal.SIGINT, None)


def _write_all(fd: int, data: bytes) -> None:
    """Every byte of `data`, or OSError: a short write (the disk filling up, a file size
    limit) goes on, and the next write says why it cannot."""
    view = memoryview(data)
    while view:
        written = os.write(fd, view)
        if written == 0:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        view = view[written:]


def _torn(line: bytes) -> bool:
    """A last line a crash cut short: a prefix of a row, or a row without its newline."""
    return line[:len(ROW_START)] == ROW_START[:len(line)]


def _row(line: bytes) -> dict | None:
    try:
        row = json.loads(line)
    except ValueError:  # not JSON, or not UTF-8
        return None
    if not isinstance(row, dict) or not isinstance(row.get("cell"), str) \
            or row.get("status") not in ("ok", "error"):
        return None
    return row


def _read_pid(fd: int) -> int | None:
    try:
        text = os.pread(fd, 32, 0).decode().strip()
    except (OSError, UnicodeDecodeError):
        return None
    return int(text) if text.isdigit() else None


def _npy(array) -> bytes:
    import numpy as np
    buffer = io.BytesIO()
    np.save(buffer, np.asarray(array))
    return buffer.getvalue()


def table_csv(rows: list[dict]) -> str:
    """One line per row: the cell, each property's value (`n/a` where the variant cannot
    answer it), sizes, the simulated sample, each phase's time, the version. Numbers are
    written exactly (shortest round trip)."""
    names = _union([*(row.get("values") or {}), *(row.get("not_applicable") or {})]
                   for row in rows)
    phases = _union(row.get("timings") or {} for row in rows)
    columns = [*HEAD, *(f"value:{n}" for n in names), *SIZES, *SAMPLE,
               *(f"time_{p}_s" for p in phases), "seconds", "uvcheck_version"]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        timings = row.get("timings") or {}
        values = dict.fromkeys(row.get("not_applicable") or {}, "n/a") | (row.get("values")
                                                                          or {})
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
