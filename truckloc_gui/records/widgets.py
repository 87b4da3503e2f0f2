"""Qt views of the records for the main window: the history table (paged from the database, so
100,000 runs open at once), its filters and CSV export, the verification dialog and the banner
that warns when the station is due for its verification."""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from PySide6.QtCore import (
    QAbstractTableModel,
    QDate,
    QModelIndex,
    QPersistentModelIndex,
    Qt,
    Signal,
)
from PySide6.QtWidgets import (
    QAbstractItemView,
    QCheckBox,
    QComboBox,
    QDateEdit,
    QDialog,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QPushButton,
    QRadioButton,
    QSpinBox,
    QTableView,
    QVBoxLayout,
    QWidget,
)

from core.errors import TruckLocError
from truckloc_gui.records.database import HistoryDatabase
from truckloc_gui.records.export import export_csv
from truckloc_gui.records.history import count_runs, get_run, list_runs
from truckloc_gui.records.pins import Actor
from truckloc_gui.records.runs import DECISIONS, RunFilter, RunSummary
from truckloc_gui.records.verification import (
    Verification,
    measure_scan,
    needs_verification,
    record_verification,
    verification_due,
)

PAGE_SIZE = 200
PAGES_CACHED = 64
_Index = QModelIndex | QPersistentModelIndex


class HistoryModel(QAbstractTableModel):
    """Runs newest first; rows are fetched a page at a time, only when the view shows them."""

    COLUMNS = (
        "Run",
        "Time (UTC)",
        "Station",
        "Operator",
        "Decision",
        "Length (m)",
        "Width (m)",
        "Seed",
        "Scan",
    )

    def __init__(
        self, db: HistoryDatabase, flt: RunFilter | None = None, parent: Any = None
    ) -> None:
        super().__init__(parent)
        self._db = db
        self._filter = flt
        self._pages: OrderedDict[int, list[RunSummary]] = OrderedDict()
        self._count = count_runs(db, flt)

    @property
    def run_filter(self) -> RunFilter | None:
        return self._filter

    def set_filter(self, flt: RunFilter | None) -> None:
        self.beginResetModel()
        self._filter = flt
        self.refresh_data()
        self.endResetModel()

    def refresh(self) -> None:
        """Re-read the history (after a new run was recorded)."""
        self.beginResetModel()
        self.refresh_data()
        self.endResetModel()

    def refresh_data(self) -> None:
        self._pages.clear()
        self._count = count_runs(self._db, self._filter)

    def rowCount(self, parent: _Index = QModelIndex()) -> int:  # noqa: B008
        return 0 if parent.isValid() else self._count

    def columnCount(self, parent: _Index = QModelIndex()) -> int:  # noqa: B008
        return 0 if parent.isValid() else len(self.COLUMNS)

    def summary(self, row: int) -> RunSummary | None:
        """The run shown in ``row``, fetching its page on first use."""
        if not 0 <= row < self._count:
            return None
        page_no, offset = divmod(row, PAGE_SIZE)
        page = self._pages.get(page_no)
        if page is None:
            page = list_runs(self._db, self._filter, offset=page_no * PAGE_SIZE, limit=PAGE_SIZE)
            self._pages[page_no] = page
            while len(self._pages) > PAGES_CACHED:
                self._pages.popitem(last=False)
        else:
            self._pages.move_to_end(page_no)
        return page[offset] if offset < len(page) else None

    def run_id(self, row: int) -> int | None:
        s = self.summary(row)
        return None if s is None else s.id

    def data(self, index: _Index, role: int = Qt.ItemDataRole.DisplayRole) -> Any:
        if not index.isValid():
            return None
        s = self.summary(index.row())
        if s is None:
            return None
        col = index.column()
        if role == Qt.ItemDataRole.DisplayRole:
            return _cell(s, col)
        if role == Qt.ItemDataRole.TextAlignmentRole and col in (0, 5, 6, 7):
            return int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        if role == Qt.ItemDataRole.UserRole:
            return s.id
        return None

    def headerData(
        self, section: int, orientation: Qt.Orientation, role: int = Qt.ItemDataRole.DisplayRole
    ) -> Any:
        if role == Qt.ItemDataRole.DisplayRole and orientation == Qt.Orientation.Horizontal:
            return self.tr(self.COLUMNS[section])
        return None


