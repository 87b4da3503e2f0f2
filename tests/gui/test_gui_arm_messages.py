"""What the window says about the arm in the operator's language: a plan sent to an older
controller without the DEPTH block (the status line says the depth limits were not sent), the
station requiring the block (a dialog, nothing sent), and the arm link's and motor's errors
said in Chinese from their message ids."""

from __future__ import annotations

import pytest
from guihelpers import fast_station, locate_passed, passing_sim, switch_language

from core.reasons import REASONS
from hardware.arm import depth_block as db
from hardware.protocols import DeviceState
from truckloc_gui.controllers.flow import Step
from truckloc_gui.i18n_zh import ZH_CN_REASONS
from truckloc_gui.session import open_station


@pytest.fixture(scope="module")
def seeded():  # type: ignore[no-untyped-def]
    return passing_sim()


def _older_station_window(window, qtbot, seeded, mode: str):  # type: ignore[no-untyped-def]
    seed, sim = seeded
    station = fast_station(seed=seed)
    station.sim.arm_depth_block = False  # the simulated controller's older register map
    station.arm.depth_block = mode
    open_station(window, station=station)
    locate_passed(window, qtbot, sim.cloud)
    assert window.flow.result.sampling_surface_arm is not None  # the plan has depth limits
    return window


def test_older_controller_plan_done_and_said_in_chinese(
    window, qtbot, seeded, english_after, caplog
):  # type: ignore[no-untyped-def]
    caplog.set_level("WARNING", logger="truckloc_gui")
    w = _older_station_window(window, qtbot, seeded, "auto")
    switch_language(w, qtbot, "zh_CN")
    w.operator.send_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.SENDING, timeout=30_000)
    assert w.flow.step == Step.DONE, w.reporter.history
    assert [s.depth_mm for s in w.arm_ctl.arm.controller.model.sampled] == [None] * len(
        w.flow.result.sampling_points_arm
    )
    chinese = ZH_CN_REASONS[REASONS[db.M_NOT_HELD]]
    assert chinese in w.operator.status_line.text()
    assert "DEPTH block" not in w.operator.status_line.text()
    logged = [r.getMessage() for r in caplog.records if r.name == "truckloc_gui"]
    assert any("depth limits are not sent" in m for m in logged), logged  # the log keeps English


def test_required_depth_block_is_a_dialog_in_chinese(window, qtbot, seeded, english_after):  # type: ignore[no-untyped-def]
    w = _older_station_window(window, qtbot, seeded, "required")
    switch_language(w, qtbot, "zh_CN")
    w.operator.send_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.SENDING, timeout=30_000)
    assert w.flow.step == Step.STOPPED
    assert w.arm_ctl.arm.controller.model.starts == []
    _title, message = w.reporter.history[-1]
    assert ZH_CN_REASONS[REASONS[db.M_REQUIRED]] in message


def test_arm_link_lost_mid_plan_said_in_chinese(window, qtbot, seeded, english_after):  # type: ignore[no-untyped-def]
    seed, sim = seeded
    station = fast_station(seed=seed)
    station.sim.seconds_per_point = 0.5  # slow enough to pull the cable between two points
    open_station(window, station=station)
    locate_passed(window, qtbot, sim.cloud)
    switch_language(window, qtbot, "zh_CN")
    window.operator.send_button.click()
    qtbot.waitUntil(lambda: window.flow.done_count >= 1, timeout=10_000)
    window.arm_ctl.arm.cable.pull()
    qtbot.waitUntil(lambda: window.flow.step != Step.SENDING, timeout=20_000)
    assert window.flow.step == Step.STOPPED
    _title, message = window.reporter.history[-1]
    assert "执行计划" in message and "与机械臂的连接中断" in message, message
    assert "lost the arm link" not in message and "the machine may still be running" not in message
    assert "机械臂控制器：" in message  # the line's own error, quoted inside, said in Chinese too


