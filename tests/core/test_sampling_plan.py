"""The plan in three dimensions on synthetic compartments: surface heights under every point,
the floor from the side panel's lower edge, keep-outs around what stands on the load, points
that move within their cell, and the refusals (a person, no room, no floor, no surface)."""

from __future__ import annotations

import numpy as np
import pytest
from sampling_clouds import C1, EDGE, FLOOR, LENGTH, TOP, WIDTH, Compartment

from core.obstacles import footprints
from core.reasons import REASONS, Reason
from core.sampling_config import SamplingConfig
from core.sampling_plan import (
    BLOCKED,
    EMPTY,
    MOVED_BESIDE,
    MOVED_OBSTACLE,
    MOVED_SURFACE,
    MOVED_UNSEEN,
    NO_FLOOR,
    NO_SURFACE,
    PERSON,
    SamplingPlan3D,
    plan_sampling,
    result_fields,
)
from core.sampling_surface import CompartmentFrame, inside_grid

FLOOR_ABOVE_EDGE = FLOOR - EDGE


def _cfg(**kw) -> SamplingConfig:
    kw.setdefault("pattern", "stratified")
    kw.setdefault("seed", 3)
    kw.setdefault("floor_above_edge", FLOOR_ABOVE_EDGE)
    return SamplingConfig(**kw)


def _plan(comp: Compartment, **kw) -> SamplingPlan3D | Reason:
    return plan_sampling(comp.cloud(), comp.corners, _cfg(**kw))


def _ok(plan: SamplingPlan3D | Reason) -> SamplingPlan3D:
    assert isinstance(plan, SamplingPlan3D), str(plan)
    return plan


def _lw(points: np.ndarray) -> np.ndarray:
    return np.column_stack([points[:, 1] - C1[1], points[:, 0] - C1[0]])


def test_surface_floor_and_depth_limit_on_a_flat_load() -> None:
    comp = Compartment(grain=2.2).add_grain().add_side_face().add_under_floor()
    plan = _ok(_plan(comp, count=8, floor_clearance=0.1))
    assert np.abs(plan.surface_z - 2.2).max() < 0.01
    # the floor is the side panel's lower edge plus the site's offset; the chassis seen under
    # the floor does not count as the inside
    assert plan.info["floor_source"] == "panel edge"
    assert abs(plan.info["floor_z"] - FLOOR) < 0.06 and plan.info["floor_z"] >= FLOOR - 0.01
    assert np.allclose(plan.depth_limit_z, plan.info["floor_z"] + 0.1)
    assert plan.obstacles == [] and plan.moved == [None] * 8


def test_site_floor_height_overrides_the_panel_edge() -> None:
    comp = Compartment().add_grain().add_side_face()
    plan = _ok(_plan(comp, floor_height=1.5, floor_clearance=0.2))
    assert plan.info["floor_source"] == "site"
    assert np.allclose(plan.depth_limit_z, 1.7)


def test_no_side_face_and_no_floor_height_refuses() -> None:
    plan = _plan(Compartment().add_grain())
    assert isinstance(plan, Reason) and plan.id == NO_FLOOR
    assert "floor_height" in plan.text


def test_a_heap_is_surface_not_an_obstacle() -> None:
    comp = Compartment(grain=2.3, heap=0.5).add_grain().add_side_face()  # crest above the rim
    plan = _ok(_plan(comp, count=10))
    truth = comp.surface(plan.points)
    assert np.abs(plan.surface_z - truth).max() < 0.03
    assert plan.obstacles == [] and all(m is None for m in plan.moved)
    assert (truth > TOP - 0.3).any() or truth.max() > 2.6


