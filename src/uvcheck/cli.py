"""The `uvcheck` command line: a thin layer over `uvcheck.api`."""
from __future__ import annotations

import errno
import importlib
import io
import math
import os
import re
import sys
from pathlib import Path
from typing import NoReturn

import click

from uvcheck import __version__
from uvcheck.errors import (
    BudgetError,
    UsageError,
    UvcheckError,
    parameter,
    python_spelling,
    spelling,
)

__all__ = ["INTERNAL_ERROR_EXIT", "main"]

INTERNAL_ERROR_EXIT = 70  # EX_SOFTWARE of sysexits.h: a bug, not the input

CHECK_EXAMPLES = """
\b
Examples:
  uvcheck models/uv_tiny.uvm --horizon 10min
  uvcheck models/uv_tiny.uvm --horizon 600 --model I-ST-FN
  uvcheck models/uv_tiny.uvm --horizon 5min -p 'Pmax=? [ F "all_treated" ]'
  uvcheck models/uv_tiny.uvm --horizon 5min --json
  uvcheck models/uv_tiny.uvm --horizon 5min --export-prism /tmp/uv_tiny.prism
  uvcheck models/maps/library_100.uvm --model S-ST-TSP --show-tour
  uvcheck models/uv_tiny.uvm --horizon 10min --engine bounded --gap 1% --time-limit 5min
\b
The horizon is a time bound T with a unit (s, min, h; a bare number is seconds); it
becomes H = floor(T / time_step) steps. With -p, only those queries are answered;
without, the model's own properties, or R{"reward"}max=? [ F "end" ] if it has none.
"""

# Subcommand groups, imported only when used so that `uvcheck model.uvm` and `uvcheck --help`
# start fast: (module, attribute, the group's short help as its docstring gives it).
_LAZY_GROUPS = {
    "uv": ("uvcheck.uv.cli", "uv",
           "UV disinfection domain: irradiation model and distributions."),
    "maps": ("uvcheck.maps.cli", "maps", "Import, generate and plot topological maps."),
    "cleaning": ("uvcheck.cleaning.cli", "cleaning", "The cleaning domain: library and models."),
    "sweep": ("uvcheck.sweeps.cli", "sweep",
              "Run every cell of the sweep SPEC (a .toml file, or the name of a shipped spec)."),
    "report": ("uvcheck.report.cli", "report",
               "Write a mission report: map, answer, plan over time, executions (one HTML file)."),
}


class _MainGroup(click.Group):
    """`uvcheck MODEL ...` means `uvcheck check MODEL ...`; other words are subcommands."""

    def main(self, *args, **kwargs):
        """click's main; the help or the version (printed while the options are read,
        before `invoke`) into a full disk is the one line too."""
        try:
            return super().main(*args, **kwargs)
        except OSError as err:
            if not _is_stdout_error(err):
                raise
            _stdout_failed(err)

    def parse_args(self, ctx, args):
        lead = 0  # the main group's own options (--debug) come before the command
        while lead < len(args) and args[lead] == "--debug":
            lead += 1
        rest = args[lead:]
        if rest and rest[0] not in self.list_commands(ctx) and not rest[0].startswith("-"):
            args = [*args[:lead], "check", *rest]
        return super().parse_args(ctx, args)

    def list_commands(self, ctx):
        return sorted(set(super().list_commands(ctx)) | set(_LAZY_GROUPS))

    def invoke(self, ctx):
        """Every command fails the same way: one line on stderr, exit code 2 for what the
        user caused; 70 (EX_SOFTWARE) for anything else, a bug, unless --debug asks for its
        traceback. Click's own usage errors pass through as click prints them. Messages
        name the API's parameters as the command's flags (`_flag`)."""
        with spelling(lambda name, value: self._flag(ctx, name, value)):
            return self._invoke(ctx)

    def _flag(self, ctx, name: str, value: str) -> str:
        """A parameter of the API as the invoked command's option of that name spells it
        (`variant` is `--model`; a flag without its value), else as `--name-with-dashes`.
        The lazy groups keep the API's spelling: a sweep's cells run on workers, which
        spell a message as the API does, and its spec's keys are the API's names."""
        command = self.commands.get(ctx.invoked_subcommand or "")
        if command is None:
            return python_spelling(name, value)
        option = next((p for p in getattr(command, "params", ())
                       if isinstance(p, click.Option) and p.name == name), None)
        flag = next((o for o in option.opts if o.startswith("--")), None) if option else None
        flag = flag or "--" + name.replace("_", "-")
        return flag if value == "" or (option is not None and option.is_flag) else \
            f"{flag} {value}"

    def _invoke(self, ctx):
        from uvcheck.reading import noting_inputs
        try:
            with noting_inputs():  # so that no output replaces an input of this command
                done = super().invoke(ctx)
            _flush_stdout()  # a full disk or a closed pipe fails here, not at exit
            return done
        except (click.exceptions.ClickException, click.exceptions.Exit, click.Abort):
            raise
        except Exception as err:
            if ctx.params.get("debug"):
                raise
            if _is_stdout_error(err):
                _stdout_failed(err)
            if isinstance(err, MemoryError):
                from uvcheck.resources import out_of_memory
                err = out_of_memory()
            if isinstance(err, UvcheckError):
                click.echo(str(err) if err.pos is not None else f"uvcheck: error: {err}",
                           err=True)
                sys.exit(err.exit_code)
            message = " ".join(str(err).split())
            click.echo(f"uvcheck: internal error: {type(err).__name__}: {message} (please "
                       "report it; --debug shows the traceback)", err=True)
            sys.exit(INTERNAL_ERROR_EXIT)

    def format_commands(self, ctx, formatter):
        """The command list of --help, as click writes it, but with the lazy groups' help
        from `_LAZY_GROUPS` instead of importing them."""
        names = self.list_commands(ctx)
        limit = formatter.width - 6 - max(len(name) for name in names)
        rows = []
        for name in names:
            if name in _LAZY_GROUPS:  # (a bare command carries the help click shortens)
                stand_in = click.Command(name, help=_LAZY_GROUPS[name][2])
                rows.append((name, stand_in.get_short_help_str(limit)))
            elif not (command := self.get_command(ctx, name)).hidden:
                rows.append((name, command.get_short_help_str(limit)))
        with formatter.section("Commands"):
            formatter.write_dl(rows)

    def get_command(self, ctx, name):
        if name in _LAZY_GROUPS:
            module, attribute, _ = _LAZY_GROUPS[name]
            try:
                return getattr(importlib.import_module(module), attribute)
            except (ImportError, AttributeError):
                return None
        return super().get_command(ctx, name)


