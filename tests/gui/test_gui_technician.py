"""Technician mode (its sign-in: test_gui_signin.py): ground fit by clicks (accept), arm
transform from clicked marks with per-mark residuals, site save with a backup, settings,
opening a recorded scan."""

from __future__ import annotations

import numpy as np
import pytest
from guihelpers import click_world, ground_and_box

from core.cloud import Cloud
from core.pcd import save_pcd
from core.site import GroundConfig, RoiConfig, Site, load_site
from truckloc_gui.controllers.flow import Step

PATCH = np.array([[-3.0, -5.0, -3.0], [-3.0, 8.0, -3.0], [-1.0, 8.0, -3.0]])
ROI = np.array([[0.0, -4.0, -3.0], [10.0, -4.0, -3.0], [10.0, 4.0, -3.0], [0.0, 4.0, -3.0]])


def _prepare(window):  # type: ignore[no-untyped-def]
    xyz, _ = ground_and_box()
    cloud = Cloud(xyz=xyz)
    window.set_site(
        Site(ground=GroundConfig(patch=PATCH.copy()), roi=RoiConfig(corners=ROI.copy()))
    )
    window.show_cloud(cloud)
    window.flow.set_cloud(cloud)
    window.unlock_technician = lambda: True
    window.toggle_technician()
    window.view.view_top()
    return window


def test_ground_fit_by_clicks_accept(window, qtbot):  # type: ignore[no-untyped-def]
    w = _prepare(window)
    tab = w.technician.ground
    tab.picker.start_button.click()
    targets = np.array(
        [[-3.5, -5.5, -3.0], [-3.5, 9.0, -3.0], [11.0, 9.0, -3.0], [11.0, -5.5, -3.0]]
    )
    for t in targets:
        click_world(qtbot, w.view, t)
    np.testing.assert_allclose(tab.picker.session.picks, targets, atol=1e-5)
    tab.picker.apply_button.click()
    qtbot.waitUntil(lambda: tab.accept_button.isEnabled(), timeout=10_000)
    assert "Tilt 0.00°" in tab.fit_label.text()
    tab.accept_button.click()
    np.testing.assert_allclose(w.site.ground.patch, targets, atol=1e-5)
    assert w.site.ground.normal is not None
    assert abs(abs(w.site.ground.normal[2]) - 1.0) < 1e-6
    assert abs(abs(w.site.ground.offset) - 3.0) < 1e-4


def test_arm_transform_from_clicked_marks(window, qtbot):  # type: ignore[no-untyped-def]
    w = _prepare(window)
    tab = w.technician.arm
    marks = np.array([[-3.0, -5.0, -3.0], [11.0, -5.0, -3.0], [11.0, 8.0, -3.0], [3.0, -2.0, -1.5]])
    tab.picker.start_button.click()
    w.view.view_perspective()
    for m in marks:
        click_world(qtbot, w.view, m)
    np.testing.assert_allclose(tab.picker.session.picks, marks, atol=1e-5)
    tab.picker.apply_button.click()
    a = np.radians(30.0)
    rot = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1.0]])
    truth = np.eye(4)
    truth[:3, :3] = rot
    truth[:3, 3] = [1.0, 2.0, 0.5]
    site_marks = w.to_site(marks)
    arm = site_marks @ rot.T + truth[:3, 3]
    tab.set_arm_coordinates(arm)
    tab.fit_button.click()
    assert tab.fit is not None and tab.fit.rms < 1e-4  # the table holds 0.1 mm
    np.testing.assert_allclose(tab.fit.transform, truth, atol=1e-4)
    # one mistyped mark stands out with the largest residual
    bad = arm.copy()
    bad[2, 0] += 0.25
    tab.set_arm_coordinates(bad)
    tab.fit_button.click()
    assert int(np.argmax(tab.fit.residuals)) == 2
    assert "mark 3" in tab.fit_label.text()
    tab.set_arm_coordinates(arm)
    tab.fit_button.click()
    tab.apply_button.click()
    np.testing.assert_allclose(w.site.arm.transform, truth, atol=1e-4)


def test_site_save_keeps_a_backup(window, tmp_path):  # type: ignore[no-untyped-def]
    w = _prepare(window)
    w.records.sign_in_with("Tess", "2468")  # a save is audited under a technician's name
    path = tmp_path / "site.toml"
    w.save_site(path)
    first = path.read_text()
    w.technician.settings.count.setValue(9)
    w.technician.settings.apply_button.click()  # a changed [sampling] is written at Apply
    assert w.site.sampling.count == 9
    assert load_site(path).sampling.count == 9
    assert (tmp_path / "site.toml.bak").read_text() == first
    assert load_site(tmp_path / "site.toml.bak").sampling.count == 5
    applied = path.read_text()
    w.technician.settings.min_height.setValue(0.3)
    w.technician.settings.apply_button.click()  # the rest waits for a save
    assert path.read_text() == applied
    w.save_site(path)
    assert load_site(path).roi.min_height == 0.3
    assert (tmp_path / "site.toml.bak").read_text() == applied
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_open_and_save_recorded_scan(window, qtbot, tmp_path):  # type: ignore[no-untyped-def]
    xyz, _ = ground_and_box()
    src = tmp_path / "scan.pcd"
    save_pcd(src, Cloud(xyz=xyz, fields={"intensity": np.ones(len(xyz), np.float32)}))
    window.open_scan(src)
    qtbot.waitUntil(lambda: window.flow.step == Step.SCANNED, timeout=10_000)
    assert len(window.flow.cloud) == len(xyz)
    assert window.operator.locate_button.isEnabled()
    out = tmp_path / "copy.pcd"
    job = window.save_scan(out)
    qtbot.waitUntil(job.isFinished, timeout=10_000)
    from core.formats import load_cloud

    assert len(load_cloud(out)) == len(xyz)


def test_bad_scan_file_is_a_message_not_a_traceback(window, qtbot, tmp_path):  # type: ignore[no-untyped-def]
    bad = tmp_path / "broken.pcd"
    bad.write_text("this is not a point cloud\n")
    window.open_scan(bad)
    qtbot.waitUntil(lambda: bool(window.reporter.history), timeout=10_000)
    _, message = window.reporter.history[-1]
    assert "Traceback" not in message and "broken.pcd" in message
    assert window.flow.step == Step.READY


def test_station_save_keeps_a_backup(window, tmp_path):  # type: ignore[no-untyped-def]
    from guihelpers import fast_station

    from hardware.station import load_station
    from truckloc_gui.session import open_station

    open_station(window, station=fast_station())
    path = tmp_path / "station.toml"
    window.save_station(path)
    first = path.read_text()
    window.station.arm.baud = 9600
    window.save_station(path)
    assert load_station(path).arm.baud == 9600
    assert (tmp_path / "station.toml.bak").read_text() == first
    assert window.station_path == path


def test_sampling_pattern_and_the_probes_room_in_settings(window, tmp_path):  # type: ignore[no-untyped-def]
    w = _prepare(window)
    w.records.sign_in_with("Tess", "2468")
    s = w.technician.settings
    s.load()
    s.pattern.setCurrentIndex(s.pattern.findData("grid"))
    s.rows.setValue(4)
    s.columns.setValue(2)
    s.probe_radius.setValue(0.06)
    s.obstacle_clearance.setValue(0.2)
    s.floor_clearance.setValue(0.15)
    s.apply_button.click()
    got = w.site.sampling
    assert (got.pattern, got.rows, got.columns) == ("grid", 4, 2)
    assert (got.probe_radius, got.obstacle_clearance, got.floor_clearance) == (0.06, 0.2, 0.15)
    path = tmp_path / "site.toml"
    w.save_site(path)
    assert load_site(path).sampling == got  # what the window saves the site file reads back
    s.probe_radius.setValue(0.5)  # wider than the margin: the site file would refuse it
    with pytest.raises(ValueError, match="less than the margin"):
        s.edited_site()
    s.probe_radius.setValue(0.05)
    s.rows.setValue(8)
    s.columns.setValue(5)
    with pytest.raises(ValueError, match="at most 32"):
        s.edited_site()
