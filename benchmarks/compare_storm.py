#!/usr/bin/env python3
"""uvcheck against Storm on the same MDPs: wall time, peak memory, and agreement.

For every case (a .uvm model and a horizon) this script

1. runs `uvcheck MODEL --horizon T --json -q -p PROP` in a subprocess, exactly as a user
   would, and measures its wall time (around the subprocess, so Python start-up, parsing,
   building, counting and solving are all included) and its peak resident memory (the
   child's own ru_maxrss, from os.wait4 on that child);
2. exports the same MDP with `uvcheck ... --export-prism FILE` (not timed) and runs Storm
   (stormpy) on it in a separate subprocess — this script started with `--storm-runner` —
   which times parsing + building and model checking itself and prints JSON; the wall time
   and peak memory of that subprocess are measured the same way as for uvcheck;
3. checks that the two values agree (relative 1e-6) and that the state, choice and
   transition counts are equal; a row that does not is marked FAIL.

Run it from anywhere with the Python that has uvcheck and stormpy installed:

    python benchmarks/compare_storm.py                 # the default cases (a few minutes)
    python benchmarks/compare_storm.py --large         # also the 5-12 million state cases
    python benchmarks/compare_storm.py --markdown --cases uv_tiny@5min,uv_tiny_fc@10min

Only the standard library is imported here (numpy, scipy and stormpy are imported by the
children), so this process stays small: Linux starts a child's ru_maxrss at the RSS of the
process that forked it, and a small parent keeps the measured peaks the children's own.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
PROPERTY = 'R{"reward"}max=? [ F "end" ]'
RELATIVE = 1e-6
ABSOLUTE = 1e-9
TIME_TARGET = 30.0   # uvcheck total <= 1/30 of Storm's build + check
MEMORY_TARGET = 8.0  # uvcheck peak <= 1/8 of Storm's peak

DEFAULT_CASES = [
    ("models/uv_tiny.uvm", "5min"),
    ("models/uv_tiny.uvm", "7.5min"),
    ("models/uv_tiny.uvm", "8.5min"),  # 1.4 million states: the low end of the target range
    ("models/uv_tiny.uvm", "10min"),
    ("models/uv_tiny_fc.uvm", "5min"),
    ("models/uv_tiny_fc.uvm", "7.5min"),
    ("models/uv_tiny_fc.uvm", "8.5min"),
    ("models/uv_tiny_fc.uvm", "10min"),
]
# About 5, 5, 7 and 12 million explicit states; Storm needs minutes and gigabytes for these.
LARGE_CASES = [
    ("models/uv_tiny.uvm", "12.5min"),
    ("models/uv_tiny_fc.uvm", "12.5min"),
    ("models/uv_tiny.uvm", "15min"),
    ("models/uv_tiny.uvm", "20min"),
]


# ---------------------------------------------------------------- the Storm runner (child)

def storm_build(prism_file: str, formula: str):
    """Import stormpy, parse the PRISM file and the formula and build the MDP, timed:
    (stormpy, the model, the properties, {import_s, parse_s, build_s}); build_s counts
    parsing the file and the property and building the MDP."""
    clock = time.perf_counter()
    import stormpy
    import stormpy.info
    imported = time.perf_counter() - clock
    clock = time.perf_counter()
    program = stormpy.parse_prism_program(prism_file)
    properties = stormpy.parse_properties(formula, program)
    parsed = time.perf_counter() - clock
    model = stormpy.build_model(program, properties)
    built = time.perf_counter() - clock
    return stormpy, model, properties, {"import_s": imported, "parse_s": parsed,
                                        "build_s": built}


def storm_runner(prism_file: str, formula: str) -> None:
    """Build and check one property with Storm; print the result as JSON on stdout."""
    stormpy, model, properties, times = storm_build(prism_file, formula)
    clock = time.perf_counter()
    result = stormpy.model_checking(model, properties[0], only_initial_states=True)
    value = result.get_value(model.initial_states[0])
    checked = time.perf_counter() - clock
    print(json.dumps({
        "value": "inf" if math.isinf(value) else value,
        "states": model.nr_states,
        "choices": model.nr_choices,
        "transitions": model.nr_transitions,
        **times,
        "check_s": checked,
        "storm_version": stormpy.info.storm_version(),
    }))


def export_prism(command: list[str], prism: Path) -> str | None:
    """Run a uvcheck `command` with `--no-count --export-prism prism` (not timed); the
    failure as a short text, or None."""
    export = subprocess.run([*command, "--no-count", "--export-prism", str(prism)],
                            cwd=REPO, capture_output=True, text=True)
    if export.returncode != 0:
        return f"export failed: {export.stderr.strip()[-120:]}"
    return None


def load_line(before: float) -> tuple[str, str]:
    """The report's line on the machine's load, given the load average before the run."""
    return ("load", f"1-minute load average {before:.1f} before, "
                    f"{os.getloadavg()[0]:.1f} after (other processes share the cores)")


# ---------------------------------------------------------------- measured subprocesses

@dataclass
class Measured:
    """One child process: wall time, its own peak RSS, how it ended."""

    wall_s: float
    maxrss_kib: int
    cpu_s: float                   # user + system time of the child
    exit_code: int                 # negative: killed by that signal
    stdout: str
    stderr: str
    reason: str | None = None      # set when this script stopped it (timeout, memory)

    @property
    def ok(self) -> bool:
        return self.exit_code == 0 and self.reason is None

    def failure(self) -> str:
        if self.reason:
            return self.reason
        if self.exit_code < 0:
            name = signal.Signals(-self.exit_code).name
            hint = " (out of memory?)" if self.exit_code == -signal.SIGKILL else ""
            return f"killed by {name}{hint}"
        last = (self.stderr.strip().splitlines() or ["no message"])[-1]
        return f"exit {self.exit_code}: {last[:120]}"


def _rss_kib(pid: int) -> int:
    try:
        with open(f"/proc/{pid}/status") as status:
            for line in status:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except (OSError, ValueError):
        pass
    return 0


def run_measured(argv: list[str], timeout: float | None = None,
                 memory_limit_kib: int | None = None) -> Measured:
    """Run argv (cwd: the repository) and measure exactly that child with os.wait4."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        proc = subprocess.Popen(argv, stdout=out, stderr=err, stdin=subprocess.DEVNULL,
                                cwd=REPO)
        pidfd = os.pidfd_open(proc.pid) if hasattr(os, "pidfd_open") else None
        reasons: list[str] = []
        finished = threading.Event()

        def kill(reason: str) -> None:
            reasons.append(reason)
            if pidfd is not None:  # a pidfd cannot signal a recycled pid
                signal.pidfd_send_signal(pidfd, signal.SIGKILL)
            else:
                os.kill(proc.pid, signal.SIGKILL)

        def watch() -> None:
            while not finished.wait(0.1):
                if timeout is not None and time.perf_counter() - start > timeout:
                    return kill(f"timeout after {timeout:g} s")
                if memory_limit_kib is not None and _rss_kib(proc.pid) > memory_limit_kib:
                    return kill(f"memory above {memory_limit_kib / 2**20:.1f} GB")

        watcher = threading.Thread(target=watch, daemon=True)
        watcher.start()
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - start
        finished.set()
        watcher.join()
        if pidfd is not None:
            os.close(pidfd)
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
        out.seek(0)
        err.seek(0)
        return Measured(wall, usage.ru_maxrss, usage.ru_utime + usage.ru_stime, proc.returncode,
                        out.read().decode(errors="replace"),
                        err.read().decode(errors="replace"), reasons[0] if reasons else None)


