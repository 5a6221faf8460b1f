"""Hostile input: mutated models always give a result or one located error.

Hypothesis mutates the shipped models (uv_tiny with its include, the include itself,
cleaning_small with its library) and the example of docs/language.md: token deletions,
swaps and duplications, hostile numbers, unicode and raw bytes, deep nesting, truncation,
other line endings. Every run, in-process through click's CliRunner (a traceback fails the
test), must end with

- exit 0 and a value line per property (no NaN), or
- exit 2, nothing on stdout and exactly one line on stderr: `file:line:column: message`
  pointing inside the file it names (or a message about the file as a whole, or the memory
  guard's, which are not about a place in the file),

within `HANG_SECONDS`, and an error writes no file. The default run is `FUZZ_EXAMPLES`
examples; `UVCHECK_FUZZ_EXAMPLES=10000 pytest tests/test_fuzz.py` is the long mode
(docs/robustness.md records its last result). The fuzz tolerates no failure: the bugs it
found are fixed, and `REPORTED` keeps the input of each, held to the same oracle.
"""
from __future__ import annotations

import json
import math
import os
import re
import signal
import tempfile
import warnings
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uvcheck.cli import main

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO / "models"
FUZZ_EXAMPLES = int(os.environ.get("UVCHECK_FUZZ_EXAMPLES", "300"))
# The default run is the same 300 examples every time (a stable run time); the long mode
# draws new ones on every run.
DERANDOMIZE = "UVCHECK_FUZZ_EXAMPLES" not in os.environ
HANG_SECONDS = 120  # a hang, not a slow answer: far above any answer on a loaded machine
LOCATED = re.compile(r"^([^:\n]+):(\d+):(\d+): .+$")
FILE_LEVEL = re.compile(r"^[^:\n]+: (is a binary file, expected \.uvm text|no such file|"
                        r"is a directory, expected a \.uvm file)$")
GUARD = re.compile(r"^uvcheck: error: [A-Z]+-[A-Z]+-[A-Z]+ at \d+ steps needs about .+, more "
                   r"than the memory budget of .+ \(--max-memory\); .+$")
# The time guard, like the memory guard, is about the size of the job, not a place in a file.
TIME_GUARD = re.compile(r"^uvcheck: error: [\d,]+ time steps is more than [\d,]+: shorten the "
                        r"horizon or take a longer time_step$")
VALUE = re.compile(r"^\S.*\s(-?[0-9][0-9.e+-]*|inf|n/a)\s{3}[RP]", re.M)
OUTCOMES: Counter = Counter()


def docs_example() -> str:
    text = (REPO / "docs" / "language.md").read_text(encoding="utf-8")
    return re.search(r"```\n(// uv_mini.*?)```", text, re.S).group(1)


@dataclass(frozen=True)
class Seed:
    """A model to mutate: `mutated` is the file that changes, `files` all files as shipped,
    `main` the file given on the command line, `args` its fixed options."""

    name: str
    main: str
    mutated: str
    files: dict[str, str] = field(hash=False)
    args: tuple[str, ...] = ()


def _shipped(*names):
    return {n: (MODELS / n).read_text(encoding="utf-8") for n in names}


# The full uv_tiny (0.27 GB at any horizon) stops at a 100 MB budget: its mutants test the
# checker quickly, and those that shrink the model still build and solve.
SEEDS = [
    Seed("uv_tiny", "uv_tiny.uvm", "uv_tiny.uvm", _shipped("uv_tiny.uvm", "uv_tiny_service.uvm"),
         ("--max-memory", "100MB")),
    Seed("uv_tiny_service", "uv_tiny.uvm", "uv_tiny_service.uvm",
         _shipped("uv_tiny.uvm", "uv_tiny_service.uvm"), ("--max-memory", "100MB")),
    Seed("docs_example", "uv_mini.uvm", "uv_mini.uvm", {"uv_mini.uvm": docs_example()}),
    Seed("cleaning_small", "cleaning_small.uvm", "cleaning_small.uvm",
         _shipped("cleaning_small.uvm", "cleaning_library.uvm")),
    Seed("cleaning_library", "cleaning_small.uvm", "cleaning_library.uvm",
         _shipped("cleaning_small.uvm", "cleaning_library.uvm")),
]

