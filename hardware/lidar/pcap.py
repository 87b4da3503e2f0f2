"""Recorded Velodyne traffic (pcap): read its data packets, replay them at their recorded pace
as a packet source, or send them over UDP so the live receiver can be tried without a sensor."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import velodyne_decoder as vd

from core.errors import InputError
from hardware.lidar.pcap_messages import M_PCAP_MISSING, M_PCAP_NO_PACKETS, M_PCAP_UNREADABLE


def read_pcap_packets(path: str | Path) -> list[tuple[float, bytes]]:
    """All Velodyne data packets (1206 bytes) of a pcap with their capture stamps."""
    p = Path(path)
    if not p.is_file():
        raise InputError.of(M_PCAP_MISSING, path=str(p))
    out: list[tuple[float, bytes]] = []
    try:
        for stamp, data in vd.util.iter_pcap(str(p)):
            if isinstance(data, bytes | bytearray) and len(data) == vd.PACKET_SIZE:
                out.append((float(stamp), bytes(data)))
    except Exception as err:  # dpkt (inside velodyne-decoder) raises its own error types
        raise InputError.of(M_PCAP_UNREADABLE, path=str(p), detail=str(err)) from err
    if not out:
        raise InputError.of(M_PCAP_NO_PACKETS, path=str(p))
    return out


def paced(
    packets: list[tuple[float, bytes]], pace: float, stop: threading.Event | None = None
) -> Iterator[tuple[float, bytes]]:
    """Packets re-stamped with the host clock as they are handed out at ``pace`` times their
    recorded speed (0: as fast as possible, stamps still spaced as recorded)."""
    if not packets:
        return
    first = packets[0][0]
    start = time.time()
    for stamp, data in packets:
        if stop is not None and stop.is_set():
            return
        offset = stamp - first
        if pace > 0:
            due = start + offset / pace
            wait = due - time.time()
            if wait > 0:
                time.sleep(wait)
            yield (start + offset / pace, data)
        else:
            yield (start + offset, data)


def replay_udp(
    packets: list[tuple[float, bytes]],
    host: str = "127.0.0.1",
    port: int = 2368,
    *,
    pace: float = 1.0,
    stop: threading.Event | None = None,
) -> int:
    """Send the packets to ``host:port`` over UDP at ``pace``; returns how many were sent."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sent = 0
    try:
        for _stamp, data in paced(packets, pace, stop):
            sock.sendto(data, (host, port))
            sent += 1
    finally:
        sock.close()
    return sent