# ---------------------------------------------------------------- one case

@dataclass
class Case:
    model: str      # path relative to the repository (or absolute, as given)
    horizon: str

    @property
    def name(self) -> str:
        return f"{Path(self.model).stem}@{self.horizon}"


@dataclass(kw_only=True)
class PeerRow:
    """What every benchmark row holds of the two tools: their answers (JSON) or failures,
    and the disagreements found (see `both_answered`)."""

    uv: dict | None = None            # uvcheck's JSON
    uv_error: str | None = None
    storm: dict | None = None         # the Storm runner's JSON
    storm_error: str | None = None
    problems: list[str] = field(default_factory=list)


@dataclass
class Row(PeerRow):
    case: Case
    uv_wall_s: float | None = None    # minimum over --repeat runs
    uv_walls: list[float] = field(default_factory=list)
    uv_rss_kib: int | None = None     # maximum over the runs
    uv_cpu_s: float | None = None     # of the fastest run
    storm_wall_s: float | None = None
    storm_rss_kib: int | None = None
    storm_cpu_s: float | None = None

    # ---- derived
    @property
    def uv_value(self) -> float | None:
        return _number(self.uv["values"][PROPERTY.strip()]) if self.uv else None

    @property
    def storm_value(self) -> float | None:
        return _number(self.storm["value"]) if self.storm else None

    @property
    def time_ratio(self) -> float | None:
        if self.storm and self.uv_wall_s:
            return self.storm_wall_s / self.uv_wall_s
        return None

    @property
    def target_time_ratio(self) -> float | None:
        """Storm's build + check over uvcheck's total: the project's target is >= 30."""
        if self.storm and self.uv_wall_s:
            return (self.storm["build_s"] + self.storm["check_s"]) / self.uv_wall_s
        return None

    @property
    def memory_ratio(self) -> float | None:
        if self.storm and self.uv_rss_kib:
            return self.storm_rss_kib / self.uv_rss_kib
        return None


