"""VLP-16 data packets in the published 1206-byte layout, built from firings, so simulated
returns can go through the same UDP receiver and decoder as a real sensor's (test harness,
benchmarks, and a simulated sensor on the network).

Layout (VLP-16 manual, section 9): 12 data blocks of 100 bytes, each the flag 0xFFEE, the
azimuth in 0.01 degree (uint16) and 32 channel records (distance uint16 in 2 mm, reflectivity
uint8) for two firing sequences of 16 lasers; then a uint32 timestamp in microseconds past the
hour, the return mode (0x37 strongest) and the product id (0x22 VLP-16). Little-endian throughout.
"""

from __future__ import annotations

import struct

import numpy as np

PACKET_SIZE = 1206
BLOCKS = 12
SEQUENCES_PER_BLOCK = 2
LASERS = 16
SEQUENCES_PER_PACKET = BLOCKS * SEQUENCES_PER_BLOCK
SEQUENCE_S = 55.296e-6
FIRING_S = 2.304e-6
DISTANCE_UNIT = 0.002  # m
RETURN_STRONGEST = 0x37
PRODUCT_VLP16 = 0x22
VLP16_PACKET_RATE = 1.0 / (SEQUENCES_PER_PACKET * SEQUENCE_S)  # about 754 packets/s

_BLOCK = np.dtype(
    [
        ("flag", "<u2"),
        ("azimuth", "<u2"),
        ("channels", [("distance", "<u2"), ("reflectivity", "u1")], (32,)),
    ]
)
_PACKET = np.dtype(
    [("blocks", _BLOCK, (BLOCKS,)), ("stamp", "<u4"), ("mode", "u1"), ("product", "u1")]
)
assert _PACKET.itemsize == PACKET_SIZE


def encode_vlp16(
    azimuth_deg: np.ndarray,
    distance_m: np.ndarray,
    reflectivity: np.ndarray,
    stamp_us: np.ndarray,
) -> list[bytes]:
    """Packets for P * 24 firing sequences.

    Parameters
    ----------
    azimuth_deg : (P*24,) azimuth of each sequence's first firing, degrees (any real; wrapped).
    distance_m : (P*24, 16) range per sequence and laser id (firing order), m; 0 = no return.
    reflectivity : (P*24, 16) 0..255.
    stamp_us : (P,) microseconds past the hour of each packet's first firing.
    """
    az = np.asarray(azimuth_deg, dtype=np.float64)
    dist = np.asarray(distance_m, dtype=np.float64)
    if az.size % SEQUENCES_PER_PACKET or dist.shape != (az.size, LASERS):
        raise ValueError("need whole packets: 24 sequences each, (N, 16) distances")
    n_packets = az.size // SEQUENCES_PER_PACKET
    raw = np.zeros(n_packets, dtype=_PACKET)
    blocks = raw["blocks"]
    blocks["flag"] = 0xEEFF  # bytes FF EE on the wire
    block_az = az.reshape(n_packets, BLOCKS, SEQUENCES_PER_BLOCK)[:, :, 0]
    blocks["azimuth"] = np.rint(np.mod(block_az, 360.0) * 100.0).astype(np.int64) % 36000
    units = np.rint(np.clip(dist, 0.0, 65535 * DISTANCE_UNIT) / DISTANCE_UNIT).astype(np.uint16)
    ch = blocks["channels"]
    ch["distance"] = units.reshape(n_packets, BLOCKS, 32)
    ch["reflectivity"] = (
        np.clip(np.asarray(reflectivity), 0, 255).astype(np.uint8).reshape(n_packets, BLOCKS, 32)
    )
    raw["stamp"] = np.asarray(stamp_us, dtype=np.int64) % 3_600_000_000
    raw["mode"] = RETURN_STRONGEST
    raw["product"] = PRODUCT_VLP16
    buf = raw.tobytes()
    return [buf[i * PACKET_SIZE : (i + 1) * PACKET_SIZE] for i in range(n_packets)]


def packet_stamp_us(packet: bytes) -> int:
    """The sensor's timestamp of a data packet, microseconds past the hour."""
    return struct.unpack_from("<I", packet, 1200)[0]


def packet_product(packet: bytes) -> int:
    return packet[1205]


def sequences_from_returns(
    firing: np.ndarray,
    distance_m: np.ndarray,
    reflectivity: np.ndarray,
    first_sequence: int,
    n_sequences: int,
) -> tuple[np.ndarray, np.ndarray]:
    """Scatter returns (firing number = sequence * 16 + laser id) onto the sequence grid
    [first_sequence, first_sequence + n_sequences): (n, 16) distances and reflectivities."""
    f = np.asarray(firing, dtype=np.int64) - first_sequence * LASERS
    keep = (f >= 0) & (f < n_sequences * LASERS)
    dist = np.zeros(n_sequences * LASERS)
    refl = np.zeros(n_sequences * LASERS, dtype=np.uint8)
    dist[f[keep]] = np.asarray(distance_m)[keep]
    refl[f[keep]] = np.clip(np.asarray(reflectivity)[keep], 0, 255)
    return dist.reshape(n_sequences, LASERS), refl.reshape(n_sequences, LASERS)
