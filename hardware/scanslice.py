"""What any scanner (real or simulated) delivers while it scans: time-ordered slices of points,
so the GUI can draw a growing cloud and the assembly can build one scan from them."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True)
class ScanSlice:
    """About 0.1 s of returns (one LiDAR revolution), already in the scanner frame.

    Attributes
    ----------
    index : running number of the slice in this scan, from 0.
    t : seconds since the scan started, at the slice's start.
    motor_angle : motor angle (rad) at the slice's start.
    progress : fraction of the scan done after this slice, 0..1.
    xyz : (M, 3) float32 scanner-frame points.
    intensity : (M,) float32.
    ring : (M,) uint16 laser index 0..15 (0 = lowest beam).
    time : (M,) float64 seconds since the scan started, per point.
    """

    index: int
    t: float
    motor_angle: float
    progress: float
    xyz: np.ndarray
    intensity: np.ndarray
    ring: np.ndarray
    time: np.ndarray
    info: dict[str, Any] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.xyz.shape[0])
