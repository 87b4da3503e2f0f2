"""The motor driver against the simulated drive on a real pty pair, and the whole rotating
scanner: simulated VLP-16 packets over loopback UDP timed against the drive's encoder, one motor
revolution per scan, coverage checked and faults refused."""

from __future__ import annotations

import dataclasses
import itertools
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from hwrig import shared_data_dir
from scipy.spatial import cKDTree

from core.errors import DeviceError
from core.formats import load_cloud
from hardware.assembly import EncoderTrack, assemble_scan, save_scan
from hardware.lidar.decode import PacketDecoder
from hardware.lidar.simsensor import VLP16_VERTICAL_OFFSET_MM, returns_to_packets, send_packets
from hardware.motor.drive import ModbusDrive
from hardware.mount import lidar_to_scanner
from hardware.ptycable import PtyCable
from hardware.scanner import RotatingScanner
from hardware.scanslice import ScanSlice
from hardware.sim import make_scene, stream_slices
from hardware.sim.drive import SimDrive
from hardware.sim.lidar import VLP16_ELEVATION_DEG
from hardware.station_settings import MotorRegisters, MotorSettings, Station

FAST_RPM = 40.0  # 1.5 s per motor revolution in tests


@pytest.fixture
def drive_rig(cable: PtyCable) -> Iterator[tuple[SimDrive, ModbusDrive]]:
    settings = MotorSettings(
        port=cable.a_path, parity="N", baud=115200, speed_rpm=FAST_RPM, counts_per_rev=20000,
        speed_scale=10.0, registers=MotorRegisters(speed=40, command=41, status=50, encoder=60),
        poll_s=0.02, timeout=0.2, spinup_timeout=3.0,
    )  # fmt: skip
    sim = SimDrive(cable.b_path, settings, accel_rpm_s=400.0).start()
    drive = ModbusDrive(settings)
    drive.connect()
    try:
        yield sim, drive
    finally:
        drive.close()
        sim.stop()


def test_drive_speed_start_encoder_stop_with_a_custom_map(drive_rig) -> None:  # type: ignore[no-untyped-def]
    sim, drive = drive_rig
    drive.set_speed(FAST_RPM)
    assert drive.read_speed_setting() == FAST_RPM
    assert sim.model.regs[40] == 400  # speed_scale 10 units per rpm, at the configured address
    drive.start()
    time.sleep(0.3)
    a = drive.read_status()
    time.sleep(0.5)
    b = drive.read_status()
    assert a.running and b.at_speed and not b.fault
    rpm = (b.counts - a.counts) / 20000 / (b.stamp - a.stamp) * 60
    assert rpm == pytest.approx(FAST_RPM, rel=0.05)
    drive.stop()
    time.sleep(0.3)
    c = drive.read_status()
    assert not c.running and not c.at_speed
    drive.set_speed(-2.5)
    assert drive.read_speed_setting() == -2.5


def test_encoder_track_interpolates_and_finds_jumps_and_stalls() -> None:
    track = EncoderTrack(counts_per_rev=3600, expected_rpm=10.0)  # 600 counts/s
    for k in range(11):
        track.add(k * 0.1, k * 60)
    assert np.allclose(track.angle_at(np.array([0.05, 0.55])), np.radians([3.0, 33.0]))
    assert track.problems() == []
    assert track.rpm_between(0.0, 1.0) == pytest.approx(10.0)
    track.add(1.1, 660 + 400)
    assert any("jumped +46.0 degrees" in str(p) for p in track.problems())
    for k in range(12, 20):
        track.add(k * 0.1, 1060)
    assert any("stalled" in str(p) for p in track.problems())
    assert "not at speed" in str(track.speed_problem(1.2, 1.9) or "")


