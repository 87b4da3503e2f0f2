"""Issue 6 through the window (real MainWindow under Xvfb, simulated station, real arm link):
a located truck lands in the history with the operator's decision and the arm's points; a past
run opens again in the view; PDF from the GUI; verification pass and fail; the banner; audited
site saves; the station file's [records] table."""

from __future__ import annotations

import copy
import os
import sys
import threading
from collections.abc import Iterator
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PySide6.QtCore import QSettings, Qt, QTimer

from records import (
    HistoryDatabase,
    count_runs,
    get_run,
    list_audit,
    list_verifications,
    record_run,
    record_verification,
)
from truckloc_gui.controllers.flow import Step
from truckloc_gui.controllers.jobs import Job
from truckloc_gui.records_view import RecordsUi, attach_records
from truckloc_gui.session import open_station

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "gui"))
from guihelpers import fast_station, passing_sim

ARTIFACTS = Path(__file__).resolve().parents[2] / "artifacts"


@pytest.fixture(autouse=True)
def _isolated(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    """Settings and the default history in a temp folder: never the user's own."""
    QSettings.setPath(QSettings.Format.IniFormat, QSettings.Scope.UserScope, str(tmp_path / "cfg"))
    monkeypatch.setenv("TRUCKLOC_DB", str(tmp_path / "default" / "history.sqlite3"))
    yield


@pytest.fixture(scope="module")
def seeded() -> Any:
    return passing_sim()


@pytest.fixture
def window(qtbot, qapp):  # type: ignore[no-untyped-def]
    """The window the way tests/gui builds it, with the records attached (the lead's line)."""
    from truckloc_gui.app import make_app
    from truckloc_gui.main_window import MainWindow

    make_app()
    threads_before = {t.ident for t in threading.enumerate()}
    w = MainWindow(dialogs=False)
    attach_records(w)
    w.resize(1400, 880)
    w.show()
    qtbot.waitExposed(w)
    yield w
    w.close()
    qapp.processEvents()
    assert Job.running() == [], "a worker thread outlived the test"
    assert [t for t in w.findChildren(QTimer) if t.isActive()] == []
    assert w.view.plotter.render_window is None
    extra = [
        t
        for t in threading.enumerate()
        if t.ident not in threads_before and t.is_alive() and not t.daemon
    ]
    assert extra == [], f"threads outlived the test: {extra}"
    w.deleteLater()
    qapp.processEvents()


def _station(tmp_path: Path, seed: int, **sim: Any) -> Any:
    st = fast_station(seed=seed)
    st.records.url = str(tmp_path / "lane" / "history.sqlite3")
    st.records.station = "lane-7"
    st.arm.timeout, st.arm.link_lost_timeout = 0.5, 5.0  # margin on a busy machine
    for k, v in sim.items():
        setattr(st.sim, k, v)
    return st


def _scan_and_locate(w: Any, qtbot: Any) -> None:
    w.operator.scan_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.SCANNING, timeout=30_000)
    assert w.flow.step == Step.SCANNED, w.reporter.history
    w.operator.locate_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.LOCATING, timeout=60_000)
    assert w.flow.step == Step.PASSED, w.flow.result.error


def _wait_recorded(ui: RecordsUi, qtbot: Any, n: int) -> None:
    qtbot.waitUntil(lambda: ui.db is not None and count_runs(ui.db) >= n, timeout=30_000)
    qtbot.waitUntil(lambda: ui.recorder.last_run_id is not None, timeout=30_000)
    assert ui.window.reporter.history == []


def _sign_in_technician(ui: RecordsUi, name: str = "Tess", pin: str = "2468") -> None:
    assert ui.sign_in_with(name, pin).name == name