def test_motor_and_line_errors_said_in_chinese(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    from core.errors import DeviceDisconnected, DeviceError, DeviceTimeout
    from hardware.arm import messages as arm_msg
    from hardware.modbus_line import M_NO_ANSWER
    from hardware.motor import messages as motor_msg

    spinup = DeviceError.of(motor_msg.M_SPINUP, rpm=1.5, timeout=20.0, measured=0.25)
    assert str(spinup) == "motor did not reach 1.5 rpm within 20 s (measured 0.250 rpm)"
    cause = DeviceTimeout.of(M_NO_ANSWER, device="arm controller", timeout=0.5, port="/dev/ttyS1")
    lost = DeviceDisconnected.of(arm_msg.M_LOST_DURING, plan=7, done=2, count=5, err=cause)
    english = str(lost)
    assert english.startswith("lost the arm link during plan 7 after 2 of 5 points (arm contr")
    refused = DeviceError.of(arm_msg.M_REFUSED, plan=3, state="fault", fault=9)
    switch_language(window, qtbot, "zh_CN")
    for err in (spinup, lost, refused):
        window.reporter.report(err, "device")
    qtbot.waitUntil(lambda: len(window.reporter.history) >= 3, timeout=5_000)
    messages = [m for _t, m in window.reporter.history[-3:]]
    assert "电机未能在 20 秒内达到 1.5 rpm（实测 0.250 rpm）" in messages[0]
    assert (
        "执行计划 7 时与机械臂的连接中断，已完成 2 / 5 个点"
        "（机械臂控制器：在 /dev/ttyS1 上 0.5 秒内没有有效应答）" in messages[1]
    )
    assert "机械臂控制器拒绝了计划 3（状态 故障，故障 9）" in messages[2]
    assert str(lost) == english  # the CLI and the log keep the English


def test_scan_stopped_by_the_encoder_said_in_chinese(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    from core.errors import DeviceError
    from core.reasons import Reason
    from hardware.motor import messages as motor_msg

    problems = motor_msg.Problems(
        [
            Reason(motor_msg.M_STALLED, {"moved": 3.0, "seconds": 1.5}),
            Reason(motor_msg.M_NOT_AT_SPEED, {"rpm": 0.5, "expected": 1.5}),
        ]
    )
    err = DeviceError.of(motor_msg.M_SCAN_STOPPED, problems=problems)
    assert str(err) == (
        "scan stopped: motor encoder stalled (moved 3 counts in 1.5 s); "
        "motor not at speed: 0.500 rpm measured, 1.5 rpm set"
    )
    switch_language(window, qtbot, "zh_CN")
    window.reporter.report(err, "device")
    _title, message = window.reporter.history[-1]
    assert (
        "扫描已停止：电机编码器停滞（1.5 秒内只移动了 3 个计数）；"
        "电机转速不对：实测 0.500 rpm，设定 1.5 rpm" in message
    ), message


def test_older_controller_said_at_connect_before_any_send(window, qtbot, seeded):  # type: ignore[no-untyped-def]
    w = _older_station_window(window, qtbot, seeded, "auto")
    assert "Send to arm." in w.operator.status_line.text()
    w.operator.connect_button.click()
    qtbot.waitUntil(lambda: w.arm_ctl.depth_held is False, timeout=15_000)
    line = w.operator.status_line.text()
    assert "older program without depth limits" in line, line  # told before Send
    assert "(no depth limits)" in w.arm_status.text()
    assert "older program" in w.arm_status.toolTip()
    assert w.arm_ctl.arm.controller.model.starts == []  # nothing was sent to learn it


def test_required_depth_block_is_a_mismatch_not_a_device_fault(window, qtbot, seeded):  # type: ignore[no-untyped-def]
    w = _older_station_window(window, qtbot, seeded, "required")
    w.operator.connect_button.click()
    qtbot.waitUntil(lambda: w.arm_ctl.depth_held is False, timeout=15_000)
    assert "Send will be refused" in w.operator.status_line.text()
    w.operator.send_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.SENDING, timeout=30_000)
    title, message = w.reporter.history[-1]
    assert title == "Arm controller does not match the station", title
    assert "not a fault of the arm" in message and 'depth_block = "auto"' in message
    assert "Clear the fault" not in message
    assert "Nothing was sent" in w.operator.status_line.text()
    assert "arm link failed" not in w.operator.status_line.text()
    assert w.arm_ctl.state == DeviceState.CONNECTED  # the link is sound: not a fault lamp


def test_plan_done_line_said_again_after_a_live_switch(window, qtbot, seeded, english_after):  # type: ignore[no-untyped-def]
    w = _older_station_window(window, qtbot, seeded, "auto")
    w.operator.send_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.SENDING, timeout=30_000)
    assert w.flow.step == Step.DONE, w.reporter.history
    assert "depth limits are not sent" in w.operator.status_line.text()
    switch_language(w, qtbot, "zh_CN")  # after the plan: the line is put together again
    line = w.operator.status_line.text()
    assert ZH_CN_REASONS[REASONS[db.M_NOT_HELD]] in line, line
    assert "DEPTH block" not in line and "Press Next truck" not in line
