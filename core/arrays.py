"""Array steps the pipeline repeats on every panel, in their fastest numpy form (boolean
indexing of an (N, 2) array is four times slower than a take on the mask's indices)."""

from __future__ import annotations

import numpy as np


def rows(a: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """``a[mask]`` for a boolean row mask, through the mask's indices."""
    return np.take(a, np.flatnonzero(mask), axis=0)
