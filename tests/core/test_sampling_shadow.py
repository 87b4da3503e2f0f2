"""A probe goes down only where the ground within its keep-out was seen: a gap in the returns
wider than the point spacing around it leaves by chance is a shadow (something may stand in it;
a lying roll's top is a strip seen between shadows), while a sparse scan's gaps between returns
are not, however sparse, as long as they are no wider than its spacing."""

from __future__ import annotations

import numpy as np
import pytest
from sampling_clouds import C1, LENGTH, WIDTH, Compartment, inside_of, plan_cfg

from core.reasons import Reason
from core.sampling_plan import UNSEEN, SamplingPlan3D, plan_sampling
from core.sampling_surface import (
    seen_around,
)

GRAIN = 2.2
ROLL_L = (1.5, 4.0)  # m from the rear
ROLL_W = (1.0, 1.3)  # m from the scanned side: its top seen as a 0.3 m strip (its diameter)
ROLL_TOP = GRAIN + 0.3
SHADOW = (ROLL_L[0] - 0.4, ROLL_L[1] + 0.4, 0.4, 2.2)  # l0, l1, w0, w1: no grain seen there


def _roll_in_shadow() -> Compartment:
    comp = Compartment(grain=GRAIN).add_grain(hole=SHADOW).add_side_face()
    lo = (ROLL_W[0], ROLL_L[0], ROLL_TOP - 0.03)
    return comp.add_box(lo, (ROLL_W[1], ROLL_L[1], ROLL_TOP), n=8000)


def _sparse_far_side(shadow_w: float = 0.7) -> Compartment:
    """A flat load scanned at 30 % from past the front (l = LENGTH): the returns thin out
    towards the rear to about 90 per m^2 (a quarter of a return per 5 cm cell), and the near
    panel hides the grain up to ``shadow_w`` from the scanned side."""
    comp = Compartment(grain=GRAIN, rng=np.random.default_rng(5))
    comp.add_grain(hole=(0.0, LENGTH, 0.0, shadow_w)).add_side_face()
    grain = comp.parts[0]
    a = grain[:, 1] - C1[1]
    keep = comp.rng.random(len(grain)) < 0.0045 + 0.02 * (a / LENGTH) ** 2
    comp.parts[0] = grain[keep]
    return comp


def _distance_to_roll(points: np.ndarray) -> np.ndarray:
    w, a = points[:, 0] - C1[0], points[:, 1] - C1[1]
    dw = np.maximum(np.maximum(ROLL_W[0] - w, w - ROLL_W[1]), 0.0)
    dl = np.maximum(np.maximum(ROLL_L[0] - a, a - ROLL_L[1]), 0.0)
    return np.hypot(dw, dl)


@pytest.mark.parametrize("seed", [1, 2, 3, 4, 5, 6])
@pytest.mark.parametrize("pattern", ["stratified", "random", "five-point"])
def test_no_point_goes_on_a_roll_whose_surroundings_were_not_seen(pattern: str, seed: int) -> None:
    comp = _roll_in_shadow()
    cfg = plan_cfg(pattern=pattern, seed=seed, count=8)
    plan = plan_sampling(comp.cloud(), comp.corners, cfg)
    assert isinstance(plan, SamplingPlan3D), str(plan)
    keep_out = cfg.probe_radius + cfg.obstacle_clearance
    assert (_distance_to_roll(plan.points) > keep_out).all()
    assert np.abs(plan.surface_z - GRAIN).max() < 0.03


def test_the_roll_strip_has_no_room_the_open_grain_has() -> None:
    comp = _roll_in_shadow()
    grid = inside_of(comp.cloud(), comp.corners)
    room = seen_around(grid, 0.15)
    centres = grid.centres()
    on_roll = (
        (centres[..., 0] > ROLL_L[0]) & (centres[..., 0] < ROLL_L[1])
        & (centres[..., 1] > ROLL_W[0]) & (centres[..., 1] < ROLL_W[1])
    )  # fmt: skip
    assert not room[on_roll].any()
    open_grain = (centres[..., 0] > SHADOW[1] + 0.5) & (centres[..., 1] < WIDTH - 0.4)
    assert room[open_grain].all()


def test_a_custom_point_on_the_roll_is_refused_naming_the_point() -> None:
    comp = _roll_in_shadow()
    at = ((2.75 - 0.2) / (LENGTH - 0.4), (1.17 - 0.2) / (WIDTH - 0.4))  # the roll's middle
    cfg = plan_cfg(pattern="custom", positions=[(0.9, 0.5), at], max_move=0.2)
    plan = plan_sampling(comp.cloud(), comp.corners, cfg)
    assert isinstance(plan, Reason) and plan.id == UNSEEN, plan
    assert "sampling point 2 (custom)" in str(plan)


def test_a_sparse_scans_gaps_are_not_shadows_but_the_panels_shadow_is() -> None:
    comp = _sparse_far_side()
    grid = inside_of(comp.cloud(), comp.corners)
    room = seen_around(grid, 0.15)
    a, w = grid.centres()[..., 0], grid.centres()[..., 1]
    assert room[w > 1.2].mean() > 0.97  # the seen grain, down to a quarter return per cell
    zone = (a > 0.2) & (a < LENGTH - 0.2) & (w > 0.2)  # where the margin lets points go
    assert not room[zone & (w < 0.6)].any()  # the panel's shadow, a cell in from its edge


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_sparse_flat_loads_far_side_points_still_plan(seed: int) -> None:
    comp = _sparse_far_side()
    far = [(0.05, 0.8), (0.15, 0.7), (0.3, 0.85)]  # the rear, furthest from the scanner
    cfg = plan_cfg(pattern="custom", positions=far, seed=seed)
    plan = plan_sampling(comp.cloud(), comp.corners, cfg)
    assert isinstance(plan, SamplingPlan3D), str(plan)
    assert np.abs(plan.surface_z - GRAIN).max() < 0.03
    stratified = plan_sampling(comp.cloud(), comp.corners, plan_cfg(count=6, seed=seed))
    assert isinstance(stratified, SamplingPlan3D), str(stratified)
    assert (stratified.points[:, 0] - C1[0] > 0.7 + 0.15).all()


def test_the_same_gap_is_a_shadow_in_a_dense_scan() -> None:
    """A 0.2 m patch with no return under the probe: chance at 90 returns per m^2 (the sparse
    rear), not at 20 000 (a near, full-density scan)."""
    hole = (2.9, 3.1, 1.3, 1.5)
    dense = Compartment(grain=GRAIN).add_grain(hole=hole).add_side_face()
    grid = inside_of(dense.cloud(), dense.corners)
    centre = grid.cell_of(np.array([[3.0, 1.4]]))
    assert not seen_around(grid, 0.15)[centre][0]
    sparse = Compartment(grain=GRAIN, rng=np.random.default_rng(2)).add_grain(hole=hole)
    g = sparse.parts[0]
    sparse.parts[0] = g[sparse.rng.random(len(g)) < 0.0045]
    sparse.add_side_face()
    grid = inside_of(sparse.cloud(), sparse.corners)
    assert seen_around(grid, 0.15)[grid.cell_of(np.array([[3.0, 1.4]]))][0]
