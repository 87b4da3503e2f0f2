"""Mount calibration from one motor turn: every surface is seen twice, once by each half of the
LiDAR's spin, and a wrong mount makes the two views stand apart; the mount that makes them
coincide (point-to-plane, robust Gauss-Newton) is the LiDAR's real seat on the motor.

What one turn can tell
----------------------
Roll (about the LiDAR's spin axis, the scanner's X at theta = 0), pitch (about the scanner's Y)
and the offset across the motor axis (x, y) move the two half-scans in opposite directions, so
they are found. Yaw (about the motor axis) and the offset along it (z) move every point of both
halves alike: ``Rz(yaw)`` commutes with the motor's ``Rz(theta)``, so a yaw error turns the whole
cloud about the axis (as an encoder zero would) and a z error lifts it. No recording of the lane
alone can see them; they are kept as given (the site's ground plane and ROI, picked on scans
assembled with them, take them up). With yaw fixed, the offset found is the true one turned by
the yaw error (0.5 mm per degree for a 3 cm offset).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.spatial import cKDTree

from core.errors import InputError
from core.mount_geometry import NOMINAL_MOUNT_ROTATION, rotation_from_rpy

FITTED = ("roll", "pitch", "offset x", "offset y")
NOT_OBSERVABLE = ("yaw", "offset z")


@dataclass(frozen=True)
class MountPose:
    """The LiDAR's seat on the motor: angles in radians on top of ``nominal``, offset in m."""

    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    nominal: np.ndarray = field(default_factory=lambda: NOMINAL_MOUNT_ROTATION.copy())

    @property
    def rotation(self) -> np.ndarray:
        return rotation_from_rpy(self.roll, self.pitch, self.yaw) @ self.nominal

    @property
    def translation(self) -> np.ndarray:
        return np.asarray(self.offset, dtype=np.float64)

    def with_fitted(self, x: np.ndarray) -> MountPose:
        """This pose with the fitted parameters (roll, pitch, offset x, offset y) set to ``x``."""
        return replace(
            self,
            roll=float(x[0]),
            pitch=float(x[1]),
            offset=(float(x[2]), float(x[3]), float(self.offset[2])),
        )

    def fitted(self) -> np.ndarray:
        return np.array([self.roll, self.pitch, self.offset[0], self.offset[1]])


@dataclass(frozen=True)
class MountFitConfig:
    """How the fit samples and matches the two half-scans."""

    max_points: int = 1_500_000  # points of each half kept (random), for the neighbourhoods
    coarse_points: int = 200_000  # of each half, while the halves are still far apart
    min_range: float = 1.5  # m from the LiDAR; nearer points are the station itself
    max_range: float = 30.0  # m; farther ones are sparse
    query_voxel: float = 0.2  # m; one site per occupied voxel
    max_queries: int = 100_000  # sites at most
    coarse_queries: int = 20_000
    neighbours: int = 20  # points of each half a site's plane is fitted to
    max_patch_radius: float = 0.6  # m to the farthest of them
    max_flatness: float = 0.1  # smallest / middle eigenvalue of a patch that counts as a plane
    min_spread: float = 0.05  # middle / largest eigenvalue (a pole or an edge is no plane)
    rematches: int = 6  # times the two halves are matched anew while coarse, at most
    coarse_tolerance: float = 3e-4  # rad (and m) a coarse matching may still move the fit
    fine_rematches: int = 2  # matchings on all the points once coarse has converged
    iterations: int = 20  # Gauss-Newton steps on one matching, at most
    tolerance: float = 1e-6  # rad (and m) step below which the fit has converged
    seed: int = 0


@dataclass(frozen=True)
class MountFit:
    """The mount found, and how far apart the two half-scans were before and after (m)."""

    start: MountPose
    pose: MountPose
    median_before: float  # median distance of one half's surface from the other's
    median_after: float
    rms_before: float  # RMS of the distances under 0.3 m
    rms_after: float
    pairs: int  # surface patches both halves saw, in the last matching
    iterations: int  # times the halves were matched
    seconds: float
    std: tuple[float, float, float, float]  # standard errors of roll, pitch (rad), x, y (m)
    fitted: tuple[str, ...] = FITTED
    not_observable: tuple[str, ...] = NOT_OBSERVABLE


def spin_half(points_lidar: np.ndarray) -> np.ndarray:
    """Which half of the LiDAR's spin each point came from (bool, True: azimuth in (0, pi)):
    the sign of its x in the LiDAR frame (x right, y forward, z the spin axis)."""
    return np.asarray(points_lidar)[:, 0] > 0.0