def _cell(s: RunSummary, col: int) -> str:
    values = (
        str(s.id),
        f"{s.started_at:%Y-%m-%d %H:%M:%S}",
        s.station,
        s.operator,
        s.decision,
        "-" if s.length is None else f"{s.length:.2f}",
        "-" if s.width is None else f"{s.width:.2f}",
        "" if s.seed is None else str(s.seed),
        "kept" if s.scan_kept else "-",
    )
    return values[col]


def _spin(maximum: float, step: float = 0.1) -> QDoubleSpinBox:
    box = QDoubleSpinBox()
    box.setRange(0.0, maximum)
    box.setDecimals(2)
    box.setSingleStep(step)
    box.setSpecialValueText("any")
    return box


class HistoryWidget(QWidget):
    """The history table with its filters; emits ``run_opened(run_id)`` to show a past run."""

    run_opened = Signal(int)
    status = Signal(str)

    def __init__(self, db: HistoryDatabase, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._db = db
        self.since_check, self.since = QCheckBox(self.tr("From")), QDateEdit()
        self.until_check, self.until = QCheckBox(self.tr("To")), QDateEdit()
        today = QDate.currentDate()
        for edit, day in ((self.since, today.addMonths(-1)), (self.until, today)):
            edit.setCalendarPopup(True)
            edit.setDate(day)
            edit.setDisplayFormat("yyyy-MM-dd")
        self.min_length, self.max_length = _spin(30.0), _spin(30.0)
        self.min_width, self.max_width = _spin(5.0), _spin(5.0)
        self.outcome = QComboBox()
        self.outcome.addItem(self.tr("any outcome"), None)
        for d in DECISIONS:
            self.outcome.addItem(self.tr(d), d)
        self.apply_button = QPushButton(self.tr("Filter"))
        self.export_button = QPushButton(self.tr("Export selected to CSV…"))
        self.open_button = QPushButton(self.tr("Open run"))
        self.count_label = QLabel()

        self.model = HistoryModel(db, parent=self)
        self.view = QTableView()
        self.view.setModel(self.model)
        self.view.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.view.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        self.view.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.view.verticalHeader().setVisible(False)
        self.view.verticalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Fixed)
        self.view.verticalHeader().setDefaultSectionSize(22)
        self.view.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Interactive)
        self.view.horizontalHeader().setStretchLastSection(True)

        filters = QHBoxLayout()
        for w in (
            self.since_check,
            self.since,
            self.until_check,
            self.until,
            QLabel(self.tr("Length")),
            self.min_length,
            QLabel("–"),
            self.max_length,
            QLabel(self.tr("Width")),
            self.min_width,
            QLabel("–"),
            self.max_width,
            self.outcome,
            self.apply_button,
        ):
            filters.addWidget(w)
        filters.addStretch(1)
        actions = QHBoxLayout()
        actions.addWidget(self.count_label)
        actions.addStretch(1)
        actions.addWidget(self.open_button)
        actions.addWidget(self.export_button)
        layout = QVBoxLayout(self)
        layout.addLayout(filters)
        layout.addWidget(self.view, 1)
        layout.addLayout(actions)

        self.apply_button.clicked.connect(self.apply_filter)
        self.outcome.currentIndexChanged.connect(self.apply_filter)
        self.export_button.clicked.connect(self._ask_export)
        self.open_button.clicked.connect(self.open_current)
        self.view.doubleClicked.connect(lambda index: self._open_row(index.row()))
        self._update_count()

    def current_filter(self) -> RunFilter:
        """The filter the controls describe (dates are local days)."""

        def day(edit: QDateEdit, plus: int = 0) -> datetime:
            d = edit.date().addDays(plus)
            return datetime(d.year(), d.month(), d.day()).astimezone().astimezone(UTC)

        def bound(box: QDoubleSpinBox) -> float | None:
            return None if box.value() == box.minimum() else float(box.value())

        outcome = self.outcome.currentData()
        return RunFilter(
            since=day(self.since) if self.since_check.isChecked() else None,
            until=day(self.until, 1) if self.until_check.isChecked() else None,
            min_length=bound(self.min_length),
            max_length=bound(self.max_length),
            min_width=bound(self.min_width),
            max_width=bound(self.max_width),
            decisions=(outcome,) if outcome else None,
        )

    def apply_filter(self) -> None:
        self.model.set_filter(self.current_filter())
        self._update_count()

    def refresh(self) -> None:
        self.model.refresh()
        self._update_count()

    def _update_count(self) -> None:
        self.count_label.setText(self.tr("%n run(s)", "", self.model.rowCount()))

    def selected_run_ids(self) -> list[int]:
        rows = sorted({i.row() for i in self.view.selectionModel().selectedRows()})
        return [rid for rid in (self.model.run_id(r) for r in rows) if rid is not None]

    def export_selected(self, path: str | Path) -> int:
        """Write the selected runs to a CSV file; returns how many."""
        ids = self.selected_run_ids()
        if not ids:
            self.status.emit(self.tr("Select the runs to export first."))
            return 0
        try:
            n = export_csv(self._db, ids, path)
        except TruckLocError as err:
            self.status.emit(str(err))
            return 0
        self.status.emit(self.tr("%n run(s) exported to ", "", n) + str(path))
        return n

    def _ask_export(self) -> None:
        path, _ = QFileDialog.getSaveFileName(
            self, self.tr("Export runs"), "runs.csv", self.tr("CSV files (*.csv)")
        )
        if path:
            self.export_selected(path)

    def open_current(self) -> None:
        index = self.view.currentIndex()
        if index.isValid():
            self._open_row(index.row())

    def _open_row(self, row: int) -> None:
        rid = self.model.run_id(row)
        if rid is not None:
            self.run_opened.emit(rid)


