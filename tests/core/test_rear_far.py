"""Rear far on constructed data: the panel thickness from the side panel's top rim through
range noise, a side line kept on the outer face by a dense rim, the thickness judgement, and
an inside whose front a cab hides."""

from __future__ import annotations

import numpy as np
import pytest

from core.corners import PanelFit, refit_on_ends
from core.lines import LineFit, LineModel
from core.site import MethodConfig
from core.thickness import rim_width

SCANNER = np.array([9.0, 4.0, 5.0])


def _ray_noise(xyz: np.ndarray, sigma: float, seed: int) -> np.ndarray:
    ray = xyz - SCANNER
    ray /= np.linalg.norm(ray, axis=1)[:, None]
    return xyz + np.random.default_rng(seed).normal(0, sigma, (len(xyz), 1)) * ray


def _side_panel(thickness: float, seed: int, rim_points: int = 6000) -> np.ndarray:
    """A 10 m side panel on y = 0 (outer face, the scanner at +y), its top rim at 2.5 m from
    y = 0 in to y = -thickness, grain 0.3 m below it further in; with range noise."""
    rng = np.random.default_rng(seed)
    n = 40000
    face = np.column_stack([rng.uniform(0, 10, n), np.zeros(n), rng.uniform(1.2, 2.5, n)])
    rim = np.column_stack(
        [
            rng.uniform(0, 10, rim_points),
            rng.uniform(-thickness, 0.0, rim_points),
            np.full(rim_points, 2.5),
        ]
    )
    g = 8000
    grain = np.column_stack(
        [rng.uniform(0, 10, g), rng.uniform(-0.25, -thickness, g), np.full(g, 2.2)]
    )
    return _ray_noise(np.vstack([face, rim, grain]), 0.025, seed + 1)


def _panel(pts: np.ndarray, end: float = 10.0, height: float = 2.5) -> PanelFit:
    line = LineModel(np.array([0.0, 0.0]), np.array([1.0, 0.0]))
    fit = LineFit(model=line, inliers=np.ones(len(pts), bool), n_inliers=len(pts), rms=0.01)
    panel = PanelFit(line=line, fit=fit, n_band=len(pts), band_ab=pts[:, :2], band_z=pts[:, 2])
    panel.end, panel.height = end, height
    panel.info["z_cut"] = 1.85
    return panel


@pytest.mark.parametrize("thickness", [0.035, 0.05, 0.07])
def test_the_top_rim_gives_the_panel_thickness_through_range_noise(thickness: float) -> None:
    pts = _side_panel(thickness, seed=int(thickness * 1000))
    width = rim_width(_panel(pts), np.zeros(2), SCANNER, MethodConfig())
    assert width == pytest.approx(thickness, abs=0.005)


def test_no_rim_seen_gives_no_thickness() -> None:
    pts = _side_panel(0.05, seed=3, rim_points=20)
    assert rim_width(_panel(pts), np.zeros(2), SCANNER, MethodConfig()) is None


def test_a_dense_top_rim_does_not_pull_the_side_line_off_the_outer_face() -> None:
    rng = np.random.default_rng(21)
    m = MethodConfig()
    # the outer face on y = 0 over 12 m; near the scanner (x 11..12) its 5 cm rim is dense
    n = 30000
    face = np.column_stack(
        [rng.uniform(0, 12, n), rng.normal(0, 0.01, n), rng.uniform(1.2, 2.5, n)]
    )
    k = 20000
    rim = np.column_stack(
        [rng.uniform(11, 12, k), rng.uniform(-0.05, 0, k), rng.normal(2.5, 0.01, k)]
    )
    pts = np.vstack([face, rim])

    def offset_at_far_end(height: float) -> float:
        panel = _panel(pts, end=12.0, height=height)
        refit_on_ends(panel, np.zeros(2), m, np.random.default_rng(1))
        return abs(float(panel.line.residuals(np.array([[12.0, 0.0]]))[0]))

    assert offset_at_far_end(2.5) < 0.002
    # fitted with the rim (no top height known), that end of the line moves inward
    assert offset_at_far_end(float("nan")) > 0.005


def test_rear_far_thickness_judged_on_the_rim_when_it_is_seen() -> None:
    from core.checks import thickness_reason

    m = MethodConfig()
    rim = {"thickness": 0.05, "thickness_rim": 0.05, "seen_from_inside": True}
    # a far rear corner holds few points: a short step does not refuse a measured rim
    assert thickness_reason({**rim, "thickness_step": 0.0}, m) is None
    # a step far longer than the rim: the rear line is not on the rear panel's inner face
    assert "runs on" in str(thickness_reason({**rim, "thickness_step": 0.09}, m))
    behind = {**rim, "thickness_step": 0.05, "seen_from_inside": False}
    assert "layout" in str(thickness_reason(behind, m))
    thick = {**rim, "thickness": 0.15, "thickness_rim": 0.15, "thickness_step": 0.15}
    assert "outside" in str(thickness_reason(thick, m))