TOKEN = re.compile(r'//[^\n]*|/\*.*?\*/|"[^"\n]*"|\s+|[0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?'
                   r'|\.[0-9]+|[A-Za-z_][A-Za-z0-9_]*|--|->|<=|>=|!=|.', re.S)
NUMBER = re.compile(r"^(?:[0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?|\.[0-9]+)$")


def tokens(text: str) -> list[str]:
    found = TOKEN.findall(text)
    assert "".join(found) == text
    return found


VOCABULARY = sorted({t for seed in SEEDS for text in seed.files.values() for t in tokens(text)
                     if not t.isspace() and not t.startswith("//") and len(t) < 30}
                    | {"include", "const", "label", "property", "rewards", "planner", "true",
                       "false", "all", "any", "levels", "time", "at", "loglinear", "R", "P",
                       "max", "min", "F", "=?", "[", "]", "!", "&", "|", "S-ST-FN", "I-ST-TSP",
                       '"end"', '"nope"', '""'})
HOSTILE_NUMBERS = ["0", "-1", "-0", "0.0", "1e308", "1e309", "1.8e308", "1e-320", "4.9e-324",
                   "1e-300", "nan", "inf", "NaN", "-inf", "1e", "1.", ".5", "00007", "1e-9",
                   "0.1", "3", "1e6", "1e12", "1e15", "99999999999999999999", "9" * 400,
                   "9" * 5000, "0x10", "1_000", "١٢٣", "1,5", "2 2", "(1)", "- 1", "1/3"]
UNICODE = st.text(st.characters(exclude_categories=("Cs",)), min_size=1, max_size=6)
RAW_BYTES = [b"\x00", b"\xff", b"\xe9", b"\xef\xbb\xbf", b"\xc3", b"\r", b"\x0b", b"\x1b[2J"]
DEPTHS = st.sampled_from([1, 2, 3, 50, 200, 400, 600, 1000, 10_000]) | st.integers(1, 10_000)


def nested(kind: str, n: int) -> str:
    """A declaration with n levels of nesting (appended to a file)."""
    if kind == "parens_number":
        return "const DEEP = " + "(" * n + "1" + ")" * n + ";"
    if kind == "negations":
        return 'label "deep" = ' + "!" * n + 'at base;\nproperty "deep" = Pmax=? [ F "deep" ];'
    if kind == "parens_bool":
        return 'label "deep" = ' + "(" * n + "true" + ")" * n + ";"
    if kind == "sum":
        return "const DEEP = 1" + " + 1" * n + ";"
    if kind == "minus":
        return "const DEEP = " + "- " * n + "1;"
    if kind == "or":
        return 'label "deep" = true' + " | false" * n + ";"
    if kind == "unbalanced":
        return "const DEEP = " + "(" * n + "1;"
    raise ValueError(kind)


NESTING = ["parens_number", "negations", "parens_bool", "sum", "minus", "or", "unbalanced"]


# Weighted: numbers and nesting reach the checker and the engine more often than the rest.
OPERATIONS = ["delete", "swap", "duplicate", "number", "number", "number", "token", "unicode",
              "ascii", "bytes", "nest", "nest", "nest", "truncate", "empty", "line_endings",
              "comment"]
BENIGN_NUMBERS = ["1", "2", "5", "0.5", "0.25", "10", "30", "45", "100", "1e3", "2.5"]


