"""The one writer of output files: an interrupted or failed run leaves the old files or none,
never half of one, and never some new files beside old ones.

Every output goes through `write_atomic`. Alone, it writes a temporary file beside the
target, flushes it to disk and renames it over the target (a rename is atomic within a file
system). Inside `outputs()`, the outputs of one command (a model and its properties, a model,
its library and its figures) are only staged: each is written to its temporary file, and when
the block ends without error they are renamed into place together; if any write or rename
fails, or the user interrupts (Ctrl-C, SIGTERM), the renames done are undone from hard-linked
copies of the old files, the temporary files are removed, and the targets are as they were.
Only a SIGKILL or a power cut in the microseconds between two renames can leave a mix.

This is also the one place that compares outputs with inputs: a target that is a file the
command read (`reading.input_at`: the same file, or the same real path) or that is not a
regular file is refused, and so is a second target of one set at the real path of another;
`check_distinct` compares, before any work, outputs a command writes one after the other.
"""
from __future__ import annotations

import contextvars
import os
import shutil
import signal
import tempfile
import threading
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path

from uvcheck.errors import FileAccessError
from uvcheck.reading import input_at, kind_of

__all__ = ["OutputSet", "check_distinct", "outputs", "write_atomic", "writing"]

_OPEN: contextvars.ContextVar[OutputSet | None] = contextvars.ContextVar("outputs",
                                                                          default=None)
_HELD = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
Content = str | bytes | Iterable[str | bytes]  # the text or bytes of a file, or its pieces


def write_atomic(path: str | os.PathLike, data: Content) -> Path:
    """Write ``data`` to ``path`` via a temp file in the same directory, flushed to disk,
    and ``os.replace`` (inside `outputs()`: at the end of the block, with the others). The
    folder must exist: no directory is made that was not asked for. An OSError names the
    output (or, if the folder cannot hold it, the folder).

    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "out.uvm"
    >>> _ = write_atomic(p, "map { }\\n"); p.read_text()
    'map { }\\n'
    """
    staged = _OPEN.get()
    if staged is not None:
        staged.add(path, data)
        return Path(path)
    with outputs() as alone:
        alone.add(path, data)
    return Path(path)


@contextmanager
def outputs() -> Iterator[OutputSet]:
    """A set of outputs published together at the end of the block, or not at all. Every
    `write_atomic` inside joins it; inside another `outputs()` block, the outer set.

    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> with outputs():
    ...     _ = write_atomic(folder / "m.prism", "dtmc\\n")
    ...     _ = write_atomic(folder / "m.props", "P=? [ F true ]\\n")
    ...     sorted(p.name for p in folder.iterdir() if not p.name.startswith("."))
    []
    >>> sorted(p.name for p in folder.iterdir())
    ['m.prism', 'm.props']
    """
    outer = _OPEN.get()
    if outer is not None:
        yield outer
        return
    staged = OutputSet()
    with _signals_as_exceptions():
        token = _OPEN.set(staged)
        try:
            yield staged
        except BaseException:
            staged.discard()
            raise
        finally:
            _OPEN.reset(token)
        try:
            staged.publish()
        except BaseException:  # a Ctrl-C before its renames hold interrupts: none renamed
            staged.discard()
            raise


class _Signal(BaseException):
    """SIGTERM or SIGHUP while outputs are staged: clean up, then die by it as usual."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


@contextmanager
def _signals_as_exceptions() -> Iterator[None]:
    """While outputs are written, SIGTERM and SIGHUP raise (as SIGINT raises
    KeyboardInterrupt), so that the temporary files are removed before the process dies;
    afterwards it dies of the signal as it would have. Signal handlers belong to the main
    thread: elsewhere, nothing changes."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def raise_signal(signum, frame):
        raise _Signal(signum)
    previous = {s: signal.signal(s, raise_signal) for s in _HELD[1:]
                if signal.getsignal(s) in (signal.SIG_DFL, None)}
    try:
        yield
    except _Signal as caught:
        for s, handler in previous.items():
            signal.signal(s, handler)
        previous = {}
        signal.raise_signal(caught.signum)
        raise SystemExit(128 + caught.signum) from None  # a handler of its own did not exit
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


