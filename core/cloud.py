"""Scans in and out: every supported file format becomes one ``Cloud`` of finite scanner-frame
points, so the method never sees a NaN, and a scan saved here re-runs anywhere."""

from __future__ import annotations

import contextlib
import json
import os
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from core.errors import InputError, ScanError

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
METADATA_TAG = "# truckloc-metadata "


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
        raise ScanError(f"scan points must be an (N, 3) array, got shape {xyz.shape}")
    if not np.issubdtype(xyz.dtype, np.number):
        raise ScanError(f"scan coordinates must be numbers, got {xyz.dtype}")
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
            raise ScanError(f"field {name!r} has {values.shape[:1]} values for {n} points")
        dtype = FIELD_DTYPES.get(name)
        if dtype is not None:
            with np.errstate(over="ignore", invalid="ignore"):
                values = _cast_field(values, dtype)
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


def _cast_field(values: np.ndarray, dtype: np.dtype) -> np.ndarray:
    if np.issubdtype(dtype, np.integer) and not np.issubdtype(values.dtype, np.integer):
        info = np.iinfo(dtype)
        values = np.nan_to_num(values.astype(np.float64), nan=0.0, posinf=info.max, neginf=0.0)
        values = np.clip(values, info.min, info.max)
    return values.astype(dtype, copy=False)


def load_cloud(path: str | Path) -> Cloud:
    """Read a scan file (PCD, PLY, LAS/LAZ, .npy, .npz) by extension; ScanError if unusable."""
    from core.formats import read_las, read_npy, read_npz, read_ply

    path = Path(path)
    readers = {
        ".pcd": _read_pcd,
        ".ply": read_ply,
        ".las": read_las,
        ".laz": read_las,
        ".npy": read_npy,
        ".npz": read_npz,
    }
    reader = readers.get(path.suffix.lower())
    if reader is None:
        raise ScanError(
            f"{path}: unknown scan format {path.suffix!r} (use .pcd .ply .las .laz .npy or .npz)"
        )
    if not path.exists():
        raise ScanError(f"{path}: scan file not found")
    if path.is_dir():
        raise ScanError(f"{path}: is a folder, not a scan file")
    try:
        cloud = reader(path)
    except ScanError as err:
        msg = str(err)
        raise ScanError(msg if msg.startswith(str(path)) else f"{path}: {msg}") from err
    except MemoryError:
        raise
    except OSError as err:
        raise ScanError(f"{path}: cannot read scan file ({err.strerror or err})") from err
    except Exception as err:  # a library's own error on a malformed file
        raise ScanError(f"{path}: malformed scan file ({type(err).__name__}: {err})") from err
    if len(cloud) == 0:
        raise ScanError(f"{path}: scan holds no finite points")
    return cloud


