"""The history table for the main window: a model paged from the database, so 100,000 runs
open at once, with filters by date, dimensions and outcome, CSV export and "open run"."""

from __future__ import annotations

from collections import OrderedDict
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from PySide6.QtCore import (
    QAbstractTableModel,
    QCoreApplication,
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
    QDoubleSpinBox,
    QFileDialog,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QPushButton,
    QTableView,
    QVBoxLayout,
    QWidget,
)

from core.errors import TruckLocError
from records.database import HistoryDatabase
from records.export import export_csv
from records.history import count_runs, list_runs
from records.runs import DECISIONS, RunFilter, RunSummary
from records.truck_id import normalize_truck_id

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
        "Truck id",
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
        if role == Qt.ItemDataRole.TextAlignmentRole and col in (0, 6, 7, 8):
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
        s.truck_id or "",
        QCoreApplication.translate("HistoryWidget", s.decision),  # as the outcome filter says it
        "-" if s.length is None else f"{s.length:.2f}",
        "-" if s.width is None else f"{s.width:.2f}",
        "" if s.seed is None else str(s.seed),
        QCoreApplication.translate("HistoryModel", "kept") if s.scan_kept else "-",
    )
    return values[col]


def _spin(maximum: float, step: float = 0.1) -> QDoubleSpinBox:
    box = QDoubleSpinBox()
    box.setRange(0.0, maximum)
    box.setDecimals(2)
    box.setSingleStep(step)
    box.setSpecialValueText(QCoreApplication.translate("HistoryWidget", "any"))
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
        self.truck_id = QLineEdit()
        self.truck_id.setPlaceholderText(self.tr("truck id"))
        self.truck_id.setClearButtonEnabled(True)
        self.truck_id.setMaximumWidth(140)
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
            self.truck_id,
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
        self.truck_id.returnPressed.connect(self.apply_filter)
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
        truck = normalize_truck_id(self.truck_id.text())  # InputError before any query
        return RunFilter(
            since=day(self.since) if self.since_check.isChecked() else None,
            until=day(self.until, 1) if self.until_check.isChecked() else None,
            min_length=bound(self.min_length),
            max_length=bound(self.max_length),
            min_width=bound(self.min_width),
            max_width=bound(self.max_width),
            decisions=(outcome,) if outcome else None,
            truck_id=truck,
        )

    def apply_filter(self) -> None:
        try:
            flt = self.current_filter()
            self.model.set_filter(flt)
        except TruckLocError as err:  # a truck id no run can have: say why, keep the table
            self.status.emit(str(err))
            return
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