def _flush_stdout() -> None:
    """Flush the standard output; EBADF if it is closed (`>&-`: Python then has no
    sys.stdout, and click drops whatever is echoed to it)."""
    if sys.stdout is None:
        raise OSError(errno.EBADF, "it is closed")
    sys.stdout.flush()


def _is_stdout_error(err: BaseException) -> bool:
    """A failed write of the standard output: an OSError without a file name (every file
    uvcheck writes is named) of a full disk, a closed pipe or descriptor, a device error."""
    return isinstance(err, OSError) and err.filename is None and err.errno in (
        errno.ENOSPC, errno.EPIPE, errno.EIO, errno.EFBIG, errno.EBADF)


def _stdout_failed(err: OSError) -> NoReturn:
    _silence_stdout()
    click.echo(f"uvcheck: error: cannot write the standard output: {err.strerror}", err=True)
    sys.exit(2)


def _silence_stdout() -> None:
    """After a write to the standard output failed without a file name (/dev/full, a
    closed pipe; every file uvcheck writes is named), point it at /dev/null, so that the
    interpreter's own flush at exit does not fail a second time with a traceback."""
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, sys.stdout.fileno())
        os.close(null)
    except (OSError, ValueError, AttributeError, io.UnsupportedOperation):
        pass


def _return_freed_memory_to_the_os() -> None:
    """Ask glibc to serve every allocation of 1 MiB or more by mmap, so the big temporary
    arrays of one phase (build, count, solve) go back to the system when freed instead of
    staying in the heap and adding to the peak of the next phase. Measured on uv_tiny at
    8.5 min: peak RSS 177 -> 145 MB, same speed. Elsewhere (no glibc) this does nothing."""
    import ctypes  # (here, not at the top: `uvcheck --help` never gets this far)
    try:
        libc = ctypes.CDLL("libc.so.6")
        libc.mallopt(-3, 1 << 20)  # M_MMAP_THRESHOLD (fixed, so not raised dynamically)
        libc.mallopt(-1, 1 << 20)  # M_TRIM_THRESHOLD
    except (OSError, AttributeError):
        pass


def _check_progress(enabled: bool):
    """The progress bar of check: the count of the states, then each property's sweep."""
    from uvcheck.progress import ProgressBar
    return ProgressBar(enabled, "steps", lambda name: "counting states" if name == "count"
                       else f"solving {name}")


def _format_value(value: float) -> str:
    return "inf" if math.isinf(value) else f"{value:.10g}"


@click.group(cls=_MainGroup, context_settings={"help_option_names": ["-h", "--help"]},
             invoke_without_command=False,
             epilog="Run 'uvcheck check --help' for the options of the main job.\n"
             + CHECK_EXAMPLES)
@click.version_option(__version__, prog_name="uvcheck")
@click.option("--debug", is_flag=True, help="Show the traceback of an internal error (a bug) "
              "instead of its one line.")
def main(debug):
    """uvcheck: optimal time-bounded robot missions whose service difficulty is random.

    Give a .uvm model and a time bound; get the optimal expected reward and the answers to
    the model's properties, computed exactly on the explicit MDP.
    """
    _return_freed_memory_to_the_os()


# ---- options several commands take: each declared once ------------------------------------
def _shared(*declarations, **attributes):
    """An option several commands take, declared once; a command may give it its own help
    or default, e.g. `MAX_MEMORY(default="4GB")`."""
    def option(**own):
        return click.option(*declarations, **{**attributes, **own})
    return option


HORIZON = _shared("--horizon", "-T", metavar="T", help="Time bound, e.g. 10min, 90s, 1.5h "
                  "(default: the model's 'horizon' setting).")
ALPHA = _shared("--alpha", metavar="A1,A2,...", help="Time bound from the fractions of "
                "locations to bring to each level, e.g. 1,0,0 (instead of --horizon; see "
                "docs/experiments.md).")
VARIANT = _shared("--model", "variant", metavar="VARIANT", help="Planning model, e.g. I-AD-FN "
                  "(default: the model's planner block).")
MAX_MEMORY = _shared("--max-memory", metavar="SIZE", help="Memory budget, e.g. 8GB (default: "
                     "70% of the memory available); a larger model stops with an estimate "
                     "and a hint.")
WORKERS = _shared("--workers", type=int, metavar="N", help="Worker processes a multi(...) "
                  "query's sweeps run in (default: 2 where the model is large enough and the "
                  "process may use two cores, else 1); fewer if N do not fit in the memory "
                  "budget, with a note. The answer is the same for any N.")
LAYOUT = _shared("--layout", type=click.Choice(["auto", "dense", "reachable"]), default="auto",
                 show_default=True, help="Free navigation: number every level combination "
                 "(dense) or only the configurations the horizon reaches (reachable); the "
                 "values are the same.")
AS_JSON = _shared("--json", "as_json", is_flag=True, help="Machine-readable output on stdout.")
RUNS = _shared("--runs", "-n", type=int, default=1000, show_default=True,
               help="Number of executions.")
SEED = _shared("--seed", type=int, default=1, show_default=True, help="Random seed.")
NO_EXACT = _shared("--no-exact", is_flag=True, help="Skip the exact evaluations.")
QUIET = _shared("--quiet", "-q", is_flag=True, help="No progress lines on stderr.")
OUT_DIR = _shared("--out-dir", type=click.Path(file_okay=False, path_type=Path),
                  default=Path("."), show_default=True)


def _wrote(*paths) -> None:
    """Name each file a command wrote, on stderr (stdout stays the command's own output)."""
    for path in paths:
        click.echo(f"wrote {path}", err=True)


