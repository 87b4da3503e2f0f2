"""Result dicts and times the records tests share (a module of its own: every test folder has a
conftest, so `from conftest import` would pick whichever folder was collected first)."""

from __future__ import annotations

from datetime import UTC, datetime
from typing import Any

import numpy as np


def make_result(
    length: float = 12.96, width: float = 2.55, *, ok: bool = True, seed: int = 7, count: int = 5
) -> dict[str, Any]:
    """A result JSON dict as the contract writes it, plus the overlay and levelling extras."""
    if not ok:
        return {
            "schema_version": 1,
            "ok": False,
            "error": "no rear panel found",
            "corners": None,
            "corners_site": None,
            "length": None,
            "width": None,
            "sampling_points": None,
            "quality": {},
            "timings": {"total": 0.5},
        }
    c_site = np.array([[0.0, 0.0], [width, 0.0], [0.0, length], [width, length]])
    corners = np.column_stack([c_site + np.array([3.0, 4.0]), np.full(4, -2.1)])
    rng = np.random.default_rng(seed)
    sp_site = rng.uniform([0.2, 0.2], [width - 0.2, length - 0.2], size=(count, 2))
    sampling = np.column_stack([sp_site + np.array([3.0, 4.0]), np.full(count, -2.1)])
    outline = c_site[[0, 1, 3, 2]]
    return {
        "schema_version": 1,
        "ok": True,
        "error": None,
        "corners": corners.tolist(),
        "corners_site": c_site.tolist(),
        "length": length,
        "width": width,
        "sampling_points": sampling.tolist(),
        "sampling_points_arm": (sampling * 1000).tolist(),
        "seed": seed,
        "quality": {"side_line_rms": 0.021, "rear_line_rms": 0.018, "inliers": 5321},
        "timings": {"total": 1.23},
        "overlay": {
            "outline": outline,
            "safe_zone": outline * 0.9 + [0.1, 0.1],
            "corners": c_site,
            "sampling": sp_site,
            "roi": np.array([[-1, -1], [width + 1, -1], [width + 1, length + 1], [-1, length + 1]]),
        },
        "levelling": {"rotation": np.eye(3), "translation": np.array([-3.0, -4.0, 2.1])},
    }


T0 = datetime(2026, 6, 1, 8, 0, tzinfo=UTC)
