"""Scan readers and the PCD writer: every format round-trips, non-finite points are dropped and
counted, and any malformed file is a ScanError (never another exception)."""

from __future__ import annotations

import contextlib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from core.cloud import Cloud, make_cloud
from core.errors import ScanError
from core.formats import load_cloud
from core.pcd import READ_CHUNK, WRITE_CHUNK, save_pcd


def _cloud(n: int = 500, seed: int = 3):
    rng = np.random.default_rng(seed)
    xyz = rng.normal(0, 5, (n, 3)).astype(np.float32)
    fields = {
        "intensity": rng.random(n).astype(np.float32),
        "ring": rng.integers(0, 16, n).astype(np.uint16),
        "time": np.linspace(0, 40, n),
    }
    return make_cloud(xyz, fields, metadata={"coverage": {"sectors": [1, 2]}})


@pytest.mark.parametrize("encoding", ["binary", "ascii", "binary_compressed"])
def test_pcd_round_trip_keeps_points_fields_and_metadata(tmp_path: Path, encoding: str) -> None:
    cloud = _cloud()
    path = tmp_path / "scan.pcd"
    save_pcd(path, cloud, encoding=encoding)
    back = load_cloud(path)
    np.testing.assert_allclose(back.xyz, cloud.xyz, rtol=1e-6)
    assert back.fields["ring"].dtype == np.uint16
    assert back.fields["time"].dtype == np.float64
    np.testing.assert_allclose(back.fields["time"], cloud.fields["time"], rtol=1e-8)
    np.testing.assert_array_equal(back.fields["ring"], cloud.fields["ring"])
    assert back.metadata == {"coverage": {"sectors": [1, 2]}}
    assert back.source == str(path)


@pytest.mark.parametrize("n", [0, 1, WRITE_CHUNK, 2 * WRITE_CHUNK + 17])
def test_binary_pcd_written_in_chunks_round_trips(tmp_path: Path, n: int) -> None:
    """The binary writer interleaves a chunk at a time: every chunk edge and a partial last
    chunk must land where the header says."""
    cloud = _cloud(n, seed=n)
    path = tmp_path / "scan.pcd"
    save_pcd(path, cloud)
    if n == 0:
        assert b"POINTS 0" in path.read_bytes()
        return
    back = load_cloud(path)
    np.testing.assert_array_equal(back.xyz, cloud.xyz)
    for name in ("intensity", "ring", "time"):
        np.testing.assert_array_equal(back.fields[name], cloud.fields[name])


@pytest.mark.parametrize("encoding", ["binary", "ascii", "binary_compressed"])
def test_points_only_read_matches_the_full_read(tmp_path: Path, encoding: str) -> None:
    """``fields=False`` (what a locate reads) gives the full read's points bit for bit, its
    dropped count and metadata, over several read chunks and a partial last one."""
    n = 2 * READ_CHUNK + 17 if encoding != "ascii" else 500
    cloud = _cloud(n, seed=5)
    xyz = cloud.xyz.copy()
    xyz[[3, n - 2], [0, 2]] = np.nan  # dropped in both reads
    cloud = Cloud(xyz=xyz, fields=cloud.fields, metadata=cloud.metadata)  # as a file may hold
    path = tmp_path / "scan.pcd"
    save_pcd(path, cloud, encoding=encoding)
    full = load_cloud(path)
    only = load_cloud(path, fields=False)
    assert only.fields == {} and full.fields
    np.testing.assert_array_equal(only.xyz, full.xyz)
    assert only.xyz.dtype == np.float32 and only.xyz.flags.c_contiguous
    assert only.dropped_nonfinite == full.dropped_nonfinite == 2
    assert only.metadata == full.metadata and only.source == full.source


def test_points_only_read_of_other_formats_drops_the_fields(tmp_path: Path) -> None:
    path = tmp_path / "scan.npz"
    cloud = _cloud(50)
    np.savez(path, xyz=cloud.xyz, intensity=cloud.fields["intensity"])
    only = load_cloud(path, fields=False)
    assert only.fields == {}
    np.testing.assert_array_equal(only.xyz, load_cloud(path).xyz)


def test_points_only_read_of_a_file_cut_while_read_is_a_scan_error(tmp_path: Path) -> None:
    """The size is checked before the read; a file cut short during it still says so."""
    from core.pcd import _parse_pcd_header, _read_binary_xyz, _read_pcd_head

    path = tmp_path / "scan.pcd"
    save_pcd(path, _cloud(READ_CHUNK + 10))
    with open(path, "rb") as fh:
        header = _parse_pcd_header(_read_pcd_head(fh))
    cut = tmp_path / "cut.pcd"
    cut.write_bytes(path.read_bytes()[: header.data_offset + 26 * (READ_CHUNK + 3) + 5])
    with open(cut, "rb") as fh, pytest.raises(ScanError, match="file holds 16387"):
        fh.seek(header.data_offset)
        _read_binary_xyz(fh, header)