class OutputSet:
    """Outputs written to temporary files beside their targets, not yet renamed."""

    def __init__(self) -> None:
        self._staged: dict[Path, Path] = {}  # target -> its temporary file
        self._places: dict[str, Path] = {}  # the real path of each target -> the target
        self._made: list[Path] = []  # every temporary file made, staged or not yet

    def add(self, path: str | os.PathLike, data: Content) -> Path:
        """Write `data` to a temporary file beside `path`, flushed to disk; return the
        temporary file (e.g. to read the new content back before it is published).
        `data` may be an iterable of pieces, written one by one (a large export is made
        block by block, never whole in memory)."""
        path = Path(path)
        _check_target(path)
        place = os.path.realpath(path)
        if place in self._places:  # the second would silently replace the first
            raise _same_output(path, self._places[place])
        # Held while the file is made and noted: an interrupt between the two would leave
        # behind a file that `discard` does not know of.
        with _interrupts_held() as interrupted:
            try:  # same directory: os.replace is only atomic within one file system
                fd, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp",
                                            dir=path.parent)
            except OSError as err:  # name the folder the user gave, not our temporary file
                raise OSError(err.errno, err.strerror, str(path.parent)) from None
            tmp = Path(name)
            self._made.append(tmp)
        if interrupted:
            os.close(fd)
            raise _interruption(interrupted[0])
        try:
            with os.fdopen(fd, "wb") as out:
                for chunk in [data] if isinstance(data, (str, bytes)) else data:
                    out.write(chunk if isinstance(chunk, bytes) else chunk.encode("utf-8"))
                out.flush()
                os.fsync(out.fileno())  # the new content is on disk before the name points to it
            os.chmod(tmp, _file_mode(path))  # mkstemp makes 0600; give the usual permissions
        except BaseException as err:
            _unlink(tmp)
            _raise_for(err, path)
            raise
        self._staged[path] = tmp
        self._places[place] = path
        return tmp

    def replacements(self) -> dict[str, Path]:
        """The real path of each target -> the temporary file staged for it: what a reader
        of the outputs reads in their place before they are published."""
        return {os.path.realpath(target): tmp for target, tmp in self._staged.items()}

    def discard(self) -> None:
        """Remove every temporary file; the targets stay as they are."""
        made = list(dict.fromkeys([*self._staged.values(), *self._made]))
        self._clear()
        _unlink_all(made)

    def _clear(self) -> None:
        self._staged.clear()
        self._places.clear()
        self._made.clear()

    def publish(self) -> None:
        """Rename every temporary file over its target; if one fails or the user interrupts,
        put the old files back (or remove the new ones) and raise."""
        if len(self._staged) == 1:  # one rename is atomic by itself
            ((path, tmp),) = self._staged.items()
            try:
                os.replace(tmp, path)
            except BaseException as err:
                self.discard()
                _raise_for(err, path)
                raise
            self._clear()
            return
        backups: dict[Path, Path | None] = {}
        done: list[Path] = []
        current = next(iter(self._staged))
        with _interrupts_held() as interrupted:
            try:
                for current in self._staged:
                    backups[current] = _backup(current)
                for current, tmp in self._staged.items():
                    if interrupted:
                        raise _interruption(interrupted[0])
                    os.replace(tmp, current)
                    done.append(current)
                if interrupted:
                    raise _interruption(interrupted[0])
            except BaseException as err:
                _undo(done, backups)
                try:
                    self.discard()
                finally:
                    _remove(backups)
                _raise_for(err, current)
                raise
            _remove(backups)  # signals still held: every old copy goes
        self._clear()
        if interrupted:  # while the old copies were removed: the outputs are all new
            raise _interruption(interrupted[0])


def _check_target(path: Path) -> None:
    """Refuse an output that would replace one of the command's inputs (the model it read,
    an include, a policy file, a map, a log), or that is not a regular file: renaming over
    a device such as /dev/null would replace the device with a file."""
    same = input_at(path)
    if same is not None:
        raise FileAccessError(f"cannot write {path}: it is the input {same}; give the output "
                              "another name")
    try:
        kind = kind_of(os.stat(path).st_mode)
    except (OSError, ValueError):  # no file there yet (or no name the system takes): written
        return
    if kind is not None:
        raise FileAccessError(f"cannot write {path}: it is {kind}, not a regular file")


