"""What the scan shows inside the compartment, on a grid in the compartment's own frame: the
grain surface (a slope filter keeps the lower envelope and drops what stands on it, yet
follows heaps), the scan points above it (obstacles), and the floor read from the
scanned side panel's lower edge seen from outside."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.grid_ops import (
    block_counts,
    box_sum,
    distance_at,
    distance_to,
    joined_to,
    min_filter_weighted,
    nearest_valid,
    nearest_valid_at,
    patch_cells,
)

CELL = 0.05  # m, grid cell along the length and the width
INSET = 0.10  # m in from the outline: the panels and their rims are not the inside
MAX_POINTS_USED = 600_000  # points of the ROI used, a stride of them when there are more
SLOPE_RADIUS = 1.0  # m: how far the slope filter looks for grain beside a cell
SLOPE = 0.6  # the steepest grain surface kept as surface (31 deg, past grain's angle of repose)
STEP0 = 0.06  # m: a bump smaller than this is surface (scan noise)
SURFACE_BAND = 0.15  # m above the lower envelope that is still grain (noise, a rough surface)
SURFACE_TRIM = 0.07  # m either side of the grain's mean level: its points (about 3 sigma of noise)
OBSTACLE_HEIGHT = 0.12  # m above the grain surface: a point higher stands on it
SPACING_WINDOW = 21  # cells (1.05 m) square over which the returns' density is read
EMPTY_ODDS = 8.0  # returns a gap of that size would hold at the density around it (e^-8: chance)

OBSTACLE_MIN_POINTS = 4  # others in the 15 cm block around a point of a solid (not dust)
# the sampling OBSTACLE_MIN_POINTS was validated at: the sparsest full-density bench scan
OBSTACLE_REF_RETURNS_PER_DEG2 = 175.0
OBSTACLE_MIN_SPARSE = 2  # never fewer: two dust returns meet in a block by chance, three rarely
GROW_VOXEL = (0.25, 0.25, 0.05)  # m along l, w, z: in a scan sparser than a full one, a return
# above the grain in a voxel touching a solid's is part of it (a thin bar's or bow's returns at
# 30 % lie 0.1-0.35 m apart at one height, few of them linked); flat voxels, so airborne dust
# (25 returns per m^3 fill 8 % of them) joins only beside a solid; a full scan links a bar itself
ISLAND_AREA = 1.5  # m^2: a patch of seen ground ringed by unseen ground and smaller than this may
# be the top of something lying on the load (a rolled tarp across a 2.5 m compartment, 0.4 m
# thick, with its returns' chance margin: 0.6 x 2.5 m), not grain
ISLAND_REACH = 3.0  # m past such a patch along the rays: a 0.4 m thing's shadow at 8 deg
ISLAND_LANDING = 0.25  # of its cells whose rays are seen coming down beyond its shadow
EDGE_BAND = (-0.05, 0.02)  # m off the side panel's outer face (negative: outward) for its edge
EDGE_BIN = 0.5  # m along the panel
EDGE_POINTS = 8000  # a stride of the face's points is enough for its edge
EDGE_QUANTILE = 0.02  # of each bin's heights: its lower edge (the minimum is noise)


@dataclass(frozen=True)
class CompartmentFrame:
    """Site-frame xy <-> (l, w) metres: l from the rear along the scanned side, w from the
    scanned side across; the outline is 0 <= l <= length, 0 <= w <= width (a parallelogram)."""

    c1: np.ndarray
    el: np.ndarray  # (2,) c3 - c1
    ew: np.ndarray  # (2,) c2 - c1
    length: float
    width: float

    @classmethod
    def from_corners(cls, c1: np.ndarray, c2: np.ndarray, c3: np.ndarray) -> CompartmentFrame:
        c1, c2, c3 = (np.asarray(c, dtype=np.float64)[:2] for c in (c1, c2, c3))
        return cls(
            c1, c3 - c1, c2 - c1, float(np.linalg.norm(c3 - c1)), float(np.linalg.norm(c2 - c1))
        )

    def to_lw(self, xy: np.ndarray) -> np.ndarray:
        """(N, 2) site xy -> (N, 2) l, w metres, in the input's float type; each column
        contiguous (Fortran order), as the masks over millions of points read them."""
        inv = np.linalg.inv(np.column_stack([self.el, self.ew]))
        m = (inv * np.array([[self.length], [self.width]])).T.astype(xy.dtype)
        dx = xy[:, 0] - xy.dtype.type(self.c1[0])
        dy = xy[:, 1] - xy.dtype.type(self.c1[1])
        out = np.empty((2, xy.shape[0]), dtype=xy.dtype)
        part = np.multiply(dy, m[1, 0])
        np.multiply(dx, m[0, 0], out=out[0])
        out[0] += part
        np.multiply(dy, m[1, 1], out=part)
        np.multiply(dx, m[0, 1], out=out[1])
        out[1] += part
        return out.T

    def to_xy(self, lw: np.ndarray) -> np.ndarray:
        lw = np.asarray(lw, dtype=np.float64)
        return self.c1 + lw[..., :1] / self.length * self.el + lw[..., 1:2] / self.width * self.ew


@dataclass(frozen=True)
class InsideGrid:
    """The inside on a CELL grid: cell (i, j) covers l in INSET + [i, i+1) * CELL, w likewise.

    ``ground`` (nl, nw) the grain surface's lower envelope (every cell, filled); ``surf_sum`` and
    ``surf_n`` the grain points' heights summed and counted per cell; ``obstacle`` the cells
    something stands in (clearance_at: how far from them); ``returns`` the points above the
    floor per cell.
    """

    frame: CompartmentFrame
    ground: np.ndarray
    surf_sum: np.ndarray
    surf_n: np.ndarray
    surf_lw: np.ndarray  # (nl, nw, 2) the grain points' l and w summed per cell
    obstacle: np.ndarray
    obstacle_lw: np.ndarray  # (P, 2) the obstacle points, l, w metres
    obstacle_h: np.ndarray  # (P,) their height above the grain surface
    obstacle_z: np.ndarray  # (P,) their height in the site frame
    returns: np.ndarray  # (nl, nw) points per cell

    @property
    def shape(self) -> tuple[int, int]:
        return self.ground.shape  # type: ignore[return-value]

    def cell_of(self, lw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        nl, nw = self.shape
        i = np.clip(((lw[..., 0] - INSET) / CELL).astype(np.int64), 0, nl - 1)
        j = np.clip(((lw[..., 1] - INSET) / CELL).astype(np.int64), 0, nw - 1)
        return i, j

    def centres(self) -> np.ndarray:
        nl, nw = self.shape
        li = INSET + (np.arange(nl) + 0.5) * CELL
        wj = INSET + (np.arange(nw) + 0.5) * CELL
        g = np.meshgrid(li, wj, indexing="ij")
        return np.stack(g, axis=-1)


def used_points(xyz: np.ndarray) -> np.ndarray:
    """A stride of the ROI points, at most MAX_POINTS_USED (a view, no copy)."""
    stride = max(1, -(-xyz.shape[0] // MAX_POINTS_USED))
    return xyz[::stride]


def obstacle_min_points(returns_per_deg2: float | None) -> int:
    """Others a solid's point needs in its 15 cm block, at the scan's sampling: a solid's
    returns there scale with it, so a thin bow or rail in a sparse scan is not taken for dust
    (a lower count takes more for obstacles, the safe side); dust stays sparse at any sampling."""
    if returns_per_deg2 is None or not np.isfinite(returns_per_deg2):
        return OBSTACLE_MIN_POINTS
    scaled = int(np.ceil(OBSTACLE_MIN_POINTS * returns_per_deg2 / OBSTACLE_REF_RETURNS_PER_DEG2))
    return max(OBSTACLE_MIN_SPARSE, min(OBSTACLE_MIN_POINTS, scaled))


def inside_grid(
    xyz: np.ndarray,
    lw: np.ndarray,
    frame: CompartmentFrame,
    z_min: float,
    min_points: int = OBSTACLE_MIN_POINTS,
) -> InsideGrid | None:
    """Grid the points inside the outline shrunk by INSET and higher than ``z_min`` (below the
    floor is the chassis, seen under the panels); ``lw`` the points in ``frame``. None when no
    cell fits."""
    nl = int((frame.length - 2 * INSET) // CELL)
    nw = int((frame.width - 2 * INSET) // CELL)
    if nl < 1 or nw < 1:
        return None
    a, w = lw[:, 0], lw[:, 1]
    keep = (a >= INSET) & (a < INSET + nl * CELL) & (w >= INSET) & (w < INSET + nw * CELL)
    keep &= xyz[:, 2] > z_min
    k = np.flatnonzero(keep)
    i = ((a[k] - INSET) / CELL).astype(np.int64).clip(0, nl - 1)  # truncation: all >= 0
    j = ((w[k] - INSET) / CELL).astype(np.int64).clip(0, nw - 1)
    idx = i * nw + j
    z = xyz[:, 2][k].astype(np.float64)
    n = nl * nw
    zmin = np.full(n, np.inf)
    np.minimum.at(zmin, idx, z)
    seen = np.isfinite(zmin).reshape(nl, nw)
    if not seen.any():
        empty = np.zeros((nl, nw))
        return InsideGrid(frame, empty, empty, empty, np.zeros((nl, nw, 2)), empty.astype(bool),
                          np.zeros((0, 2)), np.zeros(0), np.zeros(0),
                          np.zeros((nl, nw)))  # fmt: skip
    low = np.where(seen, zmin.reshape(nl, nw), 0.0)
    # the surface's own level (the envelope is the noise's low side), then only the points near
    # that level: a post's foot or a sack's edge just above the band does not lift it. Each
    # step but the last is read only in the cells with points, unless the next step finds no
    # grain at all and keeps it everywhere (then it is made again in every cell)
    level = _slope_ground(low, seen, need=seen) + 0.5 * SURFACE_BAND
    redo = lambda: _slope_ground(low, seen) + 0.5 * SURFACE_BAND  # noqa: E731
    for band, last in ((0.5 * SURFACE_BAND, False), (SURFACE_TRIM, True)):
        near = np.abs(z - level.reshape(-1)[idx]) <= band
        surf_sum = np.bincount(idx[near], weights=z[near], minlength=n).reshape(nl, nw)
        surf_n = np.bincount(idx[near], minlength=n).reshape(nl, nw).astype(np.float64)
        valid = surf_n > 0
        if not valid.any():
            level = redo()
        level = np.where(valid, surf_sum / np.maximum(surf_n, 1), level)
        redo = lambda kept=level, valid=valid: _fill_nearest(kept, valid)  # noqa: E731
        level = _fill_nearest(level, valid, need=None if last else seen)
    grain, grain_idx = k[near], idx[near]
    surf_lw = np.stack(
        [np.bincount(grain_idx, weights=c[grain].astype(np.float64), minlength=n) for c in (a, w)],
        axis=-1,
    ).reshape(nl, nw, 2)
    above = z - level.reshape(-1)[idx]
    high = np.flatnonzero(above > OBSTACLE_HEIGHT)
    high_lw = lw[k[high]]
    linked = _linked(np.column_stack([high_lw, z[high]]), min_points)
    solid = high[linked]
    obstacle = np.bincount(idx[solid], minlength=n).reshape(nl, nw) > 0
    return InsideGrid(
        frame=frame,
        ground=level,
        surf_sum=surf_sum,
        surf_n=surf_n,
        surf_lw=surf_lw,
        obstacle=obstacle,
        obstacle_lw=high_lw[linked].astype(np.float64),
        obstacle_h=above[solid],
        obstacle_z=z[solid],
        returns=np.bincount(idx, minlength=n).reshape(nl, nw).astype(np.float64),
    )


def _linked(p: np.ndarray, min_points: int = OBSTACLE_MIN_POINTS) -> np.ndarray:
    """Which of the points (P, 3) have ``min_points`` others in the 3 x 3 x 3 block of
    CELL voxels around their own: a solid's returns lie close together along its surface,
    airborne dust's apart in the air (seen from above they pile up; in three dimensions they
    do not). In a scan sparser than a full one (``min_points`` under OBSTACLE_MIN_POINTS) a
    point in a GROW_VOXEL touching a linked point's (through a chain of such voxels) is linked
    too: a thin bar's returns lie apart along it, few of them linked."""
    if len(p) <= min_points:
        return np.zeros(len(p), dtype=bool)
    counts = block_counts(np.floor(p / CELL).astype(np.int64))  # itself included
    linked = counts > min_points
    if min_points >= OBSTACLE_MIN_POINTS or not linked.any():
        return linked
    return joined_to(np.floor(p / np.array(GROW_VOXEL)).astype(np.int64), linked)


