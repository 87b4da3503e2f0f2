"""Ground calibration and levelling (paper section 2.C): fit the ground plane to the technician's
patch, rotate its normal onto +Z with Rodrigues' formula and put the ground at z = 0, so the
projection onto XOY is a true floor plan."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.arrays import rows
from core.cloud import Cloud, box_indices
from core.errors import InputError
from core.site import Site
from core.site_messages import M_PATCH_PICKS, M_PATCH_POINTS


@dataclass(frozen=True)
class GroundFit:
    """A fitted ground plane n . p + offset = 0 in the scanner frame, with its evidence."""

    normal: np.ndarray
    offset: float
    tilt_deg: float
    rms: float
    n_points: int


@dataclass(frozen=True)
class Levelling:
    """Rigid map scanner frame -> site frame: q = R p + t (ground at z = 0, +Z up)."""

    rotation: np.ndarray
    translation: np.ndarray

    def to_site(self, p: np.ndarray) -> np.ndarray:
        p = np.asarray(p, dtype=np.float64)
        return p @ self.rotation.T + self.translation

    def to_scanner(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=np.float64)
        return (q - self.translation) @ self.rotation


def rotation_to_z(normal: np.ndarray) -> np.ndarray:
    """Rodrigues' rotation taking the unit vector ``normal`` onto +Z (paper eq. 3)."""
    n = np.asarray(normal, dtype=np.float64)
    n = n / np.linalg.norm(n)
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(n, z)
    s = float(np.linalg.norm(v))
    c = float(n @ z)
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    vx = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    return np.eye(3) + vx + vx @ vx * ((1.0 - c) / (s * s))