def test_points_keep_clear_of_tarp_bows() -> None:
    comp = Compartment().add_grain().add_side_face()
    bows = [0.6, 1.6, 2.6, 3.6, 4.6, 5.6]
    for at in bows:
        comp.add_bow(at)
    cfg = {"count": 12, "probe_radius": 0.05, "obstacle_clearance": 0.1}
    plan = _ok(_plan(comp, **cfg))
    gap = np.abs(_lw(plan.points)[:, :1] - np.array(bows)[None, :]).min(axis=1)
    assert gap.min() > 0.15 + 0.02  # probe radius + clearance + the bow's half thickness
    assert len(plan.obstacles) >= len(bows)
    # every footprint covers a bow's place along the length
    for poly in plan.obstacles:
        l_span = poly[:, 1] - C1[1]
        assert any(l_span.min() - 0.06 <= b <= l_span.max() + 0.06 for b in bows)
    # the surface under the points is the grain, not the bows
    assert np.abs(plan.surface_z - 2.2).max() < 0.01


def test_a_point_near_an_obstacle_moves_within_its_cell_and_says_why() -> None:
    base = Compartment().add_grain().add_side_face()
    first = _ok(_plan(base, count=4))
    w, at = _lw(first.points)[1][::-1]
    comp = Compartment().add_grain().add_side_face()
    comp.add_box((w - 0.1, at - 0.1, 2.2), (w + 0.1, at + 0.1, 2.6))  # a sack on the load
    plan = _ok(_plan(comp, count=4))
    assert plan.moved[1] == MOVED_OBSTACLE and plan.moved[0] is None
    assert np.allclose(plan.points[0], first.points[0])
    cell = LENGTH - 0.4  # zone length; stratified: 4 slices along it
    l_new = _lw(plan.points)[1, 0] - 0.2
    assert 1 * cell / 4 - 1e-6 <= l_new <= 2 * cell / 4 + 1e-6
    assert np.hypot(*(_lw(plan.points)[1] - [at, w])) > 0.1 + 0.15


def test_unseen_surface_moves_the_point_and_a_blind_stretch_refuses() -> None:
    first = _ok(_plan(Compartment().add_grain().add_side_face(), count=3))
    at, w = _lw(first.points)[0]
    hole = (at - 0.3, at + 0.3, w - 0.3, w + 0.3)
    plan = _ok(_plan(Compartment().add_grain(hole=hole).add_side_face(), count=3))
    assert plan.moved[0] == MOVED_SURFACE
    # a blind stretch inside the load longer than a cell and the two beside it: refused
    blind = (0.8, 5.2, 0.0, WIDTH)
    plan = _plan(Compartment().add_grain(hole=blind).add_side_face(), count=40)
    assert isinstance(plan, Reason) and plan.id == NO_SURFACE, plan


def test_a_cell_with_no_grain_seen_moves_beside_it_before_refusing() -> None:
    """Grain unseen over a cell's whole stretch in the middle of the load (a panel's shadow):
    the point moves first within its cell, then to the nearest stretch of seen grain beside;
    a neighbour's point near the shadow moves off it within its own cell."""
    cell = (LENGTH - 0.4) / 5
    blind = (0.2 + 2 * cell - 0.15, 0.2 + 3 * cell + 0.15, 0.0, WIDTH)  # the third cell
    plan = _ok(_plan(Compartment().add_grain(hole=blind).add_side_face(), count=5))
    assert plan.moved[2] == MOVED_BESIDE
    assert {m for k, m in enumerate(plan.moved) if k != 2} <= {None, MOVED_UNSEEN}
    l_all = _lw(plan.points)[:, 0]
    assert (np.maximum(blind[0] - l_all, l_all - blind[1]) >= 0.15).all()
    l_new = l_all[2]
    assert not blind[0] <= l_new <= blind[1]
    assert blind[0] - cell <= l_new <= blind[1] + cell
    assert np.abs(plan.surface_z - 2.2).max() < 0.01


def test_a_pattern_that_cannot_be_placed_is_refused_with_the_reason() -> None:
    comp = Compartment().add_grain().add_side_face()
    for at in np.arange(0.3, LENGTH, 0.25):
        comp.add_bow(float(at))
    plan = _plan(comp, count=5)
    assert isinstance(plan, Reason) and plan.id == BLOCKED
    assert "0.15 m clear" in plan.text