@main.command("check", epilog=CHECK_EXAMPLES)
@click.argument("model", type=click.Path(dir_okay=True, path_type=Path))
@HORIZON()
@ALPHA()
@VARIANT()
@click.option("--property", "-p", "properties", multiple=True, metavar="PROP",
              help="A PRISM-style query, e.g. 'Pmax=? [ F \"home\" ]' (repeatable).")
@AS_JSON()
@click.option("--export-prism", type=click.Path(dir_okay=False, path_type=Path),
              metavar="FILE", help="Also write the MDP in the PRISM language to FILE and its "
              "properties to FILE with suffix .props (m.prism and m.props).")
@click.option("--export-explicit", nargs=2, metavar="FORMAT FILE",
              type=(click.Choice(["drn", "prism", "umb"]), click.Path(dir_okay=False)),
              help="Also write the explicit MDP solved (states: time step and configuration, "
              "with the model's names) for Storm (drn, umb) or PRISM (prism: FILE.tra, .sta, "
              ".lab, .trew), and a formula per property to FILE with suffix .props.")
@click.option("--export-scheduler", type=click.Path(dir_okay=False), metavar="FILE.json",
              help="With --export-explicit: also write each property's optimal scheduler "
              "over the exported states (one choice per state) as JSON.")
@click.option("--no-count", is_flag=True, help="Skip counting the explicit states "
              "(saves a forward sweep on very large models).")
@MAX_MEMORY()
@click.option("--show-tour", is_flag=True, help="Print the fixed tour (order, leg times, "
              "total) that the TSP models follow.")
@click.option("--exact", is_flag=True, help="Also solve in exact rational arithmetic and print "
              "each value as a fraction (small models only: at most 200,000 reachable "
              "(configuration, time) pairs).")
@click.option("--curve", type=click.Path(dir_okay=False, path_type=Path), metavar="FILE",
              help="Also write each property's optimal value for every time bound 0..T, "
              "from the same sweep: a .csv table or a .png picture.")
@click.option("--pareto", type=click.Path(dir_okay=False, path_type=Path), metavar="FILE.png",
              help="Also draw the Pareto front of each multi(...) query whose objectives "
              "are all =? (of three or more: the pairwise projections).")
@click.option("--multi-precision", type=click.FloatRange(min=0, min_open=True, max=0.1),
              metavar="EPS", help="The precision of multi(...) answers that are searched for, "
              "relative to the objectives' magnitudes: Pareto fronts (default 1e-6) and "
              "optima of three or more objectives (default 1e-8); docs/language.md.")
@LAYOUT()
@WORKERS()
@QUIET(help="No progress bar.")
@click.option("--engine", type=click.Choice(["auto", "bounded"]), default="auto",
              show_default=True, help="auto: the exact optimum where it fits the memory "
              "budget; bounded: a certified interval [lower, upper] on the I-AD-FN optimum "
              "of R{\"reward\"}max=? [ F \"end\" ] at any map size, other queries refused "
              "(docs/bounds.md).")
@click.option("--gap", metavar="G", help="--engine bounded: stop the focused search once "
              "(U − L)/U is at most G, e.g. 1% (default: search until the interval closes "
              "or the budget is spent).")
@click.option("--time-limit", metavar="T", help="--engine bounded: stop the focused search "
              "after T, e.g. 5min (default: none).")
@click.option("--states", type=int, metavar="N", help="--engine bounded: expand at most N "
              "states in the focused search (default: 5000; 0: no search).")
def check_command(model, horizon, alpha, variant, properties, as_json, export_prism,
                  export_explicit, export_scheduler, no_count, max_memory, show_tour, exact,
                  curve, pareto, multi_precision, layout, workers, quiet, engine, gap,
                  time_limit, states):
    """Solve MODEL: the optimal value of each property at the initial state."""
    from uvcheck import api, outputs
    if engine == "bounded":
        _check_bounded(model, horizon, alpha, variant, properties, as_json, max_memory, quiet,
                       (states, gap, time_limit), export_prism=export_prism,
                       export_explicit=export_explicit, export_scheduler=export_scheduler,
                       exact=exact, curve=curve, pareto=pareto, show_tour=show_tour)
        return
    _bounded_only(gap=gap, time_limit=time_limit, states=states)
    if export_explicit or export_scheduler:  # a bad request stops before any work
        from uvcheck.explicit_export import check_request
        check_request(export_explicit, export_scheduler)
    _distinct_outputs(export_prism, export_explicit, export_scheduler, curve, pareto)
    job = api.prepare(model, horizon, alpha, variant, max_memory, tuple(properties))
    if curve is not None:  # a wrong output name stops before any work
        outputs.check_curve(curve, job.properties)
    if pareto is not None:
        outputs.check_pareto(pareto, job.properties)
    if export_prism is not None:  # text, so before the build, whatever the model's size
        _wrote(*outputs.write_prism(job, export_prism))
    try:
        result = api.check(job, count_states=not no_count,
                           progress=_check_progress(not quiet and not as_json), exact=exact,
                           layout=layout, curves=curve is not None,
                           multi_precision=multi_precision, workers=workers)
    except BudgetError as err:  # beyond the memory budget: say what still answers
        if _bounded_answers(err, job.properties):
            err.template += "; --engine bounded gives a certified interval on the I-AD-FN optimum"
        raise
    for warning in (*result.mission.warnings, *result.compiled.notes,
                    *_short(result.mission, result.horizon_seconds),
                    *(note for a in result.answers.values() for note in a.notes)):
        click.echo(warning, err=True)
    if curve is not None:
        _wrote(outputs.write_curve(curve, result))
    if pareto is not None:
        _wrote(outputs.write_pareto(pareto, result))
    if export_explicit or export_scheduler:
        _export_explicit(result, export_explicit, export_scheduler, max_memory)
    if show_tour and not as_json:
        click.echo(_tour_text(result) + "\n")
    click.echo(_as_json(result) if as_json else _as_text(result))


def _bounded_only(**given) -> None:
    """UsageError if an option of the bounded engine's search was given to the exact one."""
    used = [name for name, value in given.items() if value is not None]
    if used:
        raise UsageError(f"{parameter(used[0])} needs {parameter('engine', 'bounded')}")


