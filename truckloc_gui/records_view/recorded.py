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


def sampled_count(record: RunRecord) -> int:
    """How many of the plan's points the arm reported sampled."""
    return sum(1 for p in record.arm_points if p.status == "sampled")