@dataclass
class _Halves:
    q: np.ndarray  # (N, 3) LiDAR frame
    cos: np.ndarray  # (N,) of the motor angle
    sin: np.ndarray
    half: np.ndarray  # (N,) bool

    def turn(self, p: np.ndarray) -> np.ndarray:
        """Rz(theta) of each point's motor angle applied to motor-frame vectors (N, 3)."""
        out = np.empty_like(p)
        out[:, 0] = self.cos * p[:, 0] - self.sin * p[:, 1]
        out[:, 1] = self.sin * p[:, 0] + self.cos * p[:, 1]
        out[:, 2] = p[:, 2]
        return out

    def mounted(self, rotation: np.ndarray, translation: np.ndarray | None = None) -> np.ndarray:
        """``rotation @ q (+ translation)`` for every point, column by column (fast for N x 3)."""
        q = self.q
        p = np.empty_like(q)
        for i in range(3):
            p[:, i] = rotation[i, 0] * q[:, 0] + rotation[i, 1] * q[:, 1] + rotation[i, 2] * q[:, 2]
            if translation is not None:
                p[:, i] += translation[i]
        return p

    def scanner(self, pose: MountPose) -> np.ndarray:
        return self.turn(self.mounted(pose.rotation, pose.translation))


def _check_inputs(q: np.ndarray, theta: np.ndarray, half: np.ndarray) -> None:
    if q.ndim != 2 or q.shape[1] != 3:
        raise InputError(f"mount fit: points must be (N, 3), got {q.shape}")
    if theta.shape != (q.shape[0],) or half.shape != (q.shape[0],):
        raise InputError("mount fit: one motor angle and one spin half per point are needed")
    if not (np.isfinite(q).all() and np.isfinite(theta).all()):
        raise InputError("mount fit: points and motor angles must be finite")


def _prepare(q: np.ndarray, theta: np.ndarray, half: np.ndarray, cfg: MountFitConfig) -> _Halves:
    """The points the fit works on: each half within range, at most ``max_points`` of it."""
    rng = np.random.default_rng(cfg.seed)
    r = np.linalg.norm(q, axis=1)
    ok = np.flatnonzero((r >= cfg.min_range) & (r <= cfg.max_range))
    parts = []
    for side in (True, False):
        idx = ok[half[ok] == side]
        if idx.size > cfg.max_points:
            idx = np.sort(rng.choice(idx, size=cfg.max_points, replace=False))
        parts.append(idx)
    if min(p.size for p in parts) < 10 * cfg.neighbours:
        raise InputError(
            "mount fit: too few points in one half of the LiDAR's spin "
            f"({parts[0].size} and {parts[1].size} between {cfg.min_range:g} and "
            f"{cfg.max_range:g} m); a whole motor turn of the lane is needed"
        )
    keep = np.concatenate(parts)
    return _Halves(q[keep], np.cos(theta[keep]), np.sin(theta[keep]), half[keep])


@dataclass(frozen=True)
class _Patch:
    """A patch of one half as means that give its centroid at any mount exactly: the centroid
    of ``Rz(theta_i) @ (R @ q_i + t)`` is linear in R and t given these."""

    qc: np.ndarray  # (M, 3) mean of cos(theta_i) q_i
    qs: np.ndarray  # (M, 3) mean of sin(theta_i) q_i
    qm: np.ndarray  # (M, 3) mean of q_i
    c: np.ndarray  # (M,) mean of cos(theta_i)
    s: np.ndarray  # (M,) mean of sin(theta_i)

    @staticmethod
    def of(h: _Halves, idx: np.ndarray) -> _Patch:
        q = h.q[idx]
        cos, sin = h.cos[idx], h.sin[idx]
        return _Patch(
            (cos[..., None] * q).mean(axis=1),
            (sin[..., None] * q).mean(axis=1),
            q.mean(axis=1),
            cos.mean(axis=1),
            sin.mean(axis=1),
        )

    def centroid(self, rotation: np.ndarray, t: np.ndarray) -> np.ndarray:
        """(M, 3) centroid for the mount rotation (nominal included) and offset ``t``."""
        r0, r1, r2 = rotation
        x = self.qc @ r0 - self.qs @ r1 + t[0] * self.c - t[1] * self.s
        y = self.qs @ r0 + self.qc @ r1 + t[0] * self.s + t[1] * self.c
        z = self.qm @ r2 + t[2]
        return np.column_stack([x, y, z])