class VerificationBanner(QLabel):
    """A warning line for the main window, visible only while a verification is due."""

    def __init__(self, db: HistoryDatabase, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._db = db
        self.setStyleSheet("background: #fff3cd; color: #664d03; padding: 4px;")
        self.setWordWrap(True)
        self.update_state()

    def update_state(self, now: datetime | None = None) -> bool:
        """Show or hide the warning for ``now``; returns whether it is shown."""
        now = now or datetime.now(UTC)
        due = needs_verification(self._db, now)
        if due:
            when = verification_due(self._db, now)
            self.setText(
                self.tr("The station has never been verified against a reference truck.")
                if when is None
                else self.tr("Verification due since ")
                + f"{when:%Y-%m-%d}"
                + self.tr(": measure a reference truck in technician mode.")
            )
        self.setVisible(due)
        return due


Measure = Callable[[Path, Path], tuple[float, float]]


class VerificationDialog(QDialog):
    """Technician mode: tape-measured reference truck against a recorded run or a scan."""

    verified = Signal(object)  # Verification

    def __init__(
        self,
        db: HistoryDatabase,
        technician: Actor,
        *,
        measure: Measure = measure_scan,
        parent: QWidget | None = None,
    ) -> None:
        db.require_technician(technician, "verify the station")
        super().__init__(parent)
        self.setWindowTitle(self.tr("Verify against a reference truck"))
        self._db, self._tech, self._measure = db, technician, measure
        self._measured: tuple[float, float] | None = None
        self._run_id: int | None = None
        self.reference = QLineEdit()
        self.reference.setPlaceholderText(self.tr("plate or fleet number"))
        self.tape_length, self.tape_width = QDoubleSpinBox(), QDoubleSpinBox()
        for box, top in ((self.tape_length, 30.0), (self.tape_width, 5.0)):
            box.setRange(0.0, top)
            box.setDecimals(3)
            box.setSuffix(" m")
        self.limit = QDoubleSpinBox()
        self.limit.setRange(0.1, 100.0)
        self.limit.setDecimals(1)
        self.limit.setSuffix(" cm")
        self.limit.setValue(db.settings().verification_limit_m * 100)
        self.use_run, self.use_scan = (
            QRadioButton(self.tr("Recorded run")),
            QRadioButton(self.tr("Scan file")),
        )
        self.use_run.setChecked(True)
        self.run_id = QSpinBox()
        self.run_id.setRange(1, 2**31 - 1)
        self.scan_path, self.site_path = QLineEdit(), QLineEdit()
        self.measure_button = QPushButton(self.tr("Measure"))
        self.measured_label = QLabel("–")
        self.result_label = QLabel("")
        self.error_label = QLabel("")
        self.error_label.setStyleSheet("color: #b00020;")
        self.record_button = QPushButton(self.tr("Record verification"))
        self.record_button.setEnabled(False)

        form = QFormLayout()
        form.addRow(self.tr("Technician"), QLabel(technician.name))
        form.addRow(self.tr("Reference truck"), self.reference)
        form.addRow(self.tr("Tape length"), self.tape_length)
        form.addRow(self.tr("Tape width"), self.tape_width)
        form.addRow(self.tr("Limit"), self.limit)
        form.addRow(self.use_run, self.run_id)
        form.addRow(self.use_scan, self.scan_path)
        form.addRow(self.tr("Site file"), self.site_path)
        form.addRow(self.measure_button, self.measured_label)
        form.addRow(self.tr("Result"), self.result_label)
        layout = QVBoxLayout(self)
        layout.addLayout(form)
        layout.addWidget(self.error_label)
        buttons = QHBoxLayout()
        cancel = QPushButton(self.tr("Cancel"))
        buttons.addStretch(1)
        buttons.addWidget(cancel)
        buttons.addWidget(self.record_button)
        layout.addLayout(buttons)

        self.measure_button.clicked.connect(self.measure)
        self.record_button.clicked.connect(self.record)
        cancel.clicked.connect(self.reject)
        for box in (self.tape_length, self.tape_width, self.limit):
            box.valueChanged.connect(self._show_result)

    def measure(self) -> None:
        """Take the measured dimensions from the chosen run or by locating the chosen scan."""
        self.error_label.clear()
        self._measured, self._run_id = None, None
        try:
            if self.use_run.isChecked():
                run = get_run(self._db, self.run_id.value())
                if run.length is None or run.width is None:
                    raise TruckLocError(self.tr("that run did not localize the truck"))
                self._measured, self._run_id = (run.length, run.width), run.id
            else:
                self._measured = self._measure(
                    Path(self.scan_path.text().strip()), Path(self.site_path.text().strip())
                )
        except (TruckLocError, OSError) as err:
            self.error_label.setText(str(err))
        self._show_result()

    def _show_result(self) -> None:
        if self._measured is None:
            self.measured_label.setText("–")
            self.result_label.clear()
            self.record_button.setEnabled(False)
            return
        ml, mw = self._measured
        self.measured_label.setText(f"{ml:.3f} m × {mw:.3f} m")
        dev = max(abs(ml - self.tape_length.value()), abs(mw - self.tape_width.value()))
        passed = dev <= self.limit.value() / 100
        self.result_label.setText(
            f"{dev * 100:.1f} cm  " + (self.tr("PASS") if passed else self.tr("FAIL"))
        )
        self.record_button.setEnabled(True)

    def record(self) -> Verification | None:
        """Record the verification; the dialog closes on success."""
        if self._measured is None:
            return None
        try:
            v = record_verification(
                self._db,
                self._tech,
                reference=self.reference.text(),
                tape_length=self.tape_length.value(),
                tape_width=self.tape_width.value(),
                measured_length=self._measured[0],
                measured_width=self._measured[1],
                limit=self.limit.value() / 100,
                run_id=self._run_id,
                scan_path=self.scan_path.text().strip() if self.use_scan.isChecked() else None,
            )
        except TruckLocError as err:
            self.error_label.setText(str(err))
            return None
        self.verified.emit(v)
        self.accept()
        return v
