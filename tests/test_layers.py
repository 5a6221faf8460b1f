"""The sweep's value layers (engine/layers.py): the sliding window, the ring and the layers
that keep only each layer's prefix give the same values and policies, bit for bit."""
from __future__ import annotations

import numpy as np
import pytest

import uvcheck.engine.layers as layers
from uvcheck.api import check
from uvcheck.engine.layers import LayerRing, PrefixLayers, SlidingLayers, value_layers

from .test_reachable import ring_model

KINDS = {"sliding": (2**62, 2**62), "ring": (0, 2**62), "prefix": (0, 0)}  # (sliding, prefix)


def solved(path, horizon, variant, kind, monkeypatch):
    sliding, prefix = KINDS[kind]
    monkeypatch.setattr(layers, "SLIDING_BYTES", sliding)
    monkeypatch.setattr(layers, "PREFIX_BYTES", prefix)
    result = check(path, horizon=horizon, variant=variant, layout="reachable", keep_policy=True)
    chosen = value_layers(result.compiled.mdp, 0.0)
    assert type(chosen) is {"sliding": SlidingLayers, "ring": LayerRing,
                            "prefix": PrefixLayers}[kind]
    return result


@pytest.mark.parametrize("variant", ["I-AD-FN", "S-ST-FN", "I-ND-FN"])
def test_every_kind_of_layers_gives_the_same_bits(tmp_path, monkeypatch, variant):
    path = tmp_path / "ring.uvm"
    path.write_text(ring_model(8) + 'property "soon" = Pmax=? [ F<=20 "home" ];\n',
                    encoding="utf-8")
    results = {kind: solved(path, "40s", variant, kind, monkeypatch) for kind in KINDS}
    reference = results.pop("sliding")
    for result in results.values():
        assert result.values == reference.values  # exactly
        for name, solution in reference.solutions.items():
            assert np.array_equal(result.solutions[name].policy, solution.policy)


def test_shipped_model_properties_agree_with_prefix_layers(monkeypatch):
    sliding = solved("models/uv_tiny.uvm", "6min", "I-AD-FN", "sliding", monkeypatch)
    prefix = solved("models/uv_tiny.uvm", "6min", "I-AD-FN", "prefix", monkeypatch)
    assert prefix.values == sliding.values
    for name, solution in sliding.solutions.items():
        assert np.array_equal(prefix.solutions[name].policy, solution.policy)


def test_the_circular_buffers_keep_the_pieces_the_sweep_reads_and_wrap():
    """Driven as the sweep drives it, every stored piece an entry can still read holds what
    was written into it (the configurations' for the longest delay into a configuration,
    the chance nodes' and the end's for the longest into those), and both buffers wrap
    around (each one's capacity is the most that its reach of consecutive pieces takes plus
    one piece)."""
    mdp = check("models/uv_tiny.uvm", horizon="6min", variant="I-AD-FN", layout="reachable",
                count_states=False).compiled.mdp
    store = PrefixLayers(mdp, -1.0)
    configs, chance = store.stored_configs, store.stored_chance
    delay, target = np.divmod(mdp.outcomes.indices, mdp.width)
    into_configs = target < mdp.n_configs
    assert configs.reach == delay[into_configs].max() < chance.reach == delay[~into_configs].max()
    wrapped = set()
    for tau in range(mdp.horizon_steps, -1, -1):
        layer = store.layer(tau)
        layer[:] = tau + np.arange(mdp.width) / mdp.width  # what layer τ holds
        for later in range(tau + 1, mdp.horizon_steps + 1):
            nc, na = int(store.configs[later]), int(store.chance[later])
            full = later + np.arange(mdp.width) / mdp.width
            if later - tau <= configs.reach:
                start = int(configs.offset[later])
                assert np.array_equal(store.values[start:start + nc], full[:nc])
            if later - tau <= chance.reach:
                start = int(chance.offset[later])
                stored = store.values[start:start + na + 1]
                assert np.array_equal(stored[:na], full[mdp.n_configs:mdp.n_configs + na])
                assert stored[-1] == full[mdp.end_column]
        for name, pieces in (("configs", configs), ("chance", chance)):
            if len(pieces.live) > 1 and pieces.live[-1][1] == pieces.low:
                wrapped.add(name)
    assert wrapped == {"configs", "chance"}


