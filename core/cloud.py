"""The scan as the method sees it: one ``Cloud`` of finite scanner-frame float32 points with
pinned field dtypes, so the method never sees a NaN whatever file or device it came from."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from core.errors import ScanError
from core.scan_messages import M_FIELD_LENGTH, M_NO_XYZ, M_POINTS_SHAPE, M_POINTS_TYPE

# Field names as other tools write them -> the Cloud's names, and the Cloud's dtypes.
FIELD_ALIASES: dict[str, str] = {
    "intensity": "intensity",
    "i": "intensity",
    "reflectivity": "intensity",
    "ring": "ring",
    "laser_id": "ring",
    "time": "time",
    "t": "time",
    "timestamp": "time",
    "gps_time": "time",
}
FIELD_DTYPES: dict[str, np.dtype] = {
    "intensity": np.dtype(np.float32),
    "ring": np.dtype(np.uint16),
    "time": np.dtype(np.float64),
}


@dataclass(frozen=True)
class Cloud:
    """One scan: (N, 3) float32 finite scanner-frame points, with optional per-point fields."""

    xyz: np.ndarray
    fields: dict[str, np.ndarray] = field(default_factory=dict)
    dropped_nonfinite: int = 0
    source: str | None = None
    metadata: dict[str, Any] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.xyz.shape[0])


def make_cloud(
    xyz: np.ndarray,
    fields: dict[str, np.ndarray] | None = None,
    *,
    source: str | None = None,
    metadata: dict[str, Any] | None = None,
) -> Cloud:
    """Build a Cloud from raw columns: cast to the pinned dtypes, drop and count non-finite."""
    xyz = np.asarray(xyz)
    if xyz.ndim != 2 or xyz.shape[1] != 3:
        raise ScanError.of(M_POINTS_SHAPE, shape=xyz.shape)
    if not np.issubdtype(xyz.dtype, np.number):
        raise ScanError.of(M_POINTS_TYPE, dtype=str(xyz.dtype))
    n = xyz.shape[0]
    all_finite = True
    if xyz.dtype == np.float32 and xyz.flags.c_contiguous:
        xyz32 = xyz
        all_finite = bool(np.isfinite(xyz32).all())
    else:
        xyz32, all_finite = _contiguous_checked(xyz)
    out_fields: dict[str, np.ndarray] = {}
    for name, values in (fields or {}).items():
        values = np.asarray(values)
        if values.shape[:1] != (n,):
            raise ScanError.of(M_FIELD_LENGTH, field=name, got=values.shape[:1], count=n)
        dtype = FIELD_DTYPES.get(name)
        if dtype is not None:
            with np.errstate(over="ignore", invalid="ignore"):
                values = cast_field(values, dtype)
        out_fields[name] = values
    dropped = 0
    if not all_finite:
        finite = np.isfinite(xyz32).all(axis=1)
        dropped = int(n - np.count_nonzero(finite))
        xyz32 = xyz32[finite]
        out_fields = {k: v[finite] for k, v in out_fields.items()}
    return Cloud(
        xyz=xyz32,
        fields=out_fields,
        dropped_nonfinite=dropped,
        source=source,
        metadata=dict(metadata or {}),
    )


def _contiguous_checked(xyz: np.ndarray) -> tuple[np.ndarray, bool]:
    """A C-contiguous float32 copy and whether every value is finite: every later pass over a
    scan (the ROI, the ground patch) then reads a third of the bytes it reads from a file's
    interleaved records. Rows of three adjacent float32 are copied as 12-byte items, which
    numpy moves three times faster than a strided (N, 3) float copy."""
    if xyz.dtype == np.float32 and xyz.strides[1] == 4:
        out = np.ascontiguousarray(xyz.view("V12")).view(np.float32).reshape(-1, 3)
    else:
        with np.errstate(over="ignore", invalid="ignore"):
            out = np.ascontiguousarray(xyz, dtype=np.float32)
    return out, bool(np.isfinite(out).all())


def cast_field(values: np.ndarray, dtype: np.dtype) -> np.ndarray:
    if np.issubdtype(dtype, np.integer) and not np.issubdtype(values.dtype, np.integer):
        info = np.iinfo(dtype)
        values = np.nan_to_num(values.astype(np.float64), nan=0.0, posinf=info.max, neginf=0.0)
        values = np.clip(values, info.min, info.max)
    return values.astype(dtype, copy=False)


def split_columns(
    names: list[str], columns: dict[str, np.ndarray], xyz: np.ndarray | None = None
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """A file's named columns as the (N, 3) xyz and the Cloud's field names (aliases applied)."""
    lower = {n.lower(): n for n in names}
    missing = [axis for axis in ("x", "y", "z") if axis not in lower]
    if missing:
        raise ScanError.of(M_NO_XYZ, missing=", ".join(missing), names=" ".join(names))
    if xyz is None:
        xyz = np.empty((len(columns[lower["x"]]), 3), dtype=np.float32)
        with np.errstate(over="ignore", invalid="ignore"):
            for i, axis in enumerate("xyz"):
                xyz[:, i] = columns[lower[axis]]
    fields: dict[str, np.ndarray] = {}
    for name in names:
        key = name.lower()
        if key in ("x", "y", "z"):
            continue
        target = FIELD_ALIASES.get(key, name)
        if target not in fields:
            fields[target] = columns[name]
    return xyz, fields


def box_indices(xyz: np.ndarray, lo: np.ndarray, hi: np.ndarray, chunk: int = 65_536) -> np.ndarray:
    """Indices of the (N, 3) points inside the axis-aligned box [lo, hi], in cache-sized chunks
    (a full-scan boolean per comparison costs more than the comparisons). Each axis after the
    first is tested only on the points the ones before kept, one column at a time: gathering
    whole rows of the fifth or so of a scan that passes the first test cost more than the test."""
    centre = ((np.asarray(lo) + np.asarray(hi)) / 2).astype(np.float32)
    half = ((np.asarray(hi) - np.asarray(lo)) / 2).astype(np.float32)
    parts = []
    for start in range(0, xyz.shape[0], chunk):
        block = xyz[start : start + chunk]
        sel = np.flatnonzero(np.abs(block[:, 0] - centre[0]) <= half[0])
        sel = sel[np.abs(block[sel, 1] - centre[1]) <= half[1]]
        sel = sel[np.abs(block[sel, 2] - centre[2]) <= half[2]]
        parts.append(sel + start)
    return np.concatenate(parts) if parts else np.empty(0, dtype=np.int64)
