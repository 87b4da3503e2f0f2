"""The plan's rows as the operator's table and the arm see them: arm frame when calibrated."""

from __future__ import annotations

from typing import Any

import numpy as np


def plan_points(result: Any) -> np.ndarray | None:
    if result is None or not result.ok:
        return None
    pts = (
        result.sampling_points_arm
        if result.sampling_points_arm is not None
        else result.sampling_points
    )
    return None if pts is None else np.asarray(pts)


def plan_heights(result: Any) -> np.ndarray | None:
    """(K, 2) surface and depth-limit z beside plan_points: arm frame when those are."""
    if result is None or not result.ok or not getattr(result, "sampling", None):
        return None
    if result.sampling_points_arm is not None and result.sampling_surface_arm is not None:
        return np.column_stack(
            [result.sampling_surface_arm[:, 2], result.sampling_depth_limit_arm[:, 2]]
        )
    return np.array([[e["surface_z"], e["depth_limit_z"]] for e in result.sampling])
