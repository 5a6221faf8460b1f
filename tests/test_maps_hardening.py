"""Map inputs that must stop with one clear line: zero durations, YAML nested too deeply,
characters YAML does not allow, an integer too long to convert,
a legacy entry whose meta is not a mapping."""
from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from uvcheck.cli import main

STRANDS = Path(__file__).resolve().parent.parent / "models" / "maps" / "strands_library.yaml"


@pytest.mark.parametrize("option, value", [("--time-step", "0s"), ("--horizon", "0 min"),
                                           ("--time-step", "0.0 s"), ("--horizon", "0h")])
@pytest.mark.parametrize("command", [["maps", "import", str(STRANDS)],
                                     ["maps", "generate", "--tasks", "3"]])
def test_a_zero_time_step_or_horizon_is_refused(tmp_path, command, option, value):
    out = tmp_path / "m.uvm"
    result = CliRunner().invoke(main, [*command, option, value, "--out", str(out)])
    assert result.exit_code == 2 and not out.exists()
    assert result.stderr.splitlines()[-1] == (
        f"Error: Invalid value for '{option}': '{value}': a duration must be longer than 0 s")


@pytest.mark.parametrize("text, where", [
    ("[" * 50_000 + "\n", "1:201"),
    ("".join("  " * i + "b:\n" for i in range(400)), "201:401"),
])
def test_yaml_nested_too_deeply_is_one_located_line(tmp_path, text, where):
    path = tmp_path / "deep.yaml"
    path.write_text(text)
    result = CliRunner().invoke(main, ["maps", "import", str(path), "--out",
                                       str(tmp_path / "m.uvm")])
    assert result.exit_code == 2
    assert result.stderr == f"{path}:{where}: YAML nested deeper than 200 levels\n"


@pytest.mark.parametrize("text, where", [
    ("\x00node:\n\tA\n", "1:1"),
    ("- meta: {node: A}\n  node: {name: \x07}\n", "2:16"),
])
def test_a_character_yaml_does_not_allow_is_one_located_line(tmp_path, text, where):
    """Found by the fuzz: PyYAML's message for it spanned two lines."""
    path = tmp_path / "site.yaml"
    path.write_text(text)
    result = CliRunner().invoke(main, ["maps", "import", str(path), "--out",
                                       str(tmp_path / "m.uvm")])
    assert result.exit_code == 2
    assert result.stderr.startswith(f"{path}:{where}: YAML: unacceptable character #x00")
    assert result.stderr.endswith(": special characters are not allowed\n")


def test_an_integer_too_long_to_convert_is_one_located_line(tmp_path):
    """Found by the fuzz: a 5000-digit coordinate ended with exit code 70 (a ValueError)."""
    path = tmp_path / "site.yaml"
    path.write_text("- meta: {node: A}\n  node:\n    pose:\n      position: {x: " + "9" * 5000
                    + ", y: 0}\n")
    result = CliRunner().invoke(main, ["maps", "import", str(path), "--out",
                                       str(tmp_path / "m.uvm")])
    assert result.exit_code == 2
    assert result.stderr == f"{path}:4:21: YAML syntax: an integer of more than 4300 digits\n"


@pytest.mark.parametrize("text, message", [
    ("- meta:\n", "1:3: node entry: missing field 'node'"),
    ("- meta: [a]\n", "1:3: node entry: missing field 'node'"),
    ("- meta: 3\n  node: {}\n", "2:9: node: missing field 'name'"),
])
def test_a_legacy_entry_whose_meta_is_not_a_mapping_is_one_line(tmp_path, text, message):
    """Found by the fuzz: `- meta:` alone (None) ended with exit code 70 (an AttributeError)."""
    path = tmp_path / "site.yaml"
    path.write_text(text)
    result = CliRunner().invoke(main, ["maps", "import", str(path), "--out",
                                       str(tmp_path / "m.uvm")])
    assert result.exit_code == 2 and result.stderr == f"{path}:{message}\n"