def _sim_packets(seconds: float) -> tuple[list[bytes], np.ndarray, np.ndarray]:
    """Simulated VLP-16 packets for ``seconds``, and the returns' ideal LiDAR-frame points."""
    scene = make_scene("table1-1", seed=2)
    n = round(seconds / 0.1)
    slices = list(itertools.islice(stream_slices(scene, seed=2, density=0.5), n))
    cat = {k: np.concatenate([s.info[k] for s in slices]) for k in ("laser", "range", "azimuth")}
    packets, packet_t = returns_to_packets(
        np.concatenate([s.time for s in slices]), cat["laser"], cat["range"],
        np.concatenate([s.intensity for s in slices]), spin_hz=scene.lidar.spin_hz,
        azimuth0=scene.lidar.azimuth0,
    )  # fmt: skip
    w = np.radians(VLP16_ELEVATION_DEG[cat["laser"]])
    a, r = cat["azimuth"], cat["range"]
    ideal = np.c_[r * np.cos(w) * np.sin(a), r * np.cos(w) * np.cos(a), r * np.sin(w)]
    return packets, packet_t, ideal


def _station(cable: PtyCable, port: int, **motor: object) -> Station:
    st = Station()
    st.lidar = dataclasses.replace(st.lidar, source="udp", host="127.0.0.1", port=port, timeout=1.0)
    st.motor = dataclasses.replace(
        st.motor,
        port=cable.a_path,
        parity="N",
        baud=115200,
        speed_rpm=FAST_RPM,
        poll_s=0.02,
        timeout=0.2,
        spinup_timeout=3.0,
        **motor,
    )
    return st


class _Rig:
    """A rotating scanner on a simulated drive (pty) and a simulated VLP-16 (UDP)."""

    def __init__(
        self,
        cable: PtyCable,
        drop: set[int] | None = None,
        pauses: dict[int, float] | None = None,
        **motor: object,
    ) -> None:
        import socket

        probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
        probe.close()
        self.station = _station(cable, port, **motor)
        self.sim = SimDrive(cable.b_path, self.station.motor, accel_rpm_s=400.0).start()
        self.scanner = RotatingScanner(self.station)
        self.packets, self.packet_t, self.ideal = _sim_packets(3.5)
        self.stop = threading.Event()
        self.port, self.drop, self.pauses = port, drop, pauses
        self.sending = 0  # index of the packet the sender is at

    def _counted(self) -> Iterator[bytes]:
        for i, packet in enumerate(self.packets):
            self.sending = i
            yield packet

    def revolution_ends(self) -> list[int]:
        """Indices of the packets that complete a LiDAR revolution (where the decoder cuts)."""
        decoder = PacketDecoder("VLP16")
        return [
            i
            for i, (t, packet) in enumerate(zip(self.packet_t, self.packets, strict=True))
            if decoder.feed(float(t), packet) is not None
        ]

    def start_sender(self) -> threading.Thread:
        t = threading.Thread(
            target=send_packets,
            daemon=True,
            args=(self._counted(), self.packet_t, "127.0.0.1", self.port),
            kwargs={"stop": self.stop, "drop": self.drop, "pauses": self.pauses},
        )
        t.start()
        return t


def _scan(rig: _Rig, fault: object = None) -> list[ScanSlice]:
    rig.scanner.connect()
    sender: threading.Thread | None = None
    out: list[ScanSlice] = []
    try:
        # the sensor streams before the motor is at speed, as a real one does
        sender = rig.start_sender()
        for s in rig.scanner.scan_slices(rig.stop):
            out.append(s)
            if fault is not None and len(out) == 3:
                fault()  # type: ignore[operator]
    finally:
        rig.stop.set()
        if sender is not None:
            sender.join()
        rig.scanner.disconnect()
        rig.sim.stop()
    return out


