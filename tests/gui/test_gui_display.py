"""Display decimation: the view draws a budget, the method keeps every point."""

from __future__ import annotations

import numpy as np

from truckloc_gui.display import LiveCloud, stride_decimate
from truckloc_gui.view3d import DISPLAY_BUDGET


def test_stride_decimate_keeps_within_budget() -> None:
    for n in (0, 10, 399_999, 400_001, 12_000_000):
        kept = len(range(n)[stride_decimate(n, 400_000)])
        assert kept <= 400_000
        assert kept >= min(n, 200_000)


def test_live_cloud_fits_the_budget_and_favours_the_parking_area() -> None:
    rng = np.random.default_rng(0)
    live = LiveCloud(10_000, chunk_points=3_000, focus=(0.0, 10.0, 0.0, 10.0))
    batches = 100
    near_total = 0
    for i in range(batches):
        xyz = rng.uniform(-50.0, 50.0, (5_000, 3)).astype(np.float32)
        near_total += int(
            np.count_nonzero(
                (xyz[:, 0] >= 0) & (xyz[:, 0] <= 10) & (xyz[:, 1] >= 0) & (xyz[:, 1] <= 10)
            )
        )
        live.append(xyz, np.ones(5_000, np.float32), (i + 1) / batches)
    assert live.received == 500_000
    assert 5_000 <= live.count <= 11_000
    pts = live.all_points()
    near = (pts[:, 0] >= 0) & (pts[:, 0] <= 10) & (pts[:, 1] >= 0) & (pts[:, 1] <= 10)
    assert near.mean() > 0.5  # 1 % of the area holds most of what is drawn
    assert near.sum() <= near_total
    for k in range(live.chunks):
        buf, _ = live.buffers(k)
        assert buf.flags["C_CONTIGUOUS"] and buf.dtype == np.float32


def test_big_cloud_is_drawn_decimated(window) -> None:  # type: ignore[no-untyped-def]
    xyz = np.random.default_rng(1).uniform(-30, 30, (3_000_000, 3)).astype(np.float32)
    shown = window.view.set_cloud(xyz)
    assert shown <= DISPLAY_BUDGET
    assert len(window.view.displayed_points()) == shown
