"""The multi-objective search's shortcuts (engine/multi.py, engine/sweep.py) change no
answer: the choices decided in a table equal those of the segment reductions, the sweeps of
`shared_sweeps` equal separate ones, and a segment settled by its supporting lines (no
sweep) leaves the front as probing it would."""
from __future__ import annotations

import numpy as np
import pytest

from uvcheck.api import check
from uvcheck.engine import multi
from uvcheck.engine.sweep import _Decision, shared_sweeps, solve
from uvcheck.errors import BudgetError
from uvcheck.vocabulary import Direction

from .test_properties import TWO_SHELVES

PARETO = 'multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ])'


def count_sweeps(patch: pytest.MonkeyPatch) -> list:
    """The weights of every weighted sweep the searches make while `patch` holds, as the
    search counts them against its budget (`_Search._count`)."""
    counted: list = []
    original = multi._Search._count

    def counting(self, weights):
        counted.append(weights)
        return original(self, weights)

    patch.setattr(multi._Search, "_count", counting)
    return counted


@pytest.fixture
def two_shelves(models, write_model):
    service = (models / "uv_tiny_service.uvm").read_text()
    write_model(service.replace('label "home" = at base;', ""), "service.uvm")
    result = check(write_model(TWO_SHELVES), horizon="150s", properties=(PARETO,),
                   count_states=False)
    compiled = result.compiled
    return (compiled.mdp, compiled.objectives(result.properties[0])[0],
            compiled.home_choices())


