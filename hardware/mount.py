"""How the LiDAR sits on the motor: the one geometric model that the simulator and the real
scanner assembly share, so a simulated scan and a real one are turned into points the same way.

Frames
------
- LiDAR frame: Velodyne's own (x right, y forward, z up along the LiDAR's spin axis).
- Scanner frame: the motor's frame; Z is the motor's rotation axis (roughly vertical), the origin
  is on that axis at the LiDAR's height.

A point p in the LiDAR frame, taken while the motor stands at angle theta, is in the scanner
frame ``Rz(theta) @ (R_mount @ p + t_mount)``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def rotation_from_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Rotation matrix R = Rz(yaw) @ Ry(pitch) @ Rx(roll), angles in radians."""
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    return rz @ ry @ rx


# The nominal mount turns the LiDAR's spin axis (its z) horizontal, onto the scanner's +X,
# and its forward axis (y) onto the scanner's +Z: the 16 beam fans then sweep vertical planes.
NOMINAL_MOUNT_ROTATION = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


@dataclass(frozen=True)
class LidarMount:
    """LiDAR-on-motor mounting: small calibration angles on top of the nominal horizontal mount.

    Attributes
    ----------
    offset : (3,) metres, LiDAR origin in the motor frame at theta = 0.
    roll, pitch, yaw : radians, extra rotation applied after the nominal mount (mounting error).
    """

    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0
    nominal: np.ndarray = field(default_factory=lambda: NOMINAL_MOUNT_ROTATION.copy())

    @property
    def rotation(self) -> np.ndarray:
        """(3, 3) rotation LiDAR frame -> motor frame at theta = 0."""
        return rotation_from_rpy(self.roll, self.pitch, self.yaw) @ self.nominal

    @property
    def translation(self) -> np.ndarray:
        return np.asarray(self.offset, dtype=np.float64)


def lidar_to_scanner(
    points_lidar: np.ndarray, motor_angle: np.ndarray | float, mount: LidarMount
) -> np.ndarray:
    """Points (N, 3) in the LiDAR frame, taken at motor angle(s) theta (rad, scalar or (N,)),
    into the scanner frame, (N, 3) float64; vectorised over points."""
    p = np.asarray(points_lidar, dtype=np.float64) @ mount.rotation.T + mount.translation
    theta = np.broadcast_to(np.asarray(motor_angle, dtype=np.float64), (p.shape[0],))
    c, s = np.cos(theta), np.sin(theta)
    out = np.empty_like(p)
    out[:, 0] = c * p[:, 0] - s * p[:, 1]
    out[:, 1] = s * p[:, 0] + c * p[:, 1]
    out[:, 2] = p[:, 2]
    return out
