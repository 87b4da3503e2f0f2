"""Scenes: the paper's trucks, random trucks, layouts, a tilted scanner, hard cases, bad choices."""

from __future__ import annotations

import math

import numpy as np
import pytest

from core.errors import InputError
from hardware.sim import HARD_CASES, TRUCK_PRESETS, make_scene
from hardware.sim.scene import LEGACY
from hardware.sim.truth import truth_of

TABLE1_CM = [
    (254.4, 1295.8), (257.3, 1301.9), (255.2, 1297.0), (257.1, 1298.6), (255.5, 1298.2),
    (255.1, 1295.3), (258.3, 1301.5), (212.5, 392.6), (213.1, 393.0), (213.7, 393.3),
]  # fmt: skip


def test_table1_presets_have_the_papers_outer_dimensions() -> None:
    for i, (w, length) in enumerate(TABLE1_CM, start=1):
        spec = TRUCK_PRESETS[f"table1-{i}"]
        assert spec.width == pytest.approx(w / 100) and spec.length == pytest.approx(length / 100)
        assert 1.1 <= spec.floor_height <= 1.4 and 0.8 <= spec.panel_height <= 1.6
        assert 0.3 <= spec.cab_gap <= 0.8


def test_random_trucks_vary_within_bounds_and_repeat_for_a_seed() -> None:
    specs = [make_scene("random", s).spec for s in range(30)]
    widths = np.array([s.width for s in specs])
    lengths = np.array([s.length for s in specs])
    assert widths.min() >= 2.0 and widths.max() <= 2.6 and widths.std() > 0.1
    assert lengths.min() >= 3.5 and lengths.max() <= 13.5 and lengths.std() > 2.0
    assert make_scene("random", 7).spec == make_scene("random", 7).spec


def test_scanner_frame_is_not_level_and_the_pillar_stands_4_to_6_m_high() -> None:
    for seed in range(10):
        scene = make_scene("table1-2", seed)
        truth = truth_of(scene)
        tilt = math.degrees(math.acos(truth.ground_normal[2]))
        assert 0.1 < tilt < 3.6
        assert 4.0 <= truth.ground_offset <= 6.0
        assert np.allclose(truth.corners @ truth.ground_normal + truth.ground_offset, 0.0)


@pytest.mark.parametrize("side", ["left", "right"])
@pytest.mark.parametrize("rear", ["near", "far"])
def test_layout_puts_the_named_side_and_end_towards_the_scanner(side: str, rear: str) -> None:
    scene = make_scene("table1-4", 5, side=side, rear=rear)
    c = truth_of(scene).corners
    dist = np.linalg.norm(c[:, :2], axis=1)
    # the scanned side (c1-c3) is nearer than the other (c2-c4) at both ends
    assert dist[0] < dist[1] and dist[2] < dist[3]
    # the rear (c1) is the near end when rear == "near"
    assert (dist[0] < dist[2]) == (rear == "near")
    # a right-handed walk c1 -> c3 with c2 on the left means the scanned side is the truck's right
    a, b = c[2] - c[0], c[1] - c[0]
    cross = a[0] * b[1] - a[1] * b[0]
    assert (cross > 0) == (side == "right")


def test_legacy_parking_varies_but_stays_inside_the_parking_rectangle() -> None:
    yaws = []
    for seed in range(25):
        scene = make_scene("table1-1", seed, **LEGACY)
        yaws.append(scene.params["truck_yaw_deg"])
        assert max(abs(v) for v in scene.params["truck_offset"]) <= 1.0
        lo, hi = scene.parking.min(axis=0), scene.parking.max(axis=0)
        truck = scene.truck
        pts = truck.to_ground(np.vstack([truck.lo, truck.hi]))
        assert np.all(pts[:, :2] > lo - 0.3) and np.all(pts[:, :2] < hi + 0.3)
    assert max(np.abs(yaws)) <= 8.0 and np.std(yaws) > 2.0


@pytest.mark.parametrize(("pinned", "top"), [({}, 40.0), (LEGACY, 35.0)])
def test_rotated_roi_turns_the_parking_rectangle_20_to_40_degrees_off_the_scanner_axes(
    pinned: dict, top: float
) -> None:
    angles = []
    for seed in range(8):
        scene = make_scene("table1-3", seed, hard=["rotated-roi"], **pinned)
        p = scene.to_scanner(np.column_stack([scene.parking, np.zeros(4)]))
        long_side = p[3] - p[0]
        angles.append(math.degrees(math.atan2(abs(long_side[0]), abs(long_side[1]))))
    assert min(angles) > 19.0 and max(angles) < top + 1.0


def test_hard_cases_add_their_objects() -> None:
    plain = make_scene("table1-5", 2, **LEGACY)
    labels = {b.label for b in plain.truck.boxes}
    assert {"side-left", "side-right", "rear", "front", "grain", "cab", "floor"} <= labels
    every = make_scene("table1-5", 2, hard=HARD_CASES)
    labels = {b.label for b in every.truck.boxes}
    assert any(lab.startswith("bow-") for lab in labels)
    assert any(lab.startswith("bulge-") for lab in labels)
    assert [o.name for o in every.objects] == ["truck", "person"]
    assert every.dust is not None
    assert 0.05 <= every.spec.cab_gap <= 0.15
    assert abs(every.spec.cab_height - every.spec.panel_top) <= 0.1


def test_flat_grain_stays_below_the_panel_top() -> None:
    for seed in range(10):
        scene = make_scene("random", seed, load="flat")
        grain = [b for b in scene.truck.boxes if b.label.startswith("grain")]
        assert len(grain) == 2 and not scene.truck.solids
        assert all(b.hi[2] < scene.spec.panel_top for b in grain)


@pytest.mark.parametrize(
    ("kwargs", "word"),
    [
        ({"truck": "table1-11"}, "table1-11"),
        ({"truck": "tractor"}, "tractor"),
        ({"side": "up"}, "up"),
        ({"rear": "middle"}, "middle"),
        ({"hard": ["fog"]}, "fog"),
        ({"load": "sand"}, "sand"),
    ],
)
def test_bad_choices_raise_input_error_naming_them(kwargs: dict, word: str) -> None:
    with pytest.raises(InputError, match=word):
        make_scene(**kwargs)