@pytest.mark.parametrize("kind", list(KINDS))
def test_layers_reset_for_the_next_sweep_give_what_new_layers_give(kind, monkeypatch):
    """Within `shared_sweeps` the layers are reset, not made anew: sweeps of
    different end values after one another give the bits of separate sweeps (uv_tiny at
    3 min slides its window, a prefix of each layer at a time)."""
    from uvcheck.engine.query import END, Query
    from uvcheck.engine.sweep import shared_sweeps, solve
    from uvcheck.vocabulary import Direction, QueryKind
    sliding, prefix = KINDS[kind]
    monkeypatch.setattr(layers, "SLIDING_BYTES", sliding)
    monkeypatch.setattr(layers, "PREFIX_BYTES", prefix)
    mdp = check("models/uv_tiny.uvm", horizon="3min", variant="I-AD-FN", layout="reachable",
                count_states=False).compiled.mdp
    reward = mdp.rewards[next(iter(mdp.rewards))]
    queries = [Query(QueryKind.REWARD, Direction.MAX, END, reward, terminal=(end, -end))
               for end in (0.0, 5.0, -2.5)]
    alone = [solve(mdp, query, keep_policy=True) for query in queries]
    with shared_sweeps(mdp):
        shared = [solve(mdp, query, keep_policy=True) for query in queries]
    for one, other in zip(alone, shared):
        assert one.values_at_start.tobytes() == other.values_at_start.tobytes()
        assert np.array_equal(one.policy, other.policy)


