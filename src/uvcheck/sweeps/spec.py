"""A sweep spec: a TOML file naming the grid of a study, read and checked before any work.

```toml
[sweep]
models = ["maps/*.uvm"]               # paths or globs, relative to this file
variants = ["baseline", "I-AD-FN", "S-ST-TSP"]
alphas = ["1,0,0", "0.5,0.5,0"]       # or horizons = ["5min", "10min"]

[simulate]
runs = 1000
seeds = [1, 2]
```

Every error names its place: `spec.toml:3:12: message` (the value's line and column; TOML
syntax errors where the TOML reader finds them), raised as `SpecError`, a `UsageError`.
docs/sweeps.md describes every key.
"""
from __future__ import annotations

import glob
import os
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import NoReturn

from uvcheck.errors import FileAccessError, Location, UsageError, UvcheckError
from uvcheck.reading import SETTINGS_LIMIT, read_toml
from uvcheck.shipped import models_folder

BASELINE = "baseline"
SHIPPED_FOLDER = Path(__file__).resolve().parent  # where the package's own specs are
STREAMS = ("common", "independent")
_KEYS = {
    "sweep": {"name", "models", "variants", "horizons", "alphas", "alpha_from", "max_memory"},
    "check": {"properties", "count_states"},
    "simulate": {"runs", "seeds", "world", "exact", "streams", "keep_rewards"},
}


_PATH_MAX = 4096  # the longest path Linux looks up


class SpecError(UsageError):
    """A sweep spec that cannot be run: refused, with its place, before any cell starts."""


@dataclass(frozen=True)
class Bound:
    """One time bound of the grid: a horizon in seconds, α, or the model's own default."""

    label: str  # as the rows show it: "10min", "alpha 1,0,0", "default"
    seconds: float | None = None
    alpha: tuple[float, ...] | None = None
    pos: Location | None = field(default=None, compare=False)  # where the spec gives it


@dataclass(frozen=True)
class CheckPart:
    """`[check]`: each (model, variant, bound) solves properties, as `uvcheck check`."""

    properties: tuple[str, ...] = ()  # empty: the model's own (else the default query)
    count_states: bool = True


@dataclass(frozen=True)
class SimulatePart:
    """`[simulate]`: each (model, variant, bound, seed) executes the policy, as
    `uvcheck simulate`."""

    runs: int = 1000
    seeds: tuple[int, ...] = (1,)
    world: str | None = None
    exact: bool = True
    # "common": seed S is `uvcheck simulate --seed S`'s stream in every cell; "independent":
    # SeedSequence([S, model index, bound index, variant index]), one stream per cell
    streams: str = "common"
    keep_rewards: bool = False  # every total reward of every cell, as rewards/<cell>.npy


@dataclass(frozen=True)
class SweepSpec:
    """A checked spec. Its paths are resolved once, here: `models` and `alpha_from` are
    absolute (a worker in any folder opens them), and `model_names` are the models as the
    spec names them, relative to its folder (a cell's id and row use them, so they do not
    depend on the folder the sweep is started from)."""

    path: Path
    name: str
    models: tuple[Path, ...]
    variants: tuple[str | None, ...]  # None: the model's planner block
    bounds: tuple[Bound, ...]
    alpha_from: Path | None = None  # H(α) of this model used on every model
    max_memory: int | None = None
    check: CheckPart | None = None
    simulate: SimulatePart | None = field(default=None)
    model_names: tuple[str, ...] = ()  # default: the absolute paths

    def __post_init__(self) -> None:
        if not self.model_names:
            object.__setattr__(self, "model_names", tuple(map(str, self.models)))
        if len(self.model_names) != len(self.models):
            raise ValueError("a sweep spec names each of its models once")

    def with_models(self, models, alpha_from=None) -> "SweepSpec":
        """The spec on other model files (named by their absolute paths)."""
        paths = tuple(_absolute(p) for p in models)
        return replace(self, models=paths, model_names=tuple(map(str, paths)),
                       alpha_from=_absolute(alpha_from) if alpha_from else None)


def _absolute(path: str | Path) -> Path:
    """`path` from the root, without resolving links (a model linked into a study is
    named by its place there), as every later step and worker will open it."""
    return Path(os.path.abspath(path))


# ---- reading ------------------------------------------------------------------------------
def load_spec(path: str | Path) -> SweepSpec:
    """Read and check a sweep spec (raises SpecError with file:line:column)."""
    path = Path(path)
    try:
        toml = read_toml(path, expected="a sweep spec (.toml)", limit=SETTINGS_LIMIT,
                         error=SpecError)
    except FileAccessError as err:  # no such file, not a regular file, too large, not UTF-8
        raise (SpecError(err.message, err.pos) if getattr(err.pos, "line", None)
               else SpecError(f"{path}: {err.message}")) from None
    text, data = "\n".join(toml.lines), toml.data
    return _Reader(path, text, data).spec()


