"""The simulated station without any device: ``truckloc scan`` writes a raw recording beside the
scan, ``truckloc replay`` of it gives the scan back bit for bit, and ``truckloc calibrate-mount``
on it finds the simulator's LiDAR seat and writes it into a copy of the station file."""

from __future__ import annotations

import dataclasses
import math
import shutil
import threading
import tomllib
from pathlib import Path

import numpy as np
import pytest

from core.formats import load_cloud
from hardware.recording import load_recording
from hardware.sim.scene import SIM_MOUNT
from hardware.sim.sim_scanner import SimScanner
from hardware.station import load_station, save_station
from truckloc_gui.cli import main

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def scanned(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """A scan of resources/station_sim.toml (sparser and faster than real time)."""
    work = tmp_path_factory.mktemp("simrec")
    st = load_station(ROOT / "resources" / "station_sim.toml")
    st.sim = dataclasses.replace(st.sim, density=0.3, realtime=0.0)
    station = work / "station.toml"
    save_station(st, station)
    out = work / "s1"
    assert main(["scan", "--station", str(station), "--out", str(out), "--quiet"]) == 0
    return station, out


def test_scan_of_the_simulated_station_writes_a_recording(scanned: tuple[Path, Path]) -> None:
    _station, out = scanned
    assert sorted(p.name for p in out.iterdir()) == ["recording", "scan.pcd"]
    rec = load_recording(out / "recording")
    assert rec.info["scanner"].startswith("simulated VLP-16 (table1-1, seed 0)")
    assert rec.info["packets"] > 10_000 and rec.info["readings"] > 500
    assert rec.info["lost_packets"] == 0
    assert [p.name for p in out.parent.iterdir() if p.name.startswith(".")] == []


def test_replay_of_the_simulated_recording_is_the_scan_bit_for_bit(
    scanned: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    _station, out = scanned
    again = tmp_path / "again.pcd"
    code = main(["replay", str(out / "recording"), "--out", str(again),
                 "--compare", str(out / "scan.pcd")])  # fmt: skip
    printed = capsys.readouterr().out
    assert code == 0 and "bit for bit" in printed, printed
    a, b = load_cloud(again), load_cloud(out / "scan.pcd")
    assert len(a) == len(b) > 1_000_000 and np.array_equal(a.xyz, b.xyz)
    assert np.array_equal(a.fields["time"], b.fields["time"])


def test_calibrate_mount_on_the_simulated_recording_writes_the_seat(
    scanned: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    station, out = scanned
    copy = tmp_path / "station_copy.toml"
    shutil.copy(station, copy)
    assert main(["calibrate-mount", str(out / "recording"), "--station", str(copy)]) == 0
    assert "written to" in capsys.readouterr().out
    mount = tomllib.loads(copy.read_text())["mount"]
    # the station's [mount] is all zeros (never calibrated): the simulator's seat is found
    assert abs(mount["roll_deg"] - math.degrees(SIM_MOUNT.roll)) < 0.03
    assert abs(mount["pitch_deg"] - math.degrees(SIM_MOUNT.pitch)) < 0.03
    assert abs(mount["offset"][0] - SIM_MOUNT.offset[0]) < 0.005
    assert abs(mount["offset"][1] - SIM_MOUNT.offset[1]) < 0.005
    assert tomllib.loads(station.read_text())["mount"]["roll_deg"] == 0.0  # the original kept
    assert load_station(copy).sim == load_station(station).sim  # only [mount] written


def test_a_stopped_simulated_scan_leaves_no_recording(tmp_path: Path) -> None:
    st = load_station(ROOT / "resources" / "station_sim.toml")
    st.sim = dataclasses.replace(st.sim, density=0.05, realtime=0.0)
    scanner = SimScanner(st)
    scanner.record, scanner.record_parent = True, tmp_path
    stop = threading.Event()
    gen = scanner.scan_slices(stop)
    for k, _s in enumerate(gen):
        if k == 3:
            stop.set()
    gen.close()
    assert scanner.recording is None and list(tmp_path.iterdir()) == []