@dataclass(frozen=True)
class _Pairs:
    """At each site one plane through both halves' patches, and the two patches."""

    normal: np.ndarray  # (M, 3)
    a: _Patch  # of the first half (``half`` True)
    b: _Patch

    @property
    def size(self) -> int:
        return int(self.normal.shape[0])

    def _along_normal(self, rotation: np.ndarray, t: np.ndarray) -> np.ndarray:
        d = self.a.centroid(rotation, t) - self.b.centroid(rotation, t)
        return np.einsum("mi,mi->m", self.normal, d)

    def residual(self, pose: MountPose) -> np.ndarray:
        """Distance between the two patches' centroids along the normal, (M,) m."""
        return self._along_normal(pose.rotation, pose.translation)

    def jacobian(self, pose: MountPose) -> np.ndarray:
        """(M, 4) d residual / d (roll, pitch, offset x, offset y); exact, since the residual
        is linear in the rotation matrix and the offset."""
        eps = 1e-6
        base = pose.fitted()
        cols = []
        for j in range(2):
            step = np.zeros(4)
            step[j] = eps
            d_rot = pose.with_fitted(base + step).rotation - pose.with_fitted(base - step).rotation
            cols.append(self._along_normal(d_rot / (2 * eps), np.zeros(3)))
        for unit in (np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])):
            cols.append(self._along_normal(np.zeros((3, 3)), unit))
        return np.column_stack(cols)


def _sites(x: np.ndarray, cfg: MountFitConfig) -> np.ndarray:
    """Voxel centres where the scan has points: fixed places, not scan points, so which points
    are taken near a site does not depend on either half's own noise."""
    rng = np.random.default_rng(cfg.seed)
    cell = np.floor(x / cfg.query_voxel).astype(np.int64)
    lo = cell.min(axis=0)
    cell -= lo
    span = cell.max(axis=0) + 1
    keys = np.unique(cell[:, 0] + span[0] * (cell[:, 1] + span[1] * cell[:, 2]))
    if keys.size > cfg.max_queries:
        keys = rng.choice(keys, size=cfg.max_queries, replace=False)
    iz, rest = np.divmod(keys, span[0] * span[1])
    iy, ix = np.divmod(rest, span[0])
    return (np.column_stack([ix, iy, iz]) + lo + 0.5) * cfg.query_voxel


def _near_patches(h: _Halves, x: np.ndarray, cfg: MountFitConfig) -> tuple[np.ndarray, np.ndarray]:
    """Indices (M, k) of the k points of each half nearest to each site, where both are near."""
    k = cfg.neighbours
    idx_a, idx_b = np.flatnonzero(h.half), np.flatnonzero(~h.half)
    sites = _sites(x, cfg)
    da, na = cKDTree(x[idx_a]).query(sites, k=k)
    db, nb = cKDTree(x[idx_b]).query(sites, k=k)
    near = (da[:, -1] <= cfg.max_patch_radius) & (db[:, -1] <= cfg.max_patch_radius)
    return idx_a[na[near]], idx_b[nb[near]]


def _planes(pts: np.ndarray, cfg: MountFitConfig) -> tuple[np.ndarray, np.ndarray]:
    """Normal (M, 3) of each patch (M, k, 3) and whether it is flat enough to be a plane."""
    d = pts - pts.mean(axis=1)[:, None, :]
    w, v = np.linalg.eigh(np.matmul(d.transpose(0, 2, 1), d) / pts.shape[1])
    flat = (w[:, 0] <= cfg.max_flatness * w[:, 1]) & (w[:, 1] >= cfg.min_spread * w[:, 2])
    return v[:, :, 0], flat


def _match(h: _Halves, pose: MountPose, cfg: MountFitConfig) -> _Pairs:
    """At each site, the k points of each half nearest to it, each a plane, and their mean
    normal (each half's own, so two views still apart are matched as well as close ones)."""
    x = h.scanner(pose)
    pa, pb = _near_patches(h, x, cfg)
    na, flat_a = _planes(x[pa], cfg)
    nb, flat_b = _planes(x[pb], cfg)
    nb *= np.sign(np.einsum("mi,mi->m", na, nb))[:, None]
    normal = na + nb
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    ok = flat_a & flat_b
    return _Pairs(normal[ok], _Patch.of(h, pa[ok]), _Patch.of(h, pb[ok]))


def _separation(h: _Halves, pose: MountPose, cfg: MountFitConfig) -> tuple[float, float]:
    """How far apart the halves are: at each site where half A is a plane, half B's centroid
    from it; median |distance| and the RMS of those under 0.3 m (m)."""
    x = h.scanner(pose)
    pa, pb = _near_patches(h, x, cfg)
    na, flat = _planes(x[pa], cfg)
    r = np.einsum("mi,mi->m", na[flat], x[pb[flat]].mean(axis=1) - x[pa[flat]].mean(axis=1))
    return _spread_stats(r)


def _robust_weights(r: np.ndarray) -> np.ndarray:
    """Cauchy weights on a MAD scale (a few mm is noise; more is a wrong match)."""
    scale = max(1.4826 * float(np.median(np.abs(r))), 1e-4)
    return 1.0 / (1.0 + (r / (2.385 * scale)) ** 2)


