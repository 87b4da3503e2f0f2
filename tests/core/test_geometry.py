"""The method's steps on constructed data: a plane of known tilt, lines of known angle (vertical
too), a density profile with a known step, sampling inside the shrunk outline."""

from __future__ import annotations

import numpy as np
import pytest

from core.cloud import make_cloud
from core.corners import PanelFit, walk_panel
from core.errors import InputError
from core.ground import calibrate_ground, levelling_for, rotation_to_z
from core.lines import LineFit, LineModel, intersect, ransac_line
from core.sampling import draw_sampling_points, shrink_parallelogram
from core.site import GroundConfig, MethodConfig, RoiConfig, Site


def _tilted_ground(tilt_deg: float, azimuth: float, n: int = 20000, seed: int = 0):
    rng = np.random.default_rng(seed)
    t = np.radians(tilt_deg)
    normal = np.array([np.sin(t) * np.cos(azimuth), np.sin(t) * np.sin(azimuth), np.cos(t)])
    xy = rng.uniform(-8, 8, (n, 2))
    # plane n . p + d = 0 with d = 4.5 (scanner 4.5 m above the ground)
    z = -(4.5 + normal[0] * xy[:, 0] + normal[1] * xy[:, 1]) / normal[2]
    pts = np.column_stack([xy, z + rng.normal(0, 0.01, n)])
    return pts, normal


@pytest.mark.parametrize(("tilt", "azimuth"), [(0.0, 0.0), (1.3, 0.4), (4.0, 2.5)])
def test_ground_fit_recovers_a_known_tilt(tilt: float, azimuth: float) -> None:
    pts, normal = _tilted_ground(tilt, azimuth)
    rng = np.random.default_rng(1)
    clutter = np.column_stack([rng.uniform(-3, 3, (500, 2)), rng.uniform(-4, -2, 500)])
    cloud = make_cloud(np.vstack([pts, clutter]))
    picks = np.array([[-6, -6, 0], [6, -6, 0], [6, 6, 0], [-6, 6, 0.0]])
    picks[:, 2] = -(4.5 + picks[:, :2] @ normal[:2]) / normal[2]
    site = Site(ground=GroundConfig(patch=picks), roi=RoiConfig(corners=picks))
    fit = calibrate_ground(cloud, site)
    assert fit.tilt_deg == pytest.approx(tilt, abs=0.02)
    assert np.degrees(np.arccos(fit.normal @ normal)) < 0.02
    assert fit.offset == pytest.approx(4.5, abs=0.005)
    assert fit.rms < 0.015 and fit.n_points > 10000


def test_levelling_puts_the_ground_at_zero_and_turns_the_roi_along_y() -> None:
    pts, normal = _tilted_ground(2.0, 1.0, n=2000)
    roi = np.array([[2, 0, 0], [2, 3, 0], [-12, 6, 0], [-12, 3, 0.0]])  # long side ~ along -x
    lev = levelling_for(normal, 4.5, roi)
    site_pts = lev.to_site(pts)
    assert np.abs(site_pts[:, 2]).max() < 0.05
    np.testing.assert_allclose(lev.to_scanner(site_pts), pts, atol=1e-9)
    flat = lev.to_site(roi)[:, :2]
    long_edge = flat[2] - flat[1]
    assert abs(long_edge[0]) < 0.35 * abs(long_edge[1])  # long side now runs along Y
    np.testing.assert_allclose(rotation_to_z(normal) @ normal, [0, 0, 1], atol=1e-12)


def test_too_few_ground_points_is_input_error() -> None:
    cloud = make_cloud(np.array([[50.0, 50.0, 0.0], [51.0, 50.0, 0.0]]))
    picks = np.array([[0, 0, -4.5], [1, 0, -4.5], [0, 1, -4.5]])
    site = Site(ground=GroundConfig(patch=picks), roi=RoiConfig(corners=np.zeros((4, 3))))
    with pytest.raises(InputError, match="at least 3"):
        calibrate_ground(cloud, site)


@pytest.mark.parametrize("angle_deg", [0.0, 17.0, 45.0, 89.9, 90.0, 135.0])
def test_ransac_line_of_known_angle_with_outliers(angle_deg: float) -> None:
    rng = np.random.default_rng(5)
    d = np.array([np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))])
    n = np.array([-d[1], d[0]])
    s = rng.uniform(-5, 5, 800)
    pts = np.array([1.0, -2.0]) + np.outer(s, d) + np.outer(rng.normal(0, 0.01, 800), n)
    outliers = rng.uniform(-6, 6, (300, 2))
    fit = ransac_line(
        np.vstack([pts, outliers]),
        iterations=200,
        tolerance=0.04,
        sample=8,
        rng=np.random.default_rng(0),
    )
    assert isinstance(fit, LineFit)
    assert abs(abs(fit.model.direction @ d) - 1) < 1e-4
    assert abs(fit.model.residuals(np.array([[1.0, -2.0]]))[0]) < 0.005
    assert fit.n_inliers >= 780 and fit.rms < 0.015