@pytest.mark.parametrize(("w", "at"), [(1.2, 3.0), (0.5, 1.0)])
def test_a_person_on_the_load_refuses_the_plan(w: float, at: float) -> None:
    comp = Compartment().add_grain().add_side_face().add_person(w, at)
    plan = _plan(comp)
    assert isinstance(plan, Reason) and plan.id == PERSON
    assert plan.text.startswith("Someone may be on the load")


def test_bows_ladders_and_a_tarp_roll_are_not_a_person() -> None:
    comp = Compartment().add_grain().add_side_face()
    for at in (1.0, 2.2, 3.4, 4.6):
        comp.add_bow(at)
    # a ladder's two rails and rungs near the far panel, up to 0.4 m above the rim
    for dl in (0.0, 0.4):
        comp.add_box((WIDTH - 0.14, 5.0 + dl, 2.25), (WIDTH - 0.09, 5.05 + dl, TOP + 0.4))
    for z in np.arange(2.4, TOP + 0.4, 0.3):
        comp.add_box((WIDTH - 0.14, 5.0, z), (WIDTH - 0.09, 5.45, z + 0.03), n=300)
    comp.add_box((0.4, 3.8, 2.2), (2.0, 4.1, 2.5))  # a rolled tarp across the load
    plan = _ok(_plan(comp, count=6))
    assert len(plan.obstacles) > 0


def test_a_bar_seen_alone_above_the_rim_is_not_taken_for_grain() -> None:
    """A ridge bar over the part of a load in a panel's shadow: the bar's points are the only
    ones there, too far from seen grain for the slope filter; the plan does not take them for a
    surface 0.4 m above the rim (the point has no seen surface in its cell: refused)."""
    comp = Compartment().add_grain(hole=(0.0, 3.0, 0.0, WIDTH)).add_side_face()
    comp.add_box((1.18, 0.3, TOP + 0.36), (1.22, LENGTH - 0.3, TOP + 0.4), n=6000)
    plan = _plan(comp, pattern="custom", positions=[(0.1, 0.5)], max_move=0.4)
    assert isinstance(plan, Reason) and plan.id == NO_SURFACE, plan


def test_footprints_are_site_frame_rectangles_over_the_obstacle() -> None:
    comp = Compartment().add_grain().add_side_face()
    comp.add_box((1.0, 2.0, 2.2), (1.3, 2.5, 2.7))
    cloud = comp.cloud()
    frame = CompartmentFrame.from_corners(*comp.corners[:3])
    grid = inside_grid(cloud, frame.to_lw(cloud[:, :2]), frame, z_min=1.2)
    assert grid is not None
    polys = footprints(grid)
    xy = np.concatenate(polys)
    assert xy[:, 0].min() >= C1[0] + 1.0 - 0.06 and xy[:, 0].max() <= C1[0] + 1.3 + 0.06
    assert xy[:, 1].min() >= C1[1] + 2.0 - 0.06 and xy[:, 1].max() <= C1[1] + 2.5 + 0.06


def test_result_fields_in_the_arm_frame() -> None:
    plan = _ok(_plan(Compartment().add_grain().add_side_face(), count=3))
    t = np.eye(4)
    t[:3, 3] = [10.0, -5.0, 0.5]
    fields = result_fields(plan, t)
    assert [e["cell"] for e in fields["sampling"]] == [0, 1, 2]
    assert np.allclose(fields["sampling_surface_arm"][:, 2], plan.surface_z + 0.5)
    assert np.allclose(
        fields["sampling_depth_limit_arm"][:, :2], plan.points + np.array([10.0, -5.0])
    )
    assert "sampling_surface_arm" not in result_fields(plan, None)


def test_every_refusal_is_a_registered_sentence() -> None:
    for reason_id in (BLOCKED, NO_SURFACE, NO_FLOOR, PERSON, EMPTY):
        assert reason_id in REASONS
