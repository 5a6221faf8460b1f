"""The report's figures (plotly): the mission map, the plan over time with its time slider,
stopping and home against time, the value against the bound, the simulated rewards and the
comparison of planning models. Every axis says its unit; large maps keep their labels for
hover and zoom (no text that would overlap)."""
from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from uvcheck.compiler import model as m
from uvcheck.outputs import unit_of

from .build import ModelRun, Report

LABELLED_NODES = 30  # up to this many nodes, names are written on the map; beyond: hover
LABELLED_EDGES = 40  # likewise the expected travel time on each edge
MAX_FRAMES = 121  # slider positions: every step up to this, else evenly spread steps
ROBOT = "#d62728"
TRAVEL = "#ff7f0e"
EDGE = "#b0b0b0"
TOUR = "#2ca02c"
# the levels of a location, from untreated to the top level: light to dark (colour-blind safe)
LEVEL_COLOURS = ["#e8e8e8", "#9ecae1", "#4292c6", "#08519c", "#08306b", "#041836"]


def node_xy(mission: m.Mission) -> np.ndarray:
    """(n_nodes, 2) coordinates; a map without coordinates gets a seeded spring layout."""
    if all(n.xy is not None for n in mission.nodes):
        return np.array([n.xy for n in mission.nodes], float)
    import networkx as nx
    graph = nx.Graph([(e.source, e.target) for e in mission.edges])
    graph.add_nodes_from(range(len(mission.nodes)))
    layout = nx.spring_layout(graph, seed=1)
    return np.array([layout[v] for v in range(len(mission.nodes))], float)


def time_unit(seconds: float) -> tuple[str, float]:
    """(unit, seconds per unit) for a time axis up to `seconds`."""
    return ("min", 60.0) if seconds >= 300 else ("s", 1.0)


def _map_axes(fig: go.Figure, row: int | None = None, col: int | None = None) -> None:
    """Equal scale on both axes, in metres, so the floor is not distorted."""
    kw = {} if row is None else {"row": row, "col": col}
    fig.update_xaxes(title_text="x (m)", zeroline=False, showgrid=False, **kw)
    fig.update_yaxes(title_text="y (m)", zeroline=False, showgrid=False, scaleratio=1, **kw)


def _edge_lines(mission: m.Mission, xy: np.ndarray) -> go.Scatter:
    xs: list[float | None] = []
    ys: list[float | None] = []
    for e in mission.edges:
        xs += [xy[e.source, 0], xy[e.target, 0], None]
        ys += [xy[e.source, 1], xy[e.target, 1], None]
    return go.Scatter(x=xs, y=ys, mode="lines", line={"color": EDGE, "width": 1.5},
                      hoverinfo="skip", name="edges", showlegend=False)


def _undirected(mission: m.Mission) -> dict[tuple[int, int], list[m.Edge]]:
    pairs: dict[tuple[int, int], list[m.Edge]] = {}
    for e in mission.edges:
        pairs.setdefault((min(e.source, e.target), max(e.source, e.target)), []).append(e)
    return pairs


def _edge_times(mission: m.Mission, xy: np.ndarray) -> go.Scatter:
    """A point at each edge's middle with its expected travel time (text on small maps)."""
    names = [n.name for n in mission.nodes]
    mids, texts, hovers = [], [], []
    for (a, b), edges in _undirected(mission).items():
        mids.append((xy[a] + xy[b]) / 2)
        means = sorted({round(e.travel.mean_seconds(), 1) for e in edges})
        texts.append("/".join(f"{t:g}" for t in means) + " s")
        hovers.append("<br>".join(
            f"{names[e.source]} → {names[e.target]}: expected {e.travel.mean_seconds():.1f} s"
            + (f" ({_distribution(e.travel)})" if len(e.travel.seconds) > 1 else "")
            for e in edges))
    at = np.array(mids).reshape(-1, 2)
    small = len(mids) <= LABELLED_EDGES
    return go.Scatter(x=at[:, 0], y=at[:, 1], mode="markers+text" if small else "markers",
                      text=texts if small else None, textfont={"size": 9, "color": "#555"},
                      marker={"size": 5, "color": EDGE, "opacity": 0.6},
                      hovertext=hovers, hoverinfo="text", name="expected travel time",
                      showlegend=False)


def _distribution(dist: m.DurationDist) -> str:
    return ", ".join(f"{s:g} s: {p:g}" for s, p in zip(dist.seconds, dist.probs))


