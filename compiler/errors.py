"""The compiler's errors: `ModelError` of the one error tree (`uvcheck.errors`)."""
from __future__ import annotations

from uvcheck.errors import ModelError, NotApplicable

__all__ = ["ModelError", "NotApplicable"]
