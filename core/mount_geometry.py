"""The LiDAR-on-motor geometry as plain arrays, so the mount fit in core and the assembly in
hardware (hardware.mount) turn LiDAR points into scanner points by the one same formula.

A point q in the LiDAR frame, taken while the motor stands at angle theta, is in the scanner
frame ``Rz(theta) @ (Rz(yaw) @ Ry(pitch) @ Rx(roll) @ NOMINAL @ q + offset)``.
"""

from __future__ import annotations

import numpy as np

# The nominal mount turns the LiDAR's spin axis (its z) horizontal, onto the scanner's +X,
# and its forward axis (y) onto the scanner's +Z: the beam fans then sweep vertical planes.
NOMINAL_MOUNT_ROTATION = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def rotation_from_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Rotation matrix R = Rz(yaw) @ Ry(pitch) @ Rx(roll), angles in radians."""
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    return rz @ ry @ rx


def points_to_scanner(
    points_lidar: np.ndarray,
    motor_angle: np.ndarray | float,
    rotation: np.ndarray,
    translation: np.ndarray,
) -> np.ndarray:
    """LiDAR-frame points (N, 3) at motor angle(s) theta (rad) into the scanner frame, (N, 3)
    float64, given the mount's rotation (3, 3, nominal included) and translation (3,)."""
    p = np.asarray(points_lidar, dtype=np.float64) @ np.asarray(rotation).T + translation
    theta = np.broadcast_to(np.asarray(motor_angle, dtype=np.float64), (p.shape[0],))
    c, s = np.cos(theta), np.sin(theta)
    out = np.empty_like(p)
    out[:, 0] = c * p[:, 0] - s * p[:, 1]
    out[:, 1] = s * p[:, 0] + c * p[:, 1]
    out[:, 2] = p[:, 2]
    return out
