"""How densely the scanner sampled the scene: returns per square degree of its view over the
parking rectangle. A scan sparser than the method was validated at is refused up front: its
panels' ends and gaps cannot be told from its sampling."""

from __future__ import annotations

import numpy as np

CELL_DEG = 1.0  # deg, side of a direction cell


def returns_per_square_degree(
    xyz: np.ndarray, scanner: np.ndarray, max_points: int = 50_000
) -> float:
    """The median over the returns of their direction cell's returns per square degree.

    Each return's direction from the scanner (azimuth, elevation) falls in a cell of
    ``CELL_DEG``; a cell's solid angle shrinks by cos(elevation). Weighted by the returns, the
    median is the sampling on the surfaces the scan is made of: dark or absent surfaces leave
    cells empty or thin, and airborne dust spreads single returns over many cells, without
    moving it (a median over the cells fell to a thirtieth in dust)."""
    step = max(1, xyz.shape[0] // max_points)
    d = xyz[::step] - scanner
    if d.shape[0] < 100:
        return 0.0
    az = np.degrees(np.arctan2(d[:, 1], d[:, 0]))
    el = np.degrees(np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1])))
    ia = ((az - az.min()) / CELL_DEG).astype(np.int64)
    ie = ((el - el.min()) / CELL_DEG).astype(np.int64)
    ne = int(ie.max()) + 1
    counts = np.bincount(ia * ne + ie)
    cells = np.flatnonzero(counts)
    el_c = el.min() + (cells % ne + 0.5) * CELL_DEG
    per_deg2 = counts[cells] * step / (CELL_DEG**2 * np.maximum(np.cos(np.radians(el_c)), 0.05))
    order = np.argsort(per_deg2)
    weight = np.cumsum(counts[cells][order])
    return float(per_deg2[order][int(np.searchsorted(weight, weight[-1] / 2.0))])
