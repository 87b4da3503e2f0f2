"""What `truckloc simulate` leaves on disk: a PCD other readers take, a site file core reads back,
the truth; and bad arguments get one line and exit 2, with nothing written."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from pypcd4 import PointCloud

from core.formats import load_cloud
from core.site import load_site
from hardware.sim import SimScan, write_outputs
from truckloc_gui.cli import main


def _inside(poly: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Points (N, 2) strictly inside the convex polygon (K, 2), either winding."""
    sides = []
    for a, b in zip(poly, np.roll(poly, -1, axis=0), strict=True):
        e = b - a
        sides.append(e[0] * (pts[:, 1] - a[1]) - e[1] * (pts[:, 0] - a[0]))
    s = np.array(sides)
    return np.all(s > 0, axis=0) | np.all(s < 0, axis=0)


@pytest.fixture(scope="module")
def written(sim: SimScan, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    return write_outputs(sim, tmp_path_factory.mktemp("sim"))


def test_pypcd4_reads_the_scan_with_its_fields(sim: SimScan, written: dict[str, Path]) -> None:
    pc = PointCloud.from_path(written["scan"])
    assert tuple(pc.fields) == ("x", "y", "z", "intensity", "ring", "time")
    assert pc.points == len(sim.cloud)
    arr = pc.numpy()
    np.testing.assert_array_equal(arr[:, :3].astype(np.float32), sim.cloud.xyz)
    np.testing.assert_array_equal(arr[:, 4], sim.cloud.fields["ring"])
    np.testing.assert_array_equal(arr[:, 5], sim.cloud.fields["time"])
    assert "binary" in written["scan"].read_bytes()[:2000].decode("ascii", "replace")


def test_core_reads_back_scan_and_site(sim: SimScan, written: dict[str, Path]) -> None:
    cloud = load_cloud(written["scan"])
    np.testing.assert_array_equal(cloud.xyz, sim.cloud.xyz)
    site = load_site(written["site"])
    np.testing.assert_allclose(site.roi.corners, sim.site.roi.corners, atol=1e-6)
    np.testing.assert_allclose(site.ground.patch, sim.site.ground.patch, atol=1e-6)
    assert (site.layout.side, site.layout.rear) == (sim.scene.side, sim.scene.rear)


def test_truth_json_matches_the_truth(sim: SimScan, written: dict[str, Path]) -> None:
    doc = json.loads(written["truth"].read_text())
    np.testing.assert_allclose(doc["corners"], sim.truth.corners)
    assert doc["length"] == sim.truth.length and doc["width"] == sim.truth.width
    np.testing.assert_allclose(doc["ground_normal"], sim.truth.ground_normal)
    assert doc["side"] == "left" and doc["rear"] == "near"
    assert doc["scene"]["truck"] == "table1-1" and doc["scan"]["density"] == 0.05


def test_site_is_picked_as_a_technician_would(sim: SimScan) -> None:
    site, truth, cloud = sim.site, sim.truth, sim.cloud
    n, d = truth.ground_normal, truth.ground_offset
    # picks are on the ground within a few cm, and off the intended spots by a few cm
    assert np.abs(site.roi.corners @ n + d).max() < 0.05
    assert np.abs(site.ground.patch @ n + d).max() < 0.05
    intended = sim.scene.to_scanner(np.column_stack([sim.scene.parking, np.zeros(4)]))
    err = np.linalg.norm(site.roi.corners - intended, axis=1)
    assert 0.0 < err.max() < 0.15
    # the compartment lies inside the ROI; the ground patch holds ground only
    assert _inside(site.roi.corners[:, :2], truth.corners[:, :2]).all()
    in_patch = _inside(site.ground.patch[:, :2], cloud.xyz[:, :2])
    assert in_patch.sum() > 1000
    assert np.abs(cloud.xyz[in_patch] @ n + d).max() < 0.2


def test_cli_simulate_writes_the_three_files(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    argv = ["simulate", "--truck", "table1-8", "--seed", "2", "--out", str(out)]
    code = main([*argv, "--density", "0.02", "--side", "right", "--rear", "far",
                 "--hard", "person", "tarp-bows"])  # fmt: skip
    assert code == 0
    assert sorted(p.name for p in out.iterdir()) == ["scan.pcd", "site.toml", "truth.json"]
    text = capsys.readouterr().out
    assert "3.926 m long" in text and "2.125 m wide" in text and "points" in text
    doc = json.loads((out / "truth.json").read_text())
    assert doc["side"] == "right" and doc["rear"] == "far"
    assert doc["scene"]["hard"] == ["person", "tarp-bows"]


@pytest.mark.parametrize(
    ("extra", "word"),
    [
        (["--truck", "table1-99"], "unknown truck"),
        (["--density", "0"], "density"),
        (["--density", "1.01"], "density"),
        (["--hard", "snow"], "unknown hard case"),
        (["--side", "top"], "invalid choice"),
        (["--density", "lots"], "invalid float"),
        (["--seed", "-1"], "--seed must be 0 or more"),
    ],
)
def test_bad_arguments_exit_2_with_one_line_and_write_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], extra: list[str], word: str
) -> None:
    out = tmp_path / "out"
    try:
        code = main(["simulate", "--out", str(out), *extra])
    except SystemExit as stop:  # argparse's own errors exit from inside the parser
        code = stop.code
    assert code == 2
    err = capsys.readouterr().err
    assert word in err and len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_a_density_that_keeps_no_returns_exits_2_and_writes_no_scan(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    assert main(["simulate", "--out", str(out), "--density", "1e-9"]) == 2
    err = capsys.readouterr().err
    assert "keeps no LiDAR returns" in err and len(err.strip().splitlines()) == 1
    assert not (out / "scan.pcd").exists() and not (out / "site.toml").exists()


def test_unwritable_output_folder_exits_2_in_a_subprocess(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    proc = subprocess.run(
        [sys.executable, "-m", "truckloc_gui.cli", "simulate", "--out", str(blocker / "sub"),
         "--density", "0.01"],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert proc.returncode == 2
    assert len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr
    assert "cannot write the output folder" in proc.stderr


def test_a_failed_write_leaves_the_previous_set_untouched(
    sim: SimScan, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import errno

    import hardware.sim.output as output
    from core.errors import InputError

    first = write_outputs(sim, tmp_path)
    before = {k: p.read_bytes() for k, p in first.items()}

    def disk_full(*args: object, **kwargs: object) -> None:  # a full disk cannot be made here
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(output, "save_site", disk_full)
    with pytest.raises(InputError, match="No space left"):
        write_outputs(sim, tmp_path)
    assert {k: p.read_bytes() for k, p in first.items()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scan.pcd", "site.toml", "truth.json"]
