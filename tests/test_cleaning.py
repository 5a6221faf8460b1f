"""The cleaning domain: archetype assignment, durations, the library text."""
from __future__ import annotations

import numpy as np
import pytest
from click.testing import CliRunner

from uvcheck.cleaning import ARCHETYPES, DIRTINESS, assign_archetypes, library_text
from uvcheck.cleaning.cli import cleaning
from uvcheck.cleaning.durations import transition_distribution
from uvcheck.maps import generate_floor, read_model_map

ROOMS = generate_floor("office", 100, seed=1).tasks


def test_assignment_is_deterministic_for_a_seed():
    assert assign_archetypes(ROOMS, seed=11) == assign_archetypes(ROOMS, seed=11)


def test_assignment_differs_for_another_seed():
    a, b = assign_archetypes(ROOMS, seed=11), assign_archetypes(ROOMS, seed=12)
    # 100 rooms, 4 archetypes: equal by chance with probability 4 ** -100
    assert a != b
    assert sum(a[v] != b[v] for v in ROOMS) > 50   # about 3/4 of the rooms differ


def test_assignment_covers_every_location_with_known_archetypes():
    a = assign_archetypes(ROOMS, seed=3)
    assert list(a) == ROOMS and set(a.values()) <= set(ARCHETYPES)
    assert set(a.values()) == set(ARCHETYPES)   # 100 draws of 4: all appear


def test_archetypes_are_distributions_over_the_dirtiness_levels():
    assert DIRTINESS == ("clean", "dirty", "filthy")
    for p in ARCHETYPES.values():
        assert p.shape == (3,) and np.all(p >= 0) and p.sum() == pytest.approx(1, abs=1e-12)


def test_two_step_duration_is_the_hand_computed_convolution():
    # vacuum clean {3: .6, 4: .4} then mop clean {4: .7, 5: .3} (minutes)
    seconds, probs = transition_distribution(0, 2, "clean")
    assert seconds.tolist() == [420, 480, 540]
    assert probs == pytest.approx([0.6 * 0.7, 0.6 * 0.3 + 0.4 * 0.7, 0.4 * 0.3])


def test_dirtier_rooms_take_longer_on_average():
    for level, target in ((0, 1), (1, 2), (2, 3), (0, 3)):
        means = [float(np.dot(*transition_distribution(level, target, d))) for d in DIRTINESS]
        assert means == sorted(means) and means[0] < means[-1]


def test_library_declares_every_transition_and_archetype():
    text = library_text()
    for level, target in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)):
        assert f"duration {level} -> {target} {{" in text
    for name in ARCHETYPES:
        assert f"distribution {name} = {{" in text
    assert "level vacuumed  reward 100;" in text and "level sanitised reward 25;" in text


def test_shipped_library_is_up_to_date(models):
    assert (models / "cleaning_library.uvm").read_text() == library_text()


def test_shipped_models_use_the_seeded_assignment(models):
    for name, rooms in (("cleaning_small", 4), ("cleaning_office", 20)):
        scanned = read_model_map(models / f"{name}.uvm")
        assert len(scanned.map.tasks) == rooms
        expected = assign_archetypes(scanned.map.tasks, seed=1)
        assert {t: _archetype_of(scanned, t) for t in scanned.map.tasks} == expected


def _archetype_of(scanned, task):
    dist = scanned.task_difficulty[task]
    return next(n for n, p in ARCHETYPES.items()
                if np.allclose([dist.get(d, 0) for d in DIRTINESS], p, atol=1e-5))


def test_cli_model_writes_atomically_named_after_the_file(tmp_path):
    out = tmp_path / "floor.uvm"
    result = CliRunner().invoke(cleaning, ["model", "--floor", "office", "--rooms", "8",
                                           "--seed", "2", "--out", str(out)])
    assert result.exit_code == 0, result.output
    text = out.read_text()
    assert text.count("cleaning difficulty") == 8 and 'model "floor"' in text
    assert [p.name for p in tmp_path.iterdir()] == ["floor.uvm"]
