"""`uvcheck report`: the plan over time against an independent forward pass, the report
file's contents and errors, and the page as a person sees it in a real (headless) browser."""
from __future__ import annotations

import re
import shutil
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest

from uvcheck.api import prepare
from uvcheck.compiler.spaces.base import ChoiceKind
from uvcheck.engine.csr import as_scipy
from uvcheck.execution.policies import optimal_policy
from uvcheck.report.forward import plan_over_time

ROOT = Path(__file__).resolve().parents[1]
TINY = ROOT / "models" / "uv_tiny.uvm"


def reference_plan(compiled, choice):
    """The forward distribution by plain Python, over (configuration, levels so far): every
    decision's outcome holds the robot where its action puts it from its start to its
    arrival; a location's level is the `high` of the last serve that arrived (0 before).
    Knows nothing of the state's own level factors."""
    mdp, mission, actions = compiled.mdp, compiled.mission, compiled.actions.actions
    h, c, width = mdp.horizon_steps, mdp.n_configs, mdp.width
    outcomes, draws = as_scipy(mdp.outcomes), as_scipy(mdp.chance)
    nodes, tasks = mission.nodes, mission.tasks
    n_levels = 1 + max(mission.services[t.service].max_level for t in tasks)
    at = np.zeros((h + 1, len(nodes)))
    stopped = np.zeros((h + 1, len(nodes)))
    travel: dict = defaultdict(lambda: np.zeros(h + 1))
    levels = np.zeros((h + 1, len(tasks), n_levels))
    reward = np.zeros(h + 1)
    tour = compiled.tour
    arrivals: dict = defaultdict(lambda: defaultdict(float))
    arrivals[0][(mdp.initial, (0,) * len(tasks))] = 1.0
    for tau in range(h + 1):
        here: dict = defaultdict(float)
        for (column, done), mass in arrivals.pop(tau, {}).items():
            if column < c:
                here[(column, done)] += mass
                continue
            row = column - c
            for j in range(draws.indptr[row], draws.indptr[row + 1]):
                here[(int(draws.indices[j]), done)] += mass * draws.data[j]
        for (config, done), mass in here.items():
            if mass == 0:
                continue
            r = int(mdp.choice_starts[config] + choice[tau, config])
            action = actions[mdp.choice_actions[r]]
            node = int(mdp.factors["node"][config])
            if action.kind is ChoiceKind.MOVE:
                edge = mission.edges[action.edge]
                where = ("travel", (edge.source, edge.target))
            elif action.kind is ChoiceKind.NEXT and action.leg >= 0:
                where = ("travel", (tour.stops[action.leg], tour.stops[action.leg + 1]))
            else:
                where = ("node", node)
            after = list(done)
            if action.kind is ChoiceKind.SERVE:
                after[action.task] = action.high
            for j in range(outcomes.indptr[r], outcomes.indptr[r + 1]):
                delay, target = divmod(int(outcomes.indices[j]), width)
                flow = mass * outcomes.data[j]
                for t in range(tau, min(tau + delay, h + 1)):
                    if where[0] == "node":
                        at[t, node] += flow
                    else:
                        travel[where[1]][t] += flow
                    for k, level in enumerate(done):
                        levels[t, k, level] += flow
                if tau + delay > h:
                    continue
                reward[tau + delay:] += flow * mdp.rewards["reward"][r]
                if target == mdp.end_column:
                    stopped[tau + delay:, node] += flow
                    for k, level in enumerate(after):
                        levels[tau + delay:, k, level] += flow
                else:
                    arrivals[tau + delay][(target, tuple(after))] += flow
    return at + stopped, stopped, dict(travel), levels, reward


def _policy(variant: str, horizon: str, model: Path = TINY):
    job = prepare(model, horizon=horizon, variant=variant)
    return optimal_policy(job.mission, job.horizon_steps, job.variant)


@pytest.mark.parametrize("variant, horizon", [("I-AD-FN", "2min"), ("I-ST-FN", "90s"),
                                              ("S-ST-TSP", "3min"), ("I-AD-TSP", "3min")])
def test_plan_over_time_equals_a_plain_forward_pass(variant, horizon):
    policy = _policy(variant, horizon)
    plan = plan_over_time(policy.compiled, policy.table.choice)
    at, stopped, travel, levels, reward = reference_plan(policy.compiled, policy.table.choice)
    np.testing.assert_allclose(plan.at_node, at, atol=1e-12)
    np.testing.assert_allclose(plan.stopped_at, stopped, atol=1e-12)
    np.testing.assert_allclose(plan.levels, levels, atol=1e-12)
    np.testing.assert_allclose(plan.reward, reward, atol=1e-9)
    for j, pair in enumerate(plan.travels):
        np.testing.assert_allclose(plan.travel[:, j], travel.get(pair, 0.0), atol=1e-12)
    assert set(travel) <= set(plan.travels)
    # every step, the robot is somewhere; by the bound it has collected the optimal value
    total = plan.at_node.sum(axis=1) + plan.travel.sum(axis=1)
    np.testing.assert_allclose(total, 1.0, atol=1e-12)
    assert plan.reward[-1] == pytest.approx(policy.value, abs=1e-9)
    start = policy.compiled.mission.start
    leaving = [j for j, (a, _) in enumerate(plan.travels) if a == start]
    assert plan.at_node[0, start] + plan.travel[0, leaving].sum() == pytest.approx(1.0)
    assert plan.stopped[-1] > 0.5  # these missions end by a stop within the bound


