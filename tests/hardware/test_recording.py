"""Raw recordings: a scan from the simulated VLP-16 sent over real UDP loopback, timed against the
simulated drive on a pty pair, is recorded as it runs and assembled again from the recording,
bit for bit, by the live scanner's own path."""

from __future__ import annotations

import json
import threading
from pathlib import Path

import numpy as np
import pytest
import velodyne_decoder as vd
from test_motor_scanner import _Rig, _scan

from core.errors import DeviceError, InputError
from hardware.assembly import assemble_scan
from hardware.lidar.pcapfile import PcapWriter, iter_pcap_udp
from hardware.ptycable import PtyCable
from hardware.recording import (
    assemble_recording,
    keep_recording,
    load_recording,
    recording_slices,
    scan_metadata,
)
from hardware.scanner import RotatingScanner
from hardware.station_settings import MountSettings


def test_pcap_keeps_every_arrival_stamp_and_opens_in_velodyne_decoder(tmp_path: Path) -> None:
    rng = np.random.default_rng(1)
    stamps = 1.7e9 + np.sort(rng.uniform(0, 3600, 500))
    stamps[:3] = [1.7e9, 1.7e9 + 0.999999999, 1.7e9 + 1e-9]
    payloads = [rng.integers(0, 256, vd.PACKET_SIZE, dtype=np.uint8).tobytes() for _ in stamps]
    with PcapWriter(tmp_path / "x.pcap") as w:
        for t, p in zip(stamps, payloads, strict=True):
            w.write(float(t), p)
    back = list(iter_pcap_udp(tmp_path / "x.pcap"))
    assert [t for t, _ in back] == [float(t) for t in stamps]  # exact, not approximately
    assert [p for _, p in back] == payloads
    theirs = list(vd.util.iter_pcap(str(tmp_path / "x.pcap")))  # dpkt's Ethernet/IP/UDP parse
    assert [float(t) for t, _ in theirs] == [float(t) for t in stamps]  # dpkt: Decimal
    assert [bytes(p) for _, p in theirs] == payloads


def _recorded_scan(cable: PtyCable, tmp_path: Path) -> tuple[_Rig, list, Path]:
    rig = _Rig(cable)
    rig.scanner.record_parent = tmp_path / "work"
    slices = _scan(rig)
    assert rig.scanner.recording is not None
    return rig, slices, rig.scanner.recording


def test_replay_gives_the_live_scan_back_bit_for_bit(cable: PtyCable, tmp_path: Path) -> None:
    rig, slices, rec_dir = _recorded_scan(cable, tmp_path)
    live = assemble_scan(slices, scan_metadata(rig.scanner.name, slices))
    kept = keep_recording(rec_dir, tmp_path / "scan.recording")
    info = json.loads((kept / "recording.json").read_text())
    assert info["format"] == "truckloc-recording" and info["version"] == 1
    assert info["lidar_model"] == "VLP16" and info["counts_per_rev"] == 36000
    assert info["packets"] > 1000 and info["readings"] > 50 and info["lost_packets"] == 0
    header, *rows = (kept / "encoder.csv").read_text().splitlines()
    assert header == "t_start,t_end,counts" and len(rows) == info["readings"]
    rec = load_recording(kept)
    again = assemble_recording(rec)
    assert len(again) == len(live) > 10_000
    assert np.array_equal(again.xyz, live.xyz)
    for name in ("intensity", "ring", "time"):
        assert again.fields[name].dtype == live.fields[name].dtype
        assert np.array_equal(again.fields[name], live.fields[name]), name
    assert again.metadata == live.metadata
    # another mount gives another cloud (the mount is a parameter, not baked in)
    other = assemble_recording(rec, MountSettings(roll_deg=0.5))
    assert len(other) == len(live) and not np.allclose(other.xyz, live.xyz, atol=1e-3)
    # and the LiDAR-frame points with their motor angles, for mount calibration
    first = next(iter(recording_slices(rec, keep_lidar=True)))
    assert first.info["lidar_xyz"].shape == (len(first), 3) and len(first.info["angles"]) == len(
        first
    )


def test_a_stopped_scan_leaves_no_recording(cable: PtyCable, tmp_path: Path) -> None:
    rig = _Rig(cable)
    work = tmp_path / "work"
    rig.scanner.record_parent = work
    rig.scanner.connect()
    sender = rig.start_sender()
    stop = threading.Event()
    try:
        for k, _s in enumerate(rig.scanner.scan_slices(stop)):
            if k == 2:
                stop.set()
    finally:
        rig.stop.set()
        sender.join()
        rig.scanner.disconnect()
        rig.sim.stop()
    assert rig.scanner.recording is None and list(work.iterdir()) == []


def test_a_bad_recording_is_named(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="not a directory"):
        load_recording(tmp_path / "nothing")
    (tmp_path / "r").mkdir()
    with pytest.raises(InputError, match=r"no recording\.json"):
        load_recording(tmp_path / "r")
    (tmp_path / "r" / "recording.json").write_text(
        '{"format": "truckloc-recording", "station": {}}'
    )
    with pytest.raises(InputError, match=r"no lidar\.pcap"):
        load_recording(tmp_path / "r")


def test_a_recording_whose_encoder_stops_is_refused(cable: PtyCable, tmp_path: Path) -> None:
    rig, _slices, rec_dir = _recorded_scan(cable, tmp_path)
    csv = rec_dir / "encoder.csv"
    rows = csv.read_text().splitlines()
    csv.write_text("\n".join(rows[: len(rows) // 2]) + "\n")
    with pytest.raises(DeviceError, match="readings stopped arriving"):
        assemble_recording(load_recording(rec_dir))
    assert isinstance(rig.scanner, RotatingScanner)
