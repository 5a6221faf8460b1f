"""`python -m uvcheck ...` is the `uvcheck` command."""
from uvcheck.cli import main

main(prog_name="uvcheck")
