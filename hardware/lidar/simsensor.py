"""A simulated VLP-16 on the network: the simulator's returns encoded into genuine data packets
and sent over UDP, so the live receiver and velodyne-decoder are exercised exactly as a real
sensor would exercise them (test harness and the receiver benchmark)."""

from __future__ import annotations

import math
import socket
import threading
import time
from collections.abc import Iterable

import numpy as np

from hardware.lidar.packets import (
    FIRING_S,
    LASERS,
    SEQUENCE_S,
    SEQUENCES_PER_PACKET,
    encode_vlp16,
    sequences_from_returns,
)

# The VLP-16's per-laser vertical offset of the beam origin, mm (manual, table 9-1), which
# velodyne-decoder applies: a decoded point is the ideal one plus this along the LiDAR's z.
VLP16_VERTICAL_OFFSET_MM = np.array(
    [11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1, 5.1, -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2]
)


def sequence_of(time_s: np.ndarray, laser: np.ndarray) -> np.ndarray:
    """Firing sequence number of each return from its scan time and laser id."""
    t = np.asarray(time_s, dtype=np.float64) - np.asarray(laser, dtype=np.float64) * FIRING_S
    return np.rint(t / SEQUENCE_S).astype(np.int64)


def returns_to_packets(
    time_s: np.ndarray,
    laser: np.ndarray,
    range_m: np.ndarray,
    intensity: np.ndarray,
    *,
    spin_hz: float = 10.0,
    azimuth0: float = 0.0,
    t0_us: int = 0,
) -> tuple[list[bytes], np.ndarray]:
    """Packets covering every sequence from the first return's packet to the last's, and the
    scan time (s) of each packet's first firing."""
    seq = sequence_of(time_s, laser)
    if seq.size == 0:
        return [], np.zeros(0)
    p0 = int(seq.min()) // SEQUENCES_PER_PACKET
    p1 = int(seq.max()) // SEQUENCES_PER_PACKET + 1
    first, n = p0 * SEQUENCES_PER_PACKET, (p1 - p0) * SEQUENCES_PER_PACKET
    firing = seq * LASERS + np.asarray(laser, dtype=np.int64)
    dist, refl = sequences_from_returns(firing, range_m, np.rint(intensity), first, n)
    seq_t = (first + np.arange(n)) * SEQUENCE_S
    az_deg = np.degrees(azimuth0 + 2.0 * math.pi * spin_hz * seq_t)
    packet_t = seq_t[::SEQUENCES_PER_PACKET]
    stamps = t0_us + np.rint(packet_t * 1e6).astype(np.int64)
    return encode_vlp16(az_deg, dist, refl, stamps), packet_t


def send_packets(
    packets: Iterable[bytes],
    packet_t: np.ndarray,
    host: str = "127.0.0.1",
    port: int = 2368,
    *,
    pace: float = 1.0,
    stop: threading.Event | None = None,
    drop: set[int] | None = None,
    pauses: dict[int, float] | None = None,
) -> int:
    """Send packets over UDP at ``pace`` times real time (0: flat out), skipping indices in
    ``drop`` (to test loss accounting) and holding back before the indices in ``pauses`` for
    that many seconds, then catching up (a sender or network stack that was descheduled).
    Returns the number sent."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    start = time.perf_counter()
    t_first = float(packet_t[0]) if len(packet_t) else 0.0
    sent = 0
    try:
        for i, data in enumerate(packets):
            if stop is not None and stop.is_set():
                break
            if pace > 0:
                wait = start + (float(packet_t[i]) - t_first) / pace - time.perf_counter()
                if wait > 0:
                    time.sleep(wait)
            if pauses and i in pauses:
                time.sleep(pauses[i])
            if drop and i in drop:
                continue
            sock.sendto(data, (host, port))
            sent += 1
    finally:
        sock.close()
    return sent
