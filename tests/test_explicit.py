"""The flat explicit MDP: its sizes are the counted ones (checked against Storm elsewhere),
and solving it by value iteration gives the sweep's values."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from uvcheck.api import load, resolve_properties
from uvcheck.compiler.build import build
from uvcheck.compiler.variants import Variant
from uvcheck.engine.explicit import flatten
from uvcheck.engine.iterative import value_iteration
from uvcheck.engine.reachability import model_size
from uvcheck.engine.sweep import solve
from uvcheck.errors import ModelError

# a mission whose start carries a task (the first state draws its difficulty)
START_AT_TASK = (Path(__file__).parent / "data" / "start_at_task.uvm").read_text() + """\
label "a_done" = level a >= 1;
property "r" = Rmax=? [ F "end" ];
property "p" = Pmax=? [ F "a_done" ];
"""


def answerable(compiled, prop) -> bool:
    """Whether this variant's state can answer `prop` (a TSP state forgets left stops)."""
    try:
        compiled.query(prop)
    except ModelError:
        return False
    return True


@pytest.mark.parametrize("case, steps, variant", [
    ("uv_tiny.uvm", 24, "I-AD-FN"), ("uv_tiny_fc.uvm", 18, "S-ST-FN"),
    ("uv_tiny.uvm", 40, "I-AD-TSP"), ("start", 20, "I-AD-FN"), ("start", 20, "I-ST-TSP")])
def test_flat_mdp_has_the_counted_size_and_the_swept_values(models, write_model, case, steps,
                                                            variant):
    path = write_model(START_AT_TASK) if case == "start" else models / case
    mission = load(path)
    compiled = build(mission, steps, Variant.parse(variant))
    props = [p for p in resolve_properties(mission) if answerable(compiled, p)]
    flat = flatten(compiled.mdp, {p.name: compiled.query(p).target for p in props})
    size = model_size(compiled.mdp)
    assert (flat.n_states, flat.transitions.shape[0], flat.transitions.nnz) == \
        (size.states, size.choices, size.transitions)
    rows = np.asarray(flat.transitions.sum(axis=1)).ravel()
    assert np.allclose(rows, 1.0)  # every choice a distribution over states
    for prop in props:
        reward = flat.rewards[prop.reward] if prop.kind == "R" else None
        values, _ = value_iteration(flat, prop.kind, prop.direction, flat.labels[prop.name],
                                    reward, epsilon=1e-12)
        swept = solve(compiled.mdp, compiled.query(prop)).initial_value
        assert values[flat.initial] == pytest.approx(swept, rel=1e-9), prop.name
    assert flat.action_names[flat.choice_actions[-1]] == "end"
    assert flat.time[-1] == steps + 1 and (np.diff(flat.time) >= 0).all()


HOME_PROPERTIES = """
property "home" = Pmax=? [ F "home" ];
property "home_treated" = Pmax=? [ F "home" & level a >= 1 ];
property "r" = Rmax=? [ F "end" ];
property "best" = multi(R{"reward"}max=? [ F "end" ], P>=0.5 [ F "home" ]);
"""


@pytest.mark.parametrize("variant", ["I-AD-FN", "I-AD-TSP"])
def test_the_home_end_state_is_in_the_flat_mdp_as_check_counts_it(write_model, variant):
    from uvcheck.api import check, explicit_mdp
    text = START_AT_TASK.split('property "r"')[0].replace('label "a_done"', "//") + \
        HOME_PROPERTIES
    path = write_model(text)
    result = check(path, horizon="100s", variant=variant)
    flat = explicit_mdp(path, horizon="100s", variant=variant)
    assert (flat.n_states, flat.transitions.shape[0], flat.transitions.nnz) == \
        (result.size.states, result.size.choices, result.size.transitions)
    assert flat.labels["home"].nonzero()[0].tolist() == [flat.n_states - 1]  # home's end
    assert flat.action_names[flat.choice_actions[-1]] == "end"
    answered = [n for n in ("home", "home_treated") if n in result.values]
    assert answered == (["home", "home_treated"] if variant.endswith("FN") else ["home"])
    for name in answered:  # (a fixed tour's state forgets the levels of the left stops)
        values, _ = value_iteration(flat, "P", "max", flat.labels[name], epsilon=1e-12)
        assert values[flat.initial] == pytest.approx(result.values[name], rel=1e-9), name
    assert 0 < result.values["home"] <= 1


def test_without_home_the_flat_mdp_has_one_end_state(write_model):
    from uvcheck.api import explicit_mdp
    flat = explicit_mdp(write_model(START_AT_TASK), horizon="100s")
    assert (flat.time == flat.time.max()).sum() == 1
