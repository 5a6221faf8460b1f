"""The engine on hand-built time-layered MDPs, without the compiler."""
from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from uvcheck.engine.query import END, Query, Target
from uvcheck.engine.reachability import model_size
from uvcheck.engine.sweep import solve
from uvcheck.engine.timed import assemble
from uvcheck.vocabulary import Comparison, Direction, QueryKind


def worker(horizon: int):
    """One configuration, choices: stop; work (1 step, reward 1); sprint (3 steps, reward
    3.5 with p .8, else 5 steps)."""
    end = 1
    rows = np.zeros(4, dtype=np.int64)
    slots = np.array([0, 1, 2, 2])
    delays = np.array([0, 1, 3, 5])
    targets = np.array([end, 0, 0, 0])
    probs = np.array([1.0, 1.0, 0.8, 0.2])
    actions = np.array([0, 1, 2, 2])
    rewards = {"r": np.array([0.0, 1.0, 3.5, 3.5])}
    return assemble(horizon, 1, 0, rows, slots, delays, targets, probs, actions,
                    ("stop", "work", "sprint"), rewards, sp.csr_matrix((0, 1)), 0,
                    {"node": np.zeros(1, np.int32)})


def reference_values(horizon: int) -> float:
    """The same problem by the textbook recursion over remaining time."""
    v = {}
    for remaining in range(0, horizon + 1):
        work = 1 + v[remaining - 1] if remaining >= 1 else 0
        sprint = 0.0
        if remaining >= 3:
            sprint += 0.8 * (3.5 + v[remaining - 3])
        if remaining >= 5:
            sprint += 0.2 * (3.5 + v[remaining - 5])
        v[remaining] = max(0.0, work, sprint)
    return v[horizon]


@pytest.mark.parametrize("horizon", [0, 1, 4, 7, 300, 1000])  # 300, 1000 slide the buffer
def test_sweep_equals_the_textbook_recursion(horizon):
    mdp = worker(horizon)
    query = Query("R", "max", END, mdp.rewards["r"])
    solution = solve(mdp, query, keep_policy=True)
    assert solution.initial_value == pytest.approx(reference_values(horizon), rel=1e-12)
    assert solution.policy.shape == (horizon + 1, 1)


def test_policy_prefers_the_first_optimal_choice():
    mdp = worker(3)
    solution = solve(mdp, Query("R", "max", END, mdp.rewards["r"]), keep_policy=True)
    # τ=0 (3 left): work·3 = 3 vs sprint .8·3.5 = 2.8 → work (choice 1). τ=3: stop (0).
    assert solution.policy[:, 0].tolist() == [1, 1, 1, 0]


def test_probability_and_min_queries():
    mdp = worker(4)
    at_start = Target(at_end=False, configs_at=lambda tau: np.array([tau == 3]))
    assert solve(mdp, Query("P", "max", at_start)).initial_value == pytest.approx(1.0)
    assert solve(mdp, Query("P", "min", at_start)).initial_value == pytest.approx(0.0)
    assert solve(mdp, Query("R", "min", END, mdp.rewards["r"])).initial_value == 0.0


def test_flat_model_size_by_hand():
    # H=4: states (c, τ) for τ=0..4 all reachable (work), plus end: 6.
    # choices: 3 per state + end's self-loop = 16.
    # transitions per τ: stop 1; work 1 (in time if τ<4, else to end: still 1);
    # sprint: τ=0: 3→τ3 + 5→end = 2; τ=1: 2 (4, end); τ≥2: both to end = 1. Sum:
    # stops 5 + works 5 + sprints (2+2+1+1+1) + end 1 = 18.
    size = model_size(worker(4))
    assert (size.states, size.choices, size.transitions) == (6, 16, 18)


