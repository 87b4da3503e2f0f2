"""Rear far on constructed data: the panel thickness from the side panel's top rim through
range noise, a side line kept on the outer face by a dense rim, the thickness judgement, a
rear seen edge-on, and tarp-bow posts on the rim."""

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


def test_the_step_behind_a_far_corner_is_allowed_its_edge_bloom() -> None:
    from core.checks import thickness_reason

    m = MethodConfig()
    rim = {"thickness": 0.051, "thickness_rim": 0.051, "seen_from_inside": True}
    # 9 cm for a 5.1 cm rim: 19 m away the side's end edge blooms by half a 5.7 cm footprint
    step = {**rim, "thickness_step": 0.09}
    assert thickness_reason({**step, "step_range": 19.0}, m) is None
    # the same step 4 m away is the rear line off the inner face
    assert "runs on" in str(thickness_reason({**step, "step_range": 4.0}, m))
    # and a step past the bloom at 19 m still refuses
    far = {**rim, "thickness_step": 0.12, "step_range": 19.0}
    assert "runs on" in str(thickness_reason(far, m))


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


def test_a_face_across_the_load_is_a_wall_unless_shown_to_stop_short_of_the_far_side() -> None:
    from core.inside import facing_wall_before_end

    rng = np.random.default_rng(11)
    m = MethodConfig()
    width, top = 2.1, 1.95
    # grain 0.15 m below the top all along (0..5.8 m); a face 0.15 m high across it at 3.9 m
    n = 12000
    grain = np.column_stack(
        [rng.uniform(0, 5.8, n), rng.uniform(0, width, n), np.full(n, top - 0.15)]
    )
    f = 1500
    face = np.column_stack(
        [rng.normal(3.9, 0.02, f), rng.uniform(0, width, f), rng.uniform(top - 0.15, top, f)]
    )
    side = _panel(grain, end=5.8)
    args = (side, np.zeros(2), np.array([0.0, 1.0]), width, top, m)
    wall = np.vstack([grain, face])
    assert facing_wall_before_end(wall[:, :2], wall[:, 2], *args) == pytest.approx(3.9, abs=0.03)
    # a rolled tarp lying across the load, its face as dense, stopping 0.25 m short of both
    # side panels' outer faces: no wall of the compartment's
    roll = face[(face[:, 1] > 0.25) & (face[:, 1] < width - 0.25)]
    rolled = np.vstack([grain, roll])
    assert facing_wall_before_end(rolled[:, :2], rolled[:, 2], *args) is None
    # nor one that reaches the near side only
    one = np.vstack([grain, face[face[:, 1] < width - 0.25]])
    assert facing_wall_before_end(one[:, :2], one[:, 2], *args) is None


def test_a_rear_seen_edge_on_is_not_taken_along_the_side_panel() -> None:
    from core.corners import _fit_rear_on, _off_square, fit_rear

    rng = np.random.default_rng(31)
    m = MethodConfig()
    # the truck's rear stopped beside the scanner: the side panel (outer face y = 0) dense near
    # the rear corner, the rear panel (x = 0) seen edge-on: its top rim only, sparse, with the
    # bumper under it and the grain's edge just inside it
    n = 60000
    side_x = np.concatenate([rng.uniform(0, 12, n), rng.uniform(0, 0.4, n // 2)])
    side = np.column_stack(
        [side_x, rng.normal(0, 0.006, side_x.size), rng.uniform(1.2, 2.5, side_x.size)]
    )
    rim = np.column_stack(
        [rng.normal(0.0, 0.01, 700), rng.uniform(-2.4, 0, 700), rng.uniform(2.44, 2.5, 700)]
    )
    bumper = np.column_stack(
        [rng.uniform(0.1, 0.2, 3000), rng.uniform(-2.0, -0.3, 3000), rng.uniform(0.4, 0.6, 3000)]
    )
    grain = np.column_stack(
        [rng.uniform(0.15, 3, 20000), rng.uniform(-2.35, -0.05, 20000), np.full(20000, 2.0)]
    )
    pts = np.vstack([side, rim, bumper, grain])
    ab, z = pts[:, :2], pts[:, 2]
    line = LineModel(np.zeros(2), np.array([1.0, 0.0]))
    band = np.abs(ab[:, 1]) < 0.25
    fit = LineFit(model=line, inliers=band[band], n_inliers=int(band.sum()), rms=0.006)
    panel = PanelFit(line=line, fit=fit, n_band=int(band.sum()), band_ab=ab[band], band_z=z[band])
    u, v = np.array([-1.0, 0.0]), line.normal
    rows = (-m.max_width - 0.2, 0.2)
    first = _fit_rear_on(ab, z, u, v, rows, m, np.random.default_rng(1))
    assert first is None or _off_square(panel, first) > m.max_corner_angle_error  # has teeth
    rear = fit_rear(ab, z, panel, u, m, np.random.default_rng(1))
    assert rear is not None and rear.info.get("refit_away_from_side")
    assert _off_square(panel, rear) < 1.0
    assert abs(float(rear.line.residuals(np.zeros((1, 2)))[0])) < 0.02  # on the rim at x = 0


def test_posts_standing_on_the_rim_do_not_raise_the_panel_top() -> None:
    from core.thickness import _dense_top

    rng = np.random.default_rng(32)
    face = rng.uniform(1.2, 2.5, 40000)
    posts = rng.uniform(2.5, 3.4, 1500)  # tarp-bow posts every metre, a few cm wide
    top = _dense_top(np.concatenate([face, posts]))
    assert top == pytest.approx(2.5, abs=0.02)
    assert np.percentile(np.concatenate([face, posts]), 99) > 3.0  # what a quantile reads
