"""The DEPTH block (surface z, depth limit z per point) over a real pty pair with the simulated
controller, and the simulated arm's own check of every probe against the truck: a path through
a bow, a panel or a person, or a depth past the floor, is a FAULT with its own code."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

import numpy as np
import pytest
from hwrig import FAST, ArmRig, make_link, rig_on

from core.errors import InputError
from hardware.arm import registers as rm
from hardware.arm.plan import plan_depths
from hardware.ptycable import PtyCable
from hardware.sim.controller import ControllerSettings, SimController
from hardware.sim.probe_check import (
    FAULT_DEPTH_FLOOR,
    FAULT_PATH_OBSTACLE,
    FAULT_PATH_PANEL,
    FAULT_PATH_PERSON,
    TruckGeometry,
)


def _box(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> tuple:
    lo_a, hi_a = np.array(lo), np.array(hi)
    return lo_a, np.diag(hi_a - lo_a)


def _truck() -> TruckGeometry:
    """A compartment x 0..2.4, y 0..6 with its floor top at 1.3 m, panels to 2.6 m, a bow at
    y = 3 above the rim and a person standing at (1.8, 5.0)."""
    boxes = [
        ("side-left", "compartment", _box((0.0, 0.0, 1.1), (0.05, 6.0, 2.6))),
        ("side-right", "compartment", _box((2.35, 0.0, 1.1), (2.4, 6.0, 2.6))),
        ("bow-0", "tarp", _box((0.05, 2.98, 2.96), (2.35, 3.02, 3.0))),
        ("torso", "person", _box((1.6, 4.85, 2.2), (2.05, 5.15, 3.9))),
    ]
    return TruckGeometry(
        corners=np.array([b[2][0] for b in boxes]),
        edges=np.array([b[2][1] for b in boxes]),
        groups=tuple(b[1] for b in boxes),
        labels=tuple(b[0] for b in boxes),
        floor_z=1.3,
        probe_radius=0.05,
    )


@pytest.fixture
def truck_rig(cable: PtyCable) -> Iterator[ArmRig]:
    yield from rig_on(cable, dataclasses.replace(ControllerSettings(**vars(FAST)), truck=_truck()))


def test_depth_words_roundtrip_and_bad_heights() -> None:
    mm = rm.depths_to_mm(np.array([2.2, -0.5]), np.array([1.4, -1.25]))
    assert mm.tolist() == [[2200, 1400], [-500, -1250]]
    assert np.array_equal(rm.words_to_depths(rm.mm_to_words(mm)), mm)
    with pytest.raises(ValueError, match="not below"):
        rm.depths_to_mm(np.array([1.0]), np.array([1.2]))
    with pytest.raises(ValueError, match="finite"):
        rm.depths_to_mm(np.array([np.nan]), np.array([1.2]))
    assert rm.DEPTH + rm.DEPTH_WORDS * rm.MAX_POINTS == rm.REGISTER_SPAN


def test_the_depth_block_is_written_read_back_and_sampled_with_the_plan(arm_rig: ArmRig) -> None:
    pts = np.column_stack([np.linspace(0.5, 2.0, 32), np.linspace(1, 5, 32), np.zeros(32)])
    depths = np.column_stack([np.full(32, 2.25), np.linspace(1.4, 1.5, 32)])
    out = arm_rig.link.send_plan(pts, depths_arm=depths)
    assert out.done and out.done_count == 32
    assert np.array_equal(arm_rig.link.read_depths(32), np.rint(depths * 1000))
    sampled = [s.depth_mm for s in arm_rig.controller.model.sampled if s.plan_id == out.plan_id]
    assert sampled == [tuple(int(v) for v in row) for row in np.rint(depths * 1000)]


def test_a_plan_without_depths_still_runs(arm_rig: ArmRig) -> None:
    out = arm_rig.link.send_plan(np.array([[1.0, 1.0, 0.0], [1.2, 2.0, 0.0]]))
    assert out.done
    assert [s.depth_mm for s in arm_rig.controller.model.sampled] == [None, None]


def test_a_plan_without_depths_never_runs_on_the_last_plans_limits(arm_rig: ArmRig) -> None:
    """The DEPTH registers outlive a plan: one sent without limits (an older result) clears
    them, or the controller would drive its probe to the previous truck's depths."""
    pts = np.array([[1.0, 1.0, 0.0], [1.2, 2.0, 0.0]])
    first = arm_rig.link.send_plan(pts, depths_arm=np.array([[2.2, 1.4], [2.1, 1.45]]))
    second = arm_rig.link.send_plan(pts)
    assert first.done and second.done
    sampled = [s.depth_mm for s in arm_rig.controller.model.sampled if s.plan_id == second.plan_id]
    assert sampled == [None, None]
    assert arm_rig.link.read_depths(2).tolist() == [[0, 0], [0, 0]]


