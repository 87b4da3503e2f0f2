"""Technician mode's verification dialog and the banner that warns the operator when the
station is due for its verification against a reference truck."""

from __future__ import annotations

from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path

from PySide6.QtCore import (
    Signal,
)
from PySide6.QtWidgets import (
    QDialog,
    QDoubleSpinBox,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QRadioButton,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from core.errors import TruckLocError
from records.database import HistoryDatabase
from records.history import get_run
from records.pins import Actor
from records.verification import (
    Verification,
    measure_scan,
    needs_verification,
    record_verification,
    verification_due,
)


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
