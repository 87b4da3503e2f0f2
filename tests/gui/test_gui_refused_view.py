"""A refused truck whose outline was found: the outline is drawn, and the result panel gives
what it measures (marked refused, never "-" beside a drawn outline) while Send stays disabled."""

from __future__ import annotations

import copy

import numpy as np

from core.locate import locate
from hardware.sim import make_scene, simulate_scan
from truckloc_gui.controllers.flow import Step


def test_a_refused_outline_shows_its_measures_marked_refused(window, qtbot):  # type: ignore[no-untyped-def]
    w = window
    sim = simulate_scan(make_scene("table1-1", seed=0), density=0.3, seed=0)
    site = copy.deepcopy(sim.site)
    site.method.max_length = 5.0  # the 13 m truck is out of range: refused, outline found
    w.set_site(site)
    w.show_cloud(sim.cloud)
    w.flow.set_cloud(sim.cloud)
    result = locate(sim.cloud, site)
    assert not result.ok and result.length is None and "corners" in result.overlay
    w.flow.go(Step.LOCATING)
    w.locate_ctl.result.emit(result)
    assert w.flow.step == Step.REFUSED
    assert {"outline", "corners"} <= w.view.overlay_names  # c1..c4 as the table names them
    op = w.operator
    c = np.asarray(result.overlay["corners"])
    length, width = np.linalg.norm(c[2] - c[0]), np.linalg.norm(c[1] - c[0])
    assert op.length_label.text() == f"{length:.2f} m (refused)"
    assert op.width_label.text() == f"{width:.2f} m (refused)"
    assert abs(length - sim.truth.length) < 0.3
    assert op.corners_table.item(0, 0).text() == "c1"
    assert not op.send_button.isEnabled()
    w.next_truck()
    assert op.length_label.text() == "-" and op.length_label.styleSheet() == ""
