"""The VLP-16 on its motor: when each laser fires, where it points, and what comes back, so the
simulated cloud has the real sensor's pattern (density falling with range, rings, timing).

Firing timing follows the VLP-16 manual: 16 lasers fire 2.304 us apart in a 55.296 us sequence;
at 10 Hz the head turns about 0.2 degrees per sequence. Laser k points at
``VLP16_ELEVATION_DEG[k]``; ``ring`` is the elevation order (0 = lowest beam). A return at range
r, azimuth a and elevation w is, in the LiDAR frame, ``r * (cos w sin a, cos w cos a, sin w)``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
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
    divergence_h: float = 3.0e-3  # full beam divergence, rad (VLP-16 datasheet)
    divergence_v: float = 1.5e-3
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
    """A run of firings before they hit anything: which laser, and the sines and cosines of the
    head's azimuth and of the motor angle (all (N,))."""

    index: np.ndarray  # int64 firing number in the scan (sorted)
    laser: np.ndarray  # laser id 0..15 (firing order)
    sin_az: np.ndarray
    cos_az: np.ndarray
    sin_motor: np.ndarray
    cos_motor: np.ndarray

    def take(self, sel: np.ndarray) -> Firings:
        return Firings(*(getattr(self, n)[sel] for n in self.__dataclass_fields__))

    def time(self, lidar: LidarModel) -> np.ndarray:
        """Seconds since the scan started."""
        return (self.index // LASERS) * lidar.sequence_s + self.laser * lidar.firing_s

    def azimuth(self, lidar: LidarModel) -> np.ndarray:
        """The LiDAR head's own rotation, rad in [0, 2 pi)."""
        return np.mod(lidar.azimuth0 + lidar.spin_rate * self.time(lidar), 2.0 * math.pi)

    def motor_angle(self, lidar: LidarModel) -> np.ndarray:
        """Motor angle, rad in [0, 2 pi)."""
        return np.mod(lidar.motor0 + lidar.motor_rate * self.time(lidar), 2.0 * math.pi)

    def dir_lidar(self) -> np.ndarray:
        """(N, 3) unit beam directions in the LiDAR frame."""
        ce = _COS_ELEV[self.laser]
        return np.column_stack([ce * self.sin_az, ce * self.cos_az, _SIN_ELEV[self.laser]])


def fire(lidar: LidarModel, index: np.ndarray) -> Firings:
    """When and where the given firings (sorted firing numbers) point.

    Trigonometry runs once per firing sequence; each laser's small lead in time is added with
    the angle-sum formulas, so a scan costs little more than its multiplications.
    """
    index = np.asarray(index, dtype=np.int64)
    seq, laser = np.divmod(index, LASERS)
    s0 = int(seq[0]) if index.size else 0
    n_seq = int(seq[-1]) - s0 + 1 if index.size else 0
    t_seq = (s0 + np.arange(n_seq)) * lidar.sequence_s
    lead = np.arange(LASERS) * lidar.firing_s
    out = []
    for start, rate in ((lidar.azimuth0, lidar.spin_rate), (lidar.motor0, lidar.motor_rate)):
        a = start + rate * t_seq
        sin_s, cos_s = np.sin(a), np.cos(a)
        sin_l, cos_l = np.sin(rate * lead), np.cos(rate * lead)
        k = seq - s0
        out.append(sin_s[k] * cos_l[laser] + cos_s[k] * sin_l[laser])
        out.append(cos_s[k] * cos_l[laser] - sin_s[k] * sin_l[laser])
    return Firings(index, laser, *out)


@dataclass(frozen=True)
class Beams:
    """Beams that point down (only those can hit the ground or a truck), ground frame."""

    sel: np.ndarray  # (M,) positions in the Firings they came from
    origin: np.ndarray  # (M, 3)
    direction: np.ndarray  # (M, 3) unit


def _lidar_to_ground(
    a: np.ndarray, b: np.ndarray, c: np.ndarray, cm: np.ndarray, sm: np.ndarray,
    m: np.ndarray, r: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """LiDAR-frame vectors (a, b, c) through the mount (m), the motor (cm, sm) and the scanner's
    pose (r) into the ground frame: the rotation part of ``lidar_to_scanner``, then ``r``."""
    v0 = m[0, 0] * a + m[0, 1] * b + m[0, 2] * c
    v1 = m[1, 0] * a + m[1, 1] * b + m[1, 2] * c
    v2 = m[2, 0] * a + m[2, 1] * b + m[2, 2] * c
    x = cm * v0 - sm * v1
    y = sm * v0 + cm * v1
    return (
        r[0, 0] * x + r[0, 1] * y + r[0, 2] * v2,
        r[1, 0] * x + r[1, 1] * y + r[1, 2] * v2,
        r[2, 0] * x + r[2, 1] * y + r[2, 2] * v2,
    )


def downward_beams(
    f: Firings,
    mount: LidarMount,
    rotation: np.ndarray,
    origin: np.ndarray,
    spread: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]] | None = None,
) -> Beams:
    """Beam origins and directions in the ground frame (scanner -> ground: ``rotation``,
    ``origin``), through the mount and the motor as ``lidar_to_scanner`` does.

    ``spread(sel)`` gives, for the downward firings ``sel``, the angles (rad, horizontal and
    vertical) by which the ray leaves the beam's axis: a beam is a cone of a few mrad, and the
    return may come from anywhere in its footprint (so edges bloom and grazing surfaces blur).
    """
    m, r = mount.rotation, rotation
    ce = _COS_ELEV[f.laser]
    se = _SIN_ELEV[f.laser]
    a, b = ce * f.sin_az, ce * f.cos_az
    dz_g = _lidar_to_ground(a, b, se, f.cos_motor, f.sin_motor, m, r)[2]
    sel = np.flatnonzero(dz_g < 0.0)
    cm, sm = f.cos_motor[sel], f.sin_motor[sel]
    a, b, c = a[sel], b[sel], se[sel]
    if spread is not None:
        dh, dv = spread(sel)
        sa, ca, ce_s = f.sin_az[sel], f.cos_az[sel], ce[sel]
        a = a + dh * ca - dv * c * sa
        b = b - dh * sa - dv * c * ca
        c = c + dv * ce_s
        norm = np.sqrt(a * a + b * b + c * c)
        a, b, c = a / norm, b / norm, c / norm
    direction = np.column_stack(_lidar_to_ground(a, b, c, cm, sm, m, r))
    t = mount.translation
    ox, oy = cm * t[0] - sm * t[1], sm * t[0] + cm * t[1]
    beam_origin = np.empty_like(direction)
    for i in range(3):
        beam_origin[:, i] = origin[i] + r[i, 0] * ox + r[i, 1] * oy + r[i, 2] * t[2]
    return Beams(sel, beam_origin, direction)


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