def _bounded_answers(err: BudgetError, properties) -> bool:
    """Whether `--engine bounded` answers what the exact engine could not: the guard stopped
    a free-navigation build (a fixed tour over the budget is the bounded engine's own lower
    side) and the bound covers one of the properties asked."""
    from uvcheck import bounded
    from uvcheck.compiler.variants import NavigationMode, Variant
    return (err.build is not None
            and Variant.parse(err.build).navigation is NavigationMode.FREE
            and any(bounded.covered(prop) is None for prop in properties))


def _check_bounded(model, horizon, alpha, variant, properties, as_json, max_memory, quiet,
                   search, **exact_only) -> None:
    """--engine bounded: a certified interval on the I-AD-FN optimum per covered property."""
    from uvcheck import api, bounded
    bounded.exact_only_options(**exact_only)
    talk = None if quiet or as_json else (lambda line: click.echo(line, err=True))
    states, gap, time_limit = search
    result = api.check_bounded(model, horizon, tuple(properties), variant, max_memory, talk,
                               alpha, states, gap, time_limit)
    click.echo(_json_text(bounded.answers_json(result.mission, result.horizon_seconds,
                                               result.horizon_steps, result.answers))
               if as_json else bounded.answers_text(result.answers))


def _short(mission, horizon_seconds: float) -> tuple[str, ...]:
    """The warning of a bound shorter than one time step, if it is one."""
    warning = mission.short_horizon_warning(horizon_seconds)
    return (warning,) if warning else ()


def _distinct_outputs(export_prism, export_explicit, scheduler, curve, pareto) -> None:
    """No output of `check` replaces another one: refused before any work."""
    from uvcheck.files import check_distinct
    from uvcheck.outputs import prism_paths
    explicit: list = []
    if export_explicit:  # (the export's module brings scipy: only where it is asked for)
        from uvcheck.explicit_export import output_paths
        explicit = output_paths(*export_explicit)
    check_distinct([*(prism_paths(export_prism) if export_prism else ()), *explicit,
                    scheduler, curve, pareto])


def _export_explicit(result, export_explicit, scheduler, max_memory) -> None:
    """--export-explicit / --export-scheduler: write the files, naming each on stderr."""
    from uvcheck.explicit_export import export_checked
    fmt, path = export_explicit
    _wrote(*export_checked(result, fmt, path, scheduler, max_memory=max_memory))


def _tour_text(result) -> str:
    from uvcheck.compiler.tour import format_tour
    return format_tour(result.mission, result.tour())


def _json_text(data) -> str:
    """`--json` output (json is imported only when asked for)."""
    import json
    return json.dumps(data, indent=2)


def _as_json(result) -> str:
    size = result.size
    data = {
        "model": result.mission.name,
        "file": result.mission.source,
        "variant": result.compiled.variant.name,
        "layout": result.compiled.layout,
        "time_step_seconds": result.mission.time_step,
        "horizon_seconds": result.horizon_seconds,
        "horizon_steps": result.horizon_steps,
        "alpha": list(result.alpha.alpha) if result.alpha else None,
        "states": size.states if size else None,
        "choices": size.choices if size else None,
        "transitions": size.transitions if size else None,
        "properties": {p.name: p.text for p in result.properties},
        "values": {p.name: _json_value(result.values.get(p.name)) for p in result.properties},
        "not_applicable": result.not_applicable,
        "timings_seconds": result.timings,
    }
    if result.verdicts:  # threshold properties: true or false, decided by their values
        data["verdicts"] = result.verdicts
    if result.multi:  # multi(...): the front, or the optimum and its policies
        data["multi"] = {name: _multi_json(answer) for name, answer in result.multi.items()}
    if result.exact_values is not None:  # --exact: fractions as text
        data["exact_values"] = {k: str(v) for k, v in result.exact_values.items()}
    if result.compiled.tour is not None:
        data["tour"] = [result.mission.nodes[n].name for n in result.compiled.tour.stops]
    return _json_text(data)


def _json_value(value):
    if value is None or math.isnan(value):
        return None
    return "inf" if math.isinf(value) else value


def _multi_json(answer) -> dict:
    data: dict = {"objectives": [o.text for o in answer.prop.objectives]}
    if answer.pareto:
        data["front"] = [[_json_value(v) for v in vertex.values] for vertex in answer.front]
        return data
    optimum = answer.optimum
    data["feasible"] = optimum is not None
    if optimum is not None:
        data["values"] = [_json_value(v) for v in optimum.values]
        vertices = optimum.vertices * (2 if optimum.deterministic else 1)  # (as before: two)
        data["policies"] = [[_json_value(v) for v in vertex.values] for vertex in vertices]
        data["weight_of_first"] = optimum.weights[0]
        data["weights"] = list(optimum.weights)
    return data


def _answer_line(answer, width: int) -> str:
    """One property's line: its name (none for an ad hoc query: its text is its name), what
    it answers, its text, and a note in brackets."""
    prop = answer.prop
    if answer.not_applicable is not None:
        shown, note = "n/a", answer.not_applicable
    elif answer.is_multi:
        shown, note = _multi_shown(answer)
    elif answer.verdict is not None:  # the verdict, and the optimum that decided it
        shown, note = ("true" if answer.verdict else "false"), _verdict_note(answer)
    else:
        shown, note = _format_value(answer.value), None
    name = "" if _unnamed(prop) else f"{prop.name:<{width}}  "
    return f"{name}{shown:>16}   {prop.text}" + (f"   ({note})" if note else "")


def _unnamed(prop) -> bool:
    """An ad hoc query (`-p`): named by its own text."""
    return prop.name == prop.text.strip()


def _verdict_note(answer) -> str:
    """`Pmin = 0`, and where a threshold fails, a hint: it must hold for every policy (as in
    PRISM), so the opposite optimum tells whether some policy meets it."""
    note = f"{answer.decided_by} = {_format_value(answer.value)}"
    if answer.verdict:
        return note
    prop = answer.prop
    head, path = prop.text[:prop.text.index("[")], prop.text[prop.text.index("["):]
    other = re.sub(r"(<=|>=|<|>)[^<>=]*$", f"{prop.direction.opposite()}=? ", head)
    return f"{note}: not every policy meets it; ask {other}{path} whether some policy does"


