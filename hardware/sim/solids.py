"""Convex solids that are not boxes (grain heaps poured from a spout, the sloped end of a part
load), cast exactly: a box clipped by half-spaces and, for a heap, by a cone at the grain's angle
of repose, so the ray caster sees the true surface of a load and not a staircase of boxes.

A solid is the set of object-frame points p with ``lo <= p <= hi``, ``planes[:, :3] @ p <=
planes[:, 3]`` for every plane, and, for a cone, ``z <= apex_z - slope * |p_xy - apex_xy|``.
Each constraint is convex, so a ray meets the solid in one interval: the latest entry of all
constraints to the earliest exit.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

Vec = tuple[np.ndarray, np.ndarray, np.ndarray]
NO_PLANES = np.zeros((0, 4))


@dataclass(frozen=True, eq=False)
class Solid:
    """One convex solid in its object's frame (see the module docstring)."""

    label: str
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    reflectivity: float
    group: str
    planes: np.ndarray = field(default_factory=lambda: NO_PLANES)  # (P, 4): n . p <= c
    apex: tuple[float, float, float] | None = None  # cone apex (x, y, z)
    slope: float = 0.0  # cone: tan(angle of repose)
    returns: float = 1.0  # chance a return that would be detected is kept

    def contains(self, p: np.ndarray) -> np.ndarray:
        """Which object-frame points (N, 3) lie inside (for tests and truth checks)."""
        p = np.asarray(p, dtype=np.float64)
        inside = np.all((p >= np.asarray(self.lo)) & (p <= np.asarray(self.hi)), axis=1)
        if len(self.planes):
            inside &= np.all(p @ self.planes[:, :3].T <= self.planes[:, 3] + 1e-12, axis=1)
        if self.apex is not None:
            ax, ay, az = self.apex
            rho = np.hypot(p[:, 0] - ax, p[:, 1] - ay)
            inside &= p[:, 2] <= az - self.slope * rho + 1e-12
        return inside

    def height_at(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Top of the solid over (x, y) (-inf outside its footprint)."""
        x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
        z = np.full(np.broadcast(x, y).shape, float(self.hi[2]))
        for nx, ny, nz, c in self.planes:
            if nz > 1e-12:
                z = np.minimum(z, (c - nx * x - ny * y) / nz)
        if self.apex is not None:
            ax, ay, az = self.apex
            z = np.minimum(z, az - self.slope * np.hypot(x - ax, y - ay))
        inside = (x >= self.lo[0]) & (x <= self.hi[0]) & (y >= self.lo[1]) & (y <= self.hi[1])
        return np.where(inside & (z >= self.lo[2]), z, -np.inf)


def _box_interval(o: Vec, inv: Vec, lo, hi) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Entry, exit and signed entry axis (1..3, sign of the outward normal) of the clip box."""
    near, far, sign = [], None, []
    for k in range(3):
        a = (lo[k] - o[k]) * inv[k]
        b = (hi[k] - o[k]) * inv[k]
        near.append(np.minimum(a, b))
        sign.append(np.where(inv[k] > 0, -1, 1))
        f = np.maximum(a, b)
        far = f if far is None else np.minimum(far, f)
    t_in = np.maximum(np.maximum(near[0], near[1]), near[2])
    axis = np.where(near[0] >= near[1], 0, 1)
    axis = np.where(np.maximum(near[0], near[1]) >= near[2], axis, 2)
    signed = np.choose(axis, sign) * (axis + 1)
    return t_in, far, signed


def _cone_interval(
    solid: Solid, o: Vec, d: Vec
) -> tuple[np.ndarray, np.ndarray, tuple[np.ndarray, ...]]:
    """Where each (downward) ray is below the cone z = apex_z - slope * rho, and the outward
    normal at the entry point (not normalised)."""
    ax, ay, az = solid.apex  # type: ignore[misc]
    k2 = solid.slope**2
    qx, qy, a = o[0] - ax, o[1] - ay, az - o[2]
    ex, ey, dz = d[0], d[1], d[2]
    qa = dz * dz - k2 * (ex * ex + ey * ey)
    qa = np.where(np.abs(qa) < 1e-12, 1e-12, qa)
    qb = -2.0 * a * dz - 2.0 * k2 * (qx * ex + qy * ey)
    qc = a * a - k2 * (qx * qx + qy * qy)
    disc = qb * qb - 4.0 * qa * qc
    ok = (disc >= 0.0) & (dz < 0.0)
    sq = np.sqrt(np.where(ok, disc, 0.0))
    r1, r2 = (-qb - sq) / (2.0 * qa), (-qb + sq) / (2.0 * qa)
    lo_r, hi_r = np.minimum(r1, r2), np.maximum(r1, r2)
    steep = qa > 0.0  # the ray crosses both nappes: below the cone from the lower root on
    mid = 0.5 * (lo_r + hi_r)
    shallow_ok = (a - mid * dz) >= 0.0  # the chord lies in the lower nappe (below the apex)
    t0 = np.where(steep, hi_r, lo_r)
    t1 = np.where(steep, np.inf, hi_r)
    ok &= steep | shallow_ok
    t0 = np.where(ok, t0, np.inf)
    t1 = np.where(ok, t1, -np.inf)
    at = np.where(ok, t0, 0.0)
    px, py = qx + at * ex, qy + at * ey
    rho = np.maximum(np.hypot(px, py), 1e-9)
    k = solid.slope
    return t0, t1, (k * px / rho, k * py / rho, np.ones_like(rho))


def solid_entry(solid: Solid, o: Vec, inv: Vec, d: Vec) -> tuple[np.ndarray, np.ndarray]:
    """Entry distance (inf on a miss) and outward unit normal (N, 3) at entry, object frame."""
    t_in, t_out, axis = _box_interval(o, inv, solid.lo, solid.hi)
    n = t_in.shape[0]
    normal = np.zeros((n, 3))
    idx = np.abs(axis) - 1
    normal[np.arange(n), idx] = np.sign(axis)
    for nx, ny, nz, c in solid.planes:
        denom = nx * d[0] + ny * d[1] + nz * d[2]
        num = c - (nx * o[0] + ny * o[1] + nz * o[2])
        with np.errstate(divide="ignore", invalid="ignore"):
            t = num / denom
        enters = denom < 0.0
        later = enters & (t > t_in)
        t_in = np.where(later, t, t_in)
        normal[later] = (nx, ny, nz)
        t_out = np.where(denom > 0.0, np.minimum(t_out, t), t_out)
        t_out = np.where((denom == 0.0) & (num < 0.0), -np.inf, t_out)
    if solid.apex is not None:
        c0, c1, cn = _cone_interval(solid, o, d)
        later = c0 > t_in
        t_in = np.where(later, c0, t_in)
        t_out = np.minimum(t_out, c1)
        normal[later] = np.column_stack(cn)[later]
    hit = (t_in <= t_out) & (t_in > 0.0) & np.isfinite(t_in)
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-12)
    return np.where(hit, t_in, np.inf), normal