def _fill_nearest(
    values: np.ndarray, valid: np.ndarray, need: np.ndarray | None = None
) -> np.ndarray:
    """Each invalid cell takes its nearest valid cell's value; with ``need``, only the cells
    needed (the others keep theirs: no one reads them)."""
    if valid.all() or not valid.any():
        return values.copy()
    if need is None:
        ii, jj = nearest_valid(valid)
        return values[ii, jj]
    out = values.copy()
    fi, fj = np.nonzero(need & ~valid)
    if fi.size:
        ii, jj = nearest_valid_at(valid, fi, fj)
        out[fi, fj] = values[ii, jj]
    return out


def _slope_ground(low: np.ndarray, seen: np.ndarray, need: np.ndarray | None = None) -> np.ndarray:
    """Slope-based filter (Vosselman 2000): a cell whose lowest point is higher than a seen cell
    within SLOPE_RADIUS allows (its height + SLOPE x distance + STEP0) stands on the surface, not
    in it; tested on cells twice as coarse, so a shadowed strip does not hide the grain beside."""
    nl, nw = low.shape
    pad = np.full((nl + nl % 2, nw + nw % 2), np.inf)
    pad[:nl, :nw] = np.where(seen, low, np.inf)
    coarse = np.minimum(  # each 2 x 2 block's least (a min over short axes is slow)
        np.minimum(pad[0::2, 0::2], pad[0::2, 1::2]), np.minimum(pad[1::2, 0::2], pad[1::2, 1::2])
    )
    k = round(SLOPE_RADIUS / (2 * CELL))
    off = np.arange(-k, k + 1) * (2 * CELL)
    dist = np.hypot(*np.meshgrid(off, off, indexing="ij"))
    footprint = dist <= SLOPE_RADIUS
    envelope = min_filter_weighted(coarse, footprint, -SLOPE * dist)
    allowed = np.repeat(np.repeat(envelope, 2, axis=0), 2, axis=1)[:nl, :nw] + STEP0 + CELL * SLOPE
    kept = seen & (low <= allowed)
    if not kept.any():
        return _fill_nearest(low, seen, need)
    return _fill_nearest(low, kept, need)


