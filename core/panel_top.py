"""The side panel's top edge along its length: a truck's panel is level at its top, so its own
top edge gives the compartment's top (the rim), and a lasting step in it where the walk ran on
is another body (a cab's or a second load's side flush with the panel), not the panel."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.method_config import MethodConfig
from core.panel import PanelFit

EDGE_CELL = 0.5  # m along the panel per top-edge reading
EDGE_BAND = 0.02  # m either side of the face (its median in a cell) whose points read the edge
EDGE_REACH = 0.15  # m either side of the side line where the face is looked for in a cell
EDGE_MIN_POINTS = 60  # a cell's face points needed to read its top edge
EDGE_BIN = 0.01  # m height bins


@dataclass(frozen=True)
class TopProfile:
    """Per cell from c1 along the side line, the outer face's top edge (NaN: too few points)."""

    starts: np.ndarray  # (K,) m from c1 where each cell starts
    edges: np.ndarray  # (K,) m, height of the face's top edge
    top: float  # the compartment's top: the median edge over the rear half of the walk


def dense_top(z: np.ndarray) -> float:
    """The highest height bin still holding a quarter of the face's own per-bin density: sparse
    returns above the panel (tarp-bow posts, dust, grain heaped over the rim) do not raise it,
    as they would a high quantile, and the whole face below does not lower it."""
    lo = float(z.min())
    hist = np.bincount(((z - lo) / EDGE_BIN).astype(np.int64))
    own = float(np.median(hist[hist > 0]))
    dense = np.flatnonzero(hist >= own / 4.0)
    return lo + (float(dense[-1]) + 1.0) * EDGE_BIN


def top_profile(side: PanelFit, c1: np.ndarray, z_cut: float) -> TopProfile:
    """The outer face's top edge per ``EDGE_CELL`` from c1 to the walk's end, read on the face's
    points above ``z_cut`` (its upper part: wheels and steps stand below it) within
    ``EDGE_BAND`` of where the face stands in that cell (a bulged panel leaves its line)."""
    t = side.line.along(side.band_ab, origin=c1)
    r = side.line.residuals(side.band_ab)
    n = max(1, int(np.ceil(side.end / EDGE_CELL)))
    keep = (np.abs(r) <= EDGE_REACH) & (t >= 0) & (t < n * EDGE_CELL) & (side.band_z >= z_cut)
    idx = np.flatnonzero(keep)
    k = (np.take(t, idx) / EDGE_CELL).astype(np.int64)
    order = np.argsort(k, kind="stable")
    idx = np.take(idx, order)
    k, zk, rk = np.take(k, order), np.take(side.band_z, idx), np.take(r, idx)
    counts = np.bincount(k, minlength=n)[:n]
    ends = np.cumsum(counts)
    edges = np.full(n, np.nan)
    for c in np.flatnonzero(counts >= EDGE_MIN_POINTS):  # a loop over cells, not points
        zc, rc = zk[ends[c] - counts[c] : ends[c]], rk[ends[c] - counts[c] : ends[c]]
        on = np.abs(rc - float(np.median(rc))) <= EDGE_BAND
        if np.count_nonzero(on) >= EDGE_MIN_POINTS:
            edges[c] = dense_top(zc[on])
    starts = np.arange(n) * EDGE_CELL
    rear_half = np.isfinite(edges) & (starts + EDGE_CELL <= max(side.end / 2.0, EDGE_CELL))
    pool = edges[rear_half] if rear_half.any() else edges[np.isfinite(edges)]
    top = float(np.median(pool)) if pool.size else float("nan")
    return TopProfile(starts, edges, top)


def top_step_at(profile: TopProfile, end: float, m: MethodConfig) -> tuple[float, float] | None:
    """Where, m from c1, the face's top edge leaves the compartment's top by more than
    ``top_step`` and stays off it up to the walk's end (at least ``top_step_length``), with the
    median height it is off by, or None: the walk ran on along another body whose side is flush
    with the panel (a cab's roof 5-10 cm above or below the panel top)."""
    ok = np.isfinite(profile.edges)
    if not np.isfinite(profile.top) or np.count_nonzero(ok) < 3:
        return None
    off = np.abs(profile.edges - profile.top) > m.top_step
    seen = np.flatnonzero(ok)
    # the last run of read cells that are all off the top, back from the last read cell
    j = len(seen)
    while j > 0 and off[seen[j - 1]]:
        j -= 1
    if j == len(seen):
        return None
    first = int(seen[j])
    at = float(profile.starts[first])
    if end - at < m.top_step_length or at < m.wall_clearance:
        return None
    stepped = profile.edges[seen[j:]] - profile.top
    return at, float(np.median(stepped))
