"""The one reader of input files: models, includes, policy files, robot and sweep TOML, maps.

Whatever a user names as an input, `read_bytes` reads it only if it is a regular file (a
FIFO would block, `/dev/zero` never ends, a directory is not a file) of at most a size limit
(checked before reading and while reading, for files that grow or whose size the system
does not know); a symlink loop or a missing permission is the system's reason. `decode`
makes UTF-8 text of it with every line ending as ``\\n``. Each refusal names the file as the
user gave it (and the line and column of a byte that is not UTF-8), so the CLI prints it as
one line with exit code 2.

>>> import tempfile, pathlib
>>> p = pathlib.Path(tempfile.mkdtemp()) / "m.uvm"
>>> _ = p.write_bytes(b"\\xef\\xbb\\xbfconst A = 1;\\r\\n")
>>> read_text(p, "m.uvm", expected="a .uvm file", limit=MODEL_LIMIT)
'const A = 1;\\n'
>>> read_text(p.parent, "out", expected="a .uvm file", limit=MODEL_LIMIT)
Traceback (most recent call last):
uvcheck.errors.FileAccessError: out: is a directory, expected a .uvm file
"""
from __future__ import annotations

import contextvars
import errno
import os
import re
import stat
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from uvcheck.errors import FileAccessError, Location, UvcheckError

__all__ = ["BAG_LIMIT", "LOG_LIMIT", "MB", "MODEL_LIMIT", "POLICY_LIMIT", "SETTINGS_LIMIT",
           "TomlText", "check_regular", "decode", "input_at", "kind_of", "noting_inputs",
           "read_bytes", "read_text", "read_toml", "unix_lines"]

MB = 10**6
# A model of 10 MB is thousands of times the shipped ones (and than any solvable model);
# its parse takes about 20 s and 1.2 GB (the parse tree needs about 120 bytes per byte).
MODEL_LIMIT = 10 * MB
# A policy file has a row per (tau, configuration): large models write large ones.
POLICY_LIMIT = 1000 * MB
# Robot set-ups, sweep specs and maps: hand-written or generated settings.
SETTINGS_LIMIT = 64 * MB
# Pose logs read as text (AMCL CSV exports): a row per pose message, hours of them.
LOG_LIMIT = 1000 * MB
# ROS bags are streamed, not read whole: the limit only keeps out what is no log.
BAG_LIMIT = 100_000 * MB
_CHUNK = 1 << 20

_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a named pipe (FIFO)"),
          (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
          (stat.S_ISSOCK, "a socket"))


def read_bytes(path: str | os.PathLike, shown_as: str | None = None, *, expected: str,
               limit: int) -> bytes:
    """The bytes of a regular file of at most `limit` bytes; FileAccessError naming
    `shown_as` (default: `path`) otherwise. `expected` says what the file should be
    ("a .uvm file")."""
    where = Location(str(path) if shown_as is None else shown_as)
    fd = _open_regular(path, where, expected, limit)
    try:
        return _read_at_most(fd, limit, where, expected)
    except OSError as err:
        raise _unreadable(err, where) from err
    finally:
        os.close(fd)


def check_regular(path: str | os.PathLike, shown_as: str | None = None, *, expected: str,
                  limit: int) -> None:
    """The checks of `read_bytes` without the read, for a binary file another library
    reads (a ROS bag): a readable regular file of at most `limit` bytes."""
    where = Location(str(path) if shown_as is None else shown_as)
    os.close(_open_regular(path, where, expected, limit))


def _open_regular(path: str | os.PathLike, where: Location, expected: str, limit: int) -> int:
    """An open descriptor of a regular file of at most `limit` bytes, else FileAccessError."""
    try:  # O_NONBLOCK: opening a FIFO must not wait for a writer
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError as err:
        raise _unreadable(err, where) from err  # the cause: the system's own reason
    try:
        info = os.fstat(fd)
    except OSError as err:
        os.close(fd)
        raise _unreadable(err, where) from err
    kind = kind_of(info.st_mode)
    if kind is not None or info.st_size > limit:
        os.close(fd)
        if kind is not None:
            raise FileAccessError(f"is {kind}, expected {expected}", where)
        raise _too_large(limit, expected, where)
    _note_input(path, where, info)
    return fd


def kind_of(mode: int) -> str | None:
    """What a file of this `st_mode` is if it is not a regular file ("a directory", "a
    character device", ...), else None.

    >>> kind_of(os.stat("/dev/null").st_mode), kind_of(os.stat(__file__).st_mode)
    ('a character device', None)
    """
    return next((kind for is_kind, kind in _KINDS if is_kind(mode)), None)


# The inputs of the command running, while one runs (`noting_inputs`): (device, inode) and
# the real path of each file read -> its name as the user gave it.
_INPUTS: contextvars.ContextVar[dict[object, str] | None] = contextvars.ContextVar(
    "inputs", default=None)


@contextmanager
def noting_inputs() -> Iterator[None]:
    """Within the block every file read is noted, so that the writer can refuse an output
    that would replace one of them (`input_at`). One command's block: a later command of
    the same process may well write what an earlier one read.

    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "m.uvm"
    >>> _ = p.write_text("const A = 1;")
    >>> with noting_inputs():
    ...     _ = read_bytes(p, "m.uvm", expected="a .uvm file", limit=MODEL_LIMIT)
    ...     input_at(p.parent / "." / "m.uvm"), input_at(p.with_name("other.uvm"))
    ('m.uvm', None)
    """
    token = _INPUTS.set({})
    try:
        yield
    finally:
        _INPUTS.reset(token)


def _note_input(path: str | os.PathLike, where: Location, info: os.stat_result) -> None:
    noted = _INPUTS.get()
    if noted is not None:
        noted[(info.st_dev, info.st_ino)] = where.path
        noted[os.path.realpath(path)] = where.path


