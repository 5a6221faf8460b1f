"""multi(...): the Pareto front and constrained optima by weighted sums on the sweep,
hand-computed and against Storm's multi-objective engine on the export."""
from __future__ import annotations

import json
from fractions import Fraction

import pytest
from click.testing import CliRunner

from uvcheck.api import check
from uvcheck.cli import main

from .test_properties import ONE_SHELF, TWO_SHELVES

CONSTRAINED = 'multi(R{"reward"}max=? [ F "end" ], P>=0.5 [ F "home" ])'
PARETO = 'multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ])'


def test_hand_computed_front_and_constrained_optimum(write_model):
    """ONE_SHELF in 30 s: stop at once is (reward 0, home 1); serving and then trying to get
    back is (10, 1/4) (a 10 s leg out, then a 10 s leg back). Every other policy lies below
    the segment between them; so the best reward with home at least 1/2 mixes the two with
    weight 2/3 on serving: 20/3."""
    result = check(write_model(ONE_SHELF), properties=(CONSTRAINED, PARETO), exact=True)
    assert result.exact_values == {CONSTRAINED: Fraction(20, 3)}  # no exact line for a front
    front = [v.values for v in result.multi[PARETO].front]
    assert front == [pytest.approx((10.0, 0.25)), pytest.approx((0.0, 1.0))]
    optimum = result.multi[CONSTRAINED].optimum
    assert result.values[CONSTRAINED] == pytest.approx(20 / 3, rel=1e-9)
    assert optimum.weights == pytest.approx((2 / 3, 1 / 3), rel=1e-9)
    assert optimum.vertices[0].values == pytest.approx((10.0, 0.25))
    assert optimum.values[1] == pytest.approx(0.5, rel=1e-9)


@pytest.mark.parametrize("prop, verdict", [
    ('multi(R{"reward"}>=6 [ F "end" ], P>=0.5 [ F "home" ])', True),
    ('multi(R{"reward"}>=7 [ F "end" ], P>=0.5 [ F "home" ])', False),
    ('multi(R{"reward"}max=? [ F "end" ], P>=0.5 [ F false ])', None),  # infeasible
    ('multi(R{"reward"}max=? [ F "end" ], Pmin=? [ F "home" ])', None),  # Pareto
])
def test_achievability_and_infeasible_constraints(write_model, prop, verdict):
    result = check(write_model(ONE_SHELF), properties=(prop,))
    assert result.verdicts.get(prop) == verdict
    if "false" in prop:
        assert result.multi[prop].optimum is None


def test_the_command_line_prints_the_front_and_the_mixture(write_model, tmp_path):
    path = write_model(ONE_SHELF)
    picture = tmp_path / "front.png"
    run = CliRunner().invoke(main, ["check", str(path), "-q", "-p", CONSTRAINED, "-p", PARETO,
                                    "--pareto", str(picture)], catch_exceptions=False)
    assert run.exit_code == 0, run.output
    assert "mixes two deterministic policies, weights 0.666667 and 0.333333" in run.output
    assert "pareto front of" in run.output
    assert picture.read_bytes().startswith(b"\x89PNG")
    run = CliRunner().invoke(main, ["check", str(path), "-q", "--json", "-p", CONSTRAINED,
                                    "-p", PARETO], catch_exceptions=False)
    data = json.loads(run.output)
    front = data["multi"][PARETO]["front"]
    assert [pytest.approx(v) for v in front] == [[10.0, 0.25], [0.0, 1.0]]
    assert data["multi"][CONSTRAINED]["weight_of_first"] == pytest.approx(2 / 3)
    assert data["values"][PARETO] is None


# ---- against Storm's multi-objective engine ---------------------------------------------------
def _storm_multi(stormpy, tmp_path, model_text, props_text, precise: bool = True):
    """Storm's multi-objective results of the exported properties, at 1e-9 absolute
    (`precise`) or at Storm's default precision."""
    import stormpy.developer as developer
    path = tmp_path / "exported.prism"
    path.write_text(model_text)
    program = stormpy.parse_prism_program(str(path))
    parsed = stormpy.parse_properties(";".join(props_text.strip().splitlines()), program)
    model = stormpy.build_model(program, parsed)
    env = developer.Environment()
    if precise:
        settings = env.modelchecker().multi()
        settings.precision = stormpy.Rational("1/1000000000")
        settings.precision_type = developer.MultiObjectivePrecisionType.ABSOLUTE
    return model, [developer.perform_multi_objective_model_checking(
        env, model, p.get_raw_formula()) for p in parsed]


def _mix_at(front, second):
    """The first objective on our front (a polyline) where the second equals `second`."""
    for (a0, b0), (a1, b1) in zip(front, front[1:]):
        if min(b0, b1) <= second <= max(b0, b1):
            weight = 1.0 if b1 == b0 else (b1 - second) / (b1 - b0)
            return weight * a0 + (1 - weight) * a1
    return None


@pytest.mark.storm
@pytest.mark.parametrize("variant, horizon", [
    pytest.param("I-AD-FN", "3min", marks=pytest.mark.slow), ("S-ST-FN", "150s"),
    ("I-AD-TSP", "3min")])
def test_constrained_optima_and_fronts_agree_with_storm(models, write_model, tmp_path,
                                                        variant, horizon):
    stormpy = pytest.importorskip("stormpy")
    service = (models / "uv_tiny_service.uvm").read_text()
    write_model(service.replace('label "home" = at base;', ""), "service.uvm")
    properties = ('multi(R{"reward"}max=? [ F "end" ], P>=0.95 [ F "home" ])',
                  'multi(R{"reward"}max=? [ F "end" ], P>=0.6 [ F "home" ])',
                  'multi(Pmax=? [ F "home" ], R{"reward"}>=120 [ F "end" ])',
                  PARETO)
    result = check(write_model(TWO_SHELVES), horizon=horizon, variant=variant,
                   properties=properties)
    model_text, props_text = result.compiled.space.export_prism(result.compiled.horizon_steps,
                                                               result.properties)
    model, outcomes = _storm_multi(stormpy, tmp_path, model_text, props_text)
    state = model.initial_states[0]
    for prop, outcome in zip(properties[:3], outcomes[:3]):
        assert result.values[prop] == pytest.approx(outcome.get_value(state), rel=1e-6), prop
    front = [v.values for v in result.multi[PARETO].front]
    scale = max(abs(a) for a, _ in front)
    for normal, offset in ((h.normal_vector, h.offset)
                           for h in outcomes[3].get_over_approximation().halfspaces):
        for vertex in front:  # ours are achieved: inside Storm's over-approximation
            assert normal[0] * vertex[0] + normal[1] * vertex[1] <= offset + 1e-6 * scale
    for a, b in outcomes[3].get_under_approximation().vertices:  # Storm's: on or below ours
        if b <= front[-1][1] and b >= front[0][1]:
            assert a <= _mix_at(front, b) + 1e-6 * scale
