"""Which points of a located result go to the arm, refused before anything is written when the
result is not ok or holds none (the GUI and `truckloc arm send` share this rule)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from core.errors import InputError


def plan_points(result: Mapping[str, Any], name: str = "the result") -> tuple[np.ndarray, bool]:
    """(K, 3) points to send and whether they are in the arm frame: ``sampling_points_arm`` when
    the site has an arm transform, else ``sampling_points``. InputError unless ``ok`` is true and
    there are finite points."""
    if result.get("ok") is not True:
        why = result.get("error") or "no reason given"
        raise InputError(f"{name} is not ok ({why}); nothing was sent to the arm")
    arm = result.get("sampling_points_arm")
    points = arm if arm is not None and len(arm) else result.get("sampling_points")
    if points is None or not len(points):
        raise InputError(f"{name} holds no sampling points; nothing was sent to the arm")
    try:
        arr = np.asarray(points, dtype=np.float64)
    except (TypeError, ValueError) as err:
        raise InputError(f"{name}: sampling points are not numbers") from err
    if arr.ndim != 2 or arr.shape[1] != 3 or not np.all(np.isfinite(arr)):
        raise InputError(f"{name}: sampling points must be finite [x, y, z] triples")
    return arr, arm is not None and len(arm) > 0
