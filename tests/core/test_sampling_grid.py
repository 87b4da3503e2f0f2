"""The inside grid's shortcuts give what the straightforward steps give: the frame's columns
laid out for speed hold the same numbers, a fill read only where needed is the full fill there,
and the clearance read at a few cells is the whole map's there."""

from __future__ import annotations

import numpy as np
import pytest
from sampling_clouds import Compartment
from scipy import ndimage

from core import sampling_surface
from core.sampling_surface import (
    CELL,
    EDGE_BAND,
    EDGE_BIN,
    EDGE_POINTS,
    EDGE_QUANTILE,
    CompartmentFrame,
    InsideGrid,
    _fill_nearest,
    clearance_at,
    inside_grid,
    panel_edges,
)


def test_to_lw_is_the_frame_formula_with_each_column_contiguous() -> None:
    rng = np.random.default_rng(1)
    frame = CompartmentFrame.from_corners(
        np.array([3.1, -1.2]), np.array([3.3, 1.2]), np.array([15.6, -0.9])
    )
    xyz = rng.uniform(-5.0, 20.0, (1000, 3)).astype(np.float32)
    lw = frame.to_lw(xyz[:, :2])
    inv = np.linalg.inv(np.column_stack([frame.el, frame.ew]))
    m = (inv * np.array([[frame.length], [frame.width]])).T.astype(np.float32)
    dx = xyz[:, 0] - np.float32(frame.c1[0])
    dy = xyz[:, 1] - np.float32(frame.c1[1])
    assert lw.dtype == np.float32 and lw.shape == (1000, 2)
    assert lw[:, 0].flags.contiguous and lw[:, 1].flags.contiguous
    np.testing.assert_array_equal(lw[:, 0], dx * m[0, 0] + dy * m[1, 0])
    np.testing.assert_array_equal(lw[:, 1], dx * m[0, 1] + dy * m[1, 1])
    np.testing.assert_allclose(frame.to_xy(lw), xyz[:, :2], atol=1e-4)


def test_a_fill_read_where_needed_is_the_full_fill_there() -> None:
    rng = np.random.default_rng(2)
    for fill in (0.02, 0.3, 0.9):
        values = rng.normal(size=(60, 23))
        valid = rng.random(values.shape) < fill
        need = rng.random(values.shape) < 0.4
        full = _fill_nearest(values, valid)
        part = _fill_nearest(values, valid, need)
        np.testing.assert_array_equal(part[need | valid], full[need | valid])
        np.testing.assert_array_equal(part[~need], values[~need])


def test_clearance_at_is_the_distance_map_in_metres() -> None:
    rng = np.random.default_rng(3)
    nl, nw = 80, 30
    zeros = np.zeros((nl, nw))
    for fill in (0.0, 0.005, 0.2):
        obstacle = rng.random((nl, nw)) < fill
        grid = InsideGrid(None, zeros, zeros, zeros, np.zeros((nl, nw, 2)), obstacle,  # type: ignore[arg-type]
                          np.zeros((0, 2)), np.zeros(0), np.zeros(0), zeros)  # fmt: skip
        i, j = rng.integers(0, nl, (4, 7)), rng.integers(0, nw, (4, 7))
        want = np.full((nl, nw), np.inf)
        if obstacle.any():
            want = ndimage.distance_transform_edt(~obstacle) * CELL
        np.testing.assert_array_equal(clearance_at(grid, i, j), want[i, j])


def _grid(cloud: np.ndarray, frame: CompartmentFrame) -> InsideGrid:
    grid = inside_grid(cloud, frame.to_lw(cloud[:, :2]), frame, z_min=1.2)
    assert grid is not None
    return grid


@pytest.mark.parametrize("band, trim", [(None, None), (None, -1.0), (-1.0, -1.0)])
def test_the_inside_grid_is_the_one_every_fill_made_in_full_gives(
    monkeypatch: pytest.MonkeyPatch, band: float | None, trim: float | None
) -> None:
    """Also when a step finds no grain (a band below zero) and keeps the last one everywhere."""
    if band is not None:
        monkeypatch.setattr(sampling_surface, "SURFACE_BAND", band)
    if trim is not None:
        monkeypatch.setattr(sampling_surface, "SURFACE_TRIM", trim)
    comp = Compartment(heap=0.4).add_grain(hole=(2.0, 3.0, 0.5, 1.5)).add_side_face()
    comp.add_box((1.0, 4.0, 2.3), (1.3, 4.5, 2.9))
    cloud = comp.cloud()
    frame = CompartmentFrame.from_corners(*comp.corners[:3])
    fast = _grid(cloud, frame)
    full = sampling_surface._fill_nearest
    monkeypatch.setattr(sampling_surface, "_fill_nearest", lambda v, ok, need=None: full(v, ok))
    slow = _grid(cloud, frame)
    for name in ("ground", "surf_sum", "surf_n", "surf_lw", "obstacle", "obstacle_lw",
                 "obstacle_h", "obstacle_z", "returns"):  # fmt: skip
        np.testing.assert_array_equal(getattr(fast, name), getattr(slow, name), err_msg=name)
    if trim is not None:
        assert not fast.surf_n.any()  # the step that finds no grain was taken


def _panel_edges_by_lexsort(z: np.ndarray, lw: np.ndarray, length: float) -> tuple[float, float]:
    on = (lw[:, 1] >= EDGE_BAND[0]) & (lw[:, 1] <= EDGE_BAND[1])
    on &= (lw[:, 0] >= 0.1 * length) & (lw[:, 0] <= 0.9 * length)
    face = np.flatnonzero(on)
    face = face[:: max(1, face.size // EDGE_POINTS)]
    b = ((lw[face, 0] - 0.1 * length) // EDGE_BIN).astype(np.int64)
    zf = z[face].astype(np.float64)
    order = np.lexsort((zf, b))
    b, zf = b[order], zf[order]
    starts = np.flatnonzero(np.r_[True, b[1:] != b[:-1]])
    counts = np.diff(np.r_[starts, b.size])
    full = counts >= 10
    low = starts[full] + (EDGE_QUANTILE * counts[full]).astype(np.int64)
    high = starts[full] + ((1.0 - EDGE_QUANTILE) * counts[full]).astype(np.int64)
    return float(np.median(zf[low])), float(np.median(zf[high]))


def test_panel_edges_are_the_quantiles_a_lexsort_gives() -> None:
    rng = np.random.default_rng(4)
    frame = CompartmentFrame.from_corners(
        np.array([0.0, 0.0]), np.array([2.4, 0.0]), np.array([0.0, 9.0])
    )
    for n, step in ((3000, 0.0), (60000, 0.0), (60000, 0.01)):
        xy = rng.uniform([-0.1, -0.5], [0.1, 9.5], (n, 2)).astype(np.float32)
        z = rng.uniform(1.0, 2.6, n).astype(np.float32)
        if step:
            z = (np.round(z / step) * step).astype(np.float32)  # many equal heights
        lw = frame.to_lw(xy)
        assert panel_edges(z, lw, frame) == _panel_edges_by_lexsort(z, lw, frame.length)