def _number(value) -> float:
    return math.inf if value == "inf" else float(value)


def uvcheck_command(uvcheck: str, case: Case, *extra: str) -> list[str]:
    return [uvcheck, case.model, "--horizon", case.horizon, "--json", "-q", "-p", PROPERTY,
            *extra]


def property_formula(props_text: str, name: str) -> str:
    """The formula of the benchmarked property in an exported .props file.

    Lines are `"NAME": FORMULA`. The property is found by its name (split off at the last
    `": `, so names with quotes are read whole); if the exporter renamed it (names that are
    not identifiers), it is the last line: uvcheck exports the ad hoc properties last, and
    with -p answers only those.
    """
    lines = [line for line in props_text.splitlines() if line.strip()]
    for line in lines:
        head, sep, formula = line.rpartition('": ')
        if sep and head.startswith('"') and head[1:] == name:
            return formula.strip()
    if not lines:
        raise ValueError("the exported properties file is empty")
    head, sep, formula = lines[-1].rpartition('": ')
    return (formula if sep else lines[-1]).strip()


def run_case(case: Case, args, uvcheck: str) -> Row:
    row = Row(case)
    with tempfile.TemporaryDirectory(prefix="compare_storm_") as tmp:
        # (1) uvcheck as a user runs it
        for _ in range(args.repeat):
            run = run_measured(uvcheck_command(uvcheck, case), timeout=args.timeout)
            if not run.ok:
                row.uv_error = run.failure()
                break
            if not row.uv_walls or run.wall_s < min(row.uv_walls):
                row.uv = json.loads(run.stdout)   # the timings of the fastest run
                row.uv_cpu_s = run.cpu_s
            row.uv_walls.append(run.wall_s)
            row.uv_rss_kib = max(row.uv_rss_kib or 0, run.maxrss_kib)
        if row.uv_walls:
            row.uv_wall_s = min(row.uv_walls)
        # (2) the same MDP in the PRISM language, then Storm (or an earlier Storm run)
        earlier = args.reused.get(case.name)
        if earlier:
            row.storm = earlier["storm"]
            row.storm_wall_s = earlier["storm_wall_s"]
            row.storm_rss_kib = earlier["storm_maxrss_kib"]
            row.storm_cpu_s = earlier.get("storm_cpu_s")
            return finish(row)
        prism = Path(tmp) / "model.prism"
        row.storm_error = export_prism(uvcheck_command(uvcheck, case), prism)
        if row.storm_error:
            return finish(row)
        formula = property_formula(prism.with_suffix(".props").read_text(), PROPERTY.strip())
        for _ in range(args.storm_repeat):
            run = run_measured([sys.executable, str(Path(__file__).resolve()), "--storm-runner",
                                str(prism), formula],
                               timeout=args.timeout, memory_limit_kib=args.storm_memory_kib)
            if not run.ok:
                row.storm_error = run.failure()
                row.storm = None
                break
            if row.storm_wall_s is None or run.wall_s < row.storm_wall_s:
                row.storm = json.loads(run.stdout)
                row.storm_wall_s = run.wall_s
                row.storm_cpu_s = run.cpu_s
            row.storm_rss_kib = max(row.storm_rss_kib or 0, run.maxrss_kib)
    return finish(row)


def both_answered(row: PeerRow) -> bool:
    """Whether uvcheck and Storm both answered the row; records uvcheck's failure among the
    row's problems."""
    if row.uv_error:
        row.problems.append(f"uvcheck: {row.uv_error}")
    return bool(row.uv and row.storm)


