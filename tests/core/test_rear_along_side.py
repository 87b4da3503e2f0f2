"""A rear seen edge-on or from inside (the rear stopped at the scanner): the far side panel's
dense first stretch inside the rear's band outnumbered the sparse rear panel and the rear line
was taken along it. The bench's tarp-bows table1-8 (seed 7514, part load, stop -0.21) was
refused as "the side and rear panels meet at 3.7 deg" at full density and 1.3 deg at 30 %."""

from __future__ import annotations

import numpy as np
import pytest

from core.corners import fit_panel, other_inliers
from core.lines import LineModel, ransac_line
from core.panel import PanelFit
from core.site import MethodConfig

WIDTH = 2.1


def _band(n_rear: int, seed: int) -> np.ndarray:
    """The rear's band: the rear panel across x = 0 from y = 0 to -WIDTH (sparse), and the
    first 0.25 m of the far side panel's inner face on y = -WIDTH (dense); 1 cm noise."""
    rng = np.random.default_rng(seed)
    rear = np.column_stack([rng.normal(0, 0.01, n_rear), rng.uniform(-WIDTH, 0, n_rear)])
    k = 3000
    far = np.column_stack([rng.uniform(0.02, 0.25, k), -WIDTH + rng.normal(0, 0.01, k)])
    return np.vstack([rear, far])


def _side(m: MethodConfig, rng: np.random.Generator) -> PanelFit:
    pts = np.column_stack([np.linspace(0, 4, 400), np.zeros(400)])
    return fit_panel(pts, np.full(400, 2.0), LineModel(np.zeros(2), np.array([1.0, 0.0])),
                     np.array([0.0, 1.0]), m, rng)  # fmt: skip


def _along_far_side(band: np.ndarray, m: MethodConfig, rng: np.random.Generator) -> PanelFit:
    far = band[:, 1] < -WIDTH + 0.05
    fit = ransac_line(band[far], iterations=50, tolerance=m.ransac_tolerance, sample=2, rng=rng)
    assert fit is not None
    inliers = np.zeros(len(band), bool)
    inliers[np.flatnonzero(far)[fit.inliers]] = True
    fit = type(fit)(model=fit.model, inliers=inliers, n_inliers=int(inliers.sum()), rms=fit.rms)
    return PanelFit(line=fit.model, fit=fit, n_band=len(band), band_ab=band,
                    band_z=np.full(len(band), 2.0))  # fmt: skip


@pytest.mark.parametrize(("n_rear", "seed"), [(150, 1), (300, 2), (600, 3)])
def test_a_rear_line_along_the_far_side_gives_way_to_the_rear_panel(n_rear: int, seed: int) -> None:
    m = MethodConfig()
    rng = np.random.default_rng(seed)
    band = _band(n_rear, seed)
    side = _side(m, rng)
    found = other_inliers(_along_far_side(band, m, rng), side, np.array([-1.0, 0.0]), m, rng)
    assert found is not None
    assert abs(float(found.line.direction[0])) < np.sin(np.radians(1.0))  # square to the side
    assert abs(float(found.line.residuals(np.zeros((1, 2)))[0])) < 0.01  # through the rear
    assert found.info["set_aside"] > 0


def test_a_few_points_across_are_no_rear_panel() -> None:
    m = MethodConfig()
    rng = np.random.default_rng(4)
    band = _band(0, 4)
    post = np.column_stack([rng.normal(0, 0.01, 80), rng.uniform(-0.3, 0, 80)])  # 0.3 m
    band = np.vstack([band, post])
    along = _along_far_side(band, m, rng)
    assert other_inliers(along, _side(m, rng), np.array([-1.0, 0.0]), m, rng) is along
