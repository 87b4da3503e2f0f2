"""A localization's result: what ``locate`` found or why it refused, and its contract JSON."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from core.fileio import atomic_write
from core.ground import Levelling

RESULT_SCHEMA_VERSION = 1


@dataclass(frozen=True)
class LocateResult:
    """What ``locate`` found; ``to_json_dict`` gives the contract's result JSON."""

    ok: bool
    error: str | None
    corners: np.ndarray | None
    corners_site: np.ndarray | None
    length: float | None
    width: float | None
    sampling_points: np.ndarray | None
    sampling_points_arm: np.ndarray | None
    seed: int | None
    quality: dict[str, Any]
    timings: dict[str, float]
    levelling: Levelling
    overlay: dict[str, np.ndarray] = field(default_factory=dict)
    # the plan's third dimension (contract: added fields); None when there is no plan
    sampling: list[dict[str, Any]] | None = None
    sampling_surface_arm: np.ndarray | None = None
    sampling_depth_limit_arm: np.ndarray | None = None
    obstacles: list[np.ndarray] | None = None
    error_id: str | None = None  # the refusal's id in core.reasons (None when ok)
    error_args: dict[str, Any] = field(default_factory=dict)  # the figures its sentence quotes

    def to_json_dict(self) -> dict[str, Any]:
        def arr(a: np.ndarray | None) -> list[Any] | None:
            return None if a is None else np.round(np.asarray(a, dtype=np.float64), 6).tolist()

        out: dict[str, Any] = {
            "schema_version": RESULT_SCHEMA_VERSION,
            "ok": self.ok,
            "error": self.error,
            "error_id": self.error_id,
            "error_args": _jsonable(self.error_args),
            "corners": arr(self.corners),
            "corners_site": arr(self.corners_site),
            "length": None if self.length is None else round(self.length, 4),
            "width": None if self.width is None else round(self.width, 4),
            "sampling_points": arr(self.sampling_points),
        }
        if self.sampling_points_arm is not None:
            out["sampling_points_arm"] = arr(self.sampling_points_arm)
        if self.sampling is not None:
            out["sampling"] = _jsonable(self.sampling)
        for key in ("sampling_surface_arm", "sampling_depth_limit_arm"):
            if getattr(self, key) is not None:
                out[key] = arr(getattr(self, key))
        if self.obstacles is not None:
            out["obstacles"] = [arr(p) for p in self.obstacles]
        out["seed"] = self.seed
        out["quality"] = _jsonable(self.quality)
        out["timings"] = {k: round(v, 4) for k, v in self.timings.items()}
        return out


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return _jsonable(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def write_result_json(result: LocateResult, path: str | Path) -> None:
    """Write the contract's result JSON atomically."""
    text = json.dumps(result.to_json_dict(), indent=2)
    atomic_write(Path(path), lambda fh: fh.write(text.encode("utf-8") + b"\n"))
