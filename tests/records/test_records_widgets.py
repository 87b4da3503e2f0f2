"""The history table, its filters and export, and the verification dialog, in real windows."""

from __future__ import annotations

import csv
from datetime import UTC, datetime, timedelta
from pathlib import Path

import pytest
import sqlalchemy as sa
from PySide6.QtCore import QItemSelectionModel, Qt
from PySide6.QtWidgets import QDialog, QDialogButtonBox
from recordsdata import make_result

from records import (
    Actor,
    PermissionDeniedError,
    list_verifications,
    record_run,
    schema,
)
from records.database import HistoryDatabase
from truckloc_gui.widgets.history_table import PAGE_SIZE, HistoryWidget
from truckloc_gui.widgets.signin import TechnicianSignInDialog
from truckloc_gui.widgets.verification import VerificationBanner, VerificationDialog

N_RUNS = 1000


def _bulk_runs(db: HistoryDatabase, n: int, start: datetime) -> None:
    """Insert many runs at once through record_run's own table (record_run is tested elsewhere)."""
    record_run(
        db,
        make_result(),
        station="lane",
        site_text="s",
        decision="sent",
        operator="x",
        started_at=start - timedelta(days=400),
    )
    with db.begin() as conn:
        h = conn.execute(sa.select(schema.site_versions.c.hash)).scalar_one()
        conn.execute(
            sa.insert(schema.runs),
            [
                {
                    "started_at": start + timedelta(minutes=i),
                    "recorded_at": start,
                    "station": "lane",
                    "site_hash": h,
                    "ok": True,
                    "length": 10.0 + (i % 50) * 0.1,
                    "width": 2.5,
                    "seed": str(i),
                    "result_json": "{}",
                    "decision": DECS[i % 3],
                    "operator": f"op{i}",
                    "truck_id": f"TK{i % 7}",
                    "arm_points_expected": 0,
                    "scan_pruned": False,
                }
                for i in range(n)
            ],
        )


DECS = ("sent", "refused", "aborted")


@pytest.fixture
def history(sqlite_db: HistoryDatabase, qtbot) -> HistoryWidget:
    _bulk_runs(sqlite_db, N_RUNS, datetime.now(UTC) - timedelta(days=5))
    w = HistoryWidget(sqlite_db)
    qtbot.addWidget(w)
    w.resize(1000, 500)
    w.show()
    qtbot.waitExposed(w)
    return w


def test_table_pages_lazily_and_shows_newest_first(history: HistoryWidget) -> None:
    m = history.model
    assert m.rowCount() == N_RUNS + 1
    assert len(m._pages) <= 2  # only what the view displayed was fetched
    assert m.data(m.index(0, 3)) == f"op{N_RUNS - 1}"
    assert m.data(m.index(N_RUNS, 3)) == "x"  # the oldest, last row
    assert m.data(m.index(N_RUNS - PAGE_SIZE, 0)) is not None
    assert "1001 run" in history.count_label.text()
    assert m.headerData(6, Qt.Orientation.Horizontal) == ("Length (m)")


def test_filters_by_outcome_dimensions_and_date(history: HistoryWidget) -> None:
    history.outcome.setCurrentIndex(history.outcome.findData("refused"))
    assert history.model.rowCount() == N_RUNS // 3
    assert {history.model.data(history.model.index(r, 5)) for r in range(20)} == {"refused"}
    history.min_length.setValue(14.5)
    history.apply_filter()
    assert history.model.rowCount() == sum(
        1 for i in range(N_RUNS) if i % 3 == 1 and 10.0 + (i % 50) * 0.1 >= 14.5 - 1e-9
    )
    history.outcome.setCurrentIndex(0)
    history.min_length.setValue(0.0)  # "any"
    history.since_check.setChecked(True)
    history.since.setDate(history.since.date().currentDate().addDays(-30))
    history.apply_filter()
    assert history.model.rowCount() == N_RUNS  # the one old run is left out


def test_filter_by_truck_id_and_a_bad_one(history: HistoryWidget, qtbot) -> None:
    history.truck_id.setText(" tk3 ")  # typed loosely: matched as the history stores it
    qtbot.keyClick(history.truck_id, Qt.Key.Key_Return)
    m = history.model
    assert m.rowCount() == sum(1 for i in range(N_RUNS) if i % 7 == 3)
    assert {m.data(m.index(r, 4)) for r in range(10)} == {"TK3"}
    assert m.headerData(4, Qt.Orientation.Horizontal) == "Truck id"
    before = m.rowCount()
    history.truck_id.setText("TK3;drop")
    with qtbot.waitSignal(history.status) as status:
        history.apply_filter()
    assert "';'" in status.args[0] and "only letters, digits" in status.args[0]
    assert m.rowCount() == before  # the table keeps what it showed