def finish(row: Row) -> Row:
    """(3) agreement of values and counts."""
    if not both_answered(row):
        return row
    ours, theirs = row.uv_value, row.storm_value
    if math.isinf(ours) or math.isinf(theirs):
        if ours != theirs:
            row.problems.append(f"value {ours} vs Storm {theirs}")
    elif abs(ours - theirs) > max(RELATIVE * abs(theirs), ABSOLUTE):
        row.problems.append(f"value {ours!r} vs Storm {theirs!r} "
                            f"(relative {abs(ours - theirs) / max(abs(theirs), 1e-300):.1e})")
    for key in ("states", "choices", "transitions"):
        if row.uv[key] != row.storm[key]:
            row.problems.append(f"{key} {row.uv[key]} vs Storm {row.storm[key]}")
    return row


# ---------------------------------------------------------------- the report

def _git(*args: str) -> str:
    try:
        return subprocess.run(["git", *args], cwd=REPO, capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


def _version(package: str) -> str:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return "not installed"


def environment() -> list[tuple[str, str]]:
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    ram = "unknown"
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                ram = f"{int(line.split()[1]) / 2**20:.1f} GB"
    except OSError:
        pass
    commit = _git("rev-parse", "--short", "HEAD") or "unknown"
    if _git("status", "--porcelain", "--untracked-files=no"):
        commit += " (with uncommitted changes)"
    return [
        ("machine", f"{cpu}, {os.cpu_count()} cores, {ram} RAM, {platform.system()} "
                    f"{platform.release()}"),
        ("software", f"Python {platform.python_version()}, numpy {_version('numpy')}, "
                     f"scipy {_version('scipy')}, stormpy {_version('stormpy')}, "
                     f"uvcheck {_version('uvcheck')}"),
        ("commit", commit),
    ]


def _s(x: float | None) -> str:
    return "—" if x is None else (f"{x:.2f}" if x < 100 else f"{x:.0f}")


def _mb(kib: int | None) -> str:
    return "—" if kib is None else f"{kib / 1024:.0f}"


def _ratio(x: float | None) -> str:
    return "—" if x is None else f"{x:.2f}×" if x < 10 else f"{x:.1f}×"


def table_rows(rows: list[Row]) -> tuple[list[str], list[list[str]]]:
    header = ["model", "horizon (steps)", "states", "transitions", "uvcheck s", "uvcheck MB",
              "Storm build s", "Storm check s", "Storm total s", "Storm MB", "time ratio",
              "memory ratio", "values", "target (30× time, 8× memory)"]
    body = []
    for r in rows:
        steps = f" ({r.uv['horizon_steps']})" if r.uv else ""
        states = r.uv["states"] if r.uv else (r.storm or {}).get("states")
        transitions = r.uv["transitions"] if r.uv else (r.storm or {}).get("transitions")
        storm = r.storm or {}
        storm_cells = ([_s(storm["build_s"]), _s(storm["check_s"]), _s(r.storm_wall_s),
                        _mb(r.storm_rss_kib)] if r.storm else
                       [f"— ({r.storm_error})", "—", "—", "—"])
        if r.problems:
            agreement = "FAIL: " + "; ".join(r.problems)
        elif r.uv and r.storm:
            agreement = "agree"
        else:
            agreement = "—"
        if r.target_time_ratio is not None:
            time_ok = "met" if r.target_time_ratio >= TIME_TARGET else "not met"
            memory_ok = "met" if r.memory_ratio >= MEMORY_TARGET else "not met"
            target = (f"time {time_ok} ({_ratio(r.target_time_ratio)}), "
                      f"memory {memory_ok}")
        else:
            target = "—"
        body.append([Path(r.case.model).name, f"{r.case.horizon}{steps}",
                     f"{states:,}" if states is not None else "—",
                     f"{transitions:,}" if transitions is not None else "—",
                     _s(r.uv_wall_s), _mb(r.uv_rss_kib), *storm_cells,
                     _ratio(r.time_ratio), _ratio(r.memory_ratio), agreement, target])
    return header, body


def timing_rows(rows: list[Row]) -> tuple[list[str], list[list[str]]]:
    header = ["model", "horizon", "properties solved", "parse s", "build s", "count s",
              "solve s", "start-up and output s", "uvcheck CPU s", "uvcheck runs s",
              "Storm CPU s"]
    body = []
    for r in rows:
        if not r.uv:
            continue
        t = r.uv["timings_seconds"]
        inside = sum(t.values())
        body.append([Path(r.case.model).name, r.case.horizon, str(len(r.uv["values"])),
                     *(_s(t.get(k)) for k in ("parse", "build", "count", "solve")),
                     _s(r.uv_wall_s - inside), _s(r.uv_cpu_s),
                     ", ".join(f"{w:.2f}" for w in r.uv_walls), _s(r.storm_cpu_s)])
    return header, body


def render(header: list[str], body: list[list[str]], markdown: bool) -> str:
    numeric = [all(_looks_numeric(row[i]) for row in body) for i in range(len(header))]
    if markdown:
        lines = ["| " + " | ".join(header) + " |",
                 "|" + "|".join("---:" if n else "---" for n in numeric) + "|"]
        lines += ["| " + " | ".join(row) + " |" for row in body]
        return "\n".join(lines)
    widths = [max(len(h), *(len(row[i]) for row in body)) if body else len(h)
              for i, h in enumerate(header)]

    def line(cells):
        return "  ".join(c.rjust(w) if n else c.ljust(w)
                         for c, w, n in zip(cells, widths, numeric)).rstrip()
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in body])