def _multi_shown(answer) -> tuple[str, str]:
    from uvcheck.vocabulary import and_list, count_word
    prop, optimum = answer.prop, answer.optimum
    if answer.pareto:
        return "pareto front", f"{len(answer.front)} vertices"
    if optimum is None:
        shown = "false" if answer.verdict is not None else "infeasible"
        return shown, f"no policy meets {prop.constraints_text}"
    how = ("one deterministic policy" if optimum.deterministic else
           f"mixes {count_word(len(optimum.weights))} deterministic policies, weights "
           + and_list(f"{w:.6g}" for w in optimum.weights))
    if answer.verdict is not None:
        return ("true" if answer.verdict else "false",
                f"best first objective {_format_value(optimum.values[0])}; {how}")
    return _format_value(optimum.values[0]), how


def _pareto_table(prop, answer) -> list[str]:
    """The front's vertices, a column per objective (the last one unpadded)."""
    texts = [o.text for o in prop.objectives]
    widths = [max(len(t), 16) for t in texts[:-1]]
    between = ("between vertices, the front mixes its two neighbours' policies"
               if len(texts) == 2 else "between vertices, the front mixes their policies")

    def row(cells) -> str:
        return "  " + "   ".join([*(f"{c:>{w}}" for c, w in zip(cells, widths)), cells[-1]])

    lines = [f"pareto front of {prop.name} ({between}):", row(texts)]
    lines += [row([_format_value(x) for x in v.values]) for v in answer.front]
    return lines


def _as_text(result) -> str:
    mission, compiled, size = result.mission, result.compiled, result.size
    lines = [
        f"model       {mission.name}  ({mission.source})",
        f"variant     {compiled.variant.name}  (state: {_state_factors(result)})",
        f"horizon     {result.horizon_seconds:g} s = {result.horizon_steps} steps of "
        f"{mission.time_step:g} s" + _alpha_note(result.alpha),
    ]
    if size:
        lines.append(f"states      {size.states:,}   choices {size.choices:,}   "
                     f"transitions {size.transitions:,}")
    t = result.timings
    lines.append(f"time        parse {t['parse']:.3f} s   build {t['build']:.3f} s   "
                 + (f"count {t['count']:.3f} s   " if "count" in t else "")
                 + f"solve {t['solve']:.3f} s")
    width = max(len(p.name) for p in result.properties)
    lines += [_answer_line(result.answers[prop.name], width) for prop in result.properties]
    for name, value in (result.exact_values or {}).items():
        lines.append(f"exact       {name} = {value}")
    for answer in result.multi.values():
        if answer.pareto:
            lines += _pareto_table(answer.prop, answer)
    return "\n".join(lines)


def _alpha_note(bound) -> str:
    if bound is None:
        return ""
    alpha = ",".join(f"{a:g}" for a in bound.alpha)
    return (f"  (alpha {alpha}: ceil(tour {bound.tour_seconds:.1f} s + service "
            f"{bound.service_seconds:.1f} s))")


def _state_factors(result) -> str:
    return result.compiled.space.describe()


# ---- policies, simulation, experiments ---------------------------------------------------
POLICY_EXAMPLES = """
\b
Examples:
  uvcheck policy models/uv_tiny.uvm --horizon 10min --out policy.csv
  uvcheck policy models/uv_tiny.uvm --alpha 1,0,0 --model S-ST-TSP --out policy.json
  uvcheck policy models/uv_tiny.uvm --horizon 5min --engine bounded --out searched.csv
\b
One row per state reachable from the initial state when following the optimal policy:
tau, the state factors by name, the action (docs/policies.md).
"""

SIMULATE_EXAMPLES = """
\b
Examples:
  uvcheck simulate models/uv_tiny.uvm --alpha 0.5,0.5,0 --model S-ST-TSP --runs 1000 --seed 1
  uvcheck simulate models/uv_tiny.uvm --alpha 1,0,0 --baseline --target-level 3
  uvcheck simulate models/uv_tiny.uvm --horizon 10min --policy policy.csv --histogram h.png
  uvcheck simulate models/uv_tiny.uvm --horizon 2min --receding 50 --runs 200
\b
The policy of the planning model (--model, default the model's planner block; or a policy
file, --policy) is translated into the world model (--world, default I-AD-FN) and executed
--runs times; the exact expected reward of the executed policy in the world comes from its
induced Markov chain and must agree with the simulated mean within sampling error.
"""


@main.command("policy", epilog=POLICY_EXAMPLES)
@click.argument("model", type=click.Path(dir_okay=False, path_type=Path))
@HORIZON()
@ALPHA()
@VARIANT()
@click.option("--out", "-o", required=True, type=click.Path(dir_okay=False, path_type=Path),
              metavar="FILE", help="Policy file to write: CSV, or JSON for a .json name.")
@MAX_MEMORY()
@click.option("--property", "-p", "prop", metavar="PROP", help="The property whose optimal "
              "policy to write (default: R{\"reward\"}max=? [ F \"end\" ]).")
@click.option("--vertex", type=click.IntRange(min=1), metavar="N", help="For a Pareto query "
              "(-p 'multi(...)' of =? objectives): the policy of its front's N-th vertex, in "
              "the order `check` prints them.")
@LAYOUT()
@WORKERS()
@AS_JSON()
@click.option("--engine", type=click.Choice(["auto", "bounded"]), default="auto",
              show_default=True, help="auto: the optimal policy of the planning model; "
              "bounded: the I-AD-FN policy of the bounded engine's focused search (rows for "
              "the states it searched, the I-AD-TSP policy taken over elsewhere; or a section "
              "tour, from the start, where that is worth more).")
