"""Sampling points (paper section 2.D, last step): the compartment outline shrunk by the margin,
random points inside it, drawn from a seed that is always reported so a plan can be audited."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SamplingPlan:
    """Points (K, 2) site frame inside ``safe_zone`` (4, 2), and the seed that drew them."""

    points: np.ndarray
    safe_zone: np.ndarray
    seed: int | None


def shrink_parallelogram(c1: np.ndarray, c2: np.ndarray, c3: np.ndarray, margin: float):
    """The outline c1-c2-c4-c3 (c4 = c2 + c3 - c1) with every edge moved ``margin`` inward.

    Returns (origin, edge_u, edge_v) of the inner parallelogram, or None when nothing is left.
    """
    u = np.asarray(c2, dtype=np.float64) - c1
    v = np.asarray(c3, dtype=np.float64) - c1
    area = abs(u[0] * v[1] - u[1] * v[0])
    lu, lv = np.linalg.norm(u), np.linalg.norm(v)
    if area < 1e-9:
        return None
    # distance between the two edges parallel to u is area / |u|; moving both by margin along v
    du = margin * lu / area  # fraction of v to step in from each u-edge (they are area/|u| apart)
    dv = margin * lv / area  # fraction of u to step in from each v-edge
    if 2 * du >= 1 or 2 * dv >= 1:
        return None
    origin = c1 + dv * u + du * v
    return origin, u * (1 - 2 * dv), v * (1 - 2 * du)


def draw_sampling_points(
    c1: np.ndarray,
    c2: np.ndarray,
    c3: np.ndarray,
    *,
    margin: float,
    count: int,
    seed: int | None,
    rng: np.random.Generator | None = None,
) -> SamplingPlan | None:
    """``count`` uniform random points inside the shrunk outline; None if the margin eats it."""
    inner = shrink_parallelogram(c1, c2, c3, margin)
    if inner is None:
        return None
    origin, eu, ev = inner
    used_seed: int | None = seed
    if rng is None:
        if used_seed is None:
            used_seed = int(np.random.SeedSequence().entropy % (2**63))
        rng = np.random.default_rng(used_seed)
    else:
        used_seed = None
    st = rng.random((count, 2))
    pts = origin + st[:, :1] * eu + st[:, 1:] * ev
    zone = np.array([origin, origin + eu, origin + eu + ev, origin + ev])
    return SamplingPlan(points=pts, safe_zone=zone, seed=used_seed)
