"""core.grid_ops gives what the scipy.ndimage calls it replaces give, on random grids of the
inside grid's sizes and sparser and denser ones (ties in the nearest cell included)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from core import grid_ops

SHAPES = [(1, 1), (1, 7), (9, 1), (13, 6), (40, 17), (254, 46)]
FILLS = [0.01, 0.1, 0.5, 0.9]


def _grids(seed: int):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    for shape in SHAPES:
        for fill in FILLS:
            yield rng.random(shape) < fill, rng


@pytest.mark.parametrize("size", [1, 2, 5])
def test_box_sum_is_the_uniform_filter_times_its_area(size: int) -> None:
    for mask, rng in _grids(1):
        counts = mask * rng.integers(0, 9, mask.shape)
        want = ndimage.uniform_filter(counts.astype(np.float64), size=size, mode="constant")
        got = grid_ops.box_sum(counts, size)
        assert got.dtype == counts.dtype
        np.testing.assert_allclose(got, want * size * size, atol=1e-9)


@pytest.mark.parametrize("size", [1, 2, 3, 10])
def test_max_filter_is_the_maximum_filter(size: int) -> None:
    for mask, _ in _grids(2):
        want = ndimage.maximum_filter(mask, size=size, mode="constant")
        np.testing.assert_array_equal(grid_ops.max_filter(mask, size), want)


@pytest.mark.parametrize("iterations", [1, 3, 10])
def test_dilate_cross_is_the_binary_dilation(iterations: int) -> None:
    for mask, _ in _grids(3):
        want = ndimage.binary_dilation(mask, iterations=iterations)
        np.testing.assert_array_equal(grid_ops.dilate_cross(mask, iterations), want)


@pytest.mark.parametrize("run", [1, 2, 4, 5])
def test_open_runs_is_the_binary_opening(run: int) -> None:
    rng = np.random.default_rng(4)
    for n in (1, 3, 20, 300):
        for fill in (0.2, 0.6, 0.9, 1.0):
            mask = rng.random(n) < fill
            want = ndimage.binary_opening(mask, structure=np.ones(run, dtype=bool))
            np.testing.assert_array_equal(grid_ops.open_runs(mask, run), want)


def _in_a_corner(seed: int):  # type: ignore[no-untyped-def]
    """Masks whose True cells fill a small box of a big grid."""
    rng = np.random.default_rng(seed)
    for r0, c0, h, w in ((0, 0, 5, 4), (100, 20, 30, 9), (249, 41, 5, 5), (7, 0, 1, 46)):
        mask = np.zeros((254, 46), dtype=bool)
        mask[r0 : r0 + h, c0 : c0 + w] = rng.random((h, w)) < 0.5
        mask[r0, c0] = True
        yield mask, rng


def test_min_filter_weighted_is_the_grey_erosion() -> None:
    k = 3
    off = np.arange(-k, k + 1) * 0.1
    dist = np.hypot(*np.meshgrid(off, off, indexing="ij"))
    footprint = dist <= 0.3
    for mask, rng in _grids(6):
        values = np.where(mask, np.inf, rng.normal(0.0, 1.0, mask.shape))
        want = ndimage.grey_erosion(
            values, footprint=footprint, structure=-0.6 * dist, mode="nearest"
        )
        got = grid_ops.min_filter_weighted(values, footprint, -0.6 * dist)
        np.testing.assert_array_equal(got, want)


def test_nearest_valid_and_distance_are_the_distance_transforms() -> None:
    rng = np.random.default_rng(7)
    grids = [mask for mask, _ in _grids(7)]
    regular = np.zeros((30, 12), dtype=bool)
    regular[::4, ::3] = True  # many cells equally near two or four valid ones
    grids += [regular, np.eye(20, 9, dtype=bool), rng.random((254, 46)) < 0.002]
    for valid in grids:
        if not valid.any():
            continue
        dist, (ii, jj) = ndimage.distance_transform_edt(~valid, return_indices=True)
        got_i, got_j = grid_ops.nearest_valid(valid)
        np.testing.assert_array_equal(got_i, ii)
        np.testing.assert_array_equal(got_j, jj)
        np.testing.assert_array_equal(grid_ops.distance_to(valid), dist)


def test_nearest_valid_and_distance_at_some_cells_are_the_whole_grids_there() -> None:
    rng = np.random.default_rng(8)
    regular = np.zeros((30, 12), dtype=bool)
    regular[::4, ::3] = True
    for valid in [mask for mask, _ in _grids(8)] + [regular]:
        if not valid.any():
            continue
        dist, (ii, jj) = ndimage.distance_transform_edt(~valid, return_indices=True)
        ci = rng.integers(0, valid.shape[0], 50)
        cj = rng.integers(0, valid.shape[1], 50)
        got_i, got_j = grid_ops.nearest_valid_at(valid, ci, cj)
        np.testing.assert_array_equal(got_i, ii[ci, cj])
        np.testing.assert_array_equal(got_j, jj[ci, cj])
        shaped = grid_ops.distance_at(valid, ci.reshape(5, 10), cj.reshape(5, 10))
        np.testing.assert_array_equal(shaped, dist[ci, cj].reshape(5, 10))


@pytest.mark.parametrize("dense", [True, False])
def test_block_counts_are_the_points_in_the_27_voxels_around(
    monkeypatch: pytest.MonkeyPatch, dense: bool
) -> None:
    if not dense:
        monkeypatch.setattr(grid_ops, "_DENSE_VOXELS", 0)
    rng = np.random.default_rng(9)
    for n, extent in ((1, 3), (50, 4), (400, 12), (300, 200)):
        v = rng.integers(-extent, extent, (n, 3)) + rng.integers(-50, 50, 3)
        near = (np.abs(v[:, None, :] - v[None, :, :]) <= 1).all(axis=2)
        np.testing.assert_array_equal(grid_ops.block_counts(v), near.sum(axis=1))


def test_min_filter_weighted_with_an_unmirrored_footprint_is_the_grey_erosion() -> None:
    rng = np.random.default_rng(10)
    for footprint, structure in (
        (rng.random((5, 5)) < 0.6, rng.normal(size=(5, 5))),  # no symmetry
        (np.ones((4, 3), dtype=bool), np.zeros((4, 3))),  # even: no centre row
        (np.ones((3, 3), dtype=bool), np.array([[0.0, 1, 0], [1, 0, 1], [0, 1, 0.5]])),
    ):
        footprint[footprint.shape[0] // 2, footprint.shape[1] // 2] = True
        for mask, rng2 in _grids(11):
            values = np.where(mask, np.inf, rng2.normal(0.0, 1.0, mask.shape))
            want = ndimage.grey_erosion(
                values, footprint=footprint, structure=structure, mode="nearest"
            )
            got = grid_ops.min_filter_weighted(values, footprint, structure)
            np.testing.assert_array_equal(got, want)


def _patch_spans(mask: np.ndarray) -> np.ndarray:
    labels, n = ndimage.label(mask, structure=np.ones((3, 3), dtype=bool))
    want = np.zeros(n + 1, dtype=np.int64)
    for k, box in enumerate(ndimage.find_objects(labels), start=1):
        want[k] = max(box[0].stop - box[0].start, box[1].stop - box[1].start)
    return want[labels]


def test_layer_patch_spans_are_each_layers_labelled_patches_boxes() -> None:
    rng = np.random.default_rng(12)
    masks = [mask for mask, _ in list(_grids(12)) + list(_in_a_corner(12))]
    for shape in {m.shape for m in masks}:
        layers = np.stack([m for m in masks if m.shape == shape] + [np.zeros(shape, bool)])
        layers = layers[rng.permutation(len(layers))]
        b, i, j = np.nonzero(layers)
        want = np.stack([_patch_spans(m) for m in layers])[b, i, j]
        shuffle = rng.permutation(b.size)
        got = grid_ops.layer_patch_spans(b[shuffle], i[shuffle], j[shuffle])
        np.testing.assert_array_equal(got, want[shuffle])
    assert grid_ops.layer_patch_spans(*np.zeros((3, 0), dtype=np.int64)).size == 0


def test_patch_cells_are_the_labelled_patches_sizes() -> None:
    for mask, _ in list(_grids(13)) + list(_in_a_corner(13)):
        label, _n = ndimage.label(mask, structure=np.ones((3, 3)))
        sizes = np.bincount(label.ravel())
        want = np.where(mask, sizes[label], 0)
        got_label, got_cells = grid_ops.patch_cells(mask)
        np.testing.assert_array_equal(got_cells, want)
        pairs = np.unique(np.column_stack([label[mask], got_label[mask]]), axis=0)
        assert len(pairs) == len(np.unique(pairs[:, 0])) == len(np.unique(pairs[:, 1]))
        assert (got_label[~mask] == -1).all()


def test_joined_to_is_membership_of_a_seeded_3d_label() -> None:
    rng = np.random.default_rng(14)
    for n, span, fill in ((1, 3, 0.5), (40, 6, 0.1), (300, 9, 0.3), (2000, 30, 0.05)):
        v = rng.integers(0, span, size=(n, 3)) - span // 2  # negative voxels too
        seed = rng.random(n) < fill
        occupied = np.zeros((span, span, span), dtype=bool)
        occupied[tuple((v + span // 2).T)] = True
        label, _n = ndimage.label(occupied, structure=np.ones((3, 3, 3)))
        at = label[tuple((v + span // 2).T)]
        want = np.isin(at, at[seed])
        np.testing.assert_array_equal(grid_ops.joined_to(v, seed), want)
    assert grid_ops.joined_to(np.zeros((0, 3), dtype=np.int64), np.zeros(0, bool)).size == 0
