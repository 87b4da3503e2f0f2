"""A simulated motor turn written as a raw recording: the packets the VLP-16 would have sent
(host-stamped as they would arrive) and the readings the drive would have given, with no network
or serial line in between, so the mount calibration is tried on recordings read back through the
live scanner's own path."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from hardware.lidar.simsensor import returns_to_packets
from hardware.recording import RecordingWriter, keep_recording
from hardware.sim.scan import _check_density, _returns_between
from hardware.sim.scene import Scene
from hardware.slicing import AssemblySettings, Reading
from hardware.station_settings import MountSettings, Station

HOST_T0 = 1_700_000_000.0  # host clock at the scan's start, s
READING_SPAN = 0.002  # s each simulated encoder transaction takes


def simulated_readings(scene: Scene, settings: AssemblySettings, t0: float) -> list[Reading]:
    """Encoder readings every ``poll_s`` from before the scan to after its end."""
    lidar = scene.lidar
    t = np.arange(-0.5, lidar.duration + 1.0, settings.poll_s)
    angle = lidar.motor0 + lidar.motor_rate * t
    counts = np.rint(angle / (2.0 * math.pi) * settings.counts_per_rev).astype(np.int64)
    half = READING_SPAN / 2.0
    return [
        (float(t0 + a - half), float(t0 + a + half), int(c)) for a, c in zip(t, counts, strict=True)
    ]


def write_sim_recording(
    scene: Scene,
    parent: str | Path,
    station: Station,
    *,
    density: float = 1.0,
    seed: int | None = None,
    mount: MountSettings | None = None,
    name: str = "recording",
) -> Path:
    """One simulated motor turn of ``scene`` as the recording ``parent/name``; it names
    ``mount`` (default the station's ``[mount]``) as the one it was taken with."""
    density = _check_density(density)
    seed = scene.seed if seed is None else int(seed)
    lidar = scene.lidar
    r = _returns_between(scene, 0, lidar.n_sequences, density, seed)
    packets, packet_t = returns_to_packets(
        r.time, r.laser, r.range, r.intensity, spin_hz=lidar.spin_hz, azimuth0=lidar.azimuth0
    )
    settings = AssemblySettings.from_station(station)
    writer = RecordingWriter(parent)
    try:
        for stamp, data in zip(packet_t, packets, strict=True):
            writer.packet(HOST_T0 + float(stamp), data)
        done = writer.finish(
            simulated_readings(scene, settings, HOST_T0),
            settings,
            mount if mount is not None else station.mount,
            ready=HOST_T0,
            lost_packets=0,
            scanner="simulated recording",
        )
    except BaseException:
        writer.discard()
        raise
    return keep_recording(done, Path(parent) / name)
