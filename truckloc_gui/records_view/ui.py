"""What the records add to the main window: a History dock, a Records menu, the verification
banner, a Records tab in technician mode, and site saves that go through the audit trail."""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QEvent, QObject, Qt, Slot
from PySide6.QtGui import QAction
from PySide6.QtWidgets import (
    QDockWidget,
    QHBoxLayout,
    QInputDialog,
    QLabel,
    QPushButton,
    QSizePolicy,
    QToolBar,
    QVBoxLayout,
    QWidget,
)

from core.errors import TruckLocError
from records import (
    Actor,
    HistoryDatabase,
    RunRecord,
)
from truckloc_gui.controllers.flow import Step
from truckloc_gui.controllers.jobs import JobOwner
from truckloc_gui.records_view.location import (
    HistoryLocation,
    history_location,
    operator_name,
    set_operator_name,
)
from truckloc_gui.records_view.past_runs import PastRuns
from truckloc_gui.records_view.recorder import RunRecorder
from truckloc_gui.records_view.technician import TechnicianRecords
from truckloc_gui.records_view.verify import WindowVerificationDialog
from truckloc_gui.widgets.history_table import HistoryWidget
from truckloc_gui.widgets.verification import VerificationBanner

log = logging.getLogger(__name__)


class RecordsUi(TechnicianRecords, PastRuns, QObject):
    """The records side of one MainWindow; ``db`` follows the station file's [records] table."""

    def __init__(self, window: Any) -> None:
        super().__init__(window)
        self.window = window
        self.db: HistoryDatabase | None = None
        self.location: HistoryLocation | None = None
        self.technician: Actor | None = None
        self.shown_run: RunRecord | None = None
        self.verification_dialog: WindowVerificationDialog | None = None
        self.history: HistoryWidget | None = None
        self.banner: VerificationBanner | None = None
        self._failed_location: HistoryLocation | None = None
        self._result_runs: dict[int, int] = {}  # id(result) -> run id
        self.migration_note: Callable[[], str] | None = None  # the one-time word on the old PIN
        self._jobs = JobOwner()
        self._closing = False
        # a window without message boxes (tests, headless) never blocks on the sign-in dialog
        self.interactive = bool(getattr(window.reporter, "dialogs", True))
        self._build_dock()
        self._build_banner()
        self._build_actions()
        self._build_technician_tab()
        self.recorder = RunRecorder(window, self.database, operator_name)
        self.recorder.recorded.connect(self._on_recorded)
        self.recorder.failed.connect(self._on_record_failed)
        window.flow.changed.connect(self._on_step)
        window.tech_action.toggled.connect(self._on_technician_mode)
        window.installEventFilter(self)
        self._hook_window()
        self.sync_database()

    # ---- construction ----
    def _build_dock(self) -> None:
        w = self.window
        self.dock = QDockWidget(self.tr("History"), w)
        self.dock.setObjectName("history")
        body = QWidget()
        self._history_box = QVBoxLayout(body)
        self._history_box.setContentsMargins(4, 4, 4, 4)
        self.unavailable = QLabel()
        self.unavailable.setWordWrap(True)
        self._history_box.addWidget(self.unavailable)
        self.dock.setWidget(body)
        self.dock.setFeatures(
            QDockWidget.DockWidgetFeature.DockWidgetMovable
            | QDockWidget.DockWidgetFeature.DockWidgetClosable
        )
        # The side panels keep their full height; the history sits under the 3-D view.
        w.setCorner(Qt.Corner.BottomRightCorner, Qt.DockWidgetArea.RightDockWidgetArea)
        w.setCorner(Qt.Corner.BottomLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea)
        w.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, self.dock)
        self.dock.hide()
        self.report_button: QPushButton | None = None
        self.verify_button: QPushButton | None = None

    def _history_buttons(self, history: HistoryWidget) -> None:
        """Report and Verify beside the table's own Open and Export buttons."""
        self.report_button = QPushButton(self.tr("Report (PDF)..."))
        self.verify_button = QPushButton(self.tr("Verify with this run..."))
        self.report_button.clicked.connect(self.save_report_dialog)
        self.verify_button.clicked.connect(lambda: self.open_verification(from_history=True))
        lay = history.layout()
        item = lay.itemAt(lay.count() - 1) if lay is not None else None
        row = item.layout() if item is not None else None
        if not isinstance(row, QHBoxLayout):
            row = QHBoxLayout()
            self._history_box.addLayout(row)
        row.addWidget(self.verify_button)
        row.addWidget(self.report_button)
        header = history.view.horizontalHeader()
        for col, width in ((0, 60), (1, 150), (2, 110), (3, 110), (4, 90)):
            header.resizeSection(col, width)

    def _build_banner(self) -> None:
        w = self.window
        self.banner_bar = QToolBar(self.tr("Verification"), w)
        self.banner_bar.setObjectName("verification_banner")
        self.banner_bar.setMovable(False)
        self.banner_bar.setFloatable(False)
        self._banner_box = QWidget()
        self._banner_box.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Preferred)
        lay = QHBoxLayout(self._banner_box)
        lay.setContentsMargins(0, 0, 0, 0)
        self.banner_bar.addWidget(self._banner_box)
        w.addToolBarBreak(Qt.ToolBarArea.TopToolBarArea)
        w.addToolBar(Qt.ToolBarArea.TopToolBarArea, self.banner_bar)
        self.banner_bar.hide()

    def _build_actions(self) -> None:
        w = self.window
        self.history_action = self.dock.toggleViewAction()
        self.history_action.setText(self.tr("History"))
        self.history_action.setShortcut("H")
        self.report_action = QAction(self.tr("Report of the selected run (PDF)..."), w)
        self.report_action.triggered.connect(self.save_report_dialog)
        self.verify_action = QAction(self.tr("Verify against a reference truck..."), w)
        self.verify_action.triggered.connect(lambda: self.open_verification())
        self.verify_action.setEnabled(False)
        self.operator_action = QAction(self.tr("Operator name..."), w)
        self.operator_action.triggered.connect(self.ask_operator_name)
        menu = w.menuBar().addMenu(self.tr("&Records"))
        for a in (self.history_action, self.report_action):
            menu.addAction(a)
        menu.addSeparator()
        menu.addAction(self.verify_action)
        menu.addAction(self.operator_action)
        bar = w.findChild(QToolBar, "main_toolbar")
        if bar is not None:
            bar.addSeparator()
            bar.addAction(self.history_action)

    def _build_technician_tab(self) -> None:
        tab = QWidget()
        lay = QVBoxLayout(tab)
        self.signed_in_label = QLabel()
        self.signed_in_label.setWordWrap(True)
        self.sign_in_button = QPushButton(self.tr("Sign in as another technician..."))
        self.tab_verify_button = QPushButton(self.tr("Verify against a reference truck..."))
        note = QLabel(
            self.tr(
                "Site saves and verifications are recorded with the signed-in technician's "
                "name. Leaving technician mode signs out."
            )
        )
        note.setWordWrap(True)
        for x in (self.signed_in_label, self.sign_in_button, self.tab_verify_button, note):
            lay.addWidget(x)
        lay.addStretch(1)
        self.window.technician.addTab(tab, self.tr("Records"))
        self.sign_in_button.clicked.connect(lambda: self.sign_in(another=True))
        self.window.technician.files.pin_entered.connect(self.change_own_pin)
        self.tab_verify_button.clicked.connect(lambda: self.open_verification())
        self._show_technician()

    def _hook_window(self) -> None:
        """The window calls ``self.save_site`` and ``self.shutdown`` by attribute, so these
        instance attributes route its site saves through the audit trail and its shutdown
        through the recorder."""
        w = self.window
        original_shutdown = w.shutdown

        def shutdown() -> None:
            original_shutdown()
            self.shutdown()

        w.save_site = self.save_site
        w.shutdown = shutdown

    # ---- the history database ----
    def database(self) -> tuple[HistoryDatabase | None, HistoryLocation | None]:
        self.sync_database()
        return self.db, self.location

    def sync_database(self) -> None:
        """Open the history the station file names, when it is not the one open already."""
        w = self.window
        loc = history_location(w.station, w.station_path)
        same = self.location is not None and (loc.url, loc.scan_dir) == (
            self.location.url,
            self.location.scan_dir,
        )
        if self.db is not None and same:
            self.location = loc
            return
        if self.db is None and loc == self._failed_location:
            return
        if self.db is not None:
            self.db.close()
        self.db, self.location, self.technician = None, None, None
        try:
            self.db = HistoryDatabase(loc.url, scan_dir=loc.scan_dir)
        except TruckLocError as err:
            self._failed_location = loc
            self._set_widgets(None)
            self.unavailable.setText(self.tr("History unavailable: %s") % err)
            w.reporter.report(err)
            return
        self.location = loc
        self._failed_location = None
        self._set_widgets(self.db)

    def _set_widgets(self, db: HistoryDatabase | None) -> None:
        if self.history is not None:
            self.history.setParent(None)
            self.history.deleteLater()
            self.history = None
        if self.banner is not None:
            self.banner.setParent(None)
            self.banner.deleteLater()
            self.banner = None
        self.unavailable.setVisible(db is None)
        self.report_action.setEnabled(db is not None)
        if db is None:
            self.banner_bar.hide()
            self._show_technician()
            return
        self.history = HistoryWidget(db)
        self.history.run_opened.connect(self.open_run)
        self.history.status.connect(lambda text: self.window.statusBar().showMessage(text, 8000))
        self._history_box.insertWidget(1, self.history, 1)
        self._history_buttons(self.history)
        self.banner = VerificationBanner(db)
        self._banner_box.layout().addWidget(self.banner)
        self.update_banner()
        self._show_technician()

    def update_banner(self) -> bool:
        """Show the warning strip while a verification is due; returns whether it shows."""
        due = self.banner is not None and self.banner.update_state()
        self.banner_bar.setVisible(due)
        return due

    # ---- following the window ----
    def eventFilter(self, obj: QObject, event: QEvent) -> bool:
        if obj is self.window and event.type() == QEvent.Type.Show:
            self.sync_database()
        return False

    @Slot(object)
    def _on_step(self, _step: Step) -> None:
        self.sync_database()

    @Slot(int)
    def _on_recorded(self, run_id: int) -> None:
        result = self.recorder.last_result
        if result is not None:
            self._result_runs = {id(result): run_id}
        if self._closing:
            return  # no message timers or table resets once the window has shut down
        if self.history is not None:
            self.history.refresh()
        self.update_banner()
        self.window.statusBar().showMessage(
            self.tr("Run %d recorded in the history.") % run_id, 8000
        )

    @Slot(object)
    def _on_record_failed(self, err: BaseException) -> None:
        if self._closing:
            log.error("the run could not be recorded while closing: %s", err)
        else:
            self.window.reporter.report(err)

    @Slot(bool)
    def _on_technician_mode(self, on: bool) -> None:
        if not on:
            self.technician = None
        self._show_technician()

    def _show_technician(self) -> None:
        t = self.technician
        self.signed_in_label.setText(
            self.tr("Signed in: %s") % t.name
            if t is not None
            else self.tr("Not signed in: saving the site asks for your name and PIN.")
        )
        on = self.window.tech_action.isChecked() and self.db is not None
        self.verify_action.setEnabled(on)
        self.tab_verify_button.setEnabled(self.db is not None)
        self.sign_in_button.setEnabled(self.db is not None)

    @Slot()
    def ask_operator_name(self) -> None:
        name, ok = QInputDialog.getText(
            self.window,
            self.tr("Operator"),
            self.tr("Name recorded with each run:"),
            text=operator_name(),
        )
        if ok and name.strip():
            set_operator_name(name)

    # ---- shutdown ----
    def shutdown(self) -> None:
        """Record the truck at hand, wait for every write and report, close the history."""
        self._closing = True
        self.recorder.shutdown()
        self._jobs.shutdown(120_000)
        if self.verification_dialog is not None:
            self.verification_dialog.close()
        if self.db is not None:
            self.db.close()


def attach_records(window: Any) -> RecordsUi:
    """Give ``window`` (a MainWindow) its history, reports, verification and audited saves."""
    existing = getattr(window, "records", None)
    if isinstance(existing, RecordsUi):
        return existing
    ui = RecordsUi(window)
    window.records = ui
    return ui
