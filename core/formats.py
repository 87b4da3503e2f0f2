"""Scan files in: ``load_cloud`` picks the reader by extension (PCD in ``core.pcd``; PLY ascii /
binary, LAS/LAZ with laspy and lazrs, NumPy .npy / .npz here), each turned into a Cloud by the
same rules."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from core.cloud import Cloud, make_cloud, split_columns
from core.errors import ScanError
from core.fileio import check_records_fit
from core.pcd import read_pcd
from core.reasons import M_SCAN_IN_FILE, M_SCAN_NOT_FOUND
from core.scan_messages import (
    M_ARRAY_SHAPE,
    M_ARRAY_TYPE,
    M_LAS_TRUNCATED,
    M_NOT_LAS,
    M_NOT_NPY,
    M_NOT_PLY,
    M_NPZ_NO_XYZ,
    M_PLY_FORMAT,
    M_PLY_HEADER_CUT,
    M_PLY_NEGATIVE,
    M_PLY_NO_VERTEX,
    M_PLY_PROPERTY,
    M_PLY_TRUNCATED,
    M_PLY_VALUES,
    M_PLY_VERTEX_PROPS,
    M_SCAN_FOLDER,
    M_SCAN_FOLDER_HINT,
    M_SCAN_FORMAT,
    M_SCAN_IS_FOLDER,
    M_SCAN_MALFORMED,
    M_SCAN_NO_FINITE,
    M_SCAN_UNREADABLE,
)


def load_cloud(path: str | Path, *, fields: bool = True) -> Cloud:
    """Read a scan file (PCD, PLY, LAS/LAZ, .npy, .npz) by extension; ScanError if unusable.
    ``fields=False``: the points only, no intensity, ring or time (a locate reads none)."""
    path = Path(path)
    readers = {
        ".pcd": read_pcd,
        ".ply": read_ply,
        ".las": read_las,
        ".laz": read_las,
        ".npy": read_npy,
        ".npz": read_npz,
    }
    if path.is_dir():
        inside = path / "scan.pcd"
        if inside.is_file():
            raise ScanError.of(M_SCAN_FOLDER_HINT, path=str(path), inside=str(inside))
        raise ScanError.of(M_SCAN_FOLDER, path=str(path))
    reader = readers.get(path.suffix.lower())
    if reader is None:
        raise ScanError.of(M_SCAN_FORMAT, path=str(path), suffix=path.suffix)
    if not path.exists():
        raise ScanError.of(M_SCAN_NOT_FOUND, path=str(path))
    if path.is_dir():
        raise ScanError.of(M_SCAN_IS_FOLDER, path=str(path))
    try:
        cloud = read_pcd(path, fields=fields) if reader is read_pcd else reader(path)
    except ScanError as err:
        msg = str(err)
        if msg.startswith(str(path)):
            raise ScanError(msg, msg_id=err.msg_id, figures=err.figures) from err
        raise ScanError.of(M_SCAN_IN_FILE, path=str(path), detail=err) from err
    except MemoryError:
        raise
    except OSError as err:
        detail = str(err.strerror or err)
        raise ScanError.of(M_SCAN_UNREADABLE, path=str(path), detail=detail) from err
    except Exception as err:  # a library's own error on a malformed file
        kind = type(err).__name__
        raise ScanError.of(
            M_SCAN_MALFORMED, path=str(path), error_type=kind, detail=str(err)
        ) from err
    if len(cloud) == 0:
        raise ScanError.of(M_SCAN_NO_FINITE, path=str(path))
    return cloud if fields or not cloud.fields else replace(cloud, fields={})


# ---------------------------------------------------------------- PLY

_PLY_TYPES = {
    "char": "i1",
    "int8": "i1",
    "uchar": "u1",
    "uint8": "u1",
    "short": "i2",
    "int16": "i2",
    "ushort": "u2",
    "uint16": "u2",
    "int": "i4",
    "int32": "i4",
    "uint": "u4",
    "uint32": "u4",
    "float": "f4",
    "float32": "f4",
    "double": "f8",
    "float64": "f8",
}


def read_ply(path: Path) -> Cloud:
    with open(path, "rb") as fh:
        raw_head = fh.read(65536)
        end = raw_head.find(b"end_header")
        if not raw_head.startswith(b"ply") or end < 0:
            raise ScanError.of(M_NOT_PLY)
        nl = raw_head.find(b"\n", end)
        if nl < 0:
            raise ScanError.of(M_PLY_HEADER_CUT)
        data_offset = nl + 1
        lines = raw_head[:end].decode("ascii", errors="replace").splitlines()
        fmt = None
        elements: list[tuple[str, int, list[tuple[str, str]], bool]] = []
        for line in lines[1:]:
            parts = line.split()
            if not parts or parts[0] in ("comment", "obj_info"):
                continue
            if parts[0] == "format" and len(parts) >= 2:
                fmt = parts[1]
            elif parts[0] == "element" and len(parts) == 3:
                elements.append((parts[1], int(parts[2]), [], False))
            elif parts[0] == "property" and elements:
                name, count, props, has_list = elements[-1]
                if len(parts) >= 2 and parts[1] == "list":
                    elements[-1] = (name, count, props, True)
                elif len(parts) == 3 and parts[1] in _PLY_TYPES:
                    props.append((parts[2], _PLY_TYPES[parts[1]]))
                else:
                    raise ScanError.of(M_PLY_PROPERTY, text=line.strip())
        if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
            raise ScanError.of(M_PLY_FORMAT, fmt=fmt)
        if not elements or elements[0][0] != "vertex":
            raise ScanError.of(M_PLY_NO_VERTEX)
        _, count, props, has_list = elements[0]
        if has_list or not props:
            raise ScanError.of(M_PLY_VERTEX_PROPS)
        if count < 0:
            raise ScanError.of(M_PLY_NEGATIVE)
        names = [p[0] for p in props]
        if fmt == "ascii":
            fh.seek(data_offset)
            body = fh.read().decode("ascii", errors="replace").splitlines()
            if len(body) < count:
                raise ScanError.of(M_PLY_TRUNCATED, count=count, available=len(body))
            table = (
                np.array(" ".join(body[:count]).split(), dtype=np.float64) if count else np.empty(0)
            )
            if table.size != count * len(props):
                raise ScanError.of(M_PLY_VALUES)
            table = table.reshape(count, len(props))
            columns = {n: table[:, i] for i, n in enumerate(names)}
        else:
            order = "<" if fmt == "binary_little_endian" else ">"
            dtype = np.dtype([(n, order + t) for n, t in props])
            check_records_fit(path, data_offset, count, dtype.itemsize, "PLY")
            fh.seek(data_offset)
            data = np.fromfile(fh, dtype=dtype, count=count)
            if data.shape[0] < count:
                raise ScanError.of(M_PLY_TRUNCATED, count=count, available=len(data))
            columns = {n: data[n] for n in names}
    xyz, fields = split_columns(names, columns)
    return make_cloud(xyz, fields, source=str(path))


# ---------------------------------------------------------------- LAS / LAZ, NumPy


def _check_las_header(path: Path) -> None:
    """laspy walks every VLR the header announces: refuse counts the file cannot hold."""
    with open(path, "rb") as fh:
        head = fh.read(227)
    if len(head) < 227 or head[:4] != b"LASF":
        raise ScanError.of(M_NOT_LAS)
    size = path.stat().st_size
    offset_to_points = int.from_bytes(head[96:100], "little")
    n_vlrs = int.from_bytes(head[100:104], "little")
    if offset_to_points > size or n_vlrs * 54 > size:
        raise ScanError.of(M_LAS_TRUNCATED, vlrs=n_vlrs, offset=offset_to_points, size=size)


def read_las(path: Path) -> Cloud:
    import laspy

    _check_las_header(path)
    las = laspy.read(str(path))
    xyz = np.column_stack([np.asarray(las.x), np.asarray(las.y), np.asarray(las.z)])
    fields: dict[str, np.ndarray] = {}
    dims = set(las.point_format.dimension_names)
    if "intensity" in dims:
        fields["intensity"] = np.asarray(las.intensity)
    if "gps_time" in dims:
        fields["time"] = np.asarray(las.gps_time)
    return make_cloud(xyz, fields, source=str(path))


def _columns_to_cloud(arr: np.ndarray, path: Path, extra: dict[str, np.ndarray]) -> Cloud:
    if arr.dtype.names:
        return make_cloud(
            *split_columns(list(arr.dtype.names), {n: arr[n] for n in arr.dtype.names}),
            source=str(path),
        )
    if arr.ndim != 2 or arr.shape[1] < 3:
        raise ScanError.of(M_ARRAY_SHAPE, shape=arr.shape)
    if not np.issubdtype(arr.dtype, np.number) or np.iscomplexobj(arr):
        raise ScanError.of(M_ARRAY_TYPE, dtype=str(arr.dtype))
    fields: dict[str, np.ndarray] = {}
    for col, name in zip(range(3, arr.shape[1]), ("intensity", "ring", "time"), strict=False):
        fields[name] = arr[:, col]
    for name, values in extra.items():
        if values.ndim == 1 and values.shape[0] == arr.shape[0] and values.dtype.kind in "fiu":
            fields[name] = values
    return make_cloud(arr[:, :3], fields, source=str(path))


def read_npy(path: Path) -> Cloud:
    try:
        arr = np.load(path, allow_pickle=False)
    except ValueError as err:
        raise ScanError.of(M_NOT_NPY) from err
    return _columns_to_cloud(arr, path, {})


def read_npz(path: Path) -> Cloud:
    with np.load(path, allow_pickle=False) as npz:
        key = next((k for k in ("xyz", "points") if k in npz.files), None)
        if key is None:
            raise ScanError.of(M_NPZ_NO_XYZ, names=", ".join(npz.files))
        arr = npz[key]
        extra = {k: npz[k] for k in ("intensity", "ring", "time") if k in npz.files}
    return _columns_to_cloud(arr, path, extra)