def test_sent_truck_is_recorded_opened_again_and_reported(window, qtbot, seeded, tmp_path):  # type: ignore[no-untyped-def]
    w, ui = window, window.records
    open_station(w, station=_station(tmp_path, seeded[0]))
    _scan_and_locate(w, qtbot)
    assert ui.db is not None and ui.db.url.endswith("lane/history.sqlite3")
    result, n_points = w.flow.result, len(w.flow.cloud)
    w.operator.send_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.SENDING, timeout=30_000)
    assert w.flow.step == Step.DONE, w.reporter.history
    _wait_recorded(ui, qtbot, 1)

    run = get_run(ui.db, ui.recorder.last_run_id)
    assert (run.decision, run.station, run.ok) == ("sent", "lane-7", True)
    assert run.length == pytest.approx(result.length, abs=1e-4) and run.seed == result.seed
    n = len(result.sampling_points_arm)
    assert [p.status for p in run.arm_points] == ["sampled"] * n
    assert all(p.reported_at is not None for p in run.arm_points)
    np.testing.assert_allclose([p.xyz for p in run.arm_points], result.sampling_points_arm)
    assert run.scan_path and Path(run.scan_path).parent == tmp_path / "lane" / "scans"
    assert ui.history is not None and ui.history.model.rowCount() == 1
    assert not ui.banner_bar.isHidden()  # never verified: the warning shows

    w.operator.next_button.click()
    assert w.flow.step == Step.READY
    qtbot.wait(200)
    assert count_runs(ui.db) == 1  # a sent truck is recorded once

    # open it again from the history (double-click its row)
    ui.dock.show()
    view = ui.history.view
    qtbot.waitExposed(view)
    qtbot.wait(100)
    rect = view.visualRect(ui.history.model.index(0, 1))
    # Qt 6 item views open on a double-click that follows a press (as a real mouse sends)
    qtbot.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, pos=rect.center())
    qtbot.mouseDClick(view.viewport(), Qt.MouseButton.LeftButton, pos=rect.center())
    qtbot.waitUntil(lambda: w.flow.step == Step.SCANNED, timeout=30_000)
    assert w.reporter.history == []
    assert len(w.flow.cloud) == n_points
    assert {"outline", "safe_zone", "corners", "sampling"} <= w.view.overlay_names
    assert w.operator.verdict.text() == f"Run {run.id}: PASS, sent"
    assert [w.operator.points_table.item(i, w.operator.STATUS_COLUMN).text() for i in range(n)] == [
        "sampled"
    ] * n
    assert str(run.id) in w.operator.status_line.text()

    # the per-run report, rendered off the UI thread
    from pypdf import PdfReader

    out = tmp_path / "run.pdf"
    job = ui.save_report(run.id, out)
    assert job is not None
    qtbot.waitUntil(lambda: job.isFinished(), timeout=60_000)
    pdf = PdfReader(str(out))
    text = "\n".join(page.extract_text() for page in pdf.pages)  # quality may run onto page 2
    assert f"Run {run.id}" in text and "sampled" in text
    assert len(pdf.pages[0].images) >= 1 or "/XObject" in str(pdf.pages[0]["/Resources"])


