"""Whatever the site holds, ``locate`` returns a result or raises InputError: never another
exception (the CLI turns InputError into one line and exit 2)."""

from __future__ import annotations

import copy

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from core.errors import InputError
from core.locate import LocateResult, locate

sim = pytest.importorskip("hardware.sim")
_SCAN = None


def _scan():
    global _SCAN
    if _SCAN is None:
        _SCAN = sim.simulate_scan(sim.make_scene("table1-9", 81), density=0.05, seed=81)
    return _SCAN


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    roi_shift=st.tuples(st.floats(-30, 30), st.floats(-30, 30)),
    roi_scale=st.floats(0.0, 3.0),
    patch_shift=st.floats(-20, 20),
    min_height=st.floats(0.0, 5.0),
    side=st.sampled_from([None, "left", "right"]),
    rear=st.sampled_from([None, "near", "far"]),
    cell=st.floats(0.05, 2.0),
    margin=st.floats(0.0, 3.0),
    normal=st.one_of(st.none(), st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(0.05, 1))),
)
def test_locate_never_raises_anything_but_input_error(
    roi_shift, roi_scale, patch_shift, min_height, side, rear, cell, margin, normal
) -> None:
    scan = _scan()
    site = copy.deepcopy(scan.site)
    c = site.roi.corners
    centre = c.mean(axis=0)
    site.roi.corners = centre + (c - centre) * roi_scale + np.array([*roi_shift, 0.0])
    site.ground.patch = site.ground.patch + np.array([patch_shift, 0.0, 0.0])
    site.roi.min_height = min_height
    site.layout.side, site.layout.rear = side, rear
    site.method.cell = cell
    site.sampling.margin = margin
    if normal is not None:
        n = np.array(normal)
        site.ground.normal = n / np.linalg.norm(n)
        site.ground.offset = 5.0
    try:
        result = locate(scan.cloud, site)
    except InputError as err:
        assert str(err) and "\n" not in str(err)
        return
    assert isinstance(result, LocateResult)
    assert result.ok == (result.error is None)
    if result.ok:
        assert np.isfinite(result.corners).all() and len(result.sampling_points) == 5
    result.to_json_dict()
