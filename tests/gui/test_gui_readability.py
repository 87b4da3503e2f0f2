"""Small readability points an operator meets: the truck id's hint readable on the dark field,
and the 5 m ruler reading 0..5 left to right from any side, its digits thinned out (then left
out) as it shrinks on screen rather than piled on one another."""

from __future__ import annotations

import copy

import numpy as np
from guihelpers import passing_sim
from PySide6.QtGui import QPalette

from truckloc_gui.view_style import RULER_DIGITS_PX


def _luminance(color) -> float:  # type: ignore[no-untyped-def]
    def channel(c: float) -> float:
        return c / 12.92 if c <= 0.03928 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (channel(v) for v in (color.redF(), color.greenF(), color.blueF()))
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def _contrast(a, b) -> float:  # type: ignore[no-untyped-def]
    hi, lo = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (hi + 0.05) / (lo + 0.05)


def test_the_truck_id_hint_is_readable(window):  # type: ignore[no-untyped-def]
    edit = window.operator.truck_id_edit
    assert edit.placeholderText()
    pal = edit.palette()
    for group in (QPalette.ColorGroup.Active, QPalette.ColorGroup.Disabled):
        hint = pal.color(group, QPalette.ColorRole.PlaceholderText)
        base = pal.color(group, QPalette.ColorRole.Base)
        assert _contrast(hint, base) >= 4.5, (group, hint.name(), base.name())


def _ruler_ends_on_screen(view):  # type: ignore[no-untyped-def]
    view.render_now()
    ruler = view._ruler[0]
    ren = view.plotter.renderer
    xs = []
    for coord in (ruler.GetPositionCoordinate(), ruler.GetPosition2Coordinate()):
        xs.append(coord.GetComputedDisplayValue(ren)[0])
    return ruler, xs


def test_the_ruler_reads_from_the_left_and_thins_its_digits(window):  # type: ignore[no-untyped-def]
    w = window
    w.resize(1600, 960)
    _seed, sim = passing_sim()
    w.set_site(sim.site)
    w.show_cloud(sim.cloud)
    w.view.view_top()
    ruler, (x0, x1) = _ruler_ends_on_screen(w.view)
    assert x0 < x1 and ruler.GetLabelVisibility()
    assert ruler.GetNumberOfLabels() == (6 if x1 - x0 >= RULER_DIGITS_PX else 2)
    w.view.view_perspective()  # seen from the other side: still 0 on the left
    ruler, (x0, x1) = _ruler_ends_on_screen(w.view)
    assert x0 <= x1
    far = copy.deepcopy(sim.site)
    far.roi.corners = np.asarray(far.roi.corners, dtype=np.float64) + np.array([50.0, 50.0, 0.0])
    w.set_site(far)
    w.view.reset_camera()
    w.view.plotter.camera.zoom(0.3)
    ruler, (x0, x1) = _ruler_ends_on_screen(w.view)
    assert abs(x1 - x0) < 70 and not ruler.GetLabelVisibility()  # the title "5 m" alone