def _spread_stats(r: np.ndarray) -> tuple[float, float]:
    """Median |r| and the RMS of those under 0.3 m (nan without any)."""
    a = np.abs(r)
    if a.size == 0:
        return float("nan"), float("nan")
    inl = r[a < 0.3]
    return float(np.median(a)), float(np.sqrt(np.mean(inl**2))) if inl.size else float("nan")


def _solve_on(pairs: _Pairs, pose: MountPose, cfg: MountFitConfig) -> tuple[MountPose, np.ndarray]:
    """Robust Gauss-Newton on one matching (patches fixed) to convergence; the covariance."""
    if pairs.size < 50:
        raise InputError(
            f"mount fit: only {pairs.size} surface patches seen by both halves of the "
            "LiDAR's spin; the recording must see the ground and walls all round"
        )
    cov = np.full((4, 4), np.nan)
    for _ in range(cfg.iterations):
        r = pairs.residual(pose)
        jac = pairs.jacobian(pose)
        w = _robust_weights(r)
        a = jac.T @ (jac * w[:, None]) + 1e-12 * np.eye(4)
        step = -np.linalg.solve(a, jac.T @ (w * r))
        cov = np.linalg.inv(a) * float(np.sum(w * r**2) / max(w.sum() - 4.0, 1.0))
        pose = pose.with_fitted(pose.fitted() + step)
        if np.max(np.abs(step)) < cfg.tolerance:
            break
    return pose, cov


def half_separation(
    points_lidar: np.ndarray,
    motor_angle: np.ndarray,
    pose: MountPose,
    half: np.ndarray | None = None,
    config: MountFitConfig | None = None,
) -> tuple[float, float]:
    """How far apart the two half-scans of a motor turn lie under ``pose`` without fitting
    (median distance of one half's surface from the other's, RMS under 0.3 m; m), for a check
    that the station's mount still holds."""
    cfg = config or MountFitConfig()
    q = np.asarray(points_lidar, dtype=np.float64)
    theta = np.asarray(motor_angle, dtype=np.float64)
    half = spin_half(q) if half is None else np.asarray(half, dtype=bool)
    _check_inputs(q, theta, half)
    coarse = replace(cfg, max_points=cfg.coarse_points, max_queries=cfg.coarse_queries)
    return _separation(_prepare(q, theta, half, coarse), pose, coarse)


def fit_mount(
    points_lidar: np.ndarray,
    motor_angle: np.ndarray,
    half: np.ndarray | None = None,
    start: MountPose | None = None,
    config: MountFitConfig | None = None,
) -> MountFit:
    """Roll, pitch and the offset across the motor axis that make the two half-scans of one
    motor turn coincide; yaw and the offset along the axis are kept from ``start``.

    ``points_lidar`` (N, 3) in the LiDAR frame, ``motor_angle`` (N,) rad, ``half`` (N,) bool
    (default ``spin_half``). InputError when the turn holds too little to fit."""
    t0 = time.perf_counter()
    cfg = config or MountFitConfig()
    start = start or MountPose()
    q = np.asarray(points_lidar, dtype=np.float64)
    theta = np.asarray(motor_angle, dtype=np.float64)
    half = spin_half(q) if half is None else np.asarray(half, dtype=bool)
    _check_inputs(q, theta, half)
    fine = _prepare(q, theta, half, cfg)
    coarse = _prepare(
        q, theta, half, replace(cfg, max_points=cfg.coarse_points, max_queries=cfg.coarse_queries)
    )
    coarse_cfg = replace(cfg, max_queries=cfg.coarse_queries)
    pose = start
    before = _separation(coarse, pose, coarse_cfg)
    cov = np.full((4, 4), np.nan)
    rounds = pairs = 0
    for h, c, limit, settled in (
        (coarse, coarse_cfg, cfg.rematches, cfg.coarse_tolerance),
        (fine, cfg, cfg.fine_rematches, 20 * cfg.tolerance),
    ):
        for _ in range(limit):
            rounds += 1
            matched = _match(h, pose, c)
            pairs = matched.size
            new, cov = _solve_on(matched, pose, c)
            moved = float(np.max(np.abs(new.fitted() - pose.fitted())))
            pose = new
            if moved < settled:
                break
    after = _separation(coarse, pose, coarse_cfg)
    std = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    return MountFit(
        start=start,
        pose=pose,
        median_before=before[0],
        median_after=after[0],
        rms_before=before[1],
        rms_after=after[1],
        pairs=pairs,
        iterations=rounds,
        seconds=time.perf_counter() - t0,
        std=(float(std[0]), float(std[1]), float(std[2]), float(std[3])),
    )
