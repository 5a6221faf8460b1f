"""Properties are typed from the parser on: the path operator is a `PathOperator`, a
`multi(...)` is a `MultiProperty` of single `Property` objectives, and the language's words
live in the leaf `uvcheck.vocabulary`, which the engine shares without the compiler."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from uvcheck.api import load
from uvcheck.compiler import model as m
from uvcheck.compiler.checker import check_property
from uvcheck.compiler.labels import property_uses_home
from uvcheck.compiler.parser import parse_property
from uvcheck.vocabulary import Direction, PathOperator, QueryKind

ONE_LEVEL_SHELF = (Path(__file__).parent / "data" / "one_level_shelf.uvm").read_text()
MODEL = ONE_LEVEL_SHELF


def checked(write_model, text: str) -> m.AnyProperty:
    return check_property(load(write_model(MODEL)), parse_property(text, "<property>"), "p")


@pytest.mark.parametrize("text, operator, written", [
    ('Pmax=? [ F "end" ]', PathOperator.EVENTUALLY, "F"),
    ("Pmin=? [ F<=30 s at shelf ]", PathOperator.EVENTUALLY, "F"),
    ("Pmax=? [ G !at shelf ]", PathOperator.GLOBALLY, "G"),
    ("Pmax=? [ !at shelf U level shelf >= 1 ]", PathOperator.UNTIL, "U"),
    ('R{"reward"}max=? [ C<=30 s ]', PathOperator.CUMULATIVE, "C"),
], ids=["eventually", "bounded-eventually", "globally", "until", "cumulative"])
def test_each_path_formula_is_its_operator_and_still_equals_its_letter(write_model, text,
                                                                       operator, written):
    written_ast = parse_property(text, "<property>")
    assert written_ast.operator is operator
    prop = checked(write_model, text)
    assert isinstance(prop, m.Property)
    assert prop.operator is operator
    assert prop.operator == written and f"{prop.operator}" == written


def test_multi_is_its_own_type_of_single_objectives(write_model):
    prop = checked(write_model, 'multi(R{"reward"}max=? [ F "end" ], Pmax=? [ F "home" ])')
    assert isinstance(prop, m.MultiProperty) and not isinstance(prop, m.Property)
    assert all(isinstance(o, m.Property) for o in prop.objectives)
    first, second = prop.objectives
    assert (first.kind, first.direction) == (QueryKind.REWARD, Direction.MAX)
    assert second.kind is QueryKind.PROBABILITY
    # code that walks every property reads these alike (`prop.operator == "multi"`)
    assert prop.operator is PathOperator.MULTI and prop.operator == "multi"
    assert prop.threshold is None
    assert property_uses_home(prop) and not property_uses_home(first)


def test_a_single_property_is_never_multi():
    with pytest.raises(ValueError, match="MultiProperty"):
        m.Property("p", "P", "max", m.End(), None, "", operator=PathOperator.MULTI)


def _loaded(code: str) -> set[str]:
    """The uvcheck modules a fresh interpreter has loaded after `code`."""
    script = (f"import sys\n{code}\n"
              "print(' '.join(m for m in sys.modules if m.startswith('uvcheck')))")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         check=True).stdout
    return set(out.split())


def test_the_vocabulary_is_a_leaf():
    assert _loaded("import uvcheck.vocabulary") == {"uvcheck", "uvcheck.vocabulary"}


def test_the_engine_shares_the_vocabulary_but_imports_nothing_of_the_compiler():
    loaded = _loaded("import pkgutil, importlib, uvcheck.engine as e\n"
                     "for i in pkgutil.iter_modules(e.__path__):\n"
                     "    importlib.import_module('uvcheck.engine.' + i.name)")
    assert "uvcheck.vocabulary" in loaded and "uvcheck.engine.query" in loaded
    assert not {name for name in loaded if name.startswith("uvcheck.compiler")}


@pytest.mark.parametrize("text", ["Pmax=? [ F all levels >= 1 ]",
                                  "Pmax=? [ !(all levels >= 1) U at shelf ]"],
                         ids=["target", "safe-side"])
def test_a_tour_export_leaves_out_a_property_over_all_levels_on_either_side(write_model, text):
    from uvcheck.compiler.build import build
    from uvcheck.compiler.variants import Variant
    mission = load(write_model(MODEL))
    prop = check_property(mission, parse_property(text, "<property>"), "over_levels")
    space = build(mission, 6, Variant.parse("I-ST-TSP")).space
    model_text, props_text = space.export_prism(6, (prop,))
    assert props_text.strip() == ""
    assert '// property "over_levels" is not exported' in model_text
