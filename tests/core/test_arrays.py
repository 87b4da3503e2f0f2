"""The array helpers give numpy's own answers bit for bit (the method's results must not move
when a step is made faster)."""

from __future__ import annotations

import numpy as np
import pytest

from core.arrays import column_means, median_below_zero, rows
from core.lines import _best_candidate, _scores


@pytest.mark.parametrize("n", [1, 2, 7, 1000, 170_001])
def test_column_means_are_numpys_mean_bit_for_bit(n: int) -> None:
    rng = np.random.default_rng(n)
    a = rng.normal(3.0, 40.0, (n, 2))
    np.testing.assert_array_equal(column_means(a), a.mean(axis=0))
    kept = rows(a, rng.random(n) < 0.6)
    if kept.shape[0]:
        np.testing.assert_array_equal(column_means(kept), kept.mean(axis=0))
    f = np.asfortranarray(np.column_stack([a, a[:, :1]]))  # another memory order
    np.testing.assert_array_equal(column_means(f), f.mean(axis=0))


def test_blocked_ransac_scores_are_the_whole_array_scores() -> None:
    """Scoring candidates a block at a time counts and sums what the (candidates, points)
    array did, for a candidate count that is not a multiple of the block."""
    rng = np.random.default_rng(4)
    pts = np.column_stack([rng.uniform(0, 12, 3000), rng.normal(0, 0.05, 3000)])
    centroids = pts[rng.integers(0, 3000, 203)] + rng.normal(0, 0.02, (203, 2))
    angle = rng.normal(np.pi / 2, 0.05, 203)
    normals = np.column_stack([np.cos(angle), np.sin(angle)])
    dist = np.abs(
        (pts[None, :, 0] - centroids[:, None, 0]) * normals[:, None, 0]
        + (pts[None, :, 1] - centroids[:, None, 1]) * normals[:, None, 1]
    )
    within = dist <= 0.04
    counts, spread = _scores(pts, centroids, normals, 0.04)
    np.testing.assert_array_equal(counts, np.count_nonzero(within, axis=1))
    np.testing.assert_array_equal(spread, (dist * within).sum(axis=1))
    # the first of the most inliers and the least spread, as a lexsort of all the scores picks;
    # each candidate three times over: exact ties, the first of them
    for c, nrm in ((centroids, normals), (np.repeat(centroids, 3, 0), np.repeat(normals, 3, 0))):
        count, sums = _scores(pts, c, nrm, 0.04)
        assert _best_candidate(pts, c, nrm, 0.04) == int(np.lexsort((sums, -count))[0])


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 10, 11, 1000, 1001])
def test_median_below_zero_is_numpys_median_sign(n: int) -> None:
    """Odd and even counts, half and half negative, ties at zero and a middle pair that sums
    to zero or just below it."""
    rng = np.random.default_rng(n)
    for shift in (-1.0, -0.01, 0.0, 0.01, 1.0):
        t = rng.normal(shift, 1.0, n)
        assert median_below_zero(t) == (np.median(t) < 0)
    for k in range(n + 1):  # k negative values
        t = np.concatenate([-rng.random(k) - 1e-3, rng.random(n - k)])
        assert median_below_zero(t) == (np.median(t) < 0)
    if n % 2 == 0:
        half = n // 2
        for a, b in ((-1.0, 1.0), (-1.0, 1.0 - 1e-16), (-0.5, 0.25), (-1e-300, 0.0)):
            t = np.concatenate([np.full(half, a) - rng.random(half) * (a != -1e-300), [b] * half])
            t[half - 1] = a
            assert median_below_zero(t) == (np.median(t) < 0)
    t = np.array([-1.0, np.nan, 2.0])[: max(1, min(n, 3))]
    assert median_below_zero(t) == (np.median(t) < 0)
