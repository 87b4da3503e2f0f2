"""What stands above the grain inside the compartment, from the inside grid: its footprints as
site-frame polygons (for the result and the window), and whether one of them is person-sized."""

from __future__ import annotations

import numpy as np

from core.grid_ops import dilate_cross, max_filter, patch_spans
from core.sampling_surface import CELL, INSET, InsideGrid

PERSON_BINS = (0.4, 1.0)  # m above the grain: a person's body fills this span
PERSON_BIN = 0.1  # m
PERSON_WINDOW = 0.5  # m square: a person's footprint fits in it
PERSON_EXTENT = 0.25  # m: a body's patch across at one height (seen edge-on, 0.28 m)
PERSON_MIN_BINS = 4  # of the bins in PERSON_BINS, that many so filled


def footprints(grid: InsideGrid) -> list[np.ndarray]:
    """Obstacle cells merged into rectangles (runs across the width, stacked along the length
    while they keep their span), each a (4, 2) site-frame polygon."""
    occ = grid.obstacle
    if not occ.any():
        return []
    rects: list[tuple[int, int, int, int]] = []  # i0, i1 (exclusive), j0, j1
    open_runs: dict[tuple[int, int], int] = {}
    padded = np.zeros((occ.shape[0] + 1, occ.shape[1] + 2), dtype=np.int8)
    padded[:-1, 1:-1] = occ
    for i in range(padded.shape[0]):  # rows of the grid, not scan points
        d = np.diff(padded[i])
        runs = set(
            zip(np.flatnonzero(d == 1).tolist(), np.flatnonzero(d == -1).tolist(), strict=True)
        )
        for span in list(open_runs):
            if span not in runs:
                rects.append((open_runs.pop(span), i, *span))
        for span in runs:
            open_runs.setdefault(span, i)
    r = np.array(rects, dtype=np.float64)
    l0, l1 = INSET + r[:, 0] * CELL, INSET + r[:, 1] * CELL
    w0, w1 = INSET + r[:, 2] * CELL, INSET + r[:, 3] * CELL
    lw = np.stack([np.column_stack(p) for p in ((l0, w0), (l1, w0), (l1, w1), (l0, w1))], axis=1)
    return list(grid.frame.to_xy(lw))


def person_sized(grid: InsideGrid) -> float | None:
    """Height above the grain of a person-sized shape in the compartment, or None.

    A person's body is a solid at every height of PERSON_BINS: in four of those 10 cm bins a
    connected patch of obstacle cells at least PERSON_EXTENT across, all within one window. A
    tarp bow or a ridge bar is such a patch at one or two heights, a ladder's rungs at two or
    three, its rails, a post or a bow's legs are never that wide.
    """
    h = grid.obstacle_h
    if h.size == 0:
        return None
    nbins = round((PERSON_BINS[1] - PERSON_BINS[0]) / PERSON_BIN)
    hb = np.floor((h - PERSON_BINS[0]) / PERSON_BIN).astype(np.int64)
    use = (hb >= 0) & (hb < nbins)
    if not use.any():
        return None
    i, j = grid.cell_of(grid.obstacle_lw[use])
    nl, nw = grid.shape
    occ = np.zeros((nbins, nl, nw), dtype=bool)
    occ[hb[use], i, j] = True
    w = max(1, round(PERSON_WINDOW / CELL))
    wide_bins = np.zeros((nl, nw), dtype=np.int32)
    for b in range(nbins):  # height bins, not scan points
        wide = _wide_patches(occ[b])
        if wide.any():
            wide_bins += max_filter(wide, w)
    where = wide_bins >= PERSON_MIN_BINS
    if not where.any():
        return None
    near = dilate_cross(where, w)
    ci, cj = grid.cell_of(grid.obstacle_lw)
    mine = near[ci, cj]
    return float(h[mine].max()) if mine.any() else float(h.max())


def _wide_patches(occupied: np.ndarray) -> np.ndarray:
    """The cells of the 8-connected patches at least PERSON_EXTENT across."""
    return occupied & (patch_spans(occupied) * CELL >= PERSON_EXTENT)
