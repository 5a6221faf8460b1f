"""The report page: one self-contained HTML file (plotly.js inlined once, no network), in
the order a planner reads it: the mission, the answer, the plan over time, the value against
the bound, the executions."""
from __future__ import annotations

import html
import math
from collections.abc import Collection, Sequence
from pathlib import Path

import plotly.io as pio
from plotly.offline import get_plotlyjs

from uvcheck import __version__
from uvcheck.compiler import model as m
from uvcheck.errors import UsageError
from uvcheck.files import write_output

from . import figures
from .build import ModelRun, Report

__all__ = ["check_output", "page_html", "write_report"]

_CONFIG = {"responsive": True, "scrollZoom": True, "displaylogo": False}
_STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 0 auto;
       max-width: 1200px; padding: 0 24px 48px; color: #222; line-height: 1.45; }
h1 { margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ddd; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.95em; }
th, td { border: 1px solid #ddd; padding: 3px 9px; text-align: left; vertical-align: top; }
th { background: #f3f3f3; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
code { background: #f5f5f5; padding: 0 3px; } .note { color: #555; }
.figure { margin: 1em 0; border: 1px solid #eee; }
"""


def check_output(out: str | Path, model: str | Path) -> None:
    """Before any work: the report is an .html file, and not the model itself."""
    out, model = Path(out), Path(model)
    if out.suffix.lower() not in (".html", ".htm"):
        raise UsageError(f"--out writes an HTML page: give a name ending in .html, not "
                         f"{str(out)!r}")
    if out.exists() and model.exists() and out.resolve() == model.resolve():
        raise UsageError(f"--out {str(out)!r} is the model itself: choose another name")


def write_report(report: Report, out: str | Path) -> Path:
    """Write the page atomically (the old file, if any, stays until the new one is whole)."""
    return write_output(out, page_html(report))


def page_html(report: Report) -> str:
    run = report.main
    mission = run.check.mission
    title = f"{mission.name}: mission report ({run.variant})"
    parts = [f"<h1>{_e(title)}</h1>",
             f"<p class='note'>Made by uvcheck {_e(__version__)} from <code>"
             f"{_e(mission.source)}</code>.</p>",
             "<h2 id='mission'>The mission</h2>",
             _figure(figures.mission_map(_with_tour(report)), "mission-map"),
             _time_bound(run), _services(mission), _tasks(mission),
             "<h2 id='answer'>The answer</h2>",
             *(_answer(r, report.timings.get(r.variant)) for r in report.runs),
             "<h2 id='plan'>The plan over time</h2>", _plan_note(report),
             _figure(figures.plan_figure(report), "plan-map"),
             _figure(figures.stop_figure(report), "plan-stops"),
             "<h2 id='bound'>Value against the bound</h2>", _curve_note(run)]
    curve = figures.curve_figure(run)
    if curve is not None:
        parts.append(_figure(curve, "value-curve"))
    parts.append("<h2 id='executions'>Executions</h2>")
    histogram = figures.histogram_figure(run)
    parts.append(_figure(histogram, "rewards") if histogram is not None
                 else "<p>No executions were simulated (--runs 0).</p>")
    for other in report.runs[1:]:
        extra = figures.histogram_figure(other)
        if extra is not None:
            parts.append(_figure(extra, f"rewards-{other.variant}"))
    comparison = figures.comparison_figure(report)
    if comparison is not None:
        parts += [_comparison_table(report), _figure(comparison, "comparison")]
    body = "\n".join(parts)
    return (f"<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
            f"<meta name='viewport' content='width=device-width, initial-scale=1'>"
            f"<title>{_e(title)}</title><style>{_STYLE}</style>"
            f"<script>{get_plotlyjs()}</script></head>\n<body>\n{body}\n</body></html>\n")


def _with_tour(report: Report) -> ModelRun:
    """The run whose map to draw: the first with a fixed tour (drawn on it), if any."""
    return next((run for run in report.runs if run.check.compiled.tour is not None),
                report.main)


def _e(text: object) -> str:
    return html.escape(str(text), quote=True)


def _figure(fig, div_id: str) -> str:
    """A figure's element; a plain-data figure (the plan's frames) is already checked."""
    return ("<div class='figure'>" + pio.to_html(fig, full_html=False, include_plotlyjs=False,
                                                  div_id=div_id, config=_CONFIG,
                                                  auto_play=False,
                                                  validate=not isinstance(fig, dict))
            + "</div>")


def _table(header: list[str], rows: Sequence[Sequence[object]],
           numeric: Collection[int] = ()) -> str:
    head = "".join(f"<th>{_e(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(
        f"<td class='num'>{_e(v)}</td>" if i in numeric else f"<td>{_e(v)}</td>"
        for i, v in enumerate(row)) + "</tr>" for row in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def _time_bound(run: ModelRun) -> str:
    check, mission = run.check, run.check.mission
    seconds, steps = check.horizon_seconds, check.horizon_steps
    text = (f"<p><b>Time bound</b>: T = {seconds:g} s ({seconds / 60:g} min) = {steps:,} "
            f"steps of {mission.time_step:g} s (H = floor(T / time step)).</p>")
    bound = check.alpha
    if bound is None:
        return text
    alpha = ", ".join(f"α{i} = {a:g}" for i, a in enumerate(bound.alpha, start=1))
    return text + (
        f"<p>It was chosen from α ({_e(alpha)}), the shares of locations to bring to each "
        "level: H(α) = ceil(expected tour travel + Σ over locations and levels of α_l × "
        "expected service time to level l) = ceil("
        f"{bound.tour_seconds:.1f} s + {bound.service_seconds:.1f} s) = {bound.seconds:g} s."
        "</p>")


def _services(mission: m.Mission) -> str:
    rows = []
    for service in mission.services.values():
        for level, (name, reward) in enumerate(zip(service.level_names, service.level_rewards),
                                               start=1):
            durations = service.durations.get((0, level)) or service.durations.get(
                (level - 1, level))
            mean = (", ".join(f"{mission.difficulty_names[d]} {dist.mean_seconds():.1f} s"
                              for d, dist in enumerate(durations)) if durations else "")
            rows.append([service.name, level, name, f"{reward:g}", mean])
    return ("<h3>Service levels and rewards</h3>" + _table(
        ["service", "level", "name", "reward", "expected time to reach it, by difficulty"],
        rows, {1, 3}))


def _tasks(mission: m.Mission) -> str:
    names = mission.difficulty_names
    rows = [[mission.nodes[t.node].name, t.service,
             *(f"{p:g}" for p in t.difficulty)] for t in mission.tasks]
    table = _table(["location", "service", *(f"P({n})" for n in names)], rows,
                   set(range(2, 2 + len(names))))
    summary = f"{len(mission.tasks)} task locations and their difficulty distributions"
    opened = " open" if len(mission.tasks) <= 12 else ""
    return f"<details{opened}><summary>{_e(summary)}</summary>{table}</details>"


def _value_text(value: float) -> str:
    return "n/a" if isinstance(value, float) and math.isnan(value) else f"{value:.6g}"


def _answer(run: ModelRun, seconds: float | None = None) -> str:
    """The model's values, size and timings; `seconds`: its check and simulation in all."""
    check = run.check
    verdicts = check.verdicts
    rows = [[p.name, p.text, _value_text(check.values[p.name]) if p.name in check.values
             else "n/a: " + check.not_applicable.get(p.name, ""),
             ("holds" if verdicts[p.name] else "does not hold") if p.name in verdicts else ""]
            for p in check.properties]
    size = check.size
    counts = (f"{size.states:,} states, {size.choices:,} choices, {size.transitions:,} "
              "transitions" if size is not None else "not counted")
    timing = ", ".join(f"{k} {v:.2f} s" for k, v in check.timings.items())
    if seconds is not None:
        timing += f" (checked and simulated in {seconds:.1f} s)"
    notes = "".join(f"<li>{_e(n)}</li>" for n in check.compiled.notes)
    state = check.compiled.space.describe()
    return (f"<h3>{_e(run.variant)}</h3>" + _table(["property", "query", "value", "verdict"],
                                                   rows, {2})
            + f"<p>Planning model <b>{_e(run.variant)}</b>, state {_e(state)}; "
            f"{_e(counts)}. Timings: {_e(timing)}.</p>"
            + (f"<ul class='note'>{notes}</ul>" if notes else ""))


def _plan_note(report: Report) -> str:
    run = report.main
    return ("<p>The optimal policy of R{\"reward\"}max=? [ F \"end\" ] in "
            f"<b>{_e(run.variant)}</b> (value {report.plan_value:.6g}) makes the model a Markov "
            "chain; this is its exact distribution at each time, computed forward from the "
            f"start (not simulated; in {report.timings.get('plan', 0):.2f} s). Move the "
            "slider: red circles show where the robot is "
            "(area grows with the probability, none below 0.001; hover for the number), orange "
            "diamonds a travel "
            "under way (at the edge's or leg's middle), square colours each location's mean "
            "level; the bars give each location's level distribution. Drag to pan, scroll to "
            "zoom.</p>")


def _curve_note(run: ModelRun) -> str:
    text = ("<p>Each property's optimum for every time bound from 0 to T, from the one "
            "backward sweep that answered it (one panel per unit).</p>")
    if run.no_curve:
        items = "".join(f"<li>{_e(name)}: {_e(why)}</li>" for name, why in run.no_curve.items())
        text += f"<p>Without a curve:</p><ul class='note'>{items}</ul>"
    return text


def _comparison_table(report: Report) -> str:
    rows = []
    for run in report.runs:
        sim = run.simulation
        rows.append([run.variant, _value_text(figures.reward_value(run)),
                     _value_text(sim.exact) if sim is not None and sim.exact is not None
                     else "", f"{sim.summary['mean']:.4g} ± {1.96 * sim.summary['sem']:.2g}"
                     if sim is not None else "", sim.world if sim is not None else ""])
    return _table(["planning model", "optimal value (own model)", "exact value in the world",
                   "simulated mean (95%)", "world"], rows, {1, 2, 3})
