"""Where the load lies along the compartment: the stretch of its length where the scan saw grain
deep enough above the depth limit, so a pattern is laid over the grain (a part load, a heap)
and not over bare floor; and the stretch beside a cell a point may move to when its own cell
holds no grain it can take."""

from __future__ import annotations

import numpy as np

from core.grid_ops import open_runs
from core.sampling_surface import CELL, INSET, InsideGrid

ROW_FRACTION = 0.05  # of a row's cells across the width with grain seen deep enough: load
# (a panel shadows most of the grain below the rim; a few cells across are enough)
MIN_RUN = 0.25  # m: a shorter stretch of loaded rows is a speck (a sack, a spill), not the load
NEIGHBOUR_SHIFTS = (0.5, 1.0, 1.5, 2.0)  # cell lengths a point may move beside its cell


def loaded_cells(
    grid: InsideGrid, depth: float, min_depth: float, rim: float | None, max_above_rim: float
) -> np.ndarray:
    """(nl, nw) cells whose grain surface was seen and lies ``min_depth`` above ``depth``
    (and, with the panel's top known, no higher than ``max_above_rim`` above it)."""
    ok = (grid.surf_n > 0) & (grid.ground - depth >= min_depth)
    if rim is not None:
        ok &= grid.ground <= rim + max_above_rim
    return ok


def load_extent(loaded: np.ndarray) -> tuple[float, float] | None:
    """l0, l1 metres from the rear: the first to the last row across which grain was seen deep
    enough (specks shorter than MIN_RUN left out); None when there is none (empty)."""
    rows = loaded.mean(axis=1) >= ROW_FRACTION
    run = max(1, round(MIN_RUN / CELL))
    rows = open_runs(rows, run)
    idx = np.flatnonzero(rows)
    if idx.size == 0:
        return None
    return float(INSET + idx[0] * CELL), float(INSET + (idx[-1] + 1) * CELL)


def zone_fractions(
    extent: tuple[float, float], zone_l0: float, zone_l1: float
) -> tuple[float, float]:
    """The extent as fractions of the sampling zone's length (zone_l0..zone_l1 metres from the
    rear), clipped to it; the whole zone when the load does not overlap it."""
    span = max(zone_l1 - zone_l0, 1e-9)
    f0 = float(np.clip((extent[0] - zone_l0) / span, 0.0, 1.0))
    f1 = float(np.clip((extent[1] - zone_l0) / span, 0.0, 1.0))
    if f1 - f0 <= 1e-6:
        return 0.0, 1.0
    return f0, f1


def neighbour_candidates(
    candidates: np.ndarray, cells: np.ndarray, lo: float, hi: float
) -> np.ndarray:
    """(K, S, C, 2) each point's candidates shifted along the length by NEIGHBOUR_SHIFTS of its
    cell's length, nearest first, both ways, kept within ``lo``..``hi`` (zone fractions)."""
    length = (cells[:, 1] - cells[:, 0])[:, None]
    signed = np.array([s * d for s in NEIGHBOUR_SHIFTS for d in (-1.0, 1.0)])
    out = np.repeat(candidates[:, None], signed.size, axis=1)
    out[..., 0] = np.clip(out[..., 0] + (signed[None, :] * length)[..., None], lo, hi)
    return out