class _Reader:
    """Checks each value of the parsed TOML, naming the place of a bad one."""

    def __init__(self, path: Path, text: str, data: dict):
        self.path, self.lines, self.data = path, text.splitlines(), data
        self.folder = _absolute(path).parent  # what the spec's relative paths start from

    def fail(self, table: str, key: str | None, message: str) -> NoReturn:
        raise SpecError(message, self.place(table, key))

    def place(self, table: str, key: str | None) -> Location:
        """Where `key` of `[table]` is written (its value's column), else the table header."""
        header = re.compile(rf"^\s*\[\s*{re.escape(table)}\s*\]")
        start = next((i for i, line in enumerate(self.lines) if header.match(line)), None)
        if start is None:
            return Location(str(self.path))
        if key is not None:
            pattern = re.compile(rf"^(\s*{re.escape(key)}\s*=\s*)")
            for i in range(start + 1, len(self.lines)):
                if self.lines[i].lstrip().startswith("["):
                    break
                match = pattern.match(self.lines[i])
                if match:
                    return Location(str(self.path), i + 1, match.end() + 1)
        return Location(str(self.path), start + 1, 1)

    def spec(self) -> SweepSpec:
        for table, value in self.data.items():
            if table not in _KEYS or not isinstance(value, dict):
                self.fail(table, None, f"unknown table [{table}]: expected "
                          + ", ".join(f"[{t}]" for t in _KEYS))
            for key in value:
                if key not in _KEYS[table]:
                    self.fail(table, key, f"unknown key {key!r} in [{table}]: expected one of "
                              + ", ".join(sorted(_KEYS[table])))
        if "sweep" not in self.data:
            self.fail("sweep", None, "no [sweep] table: it names the models")
        sweep = self.data["sweep"]
        check = self.check_part() if "check" in self.data else None
        simulate = self.simulate_part() if "simulate" in self.data else None
        if check is None and simulate is None:
            self.fail("sweep", None, "nothing to do: add a [check] or a [simulate] table")
        variants = self.variants(sweep.get("variants"))
        if BASELINE in variants and simulate is None:
            self.fail("sweep", "variants", "'baseline' is a controller to simulate: it needs "
                      "a [simulate] table")
        models = self.models(sweep.get("models"))
        return SweepSpec(
            path=self.path, name=self.string("sweep", "name", self.path.stem),
            models=tuple(models), model_names=tuple(models.values()), variants=variants,
            bounds=self.bounds(sweep), alpha_from=self.alpha_from(sweep),
            max_memory=self.memory(sweep.get("max_memory")), check=check, simulate=simulate)

    # ---- [sweep] ---------------------------------------------------------------------
    def string(self, table: str, key: str, default=None):
        value = self.data[table].get(key, default)
        if value is not None and not isinstance(value, str):
            self.fail(table, key, f"{key} must be a string")
        return value

    def strings(self, table: str, key: str, value) -> list:
        if not isinstance(value, list) or not value:
            self.fail(table, key, f"{key} must be a non-empty list")
        return value

    def models(self, value) -> dict[Path, str]:
        """Each model file's absolute path and its name as the spec gives it."""
        if value is None:
            self.fail("sweep", None, "[sweep] needs models = [...] (paths or globs)")
        paths: dict[Path, str] = {}
        for item in self.strings("sweep", "models", value):
            if not isinstance(item, str):
                self.fail("sweep", "models", f"models: {item!r} is not a path")
            found = self.resolve(item)
            if not found:
                self.fail("sweep", "models", f"models: no file matches {item!r} (relative "
                          f"to {self.path.parent})")
            for path, name in found.items():
                paths.setdefault(path, name)
        return paths

    def resolve(self, item: str) -> dict[Path, str]:
        """The files `item` names, relative to the spec (a spec shipped with the package:
        else relative to the current folder, where a source checkout keeps its models, else
        the installed copy of `models/`): absolute paths, each with its name relative to
        the folder it was found from (absolute if `item` is)."""
        found = self._matches(self.folder, item)
        if not found and self.folder == SHIPPED_FOLDER:
            found = self._matches(Path.cwd(), item) or self._matches(
                models_folder().parent, item)  # the folder holding `models/`
        return found

    @staticmethod
    def _matches(folder: Path, item: str) -> dict[Path, str]:
        full = Path(item) if Path(item).is_absolute() else folder / item
        if len(str(full)) > _PATH_MAX:  # names no file; globbing it could take minutes
            return {}
        if glob.has_magic(item):
            found = _glob(full)
        else:
            try:
                found = [full] if full.is_file() else []
            except OSError:  # a name the system cannot even look up (too long, ...)
                found = []
        return {_absolute(p): str(p) if Path(item).is_absolute()
                else os.path.relpath(_absolute(p), _absolute(folder)) for p in found}

    def variants(self, value) -> tuple[str | None, ...]:
        from uvcheck.compiler.variants import Variant
        if value is None:
            return (None,)
        names = []
        for item in self.strings("sweep", "variants", value):
            if not isinstance(item, str):
                self.fail("sweep", "variants", f"variants: {item!r} is not a model variant")
            if item.strip().lower() == BASELINE:
                names.append(BASELINE)
                continue
            try:
                names.append(Variant.parse(item).name)
            except ValueError as err:
                self.fail("sweep", "variants", str(err))
        return tuple(names)

    def bounds(self, sweep: dict) -> tuple[Bound, ...]:
        from uvcheck.alpha import parse_alpha
        from uvcheck.api import parse_horizon
        if "horizons" in sweep and "alphas" in sweep:
            self.fail("sweep", "alphas", "give either horizons or alphas, not both")
        bounds = []
        for item in self.strings("sweep", "horizons", sweep["horizons"]) \
                if "horizons" in sweep else ():
            try:
                seconds = parse_horizon(item if isinstance(item, (str, int, float))
                                        and not isinstance(item, bool) else "?")
            except UvcheckError as err:
                self.fail("sweep", "horizons", err.message)
            bounds.append(Bound(str(item), seconds=seconds,
                                pos=self.place("sweep", "horizons")))
        for item in self.strings("sweep", "alphas", sweep["alphas"]) \
                if "alphas" in sweep else ():
            try:
                alpha = parse_alpha(item if isinstance(item, (str, list)) else "?")
            except (UvcheckError, TypeError, ValueError) as err:
                self.fail("sweep", "alphas", getattr(err, "message", f"alpha {item!r} is not "
                          "a list of fractions"))
            bounds.append(Bound("alpha " + ",".join(f"{a:g}" for a in alpha), alpha=alpha,
                                pos=self.place("sweep", "alphas")))
        if "alpha_from" in sweep and "alphas" not in sweep:
            self.fail("sweep", "alpha_from", "alpha_from needs alphas")
        return tuple(bounds) or (Bound("default"),)

    def alpha_from(self, sweep: dict) -> Path | None:
        item = self.string("sweep", "alpha_from")
        if item is None:
            return None
        found = self.resolve(item)
        if len(found) != 1:
            self.fail("sweep", "alpha_from", f"alpha_from: no file {item!r} (relative to "
                      f"{self.path.parent})")
        return next(iter(found))

    def memory(self, value) -> int | None:
        from uvcheck.resources import parse_bytes
        if value is None:
            return None
        try:
            return parse_bytes(str(value))
        except UvcheckError as err:
            self.fail("sweep", "max_memory", err.message)

    # ---- [check], [simulate] ---------------------------------------------------------
    def flag(self, table: str, key: str, default: bool) -> bool:
        value = self.data[table].get(key, default)
        if not isinstance(value, bool):
            self.fail(table, key, f"{key} must be true or false")
        return value

    def check_part(self) -> CheckPart:
        from uvcheck.compiler.parser import parse_property
        table = self.data["check"]
        props = table.get("properties", [])
        if not isinstance(props, list) or not all(isinstance(p, str) for p in props):
            self.fail("check", "properties", "properties must be a list of PRISM-style "
                      "queries (strings)")
        for i, text in enumerate(props):
            try:
                parse_property(text, f"<property {i + 1}>")
            except UvcheckError as err:
                self.fail("check", "properties", str(err))
        return CheckPart(tuple(props), self.flag("check", "count_states", True))

    def simulate_part(self) -> SimulatePart:
        table = self.data["simulate"]
        runs = table.get("runs", 1000)
        if isinstance(runs, bool) or not isinstance(runs, int) or runs < 1:
            self.fail("simulate", "runs", "runs must be a whole number, at least 1")
        seeds = table.get("seeds", [1])
        if not isinstance(seeds, list) or not seeds or not all(
                isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds):
            self.fail("simulate", "seeds", "seeds must be a non-empty list of whole numbers "
                      "(0 or more)")
        if len(set(seeds)) != len(seeds):
            self.fail("simulate", "seeds", "seeds lists a seed twice")
        world = self.string("simulate", "world")
        if world is not None:
            from uvcheck.compiler.variants import Variant
            try:
                world = Variant.parse(world).name
            except ValueError as err:
                self.fail("simulate", "world", str(err))
        streams = self.string("simulate", "streams", "common")
        if streams not in STREAMS:
            self.fail("simulate", "streams", f"streams must be one of {', '.join(STREAMS)}")
        return SimulatePart(runs, tuple(seeds), world, self.flag("simulate", "exact", True),
                            streams, self.flag("simulate", "keep_rewards", False))


def _glob(pattern: Path) -> list[Path]:
    """The files a model glob names, in the order of their names. A link to a folder is not
    followed, as `glob.glob(..., recursive=True)` does: under /proc that went round
    /proc/self/root for ever. Hidden files match only a pattern that names them, as in glob.

    >>> _glob(Path("/proc/**/*.uvm"))
    []
    """
    parts = pattern.parts
    first = next(i for i, part in enumerate(parts) if glob.has_magic(part))
    root, rest = Path(*parts[:first]), parts[first:]
    try:
        found = [path for path in root.glob("/".join(rest))
                 if path.is_file() and not _hidden(path.relative_to(root).parts, rest)]
    except OSError:  # a root the system cannot read
        return []
    return sorted(found, key=str)


def _hidden(parts: tuple[str, ...], pattern: tuple[str, ...]) -> bool:
    """Whether a match passes through a hidden name that no part of the pattern spells."""
    return any(part.startswith(".") for part in parts) and \
        not any(piece.startswith(".") for piece in pattern)

