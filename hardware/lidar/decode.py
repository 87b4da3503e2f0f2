"""Velodyne packets -> points in the LiDAR's own frame, through velodyne-decoder, so every model
it knows (VLP-16, VLP-32C, HDL-32E, ...) goes through one path."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import velodyne_decoder as vd

from core.errors import DeviceError, InputError

# velodyne-decoder returns x forward / y left (ROS); truckloc's LiDAR frame is Velodyne's own
# (x right, y forward, z up): x_native = -y_decoder, y_native = x_decoder.
MODELS = {name: getattr(vd.Model, name) for name in vd.Model.__members__}


@dataclass(frozen=True)
class Revolution:
    """One LiDAR revolution as decoded: LiDAR-frame points with host time per point."""

    xyz: np.ndarray  # (M, 3) float64, LiDAR frame (Velodyne convention)
    intensity: np.ndarray  # (M,) float32
    ring: np.ndarray  # (M,) uint16, 0 = lowest beam
    time: np.ndarray  # (M,) float64 host seconds (the clock the packets were stamped with)
    stamp: float  # host stamp of the revolution


def decoder_config(model: str) -> vd.Config:
    if model not in MODELS:
        raise InputError(f"unknown LiDAR model {model!r}; known: {', '.join(MODELS)}")
    return vd.Config(model=MODELS[model])


def to_revolution(stamp: float, pts: np.ndarray) -> Revolution:
    """Turn velodyne-decoder's (M, 8) array (x y z intensity time column ring return) into a
    Revolution in Velodyne's frame; ``stamp`` is the host stamp the decoder returned."""
    xyz = np.empty((pts.shape[0], 3), dtype=np.float64)
    xyz[:, 0] = -pts[:, 1]
    xyz[:, 1] = pts[:, 0]
    xyz[:, 2] = pts[:, 2]
    return Revolution(
        xyz=xyz,
        intensity=pts[:, 3].astype(np.float32),
        ring=pts[:, 6].astype(np.uint16),
        time=stamp + pts[:, 4].astype(np.float64),
        stamp=stamp,
    )


class PacketDecoder:
    """Feeds raw data packets to velodyne-decoder; returns whole revolutions as they complete."""

    def __init__(self, model: str = "VLP16") -> None:
        self.model = model
        self._decoder = vd.StreamDecoder(decoder_config(model))
        self.bad_packets = 0

    def feed(self, stamp: float, packet: bytes) -> Revolution | None:
        if len(packet) != vd.PACKET_SIZE:
            self.bad_packets += 1
            return None
        try:
            out = self._decoder.decode(stamp, packet)
        except Exception as err:  # the C++ decoder raises RuntimeError/ValueError on bad data
            raise DeviceError(f"LiDAR packet could not be decoded as {self.model}: {err}") from err
        if out is None:
            return None
        return to_revolution(out[0].host, out[1])

    def finish(self) -> Revolution | None:
        out = self._decoder.finish()
        if out is None:
            return None
        return to_revolution(out[0].host, out[1])
