"""Array steps the pipeline repeats on every panel, in their fastest numpy form (boolean
indexing of an (N, 2) array is four times slower than a take on the mask's indices)."""

from __future__ import annotations

import numpy as np


def rows(a: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """``a[mask]`` for a boolean row mask, through the mask's indices."""
    return np.take(a, np.flatnonzero(mask), axis=0)


def column_means(a: np.ndarray) -> np.ndarray:
    """``a.mean(axis=0)`` of an (N, k) float array, bit for bit: numpy sums axis 0 row by row
    in order, as a running sum does, but steps its iterator once per row; a running sum down
    each column is three times faster on a panel's 10^5 points."""
    if not a.flags.c_contiguous or a.shape[0] == 0:
        return a.mean(axis=0)  # another memory order sums in another order
    return np.array([np.cumsum(a[:, j])[-1] for j in range(a.shape[1])]) / a.shape[0]


def median_below_zero(t: np.ndarray) -> bool:
    """``np.median(t) < 0`` for a non-empty 1-D array, bit for bit, from the count of negative
    values (two passes, not a partition of the whole array): the middle value, or the two
    middle values' mean, is negative."""
    n = t.size
    if not np.isfinite(t).all():
        return bool(np.median(t) < 0)  # a NaN makes the median NaN
    below = t < 0
    k = int(np.count_nonzero(below))
    if 2 * k != n:  # more than half negative, or the middle value (or both) not
        return 2 * k > n
    # half and half: the middle two are the largest negative value and the smallest other one
    pair = np.array([t[below].max(), t[~below].min()], dtype=t.dtype)
    return bool(np.mean(pair) < 0)
