"""The error catalogue: every message the parser and compiler can give, each with a test.

Every `ModelError(...)`, or any other error of the one tree (`uvcheck.errors`: UsageError,
BudgetError, ...), raised in compiler/, engine/ and the API and CLI layer (src/uvcheck/api.py,
cli.py, experiments.py, files.py) is a *site*; its message template is the first argument
as written in the code. `CATALOGUE` lists each
template with at least one input that produces it, the exact message the user reads on
stderr, and where it must point. `test_every_error_site_is_catalogued` fails when a site is
added, removed or reworded without updating this file and docs/errors.md.

Then the limits: files that cannot be read, horizons that are not times, budgets and models
too large — each one line on stderr, exit code 2, no traceback (a few through the installed
console script, as a user runs it).
"""
from __future__ import annotations

import ast as pyast
import os
import re
import subprocess
import sys
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck.cli import main
from uvcheck.engine.exact import TooLargeForExact
from uvcheck.engine.iterative import NoConvergence
from uvcheck.errors import UvcheckError

REPO = Path(__file__).resolve().parent.parent
SOURCES = (sorted((REPO / "compiler").rglob("*.py")) + sorted((REPO / "engine").glob("*.py"))
           + sorted((REPO / "src" / "uvcheck" / "execution").glob("*.py"))
           + [REPO / "src" / "uvcheck" / f"{name}.py"
              for name in ("api", "answers", "outputs", "cli", "experiments", "files", "alpha",
                           "resources", "explicit_export", "reading")])


def _error_classes(root=UvcheckError) -> set[str]:
    """The names of the error tree's classes (the engine's among them)."""
    return {root.__name__}.union(*(_error_classes(c) for c in root.__subclasses__()))


ERROR_CLASSES = _error_classes()
assert {"ModelError", "UsageError", TooLargeForExact.__name__,
        NoConvergence.__name__} <= ERROR_CLASSES
SCRIPT = Path(sys.executable).with_name("uvcheck")
LOCATED = re.compile(r"^[^:\n]+:\d+:\d+: .+$")

RUNTIME = "src/uvcheck/execution/"  # the runtime package, where half the catalogue's entries live

ONE_LEVEL_SHELF = (Path(__file__).parent / "data" / "one_level_shelf.uvm").read_text()
BASE = ONE_LEVEL_SHELF.replace(
    "time_step = 5 s; }", "time_step = 5 s; horizon = 30 s; }")

TWO_LEVELS = BASE.replace("  level L1 reward 10;\n", "  level L1 reward 10;\n  level L2 reward 5;\n"
                          ).replace("loglinear (1)", "loglinear (1, 2)")
EXPLICIT = BASE.replace("loglinear (1)", "0 -> 1")


@dataclass
class Case:
    """One input and the one line it must print.

    `text` is m.uvm (`files` are more files beside it); `args` the command line after the
    model path (default: `--horizon 1min`). `message` is the whole stderr line, with {dir}
    for the temporary folder. `at` is the text the location must point at: its first
    occurrence in m.uvm (or (text, n) for the n-th), or None for an unlocated message.
    """

    text: str | None
    message: str
    at: str | tuple[str, int] | None = None
    args: tuple[str, ...] = ("--horizon", "1min")
    files: dict[str, str | bytes] = field(default_factory=dict)
    model: str = "m.uvm"  # the path given on the command line, relative to the folder
    api: object = None  # instead of the command line: a callable(folder) raising UvcheckError
    xfail: str | None = None
    command: str = "check"  # or simulate, policy
    prepare: object = None  # a callable(folder) that writes more files first (policy files)
    slow: bool = False  # over about ten seconds: left out of the default run


def edit(old: str, new: str, base: str = BASE) -> str:
    assert base.count(old) >= 1, old
    return base.replace(old, new, 1)


def located(message: str) -> str:
    return "{dir}/m.uvm:{line}:{column}: " + message


def cli(message: str) -> str:
    return "uvcheck: error: " + message


@dataclass
class Entry:
    """A message template (as written in `file`), how many sites use it, and its cases."""

    file: str
    template: str
    cases: list[Case]
    sites: int = 1
    doc: str = ""


def _api_parse_text(folder):
    from uvcheck.compiler.parser import parse_text
    parse_text('include "lib.uvm";\n')


MEMORY_MULTI = ('multi(Pmax=? [ F at shelf & difficulty = easy ], '
                'P>=0.7 [ F at shelf & difficulty = hard ])')
ONE_SHELF_HOME = BASE + 'property "p" = multi(Rmax=? [ F "end" ], Pmax=? [ F "home" ]);\n'


def _api_multi_sweeps(folder):
    from uvcheck.api import prepare
    from uvcheck.engine.multi import pareto_front
    job = prepare(folder / "m.uvm", horizon="1min")
    compiled = job.build()
    pareto_front(compiled.mdp, compiled.objectives(job.properties[0])[0],
                 compiled.home_choices(), max_sweeps=1)


def _api_unknown_layout(folder):
    from uvcheck.api import load
    from uvcheck.compiler.build import build
    build(load(folder / "m.uvm"), 6, layout="sparse")


def _api_negative_horizon(folder):
    from uvcheck.api import load
    from uvcheck.compiler.build import build
    build(load(folder / "m.uvm"), -1)


def _api_table1_one_run(folder):
    from uvcheck.experiments import table1
    table1(runs=1)


def _api_no_convergence(folder):
    import numpy as np
    import scipy.sparse as sp

    from uvcheck.engine.iterative import ExplicitMDP, value_iteration
    looping = ExplicitMDP(sp.csr_matrix([[1.0, 0.0], [0.0, 1.0]]), np.array([0, 1, 2]))
    value_iteration(looping, "R", "max", np.array([False, True]), np.array([1.0, 0.0]),
                    max_iterations=500)


def _api_unsupported_variant(folder):
    from uvcheck.api import load
    from uvcheck.compiler import build as build_module
    from uvcheck.compiler.variants import Variant
    mission = load(folder / "m.uvm")
    saved = build_module.SUPPORTED
    build_module.SUPPORTED = {"I-AD-FN"}
    try:
        build_module.check_variant(mission, Variant.parse("I-ST-FN"))
    finally:
        build_module.SUPPORTED = saved


def _api_levels_unknown(folder):
    import numpy as np

    from uvcheck.compiler import model as m
    from uvcheck.compiler.labels import config_mask
    from uvcheck.vocabulary import Comparison
    atom = m.LevelAtom((0,), (1,), Comparison.GE, "all")
    config_mask(atom, {"node": np.zeros(3, np.int32)}, 0.0, lambda k: None)


def _api_target_level_without_baseline(folder):
    from uvcheck.api import simulate
    simulate(folder / "m.uvm", target_level=1)


def _api_export_format(folder):
    from uvcheck.api import prepare
    from uvcheck.explicit_export import explicit_export, write_explicit
    job = prepare(folder / "m.uvm", horizon="1min")
    write_explicit(explicit_export(job.build(), job.properties), "xml", folder / "m.xml")


def _api_export_budget(folder):
    from uvcheck.api import check
    from uvcheck.explicit_export import export_checked
    export_checked(check(folder / "m.uvm", horizon="1min"), "drn", folder / "m.drn",
                   max_memory=1000)


def _api_workers_budget(folder):
    from uvcheck.api import prepare
    from uvcheck.compiler.guard import guard_workers
    guard_workers(prepare(folder / "m.uvm", horizon="1min").build().mdp, 1, 1000)


def _policy(name="p.csv", edit=None):
    """prepare: write the optimal policy of m.uvm with `uvcheck policy`, then edit its text."""
    def prepare(folder):
        out = folder / name
        result = CliRunner().invoke(main, ["policy", str(folder / "m.uvm"), "--out", str(out)],
                                    catch_exceptions=False)
        assert result.exit_code == 0, result.output
        if edit is not None:
            out.write_text(edit(out.read_text()))
    return prepare


def _memory_policy(edit):
    """prepare: write the policy of MEMORY_MULTI (it needs the flags' memory) at 1 min, then
    edit its text."""
    def prepare(folder):
        out = folder / "p.csv"
        result = CliRunner().invoke(main, ["policy", str(folder / "m.uvm"), "--horizon", "1min",
                                           "-p", MEMORY_MULTI, "--out", str(out)],
                                    catch_exceptions=False)
        assert result.exit_code == 0, result.output
        assert "# memory: " in out.read_text()
        out.write_text(edit(out.read_text()))
    return prepare


def _searched(name="p.csv", edit=None):
    """prepare: write the bounded engine's searched policy of m.uvm, then edit its text."""
    def prepare(folder):
        out = folder / name
        result = CliRunner().invoke(main, ["policy", str(folder / "m.uvm"), "--out", str(out),
                                           "--engine", "bounded"], catch_exceptions=False)
        assert result.exit_code == 0, result.output
        assert re.search("^# fallback: (I-AD-TSP|section tour by (stops|aisles))$",
                         out.read_text(), re.M)
        if edit is not None:
            out.write_text(edit(out.read_text()))
    return prepare


def _latin1_policy(folder):
    """prepare: the optimal policy of m.uvm as p.csv, its model name in Latin-1."""
    _policy()(folder)
    path = folder / "p.csv"
    path.write_bytes(path.read_text().replace("# model: m\n", "# model: \xe9\n")
                     .encode("latin-1"))


def _write(name, text):
    def prepare(folder):
        (folder / name).write_text(text)
    return prepare


def _fifo(name):
    def prepare(folder):
        os.mkfifo(folder / name)
    return prepare


def _symlink(name, target):
    def prepare(folder):
        (folder / name).symlink_to(target)
    return prepare


def _sparse(name, size):
    def prepare(folder):
        with open(folder / name, "wb") as f:
            f.truncate(size)
    return prepare


def _api_sweep_latin1(folder):
    from uvcheck.sweeps.spec import load_spec
    (folder / "spec.toml").write_bytes('name = "x"\nmodels = ["café.uvm"]\n'.encode("latin-1"))
    load_spec(folder / "spec.toml")


def _api_out_of_memory(folder):
    from uvcheck.resources import out_of_memory
    raise out_of_memory()


def _api_zero_alpha(folder):
    from uvcheck.api import check
    check(folder / "m.uvm", alpha=())


def _api_policy_format(folder):
    from uvcheck.api import optimal_policy
    from uvcheck.execution.policy_file import policy_text
    policy_text(optimal_policy(folder / "m.uvm").policy, "xml")


def _api_table1_generated_on_dask(folder):
    from uvcheck.experiments import in_process_only
    in_process_only(2, None)


def _rows(edit_row):
    """An edit of a policy CSV: `edit_row(rows)` changes the list of data rows."""
    def edit(text):
        lines = text.splitlines()
        header = next(i for i, line in enumerate(lines) if not line.startswith("#"))
        rows = lines[header + 1:]
        return "\n".join(lines[:header + 1] + edit_row(rows)) + "\n"
    return edit


CHAIN = {f"i{k}.uvm": f'include "i{k + 1}.uvm";\n' for k in range(40)}
# b0.uvm includes b1.uvm twice, which includes b2.uvm twice, ... 30 deep.
DIAMOND = {**{f"b{k}.uvm": f'include "b{k + 1}.uvm";\ninclude "b{k + 1}.uvm";\nconst X{k} = 1;\n'
              for k in range(30)}, "b30.uvm": "const Z = 1;\n"}
# 259 labels, each the negation of the one before: "a259" is 259 operators deep written out.
# In declaration order each label is resolved before the next uses it (the written-out depth
# gives the error); in reverse order resolving "a259" recurses through all the others (the
# depth of the resolution gives it).
NOT_CHAIN = "".join(f'label "a{k}" = !"a{k - 1}";\n' for k in range(1, 260))
NOT_CHAIN_REVERSED = "".join(f'label "a{k}" = !"a{k - 1}";\n' for k in range(259, 0, -1))
# 14 labels, each the disjunction of the one before with itself: "b13" is 14 deep but
# 2^14 - 1 operators and atoms written out.
DOUBLING = 'label "b0" = at base;\n' + "".join(f'label "b{k}" = "b{k - 1}" | "b{k - 1}";\n'
                                            for k in range(1, 15))