def test_bad_depths_are_refused_before_anything_is_written(arm_rig: ArmRig) -> None:
    pts = np.array([[1.0, 1.0, 0.0]])
    with pytest.raises(InputError, match="not below"):
        arm_rig.link.send_plan(pts, depths_arm=np.array([[1.4, 2.2]]))
    with pytest.raises(InputError, match="pairs"):
        arm_rig.link.send_plan(pts, depths_arm=np.array([[2.2, 1.4], [2.2, 1.4]]))
    assert arm_rig.controller.model.starts == []


@pytest.mark.parametrize(
    ("point", "depth", "fault"),
    [
        ((1.2, 3.0), 1.45, FAULT_PATH_OBSTACLE),  # under the bow
        ((1.2, 3.06), 1.45, FAULT_PATH_OBSTACLE),  # 4 cm off: the probe's radius touches it
        ((0.06, 1.0), 1.45, FAULT_PATH_PANEL),  # into the side panel
        ((1.8, 5.0), 1.45, FAULT_PATH_PERSON),
        ((1.2, 1.0), 1.25, FAULT_DEPTH_FLOOR),  # past the floor's top at 1.3
    ],
)
def test_the_simulated_arm_faults_a_probe_that_would_hit(
    truck_rig: ArmRig, point: tuple[float, float], depth: float, fault: int
) -> None:
    pts = np.array([[1.2, 1.5, 0.0], [*point, 0.0], [1.2, 2.0, 0.0]])
    depths = np.array([[2.2, 1.45], [2.2, depth], [2.2, 1.45]])
    out = truck_rig.link.send_plan(pts, depths_arm=depths)
    assert out.state == rm.STATE_FAULT and out.fault == fault
    assert out.done_count == 1  # the first point was sampled, the second refused
    assert [f.index for f in truck_rig.controller.model.probe_faults] == [1]


def test_a_clear_plan_passes_the_simulated_arm(truck_rig: ArmRig) -> None:
    pts = np.array([[1.2, 1.5, 0.0], [1.2, 3.2, 0.0], [0.3, 5.0, 0.0]])
    out = truck_rig.link.send_plan(pts, depths_arm=np.array([[2.2, 1.4]] * 3))
    assert out.done and truck_rig.controller.model.probe_faults == []


def test_plan_depths_from_a_result() -> None:
    pts = [[0, 0, 0], [1, 1, 0]]
    assert plan_depths({"sampling_points_arm": pts}, 2) is None
    got = plan_depths(
        {"sampling_surface_arm": [[0, 0, 2.2], [1, 1, 2.1]],
         "sampling_depth_limit_arm": [[0, 0, 1.4], [1, 1, 1.4]]}, 2
    )  # fmt: skip
    assert got is not None and got.tolist() == [[2.2, 1.4], [2.1, 1.4]]
    with pytest.raises(InputError, match="only one"):
        plan_depths({"sampling_surface_arm": [[0, 0, 2.2]]}, 1)
    with pytest.raises(InputError, match="for 1 and 1 points"):
        plan_depths(
            {"sampling_surface_arm": [[0, 0, 2.2]], "sampling_depth_limit_arm": [[0, 0, 1]]}, 2
        )
    with pytest.raises(InputError, match="not below"):
        plan_depths(
            {"sampling_surface_arm": [[0, 0, 1.0]], "sampling_depth_limit_arm": [[0, 0, 1.4]]}, 1
        )


def test_the_simulated_arm_proves_a_located_plan_safe_on_the_simulated_truck(
    cable: PtyCable,
) -> None:
    """A loaded truck with tarp bows and a ladder: the plan truckloc makes passes every probe
    check against the simulator's truth; the same plan with one point moved under a bow faults."""
    from core.locate import locate
    from core.result import LocateResult
    from hardware.sim import make_scene, simulate_scan
    from hardware.sim.probe_check import geometry_from_truth

    sim = simulate_scan(make_scene("random", 9105, hard=("tarp-bows", "ladder")), density=0.5)
    result: LocateResult = locate(sim.cloud, sim.site)
    assert result.ok, result.error
    assert result.obstacles, "the bows and the ladder are obstacles"
    truck = geometry_from_truth(
        sim.truth.to_json_dict(), sim.site.roi.corners, sim.site.arm.transform, 0.05
    )
    assert result.sampling_points_arm is not None and result.sampling_surface_arm is not None
    depths = np.column_stack(
        [result.sampling_surface_arm[:, 2], result.sampling_depth_limit_arm[:, 2]]
    )
    settings = dataclasses.replace(ControllerSettings(**vars(FAST)), truck=truck)
    with SimController(cable.b_path, baudrate=115200, settings=settings) as ctl:
        link = make_link(cable.a_path)
        try:
            out = link.send_plan(result.sampling_points_arm, depths_arm=depths)
            assert out.done, ctl.model.probe_faults
            bows = [i for i, g in enumerate(truck.groups) if truck.labels[i] == "bow-1"]
            under = truck.corners[bows[0]] + 0.5 * truck.edges[bows[0]].sum(axis=0)
            bad = result.sampling_points_arm.copy()
            bad[0, :2] = under[:2]
            out = link.send_plan(bad, depths_arm=depths)
            assert out.fault == FAULT_PATH_OBSTACLE and out.done_count == 0
        finally:
            link.disconnect()
