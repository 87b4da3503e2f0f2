"""The rigid fit (Kabsch) of matched points: the site-to-arm transform from reference marks,
with each mark's residual so a bad entry stands out."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RigidFit:
    """A rigid transform site frame -> arm frame and how well it fits each mark (metres)."""

    transform: np.ndarray  # (4, 4)
    residuals: np.ndarray  # (K,) distance between the transformed mark and its arm coordinates
    rms: float


def kabsch_fit(src: np.ndarray, dst: np.ndarray) -> RigidFit:
    """Best rotation + translation taking ``src`` (K, 3) onto ``dst`` (K, 3), K >= 3, no scale.

    Raises ValueError when the marks are fewer than 3, mismatched or (nearly) collinear.
    """
    src = np.asarray(src, dtype=np.float64)
    dst = np.asarray(dst, dtype=np.float64)
    if src.ndim != 2 or src.shape[1] != 3 or src.shape != dst.shape:
        raise ValueError("marks and arm coordinates must both be (K, 3) with the same K")
    if src.shape[0] < 3:
        raise ValueError("the arm transform needs at least 3 reference marks")
    cs, cd = src.mean(axis=0), dst.mean(axis=0)
    a, b = src - cs, dst - cd
    sv = np.linalg.svd(a, compute_uv=False)
    if sv[0] <= 0 or sv[1] / sv[0] < 1e-3:
        raise ValueError("the reference marks lie on one line; pick marks spread over an area")
    u, _, vt = np.linalg.svd(a.T @ b)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    r = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    t = cd - r @ cs
    m = np.eye(4)
    m[:3, :3] = r
    m[:3, 3] = t
    residuals = np.linalg.norm(src @ r.T + t - dst, axis=1)
    return RigidFit(m, residuals, float(np.sqrt(np.mean(residuals**2))))