@st.composite
def mutants(draw):
    """(seed, mutated content (str or bytes), extra command-line options, what was done)."""
    seed = draw(st.sampled_from(SEEDS))
    text = seed.files[seed.mutated]
    done = []
    data: str | bytes = text
    for _ in range(draw(st.sampled_from([1, 1, 1, 2, 3]))):
        if isinstance(data, bytes):
            break
        op = draw(st.sampled_from(OPERATIONS))
        toks = tokens(data) or [""]
        solid = [i for i, t in enumerate(toks) if not t.isspace()] or [0]
        pick = lambda solid=solid: draw(st.sampled_from(solid))  # noqa: E731
        if op == "delete":
            i = pick()
            del toks[i:i + draw(st.integers(1, 3))]
        elif op == "swap":
            i, j = pick(), pick()
            toks[i], toks[j] = toks[j], toks[i]
        elif op == "duplicate":
            i = pick()
            span = toks[i:i + draw(st.integers(1, 12))]
            toks[i:i] = span
        elif op == "number":
            numbers = [i for i in solid if NUMBER.match(toks[i])]
            if numbers:
                pool = HOSTILE_NUMBERS if draw(st.booleans()) else BENIGN_NUMBERS
                toks[draw(st.sampled_from(numbers))] = draw(st.sampled_from(pool))
        elif op == "comment":
            toks.insert(draw(st.integers(0, len(toks))),
                        draw(st.sampled_from([" ", "\t", "\n", "// x\n", "/* y */"])))
        elif op == "token":
            toks[pick()] = draw(st.sampled_from(VOCABULARY))
        elif op == "unicode":
            toks.insert(draw(st.integers(0, len(toks))), draw(UNICODE))
        elif op == "ascii":
            toks.insert(draw(st.integers(0, len(toks))),
                        draw(st.text(st.characters(min_codepoint=32, max_codepoint=126),
                                     min_size=1, max_size=8)))
        elif op == "nest":
            kind, depth = draw(st.sampled_from(NESTING)), draw(DEPTHS)
            toks.append("\n" + nested(kind, depth) + "\n")
            op = f"nest {kind} {depth}"
        elif op == "truncate":
            cut = draw(st.integers(0, len(data)))
            toks = [data[:cut]]
        elif op == "empty":
            toks = []
        elif op == "line_endings":
            toks = ["".join(toks).replace("\n", draw(st.sampled_from(["\r\n", "\r", "\n\n"])))]
        data = "".join(toks)
        if op == "bytes":
            raw = data.encode("utf-8")
            at = draw(st.integers(0, len(raw)))
            data = raw[:at] + draw(st.sampled_from(RAW_BYTES)) + raw[at:]
        done.append(op)
    options = list(seed.args)
    if draw(st.booleans()) or seed.name.startswith("uv_tiny"):
        options += ["--horizon", "1min"]
    if draw(st.integers(0, 7)) == 0:
        options += ["--export-prism", "out.prism"]
    return seed, data, tuple(options), tuple(done)


class Hang(Exception):
    """No answer within the time given (see `timed`)."""


def _alarm(signum, frame):
    raise Hang("no answer in time")


def timed(seconds: int, function, *args):
    """function(*args), or Hang after `seconds` (SIGALRM, so in the main thread only)."""
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(seconds)
    try:
        return function(*args)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


# ---- bugs reported and fixed ------------------------------------------------------------------
# Each an edit of the documented example that showed the bug, the options it was run with,
# and the outcome the oracle must give now (see test_reported_bugs_stay_fixed).
REPORTED = {
    "recursion": (lambda text: text + "\n" + nested("negations", 1000) + "\n",
                  ("--horizon", "1min"), "located error"),
    "overflow_to_int": (lambda text: text.replace("loglinear (1, 2, 4)",
                                                  "loglinear (1, 2, 1e308)"),
                        ("--horizon", "1min"), "located error"),
    "int_digits": (lambda text: text + '\nlabel "big" = all levels >= ' + "9" * 5000 + ";\n",
                   ("--horizon", "1min"), "located error"),
    "reward_overflow": (lambda text: text.replace("reward R1;", "reward 1e308;").replace(
        "reward R1 / 2;", "reward 1e308;"), ("--horizon", "1min", "--model", "S-ST-FN"),
        "located error"),
    # 12 million steps of a tiny model: within the memory budget, about 14 minutes of work.
    "no_time_guard": (lambda text: text.replace("horizon = 2 min;", "horizon = 1e6 min;"), (),
                      "time guard"),
}


def _run(folder: Path, main_file: str, options) -> tuple[int, str, str]:
    """One run in-process, warnings of numpy's arithmetic raised as errors."""
    args = [str(folder / main_file), "-q"] + [str(folder / o) if o.endswith(".prism") else o
                                              for o in options]
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        result = CliRunner().invoke(main, args, catch_exceptions=False)
    return result.exit_code, result.stdout, result.stderr


