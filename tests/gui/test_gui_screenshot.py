"""A screenshot of the main window after a located truck, saved under artifacts/ for a person
to look at (and checked here to show the overlays and the PASS banner)."""

from __future__ import annotations

import copy

import numpy as np
from guihelpers import ARTIFACTS, locate_passed, passing_sim
from PySide6.QtGui import QImage


def test_screenshot_after_located_truck(window, qtbot):  # type: ignore[no-untyped-def]
    _, sim = passing_sim(density=0.3)
    site = copy.deepcopy(sim.site)
    site.arm.transform = np.eye(4)
    window.set_site(site)
    locate_passed(window, qtbot, sim.cloud)
    window.view.render_now()
    ARTIFACTS.mkdir(exist_ok=True)
    path = ARTIFACTS / "gui_located.png"
    assert window.grab().save(str(path))
    img = QImage(str(path))
    assert img.width() >= 1200 and img.height() >= 800
    # the 3-D view is drawn (not a black or empty GL frame): many distinct colours in it
    view = window.view.plotter.grabFramebuffer()
    colours = {
        view.pixel(x, y) for x in range(0, view.width(), 7) for y in range(0, view.height(), 7)
    }
    assert len(colours) > 200
    assert "PASS" in window.operator.verdict.text()
