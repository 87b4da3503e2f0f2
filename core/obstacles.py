"""What stands above the grain inside the compartment, from the inside grid: its footprints as
site-frame polygons (for the result and the window), and whether one of them is person-sized."""

from __future__ import annotations

import numpy as np

from core.grid_ops import dilate_cross, layer_patch_spans, max_filter
from core.sampling_surface import CELL, INSET, InsideGrid

PERSON_BIN = 0.1  # m of height
PERSON_SPAN = 6  # bins: a body is a solid over 0.6 m of height or more, whatever it stands on
PERSON_FILLED = 5  # of PERSON_SPAN consecutive bins, that many hold a wide patch (a sparse scan
# misses one; a ladder's rungs every 0.3 m fill at most four, a bow or a bar one or two)
PERSON_WINDOW = 0.5  # m square: a person's footprint fits in it
PERSON_EXTENT = 0.25  # m: a body's patch across at one height (seen edge-on, 0.28 m)
WALL_BAND = 0.20  # m in from the outline: the panels' inner faces (up to 7 cm thick) and the
# outline's error; a person (0.3-0.7 m across) standing inside reaches out of it


def footprints(grid: InsideGrid) -> list[np.ndarray]:
    """Obstacle cells merged into rectangles (runs across the width, stacked along the length
    while they keep their span), each a (4, 2) site-frame polygon."""
    occ = grid.obstacle
    if not occ.any():
        return []
    padded = np.zeros((occ.shape[0], occ.shape[1] + 2), dtype=np.int8)
    padded[:, 1:-1] = occ
    d = np.diff(padded, axis=1)
    row, j0 = np.nonzero(d == 1)
    _, j1 = np.nonzero(d == -1)  # row-major order: the n-th end closes the n-th start
    order = np.lexsort((row, j1, j0))
    row, j0, j1 = row[order], j0[order], j1[order]
    first = np.ones(len(row), dtype=bool)
    first[1:] = (j0[1:] != j0[:-1]) | (j1[1:] != j1[:-1]) | (row[1:] != row[:-1] + 1)
    group = np.cumsum(first) - 1
    i0 = row[first]
    i1 = np.zeros(len(i0), dtype=np.int64)
    np.maximum.at(i1, group, row + 1)
    l0, l1 = INSET + i0 * CELL, INSET + i1 * CELL
    w0, w1 = INSET + j0[first] * CELL, INSET + j1[first] * CELL
    lw = np.stack([np.column_stack(p) for p in ((l0, w0), (l1, w0), (l1, w1), (l0, w1))], axis=1)
    return list(grid.frame.to_xy(lw))


def person_sized(grid: InsideGrid) -> float | None:
    """Height above the grain of a person-sized shape in the compartment, or None.

    A person is a steep-sided solid: at every height over PERSON_SPAN 10 cm bins (5 of 6 when
    the scan is sparse) a connected patch of obstacle points at least PERSON_EXTENT across, all
    within one PERSON_WINDOW. The bins are heights in the site frame, not above the grain, so a
    bow, a bar or a ladder's rung over uneven grain stays at its one height; a heap's face is
    grain (never an obstacle); the panels' inner faces in WALL_BAND are left out.
    """
    h, z, lw = grid.obstacle_h, grid.obstacle_z, grid.obstacle_lw
    frame = grid.frame
    inside = (
        (lw[:, 0] >= WALL_BAND) & (lw[:, 0] <= frame.length - WALL_BAND)
        & (lw[:, 1] >= WALL_BAND) & (lw[:, 1] <= frame.width - WALL_BAND)
    )  # fmt: skip
    if np.count_nonzero(inside) == 0:
        return None
    zb = np.floor(z[inside] / PERSON_BIN).astype(np.int64)
    zb -= zb.min()
    nbins = int(zb.max()) + 1
    if nbins < PERSON_FILLED:
        return None
    i, j = grid.cell_of(lw[inside])
    nl, nw = grid.shape
    occ = np.zeros((nbins, nl, nw), dtype=bool)
    occ[zb, i, j] = True
    w = max(1, round(PERSON_WINDOW / CELL))
    cb, ci, cj = np.nonzero(occ)
    is_wide = layer_patch_spans(cb, ci, cj) * CELL >= PERSON_EXTENT
    wide_bins = np.unique(cb[is_wide])
    if wide_bins.size < PERSON_FILLED:
        return None  # fewer bins hold a wide patch than a body fills: none is filled
    wide = np.zeros((nbins, nl, nw), dtype=bool)
    wide[cb[is_wide], ci[is_wide], cj[is_wide]] = True
    near = np.zeros((nbins + 2 * PERSON_SPAN, nl, nw), dtype=np.int32)
    for b in wide_bins.tolist():  # height bins, not scan points
        near[PERSON_SPAN + b] = max_filter(wide[b], w)
    run = np.cumsum(near, axis=0)
    filled = run[PERSON_SPAN:] - run[:-PERSON_SPAN]  # bins holding one in each 6 in a row
    where = (filled >= PERSON_FILLED).any(axis=0)
    if not where.any():
        return None
    body = dilate_cross(where, w)
    ci, cj = grid.cell_of(lw)
    mine = body[ci, cj]
    return float(h[mine].max()) if mine.any() else float(h.max())
