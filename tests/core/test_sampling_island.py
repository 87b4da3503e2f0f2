"""What the plan cannot tell from grain: a small patch of seen ground with unseen ground all round
it whose shadow ends on seen ground (the top of a rolled tarp lying on a heap, seen between its
own shadow and another's) takes no point, while a long ridge of grain seen between two shadows,
or a lit patch of a dark load (the rays past it come back from nothing), still does; and a thin
bar's few returns in a sparse scan are one obstacle along its length, not dust."""

from __future__ import annotations

import numpy as np
import pytest
from sampling_clouds import C1, LENGTH, WIDTH, Compartment, inside_of, plan_cfg

from core.reasons import Reason
from core.sampling_plan import ISLAND, SamplingPlan3D, plan_sampling
from core.sampling_surface import (
    ISLAND_AREA,
    CompartmentFrame,
    InsideGrid,
    on_island,
    seen_around,
)

GRAIN = 2.2
ROLL_L = (2.7, 3.3)  # m from the rear: a roll's top seen 0.6 m across (at grazing rays its near
ROLL_W = (0.6, 2.35)  # face shows too), from the far panel to 0.6 m off the scanned side
ROLL_TOP = GRAIN + 0.3
HIDDEN = (1.9, 4.1, 0.3, WIDTH)  # l0, l1, w0, w1: the grain round it, not seen
RIDGE_W = (1.0, 1.5)  # m from the scanned side: a ridge of grain seen along 5 m
BEHIND = np.array([C1[0] - 3.0, C1[1] - 2.0, 4.5])  # site frame: 2 m behind the rear, 3 m out
IN_FRONT = np.array([C1[0] - 4.7, C1[1] + 8.0, 4.1])  # 2 m past the front, 4.7 m out
LIT = (3.0, 4.3, 0.9, 1.5)  # l0, l1, w0, w1 of a dark load: the only grain seen


def _roll_on_hidden_grain() -> Compartment:
    comp = Compartment(grain=GRAIN).add_grain(hole=HIDDEN).add_side_face()
    lo = (ROLL_W[0], ROLL_L[0], ROLL_TOP - 0.03)
    return comp.add_box(lo, (ROLL_W[1], ROLL_L[1], ROLL_TOP), n=10_000)


def _ridge_between_shadows() -> Compartment:
    comp = Compartment(grain=GRAIN).add_grain().add_side_face()
    g = comp.parts[0]
    a, w = g[:, 1] - C1[1], g[:, 0] - C1[0]
    hidden = (a > 0.5) & (a < 5.5) & (w > 0.3) & ((w < RIDGE_W[0]) | (w > RIDGE_W[1]))
    comp.parts[0] = g[~hidden]
    return comp


def _lit_patch_of_a_dark_load() -> Compartment:
    comp = Compartment(grain=GRAIN).add_grain().add_side_face()
    g = comp.parts[0]
    a, w = g[:, 1] - C1[1], g[:, 0] - C1[0]
    comp.parts[0] = g[(a >= LIT[0]) & (a <= LIT[1]) & (w >= LIT[2]) & (w <= LIT[3])]
    return comp


def _in_frame(grid: InsideGrid, site: np.ndarray) -> np.ndarray:
    return np.append(grid.frame.to_lw(site[None, :2])[0], site[2])


def _on_roll(lw: np.ndarray) -> np.ndarray:
    return (
        (lw[..., 0] > ROLL_L[0]) & (lw[..., 0] < ROLL_L[1])
        & (lw[..., 1] > ROLL_W[0]) & (lw[..., 1] < ROLL_W[1])
    )  # fmt: skip


def test_the_rolls_top_is_a_small_ringed_patch_yet_wide_enough_for_the_keep_out() -> None:
    comp = _roll_on_hidden_grain()
    grid = inside_of(comp.cloud(), comp.corners)
    roll = _on_roll(grid.centres())
    middle = roll & (np.abs(grid.centres()[..., 0] - np.mean(ROLL_L)) < 0.06)
    assert seen_around(grid, 0.15)[middle].any()  # the keep-out's own test lets it be
    for scanner in (_in_frame(grid, BEHIND), None):
        assert on_island(grid, scanner)[roll].all()
        open_grain = grid.centres()[..., 0] > HIDDEN[1] + 0.3
        assert not on_island(grid, scanner)[open_grain].any()


@pytest.mark.parametrize("seed", [1, 2, 3, 4, 5])
@pytest.mark.parametrize("pattern", ["stratified", "random", "five-point"])
def test_no_point_goes_on_the_top_of_a_roll_lying_on_unseen_grain(pattern: str, seed: int) -> None:
    comp = _roll_on_hidden_grain()
    cfg = plan_cfg(pattern=pattern, seed=seed, count=8)
    plan = plan_sampling(comp.cloud(), comp.corners, cfg, scanner=BEHIND)
    assert isinstance(plan, SamplingPlan3D), str(plan)
    frame = CompartmentFrame.from_corners(*comp.corners[:3])
    lw = frame.to_lw(plan.points)
    keep_out = cfg.probe_radius + cfg.obstacle_clearance
    dl = np.maximum(np.maximum(ROLL_L[0] - lw[:, 0], lw[:, 0] - ROLL_L[1]), 0.0)
    dw = np.maximum(np.maximum(ROLL_W[0] - lw[:, 1], lw[:, 1] - ROLL_W[1]), 0.0)
    assert (np.hypot(dl, dw) > keep_out).all()
    assert np.abs(plan.surface_z - GRAIN).max() < 0.03


