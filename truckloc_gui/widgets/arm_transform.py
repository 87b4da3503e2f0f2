"""The arm transform tab: reference marks picked in the cloud and the arm's coordinates of the
same marks, fitted rigidly (core.rigid) with each mark's residual so a bad entry stands out."""

from __future__ import annotations

from typing import Any

import numpy as np
from PySide6.QtCore import Qt, Signal, Slot
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QAbstractItemView,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from core.rigid import RigidFit, kabsch_fit
from truckloc_gui.view3d import CloudView
from truckloc_gui.widgets.pick_panel import PickPanel

RESIDUAL_WARN_M = 0.01


class ArmTransformTab(QWidget):
    """Reference marks clicked in the cloud + the arm's coordinates of each -> site->arm transform.

    ``context.to_site(points)`` gives site-frame coordinates of scanner-frame picks.
    """

    applied = Signal(object)  # (4, 4) transform

    def __init__(self, view: CloudView, context: Any, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.context = context
        self.marks_site = np.empty((0, 3))
        self.fit: RigidFit | None = None
        lay = QVBoxLayout(self)
        self.picker = PickPanel(
            "marks",
            view=view,
            min_picks=3,
            max_picks=None,
            original=lambda: None,
            closed_shape=False,
            hint=self.tr(
                "Click three or more reference marks the arm's probe was jogged to, Apply, "
                "then type the arm's coordinates of each mark (metres)."
            ),
        )
        lay.addWidget(self.picker)
        self.table = QTableWidget(0, 7)
        self.table.setHorizontalHeaderLabels(
            ["x site", "y site", "z site", "x arm", "y arm", "z arm", self.tr("residual (mm)")]
        )
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.NoSelection)
        lay.addWidget(self.table)
        self.fit_label = QLabel("")
        self.fit_label.setWordWrap(True)
        lay.addWidget(self.fit_label)
        row = QHBoxLayout()
        self.fit_button = QPushButton(self.tr("Fit transform"))
        self.apply_button = QPushButton(self.tr("Use this transform"))
        row.addWidget(self.fit_button)
        row.addWidget(self.apply_button)
        lay.addLayout(row)
        self.picker.applied.connect(self._on_marks)
        self.fit_button.clicked.connect(self.compute_fit)
        self.apply_button.clicked.connect(self.apply)
        self.fit_button.setEnabled(False)
        self.apply_button.setEnabled(False)

    @Slot(object)
    def _on_marks(self, picks: object) -> None:
        try:
            self.marks_site = np.asarray(self.context.to_site(np.asarray(picks)), dtype=np.float64)
        except ValueError as err:
            self.fit_label.setText(str(err))
            return
        self.table.setRowCount(len(self.marks_site))
        for i, p in enumerate(self.marks_site):
            for j in range(3):
                item = QTableWidgetItem(f"{p[j]:.4f}")
                item.setFlags(item.flags() & ~Qt.ItemFlag.ItemIsEditable)
                self.table.setItem(i, j, item)
            for j in range(3, 7):
                self.table.setItem(i, j, QTableWidgetItem(""))
            self.table.item(i, 6).setFlags(Qt.ItemFlag.ItemIsEnabled)
        self.fit_button.setEnabled(True)
        self.fit_label.setText(self.tr("Enter the arm coordinates of each mark, then Fit."))

    def set_arm_coordinates(self, arm_xyz: np.ndarray) -> None:
        for i, p in enumerate(np.asarray(arm_xyz)):
            for j in range(3):
                self.table.item(i, 3 + j).setText(f"{p[j]:.4f}")

    def arm_coordinates(self) -> np.ndarray:
        rows = []
        for i in range(self.table.rowCount()):
            try:
                rows.append([float(self.table.item(i, 3 + j).text()) for j in range(3)])
            except (ValueError, AttributeError):
                raise ValueError(
                    self.tr("Mark %d has no valid arm coordinates.") % (i + 1)
                ) from None
        return np.array(rows, dtype=np.float64).reshape(-1, 3)

    @Slot()
    def compute_fit(self) -> None:
        try:
            self.fit = kabsch_fit(self.marks_site, self.arm_coordinates())
        except ValueError as err:
            self.fit = None
            self.fit_label.setText(str(err))
            self.apply_button.setEnabled(False)
            return
        worst = int(np.argmax(self.fit.residuals))
        for i, r in enumerate(self.fit.residuals):
            item = self.table.item(i, 6)
            item.setText(f"{1000.0 * r:.1f}")
            bad = r > RESIDUAL_WARN_M
            item.setForeground(QBrush(QColor("#ff5252" if bad else "#66bb6a")))
        self.fit_label.setText(
            self.tr("RMS %.1f mm; largest residual %.1f mm at mark %d.")
            % (1000.0 * self.fit.rms, 1000.0 * self.fit.residuals[worst], worst + 1)
        )
        self.apply_button.setEnabled(True)

    @Slot()
    def apply(self) -> None:
        if self.fit is not None:
            self.applied.emit(self.fit.transform.copy())
            self.apply_button.setEnabled(False)