def test_truck_id_typed_before_scan_lands_in_the_history(window, qtbot, qapp, seeded, tmp_path):  # type: ignore[no-untyped-def]
    """The operator (or a barcode reader: the code, then Enter) types the truck's id; a bad
    one stops Scan with its message; the run, the History dock and the report keep it."""
    from pypdf import PdfReader
    from PySide6.QtWidgets import QApplication

    from truckloc_gui.i18n import current_language, install_translators

    w, ui = window, window.records
    open_station(w, station=_station(tmp_path, seeded[0]))
    op = w.operator
    op.truck_id_edit.setFocus()
    qtbot.keyClicks(op.truck_id_edit, "AB;12")
    assert op.truck_id_message.isVisible() and "';'" in op.truck_id_message.text()
    qtbot.keyClick(op.truck_id_edit, Qt.Key.Key_Return)
    assert w.focusWidget() is op.truck_id_edit  # a bad id keeps the focus where it is
    op.scan_button.click()
    assert w.flow.step == Step.READY and len(w.reporter.history) == 1
    assert "only letters" in w.reporter.history[0][1]
    w.reporter.history.clear()

    op.truck_id_edit.clear()
    op.truck_id_edit.insert("京")  # as an input method commits it (QTest types ASCII only)
    qtbot.keyClicks(op.truck_id_edit, "a 12345")
    assert op.truck_id_message.isHidden()
    qtbot.keyClick(op.truck_id_edit, Qt.Key.Key_Return)  # Enter moves on to Scan
    assert w.focusWidget() is op.scan_button
    _scan_and_locate(w, qtbot)
    op.send_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.SENDING, timeout=30_000)
    assert w.flow.step == Step.DONE, w.reporter.history
    _wait_recorded(ui, qtbot, 1)
    run = get_run(ui.db, ui.recorder.last_run_id)
    assert (run.truck_id, run.decision) == ("京A 12345", "sent")
    assert ui.history is not None
    model = ui.history.model
    assert model.data(model.index(0, 4)) == "京A 12345"
    ui.history.truck_id.setText("京A 12345")
    ui.history.apply_filter()
    assert model.rowCount() == 1

    op.next_button.click()  # the next truck starts with an empty, focused field
    assert op.truck_id_edit.text() == "" and w.focusWidget() is op.truck_id_edit
    assert w.flow.truck_id is None

    # the report in the window's language (Chinese here)
    app = QApplication.instance()
    before = current_language()
    install_translators(app, "zh_CN")
    try:
        out = tmp_path / "run.pdf"
        job = ui.save_report(run.id, out)
        assert job is not None
        qtbot.waitUntil(lambda: job.isFinished(), timeout=60_000)
    finally:
        install_translators(app, before)
    text = PdfReader(str(out)).pages[0].extract_text()
    assert "粮食车辆扦样记录" in text and "京A 12345" in text and "已扦样" in text
    assert "lane-7" in text and "未校验" in text  # this station was never verified


def test_abort_mid_plan_is_recorded_as_aborted(window, qtbot, seeded, tmp_path):  # type: ignore[no-untyped-def]
    w, ui = window, window.records
    open_station(w, station=_station(tmp_path, seeded[0], seconds_per_point=0.6))
    _scan_and_locate(w, qtbot)
    w.operator.send_button.click()
    qtbot.waitUntil(lambda: w.flow.done_count >= 1, timeout=30_000)
    w.operator.abort_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.SENDING, timeout=30_000)
    _wait_recorded(ui, qtbot, 1)
    run = get_run(ui.db, ui.recorder.last_run_id)
    statuses = [p.status for p in run.arm_points]
    assert run.decision == "aborted" and run.arm_state == 4
    assert statuses[0] == "sampled" and statuses[-1] == "aborted"


def test_refused_by_operator_and_verification_pass_fail_banner(window, qtbot, seeded, tmp_path):  # type: ignore[no-untyped-def]
    from hardware.sim import write_outputs

    w, ui = window, window.records
    sim = seeded[1]
    files = write_outputs(sim, tmp_path / "sim")
    site = copy.deepcopy(sim.site)
    site.arm.transform = np.eye(4)
    w.set_site(site)
    w.open_scan(files["scan"])
    qtbot.waitUntil(lambda: w.flow.step == Step.SCANNED, timeout=30_000)
    w.operator.locate_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.LOCATING, timeout=60_000)
    assert w.flow.step == Step.PASSED
    length, width = w.flow.result.length, w.flow.result.width
    assert ui.update_banner()  # never verified

    # verification from the truck just located: tape within 5 cm passes
    _sign_in_technician(ui)
    dialog = ui.open_verification()
    assert dialog is not None and dialog.record_button.isEnabled()
    dialog.reference.setText("ZJ-A 12345")
    dialog.tape_length.setValue(length + 0.05)
    dialog.tape_width.setValue(width - 0.03)
    assert "PASS" in dialog.result_label.text()
    dialog.record_button.click()
    v = list_verifications(ui.db)[0]
    assert v.passed and v.technician == "Tess" and v.deviation == pytest.approx(0.05, abs=1e-3)
    assert not ui.update_banner() and ui.banner_bar.isHidden()

    # the operator moves on without sending: refused, scan kept
    w.operator.next_button.click()
    _wait_recorded(ui, qtbot, 1)
    run = get_run(ui.db, ui.recorder.last_run_id)
    assert run.decision == "refused" and run.arm_points == []
    assert run.scan_path and Path(run.scan_path).is_file()

    # the recorded run against a tape 15 cm off: fails, and the banner stays hidden (a pass
    # within the interval still stands)
    ui.history.view.selectRow(0)
    dialog = ui.open_verification()
    assert dialog is not None and dialog.run_id.value() == run.id
    dialog.measure_button.click()
    dialog.reference.setText("ZJ-A 12345")
    dialog.tape_length.setValue(length + 0.15)
    dialog.tape_width.setValue(width)
    assert "FAIL" in dialog.result_label.text()
    dialog.record_button.click()
    v = list_verifications(ui.db)[0]
    assert not v.passed and v.run_id == run.id and v.deviation == pytest.approx(0.15, abs=1e-3)


