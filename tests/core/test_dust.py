"""Airborne dust in front of the panels: its returns, scattered through the free space the rays
cross, are left out of the panel fits; a panel's returns, dark spans' few ones too, are kept.

On the bench (full density) two of the dust group's trucks were refused because a line was
fitted on the dust: table1-1 seed 7540 (the rear line 0.6 m behind the rear, length 1.20 m) and
table1-8 seed 7541 (the side line 0.65 m in front of the side, width 3.81 m)."""

from __future__ import annotations

import numpy as np
import pytest

from core.dust import _window_sum, solid_returns
from core.locate import locate
from core.method_config import MethodConfig

SCANNER = np.array([0.0, 0.0, 4.0])
PANEL_Y = 3.0  # the panel's face, across the lane from the scanner


def _rays(rho: float) -> np.ndarray:
    """Unit rays on an azimuth/elevation grid of ``rho`` rays per square degree, toward the
    panel (x 1..12 m, z 0.4..2.6 m on y = PANEL_Y)."""
    step = 1.0 / np.sqrt(rho)
    az = np.radians(np.arange(5.0, 72.0, step))
    el = np.radians(np.arange(-55.0, -5.0, step))
    a, e = np.meshgrid(az, el, indexing="ij")
    d = np.stack([np.cos(e) * np.sin(a), np.cos(e) * np.cos(a), np.sin(e)], axis=-1)
    return d.reshape(-1, 3)


def _scan(rho: float, extinction: float, dark: float, seed: int = 3):
    """Returns of a scanner facing a panel through dust: the panel's (one return per ray hitting
    it, ``dark`` of them over x 4..8 m), and the dust's (a ray returns from the dust with chance
    1 - exp(-extinction * metres), at a uniform point of its way); 2 cm range noise."""
    rng = np.random.default_rng(seed)
    d = _rays(rho)
    t = (PANEL_Y - SCANNER[1]) / d[:, 1]
    hit = SCANNER + t[:, None] * d
    on = (hit[:, 0] >= 1.0) & (hit[:, 0] <= 12.0) & (hit[:, 2] >= 0.4) & (hit[:, 2] <= 2.6)
    d, t, hit = d[on], t[on], hit[on]
    is_dark = (hit[:, 0] >= 4.0) & (hit[:, 0] <= 8.0)
    kept = np.where(is_dark, rng.uniform(size=len(t)) < dark, True)
    dusty = rng.uniform(size=len(t)) < -np.expm1(-extinction * t)
    t_ret = np.where(dusty, t * rng.uniform(size=len(t)), t)
    keep = dusty | kept
    t_ret = t_ret[keep] + rng.normal(0.0, 0.02, np.count_nonzero(keep))
    xyz = SCANNER + t_ret[:, None] * d[keep]
    above = xyz[:, 2] >= 0.3  # the ROI's min_height
    dust = dusty[keep][above]
    dark_panel = (~dusty[keep] & is_dark[keep])[above]
    return xyz[above], dust, dark_panel


@pytest.mark.parametrize("rho", [200.0, 60.0])  # full density, and the 30 % scans
@pytest.mark.parametrize("dark", [0.02, 0.05, 1.0])  # a span's share of returns (1: not dark)
def test_dust_in_front_of_a_panel_is_left_out_and_a_dark_span_is_kept(
    rho: float, dark: float
) -> None:
    xyz, dust, dark_panel = _scan(rho, extinction=0.008, dark=dark)
    sol = solid_returns(xyz[:, :2], xyz[:, 2], SCANNER, rho, MethodConfig()).solid
    panel = ~dust
    assert np.mean(~sol[panel]) <= 0.001, np.count_nonzero(~sol[panel])
    # a dark span seen at up to 70 deg off its normal: a hundredth of a facing surface's returns
    assert dark_panel.sum() > 50 and np.mean(~sol[dark_panel]) <= 0.01
    free = dust & (xyz[:, 1] < PANEL_Y - 0.3)  # the dust away from the panel's face
    assert free.sum() > 100
    assert np.mean(~sol[free]) > 0.9, np.mean(~sol[free])


def test_the_share_does_not_depend_on_the_scan_density() -> None:
    # the same scene at a third of the rays: a ratio of counts at each return's own range
    full = _scan(200.0, 0.008, 0.1)
    sparse = _scan(200.0 / 3, 0.008, 0.1)
    out = []
    for (xyz, dust, _), rho in ((full, 200.0), (sparse, 200.0 / 3)):
        sol = solid_returns(xyz[:, :2], xyz[:, 2], SCANNER, rho, MethodConfig()).solid
        out.append(np.mean(~sol[dust & (xyz[:, 1] < PANEL_Y - 0.3)]))
    assert min(out) > 0.9 and abs(out[0] - out[1]) < 0.1, out


def test_a_zero_share_keeps_every_return() -> None:
    xyz, _, _ = _scan(60.0, 0.008, 0.1)
    m = MethodConfig(dust_share=0.0)
    result = solid_returns(xyz[:, :2], xyz[:, 2], SCANNER, 60.0, m)
    assert result.solid.all() and result.removed == 0


sim = pytest.importorskip("hardware.sim")


@pytest.mark.parametrize(
    ("truck", "seed", "side", "load"),
    [
        ("table1-1", 7540, "left", "heaps"),  # the bench's: the rear line on the dust behind it
        ("table1-8", 7541, "right", "empty"),  # the bench's: the side line on the dust before it
    ],
)
def test_a_panel_line_is_not_fitted_on_the_dust_in_front_of_it(
    truck: str, seed: int, side: str, load: str
) -> None:
    scene = sim.make_scene(truck, seed, side=side, rear="near", hard=("dust",), load=load)
    scan = sim.simulate_scan(scene, density=1.0, seed=seed)
    scan.site.method.dust_share = 0.0  # every return taken: a line on the dust, refused
    assert not locate(scan.cloud, scan.site).ok
    scan.site.method.dust_share = MethodConfig().dust_share
    result = locate(scan.cloud, scan.site)
    assert result.quality["dust"]["removed"] > 1000
    truth = result.levelling.to_site(scan.truth.corners)[:, :2]
    if load == "empty":  # right: found, and nothing to sample
        assert result.error_id == "sampling.empty", result.error
        corners = np.asarray(result.overlay["corners"])[:, :2]
    else:
        assert result.ok, result.error
        corners = result.corners_site
    assert np.linalg.norm(corners - truth, axis=1).max() < 0.05


def test_the_window_sums_are_the_sums_over_each_cells_window() -> None:
    rng = np.random.default_rng(0)
    counts = rng.integers(0, 5, (9, 4, 6)).astype(np.int32)
    for axis in range(3):
        for width in (1, 3, 7, 11):
            half = width // 2
            moved = np.moveaxis(counts, axis, 0)
            want = np.stack(
                [moved[max(0, i - half) : i + half + 1].sum(axis=0) for i in range(len(moved))]
            )
            got = np.moveaxis(_window_sum(counts, width, axis), axis, 0)
            assert (got == want).all(), (axis, width)
