"""What stands above the grain, on loads of several shapes: a part load's end faces and the
panels' inner faces over bare floor, bows and a ridge bar over heaps, airborne dust are not a
person and leave a plan; a person on a heap or on a part load's bare floor always refuses."""

from __future__ import annotations

import numpy as np
import pytest
from sampling_clouds import C1, EDGE, FLOOR, LENGTH, TOP, WIDTH, Compartment, plan_cfg

from core.obstacles import person_sized
from core.reasons import Reason
from core.sampling_plan import PERSON, SamplingPlan3D, plan_sampling
from core.sampling_surface import (
    OBSTACLE_MIN_POINTS,
    CompartmentFrame,
    inside_grid,
    obstacle_min_points,
)

HEAPS = [(1.5, 1.2, 0.5), (4.5, 1.2, 0.6)]  # two spouts' cones, crest above the base level
WALLS = 0.12  # m: a 7 cm panel and a 5 cm error of the outline put its inner face in the grid


def _plan(comp: Compartment, **kw) -> SamplingPlan3D | Reason:
    return plan_sampling(comp.cloud(), comp.corners, plan_cfg(**kw))


def _ok(plan: SamplingPlan3D | Reason) -> SamplingPlan3D:
    assert isinstance(plan, SamplingPlan3D), str(plan)
    return plan


def _refused_person(plan: SamplingPlan3D | Reason) -> None:
    assert isinstance(plan, Reason) and plan.id == PERSON, plan


def _person_height(comp: Compartment) -> float | None:
    cloud = comp.cloud()
    frame = CompartmentFrame.from_corners(*comp.corners[:3])
    grid = inside_grid(cloud, frame.to_lw(cloud[:, :2]), frame, z_min=EDGE + 0.05)
    assert grid is not None
    return person_sized(grid)


def _bows(comp: Compartment, step: float = 1.2) -> Compartment:
    """Tarp bows across the width with their legs down the panels' inner faces to the rim."""
    for at in np.arange(0.6, LENGTH - 0.3, step):
        comp.add_bow(float(at))
        for w in (0.07, WIDTH - 0.09):
            comp.add_box((w, at - 0.02, TOP), (w + 0.02, at + 0.02, TOP + 0.36), n=300)
    return comp


@pytest.mark.parametrize("part", [(0.0, 3.0), (2.0, 4.5), (3.5, LENGTH)])
def test_a_part_loads_end_face_and_the_walls_over_bare_floor_are_not_a_person(part) -> None:
    comp = Compartment(grain=2.3, part=part).add_grain().add_side_face().add_walls(inset=WALLS)
    assert _person_height(comp) is None
    plan = _ok(_plan(comp))
    truth = comp.surface(plan.points)
    assert (truth >= FLOOR + 0.1 + 0.04).all()  # on grain over the floor's clearance
    assert np.abs(plan.surface_z - truth).max() < 0.03


def _ridge_bar(comp: Compartment) -> Compartment:
    mid = WIDTH / 2
    return comp.add_box(
        (mid - 0.02, 0.3, TOP + 0.36), (mid + 0.02, LENGTH - 0.3, TOP + 0.4), n=6000
    )


@pytest.mark.parametrize("crests", [HEAPS, [(1.5, 1.2, 0.8), (4.5, 1.2, 0.9)]])
def test_bows_and_a_ridge_bar_over_heaps_are_not_a_person_and_are_kept_clear_of(crests) -> None:
    comp = Compartment(grain=1.6, cones=crests).add_grain().add_side_face().add_walls(inset=WALLS)
    comp = _ridge_bar(_bows(comp))
    assert _person_height(comp) is None
    plan = _ok(_plan(comp, count=5))
    bows = np.arange(0.6, LENGTH - 0.3, 1.2)
    gap = np.abs((plan.points[:, 1] - C1[1])[:, None] - bows[None, :]).min(axis=1)
    assert gap.min() > 0.15 + 0.02


def test_a_ridge_bar_on_posts_over_heaps_is_not_a_person() -> None:
    comp = Compartment(grain=1.8, cones=HEAPS).add_grain().add_side_face().add_walls(inset=WALLS)
    mid = WIDTH / 2
    _ridge_bar(comp)
    for at in (0.3, LENGTH - 0.34):
        comp.add_box((mid - 0.02, at, TOP - 0.25), (mid + 0.02, at + 0.04, TOP + 0.36), n=500)
    _bows(comp, step=2.4)
    assert _person_height(comp) is None
    plan = _ok(_plan(comp, count=4))
    assert np.abs(plan.points[:, 0] - C1[0] - mid).min() > 0.15 + 0.02


def test_a_ladder_inside_the_far_panel_over_a_low_load_is_not_a_person() -> None:
    comp = Compartment(grain=1.7).add_grain().add_side_face().add_walls(inset=WALLS)
    for dl in (0.0, 0.4):
        comp.add_box((WIDTH - 0.17, 3.0 + dl, 1.9), (WIDTH - 0.12, 3.05 + dl, TOP + 0.4))
    for z in np.arange(2.05, TOP + 0.4, 0.3):  # rungs every 0.3 m
        comp.add_box((WIDTH - 0.17, 3.0, z), (WIDTH - 0.09, 3.45, z + 0.03), n=400)
    assert _person_height(comp) is None


