"""The panel thickness, read on the side panel's top rim where the scanner sees it best: with
the rear far, c1 and c2 sit on inner faces and move out by it; with the rear near, the far end
is placed from the front panel's inner face plus it."""

from __future__ import annotations

import numpy as np

from core.arrays import rows
from core.corners import PanelFit
from core.site import MethodConfig


def rim_width(side: PanelFit, c1: np.ndarray, scanner: np.ndarray, m: MethodConfig) -> float | None:
    """The side panel's thickness, from its top rim on the stretch nearest the scanner.

    Seen from above, the rim is a flat strip from the outer face inward; inside it the rays fall
    on to the grain. Near the scanner the strip is dense, where the outer face's step behind a
    far rear corner holds a handful of points. Carried along its ray to the rim's height, each
    point loses its range noise: the rim's points fill [-thickness, 0] across the side line and
    the outer face's upper points land outside it, so the inner edge is sharp.
    """
    line = side.line
    toward = np.sign(float(line.residuals(scanner[None, :2])[0])) or 1.0
    r = line.residuals(side.band_ab) * toward  # > 0 outside the outer face
    t = line.along(side.band_ab, origin=c1)
    z = side.band_z
    t_s = float((scanner[:2] - c1) @ line.direction)
    lo = float(np.clip(t_s - m.rim_stretch / 2.0, 0.3, max(side.end - 0.3 - m.rim_stretch, 0.3)))
    # the stretch nearest the scanner only, from here on
    near = np.flatnonzero((t > lo) & (t < min(lo + m.rim_stretch, side.end - 0.3)))
    r, z, ab = r[near], z[near], np.take(side.band_ab, near, axis=0)
    face = np.abs(r) < 0.015
    if np.count_nonzero(face) < m.rim_min_points:
        return None
    top = min(float(np.percentile(z[face], 99)), _dense_top(z[face]) + 0.03)
    side.info["face_top"] = top  # the panel top near the scanner, high by the range noise
    deepest = -(m.max_thickness + 0.03)
    strip = (r < -0.01) & (r > deepest) & (z > top - 0.15) & (z < top + 0.05)
    if np.count_nonzero(strip) < m.rim_min_points:
        return None
    z_bins = np.arange(top - 0.15, top + 0.05 + 1e-9, 0.01)
    hz = np.convolve(np.histogram(z[strip], bins=z_bins)[0].astype(float), np.ones(3) / 3, "same")
    z_rim = float(z_bins[int(np.argmax(hz))] + 0.005)
    widths: list[float] = []
    for _ in range(max(2, m.rim_passes)):  # each pass about the rim height its own points give
        sel = (np.abs(z - z_rim) <= m.rim_layer) & (r > deepest - 0.03) & (r < 0.05)
        pts, zs = rows(ab, sel), z[sel]
        below = np.where(np.abs(zs - scanner[2]) > 1e-6, zs - scanner[2], -1e-6)
        on_rim = scanner[:2] + ((z_rim - scanner[2]) / below)[:, None] * (pts - scanner[:2])
        rr = line.residuals(on_rim) * toward
        width = _inner_edge(rr, deepest, m)
        if width is None:
            return None
        inside = (rr > -width + 0.01) & (rr < -0.01)
        if np.count_nonzero(inside) < m.rim_min_points // 4:
            return None
        z_rim = float(np.median(zs[inside]))
        widths.append(width)
    # a rim is where its own height settles; the outer face's top alone drifts away
    if abs(widths[-1] - widths[-2]) > m.rim_settle:
        return None
    side.info["rim_height"] = z_rim  # the panel top, read where the panel is seen best
    return widths[-1]


def _inner_edge(r: np.ndarray, deepest: float, m: MethodConfig) -> float | None:
    """How far in from 0 a strip of points on [-w, 0] reaches: where its density, going inward,
    falls under half its own (the median over its inner part)."""
    r = r[(r > deepest) & (r < 0.0)]
    if r.size < m.rim_min_points:
        return None
    step = 0.005
    edges = np.arange(deepest, step / 2, step)
    hist = np.convolve(np.histogram(r, bins=edges)[0].astype(float), np.ones(3) / 3, "same")
    centres = edges[:-1] + step / 2
    guess = float(np.percentile(r, 5))
    body = (centres > guess + 0.01) & (centres < -0.01)
    own = float(np.median(hist[body])) if body.any() else float(hist.max())
    if own <= 0:
        return None
    j = int(np.argmax(np.where(centres < -0.005, hist, -1.0)))  # inside the strip
    while j > 0 and hist[j - 1] >= own / 2.0:
        j -= 1
    if j == 0:
        return None
    h_out, h_in = hist[j], hist[j - 1]  # the crossing lies between these two bins
    frac = (h_out - own / 2.0) / max(h_out - h_in, 1e-9)
    return float(-(centres[j] - frac * step))


def _dense_top(z: np.ndarray, step: float = 0.01) -> float:
    """The top of a face from its points' heights: the highest bin still holding a quarter of
    the face's own density. Posts standing on the panel (tarp bows) rise above it, sparse along
    its length, where a high quantile of the heights would follow them up."""
    lo = float(z.min())
    hist = np.bincount(((z - lo) / step).astype(np.int64))
    own = float(np.median(hist[hist > 0]))
    dense = np.flatnonzero(hist >= own / 4.0)
    return lo + (float(dense[-1]) + 1.0) * step
