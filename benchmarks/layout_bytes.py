"""Where the reachable layout's bytes per configuration go, phase by phase.

For a generated floor (`reachable_fn.map_text`, seed 1) at a horizon, under I-AD-FN, runs
the check's pipeline in this process with `tracemalloc` (numpy's arrays are traced; the
interpreter and its libraries are not): the exploration, the build, the forward count and
one solve of `R{"reward"}max=? [ F "end" ]`, the peak reset before each phase. It prints
each phase's peak, the compiled model's arrays (keys, index, choice starts and actions, the
outcome matrix's columns, probabilities and row pointer, rewards, factors, the chance
nodes), all per reachable configuration, and the memory guard's estimate beside the
largest peak. `--whole` also runs the command as a user does (`uvcheck FILE --horizon T
--layout reachable -q -p ...` in a child) and reports its wall time and peak resident
memory; `--against DIR` does the same with another checkout's sources (a worktree of an
older commit), alternating, so that a ratio compares runs under the same load.

    python benchmarks/layout_bytes.py --floor ring_20 --horizon 60s
    python benchmarks/layout_bytes.py --floor ring_20 --horizon 50s --whole --against OLD
"""
from __future__ import annotations

import argparse
import gc
import json
import os
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import reachable_fn  # noqa: E402  (the seeded floors)

PROPERTY = 'R{"reward"}max=? [ F "end" ]'
VARIANT = "I-AD-FN"


def _nbytes(value) -> int:
    """The bytes of an array, a CSR matrix's three arrays, or a dict of arrays."""
    if value is None:
        return 0
    if isinstance(value, dict):
        return sum(_nbytes(v) for v in value.values())
    if hasattr(value, "_made"):  # a layout's factors: those decoded so far
        return _nbytes(value._made)
    if hasattr(value, "indptr"):
        return _nbytes(_values(value)) + int(value.indices.nbytes + value.indptr.nbytes)
    return int(getattr(value, "nbytes", 0))


def _values(matrix):
    """A matrix's values as stored: a coded one's codes and table, else its data."""
    return {"codes": matrix.codes, "table": matrix.table} if hasattr(matrix, "codes") else \
        matrix.data


def model_parts(mdp, layout) -> list[tuple[str, int]]:
    """(part, bytes) of the compiled model and its reachable layout."""
    o = mdp.outcomes
    return [("layout keys (configs + chance)", _nbytes(layout.keys) + _nbytes(layout.chance_keys)),
            ("earliest steps", _nbytes(mdp.earliest) + _nbytes(mdp.chance_earliest)),
            ("choice starts", _nbytes(mdp.choice_starts)),
            ("choice actions", _nbytes(mdp.choice_actions)),
            ("outcome columns (indices)", _nbytes(o.indices)),
            ("outcome probabilities (codes)" if hasattr(o, "codes") else
             "outcome probabilities (data)", _nbytes(_values(o))),
            ("outcome row pointer", _nbytes(o.indptr)),
            ("rewards per choice", _nbytes(mdp.rewards)),
            ("factors (those decoded)", _nbytes(mdp.factors)),
            ("chance matrix", _nbytes(mdp.chance))]


def traced(phase: str, run, peaks: dict):
    gc.collect()
    tracemalloc.reset_peak()
    clock = time.perf_counter()
    result = run()
    peaks[phase] = (tracemalloc.get_traced_memory()[1], time.perf_counter() - clock)
    return result