def test_the_product_into_a_kept_buffer_gives_scipys_bits():
    """`product_into` runs scipy's kernel into the layers' buffer: the bits of `matrix @ x`, and
    a small matrix (numpy's) keeps its own product."""
    import scipy.sparse as sp

    from uvcheck.engine.csr import from_coo
    rng = np.random.default_rng(3)
    rows, cols, entries = 500, 2000, 3000
    coo = (rng.random(entries), rng.integers(0, rows, entries), rng.integers(0, cols, entries))
    x = rng.normal(size=cols) * 1e3
    out = np.full(rows + 10, np.nan)
    matrix = sp.csr_matrix((coo[0], (coo[1], coo[2])), shape=(rows, cols))
    for first in (rows, rows // 3):
        part = matrix[:first]
        assert layers.product_into(part, x, out).tobytes() == (part @ x).tobytes()
    small = from_coo(*coo, (rows, cols), small=True)
    assert layers.product_into(small, x, out).tobytes() == (small @ x).tobytes()


# the S-ST-FN cases take over ten seconds (pieces of 7 rows in a Python loop): slow
@pytest.mark.parametrize("variant", ["I-AD-FN", pytest.param("S-ST-FN", marks=pytest.mark.slow)])
def test_values_and_evaluations_by_pieces_of_configurations_give_the_same_bits(
        tmp_path, monkeypatch, variant):
    """Without a policy to keep, the prefix layers make a layer's choice values a piece of
    configurations at a time (`PrefixLayers.successor_pieces`): the values are those of the
    sliding window, bit for bit, with pieces of a few choices (the rewards, the home choices
    and the decisions split across them), and so is a policy's evaluation."""
    from uvcheck.engine.sweep import evaluate, solve
    path = tmp_path / "ring.uvm"
    path.write_text(ring_model(8) + 'property "soon" = Pmax=? [ F<=20 "home" ];\n',
                    encoding="utf-8")
    reference = solved(path, "40s", variant, "sliding", monkeypatch)
    monkeypatch.setattr(layers, "PIECE_ROWS", 7)
    pieces = solved(path, "40s", variant, "prefix", monkeypatch)
    compiled = pieces.compiled
    for prop in pieces.properties:
        query, whole = compiled.query(prop), pieces.solutions[prop.name]  # (a whole layer)
        alone = solve(compiled.mdp, query)  # the values alone: by pieces
        assert alone.policy is None and alone.initial_value == reference.values[prop.name]
        assert alone.values_at_start.tobytes() == whole.values_at_start.tobytes()
        kept = evaluate(compiled.mdp, query, whole.policy.__getitem__)
        assert kept.values_at_start.tobytes() == alone.values_at_start.tobytes()


@pytest.mark.parametrize("variant", ["I-AD-FN", pytest.param("S-ST-FN", marks=pytest.mark.slow)])
def test_coded_probabilities_give_the_same_bits(tmp_path, monkeypatch, variant):
    """A reachable model swept by prefix layers keeps its outcome probabilities as codes into
    a table of the distinct ones (`engine.csr.CodedCsr`), decoded a piece of rows at a time:
    its values, policies, policy evaluations and flat counts are those of the same model
    with float64 probabilities swept by the sliding window, bit for bit (scipy's matrices
    forced: a small model keeps numpy's, which are not coded)."""
    import uvcheck.engine.timed as timed
    from uvcheck.engine.csr import CodedCsr, as_scipy
    from uvcheck.engine.explicit import flatten
    from uvcheck.engine.policy import reachable_under
    from uvcheck.engine.reachability import model_size
    from uvcheck.engine.sweep import evaluate, solve
    monkeypatch.setattr(timed, "SMALL_WORK", 0)
    path = tmp_path / "ring.uvm"
    path.write_text(ring_model(8) + 'property "soon" = Pmax=? [ F<=20 "home" ];\n',
                    encoding="utf-8")
    reference = solved(path, "40s", variant, "sliding", monkeypatch)
    plain = reference.compiled.mdp.outcomes
    monkeypatch.setattr(layers, "PIECE_ROWS", 7)
    pieces = solved(path, "40s", variant, "prefix", monkeypatch)
    mdp = pieces.compiled.mdp
    assert isinstance(mdp.outcomes, CodedCsr) and mdp.outcomes.codes.dtype == np.uint8
    assert mdp.outcomes.data.tobytes() == plain.data.tobytes()
    assert np.array_equal(mdp.outcomes.indices, plain.indices)
    rows = np.array([5, 0, mdp.n_choices - 1, 5])
    assert (as_scipy(mdp.outcomes[rows]) != plain[rows]).nnz == 0
    assert pieces.values == reference.values  # exactly
    assert model_size(mdp) == model_size(reference.compiled.mdp)
    for prop in pieces.properties:
        query, whole = pieces.compiled.query(prop), pieces.solutions[prop.name]
        assert np.array_equal(whole.policy, reference.solutions[prop.name].policy)
        alone = solve(mdp, query)  # the values alone: by pieces of configurations
        assert alone.values_at_start.tobytes() == whole.values_at_start.tobytes()
        kept = evaluate(mdp, query, whole.policy.__getitem__)
        assert kept.values_at_start.tobytes() == alone.values_at_start.tobytes()
    # the readers of whole rows: the flat explicit MDP and a policy's forward reach
    flat, plain_flat = flatten(mdp), flatten(reference.compiled.mdp)
    assert (flat.transitions != plain_flat.transitions).nnz == 0
    policy = next(iter(pieces.solutions.values())).policy
    reached = [(tau, c.tolist()) for tau, c in reachable_under(mdp, policy.__getitem__)]
    assert reached == [(tau, c.tolist()) for tau, c in
                       reachable_under(reference.compiled.mdp, policy.__getitem__)]


@pytest.mark.parametrize("variant", ["I-AD-FN", "I-ND-FN"])
def test_a_model_swept_by_prefixes_keeps_codes_of_the_same_values(tmp_path, monkeypatch,
                                                                   variant):
    """Swept by prefix layers, a large reachable model keeps its outcome probabilities and
    its rewards per choice as codes into tables of the distinct ones (written so by the
    assembly): decoded, the same bits as the model assembled without them, and the same
    forward count."""
    from uvcheck.engine import timed
    from uvcheck.engine.csr import CodedCsr, CodedVector
    from uvcheck.engine.reachability import model_size
    monkeypatch.setattr(timed, "SMALL_WORK", 0)  # (scipy's matrices, as a large model's)
    path = tmp_path / "ring.uvm"
    path.write_text(ring_model(8), encoding="utf-8")
    plain = solved(path, "40s", variant, "sliding", monkeypatch).compiled.mdp
    kept = solved(path, "40s", variant, "prefix", monkeypatch).compiled.mdp
    assert isinstance(kept.outcomes, CodedCsr) and not isinstance(plain.outcomes, CodedCsr)
    assert kept.outcomes.codes.dtype == np.uint8
    for part in ("indices", "indptr"):
        assert np.array_equal(getattr(kept.outcomes, part), getattr(plain.outcomes, part))
    assert kept.outcomes.data.tobytes() == plain.outcomes.data.tobytes()
    assert set(kept.rewards) == set(plain.rewards)
    for name, reward in kept.rewards.items():
        assert isinstance(reward, CodedVector) and reward.codes.dtype == np.uint8
        assert np.asarray(reward).tobytes() == plain.rewards[name].tobytes()
        assert np.array_equal(reward.nonzero_positions(), np.flatnonzero(plain.rewards[name]))
    assert model_size(kept) == model_size(plain)


def test_a_coded_vector_reads_as_the_array_it_stands_for():
    """Indexing, numpy's functions, arithmetic and comparisons see the decoded float64
    values; it cannot be written into."""
    from uvcheck.engine.csr import CodedVector
    table = np.array([0.0, -0.0, 1.5, np.nan])
    codes = np.array([2, 0, 1, 3, 2], np.uint8)
    coded, plain = CodedVector(codes, table), table[codes]
    assert (len(coded), coded.shape, coded.dtype) == (5, (5,), np.float64)
    assert coded[np.array([4, 0])].tolist() == [1.5, 1.5] and coded[2] == 0.0
    assert np.asarray(coded).tobytes() == plain.tobytes()
    assert np.array_equal(coded.nonzero_positions(), np.flatnonzero(plain))  # NaN counts
    assert (2.0 * coded)[0] == 3.0 and (coded + coded)[4] == 3.0
    assert (coded > 0).tolist() == [True, False, False, False, True]
    assert np.array_equal(np.concatenate([coded, [7.0]])[:5], plain, equal_nan=True)
    assert coded.astype(np.float32).dtype == np.float32
    assert coded.nbytes == codes.nbytes + table.nbytes
    with pytest.raises(TypeError):
        coded[0] = 1.0
    assert not hasattr(coded, "fill")  # (no array method that writes)