# ---- the report file ---------------------------------------------------------------------
def _report(tmp_path, *args) -> tuple[int, str, Path]:
    from click.testing import CliRunner

    from uvcheck.cli import main
    out = tmp_path / "report.html"
    result = CliRunner().invoke(main, ["report", *map(str, args), "--out", str(out)])
    return result.exit_code, result.output, out


def test_report_is_one_self_contained_page(tmp_path):
    code, output, out = _report(tmp_path, TINY, "-T", "1min", "--runs", "50",
                                "--model", "I-AD-FN", "--model", "S-ST-TSP")
    assert code == 0, output
    assert f"wrote {out}" in output
    page = out.read_text(encoding="utf-8")
    assert page.count("<script") == page.count("</script>")
    # nothing is fetched: no script, style or image comes from elsewhere
    assert not re.search(r"<(script|link|img)[^>]+(src|href)=['\"]?(https?:)?//", page)
    assert page.count("Plotly.newPlot") == 7  # map, plan, stops, curve, 2 histograms, models
    for section in ("mission", "answer", "plan", "bound", "executions"):
        assert f"id='{section}'" in page
    assert "S-ST-TSP" in page and "tour (6 stops" in page  # the TSP model's tour on the map


def test_a_bound_from_alpha_shows_its_terms(tmp_path):
    from uvcheck.alpha import alpha_bound
    from uvcheck.api import load
    code, output, out = _report(tmp_path, TINY, "--alpha", "0.5,0,0", "--runs", "0")
    assert code == 0, output
    bound = alpha_bound(load(TINY), "0.5,0,0")
    page = out.read_text(encoding="utf-8")
    assert (f"ceil({bound.tour_seconds:.1f} s + {bound.service_seconds:.1f} s) = "
            f"{bound.seconds:g} s") in page
    assert f"= {bound.steps:,} steps of 5 s" in page
    assert "No executions were simulated" in page


@pytest.mark.parametrize("args, message", [
    (["-T", "1min", "--out", "x.png"], "give a name ending in .html"),
    (["-T", "nope", "--out", "r.html"], "is not a time"),
    (["-T", "1min", "--model", "X-Y", "--out", "r.html"], ""),
    (["-T", "1min", "--runs", "-1", "--out", "r.html"], "--runs must be at least 0"),
    (["-T", "1min", "--seed", "-3", "--out", "r.html"], "--seed must be"),
    (["-T", "1min", "--model", "I-AD-FN", "--model", "I-AD-FN", "--out", "r.html"],
     "given twice")])
def test_bad_input_is_one_line_and_writes_nothing(tmp_path, monkeypatch, args, message):
    from click.testing import CliRunner

    from uvcheck.cli import main
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(main, ["report", str(TINY), *args])
    assert result.exit_code == 2, result.output
    assert message in result.output
    assert len(result.output.strip().splitlines()) == 1, result.output
    assert "Traceback" not in result.output
    assert not list(tmp_path.iterdir())


def test_the_report_never_overwrites_its_model(tmp_path):
    from click.testing import CliRunner

    from uvcheck.cli import main
    model = tmp_path / "tiny.html"
    shutil.copy(TINY, model)
    shutil.copy(TINY.parent / "uv_tiny_service.uvm", tmp_path)
    before = model.read_bytes()
    result = CliRunner().invoke(main, ["report", str(model), "-T", "1min", "--out", str(model)])
    assert result.exit_code == 2 and "is the model itself" in result.output
    assert model.read_bytes() == before


# ---- the page in a real browser -------------------------------------------------------------
CHROMIUM = Path("/usr/bin/chromium")
BROWSER_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--no-first-run"]
PAGE_TIMEOUT_MS = 300_000  # a loaded machine parses 5 MB of plotly.js slowly


