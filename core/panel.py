"""One panel's fit: its outer face line and what the walk along it found."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from core.lines import LineFit, LineModel


@dataclass
class PanelFit:
    """One panel's outer face line (direction from c1 to its far end) and the walk's evidence."""

    line: LineModel
    fit: LineFit
    n_band: int
    band_ab: np.ndarray  # (B, 2) local points within line_band of the reference line
    band_z: np.ndarray  # (B,) their heights
    end: float = 0.0  # m from c1 along line.direction
    stop: str = ""
    density_step: float = float("nan")
    coverage: float = float("nan")
    height: float = float("nan")
    bulge: float = 0.0
    bridged: int = 0
    info: dict[str, Any] = field(default_factory=dict)

    def quality(self) -> dict[str, Any]:
        return {
            "line_rms": round(self.fit.rms, 4),
            "inliers": self.fit.n_inliers,
            "inlier_fraction": round(self.fit.n_inliers / max(self.n_band, 1), 3),
            "length": round(self.end, 3),
            "stop": self.stop,
            "density_step": _r(self.density_step),
            "coverage": _r(self.coverage),
            "top_height": _r(self.height),
            "bulge": round(self.bulge, 3),
            "shadows_bridged": self.bridged,
            "thickness": self.info.get("thickness"),
            "thickness_rough": self.info.get("thickness_rough"),
            "thickness_edge": self.info.get("thickness_edge"),
            "thickness_rim": self.info.get("thickness_rim"),
            "thickness_step": self.info.get("thickness_step"),
            "front_face": self.info.get("front_face"),
            "front_face_conflict": self.info.get("front_face_conflict"),
            "end_walk": self.info.get("end_walk"),
            "continuation": self.info.get("continuation"),
            "rim_outer": self.info.get("rim_outer"),
            "rim_contrast": self.info.get("rim_contrast"),
            "rim_line": self.info.get("rim_line"),
            "rim_reach": self.info.get("rim_reach"),
        }


def _r(v: float) -> float | None:
    return None if not np.isfinite(v) else round(float(v), 3)
