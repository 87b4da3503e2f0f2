"""Errors become messages (GUI thread and other threads), the Chinese translation loads,
serial ports come from the machine, and a plan can be aborted mid-way."""

from __future__ import annotations

import sys
import threading

from guihelpers import fast_station, locate_passed, passing_sim

from core.errors import DeviceTimeout
from truckloc_gui.controllers.flow import Step
from truckloc_gui.session import open_station


def test_uncaught_errors_become_messages_without_traceback(window, qtbot):  # type: ignore[no-untyped-def]
    window.reporter.install()
    try:
        try:
            raise ZeroDivisionError("division by zero")
        except ZeroDivisionError:
            sys.excepthook(*sys.exc_info())
        t = threading.Thread(target=lambda: (_ for _ in ()).throw(DeviceTimeout("motor silent")))
        t.start()
        t.join()
        qtbot.waitUntil(lambda: len(window.reporter.history) >= 2, timeout=5000)
    finally:
        window.reporter.uninstall()
    (t1, m1), (t2, m2) = window.reporter.history[-2:]
    assert t1 == "Unexpected error" and "ZeroDivisionError" in m1 and "log file" in m1
    assert t2 == "Device not answering" and "motor silent" in m2
    assert all("Traceback" not in m for _, m in window.reporter.history)


def test_simplified_chinese_translation_loads(qapp):  # type: ignore[no-untyped-def]
    from truckloc_gui.i18n import install_translators
    from truckloc_gui.widgets.operator_panel import OperatorPanel

    installed = install_translators(qapp, "zh_CN")
    try:
        assert installed, "resources/i18n/truckloc_zh_CN.qm did not load"
        panel = OperatorPanel()
        assert panel.scan_button.text() == "扫描"
        assert panel.send_button.text() == "发送到机械臂"
        panel.deleteLater()
    finally:
        install_translators(qapp, "en")


def test_ports_from_the_machine_and_reconnect(window):  # type: ignore[no-untyped-def]
    from truckloc_gui.widgets.settings_tab import machine_ports

    open_station(window, station=fast_station())
    tab = window.technician.settings
    items = [tab.arm_port.itemText(i) for i in range(tab.arm_port.count())]
    assert items[0] == "sim" and set(machine_ports()) <= set(items)
    old_arm = window.arm_ctl.arm
    tab.motor_port.setCurrentText("none")
    tab.apply_ports_button.click()
    assert window.station.motor.port == "none"
    assert window.arm_ctl.arm is not old_arm  # the devices were reopened on the new ports
    assert window.site is not None


def test_abort_mid_plan(window, qtbot):  # type: ignore[no-untyped-def]
    seed, sim = passing_sim()
    station = fast_station(seed=seed)
    station.sim.seconds_per_point = 0.5
    open_station(window, station=station)
    locate_passed(window, qtbot, sim.cloud)
    window.operator.send_button.click()
    qtbot.waitUntil(lambda: window.flow.done_count >= 1, timeout=10_000)
    window.operator.abort_button.click()
    qtbot.waitUntil(lambda: window.flow.step != Step.SENDING, timeout=15_000)
    assert window.flow.step == Step.STOPPED
    assert "aborted" in window.operator.status_line.text().lower()
    n = len(window.flow.result.sampling_points_arm)
    assert len(window.arm_ctl.arm.controller.model.sampled) < n
    assert window.operator.next_button.isEnabled() and not window.operator.send_button.isEnabled()


def test_connect_failure_is_a_message_and_leaves_the_flow(window, qtbot, tmp_path):  # type: ignore[no-untyped-def]
    from hardware.protocols import DeviceState

    station = fast_station()
    station.arm.port = str(tmp_path / "no-such-port")
    station.arm.retries = 0
    open_station(window, station=station)
    window.operator.connect_button.click()
    qtbot.waitUntil(lambda: bool(window.reporter.history), timeout=10_000)
    _, message = window.reporter.history[-1]
    assert "Sampling arm" in message and "Traceback" not in message
    assert window.flow.step == Step.READY and window.operator.scan_button.isEnabled()
    qtbot.waitUntil(lambda: window.scan_ctl.state == DeviceState.CONNECTED, timeout=10_000)
    assert "Scanner: connected" in window.scanner_status.text()


def test_closing_a_headless_window_mid_plan_aborts_without_asking(window, qtbot):  # type: ignore[no-untyped-def]
    seed, sim = passing_sim()
    station = fast_station(seed=seed)
    station.sim.seconds_per_point = 0.5
    open_station(window, station=station)
    locate_passed(window, qtbot, sim.cloud)
    window.operator.send_button.click()
    qtbot.waitUntil(lambda: window.flow.done_count >= 1, timeout=10_000)
    assert window.flow.step == Step.SENDING
    model = window.arm_ctl.arm.controller.model
    window.close()  # no modal question: nobody is there to answer it
    assert not window.isVisible()
    assert window.arm_ctl.sending is False
    assert len(model.sampled) < len(window.flow.result.sampling_points_arm)
