"""The real rotating scanner: a Velodyne (live over UDP, or a pcap replay) on a Modbus motor
drive; each LiDAR revolution becomes a ScanSlice in the scanner frame, one motor revolution
makes a scan (Scanner protocol)."""

from __future__ import annotations

import contextlib
import dataclasses
import math
import threading
import time
from collections.abc import Iterator

import numpy as np

from core.errors import DeviceError
from hardware.assembly import TWO_PI, EncoderTrack
from hardware.lidar.decode import PacketDecoder, Revolution
from hardware.lidar.pcap import paced, read_pcap_packets
from hardware.lidar.receiver import PacketCounter, UdpReceiver
from hardware.motor.drive import ModbusDrive
from hardware.mount import lidar_to_scanner
from hardware.protocols import DeviceState
from hardware.scanslice import ScanSlice
from hardware.station_settings import Station


class RotatingScanner:
    """LiDAR + motor drive from the station file (Scanner protocol)."""

    def __init__(self, station: Station) -> None:
        self.station = station
        self.name = f"{station.lidar.model} ({station.lidar.source})"
        self._state = DeviceState.DISCONNECTED
        self._rx: UdpReceiver | None = None
        self._pcap: list[tuple[float, bytes]] | None = None
        self.drive: ModbusDrive | None = None
        self._sim_parts: list[object] = []  # pty cable and simulated drive when motor port "sim"
        self.counter = PacketCounter()
        self.track: EncoderTrack | None = None
        self.scan_start: float | None = None  # host time of the scan's first point

    @property
    def state(self) -> DeviceState:
        return self._state

    def connect(self) -> None:
        lidar, motor = self.station.lidar, self.station.motor
        try:
            if lidar.source == "udp":
                self._rx = UdpReceiver(
                    lidar.host,
                    lidar.port,
                    sensor_address=lidar.sensor_address,
                    timeout=lidar.timeout,
                )
                self._rx.open()
            elif lidar.source == "pcap":
                self._pcap = read_pcap_packets(lidar.pcap)
            if motor.port == "sim":
                self.drive = self._simulated_drive()
            elif motor.port != "none":
                self.drive = ModbusDrive(motor)
            if self.drive is not None:
                self.drive.connect()
        except BaseException:
            self.disconnect()
            raise
        self._state = DeviceState.CONNECTED

    def _simulated_drive(self) -> ModbusDrive:
        from hardware.ptycable import PtyCable
        from hardware.sim.drive import SimDrive

        cable = PtyCable()
        settings = dataclasses.replace(self.station.motor, port=cable.a_path, parity="N")
        sim = SimDrive(cable.b_path, settings, accel_rpm_s=10.0).start()
        self._sim_parts = [sim, cable]
        return ModbusDrive(settings)

    def disconnect(self) -> None:
        if self._rx is not None:
            self._rx.close()
        self._rx = None
        if self.drive is not None:
            with contextlib.suppress(DeviceError):
                self.drive.stop()
            self.drive.close()
        self.drive = None
        for part in self._sim_parts:
            with contextlib.suppress(Exception):
                part.stop() if hasattr(part, "stop") else part.close()  # type: ignore[attr-defined]
        self._sim_parts = []
        self._state = DeviceState.DISCONNECTED

    # ----- the motor -----
    def _spin_up(self, drive: ModbusDrive, track: EncoderTrack) -> None:
        m = self.station.motor
        drive.set_speed(m.speed_rpm)
        drive.start()
        deadline = time.monotonic() + m.spinup_timeout
        window = max(0.3, 6 * m.poll_s)  # speed measured over the last readings
        while time.monotonic() < deadline:
            status = drive.read_status()
            track.add(status.stamp, status.counts, status.spread)
            if status.fault:
                raise DeviceError("motor drive reports a fault; check the drive and its display")
            measured = track.rpm_between(status.stamp - window, status.stamp)
            if (
                status.at_speed
                and math.isfinite(measured)
                and abs(measured - m.speed_rpm) <= m.speed_tolerance * m.speed_rpm
            ):
                return
            time.sleep(m.poll_s)
        rpm = track.rpm_between(track.last_time - window, track.last_time)
        raise DeviceError(
            f"motor did not reach {m.speed_rpm:g} rpm within {m.spinup_timeout:g} s "
            f"(measured {rpm:.3f} rpm)"
        )

    def _poll(
        self,
        drive: ModbusDrive,
        track: EncoderTrack,
        lock: threading.Lock,
        halt: threading.Event,
        errors: list[BaseException],
    ) -> None:
        while not halt.is_set():
            try:
                counts, stamp, spread = drive.read_encoder_stamped()
            except DeviceError as err:
                errors.append(err)
                return
            with lock:
                track.add(stamp, counts, spread)
            halt.wait(self.station.motor.poll_s)

    def _packets(self, stop: threading.Event) -> Iterator[tuple[float, bytes]]:
        if self._rx is not None:
            self.counter = self._rx.counter
            yield from self._rx.packets(stop)
        elif self._pcap is not None:
            self.counter = PacketCounter()
            for stamp, data in paced(self._pcap, self.station.lidar.pace, stop):
                self.counter.add(data)
                yield stamp, data
        else:
            raise DeviceError("scanner is not connected")

    # ----- the scan -----
    def scan_slices(self, stop: threading.Event) -> Iterator[ScanSlice]:
        if self._state == DeviceState.DISCONNECTED:
            self.connect()
        m = self.station.motor
        mount = self.station.mount.to_mount()
        drive = self.drive
        track = EncoderTrack(
            m.counts_per_rev, m.speed_rpm, m.speed_tolerance, stall_seconds=max(0.2, 4 * m.poll_s)
        )
        self.track = track
        lock = threading.Lock()
        halt = threading.Event()
        errors: list[BaseException] = []
        poller: threading.Thread | None = None
        self._state = DeviceState.BUSY
        try:
            if drive is not None:
                self._spin_up(drive, track)
                poller = threading.Thread(
                    target=self._poll,
                    args=(drive, track, lock, halt, errors),
                    daemon=True,
                    name="encoder-poll",
                )
                poller.start()
            ready = time.time()  # returns measured while the motor was ramping are not used
            yield from self._revolutions(stop, track, lock, errors, mount, drive is not None, ready)
        finally:
            halt.set()
            if poller is not None:
                poller.join(timeout=2.0)
            if drive is not None:
                with contextlib.suppress(DeviceError):
                    drive.stop()
            self._state = DeviceState.CONNECTED

    def _angles(
        self,
        rev: Revolution,
        track: EncoderTrack,
        lock: threading.Lock,
        errors: list[BaseException],
    ) -> np.ndarray:
        """Motor angle per point; waits for a quick encoder reading after the revolution's end
        (a slow one is used only when no quick one comes within ``10 * poll_s``)."""
        m = self.station.motor
        deadline = time.monotonic() + 4 * m.poll_s + m.timeout * (m.retries + 1) + 0.5
        end = float(rev.time.max())
        settle: float | None = None
        while True:
            if errors:
                raise DeviceError(f"motor encoder could not be read: {errors[0]}") from errors[0]
            with lock:
                if track.last_time >= end:
                    now = time.monotonic()
                    settle = now + 10 * m.poll_s if settle is None else settle
                    if track.last_quick_time >= end or now > settle:
                        return track.angle_at(rev.time)
            if time.monotonic() > deadline:
                raise DeviceError("motor encoder readings stopped arriving")
            time.sleep(m.poll_s / 4)

    def _revolutions(
        self,
        stop: threading.Event,
        track: EncoderTrack,
        lock: threading.Lock,
        errors: list[BaseException],
        mount: object,
        has_motor: bool,
        ready: float,
    ) -> Iterator[ScanSlice]:
        lidar = self.station.lidar
        # on the motor every slice is one LiDAR turn, cut at one azimuth, so slice steps are even
        decoder = PacketDecoder(lidar.model, cut_angle=0.0 if has_motor else None)
        start_t: float | None = None
        a0 = 0.0
        index = 0
        slow = 0
        seen = lost = 0
        packets = self._packets(stop)
        finished = False
        while not finished:
            rev: Revolution | None = None
            for stamp, data in packets:
                rev = decoder.feed(stamp, data)
                if rev is not None:
                    break
            else:
                rev = decoder.finish()
                finished = True
            if rev is not None and len(rev.time) == 0:
                rev = None  # the decoder can cut an empty revolution after a hole and a late packet
            if rev is not None and has_motor and rev.time.min() < ready:
                rev = _select(rev, rev.time >= ready)
            if rev is None or len(rev.time) == 0:
                if finished:
                    return
                continue
            if has_motor:
                angles = self._angles(rev, track, lock, errors)
            else:
                angles = np.zeros(len(rev.time))
            if start_t is None:
                start_t, a0 = float(rev.time.min()), float(angles[np.argmin(rev.time)])
                self.scan_start = start_t
            turned = angles - a0
            keep = turned < TWO_PI if has_motor else np.ones(len(turned), dtype=bool)
            xyz = lidar_to_scanner(rev.xyz[keep], angles[keep], mount)  # type: ignore[arg-type]
            received, lost_now = self.counter.received, self.counter.lost
            problems: list[str] = []
            if has_motor:
                with lock:
                    problems = track.problems()
                    t_end = float(rev.time.max())
                    t_from = max(ready, t_end - max(1.0, 20 * self.station.motor.poll_s))
                    speed = track.speed_problem(t_from, t_end) if t_end - t_from >= 0.5 else None
                slow = slow + 1 if speed and index > 0 else 0
                if speed and slow >= 3:  # a wrong speed that lasts, not a stall seen early
                    problems.append(speed)
                progress = float(min(1.0, turned.max() / TWO_PI))
            else:
                progress = min(1.0, (index + 1) / max(1, lidar.revolutions))
            first = int(np.argmin(rev.time))
            yield ScanSlice(
                index=index,
                t=float(rev.time[first] - start_t),
                motor_angle=float(angles[first] % TWO_PI),
                progress=progress,
                xyz=xyz.astype(np.float32),
                intensity=rev.intensity[keep],
                ring=rev.ring[keep],
                time=rev.time[keep] - start_t,
                info={
                    "packets": received - seen,
                    "lost_packets": lost_now - lost,
                    "problems": problems,
                },
            )
            seen, lost = received, lost_now
            if problems:
                raise DeviceError("scan stopped: " + "; ".join(problems))
            index += 1
            if (has_motor and progress >= 1.0) or (not has_motor and index >= lidar.revolutions):
                return


def _select(rev: Revolution, keep: np.ndarray) -> Revolution:
    return Revolution(rev.xyz[keep], rev.intensity[keep], rev.ring[keep], rev.time[keep], rev.stamp)
