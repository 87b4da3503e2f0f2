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

from core.mount_geometry import NOMINAL_MOUNT_ROTATION, points_to_scanner, rotation_from_rpy

__all__ = ["NOMINAL_MOUNT_ROTATION", "LidarMount", "lidar_to_scanner", "rotation_from_rpy"]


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
    return points_to_scanner(points_lidar, motor_angle, mount.rotation, mount.translation)
