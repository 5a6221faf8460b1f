"""The grammar's LALR tables, built once and kept between runs in the user's cache folder.

Building the tables of grammar/uvm.lark takes about 60 ms of CPU; loading them from a file
(Lark's `save` and `load`) about 7 ms. The file is

- kept in `$XDG_CACHE_HOME/uvcheck` (default `~/.cache/uvcheck`), not in the shared temp
  folder (as Lark's `cache=True` does), where another user could leave a file at the
  predictable name for Lark to unpickle;
- named by the grammar's text, the options, Lark's and Python's versions, so that installs
  of different versions side by side each keep their own;
- written under a temporary name and renamed into place, so that a process starting at the
  same moment never reads half of it.

Where the folder cannot be made or written, the tables are built and not kept.
"""
from __future__ import annotations

import contextlib
import hashlib
import os
import sys
from pathlib import Path

import lark
from lark import Lark

__all__ = ["cache_folder", "cached_lark"]


def cache_folder() -> Path | None:
    """uvcheck's folder in the user's cache (made if missing), or None if there is none."""
    base = os.environ.get("XDG_CACHE_HOME", "")
    if not os.path.isabs(base):  # unset or relative: the XDG default
        base = os.path.join(os.path.expanduser("~"), ".cache")
    if not os.path.isabs(base):  # no home folder
        return None
    folder = Path(base) / "uvcheck"
    try:
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
    except OSError:
        return None
    return folder


def cached_lark(grammar: str, postlex=None, **options) -> Lark:
    """`Lark(grammar, postlex=postlex, **options)`, loaded from the cache, or built and
    saved there for the next run. The post-lexer is not part of the saved tables; it is
    given again on loading (its class names the file)."""
    folder = cache_folder()
    if folder is None:
        return Lark(grammar, postlex=postlex, **options)
    python = f"{sys.version_info[0]}.{sys.version_info[1]}"
    text = "\0".join([grammar, repr(sorted(options.items())), type(postlex).__qualname__,
                      lark.__version__, python])
    final = folder / f"uvm-grammar-{hashlib.sha256(text.encode()).hexdigest()[:32]}.lark"
    if final.is_file():
        try:
            with open(final, "rb") as file:
                # Lark's own cache loads this way, handing the options saving leaves out
                return Lark.__new__(Lark)._load(file, postlex=postlex)
        except Exception:  # unreadable (cut short, another Lark's): built and saved again
            pass
    parser = Lark(grammar, postlex=postlex, **options)
    partial = folder / f".{final.name}.{os.getpid()}.tmp"
    try:
        with open(partial, "wb") as file:
            parser.save(file)
        os.replace(partial, final)
    except OSError:  # not written, or not renamed: nothing is kept
        with contextlib.suppress(OSError):
            partial.unlink(missing_ok=True)
    return parser
