"""The operator panel at the station's 1600 x 960: a nine-point plan's sampling table shows every
row without scrolling the panel (the corner coordinates fold away; the view draws the corners)."""

from __future__ import annotations

import copy

import numpy as np
from guihelpers import passing_sim

from core.locate import locate
from truckloc_gui.controllers.flow import Step


def test_nine_sampling_rows_fit_without_scrolling_the_panel(window, qtbot):  # type: ignore[no-untyped-def]
    w = window
    w.resize(1600, 960)
    _seed, sim = passing_sim()
    site = copy.deepcopy(sim.site)
    site.sampling.pattern, site.sampling.count, site.sampling.seed = "stratified", 9, 11
    w.set_site(site)
    w.show_cloud(sim.cloud)
    w.flow.set_cloud(sim.cloud)
    result = locate(sim.cloud, site)
    assert result.ok and len(result.sampling_points) == 9
    w.flow.go(Step.LOCATING)
    w.locate_ctl.result.emit(result)
    qtbot.waitUntil(lambda: w.operator.points_table.rowCount() == 9, timeout=5000)
    qtbot.wait(200)  # the layout settles
    table = w.operator.points_table
    shown = [
        r
        for r in range(9)
        if table.rowViewportPosition(r) + table.rowHeight(r) <= table.viewport().height()
    ]
    assert shown == list(range(9))
    scroll = w.operator.parent().parent()
    assert scroll.verticalScrollBar().maximum() == 0, "the operator panel scrolls"
    assert not w.operator.corners_table.isVisible()
    w.operator.corners_button.click()  # the corners are one click away
    assert w.operator.corners_table.isVisible()
    assert w.operator.corners_table.item(0, 0).text() == "c1"


def test_the_top_view_after_locate_closes_in_on_the_compartment(window, qtbot):  # type: ignore[no-untyped-def]
    """The numbered points of a short truck lay over one another at the parking area's scale
    (VTK's placer then dropped P3 and P5): the review view frames the located outline."""
    from truckloc_gui.widgets.result_figures import measured_outline

    w = window
    w.resize(1600, 960)
    _seed, sim = passing_sim()
    w.set_site(sim.site)
    w.show_cloud(sim.cloud)
    w.flow.set_cloud(sim.cloud)
    w.view.view_top()
    home_scale = w.view.plotter.camera.parallel_scale
    result = locate(sim.cloud, sim.site)
    w.flow.go(Step.LOCATING)
    w.locate_ctl.result.emit(result)
    corners = measured_outline(result)[0]
    half_extent = 0.5 * float(np.ptp(corners[:, :2], axis=0).max())
    scale = w.view.plotter.camera.parallel_scale
    assert scale < home_scale
    assert half_extent < scale <= half_extent + 4.0  # the outline, 1.5 m round it, the ruler
