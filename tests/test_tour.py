"""The TSP tour: exact order against brute force, the heuristic, leg distributions."""
from __future__ import annotations

import dataclasses
import itertools
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse.csgraph as csgraph

from uvcheck.api import load
from uvcheck.compiler import model as m
from uvcheck.compiler.errors import ModelError
from uvcheck.compiler.tour import (
    EXACT_LIMIT,
    convolve_steps,
    format_tour,
    held_karp_order,
    heuristic_order,
    path_cost,
    plan_tour,
)

MODELS = Path(__file__).resolve().parent.parent / "models"


@pytest.fixture(scope="module")
def base_mission():
    return load(MODELS / "uv_tiny.uvm")


def random_mission(base: m.Mission, rng: np.random.Generator, n_tasks: int,
                   start_has_task: bool = False) -> m.Mission:
    """A random map: coordinates in a 40 m square, a random spanning tree of undirected
    edges (so every node reaches every other) plus a few extra edges, some one-way; travel
    times are whole 5 s multiples (so equally long orders happen) or two-point distributions."""
    n = n_tasks + (0 if start_has_task else 1) + int(rng.integers(0, 3))  # a few plain nodes
    xy = rng.uniform(0, 40, size=(n, 2))
    nodes = tuple(m.Node(f"n{i}", (float(x), float(y))) for i, (x, y) in enumerate(xy))

    def travel() -> m.DurationDist:
        if rng.random() < 0.3:
            low = 5.0 * int(rng.integers(1, 6))
            return m.DurationDist((low, low + 10.0), (0.5, 0.5))
        return m.DurationDist((5.0 * int(rng.integers(1, 9)),), (1.0,))

    pairs = {}
    order = rng.permutation(n)
    for k in range(1, n):  # spanning tree: each node joins an earlier one
        a, b = int(order[k]), int(order[rng.integers(0, k)])
        dist = travel()
        pairs[(a, b)] = pairs[(b, a)] = dist
    for _ in range(n):
        a, b = (int(x) for x in rng.choice(n, size=2, replace=False))
        if (a, b) not in pairs:
            pairs[(a, b)] = travel()  # one-way
    edges = tuple(m.Edge(a, b, d) for (a, b), d in sorted(pairs.items()))
    start = 0
    task_nodes = rng.choice(np.arange(0 if start_has_task else 1, n), size=n_tasks,
                            replace=False)
    if start_has_task and start not in task_nodes:
        task_nodes[0] = start
    q = base.tasks[0].difficulty
    tasks = tuple(m.Task(int(v), "uv", q) for v in task_nodes)
    return dataclasses.replace(base, nodes=nodes, start=start, tasks=tasks, edges=edges)


def reference_distances(mission: m.Mission) -> np.ndarray:
    """All-pairs expected travel seconds by Floyd–Warshall (scipy), not networkx."""
    n = len(mission.nodes)
    weights = np.zeros((n, n))
    for e in mission.edges:
        weights[e.source, e.target] = e.travel.mean_seconds()
    return csgraph.floyd_warshall(weights, directed=True)


def brute_force(mission: m.Mission) -> tuple[float, tuple[int, ...]]:
    """Cheapest order by trying every permutation of the task nodes (in increasing task
    position, so the first optimum found is the lexicographically first)."""
    dist = reference_distances(mission)
    others = [t.node for t in mission.tasks if t.node != mission.start]
    best, best_order = np.inf, None
    for perm in itertools.permutations(range(len(others))):
        stops = [mission.start] + [others[p] for p in perm]
        cost = sum(dist[a, b] for a, b in zip(stops, stops[1:]))
        if best_order is None or cost < best - 1e-9 * max(1.0, best):
            best, best_order = cost, tuple(stops)
    return best, best_order


