"""Free-space carving: what the located outline says the scanner could not have seen.

A return at p means the segment from the scanner to p was empty. The located compartment puts
four panels where they stand, from the panel's middle up to just under its top: a ray that
crossed one of them there and went on to a return well behind it refutes that panel (a claimed
end short of the real one, a side that runs on over a gap, a width too narrow). The grain, the
floor and the load's shape never enter: only where rays went, and the walls the outline claims.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.method_config import MethodConfig

WALLS = ("rear", "side", "front", "far_side")
BIN = 0.1  # m along a wall


@dataclass(frozen=True)
class WallRays:
    """Per claimed wall, the worst stretch of it: rays that crossed it and returned behind it,
    against the returns on it there."""

    wall: str
    at: float  # m from the wall's first corner to the middle of the worst stretch
    through: float  # rays through that stretch (scaled back from the subsample)
    on: float  # returns on the wall there (scaled back)
    fraction: float  # through / (through + on)


def rays_through_walls(
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    corners: np.ndarray,
    top: float,
    bottom: float,
    m: MethodConfig,
    max_points: int = 150_000,
) -> list[WallRays]:
    """For each claimed wall (rear c1-c2, side c1-c3, front c3-c4, far side c2-c4), the stretch
    of ``carve_window`` m where the most rays passed through its upper part (``bottom`` up to
    ``carve_top_margin`` under ``top``, ``carve_clearance`` in from its corners) to a return more
    than ``carve_depth`` behind it, as a fraction of those rays and the returns on it there.
    A window counts once ``carve_min_rays`` of the subsampled rays passed through it."""
    step = max(1, ab.shape[0] // max_points)  # a regular subsample, counts scaled back
    pts, zz = ab[::step], z[::step]
    c1, c2, c3, c4 = corners
    z_hi = top - m.carve_top_margin
    z_lo = min(bottom, z_hi - 0.1)
    out = []
    for name, (a, b) in zip(WALLS, ((c1, c2), (c1, c3), (c3, c4), (c2, c4)), strict=True):
        bins = _wall_bins(pts, zz, scanner, a, b, z_lo, z_hi, m.carve_clearance, m)
        if bins is None:
            continue
        h_t, h_o = bins
        w = max(1, round(m.carve_window / BIN))
        if h_t.size < w:
            continue
        k = np.ones(w)
        w_t = np.convolve(h_t, k, "valid")
        w_o = np.convolve(h_o, k, "valid")
        frac = w_t / np.maximum(w_t + w_o, 1.0)
        score = np.where(w_t >= m.carve_min_rays, frac, 0.0)
        i = int(np.argmax(score))
        out.append(
            WallRays(
                wall=name,
                at=round((i + w / 2) * BIN, 2),
                through=float(w_t[i]) * step,
                on=float(w_o[i]) * step,
                fraction=float(frac[i]) if w_t[i] >= m.carve_min_rays else 0.0,
            )
        )
    return out


def rays_across(
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    z_lo: float,
    z_hi: float,
    clearance: float,
    m: MethodConfig,
    max_points: int = 150_000,
) -> tuple[float, float]:
    """Whether a wall stands on the segment a-b between heights z_lo and z_hi: the rays that
    crossed it there and returned more than ``carve_depth`` behind it, and that number as a
    fraction of them and the returns on it (a wall stops every ray; a slope of grain lets the
    rays over it go on)."""
    step = max(1, ab.shape[0] // max_points)
    bins = _wall_bins(ab[::step], z[::step], scanner, a, b, z_lo, z_hi, clearance, m)
    if bins is None:
        return 0.0, 0.0
    through, on = float(bins[0].sum()), float(bins[1].sum())
    return through * step, through / max(through + on, 1.0)


def _wall_bins(
    pts: np.ndarray,
    zz: np.ndarray,
    scanner: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    z_lo: float,
    z_hi: float,
    clearance: float,
    m: MethodConfig,
) -> tuple[np.ndarray, np.ndarray] | None:
    """Per BIN along the vertical wall a-b (``clearance`` in from its ends, between z_lo and
    z_hi): the rays through it to a return behind it, and the returns on it."""
    s_xy, s_z = scanner[:2], float(scanner[2])
    length = float(np.linalg.norm(b - a))
    if length < 2 * clearance + BIN:
        return None
    d = (b - a) / length
    n = np.array([-d[1], d[0]])
    s_a = float((a - s_xy) @ n)  # the scanner's signed distance to the wall's plane
    if abs(s_a) < 1e-3:
        return None
    s_p = pts @ n - float(s_xy @ n)  # each return's, same sign as s_a: on the scanner's side
    depth = (s_p - s_a) * np.sign(s_a)  # > 0 behind the wall as seen from the scanner
    p_d = pts @ d
    # each test on the returns the ones before kept (most lie nowhere near the wall)
    idx = np.flatnonzero(depth > m.carve_depth)
    s_b = s_p[idx]
    lam = np.divide(s_a, s_b, out=np.full_like(s_b, 2.0), where=np.abs(s_b) > 1e-6)
    crossed = (lam > 0) & (lam < 1)
    idx, lam = idx[crossed], lam[crossed]
    t = float((s_xy - a) @ d) + lam * (p_d[idx] - float(s_xy @ d))
    zc = s_z + lam * (zz[idx] - s_z)
    through = (t >= clearance) & (t <= length - clearance) & (zc >= z_lo) & (zc <= z_hi)
    idx = np.flatnonzero(np.abs(depth) <= m.carve_depth)
    z_on = zz[idx]
    idx = idx[(z_on >= z_lo) & (z_on <= z_hi)]
    t_p = p_d[idx] - float(a @ d)
    on = (t_p >= clearance) & (t_p <= length - clearance)
    nb = int(np.ceil(length / BIN))
    h_t = np.bincount((t[through] / BIN).astype(np.int64), minlength=nb)[:nb]
    h_o = np.bincount((t_p[on] / BIN).astype(np.int64), minlength=nb)[:nb]
    return h_t.astype(float), h_o.astype(float)


def wall_across(
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    c1: np.ndarray,
    c2: np.ndarray,
    c3: np.ndarray,
    at: float,
    top: float,
    m: MethodConfig,
) -> tuple[float, float]:
    """The rays through a wall the outline's inside shows ``at`` m from c1 across the width,
    under the panel top (``far_face_depth`` down to ``carve_top_margin`` under it), and their
    fraction: a wall (the front panel's, a cab's) stops them all; the front of a heap of grain
    reaching the panel top looks like one from above, but the rays go on over its slopes."""
    length = float(np.linalg.norm(c3 - c1))
    u = (c3 - c1) / max(length, 1e-9)
    p = c1 + at * u
    return rays_across(
        ab,
        z,
        scanner,
        p,
        p + (c2 - c1),
        top - m.far_face_depth,
        top - m.carve_top_margin,
        m.interior_margin,
        m,
    )
