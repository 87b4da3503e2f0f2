"""Airborne dust: returns scattered through the free space between the scanner and the truck.

A panel is a dense, continuous, upright face. One facing the scanner at range r returns about
``rho * A / r^2`` points (A / r^2 in square degrees, rho the scan's returns per square degree)
inside a slab whose face A it fills; a dark or wet span returns a few hundredths of that, on
its plane. Dust returns one ray in a few hundred per metre of beam, spread along the ray: in a
slab of thickness d it gives about ``extinction * d`` of a surface's count (a thousandth). A
return is solid when one of two upright slabs around it (thin across the lane: a side panel;
thin along it: a rear or front panel; an askew truck's panel stays inside either) holds at
least ``dust_share`` of a facing surface's count at its own range. A ratio of counts at the
return's own range: one threshold at every range and density. A slab long along the face keeps
the counts of a dark span above their noise where a cube of the same thickness would not.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.method_config import MethodConfig

CELL_SCALE = (1.0, 1.0, 2.0)  # a grid cell: dust_cell along, across, twice that in height
SLAB_LONG = 7  # cells along the face (0.35 m: dust within half of it of a crossing panel stays)
SLAB_THIN = 3  # cells through it (0.15 m: range noise and a panel's bulge fit in)
SLAB_HIGH = 9  # cells of height (0.9 m)
MAX_CELLS = 40_000_000  # the count grid's size; a larger box of points coarsens the cells


@dataclass(frozen=True)
class SolidReturns:
    """Which ROI returns lie on a surface, and how many were taken for dust."""

    solid: np.ndarray  # (N,) bool
    removed: int
    slab: tuple[float, float, float]  # m: the slab's long side, thickness and height

    def summary(self) -> dict[str, object]:
        return {"removed": self.removed, "slab": [round(v, 3) for v in self.slab]}


def _window_sum(counts: np.ndarray, width: int, axis: int) -> np.ndarray:
    """Sum over a centred window of ``width`` cells along ``axis`` (zeros outside)."""
    half = width // 2
    n = counts.shape[axis]
    c = np.cumsum(counts, axis=axis, dtype=np.int32)

    def part(a: int, b: int) -> tuple[slice, ...]:
        return tuple(slice(a, b) if k == axis else slice(None) for k in range(counts.ndim))

    out = np.empty_like(c)
    last = part(n - 1, n)
    if n > half:  # window's far end inside: c[i + half]; past the end: c[n - 1]
        out[part(0, n - half)] = c[part(half, n)]
        out[part(n - half, n)] = c[last]
    else:
        out[...] = c[last]
    if n > half + 1:  # the part before the window's near end
        out[part(half + 1, n)] -= c[part(0, n - half - 1)]
    return out


def solid_returns(
    ab: np.ndarray,
    z: np.ndarray,
    scanner: np.ndarray,
    returns_per_deg2: float,
    m: MethodConfig,
) -> SolidReturns:
    """The returns one of whose two upright slabs holds at least ``dust_share`` of what a
    surface facing the scanner at their range returns there (local frame: ab, z, scanner)."""
    n = ab.shape[0]
    if n == 0 or m.dust_share <= 0.0 or returns_per_deg2 <= 0.0:
        return SolidReturns(np.ones(n, dtype=bool), 0, (0.0, 0.0, 0.0))
    cols = (ab[:, 0], ab[:, 1], z)
    lo = [float(c.min()) for c in cols]
    extent = [float(c.max()) - c0 for c, c0 in zip(cols, lo, strict=True)]
    cells = [m.dust_cell * s for s in CELL_SCALE]
    volume = float(np.prod([e + c for e, c in zip(extent, cells, strict=True)]))
    grow = max(1.0, (volume / float(np.prod(cells)) / MAX_CELLS) ** (1.0 / 3.0))
    cells = [c * grow for c in cells]
    shape = [int(e / c) + 1 for e, c in zip(extent, cells, strict=True)]
    flat = np.zeros(n, dtype=np.int64)
    for col, c0, size, c in zip(cols, lo, shape, cells, strict=True):
        flat *= size
        flat += ((col - c0) * (1.0 / c)).astype(np.int64)
    counts = np.bincount(flat, minlength=int(np.prod(shape))).astype(np.int32).reshape(shape)
    upright = _window_sum(counts, SLAB_HIGH, 2)
    r2 = np.square(cols[0] - scanner[0])
    r2 += np.square(cols[1] - scanner[1])
    r2 += np.square(z - np.float32(scanner[2]))
    long, thin, high = SLAB_LONG * cells[0], SLAB_THIN * cells[0], SLAB_HIGH * cells[2]
    # count >= share * rho * (face area / r^2 in square degrees): no division or root per return
    need = m.dust_share * returns_per_deg2 * long * high * np.degrees(1.0) ** 2
    r2 = np.maximum(r2, long * high)
    side = _window_sum(_window_sum(upright, SLAB_LONG, 0), SLAB_THIN, 1)
    rear = _window_sum(_window_sum(upright, SLAB_THIN, 0), SLAB_LONG, 1)
    near = np.maximum(side, rear, out=side).ravel()[flat]  # the fuller of the two slabs
    solid = near * r2 >= need
    return SolidReturns(solid, int(n - np.count_nonzero(solid)), (long, thin, high))