def test_evaluating_the_optimal_policy_gives_the_optimal_value_and_others_less():
    from uvcheck.engine.sweep import evaluate
    mdp = worker(7)
    query = Query("R", "max", END, mdp.rewards["r"])
    optimal = solve(mdp, query, keep_policy=True)
    again = evaluate(mdp, query, lambda tau: optimal.policy[tau].astype(np.int64))
    assert again.initial_value == pytest.approx(optimal.initial_value, rel=1e-15)
    # Always sprint (choice 2), r steps left: V(r) = .8·[r≥3](3.5+V(r-3)) + .2·[r≥5](3.5+V(r-5)),
    # V(0..2) = 0, V(3) = V(4) = .8·3.5 = 2.8, V(7) = .8·(3.5+V(4)) + .2·(3.5+V(2)) = 5.74.
    sprint = evaluate(mdp, query, lambda tau: np.array([2]))
    assert sprint.initial_value == pytest.approx(5.74, rel=1e-12)


def retry_mdp():
    """State 0: 'try' (reward 1; goal with p .4, else back to 0) or 'safe' (reward 4, goal
    surely); state 1: the goal (self-loop). A cycle: not solvable by the time sweep."""
    from uvcheck.engine.iterative import ExplicitMDP
    transitions = sp.csr_matrix(np.array([[0.6, 0.4], [0.0, 1.0], [0.0, 1.0]]))
    return ExplicitMDP(transitions, np.array([0, 2, 3])), np.array([1.0, 4.0, 0.0])


def test_value_iteration_on_a_cyclic_model_by_hand():
    from uvcheck.engine.iterative import value_iteration
    mdp, reward = retry_mdp()
    goal = np.array([False, True])
    # Always try: expected tries until success = 1/.4 = 2.5, each earning 1.
    rmin, _ = value_iteration(mdp, "R", "min", goal, reward)
    rmax, _ = value_iteration(mdp, "R", "max", goal, reward)
    assert rmin[0] == pytest.approx(2.5, rel=1e-5) and rmax[0] == pytest.approx(4.0)
    pmax, _ = value_iteration(mdp, "P", "max", goal)
    assert pmax[0] == pytest.approx(1.0)


def test_value_iteration_stopping_criterion_and_divergence():
    from uvcheck.engine.iterative import ExplicitMDP, NoConvergence, value_iteration
    mdp, reward = retry_mdp()
    goal = np.array([False, True])
    # The error after k tries-only iterations is 2.5·.6^k: a looser epsilon stops earlier.
    _, loose = value_iteration(mdp, "R", "min", goal, reward, epsilon=1e-2)
    _, tight = value_iteration(mdp, "R", "min", goal, reward, epsilon=1e-8)
    assert loose < tight
    looping = ExplicitMDP(sp.csr_matrix(np.array([[1.0, 0.0], [0.0, 1.0]])), np.array([0, 1, 2]))
    with pytest.raises(NoConvergence):  # reward 1 forever, target never reached
        value_iteration(looping, "R", "max", goal, np.array([1.0, 0.0]), max_iterations=500)
    from uvcheck.errors import UvcheckError
    assert issubclass(NoConvergence, UvcheckError)


def test_a_query_takes_its_kind_and_direction_as_text_or_enum():
    assert Query("R", "max", END) == Query(QueryKind.REWARD, Direction.MAX, END)
    assert Query("P", "min", END).kind is QueryKind.PROBABILITY
    with pytest.raises(ValueError):
        Query("X", "max", END)
    levels = np.array([0, 1, 2])
    assert [Comparison(op).holds(levels, 1).tolist() for op in ("=", "!=", "<", "<=", ">", ">=")
            ] == [[False, True, False], [True, False, True], [True, False, False],
                  [True, True, False], [False, False, True], [False, True, True]]