def test_banner_when_stale_and_screenshot(qtbot, qapp, tmp_path, seeded, monkeypatch):  # type: ignore[no-untyped-def]
    from core.locate import locate
    from hardware.sim import write_outputs
    from truckloc_gui.app import make_app
    from truckloc_gui.main_window import MainWindow

    sim = seeded[1]
    files = write_outputs(sim, tmp_path / "sim")
    result = locate(sim.cloud, sim.site)
    db_path = tmp_path / "stale" / "history.sqlite3"
    monkeypatch.setenv("TRUCKLOC_DB", str(db_path))
    db = HistoryDatabase(db_path)
    db.set_technician_pin("Tess", "2468")
    tech = db.authenticate("Tess", "2468")
    now = datetime.now(UTC)
    t0 = now - timedelta(days=200)  # older than the six-month interval
    record_verification(
        db, tech, reference="R1", tape_length=result.length, tape_width=result.width,
        measured_length=result.length, measured_width=result.width, at=t0,
    )  # fmt: skip
    for i, decision in enumerate(("sent", "refused", "sent", "aborted")):
        record_run(
            db, result, station="lane-1", site_text="x", decision=decision,
            operator=("Ann", "Bo")[i % 2], started_at=now - timedelta(days=20 * (3 - i)),
            scan_path=files["scan"] if i == 3 else None,
        )  # fmt: skip
    db.close()

    make_app()
    w = MainWindow(dialogs=False)
    ui = attach_records(w)
    w.resize(1400, 880)
    w.show()
    qtbot.waitExposed(w)
    try:
        assert ui.update_banner() and not ui.banner_bar.isHidden()
        assert "due since" in ui.banner.text()
        ui.dock.show()
        assert ui.history.model.rowCount() == 4
        w.set_site(copy.deepcopy(sim.site))
        ui.history.view.selectRow(0)
        ui.history.open_button.click()
        qtbot.waitUntil(lambda: w.flow.step == Step.SCANNED, timeout=30_000)
        assert len(w.flow.cloud) == len(sim.cloud) and "outline" in w.view.overlay_names
        assert "aborted" in w.operator.status_line.text()
        qtbot.wait(300)
        w.view.render_now()
        ARTIFACTS.mkdir(exist_ok=True)
        assert w.grab().save(str(ARTIFACTS / "records_history.png"))
    finally:
        w.close()
        qapp.processEvents()
        w.deleteLater()
        qapp.processEvents()
    assert Job.running() == []


def test_truck_the_method_refuses_is_recorded_as_failed(window, qtbot, seeded, tmp_path):  # type: ignore[no-untyped-def]
    from core.cloud import Cloud
    from core.locate import level

    w, ui = window, window.records
    sim = seeded[1]
    levelling, _ = level(sim.cloud, sim.site)
    keep = levelling.to_site(sim.cloud.xyz.astype(np.float64))[:, 2] < 0.5  # panels cut off
    cloud = Cloud(xyz=sim.cloud.xyz[keep], fields={k: v[keep] for k, v in sim.cloud.fields.items()})
    w.set_site(copy.deepcopy(sim.site))
    w.show_cloud(cloud)
    w.flow.set_cloud(cloud)
    w.operator.locate_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.LOCATING, timeout=60_000)
    assert w.flow.step == Step.REFUSED
    _wait_recorded(ui, qtbot, 1)
    run = get_run(ui.db, ui.recorder.last_run_id)
    assert (run.decision, run.ok, run.error) == ("refused", False, w.flow.result.error)
    assert run.scan_path and Path(run.scan_path).parent == tmp_path / "default" / "scans"
    from core.formats import load_cloud

    assert len(load_cloud(run.scan_path)) == len(cloud)  # the cloud in memory, saved as PCD
    w.operator.next_button.click()
    qtbot.wait(200)
    assert count_runs(ui.db) == 1


