"""The simulated scanner through the Scanner protocol: the simulator's slices (hardware.sim
stream_slices) delivered at real time or faster, so the GUI and the CLI cannot tell it from the
real rotating scanner."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from pathlib import Path

from hardware.mount import LidarMount
from hardware.protocols import DeviceState
from hardware.scanslice import ScanSlice
from hardware.station_settings import Station


def sensor_mount(station: Station) -> LidarMount:
    """Where the simulated LiDAR really sits: ``[sim] mount_error`` on the nominal mount."""
    from hardware.sim.scene import SIM_MOUNT
    from hardware.station_settings import SimMountError

    error = station.sim.mount_error
    return SIM_MOUNT if error == SimMountError() else error.to_mount()


def assembly_mount(station: Station) -> LidarMount:
    """What the simulated scanner assembles with: the station's ``[mount]``; left all zeros
    (never calibrated) it is the simulator's default seat, as a factory-set station would be."""
    from hardware.sim.scene import SIM_MOUNT
    from hardware.station_settings import MountSettings

    return SIM_MOUNT if station.mount == MountSettings() else station.mount.to_mount()


class SimScanner:
    """A simulated truck under the simulated rotating VLP-16 ([sim] table of the station)."""

    def __init__(self, station: Station) -> None:
        self.station = station
        sim = station.sim
        self.name = f"simulated VLP-16 ({sim.truck}, seed {sim.seed})"
        self._state = DeviceState.DISCONNECTED
        self._scene = None
        self.record = False  # go the live path: packets + encoder readings, kept as a recording
        self.record_parent: Path | None = None  # where recordings are made (None: temp dir)
        self.recording: Path | None = None  # the last complete recorded scan's recording

    @property
    def state(self) -> DeviceState:
        return self._state

    def connect(self) -> None:
        from hardware.sim import make_scene
        from hardware.sim.parking import ParkingChoice

        sim = self.station.sim
        self._scene = make_scene(
            sim.truck,
            seed=sim.seed,
            side=sim.side or None,
            rear=sim.rear or None,
            hard=tuple(sim.hard),
            mount=sensor_mount(self.station),
            assumed_mount=assembly_mount(self.station),
            load=sim.load or None,
            dark={"yes": True, "no": False}.get(sim.dark),
            parking=ParkingChoice(sim.parking),
        )
        self._state = DeviceState.CONNECTED

    def disconnect(self) -> None:
        self._state = DeviceState.DISCONNECTED

    @property
    def scene(self):  # type: ignore[no-untyped-def]
        """The simulated scene (for its truth); None before connect."""
        return self._scene

    def scan_slices(self, stop: threading.Event) -> Iterator[ScanSlice]:
        """The scan's slices; with ``record`` they come from the simulated packets and encoder
        readings through the live scanner's path, and after a complete scan its raw recording is
        in ``self.recording`` (as RotatingScanner)."""
        if self._scene is None:
            self.connect()
        self._state = DeviceState.BUSY
        self.recording = None
        start = time.monotonic()
        try:
            source = self._recorded_slices(stop) if self.record else self._sim_slices()
            for s in source:
                if stop.is_set():
                    return
                if not self._wait_for(s, start, stop):
                    return
                yield s
        finally:
            self._state = DeviceState.CONNECTED

    def _wait_for(self, s: ScanSlice, start: float, stop: threading.Event) -> bool:
        """Hold a slice until its last return has been "measured" (False: stopped meanwhile)."""
        factor = self.station.sim.realtime
        if factor <= 0 or not len(s):
            return True
        wait = start + float(s.time.max()) / factor - time.monotonic()
        return not (wait > 0 and stop.wait(wait))

    def _sim_slices(self) -> Iterator[ScanSlice]:
        from hardware.sim import stream_slices

        sim = self.station.sim
        return stream_slices(self._scene, density=sim.density, seed=sim.seed)

    def _recorded_slices(self, stop: threading.Event) -> Iterator[ScanSlice]:
        from hardware.recording import RecordingWriter
        from hardware.sim.recording import (
            HOST_T0,
            mount_settings,
            simulated_readings,
            streamed_packets,
        )
        from hardware.slicing import AssemblySettings, RecordedReadings, SliceMaker

        sim = self.station.sim
        settings = AssemblySettings.from_station(self.station)
        readings = simulated_readings(self._scene, settings, HOST_T0)
        mount = mount_settings(assembly_mount(self.station))
        maker = SliceMaker(settings, mount.to_mount(), RecordedReadings(readings), HOST_T0)
        writer = RecordingWriter(self.record_parent)
        complete = False

        def packets() -> Iterator[tuple[float, bytes]]:
            for stamp, data in streamed_packets(self._scene, density=sim.density, seed=sim.seed):
                writer.packet(stamp, data)
                yield stamp, data

        try:
            yield from maker.slices(packets())
            complete = not stop.is_set()
        finally:
            if complete:
                self.recording = writer.finish(
                    readings,
                    settings,
                    mount,
                    ready=HOST_T0,
                    lost_packets=maker.counter.lost,
                    scanner=self.name,
                )
            else:
                writer.discard()