def _looks_numeric(cell: str) -> bool:
    return cell.replace(",", "").replace(".", "").replace("×", "").isdigit() or cell == "—"


# ---------------------------------------------------------------- command line

def parse_cases(text: str) -> list[Case]:
    known = {Case(m, h).name: Case(m, h) for m, h in DEFAULT_CASES + LARGE_CASES}
    cases = []
    for item in filter(None, (s.strip() for s in text.split(","))):
        if item in known:
            cases.append(known[item])
            continue
        model, sep, horizon = item.rpartition("@")
        if not sep:
            raise SystemExit(f"--cases: {item!r} is not NAME@HORIZON (known: "
                             f"{', '.join(known)})")
        path = Path(model)
        if not path.suffix:
            path = Path("models") / f"{model}.uvm"
        if not (REPO / path).exists():
            raise SystemExit(f"--cases: no model {path}")
        cases.append(Case(str(path), horizon))
    return cases


def default_memory_limit_kib() -> int | None:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return int(int(line.split()[1]) * 0.9)
    except OSError:
        pass
    return None


def load_storm_results(path: Path | None) -> tuple[dict[str, dict], str | None]:
    """Storm measurements by case name from a --json-out file, and a note saying so."""
    if path is None:
        return {}, None
    data = json.loads(path.read_text())
    rows = data["rows"] if isinstance(data, dict) else data
    header = data.get("header", {}) if isinstance(data, dict) else {}
    reused = {r["case"]: r for r in rows if r.get("storm")}
    where = f" (commit {header['commit']})" if "commit" in header else ""
    return reused, f"Storm measurements reused from {path.name}{where} for "


def find_uvcheck() -> str:
    beside = Path(sys.executable).parent / "uvcheck"
    found = str(beside) if beside.exists() else shutil.which("uvcheck")
    if not found:
        raise SystemExit("no uvcheck executable next to this Python or on PATH "
                         "(pip install the repository first)")
    return found