def duration_model():
    """Three configurations whose choices take 1-4 steps (probabilities 0.1, 0.2, 0.7 and
    others), some sharing a distribution, some not (one swaps two outcomes' probabilities,
    one has two outcomes of the same duration)."""
    end = 3
    rows = np.array([0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2])
    slots = np.array([0, 1, 1, 1, 0, 1, 1, 1, 2, 0, 1, 1, 2, 2, 2])
    delays = np.array([0, 1, 2, 4, 0, 1, 2, 4, 3, 0, 2, 2, 1, 2, 4])
    targets = np.array([end, 1, 2, 0, end, 2, 0, 1, 0, end, 0, 1, 2, 1, 0])
    probs = np.array([1.0, 0.1, 0.2, 0.7, 1.0, 0.1, 0.2, 0.7, 1.0, 1.0, 0.3, 0.7,
                      0.2, 0.1, 0.7])
    rewards = {"r": np.array([0.0, 2.0, 2.0, 2.0, 0.0, 2.0, 2.0, 2.0, 1.0, 0.0, 3.0, 3.0,
                              1.0, 1.0, 1.0])}
    return assemble(6, 3, 0, rows, slots, delays, targets, probs, np.zeros(15, np.int64),
                    ("go",), rewards, sp.csr_matrix((0, 3)), 0,
                    {"node": np.zeros(3, np.int32)})


@pytest.mark.parametrize("collide", [False, True])
def test_duration_mass_is_the_earning_rows_times_the_steps_left(monkeypatch, collide):
    """The table of distinct distributions gives, to the last bit, the gains a copy of the
    earning rows gave (their product, delays as columns, with the 0/1 vector of δ ≤ s, times
    the rewards); also when every row's hash collides (each is checked against its group's
    first)."""
    from uvcheck.engine import durations
    from uvcheck.engine.csr import SmallCsr
    if collide:
        monkeypatch.setattr(durations, "_PRIME", np.uint64(0))  # every hash 0
    mdp = duration_model()
    earning = np.flatnonzero(mdp.rewards["r"])
    mass = durations.DurationMass(mdp.outcomes, mdp.width, mdp.max_delay, earning)
    sub = mdp.outcomes[earning]
    rows = SmallCsr(sub.data, sub.indices // mdp.width, sub.indptr,
                    (len(earning), mdp.max_delay + 1))
    rewards = mdp.rewards["r"][earning]
    for paid in (1, 3, len(earning)):
        for steps_left in range(mdp.max_delay + 3):
            alive = (np.arange(mdp.max_delay + 1) <= steps_left).astype(float)
            expected = np.full(mdp.n_choices, 0.5)  # as the sweep added them
            expected[earning[:paid]] += rewards[:paid] * (rows @ alive)[:paid]
            gains = np.full(mdp.n_choices, 0.5)
            mass.gains(earning, mdp.rewards["r"]).add(gains, paid, steps_left)
            assert gains.tobytes() == expected.tobytes()
    # five earning choices, four distributions: the 1-2-4 step choices of the first two
    # configurations share one (their targets differ), the third's comes in another order
    assert len(mass.table[0]) == 4
    kind = mass.kind.tolist()
    assert kind[0] == kind[1] and len(set(kind[1:])) == 4


def test_a_row_prefix_of_a_scipy_matrix_shares_its_arrays():
    """A prefix of rows (most layers') and its transposed product read the matrix's own
    arrays, also where they hold less than half of its entries (scipy's constructor would
    copy them), with scipy's products to the last bit."""
    from uvcheck.engine.csr import first_rows, from_arrays, transposed_product
    rng = np.random.default_rng(3)
    dense = rng.random((40, 7)) * (rng.random((40, 7)) < 0.5)
    full = sp.csr_matrix(dense)
    matrix = from_arrays(full.data, full.indices, full.indptr, full.shape, small=False)
    x, y = rng.random(7), rng.random(40)
    for rows in (3, 10, 40):
        prefix = first_rows(matrix, rows)
        assert np.shares_memory(prefix.data, full.data)
        assert np.shares_memory(prefix.indices, full.indices)
        assert (prefix @ x).tobytes() == (full[:rows] @ x).tobytes()
        assert (transposed_product(matrix, y[:rows]).tobytes()
                == (full[:rows].T @ y[:rows]).tobytes())
        assert (transposed_product(matrix, y[rows // 2:rows], rows // 2).tobytes()
                == (full[rows // 2:rows].T @ y[rows // 2:rows]).tobytes())