def check_distinct(paths: Iterable[str | os.PathLike | None]) -> None:
    """FileAccessError, before any work, if two outputs a command writes one after the other
    (not as one set) are one file: the second would replace the first. None is no output.

    >>> check_distinct(["m.prism", "m.props", None, "curve.csv"])
    >>> try:
    ...     check_distinct(["m.prism", "./m.prism"])
    ... except FileAccessError as err:
    ...     print(str(err).split(";")[0])
    cannot write m.prism: another output of the command goes there too (m.prism)
    """
    seen: dict[str, Path] = {}
    for path in paths:
        if path is None:
            continue
        place = os.path.realpath(path)
        if place in seen:
            raise _same_output(Path(path), seen[place])
        seen[place] = Path(path)


def _same_output(path: Path, other: Path) -> FileAccessError:
    return FileAccessError(f"cannot write {path}: another output of the command goes there "
                           f"too ({other}); give each output its own name")


def _interruption(signum: int) -> BaseException:
    return KeyboardInterrupt() if signum == signal.SIGINT else _Signal(signum)


def _backup(path: Path) -> Path | None:
    """A hard link to the file at `path` now (a copy where the file system has no links;
    None if there is no file), to put it back if the set cannot be published. An OSError
    if neither can be made: then nothing is renamed."""
    if not path.exists():
        return None
    backup = path.with_name(f".{path.name}.{os.getpid()}.old.tmp")
    _unlink(backup)
    try:
        os.link(path, backup)
    except OSError:
        try:
            shutil.copy2(path, backup)
        except BaseException:
            _unlink(backup)
            raise
    return backup


def _undo(done: list[Path], backups: dict[Path, Path | None]) -> None:
    """Put back what the renames in `done` replaced (as far as the system lets us)."""
    for path in reversed(done):
        backup = backups.get(path)
        try:
            if backup is not None:
                os.replace(backup, path)
                backups[path] = None
            else:
                path.unlink(missing_ok=True)
        except OSError:
            continue


def _remove(backups: dict[Path, Path | None]) -> None:
    _unlink_all([backup for backup in backups.values() if backup is not None])


def _unlink_all(paths: list[Path]) -> None:
    """Remove temporary files, all of them even if interrupted on the way (then raise)."""
    interrupted: BaseException | None = None
    for path in paths:
        try:
            _unlink(path)
        except BaseException as err:
            interrupted = interrupted or err
    if interrupted is not None:
        raise interrupted


def _unlink(path: Path) -> None:
    """Remove a temporary file; one that cannot be removed is not worth an error."""
    try:
        path.unlink(missing_ok=True)
    except OSError:
        pass


@contextmanager
def _interrupts_held() -> Iterator[list[int]]:
    """While the renames run, Ctrl-C, SIGTERM and SIGHUP are noted, not raised (the list
    holds them): the renames are then all undone, never left half done. A signal the process
    ignores (SIGINT in a job started in the background, SIGHUP under nohup) stays ignored: a
    run its user shielded from it must not be stopped by it here. In the main thread only
    (signals are handled there)."""
    caught: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield caught
        return
    heeded = [s for s in _HELD if signal.getsignal(s) != signal.SIG_IGN]
    previous = {s: signal.signal(s, lambda signum, frame: caught.append(signum)) for s in heeded}
    try:
        yield caught
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


def _raise_for(err: BaseException, path: Path) -> None:
    """An OSError about our temporary file is reported as about the output it was for."""
    if isinstance(err, OSError):
        raise OSError(err.errno, err.strerror, str(path)) from None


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


def write_output(path: str | os.PathLike, data: str | bytes) -> Path:
    """One output the user asked for: written atomically, an OSError as the one-line
    FileAccessError naming it."""
    with writing(path):
        return write_atomic(path, data)


def _file_mode(path: Path) -> int:
    """The mode an existing ``path`` has, else the default for a new file (0666 & ~umask)."""
    if path.exists():
        return path.stat().st_mode & 0o777
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask
