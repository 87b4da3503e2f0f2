"""The simulated scanner through the Scanner protocol: the simulator's slices (hardware.sim
stream_slices) delivered at real time or faster, so the GUI and the CLI cannot tell it from the
real rotating scanner."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator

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
        from hardware.sim import stream_slices

        if self._scene is None:
            self.connect()
        sim = self.station.sim
        factor = sim.realtime
        self._state = DeviceState.BUSY
        start = time.monotonic()
        try:
            for s in stream_slices(self._scene, density=sim.density, seed=sim.seed):
                if stop.is_set():
                    return
                if factor > 0:
                    # a slice is delivered once its last return has been "measured"
                    due = start + (s.t + (s.time.max() - s.t if len(s) else 0.0)) / factor
                    wait = due - time.monotonic()
                    if wait > 0 and stop.wait(wait):
                        return
                yield s
        finally:
            self._state = DeviceState.CONNECTED
