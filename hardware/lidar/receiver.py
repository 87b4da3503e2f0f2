"""The live Velodyne receiver: data packets from the sensor over UDP, host-stamped on arrival,
with lost packets counted from the sensor's own timestamps so a scan knows its coverage."""

from __future__ import annotations

import contextlib
import socket
import struct
import sys
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass

from core.errors import DeviceDisconnected, DeviceTimeout
from core.reasons import register
from hardware.lidar.packets import PACKET_SIZE, packet_stamp_us

HOUR_US = 3_600_000_000
# Linux's SO_TIMESTAMPNS (not exported by Python's socket module): the kernel stamps each
# datagram on arrival, so a consumer that falls behind still gets true arrival times.
SO_TIMESTAMPNS = 35 if sys.platform.startswith("linux") else None
_TIMESPEC = struct.Struct("@qq")

M_NO_PACKETS = register(
    "lidar_no_packets",
    "no LiDAR packet on UDP port {port} for {timeout:g} s: check the sensor's power, cable and "
    "that it sends to this computer's address",
)


@dataclass
class PacketCounter:
    """Counts packets and the ones lost, from gaps in the sensor's microsecond timestamps."""

    received: int = 0
    lost: int = 0
    period_us: float | None = None  # smallest positive gap seen: the sensor's packet period
    _last: int | None = None
    _gaps: int = 0

    def add(self, packet: bytes) -> None:
        self.received += 1
        stamp = packet_stamp_us(packet)
        last, self._last = self._last, stamp
        if last is None:
            return
        gap = (stamp - last) % HOUR_US
        if gap == 0 or gap > 60_000_000:
            return  # dual-return pairs share a stamp; a minute's gap is a restart, not loss
        if self.period_us is None or gap < self.period_us * 0.9:
            self.period_us = float(gap)
        self._gaps += 1
        if self._gaps > 3 and gap > 1.5 * self.period_us:
            self.lost += round(gap / self.period_us) - 1

    @property
    def lost_fraction(self) -> float:
        total = self.received + self.lost
        return self.lost / total if total else 0.0


class UdpReceiver:
    """Receives a Velodyne's data packets on ``host:port`` (only from ``sensor_address`` if set)."""

    def __init__(
        self,
        host: str = "0.0.0.0",
        port: int = 2368,
        *,
        sensor_address: str = "",
        timeout: float = 1.0,
    ) -> None:
        self.host = host
        self.port = port
        self.sensor_address = sensor_address
        self.timeout = timeout
        self.counter = PacketCounter()
        self.foreign = 0  # datagrams from other senders or of other sizes
        self._sock: socket.socket | None = None

    def open(self) -> None:
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        with contextlib.suppress(OSError):
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 * 1024 * 1024)
        try:
            sock.bind((self.host, self.port))
        except OSError as err:
            sock.close()
            raise DeviceDisconnected(
                f"cannot listen for LiDAR packets on {self.host}:{self.port}: {err.strerror}; "
                "is another program (or truckloc) already receiving there?"
            ) from err
        self._kernel_stamps = False
        if SO_TIMESTAMPNS is not None:
            try:
                sock.setsockopt(socket.SOL_SOCKET, SO_TIMESTAMPNS, 1)
                self._kernel_stamps = True
            except OSError:
                pass
        sock.settimeout(min(self.timeout, 0.2))
        self._sock = sock
        self.port = sock.getsockname()[1]

    def close(self) -> None:
        if self._sock is not None:
            self._sock.close()
        self._sock = None

    def __enter__(self) -> UdpReceiver:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _stamp(self, ancillary: list[tuple[int, int, bytes]]) -> float:
        for level, kind, payload in ancillary:
            if (
                level == socket.SOL_SOCKET
                and kind == SO_TIMESTAMPNS
                and len(payload) >= _TIMESPEC.size
            ):
                sec, nsec = _TIMESPEC.unpack_from(payload)
                return sec + nsec * 1e-9
        return time.time()

    def packets(self, stop: threading.Event | None = None) -> Iterator[tuple[float, bytes]]:
        """(host stamp, packet) as they arrive, until ``stop``; DeviceTimeout after ``timeout``
        seconds without a data packet."""
        if self._sock is None:
            self.open()
        sock = self._sock
        assert sock is not None
        last = time.monotonic()
        while stop is None or not stop.is_set():
            try:
                data, anc, _flags, addr = sock.recvmsg(2048, 64)
            except TimeoutError:
                if time.monotonic() - last > self.timeout:
                    raise DeviceTimeout.of(
                        M_NO_PACKETS, port=self.port, timeout=self.timeout
                    ) from None
                continue
            except OSError as err:
                raise DeviceDisconnected(f"LiDAR socket failed: {err.strerror}") from err
            stamp = self._stamp(anc)
            if len(data) != PACKET_SIZE or (self.sensor_address and addr[0] != self.sensor_address):
                self.foreign += 1
                continue
            last = time.monotonic()
            self.counter.add(data)
            yield stamp, data