def test_vertical_line_does_not_degenerate() -> None:
    pts = np.column_stack([np.full(50, 3.0), np.linspace(-1, 1, 50)])
    model = LineModel.from_estimate(pts)
    assert abs(model.direction[1]) == pytest.approx(1.0)
    np.testing.assert_allclose(model.residuals(pts), 0, atol=1e-12)
    cross = intersect(model, LineModel(np.array([0.0, 0.5]), np.array([1.0, 0.0])))
    np.testing.assert_allclose(cross, [3.0, 0.5])
    assert intersect(model, model) is None


def _panel_points(length: float, density: float, seed: int, gap: tuple[float, float] | None = None):
    """A panel along +x from the origin: points per metre ``density``, heights 1..2.5 m."""
    rng = np.random.default_rng(seed)
    n = int(length * density)
    x = rng.uniform(0, length, n)
    if gap is not None:
        x = x[(x < gap[0]) | (x > gap[1])]
    ab = np.column_stack([x, rng.normal(0, 0.005, x.size)])
    z = rng.uniform(1.0, 2.5, x.size)
    return ab, z


def _walk(ab: np.ndarray, z: np.ndarray, scanner: np.ndarray) -> PanelFit:
    line = LineModel(np.array([0.0, 0.0]), np.array([1.0, 0.0]))
    fit = LineFit(model=line, inliers=np.ones(len(ab), bool), n_inliers=len(ab), rms=0.005)
    panel = PanelFit(line=line, fit=fit, n_band=len(ab), band_ab=ab, band_z=z)
    walk_panel(panel, np.zeros(2), ab, z, scanner, 15.0, MethodConfig())
    return panel


def test_density_walk_ends_at_a_known_step() -> None:
    ab, z = _panel_points(7.3, 3000, 1)
    # beyond the panel a sparse clutter: density drops by 90 %
    tail_ab, tail_z = _panel_points(3.0, 300, 2)
    tail_ab[:, 0] += 7.3
    panel = _walk(np.vstack([ab, tail_ab]), np.concatenate([z, tail_z]), np.array([-3, 3, 5.0]))
    assert panel.end == pytest.approx(7.3, abs=0.02)
    assert panel.stop in ("density", "gap")
    assert panel.density_step < 0.3
    assert panel.coverage > 0.95


def test_gap_with_rays_through_ends_the_panel_but_a_shadow_does_not() -> None:
    scanner = np.array([-3.0, 3.0, 5.0])
    # a panel 0..6 m, a 0.1 m gap, then a cab side 6.1..8.5 m in the same line
    ab, z = _panel_points(8.5, 3000, 3, gap=(6.0, 6.1))
    # rays through the gap go on and hit something 0.3 m beyond the panel's line
    rng = np.random.default_rng(4)
    cross = np.column_stack([rng.uniform(6.0, 6.1, 400), np.zeros(400)])
    ray = cross - scanner[:2]
    length = np.linalg.norm(ray, axis=1)
    wall = cross + 0.3 * ray / length[:, None]
    wall_z = scanner[2] + (1 + 0.3 / length) * (1.8 - scanner[2])
    both_ab = np.vstack([ab, wall])
    both_z = np.concatenate([z, wall_z])
    panel = _walk(both_ab, both_z, scanner)
    assert panel.stop == "gap" and panel.end == pytest.approx(6.0, abs=0.03)
    # the same hole with nothing behind it (a shadow) is bridged
    shadow = _walk(ab, z, scanner)
    assert shadow.end == pytest.approx(8.5, abs=0.03) and shadow.bridged >= 1


def test_sampling_points_lie_inside_the_shrunk_outline_and_the_seed_is_reported() -> None:
    c1, c2, c3 = np.array([0.0, 0.0]), np.array([2.5, 0.1]), np.array([-0.2, 13.0])
    plan = draw_sampling_points(c1, c2, c3, margin=0.2, count=200, seed=None)
    assert plan is not None and isinstance(plan.seed, int)
    origin, eu, ev = shrink_parallelogram(c1, c2, c3, 0.2)
    st = np.linalg.solve(np.column_stack([eu, ev]), (plan.points - origin).T).T
    assert (st >= 0).all() and (st <= 1).all()
    # each point at least 0.2 m from every edge of the outline
    outline = [c1, c2, c2 + c3 - c1, c3]
    for a, b in zip(outline, outline[1:] + outline[:1], strict=True):
        e = (b - a) / np.linalg.norm(b - a)
        dist = np.abs((plan.points - a) @ np.array([-e[1], e[0]]))
        assert dist.min() >= 0.2 - 1e-9
    again = draw_sampling_points(c1, c2, c3, margin=0.2, count=200, seed=plan.seed)
    np.testing.assert_array_equal(again.points, plan.points)
    assert draw_sampling_points(c1, c2, c3, margin=1.3, count=3, seed=1) is None