@click.option("--gap", metavar="G", help="--engine bounded: as for check.")
@click.option("--time-limit", metavar="T", help="--engine bounded: as for check.")
@click.option("--states", type=int, metavar="N", help="--engine bounded: as for check.")
def policy_command(model, horizon, alpha, variant, out, max_memory, prop, vertex, layout,
                   workers, as_json, engine, gap, time_limit, states):
    """Write the optimal policy of MODEL to a file."""
    from uvcheck import api, outputs
    if engine == "bounded":
        _policy_bounded(model, horizon, alpha, variant, out, max_memory, prop, as_json,
                        (states, gap, time_limit))
        return
    _bounded_only(gap=gap, time_limit=time_limit, states=states)
    result = api.optimal_policy(model, horizon=horizon, alpha=alpha, variant=variant,
                               max_memory=max_memory, layout=layout, prop=prop, vertex=vertex,
                               workers=workers)
    policy, mission = result.policy, result.mission
    rows = outputs.write_policy(out, policy)
    for note in (*policy.compiled.notes, *_short(mission, result.horizon_seconds),
                 *result.notes):
        click.echo(note, err=True)
    _wrote(out)
    if as_json:
        click.echo(_json_text({"model": mission.name, "file": mission.source,
                               "variant": policy.variant.name,
                               "horizon_seconds": result.horizon_seconds,
                               "horizon_steps": result.horizon_steps,
                               "alpha": list(result.alpha.alpha) if result.alpha else None,
                               "value": policy.value, "rows": rows,
                               "out": str(out), **_mixture_json(policy)}))
        return
    click.echo("\n".join([
        f"model       {mission.name}  ({mission.source})",
        f"variant     {policy.variant.name}",
        f"horizon     {result.horizon_seconds:g} s = {result.horizon_steps} steps of "
        f"{mission.time_step:g} s" + _alpha_note(result.alpha),
        f"value       {_format_value(policy.value)}   "
        + (policy.prop.text if policy.prop is not None else 'R{"reward"}max=? [ F "end" ]'),
        f"policy      {rows:,} states reachable under the policy -> {out}"]
        + _mixture_note(policy) + _memory_note(policy)))


def _memory_note(policy) -> list[str]:
    """A policy of the multi-objective product keys its rows by the flags too."""
    from uvcheck.execution.policies import MixedPolicy
    parts = policy.policies if isinstance(policy, MixedPolicy) else (policy,)
    memory = next((p.memory for p in parts if p.memory is not None), None)
    if memory is None:
        return []
    return [f"memory      a row per state and flags: one flag per reachability objective "
            f"({len(memory.reaches)}), set once the run settles it"]


def _policy_bounded(model, horizon, alpha, variant, out, max_memory, prop, as_json,
                    search) -> None:
    """policy --engine bounded: the focused search's policy, its exact value and interval."""
    from uvcheck import api, bounded, outputs
    budget = bounded.search_budget(*search)
    bounded.check_variant(api.parse_variant(variant))
    job = api.prepare(model, horizon, alpha, bounded.WORLD.name, max_memory,
                      (prop,) if prop else ())
    found = bounded.answers(job.mission, job.horizon_steps, job.properties[:1], bool(prop),
                            job.max_memory, None, budget)
    certified = next(iter(found.values()))
    searched = bounded.searched_policy(certified)
    rows = outputs.write_policy(out, searched)
    _wrote(out)
    mission, low, high = job.mission, certified.lower, certified.upper
    assert low is not None and high is not None, "a certified answer"
    if as_json:
        click.echo(_json_text({"model": mission.name, "file": mission.source,
                               "engine": "bounded", "variant": bounded.WORLD.name,
                               "horizon_seconds": job.horizon_seconds,
                               "horizon_steps": job.horizon_steps, "value": searched.value,
                               "rows": rows, "out": str(out),
                               "interval": bounded.interval_json(certified)}))
        return
    click.echo("\n".join([
        f"model       {mission.name}  ({mission.source})",
        f"variant     {bounded.WORLD.name} (the bounded engine's focused search)",
        f"horizon     {job.horizon_seconds:g} s = {job.horizon_steps} steps of "
        f"{mission.time_step:g} s",
        f"value       {_format_value(searched.value)}   exact, in [{low.value:.10g}, "
        f"{high.value:.10g}] (gap {100 * (certified.gap or 0.0):.2f} %)",
        f"policy      {rows:,} states of its own, the {searched.fallback.description} taken "
        f"over elsewhere -> {out}"]))


def _mixture_json(policy) -> dict:
    """`policy --json`: the property, and a mixed policy's weights and components' values."""
    from uvcheck.execution.policies import MixedPolicy
    data: dict = {} if policy.prop is None else {"property": policy.prop.text}
    if isinstance(policy, MixedPolicy):
        data["mixture"] = list(policy.weights)
        data["component_values"] = [p.value for p in policy.policies]
    return data


def _mixture_note(policy) -> list[str]:
    from uvcheck.execution.policies import MixedPolicy
    if not isinstance(policy, MixedPolicy):
        return []
    values = [_format_value(math.nan if p.value is None else p.value) for p in policy.policies]
    if len(values) == 2:
        return [f"randomised  policy 1 with probability {policy.weights[0]:.6g} (value "
                f"{values[0]}), else policy 2 (value {values[1]}), drawn once at the start"]
    shares = [f"policy {i} with probability {w:.6g} (value {value})"
              for i, (w, value) in enumerate(zip(policy.weights, values), start=1)]
    return [f"randomised  {', '.join(shares)}, drawn once at the start"]


@main.command("simulate", epilog=SIMULATE_EXAMPLES)
@click.argument("model", type=click.Path(dir_okay=False, path_type=Path))
@HORIZON()
@ALPHA()
@VARIANT(help="Planning model whose optimal policy is executed (default: the model's "
         "planner block).")
@click.option("--world", metavar="VARIANT", help="World model, a free-navigation variant "
              "(default: I-AD-FN).")
@click.option("--policy", "policy_file", type=click.Path(dir_okay=False, path_type=Path),
              metavar="FILE", help="Execute the policy in FILE (written by 'uvcheck policy').")
@click.option("--baseline", is_flag=True, help="Execute the rule-based baseline: follow the "
              "tour, serve each stop up to --target-level.")
@click.option("--target-level", type=int, metavar="L", help="The baseline's target level "
              "(default: the top level).")
@RUNS()
@SEED()
@NO_EXACT(help="Skip the exact evaluation in the world.")
@click.option("--histogram", type=click.Path(dir_okay=False, path_type=Path), metavar="PNG",
              help="Write a histogram of the total rewards.")