def in_process(path: Path, horizon: str, policy: bool, own: bool = False) -> None:
    from uvcheck import api
    from uvcheck.answers import answers
    from uvcheck.compiler.build import CompiledModel
    from uvcheck.compiler.spaces.free_navigation import free_navigation_actions
    from uvcheck.compiler.spaces.free_navigation_reachable import (
        ReachableFreeNavigationSpace,
        build_reachable,
    )
    from uvcheck.compiler.spaces.reachable import Explorer, SolveNeeds, reachable_bytes
    from uvcheck.engine.reachability import model_size

    # a model file's own properties (what its check answers), a floor's the one above
    job = api.prepare(path, horizon, properties=() if own else (PROPERTY,), variant=VARIANT)
    mission, variant, steps = job.mission, job.variant, job.horizon_steps
    peaks: dict[str, tuple[int, float]] = {}
    tracemalloc.start()

    def exploration():  # (as `explore` runs it, with the guard's counts kept)
        explorer = Explorer(mission, variant, steps)
        explorer.start()
        for tau in range(steps + 1):
            explorer.step(tau)
        return explorer.layout(), explorer.size(), explorer.met_by_step()

    layout, size, met = traced("explore", exploration, peaks)
    actions = free_navigation_actions(mission, variant)
    mdp = traced("build", lambda: build_reachable(layout, actions), peaks)
    counted = traced("count", lambda: model_size(mdp), peaks)
    compiled = CompiledModel(ReachableFreeNavigationSpace(mission, variant, layout), steps, mdp,
                             ())
    found = traced("solve", lambda: answers(compiled, job.properties, keep_policy=policy),
                   peaks)
    tracemalloc.stop()
    value = [answer.value for answer in found.values()]
    n = layout.n_configs
    print(f"{path.stem} at {horizon}, {VARIANT}: {n:,} configurations, {layout.n_chance:,} "
          f"chance nodes, {mdp.n_choices:,} choices (counted in the exploration: "
          f"{size.choices:,}), {mdp.outcomes.nnz:,} outcome entries ({size.entries:,}); "
          f"{counted.states:,} states, {counted.transitions:,} transitions; value {value!r}")
    print(f"\n{'the compiled model':34} {'MB':>9} {'B/config':>9}")
    total = 0
    for part, b in model_parts(mdp, layout):
        total += b
        print(f"{part:34} {b / 1e6:9.1f} {b / n:9.1f}")
    print(f"{'total':34} {total / 1e6:9.1f} {total / n:9.1f}")
    print(f"\n{'phase (tracemalloc peak)':34} {'MB':>9} {'B/config':>9} {'s':>7}")
    for phase, (peak, seconds) in peaks.items():
        print(f"{phase:34} {peak / 1e6:9.1f} {peak / n:9.1f} {seconds:7.2f}")
    from uvcheck.compiler.labels import property_reads_levels
    needs = SolveNeeds(policy, any(property_reads_levels(p) for p in job.properties))
    guess = reachable_bytes(size, steps, layout.dists.longest_delay, met, needs)
    model = reachable_bytes(size, steps, layout.dists.longest_delay, met, needs, phase=None)
    print(f"\n{'the guard, by phase':34} {'estimate':>9} {'traced':>9} (MB, the model's "
          f"{model / 1e6:.1f} and {total / 1e6:.1f} included)")
    for phase in ("build", "count", "solve"):
        part = reachable_bytes(size, steps, layout.dists.longest_delay, met, needs, phase)
        print(f"{phase:34} {part / 1e6:9.1f} {peaks[phase][0] / 1e6:9.1f}")
    top = max(p for p, _ in peaks.values())
    print(f"\nguard estimate{' (policy kept)' if policy else ''} {guess / 1e6:.1f} MB "
          f"({guess / n:.1f} B/config), largest traced peak {top / 1e6:.1f} MB: "
          f"estimate/peak {guess / top:.2f}")