def test_site_save_goes_through_the_audit_trail(window, qtbot, seeded, tmp_path):  # type: ignore[no-untyped-def]
    from core.site import load_site, save_site

    w, ui = window, window.records
    path = tmp_path / "site.toml"
    save_site(seeded[1].site, path)
    w.load_site(path)
    w.tech_action.setChecked(True)  # technician mode, as toggle_technician leaves it
    ui.interactive = True  # this window has no message boxes; the sign-in dialog is tested here

    def sign_in_first(name: str, pin: str, repeat: str) -> None:
        d = ui.sign_in_dialog
        assert d is not None and d.first
        d.name.setText(name)
        d.pin.setText(pin)
        d.repeat.setText(repeat)
        d.sign_in()

    changed = copy.deepcopy(w.site)
    changed.sampling.count = 7
    w.technician.site_edited.emit(changed)
    QTimer.singleShot(100, lambda: sign_in_first("Tess", "2468", "2468"))
    w.technician.files.save_site_button.click()
    assert ui.technician is not None and ui.technician.name == "Tess"
    assert load_site(path).sampling.count == 7 and path.with_name("site.toml.bak").is_file()
    entries = [e for e in list_audit(ui.db) if e.action == "site-change"]
    assert [(e.key, e.old, e.new, e.who) for e in entries] == [("sampling.count", 5, 7, "Tess")]

    # leaving technician mode signs out; a save without signing in does not happen
    w.tech_action.setChecked(False)
    assert ui.technician is None
    again = copy.deepcopy(w.site)
    again.sampling.count = 9
    w.technician.site_edited.emit(again)
    QTimer.singleShot(100, lambda: ui.sign_in_dialog.reject())
    w.technician.files.save_site_button.click()
    assert load_site(path).sampling.count == 7
    assert len([e for e in list_audit(ui.db) if e.action == "site-change"]) == 1

    # a window without message boxes (headless) does not block on the dialog: it says why
    ui.interactive = False
    w.save_site(path)
    assert load_site(path).sampling.count == 7
    assert "Site not saved" in w.statusBar().currentMessage()


PG_URL = os.environ.get("TRUCKLOC_TEST_PG_URL")


@pytest.mark.skipif(not PG_URL, reason="TRUCKLOC_TEST_PG_URL not set (scripts/start-postgres.sh)")
def test_window_records_into_postgresql(window, qtbot, seeded, tmp_path):  # type: ignore[no-untyped-def]
    import sqlalchemy as sa

    from hardware.sim import write_outputs
    from records import schema

    engine = sa.create_engine(PG_URL)
    schema.metadata.drop_all(engine)
    engine.dispose()
    w, ui = window, window.records
    st = _station(tmp_path, seeded[0])
    st.records.url, st.records.scan_dir = PG_URL, str(tmp_path / "pg-scans")
    open_station(w, station=st)
    files = write_outputs(seeded[1], tmp_path / "sim")
    w.set_site(copy.deepcopy(seeded[1].site))
    w.open_scan(files["scan"])
    qtbot.waitUntil(lambda: w.flow.step == Step.SCANNED, timeout=30_000)
    assert ui.db is not None and not ui.db.is_sqlite
    w.operator.locate_button.click()
    qtbot.waitUntil(lambda: w.flow.step != Step.LOCATING, timeout=60_000)
    w.operator.next_button.click()
    _wait_recorded(ui, qtbot, 1)
    run = get_run(ui.db, ui.recorder.last_run_id)
    assert run.decision == "refused" and run.station == "lane-7"
    assert Path(run.scan_path).parent == tmp_path / "pg-scans"
    assert ui.history.model.rowCount() == 1
    ui.open_run(run.id)
    qtbot.waitUntil(
        lambda: w.flow.step == Step.SCANNED and w.flow.cloud is not None, timeout=30_000
    )
    assert str(run.id) in w.operator.status_line.text()