def assert_valid_tour(mission: m.Mission, tour) -> None:
    assert tour.stops[0] == mission.start
    assert sorted(tour.stops) == sorted({mission.start} | {t.node for t in mission.tasks})
    edges = {(e.source, e.target): e for e in mission.edges}
    for leg, a, b in zip(tour.legs, tour.stops, tour.stops[1:]):
        assert (leg.source, leg.target) == (a, b)
        assert leg.path[0] == a and leg.path[-1] == b
        assert leg.expected_seconds == pytest.approx(
            sum(edges[p].travel.mean_seconds() for p in zip(leg.path, leg.path[1:])))
        assert leg.probs.sum() == pytest.approx(1.0)
    assert tour.expected_seconds == pytest.approx(sum(l.expected_seconds for l in tour.legs))


@pytest.mark.parametrize("seed", range(20))
def test_exact_tour_equals_brute_force(base_mission, seed):
    rng = np.random.default_rng(seed)
    mission = random_mission(base_mission, rng, n_tasks=3 + seed % 5,
                             start_has_task=seed % 4 == 0)
    tour = plan_tour(mission)
    assert tour.exact
    assert_valid_tour(mission, tour)
    best, best_order = brute_force(mission)
    assert tour.expected_seconds == pytest.approx(best, rel=1e-12)
    assert tour.stops == best_order  # ties: the lexicographically first optimal order
    assert plan_tour(mission).stops == tour.stops


def test_held_karp_on_asymmetric_matrices_with_missing_paths():
    rng = np.random.default_rng(7)
    for _ in range(30):
        n = int(rng.integers(2, 8))
        cost = rng.integers(1, 6, size=(n, n)).astype(float)
        cost[rng.random((n, n)) < 0.2] = np.inf
        order = held_karp_order(cost)
        best = min(path_cost(cost, (0,) + p) for p in itertools.permutations(range(1, n)))
        assert order[0] == 0 and sorted(order) == list(range(n))
        assert path_cost(cost, order) == best


def test_shipped_tours():
    partial = load(MODELS / "uv_tiny.uvm")
    names = lambda mission, tour: [mission.nodes[s].name for s in tour.stops]  # noqa: E731
    tour = plan_tour(partial)
    # 22 + 20 + 20 + 28 + 20 + 20 = 130 s; starting with shelf4 costs 25 + ... + 20 = 133 s
    assert names(partial, tour) == ["base", "shelf1", "shelf2", "shelf3", "shelf6", "shelf5",
                                    "shelf4"]
    assert tour.expected_seconds == pytest.approx(130.0)
    full = load(MODELS / "uv_tiny_fc.uvm")
    tour = plan_tour(full)
    # the map is symmetric, so base-shelf4-...-shelf1 is as cheap: the lower index goes first
    assert names(full, tour)[:2] == ["base", "shelf1"]
    assert tour.expected_seconds == pytest.approx(21.6 + 18 + 18 + 24 + 18 + 18)
    text = format_tour(full, tour)
    assert "base -> shelf1 -> shelf2 -> shelf3 -> shelf6 -> shelf5 -> shelf4" in text
    assert "117.6 s" in text


def test_tour_is_the_same_in_a_fresh_process():
    # uv_tiny_fc has equally cheap tours; the choice must not depend on hashing or run
    script = ("from uvcheck.api import load; from uvcheck.compiler.tour import plan_tour; "
              "import sys; print(plan_tour(load(sys.argv[1])).stops)")
    path = MODELS / "uv_tiny_fc.uvm"
    env = dict(os.environ, PYTHONHASHSEED="12345")
    # -P: not the source folder on sys.path, the installed package
    run = subprocess.run([sys.executable, "-P", "-c", script, str(path)], capture_output=True,
                         text=True, env=env, check=True)
    assert run.stdout.strip() == str(plan_tour(load(path)).stops)


def is_two_opt_optimal(cost: np.ndarray, order: list[int]) -> bool:
    """No reversal of a segment (keeping the first stop) makes the open path cheaper."""
    current = path_cost(cost, order)
    for a in range(1, len(order)):
        for b in range(a + 1, len(order)):
            other = order[:a] + order[a:b + 1][::-1] + order[b + 1:]
            if path_cost(cost, other) < current - 1e-9 * current:
                return False
    return True