def whole_command(python: str, src: Path | None, path: Path, horizon: str, budget: str
                  ) -> dict:
    """One `uvcheck FILE --horizon T --layout reachable --json -q -p ... --max-memory B` in
    a child process: its wall time, peak resident memory, exit code and answer."""
    env = dict(os.environ)
    if src is not None:  # another checkout's package on the path instead of this one
        env["PYTHONPATH"] = str(src)
    code = ("import sys; from uvcheck.cli import main; sys.argv = ['uvcheck'] + sys.argv[1:]; "
            "main()")
    argv = [python, "-c", code, str(path), "--horizon", horizon, "--layout", "reachable",
            "--json", "-q", "-p", PROPERTY, "--max-memory", budget]
    with tempfile.TemporaryFile("w+") as out_file, tempfile.TemporaryFile("w+") as err_file:
        clock = time.perf_counter()
        child = subprocess.Popen(argv, env=env, stdout=out_file, stderr=err_file, text=True)
        _, status, usage = os.wait4(child.pid, 0)  # (this child's own peak)
        wall = time.perf_counter() - clock
        out_file.seek(0)
        err_file.seek(0)
        out, err = out_file.read(), err_file.read()
    code = os.waitstatus_to_exitcode(status)
    row = {"wall_s": round(wall, 2), "exit": code, "budget": budget,
           "peak_mb": round(usage.ru_maxrss / 1024, 1)}
    if code == 0:
        answer = json.loads(out)
        row.update(states=answer["states"], choices=answer["choices"],
                   transitions=answer["transitions"], value=answer["values"][PROPERTY],
                   timings=answer["timings_seconds"])
    else:
        row["error"] = err.strip().splitlines()[-1] if err.strip() else ""
    return row


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--floor", default="ring_20", help="KIND_N, e.g. ring_20")
    parser.add_argument("--model", type=Path, help="a model file instead of a floor")
    parser.add_argument("--horizon", default="60s")
    parser.add_argument("--whole", action="store_true", help="also the whole command's peak")
    parser.add_argument("--against", type=Path,
                        help="a checkout of another commit: its whole command too")
    parser.add_argument("--runs", type=int, default=1, help="whole-command runs each")
    parser.add_argument("--no-trace", action="store_true", help="skip the traced pipeline")
    parser.add_argument("--policy", action="store_true", help="the solve keeps its policy")
    parser.add_argument("--max-memory", default="20GB", help="the whole command's budget")
    parser.add_argument("--out", type=Path, help="append the whole commands' rows (JSON lines)")
    args = parser.parse_args(argv)
    kind, n = args.floor.rsplit("_", 1)
    with tempfile.TemporaryDirectory() as folder:
        path = args.model or Path(folder) / f"{args.floor}.uvm"
        if not args.model:
            path.write_text(reachable_fn.model_text(kind, int(n), 1, VARIANT))
        if not args.no_trace:
            in_process(path, args.horizon, args.policy, own=args.model is not None)
        if args.whole or args.against:
            print(f"\n{'whole command':34} {'wall s':>9} {'peak MB':>9}  answer")
            runs = [("this checkout", _commit(HERE.parent), None)]
            if args.against:
                runs.append(("--against", _commit(args.against), _sources(args.against)))
            for _ in range(args.runs):
                for label, commit, src in runs:
                    row = whole_command(sys.executable, src, path, args.horizon,
                                        args.max_memory)
                    row.update(floor=args.model.name if args.model else args.floor,
                               horizon=args.horizon, variant=VARIANT, commit=commit,
                               date=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                               load=os.getloadavg()[0])
                    answer = (f"{row['states']:,} states, {row['value']!r}" if row["exit"] == 0
                              else row["error"])
                    print(f"{label + ' ' + commit:34} {row['wall_s']:9.2f} "
                          f"{row['peak_mb']:9.0f}  {answer}")
                    if args.out:
                        with args.out.open("a") as out:
                            out.write(json.dumps(row) + "\n")
    return 0


def _commit(checkout: Path) -> str:
    """The checkout's commit, as `git log` abbreviates it ("?" outside a repository: an
    exported tree names its commit in its folder's name)."""
    found = subprocess.run(["git", "-C", str(checkout), "rev-parse", "--short", "HEAD"],
                           capture_output=True, text=True)
    return found.stdout.strip() if found.returncode == 0 else checkout.name


def _sources(checkout: Path) -> Path:
    """A folder to put on PYTHONPATH so that `uvcheck.*` imports the checkout's sources:
    the package maps src/uvcheck, compiler/, engine/, grammar/ and models/ together (see
    pyproject.toml), so the folder is a `uvcheck` of links to them, made once beside it."""
    farm = checkout.resolve() / ".layout_bytes_path"
    package = farm / "uvcheck"
    if not package.exists():
        package.mkdir(parents=True)
        for entry in (checkout / "src" / "uvcheck").iterdir():
            (package / entry.name).symlink_to(entry.resolve())
        for name in ("compiler", "engine", "grammar", "models"):
            (package / name).symlink_to((checkout / name).resolve())
    return farm


if __name__ == "__main__":
    raise SystemExit(main())
