"""The few image operations the inside grid needs, in numpy: importing scipy.ndimage took about
0.2 s of every ``truckloc locate``, longer than the method. Each gives what the scipy.ndimage
call it replaces gives (tests/core/test_grid_ops.py compares them), ties broken the same way."""

from __future__ import annotations

import numpy as np

_CHUNK = 1 << 21  # elements of the (rows, nw, nw) distance block made at once
_DENSE_VOXELS = 1 << 23  # block_counts counts in a dense box of voxels up to this size


def box_sum(values: np.ndarray, size: int) -> np.ndarray:
    """Sum over the size x size window centred on each cell (zero outside), exact for integers:
    ``uniform_filter(values, size, mode="constant") * size**2`` without its rounding."""
    lo = size // 2
    nl, nw = values.shape
    pad = np.zeros((nl + size, nw + size), dtype=values.dtype)
    pad[lo + 1 : lo + 1 + nl, lo + 1 : lo + 1 + nw] = values
    c = pad.cumsum(axis=0).cumsum(axis=1)
    return c[size:, size:] - c[:-size, size:] - c[size:, :-size] + c[:-size, :-size]


def max_filter(mask: np.ndarray, size: int) -> np.ndarray:
    """``maximum_filter(mask, size=size, mode="constant")`` of a boolean grid: True where a True
    cell lies in the size x size window (rows and columns ``i - size // 2`` to
    ``i - size // 2 + size - 1``)."""
    out = mask
    for axis in (0, 1):
        n = out.shape[axis]
        c = np.concatenate(
            [np.zeros_like(out.take([0], axis=axis), dtype=np.int64), out.cumsum(axis=axis)],
            axis=axis,
        )
        start = np.clip(np.arange(n) - size // 2, 0, n)
        stop = np.clip(np.arange(n) - size // 2 + size, 0, n)
        out = (c.take(stop, axis=axis) - c.take(start, axis=axis)) > 0
    return out


def dilate_cross(mask: np.ndarray, iterations: int) -> np.ndarray:
    """``binary_dilation(mask, iterations=iterations)`` with the default cross: every cell within
    ``iterations`` steps up, down, left or right of a True cell."""
    out = mask.copy()
    for _ in range(iterations):
        grown = out.copy()
        grown[1:] |= out[:-1]
        grown[:-1] |= out[1:]
        grown[:, 1:] |= out[:, :-1]
        grown[:, :-1] |= out[:, 1:]
        if np.array_equal(grown, out):
            break
        out = grown
    return out


def open_runs(mask: np.ndarray, run: int) -> np.ndarray:
    """``binary_opening(mask, structure=np.ones(run))`` of a 1-D mask: its runs of True that are
    at least ``run`` long, the shorter ones dropped."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    starts, stops = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    keep = (stops - starts) >= run
    out = np.zeros(mask.shape, dtype=bool)
    delta = np.zeros(mask.shape[0] + 1, dtype=np.int64)
    np.add.at(delta, starts[keep], 1)
    np.add.at(delta, stops[keep], -1)
    out[:] = np.cumsum(delta[:-1]) > 0
    return out


def layer_patch_spans(b: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Per True cell of a stack of boolean grids, given as distinct (layer, row, column) triples,
    the larger bounding-box side in cells of its 8-connected patch in its layer (``label`` with
    a 3 x 3 structure and ``find_objects``, layer by layer). Over the cells alone, all layers at
    once: a layer of a big grid holds few."""
    b, i, j = (np.asarray(a, dtype=np.int64) for a in (b, i, j))
    n = b.size
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    nl, nw = int(i.max()) + 3, int(j.max()) + 3  # a margin: no neighbour wraps round
    key = (b * nl + i + 1) * nw + j + 1
    label = connected_labels(key, [di * nw + dj for di, dj in _HALF_8])
    lo_i, hi_i = np.full(n, np.iinfo(np.int64).max), np.full(n, -1)
    lo_j, hi_j = np.full(n, np.iinfo(np.int64).max), np.full(n, -1)
    np.minimum.at(lo_i, label, i)
    np.maximum.at(hi_i, label, i)
    np.minimum.at(lo_j, label, j)
    np.maximum.at(hi_j, label, j)
    span = np.maximum(hi_i - lo_i, hi_j - lo_j) + 1
    return span[label]


_HALF_8 = ((0, 1), (1, -1), (1, 0), (1, 1))  # each 8-neighbour pair once


def connected_labels(key: np.ndarray, offsets: list[int]) -> np.ndarray:
    """Per distinct integer key, the least index of the keys joined to it by chains of keys
    ``offset`` apart (a cell's or a voxel's neighbours, encoded with a margin so none wraps
    round): connected components over the occupied cells alone."""
    n = key.size
    order = np.argsort(key, kind="stable")
    sorted_key = key[order]
    us, vs = [], []
    for off in offsets:
        other = sorted_key + off
        at = np.minimum(np.searchsorted(sorted_key, other), n - 1)
        hit = sorted_key[at] == other
        us.append(order[hit])
        vs.append(order[at[hit]])
    return _joined_labels(n, np.concatenate(us), np.concatenate(vs))


def _joined_labels(n: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Per node of a graph with edges (u, v), the least node of its component: each round hooks
    every edge's larger root under its smaller and flattens the trees (a few rounds)."""
    label = np.arange(n)
    while True:
        ru, rv = label[u], label[v]
        apart = ru != rv
        if not apart.any():
            return label
        u, v, ru, rv = u[apart], v[apart], ru[apart], rv[apart]
        np.minimum.at(label, np.maximum(ru, rv), np.minimum(ru, rv))  # roots only: no cycle
        while True:
            up = label[label]
            if np.array_equal(up, label):
                break
            label = up


def patch_cells(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per cell of a boolean grid, its 8-connected patch of True (``label`` with a 3 x 3
    structure): the patch's least flat cell index (-1 where False) and its cells (0 there)."""
    nl, nw = mask.shape
    cell = np.arange(nl * nw).reshape(nl, nw)
    us, vs = [], []
    for di, dj in _HALF_8:  # each neighbour pair once, by shifted views of the grid
        a = (slice(0, nl - di), slice(max(0, -dj), nw - max(0, dj)))
        b = (slice(di, nl), slice(max(0, dj), nw - max(0, -dj)))
        both = mask[a] & mask[b]
        us.append(cell[a][both])
        vs.append(cell[b][both])
    label = _joined_labels(nl * nw, np.concatenate(us), np.concatenate(vs))
    size = np.bincount(label[mask.reshape(-1)], minlength=nl * nw)
    label = label.reshape(nl, nw)
    return np.where(mask, label, -1), np.where(mask, size[label], 0)


def joined_to(v: np.ndarray, seed: np.ndarray) -> np.ndarray:
    """Per point of integer voxels (P, 3), whether its voxel is joined to a voxel holding a
    ``seed`` point by a chain of occupied voxels touching face, edge or corner."""
    if v.shape[0] == 0 or not seed.any():
        return np.zeros(v.shape[0], dtype=bool)
    key, span = _voxel_keys(v)
    uniq, inverse = np.unique(key, return_inverse=True)
    offsets = [(di * span[1] + dj) * span[2] + dk
               for di in (-1, 0, 1) for dj in (-1, 0, 1) for dk in (-1, 0, 1)
               if (di, dj, dk) > (0, 0, 0)]  # fmt: skip
    label = connected_labels(uniq, offsets)
    seeded = np.zeros(uniq.size, dtype=bool)
    seeded[label[inverse[seed]]] = True
    return seeded[label[inverse]]


def min_filter_weighted(
    values: np.ndarray, footprint: np.ndarray, structure: np.ndarray
) -> np.ndarray:
    """``grey_erosion(values, footprint=footprint, structure=structure, mode="nearest")``: per
    cell the least of ``values - structure`` over the footprint centred on it, edges extended."""
    ki, kj = footprint.shape[0] // 2, footprint.shape[1] // 2
    nl, nw = values.shape
    pad = np.pad(values, ((ki, footprint.shape[0] - 1 - ki), (kj, footprint.shape[1] - 1 - kj)),
                 mode="edge")  # fmt: skip
    if _mirrored(footprint, structure):
        return _min_filter_mirrored(pad, footprint, structure, nl, nw)
    out = np.full(values.shape, np.inf, dtype=np.float64)
    for a, b in zip(*np.nonzero(footprint), strict=True):
        np.minimum(out, pad[a : a + nl, b : b + nw] - structure[a, b], out=out)
    return out


def _mirrored(footprint: np.ndarray, structure: np.ndarray) -> bool:
    """Whether the footprint and the structure on it are the same flipped up-down or left-right
    (a disc and a cone are), exactly."""
    if footprint.shape[0] % 2 == 0 or footprint.shape[1] % 2 == 0:
        return False
    s = np.where(footprint, structure, 0.0)
    return bool(
        np.array_equal(footprint, footprint[::-1]) and np.array_equal(footprint, footprint[:, ::-1])
        and np.array_equal(s, s[::-1]) and np.array_equal(s, s[:, ::-1])
    )  # fmt: skip


def _min_filter_mirrored(
    pad: np.ndarray, footprint: np.ndarray, structure: np.ndarray, nl: int, nw: int
) -> np.ndarray:
    """min_filter_weighted for a mirrored footprint: the four offsets (+-a, +-b) share one
    structure value, so their values' least less it is each one's less it, least (rounding
    keeps order): a quarter of the subtractions and the mins of two columns made once."""
    ki, kj = footprint.shape[0] // 2, footprint.shape[1] // 2
    pairs = [pad[:, kj : kj + nw]]
    for b in range(1, kj + 1):
        pairs.append(np.minimum(pad[:, kj + b : kj + b + nw], pad[:, kj - b : kj - b + nw]))
    out = np.full((nl, nw), np.inf, dtype=np.float64)
    for a in range(ki + 1):
        for b in range(kj + 1):
            if not footprint[ki + a, kj + b]:
                continue
            col = pairs[b]
            q = col[ki + a : ki + a + nl]
            if a:
                q = np.minimum(q, col[ki - a : ki - a + nl])
            np.minimum(out, q - structure[ki + a, kj + b], out=out)
    return out


def _column_nearest(valid: np.ndarray, dtype: type = np.int64) -> tuple[np.ndarray, np.ndarray]:
    """Per cell, the nearest valid row in its own column (the lower one of two equally near)
    and its squared distance; a column with no valid cell gets a distance farther than any
    across the grid (int32 only where that plus a squared column distance fits)."""
    nl, nw = valid.shape
    rows = np.arange(nl)[:, None]
    before = np.maximum.accumulate(np.where(valid, rows, -1), axis=0)
    after = np.minimum.accumulate(np.where(valid, rows, nl)[::-1], axis=0)[::-1]
    use_before = (before >= 0) & ((after >= nl) | (rows - before <= after - rows))
    col_row = np.where(use_before, before, after)
    far = nl * nl + nw * nw  # more than any (row, column) distance squared on the grid
    if far + nw * nw >= 2**31:
        dtype = np.int64
    di = (col_row - rows).astype(dtype)
    return col_row, np.where(col_row < nl, di * di, dtype(far))


def _nearest_at(
    col_row: np.ndarray, di2: np.ndarray, ci: np.ndarray, cj: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Row and column of the nearest valid cell to the cells (ci, cj), from _column_nearest:
    the least key (squared distance over the column, the column in the low bits) is argmin's
    choice, the lowest of equally near columns; int32 keys where they fit (3x faster)."""
    nl, nw = di2.shape
    bits = max(1, int(nw - 1).bit_length())
    far = nl * nl + nw * nw  # _column_nearest's distance for a column with no valid cell
    dtype = np.int32 if ((far + nw * nw) << bits) + nw < 2**31 else np.int64
    j = np.arange(nw, dtype=dtype)
    d2 = di2.astype(dtype, copy=False)
    best = np.empty(ci.size, dtype=np.int64)
    step = max(1, _CHUNK // max(nw, 1))
    for k0 in range(0, ci.size, step):
        a, b = ci[k0 : k0 + step], cj[k0 : k0 + step].astype(dtype)
        dj = b[:, None] - j[None, :]
        key = ((d2[a] + dj * dj) << bits) + j
        best[k0 : k0 + step] = key.min(axis=1) & ((1 << bits) - 1)
    return col_row[ci, best], best


def nearest_valid_at(
    valid: np.ndarray, ci: np.ndarray, cj: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``nearest_valid(valid)`` read at the cells (ci, cj) only, the same cells chosen, for a
    caller that reads a few of them. Needs a valid cell."""
    ci, cj = np.asarray(ci, dtype=np.int64), np.asarray(cj, dtype=np.int64)
    col_row, di2 = _column_nearest(valid)
    return _nearest_at(col_row, di2, ci.reshape(-1), cj.reshape(-1))


def nearest_valid(valid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Row and column of the nearest valid cell to each cell (Euclidean, in cells), as
    ``distance_transform_edt(~valid, return_indices=True)`` gives them: of equally near cells
    the one in the lowest column, and in it the lowest row. Needs a valid cell."""
    nl, nw = valid.shape
    col_row, di2 = _column_nearest(valid)
    fi, fj = np.nonzero(~valid)
    if 4 * fi.size < valid.size:  # mostly valid: only the cells to fill, a valid one is its own
        ii = np.broadcast_to(np.arange(nl)[:, None], (nl, nw)).copy()
        jj = np.broadcast_to(np.arange(nw), (nl, nw)).copy()
        ii[fi, fj], jj[fi, fj] = _nearest_at(col_row, di2, fi, fj)
        return ii, jj
    # each squared distance shifted up with its column in the low bits: the least key is the
    # least distance in the lowest column (argmin's choice), and a min over the leading axis
    # of (column, row, column) blocks is several times faster than an argmin
    bits = max(1, int(nw - 1).bit_length())
    dtype = np.int32 if (nl * nl + 2 * nw * nw) << bits < 2**31 else np.int64
    j = np.arange(nw, dtype=dtype)
    key_t = (np.ascontiguousarray(di2.T, dtype=dtype) << bits) + j[:, None]  # (j', row)
    dj2 = ((j[:, None] - j[None, :]) ** 2) << bits  # (j', j)
    key = np.empty((nl, nw), dtype=dtype)
    step = max(1, _CHUNK // max(nw * nw, 1))
    for r0 in range(0, nl, step):
        r = slice(r0, min(nl, r0 + step))
        np.min(key_t[:, r, None] + dj2[:, None, :], axis=0, out=key[r])
    jj = (key & ((1 << bits) - 1)).astype(np.int64)
    return np.take_along_axis(col_row, jj, axis=1), jj


def distance_at(features: np.ndarray, ci: np.ndarray, cj: np.ndarray) -> np.ndarray:
    """``distance_to(features)`` read at the cells (ci, cj) only (any shape), the same values,
    for a caller that reads a few cells. Needs a True cell."""
    ci, cj = np.asarray(ci, dtype=np.int64), np.asarray(cj, dtype=np.int64)
    _, di2 = _column_nearest(features)
    j = np.arange(di2.shape[1])
    a, b = ci.reshape(-1), cj.reshape(-1)
    d2 = np.empty(a.size, dtype=di2.dtype)
    step = max(1, _CHUNK // max(j.size, 1))
    for k0 in range(0, a.size, step):
        dj = b[k0 : k0 + step, None] - j[None, :]
        np.min(di2[a[k0 : k0 + step]] + dj * dj, axis=1, out=d2[k0 : k0 + step])
    return np.sqrt(d2.astype(np.float64)).reshape(ci.shape)


def distance_to(features: np.ndarray) -> np.ndarray:
    """Per cell, the Euclidean distance in cells to the nearest True cell of ``features``
    (``distance_transform_edt(~features)``). Needs a True cell."""
    nl, nw = features.shape
    if 4 * (features.size - np.count_nonzero(features)) < features.size:
        ii, jj = nearest_valid(features)  # only the few cells to fill
        di = (ii - np.arange(nl)[:, None]).astype(np.float64)
        dj = (jj - np.arange(nw)[None, :]).astype(np.float64)
        return np.sqrt(di * di + dj * dj)
    # the least squared distance over the columns, not which column: a min over the leading
    # axis of (column, row, column) blocks is several times faster than an argmin
    _, di2 = _column_nearest(features, np.int32)
    j = np.arange(nw, dtype=di2.dtype)
    dj2 = (j[:, None] - j[None, :]) ** 2  # (j', j)
    d2t = np.ascontiguousarray(di2.T)  # (j', row)
    d2 = np.empty((nl, nw), dtype=di2.dtype)
    step = max(1, _CHUNK // max(nw * nw, 1))
    for r0 in range(0, nl, step):
        r = slice(r0, min(nl, r0 + step))
        np.min(d2t[:, r, None] + dj2[:, None, :], axis=0, out=d2[r])
    return np.sqrt(d2.astype(np.float64))


def _voxel_keys(v: np.ndarray) -> tuple[np.ndarray, list[int]]:
    """Integer voxels (P, 3) as one key each, with a margin of one voxel round (a neighbour's key
    is the key plus an offset, none wrapping), and the box's span per axis."""
    cols = [v[:, c] - (v[:, c].min() - 1) for c in range(3)]  # column by column: a reduction
    span = [int(c.max()) + 2 for c in cols]  # over a narrow array's rows is slow
    return (cols[0] * span[1] + cols[1]) * span[2] + cols[2], span


def block_counts(v: np.ndarray) -> np.ndarray:
    """Per point of integer voxels (P, 3), the points in the 3 x 3 x 3 voxels around its own,
    itself included: summed along each axis in turn over a dense box of the voxels (three
    lookups a point), or by 27 searches in the sorted voxels when the box would be too big."""
    key, span = _voxel_keys(v)
    if span[0] * span[1] * span[2] <= _DENSE_VOXELS:
        uniq, counts = np.unique(key, return_counts=True)
        dtype = np.int16 if len(key) < 2**15 else np.int32  # no sum exceeds the points
        c = np.zeros(span[0] * span[1] * span[2], dtype=dtype)
        c[uniq] = counts
        s = np.empty_like(c)
        for step in (1, span[2]):  # a neighbour one voxel along the axis, then the next
            s[:] = c
            s[step:] += c[:-step]
            s[:-step] += c[step:]
            c, s = s, c
        step = span[1] * span[2]
        return c[key - step].astype(np.int64) + c[key] + c[key + step]
    uniq, inverse, counts = np.unique(key, return_inverse=True, return_counts=True)
    total = np.zeros(len(uniq), dtype=np.int64)
    for di in (-1, 0, 1):  # the 27 voxels of the block, not scan points
        for dj in (-1, 0, 1):
            for dk in (-1, 0, 1):
                other = uniq + (di * span[1] + dj) * span[2] + dk
                at = np.minimum(np.searchsorted(uniq, other), len(uniq) - 1)
                total += np.where(uniq[at] == other, counts[at], 0)
    return total[inverse]
