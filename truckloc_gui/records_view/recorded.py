"""A recorded run as the window draws a located result, so a past truck is shown by the very
code that showed it live (overlays, verdict, points table)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from core.ground import Levelling
from records.runs import RunRecord


@dataclass(frozen=True)
class RecordedResult:
    """The attributes of a ``LocateResult`` that the window's drawing and panels read."""

    ok: bool
    error: str | None
    corners: np.ndarray | None
    length: float | None
    width: float | None
    sampling_points: np.ndarray | None
    sampling_points_arm: np.ndarray | None
    seed: int | None
    quality: dict[str, Any]
    levelling: Levelling | None
    overlay: dict[str, np.ndarray] = field(default_factory=dict)


def recorded_result(record: RunRecord) -> RecordedResult:
    """The run's result; without a stored levelling the site-frame overlays cannot be drawn."""
    lev = None
    if record.levelling is not None:
        lev = Levelling(
            rotation=np.asarray(record.levelling["rotation"], dtype=np.float64).reshape(3, 3),
            translation=np.asarray(record.levelling["translation"], dtype=np.float64).reshape(3),
        )
    return RecordedResult(
        ok=record.ok,
        error=record.error,
        corners=record.corners,
        length=record.length,
        width=record.width,
        sampling_points=record.sampling_points,
        sampling_points_arm=record.sampling_points_arm,
        seed=record.seed,
        quality=record.quality,
        levelling=lev,
        overlay=dict(record.overlay) if lev is not None else {},
    )


def recorded_plan(record: RunRecord) -> tuple[np.ndarray | None, np.ndarray | None]:
    """The run's sampling points (K, 3) as the live table showed them (the arm's frame when
    it was calibrated, else the scanner's) and their surface and depth limit (K, 2) beside
    them, from the recorded result (None where the run kept none)."""
    result = record.result or {}
    if record.sampling_points_arm is not None:
        points = np.asarray(record.sampling_points_arm, dtype=np.float64)
        surface, limit = (
            result.get(k) for k in ("sampling_surface_arm", "sampling_depth_limit_arm")
        )
        if surface is None or limit is None:
            return points, None  # a run of before the heights: no site heights beside arm x, y
        z = np.column_stack([np.asarray(surface)[:, 2], np.asarray(limit)[:, 2]])
        return points, z if len(z) == len(points) else None
    if record.sampling_points is None:
        return None, None
    points = np.asarray(record.sampling_points, dtype=np.float64)
    entries = result.get("sampling") or []
    if len(entries) != len(points):
        return points, None
    return points, np.array([[e["surface_z"], e["depth_limit_z"]] for e in entries], dtype=float)


def sampled_count(record: RunRecord) -> int:
    """How many of the plan's points the arm reported sampled."""
    return sum(1 for p in record.arm_points if p.status == "sampled")
