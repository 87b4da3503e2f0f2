"""Parking as drivers park: the near end from 3 m short of the scanner to 0.5 m past it, a degree
or two askew, nearer or farther from the pillar; the truth stays the compartment's corners, and
`truckloc simulate` records the load and the parking."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from core.errors import InputError
from hardware.sim import make_scene
from hardware.sim.parking import ASKEW_RANGE, SIDE_GAP_RANGE, STOP_RANGE, ParkingChoice
from hardware.sim.truth import corners_truck_frame, truth_of
from truckloc_gui.cli import main


def _near_end(scene) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Ground-frame middle of the truck's end nearer the scanner."""
    y = 0.0 if scene.rear == "near" else scene.spec.overall_length
    return scene.truck.to_ground(np.array([[0.0, y, 0.0]]))[0]


def test_drivers_park_within_the_stated_ranges() -> None:
    stops, askews, gaps = [], [], []
    for seed in range(40):
        scene = make_scene("random", seed)
        p = scene.parked
        stops.append(p.stop), askews.append(p.askew_deg), gaps.append(p.side_gap)
        assert STOP_RANGE[0] <= p.stop <= STOP_RANGE[1]
        assert ASKEW_RANGE[0] <= p.askew_deg <= ASKEW_RANGE[1]
        assert SIDE_GAP_RANGE[0] <= p.side_gap <= SIDE_GAP_RANGE[1]
        # where the truck stands is what was drawn: near end along the lane, side across it
        end = _near_end(scene)
        assert end[1] == pytest.approx(p.stop)
        w2 = scene.spec.width / 2.0
        assert abs(end[0]) == pytest.approx(p.side_gap + w2)
        yaw = math.degrees(math.atan2(-scene.truck.rotation[0, 1], scene.truck.rotation[1, 1]))
        if scene.rear == "far":
            yaw = (yaw + 360.0) % 360.0 - 180.0
        assert yaw == pytest.approx(p.askew_deg)
        # the technician's rectangle holds the whole truck, and the pillar stands beside it
        lo, hi = scene.parking.min(axis=0), scene.parking.max(axis=0)
        pts = scene.truck.to_ground(np.vstack([scene.truck.lo, scene.truck.hi]))
        assert np.all(pts[:, :2] > lo) and np.all(pts[:, :2] < hi)
        assert np.abs(scene.parking[:, 0]).min() >= 2.0
    assert min(stops) < 0.0 < max(stops) and np.std(stops) > 0.6
    assert np.std(askews) > 0.7 and np.std(gaps) > 0.6


def test_the_truth_is_the_compartments_corners_wherever_the_truck_stops() -> None:
    for seed, choice in enumerate([ParkingChoice(stop=-0.5), ParkingChoice(stop=3.0, askew_deg=2)]):
        scene = make_scene("table1-4", seed, parking=choice)
        truth = truth_of(scene)
        expect = scene.to_scanner(scene.truck.to_ground(corners_truck_frame(scene)))
        assert np.allclose(truth.corners, expect)
        assert np.linalg.norm(truth.corners[2] - truth.corners[0]) == pytest.approx(truth.length)
        assert np.linalg.norm(truth.corners[1] - truth.corners[0]) == pytest.approx(truth.width)


def test_parking_overrides_are_kept_and_the_rest_repeats_for_a_seed() -> None:
    a = make_scene("table1-8", 3, parking=ParkingChoice(stop=0.2, askew_deg=-1.0, side_gap=4.0))
    assert (a.parked.stop, a.parked.askew_deg, a.parked.side_gap) == (0.2, -1.0, 4.0)
    b, c = make_scene("table1-8", 3), make_scene("table1-8", 3)
    assert b.parked == c.parked and np.array_equal(b.parking, c.parking)
    assert np.array_equal(a.scanner_rotation, b.scanner_rotation)
    legacy = make_scene("table1-8", 3, parking=ParkingChoice("legacy"))
    assert legacy.parked is None and legacy.params["parking"] == {"mode": "legacy"}


@pytest.mark.parametrize(
    ("choice", "word"),
    [
        (ParkingChoice("kerb"), "kerb"),
        (ParkingChoice(stop=9.0), "stop"),
        (ParkingChoice(askew_deg=40.0), "askew"),
        (ParkingChoice("legacy", stop=1.0), "legacy"),
    ],
)
def test_bad_parking_is_an_input_error(choice: ParkingChoice, word: str) -> None:
    with pytest.raises(InputError, match=word):
        make_scene("table1-1", 0, parking=choice)


def test_simulate_forces_the_load_and_parking_and_writes_them_to_the_truth(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "o"
    argv = ["simulate", "--truck", "table1-9", "--seed", "4", "--density", "0.02", "--out",
            str(out), "--load", "part", "--dark", "--stop", "-0.4", "--askew", "1.5",
            "--side-gap", "3.2"]  # fmt: skip
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "load: part" in printed and "0.40 m past the scanner" in printed
    doc = json.loads((out / "truth.json").read_text())
    scene = doc["scene"]
    assert scene["load"]["kind"] == "part" and scene["load"]["dark"]
    assert scene["parking"] == {"mode": "drivers", "stop": -0.4, "askew_deg": 1.5,
                                "side_gap": 3.2}  # fmt: skip
    assert main(["simulate", "--out", str(tmp_path / "p"), "--load", "gravel"]) == 2
    assert "unknown load 'gravel'" in capsys.readouterr().err
    assert not (tmp_path / "p" / "truth.json").exists()