def _browser_or_skip():
    if not CHROMIUM.exists():
        pytest.skip(f"no browser: {CHROMIUM} is missing (.ci/browser installs it)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("no browser driver: playwright is not installed (.ci/browser installs it)")
    return sync_playwright


@pytest.fixture(scope="module")
def browser_page(tmp_path_factory):
    """uv_tiny's report at 2 min, open in headless Chromium; console errors collected."""
    sync_playwright = _browser_or_skip()
    folder = tmp_path_factory.mktemp("report")
    out = folder / "uv_tiny.html"
    from click.testing import CliRunner

    from uvcheck.cli import main
    result = CliRunner().invoke(main, ["report", str(TINY), "-T", "2min", "--runs", "200",
                                       "--out", str(out)])
    assert result.exit_code == 0, result.output
    with sync_playwright() as driver:
        browser = driver.chromium.launch(executable_path=str(CHROMIUM), args=BROWSER_ARGS,
                                         timeout=PAGE_TIMEOUT_MS)
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        page.set_default_timeout(PAGE_TIMEOUT_MS)
        errors: list[str] = []
        page.on("console", lambda msg: errors.append(msg.text) if msg.type == "error" else None)
        page.on("pageerror", lambda err: errors.append(str(err)))
        page.route("**/*", lambda route: route.continue_() if route.request.url.startswith(
            "file:") else (errors.append(f"fetched {route.request.url}"), route.abort()))
        page.goto(out.as_uri(), wait_until="load")
        page.wait_for_function("() => document.querySelectorAll('.js-plotly-plot').length"
                               " >= 5")
        yield page, errors, folder
        browser.close()


def _figures(page) -> list[dict]:
    return page.evaluate("""() => Array.from(document.querySelectorAll('.js-plotly-plot'))
        .map(gd => { const box = gd.getBoundingClientRect();
                     return {id: gd.id, width: box.width, height: box.height,
                             traces: gd.querySelectorAll('.trace, .bars').length}; })""")


def _shown(page) -> dict:
    """What the plan's map shows now: the slider's step, the robot's probabilities at the
    nodes and on the travels, each location's level distribution (the traces' data)."""
    return page.evaluate("""() => { const gd = document.getElementById('plan-map');
        const slider = gd.layout.sliders[0];
        const active = slider.active;
        // plotly keeps a numeric array either as is or as a typed-array spec (base64)
        const kinds = {f8: Float64Array, f4: Float32Array, i4: Int32Array, i2: Int16Array,
                       i1: Int8Array, u1: Uint8Array};
        const numbers = v => {
            if (!v || !v.bdata) return Array.from(v);
            const bytes = Uint8Array.from(atob(v.bdata), ch => ch.charCodeAt(0));
            return Array.from(new kinds[v.dtype](bytes.buffer)); };
        return {step: Number(slider.steps[active].args[0][0]),
                nodes: numbers(gd.data[2].customdata),
                travel: numbers(gd.data[3].customdata),
                levels: gd.data.slice(4).map(bar => numbers(bar.x))}; }""")


def _move_slider(page, fraction: float) -> dict:
    """Click the slider's rail at `fraction` of its length, as a person would, and wait
    until the map has been redrawn for the step it chose."""
    before = page.evaluate("() => window.__redrawn || 0")
    page.evaluate("""() => { const gd = document.getElementById('plan-map');
        if (!window.__listening) { window.__listening = true;
            gd.on('plotly_animated', () => { window.__redrawn = (window.__redrawn||0) + 1; }); }
        }""")
    rail = page.locator("#plan-map .slider-rail-touch-rect").first
    rail.scroll_into_view_if_needed()
    box = rail.bounding_box()
    assert box is not None
    page.mouse.click(box["x"] + fraction * box["width"], box["y"] + box["height"] / 2)
    page.wait_for_function(f"() => (window.__redrawn || 0) > {before}", timeout=60_000)
    return _shown(page)


@pytest.mark.slow  # a browser's start and 5 MB of plotly.js: 10-30 s
def test_the_page_loads_and_every_figure_renders(browser_page):
    page, errors, folder = browser_page
    figures = _figures(page)
    ids = {f["id"] for f in figures}
    assert {"mission-map", "plan-map", "plan-stops", "value-curve", "rewards"} <= ids
    for figure in figures:
        assert figure["width"] > 100 and figure["height"] > 100, figure
        assert figure["traces"] > 0, figure
    shot = folder / "report.png"
    page.screenshot(path=str(shot), full_page=True)
    png = shot.read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 50_000
    assert errors == []


@pytest.mark.slow
def test_the_slider_shows_the_exact_distribution(browser_page):
    page, errors, _ = browser_page
    policy = _policy("I-AD-FN", "2min")
    at, _stopped, travel, levels, _reward = reference_plan(policy.compiled, policy.table.choice)
    plan = plan_over_time(policy.compiled, policy.table.choice)
    seen = [_shown(page)]
    for fraction in (0.3, 0.62, 0.97):
        seen.append(_move_slider(page, fraction))
    steps = [s["step"] for s in seen]
    assert steps[0] == 0 and len(set(steps)) == 4, steps
    assert seen[1]["nodes"] != seen[2]["nodes"]  # the robot has moved on the map
    for shown in seen:
        t = shown["step"]
        np.testing.assert_allclose(shown["nodes"], at[t], atol=1e-9)
        np.testing.assert_allclose(shown["travel"],
                                   [travel.get(pair, np.zeros(len(at)))[t]
                                    for pair in plan.travels], atol=1e-9)
        np.testing.assert_allclose(np.array(shown["levels"]).T, levels[t], atol=1e-9)
    assert errors == []