def test_non_finite_points_are_dropped_and_counted(tmp_path: Path) -> None:
    xyz = np.arange(30, dtype=np.float32).reshape(10, 3)
    xyz[2, 0] = np.nan
    xyz[7, 2] = np.inf
    cloud = make_cloud(xyz, {"intensity": np.arange(10, dtype=np.float32)})
    assert len(cloud) == 8 and cloud.dropped_nonfinite == 2
    assert 2.0 not in cloud.fields["intensity"] and 7.0 not in cloud.fields["intensity"]
    path = tmp_path / "nan.npy"
    np.save(path, xyz)
    assert load_cloud(path).dropped_nonfinite == 2


def test_npy_npz_and_columns(tmp_path: Path) -> None:
    rng = np.random.default_rng(0)
    arr = rng.normal(size=(100, 4))
    np.save(tmp_path / "a.npy", arr)
    c = load_cloud(tmp_path / "a.npy")
    np.testing.assert_allclose(c.xyz, arr[:, :3].astype(np.float32))
    np.testing.assert_allclose(c.fields["intensity"], arr[:, 3].astype(np.float32))
    np.savez(tmp_path / "b.npz", points=arr[:, :3], time=np.arange(100.0))
    assert load_cloud(tmp_path / "b.npz").fields["time"][5] == 5.0
    np.savez(tmp_path / "c.npz", other=arr)
    with pytest.raises(ScanError, match="xyz"):
        load_cloud(tmp_path / "c.npz")
    np.save(tmp_path / "d.npy", arr[:, :2])
    with pytest.raises(ScanError, match="N x 3"):
        load_cloud(tmp_path / "d.npy")


def _write_ply(path: Path, xyz: np.ndarray, intensity: np.ndarray, fmt: str) -> None:
    header = (
        f"ply\nformat {fmt} 1.0\ncomment test\nelement vertex {len(xyz)}\n"
        "property float x\nproperty float y\nproperty float z\nproperty float intensity\n"
        "element face 0\nproperty list uchar int vertex_indices\nend_header\n"
    )
    with open(path, "wb") as fh:
        fh.write(header.encode())
        if fmt == "ascii":
            for p, i in zip(xyz, intensity, strict=True):
                fh.write(f"{p[0]} {p[1]} {p[2]} {i}\n".encode())
        else:
            order = "<" if fmt == "binary_little_endian" else ">"
            rec = np.empty(len(xyz), dtype=[(n, order + "f4") for n in ("x", "y", "z", "i")])
            rec["x"], rec["y"], rec["z"], rec["i"] = xyz.T[0], xyz.T[1], xyz.T[2], intensity
            fh.write(rec.tobytes())


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian", "binary_big_endian"])
def test_ply_formats(tmp_path: Path, fmt: str) -> None:
    rng = np.random.default_rng(1)
    xyz = rng.normal(size=(50, 3)).astype(np.float32)
    inten = rng.random(50).astype(np.float32)
    _write_ply(tmp_path / "s.ply", xyz, inten, fmt)
    c = load_cloud(tmp_path / "s.ply")
    np.testing.assert_allclose(c.xyz, xyz, rtol=1e-6)
    np.testing.assert_allclose(c.fields["intensity"], inten, rtol=1e-6)


def test_las_and_laz(tmp_path: Path) -> None:
    laspy = pytest.importorskip("laspy")
    rng = np.random.default_rng(2)
    xyz = rng.uniform(-10, 10, (200, 3))
    header = laspy.LasHeader(point_format=1, version="1.2")
    header.scales = np.array([0.001, 0.001, 0.001])
    las = laspy.LasData(header)
    las.x, las.y, las.z = xyz.T
    las.intensity = np.arange(200, dtype=np.uint16)
    for ext in ("las", "laz"):
        las.write(str(tmp_path / f"s.{ext}"))
        c = load_cloud(tmp_path / f"s.{ext}")
        np.testing.assert_allclose(c.xyz, xyz, atol=2e-3)
        assert c.fields["intensity"][10] == 10.0


