"""The side panel's top is its face's, not a heap of grain's above the rim: a top taken from the
grain put the rear's upper-part search over the rim, a dark rear panel's few returns were missed,
and the rear line landed on the grain 19 cm inside the truck with ok."""

from __future__ import annotations

import numpy as np
import pytest

from core.corners import _face_top
from core.lines import LineFit, LineModel
from core.locate import locate
from core.method_config import MethodConfig
from core.panel import PanelFit

sim = pytest.importorskip("hardware.sim")


def _side(z: np.ndarray) -> PanelFit:
    rng = np.random.default_rng(1)
    ab = np.column_stack([rng.uniform(0, 6, z.size), rng.normal(0, 0.01, z.size)])
    line = LineModel(np.zeros(2), np.array([1.0, 0.0]))
    fit = LineFit(line, np.ones(z.size, bool), z.size, 0.01)
    return PanelFit(line=line, fit=fit, n_band=z.size, band_ab=ab, band_z=z)


def test_the_face_top_ignores_a_thin_fringe_of_grain_above_the_rim() -> None:
    rng = np.random.default_rng(2)
    face = rng.uniform(0.3, 2.0, 20_000)
    grain = rng.uniform(2.0, 2.45, 1_200)  # the heap touching the panel's line over the rim
    m = MethodConfig()
    plain = _face_top(_side(face), m)
    assert plain == pytest.approx(2.0, abs=0.05)
    assert _face_top(_side(np.concatenate([face, grain])), m) == pytest.approx(plain, abs=0.02)


def test_a_dark_rear_under_a_load_above_the_rim_is_right_or_refused() -> None:
    # the accuracy bench's dark group, table1-8 seed 7564: load above the rim, the rear panel
    # dark (15 % returns); it came out 19 cm short at the rear with ok
    scene = sim.make_scene("table1-8", 7564, side="left", rear="near", dark=True)
    assert scene.load is not None and scene.load.kind == "above-rim"
    scan = sim.simulate_scan(scene, density=0.3, seed=7564)
    result = locate(scan.cloud, scan.site)
    if result.ok:
        truth = result.levelling.to_site(scan.truth.corners)[:, :2]
        err = np.linalg.norm(result.corners_site - truth, axis=1)
        assert err.max() < 0.05, err