def rotation_about_z(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def fit_plane(points: np.ndarray) -> tuple[np.ndarray, float]:
    """Plane through (N, 3) points by SVD of the centred covariance (paper eqs. 1-2); normal up."""
    pts = np.asarray(points, dtype=np.float64)
    centroid = pts.sum(axis=0) / max(pts.shape[0], 1)
    d = pts - centroid
    cov = d.T @ d
    _, _, vt = np.linalg.svd(cov)
    normal = vt[-1]
    if normal[2] < 0:
        normal = -normal
    return normal, float(-normal @ centroid)


def convex_polygon(points_xy: np.ndarray) -> np.ndarray:
    """The convex hull of a few (K, 2) picks, counter-clockwise (Andrew's monotone chain)."""
    pts = np.asarray(points_xy, dtype=np.float64)
    order = np.lexsort((pts[:, 1], pts[:, 0]))
    pts = pts[order]

    def half(seq: np.ndarray) -> list[np.ndarray]:
        out: list[np.ndarray] = []
        for p in seq:  # loops over the technician's picks, never over scan points
            while len(out) >= 2:
                a, b = out[-2], out[-1]
                if (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) > 1e-12:
                    break
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(pts[::-1])
    hull = np.array(lower[:-1] + upper[:-1])
    return hull if hull.shape[0] >= 3 else pts


def inside_convex(xy: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Boolean mask of (N, 2) points inside a counter-clockwise convex polygon (M, 2)."""
    x = xy[:, 0]
    y = xy[:, 1]
    mask = np.ones(xy.shape[0], dtype=bool)
    for a, b in zip(polygon, np.roll(polygon, -1, axis=0), strict=True):
        ex, ey = b[0] - a[0], b[1] - a[1]
        mask &= ex * (y - a[1]) - ey * (x - a[0]) >= 0
    return mask


def patch_points(cloud: Cloud, site: Site) -> np.ndarray:
    """Scan points inside the picks' XY polygon and within ground_band of the picks' plane."""
    picks = np.asarray(site.ground.patch, dtype=np.float64)
    if picks.shape[0] < 3:
        raise InputError.of(M_PATCH_PICKS)
    polygon = convex_polygon(picks[:, :2])
    lo, hi = polygon.min(axis=0), polygon.max(axis=0)
    zlo, zhi = picks[:, 2].min() - 1.0, picks[:, 2].max() + 1.0
    idx = box_indices(cloud.xyz, np.array([lo[0], lo[1], zlo]), np.array([hi[0], hi[1], zhi]))
    cand = np.take(cloud.xyz, idx, axis=0).astype(np.float64)
    cand = rows(cand, inside_convex(cand[:, :2], polygon))
    band = site.method.ground_band
    if picks.shape[0] >= 3 and np.linalg.matrix_rank(picks[:3] - picks[0], tol=1e-6) >= 2:
        normal, offset = fit_plane(picks)
        cand = rows(cand, np.abs(cand @ normal + offset) <= band)
    else:
        cand = rows(cand, np.abs(cand[:, 2] - np.median(picks[:, 2])) <= band)
    return cand


def _gaussian_grid(grid: np.ndarray, sigma_cells: float) -> np.ndarray:
    """Separable Gaussian blur of a small 2-D grid (zero outside), numpy only."""
    r = max(1, int(np.ceil(3 * sigma_cells)))
    x = np.arange(-r, r + 1)
    k = np.exp(-0.5 * (x / sigma_cells) ** 2)
    k /= k.sum()
    out = grid
    for axis in (0, 1):
        padded = np.pad(out, [(r, r) if a == axis else (0, 0) for a in (0, 1)])
        n = out.shape[axis]
        acc = np.zeros_like(out)
        for j, w in enumerate(k):  # loops over kernel taps
            acc += w * np.take(padded, np.arange(j, j + n), axis=axis)
        out = acc
    return out


def smooth_patch(points: np.ndarray, sigma: float) -> np.ndarray:
    """Gaussian smoothing of the patch heights on a grid, as the paper filters the ground."""
    if points.shape[0] < 10 or sigma <= 0:
        return points
    cell = sigma / 2.0
    normal, offset = fit_plane(points)
    height = points @ normal + offset
    i = np.floor((points[:, 0] - points[:, 0].min()) / cell).astype(np.int64)
    j = np.floor((points[:, 1] - points[:, 1].min()) / cell).astype(np.int64)
    shape = (int(i.max()) + 1, int(j.max()) + 1)
    if shape[0] * shape[1] > 1_000_000:
        return points
    flat = i * shape[1] + j
    total = np.bincount(flat, weights=height, minlength=shape[0] * shape[1]).reshape(shape)
    count = np.bincount(flat, minlength=shape[0] * shape[1]).reshape(shape).astype(np.float64)
    sm_total = _gaussian_grid(total, 2.0)
    sm_count = _gaussian_grid(count, 2.0)
    smooth = np.divide(sm_total, sm_count, out=np.zeros_like(sm_total), where=sm_count > 1e-9)
    return points - np.outer(height - smooth.reshape(-1)[flat], normal)


def calibrate_ground(cloud: Cloud, site: Site) -> GroundFit:
    """Fit the ground plane to the site's patch in this scan; InputError if < 3 ground points."""
    pts = patch_points(cloud, site)
    if pts.shape[0] < 3:
        raise InputError.of(M_PATCH_POINTS, count=pts.shape[0])
    normal, offset = fit_plane(smooth_patch(pts, site.method.ground_smoothing))
    dist = pts @ normal + offset
    rms = float(np.sqrt(np.mean(dist**2)))
    keep = np.abs(dist) <= max(3.0 * rms, 0.01)
    if 3 <= np.count_nonzero(keep) < pts.shape[0]:
        pts = rows(pts, keep)
        normal, offset = fit_plane(smooth_patch(pts, site.method.ground_smoothing))
        dist = pts @ normal + offset
        rms = float(np.sqrt(np.mean(dist**2)))
    tilt = float(np.degrees(np.arccos(np.clip(normal[2], -1.0, 1.0))))
    return GroundFit(
        normal=normal, offset=float(offset), tilt_deg=tilt, rms=rms, n_points=int(pts.shape[0])
    )


def levelling_for(normal: np.ndarray, offset: float, roi_corners: np.ndarray) -> Levelling:
    """Level the ground to z = 0, then yaw about the scanner so the ROI's long side is +Y."""
    normal = np.asarray(normal, dtype=np.float64)
    normal = normal / np.linalg.norm(normal)
    if normal[2] < 0:
        normal, offset = -normal, -offset
    level = rotation_to_z(normal)
    flat = np.asarray(roi_corners, dtype=np.float64) @ level.T
    poly = convex_polygon(flat[:, :2])
    edges = np.roll(poly, -1, axis=0) - poly
    longest = edges[np.argmax(np.hypot(edges[:, 0], edges[:, 1]))]
    angle = np.arctan2(longest[1], longest[0])
    yaw = np.pi / 2 - angle
    yaw = (yaw + np.pi / 2) % np.pi - np.pi / 2  # the smaller of the two turns: |yaw| <= 90 deg
    rotation = rotation_about_z(yaw) @ level
    return Levelling(rotation=rotation, translation=np.array([0.0, 0.0, float(offset)]))
