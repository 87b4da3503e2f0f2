"""Panel ends on constructed data: wheels standing out past the end under the panel, and an
end that faces the scanner placed from its end face despite range noise along the rays."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from core.corners import PanelFit, walk_panel
from core.lines import LineFit, LineModel
from core.site import MethodConfig


def _walk(ab: np.ndarray, z: np.ndarray, scanner: np.ndarray, m: MethodConfig) -> PanelFit:
    line = LineModel(np.array([0.0, 0.0]), np.array([1.0, 0.0]))
    fit = LineFit(model=line, inliers=np.ones(len(ab), bool), n_inliers=len(ab), rms=0.005)
    panel = PanelFit(line=line, fit=fit, n_band=len(ab), band_ab=ab, band_z=z)
    walk_panel(panel, np.zeros(2), ab, z, scanner, 15.0, m)
    return panel


def _ray_noise(xyz: np.ndarray, scanner: np.ndarray, sigma: float, seed: int) -> np.ndarray:
    """Range noise: each point moves along its ray from the scanner."""
    ray = xyz - scanner
    ray /= np.linalg.norm(ray, axis=1)[:, None]
    return xyz + np.random.default_rng(seed).normal(0, sigma, (len(xyz), 1)) * ray


def test_wheels_past_the_end_do_not_carry_it() -> None:
    rng = np.random.default_rng(11)
    # a panel 0..7.3 m on the line y = 0, its top at 2.5 m; a wheel 7.1..7.45 m just inside
    # the panel's outer face, 0.3..1.0 m high
    x = rng.uniform(0, 7.3, 20000)
    panel = np.column_stack([x, rng.normal(0, 0.005, x.size), rng.uniform(1.2, 2.5, x.size)])
    wx = rng.uniform(7.1, 7.45, 3000)
    wheel = np.column_stack([wx, rng.normal(-0.02, 0.005, wx.size), rng.uniform(0.3, 1.0, wx.size)])
    pts = np.vstack([panel, wheel])
    scanner = np.array([-3.0, 3.0, 5.0])
    ended = _walk(pts[:, :2], pts[:, 2], scanner, MethodConfig())
    assert ended.end == pytest.approx(7.3, abs=0.02)
    # read over the whole height, the wheel carries the end past 7.3 m: the test has teeth
    whole = _walk(pts[:, :2], pts[:, 2], scanner, MethodConfig(end_fraction=-1.0))
    assert whole.end > 7.33


def test_an_end_facing_the_scanner_is_placed_from_its_end_face() -> None:
    rng = np.random.default_rng(12)
    # a 5 m panel 5 cm thick (outer face y = 0, inner y = -0.05), the front panel across the
    # truck at its end, and a cab 0.5 m beyond; the scanner stands beyond the end, outside
    n = 30000
    x = rng.uniform(0, 5.0, n)
    outer = np.column_stack([x, np.zeros(n), rng.uniform(1.2, 2.5, n)])
    face_n = 4000
    face = np.column_stack(
        [np.full(face_n, 5.0), rng.uniform(-0.25, 0.0, face_n), rng.uniform(1.2, 2.5, face_n)]
    )
    cx = rng.uniform(5.5, 7.0, 8000)
    cab = np.column_stack([cx, np.full(cx.size, -0.03), rng.uniform(1.0, 2.8, cx.size)])
    scanner = np.array([9.0, 3.0, 5.0])
    pts = _ray_noise(np.vstack([outer, face, cab]), scanner, 0.025, 13)
    m = MethodConfig()
    ended = _walk(pts[:, :2], pts[:, 2], scanner, m)
    assert ended.info["facing"]
    assert ended.end == pytest.approx(5.0, abs=0.015)


def test_rear_far_thickness_refused_when_its_estimates_disagree_or_are_not_a_panels() -> None:
    from core.checks import thickness_reason

    m = MethodConfig()
    agree = {"thickness": 0.05, "thickness_rough": 0.045, "thickness_edge": 0.055}
    assert thickness_reason(agree, m) is None
    apart = {"thickness": 0.06, "thickness_rough": 0.03, "thickness_edge": 0.09}
    assert "consistently" in str(thickness_reason(apart, m))
    thin = {"thickness": 0.005, "thickness_rough": 0.0, "thickness_edge": 0.01}
    assert "outside" in str(thickness_reason(thin, m))


def _upper_panel(rng: np.random.Generator, x0: float, x1: float, n: int) -> np.ndarray:
    x = rng.uniform(x0, x1, n)
    return np.column_stack([x, rng.normal(0, 0.01, n), rng.uniform(1.2, 2.5, n)])


def test_an_end_the_panel_runs_on_past_is_measured_as_continuing() -> None:
    from core.corners import continuation_past_end

    rng = np.random.default_rng(5)
    m = MethodConfig()
    line = LineModel(np.array([0.0, 0.0]), np.array([1.0, 0.0]))
    fit = LineFit(model=line, inliers=np.ones(1, bool), n_inliers=1, rms=0.005)
    # a panel 0..9 m; the end placed at 6 m (too early, as on a bulge) and at 9 m (right)
    pts = _upper_panel(rng, 0.0, 9.0, 30000)
    for end, expect_high in ((6.0, True), (9.0, False)):
        panel = PanelFit(line=line, fit=fit, n_band=1, band_ab=pts[:, :2], band_z=pts[:, 2])
        panel.end, panel.height = end, 2.5
        ratio, past = continuation_past_end(panel, np.zeros(2), pts[:, :2], pts[:, 2], m)
        if expect_high:
            assert ratio > 0.8 and past > m.continuation_min_points
        else:
            assert ratio == 0.0 and past == 0
    # a cab 0.4 m past the right end (a normal gap) does not count as the panel going on
    cab = _upper_panel(rng, 9.4, 11.0, 5000)
    both = np.vstack([pts, cab])
    panel.end = 9.0
    ratio, _ = continuation_past_end(panel, np.zeros(2), both[:, :2], both[:, 2], m)
    assert ratio < m.max_continuation


def test_a_front_wall_well_inside_the_outline_is_found_and_a_grain_plateau_is_not() -> None:
    from core.inside import cross_wall_before_end

    rng = np.random.default_rng(8)
    m = MethodConfig()
    top, width = 2.5, 2.5
    # grain 0.3 m below the panel top over a 10 m compartment; then a cab roof level with it
    n = 60000
    grain = np.column_stack(
        [rng.uniform(0, 8.0, n), rng.uniform(0, width, n), rng.normal(top - 0.3, 0.01, n)]
    )
    roof = np.column_stack(
        [rng.uniform(8.1, 10.0, 20000), rng.uniform(0, width, 20000), rng.normal(top, 0.01, 20000)]
    )
    front = np.column_stack(
        [rng.uniform(7.96, 8.0, 3000), rng.uniform(0, width, 3000), rng.normal(top, 0.01, 3000)]
    )
    c1, c2, c3 = np.zeros(2), np.array([0.0, width]), np.array([10.0, 0.0])
    pts = np.vstack([grain, front, roof])
    wall = cross_wall_before_end(pts[:, :2], pts[:, 2], c1, c2, c3, top, m)
    assert wall == pytest.approx(8.0, abs=0.1)
    thick = replace(m, max_thickness=0.2)  # a site's thick panels: a strip past them remains
    assert cross_wall_before_end(pts[:, :2], pts[:, 2], c1, c2, c3, top, thick) == wall
    # without the front panel the roof is a plateau, not a wall: nothing to report
    pts = np.vstack([grain, roof])
    assert cross_wall_before_end(pts[:, :2], pts[:, 2], c1, c2, c3, top, m) is None


def test_a_heaps_crest_at_the_panel_top_is_no_cross_wall() -> None:
    from core.inside import cross_wall_before_end

    # above-rim, the bench's random seed 7133 at 30 %: a cone heaped 0.25 m over the panel top
    # crosses the top's height in a ring 1.2 m across the middle of a 2.16 m compartment, and
    # was refused as "a wall at panel height crosses the compartment 2.55 m from the rear"
    rng = np.random.default_rng(9)
    m = MethodConfig()
    top, width, length = 2.0, 2.16, 5.5
    n = 40000
    a, b = rng.uniform(0, length, n), rng.uniform(0.07, width - 0.07, n)
    cone = top + 0.25 - 0.41 * np.hypot(a - 3.0, b - 0.9)
    grain = np.column_stack([a, b, np.maximum(cone, top - 0.3) + rng.normal(0, 0.01, n)])
    k = 6000  # the side panels' top rims, 6 cm thick, at the top's height all along
    rims = np.column_stack(
        [
            rng.uniform(0, length, k),
            np.where(
                rng.uniform(size=k) < 0.5,
                rng.uniform(0, 0.06, k),
                width - 0.06 * rng.uniform(size=k),
            ),
            rng.normal(top, 0.01, k),
        ]
    )
    c1, c2, c3 = np.zeros(2), np.array([0.0, width]), np.array([length, 0.0])
    pts = np.vstack([grain, rims])
    assert cross_wall_before_end(pts[:, :2], pts[:, 2], c1, c2, c3, top, m) is None
    # a front panel's top edge across at 4.5 m, side to side, is a wall
    front = np.column_stack(
        [rng.uniform(4.46, 4.5, 1500), rng.uniform(0, width, 1500), rng.normal(top, 0.01, 1500)]
    )
    pts = np.vstack([pts, front])
    wall = cross_wall_before_end(pts[:, :2], pts[:, 2], c1, c2, c3, top, m)
    assert wall == pytest.approx(4.5, abs=0.1)
    # a tarp roll lying across at 2.0 m, its top at the panel's, stopping 0.2 m short of the
    # side panels' inner faces (0.26 m from their outer faces): no wall
    roll = np.column_stack(
        [rng.uniform(1.85, 2.15, 3000), rng.uniform(0.26, width - 0.26, 3000),
         rng.normal(top, 0.01, 3000)]
    )  # fmt: skip
    pts = np.vstack([grain, rims, roll])
    assert cross_wall_before_end(pts[:, :2], pts[:, 2], c1, c2, c3, top, m) is None


def _dark_span_scene(through: bool) -> tuple[np.ndarray, np.ndarray]:
    """A 10 m panel on y = 0 (its top at 2.5 m) whose stretch 3.0..4.2 m returns a tenth of its
    points; with ``through``, that stretch is open and the rays go on to what lies behind it."""
    rng = np.random.default_rng(21)
    scanner = np.array([5.0, 3.0, 5.0])
    x = rng.uniform(0, 10.0, 60000)
    span = (x > 3.0) & (x < 4.2)
    keep = ~span | (rng.random(x.size) < 0.1)
    panel = np.column_stack([x, rng.normal(0, 0.004, x.size), rng.uniform(1.2, 2.5, x.size)])[keep]
    if not through:
        return panel, scanner
    # seen through the opening: the chassis and ground behind it, under the panel's top
    n = 200000
    behind = np.column_stack(
        [rng.uniform(1.0, 6.0, n), rng.uniform(-2.0, -0.3, n), rng.uniform(0.0, 1.0, n)]
    )
    lam = scanner[1] / (scanner[1] - behind[:, 1])  # where each ray crosses y = 0
    xc = scanner[0] + lam * (behind[:, 0] - scanner[0])
    zc = scanner[2] + lam * (behind[:, 2] - scanner[2])
    seen = (xc > 3.0) & (xc < 4.2) & (zc > 1.2) & (zc < 2.5)
    return np.vstack([panel, behind[seen]]), scanner


def test_a_dark_span_the_rays_did_not_pass_does_not_end_the_panel() -> None:
    pts, scanner = _dark_span_scene(through=False)
    ended = _walk(pts[:, :2], pts[:, 2], scanner, MethodConfig())
    assert ended.end == pytest.approx(10.0, abs=0.05)
    assert ended.info["dark_spans"], ended.info
    # the same stretch open, with rays through it to what stands behind: the panel ends there
    pts, scanner = _dark_span_scene(through=True)
    opened = _walk(pts[:, :2], pts[:, 2], scanner, MethodConfig())
    assert opened.end < 3.2 and not opened.info["dark_spans"]


def test_coverage_reads_a_sparse_rim_as_seen_and_a_hidden_stretch_as_hidden() -> None:
    from core.walk import coverage

    m = MethodConfig()
    rng = np.random.default_rng(5)
    # a rim seen edge-on at 30 % density: ~80 returns over 2.3 m, none hidden
    sparse = np.sort(rng.uniform(0.0, 2.3, 80))
    assert coverage(sparse, 2.3, m) >= 0.8
    # the same rim with 1.4 m of it hidden from the scanner: refused as before
    hidden = sparse[(sparse < 0.4) | (sparse > 1.8)]
    assert coverage(hidden, 2.3, m) < m.min_coverage
    assert coverage(hidden, 2.3, m) < coverage(sparse, 2.3, m) - 0.3
    # a dense panel with a 1.5 m stretch hidden behind a person: 2 cm bins, read as hidden
    dense = rng.uniform(0.0, 2.3, 5000)
    dense = dense[(dense < 0.4) | (dense > 1.9)]
    assert coverage(dense, 2.3, m) < m.min_coverage


def _seen_through(
    rng: np.random.Generator, scanner: np.ndarray, x0: float, x1: float, z0: float, z1: float
) -> np.ndarray:
    """Returns behind the panel (inside the compartment) whose rays crossed its plane y = 0
    between x0 and x1 and between heights z0 and z1."""
    n = 400000
    behind = np.column_stack(
        [rng.uniform(x0 - 3.0, x1 + 3.0, n), rng.uniform(-2.0, -0.3, n), rng.uniform(0.3, 2.2, n)]
    )
    lam = scanner[1] / (scanner[1] - behind[:, 1])
    xc = scanner[0] + lam * (behind[:, 0] - scanner[0])
    zc = scanner[2] + lam * (behind[:, 2] - scanner[2])
    return behind[(xc > x0) & (xc < x1) & (zc > z0) & (zc < z1)]


def _low_parts(rng: np.random.Generator, x0: float, x1: float, n: int) -> np.ndarray:
    """Wheels and chassis under the panel, a few centimetres behind its outer face."""
    x = rng.uniform(x0, x1, n)
    return np.column_stack([x, rng.normal(-0.02, 0.005, n), rng.uniform(0.3, 0.95, n)])


def _dark_top_scene(upper: str) -> tuple[np.ndarray, np.ndarray]:
    """A 10 m panel on y = 0 (1.0..2.4 m high) with wheels and chassis under it all along; its
    stretch 1.0..3.4 m returns 3 % of its points (``upper`` = "dark"), or is open above the
    wheels with nothing behind it to return ("open"), or open with the rays going on to the
    inside of the compartment ("through")."""
    rng = np.random.default_rng(31)
    scanner = np.array([-2.0, 3.5, 5.5])
    x = rng.uniform(0, 10.0, 60000)
    span = (x > 1.0) & (x < 3.4)
    share = 0.03 if upper == "dark" else 0.0
    keep = ~span | (rng.random(x.size) < share)
    panel = np.column_stack([x, rng.normal(0, 0.004, x.size), rng.uniform(1.0, 2.4, x.size)])
    parts = [panel[keep], _low_parts(rng, 0.0, 10.0, 40000)]
    if upper == "through":
        parts.append(_seen_through(rng, scanner, 1.0, 3.4, 1.0, 2.4))
    return np.vstack(parts), scanner


def test_a_top_that_drops_over_a_dark_span_does_not_end_the_panel() -> None:
    # the top quantile over the dark stretch is the wheels' (0.9 m): read as the top height
    # dropping, it ended the panel 1 m from the rear
    pts, scanner = _dark_top_scene("dark")
    ended = _walk(pts[:, :2], pts[:, 2], scanner, MethodConfig())
    assert ended.end == pytest.approx(10.0, abs=0.05), ended.stop
    assert ended.info["dark_spans"]
    # the same stretch open above the wheels, nothing on the panel's plane: the panel ends
    opened = _walk(*_split(_dark_top_scene("open")), MethodConfig())
    assert opened.end < 1.2
    # open, with rays through it to the inside: it ends there too
    through = _walk(*_split(_dark_top_scene("through")), MethodConfig())
    assert through.end < 1.2


def _split(scene: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    pts, scanner = scene
    return pts[:, :2], pts[:, 2], scanner


def _over_rim_scene(through: bool) -> tuple[np.ndarray, np.ndarray]:
    """A 9 m panel on y = 0 (1.0..2.0 m high) whose stretch 3.0..4.6 m returns 10 % of its
    points, a taller cab in line past it (9.3..13 m, up to 2.9 m), and the inside seen over the
    rim: rays that cross the panel's plane above its top over the dark stretch; with
    ``through``, the stretch is open and rays also pass under the rim."""
    rng = np.random.default_rng(32)
    scanner = np.array([4.0, 4.0, 5.5])
    x = rng.uniform(0, 9.0, 50000)
    span = (x > 3.0) & (x < 4.6)
    keep = ~span | (rng.random(x.size) < (0.0 if through else 0.1))
    panel = np.column_stack([x, rng.normal(0, 0.004, x.size), rng.uniform(1.0, 2.0, x.size)])
    cx = rng.uniform(9.3, 13.0, 60000)
    cab = np.column_stack([cx, rng.normal(0, 0.004, cx.size), rng.uniform(1.0, 2.9, cx.size)])
    parts = [panel[keep], cab, _seen_through(rng, scanner, 3.0, 4.6, 2.0, 2.8)]
    if through:
        parts.append(_seen_through(rng, scanner, 3.0, 4.6, 1.0, 2.0))
    return np.vstack(parts), scanner


def test_rays_over_the_rim_do_not_open_a_dark_span() -> None:
    # a cab taller than the panel in line with it raised the band the rays through were counted
    # in above the panel's top: the inside seen over the rim read as rays through the panel
    ended = _walk(*_split(_over_rim_scene(through=False)), MethodConfig())
    assert ended.end == pytest.approx(9.0, abs=0.05), (ended.stop, ended.info["holes"])
    opened = _walk(*_split(_over_rim_scene(through=True)), MethodConfig())
    assert opened.end < 3.1


def _fading_scene(through: bool) -> tuple[np.ndarray, np.ndarray]:
    """A 12 m panel seen from near its rear end, so its returns per metre fall from 60 000 to
    1 200 along it; its stretch 4.0..7.6 m returns 2 % of them (dark), or is open with rays
    through to the inside (``through``)."""
    rng = np.random.default_rng(33)
    scanner = np.array([-1.0, 3.0, 5.5])
    x = rng.exponential(3.0, 200000)  # most points near the scanner's end
    x = x[x < 12.0]
    span = (x > 4.0) & (x < 7.6)
    keep = ~span | (rng.random(x.size) < (0.0 if through else 0.02))
    panel = np.column_stack([x, rng.normal(0, 0.004, x.size), rng.uniform(1.0, 2.5, x.size)])
    parts = [panel[keep]]
    if through:
        parts.append(_seen_through(rng, scanner, 4.0, 7.6, 1.0, 2.5))
    return np.vstack(parts), scanner


def test_a_dark_span_the_panel_comes_back_from_at_a_lower_density_is_bridged() -> None:
    pts, scanner = _fading_scene(through=False)
    density = np.histogram(pts[:, 0], bins=[3.4, 4.0, 7.6, 8.2])[0]
    assert density[2] < 0.4 * density[0]  # past the dark span, under the density drop
    ended = _walk(pts[:, :2], pts[:, 2], scanner, MethodConfig())
    assert ended.end == pytest.approx(12.0, abs=0.05), ended.stop
    opened = _walk(*_split(_fading_scene(through=True)), MethodConfig())
    assert opened.end < 4.1


def test_empty_cells_of_a_sparse_dark_start_are_no_change_of_the_top_height() -> None:
    # the panel's first 3 m dark, seen from afar at 30 % density: cells of a handful of points,
    # some empty; an empty cell read as a top height of nothing made, with one cell's two low
    # points beside it, a "sustained" change of the top height: the panel ended 0.3 m from the
    # rear (random 7123 at 30 %: refused as 1.20 m long)
    rng = np.random.default_rng(34)
    x = rng.uniform(3.0, 10.0, 20000)
    dense = np.column_stack([x, rng.normal(0, 0.004, x.size), rng.uniform(0.95, 2.45, x.size)])
    few = [
        [(0.40, 2.40), (0.45, 2.44), (0.50, 2.45)],  # cell 0.3-0.6; 0.6-0.9 empty
        [(1.00, 1.0), (1.10, 1.3)],  # cell 0.9-1.2: two low points
        [(1.25, 1.2), (1.3, 1.5), (1.35, 1.8), (1.4, 2.0), (1.45, 2.1)],
    ]
    for a in np.arange(1.5, 2.99, 0.3):
        few.append([(a + 0.05 * j, 0.95 + 0.3 * j) for j in range(1, 5)])
    sparse = np.array([(px, 0.0, pz) for cell in few for px, pz in cell])
    pts = np.vstack([sparse, dense])
    scanner = np.array([14.0, 4.0, 4.3])
    ended = _walk(pts[:, :2], pts[:, 2], scanner, MethodConfig())
    assert ended.end == pytest.approx(10.0, abs=0.05), ended.stop
