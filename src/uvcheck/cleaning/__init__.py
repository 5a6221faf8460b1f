"""The cleaning domain: dirtiness archetypes, cleaning durations, ``.uvm`` writers.

>>> from uvcheck.cleaning import assign_archetypes
>>> assign_archetypes(["a", "b"], seed=0) == assign_archetypes(["a", "b"], seed=0)
True
"""
from .archetypes import ARCHETYPES, DIRTINESS, assign_archetypes
from .durations import LEVELS, transition_distribution
from .writer import cleaning_model, library_text

__all__ = ["ARCHETYPES", "DIRTINESS", "LEVELS", "assign_archetypes", "cleaning_model",
           "library_text", "transition_distribution"]
