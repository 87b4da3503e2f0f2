"""A tarp roll lying on grain in a shadow (its own and the near panel's: no grain seen beside it,
nor past its ends): its top, the only surface seen there, is not taken for grain; points go
where the grain and its surroundings were seen, and a place with only the roll's strip seen is
refused."""

from __future__ import annotations

import numpy as np
import pytest
from sampling_clouds import C1, EDGE, FLOOR, Compartment

from core.reasons import Reason
from core.sampling_config import SamplingConfig
from core.sampling_plan import UNSEEN, SamplingPlan3D, plan_sampling
from core.sampling_surface import CompartmentFrame, inside_grid, seen_around

GRAIN = 2.2
ROLL_L = (1.5, 4.0)  # m from the rear
ROLL_W = (1.0, 1.35)  # m from the scanned side: its top seen as a 0.35 m strip
ROLL_TOP = GRAIN + 0.3
SHADOW = (ROLL_L[0] - 0.4, ROLL_L[1] + 0.4, 0.4, 2.2)  # l0, l1, w0, w1: no grain seen there


def _roll_in_shadow() -> Compartment:
    comp = Compartment(grain=GRAIN).add_grain(hole=SHADOW).add_side_face()
    lo = (ROLL_W[0], ROLL_L[0], ROLL_TOP - 0.03)
    return comp.add_box(lo, (ROLL_W[1], ROLL_L[1], ROLL_TOP), n=8000)


def _cfg(**kw) -> SamplingConfig:
    kw.setdefault("pattern", "stratified")
    kw.setdefault("seed", 4)
    kw.setdefault("floor_above_edge", FLOOR - EDGE)
    return SamplingConfig(**kw)


def _distance_to_roll(points: np.ndarray) -> np.ndarray:
    w, a = points[:, 0] - C1[0], points[:, 1] - C1[1]
    dw = np.maximum(np.maximum(ROLL_W[0] - w, w - ROLL_W[1]), 0.0)
    dl = np.maximum(np.maximum(ROLL_L[0] - a, a - ROLL_L[1]), 0.0)
    return np.hypot(dw, dl)


@pytest.mark.parametrize("seed", [1, 2, 3, 4, 5, 6])
@pytest.mark.parametrize("pattern", ["stratified", "random", "five-point"])
def test_no_point_goes_on_a_roll_whose_surroundings_were_not_seen(pattern: str, seed: int) -> None:
    comp = _roll_in_shadow()
    cfg = _cfg(pattern=pattern, seed=seed, count=8)
    plan = plan_sampling(comp.cloud(), comp.corners, cfg)
    assert isinstance(plan, SamplingPlan3D), str(plan)
    keep_out = cfg.probe_radius + cfg.obstacle_clearance
    assert (_distance_to_roll(plan.points) > keep_out).all()
    assert np.abs(plan.surface_z - GRAIN).max() < 0.03


def test_the_roll_strip_and_the_shadow_beside_it_have_no_room_the_open_grain_has() -> None:
    comp = _roll_in_shadow()
    cloud = comp.cloud()
    frame = CompartmentFrame.from_corners(*comp.corners[:3])
    grid = inside_grid(cloud, frame.to_lw(cloud[:, :2]), frame, z_min=EDGE + 0.05)
    assert grid is not None
    room = seen_around(grid, 0.15)
    centres = grid.centres()
    on_roll = (
        (centres[..., 0] > ROLL_L[0]) & (centres[..., 0] < ROLL_L[1])
        & (centres[..., 1] > ROLL_W[0]) & (centres[..., 1] < ROLL_W[1])
    )  # fmt: skip
    assert not room[on_roll].any()
    assert room[centres[..., 0] > SHADOW[1] + 0.4].all()  # open grain past the shadow


def test_a_custom_point_on_the_roll_is_refused_as_unseen_around() -> None:
    comp = _roll_in_shadow()
    at = ((2.75 - 0.2) / 5.6, (1.17 - 0.2) / 2.0)  # the roll's middle, zone fractions
    cfg = _cfg(pattern="custom", positions=[at], max_move=0.2)
    plan = plan_sampling(comp.cloud(), comp.corners, cfg)
    assert isinstance(plan, Reason) and plan.id == UNSEEN, plan
    assert "was not seen" in str(plan)


def test_speckled_grain_from_a_sparse_scan_is_not_a_shadow() -> None:
    comp = Compartment(grain=GRAIN, rng=np.random.default_rng(3))
    comp.add_grain().add_side_face()
    cloud = comp.cloud()
    sparse = cloud[np.random.default_rng(0).random(len(cloud)) < 0.02]  # ~400 returns/m^2
    frame = CompartmentFrame.from_corners(*comp.corners[:3])
    grid = inside_grid(sparse, frame.to_lw(sparse[:, :2]), frame, z_min=EDGE + 0.05)
    assert grid is not None
    assert seen_around(grid, 0.15).mean() > 0.95


def test_grain_seen_as_a_strip_wider_than_the_keep_out_still_takes_points() -> None:
    """A below-rim load seen only along its middle (the near panel's shadow on one side, the
    far panel's on the other): the seen grain, 0.8 m across, has room all round for a probe."""
    comp = Compartment(grain=GRAIN).add_grain(hole=(0.0, 6.0, 0.0, 0.8)).add_side_face()
    grain = comp.parts[0]
    comp.parts[0] = grain[grain[:, 0] - C1[0] < 1.6]
    plan = plan_sampling(comp.cloud(), comp.corners, _cfg(count=5))
    assert isinstance(plan, SamplingPlan3D), str(plan)
    w = plan.points[:, 0] - C1[0]
    assert ((w > 0.8 + 0.15) & (w < 1.6 - 0.15)).all()
    assert np.abs(plan.surface_z - GRAIN).max() < 0.03