def _task_hover(mission: m.Mission) -> list[str]:
    names = mission.difficulty_names
    out = []
    for task in mission.tasks:
        service = mission.services[task.service]
        shares = ", ".join(f"{names[d]} {p:g}" for d, p in enumerate(task.difficulty) if p > 0)
        out.append(f"<b>{mission.nodes[task.node].name}</b> (task, service {service.name})"
                   f"<br>difficulty: {shares}")
    return out


def mission_map(run: ModelRun) -> go.Figure:
    """The map: nodes at their coordinates, edges with their expected travel time, task
    locations with their difficulty distribution, the start; a TSP model's tour on top."""
    mission = run.check.mission
    xy = node_xy(mission)
    fig = go.Figure([_edge_lines(mission, xy), _edge_times(mission, xy)])
    tour = run.check.tour() if run.check.compiled.tour is not None else None
    if tour is not None:
        path = [tour.stops[0]] + [v for leg in tour.legs for v in leg.path[1:]]
        fig.add_trace(go.Scatter(x=xy[path, 0], y=xy[path, 1], mode="lines",
                                 line={"color": TOUR, "width": 3}, opacity=0.7,
                                 name=f"tour ({len(tour.stops) - 1} stops, expected "
                                 f"{tour.expected_seconds:.0f} s of travel)",
                                 hoverinfo="skip"))
    task_nodes = [t.node for t in mission.tasks]
    plain = [v for v in range(len(mission.nodes)) if v not in set(task_nodes)]
    labelled = len(mission.nodes) <= LABELLED_NODES
    names = [n.name for n in mission.nodes]
    fig.add_trace(go.Scatter(x=xy[plain, 0], y=xy[plain, 1],
                             mode="markers+text" if labelled else "markers",
                             text=[names[v] for v in plain], textposition="top center",
                             marker={"size": 7, "color": "#7f7f7f"}, name="waypoints",
                             hovertext=[names[v] for v in plain], hoverinfo="text"))
    order = ({v: i for i, v in enumerate(tour.stops)} if tour is not None else {})
    fig.add_trace(go.Scatter(
        x=xy[task_nodes, 0], y=xy[task_nodes, 1],
        mode="markers+text" if labelled else "markers",
        text=[names[v] + (f" ({order[v]})" if v in order else "") for v in task_nodes],
        textposition="top center", marker={"size": 12 if labelled else 7, "symbol": "square",
                                           "color": "#1f77b4"},
        name="task locations", hovertext=_task_hover(mission), hoverinfo="text"))
    start = mission.start
    fig.add_trace(go.Scatter(x=[xy[start, 0]], y=[xy[start, 1]], mode="markers",
                             marker={"size": 18, "symbol": "star", "color": "#ffbf00",
                                     "line": {"color": "black", "width": 1}},
                             name=f"start ({names[start]})", hovertext=[names[start]],
                             hoverinfo="text"))
    _map_axes(fig)
    fig.update_yaxes(scaleanchor="x")
    fig.update_layout(title="The mission map", height=_map_height(xy),
                      legend={"orientation": "h"},
                      dragmode="pan", margin={"t": 50, "l": 60, "r": 20, "b": 40})
    return fig


def _map_height(xy: np.ndarray) -> int:
    """Pixels for a map about 1000 px wide at equal scale: a tall floor gets a tall figure."""
    span = np.ptp(xy, axis=0) if len(xy) else np.ones(2)
    ratio = float(span[1] / span[0]) if span[0] > 0 else 1.0
    return int(np.clip(200 + 900 * ratio, 450, 1200))


# ---- the plan over time ------------------------------------------------------------------
def frame_steps(horizon_steps: int) -> np.ndarray:
    """The steps the slider offers: all of 0..H, or MAX_FRAMES of them evenly spread."""
    if horizon_steps + 1 <= MAX_FRAMES:
        return np.arange(horizon_steps + 1)
    return np.unique(np.round(np.linspace(0, horizon_steps, MAX_FRAMES)).astype(np.int64))


SHOWN = 1e-3  # below this probability a place gets no circle (hover and data still tell)


def _robot_size(p: np.ndarray) -> np.ndarray:
    """Marker area grows with the probability; a place the robot is hardly ever at has no
    marker, so the likely places stand out on a large map."""
    return np.where(p >= SHOWN, 6 + 32 * np.sqrt(np.clip(p, 0, 1)), 0).round(1)


