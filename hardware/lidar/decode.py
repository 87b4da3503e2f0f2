"""Velodyne packets -> points in the LiDAR's own frame, through velodyne-decoder, so every model
it knows (VLP-16, VLP-32C, HDL-32E, ...) goes through one path. Point times are the sensor's own
clock put on the host clock, never one packet's arrival stamp (which may come late)."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np
import velodyne_decoder as vd

from core.errors import DeviceError, InputError
from hardware.lidar.clock import SensorClock
from hardware.lidar.packets import packet_stamp_us

# velodyne-decoder returns x forward / y left (ROS); truckloc's LiDAR frame is Velodyne's own
# (x right, y forward, z up): x_native = -y_decoder, y_native = x_decoder.
MODELS = {name: getattr(vd.Model, name) for name in vd.Model.__members__}
# the product id in each data packet's last byte (Velodyne manuals); models not listed (HDL-64E,
# VLP-32A/B) are not checked
PRODUCT_IDS = {
    "HDL32E": 0x21,
    "VLP16": 0x22,
    "PuckLite": 0x22,
    "PuckHiRes": 0x24,
    "VLP32C": 0x28,
    "VLS128": 0xA1,
    "AlphaPrime": 0xA1,
}
MODEL_OF_ID = {0x21: "HDL32E", 0x22: "VLP16", 0x24: "PuckHiRes", 0x28: "VLP32C", 0xA1: "VLS128"}


def model_in_packet(packet: bytes) -> tuple[int, str | None]:
    """The packet's product id and the model it names (None if unknown)."""
    pid = packet[-1] if packet else 0
    return pid, MODEL_OF_ID.get(pid)


def check_model(model: str, packet: bytes) -> None:
    """DeviceError naming both models when the packet is from another model than ``model``."""
    want = PRODUCT_IDS.get(model)
    pid, found = model_in_packet(packet)
    if want is None or pid == want:
        return
    seen = f"a {found} (model id {pid})" if found else f"an unknown model (model id {pid})"
    fix = f'model = "{found}"' if found else "model"
    raise DeviceError(
        f"the LiDAR's packets are from {seen} but [lidar] model is {model} (model id {want}); "
        f"set [lidar] {fix} in the station file, or check which sensor sends to this port"
    )


@dataclass(frozen=True)
class Revolution:
    """One LiDAR revolution as decoded: LiDAR-frame points with host time per point."""

    xyz: np.ndarray  # (M, 3) float64, LiDAR frame (Velodyne convention)
    intensity: np.ndarray  # (M,) float32
    ring: np.ndarray  # (M,) uint16, 0 = lowest beam
    time: np.ndarray  # (M,) float64 host seconds (the clock the packets were stamped with)
    stamp: float  # host time of the revolution's last packet (sensor clock on the host clock)


def decoder_config(model: str, cut_angle: float | None = None) -> vd.Config:
    """velodyne-decoder's settings; ``cut_angle`` (degrees) ends every revolution at that
    azimuth (without it the decoder places its cut itself and one early revolution runs ~1.5
    turns)."""
    if model not in MODELS:
        raise InputError(f"unknown LiDAR model {model!r}; known: {', '.join(MODELS)}")
    config = vd.Config(model=MODELS[model])
    if cut_angle is not None:
        config.cut_angle = float(cut_angle)
    return config


def to_revolution(stamp: float, pts: np.ndarray) -> Revolution:
    """Turn velodyne-decoder's (M, 8) array (x y z intensity time column ring return) into a
    Revolution in Velodyne's frame; ``stamp`` is the host time of the packet the decoder's
    point times count from (the one that completed the revolution)."""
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
    """Feeds raw data packets to velodyne-decoder; returns whole revolutions as they complete,
    timed by the sensor's clock on the host clock (``clock``)."""

    def __init__(
        self, model: str = "VLP16", clock: SensorClock | None = None, cut_angle: float | None = None
    ) -> None:
        self.model = model
        self._decoder = vd.StreamDecoder(decoder_config(model, cut_angle))
        # the HDL-64E S1 puts no timestamp in its packets: only the arrival stamps are there
        self.clock = None if model == "HDL64E_S1" else clock or SensorClock()
        self.bad_packets = 0
        self.checked = False  # the first packet's model id was checked
        self._fed: deque[tuple[float, float]] = deque(maxlen=2)  # (arrival, sensor s) of the last

    def feed(self, stamp: float, packet: bytes) -> Revolution | None:
        if len(packet) != vd.PACKET_SIZE:
            self.bad_packets += 1
            return None
        if not self.checked:
            check_model(self.model, packet)
            self.checked = True
        sensor_s = self.clock.observe(stamp, packet_stamp_us(packet)) if self.clock else stamp
        self._fed.append((stamp, sensor_s))
        try:
            out = self._decoder.decode(stamp, packet)
        except Exception as err:  # the C++ decoder raises RuntimeError/ValueError on bad data
            raise DeviceError(f"LiDAR packet could not be decoded as {self.model}: {err}") from err
        if out is None:
            return None
        return to_revolution(self._host_time_of(out[0].host), out[1])

    def finish(self) -> Revolution | None:
        try:
            out = self._decoder.finish()
        except Exception as err:  # as in feed: the C++ decoder's own errors
            raise DeviceError(f"LiDAR packets could not be decoded as {self.model}: {err}") from err
        if out is None:
            return None
        return to_revolution(self._host_time_of(out[0].host), out[1])

    def _host_time_of(self, arrival: float) -> float:
        """Host time, by the sensor's clock, of the packet the decoder's times count from: the
        last one fed, or the one before when a late arrival (0.3 s) made the decoder cut early."""
        fed = [s for a, s in self._fed if a == arrival] or [self._fed[-1][1]]
        return self.clock.host_time(fed[-1]) if self.clock else arrival
