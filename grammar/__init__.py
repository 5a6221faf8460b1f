"""The `.uvm` grammar, `uvm.lark`: package data of `uvcheck.grammar`, read by the parser
through importlib.resources (a package of its own, so that an editable install finds it too)."""