@pytest.mark.parametrize("direction", [Direction.MAX, Direction.MIN])
def test_the_table_decides_as_the_segments(two_shelves, direction):
    """Values drawn from a few levels, so that many configurations have tied choices."""
    mdp = two_shelves[0]
    table = _Decision(mdp, direction)
    assert table.table is not None, "the model's configurations have similar choice counts"
    segments = _Decision(mdp, direction, tabled=False)
    rng = np.random.default_rng(13)
    for n in (mdp.n_configs, mdp.n_configs // 2, 1):
        q = rng.integers(0, 3, int(mdp.choice_starts[n])).astype(float)
        q[::5] = np.inf if direction is Direction.MIN else -np.inf
        best, chosen = table.decide(q, n)
        expected_best, expected_chosen = segments.decide(q, n)
        assert best.tobytes() == expected_best.tobytes()
        assert (chosen == expected_chosen).all()


def _argmax_reference(mdp, q, n, maximise):
    """Each configuration's choices in a row padded with the worst value: the first
    optimal choice as numpy's argmax finds it (the first NaN, if any), and its value."""
    counts = np.diff(mdp.choice_starts[:n + 1])
    table = np.full((n, int(counts.max())), -np.inf if maximise else np.inf)
    configs = np.repeat(np.arange(n), counts)
    table[configs, np.arange(len(q)) - mdp.choice_starts[configs]] = q
    chosen = table.argmax(1) if maximise else table.argmin(1)
    return table[np.arange(n), chosen], chosen


@pytest.mark.parametrize("direction", [Direction.MAX, Direction.MIN])
def test_the_table_decides_nan_and_signed_zeros_as_an_argmax(two_shelves, direction):
    """A NaN (where infinities of both signs meet) is chosen where it comes first, as an
    argmax chooses; between 0.0 and -0.0 the first is chosen, with its sign."""
    mdp = two_shelves[0]
    decision = _Decision(mdp, direction)
    rng = np.random.default_rng(5)
    for n in (mdp.n_configs, mdp.n_configs // 3):
        q = rng.choice([0.0, -0.0, 1.0, -1.0], int(mdp.choice_starts[n]))
        for nan in (False, True):
            if nan:
                q[::7] = np.nan
            best, chosen = decision.decide(q, n)
            expected_best, expected_chosen = _argmax_reference(
                mdp, q, n, direction is Direction.MAX)
            assert best.tobytes() == expected_best.tobytes()
            assert (chosen == expected_chosen).all()


def test_shared_sweeps_change_no_value_or_choice(two_shelves):
    mdp, objectives, home = two_shelves
    query = multi._query(objectives, (0.3, 0.7), home)
    alone = solve(mdp, query, keep_policy=True)
    with shared_sweeps(mdp):
        shared = [solve(mdp, query, keep_policy=True) for _ in range(2)]
    for solution in shared:
        assert solution.values_at_start.tobytes() == alone.values_at_start.tobytes()
        assert (solution.policy == alone.policy).all()


@pytest.mark.parametrize("precision", [multi.PARETO_PRECISION, 1e-2])
def test_segments_settled_without_a_sweep_leave_the_front_as_probing_them(two_shelves,
                                                                         monkeypatch, precision):
    """At a coarse precision, some segments are settled without a sweep."""
    mdp, objectives, home = two_shelves
    swept = count_sweeps(monkeypatch)
    front = multi.pareto_front(mdp, objectives, home, precision=precision)
    settled = len(swept)
    swept.clear()
    # an apex infinitely far: every segment is probed by a sweep, as before the shortcut
    monkeypatch.setattr(multi._Search, "apex", lambda self, a, b: np.array([np.inf, np.inf]))
    probed = multi.pareto_front(mdp, objectives, home, precision=precision)
    assert [v.values for v in probed] == [v.values for v in front]
    assert all((a.policy == b.policy).all() for a, b in zip(probed, front))
    assert settled < len(swept) if precision > multi.PARETO_PRECISION else settled <= len(swept)


@pytest.mark.parametrize("model, horizon", [("two shelves", "150s"), ("uv_tiny", "2min")])
def test_the_front_is_the_same_in_one_worker_or_two(models, write_model, model, horizon):
    """The same vertices in the same order, to the last bit, with the same policies and
    the same number of sweeps (the segments are searched as the workers come free)."""
    if model == "uv_tiny":
        path = models / "uv_tiny.uvm"
    else:
        service = (models / "uv_tiny_service.uvm").read_text()
        write_model(service.replace('label "home" = at base;', ""), "service.uvm")
        path = write_model(TWO_SHELVES)
    result = check(path, horizon=horizon, properties=(PARETO,), count_states=False)
    compiled = result.compiled
    mdp = compiled.mdp
    objectives = result.compiled.objectives(result.properties[0])[0]
    fronts, sweeps = [], []
    for workers in (1, 2, 2):
        with pytest.MonkeyPatch.context() as patch:
            counted = count_sweeps(patch)
            fronts.append(multi.pareto_front(mdp, objectives, compiled.home_choices(),
                                             workers=workers))
        sweeps.append(sorted(counted))
    alone = fronts[0]
    assert len(alone) > 2
    for front in fronts[1:]:
        assert [np.array(v.values).tobytes() for v in front] == \
            [np.array(v.values).tobytes() for v in alone]
        assert [v.weights for v in front] == [v.weights for v in alone]
        assert all((a.policy == b.policy).all() for a, b in zip(front, alone))
    assert sweeps[1] == sweeps[0] == sweeps[2]


@pytest.mark.parametrize("workers", [1, 2])
def test_the_sweep_budget_is_counted_alike_in_one_worker_or_two(two_shelves, workers):
    mdp, objectives, home = two_shelves
    with pytest.MonkeyPatch.context() as patch:
        needed = count_sweeps(patch)
        multi.pareto_front(mdp, objectives, home, workers=workers)
    multi.pareto_front(mdp, objectives, home, max_sweeps=len(needed), workers=workers)
    with pytest.raises(BudgetError, match=f"more than {len(needed) - 1:,} weighted sweeps"):
        multi.pareto_front(mdp, objectives, home, max_sweeps=len(needed) - 1,
                           workers=workers)


def test_a_constrained_optimum_is_the_same_in_one_worker_or_two(two_shelves):
    mdp, objectives, home = two_shelves
    front = multi.pareto_front(mdp, objectives, home, workers=1)
    bound = (front[1].values[1] + front[-2].values[1]) / 2
    one, two = (multi.constrained_optimum(mdp, objectives, bound, home, workers=workers)
                for workers in (1, 2))
    assert one is not None and two is not None
    assert np.array(one.values).tobytes() == np.array(two.values).tobytes()
    assert one.weights == two.weights
    assert all((a.policy == b.policy).all() for a, b in zip(one.vertices, two.vertices))