@pytest.mark.parametrize("seed", range(3))
def test_heuristic_on_many_stops(base_mission, seed):
    rng = np.random.default_rng(100 + seed)
    mission = random_mission(base_mission, rng, n_tasks=EXACT_LIMIT + 2 + seed)
    tour = plan_tour(mission)
    assert not tour.exact
    assert_valid_tour(mission, tour)
    assert len(tour.stops) == len(mission.tasks) + 1
    assert plan_tour(mission).stops == tour.stops
    # a 2-opt local optimum of the directed costs, no better than the exact optimum
    dist = reference_distances(mission)
    stops = list(tour.stops)
    cost = dist[np.ix_(stops, stops)]
    assert is_two_opt_optimal(cost, list(range(len(stops))))
    exact = path_cost(cost, held_karp_order(cost))
    assert exact <= tour.expected_seconds + 1e-9
    assert tour.expected_seconds <= 1.5 * exact


def test_heuristic_order_is_deterministic_and_starts_with_nearest():
    rng = np.random.default_rng(3)
    cost = rng.uniform(1, 10, size=(15, 15))
    order = heuristic_order(cost)
    assert order == heuristic_order(cost.copy())
    assert order[0] == 0 and sorted(order) == list(range(15))
    assert is_two_opt_optimal(cost, order)


def test_leg_distribution_is_the_convolution():
    # {1: .5, 2: .5} then {3: 1} → {4: .5, 5: .5}
    steps, probs = convolve_steps([(np.array([1, 2]), np.array([0.5, 0.5])),
                                   (np.array([3]), np.array([1.0]))])
    assert steps.tolist() == [4, 5] and probs.tolist() == [0.5, 0.5]
    edges = [m.Edge(0, 1, m.DurationDist((1.0, 2.0), (0.5, 0.5))),
             m.Edge(1, 2, m.DurationDist((3.0,), (1.0,)))]
    steps, probs = convolve_steps(e.travel.steps(1.0) for e in edges)
    assert steps.tolist() == [4, 5] and probs.tolist() == [0.5, 0.5]
    # rounding up per edge: 6 s and 6 s with Δ = 5 s are 2 + 2 steps, not ceil(12/5) = 3
    edges = [m.Edge(0, 1, m.DurationDist((6.0,), (1.0,))),
             m.Edge(1, 2, m.DurationDist((6.0, 11.0), (0.25, 0.75)))]
    steps, probs = convolve_steps(e.travel.steps(5.0) for e in edges)
    assert steps.tolist() == [4, 5] and probs.tolist() == [0.25, 0.75]


UNREACHABLE = """
model "u" { time_step = 5 s; }
difficulty d { only }
service s { level one reward 1; duration 0 -> 1 { only: 10 s; } }
map {
  node base; node a; node island;
  start base;
  task a s difficulty {only: 1};
  task island s difficulty {only: 1};
  edge base -- a : 10 s;
  %s
}
"""


def test_unreachable_task_is_an_error(write_model):
    mission = load(write_model(UNREACHABLE % ""))
    with pytest.raises(ModelError, match="task node 'island' is not reachable from the start "
                                         "node; a TSP tour needs every task reachable"):
        plan_tour(mission)


def test_no_visiting_order_is_an_error(write_model):
    # island can be reached from a, and a from base, but from island there is no way back:
    # base → island → a is impossible, base → a → island works.
    ok = load(write_model(UNREACHABLE % "edge a -> island : 10 s;"))
    assert [ok.nodes[s].name for s in plan_tour(ok).stops] == ["base", "a", "island"]
    # both tasks hang off base one way: after either, the other cannot be reached
    stuck = load(write_model(UNREACHABLE.replace("edge base -- a", "edge base -> a")
                             % "edge base -> island : 10 s;"))
    with pytest.raises(ModelError, match="no visiting order"):
        plan_tour(stuck)
