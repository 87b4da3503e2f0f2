"""Dark spans of a side panel on scenes cast ray by ray: a dark stretch stops the rays and
returns few of them, an open one lets them on to what stands behind. The walk must end the
panel where the rays pass, not where returns are merely few, and not walk on over a few stray
returns past an end."""

from __future__ import annotations

import numpy as np
import pytest

from core.corners import PanelFit, walk_panel
from core.lines import LineFit, LineModel
from core.panel_rays import FINE, SQ_DEG_PER_SR, rays_sent
from core.site import MethodConfig

INSIDE = 2.2  # m, the compartment's width behind the panel's plane y = 0


def _cast(
    scanner: np.ndarray,
    length: float,
    dark: list[tuple[float, float, float]],
    gap: tuple[float, float] | None,
    grain: float,
    wheel: tuple[float, float] | None = None,
    step_deg: float = 0.12,
    seed: int = 0,
) -> np.ndarray:
    """Returns of a scanner (y > 0) sweeping a regular grid of directions over a side panel on
    y = 0 (x 0..length, 1.2..2.4 m high), the compartment behind it (grain level at ``grain``,
    the far side at y = -INSIDE) and, past ``gap``, a cab: its back wall across x = gap[1] and
    its side on the panel's line (up to 2.9 m). Each (x0, x1, share) in ``dark`` is a stretch
    of the panel that returns only that share of the rays it stops; a wheel stands under it."""
    rng = np.random.default_rng(seed)
    az = np.radians(np.arange(-179.0, 0.0, step_deg))  # towards y < 0
    el = np.radians(np.arange(-60.0, 10.0, step_deg))
    a, e = np.meshgrid(az, el)
    a, e = a.ravel(), e.ravel()
    d = np.column_stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    lam = -scanner[1] / d[:, 1]
    hit = scanner + lam[:, None] * d  # on the panel's plane
    x, z = hit[:, 0], hit[:, 2]
    cab_x = gap[1] if gap else np.inf
    on_panel = (x >= 0) & (x <= length) & (z >= 1.2) & (z <= 2.4)
    on_wheel = np.zeros_like(on_panel)
    if wheel is not None:
        on_wheel = (x >= wheel[0]) & (x <= wheel[1]) & (z >= 0.3) & (z < 1.2)
    on_cab = (x >= cab_x) & (x <= cab_x + 2.5) & (z >= 0.5) & (z <= 2.9)
    stopped = on_panel | on_wheel | on_cab
    returned = stopped.copy()
    for x0, x1, share in dark:
        span = on_panel & (x >= x0) & (x < x1)
        returned &= ~span | (rng.random(x.size) < share)
    out = [hit[returned]]
    # past the plane: the first of the grain's level, the far side, the cab's back wall
    go = ~stopped & (d[:, 2] < 0) & (x > -1.0) & (x < cab_x + 2.5)
    s, dd = scanner, d[go]
    past = lam[go]
    t_grain = (grain - s[2]) / dd[:, 2]
    t_grain = np.where(s[0] + t_grain * dd[:, 0] <= length, t_grain, np.inf)  # no grain past it
    t_far = (-INSIDE - s[1]) / dd[:, 1]
    t_cab = np.where(dd[:, 0] > 0, (cab_x - s[0]) / np.where(dd[:, 0] > 0, dd[:, 0], 1.0), np.inf)
    t = np.full(past.size, np.inf)
    for cand in (t_grain, t_far, t_cab):
        t = np.minimum(t, np.where(cand > past, cand, np.inf))
    p = s + np.where(np.isfinite(t), t, 0.0)[:, None] * dd
    inside = np.isfinite(t) & (p[:, 1] >= -INSIDE - 1e-6) & (p[:, 0] > -0.5)
    inside &= p[:, 0] <= cab_x + 1e-6
    out.append(p[inside & (p[:, 2] > 0.3)])
    pts = np.vstack(out)
    ray = pts - scanner
    ray /= np.linalg.norm(ray, axis=1)[:, None]
    return pts + rng.normal(0, 0.01, (len(pts), 1)) * ray  # range noise along the rays


def _walk(pts: np.ndarray, scanner: np.ndarray) -> PanelFit:
    line = LineModel(np.array([0.0, 0.0]), np.array([1.0, 0.0]))
    band = np.abs(pts[:, 1]) <= 0.25
    ab, z = pts[band, :2], pts[band, 2]
    fit = LineFit(model=line, inliers=np.ones(len(ab), bool), n_inliers=len(ab), rms=0.005)
    panel = PanelFit(line=line, fit=fit, n_band=len(ab), band_ab=ab, band_z=z)
    walk_panel(panel, np.zeros(2), pts[:, :2], pts[:, 2], scanner, 12.0, MethodConfig())
    return panel


