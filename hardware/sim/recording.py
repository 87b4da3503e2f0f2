"""A simulated motor turn written as a raw recording: the packets the VLP-16 would have sent
(host-stamped as they would arrive) and the readings the drive would have given, with no network
or serial line in between, so the mount calibration is tried on recordings read back through the
live scanner's own path."""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from hardware.lidar.packets import (
    LASERS,
    SEQUENCE_S,
    SEQUENCES_PER_PACKET,
    encode_vlp16,
    sequences_from_returns,
)
from hardware.lidar.simsensor import returns_to_packets, sequence_of
from hardware.mount import LidarMount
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


CHUNK_PACKETS = 100  # packets simulated together when streamed (0.13 s of the LiDAR's spin)
OVERRUN_S = 0.5  # the motor turns on a little past the full turn, as a real drive does


def streamed_packets(
    scene: Scene, *, density: float = 1.0, seed: int | None = None
) -> Iterator[tuple[float, bytes]]:
    """The turn's packets (host stamp, payload) a chunk at a time, so a simulated scan that is
    recorded still delivers its first slice at once; every packet of the turn and of
    ``OVERRUN_S`` after it (the slicing cuts the turn at 360 degrees), empty ones too."""
    density = _check_density(density)
    seed = scene.seed if seed is None else int(seed)
    lidar = scene.lidar
    step = CHUNK_PACKETS * SEQUENCES_PER_PACKET
    end = lidar.n_sequences + int(OVERRUN_S / lidar.sequence_s)
    for seq0 in range(0, end, step):
        seq1 = min(seq0 + step, end)
        n = -(-(seq1 - seq0) // SEQUENCES_PER_PACKET) * SEQUENCES_PER_PACKET
        r = _returns_between(scene, seq0, seq1, density, seed)
        firing = sequence_of(r.time, r.laser) * LASERS + r.laser.astype(np.int64)
        dist, refl = sequences_from_returns(firing, r.range, np.rint(r.intensity), seq0, n)
        seq_t = (seq0 + np.arange(n)) * SEQUENCE_S
        az_deg = np.degrees(lidar.azimuth0 + 2.0 * math.pi * lidar.spin_hz * seq_t)
        packet_t = seq_t[::SEQUENCES_PER_PACKET]
        stamps = np.rint(packet_t * 1e6).astype(np.int64)
        for t, data in zip(packet_t, encode_vlp16(az_deg, dist, refl, stamps), strict=True):
            yield HOST_T0 + float(t), data


def mount_settings(mount: LidarMount) -> MountSettings:
    """A LidarMount as the [mount] table's numbers (degrees)."""
    return MountSettings(
        offset=[float(v) for v in mount.offset],
        roll_deg=math.degrees(mount.roll),
        pitch_deg=math.degrees(mount.pitch),
        yaw_deg=math.degrees(mount.yaw),
    )
