"""Past the paper: what the 3-D cloud knows about the compartment's inside, seen from above.
The inside's height tells where the compartment ends (a cab begins), and the far side panel's
inner face measures the width when the rear panel is only seen from inside."""

from __future__ import annotations

import numpy as np

from core.corners import PanelFit, cell_quantile
from core.site import MethodConfig


def interior_end(
    ab: np.ndarray,
    z: np.ndarray,
    side: PanelFit,
    c1: np.ndarray,
    inward: np.ndarray,
    width: float,
    limit: float,
    m: MethodConfig,
    max_points: int = 300_000,
) -> tuple[float | None, float]:
    """Past the paper: where the compartment's inside ends, from the 3-D cloud.

    Along the side line, the median height of what lies inside the truck (the grain or the
    floor, seen from above) stays level over the compartment and changes where a cab or other
    body begins. Returns (distance from c1 of the first sustained change or None, level).
    """
    step = max(1, ab.shape[0] // max_points)
    pts, zz = ab[::step], z[::step]
    t = pts @ side.line.direction - float(c1 @ side.line.direction)
    d = pts @ inward - float(c1 @ inward)
    lo, hi = m.interior_margin, max(m.interior_margin + 0.2, width - m.interior_margin)
    sel = (d >= lo) & (d <= hi) & (t >= 0) & (t < limit)
    t, zz = t[sel], zz[sel]
    if t.size < 50:
        return None, float("nan")
    cell = m.cell
    n = int(np.ceil(limit / cell))
    k = np.minimum((t / cell).astype(np.int64), n - 1)
    counts = np.bincount(k, minlength=n)
    filled = counts >= m.interior_min_points
    med = np.where(filled, cell_quantile(k, zz, n, 0.5), np.nan)
    look = max(1, m.lookahead)
    first = np.nonzero(filled)[0]
    if first.size < look + 1:
        return None, float("nan")
    level = float(np.nanmedian(med[first[: max(look, first.size // 4)]]))
    off = ~filled | (np.abs(med - level) > m.interior_step)
    settled = False  # the inside must first be seen level for a few cells
    for i in range(int(first[0]), n):
        if not settled:
            settled = i + look <= n and not off[i : i + look].any()
            continue
        run = off[i : i + look]
        if run.size == look and run.all():
            return float(i * cell), level
    return None, level


def far_side_offset(
    ab: np.ndarray,
    z: np.ndarray,
    side: PanelFit,
    c1: np.ndarray,
    inward: np.ndarray,
    length: float,
    m: MethodConfig,
) -> float | None:
    """Distance from the near side's outer face to the far side panel's inner face.

    Seen over the near panel, the far panel's inner face above the grain is a long, dense line
    parallel to the side line; it measures the width far better than the far end of a rear
    panel seen edge-on from inside.
    """
    t = ab @ side.line.direction - float(c1 @ side.line.direction)
    d = ab @ inward - float(c1 @ inward)
    top = side.height
    if not np.isfinite(top):
        return None
    sel = (t > 0.1 * length) & (t < 0.9 * length) & (d > m.min_width - 0.3) & (d < m.max_width)
    sel &= (z > top - m.far_face_depth) & (z < top - 0.03)
    d = d[sel]
    if d.size < 50:
        return None
    bins = np.arange(m.min_width - 0.3, m.max_width + 0.01, 0.01)
    hist = np.convolve(np.histogram(d, bins=bins)[0].astype(float), np.ones(3) / 3, "same")
    peak = bins[int(np.argmax(hist))] + 0.005
    near = d[np.abs(d - peak) <= 0.03]
    return float(np.median(near)) if near.size >= 20 else None


def cross_wall_before_end(
    ab: np.ndarray,
    z: np.ndarray,
    c1: np.ndarray,
    c2: np.ndarray,
    c3: np.ndarray,
    top: float,
    m: MethodConfig,
) -> float | None:
    """Where a wall at panel height crosses the compartment well before its far end, or None.

    The compartment's front panel shows as a thin line of points at the panel top across the
    whole width; found well inside the outline, it means the walk ran on over a cab or a load
    standing level with the panels right in front of it.
    """
    length, width = float(np.linalg.norm(c3 - c1)), float(np.linalg.norm(c2 - c1))
    if not np.isfinite(top) or length < 2 * m.wall_clearance + 0.5 or width < 1.0:
        return None
    u, w = (c3 - c1) / length, (c2 - c1) / width
    s, q = ab @ u - float(c1 @ u), ab @ w - float(c1 @ w)
    margin = m.interior_margin
    step, sub = 0.1, 0.2
    first = m.wall_clearance - 7 * step  # 7 bins before the first candidate give its context
    sel = (q > margin) & (q < width - margin) & (np.abs(z - top) < m.wall_band)
    sel &= (s > first) & (s < length - first)
    bins = ((s[sel] - first) / step).astype(np.int64)
    n = int(np.ceil((length - 2 * first) / step)) + 1
    counts = np.bincount(bins, minlength=n)[:n].astype(np.float64)
    n_sub = max(int((width - 2 * margin) / sub), 1)
    cells = np.unique(bins * n_sub + np.minimum(((q[sel] - margin) / sub).astype(np.int64), n_sub))
    spans = np.bincount(cells // n_sub, minlength=n)[:n] / n_sub
    for i in range(7, n - 7):  # bins inside the clearance at both ends; a loop over bins only
        around = np.concatenate([counts[i - 6 : i - 2], counts[i + 3 : i + 7]])
        base = max(float(np.median(around)), 1.0)
        wall = counts[i] >= m.wall_min_points and counts[i] > m.wall_contrast * base
        if wall and spans[i] >= m.wall_span:
            return float(first + (i + 0.5) * step)
    return None
