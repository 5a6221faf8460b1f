"""Regenerate the shipped UV, map and cleaning models and their pictures (run from the repo root).

    python models/maps/make_maps.py
"""
from __future__ import annotations

import shlex

import click

from uvcheck.cleaning.cli import cleaning
from uvcheck.maps.cli import maps
from uvcheck.uv.cli import uv

# The UV maps include ../uv_distributions.uvm, so the UV domain comes first.
COMMANDS = """
uv generate --robot models/robot.toml --amcl models/amcl_samples.csv --map models/uv_tiny.uvm --out models/uv_library.uvm --library-out models/uv_distributions.uvm --seed 1 --samples 2000
cleaning library --out models/cleaning_library.uvm
cleaning figure --out docs/img/cleaning_domain.png
cleaning model --floor small --planner I-AD-FN --seed 1 --out models/cleaning_small.uvm --plot docs/img/cleaning_small.png
cleaning model --floor office --rooms 20 --seed 1 --out models/cleaning_office.uvm --plot docs/img/cleaning_office.png
maps import models/maps/strands_library.yaml --tasks WayPoint.* --speed 0.55 --out models/maps/strands_library.uvm
maps import models/maps/strands_library.yaml --tasks WayPoint.* --fully-connected --out models/maps/strands_library_fc.uvm
maps generate --kind library --tasks 20 --seed 1 --out models/maps/library_20.uvm
maps generate --kind library --tasks 50 --seed 1 --out models/maps/library_50.uvm
maps generate --kind library --tasks 100 --seed 1 --planner S-ST-TSP --out models/maps/library_100.uvm
maps generate --kind office --domain cleaning --tasks 50 --seed 1 --out models/maps/office_50.uvm
maps generate --kind office --domain cleaning --tasks 100 --seed 1 --out models/maps/office_100.uvm
maps plot models/maps/strands_library.uvm --out docs/img/map_strands_library.png --tour quick
maps plot models/maps/strands_library_fc.uvm --out docs/img/map_strands_library_fc.png
maps plot models/maps/library_50.uvm --out docs/img/map_library_50.png --tour quick
maps plot models/maps/library_100.uvm --out docs/img/map_library_100.png
maps plot models/maps/office_50.uvm --out docs/img/map_office_50.png
"""  # noqa: E501 - one command a line, as typed


def main() -> None:
    group = click.Group("uvcheck", commands={"maps": maps, "cleaning": cleaning, "uv": uv})
    for line in filter(None, map(str.strip, COMMANDS.splitlines())):
        group.main(shlex.split(line), standalone_mode=False)


if __name__ == "__main__":
    main()
