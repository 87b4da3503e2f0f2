"""What the window says about the arm in the operator's language: a plan sent to an older
controller without the DEPTH block (the status line says the depth limits were not sent), the
station requiring the block (a dialog, nothing sent), and the arm link's and motor's errors
said in Chinese from their message ids."""

from __future__ import annotations

import pytest
from guihelpers import fast_station, passing_sim, switch_language

from core.reasons import REASONS
from hardware.arm import depth_block as db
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
    window.show_cloud(sim.cloud)
    window.flow.set_cloud(sim.cloud)
    window.operator.locate_button.click()
    qtbot.waitUntil(lambda: window.flow.step != Step.LOCATING, timeout=60_000)
    assert window.flow.step == Step.PASSED, window.flow.result.error
    assert window.flow.result.sampling_surface_arm is not None  # the plan has depth limits
    return window


def test_older_controller_plan_done_and_said_in_chinese(window, qtbot, seeded, english_after):  # type: ignore[no-untyped-def]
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


def test_required_depth_block_is_a_dialog_in_chinese(window, qtbot, seeded, english_after):  # type: ignore[no-untyped-def]
    w = _older_station_window(window, qtbot, seeded, "required")
    switch_language(w, qtbot, "zh_CN")
    w.operator.send_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.SENDING, timeout=30_000)
    assert w.flow.step == Step.STOPPED
    assert w.arm_ctl.arm.controller.model.starts == []
    _title, message = w.reporter.history[-1]
    assert ZH_CN_REASONS[REASONS[db.M_REQUIRED]] in message
