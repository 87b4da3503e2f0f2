"""Rear far, a dark span of the side panel close to the rear: the first walk stops short at it,
and a line refitted on the few decimetres walked is tenths of a degree off: centimetres at the
panel's far end, where the top rim (the thickness) is read. The bench's random seed 7120 came
out with a corner 5.6 cm off and ok: the rim read 9.2 cm for a 6.1 cm panel, the side line
3.4 cm off the outer face at the front. The line is fitted again on the real ends once a walk
ran on past them."""

from __future__ import annotations

import numpy as np
import pytest

from core.locate import locate


def _scan(seed: int):
    sim = pytest.importorskip("hardware.sim")
    scene = sim.make_scene("random", seed, rear="far", dark=True)
    scan = sim.simulate_scan(scene, density=0.3, seed=seed)
    result = locate(scan.cloud, scan.site)
    truth = result.levelling.to_site(scan.truth.corners)[:, :2]
    found = result.overlay.get("corners")
    err = None if found is None else np.linalg.norm(np.asarray(found)[:, :2] - truth, axis=1)
    return scene, result, err


@pytest.mark.parametrize(
    "seed",
    [
        20,  # was ok with a rear corner 5.8 cm off: the first walk ended 0.86 m from the rear
        123,  # was ok with a rear corner 5.8 cm off, the rim read 7.3 cm for a 4.1 cm panel
    ],
)
def test_a_dark_span_near_the_rear_does_not_turn_the_side_line(seed: int) -> None:
    scene, result, err = _scan(seed)
    assert result.ok, result.error
    assert err is not None and err.max() < 0.03, err
    side = result.quality["side"]
    thickness = result.quality["rear"]["thickness"]
    assert thickness == pytest.approx(scene.spec.panel_thickness, abs=0.015)
    assert side["length"] > scene.spec.length - 0.1
