"""LiDAR packets as a standard libpcap file (nanosecond stamps, Ethernet/IPv4/UDP framing), so a
recording made at a station opens in Wireshark and velodyne-decoder, and reads back with every
host arrival stamp exactly as it was taken."""

from __future__ import annotations

import math
import struct
from collections.abc import Iterator
from pathlib import Path
from typing import BinaryIO

from core.errors import InputError
from hardware.lidar.pcap_messages import (
    M_PCAP_CANNOT_READ,
    M_PCAP_CUT,
    M_PCAP_NOT_ETHERNET,
    M_PCAP_TOO_SHORT,
)

MAGIC_NS = 0xA1B23C4D  # libpcap with nanosecond stamps
MAGIC_US = 0xA1B2C3D4
LINKTYPE_ETHERNET = 1
_GLOBAL = struct.Struct("<IHHiIII")
_RECORD = struct.Struct("<IIII")
_ETH = bytes.fromhex("ffffffffffff6076880000010800")  # broadcast from a Velodyne OUI
SENSOR_IP = bytes([192, 168, 1, 201])
HOST_IP = bytes([255, 255, 255, 255])
UDP_PORT = 2368
FRAMING = len(_ETH) + 20 + 8


def split_stamp(stamp: float) -> tuple[int, int]:
    """Host seconds -> (seconds, nanoseconds) that read back to the same float."""
    sec = math.floor(stamp)
    nsec = round((stamp - sec) * 1e9)
    if nsec >= 1_000_000_000:
        sec, nsec = sec + 1, nsec - 1_000_000_000
    return int(sec), int(nsec)


def join_stamp(sec: int, nsec: int) -> float:
    return sec + nsec / 1e9  # as dpkt (inside velodyne-decoder) computes it


def _ipv4_checksum(header: bytes) -> int:
    total = sum(struct.unpack("!10H", header))
    while total > 0xFFFF:
        total = (total & 0xFFFF) + (total >> 16)
    return ~total & 0xFFFF


def frame(payload: bytes) -> bytes:
    """One UDP datagram from the sensor to the broadcast address, as it crossed the wire."""
    udp_len = 8 + len(payload)
    ip = struct.pack(
        "!BBHHHBBH4s4s", 0x45, 0, 20 + udp_len, 0, 0x4000, 64, 17, 0, SENSOR_IP, HOST_IP
    )
    ip = ip[:10] + struct.pack("!H", _ipv4_checksum(ip)) + ip[12:]
    udp = struct.pack("!HHHH", UDP_PORT, UDP_PORT, udp_len, 0)
    return _ETH + ip + udp + payload


class PcapWriter:
    """Appends packets with their host stamps to a new pcap file."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.count = 0
        self._f: BinaryIO | None = open(self.path, "wb")  # noqa: SIM115 - closed in close()
        self._f.write(_GLOBAL.pack(MAGIC_NS, 2, 4, 0, 0, 65535, LINKTYPE_ETHERNET))

    def write(self, stamp: float, payload: bytes) -> None:
        assert self._f is not None, "pcap writer closed"
        sec, nsec = split_stamp(stamp)
        data = frame(payload)
        self._f.write(_RECORD.pack(sec, nsec, len(data), len(data)))
        self._f.write(data)
        self.count += 1

    def close(self) -> None:
        if self._f is not None:
            self._f.close()
        self._f = None

    def __enter__(self) -> PcapWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def iter_pcap_udp(path: str | Path) -> Iterator[tuple[float, bytes]]:
    """(stamp, UDP payload) of every IPv4/UDP frame of an Ethernet pcap (us or ns stamps)."""
    p = Path(path)
    try:
        f = open(p, "rb")  # noqa: SIM115 - closed below
    except OSError as err:
        raise InputError.of(M_PCAP_CANNOT_READ, path=str(p), detail=str(err.strerror)) from err
    with f:
        head = f.read(_GLOBAL.size)
        if len(head) < _GLOBAL.size:
            raise InputError.of(M_PCAP_TOO_SHORT, path=str(p))
        magic, _maj, _min, _tz, _sig, _snap, link = _GLOBAL.unpack(head)
        if magic not in (MAGIC_NS, MAGIC_US) or link != LINKTYPE_ETHERNET:
            raise InputError.of(M_PCAP_NOT_ETHERNET, path=str(p))
        divisor = 1e9 if magic == MAGIC_NS else 1e6
        while True:
            rec = f.read(_RECORD.size)
            if len(rec) < _RECORD.size:
                return
            sec, frac, incl, _orig = _RECORD.unpack(rec)
            data = f.read(incl)
            if len(data) < incl:
                raise InputError.of(M_PCAP_CUT, path=str(p))
            if len(data) < FRAMING or data[12:14] != b"\x08\x00" or data[23] != 17:
                continue
            ihl = (data[14] & 0x0F) * 4
            yield sec + frac / divisor, data[14 + ihl + 8 :]
