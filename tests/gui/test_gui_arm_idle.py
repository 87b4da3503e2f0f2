"""The arm controller gone while the window is idle (the simulated controller on the other end of
the real pty pair stopped): the status poll shows "Arm: disconnected" within a few seconds, and
Connect brings it back."""

from __future__ import annotations

import time

from guihelpers import fast_station

from hardware.protocols import DeviceState
from truckloc_gui.session import open_station


def test_arm_gone_while_idle_shows_disconnected(window, qtbot):  # type: ignore[no-untyped-def]
    open_station(window, station=fast_station())
    window.connect_devices()
    qtbot.waitUntil(lambda: window.arm_ctl.state == DeviceState.CONNECTED, timeout=10_000)
    qtbot.wait(2 * window.arm_ctl.idle_poll_ms)  # polls that succeed keep it connected
    assert window.arm_ctl.state == DeviceState.CONNECTED
    arm = window.arm_ctl.arm
    arm.controller.stop()  # the peer goes away; the pty pair stays
    arm.controller = None
    gone = time.monotonic()
    qtbot.waitUntil(lambda: window.arm_ctl.state == DeviceState.DISCONNECTED, timeout=15_000)
    assert time.monotonic() - gone < 8.0
    assert window.arm_status.text().strip() == "Arm: disconnected"
    window.operator.connect_button.click()
    qtbot.waitUntil(lambda: window.arm_ctl.state == DeviceState.CONNECTED, timeout=10_000)
    assert "connected" in window.arm_status.text()