CATALOGUE: list[Entry] = [
    # ---- reading files (src/uvcheck/reading.py, compiler/parser.py) -----------------------
    Entry("src/uvcheck/reading.py", "'no such file'", [
        Case(None, "{dir}/missing.uvm: no such file", model="missing.uvm")],
        doc="The model file does not exist."),
    Entry("src/uvcheck/reading.py", "f'is {kind}, expected {expected}'", [
        Case(None, "{dir}/sub: is a directory, expected a .uvm file",
             files={"sub/x.uvm": "x"}, model="sub"),
        Case(None, "{dir}/m.uvm: is a named pipe (FIFO), expected a .uvm file",
             prepare=_fifo("m.uvm")),
        Case(None, "{dir}/zero.uvm: is a character device, expected a .uvm file",
             prepare=_symlink("zero.uvm", "/dev/zero"), model="zero.uvm")],
        doc="A folder, a named pipe (which would wait for a writer) or a device (`/dev/zero` "
            "never ends) was given instead of a model file: only regular files are read."),
    Entry("src/uvcheck/reading.py", "f'cannot read: {err.strerror}'", [
        Case(BASE, "{dir}/m.uvm: cannot read: Permission denied", args=("chmod000",)),
        Case(None, "{dir}/loop.uvm: cannot read: Too many levels of symbolic links",
             prepare=_symlink("loop.uvm", "loop.uvm"), model="loop.uvm")],
        doc="The file exists but cannot be read (permissions), or is a symlink loop."),
    Entry("compiler/parser.py", "'is a binary file, expected .uvm text'", [
        Case(None, "{dir}/m.uvm: is a binary file, expected .uvm text",
             files={"m.uvm": b"\x7fELF\x02\x01\x01\x00\x00"})],
        doc="The file holds NUL bytes: not a text file."),
    Entry("compiler/parser.py", "err.message", [
        Case(None, "{dir}/m.uvm:1:11: not UTF-8 text (byte 10)",
             files={"m.uvm": b'model "caf\xe9" { time_step = 5 s; }\n'}),
        Case(None, "{dir}/m.uvm:3:11: not UTF-8 text (byte 42)",
             files={"m.uvm": b'model "m" { time_step = 5 s; }\n\nconst A = \xe9;\n'}),
        Case(None, "{dir}/m.uvm:3:11: not UTF-8 text (byte 42)",
             files={"m.uvm": b'model "m" { time_step = 5 s; }\r\rconst A = \xe9;\r'})],
        doc="The file is not UTF-8 (e.g. Latin-1): save it as UTF-8. The location is the "
            "first byte that is not UTF-8."),
    Entry("compiler/parser.py", "f'parsing {size / MB:.1f} MB of model text (outside "
                                "comments) needs {need_text}, more than the memory "
                                "budget of {budget_given} (--max-memory)'", [
        Case(BASE + "".join(f"const C{i} = {i};\n" for i in range(70000)),
             "{dir}/m.uvm: parsing 1.5 MB of model text (outside comments) needs about "
             "0.20 GB, more than the memory budget of 0.10 GB (--max-memory)",
             args=("--horizon", "1min", "--max-memory", "100MB"))],
        doc="The model's text is so large that its parse tree would not fit in the memory "
            "budget (about 130 bytes per byte of text outside comments): it stops before the "
            "parse (a 9.9 MB model took 1.3 GB whatever the budget)."),
    Entry("compiler/parser.py", "'include needs a file on disk'", [
        Case(None, "<string>:1:1: include needs a file on disk", api=_api_parse_text)],
        doc="Python API only: `parse_text` cannot follow an include; use `parse_file`."),
    Entry("compiler/parser.py", "f'include cycle: {target!r} includes itself'", [
        Case('include "m.uvm";\n' + BASE, located("include cycle: 'm.uvm' includes itself"),
             at="include")],
        doc="A file includes itself, directly or through others."),
    Entry("compiler/parser.py", "'includes nested too deeply'", [
        Case('include "i0.uvm";\n' + BASE, "{dir}/i31.uvm:1:1: includes nested too deeply",
             files={**CHAIN, "i40.uvm": "const Z = 1;\n"})],
        doc="More than 32 levels of include."),
    Entry("compiler/parser.py", "f'cannot include {target!r}: {err.message}'", [
        Case('include "lib.uvm";\n' + BASE, located("cannot include 'lib.uvm': no such file"),
             at="include"),
        Case('include "sub";\n' + BASE,
             located("cannot include 'sub': is a directory, expected a .uvm file"),
             at="include", files={"sub/x.uvm": "x"}),
        Case('include "pipe.uvm";\n' + BASE,
             located("cannot include 'pipe.uvm': is a named pipe (FIFO), expected a .uvm file"),
             at="include", prepare=_fifo("pipe.uvm")),
        Case('include "loop.uvm";\n' + BASE,
             located("cannot include 'loop.uvm': cannot read: Too many levels of symbolic "
                     "links"), at="include", prepare=_symlink("loop.uvm", "loop.uvm"))],
        doc="The included file does not exist (paths are relative to the including file), or "
            "cannot be read as a model file for any of the reasons above."),
    Entry("compiler/parser.py", "message", [
        Case(edit("start base;", 'start base;\n') + 'label "x" = level shelf >= ' + "9" * 5000
             + ";\n", located("whole number too long"), at="9" * 5000)],
        doc="A whole number of more than 4300 digits (Python's limit for int()); any other "
            "failure of the transformer is reported the same way, with its own text."),
    Entry("compiler/parser.py", "f'nested too deeply: more than {MAX_NESTING} operators inside "
                                "each other'", [
        Case(BASE + 'label "x" = ' + "!" * 300 + "true;\n",
             located("nested too deeply: more than 200 operators inside each other"),
             at=("!", 200))],
        doc="An expression nested more than 200 deep (counted from the top of the file's "
            "syntax tree); the location is where the limit is reached."),
    # ---- syntax (compiler/parser.py) ---------------------------------------------------
    Entry("compiler/parser.py", "f\"unexpected character '{char}'\"", [
        Case(edit("node shelf;", "node shelf; §"), located("unexpected character '§'"), at="§"),
        Case(edit("node shelf;", "node shelf; \x0b"), located("unexpected character '\\x0b'"),
             at="\x0b"),
        Case(edit("edge base -- shelf", "edge base — shelf"),
             located("unexpected character '—'"), at="—")],
        doc="A character that is not part of the language (a typographic dash, a stray "
            "symbol); invisible characters are shown as \\xNN."),
    Entry("compiler/parser.py",
          "f'unexpected {err.token.value!r}, expected {_expected(expected)}'", [
        Case(edit("time_step = 5 s;", "time_step = 5 parsecs;"),
             located("unexpected 'parsecs', expected a unit (s, min, h)"), at="parsecs"),
        Case(edit("time_step = 5 s;", "time_step = 5 s"),
             located("unexpected 'horizon', expected ';'"), at="horizon"),
        Case(edit("node shelf;", "node shelf"),
             located("unexpected 'start', expected ';', 'at'"), at="start"),
        Case(edit("start base;", "start base; level"),
             located("unexpected 'level', expected 'edge', 'node', 'start', 'task', '}'"),
             at=("level", 2)),
        Case(edit("node shelf;", "nodeshelf;"),
             located("unexpected 'nodeshelf', expected 'edge', 'node', 'start', 'task', "
                     "'}'"), at="nodeshelf"),
        Case(BASE, "<property 1>:1:20: unexpected ';', expected the end of the property",
             args=("--horizon", "1min", "-p", 'Pmax=? [ F "end" ] ;')),
        Case(None, "{dir}/m.uvm:3:11: unexpected ';', expected '(', '-', a name, a number",
             files={"m.uvm": b'model "m" { time_step = 5 s; }\r\rconst A = ;\r'})],
        doc="A word or symbol where the grammar expects something else; the message lists "
            "what would be accepted."),
    Entry("compiler/parser.py", "f'unexpected {label[0]!r}: a label is written in quotes, "
                                "\"{label[0]}\"'", [
        Case(BASE + 'label "all_d90" = all levels >= L1;\n'
             'property "p" = Pmax=? [ F<=3min all_d90 ];\n',
             "{dir}/m.uvm:14:33: unexpected 'all_d90': a label is written in quotes, "
             '"all_d90"'),
        Case(BASE, "<property 1>:1:12: unexpected 'treated': a label is written in quotes, "
             '"treated"', args=("--horizon", "1min", "-p", "Pmax=? [ F treated ]")),
        Case(BASE, "<property 1>:1:12: unexpected 'at_base': a label is written in quotes, "
             '"at_base"', args=("--horizon", "1min", "-p", "Pmax=? [ F at_base ]")),
        Case(BASE, "<property 1>:1:12: unexpected 'levelshelf': a label is written in "
             'quotes, "levelshelf"', args=("--horizon", "1min", "-p",
                                           "Pmax=? [ F levelshelf >= 1 ]"))],
        doc="A property names a label without its quotes: a bare name where a label may "
            "stand. A word is read whole, as in PRISM: one that begins with a keyword "
            "(`at_base`, `levelshelf`) is that name, never the keyword and a second word."),
    Entry("compiler/parser.py", "f'unexpected end of file, expected {_expected(expected)}'", [
        Case(BASE + 'label "x" = at', "{dir}/m.uvm:13:13: unexpected end of file, expected "
             "a name"),
        Case(BASE[:BASE.index("  edge")], "{dir}/m.uvm:10:50: unexpected end of file, "
             "expected 'edge', 'node', 'start', 'task', '}'")],
        doc="The file ends in the middle of a declaration (a missing `}` or `;`)."),
    # ---- the model header (compiler/checker.py) ----------------------------------------
    Entry("compiler/checker.py",
          "'no model header: expected \\'model \"NAME\" { time_step = 5 s; }\\''", [
              Case(BASE[BASE.index("\n") + 1:], "{dir}/m.uvm:1:1: no model header: expected "
                   "'model \"NAME\" { time_step = 5 s; }'"),
              Case("", "{dir}/m.uvm:1:1: no model header: expected "
                   "'model \"NAME\" { time_step = 5 s; }'")],
          doc="Every model starts with its header (an empty file too)."),
    Entry("compiler/checker.py", "f'second model header (the first is at {headers[0].pos})'", [
        Case(BASE + 'model "n" { time_step = 1 s; }\n',
             located("second model header (the first is at {dir}/m.uvm:1:1)"),
             at='model "n"')]),
    Entry("compiler/checker.py", "f'duplicate setting {key!r}'", [
        Case(edit("horizon = 30 s;", "horizon = 30 s; horizon = 1 min;"),
             located("duplicate setting 'horizon'"), at=("horizon", 2))]),
    Entry("compiler/checker.py", "\"the model header needs 'time_step = DURATION;'\"", [
        Case(edit("time_step = 5 s; ", ""),
             located("the model header needs 'time_step = DURATION;'"), at="model")]),
    Entry("compiler/checker.py", "'time_step must be a positive duration'", [
        Case(edit("time_step = 5 s", "time_step = 0 s"),
             located("time_step must be a positive duration"), at="0 s")]),
    Entry("compiler/checker.py", "'horizon must be a positive duration'", [
        Case(edit("horizon = 30 s", "horizon = 0 min"),
             located("horizon must be a positive duration"), at="0 min", args=())]),
    # ---- numbers and durations ---------------------------------------------------------
    Entry("compiler/checker.py", "f'duplicate {kind} {name!r} (first declared at "
                                 "{self.seen[kind, name]})'", [
        Case(edit("node base;", "node base; node base;"),
             located("duplicate node 'base' (first declared at {dir}/m.uvm:8:8)"),
             at=("base", 2)),
        Case("const A = 1;\nconst A = 2;\n" + BASE,
             "{dir}/m.uvm:2:7: duplicate constant 'A' (first declared at {dir}/m.uvm:1:7)")],
        doc="A constant, distribution, service or node declared twice (in this file or an "
            "included one)."),
    Entry("compiler/checker.py", "f'unknown constant {expr.name!r}'", [
        Case(edit("reward 10", "reward N"), located("unknown constant 'N'"), at="N;")],
        doc="Constants must be declared (with `const`) before they are used."),
    Entry("compiler/checker.py", "'division by zero'", [
        Case(edit("reward 10", "reward 10 / (2 - 2)"), located("division by zero"),
             at="10 /")]),
    Entry("compiler/checker.py", "'number out of range'", [
        Case(edit("reward 10", "reward 1e308 * 10"), located("number out of range"),
             at="1e308"),
        Case(edit("reward 10", "reward 1e999"), located("number out of range"), at="1e999")],
        doc="A number or an expression beyond about 1.8e308."),
    Entry("compiler/checker.py", "'duration out of range'", [
        Case(edit(": 10 s;", ": 1e307 h;"), located("duration out of range"), at="1e307")]),
    Entry("compiler/checker.py", "'a duration must be positive'", [
        Case(edit(": 10 s;", ": 0 s;"), located("a duration must be positive"),
             at="0 s;\n}")]),
    Entry("compiler/checker.py", "'duration too long: more than 10^7 time steps'", [
        Case(edit(": 10 s;", ": 1e8 s;"), located("duration too long: more than 10^7 time "
                                                  "steps"), at="1e8")]),
    Entry("compiler/checker.py", "f'duration {seconds:g} s rounds to 0 time steps of "
                                 "{self.time_step:g} s: every action takes at least one "
                                 "step'", [
        Case(edit(": 10 s;", ": 1e-12 s;"), located("duration 1e-12 s rounds to 0 time steps "
                                                    "of 5 s: every action takes at least one "
                                                    "step"), at="1e-12")],
        doc="A duration so short that it is 0 time steps up to rounding noise (below "
            "10^-12 of a step): an action that takes no time would make the mission cyclic. "
            "Any longer duration is rounded up to whole steps, so `1 s` with 5 s steps is "
            "one step."),
    # ---- distributions -------------------------------------------------------------------
    Entry("compiler/checker.py", "f'unknown distribution {dist.name!r}'", [
        Case(edit("difficulty {easy: 0.5, hard: 0.5}", "difficulty shelf_d"),
             located("unknown distribution 'shelf_d'"), at="shelf_d")]),
    Entry("compiler/checker.py", "f'distribution {dist.name!r} refers to itself'", [
        Case("distribution a = b;\ndistribution b = a;\n"
             + edit("{easy: 0.5, hard: 0.5}", "a"),
             located("distribution 'a' refers to itself"), at="a;\nmodel")]),
    Entry("compiler/checker.py", "f'probability {p:g} is not in [0, 1]'", [
        Case(edit("{easy: 0.5, hard: 0.5}", "{easy: 1.5, hard: -0.5}"),
             located("probability 1.5 is not in [0, 1]"), at="1.5")]),
    Entry("compiler/checker.py",
          "f'probabilities sum to {total:.12g}, expected 1 (within 1e-9)'", [
              Case(edit("{easy: 0.5, hard: 0.5}", "{easy: 0.5, hard: 0.4}"),
                   located("probabilities sum to 0.9, expected 1 (within 1e-9)"), at="{easy"),
              Case(edit("{20 s: 0.5, 30 s: 0.5}", "{20 s: 0.5, 30 s: 0.5000000011}"),
                   located("probabilities sum to 1.0000000011, expected 1 (within 1e-9)"),
                   at="{20 s")],
          doc="The probabilities of a distribution must add up to 1 within 1e-9 (so "
              "1/3-style decimals with 10 digits are fine)."),
    Entry("compiler/checker.py",
          "f\"expected a duration such as '40 s', found {outcome.value!r}\"", [
              Case(edit(": 10 s;", ": {easy: 1};"),
                   located("expected a duration such as '40 s', found 'easy'"), at="easy: 1}")]),
    Entry("compiler/checker.py", "'expected a distribution over difficulty levels, e.g. "
                                 "{low: 0.7, high: 0.3}'", [
        Case(edit("difficulty {easy: 0.5, hard: 0.5}", "difficulty 10 s"),
             located("expected a distribution over difficulty levels, e.g. "
                     "{low: 0.7, high: 0.3}"), at="10 s;\n  edge")]),
    Entry("compiler/checker.py", "'expected a difficulty name, found a duration'", [
        Case(edit("difficulty {easy: 0.5, hard: 0.5}", "difficulty {10 s: 1}"),
             located("expected a difficulty name, found a duration"),
             at="10 s: 1};\n  edge")]),
    Entry("compiler/checker.py", "f'difficulty {name!r} appears twice'", [
        Case(edit("{easy: 0.5, hard: 0.5}", "{easy: 0.5, easy: 0.5}"),
             located("difficulty 'easy' appears twice"), at="easy: 0.5}")]),
    Entry("compiler/checker.py", "f'unknown difficulty {name!r} (known: {known})'", [
        Case(edit("{easy: 0.5, hard: 0.5}", "{easy: 0.5, tough: 0.5}"),
             located("unknown difficulty 'tough' (known: easy, hard)"), at="tough")]),
    # ---- difficulty and services ---------------------------------------------------------
    Entry("compiler/checker.py",
          "f'second difficulty declaration (the first is at {decls[0].pos})'", [
              Case(edit("difficulty d { easy, hard }", "difficulty d { easy, hard }\n"
                        "difficulty e { x }"),
                   located("second difficulty declaration (the first is at {dir}/m.uvm:2:1)"),
                   at="difficulty e")]),
    Entry("compiler/checker.py", "f'duplicate difficulty level {name!r}'", [
        Case(edit("{ easy, hard }", "{ easy, hard, easy }"),
             located("duplicate difficulty level 'easy'"), at="easy }")]),
    Entry("compiler/checker.py", "f'service {decl.name!r} has no levels'", [
        Case(edit("  level L1 reward 10;\n", ""), located("service 'uv' has no levels"),
             at="uv {")]),
    Entry("compiler/checker.py", "f'duplicate level {level.name!r} in service {decl.name!r}'", [
        Case(edit("level L1 reward 10;", "level L1 reward 10; level L1 reward 5;"),
             located("duplicate level 'L1' in service 'uv'"), at="L1 reward 5")]),
    Entry("compiler/checker.py", "f'negative reward {reward:g}'", [
        Case(edit("reward 10", "reward -10"), located("negative reward -10"), at="-10")]),
    Entry("compiler/checker.py", "\"a service needs difficulty levels: declare 'difficulty "
                                 "NAME { d1, d2 }'\"", [
        Case(edit("difficulty d { easy, hard }\n", ""),
             located("a service needs difficulty levels: declare 'difficulty NAME { d1, d2 }'"),
             at="uv {")]),
    Entry("compiler/checker.py", "f'difficulty {item.difficulty!r} given twice'", [
        Case(edit("easy: {10 s: 1};", "easy: {10 s: 1}; easy: {15 s: 1};"),
             located("difficulty 'easy' given twice"), at="easy: {15")]),
    Entry("compiler/checker.py", "f\"no duration for difficulty {', '.join(missing)}\"", [
        Case(edit("hard: {20 s: 0.5, 30 s: 0.5}; ", ""),
             located("no duration for difficulty hard"), at="duration")]),
    Entry("compiler/checker.py", "f'service {decl.name!r} has no durations'", [
        Case(edit("  duration loglinear (1) { easy: {10 s: 1}; hard: {20 s: 0.5, 30 s: 0.5}; }\n",
                  ""), located("service 'uv' has no durations"), at="uv {")]),
    Entry("compiler/checker.py", "\"a service has either one 'duration loglinear' block or "
                                 "'duration L -> L'' blocks, not both\"", [
        Case(edit("  duration loglinear", "  duration 0 -> 1 { easy: {5 s: 1}; hard: {5 s: 1}; }"
                  "\n  duration loglinear"),
             located("a service has either one 'duration loglinear' block or "
                     "'duration L -> L'' blocks, not both"), at="duration loglinear")]),
    Entry("compiler/checker.py",
          "f'level transition {key[0]} -> {key[1]} is not within 0..{max_level} going up'", [
              Case(edit("0 -> 1", "0 -> 2", EXPLICIT),
                   located("level transition 0 -> 2 is not within 0..1 going up"),
                   at="duration")]),
    Entry("compiler/checker.py", "f'duplicate durations for {key[0]} -> {key[1]}'", [
        Case(edit("  duration 0 -> 1", "  duration 0 -> 1 { easy: {5 s: 1}; hard: {5 s: 1}; }"
                  "\n  duration 0 -> 1", EXPLICIT),
             located("duplicate durations for 0 -> 1"), at=("duration", 2))]),
    Entry("compiler/checker.py",
          "f'expected {max_level} multipliers (one per level), found {len(multipliers)}'", [
              Case(edit("loglinear (1)", "loglinear (1, 2)"),
                   located("expected 1 multipliers (one per level), found 2"), at="duration")]),
    Entry("compiler/checker.py", "'log-linear multipliers must be positive and increasing'", [
        Case(edit("(1, 2)", "(2, 1)", TWO_LEVELS),
             located("log-linear multipliers must be positive and increasing"),
             at="duration")]),
    Entry("compiler/checker.py", "f'duration for {low} -> {high} rounds to 0 steps'", [
        Case(edit("loglinear (1)", "loglinear (1e-15)"),
             located("duration for 0 -> 1 rounds to 0 steps"), at="duration")]),
    Entry("compiler/checker.py", "f'duration for {low} -> {high} too long: more than 10^7 time "
                                 "steps'", [
        Case(edit("loglinear (1)", "loglinear (1e7)"),
             located("duration for 0 -> 1 too long: more than 10^7 time steps"),
             at="duration")],
        doc="A log-linear multiplier makes a duration of the block longer than 10^7 time "
            "steps (here 10 s x 10^7 = 2 * 10^7 steps of 5 s)."),
    # ---- the map ---------------------------------------------------------------------------
    Entry("compiler/checker.py", "\"no map: expected 'map { node ...; start ...; }'\"", [
        Case(BASE[:BASE.index("map {")],
             "{dir}/m.uvm:1:1: no map: expected 'map { node ...; start ...; }'")]),
    Entry("compiler/checker.py", "f'unknown node {name!r}'", [
        Case(edit("start base;", "start dock;"), located("unknown node 'dock'"), at="dock"),
        Case(edit("edge base -- shelf", "edge base -- shelf2"),
             located("unknown node 'shelf2'"), at="base -- shelf2")],
        doc="`start`, `task` and `edge` must name a declared node."),
    Entry("compiler/checker.py", "\"no start node: expected 'start NODE;' in the map\"", [
        Case(edit("  start base;\n", ""),
             located("no start node: expected 'start NODE;' in the map"), at="map")]),
    Entry("compiler/checker.py", "f'second start node (the first is at {starts[0].pos})'", [
        Case(edit("start base;", "start base; start shelf;"),
             located("second start node (the first is at {dir}/m.uvm:9:9)"),
             at="shelf;\n  task")]),
    Entry("compiler/checker.py", "f'node {item.node!r} already has a task'", [
        Case(edit("  edge", "  task shelf uv difficulty {easy: 1};\n  edge"),
             located("node 'shelf' already has a task"), at=("shelf uv", 2))]),
    Entry("compiler/checker.py", "f'unknown service {item.service!r}'", [
        Case(edit("task shelf uv", "task shelf uvc"), located("unknown service 'uvc'"),
             at="shelf uvc"),
        Case(BASE + 'rewards "r" { uvc.L1 : 1; }\n', located("unknown service 'uvc'"),
             at="uvc.")],
        sites=2, doc="A task or a reward structure names a service that is not declared."),
    Entry("compiler/checker.py", "f'edge from {item.source!r} to itself'", [
        Case(edit("edge base -- shelf", "edge base -- base"),
             located("edge from 'base' to itself"), at="base -- base")]),
    Entry("compiler/checker.py", "f'more than one edge from {nodes[pair[0]].name!r} to "
                                 "{nodes[pair[1]].name!r}'", [
        Case(edit("  edge base -- shelf : 10 s;", "  edge base -- shelf : 10 s;\n"
                  "  edge base -> shelf : 20 s;"),
             located("more than one edge from 'base' to 'shelf'"), at="base -> shelf")],
        doc="Two edges join the same pair in the same direction (an undirected edge counts "
            "both ways); put both travel times in one distribution instead."),
    # ---- planner and reward structures -------------------------------------------------------
    Entry("compiler/checker.py",
          "f'second planner block (the first is at {planners[0].pos})'", [
              Case(BASE + "planner { model = I-AD-FN; }\nplanner { model = I-ST-FN; }\n",
                   located("second planner block (the first is at {dir}/m.uvm:13:19)"),
                   at="I-ST-FN")]),
    Entry("compiler/checker.py", "str(err)", [
        Case(BASE + "planner { model = I-XX-FN; }\n",
             located("unknown model variant 'I-XX-FN': expected SERVICE-DIFFICULTY-NAVIGATION "
                     "with SERVICE in I, S; DIFFICULTY in AD, ST, ND; NAVIGATION in FN, TSP "
                     "(e.g. I-AD-FN)"), at="I-XX-FN")],
        doc="The planner block names a variant that does not exist."),
    Entry("compiler/checker.py", "f'duplicate reward structure {decl.name!r}'", [
        Case(BASE + 'rewards "reward" { uv.L1 : 1; }\n',
             located("duplicate reward structure 'reward'"), at='"reward"')],
        doc='Reward structure names must be unique; "reward" (the level rewards) always '
            "exists."),
    Entry("compiler/checker.py", "f'service {item.service!r} has no level {item.level!r}'", [
        Case(BASE + 'rewards "r" { uv.L9 : 1; }\n',
             located("service 'uv' has no level 'L9'"), at="uv.L9")]),
    Entry("compiler/checker.py", "f'negative reward {value:g}'", [
        Case(BASE + 'rewards "r" { uv.L1 : -2; }\n', located("negative reward -2"), at="-2")]),
    Entry("compiler/checker.py", "f'the rewards of {name!r} add up to {total:g} over all tasks, "
                                 "more than {MAX_REWARD_TOTAL:g}'", [
        Case(edit("reward 10", "reward 1e301"),
             located("the rewards of 'reward' add up to 1e+301 over all tasks, more than 1e+300"),
             at="uv {"),
        Case(BASE + 'rewards "r" { uv.L1 : 1e301; }\n',
             located("the rewards of 'r' add up to 1e+301 over all tasks, more than 1e+300"),
             at='"r"')],
        doc="Every reward of a structure, over all tasks, must add up to at most 1e300; the "
            "location is the reward structure, or for the level rewards the service."),
    # ---- labels and properties ----------------------------------------------------------------
    Entry("compiler/checker.py", "f'duplicate label {decl.name!r}'", [
        Case(BASE + 'label "x" = true;\nlabel "x" = false;\n', located("duplicate label 'x'"),
             at=('"x"', 2)),
        Case(BASE + 'label "end" = true;\n', located("duplicate label 'end'"), at='"end"')],
        doc='Label names must be unique; "end" is built in.'),
    Entry("compiler/checker.py", "f'duplicate property {decl.name!r}'", [
        Case(BASE + 'property "p" = Pmax=? [ F "end" ];\nproperty "p" = Pmin=? [ F "end" ];\n',
             located("duplicate property 'p'"), at=('"p"', 2))]),
    Entry("compiler/checker.py",
          "f\"unknown reward structure {reward!r} (known: {', '.join(sorted(rewards))})\"", [
              Case(BASE + 'property "p" = R{"time"}max=? [ F "end" ];\n',
                   located("unknown reward structure 'time' (known: reward)"), at="R{")]),
    Entry("compiler/checker.py", "'a reward structure name goes with R, not P'", [
        Case(BASE + 'property "p" = P{"reward"}max=? [ F "end" ];\n',
             located("a reward structure name goes with R, not P"), at="P{")]),
    Entry("compiler/checker.py", "f'unknown label {name!r}'", [
        Case(BASE + 'property "p" = Pmax=? [ F "done" ];\n', located("unknown label 'done'"),
             at='"done"'),
        Case(BASE, "<property 1>:1:12: unknown label 'nope'",
             args=("--horizon", "1min", "-p", 'Pmax=? [ F "nope" ]'))]),
    Entry("compiler/checker.py", "f'label {name!r} is defined in terms of itself'", [
        Case(BASE + 'label "a" = "b";\nlabel "b" = !"a";\n',
             located("label 'a' is defined in terms of itself"), at=('"a"', 2))]),
    Entry("compiler/checker.py", "f'unknown node {expr.node!r}'", [
        Case(BASE + 'label "x" = at dock;\n', located("unknown node 'dock'"), at="dock"),
        Case(BASE + 'label "x" = level dock >= 1;\n', located("unknown node 'dock'"),
             at="level dock")],
        sites=2, doc="`at NODE` or `level NODE ...` in a label names no declared node."),
    Entry("compiler/checker.py", "f'node {expr.node!r} has no task, so no level'", [
        Case(BASE + 'label "x" = level base >= 1;\n',
             located("node 'base' has no task, so no level"), at="level base")]),
    Entry("compiler/checker.py", "f'level {level} is above the top level {service.max_level} "
                                 "of service {service.name!r}'", [
        Case(BASE + 'label "x" = all levels >= 2;\n',
             located("level 2 is above the top level 1 of service 'uv'"), at="all levels")]),
    Entry("compiler/checker.py", "f'service {service.name!r} has no level {expr.level!r}'", [
        Case(BASE + 'label "x" = level shelf >= L9;\n',
             located("service 'uv' has no level 'L9'"), at="level shelf")]),
    Entry("compiler/checker.py", "f'formula nested too deeply: more than {MAX_FORMULA_DEPTH} "
                                 "operators and labels inside each other'", [
        Case(BASE + 'label "a0" = true;\n' + NOT_CHAIN,
             located("formula nested too deeply: more than 200 operators and labels inside "
                     "each other"), at='!"a199"'),
        Case(BASE + NOT_CHAIN_REVERSED + 'label "a0" = true;\n',
             located("formula nested too deeply: more than 200 operators and labels inside "
                     "each other"), at='!"a158"')],
        sites=2, doc="A label or property more than 200 deep once the labels it uses are "
                     "written out (the depth of the formula, or of resolving the labels it "
                     "uses)."),
    Entry("compiler/checker.py", "f'formula too large: {size:,} operators and atoms once the "
                                 "labels it uses are written out (at most "
                                 "{MAX_FORMULA_SIZE:,})'", [
        Case(BASE + DOUBLING,
             located("formula too large: 16,383 operators and atoms once the labels it uses "
                     "are written out (at most 10,000)"), at='"b12" | "b12"')],
        doc="A label or property of more than 10,000 operators and atoms written out: labels "
            "that use each other twice double in size."),
    # ---- planning models (compiler/build.py, labels.py, tour.py, spaces/prism_fixed_tour.py) --
    Entry("compiler/build.py", "f\"model variant {variant} is not yet supported (supported: "
                               "{', '.join(sorted(SUPPORTED))})\"", [
        Case(BASE + "planner { model = I-ST-FN; }\n",
             located("model variant I-ST-FN is not yet supported (supported: I-AD-FN)"),
             at="I-ST-FN", api=_api_unsupported_variant)],
        doc="Every variant is supported today; the message exists for variants still to "
            "come (shown with the supported set reduced to I-AD-FN)."),
    Entry("compiler/build.py", "f\"service {service.name!r} has no durations for "
                               "{', '.join(missing)}, which {variant} needs\"", [
        Case(edit("0 -> 1", "0 -> 1 { easy: {5 s: 1}; hard: {5 s: 1}; }\n  duration 1 -> 2",
                  TWO_LEVELS.replace("loglinear (1, 2)", "0 -> 1")),
             "{dir}/m.uvm:3:9: service 'uv' has no durations for 0 -> 2, which S-ST-FN needs",
             args=("--horizon", "1min", "--model", "S-ST-FN"))],
        doc="Single service (S-...) jumps from any level to any higher one, so it needs "
            "every `duration L -> L'` block (or a log-linear block)."),
    Entry("compiler/build.py", "'the horizon must not be negative'", [
        Case(BASE, "the horizon must not be negative", api=_api_negative_horizon)],
        doc="Python API only: `build` with a negative number of steps."),
    Entry("compiler/labels.py", "'this planning model does not keep the level of every "
                                "location; a label over all levels needs a free-navigation "
                                "model'", [
        Case(BASE, "this planning model does not keep the level of every location; a label "
             "over all levels needs a free-navigation model", api=_api_levels_unknown),
        Case(BASE, cli("this planning model does not keep the level of every location; a "
                       "label over all levels needs a free-navigation model"),
             command="policy", args=("--horizon", "1min", "--model", "I-ST-TSP", "-p",
                                     "Pmax=? [ F all levels >= 1 ]", "--out", "@p.csv"))],
        doc="A TSP model keeps only the current stop's level, so it cannot answer a query "
            "over the levels of all locations: it has no optimal policy to write (`uvcheck "
            "check` prints such a property, the model's own or a `-p` query, as n/a with "
            "this reason and answers the others)."),
    Entry("compiler/tour.py", "f'task node {mission.nodes[node].name!r} is not reachable from "
                              "the start node; a TSP tour needs every task reachable'", [
        Case(edit("edge base -- shelf", "edge shelf -> base"),
             located("task node 'shelf' is not reachable from the start node; a TSP tour "
                     "needs every task reachable"), at="shelf uv",
             args=("--horizon", "1min", "--model", "I-ST-TSP"))],
        doc="TSP models visit every task: each must be reachable from the start node. The "
            "location is the task."),
    Entry("compiler/tour.py", "\"no visiting order of the task locations exists along the "
                              "map's directed edges; a TSP tour needs a path from each stop "
                              "to the next\"", [
        Case(edit("  edge base -- shelf : 10 s;",
                  "  node b; task b uv difficulty {easy: 1};\n"
                  "  edge base -> shelf : 10 s; edge base -> b : 10 s;"),
             cli("no visiting order of the task locations exists along the map's directed "
                 "edges; a TSP tour needs a path from each stop to the next"),
             args=("--horizon", "1min", "--model", "I-ST-TSP"))],
        doc="The directed edges allow no order that visits every task (here: two dead ends)."),
    # ---- memory (src/uvcheck/resources.py, compiler/guard.py) ---------------------------------
    Entry("src/uvcheck/resources.py", "f'memory budget {text!r} is not a size: expected e.g. 4GB, "
                                "512MB'", [
        Case(BASE, cli("memory budget 'lots' is not a size: expected e.g. 4GB, 512MB"),
             args=("--horizon", "1min", "--max-memory", "lots"))]),
    Entry("src/uvcheck/resources.py", "f'memory budget {text!r} is {value:,.10g} bytes, too small "
                                "a budget (at least 1 MB): give a unit, e.g. {example}'", [
        Case(BASE, cli("memory budget '8' is 8 bytes, too small a budget (at least 1 MB): give "
                       "a unit, e.g. 8GB"), args=("--horizon", "1min", "--max-memory", "8")),
        Case(BASE, cli("memory budget '0.5B' is 0.5 bytes, too small a budget (at least 1 MB): "
                       "give a unit, e.g. 0.5GB"),
             args=("--horizon", "1min", "--max-memory", "0.5B"))],
        doc="A budget in bytes (a bare number, or B) under 1 MB, or under one byte in any "
            "unit: most likely a unit forgotten."),
    Entry("src/uvcheck/resources.py", "f'memory budget {text!r} must be positive'", [
        Case(BASE, cli("memory budget '0GB' must be positive"),
             args=("--horizon", "1min", "--max-memory", "0GB"))]),
    Entry("src/uvcheck/resources.py", "'out of memory: the job needs more memory than the machine "
                                "gave it; give a smaller --max-memory to stop at an estimate "
                                "first, or try a shorter horizon or a simpler planning model "
                                "(e.g. I-ST-TSP)'", [
        Case(BASE, "out of memory: the job needs more memory than the machine gave it; give a "
             "smaller --max-memory to stop at an estimate first, or try a shorter horizon or a "
             "simpler planning model (e.g. I-ST-TSP)", api=_api_out_of_memory)],
        doc="A job ran out of memory all the same (the guard's estimates are estimates): "
            "every command turns the MemoryError into this line, exit code 2 (shown here "
            "from the Python API)."),
    Entry("compiler/guard.py", "f'{variant} at {horizon_steps} steps needs {need_text}, "
                                "more than the memory budget of {budget_given} "
                                "(--max-memory){hint}'", [
        Case(None, cli("I-AD-FN at 120 steps needs about 0.27 GB, more than the memory budget "
                       "of 0.10 GB (--max-memory); a simpler model that fits: I-ND-FN (about "
                       "83 MB), I-AD-TSP (under 1 MB), I-ST-TSP (under 1 MB); --engine bounded "
                       "gives a certified interval on the I-AD-FN optimum"),
             args=("--horizon", "10min", "--max-memory", "100MB", "--layout", "dense"),
             files={"m.uvm": "SHIPPED uv_tiny.uvm", "uv_tiny_service.uvm":
                    "SHIPPED uv_tiny_service.uvm"})],
        doc="The model would not fit in the memory budget (default 70% of the memory "
            "available): the estimate, and simpler planning models that fit."),
    Entry("compiler/guard.py", "f\"the multi-objective query's sweeps need {need_text} with "
                                "the model in one process, more than the memory budget of "
                                "{budget_given} ({parameter('max_memory')}): shorten the "
                                "horizon or give a larger budget\"", [
        Case(BASE, "the multi-objective query's sweeps need about 3 kB with the model in one "
                   "process, more than the memory budget of 1 kB (max_memory=): shorten the "
                   "horizon or give a larger budget", api=_api_workers_budget)],
        doc="The worker processes of a multi(...) query each sweep in their own scratch "
            "(value layers, decision table, policies); where not even one fits beside the "
            "model, the query stops here. Python API here "
            "(`compiler.guard.guard_workers(mdp, 1, 1000)`); where the budget holds some "
            "workers but not as many as asked (`--workers N`), the query runs in those that "
            "fit, with a note on stderr, and gives the same answer."),
    Entry("compiler/spaces/reachable.py", "message + (hint(fits) if hint else '')", [
        Case(None, cli("I-AD-FN at 120 steps: the exploration met 59,543 reachable "
                       "configurations by step 104, which need about 61 MB, more than the "
                       "memory budget of 60 MB (--max-memory); a simpler model that fits: "
                       "I-AD-TSP (under 1 MB), I-ST-TSP (under 1 MB), S-ST-TSP (under 1 MB); or "
                       "a horizon of at most 103 steps (515 s); --engine bounded gives a certified "
                       "interval on the I-AD-FN optimum"),
             args=("--horizon", "10min", "--max-memory", "60MB"),
             files={"m.uvm": "SHIPPED uv_tiny.uvm", "uv_tiny_service.uvm":
                    "SHIPPED uv_tiny_service.uvm"})],
        doc="The reachable layout (free navigation, the default) watches its exploration of "
            "the configurations the horizon reaches and stops as soon as those met so far "
            "would not fit: the count so far, the estimate, simpler models that fit (by the "
            "dense estimate) and the longest horizon whose configurations fit."),
    Entry("compiler/build.py", "f\"layout {layout!r} is not one of {', '.join(LAYOUTS)}\"", [
        Case(BASE, "layout 'sparse' is not one of dense, reachable, auto",
             api=_api_unknown_layout)],
        doc="Python API only: `build` (or `check`) with a layout other than dense, reachable "
            "or auto; the command line offers only those."),
    Entry("compiler/build.py", "f\"layout 'reachable' is for free-navigation models; {variant} "
                               "follows a fixed tour and has only the dense layout\"", [
        Case(BASE, cli("layout 'reachable' is for free-navigation models; I-ST-TSP follows a "
                       "fixed tour and has only the dense layout"),
             args=("--horizon", "1min", "--model", "I-ST-TSP", "--layout", "reachable"))],
        doc="The fixed-tour (TSP) models number every (stop, level, difficulty): `--layout "
            "dense` and `auto` give that layout, `--layout reachable` is refused."),
    # ---- the command line (src/uvcheck/api.py) --------------------------------------------------
    Entry("src/uvcheck/api.py", "f'horizon {text!r} is not a time: expected a number with an "
                            "optional unit s, min or h (e.g. 10min)'", [
        Case(BASE, cli("horizon 'ten' is not a time: expected a number with an optional unit "
                       "s, min or h (e.g. 10min)"), args=("--horizon", "ten")),
        Case(BASE, cli("horizon '5 parsecs' is not a time: expected a number with an optional "
                       "unit s, min or h (e.g. 10min)"), args=("--horizon", "5 parsecs")),
        Case(BASE, cli("horizon '-5min' is not a time: expected a number with an optional "
                       "unit s, min or h (e.g. 10min)"), args=("--horizon", "-5min"))]),
    Entry("src/uvcheck/api.py", "f'horizon {text!r} must be a positive time'", [
        Case(BASE, cli("horizon '0' must be a positive time"), args=("--horizon", "0")),
        Case(BASE, cli("horizon '1e400h' must be a positive time"), args=("--horizon", "1e400h"))]),
    Entry("src/uvcheck/api.py", 'f"no horizon: give {parameter(\'horizon\', \'T\')}, '
                                "{parameter('alpha', 'A1,A2,...')} or 'horizon = T;' in the "
                                'model header"', [
        Case(edit(" horizon = 30 s;", ""), cli("no horizon: give --horizon T, --alpha A1,A2,... "
                                               "or 'horizon = T;' in the model header"),
             args=())]),
    Entry("src/uvcheck/api.py", "str(err)", [
        Case(BASE, cli("unknown model variant 'X-Y-Z': expected SERVICE-DIFFICULTY-NAVIGATION "
                       "with SERVICE in I, S; DIFFICULTY in AD, ST, ND; NAVIGATION in FN, TSP "
                       "(e.g. I-AD-FN)"), args=("--horizon", "1min", "--model", "X-Y-Z"))],
        doc="`--model` names a variant that does not exist."),
    Entry("src/uvcheck/api.py", "f'{steps:,} time steps is more than {MAX_HORIZON_STEPS:,}: "
                            "shorten the horizon or take a longer time_step'", [
        Case(BASE, cli("2,000,000 time steps is more than 1,000,000: shorten the horizon or "
                       "take a longer time_step"), args=("--horizon", "1e7")),
        Case(BASE, cli("2,000,000,000 time steps is more than 1,000,000: shorten the horizon "
                       "or take a longer time_step"), args=("--horizon", "1e10"))],
        doc="A horizon (or the time bound of an alpha, or a policy file's) of more than 10^6 "
            "time steps (here 10^7 s of 5 s steps), refused before any estimate of the "
            "memory: the model might fit in memory but take hours to solve."),
    Entry("src/uvcheck/api.py", 'f"{parameter(\'workers\')} must be a whole number, at least 1, '
                                'not {workers!r}"', [
        Case(BASE, cli("--workers must be a whole number, at least 1, not 0"),
             args=("--horizon", "1min", "--workers", "0")),
        Case(BASE, cli("--workers must be a whole number, at least 1, not -1"),
             command="policy", args=("--horizon", "1min", "--out", "@p.csv", "--workers", "-1"))],
        doc="`--workers N` (check, policy) sets the worker processes a multi(...) query's "
            "sweeps run in; the Python API takes `workers=` (an int, not a bool or float)."),
    Entry("src/uvcheck/api.py", 'f"give either a horizon ({parameter(\'horizon\')}) or alpha '
                                '({parameter(\'alpha\')}), not both"', [
        Case(BASE, cli("give either a horizon (--horizon) or alpha (--alpha), not both"),
             args=("--horizon", "1min", "--alpha", "1"))]),
    Entry("src/uvcheck/api.py", "f'alpha {alpha!r} gives a time bound of 0 s'", [
        Case(edit("  task shelf uv difficulty {easy: 0.5, hard: 0.5};\n", ""),
             "alpha () gives a time bound of 0 s", api=_api_zero_alpha)],
        doc="Python API only: an empty alpha for a map without tasks (on the command line an "
            "empty alpha is refused earlier)."),
    # ---- alpha: the time bound from fractions of locations per level (src/uvcheck/alpha.py) -----
    Entry("src/uvcheck/alpha.py", "f'alpha {text!r} is not a list of fractions: expected e.g. "
                               "1,0,0 or 0.5,0.5,0'", [
        Case(BASE, cli("alpha 'half' is not a list of fractions: expected e.g. 1,0,0 or "
                       "0.5,0.5,0"), args=("--alpha", "half"))]),
    Entry("src/uvcheck/alpha.py", "f'alpha {text!r}: every fraction must be between 0 and 1'", [
        Case(BASE, cli("alpha '2': every fraction must be between 0 and 1"),
             args=("--alpha", "2"))]),
    Entry("src/uvcheck/alpha.py", "f'alpha {text!r}: the fractions sum to {sum(values):g}, more "
                               "than 1'", [
        Case(TWO_LEVELS, cli("alpha '0.6,0.6': the fractions sum to 1.2, more than 1"),
             args=("--alpha", "0.6,0.6"))]),
    Entry("src/uvcheck/alpha.py", "f'alpha gives a fraction for level {len(alpha)} but the "
                               "services have at most {top} levels'", [
        Case(BASE, cli("alpha gives a fraction for level 2 but the services have at most 1 "
                       "levels"), args=("--alpha", "0,1"))],
        doc="A positive fraction for a level no service has (trailing zeros are fine)."),
    Entry("src/uvcheck/alpha.py", "_too_few_fractions(mission, alpha, top)", [
        Case(TWO_LEVELS, cli("alpha 1 gives 1 fraction but the service uv has 2 levels (L1, "
                             "L2): give one fraction per level, e.g. 1,0"),
             args=("--alpha", "1"))],
        doc="Fewer fractions than the deepest service has levels (`--alpha 1,0` on a "
            "three-level service): a level left out is more likely a slip than a 0 meant."),
    # ---- writing and exact mode (src/uvcheck/files.py, engine/exact.py) -------------------------
    Entry("src/uvcheck/files.py", "f'cannot write {err.filename or path}: {err.strerror}'", [
        Case(BASE, cli("cannot write {dir}/f.txt/sub: Not a directory"),
             args=("--horizon", "1min", "--export-prism", "@f.txt/sub/out.prism"),
             files={"f.txt": "not a folder\n"}),
        Case(BASE, cli("cannot write {dir}/f.txt/sub: Not a directory"), command="policy",
             args=("--out", "@f.txt/sub/p.csv"), files={"f.txt": "not a folder\n"})],
        doc="`--export-prism` (or `--out`, `--policy-out`, `--histogram`) names a file that "
            "cannot be written (here its folder would be inside a file)."),
    Entry("src/uvcheck/files.py", "f'cannot write {path}: another output of the command goes "
                                  "there too ({other}); give each output its own name'", [
        Case(BASE, cli("cannot write {dir}/m.props: another output of the command goes there "
                       "too ({dir}/m.props); give each output its own name"),
             args=("--horizon", "1min", "--export-prism", "@m.props")),
        Case(BASE, cli("cannot write {dir}/a.csv: another output of the command goes there "
                       "too ({dir}/a.csv); give each output its own name"),
             args=("--horizon", "1min", "--export-prism", "@a.csv", "--curve", "@a.csv"))],
        doc="Two outputs of one command name one file (also by another spelling of its path): "
            "the second would replace the first. Nothing is written."),
    Entry("src/uvcheck/files.py", "f'cannot write {path}: it is the input {same}; give the "
                                  "output another name'", [
        Case(BASE, cli("cannot write {dir}/m.uvm: it is the input {dir}/m.uvm; give the "
                       "output another name"),
             args=("--horizon", "1min", "--export-prism", "@m.uvm")),
        Case(BASE, cli("cannot write {dir}/m.uvm: it is the input {dir}/m.uvm; give the "
                       "output another name"),
             args=("--horizon", "1min", "--export-explicit", "drn", "@m.uvm")),
        Case(BASE, cli("cannot write {dir}/p.csv: it is the input {dir}/p.csv; give the "
                       "output another name"), command="simulate",
             args=("--policy", "@p.csv", "--runs", "5", "--policy-out", "@p.csv"),
             prepare=_policy())],
        doc="An output names a file the command reads: the model, an include, a policy file, "
            "a map, a log (also through a symlink, a hard link or another spelling of its "
            "path). Nothing is written, and the input is kept."),
    Entry("src/uvcheck/files.py", "f'cannot write {path}: it is {kind}, not a regular file'", [
        Case(BASE, cli("cannot write {dir}/null: it is a character device, not a regular file"),
             args=("--horizon", "1min", "--export-prism", "@null"),
             prepare=_symlink("null", "/dev/null"))],
        doc="An output names a device, a named pipe or a folder: outputs are written to a "
            "temporary file and renamed over the target, which would replace the device "
            "(`/dev/null` itself, run as root) by a regular file."),
    Entry("engine/exact.py", "f'exact mode: more than {max_pairs:,} (configuration, time) "
                             "pairs are reachable; it is for small models: use the float "
                             "engine (the default) or a shorter horizon'", [
        Case(BASE, cli("exact mode: more than 200,000 (configuration, time) pairs are "
                       "reachable; it is for small models: use the float engine (the default) "
                       "or a shorter horizon"), args=("--horizon", "150h", "--exact"),
             slow=True)],
        doc="`--exact` (rational arithmetic) is for small models: at most 200,000 "
            "(configuration, time) pairs."),
    # ---- simulate and policy files (src/uvcheck/api.py, src/uvcheck/execution/world.py,
    #      src/uvcheck/execution/controllers.py) -------------------------------------
    Entry("src/uvcheck/api.py", 'f"{parameter(\'target_level\')} is the baseline\'s: add '
                                '{parameter(\'baseline\', True)}"', [
        Case(BASE, cli("--target-level is the baseline's: add --baseline"), command="simulate",
             args=("--target-level", "1")),
        Case(BASE, "target_level= is the baseline's: add baseline=True",
             api=_api_target_level_without_baseline)],
        doc="The Python API names its parameters (`target_level=`); the command line the "
            "flags (`--target-level`)."),
    Entry("src/uvcheck/api.py", 'f"{parameter(\'runs\')} must be at least 1"', [
        Case(BASE, cli("--runs must be at least 1"), command="simulate", args=("--runs", "0"))]),
    Entry("src/uvcheck/api.py", 'f"{parameter(\'runs\', f\'{runs:,}\')} is more than '
                                '{MAX_RUNS:,}: run the simulation several times with different '
                                'seeds instead"', [
        Case(BASE, cli("--runs 10,000,000,000 is more than 10,000,000: run the simulation "
                       "several times with different seeds instead"), command="simulate",
             args=("--runs", "10000000000"))],
        doc="The executions advance together, so their memory grows with --runs; beyond "
            "10^7 (hours of simulating) run several simulations with different seeds."),
    Entry("src/uvcheck/api.py", 'f"{parameter(\'seed\')} must be a non-negative integer, not '
                                '{seed}"', [
        Case(BASE, cli("--seed must be a non-negative integer, not -1"), command="simulate",
             args=("--seed", "-1", "--runs", "5"))]),
    Entry("src/uvcheck/api.py", 'f"{runs:,} runs need {need_text}, more than the memory budget '
                                "of {budget_given} ({parameter('max_memory')}): give fewer "
                                '{parameter(\'runs\')} and repeat with other seeds"', [
        Case(BASE, cli("1,000,000 runs need about 1.60 GB, more than the memory budget of "
                       "1.00 GB (--max-memory): give fewer --runs and repeat with other seeds"),
             command="simulate", args=("--runs", "1000000", "--max-memory", "1GB"))],
        doc="The executions of a simulation advance together: their state and each round's "
            "temporaries (about 64 bytes per task location and execution, and 1.5 kB more) "
            "must fit in the memory budget. The draws of a round interleave the executions, "
            "so splitting them into chunks would change the numbers of a seed."),
    Entry("src/uvcheck/api.py", 'f"{parameter(\'baseline\', True)} runs the rule-based '
                                "baseline: it takes no {parameter('variant')} or "
                                '{parameter(\'policy_file\')}"', [
        Case(BASE, cli("--baseline runs the rule-based baseline: it takes no --model or "
                       "--policy"), command="simulate",
             args=("--baseline", "--model", "I-AD-FN"))]),
    Entry("src/uvcheck/api.py", 'f"{parameter(\'policy_file\')} gives the policy (and its '
                                'model): drop {parameter(\'variant\')}"', [
        Case(BASE, cli("--policy gives the policy (and its model): drop --model"),
             command="simulate", args=("--policy", "@p.csv", "--model", "I-AD-FN"),
             prepare=_policy())]),
    Entry("src/uvcheck/cli.py", "f\"{parameter(used[0])} needs {parameter('engine', "
                                "'bounded')}\"", [
        Case(BASE, cli("--gap needs --engine bounded"), command="check",
             args=("--horizon", "1min", "--gap", "1%")),
        Case(BASE, cli("--states needs --engine bounded"), command="check",
             args=("--horizon", "1min", "--states", "10")),
        Case(BASE, cli("--time-limit needs --engine bounded"), command="policy",
             args=("--horizon", "1min", "--out", "@p.csv", "--time-limit", "1min"))]),
    Entry("src/uvcheck/cli.py", "'--policy-out needs a policy; the receding-horizon search "
                                "re-plans at every decision instead'", [
        Case(BASE, cli("--policy-out needs a policy; the receding-horizon search re-plans at "
                       "every decision instead"),
             command="simulate", args=("--receding", "5", "--policy-out", "@out.csv"))]),
    Entry("src/uvcheck/api.py", "f\"{parameter('receding', receding)} must be at least 1 "
                                "state\"", [
        Case(BASE, cli("--receding 0 must be at least 1 state"), command="simulate",
             args=("--receding", "0"))]),
    Entry("src/uvcheck/api.py", "f\"{parameter('receding')} runs the bounded engine's search "
                                "in the I-AD-FN world: it takes no {parameter(given[0])}\"", [
        Case(BASE, cli("--receding runs the bounded engine's search in the I-AD-FN world: it "
                       "takes no --baseline"), command="simulate",
             args=("--receding", "5", "--baseline")),
        Case(BASE, cli("--receding runs the bounded engine's search in the I-AD-FN world: it "
                       "takes no --world"), command="simulate",
             args=("--receding", "5", "--world", "I-AD-FN"))]),
    Entry("src/uvcheck/cli.py", "'--policy-out needs a policy; the baseline has none'", [
        Case(BASE, cli("--policy-out needs a policy; the baseline has none"),
             command="simulate", args=("--baseline", "--policy-out", "@out.csv"))]),
    Entry(RUNTIME + "world.py", "f'the world model must be a free-navigation model (e.g. "
                               "I-AD-FN), not {variant}: the world is the map as the robot "
                               "meets it'", [
        Case(BASE, cli("the world model must be a free-navigation model (e.g. I-AD-FN), not "
                       "I-ST-TSP: the world is the map as the robot meets it"),
             command="simulate", args=("--world", "I-ST-TSP", "--runs", "5"))]),
    Entry(RUNTIME + "controllers.py", "f'a {pv} policy needs the difficulty, which the {wv} "
                                     "world does not observe'", [
        Case(BASE, cli("a I-AD-FN policy needs the difficulty, which the I-ND-FN world does "
                       "not observe"), command="simulate",
             args=("--model", "I-AD-FN", "--world", "I-ND-FN", "--runs", "5"))]),
    Entry(RUNTIME + "controllers.py", "f'an incremental policy ({pv}) cannot run in a "
                                     "single-service world ({wv}): it would serve twice in one "
                                     "visit'", [
        Case(BASE, cli("an incremental policy (I-AD-FN) cannot run in a single-service world "
                       "(S-ST-FN): it would serve twice in one visit"), command="simulate",
             args=("--model", "I-AD-FN", "--world", "S-ST-FN", "--runs", "5"))]),
    Entry(RUNTIME + "controllers.py", "f'the target level must be between 1 and {top}, not "
                                     "{target_level}'", [
        Case(BASE, cli("the target level must be between 1 and 1, not 5"), command="simulate",
             args=("--baseline", "--target-level", "5", "--runs", "5"))]),
    Entry(RUNTIME + "policy_file.py", "f'unknown policy format {fmt!r}: expected csv or json'", [
        Case(BASE, "unknown policy format 'xml': expected csv or json", api=_api_policy_format)],
        doc="Python API only: `policy_text` with a format other than csv or json."),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: no valid 'variant' in the policy file\"", [
        Case(BASE, cli("{dir}/p.csv: no valid 'variant' in the policy file"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=lambda t: t.replace("# variant: I-AD-FN", "# variant: X")))]),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: no valid 'horizon_steps' in the policy "
                                     "file\"", [
        Case(BASE, cli("{dir}/p.csv: no valid 'horizon_steps' in the policy file"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=lambda t: t.replace("# horizon_steps: 6",
                                                      "# horizon_steps: six"))),
        Case(BASE, cli("{dir}/p.json: no valid 'horizon_steps' in the policy file"),
             command="simulate", args=("--policy", "@p.json", "--runs", "5"),
             prepare=_policy("p.json", edit=lambda t: t.replace('"horizon_steps": 6',
                                                                '"horizon_steps": 1e400')))],
        doc="The number of steps is missing, negative, a fraction or not a number (here "
            "`six`, and 1e400 in JSON)."),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: the policy is for model "
                                     "{self.meta['model']!r}, not {mission.name!r}\"", [
        Case(BASE, cli("{dir}/p.csv: the policy is for model 'other', not 'm'"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=lambda t: t.replace("# model: m\n", "# model: other\n")))]),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: expected the columns {','.join(expected)}, "
                                     "found {','.join(self.columns)}\"", [
        Case(BASE, cli("{dir}/p.csv: expected the columns tau,node,level.shelf,difficulty,action, "
                       "found tau,node,level.shelf,action"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=lambda t: t.replace("level.shelf,difficulty,action",
                                                      "level.shelf,action")))]),
    Entry(RUNTIME + "policy_file.py", "f'{self.path}: the policy file has no rows'", [
        Case(BASE, cli("{dir}/p.csv: the policy file has no rows"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=_rows(lambda rows: [])))]),
    Entry(RUNTIME + "policy_file.py", "f'{self.path}: {where} does not describe a state of "
                                     "{compiled.variant} ({reason})'", [
        Case(BASE, cli("{dir}/p.csv: row 1 does not describe a state of I-AD-FN ('dock')"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=_rows(lambda rows: [rows[0].replace("base", "dock", 1)]
                                        + rows[1:]))),
        Case(BASE, cli("{dir}/p.csv: row 2 does not describe a state of I-AD-FN (tau '2.5' is "
                       "not a whole number)"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=_rows(lambda rows: rows[:1] + ["2.5" + rows[1][1:]]
                                        + rows[2:]))),
        Case(BASE, cli("{dir}/p.csv: row 1 does not describe a state of I-AD-FN (a number out "
                       "of range)"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=_rows(lambda rows: [rows[0].replace(",0,", "," + "9" * 30
                                                                      + ",", 1)] + rows[1:])))],
        doc="A row names a node, difficulty or level the planning model does not have, or "
            "its tau is not a whole number, or a number is too large; the row is counted "
            "from the first row after the columns."),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: row {i + 1} does not have the "
                                     "{len(self.columns)} fields of the columns "
                                     "({','.join(self.columns)})\"", [
        Case(BASE, cli("{dir}/p.csv: row 2 does not have the 5 fields of the columns "
                       "(tau,node,level.shelf,difficulty,action)"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=_rows(lambda rows: rows[:1] + [rows[1].rsplit(",", 1)[0]]
                                        + rows[2:])))],
        doc="A row with a field missing (or one too many, or in JSON a row that is not a "
            "list)."),
    Entry(RUNTIME + "policy_file.py", "f'{self.path}: row {i + 1}: {cell!r:.40} is neither a "
                                     "name nor a whole number'", [
        Case(BASE, cli("{dir}/p.json: row 2: 2.5 is neither a name nor a whole number"),
             command="simulate", args=("--policy", "@p.json", "--runs", "5"),
             prepare=_policy("p.json", edit=lambda t: t.replace('[2, "shelf"', '[2.5, "shelf"',
                                                                1)))],
        doc="A JSON policy row holds a fraction, true/false, a list or an object, or a whole "
            "number beyond 10^18 (shown to 40 characters)."),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: the policy's value {value!r} is not a "
                                     "finite number\"", [
        Case(BASE, cli("{dir}/p.csv: the policy's value 'nan' is not a finite number"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=lambda t: t.replace("# value: 7.5", "# value: nan")))],
        doc="The policy's own optimal value, when the file gives one, is a finite number "
            "(so that `--json` never prints NaN)."),
    Entry(RUNTIME + "policy_file.py", "f'{path}: the key {key!r} is given twice'", [
        Case(BASE, cli("{dir}/p.csv: the key 'time_step_seconds' is given twice"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=lambda t: "# time_step_seconds: 10\n" + t)),
        Case(BASE, cli("{dir}/p.json: the key 'time_step_seconds' is given twice"),
             command="simulate", args=("--policy", "@p.json", "--runs", "5"),
             prepare=_policy("p.json", edit=lambda t: t.replace(
                 "{", '{"time_step_seconds": 10, ', 1)))],
        doc="A header line of a CSV policy file, or a key of a JSON object, comes twice: which "
            "value the file means is not known."),
    Entry(RUNTIME + "policy_file.py", "f'{self.path}: row {bad + 1} is not a state of "
                                     "{compiled.variant}'", [
        Case(BASE, cli("{dir}/p.csv: row 2 is not a state of I-AD-FN"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=_rows(lambda rows: rows[:1] + ["99" + rows[1][1:]]
                                        + rows[2:])))]),
    Entry(RUNTIME + "policy_file.py", "f'{self.path}: unknown action {err.args[0]!r}'", [
        Case(BASE, cli("{dir}/p.csv: unknown action 'dance'"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=_rows(lambda rows: [rows[0].rsplit(",", 1)[0] + ",dance"]
                                        + rows[1:])))]),
    Entry(RUNTIME + "policy_file.py", "f'{self.path}: rows {first} and {second} give one "
                                     "state two different actions'", [
        Case(BASE, cli("{dir}/p.csv: rows 1 and 2 give one state two different actions"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=_rows(lambda rows: rows[:1] + [rows[0].rsplit(",", 1)[0]
                                                                 + ",stop"] + rows[1:])))],
        doc="Two rows of a policy file for one (tau, state) name different actions: neither "
            "can be taken as the policy's."),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: the policy is for a time step of "
                                     "{shown} s, the model's is {mission.time_step:g} s\"", [
        Case(BASE, cli("{dir}/p.csv: the policy is for a time step of 10 s, the model's is "
                       "5 s"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=lambda text: text.replace("# time_step_seconds: 5.0",
                                                            "# time_step_seconds: 10.0")))],
        doc="The policy file records the time step of the model it was made for "
            "(`time_step_seconds`); its rows count time in those steps, so on a model of "
            "another time step every row would stand for another time."),
    Entry(RUNTIME + "policy_file.py", "f'{self.path}: row {bad + 1}: action "
                                     "{self.rows[bad][at]!r} is not available in that "
                                     "state'", [
        Case(BASE, cli("{dir}/p.csv: row 1: action 'serve shelf 0->1' is not available in "
                       "that state"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_policy(edit=_rows(lambda rows: [rows[0].rsplit(",", 1)[0]
                                                      + ",serve shelf 0->1"] + rows[1:]))),
        Case(BASE, cli("{dir}/p.csv: row 2: action 'serve shelf 0->1' is not available in "
                       "that state"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_searched(edit=_rows(lambda rows: rows + ["0,base,0,,stop",
                                                               "2,base,0,,serve shelf 0->1"])))],
        sites=2,
        doc="A planning model's policy, or a searched policy (`uvcheck policy --engine "
            "bounded`), names an action its state does not have."),
    Entry(RUNTIME + "policy_file.py", "f'{self.path}: a searched policy hands over to the "
                                     "I-AD-TSP policy or a section tour, not "
                                     "{fallback!r}'", [
        Case(BASE, cli("{dir}/p.csv: a searched policy hands over to the I-AD-TSP policy or "
                       "a section tour, not 'S-ST-TSP'"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_searched(edit=lambda text: re.sub("^# fallback: .*$",
                                                        "# fallback: S-ST-TSP", text,
                                                        flags=re.M)))]),
    Entry(RUNTIME + "policy_file.py", "f'{self.path}: a row does not describe a state and an "
                                     "action of the {world.variant} world ({err})'", [
        Case(BASE, cli("{dir}/p.csv: a row does not describe a state and an action of the "
                       "I-AD-FN world ('dock')"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_searched(edit=_rows(lambda rows: rows + ["0,dock,0,,stop"]))),
        Case(BASE, cli("{dir}/p.csv: a row does not describe a state and an action of the "
                       "I-AD-FN world (level '-1' is not a whole number at least 0)"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_searched(edit=_rows(lambda rows: rows + ["0,base,-1,,stop"])))]),
    Entry(RUNTIME + "policy_file.py", "f'cannot read the policy file {path}: {reason}'", [
        Case(BASE, cli("cannot read the policy file {dir}/missing.csv: No such file or "
                       "directory"), command="simulate",
             args=("--policy", "@missing.csv", "--runs", "5"))]),
    Entry(RUNTIME + "policy_file.py", "f'{path}: not a uvcheck policy file (JSON)'", [
        Case(BASE, cli("{dir}/p.json: not a uvcheck policy file (JSON)"), command="simulate",
             args=("--policy", "@p.json", "--runs", "5"), prepare=_write("p.json", "{}")),
        Case(BASE, cli("{dir}/p.json: not a uvcheck policy file (JSON)"), command="simulate",
             args=("--policy", "@p.json", "--runs", "5"),
             prepare=_write("p.json", '{"columns": ["tau"], "rows": 5}')),
        Case(BASE, cli("{dir}/p.json: not a uvcheck policy file (JSON)"), command="simulate",
             args=("--policy", "@p.json", "--runs", "5"),
             prepare=_write("p.json", "[" * 100_000))],
        doc="Not JSON, nested too deeply to read, or not an object with a list of column "
            "names and a list of rows."),
    Entry(RUNTIME + "policy_file.py", "f'{path}: not a uvcheck policy file (CSV: {err})'", [
        Case(BASE, cli("{dir}/p.csv: not a uvcheck policy file (CSV: field larger than field "
                       "limit (131072))"), command="simulate",
             args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_write("p.csv", "tau,node\n" + "x" * 200_000 + "\n"))],
        doc="A line the CSV reader refuses (here a field of more than 131,072 characters)."),
    Entry(RUNTIME + "policy_file.py", "f'{path}: not a uvcheck policy file (no header)'", [
        Case(BASE, cli("{dir}/p.csv: not a uvcheck policy file (no header)"), command="simulate",
             args=("--policy", "@p.csv", "--runs", "5"), prepare=_write("p.csv", "\n"))]),
    Entry(RUNTIME + "policy_file.py", "f\"{path}: not a uvcheck policy file (format "
                                     "{meta.get('format')!r})\"", [
        Case(BASE, cli("{dir}/p.csv: not a uvcheck policy file (format None)"),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_write("p.csv", "tau,node,action\n0,base,stop\n"))]),
    # ---- experiments and the general solver (src/uvcheck/experiments.py, engine/iterative.py) ----
    Entry("src/uvcheck/experiments.py", 'f"{parameter(\'runs\')} must be at least 2 (a '
                                        'standard deviation needs two)"', [
        Case(BASE, "runs= must be at least 2 (a standard deviation needs two)",
             api=_api_table1_one_run)],
        doc="`uvcheck experiment table1 --runs 1`: each cell reports a standard deviation."),
    Entry("src/uvcheck/experiments.py", "'--generated runs in this process: leave out "
                                        "--workers and --scheduler'", [
        Case(BASE, "--generated runs in this process: leave out --workers and --scheduler",
             api=_api_table1_generated_on_dask)],
        doc="`uvcheck experiment table1 --generated --workers 2`: the generated table's "
            "bounds and readings are not the shipped sweep's."),
    Entry("engine/iterative.py", "f'value iteration did not converge within {max_iterations} "
                                 "iterations (relative epsilon {epsilon:g}); is the target "
                                 "reached with probability 1?'", [
        Case(BASE, "value iteration did not converge within 500 iterations (relative epsilon "
             "1e-06); is the target reached with probability 1?", api=_api_no_convergence)],
        doc="Python API only: value iteration on an explicit MDP with cycles "
            "(`engine/iterative.py`) where a reward query's target is missed with positive "
            "probability (here: reward 1 forever)."),
    # ---- reading files: limits (src/uvcheck/reading.py, compiler/parser.py) ------------------
    Entry("src/uvcheck/reading.py",
          "f'is larger than {limit / MB:g} MB, the limit for {expected}'", [
        Case(None, "{dir}/m.uvm: is larger than 10 MB, the limit for a .uvm file",
             prepare=_sparse("m.uvm", 10_000_001)),
        Case('include "big.uvm";\n' + BASE, located("cannot include 'big.uvm': is larger than "
                                                    "10 MB, the limit for a .uvm file"),
             at="include", prepare=_sparse("big.uvm", 20_000_000)),
        Case(BASE, cli("cannot read the policy file {dir}/p.csv: is larger than 1000 MB, the "
                       "limit for a policy file"), command="simulate",
             args=("--policy", "@p.csv", "--runs", "5"), prepare=_sparse("p.csv", 10**9 + 1))],
        doc="A model (or an include) over 10 MB, a policy file over 1000 MB, a robot file or "
            "a sweep spec over 64 MB: larger than any uvcheck writes, and its parse alone "
            "would need gigabytes. Checked before reading, and while reading for a file "
            "that grows."),
    Entry("src/uvcheck/reading.py", "f'not UTF-8 text (byte {err.start})'", [
        Case(None, "{dir}/spec.toml:2:15: not UTF-8 text (byte 25)", api=_api_sweep_latin1),
        Case(BASE, "{dir}/p.csv:3:10: not UTF-8 text (byte 47)", command="simulate",
             args=("--policy", "@p.csv", "--runs", "5"), prepare=_latin1_policy)],
        doc="A robot file, a sweep spec or a model that is not UTF-8 (for a model, the "
            "message above); located at the first byte that is not."),
    Entry("compiler/parser.py", "f'the includes make more than {MODEL_LIMIT // MB} MB of model "
                                "text, the limit for a .uvm file (a file included many times "
                                "over?)'", [
        Case('include "b0.uvm";\n' + BASE, "{dir}/b12.uvm:2:1: the includes make more than 10 "
             "MB of model text, the limit for a .uvm file (a file included many times over?)",
             files=DIAMOND)],
        doc="Each file is parsed once, but its declarations come as often as it is included: "
            "here b0.uvm includes b1.uvm twice, which includes b2.uvm twice, ... 30 deep, "
            "2^30 copies of b30.uvm. The error is in the file where the limit is reached."),
    # ---- property operators: time bounds, until, globally, cumulative, thresholds, multi ----
    Entry("compiler/checker.py", "f'R takes F target or C<=T (the reward earned by time T), "
                                 "not {prop.operator}: {prop.operator} goes with P'", [
        Case(BASE + 'property "p" = Rmax=? [ G "end" ];\n',
             located("R takes F target or C<=T (the reward earned by time T), not G: G goes "
                     "with P"), at='G "end"')]),
    Entry("compiler/checker.py", "'C<=T is a reward: write R{\"reward\"}max=? [ C<=T ]'", [
        Case(BASE + 'property "p" = Pmax=? [ C<=1 min ];\n',
             located('C<=T is a reward: write R{"reward"}max=? [ C<=T ]'), at="C<=")]),
    Entry("compiler/checker.py", "'a reward to a target takes no time bound (as in PRISM): for "
                                 "the reward earned by time T write R{\"reward\"}max=? [ C<=T ]'",
          [Case(BASE + 'property "p" = Rmax=? [ F<=1 min "end" ];\n',
                located('a reward to a target takes no time bound (as in PRISM): for the reward '
                        'earned by time T write R{"reward"}max=? [ C<=T ]'), at="<=1 min")]),
    Entry("compiler/checker.py", "f'a time bound is written <=T or [T1,T2], not "
                                 "{prop.bound.op}T'", [
        Case(BASE + 'property "p" = Pmax=? [ F>=1 min "end" ];\n',
             located("a time bound is written <=T or [T1,T2], not >=T"), at=">=1 min")]),
    Entry("compiler/checker.py", "f'an interval [T1,T2] goes with F only; {prop.operator} "
                                 "takes <=T'", [
        Case(BASE + 'property "p" = Pmax=? [ G[1 min, 2 min] "end" ];\n',
             located("an interval [T1,T2] goes with F only; G takes <=T"), at="[1 min")]),
    Entry("compiler/checker.py", "f'empty time interval: no step lies in it (steps {lower} to "
                                 "{upper})'", [
        Case(BASE + 'property "p" = Pmax=? [ F[20 s, 10 s] "end" ];\n',
             located("empty time interval: no step lies in it (steps 4 to 2)"), at="[20 s")]),
    Entry("compiler/checker.py", "'a time bound must not be negative'", [
        Case(BASE + 'property "p" = Pmax=? [ F<=(0 - 1) min "end" ];\n',
             located("a time bound must not be negative"), at="(0 - 1)")]),
    Entry("compiler/checker.py", "'time bound too long: more than 10^7 time steps'", [
        Case(BASE + 'property "p" = Pmax=? [ F<=1e9 min "end" ];\n',
             located("time bound too long: more than 10^7 time steps"), at="1e9")]),
    Entry("compiler/checker.py", "f'a threshold is a finite number, not {value:g}'", [
        Case(BASE + 'property "p" = R{"reward"}>=1e309 [ F "end" ];\n',
             located("a threshold is a finite number, not inf"), at=">=1e309")],
        doc="A threshold that reads as infinite (1e309 is beyond a float's range)."),
    Entry("compiler/checker.py", "f'a probability threshold is between 0 and 1, not {value:g}'", [
        Case(BASE + 'property "p" = P>=1.5 [ F "end" ];\n',
             located("a probability threshold is between 0 and 1, not 1.5"), at=">=1.5")],
        doc="As in PRISM: no probability is above 1, so P>=1.5 would only ever be false."),
    Entry("compiler/checker.py", "f'a threshold compares with <, <=, > or >=, not "
                                 "{threshold.op}'", [
        Case(BASE + 'property "p" = P=0.5 [ F "end" ];\n',
             located("a threshold compares with <, <=, > or >=, not ="), at="=0.5")]),
    Entry("src/uvcheck/outputs.py", 'f"{parameter(\'curve\')} writes a .csv table or a .png '
                                    'picture, not {str(path)!r}"', [
        Case(BASE, cli("--curve writes a .csv table or a .png picture, not 'c.txt'"),
             args=("--horizon", "1min", "--curve", "c.txt"))]),
    Entry("src/uvcheck/outputs.py", 'f"{parameter(\'curve\')}: the sweep gives no value '
                                    'against the horizon for {prop.text!r}: {reason}; check it '
                                    'with {parameter(\'horizon\')} at each bound instead"', [
        Case(BASE + 'property "p" = Pmax=? [ F<=20 s "end" ];\n',
             located("--curve: the sweep gives no value against the horizon for 'Pmax=? "
                     "[ F<=20 s \"end\" ]': its time bound counts from the start; check it "
                     "with --horizon at each bound instead"), at='Pmax=? [ F<=',
             args=("--horizon", "1min", "--curve", "@c.csv")),
        Case(BASE + 'property "p" = R{"reward"}max=? [ C<=20 s ];\n',
             located("--curve: the sweep gives no value against the horizon for "
                     "'R{\"reward\"}max=? [ C<=20 s ]': C<=T counts to a fixed time; check it "
                     "with --horizon at each bound instead"), at='R{',
             args=("--horizon", "1min", "--curve", "@c.csv")),
        Case(BASE + 'label "late" = time >= 20 s;\nproperty "p" = Pmax=? [ F "late" ];\n',
             located("--curve: the sweep gives no value against the horizon for 'Pmax=? "
                     "[ F \"late\" ]': its labels ask about the time; check it with --horizon "
                     "at each bound instead"), at='Pmax=? [ F "late"',
             args=("--horizon", "1min", "--curve", "@c.csv"))]),
    # ---- multi-objective queries (compiler/checker.py, engine/multi.py, src/uvcheck/api.py) ----
    Entry("compiler/checker.py", "f'{objective.text} cannot be an objective of multi: a "
                                 "reward objective is earned until the end (F \"end\") or "
                                 "by a time (C<=T)'", [
        Case(BASE + 'property "p" = multi(Rmax=? [ F at shelf ], Pmax=? [ F "end" ]);\n',
             located('Rmax=? [ F at shelf ] cannot be an objective of multi: a reward objective '
                     'is earned until the end (F "end") or by a time (C<=T)'),
             at="Rmax=? [ F at")]),
    Entry("compiler/checker.py", "'in multi, the objective to optimise (=?) comes first, the "
                                 "thresholds after it'", [
        Case(BASE + 'property "p" = multi(P>=0.5 [ F "end" ], Rmax=? [ F "end" ]);\n',
             located("in multi, the objective to optimise (=?) comes first, the thresholds "
                     "after it"), at="multi")]),
    Entry("compiler/checker.py", "'in multi, a Pareto front (several =?) takes no thresholds: "
                                 "ask for the front of all objectives, or optimise one under "
                                 "thresholds on the others'", [
        Case(BASE + 'property "p" = multi(Rmax=? [ F "end" ], Pmax=? [ F "end" ], '
             'P>=0.5 [ F at shelf ]);\n',
             located("in multi, a Pareto front (several =?) takes no thresholds: ask for the "
                     "front of all objectives, or optimise one under thresholds on the others"),
             at="multi")]),
    Entry("engine/multi.py", "f'multi-objective query: the front needs more than "
                             "{self.max_sweeps:,} weighted sweeps'", [
        Case(ONE_SHELF_HOME, "multi-objective query: the front needs more than 1 weighted "
             "sweeps", api=_api_multi_sweeps)],
        doc="Python API only (`engine.multi.pareto_front(..., max_sweeps=1)`); the command "
            "line allows 1,000 weighted sweeps per query."),
    Entry("src/uvcheck/outputs.py", 'f"{parameter(\'pareto\')} draws a .png picture, not '
                                    '{str(path)!r}"', [
        Case(BASE + 'property "p" = multi(Rmax=? [ F "end" ], Pmax=? [ F "home" ]);\n',
             cli("--pareto draws a .png picture, not 'f.svg'"),
             args=("--horizon", "1min", "--pareto", "f.svg"))]),
    Entry("src/uvcheck/outputs.py", 'f"{parameter(\'pareto\')} draws the front of a multi(...) '
                                    'query whose objectives are all =?, and there is none"', [
        Case(BASE, cli("--pareto draws the front of a multi(...) query whose objectives are all "
                       "=?, and there is none"), args=("--horizon", "1min", "--pareto", "f.png"))]),
    # ---- the explicit export (explicit_export.py) ---------------------------------------------
    Entry("src/uvcheck/explicit_export.py",
          "'--export-scheduler needs --export-explicit: its choices are "
          "numbered over the exported states'", [
        Case(BASE, cli("--export-scheduler needs --export-explicit: its choices are numbered "
                       "over the exported states"),
             args=("--horizon", "1min", "--export-scheduler", "@s.json"))]),
    Entry("src/uvcheck/explicit_export.py",
          "f'--export-scheduler writes a .json file, not {str(scheduler)!r}'", [
              Case(BASE, cli("--export-scheduler writes a .json file, not 's.csv'"),
                   args=("--horizon", "1min", "--export-explicit", "drn", "@m.drn",
                         "--export-scheduler", "s.csv"))]),
    Entry("src/uvcheck/explicit_export.py",
          "f'the explicit export of {size.states:,} states and {size.transitions:,} "
          "transitions needs {need_text}, more than the memory budget of "
          "{budget_given} (--max-memory): shorten the horizon, or export the PRISM "
          "language (--export-prism), which needs no build'", [
              Case(BASE, "the explicit export of 25 states and 70 transitions needs about 8 kB, "
                   "more than the memory budget of 1 kB (--max-memory): shorten the "
                   "horizon, or export the PRISM language (--export-prism), which needs no "
                   "build", api=_api_export_budget)],
          doc="Python API here (`explicit_export.export_checked(..., max_memory=1000)`); on the "
              "command line the budget is `--max-memory`, and the flat MDP takes about 48 bytes "
              "per transition."),
    Entry("src/uvcheck/explicit_export.py",
          "f\"--export-explicit format {fmt!r} is not one of {', '.join(FORMATS)}\"", [
              Case(BASE, "--export-explicit format 'xml' is not one of drn, prism, umb",
                   api=_api_export_format)],
          doc="Python API only (`explicit_export.write_explicit`); the command line offers "
              "the three formats."),
    # ---- policies of multi-objective queries (api.py, execution/policy_file.py) -------------
    Entry("src/uvcheck/api.py", "f\"{prop.text} asks for a Pareto front, a policy per vertex: "
                                "give {parameter('vertex')} N for the policy of its N-th "
                                "vertex, or the objectives after the first thresholds (P>=p) "
                                "for the one policy that meets them best\"", [
        Case(BASE, cli('multi(Rmax=? [ F "end" ], Pmax=? [ F "home" ]) asks for a Pareto '
                       'front, a policy per vertex: give --vertex N for the policy of its N-th '
                       'vertex, or the objectives after the first thresholds (P>=p) for the '
                       'one policy that meets them best'), command="policy",
             args=("--horizon", "1min", "-p", 'multi(Rmax=? [ F "end" ], Pmax=? [ F "home" ])',
                   "--out", "@p.csv"))]),
    Entry("src/uvcheck/api.py", "f\"{parameter('vertex')} picks a vertex of a Pareto front: it "
                                "goes with -p 'multi(...)' of =? objectives\"", [
        Case(BASE, cli("--vertex picks a vertex of a Pareto front: it goes with -p "
                       "'multi(...)' of =? objectives"), command="policy",
             args=("--horizon", "1min", "--vertex", "2", "--out", "@p.csv"))]),
    Entry(RUNTIME + "policies.py", "f\"the Pareto front of {prop.text} has {len(front)} "
                                   "{('vertex' if len(front) == 1 else 'vertices')}: there is "
                                   "no vertex {number}\"", [
        Case(BASE, cli('the Pareto front of multi(Rmax=? [ F "end" ], Pmax=? [ F "home" ]) has '
                       '1 vertex: there is no vertex 3'), command="policy",
             args=("--horizon", "1min", "-p", 'multi(Rmax=? [ F "end" ], Pmax=? [ F "home" ])',
                   "--vertex", "3", "--out", "@p.csv"))]),
    Entry(RUNTIME + "policy_file.py", "f'{self._place(r, start + i)}: flag.{i + 1} is "
                                     "{row[start + i]!r:.40}, not 0 or 1'", [
        Case(BASE, cli("{dir}/p.csv:14:16: flag.1 is '2', not 0 or 1"), command="simulate",
             args=("--horizon", "1min", "--policy", "@p.csv", "--runs", "5"),
             prepare=_memory_policy(lambda t: t.replace("2,shelf,0,easy,1,0,",
                                                        "2,shelf,0,easy,2,0,")))],
          doc="A policy with memory (the flags of `multi(...)`'s reachability objectives): "
              "a flag is 0 or 1."),
    Entry(RUNTIME + "policy_file.py", "f\"{self._place(r, start + i)}: flag.{i + 1} is 0, but "
                                     "the row's state settles that objective (reaches its "
                                     "target, leaves its 'U' region or is past its window), "
                                     "which sets the flag\"", [
        Case(BASE, cli("{dir}/p.csv:14:16: flag.1 is 0, but the row's state settles that "
                       "objective (reaches its target, leaves its 'U' region or is past its "
                       "window), which sets the flag"), command="simulate",
             args=("--horizon", "1min", "--policy", "@p.csv", "--runs", "5"),
             prepare=_memory_policy(lambda t: t.replace("2,shelf,0,easy,1,0,",
                                                        "2,shelf,0,easy,0,0,")))],
          doc="At the shelf when it is easy, the first objective's target holds: no run is "
              "there with its flag still 0."),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: 'memory' names no objectives (expected "
                                     "'memory: OBJECTIVE; OBJECTIVE; ...', the reachability "
                                     "objectives of the 'property')\"", [
        Case(BASE, cli("{dir}/p.csv: 'memory' names no objectives (expected 'memory: "
                       "OBJECTIVE; OBJECTIVE; ...', the reachability objectives of the "
                       "'property')"), command="simulate",
             args=("--horizon", "1min", "--policy", "@p.csv", "--runs", "5"),
             prepare=_memory_policy(lambda t: re.sub("# memory: .*", "# memory:", t)))]),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: the memory names {'; '.join(named)!r:.200}, "
                                     "but the flags of {prop.text} are its reachability "
                                     "objectives: {expected}\"", [
        Case(BASE, cli("{dir}/p.csv: the memory names 'P>=0.7 [ F at shelf & difficulty = hard "
                       "]', but the flags of " + MEMORY_MULTI + " are its reachability "
                       "objectives: Pmax=? [ F at shelf & difficulty = easy ]; P>=0.7 [ F at "
                       "shelf & difficulty = hard ]"), command="simulate",
             args=("--horizon", "1min", "--policy", "@p.csv", "--runs", "5"),
             prepare=_memory_policy(lambda t: re.sub(
                 "# memory: .*", "# memory: P>=0.7 [ F at shelf & difficulty = hard ]", t)))]),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: a policy with 'memory' needs the "
                                     "'property' it is for, a multi(...) property of the "
                                     "model\"", [
        Case(BASE, cli("{dir}/p.csv: a policy with 'memory' needs the 'property' it is for, "
                       "a multi(...) property of the model"), command="simulate",
             args=("--horizon", "1min", "--policy", "@p.csv", "--runs", "5"),
             prepare=_memory_policy(lambda t: re.sub("# property: .*\n", "", t)))]),
    Entry("src/uvcheck/api.py", "f'no policy meets {prop.constraints_text}, so {prop.text} "
                                "has no policy'", [
        Case(BASE, cli('no policy meets P>=0.5 [ F false ], so multi(Rmax=? [ F "end" ], '
                       'P>=0.5 [ F false ]) has no policy'), command="policy",
             args=("--horizon", "1min", "-p", 'multi(Rmax=? [ F "end" ], P>=0.5 [ F false ])',
                   "--out", "@p.csv"))]),
    Entry(RUNTIME + "policy_file.py", "f\"{self.path}: a mixed policy needs 'mixture: W1 W2 "
                                     "...' (two or more weights in (0, 1) that add up to 1) "
                                     "and rows of each policy 1, 2, ...\"", [
        Case(BASE, cli("{dir}/p.csv: a mixed policy needs 'mixture: W1 W2 ...' (two or more "
                       "weights in (0, 1) that add up to 1) and rows of each policy 1, 2, ..."),
             command="simulate", args=("--policy", "@p.csv", "--runs", "5"),
             prepare=_write("p.csv", "# format: uvcheck-policy\n# variant: I-AD-FN\n"
                            "# horizon_steps: 12\n# mixture: 0.5 0.6\n"
                            "policy,tau,node,level.shelf,difficulty,action\n"
                            "1,0,base,0,,stop\n2,0,base,0,,stop\n"))],
          doc="A file written by `uvcheck policy -p 'multi(...)'` whose weights were edited."),
    Entry("compiler/checker.py", "'a P or R operator inside a formula is not supported: a "
                                 "property is one P or R operator over a path formula (F, G, "
                                 "U, C) of state formulas, or multi(...) of two such "
                                 "properties'", [
        Case(BASE + 'property "p" = Pmax=? [ F P>=0.5 [ F "end" ] ];\n',
             located("a P or R operator inside a formula is not supported: a property is one "
                     "P or R operator over a path formula (F, G, U, C) of state formulas, or "
                     "multi(...) of two such properties"), at="P>=0.5"),
        Case(BASE + 'label "x" = at base & Rmax=? [ F "end" ];\n',
             located("a P or R operator inside a formula is not supported: a property is one "
                     "P or R operator over a path formula (F, G, U, C) of state formulas, or "
                     "multi(...) of two such properties"), at="Rmax")]),
]

CASES = [(entry, case) for entry in CATALOGUE for case in entry.cases]


# ---- the sites in the source ---------------------------------------------------------------
def error_sites() -> Counter:
    """(file, template) of every call of an error class in the compiler, the engine and the
    API and CLI layer."""
    sites = Counter()
    for path in SOURCES:
        tree = pyast.parse(path.read_text(encoding="utf-8"))
        for node in pyast.walk(tree):
            if (isinstance(node, pyast.Call) and isinstance(node.func, pyast.Name)
                    and node.func.id in ERROR_CLASSES and node.args):
                sites[(path.relative_to(REPO).as_posix(), pyast.unparse(node.args[0]))] += 1
    return sites


def test_every_error_site_is_catalogued():
    """A new, removed or reworded error needs its catalogue entry (and docs/errors.md)."""
    catalogued = Counter({(e.file, e.template): e.sites for e in CATALOGUE})
    in_code = error_sites()
    assert len(CATALOGUE) == len(catalogued), "a template is catalogued twice"
    missing = in_code - catalogued
    stale = catalogued - in_code
    assert not missing, f"error sites without a catalogue entry: {sorted(missing)}"
    assert not stale, f"catalogue entries whose code is gone or reworded: {sorted(stale)}"


def test_the_catalogue_counts_its_sites():
    assert sum(e.sites for e in CATALOGUE) == sum(error_sites().values())


# ---- running a case --------------------------------------------------------------------------
def _materialise(case: Case, folder: Path) -> Path:
    for name, content in case.files.items():
        target = folder / name
        target.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, str) and content.startswith("SHIPPED "):
            content = (REPO / "models" / content.split(" ", 1)[1]).read_text(encoding="utf-8")
        if isinstance(content, bytes):
            target.write_bytes(content)
        else:
            target.write_text(content, encoding="utf-8")
    if case.text is not None:
        (folder / "m.uvm").write_text(case.text, encoding="utf-8")
    return folder / case.model


def expected_line(case: Case, folder: Path) -> str:
    message = case.message.replace("{dir}", str(folder))
    if case.at is not None:
        needle, nth = case.at if isinstance(case.at, tuple) else (case.at, 1)
        text = case.text
        offset = -1
        for _ in range(nth):
            offset = text.index(needle, offset + 1)
        line = text.count("\n", 0, offset) + 1
        column = offset - (text.rfind("\n", 0, offset) + 1) + 1
        message = message.replace("{line}", str(line)).replace("{column}", str(column))
    return message


def run_case(case: Case, folder: Path) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of the case, in-process; a traceback fails the test."""
    path = _materialise(case, folder)
    if case.api is not None:
        with pytest.raises(UvcheckError) as caught:
            case.api(folder)
        return 2, "", str(caught.value) + "\n"
    if case.prepare is not None:
        case.prepare(folder)
    args = list(case.args)
    if args == ["chmod000"]:
        os.chmod(path, 0)
        args = ["--horizon", "1min"]
    args = [str(folder / a[1:]) if a.startswith("@") else a for a in args]
    quiet = ["-q"] if case.command == "check" else []
    result = CliRunner().invoke(main, [case.command, str(path), *quiet, *args],
                                catch_exceptions=False)
    return result.exit_code, result.stdout, result.stderr


def _case_id(pair) -> str:
    entry, case = pair
    return re.sub(r"\W+", "_", case.message.replace("{dir}", "")[:60]).strip("_")


@pytest.mark.parametrize("entry, case", [
    pytest.param(e, c, marks=([pytest.mark.xfail(strict=True, reason=c.xfail)] if c.xfail
                              else []) + ([pytest.mark.slow] if c.slow else []),
                 id=_case_id((e, c))) for e, c in CASES])
def test_catalogued_error(entry, case, tmp_path):
    if case.args == ("chmod000",) and os.geteuid() == 0:
        pytest.skip("running as root: chmod 000 does not stop root from reading")
    code, out, err = run_case(case, tmp_path)
    assert code == 2 and out == "", (code, out, err)
    assert err == expected_line(case, tmp_path) + "\n"
    line = err.rstrip("\n")
    if case.at is not None or re.match(r"\{dir\}/m\.uvm:\d", case.message):
        assert LOCATED.match(line)


def test_docs_list_every_catalogued_message():
    """docs/errors.md shows each message (with the folder written as `models/`)."""
    docs = (REPO / "docs" / "errors.md").read_text(encoding="utf-8")
    for entry in CATALOGUE:
        shown = [doc_message(case) for case in entry.cases if not case.xfail]
        assert not shown or any(message in docs for message in shown), shown
        assert f"`{entry.file}`" in docs


def doc_message(case: Case) -> str:
    """The message as docs/errors.md shows it: the folder is `models/`, the location the
    one the test computes."""
    return expected_line(case, Path("models")).replace("{dir}", "models")


# ---- limits: files, horizons, budgets ----------------------------------------------------------
ONE = BASE


def script(*args, timeout=120):
    """The installed console script, as a user runs it."""
    return subprocess.run([str(SCRIPT), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


def assert_one_line_error(proc, message):
    assert proc.returncode == 2, proc
    assert proc.stdout == ""
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert message in lines[0], lines[0]


@pytest.mark.parametrize("kind, message", [
    ("missing", "missing.uvm: no such file"),
    ("directory", "is a directory, expected a .uvm file"),
    ("binary", "is a binary file, expected .uvm text"),
    ("latin1", ":1:1: not UTF-8 text (byte"),
    ("unreadable", "cannot read: Permission denied"),
    ("empty", ":1:1: no model header"),
])
def test_files_that_are_not_models(tmp_path, kind, message):
    path = tmp_path / "m.uvm"
    if kind == "missing":
        path = tmp_path / "missing.uvm"
    elif kind == "directory":
        path = tmp_path
    elif kind == "binary":
        path.write_bytes(bytes(range(256)) * 4)
    elif kind == "latin1":
        path.write_bytes(BASE.replace("m", "é").encode("latin-1"))
    elif kind == "unreadable":
        if os.geteuid() == 0:
            pytest.skip("running as root: chmod 000 does not stop root from reading")
        path.write_text(BASE)
        path.chmod(0)
    elif kind == "empty":
        path.write_text("")
    assert_one_line_error(script(path, "--horizon", "1min"), message)


@pytest.mark.parametrize("horizon, message", [
    ("0", "horizon '0' must be a positive time"),
    ("0min", "horizon '0min' must be a positive time"),
    ("-1", "horizon '-1' is not a time"),
    ("-5min", "horizon '-5min' is not a time"),
    ("ten", "horizon 'ten' is not a time"),
    ("nan", "horizon 'nan' is not a time"),
    ("inf", "horizon 'inf' is not a time"),
    ("5 parsecs", "horizon '5 parsecs' is not a time"),
    ("5 days", "horizon '5 days' is not a time"),
    ("", "horizon '' is not a time"),
    ("1e400", "horizon '1e400' must be a positive time"),
])
def test_horizons_that_are_not_times(write_model, horizon, message):
    result = CliRunner().invoke(main, [str(write_model(ONE)), "--horizon", horizon],
                                catch_exceptions=False)
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr == f"uvcheck: error: {message}" + result.stderr.split(message, 1)[1]
    assert result.stderr.count("\n") == 1


def test_a_horizon_too_long_for_the_model_stops_at_the_guard(models):
    # An absurd horizon: the job preparation's guard on the number of steps, at once, before
    # any estimate of the memory or any exploration, whatever the layout.
    proc = script(models / "uv_tiny.uvm", "--horizon", "1e6h", "--layout", "dense")
    assert_one_line_error(proc, "uvcheck: error: 720,000,000 time steps is more than "
                                "1,000,000: shorten the horizon or take a longer time_step")
    proc = script(models / "uv_tiny.uvm", "--horizon", "1e6h")
    assert_one_line_error(proc, "uvcheck: error: 720,000,000 time steps is more than "
                                "1,000,000: shorten the horizon or take a longer time_step")


def test_a_small_budget_stops_at_the_guard_with_a_model_that_fits(models):
    proc = script(models / "uv_tiny.uvm", "--horizon", "10min", "--max-memory", "100MB",
                  "--layout", "dense")
    assert_one_line_error(proc, "I-AD-FN at 120 steps needs about 0.27 GB, more than the "
                                "memory budget of 0.10 GB (--max-memory); a simpler model "
                                "that fits:")
    # The reachable layout's guard watches the exploration: the count so far, the estimate.
    proc = script(models / "uv_tiny.uvm", "--horizon", "10min", "--max-memory", "60MB")
    assert_one_line_error(proc, "I-AD-FN at 120 steps: the exploration met 59,543 reachable "
                                "configurations by step 104, which need about 61 MB, more "
                                "than the memory budget of 60 MB (--max-memory); a simpler "
                                "model that fits: I-AD-TSP (under 1 MB), I-ST-TSP (under 1 MB), "
                                "S-ST-TSP (under 1 MB); or a horizon of at most 103 steps "
                                "(515 s)")


def test_a_map_too_large_for_free_navigation_stops_at_the_guard(write_model):
    # 20 locations of 4 levels: 4^20 level combinations.
    nodes = "".join(f"  node s{i}; task s{i} uv difficulty {{easy: 0.5, hard: 0.5}};\n"
                    f"  edge {'base' if i == 0 else f's{i - 1}'} -- s{i} : 10 s;\n"
                    for i in range(20))
    text = (TWO_LEVELS.replace("level L2 reward 5;", "level L2 reward 5; level L3 reward 1;")
            .replace("loglinear (1, 2)", "loglinear (1, 2, 4)")
            .replace("  task shelf uv difficulty {easy: 0.5, hard: 0.5};\n", nodes))
    path = write_model(text)
    result = CliRunner().invoke(main, [str(path), "--horizon", "1min", "--layout", "dense"],
                                catch_exceptions=False)
    assert result.exit_code == 2 and result.stdout == ""
    assert re.fullmatch(r"uvcheck: error: I-AD-FN at 12 steps needs about [0-9.]+ [GTP]B, more "
                        r"than the memory budget of [0-9.]+ GB \(--max-memory\); a simpler "
                        r"model that fits: .*\n", result.stderr), result.stderr
    # Only the configurations one minute reaches: the reachable layout (the default) solves.
    result = CliRunner().invoke(main, [str(path), "--horizon", "1min", "--json"],
                                catch_exceptions=False)
    assert result.exit_code == 0 and '"layout": "reachable"' in result.stdout


def test_a_map_with_40_locations_stops_at_the_guard(write_model):
    nodes = "".join(f"  node s{i}; task s{i} uv difficulty {{easy: 0.5, hard: 0.5}};\n"
                    f"  edge {'base' if i == 0 else f's{i - 1}'} -- s{i} : 10 s;\n"
                    for i in range(40))
    text = (TWO_LEVELS.replace("level L2 reward 5;", "level L2 reward 5; level L3 reward 1;")
            .replace("loglinear (1, 2)", "loglinear (1, 2, 4)")
            .replace("  task shelf uv difficulty {easy: 0.5, hard: 0.5};\n", nodes))
    path = write_model(text)
    result = CliRunner().invoke(main, [str(path), "--horizon", "1min", "--layout", "dense"],
                                catch_exceptions=False)
    assert result.exit_code == 2
    assert "needs about" in result.stderr and "more than the memory budget" in result.stderr
    result = CliRunner().invoke(main, [str(path), "--horizon", "1min", "--json"],
                                catch_exceptions=False)
    assert result.exit_code == 0 and '"layout": "reachable"' in result.stdout


@pytest.mark.parametrize("budget", ["inf", "nan", "1e400GB"])
def test_a_budget_that_is_not_finite_is_an_error(write_model, budget):
    result = CliRunner().invoke(main, [str(write_model(ONE)), "--horizon", "1min",
                                       "--max-memory", budget], catch_exceptions=False)
    assert result.exit_code == 2
    assert result.stderr == f"uvcheck: error: memory budget {budget!r} must be positive\n" or \
        "is not a size" in result.stderr


def test_no_traceback_reaches_the_terminal_for_a_broken_model(tmp_path):
    path = tmp_path / "m.uvm"
    path.write_text(BASE.replace("start base;", "start dock;"))
    proc = script(path, "--horizon", "1min")
    assert_one_line_error(proc, f"{path}:9:9: unknown node 'dock'")


# ---- maps, map imports and AMCL logs (docs/errors.md, its last section) ------------------------
SITE_MAP = """\
meta: {last_updated: x}
name: site
nodes:
- meta: {map: m, node: dock_0, pointset: p}
  node:
    name: dock_0
    pose: {position: {x: 0, y: 0}}
    restrictions_planning: RESTRICTION
    edges: [{action: undocking, edge_id: dock_0_r1, node: r1, restrictions_planning: 'True'}]
- meta: {map: m, node: r1, pointset: p, tag: [row_1]}
  node:
    name: r1
    pose: {position: {x: 4, y: 0}}
    restrictions_planning: robot_short | robot_tall
    edges: [{action: docking, edge_id: r1_dock_0, node: dock_0}]
"""
AMCL_MAP = ('model "m" { time_step = 5 s; }\n'
            "map { node base at (0, 0); node shelf1 at (3, 1); start base;\n"
            "  edge base -- shelf1 : 10 s; }\n")
EXPORT_HEADER = ",".join(["%time", "field.header.stamp", "field.pose.pose.position.y"]
                         + [f"field.pose.covariance{i}" for i in range(36)])
EXPORT_ROW = ",".join(["1000000000", "1000000000", "1.0"] + ["0.01"] * 36)
UV = ["uv", "generate", "--robot", str(REPO / "models" / "robot.toml"), "--map", "@map.uvm",
      "--out", "@out.uvm", "--samples", "20"]
MAPS_CASES = [
    (["maps", "generate", "--tasks", "3", "--include", "nothere.uvm", "--out", "@m.uvm"], {},
     "uvcheck: error: --include: no file 'nothere.uvm' beside m.uvm or in the current folder"),
    (["maps", "import", "@site.tmap2.yaml", "--robot-type", "wide", "--out", "@m.uvm"],
     {"site.tmap2.yaml": SITE_MAP.replace("RESTRICTION", "'True'")},
     "{dir}/site.tmap2.yaml: --robot-type 'wide': the map's robot types are short, tall"),
    (["maps", "import", "@site.yaml", "--robot-type", "short", "--out", "@m.uvm"],
     {"site.yaml": SITE_MAP.replace("RESTRICTION", "'robot_short |'")},
     "{dir}/site.yaml: restriction 'robot_short |' is not a boolean expression such as "
     "'robot_short | robot_tall'"),
    (["maps", "import", "@site.yaml", "--tasks-tag", "row_9", "--out", "@m.uvm"],
     {"site.yaml": SITE_MAP.replace("RESTRICTION", "'True'")},
     "{dir}/site.yaml: --tasks-tag 'row_9': no node has this tag (meta.tag or properties)"),
    (["maps", "import", "@site.yaml", "--tasks", "r1", "--tasks-tag", "row_1", "--out",
      "@m.uvm"], {"site.yaml": SITE_MAP.replace("RESTRICTION", "'True'")},
     "{dir}/site.yaml: give --tasks or --tasks-tag, not both"),
    (["maps", "import", "@site.yaml", "--action-time", "docking", "--out", "@m.uvm"],
     {"site.yaml": SITE_MAP.replace("RESTRICTION", "'True'")},
     "uvcheck: error: --action-time 'docking': expected ACTION=DURATION such as "
     "'docking=30s', or 'typical'"),
    (["maps", "import", "@site.yaml", "--time-step", "0s", "--out", "@m.uvm"],
     {"site.yaml": SITE_MAP.replace("RESTRICTION", "'True'")},
     "Error: Invalid value for '--time-step': '0s': a duration must be longer than 0 s"),
    (["maps", "import", "@deep.yaml", "--out", "@m.uvm"], {"deep.yaml": "[" * 50_000},
     "{dir}/deep.yaml:1:201: YAML nested deeper than 200 levels"),
    ([*UV, "--amcl", "@amcl.csv"],
     {"map.uvm": AMCL_MAP, "amcl.csv": "location,sigma_x,sigma_y,sigma_theta\n"
                                       "shelf1,0.03,0.02,0.01\nshelf1,0.03\n"},
     "{dir}/amcl.csv:3: expected 4 fields (location, sigma_x, sigma_y, sigma_theta), got 2: "
     "'shelf1,0.03'"),
    ([*UV, "--amcl", "@amcl.csv"],
     {"map.uvm": AMCL_MAP, "amcl.csv": f"{EXPORT_HEADER}\n{EXPORT_ROW}\n"},
     "{dir}/amcl.csv:1: missing column(s) field.pose.pose.position.x"),
    ([*UV, "--amcl", "@amcl.csv", "--time-window", "100:", "--max-sigma", "0.5"],
     {"map.uvm": AMCL_MAP, "amcl.csv": EXPORT_HEADER.replace(
         "field.pose.pose.position.y", "field.pose.pose.position.x,field.pose.pose.position.y")
      + "\n" + EXPORT_ROW.replace("1.0,", "3.0,1.0,", 1) + "\n"},
     "uvcheck: error: no AMCL pose left after the filters (--time-window 100:, --max-sigma 0.5)"),
    ([*UV, "--amcl", str(REPO / "models" / "amcl_samples.csv"), "--time-window", "30:"],
     {"map.uvm": AMCL_MAP.replace("start base;", "node shelf2 at (6, 1); node shelf3 at (9, 1);"
                                  " node shelf4 at (9, -6); node shelf5 at (18, -6);"
                                  " node shelf6 at (27, -6); start base;")},
     "uvcheck: error: --time-window needs a log with times (a bag or a rostopic echo -p export)"),
]


@pytest.mark.parametrize("args, files, message", MAPS_CASES,
                         ids=[re.sub(r"\W+", "_", m.replace("{dir}", ""))[:50].strip("_")
                              for _, _, m in MAPS_CASES])
def test_maps_and_amcl_errors_are_one_line_and_catalogued(tmp_path, monkeypatch, args, files,
                                                          message):
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    monkeypatch.chdir(tmp_path)
    args = [str(tmp_path / a[1:]) if a.startswith("@") else a for a in args]
    result = CliRunner().invoke(main, args, catch_exceptions=False)
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr.splitlines()[-1] == message.replace("{dir}", str(tmp_path))
    if not message.startswith("Error: "):  # click's own usage lines come before its own
        assert len(result.stderr.splitlines()) == 1
    docs = (REPO / "docs" / "errors.md").read_text(encoding="utf-8")
    assert message.replace("{dir}", "models") in docs


def test_a_duration_that_cannot_be_generated_is_catalogued():
    docs = (REPO / "docs" / "errors.md").read_text(encoding="utf-8")
    assert ("uvcheck: error: difficulty level high (sigma_x 0.900 m, sigma_y 0.900 m, "
            "sigma_theta 28.65 deg): 132 of 500 sampled poses leave more than a quarter of "
            "the shelf unlit; move the dwell pose or check the robot file") in docs
