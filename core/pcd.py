"""PCD scans in and out (ascii, binary, binary_compressed), with truckloc's metadata line, so a
scan saved here re-runs anywhere."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from core.cloud import Cloud, cast_field, make_cloud, split_columns
from core.errors import ScanError
from core.fileio import atomic_write, check_records_fit
from core.reasons import M_NOT_PCD, M_NOT_PCD_EMPTY, M_SCAN_TRUNCATED
from core.scan_messages import (
    M_PCD_COMPRESSED_CUT,
    M_PCD_DATA,
    M_PCD_DECOMPRESS,
    M_PCD_EXTRA,
    M_PCD_FIELD_TYPE,
    M_PCD_HEADER_LONG,
    M_PCD_LENGTHS,
    M_PCD_NEGATIVE,
    M_PCD_NO_DATA,
    M_PCD_NO_KEY,
    M_PCD_NO_SIZE_WORDS,
    M_PCD_NOT_INTEGER,
    M_PCD_SIZE_MISMATCH,
)

METADATA_TAG = "# truckloc-metadata "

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
            raise ScanError.of(M_PCD_NO_DATA)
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
            raise ScanError.of(M_PCD_NO_KEY, keyword=key)
    names = entries["FIELDS"]
    sizes, types = entries["SIZE"], entries["TYPE"]
    counts = entries.get("COUNT", ["1"] * len(names))
    if not (len(names) == len(sizes) == len(types) == len(counts)) or not names:
        raise ScanError.of(M_PCD_LENGTHS)
    try:
        sizes_i = [int(s) for s in sizes]
        counts_i = [int(c) for c in counts]
        width = int(entries.get("WIDTH", ["0"])[0])
        height = int(entries.get("HEIGHT", ["1"])[0])
        points = int(entries["POINTS"][0]) if "POINTS" in entries else width * height
    except (ValueError, IndexError) as err:
        raise ScanError.of(M_PCD_NOT_INTEGER) from err
    if points < 0 or any(c < 1 for c in counts_i):
        raise ScanError.of(M_PCD_NEGATIVE)
    formats = []
    unique_names = []
    for name, size, typ, count in zip(names, sizes_i, types, counts_i, strict=True):
        code = _PCD_TYPES.get((typ.upper(), size))
        if code is None:
            raise ScanError.of(M_PCD_FIELD_TYPE, field=name, pcd_type=typ, size=size)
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


_PCD_KEYWORD = re.compile(
    rb"(VERSION|FIELDS|SIZE|TYPE|COUNT|WIDTH|HEIGHT|VIEWPOINT|POINTS|DATA)\b", re.IGNORECASE
)


def check_looks_like_pcd(path: Path, start: bytes) -> None:
    """A renamed README or an empty file is not a PCD with a cut header: say what it is. A PCD
    header's first line that is not a comment is one of its keywords."""
    text = start.removeprefix(b"\xef\xbb\xbf")
    if not text.strip():
        raise ScanError.of(M_NOT_PCD_EMPTY, path=str(path))
    lines = text.split(b"\n")
    for line in lines[:-1] if len(lines) > 1 else lines:  # the last may be cut at 512 bytes
        line = line.strip()
        if not line or line.startswith(b"#"):
            continue
        if _PCD_KEYWORD.match(line):
            return
        break
    else:
        return  # only comments so far: the header parser judges the rest
    first = text.strip().split(b"\n", 1)[0][:40].decode("utf-8", "replace").strip()
    raise ScanError.of(M_NOT_PCD, path=str(path), first=first)


