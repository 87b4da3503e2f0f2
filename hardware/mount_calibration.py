"""Mount calibration from a raw recording of the lane: the recording's LiDAR-frame points and
motor angles through the live scanner's own path, the two-halves fit (core.mount_fit), and the
station's ``[mount]`` it gives (roll, pitch, offset x and y; yaw and offset z kept)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from core.errors import InputError
from core.mount_fit import MountFit, MountFitConfig, MountPose, fit_mount
from hardware.recording import Recording, load_recording, recording_slices
from hardware.station_settings import MountSettings


def pose_of(mount: MountSettings) -> MountPose:
    o = mount.offset
    return MountPose(
        roll=math.radians(mount.roll_deg),
        pitch=math.radians(mount.pitch_deg),
        yaw=math.radians(mount.yaw_deg),
        offset=(float(o[0]), float(o[1]), float(o[2])),
    )


def settings_of(pose: MountPose) -> MountSettings:
    """``[mount]`` values, rounded to what matters (0.0001 degree, 0.1 mm)."""
    return MountSettings(
        offset=[round(float(v), 4) for v in pose.offset],
        roll_deg=round(math.degrees(pose.roll), 4),
        pitch_deg=round(math.degrees(pose.pitch), 4),
        yaw_deg=round(math.degrees(pose.yaw), 4),
    )


@dataclass(frozen=True)
class MountCalibration:
    """``[mount]`` before and after, and the fit that gave it."""

    before: MountSettings
    after: MountSettings
    fit: MountFit


def recording_turn(rec: Recording) -> tuple[np.ndarray, np.ndarray]:
    """LiDAR-frame points (N, 3) and motor angles (N,) of a recording's motor turn."""
    if not rec.settings.has_motor:
        raise InputError(
            f'recording {rec.path} was taken without a motor ([motor] port = "none"): '
            "the mount is calibrated from a whole motor turn"
        )
    slices = list(recording_slices(rec, keep_lidar=True))
    if not slices:
        raise InputError(f"recording {rec.path} holds no LiDAR returns taken at speed")
    q = np.concatenate([s.info["lidar_xyz"] for s in slices])
    theta = np.concatenate([s.info["angles"] for s in slices])
    turned = float(np.ptp(theta)) if theta.size else 0.0
    if turned < math.radians(359.0):
        raise InputError(
            f"recording {rec.path} covers {math.degrees(turned):.1f} of 360 degrees of the "
            "motor; a whole turn is needed"
        )
    return q, theta


def calibrate_mount(
    points_lidar: np.ndarray,
    motor_angle: np.ndarray,
    current: MountSettings,
    config: MountFitConfig | None = None,
) -> MountCalibration:
    """The mount that lays the two half-scans on each other, starting from ``current``."""
    fit = fit_mount(points_lidar, motor_angle, start=pose_of(current), config=config)
    return MountCalibration(current, settings_of(fit.pose), fit)


def calibrate_recording(
    path: str | Path, current: MountSettings, config: MountFitConfig | None = None
) -> MountCalibration:
    """``calibrate_mount`` on one raw recording of the lane (InputError when it cannot)."""
    q, theta = recording_turn(load_recording(path))
    return calibrate_mount(q, theta, current, config)