@click.option("--policy-out", type=click.Path(dir_okay=False, path_type=Path), metavar="FILE",
              help="Also write the executed policy (CSV, or JSON for .json).")
@MAX_MEMORY()
@LAYOUT()
@AS_JSON()
@click.option("--home", is_flag=True, help="Also report how often the mission ended at home "
              "(stopped at the start node) and the exact probability of that.")
@click.option("--receding", type=int, metavar="N", help="Execute the receding-horizon search "
              "instead of a policy: at every decision, the bounded engine's focused search "
              "from the current state, continuing the previous decision's search graph "
              "where it holds that state, with at most N expanded states in all, the kept "
              "ones included (I-AD-FN; docs/bounds.md).")
def simulate_command(model, horizon, alpha, variant, world, policy_file, baseline,
                     target_level, runs, seed, no_exact, histogram, policy_out, max_memory,
                     layout, as_json, home, receding):
    """Execute a policy of MODEL in its world model, many times."""
    from uvcheck import api, outputs
    from uvcheck.errors import UsageError
    from uvcheck.files import check_distinct
    if baseline and policy_out is not None:
        raise UsageError("--policy-out needs a policy; the baseline has none")
    if receding is not None and policy_out is not None:
        raise UsageError("--policy-out needs a policy; the receding-horizon search re-plans "
                         "at every decision instead")
    check_distinct([policy_out, histogram])
    report = api.simulate(model, horizon=horizon, alpha=alpha, variant=variant, world=world,
                          runs=runs, seed=seed, baseline=baseline, target_level=target_level,
                          policy_file=policy_file, exact=not no_exact, max_memory=max_memory,
                          layout=layout, home=home, receding=receding)
    for note in (*report.notes, *_short(report.mission, report.horizon_seconds)):
        click.echo(note, err=True)
    if policy_out is not None:
        outputs.write_policy(policy_out, report.policy)
        _wrote(policy_out)
    if histogram is not None:
        _wrote(outputs.write_histogram(histogram, report))
    if as_json:
        click.echo(_json_text(report.as_dict()))
        return
    click.echo(_simulation_text(report))


def _sampling_note(report) -> str:
    """How far the simulated mean lies from the exact value, in standard errors."""
    s = report.summary
    if s["runs"] < 2:
        return "one run has no spread to measure the simulated mean against"
    z = (s["mean"] - report.exact) / s["sem"] if s["sem"] > 0 else 0.0
    return f"simulated mean is {z:+.1f} standard errors away"


def _simulation_text(report) -> str:
    mission, s = report.mission, report.summary
    lines = [
        f"model       {mission.name}  ({mission.source})",
        f"world       {report.world}",
        f"executed    {report.controller}" + ("" if report.policy_variant is None
                                             or report.policy_variant == report.world
                                             else f", translated into {report.world}"),
        f"horizon     {report.horizon_seconds:g} s = {report.horizon_steps} steps of "
        f"{mission.time_step:g} s" + _alpha_note(report.alpha),
        f"runs        {s['runs']} (seed {report.seed})",
        f"reward      {s['mean']:.2f} ± {s['std']:.2f} (mean ± std)   standard error "
        f"{s['sem']:.2f}   min {s['min']:g}   max {s['max']:g}" if s["runs"] > 1 else
        f"reward      {s['mean']:.2f} (one run has no spread)   min {s['min']:g}   "
        f"max {s['max']:g}",
    ]
    if report.exact is not None:
        lines.append(f"exact       {report.exact:.4f}   expected reward of the executed "
                     f"controller in the world ({_sampling_note(report)})")
    if report.policy_value is not None:
        lines.append(f"policy      {report.policy_value:.4f}   the policy model's own optimal "
                     "value")
    if report.home is not None:
        home = report.home
        line = (f"home        {home['frequency']:.4f} ± {home['standard_error']:.4f} "
                "(frequency ± standard error) of the runs ended at home (stopped at the start "
                "node)" if s["runs"] > 1 else f"home        {home['frequency']:.4f} of the "
                "runs ended at home (stopped at the start node; one run has no spread)")
        if home["exact"] is not None:
            line += f"; exact {home['exact']:.4f}"
        lines.append(line)
    for text, value in (report.objectives or {}).items():
        lines.append(f"objective   {value:.6g}   {text} (exact, of the executed controller)")
    lines.append(f"fallbacks   {report.fallbacks} decisions in {report.fallback_runs} runs")
    t = report.timings
    lines.append("time        " + "   ".join(f"{k} {v:.3f} s" for k, v in t.items()))
    return "\n".join(lines)


@main.group("experiment", epilog="""\b
Examples:
  uvcheck experiment table1 --runs 1000 --seed 1 --out-dir table1/
  uvcheck experiment larger-maps --tasks 5,10 --maps library --out-dir larger/
""")
def experiment():
    """Experiments of the supplement (Table I)."""


@experiment.command("table1", epilog="""\b
Examples:
  uvcheck experiment table1 --out-dir table1/
  uvcheck experiment table1 --runs 200 --seed 2 --no-exact --out-dir quick/
  uvcheck experiment table1 --workers 2 --out-dir table1/     # on a local Dask cluster
  uvcheck experiment table1 --generated --out-dir generated/  # from the robot and its logs
""")
@RUNS(help="Executions per model, map and bound.")
@SEED(type=click.IntRange(min=0))
@OUT_DIR(help="Where table1.csv and table1.png go.")
@click.option("--partial", type=click.Path(dir_okay=False, path_type=Path), metavar="UVM",
              help="The partially connected map (default: models/uv_tiny.uvm).")
@click.option("--full", type=click.Path(dir_okay=False, path_type=Path), metavar="UVM",
              help="The fully connected map (default: models/uv_tiny_fc.uvm).")
@MAX_MEMORY(help="Memory budget per model, e.g. 8GB; a model beyond it is N/A.")
@click.option("--per-map-bounds", is_flag=True, help="Give each map its own H(alpha) "
              "(default: the bounds of map P on both maps, so that only connectivity differs).")