def _split_columns(
    names: list[str], columns: dict[str, np.ndarray], xyz: np.ndarray | None = None
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    lower = {n.lower(): n for n in names}
    missing = [axis for axis in ("x", "y", "z") if axis not in lower]
    if missing:
        raise ScanError(f"scan has no {', '.join(missing)} field (fields: {' '.join(names)})")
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


# ---------------------------------------------------------------- PCD

_PCD_TYPES = {
    ("F", 4): "f4",
    ("F", 8): "f8",
    ("U", 1): "u1",
    ("U", 2): "u2",
    ("U", 4): "u4",
    ("U", 8): "u8",
    ("I", 1): "i1",
    ("I", 2): "i2",
    ("I", 4): "i4",
    ("I", 8): "i8",
}


@dataclass
class _PcdHeader:
    names: list[str]
    dtype: np.dtype
    points: int
    data: str
    data_offset: int
    metadata: dict[str, Any]


def _parse_pcd_header(raw: bytes) -> _PcdHeader:
    entries: dict[str, list[str]] = {}
    metadata: dict[str, Any] = {}
    offset = 0
    while True:
        end = raw.find(b"\n", offset)
        if end < 0:
            raise ScanError("truncated PCD header (no DATA line)")
        line = raw[offset:end].decode("ascii", errors="replace").strip()
        offset = end + 1
        if line.startswith(METADATA_TAG.strip()):
            try:
                meta = json.loads(line[len(METADATA_TAG.strip()) :])
                if isinstance(meta, dict):
                    metadata = meta
            except ValueError:
                pass
            continue
        if not line or line.startswith("#"):
            continue
        key, *values = line.split()
        entries[key.upper()] = values
        if key.upper() == "DATA":
            break
    for key in ("FIELDS", "SIZE", "TYPE", "DATA"):
        if key not in entries:
            raise ScanError(f"PCD header has no {key} line")
    names = entries["FIELDS"]
    sizes, types = entries["SIZE"], entries["TYPE"]
    counts = entries.get("COUNT", ["1"] * len(names))
    if not (len(names) == len(sizes) == len(types) == len(counts)) or not names:
        raise ScanError("PCD header FIELDS, SIZE, TYPE and COUNT differ in length")
    try:
        sizes_i = [int(s) for s in sizes]
        counts_i = [int(c) for c in counts]
        width = int(entries.get("WIDTH", ["0"])[0])
        height = int(entries.get("HEIGHT", ["1"])[0])
        points = int(entries["POINTS"][0]) if "POINTS" in entries else width * height
    except (ValueError, IndexError) as err:
        raise ScanError(
            "PCD header has a non-integer SIZE, COUNT, WIDTH, HEIGHT or POINTS"
        ) from err
    if points < 0 or any(c < 1 for c in counts_i):
        raise ScanError("PCD header has a negative POINTS or a COUNT below 1")
    formats = []
    unique_names = []
    for name, size, typ, count in zip(names, sizes_i, types, counts_i, strict=True):
        code = _PCD_TYPES.get((typ.upper(), size))
        if code is None:
            raise ScanError(f"PCD field {name!r} has unsupported TYPE {typ} SIZE {size}")
        if name in unique_names or name == "_":
            name = f"_pad{len(unique_names)}"
        unique_names.append(name)
        formats.append(code if count == 1 else (code, (count,)))
    dtype = np.dtype({"names": unique_names, "formats": formats})
    return _PcdHeader(
        names=unique_names,
        dtype=dtype.newbyteorder("<"),
        points=points,
        data=entries["DATA"][0].lower() if entries["DATA"] else "",
        data_offset=offset,
        metadata=metadata,
    )


def _read_pcd(path: Path) -> Cloud:
    with open(path, "rb") as fh:
        header = _parse_pcd_header(_read_pcd_head(fh))
        if header.data == "binary":
            check_records_fit(path, header.data_offset, header.points, header.dtype.itemsize, "PCD")
            _check_no_extra_records(path, header)
            fh.seek(header.data_offset)
            data = np.fromfile(fh, dtype=header.dtype, count=header.points)
            if data.shape[0] < header.points:
                raise ScanError(
                    f"truncated PCD: header says {header.points} points, file holds {data.shape[0]}"
                )
        elif header.data == "binary_compressed":
            fh.seek(header.data_offset)
            columns = _read_pcd_compressed(fh.read(), header)
        elif header.data == "ascii":
            fh.seek(header.data_offset)
            data = _read_pcd_ascii(fh.read(), header)
        else:
            raise ScanError(f"PCD DATA {header.data!r} is not ascii, binary or binary_compressed")
    if header.data != "binary_compressed":
        columns = {n: data[n] for n in header.names if data.dtype[n].shape == ()}
    names = [n for n in header.names if n in columns and not n.startswith("_pad")]
    view = _xyz_view(data) if header.data != "binary_compressed" else None
    xyz, fields = _split_columns(names, columns, view)
    return make_cloud(xyz, fields, source=str(path), metadata=header.metadata)


PCD_HEADER_LIMIT = 16 * 1024 * 1024  # bytes: a longer header is not a scan's


def _read_pcd_head(fh: Any) -> bytes:
    """The file's first bytes, up to and including its DATA line (a header with long comments
    or metadata can run past any fixed first read)."""
    head = fh.read(65536)
    while not re.search(rb"(^|\n)[ \t]*DATA[^\n]*\n", head, re.IGNORECASE):
        more = fh.read(len(head))
        if not more:
            break
        head += more
        if len(head) > PCD_HEADER_LIMIT:
            raise ScanError(
                f"PCD header runs past {PCD_HEADER_LIMIT // 2**20} MiB with no DATA line"
            )
    return head


def _check_no_extra_records(path: Path, header: _PcdHeader) -> None:
    """Refuse binary data holding whole records past POINTS: header and data disagree, and
    reading the first POINTS of them would silently drop part of the scan."""
    size = header.dtype.itemsize
    extra = path.stat().st_size - header.data_offset - header.points * size
    if extra >= size > 0:
        raise ScanError(
            f"PCD header says {header.points} points, but the file holds "
            f"{header.points + extra // size}: the header's POINTS or WIDTH/HEIGHT is wrong"
        )


def _xyz_view(data: np.ndarray) -> np.ndarray | None:
    """An (N, 3) float32 view of consecutive x, y, z fields, or None if not so laid out."""
    fields = data.dtype.fields or {}
    try:
        offs = [fields[a][1] for a in ("x", "y", "z")]
        types = [fields[a][0] for a in ("x", "y", "z")]
    except KeyError:
        return None
    if any(t != np.dtype("<f4") for t in types) or offs != [offs[0], offs[0] + 4, offs[0] + 8]:
        return None
    return np.ndarray(
        (data.shape[0], 3),
        dtype=np.float32,
        buffer=data,
        offset=offs[0],
        strides=(data.dtype.itemsize, 4),
    )


def _read_pcd_compressed(body: bytes, header: _PcdHeader) -> dict[str, np.ndarray]:
    import lzf

    if len(body) < 8:
        raise ScanError("truncated PCD: binary_compressed data has no size words")
    compressed, uncompressed = (int(v) for v in np.frombuffer(body[:8], dtype="<u4"))
    expected = header.dtype.itemsize * header.points
    if uncompressed != expected:
        raise ScanError(
            f"PCD binary_compressed size {uncompressed} does not match "
            f"{header.points} points of {header.dtype.itemsize} bytes"
        )
    if len(body) < 8 + compressed:
        raise ScanError("truncated PCD: compressed data is shorter than its size word says")
    raw = lzf.decompress(body[8 : 8 + compressed], uncompressed) if expected else b""
    if raw is None or len(raw) != expected:
        raise ScanError("PCD binary_compressed data does not decompress to the stated size")
    columns: dict[str, np.ndarray] = {}
    pos = 0
    for name in header.dtype.names or ():
        sub = header.dtype[name]
        if sub.shape == ():
            columns[name] = np.frombuffer(raw, dtype=sub, count=header.points, offset=pos)
        pos += sub.itemsize * header.points
    return columns


def _read_pcd_ascii(body: bytes, header: _PcdHeader) -> np.ndarray:
    flat = [(n, header.dtype[n]) for n in header.dtype.names or ()]
    ncols = sum(max(1, int(np.prod(dt.shape))) for _, dt in flat)
    text = body.decode("ascii", errors="replace").split()
    values = np.array(text[: ncols * header.points], dtype=np.float64) if text else np.empty(0)
    if values.size < ncols * header.points:
        raise ScanError(
            f"truncated PCD: header says {header.points} points, file holds {values.size // ncols}"
        )
    table = values.reshape(header.points, ncols)
    out = np.empty(header.points, dtype=header.dtype)
    col = 0
    for name, dt in flat:
        width = max(1, int(np.prod(dt.shape)))
        part = table[:, col : col + width]
        with np.errstate(over="ignore", invalid="ignore"):
            if np.issubdtype(dt.base, np.integer):
                part = _cast_field(part, dt.base)
            out[name] = part.reshape((header.points, *dt.shape)) if width > 1 else part[:, 0]
        col += width
    return out


def save_pcd(path: str | Path, cloud: Cloud, *, encoding: str = "binary") -> None:
    """Write a cloud as PCD (ascii, binary or binary_compressed) with its fields, atomically."""
    if encoding not in ("ascii", "binary", "binary_compressed"):
        raise ValueError(f"unknown PCD encoding {encoding!r}")
    path = Path(path)
    n = len(cloud)
    names = ["x", "y", "z"]
    arrays: list[np.ndarray] = [cloud.xyz[:, 0], cloud.xyz[:, 1], cloud.xyz[:, 2]]
    for name, values in cloud.fields.items():
        values = np.asarray(values)
        if values.ndim != 1 or values.shape[0] != n or values.dtype.kind not in "fiu":
            continue
        names.append(name)
        arrays.append(values)
    dtype = np.dtype(
        [(name, a.dtype.newbyteorder("<")) for name, a in zip(names, arrays, strict=True)]
    )
    record = np.empty(n, dtype=dtype)
    for name, a in zip(names, arrays, strict=True):
        record[name] = a
    sizes = [str(dtype[name].itemsize) for name in names]
    types = [{"f": "F", "i": "I", "u": "U"}[dtype[name].kind] for name in names]
    lines = ["# .PCD v0.7 - Point Cloud Data file format (truckloc)"]
    if cloud.metadata:
        lines.append(METADATA_TAG + json.dumps(cloud.metadata, default=_json_default))
    lines += [
        "VERSION 0.7",
        "FIELDS " + " ".join(names),
        "SIZE " + " ".join(sizes),
        "TYPE " + " ".join(types),
        "COUNT " + " ".join("1" for _ in names),
        f"WIDTH {n}",
        "HEIGHT 1",
        "VIEWPOINT 0 0 0 1 0 0 0",
        f"POINTS {n}",
        f"DATA {encoding}",
    ]
    header = ("\n".join(lines) + "\n").encode("ascii")

    def write(fh: Any) -> None:
        fh.write(header)
        if encoding == "binary":
            record.tofile(fh)
        elif encoding == "binary_compressed":
            import lzf

            raw = b"".join(np.ascontiguousarray(record[name]).tobytes() for name in names)
            packed = lzf.compress(raw) if raw else b""
            if packed is None:  # incompressible: lzf needs a little room
                packed = lzf.compress(raw, len(raw) + len(raw) // 16 + 64)
            fh.write(np.array([len(packed), len(raw)], dtype="<u4").tobytes())
            fh.write(packed)
        else:
            cols = [np.asarray(record[name]) for name in names]
            fmts = ["%.9g" if c.dtype.kind == "f" else "%d" for c in cols]
            if n:
                table = np.empty((n, len(cols)), dtype=object)
                for i, c in enumerate(cols):
                    table[:, i] = c
                np.savetxt(fh, table, fmt=fmts, delimiter=" ")

    atomic_write(path, write)


def _json_default(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return str(value)


def check_records_fit(path: Path, offset: int, count: int, itemsize: int, kind: str) -> None:
    """Refuse a header that promises more records than the file holds, before allocating them."""
    available = max(path.stat().st_size - offset, 0) // max(itemsize, 1)
    if count > available:
        raise ScanError(f"truncated {kind}: header says {count} points, file holds {available}")


def _new_file_mode(path: Path) -> int:
    """The mode the replaced file had, else the umask's default for a new file."""
    try:
        return path.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def atomic_write(path: Path, write: Any, *, mode: str = "wb") -> None:
    """Write via a temp file in the same folder and os.replace, so readers never see half a file.

    A symlinked target is written through (the link stays), and the file keeps its permissions.
    """
    path = Path(os.path.realpath(path))
    if path.exists() and not path.is_file():
        raise InputError(f"{path} is not a regular file (a folder, device or pipe)")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or ".")
    try:
        os.fchmod(fd, _new_file_mode(path))
        with os.fdopen(fd, mode) as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def box_indices(
    xyz: np.ndarray, lo: np.ndarray, hi: np.ndarray, chunk: int = 262_144
) -> np.ndarray:
    """Indices of the (N, 3) points inside the axis-aligned box [lo, hi], in cache-sized chunks
    (a full-scan boolean per comparison costs more than the comparisons)."""
    centre = ((np.asarray(lo) + np.asarray(hi)) / 2).astype(np.float32)
    half = ((np.asarray(hi) - np.asarray(lo)) / 2).astype(np.float32)
    parts = []
    for start in range(0, xyz.shape[0], chunk):
        block = xyz[start : start + chunk]
        sel = np.flatnonzero(np.abs(block[:, 0] - centre[0]) <= half[0])
        rest = block[sel]
        m = np.abs(rest[:, 1] - centre[1]) <= half[1]
        m &= np.abs(rest[:, 2] - centre[2]) <= half[2]
        parts.append(sel[m] + start)
    return np.concatenate(parts) if parts else np.empty(0, dtype=np.int64)
