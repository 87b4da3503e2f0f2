"""Signing a technician in with a name and PIN checked against the history's salted hashes, so
calibration and history changes carry a name in the audit trail."""

from __future__ import annotations

from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QLabel,
    QLineEdit,
    QVBoxLayout,
    QWidget,
)

from core.errors import TruckLocError
from records.database import HistoryDatabase
from records.pins import Actor


class TechnicianSignInDialog(QDialog):
    """Name + PIN; ``actor`` holds the signed-in technician after ``accept``.

    With no technician in the history yet, the dialog creates the first one (PIN asked twice).
    ``note`` is said above the fields (the one-time word on the window's old PIN).
    """

    def __init__(
        self, db: HistoryDatabase, parent: QWidget | None = None, *, note: str = ""
    ) -> None:
        super().__init__(parent)
        self._db = db
        self.actor: Actor | None = None
        self.first = not db.has_technician()
        self.setWindowTitle(self.tr("Technician sign-in"))
        self.name = QLineEdit()
        self.pin = QLineEdit()
        self.pin.setEchoMode(QLineEdit.EchoMode.Password)
        self.repeat = QLineEdit()
        self.repeat.setEchoMode(QLineEdit.EchoMode.Password)
        self.error_label = QLabel("")
        self.error_label.setStyleSheet("color: #b00020;")
        form = QFormLayout()
        if note:  # said once: how technician mode opens now
            self.note = QLabel(note)
            self.note.setWordWrap(True)
            form.addRow(self.note)
        if self.first:
            form.addRow(QLabel(self.tr("No technician yet: create the first one.")))
        form.addRow(self.tr("Name"), self.name)
        form.addRow(self.tr("PIN"), self.pin)
        if self.first:
            form.addRow(self.tr("PIN again"), self.repeat)
        self.buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        layout = QVBoxLayout(self)
        layout.addLayout(form)
        layout.addWidget(self.error_label)
        layout.addWidget(self.buttons)
        self.buttons.accepted.connect(self.sign_in)
        self.buttons.rejected.connect(self.reject)

    def sign_in(self) -> Actor | None:
        """Check the PIN (creating the first technician if needed); closes on success."""
        try:
            if self.first:
                if self.pin.text() != self.repeat.text():
                    self.error_label.setText(self.tr("The two PINs differ."))
                    return None
                self._db.set_technician_pin(self.name.text(), self.pin.text())
            self.actor = self._db.authenticate(self.name.text(), self.pin.text())
        except TruckLocError as err:
            self.error_label.setText(str(err))
            self.pin.clear()
            return None
        self.accept()
        return self.actor
