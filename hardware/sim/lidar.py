"""The VLP-16 on its motor: when each laser fires, where it points, and what comes back, so the
simulated cloud has the real sensor's pattern (density falling with range, rings, timing).

Firing timing follows the VLP-16 manual: 16 lasers fire 2.304 us apart in a 55.296 us sequence;
at 10 Hz the head turns about 0.2 degrees per sequence. Laser k points at
``VLP16_ELEVATION_DEG[k]``; ``ring`` is the elevation order (0 = lowest beam). A return at range
r, azimuth a and elevation w is, in the LiDAR frame, ``r * (cos w sin a, cos w cos a, sin w)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hardware.mount import LidarMount

# Laser id (firing order) -> elevation, degrees (VLP-16 manual, table 9-1).
VLP16_ELEVATION_DEG = np.array(
    [-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15], dtype=np.float64
)
LASERS = 16
LASER_RING = ((VLP16_ELEVATION_DEG + 15) // 2).astype(np.uint16)  # laser id -> ring
RING_ELEVATION_DEG = np.arange(-15.0, 16.0, 2.0)  # ring -> elevation
_ELEV = np.deg2rad(VLP16_ELEVATION_DEG)
_COS_ELEV = np.cos(_ELEV)
_SIN_ELEV = np.sin(_ELEV)


@dataclass(frozen=True)
class LidarModel:
    """A VLP-16 spinning at ``spin_hz`` on a motor turning at ``motor_rpm``; ranges in metres."""

    spin_hz: float = 10.0
    motor_rpm: float = 1.5
    duration: float = 40.0  # one motor revolution at 1.5 rpm
    sequence_s: float = 55.296e-6
    firing_s: float = 2.304e-6
    range_noise: float = 0.025  # Gaussian sigma, m
    min_range: float = 1.0
    max_range: float = 100.0
    dropout: float = 0.01  # returns lost at random, whatever the target
    range_resolution: float = 0.002  # the VLP-16 reports range in 2 mm steps
    azimuth0: float = 0.0  # LiDAR azimuth at t = 0, rad
    motor0: float = 0.0  # motor angle at t = 0, rad

    @property
    def n_sequences(self) -> int:
        return int(self.duration / self.sequence_s)

    @property
    def n_firings(self) -> int:
        return self.n_sequences * LASERS

    @property
    def firings_per_second(self) -> float:
        return LASERS / self.sequence_s

    @property
    def motor_rate(self) -> float:
        """Motor speed, rad/s."""
        return 2.0 * math.pi * self.motor_rpm / 60.0

    @property
    def spin_rate(self) -> float:
        """LiDAR head speed, rad/s."""
        return 2.0 * math.pi * self.spin_hz

    def sequence_at(self, t: float) -> int:
        """First firing sequence starting at or after time t (s), clipped to the scan."""
        k = math.ceil(round(t / self.sequence_s, 6))
        return min(max(k, 0), self.n_sequences)

    def motor_angle_at(self, t: float) -> float:
        return (self.motor0 + self.motor_rate * t) % (2.0 * math.pi)


@dataclass(frozen=True)
class Firings:
    """What is known about a set of firings before they hit anything."""

    index: np.ndarray  # (N,) int64 firing number in the scan
    time: np.ndarray  # (N,) s since the scan started
    laser: np.ndarray  # (N,) laser id 0..15 (firing order)
    azimuth: np.ndarray  # (N,) rad, the LiDAR head's own rotation, 0..2pi
    motor_angle: np.ndarray  # (N,) rad, 0..2pi
    dir_lidar: np.ndarray  # (N, 3) unit beam direction, LiDAR frame
    origin: np.ndarray  # (N, 3) beam origin, scanner frame
    dir_scanner: np.ndarray  # (N, 3) unit beam direction, scanner frame


def fire(lidar: LidarModel, mount: LidarMount, index: np.ndarray) -> Firings:
    """Timing and geometry of the given firings (sorted firing numbers)."""
    index = np.asarray(index, dtype=np.int64)
    seq, laser = np.divmod(index, LASERS)
    time = seq * lidar.sequence_s + laser * lidar.firing_s
    two_pi = 2.0 * math.pi
    azimuth = np.mod(lidar.azimuth0 + lidar.spin_rate * time, two_pi)
    motor = np.mod(lidar.motor0 + lidar.motor_rate * time, two_pi)
    ce, se = _COS_ELEV[laser], _SIN_ELEV[laser]
    d_l = np.empty((index.size, 3))
    d_l[:, 0] = ce * np.sin(azimuth)
    d_l[:, 1] = ce * np.cos(azimuth)
    d_l[:, 2] = se
    r = mount.rotation
    v = d_l @ r.T
    c, s = np.cos(motor), np.sin(motor)
    d_s = np.empty_like(v)
    d_s[:, 0] = c * v[:, 0] - s * v[:, 1]
    d_s[:, 1] = s * v[:, 0] + c * v[:, 1]
    d_s[:, 2] = v[:, 2]
    t = mount.translation
    origin = np.empty_like(v)
    origin[:, 0] = c * t[0] - s * t[1]
    origin[:, 1] = s * t[0] + c * t[1]
    origin[:, 2] = t[2]
    return Firings(index, time, laser, azimuth, motor, d_l, origin, d_s)


def detection_probability(
    lidar: LidarModel, reflectivity: np.ndarray, cos_incidence: np.ndarray, rng: np.ndarray
) -> np.ndarray:
    """Chance that a beam hitting a surface at range ``rng`` (m) gives a return: the echo weakens
    with range squared and with incidence, and at grazing incidence it is lost more often."""
    signal = reflectivity * cos_incidence * (30.0 / np.maximum(rng, 1.0)) ** 2
    p = (1.0 - lidar.dropout) * -np.expm1(-signal / 0.002)
    return p * np.sqrt(np.minimum(cos_incidence / 0.1, 1.0))


def intensity_of(reflectivity: np.ndarray, cos_incidence: np.ndarray) -> np.ndarray:
    """VLP-16 calibrated reflectivity (0-100 for diffuse targets) before noise."""
    return 100.0 * reflectivity * (0.35 + 0.65 * cos_incidence)