def plan_figure(report: Report) -> dict:
    """The map at each slider step: where the robot is (circles, area ∝ probability; on a
    travel, at its middle), each location's mean level (square colour), and beside it each
    location's level distribution (stacked bars). Trace order is what the page's test and
    readers rely on: 0 edges, 1 locations, 2 robot at nodes, 3 robot travelling, 4.. levels."""
    run, plan = report.main, report.plan
    mission = run.check.mission
    xy = node_xy(mission)
    task_nodes = np.array([t.node for t in mission.tasks], np.int64)
    travels = np.array(plan.travels, np.int64).reshape(-1, 2)
    middle = (xy[travels[:, 0]] + xy[travels[:, 1]]) / 2 if len(travels) else np.zeros((0, 2))
    names = [n.name for n in mission.nodes]
    levels_of = mission.services[mission.tasks[0].service].level_names if mission.tasks else ()
    n_levels = plan.levels.shape[2]
    level_names = ["untreated", *levels_of] + [f"level {k}" for k in
                                               range(len(levels_of) + 1, n_levels)]
    unit, per = time_unit(plan.times_seconds[-1])
    rows = max(len(task_nodes), 1)
    fig = make_subplots(rows=1, cols=2, column_widths=[0.68, 0.32], horizontal_spacing=0.1)
    fig.add_trace(_edge_lines(mission, xy), row=1, col=1)
    steps = frame_steps(len(plan.reward) - 1)

    def traces(t: int) -> list[dict]:
        """The animated traces at step t: what changes with time (a frame; plain data, as
        plotly's checks of every frame's objects would take seconds on a large map) ..."""
        at, moving = plan.at_node[t], plan.travel[t]
        mean_level = plan.levels[t] @ np.arange(n_levels)
        return [{"type": "scatter", "marker": {"color": mean_level},
                 "customdata": plan.levels[t]},
                {"type": "scatter", "marker": {"size": _robot_size(at)}, "customdata": at},
                {"type": "scatter", "marker": {"size": _robot_size(moving)},
                 "customdata": moving},
                *({"type": "bar", "x": plan.levels[t][:, k]} for k in range(n_levels))]

    def first_traces() -> list:
        """... and everything else, once, in the traces at step 0."""
        start = [go.Scatter(d) if d["type"] == "scatter" else go.Bar(d) for d in traces(0)]
        start[0].update(x=xy[task_nodes, 0], y=xy[task_nodes, 1], mode="markers",
                        marker={"size": 14, "symbol": "square", "cmin": 0,
                                "cmax": n_levels - 1, "colorscale": "Blues",
                                "line": {"color": "#333", "width": 1},
                                "colorbar": {"title": {"text": "mean level",
                                                       "side": "top"},
                                             "orientation": "h", "x": 0.0, "xanchor": "left",
                                             "y": 1.0, "yanchor": "bottom", "len": 0.25,
                                             "thickness": 10}},
                        name="task locations (mean level)", text=[names[v] for v in task_nodes],
                        hovertemplate="<b>%{text}</b><br>" + "<br>".join(
                            f"P({name}) = %{{customdata[{k}]:.4f}}"
                            for k, name in enumerate(level_names)) + "<extra></extra>")
        start[1].update(x=xy[:, 0], y=xy[:, 1], mode="markers", text=names,
                        marker={"color": ROBOT, "opacity": 0.55,
                                "line": {"color": "#700", "width": 1}},
                        name="robot at a node", hovertemplate="<b>%{text}</b><br>P(robot "
                        "here) = %{customdata:.4f}<extra></extra>")
        start[2].update(x=middle[:, 0], y=middle[:, 1], mode="markers",
                        text=[f"{names[a]} → {names[b]}" for a, b in plan.travels],
                        marker={"color": TRAVEL, "opacity": 0.7, "symbol": "diamond"},
                        name="robot travelling", hovertemplate="travelling %{text}<br>P = "
                        "%{customdata:.4f}<extra></extra>")
        for k, bar in enumerate(start[3:]):
            bar.update(y=[names[v] for v in task_nodes], orientation="h",
                       marker={"color": LEVEL_COLOURS[min(k, len(LEVEL_COLOURS) - 1)]},
                       name=level_names[k],
                       hovertemplate="%{y}: P(" + level_names[k] + ") = %{x:.4f}<extra></extra>")
        for trace in start[:3]:
            trace.showlegend = False
        return start

    first = first_traces()
    for i, trace in enumerate(first):
        fig.add_trace(trace, row=1, col=1 if i < 3 else 2)
    animated = list(range(1, 1 + len(first)))
    fig.update_layout(sliders=[{
        # the steps' labels would overlap: only the current one is shown, above the slider
        "active": 0, "currentvalue": {"prefix": "time ", "font": {"size": 15,
                                                                  "color": "#222"}},
        "font": {"color": "rgba(0,0,0,0)"}, "ticklen": 3, "x": 0.14, "len": 0.86,
        "pad": {"t": 50},
        "steps": [{"label": _clock(t * mission.time_step, unit, per), "method": "animate",
                   "args": [[str(int(t))], {"mode": "immediate", "transition": {"duration": 0},
                                            "frame": {"duration": 0, "redraw": True}}]}
                  for t in steps]}],
        updatemenus=[{"type": "buttons", "showactive": False, "direction": "left", "x": 0,
                      "xanchor": "left", "y": 0, "yanchor": "top", "pad": {"t": 85},
                      "buttons": [
                          {"label": "▶ play", "method": "animate",
                           "args": [None, {"frame": {"duration": 120, "redraw": True},
                                           "transition": {"duration": 0},
                                           "fromcurrent": True}]},
                          {"label": "❚❚", "method": "animate",
                           "args": [[None], {"mode": "immediate",
                                             "frame": {"duration": 0}}]}]}],
        barmode="stack", height=max(600, 18 * rows + 200), dragmode="pan",
        legend={"orientation": "h", "x": 0.66, "y": 1.0, "yanchor": "bottom",
                "title": {"text": "level of each location"}},
        margin={"t": 90, "l": 60, "r": 20, "b": 40},
        title="The plan over time (the optimal policy's exact distribution)")
    _map_axes(fig, 1, 1)
    low, high = _plan_extent(xy, plan, mission)
    fig.update_xaxes(range=[low[0], high[0]], row=1, col=1)
    fig.update_yaxes(scaleanchor="x", range=[low[1], high[1]], row=1, col=1)
    fig.update_xaxes(title_text="probability", range=[0, 1], row=1, col=2)
    fig.update_yaxes(title_text="", autorange="reversed", row=1, col=2,
                     tickfont={"size": 9 if rows > 30 else 11})
    spec = fig.to_dict()
    spec["frames"] = [{"name": str(int(t)), "traces": animated, "data": traces(int(t))}
                      for t in steps]
    return spec