def input_at(path: str | os.PathLike) -> str | None:
    """The input of the running command (as the user named it) that writing `path` would
    replace: the same file (symlinks followed, hard links too) or the same real path; else
    None. Outside `noting_inputs`, always None."""
    noted = _INPUTS.get()
    if not noted:
        return None
    try:
        info = os.stat(path)
        same_file = noted.get((info.st_dev, info.st_ino))
    except (OSError, ValueError):
        same_file = None
    return same_file or noted.get(os.path.realpath(path))


def _read_at_most(fd: int, limit: int, where: Location, expected: str) -> bytes:
    chunks, size = [], 0
    while chunk := os.read(fd, _CHUNK):
        size += len(chunk)
        if size > limit:  # a file that grows, or whose size the system does not tell
            raise _too_large(limit, expected, where)
        chunks.append(chunk)
    return b"".join(chunks)


def _too_large(limit: int, expected: str, where: Location) -> FileAccessError:
    return FileAccessError(f"is larger than {limit / MB:g} MB, the limit for {expected}", where)


def _unreadable(err: OSError, where: Location) -> FileAccessError:
    if err.errno == errno.ENOENT:
        return FileAccessError("no such file", where)
    return FileAccessError(f"cannot read: {err.strerror}", where)


def decode(data: bytes, shown_as: str) -> str:
    """UTF-8 text (a leading byte-order mark dropped) with ``\\n`` line endings; else a
    FileAccessError located at the first byte that is not UTF-8, by lines as the parser
    counts them.

    >>> decode(b"a\\r\\nb\\xff", "f.toml")
    Traceback (most recent call last):
    uvcheck.errors.FileAccessError: f.toml:2:2: not UTF-8 text (byte 4)
    """
    data = data.removeprefix(b"\xef\xbb\xbf")  # a byte-order mark, as some editors write
    try:
        return unix_lines(data.decode("utf-8"))
    except UnicodeDecodeError as err:
        head = data[:err.start].replace(b"\r\n", b"\n").replace(b"\r", b"\n")
        line_start = head.rfind(b"\n") + 1
        line = head.count(b"\n") + 1
        column = len(head[line_start:].decode("utf-8")) + 1
        raise FileAccessError(f"not UTF-8 text (byte {err.start})",
                              Location(shown_as, line, column)) from None


def read_text(path: str | os.PathLike, shown_as: str | None = None, *, expected: str,
              limit: int) -> str:
    """`read_bytes`, then `decode`."""
    shown = str(path) if shown_as is None else shown_as
    return decode(read_bytes(path, shown, expected=expected, limit=limit), shown)


def unix_lines(text: str) -> str:
    r"""The text with every line ending (\r\n, or \r alone as old Mac editors write) as \n.

    >>> unix_lines("a\r\nb\rc\n")
    'a\nb\nc\n'
    """
    return text.replace("\r\n", "\n").replace("\r", "\n")


def same_file_key(path: Path) -> str:
    """A name for `path` that is the same for every way of writing it: the real path, as
    far as it resolves (a symlink loop stays as it is written, for the reader to refuse)."""
    return os.path.realpath(path)


_TOML_PLACE = re.compile(r"^(?P<message>.*) \(at line (?P<line>\d+), column (?P<column>\d+)\)$")


@dataclass(frozen=True)
class TomlText:
    """A TOML file's values and where each is written, for located messages."""

    shown: str
    lines: tuple[str, ...]
    data: dict

    def place(self, table: str | None, key: str | None = None) -> Location:
        """Where `key` of `[table]` (a top-level key for table None) is written: its value's
        line and column, else the table's header, else the file.

        >>> toml = TomlText("r.toml", ("name = 'r'", "[lamp]", "power_w = 8"), {})
        >>> str(toml.place("lamp", "power_w")), str(toml.place(None, "name"))
        ('r.toml:3:11', 'r.toml:1:8')
        """
        start = 0
        if table is not None:
            header = re.compile(rf"^\s*\[\s*{re.escape(table)}\s*\]")
            found = next((i for i, line in enumerate(self.lines) if header.match(line)), None)
            if found is None:  # an inline table or a value: `table = ...` at the top
                return self.place(None, table)
            start = found + 1
        if key is not None:
            pattern = re.compile(rf"^(\s*[\"']?{re.escape(key)}[\"']?\s*=\s*)")
            for i in range(start, len(self.lines)):
                if self.lines[i].lstrip().startswith("["):
                    break
                if match := pattern.match(self.lines[i]):
                    return Location(self.shown, i + 1, match.end() + 1)
        return Location(self.shown, start, 1) if start else Location(self.shown)


def read_toml(path: str | os.PathLike, shown_as: str | None = None, *, expected: str,
              limit: int, error: type[UvcheckError]) -> TomlText:
    """`read_text`, then TOML; a syntax error is an `error` at its line and column."""
    shown = str(path) if shown_as is None else shown_as
    text = read_text(path, shown, expected=expected, limit=limit)
    import tomllib  # (only the commands that read TOML pay for it)
    try:
        data = tomllib.loads(text)
    except ValueError as err:  # TOMLDecodeError, or an integer beyond Python's 4300 digits
        match = _TOML_PLACE.match(str(err))
        if match:
            where = Location(shown, int(match["line"]), int(match["column"]))
            raise error(match["message"], where) from None
        if not isinstance(err, tomllib.TOMLDecodeError):
            raise error("a whole number of more than 4300 digits", Location(shown)) from None
        raise error(str(err), Location(shown)) from None
    except RecursionError:  # tomllib reads nested arrays and tables recursively
        raise error("arrays or tables nested too deeply to read", Location(shown)) from None
    return TomlText(shown, tuple(text.splitlines()), data)
