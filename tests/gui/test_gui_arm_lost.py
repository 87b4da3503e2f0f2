"""The arm link lost mid-plan in a real window (the simulated arm's pty cable pulled after the
first point): the wait is counted on the status line, then the panel says the truck is not fully
sampled, the dialog leads with checking the machine, and Connect, not Next truck, is the next
action; Connect brings the arm back."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from guihelpers import fast_station, locate_passed, passing_sim, switch_language

from hardware.protocols import DeviceState
from truckloc_gui.controllers.flow import Step
from truckloc_gui.session import open_station
from truckloc_gui.widgets.operator_panel import PRIMARY_STYLE

STATUS_COLUMN = 3


@pytest.fixture(scope="module")
def seeded():  # type: ignore[no-untyped-def]
    return passing_sim()


def test_arm_lost_mid_plan_leads_to_the_machine_and_connect(window, qtbot, seeded, english_after):  # type: ignore[no-untyped-def]
    seed, sim = seeded
    station = fast_station(seed=seed)
    station.sim.seconds_per_point = 0.5  # slow enough to pull the cable between two points
    station.arm.link_lost_timeout = 3.0
    open_station(window, station=station)
    locate_passed(window, qtbot, sim.cloud)
    count = len(window.flow.result.sampling_points_arm)
    window.operator.send_button.click()
    qtbot.waitUntil(lambda: window.flow.done_count >= 1, timeout=10_000)
    window.arm_ctl.arm.cable.pull()
    status = window.operator.status_line
    qtbot.waitUntil(lambda: "Arm link lost after" in status.text(), timeout=5_000)
    assert window.flow.step == Step.SENDING
    assert "waiting up to 3 s" in status.text() and "keep clear" in status.text()
    qtbot.waitUntil(lambda: window.flow.step != Step.SENDING, timeout=20_000)
    done = window.flow.done_count
    assert 1 <= done < count
    assert window.flow.step == Step.STOPPED and window.flow.primary() == "connect"
    op = window.operator
    assert op.connect_button.styleSheet() == PRIMARY_STYLE
    assert op.next_button.styleSheet() == ""
    assert "PASS" not in op.verdict.text()
    assert f"NOT FULLY SAMPLED: the arm link was lost after {done} of {count}" in op.verdict.text()
    column = [op.points_table.item(i, STATUS_COLUMN).text() for i in range(count)]
    assert column == ["sampled"] * done + ["not sampled (link lost)"] * (count - done)
    assert op.arm_progress.text() == f"plan cut after {done} of {count} points"
    assert f"Plan cut after {done} of {count} points" in status.text()
    title, message = window.reporter.history[-1]
    assert title == "Arm link lost during sampling"
    assert message.startswith("Check the machine first: it may still be running the plan")
    head, details = message.split("\n\nDetails: ")
    assert "Connect" in head and "lost the arm link during plan" in details
    shots = os.environ.get("TRUCKLOC_SHOTS")
    if shots:
        window.grab().save(str(Path(shots) / "arm_lost_mid_plan.png"))
    switch_language(window, qtbot, "zh_CN")  # the cut is said again, not the PASS banner
    assert f"未完成扦样：机械臂连接在 {done} / {count} 个点后中断" == op.verdict.text()
    assert op.points_table.item(count - 1, STATUS_COLUMN).text() == "未扦样（连接中断）"
    switch_language(window, qtbot, "en")
    op.connect_button.click()
    qtbot.waitUntil(lambda: window.arm_ctl.state == DeviceState.CONNECTED, timeout=10_000)
    assert "Arm connected again" in status.text() and window.flow.primary() == "next"
    assert window.flow.allowed("locate")