@NO_EXACT()
@click.option("--workers", type=click.IntRange(min=1), metavar="N", help="Run the 42 cells as "
              "the shipped sweep spec on a local Dask cluster of N workers (same numbers).")
@click.option("--scheduler", metavar="ADDRESS", help="Run them on the Dask cluster at ADDRESS, "
              "e.g. tcp://host:8786 (docs/sweeps.md).")
@click.option("--generated", is_flag=True, help="Table I from the pipeline: `uv generate` "
              "(--robot, --amcl) on P and on the shortcut map F (default "
              "models/uv_tiny_shortcuts.uvm), bounds from the tour rounded to whole steps, "
              "the baseline under each reading; the models go to --out-dir.")
@click.option("--robot", type=click.Path(exists=True, dir_okay=False), metavar="TOML",
              help="With --generated: the robot file (default: models/robot.toml).")
@click.option("--amcl", type=click.Path(exists=True, dir_okay=False), metavar="CSV",
              help="With --generated: the AMCL samples (default: models/amcl_samples.csv).")
@AS_JSON()
@QUIET()
def table1_command(runs, seed, out_dir, partial, full, max_memory, per_map_bounds, no_exact,
                   workers, scheduler, generated, robot, amcl, as_json, quiet):
    """Table I: baseline and six planning models on the tiny maps P and F, three bounds.

    In this process by default; with --workers or --scheduler as the shipped sweep spec
    `table1` on Dask, with the same numbers at the same seed."""
    from uvcheck import experiments
    progress = None if quiet else (lambda text: click.echo(text, err=True))
    options = dict(runs=runs, seed=seed, partial=partial, full=full, max_memory=max_memory,
                   exact=not no_exact, progress=progress, per_map_bounds=per_map_bounds)
    if generated:
        experiments.in_process_only(workers, scheduler)
        maps = experiments.generate_maps(out_dir, robot, amcl, partial, full, seed,
                                         progress=progress)
        options.update(partial=maps["P"], full=maps["F"], rounded_tour=True, readings=True)
        result = experiments.table1(**options)
    elif workers is not None or scheduler is not None:
        from uvcheck.sweeps.table1 import table1 as table1_sweep
        result = table1_sweep(scheduler=scheduler, workers=workers, **options)
    else:
        result = experiments.table1(**options)
    csv_path, png_path = experiments.write_table1(result, out_dir)
    if as_json:
        click.echo(_json_text(result.as_dict()))
        return
    click.echo(experiments.format_table1(result))
    click.echo(f"\nwrote {csv_path} and {png_path}")



def _task_counts(value: str) -> tuple[int, ...]:
    """`--tasks 5,10`: whole numbers of task locations, each as `maps generate` takes."""
    from uvcheck.maps.cli import MAX_TASKS
    try:
        counts = tuple(int(n) for n in value.split(","))
    except ValueError:
        counts = ()
    if not counts or not all(1 <= n <= MAX_TASKS for n in counts):
        raise click.BadParameter(f"{value!r} is not a comma-separated list of task counts "
                                 f"from 1 to {MAX_TASKS:,}")
    return counts


def _map_kinds(value: str) -> tuple[str, ...]:
    """`--maps library,strands`: the map families, each one the experiment knows."""
    kinds = tuple(value.split(","))
    if not set(kinds) <= {"library", "strands"}:
        raise click.BadParameter(f"{value!r} names no map family: give library, strands or "
                                 "library,strands")
    return kinds


@experiment.command("larger-maps", epilog="""\b
Examples:
  uvcheck experiment larger-maps --out-dir larger/
  uvcheck experiment larger-maps --tasks 5,10 --maps library --runs 200 --out-dir quick/
  uvcheck experiment larger-maps --tasks 100 --maps library --json --out-dir wide/
\b
Where I-AD-FN is out of exact reach, the bounded engine's certified interval [L, U] on its
optimum is reported beside the TSP values (--no-bounded leaves it out). Maps of more than
40 task locations are run at alpha1 = 1 only.
""")
@RUNS(help="Executions per model, map and bound.")
@SEED(type=click.IntRange(min=0))
@click.option("--tasks", "sizes", default="5,8,10,15,20,30,40,100", show_default=True,
              callback=lambda ctx, param, value: _task_counts(value),
              help="Comma-separated numbers of task locations.")
@click.option("--maps", "kinds", default="library,strands", show_default=True,
              callback=lambda ctx, param, value: _map_kinds(value),
              help="library (seeded floors), strands (imported STRANDS maps), or both.")
@click.option("--strands", "strands_maps", multiple=True, metavar="FILE",
              type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="A STRANDS topological map to import (repeatable; default: the shipped "
              "models/maps/strands_library.tmap2.yaml); its first N task locations.")
@MAX_MEMORY(default="4GB", show_default=True,
            help="Memory budget per model; a model beyond it is out of reach.")
@NO_EXACT()
@click.option("--no-bounded", is_flag=True, help="No certified interval where I-AD-FN is out "
              "of exact reach (the bounded engine is most of the time of the larger maps).")
@OUT_DIR(help="Where the models, larger_maps.csv and .png go.")
@AS_JSON()
@QUIET()
def larger_maps_command(runs, seed, sizes, kinds, strands_maps, max_memory, no_exact,
                        no_bounded, out_dir, as_json, quiet):
    """FN against TSP (I-AD, I-ST, S-ST) on library floors and the STRANDS library."""
    from uvcheck import larger_maps as lm
    progress = None if quiet else (lambda text: click.echo(text, err=True))
    result = lm.larger_maps(out_dir, runs=runs, seed=seed, max_memory=max_memory,
                            sizes=sizes, exact=not no_exact, kinds=kinds,
                            strands_maps=strands_maps, bounded=not no_bounded,
                            progress=progress)
    csv_path, png_path = lm.write_larger_maps(result, out_dir)
    if as_json:
        click.echo(_json_text(lm.larger_maps_json(result)))
        _wrote(csv_path, png_path)
        return
    click.echo(lm.format_larger_maps(result))
    click.echo(f"\nwrote {csv_path} and {png_path}")


if __name__ == "__main__":  # pragma: no cover
    main()
