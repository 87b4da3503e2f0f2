"""What the operator is told: a bad typed truck id says what to type (not "correct the file"),
a scan that did not open says so on the status line, a message still open is said again on a
language switch, and past runs say every decision in the window's language."""

from __future__ import annotations

from datetime import UTC, datetime

from guihelpers import switch_language
from PySide6.QtWidgets import QMessageBox

from core.errors import DeviceTimeout
from hardware.modbus_line import M_NO_ANSWER
from records.runs import RunSummary
from truckloc_gui.controllers.flow import Step
from truckloc_gui.errors_ui import user_message
from truckloc_gui.i18n_zh import ZH_CN
from truckloc_gui.widgets.history_table import _cell


def test_a_bad_typed_truck_id_says_what_to_type(window):  # type: ignore[no-untyped-def]
    w = window
    w.operator.truck_id_edit.setText("AB;12")
    w.start_scan()
    title, message = w.reporter.history[-1]
    assert title == "Truck id not accepted"
    assert "may not hold ';'" in message
    assert "Type the truck's registration or the ticket number again" in message
    assert "file" not in message
    assert w.flow.step == Step.READY  # nothing started


def test_a_scan_that_does_not_open_says_so(window, qtbot, tmp_path):  # type: ignore[no-untyped-def]
    bad = tmp_path / "text.pcd"
    bad.write_text("this is not a point cloud\n")
    window.open_scan(bad)
    qtbot.waitUntil(lambda: bool(window.reporter.history), timeout=10_000)
    line = window.operator.status_line.text()
    assert "Opening" not in line
    assert line == "text.pcd was not opened. Open another scan, or press Scan."


def test_an_open_message_is_said_again_in_the_new_language(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    w = window
    w.reporter.dialogs = True
    err = DeviceTimeout.of(M_NO_ANSWER, device="arm controller", timeout=0.5, port="/dev/ttyS1")
    w.reporter.report(err, w.tr("Sampling arm"))
    qtbot.waitUntil(lambda: bool(w.reporter.boxes), timeout=5000)
    box = w.reporter.boxes[0][0]
    assert "no valid answer within 0.5 s" in box.text()
    switch_language(w, qtbot, "zh_CN")
    title, message = user_message(err, ZH_CN["Sampling arm"])
    assert (box.windowTitle(), box.text()) == (title, message)
    assert "0.5 秒内没有有效应答" in box.text() and "no valid answer" not in box.text()
    box.close()
    qtbot.waitUntil(lambda: not w.reporter.boxes, timeout=5000)
    assert not [b for b in w.findChildren(QMessageBox) if b.isVisible()]


def test_past_runs_say_located_in_chinese(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    switch_language(window, qtbot, "zh_CN")
    assert window.records.decision_text("located") == ZH_CN["located"]
    run = RunSummary(
        id=3,
        started_at=datetime(2026, 12, 1, tzinfo=UTC),
        station="lane-7",
        operator="op",
        decision="located",
        ok=True,
        length=13.0,
        width=2.5,
        seed=1,
        scan_kept=True,
    )
    assert _cell(run, 5) == ZH_CN["located"]
    assert _cell(run, 9) == ZH_CN["kept"]