def test_the_rays_sent_across_a_panel_are_its_solid_angle_times_the_sampling() -> None:
    # directions drawn evenly over the sphere: those crossing each bin of the panel's band
    rng = np.random.default_rng(3)
    n = 4_000_000
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    scanner = np.array([-1.0, 4.0, 5.0])
    d = d[d[:, 1] < 0]
    lam = -scanner[1] / d[:, 1]
    hit = scanner + lam[:, None] * d
    band = (1.5, 2.4)
    nf = round(10.0 / FINE)
    sel = (hit[:, 2] >= band[0]) & (hit[:, 2] <= band[1]) & (hit[:, 0] >= 0) & (hit[:, 0] < 10)
    counted = np.bincount((hit[sel, 0] / FINE).astype(int), minlength=nf)[:nf]
    line = LineModel(np.array([0.0, 0.0]), np.array([1.0, 0.0]))
    per_deg2 = n / (4 * np.pi * SQ_DEG_PER_SR)
    sent = rays_sent(line, np.zeros(2), band, scanner, nf) * per_deg2 * SQ_DEG_PER_SR
    # per 0.5 m, near the scanner and 10 m down the panel alike
    agg = counted.reshape(-1, 25).sum(axis=1)
    expect = sent.reshape(-1, 25).sum(axis=1)
    assert np.allclose(agg, expect, rtol=0.06), (agg, expect.round())


# (dark stretches, wheel) on an 8 m panel whose cab gap opens at 8.0 m
LAYOUTS = {
    "dark to the gap": ([(5.0, 8.0, 0.05)], None),
    "dark at both ends, a wheel under": ([(0.9, 3.6, 0.03), (5.0, 8.0, 0.08)], (1.8, 2.7)),
    "dark from near the rear": ([(0.6, 8.0, 0.1)], (1.8, 2.7)),
}


@pytest.mark.parametrize("grain", [1.0, 2.3], ids=["low load", "heaped to the rim"])
@pytest.mark.parametrize("layout", list(LAYOUTS))
def test_a_dark_panel_ends_where_the_rays_pass(layout: str, grain: float) -> None:
    dark, wheel = LAYOUTS[layout]
    scanner = np.array([-0.3, 5.2, 4.3])
    pts = _cast(scanner, 8.0, dark, (8.0, 8.5), grain, wheel)
    ended = _walk(pts, scanner)
    # the walk ended at a wheel under a dark stretch (the rays through weighed against that
    # stretch's few returns), or at the drop into a dark stretch the cab gap ends
    assert ended.end == pytest.approx(8.0, abs=0.05), (ended.stop, ended.info["dark_spans"])


def test_an_open_stretch_still_ends_the_panel() -> None:
    # the same panel with its stretch 3.0..3.6 m open (a gap to a cab flush behind it): the
    # rays pass there and the panel ends at it, dark or not before it
    scanner = np.array([-0.3, 5.2, 4.3])
    for dark in ([], [(1.0, 3.0, 0.05)]):
        pts = _cast(scanner, 3.0, dark, (3.0, 3.6), 1.0)
        ended = _walk(pts, scanner)
        assert ended.end == pytest.approx(3.0, abs=0.05), (dark, ended.stop)


def test_a_few_returns_past_an_end_are_no_panel_coming_back() -> None:
    # a panel 0..2.2 m seen nearly edge-on (the scanner 0.3 m off its line), and beyond its end
    # a few dust returns every other cell on its line at its top: the walk rose over the empty
    # cells before them and ran on past the end
    rng = np.random.default_rng(8)
    scanner = np.array([-5.0, 0.3, 4.3])
    x = rng.uniform(0.0, 2.2, 700)
    panel = np.column_stack([x, rng.normal(0, 0.006, x.size), rng.uniform(2.35, 2.52, x.size)])
    dx = np.concatenate([rng.uniform(a, a + 0.3, 3) for a in (2.7, 3.3, 3.9)])
    dust = np.column_stack([dx, rng.normal(0, 0.01, dx.size), rng.uniform(2.38, 2.5, dx.size)])
    pts = np.vstack([panel, dust])
    ended = _walk(pts, scanner)
    assert ended.end == pytest.approx(2.2, abs=0.05), (ended.stop, ended.info["dark_spans"])


def test_the_crossing_panels_returns_in_the_corner_cell_do_not_end_the_walk() -> None:
    # a near rear seen at a grazing angle: its returns thin out steadily along it, and the
    # corner cell also holds the side panel's end (its face lies across the walk's band)
    scanner = np.array([-1.2, 0.8, 4.3])
    pts = _cast(scanner, 2.3, [], None, 1.0)
    rng = np.random.default_rng(4)
    first = int(np.count_nonzero((pts[:, 0] >= 0) & (pts[:, 0] < 0.3) & (np.abs(pts[:, 1]) < 0.1)))
    n = 3 * first
    crossing = np.column_stack(
        [rng.uniform(0.0, 0.05, n), rng.uniform(-0.1, 0.0, n), rng.uniform(1.2, 2.4, n)]
    )
    ended = _walk(np.vstack([pts, crossing]), scanner)
    assert ended.end == pytest.approx(2.3, abs=0.05), (ended.stop, ended.info["rho"][:6])