def test_airborne_dust_is_not_an_obstacle() -> None:
    comp = Compartment(cones=HEAPS).add_grain().add_side_face().add_dust(n=1500)
    plan = _ok(_plan(comp, count=6))
    assert plan.info["moved"] == 0
    assert len(plan.obstacles) <= 2  # a few returns that met by chance in the air


def test_dust_does_not_hide_a_bow() -> None:
    comp = _bows(Compartment().add_grain().add_side_face().add_dust(n=1500))
    plan = _ok(_plan(comp, count=5))
    assert len(plan.obstacles) >= 5


@pytest.mark.parametrize(("w", "at"), [(1.2, 1.5), (0.6, 4.6), (1.8, 3.0)])
def test_a_person_on_a_heap_refuses(w: float, at: float) -> None:
    comp = Compartment(grain=1.6, cones=HEAPS).add_grain().add_side_face().add_walls(inset=WALLS)
    _refused_person(_plan(_ridge_bar(_bows(comp)).add_person(w, at)))


@pytest.mark.parametrize(("w", "at"), [(1.2, 5.0), (0.5, 4.4), (WIDTH - 0.45, 5.3)])
def test_a_person_on_a_part_loads_bare_floor_refuses(w: float, at: float) -> None:
    comp = (
        Compartment(grain=2.3, part=(0.0, 3.0)).add_grain().add_side_face().add_walls(inset=WALLS)
    )
    _refused_person(_plan(comp.add_person(w, at)))


def test_a_person_in_dust_beside_a_ladder_refuses() -> None:
    comp = Compartment(grain=2.0).add_grain().add_side_face().add_walls(inset=WALLS).add_dust()
    for z in np.arange(2.2, TOP + 0.4, 0.3):
        comp.add_box((WIDTH - 0.17, 3.0, z), (WIDTH - 0.09, 3.45, z + 0.03), n=400)
    _refused_person(_plan(comp.add_person(1.6, 3.2)))


@pytest.mark.parametrize("inside", [0.04, 0.07, 0.1])
def test_the_surface_is_read_under_the_probe_not_beside_it(inside: float) -> None:
    """A heap's face with a patch in shadow: a place just inside the shadow has grain seen only
    on its uphill side; read from there its surface would be 3-5 cm high; it moves instead."""
    comp = Compartment(grain=1.8, cones=[(3.0, 1.2, 0.8)])
    comp.add_grain(hole=(3.3, 4.0, 0.0, WIDTH)).add_side_face()
    at = 3.3 + inside
    plan = _ok(_plan(comp, pattern="custom", positions=[((at - 0.2) / (LENGTH - 0.4), 0.5)]))
    assert plan.moved[0] is not None
    assert np.abs(plan.surface_z - comp.surface(plan.points)).max() < 0.015


def test_the_solid_test_scales_with_the_scans_sampling() -> None:
    assert obstacle_min_points(None) == OBSTACLE_MIN_POINTS
    assert obstacle_min_points(210.0) == OBSTACLE_MIN_POINTS  # a full scan
    assert obstacle_min_points(60.0) == 2  # 30 %: a third of the returns
    assert obstacle_min_points(100.0) == 3
    assert obstacle_min_points(5.0) == 2  # two dust returns meet by chance, three rarely


def test_a_thin_bar_in_a_sparse_scan_is_an_obstacle_and_sparse_dust_is_not() -> None:
    # a thin rail across the load seen with a return every 4.6 cm (a sparse scan): its 15 cm
    # block holds 3 or 4 of its returns, not the full scan's count
    comp = Compartment().add_grain().add_side_face().add_dust(n=450)
    w = np.linspace(0.3, WIDTH - 0.3, 40)
    rail = np.column_stack([C1[0] + w, np.full(40, C1[1] + 2.02), np.full(40, 2.52)])
    comp.parts.append(rail)
    cloud = comp.cloud()
    frame = CompartmentFrame.from_corners(*comp.corners[:3])
    lw = frame.to_lw(cloud[:, :2])

    def rail_cells(min_points: int) -> tuple[int, int]:
        grid = inside_grid(cloud, lw, frame, z_min=EDGE + 0.05, min_points=min_points)
        assert grid is not None
        at = grid.obstacle_lw[:, 0] if len(grid.obstacle_lw) else np.zeros(0)
        on_rail = int(np.count_nonzero(np.abs(at - 2.02) < 0.1))
        away = int(np.count_nonzero(np.abs(at - 2.02) > 0.6))  # dust beside the rail joins it
        return on_rail, away

    full_rail, _ = rail_cells(OBSTACLE_MIN_POINTS)
    sparse_rail, sparse_dust = rail_cells(obstacle_min_points(60.0))
    assert full_rail == 0  # the full scan's count takes the rail's few returns for dust
    assert sparse_rail >= 30
    assert sparse_dust <= 10  # a few that met by chance in the air, and those beside them
