"""Figures as PNG bytes: every picture a command writes is rendered here, then written by
`uvcheck.files` (atomically, so a half-written picture never replaces the old one)."""
from __future__ import annotations

import io


def png_bytes(figure, **savefig) -> bytes:
    """`figure` rendered as PNG (`savefig` holds matplotlib's options), then closed.

    >>> import matplotlib.pyplot as plt
    >>> png_bytes(plt.figure(figsize=(1, 1)), dpi=20)[:4]
    b'\\x89PNG'
    """
    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", **savefig)
    plt.close(figure)
    return buffer.getvalue()