def surface_at(
    grid: InsideGrid, lw: np.ndarray, radius: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Grain surface height under each place (..., 2) l, w metres: the mean of the grain points
    in the cells whose centres lie within ``radius`` of it (the probe's footprint; the place's
    own cell when the radius is smaller than a cell), their number, and how far their centroid
    lies from the place (m: grain seen on one side only, a slope's or a panel's edge read as
    the surface under it). Vectorised over places."""
    k = int(np.ceil(radius / CELL)) + 1
    off = np.arange(-k, k + 1)
    di, dj = (a.reshape(-1) for a in np.meshgrid(off, off, indexing="ij"))
    i, j = grid.cell_of(lw)
    nl, nw = grid.shape
    ii = i[..., None] + di
    jj = j[..., None] + dj
    centre_l = INSET + (ii + 0.5) * CELL
    centre_w = INSET + (jj + 0.5) * CELL
    dist = np.hypot(centre_l - lw[..., :1], centre_w - lw[..., 1:2])
    own = (di == 0) & (dj == 0)
    ok = ((dist <= radius) | own) & (ii >= 0) & (ii < nl) & (jj >= 0) & (jj < nw)
    ii, jj = np.clip(ii, 0, nl - 1), np.clip(jj, 0, nw - 1)
    s = np.where(ok, grid.surf_sum[ii, jj], 0.0).sum(axis=-1)
    n = np.where(ok, grid.surf_n[ii, jj], 0.0).sum(axis=-1)
    sl = np.where(ok, grid.surf_lw[ii, jj, 0], 0.0).sum(axis=-1)
    sw = np.where(ok, grid.surf_lw[ii, jj, 1], 0.0).sum(axis=-1)
    m = np.maximum(n, 1)
    off_centre = np.where(n > 0, np.hypot(sl / m - lw[..., 0], sw / m - lw[..., 1]), np.inf)
    return np.where(n > 0, s / m, np.nan), n, off_centre


def clearance_at(grid: InsideGrid, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Metres from the centres of the cells (i, j) to the nearest obstacle cell's centre (inf:
    none); read where the places are, not made for every cell."""
    if not grid.obstacle.any():
        return np.full(np.shape(i), np.inf)
    return distance_at(grid.obstacle, i, j) * CELL


def unseen_ground(grid: InsideGrid, panels_seen: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Cells inside a gap in the returns too wide for the point spacing around it to leave by
    chance (a shadow: something in front stopped the rays, or the ground dropped away out of
    sight), and per cell that gap size (m): the widest empty disc the density there leaves
    empty by chance, radius sqrt(EMPTY_ODDS / (pi * returns per m^2)). A sparse scan's gaps
    between returns are narrower than its spacing, a shadow wider; past the grid are the
    panels, seen (``panels_seen`` False: not seen, so a gap reaches up to them)."""
    nl, nw = grid.shape
    seen = np.full((nl + 2, nw + 2), panels_seen)
    seen[1:-1, 1:-1] = grid.returns > 0
    if seen[1:-1, 1:-1].all():
        return np.zeros((nl, nw), dtype=bool), np.zeros((nl, nw))
    empty_radius = distance_to(seen)[1:-1, 1:-1] * CELL - CELL / np.sqrt(2.0)
    per_cell = box_sum(grid.returns, SPACING_WINDOW) / box_sum(np.ones((nl, nw)), SPACING_WINDOW)
    with np.errstate(divide="ignore"):
        gap = np.sqrt(EMPTY_ODDS * CELL * CELL / (np.pi * per_cell))
    return empty_radius > gap, np.where(np.isfinite(gap), gap, 0.0)


def seen_around(grid: InsideGrid, keep_out: float) -> np.ndarray:
    """Per cell, whether the ground within ``keep_out`` of its centre was seen: no gap in the
    returns wider than chance there (see unseen_ground; a shadow may hide something standing in
    it). The cell-centre convention is the clearance's; a gap's own edge lies its chance radius
    nearer than its flagged cells."""
    shadow, gap = unseen_ground(grid)
    if not shadow.any():
        return np.ones(grid.shape, dtype=bool)
    return distance_to(shadow) * CELL - CELL * np.sqrt(2.0) - gap > keep_out


def on_island(grid: InsideGrid, scanner: np.ndarray | None) -> np.ndarray:
    """Per cell, whether it lies in a patch of seen ground smaller than ISLAND_AREA ringed by
    unseen ground (the panels not counted as seen) whose own shadow ends on something seen: the
    rays past it come down again beyond it (at least ISLAND_LANDING of its cells' lines from
    the scanner, carried ISLAND_REACH on, cross unseen ground and then meet returns outside the
    patch), so the ground behind it lies out of sight below it, as behind the top of something
    lying on the load; nothing else tells such a top from grain. A lit patch of a dark load,
    whose rays past it come back from nothing, is grain. ``scanner``: its l, w (and z), None
    when unknown: every such patch is flagged."""
    shadow, _ = unseen_ground(grid, panels_seen=False)
    if not shadow.any():
        return np.zeros(grid.shape, dtype=bool)
    label, cells = patch_cells(~shadow)
    small = (cells > 0) & (cells * CELL * CELL < ISLAND_AREA)
    if scanner is None or not small.any():
        return small
    ii, jj = np.nonzero(small)
    own = label[ii, jj]
    start = INSET + (np.column_stack([ii, jj]) + 0.5) * CELL
    away = start - scanner[:2]
    reach = np.maximum(np.linalg.norm(away, axis=1), 1e-9)
    away /= reach[:, None]
    steps = np.arange(1, round(ISLAND_REACH / CELL) + 1) * CELL
    along = start[:, None, :] + steps[None, :, None] * away[:, None, :]
    nl, nw = grid.shape
    si = np.floor((along[..., 0] - INSET) / CELL).astype(np.int64)
    sj = np.floor((along[..., 1] - INSET) / CELL).astype(np.int64)
    in_grid = np.logical_and.accumulate((si >= 0) & (si < nl) & (sj >= 0) & (sj < nw), axis=1)
    si, sj = np.clip(si, 0, nl - 1), np.clip(sj, 0, nw - 1)
    past = np.logical_or.accumulate(shadow[si, sj], axis=1)  # crossed its shadow first
    lands = in_grid & past & (grid.returns[si, sj] > 0) & (label[si, sj] != own[:, None])
    lands = lands.any(axis=1)
    landed = np.bincount(own, weights=lands, minlength=nl * nw)
    tried = np.bincount(own, minlength=nl * nw)
    bounded = landed >= ISLAND_LANDING * np.maximum(tried, 1)
    return small & bounded[np.maximum(label, 0)]


def panel_lower_edge(z: np.ndarray, lw: np.ndarray, frame: CompartmentFrame) -> float | None:
    """Height of the scanned side panel's lower edge (see panel_edges)."""
    edges = panel_edges(z, lw, frame)
    return None if edges is None else edges[0]


def panel_edges(
    z: np.ndarray, lw: np.ndarray, frame: CompartmentFrame
) -> tuple[float, float] | None:
    """Heights of the scanned side panel's lower and upper edges: per EDGE_BIN along its middle
    80 %, a low and a high quantile of the heights of the points on its outer face; their medians
    (a wheel or a shadow spoils a few bins, not the answer). None when too few bins see it."""
    on = (
        (lw[:, 1] >= EDGE_BAND[0])
        & (lw[:, 1] <= EDGE_BAND[1])
        & (lw[:, 0] >= 0.1 * frame.length)
        & (lw[:, 0] <= 0.9 * frame.length)
    )
    face = np.flatnonzero(on)
    if face.size < 50:
        return None
    face = face[:: max(1, face.size // EDGE_POINTS)]
    b = ((lw[face, 0] - 0.1 * frame.length) // EDGE_BIN).astype(np.int64)
    z = z[face]
    by_z = np.argsort(z)  # then by bin, stable: lexsort's (bin, height) order, 5x faster
    small = np.int16 if b.size == 0 or b.max() < 2**15 else np.int64
    order = by_z[np.argsort(b[by_z].astype(small), kind="stable")]
    b, z = b[order], z[order].astype(np.float64)
    starts = np.flatnonzero(np.r_[True, b[1:] != b[:-1]])
    counts = np.diff(np.r_[starts, b.size])
    full = counts >= 10
    if np.count_nonzero(full) < 3:
        return None
    low = starts[full] + (EDGE_QUANTILE * counts[full]).astype(np.int64)
    high = starts[full] + ((1.0 - EDGE_QUANTILE) * counts[full]).astype(np.int64)
    return float(np.median(z[low])), float(np.median(z[high]))
