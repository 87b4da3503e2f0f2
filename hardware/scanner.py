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
from pathlib import Path

from core.errors import DeviceError
from hardware.assembly import EncoderTrack
from hardware.lidar.pcap import paced, read_pcap_packets
from hardware.lidar.receiver import PacketCounter, UdpReceiver
from hardware.motor.drive import ModbusDrive
from hardware.motor.messages import M_FAULT, M_SPINUP
from hardware.protocols import DeviceState
from hardware.recording import RecordingWriter
from hardware.scanslice import ScanSlice
from hardware.slicing import AssemblySettings, LiveReadings, SliceMaker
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
        self.maker: SliceMaker | None = None
        self.scan_start: float | None = None  # host time of the scan's first point
        self.record = True  # keep the raw packets and encoder readings of each scan
        self.keep_lidar = False  # also keep LiDAR-frame points and angles in each slice
        self.record_parent: Path | None = None  # where recordings are made (None: temp dir)
        self.recording: Path | None = None  # the last complete scan's recording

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
    def _spin_up(self, drive: ModbusDrive, track: EncoderTrack, live: LiveReadings) -> float:
        """Start the motor and wait until it turns at its speed; returns the host time from
        which the LiDAR's returns are used."""
        m = self.station.motor
        drive.set_speed(m.speed_rpm)
        drive.start()
        deadline = time.monotonic() + m.spinup_timeout
        window = max(0.3, 6 * m.poll_s)  # speed measured over the last readings
        while time.monotonic() < deadline:
            status = drive.read_status()
            track.add(status.stamp, status.counts, status.spread)
            live.append((status.t_start, status.t_end, status.counts))
            if status.fault:
                raise DeviceError.of(M_FAULT)
            measured = track.rpm_between(status.stamp - window, status.stamp)
            if (
                status.at_speed
                and math.isfinite(measured)
                and abs(measured - m.speed_rpm) <= m.speed_tolerance * m.speed_rpm
            ):
                return status.t_end
            time.sleep(m.poll_s)
        rpm = track.rpm_between(track.last_time - window, track.last_time)
        raise DeviceError.of(M_SPINUP, rpm=m.speed_rpm, timeout=m.spinup_timeout, measured=rpm)

    def _poll(self, drive: ModbusDrive, live: LiveReadings, halt: threading.Event) -> None:
        while not halt.is_set():
            try:
                counts, t0, t1 = drive.read_encoder_span()
            except DeviceError as err:
                live.errors.append(err)
                return
            live.append((t0, t1, counts))
            halt.wait(self.station.motor.poll_s)

    def _packets(self, stop: threading.Event) -> Iterator[tuple[float, bytes]]:
        if self._rx is not None:
            yield from self._rx.packets(stop)
        elif self._pcap is not None:
            yield from paced(self._pcap, self.station.lidar.pace, stop)
        else:
            raise DeviceError("scanner is not connected")

    def _recorded(
        self, packets: Iterator[tuple[float, bytes]], writer: RecordingWriter | None
    ) -> Iterator[tuple[float, bytes]]:
        for stamp, data in packets:
            if writer is not None:
                writer.packet(stamp, data)
            yield stamp, data

    # ----- the scan -----
    def scan_slices(self, stop: threading.Event) -> Iterator[ScanSlice]:
        """The scan's slices; after a complete one (not stopped) its raw recording is in
        ``self.recording`` (a hidden directory under ``record_parent``, to be kept or removed)."""
        if self._state == DeviceState.DISCONNECTED:
            self.connect()
        m = self.station.motor
        settings = AssemblySettings.from_station(self.station)
        drive = self.drive
        live = LiveReadings(4 * m.poll_s + m.timeout * (m.retries + 1) + 0.5)
        self.track = settings.new_track()  # the spin-up's readings and speed
        self.recording = None
        writer = RecordingWriter(self.record_parent) if self.record else None
        halt = threading.Event()
        poller: threading.Thread | None = None
        self._state = DeviceState.BUSY
        complete = False
        try:
            ready = -math.inf
            if drive is not None:
                ready = self._spin_up(drive, self.track, live)
                poller = threading.Thread(
                    target=self._poll, args=(drive, live, halt), daemon=True, name="encoder-poll"
                )
                poller.start()
            maker = SliceMaker(
                settings, self.station.mount.to_mount(), live, ready, keep_lidar=self.keep_lidar
            )
            self.maker = maker
            self.counter = maker.counter
            self.track = maker.track
            packets = self._recorded(self._packets(stop), writer)
            for piece in maker.slices(packets):
                self.scan_start = maker.scan_start
                yield piece
            complete = not stop.is_set()
        finally:
            halt.set()
            if poller is not None:
                poller.join(timeout=2.0)
            if drive is not None:
                with contextlib.suppress(DeviceError):
                    drive.stop()
            self._state = DeviceState.CONNECTED
            if writer is not None:
                if complete:
                    self.recording = writer.finish(
                        live.take(0, len(live.readings)),
                        settings,
                        self.station.mount,
                        ready=ready,
                        lost_packets=self.counter.lost,
                        scanner=self.name,
                    )
                else:
                    writer.discard()
