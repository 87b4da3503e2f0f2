"""ROI and ground picks by real mouse clicks on the rendered view; undo, drag, cancel, apply."""

from __future__ import annotations

import numpy as np
from guihelpers import click_world, ground_and_box
from PySide6.QtCore import QPoint, Qt

from core.cloud import Cloud
from core.site import GroundConfig, RoiConfig, Site

ROI = np.array([[0.0, -4.0, -3.0], [10.0, -4.0, -3.0], [10.0, 4.0, -3.0], [0.0, 4.0, -3.0]])
OLD_ROI = ROI + np.array([0.5, 0.5, 0.0])


def _window_with_cloud(window):  # type: ignore[no-untyped-def]
    xyz, _ = ground_and_box()
    cloud = Cloud(xyz=xyz, fields={"intensity": np.ones(len(xyz), np.float32)})
    site = Site(
        ground=GroundConfig(patch=np.array([[-3, -5, -3], [-3, 8, -3], [-1, 8, -3.0]])),
        roi=RoiConfig(corners=OLD_ROI.copy()),
    )
    window.set_site(site)
    window.show_cloud(cloud)
    window.flow.set_cloud(cloud)
    window.unlock_technician = lambda: True
    window.toggle_technician()
    assert window.tech_dock.isVisible()
    window.view.view_top()
    window.view.render_now()
    return window


def test_roi_four_clicks_undo_drag_apply(window, qtbot):  # type: ignore[no-untyped-def]
    w = _window_with_cloud(window)
    picker = w.technician.roi_picker
    picker.start_button.click()
    for corner in ROI:
        click_world(qtbot, w.view, corner)
    np.testing.assert_allclose(picker.session.picks, ROI, atol=1e-5)
    assert picker.apply_button.isEnabled()
    # a fifth click is ignored: an ROI has four corners
    click_world(qtbot, w.view, np.array([5.0, 0.0, -3.0]))
    assert len(picker.session) == 4
    picker.undo_button.click()
    assert len(picker.session) == 3 and not picker.apply_button.isEnabled()
    click_world(qtbot, w.view, ROI[3])
    # drag corner 2 (index 1) to a new place on the ground
    view = w.view
    xy, _ = view.project(ROI[1:2])
    start = QPoint(round(xy[0, 0]), round(xy[0, 1]))
    target = np.array([10.5, -4.5, -3.0])
    txy, _ = view.project(target[None])
    end = QPoint(round(txy[0, 0]), round(txy[0, 1]))
    qtbot.mousePress(view.plotter, Qt.MouseButton.LeftButton, pos=start)
    qtbot.mouseMove(view.plotter, pos=end)
    qtbot.mouseRelease(view.plotter, Qt.MouseButton.LeftButton, pos=end)
    np.testing.assert_allclose(picker.session.picks[1], target, atol=1e-5)
    picker.apply_button.click()
    expected = ROI.copy()
    expected[1] = target
    np.testing.assert_allclose(w.site.roi.corners, expected, atol=1e-5)
    assert picker.session is None and w.view.pick_mode is None


def test_roi_cancel_restores(window, qtbot):  # type: ignore[no-untyped-def]
    w = _window_with_cloud(window)
    picker = w.technician.roi_picker
    picker.start_button.click()
    for corner in ROI[:3]:
        click_world(qtbot, w.view, corner)
    assert len(picker.session) == 3
    picker.cancel_button.click()
    np.testing.assert_allclose(w.site.roi.corners, OLD_ROI)
    assert picker.session is None
    # with no session open, a click picks nothing and changes nothing
    click_world(qtbot, w.view, ROI[0])
    np.testing.assert_allclose(w.site.roi.corners, OLD_ROI)


def test_ground_patch_clicks_in_perspective(window, qtbot):  # type: ignore[no-untyped-def]
    w = _window_with_cloud(window)
    w.view.view_perspective()
    picker = w.technician.ground.picker
    picker.start_button.click()
    targets = np.array(
        [[-3.0, -5.0, -3.0], [-3.0, 8.0, -3.0], [11.0, 8.0, -3.0], [11.0, -5.0, -3.0]]
    )
    for t in targets:
        click_world(qtbot, w.view, t)
    picks = picker.session.picks
    assert len(picks) == 4
    assert np.max(np.linalg.norm(picks - targets, axis=1)) < 0.15


def test_click_picks_the_visible_surface_not_a_point_behind_it(window, qtbot):  # type: ignore[no-untyped-def]
    w = _window_with_cloud(window)
    w.view.view_perspective()
    w.view.render_now()
    picker = w.technician.roi_picker
    picker.start_button.click()
    cam = np.array(w.view.plotter.renderer.GetActiveCamera().GetPosition())
    front = np.array([3.0, -2.0, -1.5])  # on the box's face
    ray = front - cam
    hidden = cam + ray * ((-3.0 - cam[2]) / ray[2])  # where the same ray meets the ground
    hidden = np.round(hidden / 0.1) * 0.1
    hidden[2] = -3.0
    assert hidden[1] < -2.0  # behind the face, as seen from the camera
    xy, _ = w.view.project(np.vstack([front, hidden]))
    assert np.linalg.norm(xy[0] - xy[1]) < 5.0  # both under the cursor
    click_world(qtbot, w.view, hidden)
    assert len(picker.session) == 1
    assert abs(picker.session.picks[0, 1] - (-2.0)) < 1e-5  # the box face, not the ground