def _plan_extent(xy: np.ndarray, plan, mission: m.Mission) -> tuple[np.ndarray, np.ndarray]:
    """The part of the map the plan uses (the nodes the robot can be at, the start, the
    task locations), with a margin: the first view of a large map; pan and zoom for more."""
    used = (plan.at_node.max(axis=0) > 0)
    used[[t.node for t in mission.tasks] + [mission.start]] = True
    for j, (a, b) in enumerate(plan.travels):
        if plan.travel[:, j].max() > 0:
            used[[a, b]] = True
    low, high = xy[used].min(axis=0), xy[used].max(axis=0)
    margin = np.maximum(0.12 * (high - low), 3.0)
    return low - margin, high + margin


def _clock(seconds: float, unit: str, per: float) -> str:
    if unit == "s":
        return f"{seconds:g} s"
    return f"{int(seconds // 60)}:{int(round(seconds % 60)):02d} min"


def stop_figure(report: Report) -> go.Figure:
    """P(stopped), P(at home), P(ended at home) and the expected reward collected, against
    time."""
    plan = report.plan
    start = report.main.check.mission.start
    unit, per = time_unit(plan.times_seconds[-1])
    x = plan.times_seconds / per
    fig = make_subplots(specs=[[{"secondary_y": True}]])
    for values, name, dash in ((plan.stopped, "P(mission stopped)", "solid"),
                               (plan.at_node[:, start], "P(robot at home)", "dot"),
                               (plan.stopped_at[:, start], "P(stopped at home)", "dash")):
        fig.add_trace(go.Scatter(x=x, y=values, mode="lines", name=name,
                                 line={"shape": "hv", "dash": dash}), secondary_y=False)
    fig.add_trace(go.Scatter(x=x, y=plan.reward, mode="lines", name="expected reward so far",
                             line={"shape": "hv", "color": "#7f7f7f"}), secondary_y=True)
    fig.update_xaxes(title_text=f"time ({unit})")
    fig.update_yaxes(title_text="probability", range=[0, 1.02], secondary_y=False)
    fig.update_yaxes(title_text="expected reward collected", secondary_y=True, showgrid=False)
    fig.update_layout(title="Stopping and home against time", height=420,
                      legend={"orientation": "h", "y": -0.25})
    return fig