def test_an_inside_hidden_by_a_cab_is_no_change_of_its_height() -> None:
    from core.inside import interior_end

    rng = np.random.default_rng(4)
    m = MethodConfig()
    width = 2.4
    # grain level over 0..12.3 m, nothing seen 12.3..12.9 m (a cab above the panels hides it
    # from the scanner), then the cab roof 0.7 m higher from 13.5 m on
    n = 60000
    grain = np.column_stack([rng.uniform(0, 12.3, n), rng.uniform(0.1, width, n)])
    roof = np.column_stack([rng.uniform(13.5, 15.5, 8000), rng.uniform(0.1, width, 8000)])
    ab = np.vstack([grain, roof])
    z = np.concatenate([rng.normal(2.0, 0.01, n), rng.normal(2.7, 0.01, 8000)])
    side = _panel(np.column_stack([ab, z]), end=12.9)
    change, last_level, level = interior_end(
        ab, z, side, np.zeros(2), np.array([0.0, 1.0]), width, 16.0, m
    )
    assert level == pytest.approx(2.0, abs=0.02)
    assert change == pytest.approx(13.5, abs=0.01)
    assert last_level == pytest.approx(12.3, abs=0.01)


def test_the_front_panels_inner_face_places_a_far_end_through_range_noise() -> None:
    from core.inside import front_face_position

    rng = np.random.default_rng(9)
    m = MethodConfig()
    width, top, inner = 2.4, 2.5, 11.95
    # seen from a scanner behind the rear: grain 0.3 m below the top, the front panel's inner
    # face from the grain up to the top across the width; range noise runs along the rays,
    # nearly along the side line
    scanner = np.array([-2.0, -3.0, 5.0])
    n = 40000
    grain = np.column_stack(
        [rng.uniform(0.0, inner, n), rng.uniform(0.0, width, n), np.full(n, top - 0.3)]
    )
    f = 3000
    face = np.column_stack(
        [np.full(f, inner), rng.uniform(0.0, width, f), rng.uniform(top - 0.3, top, f)]
    )
    pts = np.vstack([grain, face])
    ray = pts - scanner
    ray /= np.linalg.norm(ray, axis=1)[:, None]
    pts = pts + rng.normal(0, 0.025, (len(pts), 1)) * ray
    side = _panel(pts, end=12.02)
    at = front_face_position(
        pts[:, :2], pts[:, 2], side, np.zeros(2), np.array([0.0, 1.0]), width, top, m
    )
    assert at == pytest.approx(inner, abs=0.005)
    # without the face (the grain alone) there is no wall to place the end by
    flat = front_face_position(
        grain[:, :2], grain[:, 2], side, np.zeros(2), np.array([0.0, 1.0]), width, top, m
    )
    assert flat is None


def test_a_wall_facing_the_scanner_well_inside_the_outline_is_found_and_grain_is_not() -> None:
    from core.inside import facing_wall_before_end

    rng = np.random.default_rng(10)
    m = MethodConfig()
    width, top = 2.1, 1.95
    # grain 0.15 m below the top over 0..3.9 m, seen at grazing incidence (sparse); the front
    # panel's inner face at 3.9 m from the grain up to the top; a cab roof 4 cm under the top
    # beyond it, out to 5.8 m where the walk ended
    n = 8000
    gx = 3.9 * np.sqrt(rng.uniform(0, 1, n))
    grain = np.column_stack([gx, rng.uniform(0, width, n), np.full(n, top - 0.15)])
    f = 1500
    face = np.column_stack(
        [rng.normal(3.9, 0.02, f), rng.uniform(0, width, f), rng.uniform(top - 0.15, top, f)]
    )
    r = 4000
    roof = np.column_stack(
        [rng.uniform(4.0, 5.8, r), rng.uniform(0, width, r), np.full(r, top - 0.04)]
    )
    with_face = np.vstack([grain, face, roof])
    side = _panel(with_face, end=5.8)
    args = (side, np.zeros(2), np.array([0.0, 1.0]), width, top, m)
    at = facing_wall_before_end(with_face[:, :2], with_face[:, 2], *args)
    assert at == pytest.approx(3.9, abs=0.03)
    plain = np.vstack([grain, roof])
    assert facing_wall_before_end(plain[:, :2], plain[:, 2], *args) is None