def test_truncated_and_missing_files_are_scan_errors(tmp_path: Path) -> None:
    path = tmp_path / "scan.pcd"
    save_pcd(path, _cloud(100))
    data = path.read_bytes()
    (tmp_path / "cut.pcd").write_bytes(data[: len(data) - 50])
    with pytest.raises(ScanError, match="truncated"):
        load_cloud(tmp_path / "cut.pcd")
    with pytest.raises(ScanError, match="not found"):
        load_cloud(tmp_path / "none.pcd")
    with pytest.raises(ScanError, match="unknown scan format"):
        load_cloud(tmp_path / "scan.txt")
    (tmp_path / "empty.pcd").write_bytes(b"")
    with pytest.raises(ScanError):
        load_cloud(tmp_path / "empty.pcd")


def test_pcd_with_more_records_than_points_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "s.pcd"
    save_pcd(path, make_cloud(np.arange(30, dtype=np.float32).reshape(10, 3)))
    raw = path.read_bytes()
    path.write_bytes(raw.replace(b"POINTS 10", b"POINTS 8").replace(b"WIDTH 10", b"WIDTH 8"))
    with pytest.raises(ScanError, match="says 8 points, but the file holds 10"):
        load_cloud(path)
    path.write_bytes(raw + b"\n")  # a stray newline after the data is not a record
    assert len(load_cloud(path)) == 10


def test_pcd_header_longer_than_the_first_read_is_parsed(tmp_path: Path) -> None:
    path = tmp_path / "s.pcd"
    save_pcd(path, make_cloud(np.arange(30, dtype=np.float32).reshape(10, 3)))
    raw = path.read_bytes()
    comments = b"".join(b"# technician's note %d: " % i + b"x" * 100 + b"\n" for i in range(2000))
    path.write_bytes(comments + raw)
    cloud = load_cloud(path)
    np.testing.assert_array_equal(cloud.xyz, np.arange(30, dtype=np.float32).reshape(10, 3))


def test_save_is_atomic_and_leaves_no_temp_file(tmp_path: Path) -> None:
    save_pcd(tmp_path / "a.pcd", _cloud(10))
    assert [p.name for p in tmp_path.iterdir()] == ["a.pcd"]


_PCD = None


def _pcd_bytes() -> bytes:
    global _PCD
    if _PCD is None:
        import tempfile

        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / "s.pcd"
            save_pcd(p, _cloud(20), encoding="binary")
            _PCD = p.read_bytes()
    return _PCD


@settings(
    max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    cut=st.integers(0, 2000),
    pos=st.integers(0, 2000),
    junk=st.binary(max_size=40),
    ext=st.sampled_from([".pcd", ".ply", ".npy", ".npz", ".las"]),
    fields=st.booleans(),
)
def test_fuzzed_scan_files_raise_only_scan_error(
    tmp_path: Path, cut: int, pos: int, junk: bytes, ext: str, fields: bool
) -> None:
    base = (
        _pcd_bytes()
        if ext == ".pcd"
        else (
            b"ply\nformat ascii 1.0\nelement vertex 3\n"
            b"property float x\nproperty float y\n"
            b"property float z\nend_header\n1 2 3\n4 5 6\n"
        )
    )
    data = base[: min(cut, len(base))] if cut < len(base) else base
    pos = min(pos, len(data))
    data = data[:pos] + junk + data[pos + len(junk) :]
    path = tmp_path / f"f{ext}"
    path.write_bytes(data)
    try:
        cloud = load_cloud(path, fields=fields)
    except ScanError:
        return
    assert cloud.xyz.shape[1] == 3 and np.isfinite(cloud.xyz).all()


@settings(max_examples=60, deadline=None)
@given(
    header=st.lists(
        st.sampled_from(
            [
                "VERSION 0.7",
                "FIELDS x y z",
                "FIELDS x y",
                "SIZE 4 4 4",
                "SIZE 4 4",
                "TYPE F F F",
                "TYPE F U F",
                "TYPE X F F",
                "COUNT 1 1 1",
                "COUNT 0 1 1",
                "WIDTH 3",
                "WIDTH -1",
                "HEIGHT 1",
                "POINTS 3",
                "POINTS 99999999999",
                "POINTS x",
                "DATA ascii",
                "DATA binary",
                "DATA binary_compressed",
                "DATA weird",
                "# comment",
                "SIZE 3 3 3",
            ]
        ),
        max_size=10,
    ),
    body=st.binary(max_size=64),
)
def test_fuzzed_pcd_headers_raise_only_scan_error(header: list[str], body: bytes) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "h.pcd"
        path.write_bytes(("\n".join(header) + "\n").encode() + body)
        with contextlib.suppress(ScanError):
            load_cloud(path)
