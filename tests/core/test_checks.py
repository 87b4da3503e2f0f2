"""The judge's checks on constructed scenes: a compartment 12 x 2.4 m seen from a scanner beside
its rear, loads of every shape (heaps, a ridge, a part load, empty, heaped above the rim) that
no check may read, and outlines the rays the scanner cast refute."""

from __future__ import annotations

import math

import numpy as np
import pytest

from core.checks import CHECKS, Evidence, free_space, judge, sampling_density
from core.density import returns_per_square_degree
from core.freespace import rays_through_walls
from core.lines import LineFit, LineModel
from core.method_config import MethodConfig
from core.panel import PanelFit
from core.reasons import REASONS, Reason
from core.roi import roi_frame

LENGTH, WIDTH, TOP, BOTTOM = 12.0, 2.4, 2.5, 1.2
SCANNER = np.array([1.0, 3.5, 5.0])  # beside the rear, outside the side panel (y = 0 outer face)
CORNERS = np.array([[0.0, 0.0], [0.0, -WIDTH], [LENGTH, 0.0], [LENGTH, -WIDTH]])  # c1 c2 c3 c4


def _grain(load: str, x: np.ndarray, y: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """The load's surface height at (x, y) inside the compartment."""
    base = BOTTOM + 0.1
    if load == "empty":
        return np.full(x.size, base)
    repose = np.tan(np.radians(rng.uniform(22, 30)))
    if load.startswith("heaps"):
        spouts = np.linspace(2.0, LENGTH - 2.0, int(load[-1]))
        r = np.min(np.hypot(x[:, None] - spouts, (y + WIDTH / 2)[:, None]), axis=1)
        return np.minimum(TOP - 0.1, BOTTOM + 0.5 + 1.2 - repose * r).clip(base)
    if load == "ridge":
        return np.minimum(TOP - 0.05, BOTTOM + 0.6 + 1.0 - repose * np.abs(y + WIDTH / 2))
    if load == "part":  # grain over the first 5 m only, the floor beyond
        return np.where(x < 5.0, BOTTOM + 0.9, base)
    if load == "above-rim":  # heaped 0.4 m over the rim in the middle
        r = np.hypot(x - LENGTH / 2, y + WIDTH / 2)
        return np.maximum(TOP + 0.4 - repose * r, BOTTOM + 1.0)
    raise ValueError(load)


def _visible(p: np.ndarray, walls_top: float = TOP) -> np.ndarray:
    """Returns a scanner could get: a ray crossing a panel's plane within the panel and under its
    top is stopped there (the panels block it)."""
    ok = np.ones(len(p), bool)
    for a, b in (
        (CORNERS[0], CORNERS[1]),
        (CORNERS[0], CORNERS[2]),
        (CORNERS[2], CORNERS[3]),
        (CORNERS[1], CORNERS[3]),
    ):
        d = (b - a) / np.linalg.norm(b - a)
        n = np.array([-d[1], d[0]])
        s_a = float((a - SCANNER[:2]) @ n)
        s_p = p[:, :2] @ n - float(SCANNER[:2] @ n)
        lam = np.divide(s_a, s_p, out=np.full(len(p), 2.0), where=np.abs(s_p) > 1e-9)
        x = SCANNER[:2] + lam[:, None] * (p[:, :2] - SCANNER[:2])
        zc = SCANNER[2] + lam * (p[:, 2] - SCANNER[2])
        t = (x - a) @ d
        crosses = (lam > 0) & (lam < 1 - 1e-3) & (t > 0) & (t < np.linalg.norm(b - a))
        ok &= ~(crosses & (zc > BOTTOM) & (zc < walls_top))
    return ok


def scene(load: str, seed: int = 1, dark: bool = False, n: int = 60_000) -> np.ndarray:
    """Returns from the panels the scanner sees (the side's outer face, the inner faces of the
    far side and the front over the load, the rear's outer face), the load, the ground."""
    rng = np.random.default_rng(seed)
    side_x = rng.uniform(0, LENGTH, n)
    side = np.column_stack([side_x, rng.normal(0.0, 0.005, n), rng.uniform(BOTTOM, TOP, n)])
    if dark:  # dark spans of the side panel return nothing
        side = side[~(((side_x > 3) & (side_x < 4.2)) | ((side_x > 7) & (side_x < 8.5)))]
    inside = np.column_stack([rng.uniform(0, LENGTH, n), rng.uniform(-WIDTH + 0.05, -0.05, n)])
    load_z = _grain(load, inside[:, 0], inside[:, 1], rng)
    far = np.column_stack(
        [
            rng.uniform(0, LENGTH, n // 2),
            np.full(n // 2, -WIDTH + 0.04),
            rng.uniform(BOTTOM, TOP, n // 2),
        ]
    )
    front = np.column_stack(
        [
            np.full(n // 4, LENGTH - 0.04),
            rng.uniform(-WIDTH, 0, n // 4),
            rng.uniform(BOTTOM, TOP, n // 4),
        ]
    )
    ground = np.column_stack(
        [rng.uniform(-3, LENGTH + 4, n), rng.uniform(-WIDTH - 4, 3, n), np.zeros(n)]
    )
    pts = np.vstack([side, np.column_stack([inside, load_z]), far, front, ground])
    return pts[_visible(pts)]


def _panel(pts: np.ndarray, line: LineModel, end: float) -> PanelFit:
    sel = np.abs(line.residuals(pts[:, :2])) < 0.25
    fit = LineFit(
        model=line, inliers=np.ones(int(sel.sum()), bool), n_inliers=int(sel.sum()), rms=0.005
    )
    p = PanelFit(
        line=line, fit=fit, n_band=int(sel.sum()), band_ab=pts[sel, :2], band_z=pts[sel, 2]
    )
    p.end, p.stop, p.coverage, p.height = end, "density", 1.0, TOP
    p.info.update(z_cut=BOTTOM + 0.65, continuation=0.0, continuation_points=0)
    return p


def _evidence(pts: np.ndarray, corners: np.ndarray, m: MethodConfig) -> Evidence:
    side = _panel(pts, LineModel(corners[0], np.array([1.0, 0.0])), float(corners[2, 0]))
    rear = _panel(pts, LineModel(corners[0], np.array([0.0, -1.0])), float(-corners[1, 1]))
    frame = roi_frame(np.array([[-2.0, 2.0], [LENGTH + 2, 2.0], [LENGTH + 2, -5.0], [-2.0, -5.0]]))
    local = frame.to_local(corners)
    rays = rays_through_walls(pts[:, :2], pts[:, 2], SCANNER, corners, TOP, BOTTOM + 0.65, m)
    return Evidence(
        side=side,
        rear=rear,
        angle=90.0,
        length=float(corners[2, 0]),
        width=float(-corners[1, 1]),
        local=local,
        frame=frame,
        m=m,
        rear_far=False,
        rays=rays,
    )


@pytest.mark.parametrize(
    "load", ["heaps1", "heaps2", "heaps3", "ridge", "part", "empty", "above-rim"]
)
def test_no_check_fires_on_a_right_outline_whatever_the_load(load: str) -> None:
    m = MethodConfig()
    pts = scene(load, seed=len(load))
    table, failed, reason = judge(_evidence(pts, CORNERS, m))
    assert failed is None, (load, reason)
    rays = {r["name"]: r for r in table}["rays_through_walls"]
    assert rays["figure"] is not None and rays["figure"] <= 0.05


def test_dark_spans_of_the_side_panel_refute_nothing() -> None:
    m = MethodConfig()
    out = free_space(_evidence(scene("heaps2", dark=True), CORNERS, m))
    assert out.reason is None and (out.figure or 0.0) <= 0.05


@pytest.mark.parametrize("load", ["heaps3", "empty", "part"])
def test_an_end_found_short_is_refuted_by_the_rays_through_its_front_panel(load: str) -> None:
    m = MethodConfig()
    short = CORNERS.copy()
    short[2:, 0] = 6.0  # the walk stopped at 6 m (a dark span): the front panel claimed there
    out = free_space(_evidence(scene(load), short, m))
    assert out.reason is not None and out.reason.id == "rays_through_wall"
    assert out.reason.figures["wall"] == "front"
    assert "front panel" in out.reason.text


def test_a_width_found_narrow_is_refuted_by_the_rays_through_its_far_side() -> None:
    m = MethodConfig()
    narrow = CORNERS.copy()
    narrow[[1, 3], 1] = -1.9
    out = free_space(_evidence(scene("heaps1"), narrow, m))
    assert out.reason is not None and out.reason.figures["wall"] == "far side"


def test_a_side_claimed_over_a_gap_is_refuted_by_the_rays_through_it() -> None:
    # the compartment ends at 8 m, a cab's side from 8.5 m; the outline claimed runs to 12 m
    m = MethodConfig()
    pts = scene("heaps2")
    gap = (pts[:, 0] > 8.0) & (pts[:, 0] < 8.5) & (np.abs(pts[:, 1]) < 0.02)
    pts = pts[~gap]
    rng = np.random.default_rng(5)
    behind = np.column_stack(
        [rng.uniform(8.05, 8.45, 4000), rng.uniform(-WIDTH, -0.2, 4000), np.zeros(4000)]
    )
    # seen through the gap: the ground between the compartment and the cab, and the cab's
    # back wall, both behind the side panel's plane under its top
    wall = np.column_stack(
        [np.full(3000, 8.5), rng.uniform(-WIDTH, -0.1, 3000), rng.uniform(BOTTOM, TOP, 3000)]
    )
    seen = np.vstack([behind, wall])
    ray_z = SCANNER[2] + (seen[:, 2] - SCANNER[2]) * (SCANNER[1] / (SCANNER[1] - seen[:, 1]))
    seen = seen[(ray_z > BOTTOM) & (ray_z < TOP)]  # rays that entered through the gap
    out = free_space(_evidence(np.vstack([pts, seen]), CORNERS, m))
    assert out.reason is not None and out.reason.figures["wall"] == "side"
    assert 7.9 < out.reason.figures["at"] < 8.6


def test_every_check_is_reported_with_its_figure_and_threshold() -> None:
    m = MethodConfig()
    ev = _evidence(scene("heaps1"), CORNERS, m)
    table, _, _ = judge(ev)
    assert [r["name"] for r in table] == [c.name for c in CHECKS]
    assert len({r["name"] for r in table}) == len(table)
    for row in table:
        assert set(row) == {"name", "evidence", "figure", "threshold", "fired"}
        assert isinstance(row["evidence"], str) and row["evidence"]
        assert row["fired"] is False
        for key in ("figure", "threshold"):
            assert row[key] is None or isinstance(row[key], float)


def test_each_panel_check_fires_on_its_own_threshold_with_a_registered_reason() -> None:
    pts = scene("heaps1")
    cases = {
        "side_line_inliers": MethodConfig(min_line_inliers=10**9),
        "side_inlier_fraction": MethodConfig(min_inlier_fraction=2.0),
        "side_line_rms": MethodConfig(max_line_rms=0.001),
        "side_coverage": MethodConfig(min_coverage=1.5),
        "corner_angle": MethodConfig(max_corner_angle_error=-1.0),
        "length_range": MethodConfig(max_length=10.0),
        "width_range": MethodConfig(min_width=3.0),
    }
    for name, m in cases.items():
        table, failed, reason = judge(_evidence(pts, CORNERS, m))
        assert failed is not None and failed.name == name, (name, failed)
        assert isinstance(reason, Reason) and reason.id in REASONS
        assert reason.text == REASONS[reason.id].format(**reason.figures)
        assert {r["name"]: r["fired"] for r in table}[name]


def _angular_scan(step_deg: float, distance: float) -> np.ndarray:
    """A scanner at the origin sampling a regular grid of directions (``step_deg`` apart) onto
    a wall ``distance`` away: returns per square degree 1 / step_deg^2, whatever the range."""
    az, el = np.meshgrid(np.arange(-30, 30, step_deg), np.arange(-20, 5, step_deg))
    az, el = np.radians(az.ravel()), np.radians(el.ravel())
    d = np.column_stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    return d * (distance / d[:, 0])[:, None]


def test_the_sampling_density_is_physical_and_refuses_a_sparse_scan() -> None:
    origin = np.zeros(3)
    near = returns_per_square_degree(_angular_scan(0.2, 4.0), origin)
    far = returns_per_square_degree(_angular_scan(0.2, 12.0), origin)
    assert near == pytest.approx(25.0, rel=0.1)  # 1 / 0.2^2
    assert far == pytest.approx(near, rel=0.05)  # angular: the range does not change it
    thin = returns_per_square_degree(_angular_scan(0.4, 4.0), origin)
    assert thin == pytest.approx(near / 4, rel=0.1)
    # airborne dust: single returns spread over many more directions than the wall fills
    rng = np.random.default_rng(3)
    dust = rng.uniform([1.0, -8.0, -6.0], [3.0, 8.0, 3.0], (6000, 3))
    dusty = returns_per_square_degree(np.vstack([_angular_scan(0.2, 4.0), dust]), origin)
    assert dusty == pytest.approx(near, rel=0.15)
    m = MethodConfig(min_returns_per_deg2=15.0)
    row, why = sampling_density(near, m)
    assert why is None and row["fired"] is False and row["threshold"] == 15.0
    row, why = sampling_density(thin, m)
    assert why is not None and why.id == "too_sparse" and row["fired"]
    assert f"{math.floor(thin * 10) / 10:.1f} returns per square degree" in why.text
    assert "validated from 15" in why.text


def test_a_wall_across_is_straight_the_front_of_a_heap_is_not() -> None:
    from core.inside import straight_across

    m = MethodConfig()
    rng = np.random.default_rng(41)
    c1, c2, c3 = CORNERS[0], CORNERS[1], CORNERS[2]
    n = 20000
    # a front panel's top edge 8 m from the rear, across the whole inside, at the panel top
    edge = np.column_stack([rng.normal(8.0, 0.01, n), rng.uniform(-WIDTH, 0, n)])
    z_edge = rng.normal(TOP, 0.01, n)
    assert straight_across(edge, z_edge, c1, c2, c3, 8.0, TOP - 0.04, TOP + 0.04, m) > 0.9
    # a cone of grain heaped over the rim: where its surface crosses the panel top is a circle
    xy = np.column_stack([rng.uniform(4, 12, 8 * n), rng.uniform(-WIDTH, 0, 8 * n)])
    r = np.hypot(xy[:, 0] - 9.5, xy[:, 1] + WIDTH / 2)
    zc = TOP + 0.4 - np.tan(np.radians(25)) * r
    band = np.abs(zc - TOP) < 0.04
    front = 9.5 - 0.4 / np.tan(np.radians(25))  # where the circle meets the truck's middle
    got = straight_across(xy[band], zc[band], c1, c2, c3, front, TOP - 0.04, TOP + 0.04, m)
    assert got < m.wall_straight_fraction