def read_pcd(path: Path, *, fields: bool = True) -> Cloud:
    """A PCD scan; ``fields=False`` reads the coordinates only (all the method reads), and a
    binary file's x, y, z a chunk of records at a time, not the whole records."""
    with open(path, "rb") as fh:
        check_looks_like_pcd(path, fh.read(512))
        fh.seek(0)
        header = _parse_pcd_header(_read_pcd_head(fh))
        if header.data == "binary":
            check_records_fit(path, header.data_offset, header.points, header.dtype.itemsize, "PCD")
            _check_no_extra_records(path, header)
            fh.seek(header.data_offset)
            if not fields and _xyz_offset(header.dtype) is not None:
                xyz = _read_binary_xyz(fh, header)
                return make_cloud(xyz, source=str(path), metadata=header.metadata)
            data = np.fromfile(fh, dtype=header.dtype, count=header.points)
            if data.shape[0] < header.points:
                raise ScanError.of(
                    M_SCAN_TRUNCATED, kind="PCD", count=header.points, available=data.shape[0]
                )
        elif header.data == "binary_compressed":
            fh.seek(header.data_offset)
            columns = _read_pcd_compressed(fh.read(), header)
        elif header.data == "ascii":
            fh.seek(header.data_offset)
            data = _read_pcd_ascii(fh.read(), header)
        else:
            raise ScanError.of(M_PCD_DATA, data=header.data)
    if header.data != "binary_compressed":
        columns = {n: data[n] for n in header.names if data.dtype[n].shape == ()}
    names = [n for n in header.names if n in columns and not n.startswith("_pad")]
    view = _xyz_view(data) if header.data != "binary_compressed" else None
    xyz, extra = split_columns(names, columns, view)
    extra = extra if fields else {}
    return make_cloud(xyz, extra, source=str(path), metadata=header.metadata)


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
            raise ScanError.of(M_PCD_HEADER_LONG, mib=PCD_HEADER_LIMIT // 2**20)
    return head


def _check_no_extra_records(path: Path, header: _PcdHeader) -> None:
    """Refuse binary data holding whole records past POINTS: header and data disagree, and
    reading the first POINTS of them would silently drop part of the scan."""
    size = header.dtype.itemsize
    extra = path.stat().st_size - header.data_offset - header.points * size
    if extra >= size > 0:
        holds = header.points + extra // size
        raise ScanError.of(M_PCD_EXTRA, count=header.points, holds=holds)


def _xyz_offset(dtype: np.dtype) -> int | None:
    """The byte offset of consecutive float32 x, y, z fields in a record, or None if not so."""
    fields = dtype.fields or {}
    try:
        offs = [fields[a][1] for a in ("x", "y", "z")]
        types = [fields[a][0] for a in ("x", "y", "z")]
    except KeyError:
        return None
    if any(t != np.dtype("<f4") for t in types) or offs != [offs[0], offs[0] + 4, offs[0] + 8]:
        return None
    return int(offs[0])


def _xyz_view(data: np.ndarray) -> np.ndarray | None:
    """An (N, 3) float32 view of consecutive x, y, z fields, or None if not so laid out."""
    offset = _xyz_offset(data.dtype)
    if offset is None:
        return None
    return np.ndarray(
        (data.shape[0], 3),
        dtype=np.float32,
        buffer=data,
        offset=offset,
        strides=(data.dtype.itemsize, 4),
    )


READ_CHUNK = 16_384  # records per read: the buffer stays in the CPU's cache


def _read_binary_xyz(fh: Any, header: _PcdHeader) -> np.ndarray:
    """The (N, 3) float32 x, y, z of binary records, read a chunk at a time into one small
    buffer: half the time of reading every record into memory and copying x, y, z out."""
    n, size = header.points, header.dtype.itemsize
    xyz = np.empty((n, 3), dtype=np.float32)
    buf = np.empty(min(n, READ_CHUNK), dtype=header.dtype)
    raw = memoryview(buf).cast("B")
    out = xyz.view("V12")[:, 0]  # a row of three float32 moved as one 12-byte item
    for start in range(0, n, READ_CHUNK):
        count = min(READ_CHUNK, n - start)
        got = fh.readinto(raw[: count * size]) or 0
        if got < count * size:
            available = start + got // size
            raise ScanError.of(M_SCAN_TRUNCATED, kind="PCD", count=n, available=available)
        out[start : start + count] = _xyz_view(buf[:count]).view("V12")[:, 0]
    return xyz


def _read_pcd_compressed(body: bytes, header: _PcdHeader) -> dict[str, np.ndarray]:
    import lzf

    if len(body) < 8:
        raise ScanError.of(M_PCD_NO_SIZE_WORDS)
    compressed, uncompressed = (int(v) for v in np.frombuffer(body[:8], dtype="<u4"))
    expected = header.dtype.itemsize * header.points
    if uncompressed != expected:
        raise ScanError.of(
            M_PCD_SIZE_MISMATCH,
            size=uncompressed,
            count=header.points,
            itemsize=header.dtype.itemsize,
        )
    if len(body) < 8 + compressed:
        raise ScanError.of(M_PCD_COMPRESSED_CUT)
    raw = lzf.decompress(body[8 : 8 + compressed], uncompressed) if expected else b""
    if raw is None or len(raw) != expected:
        raise ScanError.of(M_PCD_DECOMPRESS)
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
        raise ScanError.of(
            M_SCAN_TRUNCATED, kind="PCD", count=header.points, available=values.size // ncols
        )
    table = values.reshape(header.points, ncols)
    out = np.empty(header.points, dtype=header.dtype)
    col = 0
    for name, dt in flat:
        width = max(1, int(np.prod(dt.shape)))
        part = table[:, col : col + width]
        with np.errstate(over="ignore", invalid="ignore"):
            if np.issubdtype(dt.base, np.integer):
                part = cast_field(part, dt.base)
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
    columns = list(zip(names, arrays, strict=True))

    def write(fh: Any) -> None:
        fh.write(header)
        if encoding == "binary":
            _write_binary_records(fh, names, arrays, dtype)
        elif encoding == "binary_compressed":
            import lzf

            raw = b"".join(np.ascontiguousarray(a, dtype[name]).tobytes() for name, a in columns)
            packed = lzf.compress(raw) if raw else b""
            if packed is None:  # incompressible: lzf needs a little room
                packed = lzf.compress(raw, len(raw) + len(raw) // 16 + 64)
            fh.write(np.array([len(packed), len(raw)], dtype="<u4").tobytes())
            fh.write(packed)
        else:
            cols = [np.asarray(a, dtype[name]) for name, a in columns]
            fmts = ["%.9g" if c.dtype.kind == "f" else "%d" for c in cols]
            if n:
                table = np.empty((n, len(cols)), dtype=object)
                for i, c in enumerate(cols):
                    table[:, i] = c
                np.savetxt(fh, table, fmt=fmts, delimiter=" ")

    atomic_write(path, write)


WRITE_CHUNK = 262_144  # points interleaved per write: each numpy call holds the GIL briefly


def _write_binary_records(
    fh: Any, names: list[str], arrays: list[np.ndarray], dtype: np.dtype
) -> None:
    """Interleave the columns into records a chunk at a time: one whole-scan interleave holds
    the GIL for tens of ms (page faults on a fresh 100 MB array), which the window's event
    loop feels when a run is recorded in a worker; a chunk is reused and takes ~2 ms."""
    n = arrays[0].shape[0] if arrays else 0
    buf = np.empty(min(n, WRITE_CHUNK), dtype=dtype)
    for start in range(0, n, WRITE_CHUNK):
        stop = min(start + WRITE_CHUNK, n)
        part = buf[: stop - start]
        for name, a in zip(names, arrays, strict=True):
            part[name] = a[start:stop]
        fh.write(part.data)


def _json_default(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return str(value)