# ---- the oracle -------------------------------------------------------------------------
def check_outcome(folder: Path, seed: Seed, content, code: int, out: str, err: str,
                  options=()) -> str:
    """Assert the invariant; return the kind of outcome (for the statistics)."""
    written = sorted(p.name for p in folder.iterdir() if p.name not in seed.files)
    if code == 0:
        exported = ["out.prism", "out.props"] if "--export-prism" in options else []
        assert written == exported, written
        assert VALUE.search(out), out
        assert not re.search(r"\bnan\b", out, re.I), out
        for line in err.splitlines():  # warnings, notes and the files written only
            assert (LOCATED.match(line) or " is the same model as " in line
                    or line in {f"wrote {folder / name}" for name in exported}), line
        return "result"
    assert code == 2, (code, out, err)
    assert out == "", out
    lines = err.split("\n")
    assert len(lines) == 2 and lines[1] == "", err  # exactly one line
    line = lines[0]
    assert not any(n.endswith(".prism") or n.endswith(".props") or n.endswith(".tmp")
                   for n in written), written
    if GUARD.match(line):
        return "memory guard"
    if TIME_GUARD.match(line):
        return "time guard"
    if FILE_LEVEL.match(line):
        return "file error"
    match = LOCATED.match(line)
    assert match, line
    file, row, column = match.group(1), int(match.group(2)), int(match.group(3))
    name = Path(file).name
    assert Path(file).parent == folder and name in seed.files, line
    text = content if name == seed.mutated else seed.files[name]
    if isinstance(text, bytes):
        text = text.decode("utf-8", errors="replace")
    rows = text.split("\n")
    assert 1 <= row <= len(rows), line
    assert 1 <= column <= len(rows[row - 1]) + 1, line
    return "located error"


@settings(max_examples=FUZZ_EXAMPLES, deadline=None, print_blob=True, derandomize=DERANDOMIZE,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                 HealthCheck.function_scoped_fixture,
                                 HealthCheck.large_base_example])
@pytest.mark.slow
@given(case=mutants())
def test_mutated_models_give_a_result_or_one_located_error(tmp_path_factory, case):
    seed, content, options, done = case
    with tempfile.TemporaryDirectory(dir=tmp_path_factory.getbasetemp()) as folder:
        _fuzz_one(Path(folder), seed, content, options)


def _fuzz_one(folder: Path, seed: Seed, content, options) -> None:
    for name, text in seed.files.items():
        (folder / name).write_text(text, encoding="utf-8")
    target = folder / seed.mutated
    if isinstance(content, bytes):
        target.write_bytes(content)
    else:
        target.write_text(content, encoding="utf-8", newline="")
    code, out, err = timed(HANG_SECONDS, _run, folder, seed.main, options)
    OUTCOMES[check_outcome(folder, seed, content, code, out, err, options)] += 1


@pytest.fixture(scope="module", autouse=True)
def fuzz_report():
    """With UVCHECK_FUZZ_REPORT=FILE, write the outcome counts of the run as JSON."""
    yield
    report = os.environ.get("UVCHECK_FUZZ_REPORT")
    if report:
        Path(report).write_text(json.dumps({"examples": FUZZ_EXAMPLES, **OUTCOMES}, indent=2))


# ---- targeted hostile inputs (always run) ---------------------------------------------------
def _one(write_model, text, *options):
    path = write_model(text)
    code, out, err = _run(path.parent, path.name, options or ("--horizon", "1min"))
    return code, out, err.rstrip("\n")


@pytest.mark.parametrize("text", [
    "", "\n", "   \t  ", "// only a comment\n", "/* unterminated", '"', "model", "\ufeff",
    "model \"m\" { time_step = 5 s; }\n", "map { }", "{" * 10_000, ")" * 10_000,
    "(" * 10_000 + "1" + ")" * 10_000, "model \"\x85\u2028\" { time_step = 5 s; }",
])
def test_degenerate_files_give_one_located_error(write_model, text):
    code, out, err = _one(write_model, text)
    assert code == 2 and out == "" and "\n" not in err
    assert LOCATED.match(err), err