def test_export_selected_and_open_run(history: HistoryWidget, qtbot, tmp_path: Path) -> None:
    sel = history.view.selectionModel()

    for row in (0, 2, 5):
        sel.select(
            history.model.index(row, 0),
            QItemSelectionModel.SelectionFlag.Select | QItemSelectionModel.SelectionFlag.Rows,
        )
    ids = history.selected_run_ids()
    assert len(ids) == 3
    out = tmp_path / "sel.csv"
    with qtbot.waitSignal(history.status) as status:
        assert history.export_selected(out) == 3
    assert "3 run" in status.args[0]
    assert [int(r["id"]) for r in csv.DictReader(out.open())] == ids
    rect = history.view.visualRect(history.model.index(2, 1))
    qtbot.mouseClick(history.view.viewport(), Qt.MouseButton.LeftButton, pos=rect.center())
    with qtbot.waitSignal(history.run_opened, timeout=2000) as opened:
        qtbot.mouseDClick(history.view.viewport(), Qt.MouseButton.LeftButton, pos=rect.center())
    assert opened.args == [history.model.run_id(2)]


def test_verification_dialog_pass_then_banner_hides(sqlite_db: HistoryDatabase, qtbot) -> None:
    sqlite_db.set_technician_pin("Tech", "2468")
    tech = sqlite_db.authenticate("Tech", "2468")
    run_id = record_run(
        sqlite_db,
        make_result(12.93, 2.57),
        station="l",
        site_text="s",
        decision="refused",
        operator="Tech",
    )
    banner = VerificationBanner(sqlite_db)
    qtbot.addWidget(banner)
    assert banner.update_state() and "never been verified" in banner.text()
    dlg = VerificationDialog(sqlite_db, tech)
    qtbot.addWidget(dlg)
    dlg.show()
    dlg.reference.setText("TR-77")
    dlg.tape_length.setValue(12.96)
    dlg.tape_width.setValue(2.55)
    dlg.run_id.setValue(run_id)
    qtbot.mouseClick(dlg.measure_button, Qt.MouseButton.LeftButton)
    assert "PASS" in dlg.result_label.text() and dlg.record_button.isEnabled()
    assert dlg.result_label.text().startswith("3.0 cm")
    with qtbot.waitSignal(dlg.verified) as got:
        dlg.record_button.click()
    v = got.args[0]
    assert v.passed and v.run_id == run_id and v.technician == "Tech"
    assert not dlg.isVisible()
    assert not banner.update_state()
    assert banner.update_state(datetime.now(UTC) + timedelta(days=200))
    assert "Verification due since" in banner.text()


def test_verification_dialog_fail_and_errors(sqlite_db: HistoryDatabase, qtbot) -> None:
    sqlite_db.set_technician_pin("Tech", "2468")
    tech = sqlite_db.authenticate("Tech", "2468")
    with pytest.raises(PermissionDeniedError):
        VerificationDialog(sqlite_db, Actor.operator("Olga"))
    run_id = record_run(
        sqlite_db,
        make_result(13.2, 2.55),
        station="l",
        site_text="s",
        decision="refused",
        operator="Tech",
    )
    dlg = VerificationDialog(sqlite_db, tech)
    qtbot.addWidget(dlg)
    dlg.run_id.setValue(run_id + 5)
    dlg.measure()
    assert "no run" in dlg.error_label.text() and not dlg.record_button.isEnabled()
    dlg.run_id.setValue(run_id)
    dlg.tape_length.setValue(12.96)
    dlg.tape_width.setValue(2.55)
    dlg.measure()
    assert "FAIL" in dlg.result_label.text()
    assert dlg.record() is None and "reference truck" in dlg.error_label.text()
    dlg.reference.setText("TR-77")
    v = dlg.record()
    assert v is not None and not v.passed and v.deviation == pytest.approx(0.24)
    assert [x.passed for x in list_verifications(sqlite_db)] == [False]


def test_sign_in_creates_the_first_technician_then_checks_pins(
    sqlite_db: HistoryDatabase, qtbot
) -> None:
    first = TechnicianSignInDialog(sqlite_db)
    qtbot.addWidget(first)
    assert first.first
    first.name.setText("Tech")
    first.pin.setText("2468")
    first.repeat.setText("2469")
    assert first.sign_in() is None and "differ" in first.error_label.text()
    first.repeat.setText("2468")
    actor = first.sign_in()
    assert actor is not None and sqlite_db.is_technician(actor)
    again = TechnicianSignInDialog(sqlite_db)
    qtbot.addWidget(again)
    assert not again.first
    again.name.setText("Tech")
    again.pin.setText("1111")
    again.buttons.button(QDialogButtonBox.StandardButton.Ok).click()
    assert again.actor is None and "wrong technician name or PIN" in again.error_label.text()
    assert again.pin.text() == ""
    again.pin.setText("2468")
    again.buttons.button(QDialogButtonBox.StandardButton.Ok).click()
    assert sqlite_db.is_technician(again.actor) and again.result() == QDialog.DialogCode.Accepted