def curve_figure(run: ModelRun) -> go.Figure | None:
    """Each property's optimum for every time bound, one panel (y axis) per unit."""
    if not run.curves:
        return None
    props = {p.name: p for p in run.check.properties if isinstance(p, m.Property)}
    units = sorted({unit_of(props[name]) for name in run.curves})
    fig = make_subplots(rows=len(units), cols=1, shared_xaxes=True, vertical_spacing=0.08)
    h = run.check.horizon_steps
    seconds = np.arange(h + 1) * run.check.mission.time_step
    unit, per = time_unit(seconds[-1])
    for name, values in run.curves.items():
        row = units.index(unit_of(props[name])) + 1
        shown = np.where(np.isinf(values), np.nan, values)
        fig.add_trace(go.Scatter(x=seconds / per, y=shown, mode="lines", name=name,
                                 line={"shape": "hv"},
                                 hovertemplate=f"{name}<br>bound %{{x:.2f}} {unit}: "
                                 "%{y:.4f}<extra></extra>"), row=row, col=1)
    for i, label in enumerate(units, start=1):
        fig.update_yaxes(title_text=label, row=i, col=1)
    fig.update_xaxes(title_text=f"time bound ({unit})", row=len(units), col=1)
    fig.update_layout(title=f"Value against the time bound ({run.variant})",
                      height=260 + 220 * len(units), legend={"orientation": "h", "y": -0.15})
    return fig


def histogram_figure(run: ModelRun) -> go.Figure | None:
    """The simulated total rewards, with the exact mean and the simulated mean marked."""
    sim = run.simulation
    if sim is None:
        return None
    rewards = np.asarray(sim.rewards, float)
    fig = go.Figure(go.Histogram(x=rewards, nbinsx=min(80, max(10, len(np.unique(rewards)))),
                                 marker={"color": "#4878a8"}, name="executions"))
    mean = sim.summary["mean"]
    fig.add_vline(x=mean, line={"color": "black", "width": 2},
                  annotation_text=f"simulated mean {mean:.2f}", annotation_position="top left")
    if sim.exact is not None:
        fig.add_vline(x=sim.exact, line={"color": ROBOT, "width": 2, "dash": "dash"},
                      annotation_text=f"exact mean {sim.exact:.2f}",
                      annotation_position="bottom right")
    fig.update_xaxes(title_text="total reward of an execution")
    fig.update_yaxes(title_text="executions (count)")
    missing = "" if sim.exact is not None else " (exact mean not computed)"
    fig.update_layout(title=f"{run.variant}: {sim.summary['runs']:,} simulated executions in "
                      f"{sim.world} (seed {sim.seed}){missing}", height=400, bargap=0.05)
    return fig


def comparison_figure(report: Report) -> go.Figure | None:
    """The planning models side by side: each one's optimal value in its own model and its
    policy's exact and simulated value in the world (mean ± 1.96 standard errors)."""
    if len(report.runs) < 2:
        return None
    names = [run.variant for run in report.runs]
    fig = go.Figure()
    fig.add_trace(go.Bar(x=names, y=[reward_value(run) for run in report.runs],
                         name="optimal value in its own model", marker={"color": "#9ecae1"}))
    sims = [run.simulation for run in report.runs if run.simulation is not None]
    if len(sims) == len(report.runs):
        fig.add_trace(go.Bar(x=names, y=[s.exact if s.exact is not None else math.nan
                                         for s in sims],
                             name="exact value of its policy in the world",
                             marker={"color": "#08519c"}))
        fig.add_trace(go.Bar(x=names, y=[s.summary["mean"] for s in sims],
                             error_y={"type": "data",
                                      "array": [1.96 * s.summary["sem"] for s in sims]},
                             name="simulated mean (95% interval)", marker={"color": "#fdae6b"}))
    fig.update_yaxes(title_text="expected total reward")
    fig.update_xaxes(title_text="planning model")
    fig.update_layout(title="Planning models compared", barmode="group", height=420)
    return fig


def reward_value(run: ModelRun) -> float:
    """R{"reward"}max=? [ F "end" ] in the model's own planning model: its policy's value."""
    sim = run.simulation
    if sim is not None and sim.policy_value is not None:
        return sim.policy_value
    return run.check.values.get("max_reward", math.nan)
