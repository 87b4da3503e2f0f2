"""The 2-D line model and its RANSAC (paper section 2.D): direction from the covariance so a line
along either axis never degenerates, most inliers wins, every draw from a seeded rng."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.arrays import column_means, rows


@dataclass(frozen=True)
class LineModel:
    """A line through ``point`` along unit ``direction``; ``normal`` is direction turned +90 deg."""

    point: np.ndarray
    direction: np.ndarray

    @property
    def normal(self) -> np.ndarray:
        return np.array([-self.direction[1], self.direction[0]])

    @classmethod
    def from_estimate(cls, points: np.ndarray) -> LineModel:
        """Total least squares through (N, 2) points: the paper's eqs. 4-5 via the 2x2 eigenvector.

        The paper's closed form V = (Mxx - Myy - sqrt((Mxx - Myy)^2 + 4 Mxy^2), 2 Mxy) is the
        normal for the smallest eigenvalue; it vanishes for a line along X, eigh does not.
        """
        pts = np.asarray(points, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2:
            raise ValueError("a line needs at least two (x, y) points")
        centroid = column_means(pts)
        d = pts - centroid
        cov = d.T @ d
        _, vecs = np.linalg.eigh(cov)
        return cls(point=centroid, direction=vecs[:, 1] / np.linalg.norm(vecs[:, 1]))

    def residuals(self, points: np.ndarray) -> np.ndarray:
        """Signed distance of (N, 2) points from the line, positive on the ``normal`` side."""
        n = self.normal
        return np.asarray(points) @ n - float(self.point @ n)  # no (N, 2) temporary

    def along(self, points: np.ndarray, origin: np.ndarray | None = None) -> np.ndarray:
        """Coordinate of (N, 2) points along the direction, from ``origin`` (default ``point``)."""
        o = self.point if origin is None else origin
        return np.asarray(points) @ self.direction - float(np.asarray(o) @ self.direction)

    def at(self, t: float | np.ndarray, origin: np.ndarray | None = None) -> np.ndarray:
        o = self.point if origin is None else origin
        return o + np.multiply.outer(t, self.direction)

    def oriented(self, direction_hint: np.ndarray) -> LineModel:
        """The same line with its direction flipped, if needed, to agree with ``direction_hint``."""
        if float(self.direction @ direction_hint) < 0:
            return LineModel(self.point, -self.direction)
        return self

    def shifted(self, offset: float) -> LineModel:
        """The parallel line ``offset`` metres along ``normal``."""
        return LineModel(self.point + offset * self.normal, self.direction)


def intersect(a: LineModel, b: LineModel) -> np.ndarray | None:
    """Intersection point of two lines, or None when they are (nearly) parallel."""
    m = np.column_stack([a.direction, -b.direction])
    if abs(np.linalg.det(m)) < 1e-9:
        return None
    t = np.linalg.solve(m, b.point - a.point)
    return a.point + t[0] * a.direction


@dataclass(frozen=True)
class LineFit:
    """RANSAC result: the refitted line, inlier mask over the input, and its RMS."""

    model: LineModel
    inliers: np.ndarray
    n_inliers: int
    rms: float


def ransac_line(
    points: np.ndarray,
    *,
    iterations: int,
    tolerance: float,
    sample: int,
    rng: np.random.Generator,
    max_score_points: int = 3000,
) -> LineFit | None:
    """Fit a line by RANSAC: candidates from random ``sample``-point subsets, most inliers wins.

    Candidates are scored on at most ``max_score_points`` points (vectorised over all candidates),
    the winner is refitted on all its inliers. None when there are fewer than two points.
    """
    pts = np.asarray(points, dtype=np.float64)
    n = pts.shape[0]
    if n < 2:
        return None
    k = int(min(max(2, sample), n))
    score_pts = (
        pts if n <= max_score_points else pts[rng.choice(n, max_score_points, replace=False)]
    )
    idx = rng.integers(0, n, size=(iterations, k))
    groups = pts[idx]
    centroids = groups.mean(axis=1)
    d = groups - centroids[:, None, :]
    cov = np.einsum("nki,nkj->nij", d, d)
    _, vecs = np.linalg.eigh(cov)
    normals = vecs[:, :, 0]  # smallest eigenvalue: the line's normal
    best = _best_candidate(score_pts, centroids, normals, tolerance)
    model = LineModel(
        point=centroids[best], direction=np.array([normals[best, 1], -normals[best, 0]])
    )
    inliers = np.abs(model.residuals(pts)) <= tolerance
    for _ in range(2):
        if np.count_nonzero(inliers) < 2:
            break
        model = LineModel.from_estimate(rows(pts, inliers))
        inliers = np.abs(model.residuals(pts)) <= tolerance
    res = model.residuals(rows(pts, inliers)) if np.any(inliers) else np.zeros(1)
    return LineFit(
        model=model,
        inliers=inliers,
        n_inliers=int(np.count_nonzero(inliers)),
        rms=float(np.sqrt(np.mean(res**2))),
    )


SCORE_BLOCK = 16  # candidates scored at a time: their (block, points) arrays stay in the cache


def _best_candidate(
    pts: np.ndarray, centroids: np.ndarray, normals: np.ndarray, tolerance: float
) -> int:
    """The candidate line (centroid, normal) with the most inliers among ``pts``, of those the
    one with the least sum of inlier distances, of those the first: the sums are taken only
    for the candidates tied on the count."""
    counts = _scores(pts, centroids, normals, tolerance, spread=False)[0]
    tied = np.flatnonzero(counts == counts.max())
    if tied.size == 1:
        return int(tied[0])
    spread = _scores(pts, centroids[tied], normals[tied], tolerance, spread=True)[1]
    return int(tied[int(np.argmin(spread))])


def _scores(
    pts: np.ndarray,
    centroids: np.ndarray,
    normals: np.ndarray,
    tolerance: float,
    spread: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """Per candidate line (centroid, normal): its inliers among ``pts`` and (``spread``) the sum
    of their distances. |(x - cx) nx + (y - cy) ny| in place, a block of candidates at a time:
    the (candidates, points) temporaries cost more than the arithmetic, even in place."""
    n_cand, n_pts = centroids.shape[0], pts.shape[0]
    counts = np.empty(n_cand, dtype=np.intp)
    sums = np.zeros(n_cand)
    block = max(1, min(SCORE_BLOCK, n_cand))
    dist, dy = np.empty((block, n_pts)), np.empty((block, n_pts))
    within = np.empty((block, n_pts), dtype=bool)
    x, y = pts[None, :, 0], pts[None, :, 1]
    for start in range(0, n_cand, block):
        stop = min(start + block, n_cand)
        b = stop - start
        d, e, w = dist[:b], dy[:b], within[:b]
        np.subtract(x, centroids[start:stop, None, 0], out=d)
        d *= normals[start:stop, None, 0]
        np.subtract(y, centroids[start:stop, None, 1], out=e)
        e *= normals[start:stop, None, 1]
        d += e
        np.abs(d, out=d)
        np.less_equal(d, tolerance, out=w)
        counts[start:stop] = w.view(np.uint8).sum(axis=1, dtype=np.uint32)  # count_nonzero
        if spread:
            d *= w
            sums[start:stop] = d.sum(axis=1)
    return counts, sums
