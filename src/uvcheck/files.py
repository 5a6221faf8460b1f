"""Writing output files so that an interrupted run leaves the old file or none, never half."""
from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from uvcheck.errors import FileAccessError

__all__ = ["write_atomic", "writing"]


def write_atomic(path: str | os.PathLike, data: str | bytes) -> Path:
    """Write ``data`` to ``path`` via a temp file in the same directory, flushed to disk,
    and ``os.replace``. The folder must exist: no directory is made that was not asked for.

    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "out.uvm"
    >>> _ = write_atomic(p, "map { }\\n"); p.read_text()
    'map { }\\n'
    """
    path = Path(path)
    # Same directory: os.replace is only atomic within one file system.
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as err:  # name the folder the user gave, not our temporary file
        raise OSError(err.errno, err.strerror, str(path.parent)) from None
    try:
        with os.fdopen(fd, "wb") as out:
            out.write(data if isinstance(data, bytes) else data.encode("utf-8"))
            out.flush()
            os.fsync(out.fileno())  # the new content is on disk before the name points to it
        os.chmod(tmp, _file_mode(path))  # mkstemp makes 0600; give the usual permissions
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


@contextmanager
def writing(path: str | os.PathLike) -> Iterator[None]:
    """Turn an OSError while writing `path` into the one-line FileAccessError.

    >>> with writing("/proc/no/out.csv"):
    ...     raise PermissionError(13, "Permission denied", "/proc/no")
    Traceback (most recent call last):
    uvcheck.errors.FileAccessError: cannot write /proc/no: Permission denied
    """
    try:
        yield
    except OSError as err:
        raise FileAccessError(f"cannot write {err.filename or path}: {err.strerror}") from None


def _file_mode(path: Path) -> int:
    """The mode an existing ``path`` has, else the default for a new file (0666 & ~umask)."""
    if path.exists():
        return path.stat().st_mode & 0o777
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask
