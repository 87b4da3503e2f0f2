"""The operator's whole flow through the window's buttons on the simulated station (its
scanner, and the real arm link to the simulated controller over a pty pair): to the last
sampled point; the refuse path; devices that drop mid-scan and mid-plan."""

from __future__ import annotations

import copy

import numpy as np
import pytest
from guihelpers import dropping_scanner, fast_station, passing_sim

from hardware.protocols import DeviceState
from truckloc_gui.controllers.arm import RefusedPlanError
from truckloc_gui.controllers.flow import Step
from truckloc_gui.session import open_station


@pytest.fixture(scope="module")
def seeded():  # type: ignore[no-untyped-def]
    return passing_sim()


@pytest.fixture
def sim(seeded):  # type: ignore[no-untyped-def]
    return seeded[1]


@pytest.fixture
def station_window(window, seeded):  # type: ignore[no-untyped-def]
    open_station(window, station=fast_station(seed=seeded[0]))
    return window


def _scan(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    op = window.operator
    assert op.scan_button.isEnabled() and not op.send_button.isEnabled()
    op.scan_button.click()
    assert window.flow.step == Step.SCANNING and op.abort_button.isEnabled()
    qtbot.waitUntil(lambda: window.view.live_points > 0, timeout=10_000)
    qtbot.waitUntil(lambda: window.flow.step != Step.SCANNING, timeout=30_000)


def _locate(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.operator.locate_button.click()
    assert window.flow.step == Step.LOCATING
    qtbot.waitUntil(lambda: window.flow.step != Step.LOCATING, timeout=60_000)


def test_scan_locate_send_to_last_point(station_window, qtbot, sim):  # type: ignore[no-untyped-def]
    w = station_window
    _scan(w, qtbot)
    assert w.flow.step == Step.SCANNED, w.reporter.history
    assert len(w.flow.cloud) == len(sim.cloud)
    assert w.flow.cloud.metadata["coverage"]
    assert w.operator.scan_progress.value() == 1000
    _locate(w, qtbot)
    result = w.flow.result
    assert w.flow.step == Step.PASSED, result.error
    assert "PASS" in w.operator.verdict.text()
    assert {"outline", "safe_zone", "corners", "sampling"} <= w.view.overlay_names
    # the very same pipeline as the command line: the same cloud and site give the same result
    from core.locate import locate

    again = locate(w.flow.cloud, w.site)
    np.testing.assert_allclose(again.corners, result.corners)
    assert w.operator.send_button.isEnabled()
    w.operator.send_button.click()
    assert w.flow.step == Step.SENDING
    qtbot.waitUntil(lambda: w.flow.step != Step.SENDING, timeout=30_000)
    assert w.flow.step == Step.DONE, w.reporter.history
    n = len(result.sampling_points_arm)
    assert w.flow.done_count == n
    sampled = w.arm_ctl.arm.controller.model.sampled
    sent_mm = np.round(np.asarray(result.sampling_points_arm) * 1000.0).astype(int)
    assert [tuple(p.mm) for p in sampled] == [tuple(r) for r in sent_mm]
    table = w.operator.points_table
    assert [table.item(i, w.operator.STATUS_COLUMN).text() for i in range(n)] == ["sampled"] * n
    w.operator.next_button.click()
    assert w.flow.step == Step.READY and w.flow.cloud is None
    assert w.operator.scan_button.isEnabled()


def test_refused_result_cannot_be_sent(station_window, qtbot, sim):  # type: ignore[no-untyped-def]
    w = station_window
    site = copy.deepcopy(w.site)
    site.method.max_length = 5.0  # the 13 m truck is now out of range: refused
    w.set_site(site)
    w.show_cloud(sim.cloud)
    w.flow.set_cloud(sim.cloud)
    _locate(w, qtbot)
    assert w.flow.step == Step.REFUSED
    result = w.flow.result
    assert not result.ok and result.error
    assert "REFUSED" in w.operator.verdict.text() and result.error in w.operator.verdict.text()
    assert not w.operator.send_button.isEnabled()
    with pytest.raises(RefusedPlanError):
        w.send_to_arm()
    with pytest.raises(RefusedPlanError):
        w.arm_ctl.send(result)
    assert w.arm_ctl.arm.controller is None or w.arm_ctl.arm.controller.model.starts == []


def test_scanner_disconnects_mid_scan(station_window, qtbot):  # type: ignore[no-untyped-def]
    w = station_window
    w.set_devices(dropping_scanner(w.station, after=60), w.arm_ctl.arm)
    _scan(w, qtbot)
    assert w.flow.step == Step.STOPPED
    assert w.scan_ctl.state == DeviceState.DISCONNECTED
    assert "Scanner: disconnected" in w.scanner_status.text()
    title, message = w.reporter.history[-1]
    assert title == "Device disconnected" and "cable" in message.lower()
    assert "Traceback" not in message
    assert w.operator.next_button.isEnabled() and w.operator.scan_button.isEnabled()
    assert not w.operator.send_button.isEnabled()


def test_scan_abort(station_window, qtbot):  # type: ignore[no-untyped-def]
    w = station_window
    w.operator.scan_button.click()
    qtbot.waitUntil(lambda: w.view.live_points > 0, timeout=10_000)
    w.operator.abort_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.SCANNING, timeout=10_000)
    assert w.flow.step == Step.STOPPED and w.flow.cloud is None


def test_arm_disconnects_mid_plan(window, qtbot, seeded, sim):  # type: ignore[no-untyped-def]
    w = window
    station = fast_station(seed=seeded[0])
    station.sim.seconds_per_point = 0.5  # slow enough to pull the cable between two points
    open_station(w, station=station)
    w.show_cloud(sim.cloud)
    w.flow.set_cloud(sim.cloud)
    _locate(w, qtbot)
    assert w.flow.step == Step.PASSED, w.flow.result.error
    w.operator.send_button.click()
    qtbot.waitUntil(lambda: w.flow.done_count >= 1, timeout=10_000)
    w.arm_ctl.arm.cable.pull()
    qtbot.waitUntil(lambda: w.flow.step != Step.SENDING, timeout=20_000)
    assert w.flow.step == Step.STOPPED
    _, message = w.reporter.history[-1]
    assert "Traceback" not in message
    assert w.arm_ctl.state in (DeviceState.DISCONNECTED, DeviceState.FAULT)
    assert w.operator.next_button.isEnabled() and not w.operator.send_button.isEnabled()
