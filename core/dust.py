"""Airborne dust: returns scattered through the free space between the scanner and the truck.

A surface facing the scanner at range r returns about ``rho * (w / r)^2`` points (w/r in
degrees, rho the scan's returns per square degree) inside a cube of side w that it crosses; a
dark or wet span returns a few hundredths of that, on its plane. Dust returns one ray in a few
hundred per metre of beam, spread along the ray: its cube holds about ``extinction * w`` of a
surface's count (a thousandth or two). A return whose cube holds less than ``dust_share`` of a
facing surface's count is not a face and is left out of the panel fits. The share is a ratio of
counts at the return's own range, so the same threshold holds at every range and density.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.method_config import MethodConfig

BLOCKS = (3, 5)  # cells per side of the cubes around a return's cell
MAX_CELLS = 40_000_000  # the count grid's size; a larger box of points coarsens the cells


@dataclass(frozen=True)
class SolidReturns:
    """Which ROI returns lie on a surface, and how many were taken for dust."""

    solid: np.ndarray  # (N,) bool
    removed: int
    cube: float  # m: the cube's side the counts were read in

    def summary(self) -> dict[str, float | int]:
        return {"removed": self.removed, "cube": round(self.cube, 3)}


def _box_sum(counts: np.ndarray, width: int) -> np.ndarray:
    """Sum of each cell's ``width``-cube of cells (centred; zeros outside), exact integers."""
    out = counts
    half = width // 2
    for axis in range(3):
        pad = [(0, 0)] * 3
        pad[axis] = (half + 1, half)
        c = np.cumsum(np.pad(out, pad), axis=axis)
        n = out.shape[axis]
        hi = np.take(c, np.arange(width, width + n), axis=axis)
        lo = np.take(c, np.arange(0, n), axis=axis)
        out = hi - lo
    return out


def solid_returns(
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    returns_per_deg2: float,
    m: MethodConfig,
) -> SolidReturns:
    """The returns whose ``BLOCK * dust_cell`` cube holds at least ``dust_share`` of what a
    surface facing the scanner at their range returns there (local frame: ab, z, scanner)."""
    n = ab.shape[0]
    if n == 0 or m.dust_share <= 0.0 or returns_per_deg2 <= 0.0:
        return SolidReturns(np.ones(n, dtype=bool), 0, 0.0)
    cols = (ab[:, 0], ab[:, 1], z)
    lo = [float(c.min()) for c in cols]
    extent = [float(c.max()) - c0 for c, c0 in zip(cols, lo, strict=True)]
    cell = float(m.dust_cell)
    volume = float(np.prod(np.asarray(extent) + cell))
    if volume / cell**3 > MAX_CELLS:
        cell = (volume / MAX_CELLS) ** (1.0 / 3.0)
    shape = [int(e / cell) + 1 for e in extent]
    flat = np.zeros(n, dtype=np.int64)
    for c, c0, size in zip(cols, lo, shape, strict=True):
        flat *= size
        flat += ((c - c0) * (1.0 / cell)).astype(np.int64)
    counts = np.bincount(flat, minlength=int(np.prod(shape))).reshape(shape)
    counts = counts.astype(np.int32)
    r2 = np.square(cols[0] - scanner[0])
    r2 += np.square(cols[1] - scanner[1])
    r2 += np.square(z - np.float32(scanner[2]))
    solid = np.zeros(n, dtype=bool)
    for block in BLOCKS:
        cube = block * cell
        near = _box_sum(counts, block).ravel()[flat]
        # near >= share * rho * (cube / r in degrees)^2, without a division or a root per return
        need = m.dust_share * returns_per_deg2 * np.degrees(cube) ** 2
        solid |= near * np.maximum(r2, cube * cube) >= need
    return SolidReturns(solid, int(n - np.count_nonzero(solid)), BLOCKS[0] * cell)