def test_deep_parentheses_around_a_number_are_fine(write_model):
    # Parentheses are inlined by the grammar: 10,000 of them cost no recursion.
    text = docs_example().replace("const R1 = 100;",
                                  "const R1 = " + "(" * 10_000 + "100" + ")" * 10_000 + ";")
    code, out, err = _one(write_model, text)
    assert code == 0, err
    assert re.search(r"^best +[0-9.]+ ", out, re.M)


@pytest.mark.parametrize("number, message", [
    ("1e309", "number out of range"), ("1e308 * 10", "number out of range"),
    ("-5", "negative reward -5"), ("1 / 0", "division by zero"),
    ("nan", "unknown constant 'nan'"), ("inf", "unknown constant 'inf'"),
])
def test_hostile_numbers_in_a_reward(write_model, number, message):
    code, out, err = _one(write_model, docs_example().replace("const R1 = 100;",
                                                              f"const R1 = {number};"))
    assert code == 2 and err.endswith(": " + message), err
    assert LOCATED.match(err)


def test_rewards_near_the_float_limit_stay_finite(write_model):
    code, out, err = _one(write_model, docs_example().replace("const R1 = 100;",
                                                              "const R1 = 1e299;"))
    assert code == 0, err
    value = float(re.search(r"^best +(\S+)", out, re.M).group(1))
    assert math.isfinite(value) and value > 1e298


# ---- the reported bugs, as they should behave ------------------------------------------------
def _located_line(code, out, err):
    assert code == 2 and out == "", (code, out, err)
    assert err.count("\n") == 1 and LOCATED.match(err.rstrip("\n")), err


@pytest.mark.parametrize("kind", ["negations", "sum", "minus", "or"])
def test_deep_nesting_is_a_located_error(write_model, kind):
    path = write_model(docs_example() + "\n" + nested(kind, 10_000) + "\n")
    _located_line(*_run(path.parent, path.name, ("--horizon", "1min")))


def test_a_long_chain_of_labels_is_a_located_error(write_model):
    chain = "".join(f'label "l{i}" = "l{i + 1}";\n' for i in range(3000))
    path = write_model(docs_example() + chain + 'label "l3000" = true;\n'
                       'property "deep" = Pmax=? [ F "l0" ];\n')
    _located_line(*_run(path.parent, path.name, ("--horizon", "1min")))


def test_labels_doubling_each_other_answer_or_stop_quickly(write_model):
    labels = 'label "l0" = at base;\n' + "".join(
        f'label "l{i}" = "l{i - 1}" | "l{i - 1}";\n' for i in range(1, 41))
    path = write_model(docs_example() + labels + 'property "deep" = Pmax=? [ F "l40" ];\n')
    code, out, err = timed(HANG_SECONDS, _run, path.parent, path.name, ("--horizon", "1min"))
    # A quick answer, or one located error (a formula too large to write out).
    if code == 0:
        assert re.search(r"^deep +1 ", out, re.M), out
    else:
        _located_line(code, out, err)


def test_a_denormal_time_step_is_a_located_error(write_model):
    path = write_model(docs_example().replace("time_step = 5 s;", "time_step = 1e-320 s;"))
    _located_line(*_run(path.parent, path.name, ("--horizon", "1min")))


def test_a_denormal_time_step_without_durations_is_one_line(write_model):
    path = write_model('model "m" { time_step = 1e-320 s; horizon = 30 s; }\n'
                       "map { node base; start base; }\n")
    code, out, err = _run(path.parent, path.name, ())
    assert code == 2 and out == "" and err.count("\n") == 1, (code, out, err)


@pytest.mark.parametrize("name", sorted(REPORTED))
def test_reported_bugs_stay_fixed(tmp_path, name):
    """Each reported bug's input gives the outcome it should, by the fuzz's own oracle
    (the absurd horizon: the time guard stops it before any work)."""
    edit, options, outcome = REPORTED[name]
    text = edit(docs_example())
    assert text != docs_example(), "the edit no longer applies to the documented example"
    seed = Seed(name, "m.uvm", "m.uvm", {"m.uvm": text})
    (tmp_path / "m.uvm").write_text(text, encoding="utf-8")
    code, out, err = timed(HANG_SECONDS, _run, tmp_path, "m.uvm", options)
    assert check_outcome(tmp_path, seed, text, code, out, err, options) == outcome, err