def test_one_motor_revolution_is_one_trusted_scan(cable: PtyCable, tmp_path: Path) -> None:
    rig = _Rig(cable)
    slices = _scan(rig)
    assert slices[-1].progress == 1.0
    assert [s.index for s in slices] == list(range(len(slices)))
    cloud = assemble_scan(slices, {"station": "test"})
    cov = cloud.metadata["coverage"]
    assert cov["turn_deg"] == 360.0 and cov["lost_packets"] == 0 and cov["problems"] == []
    assert cov["packets"] > 0 and len(cloud) == cov["points"] > 10_000
    t = cloud.fields["time"]
    assert t.min() >= 0.0 and t.max() == pytest.approx(60.0 / FAST_RPM, rel=0.1)
    assert np.all(np.diff(np.array([x.t for x in slices])) > 0)
    # saved per the contract and read back with time and ring
    save_scan(cloud, tmp_path / "scan.pcd")
    back = load_cloud(tmp_path / "scan.pcd")
    assert len(back) == len(cloud) and {"time", "ring", "intensity"} <= set(back.fields)
    assert np.array_equal(back.fields["ring"], cloud.fields["ring"])


def test_scanner_frame_is_the_mount_at_the_encoder_angle(cable: PtyCable) -> None:
    rig = _Rig(cable)
    rig.station.mount = dataclasses.replace(
        rig.station.mount, offset=[0.05, 0.0, 0.1], roll_deg=1.0, yaw_deg=-2.0
    )
    slices = _scan(rig)
    track, start = rig.scanner.track, rig.scanner.scan_start
    assert track is not None and start is not None
    mount = rig.station.mount.to_mount()
    s = slices[len(slices) // 2]
    # undo the motor rotation at the encoder's angle for each point's time, then the mount:
    # the LiDAR-frame points must be the simulated returns (less the decoder's beam offsets)
    theta = track.angle_at(start + s.time)
    c, sn = np.cos(-theta), np.sin(-theta)
    p = s.xyz.astype(np.float64)
    q = np.c_[c * p[:, 0] - sn * p[:, 1], sn * p[:, 0] + c * p[:, 1], p[:, 2]]
    lidar = (q - mount.translation) @ mount.rotation
    laser_of_ring = np.argsort(VLP16_ELEVATION_DEG)
    lidar[:, 2] -= VLP16_VERTICAL_OFFSET_MM[laser_of_ring[s.ring]] / 1000.0
    dist, _ = cKDTree(rig.ideal).query(lidar)
    r = np.linalg.norm(lidar, axis=1)
    assert np.all(dist <= 0.0012 + r * np.radians(0.011) + 1e-4 * r)  # float32 storage too
    # and the forward direction is exactly what the assembly computed
    back = lidar_to_scanner(
        lidar
        + np.c_[np.zeros((len(s), 2)), VLP16_VERTICAL_OFFSET_MM[laser_of_ring[s.ring]] / 1000],
        theta,
        mount,
    )
    assert np.allclose(back, p, atol=1e-4)


def test_encoder_jump_mid_scan_is_refused(cable: PtyCable) -> None:
    rig = _Rig(cable)
    with pytest.raises(DeviceError, match="jumped"):
        _scan(rig, fault=lambda: rig.sim.model.jump(3000))


def test_encoder_stall_mid_scan_is_refused(cable: PtyCable) -> None:
    rig = _Rig(cable)
    with pytest.raises(DeviceError, match=r"scan stopped: .*stalled") as got:
        _scan(rig, fault=lambda: rig.sim.model.stall(True))
    assert got.value.msg_id == "scan_stopped"  # each problem a reason the window says in turn
    assert "motor_encoder_stalled" in [p.id for p in got.value.figures["problems"]]


def test_motor_that_never_reaches_speed_is_refused(cable: PtyCable) -> None:
    rig = _Rig(cable)
    rig.sim.model.speed_factor = 0.7
    rig.station.motor.spinup_timeout = 0.8
    with pytest.raises(DeviceError, match="did not reach 40 rpm") as got:
        _scan(rig)
    assert got.value.msg_id == "motor_spinup_timeout" and got.value.figures["rpm"] == 40


def test_lost_packets_and_a_hole_make_the_scan_untrusted(cable: PtyCable) -> None:
    rig = _Rig(cable, drop=set(range(40, 2000, 9)), pauses={})
    assert rig.drop is not None and rig.pauses is not None

    def hole() -> None:  # 150 packets in a row: 0.2 s, 48 degrees of the motor's turn
        rig.drop.update(range(rig.sending + 10, rig.sending + 160))
        rig.pauses[rig.sending + 160] = 0.12  # and the next ones late (the decoder may then
        # cut an empty revolution, which the scanner skips)

    slices = _scan(rig, fault=hole)
    with pytest.raises(DeviceError, match="packets were lost"):
        assemble_scan(slices)
    # the hole is refused for itself, even where that much loss would be allowed
    with pytest.raises(DeviceError, match="degree gap in the motor angle between slices"):
        assemble_scan(slices, max_lost_fraction=1.0)
    cov = assemble_scan(slices, strict=False).metadata["coverage"]
    assert cov["lost_fraction"] > 0.05 and cov["max_gap_deg"] > 40.0


def test_a_loaded_computer_late_packets_and_slow_encoder_answers(cable: PtyCable) -> None:
    """The LiDAR's sender held up 80 ms just before a revolution's last packet, and every third
    encoder answer 60 ms after the drive latched it: the scan is trusted and its motor angles
    are the drive's own (LiDAR points timed by the sensor's clock, angles from quick reads)."""
    rig = _Rig(cable)
    rig.pauses = {i - 1: 0.08 for i in rig.revolution_ends()[3::3]}
    model = rig.sim.model
    truth: list[tuple[float, float]] = []
    calls = itertools.count()
    advance = model.advance

    def slow_answer() -> None:  # the server latches the encoder here, then answers late
        advance()
        truth.append((time.time(), model.position))
        if next(calls) % 3 == 0:
            time.sleep(0.06)

    model.advance = slow_answer  # type: ignore[method-assign]
    slices = _scan(rig)
    cov = assemble_scan(slices).metadata["coverage"]
    assert cov["problems"] == [] and cov["max_gap_deg"] < 1.2 * cov["slice_step_deg"]
    start = rig.scanner.scan_start
    assert start is not None
    t, pos = np.array(truth).T
    turn = np.interp(start + np.array([s.t for s in slices]), t, pos)
    true_deg = turn * 360.0 / rig.station.motor.counts_per_rev
    err = (np.degrees([s.motor_angle for s in slices]) - true_deg + 180.0) % 360.0 - 180.0
    assert np.abs(err).max() < 1.5, err


@pytest.mark.skipif(not shared_data_dir().is_dir(), reason="real recordings absent")
def test_pcap_replay_without_motor_is_a_scan_of_revolutions() -> None:
    st = Station()
    st.lidar = dataclasses.replace(
        st.lidar,
        source="pcap",
        pace=0.0,
        revolutions=3,
        pcap=str(shared_data_dir() / "mrpt_sample_velodyne_vlp16_gps.pcap"),
    )
    st.motor = dataclasses.replace(st.motor, port="none")
    scanner = RotatingScanner(st)
    slices = list(scanner.scan_slices(threading.Event()))
    scanner.disconnect()
    assert [len(s) for s in slices] == [18790, 18701, 18678]
    cloud = assemble_scan(slices, strict=False)
    assert len(cloud) == 18790 + 18701 + 18678 and cloud.metadata["coverage"]["lost_packets"] == 0


def test_simulated_scanner_through_the_protocol() -> None:
    from hardware.factory import open_scanner
    from hardware.protocols import Scanner
    from hardware.station import default_station_path, load_station

    st = load_station(default_station_path())
    st.sim.realtime = 0.0
    st.sim.density = 0.05
    scanner = open_scanner(st)
    assert isinstance(scanner, Scanner)
    scanner.connect()
    cloud = assemble_scan(scanner.scan_slices(threading.Event()))
    assert cloud.metadata["coverage"]["turn_deg"] == 360.0 and len(cloud) > 10_000
    stop = threading.Event()
    st.sim.realtime = 20.0  # 40 s of scanning in about 2 s: slices arrive paced
    t0 = time.monotonic()
    first = []
    for s in scanner.scan_slices(stop):
        first.append(s)
        if len(first) == 10:
            stop.set()
    assert len(first) == 10 and time.monotonic() - t0 >= 0.9 * first[-1].time.max() / 20.0