def ran_as_storm_runner(argv: list[str], runner, script: str) -> bool:
    """Whether `argv` asks for the script's Storm child (`--storm-runner PRISM_FILE
    FORMULA`); if so, `runner(PRISM_FILE, FORMULA)` has run."""
    if argv[:1] != ["--storm-runner"]:
        return False
    if len(argv) != 3:
        raise SystemExit(f"usage: {script} --storm-runner PRISM_FILE FORMULA")
    runner(argv[1], argv[2])
    return True


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if ran_as_storm_runner(argv, storm_runner, "compare_storm.py"):
        return 0
    parser = argparse.ArgumentParser(
        description="Time and peak memory of uvcheck and of Storm on the same MDPs, and "
                    "whether their values and state counts agree.",
        epilog="Cases are NAME@HORIZON, e.g. uv_tiny@10min or models/uv_tiny_fc.uvm@5min.")
    parser.add_argument("--cases", help="comma-separated cases instead of the default set")
    parser.add_argument("--large", action="store_true",
                        help="also run the large cases: " + ", ".join(
                            Case(m, h).name for m, h in LARGE_CASES))
    parser.add_argument("--markdown", action="store_true", help="print Markdown tables")
    parser.add_argument("--timeout", type=float, default=900.0,
                        help="seconds allowed per run (default 900)")
    parser.add_argument("--storm-memory", type=float, metavar="GB",
                        help="stop a Storm run whose RSS passes GB (default 90%% of RAM)")
    parser.add_argument("--repeat", type=int, default=1,
                        help="uvcheck runs per case; the minimum wall time is reported")
    parser.add_argument("--storm-repeat", type=int, default=1,
                        help="Storm runs per case (default 1)")
    parser.add_argument("--json-out", type=Path, metavar="FILE", help="also save raw results")
    parser.add_argument("--reuse-storm", type=Path, metavar="FILE",
                        help="take the Storm measurements of the cases it has from a file "
                             "written by --json-out (uvcheck is run again, and its values and "
                             "counts are checked against those)")
    args = parser.parse_args(argv)
    if args.repeat < 1 or args.storm_repeat < 1:
        parser.error("--repeat and --storm-repeat must be at least 1")
    args.storm_memory_kib = (int(args.storm_memory * 2**20) if args.storm_memory
                             else default_memory_limit_kib())
    cases = parse_cases(args.cases) if args.cases else [Case(m, h) for m, h in DEFAULT_CASES]
    if args.large:
        cases += [Case(m, h) for m, h in LARGE_CASES if Case(m, h) not in cases]
    uvcheck = find_uvcheck()
    args.reused, reused_note = load_storm_results(args.reuse_storm)

    shown = " ".join(["python benchmarks/compare_storm.py", *argv])
    env = environment()
    commit = dict(env)["commit"]
    head = [("command", shown), *env,
            ("property", PROPERTY),
            ("measured", f"uvcheck: min wall time of {args.repeat} run(s); Storm: "
                         f"{args.storm_repeat} run(s); peak = max RSS of the process; "
                         f"MB = 2^20 bytes")]
    if reused_note:
        used = [c.name for c in cases if c.name in args.reused]
        head.append(("reused", reused_note + (", ".join(used) or "no case")))
    print("\n".join(f"{k + ':':<10} {v}" for k, v in head), flush=True)

    load_before = os.getloadavg()[0]
    rows = []
    for case in cases:
        print(f"running {case.name} ...", file=sys.stderr, flush=True)
        try:
            row = run_case(case, args, uvcheck)
        except (OSError, ValueError, KeyError, json.JSONDecodeError) as err:
            row = finish(Row(case, storm_error=f"{type(err).__name__}: {err}"))
        rows.append(row)
        states = row.uv["states"] if row.uv else "?"
        print(f"  {case.name}: {states} states, uvcheck {_s(row.uv_wall_s)} s, Storm "
              f"{_s(row.storm_wall_s) if row.storm else row.storm_error}"
              + (f"  FAIL: {'; '.join(row.problems)}" if row.problems else ""),
              file=sys.stderr, flush=True)
    tail = [load_line(load_before)]
    commit_after = _git("rev-parse", "--short", "HEAD")
    if commit_after and not commit.startswith(commit_after):
        tail.append(("warning", f"HEAD moved to {commit_after} during the run"))
    storm_version = next((r.storm["storm_version"] for r in rows if r.storm), None)
    if storm_version:
        tail.append(("storm", f"Storm {storm_version} via stormpy, default settings "
                              "(sparse engine, default MDP solver)"))
    print("\n".join(f"{k + ':':<10} {v}" for k, v in tail))
    head += tail
    print()
    print(render(*table_rows(rows), args.markdown))
    print()
    print("uvcheck's own timings (from its --json output):")
    print()
    print(render(*timing_rows(rows), args.markdown))
    if args.json_out:
        args.json_out.write_text(json.dumps({"header": dict(head), "rows": [{
            "case": r.case.name,
            "uvcheck": {k: v for k, v in (r.uv or {}).items() if k != "file"} or None,
            "uvcheck_wall_s": r.uv_walls,
            "uvcheck_maxrss_kib": r.uv_rss_kib, "uvcheck_cpu_s": r.uv_cpu_s,
            "uvcheck_error": r.uv_error, "storm_cpu_s": r.storm_cpu_s,
            "storm": r.storm, "storm_wall_s": r.storm_wall_s,
            "storm_maxrss_kib": r.storm_rss_kib, "storm_error": r.storm_error,
            "problems": r.problems} for r in rows]}, indent=2, default=str) + "\n")
    return 1 if any(r.problems for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