def test_a_custom_point_on_the_roll_is_refused_naming_the_point_and_the_patch() -> None:
    comp = _roll_on_hidden_grain()
    at = ((3.0 - 0.2) / (LENGTH - 0.4), (1.5 - 0.2) / (WIDTH - 0.4))  # the roll's middle
    cfg = plan_cfg(pattern="custom", positions=[(0.9, 0.5), at], max_move=0.2)
    plan = plan_sampling(comp.cloud(), comp.corners, cfg, scanner=BEHIND)
    assert isinstance(plan, Reason) and plan.id == ISLAND, plan
    assert "sampling point 2 (custom)" in str(plan)
    assert f"smaller than {ISLAND_AREA:.1f} square metres" in str(plan)


def test_a_long_ridge_of_grain_seen_between_two_shadows_is_sampled() -> None:
    comp = _ridge_between_shadows()
    grid = inside_of(comp.cloud(), comp.corners)
    c = grid.centres()
    ridge = (c[..., 0] > 1.0) & (c[..., 0] < 5.0) & (c[..., 1] > 1.1) & (c[..., 1] < 1.4)
    assert not on_island(grid, None)[ridge].any()
    at = [((a - 0.2) / (LENGTH - 0.4), (1.25 - 0.2) / (WIDTH - 0.4)) for a in (2.0, 3.0, 4.0)]
    plan = plan_sampling(comp.cloud(), comp.corners, plan_cfg(pattern="custom", positions=at))
    assert isinstance(plan, SamplingPlan3D), str(plan)
    assert plan.moved == [None, None, None]
    assert np.abs(plan.surface_z - GRAIN).max() < 0.03


def test_a_lit_patch_of_a_dark_load_is_grain_when_the_rays_past_it_come_back_from_nothing() -> None:
    comp = _lit_patch_of_a_dark_load()
    grid = inside_of(comp.cloud(), comp.corners)
    c = grid.centres()
    lit = (c[..., 0] > LIT[0] + 0.1) & (c[..., 0] < LIT[1] - 0.1) & (c[..., 1] > LIT[2] + 0.1)
    lit &= c[..., 1] < LIT[3] - 0.1
    assert on_island(grid, None)[lit].all()  # small and ringed: with no scanner, left alone
    assert not on_island(grid, _in_frame(grid, IN_FRONT))[lit].any()
    at = [((3.65 - 0.2) / (LENGTH - 0.4), (1.2 - 0.2) / (WIDTH - 0.4))]
    cfg = plan_cfg(pattern="custom", positions=at)
    plan = plan_sampling(comp.cloud(), comp.corners, cfg, scanner=IN_FRONT)
    assert isinstance(plan, SamplingPlan3D), str(plan)
    assert np.abs(plan.surface_z - GRAIN).max() < 0.03
    refused = plan_sampling(comp.cloud(), comp.corners, cfg)
    assert isinstance(refused, Reason) and refused.id == ISLAND, refused


def _sparse_rail(comp: Compartment, rng: np.random.Generator) -> np.ndarray:
    """A rail along the length 0.6 m over the grain as a 30 % scan sees it: single returns 0.1 to
    0.3 m apart, and only where a beam runs along it a few close together."""
    a = 0.6 + np.cumsum(rng.uniform(0.1, 0.3, 40))
    a = a[a < LENGTH - 0.6]
    lone = np.column_stack([np.full(a.size, 1.2), a, np.full(a.size, GRAIN + 0.6)])
    lone += rng.normal(0.0, 0.005, lone.shape)
    tight = np.array([[1.2, 1.0, GRAIN + 0.6], [1.2, 4.0, GRAIN + 0.6]])
    tight = np.repeat(tight, 4, axis=0) + rng.normal(0.0, 0.01, (8, 3))
    rail = np.concatenate([lone, tight])
    comp.parts.append(np.column_stack([C1[0] + rail[:, 0], C1[1] + rail[:, 1], rail[:, 2]]))
    return rail


def test_a_sparse_rails_lone_returns_are_one_obstacle_with_its_linked_ones() -> None:
    rng = np.random.default_rng(3)
    comp = Compartment(grain=GRAIN).add_grain().add_side_face()
    rail = _sparse_rail(comp, rng)
    comp.parts.append(np.array([[C1[0] + 0.5, C1[1] + 2.5, GRAIN + 0.6]]))  # a lone dust return
    grid = inside_of(comp.cloud(), comp.corners, min_points=2)
    assert grid.obstacle_lw.shape[0] == rail.shape[0]  # every rail return, not the dust
    assert np.abs(grid.obstacle_lw[:, 1] - 1.2).max() < 0.05


def test_no_point_goes_beside_a_sparse_rail() -> None:
    rng = np.random.default_rng(4)
    comp = Compartment(grain=GRAIN).add_grain().add_side_face()
    _sparse_rail(comp, rng)
    at = [((a - 0.2) / (LENGTH - 0.4), (1.3 - 0.2) / (WIDTH - 0.4)) for a in (2.0, 2.7, 3.4)]
    cfg = plan_cfg(pattern="custom", positions=at, max_move=0.4)
    plan = plan_sampling(comp.cloud(), comp.corners, cfg, returns_per_deg2=50.0)
    assert isinstance(plan, SamplingPlan3D), str(plan)
    keep_out = cfg.probe_radius + cfg.obstacle_clearance
    assert (np.abs(plan.points[:, 0] - C1[0] - 1.2) > keep_out).all()
