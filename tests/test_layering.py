"""The layering docs/architecture.md draws, held against the code's imports.

The table under "## Layers" in docs/architecture.md gives every part of the package a layer;
a module may import its own part and parts of lower layers only. So data flows one way
(text → AST → mission → matrices → results), nothing reaches back upstream, and there is no
import circle between parts. The test reads the table from the docs, so the picture and the
code cannot drift apart silently: a new part must be placed in the table, and an import
that climbs a layer fails here with the file and line.
"""
from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
# Where each source folder sits in the installed package (pyproject's package-dir).
FOLDERS = {"src/uvcheck": "uvcheck", "compiler": "uvcheck.compiler",
           "engine": "uvcheck.engine", "grammar": "uvcheck.grammar", "models": "uvcheck.models"}


def layer_table() -> dict[str, int]:
    """Part name → layer number, from the docs' table (`| 3 | compiler, grammar | … |`)."""
    text = (REPO / "docs" / "architecture.md").read_text(encoding="utf-8")
    section = text.split("## Layers", 1)[1].split("\n## ", 1)[0]
    layers: dict[str, int] = {}
    for line in section.splitlines():
        row = re.match(r"\|\s*(\d+)\s*\|([^|]*)\|", line)
        if row:
            for part in re.findall(r"`([\w.]+)`", row.group(2)):
                assert part not in layers, f"{part} stands in two rows of the layer table"
                layers[part] = int(row.group(1))
    assert layers, "docs/architecture.md has no layer table under '## Layers'"
    return layers


def modules() -> list[tuple[Path, str]]:
    """Every source file of the package with its dotted module name."""
    found = []
    for folder, package in FOLDERS.items():
        for path in sorted((REPO / folder).rglob("*.py")):
            rel = path.relative_to(REPO / folder).with_suffix("")
            parts = [p for p in rel.parts if p != "__init__"]
            found.append((path, ".".join([package, *parts])))
    return found


def part_of(module: str, layers: dict[str, int]) -> str:
    """The part of the package a module belongs to, the longest name the table knows:
    `uvcheck.compiler.spaces.base` → `compiler`, `uvcheck.maps.cli` → `maps.cli` where the
    table has a row for it (else `maps`), the package's own `__init__` → `uvcheck`."""
    pieces = module.split(".")[1:]
    for end in range(len(pieces), 0, -1):
        if ".".join(pieces[:end]) in layers:
            return ".".join(pieces[:end])
    return pieces[0] if pieces else "uvcheck"


def imported(path: Path, module: str) -> list[tuple[int, str]]:
    """(line, module) of every uvcheck import in a file, relative ones resolved; a name
    imported from a package (`from uvcheck import api`) counts as that module."""
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            # `from uvcheck import api` imports a module, `from uvcheck import __version__` a name
            found += [(node.lineno, f"{source}.{alias.name}"
                       if f"{source}.{alias.name}" in MODULE_NAMES else source)
                      for alias in node.names]
    return [(line, name) for line, name in found if name.split(".")[0] == "uvcheck"]


MODULE_NAMES = {name for _, name in modules()}


def test_every_part_has_a_layer():
    layers = layer_table()
    missing = sorted({part_of(name, layers) for _, name in modules()} - set(layers))
    assert not missing, f"parts of the package without a row in docs/architecture.md: {missing}"


def test_no_import_climbs_a_layer():
    layers = layer_table()
    climbing = []
    for path, module in modules():
        own = part_of(module, layers)
        for line, target in imported(path, module):
            other = part_of(target, layers)
            if other != own and layers.get(other, 99) >= layers[own]:
                climbing.append(f"{path.relative_to(REPO)}:{line}: {own} (layer "
                                f"{layers[own]}) imports {target} (layer {layers.get(other)})")
    assert not climbing, "imports against the layering:\n" + "\n".join(climbing)


def test_the_engine_knows_nothing_of_the_language():
    """The engine is generic MDP code, tested on hand-built matrices: it imports only the
    leaves below it, and never Lark."""
    layers = layer_table()
    for path, module in modules():
        if part_of(module, layers) != "engine":
            continue
        for line, target in imported(path, module):
            other = part_of(target, layers)
            assert other == "engine" or layers[other] < layers["engine"], \
                f"{path.relative_to(REPO)}:{line} imports {target}"
        assert not re.search(r"^\s*(import|from) lark", path.read_text(encoding="utf-8"),
                             re.MULTILINE), path


@pytest.mark.parametrize("line, expected", [
    ("from uvcheck.compiler import model as m", "uvcheck.compiler.model"),
    ("from uvcheck import __version__", "uvcheck"),
    ("from uvcheck import api", "uvcheck.api"),
    ("from . import model as m", "uvcheck.compiler.model"),
    ("from ..tour import Tour", "uvcheck.compiler.tour"),
    ("import uvcheck.engine.query", "uvcheck.engine.query"),
])
def test_imports_are_read_as_python_resolves_them(tmp_path, line, expected):
    """The reader of imports itself: relative imports resolve against the file's package."""
    (tmp_path / "spaces").mkdir()
    source = tmp_path / "spaces" / "base.py"
    source.write_text(line + "\n", encoding="utf-8")
    assert imported(source, "uvcheck.compiler.spaces.base" if ".." in line
                    else "uvcheck.compiler.x")[0][1] == expected


@pytest.mark.parametrize("package", ["uvcheck.compiler", "uvcheck.compiler.spaces",
                                     "uvcheck.engine", "uvcheck.bounded", "uvcheck.maps",
                                     "uvcheck.uv", "uvcheck.cleaning"])
def test_every_public_name_a_package_promises_is_there(package):
    """A package's lazily loaded public face names modules of its own: a name left behind
    when its module moved up a layer (the runtime out of the compiler) fails here, not at
    a user's import."""
    import importlib
    module = importlib.import_module(package)
    missing = []
    for name in module.__all__:
        try:
            getattr(module, name)
        except (AttributeError, ImportError) as err:
            missing.append(f"{name}: {err}")
    assert not missing, f"{package} promises names it does not have: {missing}"
