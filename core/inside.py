"""Past the paper: the walls the 3-D cloud shows inside the compartment, seen from above: the
far side panel's inner face (the width), the front panel's inner face (the far end, rear near),
and a wall standing across the inside (a cab or load close in front). The load's height is no
evidence: grain poured in heaps changes height every few metres."""

from __future__ import annotations

import numpy as np

from core.corners import PanelFit
from core.panel_top import dense_top
from core.site import MethodConfig

WALL_JOIN_POINTS = 2  # points a cross wall shows by each side panel (its slice, the two beside)
JOIN_STRIP = 0.2  # m from a side panel's outer face where a wall across meets it
JOIN_CONTRAST = 2.0  # times the points 5-10 cm off it that a wall's face shows by a side panel
JOIN_MIN_STRIP = 0.08  # m: the strip past a panel's thickness is never narrower
JOIN_EVIDENCE = 10.0  # points a face would put by the far side for their absence to tell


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
    # the panel top where it is seen best: the walk's is read at the far rear corner
    top = side.info.get("rim_height", side.info.get("face_top", side.height))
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


def _along_across(
    ab: np.ndarray, side: PanelFit, c1: np.ndarray, inward: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Each point's distance from c1 along the side line and inward across it."""
    t = ab @ side.line.direction - float(c1 @ side.line.direction)
    q = ab @ inward - float(c1 @ inward)
    return t, q


def _inside_below_top(
    t: np.ndarray,
    q: np.ndarray,
    z: np.ndarray,
    width: float,
    top: float,
    lo: float,
    hi: float,
    m: MethodConfig,
) -> np.ndarray:
    """Distances from c1 along the side line of the points inside the panels (``interior_margin``)
    between ``lo`` and ``hi``, below the panel top (``far_face_depth``): where a wall standing
    across the inside above the grain shows."""
    sel = (q > m.interior_margin) & (q < width - m.interior_margin) & (t > lo) & (t < hi)
    sel &= (z > top - m.far_face_depth) & (z < top - 0.03)
    return t[sel]


def front_face_position(
    ab: np.ndarray,
    z: np.ndarray,
    side: PanelFit,
    c1: np.ndarray,
    inward: np.ndarray,
    width: float,
    top: float,
    m: MethodConfig,
) -> float | None:
    """Distance from c1 along the side line to the front panel's inner face, near the side's end.

    With the rear near the scanner, the front panel's inner face above the grain faces it across
    the whole width: a dense wall whose range noise runs along the rays, nearly along the side
    line, and so spreads its points evenly about it. The side's far end, seen at grazing
    incidence through scan-line stripes, is placed from its last few points only.
    """
    if not np.isfinite(top) or width < 2 * m.interior_margin + 0.2:
        return None
    lo, hi = side.end - m.front_face_window, side.end + 0.3
    t = _inside_below_top(*_along_across(ab, side, c1, inward), z, width, top, lo, hi, m)
    if t.size < 50:
        return None
    bins = np.arange(lo, hi + 0.005, 0.01)
    hist = np.convolve(np.histogram(t, bins=bins)[0].astype(float), np.ones(3) / 3, "same")
    i = int(np.argmax(hist))
    if hist[i] < m.wall_contrast * max(float(np.median(hist)), 1.0):
        return None  # no wall stands out of the grain
    near = t[np.abs(t - (bins[i] + 0.005)) <= 0.03]
    return float(np.median(near)) if near.size >= m.face_min_points * 2 else None


def facing_wall_before_end(
    ab: np.ndarray,
    z: np.ndarray,
    side: PanelFit,
    c1: np.ndarray,
    inward: np.ndarray,
    width: float,
    top: float,
    m: MethodConfig,
) -> float | None:
    """Where a wall facing the scanner crosses the inside more than ``wall_clearance`` from both
    ends (a slice below the panel top ``wall_contrast`` times denser than 5-15 cm either side of
    it, and not shown to stop short of the far side panel), or None: the front panel's inner
    face well inside the outline means the walk ran on over a cab or load close in front."""
    lo, hi = m.wall_clearance, side.end - m.wall_clearance
    if hi - lo < 0.5 or not np.isfinite(top) or width < 2 * m.interior_margin + 0.2:
        return None
    t, q = _along_across(ab, side, c1, inward)
    bins = np.arange(lo - 0.155, hi + 0.16, 0.01)
    inside = _inside_below_top(t, q, z, width, top, lo - 0.16, hi + 0.16, m)
    across = np.histogram(inside, bins=bins)[0].astype(float)
    hist = np.convolve(across, np.ones(3) / 3, "same")
    ctx = np.lib.stride_tricks.sliding_window_view(hist, 31)  # a window over bins, not points
    around = np.median(np.concatenate([ctx[:, :10], ctx[:, 21:]], axis=1), axis=1)
    score = hist[15:-15] / np.maximum(around, 1.0)
    short = _face_stops_short(t, q, z, width, top, bins, across, m)[15:-15]
    score = np.where(short, 0.0, score)
    i = int(np.argmax(score))
    if score[i] < m.wall_contrast or hist[15 + i] < m.face_min_points:
        return None
    return float(bins[15 + i] + 0.005)


def _face_stops_short(
    t: np.ndarray,
    q: np.ndarray,
    z: np.ndarray,
    width: float,
    top: float,
    bins: np.ndarray,
    across: np.ndarray,
    m: MethodConfig,
) -> np.ndarray:
    """Per 1 cm bin along the side line: whether a face there, below the panel top, is shown to
    stop short of the far side panel: at the density it shows across the middle it would put
    JOIN_EVIDENCE points or more in the strip next to the far side (within JOIN_STRIP of its
    outer face, past its thickness), and that strip holds fewer than WALL_JOIN_POINTS within 3 cm
    of the bin, or under JOIN_CONTRAST times what lies 5-10 cm off it. A compartment's
    front panel or a cab's back wall meets the side panels; a rolled tarp or a sack lying across
    the load stops short of them. Too sparse a face to tell is a wall (the check refuses).
    ``across``: the face's points per bin across the middle (the wall search's own counts)."""
    band = (z > top - m.far_face_depth) & (z < top - 0.03) & (t >= bins[0]) & (t < bins[-1])
    lo, mid = m.max_thickness + 0.02, m.interior_margin
    hi = max(JOIN_STRIP, lo + JOIN_MIN_STRIP)
    k7, k9, k21 = np.ones(7), np.ones(9), np.ones(21)
    expected = np.convolve(across, k7, "same") * (hi - lo) / max(width - 2 * mid, 1e-9)
    per = np.histogram(t[band & (q > width - hi) & (q < width - lo)], bins=bins)[0].astype(float)
    on = np.convolve(per, k7, "same")  # within 3 cm
    off = (np.convolve(per, k21, "same") - np.convolve(per, k9, "same")) / 2
    shows = (on >= WALL_JOIN_POINTS) & (on >= JOIN_CONTRAST * off * 7 / 6)
    return (expected >= JOIN_EVIDENCE) & ~shows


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
    joins = _joins_both_sides(s, q, z, top, width, first, step, n, m)
    if n - 7 <= 7:
        return None
    inner = np.arange(7, n - 7)  # bins inside the clearance at both ends
    # per bin, the 4 bins 3-6 before it and the 4 bins 3-6 after it
    ctx = np.lib.stride_tricks.sliding_window_view(counts, 13)[inner - 6]
    base = np.maximum(np.median(np.concatenate([ctx[:, :4], ctx[:, 9:]], axis=1), axis=1), 1.0)
    c = counts[inner]
    wall = (c >= m.wall_min_points) & (c > m.wall_contrast * base)
    hits = np.flatnonzero(wall & (spans[inner] >= m.wall_span) & joins[inner])
    return float(first + (inner[hits[0]] + 0.5) * step) if hits.size else None


def _joins_both_sides(
    s: np.ndarray,
    q: np.ndarray,
    z: np.ndarray,
    top: float,
    width: float,
    first: float,
    step: float,
    n: int,
    m: MethodConfig,
) -> np.ndarray:
    """Per 10 cm slice along the compartment: whether its panel-top band holds points next to
    both side panels (past their rims, within JOIN_STRIP of their outer faces), in it or a slice
    beside it. A wall across the compartment meets both sides; a heap's crest ring at the
    panel's height and a tarp roll lying across the load stand clear of them."""
    band = (np.abs(z - top) < m.wall_band) & (s > first) & (s < first + n * step)
    lo = m.max_thickness + 0.02
    hi = max(JOIN_STRIP, lo + JOIN_MIN_STRIP)  # a site's thick panels leave a strip past them
    near = band & (q > lo) & (q < hi)
    far = band & (q > width - hi) & (q < width - lo)
    out = np.ones(n, dtype=bool)
    for pick in (near, far):
        per = np.bincount(((s[pick] - first) / step).astype(np.int64), minlength=n)[:n]
        out &= np.convolve(per, np.ones(3), "same") >= WALL_JOIN_POINTS
    return out


def straight_across(
    ab: np.ndarray,
    z: np.ndarray,
    c1: np.ndarray,
    c2: np.ndarray,
    c3: np.ndarray,
    at: float,
    z_lo: float,
    z_hi: float,
    m: MethodConfig,
) -> float:
    """How much of the inside's width a wall found ``at`` m from c1 crosses straight and square
    to the side: per 20 cm strip across the inside, where its points between z_lo and z_hi are
    densest within ``wall_window`` of it (2 cm bins), and the fraction of the strips holding
    points whose densest bin lies within ``wall_straightness`` of ``at`` (1 when fewer than half
    the strips hold points: too few to tell, the wall stands). A panel is straight; the front of
    a heap of grain reaching the panel top curves away across the width."""
    length, width = float(np.linalg.norm(c3 - c1)), float(np.linalg.norm(c2 - c1))
    u, w = (c3 - c1) / max(length, 1e-9), (c2 - c1) / max(width, 1e-9)
    s = ab @ u - float(c1 @ u)
    q = ab @ w - float(c1 @ w)
    margin, half = m.interior_margin, m.wall_window
    sel = (q > margin) & (q < width - margin) & (np.abs(s - at) < half) & (z >= z_lo) & (z <= z_hi)
    n_strips = max(int((width - 2 * margin) / 0.2), 1)
    n_bins = int(np.ceil(2 * half / 0.02))
    strip = np.minimum(((q[sel] - margin) / 0.2).astype(np.int64), n_strips - 1)
    b = np.minimum(((s[sel] - at + half) / 0.02).astype(np.int64), n_bins - 1)
    grid = np.bincount(strip * n_bins + b, minlength=n_strips * n_bins).reshape(n_strips, n_bins)
    seen = grid.sum(axis=1) >= 5
    if np.count_nonzero(seen) < max(2, n_strips // 2):
        return 1.0  # too few points across to tell: the wall is taken as found
    mode = -half + (np.argmax(grid[seen], axis=1) + 0.5) * 0.02
    return float(np.count_nonzero(np.abs(mode) <= m.wall_straightness)) / np.count_nonzero(seen)


def is_front_panel(
    ab: np.ndarray,
    z: np.ndarray,
    c1: np.ndarray,
    c2: np.ndarray,
    c3: np.ndarray,
    at: float,
    top: float,
    m: MethodConfig,
) -> bool:
    """Whether a wall facing the scanner ``at`` m from c1 is a compartment's front panel: a thin
    vertical face (``wall_contrast`` times denser within 3 cm of it than 5-15 cm off it, its
    points spread over 8 cm of height or more, its upper and lower halves at one distance from
    c1) reaching the panel top (its dense top edge within ``wall_band``) and joining both side
    panels (points on it 10-20 cm from the far side's outer face, 10-30 cm from the near one's,
    which shades the strip next to it). A rolled tarp stops short of
    the side panels, a heap or a grain surface is no vertical face, a leaning board leans."""
    length, width = float(np.linalg.norm(c3 - c1)), float(np.linalg.norm(c2 - c1))
    if width < 1.0 or not np.isfinite(top):
        return False
    u, w = (c3 - c1) / max(length, 1e-9), (c2 - c1) / width
    s, q = ab @ u - float(c1 @ u), ab @ w - float(c1 @ w)
    band = (q > 0.1) & (q < width - 0.1) & (z > top - m.far_face_depth) & (z < top + 0.1)
    off = np.abs(s - at)
    near = band & (off < 0.03)
    around = np.count_nonzero(band & (off > 0.05) & (off < 0.15)) * 0.06 / 0.2
    if np.count_nonzero(near) < max(4 * m.face_min_points, m.wall_contrast * around):
        return False
    zs, ss, qs = z[near], s[near], q[near]
    if abs(dense_top(zs) - top) > m.wall_band:
        return False
    face = zs < top - 0.03
    lo, mid, hi = np.percentile(zs[face], [10, 50, 90]) if face.any() else (top, top, top)
    if hi - lo < 0.08:
        return False
    upper, lower = ss[face & (zs >= mid)], ss[face & (zs < mid)]
    if min(upper.size, lower.size) < m.face_min_points:
        return False
    if abs(float(np.median(upper)) - float(np.median(lower))) > m.wall_straightness / 5:
        return False
    # the near side's inner face shades the strip next to it from the scanner: fewer there
    far_end = np.count_nonzero(qs > width - 0.2) >= m.face_min_points
    return far_end and np.count_nonzero(qs < 0.3) >= m.face_min_points // 2
